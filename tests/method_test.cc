// The method interface (eval/method.h) gives a method the camera and the depth frames,
// never the labels. Most checks here are static_asserts: if the interface changes so that a
// method could reach a label, this file stops compiling, and the message says why.
#include "eval/method.h"

#include <gtest/gtest.h>

#include <deque>
#include <filesystem>
#include <type_traits>
#include <vector>

#include "datasets/depth_png.h"
#include "datasets/dexter_reader.h"
#include "datasets/label_text.h"
#include "eval/evaluation.h"
#include "test_files.h"

namespace handtrack::eval {
namespace {

namespace fs = std::filesystem;

// The one argument of Method::start, without const and &. Fails to compile (no
// specialisation) if start takes more than one argument.
template <typename F>
struct StartArgument;
template <typename R, typename A>
struct StartArgument<std::function<R(A)>> {
  using type = std::remove_cvref_t<A>;
};
using StartInput = StartArgument<decltype(Method::start)>::type;

template <typename T>
constexpr bool kHasLabels = requires(const T& t) {
  t.labels;
};
template <typename T>
constexpr bool kHasDir = requires(const T& t) {
  t.dir;
};
template <typename T>
constexpr bool kHasAxisCheck = requires(const T& t) {
  t.axis_check;
};

// datasets::Sequence is what the labels come in: the checks below do catch it.
static_assert(kHasLabels<datasets::Sequence> && kHasDir<datasets::Sequence> &&
              kHasAxisCheck<datasets::Sequence>);

static_assert(!std::is_same_v<StartInput, datasets::Sequence>,
              "Method::start must not be given the datasets::Sequence: it holds the labels");
static_assert(!std::is_base_of_v<datasets::Sequence, StartInput> &&
                  !std::is_convertible_v<const StartInput&, const datasets::Sequence&>,
              "Method::start's input must not be or become a datasets::Sequence");
static_assert(!kHasLabels<StartInput>, "Method::start's input must not have labels");
static_assert(!kHasDir<StartInput>,
              "Method::start's input must not name the sequence folder, "
              "where the label files are");
static_assert(!kHasAxisCheck<StartInput>,
              "Method::start's input must not carry the axis check, computed from the labels");

// Step is given the depth image and nothing else, and the image has no labels either.
static_assert(std::is_same_v<decltype(&SequenceRunner::Step),
                             MethodFrame (SequenceRunner::*)(const DepthImage&)>,
              "SequenceRunner::Step must take the depth image only");
static_assert(!kHasLabels<DepthImage>, "the depth image must not carry labels");
static_assert(
    std::is_same_v<decltype(&SequenceRunner::Info), nlohmann::json (SequenceRunner::*)() const>,
    "SequenceRunner::Info must take no arguments");

// Every field of SequenceInput and of Method, pinned: adding one (a label, a path, a hook)
// breaks this structured binding, so that whoever adds it reads why it must not be a label.
[[maybe_unused]] void PinFields(const SequenceInput& input, const Method& method) {
  const auto& [name, camera, frame_count] = input;
  static_assert(std::is_same_v<std::remove_cvref_t<decltype(name)>, std::string>);
  static_assert(std::is_same_v<std::remove_cvref_t<decltype(camera)>, CameraIntrinsics>);
  static_assert(std::is_same_v<std::remove_cvref_t<decltype(frame_count)>, size_t>);
  // description: a line for the report's legend, written by whoever made the method.
  const auto& [method_name, description, config, start] = method;
  static_assert(std::is_same_v<std::remove_cvref_t<decltype(method_name)>, std::string>);
  static_assert(std::is_same_v<std::remove_cvref_t<decltype(description)>, std::string>);
  static_assert(std::is_same_v<std::remove_cvref_t<decltype(config)>, nlohmann::json>);
}

// What a method was told and given, per sequence (a deque: the runners hold references
// to its counts).
struct Seen {
  std::vector<SequenceInput> inputs;
  std::deque<int> steps;
};

class RecordingRunner : public SequenceRunner {
 public:
  explicit RecordingRunner(int& steps) : steps_(steps) {}
  MethodFrame Step(const DepthImage&) override {
    ++steps_;
    MethodFrame f;
    f.tips_in_camera.fill(Eigen::Vector3d(0, 0, 300));
    return f;
  }

 private:
  int& steps_;
};

// At run time: start is told the sequence's name, camera and frame count, and Step is
// called exactly that many times.
TEST(MethodInterface, StartIsToldNameCameraAndFrameCount) {
  const testing_files::TempFolder folder("method_test");
  const CameraIntrinsics camera = Senz3dIntrinsics();
  const std::vector<int> frames = {3, 5};
  for (size_t s = 0; s < frames.size(); ++s) {
    const fs::path seq = folder.path() / ("seq" + std::to_string(s));
    fs::create_directories(seq / "tof" / "depth");
    fs::create_directories(seq / "annotations");
    std::vector<datasets::LabelFrame> labels(frames[s]);
    for (int f = 0; f < frames[s]; ++f) {
      datasets::WriteDepthPng(seq / "tof" / "depth" / ("depth_" + std::to_string(f) + ".png"),
                              camera.width, camera.height,
                              std::vector<uint16_t>(camera.width * camera.height, 0));
    }
    datasets::WritePos3D(seq / "annotations" / "Pos3D.txt", labels);
  }

  Seen seen;
  Method m;
  m.name = "recorder";
  m.start = [&seen](const SequenceInput& input) {
    seen.inputs.push_back(input);
    seen.steps.push_back(0);
    return std::make_unique<RecordingRunner>(seen.steps.back());
  };
  EvalOptions options;
  options.data_dir = folder.path();
  options.source_dir = HT_SOURCE_DIR;
  options.progress = false;
  options.threads = 1;  // `seen` is not locked
  const EvalRun run = RunEvaluation(options, {m});

  ASSERT_EQ(seen.inputs.size(), frames.size());
  for (size_t s = 0; s < frames.size(); ++s) {
    EXPECT_EQ(seen.inputs[s].name, "seq" + std::to_string(s));
    EXPECT_EQ(seen.inputs[s].camera.fx, camera.fx);
    EXPECT_EQ(seen.inputs[s].camera.width, camera.width);
    EXPECT_EQ(seen.inputs[s].frame_count, static_cast<size_t>(frames[s]));
    EXPECT_EQ(seen.steps[s], frames[s]);
    EXPECT_EQ(run.methods.at(0).sequences.at(s).frames.size(), static_cast<size_t>(frames[s]));
  }
}

}  // namespace
}  // namespace handtrack::eval
