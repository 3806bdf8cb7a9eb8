// The rows of `handtrack eval` (eval/method_list.h) and the command line's comma lists
// (datasets/comma_list.h): what main.cc no longer holds, so that it is tested here.
#include "eval/method_list.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "datasets/comma_list.h"

namespace handtrack::eval {
namespace {

TEST(MethodList, TrackerFirstThenExtraConfigsThenRegisteredMethods) {
  const auto dir = std::filesystem::temp_directory_path() / "method_list_test";
  std::filesystem::create_directories(dir);
  const auto extra = dir / "fewer_iterations.json";
  std::ofstream(extra) << R"({"iterations": 3})";
  // The primary's own file (first) is not read again: a path that does not exist is fine.
  const auto methods = EvalMethods(TrackerConfig{}, {"primary.json", extra.string()});
  ASSERT_EQ(methods.size(), 2 + RegisteredMethods().size());
  EXPECT_EQ(methods[0].name, "tracker");
  EXPECT_EQ(methods[1].name, "fewer_iterations");
  EXPECT_EQ(methods.back().name, "baseline");
  std::filesystem::remove_all(dir);
}

TEST(MethodList, NoConfigFilesIsTheTrackerAndTheBaseline) {
  const auto methods = EvalMethods(TrackerConfig{}, {});
  ASSERT_EQ(methods.size(), 2u);
  EXPECT_EQ(methods[0].name, "tracker");
  EXPECT_EQ(methods[1].name, "baseline");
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
