// The rows of `handtrack eval` (eval/method_list.h), the committed configs of `make eval`
// (eval/configs/) and the command line's comma lists (datasets/comma_list.h): what
// main.cc no longer holds, so that it is tested here.
#include "eval/method_list.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include "datasets/comma_list.h"
#include "eval/config_io.h"
#include "test_files.h"

namespace handtrack::eval {
namespace {

using ::testing::HasSubstr;

TEST(MethodList, TrackerFirstThenExtraConfigsThenRegisteredMethods) {
  const testing_files::TempFolder dir("method_list_test");
  const auto primary = dir.Write("primary.json", "{}");
  const auto extra =
      dir.Write("fewer_iterations.json", R"({"description": "three iterations", "iterations": 3})");
  const auto methods = EvalMethods(TrackerConfig{}, {primary.string(), extra.string()});
  ASSERT_EQ(methods.size(), 2 + RegisteredMethods().size());
  EXPECT_EQ(methods[0].name, "tracker");
  EXPECT_EQ(methods[1].name, "fewer_iterations");
  EXPECT_EQ(methods[1].config["iterations"], 3);
  EXPECT_EQ(methods.back().name, "baseline");
  // Each row says what it is: the defaults, the file's description, the baseline's own.
  EXPECT_THAT(methods[0].description, HasSubstr("the project's default tracker"));
  EXPECT_EQ(methods[1].description, "three iterations");
  EXPECT_FALSE(methods.back().description.empty());
}

TEST(MethodList, APrimaryThatIsNotTheDefaultsIsNotCalledThem) {
  const testing_files::TempFolder dir("method_list_test");
  const auto primary = dir.Write("primary.json", R"({"iterations": 3})");
  const auto methods = EvalMethods(ReadTrackerConfig(primary), {primary.string()});
  EXPECT_EQ(methods[0].name, "tracker");
  EXPECT_EQ(methods[0].description, "");
}

TEST(MethodList, ADescriptionMustBeAString) {
  const testing_files::TempFolder dir("method_list_test");
  const auto file = dir.Write("bad.json", R"({"description": 3})");
  EXPECT_THROW(ReadTrackerConfig(file), std::runtime_error);
}

TEST(MethodList, NoConfigFilesIsTheTrackerAndTheBaseline) {
  const auto methods = EvalMethods(TrackerConfig{}, {});
  ASSERT_EQ(methods.size(), 2u);
  EXPECT_EQ(methods[0].name, "tracker");
  EXPECT_EQ(methods[1].name, "baseline");
}

// The committed configs of `make eval` (eval/configs/).
const std::filesystem::path kConfigDir = std::filesystem::path(HT_SOURCE_DIR) / "eval" / "configs";

// "a.b" -> the JSON pointer /a/b
nlohmann::json::json_pointer Pointer(std::string key) {
  for (char& c : key) c = c == '.' ? '/' : c;
  return nlohmann::json::json_pointer("/" + key);
}

std::vector<std::string> Backticked(const std::string& text) {
  std::vector<std::string> out;
  const std::regex code("`([^`]+)`");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), code); it != std::sregex_iterator();
       ++it)
    out.push_back((*it)[1]);
  return out;
}

TEST(CommittedConfigs, DefaultIsEveryDefault) {
  EXPECT_EQ(ConfigToJson(ReadTrackerConfig(kConfigDir / "default.json")),
            ConfigToJson(TrackerConfig{}));
}

TEST(CommittedConfigs, PaperIsTheMethodAsPublished) {
  const TrackerConfig c = ReadTrackerConfig(kConfigDir / "paper.json");
  EXPECT_FALSE(c.objective.sim_model_self_term);  // the literal E_sim
  EXPECT_FALSE(c.objective.sim_clamp);
  EXPECT_TRUE(c.objective.term("sim").on && c.objective.term("col").on &&
              c.objective.term("dan").on && c.objective.term("lim").on &&
              c.objective.term("smo").on);
  EXPECT_FALSE(c.optimizer.per_parameter_steps);  // one adaptive step length
  EXPECT_FALSE(c.optimizer.carry_steps);
  EXPECT_EQ(c.optimizer.iterations, 10);
  EXPECT_TRUE(c.user_fit.enabled);
  EXPECT_TRUE(c.user_fit.compare_by_energy);
  EXPECT_FALSE(c.recovery.enabled);
  EXPECT_FALSE(c.optimizer.wrong_start);
}

// eval/configs/README.md's table of paper.json says what the file sets: every key of the
// table has the value the table gives, every key of the file is in the table, and every
// key of the tracker is in the table or named as one that does not act in this config
// (so a new setting must be decided for the paper's row).
TEST(CommittedConfigs, PaperTableOfTheReadmeIsWhatPaperJsonSets) {
  std::ifstream readme_file(kConfigDir / "README.md");
  ASSERT_TRUE(readme_file) << "eval/configs/README.md";
  const std::string readme((std::istreambuf_iterator<char>(readme_file)), {});
  const size_t begin = readme.find("\n## paper.json");
  ASSERT_NE(begin, std::string::npos) << "README.md has no '## paper.json' section";
  const std::string section = readme.substr(begin, readme.find("\n## ", begin + 1) - begin);

  std::map<std::string, nlohmann::json> table;
  std::set<std::string> inert;
  std::istringstream lines(section);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("Keys that do not act", 0) == 0) {
      for (const std::string& k : Backticked(line)) inert.insert(k);
      continue;
    }
    if (line.rfind("| `", 0) != 0) continue;
    std::vector<std::string> cells;
    for (size_t start = 1, bar; (bar = line.find('|', start)) != std::string::npos; start = bar + 1)
      cells.push_back(line.substr(start, bar - start));
    ASSERT_GE(cells.size(), 4u) << line;
    const std::vector<std::string> keys = Backticked(cells[0]), values = Backticked(cells[2]);
    ASSERT_TRUE(values.size() == keys.size() || values.size() == 1) << line;
    for (size_t i = 0; i < keys.size(); ++i)
      table[keys[i]] = nlohmann::json::parse(values[values.size() == 1 ? 0 : i]);
  }
  ASSERT_FALSE(table.empty());

  std::ifstream paper_file(kConfigDir / "paper.json");
  const nlohmann::json file = nlohmann::json::parse(paper_file);
  TrackerConfig paper = ReadTrackerConfig(kConfigDir / "paper.json");
  const nlohmann::json config = ConfigToJson(paper);
  std::set<std::string> keys;
  ForEachConfigField(paper, [&](std::string_view key, ConfigValue) { keys.emplace(key); });
  for (const auto& [key, value] : table) {
    ASSERT_TRUE(keys.count(key)) << "the table's " << key << " is no config key";
    EXPECT_EQ(config.at(Pointer(key)), value)
        << key << ": the table says " << value.dump() << ", paper.json " << config.at(Pointer(key));
    EXPECT_TRUE(file.contains(Pointer(key))) << key << " is in the table, not in paper.json";
  }
  for (const std::string& key : keys) {
    EXPECT_TRUE(table.count(key) || !file.contains(Pointer(key)))
        << "paper.json sets " << key << ", the table lacks it";
    EXPECT_TRUE(table.count(key) || inert.count(key))
        << "config key " << key << " is neither in eval/configs/README.md's table of paper.json "
        << "nor among its keys that do not act there: decide the paper's value";
    EXPECT_FALSE(table.count(key) && inert.count(key)) << key;
  }
}

TEST(CommittedConfigs, MakeEvalRowsAreNamedAndDescribed) {
  std::vector<std::string> files;
  for (const char* f : {"default.json", "paper.json", "no_recovery.json", "wrong_start.json"})
    files.push_back((kConfigDir / f).string());
  const auto methods = EvalMethods(ReadTrackerConfig(files[0]), files);
  std::vector<std::string> names;
  for (const Method& m : methods) {
    names.push_back(m.name);
    EXPECT_FALSE(m.description.empty()) << m.name;
  }
  EXPECT_EQ(names, (std::vector<std::string>{"tracker", "paper", "no_recovery", "wrong_start",
                                             "baseline"}));
  EXPECT_THAT(methods[1].description, HasSubstr("as published"));
}

TEST(CommaList, DropsEmptyItems) {
  using datasets::SplitCommaList;
  EXPECT_TRUE(SplitCommaList("").empty());
  EXPECT_TRUE(SplitCommaList(",,").empty());
  EXPECT_EQ(SplitCommaList("a"), std::vector<std::string>({"a"}));
  EXPECT_EQ(SplitCommaList("a,,b,"), std::vector<std::string>({"a", "b"}));
}

}  // namespace
}  // namespace handtrack::eval
