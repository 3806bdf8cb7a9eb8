// Ablation and sweep configuration grids, shards, and config files.
#include "eval/batch.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>

#include "eval/config_io.h"

namespace handtrack::eval {
namespace {

using ::testing::HasSubstr;

TEST(Ablation, ProgressiveThenLeaveOneOut) {
  const std::vector<NamedConfig> c = AblationConfigs(TrackerConfig{});
  ASSERT_EQ(c.size(), 9u);
  EXPECT_EQ(c[0].name, "sim");
  EXPECT_FALSE(c[0].config.objective.term("col").on || c[0].config.objective.term("dan").on ||
               c[0].config.objective.term("lim").on || c[0].config.objective.term("smo").on);
  EXPECT_EQ(c[3].name, "all");
  EXPECT_TRUE(c[3].config.objective.term("dan").on && c[3].config.objective.term("col").on);
  EXPECT_EQ(c[4].name, "all-col");
  EXPECT_FALSE(c[4].config.objective.term("col").on);
  EXPECT_TRUE(c[4].config.objective.term("dan").on);
  EXPECT_EQ(c[1].name, "sim+lim+smo");
  EXPECT_TRUE(c[1].config.objective.term("lim").on && c[1].config.objective.term("smo").on);
  EXPECT_FALSE(c[1].config.objective.term("col").on || c[1].config.objective.term("dan").on);
  EXPECT_EQ(c[7].name, "all-smo");
  EXPECT_FALSE(c[7].config.objective.term("smo").on);
  EXPECT_TRUE(c[7].config.objective.term("sim").on && c[7].config.objective.term("lim").on);
  EXPECT_EQ(c[8].name, "all-tip");
  EXPECT_FALSE(c[8].config.objective.term("tip").on);
  EXPECT_FALSE(c[1].config.objective.term("tip").on) << "Fig. 6's rows are the paper's terms";
  // "all" is every term of the base: of the paper's method (E_tip off), its five.
  TrackerConfig paper;
  paper.objective.term("tip").on = false;
  const std::vector<NamedConfig> p = AblationConfigs(paper);
  ASSERT_EQ(p.size(), 8u);
  EXPECT_EQ(p[3].name, "all");
  EXPECT_FALSE(p[3].config.objective.term("tip").on);
  EXPECT_TRUE(p[3].config.objective.term("smo").on);
  EXPECT_EQ(p[7].name, "all-smo");
}

TEST(Sweep, CartesianGridLastKeyFastest) {
  const auto grid = SweepGrid(TrackerConfig{}, {ParseSweepParam("weights.col=0.5,1"),
                                                ParseSweepParam("iterations=5,10,20")});
  ASSERT_EQ(grid.size(), 6u);
  EXPECT_EQ(grid[0].name, "weights.col=0.5,iterations=5");
  EXPECT_EQ(grid[1].name, "weights.col=0.5,iterations=10");
  EXPECT_EQ(grid[5].name, "weights.col=1,iterations=20");
  EXPECT_DOUBLE_EQ(grid[5].config.objective.term("col").weight, 1.0);
  EXPECT_EQ(grid[5].config.optimizer.iterations, 20);
}

TEST(Sweep, ShardsPartitionTheGrid) {
  const auto grid = SweepGrid(TrackerConfig{}, {ParseSweepParam("alpha=0,0.25,0.5,0.75,1")});
  const auto a = Shard(grid, "1/2"), b = Shard(grid, "2/2");
  ASSERT_EQ(a.size() + b.size(), grid.size());
  EXPECT_EQ(a[0].name, "alpha=0");
  EXPECT_EQ(b[0].name, "alpha=0.25");
  EXPECT_THROW(Shard(grid, "3/2"), std::invalid_argument);
  EXPECT_THROW(Shard(grid, "1-2"), std::invalid_argument);
}

TEST(Sweep, BadParamsThrowWithTheKey) {
  try {
    SweepGrid(TrackerConfig{}, {ParseSweepParam("weights.nope=1")});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("weights.nope"));
  }
  EXPECT_THROW(SweepGrid(TrackerConfig{}, {ParseSweepParam("alpha=2")}),
               std::invalid_argument);  // out of range
  EXPECT_THROW(SweepGrid(TrackerConfig{}, {ParseSweepParam("iterations=ten")}),
               std::invalid_argument);
  EXPECT_THROW(ParseSweepParam("alpha"), std::invalid_argument);
  EXPECT_THROW(ParseSweepParam("alpha=1,,2"), std::invalid_argument);
}

TEST(ConfigFile, RoundTripAndErrorsNameFileAndKey) {
  TrackerConfig c;
  c.objective.term("col").weight = 0.25;
  c.optimizer.iterations = 7;
  TrackerConfig back;
  ApplyConfigJson(ConfigToJson(c), back, "test");
  EXPECT_DOUBLE_EQ(back.objective.term("col").weight, 0.25);
  EXPECT_EQ(back.optimizer.iterations, 7);

  const auto file = std::filesystem::temp_directory_path() / "ht_config_test.json";
  std::ofstream(file) << R"({"weights": {"colx": 1.0}})";
  try {
    ReadTrackerConfig(file);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr(file.string()));
    EXPECT_THAT(e.what(), HasSubstr("weights.colx"));
  }
  std::ofstream(file) << R"({"alpha": 3})";
  EXPECT_THROW(ReadTrackerConfig(file), std::runtime_error);
  std::ofstream(file) << R"({"iterations": 2.5})";  // wrong type
  EXPECT_THROW(ReadTrackerConfig(file), std::runtime_error);
  std::ofstream(file) << "{ not json";
  EXPECT_THROW(ReadTrackerConfig(file), std::runtime_error);
  std::filesystem::remove(file);
}

// Runs ReadTrackerConfig on `text` and returns the message of what it throws.
std::string ConfigErrorOf(const std::string& text) {
  const auto file = std::filesystem::temp_directory_path() / "ht_config_error_test.json";
  std::ofstream(file) << text;
  try {
    ReadTrackerConfig(file);
  } catch (const std::runtime_error& e) {
    std::filesystem::remove(file);
    return e.what();
  }
  std::filesystem::remove(file);
  ADD_FAILURE() << "no error for " << text;
  return "";
}

TEST(ConfigFile, OutOfRangeValuesNameFileKeyAndValue) {
  const std::string file =
      (std::filesystem::temp_directory_path() / "ht_config_error_test.json").string();
  EXPECT_THAT(ConfigErrorOf(R"({"alpha": 3})"),
              HasSubstr(file + ": config key alpha = 3: must be in [0, 1]"));
  // An integer that does not fit an int is not wrapped round into the valid range.
  EXPECT_THAT(ConfigErrorOf(R"({"iterations": 4294967306})"),
              HasSubstr(file + ": config key iterations = 4294967306: out of range"));
  EXPECT_THAT(ConfigErrorOf(R"({"iterations": -4294967286})"),
              HasSubstr("config key iterations = -4294967286: out of range"));
  // A number too large for a double is a JSON error naming the file.
  EXPECT_THAT(ConfigErrorOf(R"({"weights": {"col": 1e400}})"),
              HasSubstr(file + ": not valid JSON"));
  EXPECT_THAT(ConfigErrorOf(R"({"terms": {"dan": 1}})"),
              HasSubstr(file + ": config key terms.dan has the wrong type: 1"));
  EXPECT_THAT(ConfigErrorOf("[1, 2]"), HasSubstr(file + ": a config must be a JSON object"));
}

TEST(ConfigFile, NonFiniteValueFromCodeIsRejected) {
  TrackerConfig c;
  try {
    ApplyConfigJson({{"smoothness", {{"translation_per_mm", INFINITY}}}}, c, "code");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("code: config key smoothness.translation_per_mm"));
    EXPECT_THAT(e.what(), HasSubstr("not a finite number"));
  }
}

// merge lists the shards' points in the grid's order (sweep's grid.txt), not by name:
// "iterations=10" sorts before "iterations=5" by name.
// The combined table from two configurations' summaries: the mean over sequences, the
// share of frames under 25 mm over all frames, and the share of frames that tried recovery
// ("-" when a summary does not give it).
TEST(CombinedTable, MeanShareUnder25AndRecoveryTried) {
  const auto root = std::filesystem::temp_directory_path() / "handtrack_combined_table";
  std::filesystem::remove_all(root);
  const std::string seqs =
      R"("sequences": {"a": {"mean_error_mm": 10, "pct_below_mm": {"25": 100}, "valid_frames": 30},)"
      R"( "b": {"mean_error_mm": 20, "pct_below_mm": {"25": 50}, "valid_frames": 10}})";
  std::filesystem::create_directories(root / "with");
  std::ofstream(root / "with" / "summary.json")
      << "{" << seqs
      << R"(, "overall": {"mean_error_mm": 15, "frame_ms_recovery_tried": {"frames": 10},)"
      << R"( "frame_ms_no_recovery_attempt": {"frames": 30}}})";
  std::filesystem::create_directories(root / "without");
  std::ofstream(root / "without" / "summary.json")
      << "{" << seqs << R"(, "overall": {"mean_error_mm": 15}})";
  WriteCombinedTable({root / "with", root / "without"}, root, "table", "T");
  std::ifstream in(root / "table.md");
  const std::string md((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_THAT(md, HasSubstr("| with | 15.00 | 87.5% | 25.0% | 10.0 / 100% | 20.0 / 50% |\n"));
  EXPECT_THAT(md, HasSubstr("| without | 15.00 | 87.5% | - |"));
  std::filesystem::remove_all(root);
}

// Of a two-hand set both hands count (the plain keys of a two-hand summary are its right
// hand's): each cell the mean of the hands' errors and the share over both hands' frames.
TEST(CombinedTable, TwoHandsCountBothHands) {
  const auto root = std::filesystem::temp_directory_path() / "handtrack_combined_table_two";
  std::filesystem::remove_all(root);
  std::filesystem::create_directories(root / "two");
  std::ofstream(root / "two" / "summary.json")
      << R"({"sequences": {"a": {"mean_error_mm": 10, "pct_below_mm": {"25": 100},)"
      << R"( "valid_frames": 30, "hands": {)"
      << R"("right": {"mean_error_mm": 10, "pct_below_mm": {"25": 100}, "valid_frames": 30},)"
      << R"( "left": {"mean_error_mm": 30, "pct_below_mm": {"25": 50}, "valid_frames": 10}}}},)"
      << R"( "overall": {"mean_error_mm": 10, "hands": {"right": {"mean_error_mm": 10},)"
      << R"( "left": {"mean_error_mm": 30}}}})";
  WriteCombinedTable({root / "two"}, root, "table", "T");
  std::ifstream in(root / "table.md");
  const std::string md((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_THAT(md, HasSubstr("| two | 20.00 | 87.5% | - | 20.0 / 88% |\n"));
  std::filesystem::remove_all(root);
}

TEST(Merge, ShardsInTheGridsOrder) {
  const auto root = std::filesystem::temp_directory_path() / "handtrack_merge_order";
  std::filesystem::remove_all(root);
  const std::vector<std::string> grid = {"iterations=5", "iterations=10", "iterations=20"};
  std::vector<std::filesystem::path> shards = {root / "a", root / "b"};
  for (size_t i = 0; i < grid.size(); ++i) {
    const auto dir = shards[i % 2] / grid[i];
    std::filesystem::create_directories(dir);
    std::ofstream(dir / "summary.json") << "{}";
  }
  for (const auto& s : shards)
    std::ofstream(s / "grid.txt") << "iterations=5\niterations=10\niterations=20\n";
  std::filesystem::create_directories(shards[1] / "extra");
  std::ofstream(shards[1] / "extra" / "summary.json") << "{}";
  std::vector<std::string> names;
  for (const auto& d : InGridOrder(FindConfigDirs(shards), shards))
    names.push_back(d.filename().string());
  EXPECT_EQ(names,
            (std::vector<std::string>{"iterations=5", "iterations=10", "iterations=20", "extra"}));
  std::filesystem::remove(shards[0] / "grid.txt"), std::filesystem::remove(shards[1] / "grid.txt");
  names.clear();
  for (const auto& d : InGridOrder(FindConfigDirs(shards), shards))
    names.push_back(d.filename().string());
  EXPECT_EQ(names.front(), "extra");  // by name without a grid.txt
  std::filesystem::remove_all(root);
}

}  // namespace
}  // namespace handtrack::eval
