#include "eval/run_time_two_hands.h"

#include <fmt/format.h>

#include <array>
#include <memory>
#include <vector>

#include "datasets/comma_list.h"
#include "datasets/depth_sequence.h"
#include "datasets/file_io.h"
#include "eval/config_io.h"
#include "eval/metrics.h"
#include "eval/provenance.h"
#include "eval/tracker_method.h"

namespace handtrack::eval {
namespace {

// Ratios above it miss the target (two hands at most 2.2x one hand).
constexpr double kTargetRatio = 2.2;

struct SequenceTimes {
  std::vector<double> two_ms, one_ms;  // two hands a frame; one hand alone a frame, both sides
  // A frame's right alone plus its left alone: what two single-hand trackers, one per hand,
  // take for that frame.
  std::vector<double> both_alone_ms;
  // Frames where the two-hand tracker tried recovery (either hand), and where either hand
  // alone did.
  int two_tried = 0, alone_either_tried = 0;
};

SequenceTimes TimeSequence(const datasets::Recording& two_hands, const datasets::Recording& alone,
                           const std::string& name, const std::array<Method, 3>& methods,
                           int max_frames) {
  datasets::SequenceOptions read;
  read.max_frames = max_frames;
  // [0] both hands, [1] the right alone, [2] the left alone.
  const std::array<datasets::Sequence, 3> seqs = {
      datasets::ReadDepthSequence(two_hands, name, read),
      datasets::ReadDepthSequence(alone, name + "_right", read),
      datasets::ReadDepthSequence(alone, name + "_left", read)};
  const size_t n = seqs[0].depth_files.size();
  for (const datasets::Sequence& s : seqs) {
    if (s.depth_files.size() != n)
      throw datasets::DataError(fmt::format("{}: {} frames, but {} has {}", s.dir.string(),
                                            s.depth_files.size(), seqs[0].dir.string(), n));
  }
  std::array<std::unique_ptr<SequenceRunner>, 3> runners;
  for (size_t m = 0; m < 3; ++m)
    runners[m] = methods[m].start(SequenceInput{seqs[m].name, seqs[m].camera, n});
  SequenceTimes times;
  for (size_t k = 0; k < n; ++k) {
    std::array<DepthImage, 3> frames;
    for (size_t m = 0; m < 3; ++m) frames[m] = datasets::ReadSequenceFrame(seqs[m], k);
    std::array<MethodFrame, 3> out;
    for (size_t i = 0; i < 3; ++i) {
      const size_t m = (k + i) % 3;  // the order rotates: none always runs first
      out[m] = runners[m]->Step(frames[m]);
    }
    times.two_ms.push_back(out[0].frame_ms());
    times.one_ms.push_back(out[1].frame_ms());
    times.one_ms.push_back(out[2].frame_ms());
    times.both_alone_ms.push_back(out[1].frame_ms() + out[2].frame_ms());
    times.two_tried += out[0].recovery_tried;
    times.alone_either_tried += out[1].recovery_tried || out[2].recovery_tried;
  }
  return times;
}

}  // namespace

int RunTimeTwoHandsCommand(const TimeTwoHandsOptions& o) {
  const datasets::Recording two_hands = datasets::FindRecording(o.two_hands_dir);
  const datasets::Recording alone = datasets::FindRecording(o.alone_dir);
  const std::array<TrackerConfig, 3> configs = {ReadTrackerConfigOrDefault(o.two_hands_config_file),
                                                ReadTrackerConfigOrDefault(o.right_config_file),
                                                ReadTrackerConfigOrDefault(o.left_config_file)};
  const std::array<Method, 3> methods = {TrackerMethod(configs[0]), TrackerMethod(configs[1]),
                                         TrackerMethod(configs[2])};
  const std::vector<std::string> names =
      o.sequences.empty() ? two_hands.sequences : datasets::SplitCommaList(o.sequences);
  std::vector<double> all_two, all_one, all_both_alone;
  int two_tried = 0, alone_either_tried = 0;
  nlohmann::json per_sequence = nlohmann::json::array();
  for (const std::string& name : names) {
    const SequenceTimes t = TimeSequence(two_hands, alone, name, methods, o.max_frames);
    const double two = Median(t.two_ms), one = Median(t.one_ms);
    const double both_alone = Median(t.both_alone_ms);
    const double frames = static_cast<double>(t.two_ms.size());
    fmt::print(stderr,
               "[time-two-hands] {}: {} frames, two hands {:.2f} ms, one hand {:.2f} ms: {:.2f}x "
               "(each hand alone, summed: {:.2f}x)\n",
               name, t.two_ms.size(), two, one, two / one, both_alone / one);
    per_sequence.push_back({{"sequence", name},
                            {"frames", t.two_ms.size()},
                            {"two_hands_median_ms", two},
                            {"one_hand_median_ms", one},
                            {"ratio", two / one},
                            {"both_alone_median_ms", both_alone},
                            {"both_alone_ratio", both_alone / one},
                            {"recovery_tried_share",
                             {{"two_hands", t.two_tried / frames},
                              {"alone_either_hand", t.alone_either_tried / frames}}}});
    all_two.insert(all_two.end(), t.two_ms.begin(), t.two_ms.end());
    all_one.insert(all_one.end(), t.one_ms.begin(), t.one_ms.end());
    all_both_alone.insert(all_both_alone.end(), t.both_alone_ms.begin(), t.both_alone_ms.end());
    two_tried += t.two_tried, alone_either_tried += t.alone_either_tried;
  }
  if (all_two.empty()) throw datasets::DataError(o.two_hands_dir + ": no frames to time");
  const double two = Median(all_two), one = Median(all_one), both_alone = Median(all_both_alone);
  const double frames = static_cast<double>(all_two.size());
  const nlohmann::json out = {
      {"what",
       "median frame time (preprocess + optimise) of the two-hand tracker and of the "
       "single-hand tracker on each hand alone, the same frames, timed in one process "
       "with the order rotating frame by frame (eval/run_time_two_hands.h); both_alone: "
       "the median over frames of the right alone plus the left alone (two single-hand "
       "trackers, one per hand); recovery_tried_share: the frames where the two-hand tracker "
       "tried recovery (either hand) and where either hand alone did"},
      {"git", GitRevision(o.source_dir)},
      {"program", ProgramHash()},
      {"two_hands",
       {{"data", o.two_hands_dir},
        {"hash", DatasetHash(o.two_hands_dir)},
        {"config", ConfigToJson(configs[0])}}},
      {"alone",
       {{"data", o.alone_dir},
        {"hash", DatasetHash(o.alone_dir)},
        {"right_config", ConfigToJson(configs[1])},
        {"left_config", ConfigToJson(configs[2])}}},
      {"sequences", per_sequence},
      {"two_hands_frames", all_two.size()},
      {"one_hand_frames", all_one.size()},
      {"two_hands_median_ms", two},
      {"one_hand_median_ms", one},
      {"ratio", two / one},
      // Two single-hand trackers, one per hand: a frame's right alone plus its left alone.
      {"both_alone_median_ms", both_alone},
      {"both_alone_ratio", both_alone / one},
      {"recovery_tried_share",
       {{"two_hands", two_tried / frames}, {"alone_either_hand", alone_either_tried / frames}}},
      {"target_ratio", kTargetRatio},
      {"met", two / one <= kTargetRatio}};
  if (!o.out_file.empty()) datasets::WriteFileAtomically(o.out_file, out.dump(2) + "\n");
  fmt::print(
      "two hands {:.2f} ms ({} frames), one hand {:.2f} ms ({} frames): ratio {:.2f} (target <= "
      "{}); each hand alone, summed: {:.2f} ms, {:.2f}x; recovery tried on {:.1f}% of the frames "
      "(either hand alone: {:.1f}%){}\n",
      two, all_two.size(), one, all_one.size(), two / one, kTargetRatio, both_alone,
      both_alone / one, 100 * two_tried / frames, 100 * alone_either_tried / frames,
      o.out_file.empty() ? "" : " -> " + o.out_file);
  return 0;
}

}  // namespace handtrack::eval
