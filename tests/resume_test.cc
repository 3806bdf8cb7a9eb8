// Work that survives being killed: a batch saves each (configuration, sequence) result as
// soon as it is finished (eval/sequence_result.h), and the same command run again takes
// them back. The saved file reads back bit for bit and is refused when it was made by
// another run; RunEvaluation runs a sequence only for the methods without a saved run;
// and the real `handtrack sweep`, killed with SIGKILL at several points and run again,
// ends with the tables of a run that was never interrupted.
#include <fcntl.h>
#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <atomic>
#include <bit>
#include <chrono>
#include <filesystem>
#include <functional>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "datasets/label_text.h"
#include "eval/evaluation.h"
#include "eval/sequence_result.h"
#include "eval/tracker_method.h"
#include "test_files.h"
#include "test_scenes.h"

extern char** environ;

namespace handtrack::eval {
namespace {

namespace fs = std::filesystem;
using testing::HasSubstr;
using testing::Not;
using testing_files::ReadText;

// A dataset in the Dexter layout (Senz3D camera): sequence s0, s1, ... of frames[i]
// frames, the default hand model moving sideways, labels on its fingertips.
void WriteDataset(const fs::path& root, const std::vector<int>& frames) {
  const CameraIntrinsics camera = Senz3dIntrinsics();
  const HandModel model = MakeHandModel();
  for (size_t s = 0; s < frames.size(); ++s) {
    const fs::path dir = root / ("s" + std::to_string(s));
    fs::create_directories(dir / "tof" / "depth");
    fs::create_directories(dir / "annotations");
    std::vector<datasets::LabelFrame> labels;
    for (int f = 0; f < frames[s]; ++f) {
      const HandPose theta = testing_scenes::OpenHandAt(-20 + (2.0 + s) * f, 70, 330 + 5.0 * s);
      const auto tips = ModelFingertips(model, ForwardKinematics(model.shape, theta));
      datasets::LabelFrame label;
      for (int i = 0; i < kNumFingers; ++i) label.point_mm[i] = tips[i], label.valid[i] = true;
      labels.push_back(label);
      testing_files::WriteDepthFrame(
          dir / "tof" / "depth" / ("depth_" + std::to_string(f) + ".png"),
          testing_scenes::PaintModel(model, theta, camera));
    }
    datasets::WritePos3D(dir / "annotations" / "Pos3D.txt", labels);
  }
}

bool SameBits(double a, double b) {
  return std::bit_cast<uint64_t>(a) == std::bit_cast<uint64_t>(b);
}

// --- The saved file ---

SequenceRun AwkwardRun() {
  SequenceRun run;
  run.name = "s0";
  run.info = {{"user_scales", {{"length", 1.0 / 3}}}, {"lost_frames", 1}};
  for (int f = 0; f < 3; ++f) {
    MethodFrame m;
    for (int k = 0; k < 5; ++k) m.tips_in_camera[k] = {0.1 + 0.2 * k, -1e-300 * f, 330.0 / 7 + f};
    m.preprocess_ms = 0.1 + 0.2, m.optimize_ms = 5e-324 * f;  // the smallest denormal
    m.lost = f == 1, m.recovery_tried = f == 2, m.reinitialised = f == 2;
    if (f != 1) m.silhouette_iou = 2.0 / 3;
    if (f != 0) {
      m.model = ModelPose{HandPose::Constant(-0.0), {1.1, 0.9, 1.0 / 3, 1.2}};
      m.model->theta[5] = std::nextafter(1.0, 2.0);
    }
    run.frames.push_back(m);
    run.errors_mm.push_back(f == 1 ? std::nullopt : std::optional<double>(std::sqrt(2.0) * f));
    run.tip_errors_mm.push_back({std::nullopt, 1.0 / 7, 2.0, std::nullopt, 1e10});
    run.failure_kinds.push_back(f == 2 ? FailureKind::kMirrored : FailureKind::kNone);
  }
  ScoreFromErrors(run);
  return run;
}

ResultOrigin Origin() {
  ResultOrigin o;
  o.config = {{"iterations", 10}, {"weights", {{"col", 1.0}, {"dan", 0.2}}}};
  o.dataset_hash = "fnv1a64w:0123456789abcdef";
  o.program = "fnv1a64w:fedcba9876543210";
  o.git = "abc123";
  o.read.max_frames = 14;
  return o;
}

TEST(SequenceResult, ReadsBackBitForBit) {
  const testing_files::TempFolder folder("resume_test");
  const SequenceRun run = AwkwardRun();
  SequenceInfo info{"s0", {}, {"a warning"}, 3, {}, {}};
  info.axis_check.chosen = datasets::LabelAxes::kNegateY;
  info.axis_check.agree_fraction = {0.1, 0.2, 0.97, 1.0 / 3};
  info.axis_check.points_tested = 150;
  info.axis_check.agrees = true;
  const fs::path file = SequenceResultFile(folder.path() / "cfg", "s0");
  EXPECT_EQ(file, folder.path() / "cfg" / "sequences" / "s0.json");
  fs::create_directories(file.parent_path());
  WriteSequenceResult(file, Origin(), info, run);

  const SavedResult saved = ReadSequenceResult(file, Origin());
  ASSERT_TRUE(saved.run) << saved.mismatch;
  const SequenceInfo& i = saved.run->sequence;
  EXPECT_EQ(i.name, "s0");
  EXPECT_EQ(i.warnings, info.warnings);
  EXPECT_EQ(i.label_frames, 3);
  EXPECT_EQ(i.axis_check.chosen, datasets::LabelAxes::kNegateY);
  EXPECT_EQ(i.axis_check.agree_fraction, info.axis_check.agree_fraction);
  EXPECT_EQ(i.axis_check.points_tested, 150);
  EXPECT_TRUE(i.axis_check.agrees);
  const SequenceRun& r = saved.run->run;
  EXPECT_EQ(r.name, "s0");
  EXPECT_EQ(r.info, run.info);
  ASSERT_EQ(r.frames.size(), run.frames.size());
  for (size_t f = 0; f < r.frames.size(); ++f) {
    SCOPED_TRACE("frame " + std::to_string(f));
    const MethodFrame &a = r.frames[f], &b = run.frames[f];
    for (int k = 0; k < 5; ++k)
      for (int c = 0; c < 3; ++c)
        EXPECT_TRUE(SameBits(a.tips_in_camera[k][c], b.tips_in_camera[k][c]));
    EXPECT_TRUE(SameBits(a.preprocess_ms, b.preprocess_ms));
    EXPECT_TRUE(SameBits(a.optimize_ms, b.optimize_ms));
    EXPECT_EQ(a.lost, b.lost);
    EXPECT_EQ(a.recovery_tried, b.recovery_tried);
    EXPECT_EQ(a.reinitialised, b.reinitialised);
    EXPECT_EQ(a.silhouette_iou, b.silhouette_iou);
    ASSERT_EQ(a.model.has_value(), b.model.has_value());
    if (a.model) {
      for (int p = 0; p < kNumPoseParams; ++p)
        EXPECT_TRUE(SameBits(a.model->theta[p], b.model->theta[p])) << p;
      EXPECT_TRUE(SameBits(a.model->scales.depth, b.model->scales.depth));
    }
    EXPECT_EQ(r.errors_mm[f], run.errors_mm[f]);
    EXPECT_EQ(r.tip_errors_mm[f], run.tip_errors_mm[f]);
    EXPECT_EQ(r.failure_kinds[f], run.failure_kinds[f]);
  }
  EXPECT_TRUE(SameBits(r.score.mean_error_mm, run.score.mean_error_mm));
  EXPECT_EQ(r.score.valid_frames, 2);
  EXPECT_EQ(fs::directory_iterator(file.parent_path())->path(), file);  // no temporary left
}

TEST(SequenceResult, AResultOfAnotherRunIsRefusedSayingWhy) {
  const testing_files::TempFolder folder("resume_test");
  const fs::path file = folder.path() / "s0.json";
  WriteSequenceResult(file, Origin(), SequenceInfo{"s0", {}, {}, 3, {}, {}}, AwkwardRun());
  auto mismatch = [&](const std::function<void(ResultOrigin&)>& change) {
    ResultOrigin o = Origin();
    change(o);
    const SavedResult saved = ReadSequenceResult(file, o);
    EXPECT_FALSE(saved.run);
    return saved.mismatch;
  };
  EXPECT_THAT(mismatch([](ResultOrigin& o) { o.config["weights"]["col"] = 0.5; }),
              HasSubstr("another config (/weights/col: 1.0 there, 0.5 here)"));
  EXPECT_THAT(mismatch([](ResultOrigin& o) { o.config["alpha"] = 0.5; }),
              HasSubstr("another config (/alpha: none there, 0.5 here)"));
  EXPECT_THAT(mismatch([](ResultOrigin& o) { o.dataset_hash = "fnv1a64w:1"; }),
              HasSubstr("other data (dataset hash fnv1a64w:0123456789abcdef, this run's "
                        "fnv1a64w:1)"));
  EXPECT_THAT(mismatch([](ResultOrigin& o) { o.program = "x"; }),
              HasSubstr("another build of the program"));
  EXPECT_THAT(mismatch([](ResultOrigin& o) { o.read.max_frames = -1; }),
              HasSubstr("other frame options"));
  EXPECT_THAT(mismatch([](ResultOrigin& o) { o.read.label_axes = datasets::LabelAxes::kNegateX; }),
              HasSubstr("neg-x"));
  // The git revision is recorded, not compared: the program is.
  ResultOrigin other_git = Origin();
  other_git.git = "def456-dirty";
  EXPECT_TRUE(ReadSequenceResult(file, other_git).run);

  // A file of another sequence, and files that are not results.
  fs::copy_file(file, folder.path() / "s1.json");
  EXPECT_THAT(ReadSequenceResult(folder.path() / "s1.json", Origin()).mismatch,
              HasSubstr("holds sequence s0"));
  const std::string bytes = ReadText(file);
  folder.Write("cut.json", bytes.substr(0, bytes.size() / 2));
  EXPECT_THAT(ReadSequenceResult(folder.path() / "cut.json", Origin()).mismatch,
              HasSubstr("not a sequence result"));
  folder.Write("other.json", R"({"format": 2})");
  EXPECT_THAT(ReadSequenceResult(folder.path() / "other.json", Origin()).mismatch,
              HasSubstr("not a sequence result"));
}

// --- RunEvaluation with finished runs ---

// The tracker, counting the sequences it is started on.
Method CountingTracker(const std::string& name, std::atomic<int>& starts) {
  TrackerConfig config;
  config.optimizer.iterations = 3;
  Method m = TrackerMethod(config, name);
  m.start = [inner = m.start, &starts](const SequenceInput& input) {
    ++starts;
    return inner(input);
  };
  return m;
}

TEST(ResumedEvaluation, RunsASequenceOnlyForTheMethodsWithoutAFinishedRun) {
  const testing_files::TempFolder folder("resume_test");
  WriteDataset(folder.path() / "data", {4, 3});
  std::atomic<int> starts_a = 0, starts_b = 0;
  const std::vector<Method> methods = {CountingTracker("a", starts_a),
                                       CountingTracker("b", starts_b)};
  EvalOptions options;
  options.data_dir = folder.path() / "data";
  options.source_dir = HT_SOURCE_DIR;
  options.progress = false;
  options.threads = 2;
  std::mutex mutex;
  std::vector<std::map<std::string, FinishedRun>> finished(2);
  options.on_finished = [&](size_t k, const SequenceInfo& info, const SequenceRun& run) {
    std::lock_guard lock(mutex);
    finished[k][run.name] = {info, run};
  };
  const EvalRun full = RunEvaluation(options, methods);
  EXPECT_EQ(starts_a + starts_b, 4);
  ASSERT_EQ(finished[0].size() + finished[1].size(), 4u);

  // Method a has finished s0 only; b everything. Only a runs, on s1 only; s1's facts are
  // those read now, s0's those saved.
  EvalOptions resumed = options;
  resumed.finished = finished;
  resumed.finished[0].erase("s1");
  resumed.dataset_hash = full.dataset_hash;
  std::vector<std::pair<size_t, std::string>> called;
  resumed.on_finished = [&](size_t k, const SequenceInfo&, const SequenceRun& run) {
    std::lock_guard lock(mutex);
    called.emplace_back(k, run.name);
  };
  starts_a = starts_b = 0;
  const EvalRun run = RunEvaluation(resumed, methods);
  EXPECT_EQ(starts_a, 1);
  EXPECT_EQ(starts_b, 0);
  EXPECT_EQ(called, (std::vector<std::pair<size_t, std::string>>{{0, "s1"}}));
  EXPECT_EQ(run.dataset_hash, full.dataset_hash);
  EXPECT_EQ(run.threads, full.threads);
  ASSERT_EQ(run.sequences.size(), 2u);
  EXPECT_EQ(run.sequences[1].label_frames, 3);
  for (size_t k = 0; k < 2; ++k) {
    ASSERT_EQ(run.methods[k].sequences.size(), 2u);
    EXPECT_EQ(run.methods[k].overall.mean_error_mm, full.methods[k].overall.mean_error_mm);
    for (size_t s = 0; s < 2; ++s) {
      const SequenceRun &a = run.methods[k].sequences[s], &b = full.methods[k].sequences[s];
      EXPECT_EQ(a.name, b.name);
      EXPECT_EQ(a.errors_mm, b.errors_mm);
    }
  }

  // Every run finished: no sequence is read, not even its first frames for the axis check
  // (with its depth frames gone, reading it would fail).
  resumed.finished = finished;
  for (int f = 0; f < 4; ++f)
    fs::remove(folder.path() / "data" / "s0" / "tof" / "depth" / fmt::format("depth_{}.png", f));
  starts_a = starts_b = 0;
  called.clear();
  const EvalRun none_left = RunEvaluation(resumed, methods);
  EXPECT_EQ(starts_a + starts_b, 0);
  EXPECT_TRUE(called.empty());
  EXPECT_EQ(none_left.methods[0].overall.mean_error_mm, full.methods[0].overall.mean_error_mm);
  EXPECT_EQ(none_left.sequences[0].label_frames, 4);
}

// --- The real program, killed ---

struct Child {
  pid_t pid = 0;
  fs::path err_file;
};

Child Start(const std::vector<std::string>& args, const fs::path& log_dir, const std::string& tag) {
  std::vector<std::string> argv_s = {HT_HANDTRACK_BINARY};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  Child child;
  child.err_file = log_dir / (tag + ".stderr");
  const fs::path out_file = log_dir / (tag + ".stdout");
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, out_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                   0644);
  posix_spawn_file_actions_addopen(&actions, 2, child.err_file.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::vector<char*> argv;
  for (std::string& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  EXPECT_EQ(posix_spawn(&child.pid, argv[0], &actions, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&actions);
  return child;
}

// Waits for the child; its exit code, or -signal when a signal ended it.
int Wait(const Child& child) {
  int status = 0;
  waitpid(child.pid, &status, 0);
  return WIFSIGNALED(status) ? -WTERMSIG(status) : WEXITSTATUS(status);
}

// Kills the child with SIGKILL as soon as `when` holds (polled every 0.2 ms), or lets it
// end; what Wait returns.
int KillWhen(const Child& child, const std::function<bool()>& when) {
  while (true) {
    siginfo_t info{};
    if (waitid(P_PID, child.pid, &info, WEXITED | WNOHANG | WNOWAIT) != 0 || info.si_pid != 0)
      break;  // it has ended
    if (when()) {
      kill(child.pid, SIGKILL);
      break;
    }
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  return Wait(child);
}

int SavedResults(const fs::path& out) {
  int n = 0;
  std::error_code ec;
  for (const auto& e : fs::recursive_directory_iterator(out, ec))
    n += e.path().parent_path().filename() == "sequences" && e.path().extension() == ".json";
  return n;
}

std::vector<fs::path> TemporaryFiles(const fs::path& out) {
  std::vector<fs::path> found;
  for (const auto& e : fs::recursive_directory_iterator(out))
    if (e.path().filename().string().find(".tmp.") != std::string::npos) found.push_back(e.path());
  return found;
}

// summary.json without its times (any key with "_ms"): they are measured anew.
nlohmann::json WithoutTimes(nlohmann::json j) {
  if (!j.is_object()) return j;
  nlohmann::json out = nlohmann::json::object();
  for (auto& [key, value] : j.items())
    if (key.find("_ms") == std::string::npos) out[key] = WithoutTimes(value);
  return out;
}

// per_frame.csv without its columns preprocess_ms and optimize_ms, the 8th and 9th from
// the end (a sweep's method names hold commas: quoted, they still split here).
std::string WithoutTimeColumns(const std::string& csv) {
  std::stringstream in(csv);
  std::string line, out;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
    if (line.back() == ',') cells.emplace_back();
    cells.erase(cells.end() - 9, cells.end() - 7);
    for (size_t i = 0; i < cells.size(); ++i) out += (i ? "," : "") + cells[i];
    out += "\n";
  }
  return out;
}

TEST(ResumeCli, AKilledSweepRunAgainEndsWithTheTablesOfAnUninterruptedOne) {
  const testing_files::TempFolder folder("resume_test");
  const fs::path data = folder.path() / "data";
  // Six sequences of different lengths, so that they finish at different times.
  WriteDataset(data, {8, 10, 12, 16, 16, 16});
  const std::vector<std::string> configs = {
      "iterations=4,weights.col=0.5", "iterations=4,weights.col=1", "iterations=8,weights.col=0.5",
      "iterations=8,weights.col=1"};
  const int results = 4 * 6;
  auto sweep = [&](const fs::path& out) {
    std::vector<std::string> args = {"sweep", "--data", data.string(), "--out", out.string()};
    for (const char* arg : {"--param", "iterations=4,8", "--param", "weights.col=0.5,1",
                            "--max-frames", "14", "--threads", "2"})
      args.push_back(arg);
    return args;
  };
  const fs::path logs = folder.path();

  const fs::path reference = folder.path() / "reference";
  const auto start = std::chrono::steady_clock::now();
  ASSERT_EQ(Wait(Start(sweep(reference), logs, "reference")), 0);
  const auto reference_time = std::chrono::steady_clock::now() - start;
  ASSERT_EQ(SavedResults(reference), results);
  // The configuration's name, which holds a comma, is one quoted CSV field.
  EXPECT_THAT(ReadText(reference / configs[0] / "per_frame.csv"),
              HasSubstr("\n\"iterations=4,weights.col=0.5\",s0,0,"));

  const fs::path out_delay = folder.path() / "delay", out_chain = folder.path() / "chain";
  // After a short delay: a third of the uninterrupted run's time, usually in the middle
  // of the first sequences (on a busy machine perhaps before any, or after the last).
  {
    const Child c = Start(sweep(out_delay), logs, "delay_killed");
    const auto until = std::chrono::steady_clock::now() + reference_time / 3;
    KillWhen(c, [&] { return std::chrono::steady_clock::now() >= until; });
    ASSERT_EQ(Wait(Start(sweep(out_delay), logs, "delay_resumed")), 0)
        << ReadText(logs / "delay_resumed.stderr");
  }
  // When the first result is saved, then (resuming) when half are: the kills land
  // between one saved result and the next, or in the middle of writing one.
  {
    Child c = Start(sweep(out_chain), logs, "chain_killed_1");
    EXPECT_EQ(KillWhen(c, [&] { return SavedResults(out_chain) >= 1; }), -SIGKILL);
    const int first = SavedResults(out_chain);
    EXPECT_LT(first, results);
    c = Start(sweep(out_chain), logs, "chain_killed_2");
    EXPECT_EQ(KillWhen(c, [&] { return SavedResults(out_chain) >= results / 2; }), -SIGKILL);
    EXPECT_THAT(ReadText(logs / "chain_killed_2.stderr"),
                HasSubstr(fmt::format("resumed {} of {} (configuration, sequence) results", first,
                                      results)));
    EXPECT_LT(SavedResults(out_chain), results);
    ASSERT_EQ(Wait(Start(sweep(out_chain), logs, "chain_resumed")), 0)
        << ReadText(logs / "chain_resumed.stderr");
  }

  for (const fs::path& out : {out_delay, out_chain}) {
    SCOPED_TRACE(out.filename().string());
    EXPECT_EQ(ReadText(out / "sweep.csv"), ReadText(reference / "sweep.csv"));
    EXPECT_EQ(ReadText(out / "sweep.md"), ReadText(reference / "sweep.md"));
    for (const std::string& config : configs) {
      SCOPED_TRACE(config);
      EXPECT_EQ(WithoutTimes(nlohmann::json::parse(ReadText(out / config / "summary.json"))),
                WithoutTimes(nlohmann::json::parse(ReadText(reference / config / "summary.json"))));
      EXPECT_EQ(WithoutTimeColumns(ReadText(out / config / "per_frame.csv")),
                WithoutTimeColumns(ReadText(reference / config / "per_frame.csv")));
    }
    EXPECT_EQ(TemporaryFiles(out), std::vector<fs::path>{});  // the killed runs' cleaned up
  }
  // No kill left a half-written result: none was refused.
  for (const char* log : {"delay_resumed", "chain_killed_2", "chain_resumed"})
    EXPECT_THAT(ReadText(logs / (std::string(log) + ".stderr")), Not(HasSubstr("not of this run")));

  // Everything saved: a run again reads no frame and writes the same files, times included.
  const std::string summary = ReadText(out_chain / configs[0] / "summary.json");
  ASSERT_EQ(Wait(Start(sweep(out_chain), logs, "all_saved")), 0);
  EXPECT_THAT(ReadText(logs / "all_saved.stderr"),
              HasSubstr(fmt::format("resumed {} of {} (configuration, sequence) results", results,
                                    results)));
  EXPECT_EQ(ReadText(out_chain / configs[0] / "summary.json"), summary);
}

}  // namespace
}  // namespace handtrack::eval
