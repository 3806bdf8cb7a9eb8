// Atomic writes (datasets/file_io.h): the whole file or the old one, never a temporary
// file left behind, and the temporary files of a killed writer cleaned up; folders made
// with an error that names them.
#include "datasets/file_io.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <set>
#include <string>
#include <vector>

#include "test_files.h"

namespace handtrack::datasets {
namespace {

namespace fs = std::filesystem;
using testing::HasSubstr;
using testing_files::DataErrorOf;
using testing_files::ReadText;

std::set<std::string> Names(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.insert(e.path().filename().string());
  return names;
}

TEST(AtomicWrite, WritesAndReplacesWithoutATemporaryFileLeft) {
  const testing_files::TempFolder folder("file_io_test");
  const fs::path file = folder.path() / "summary.json";
  WriteFileAtomically(file, "first\n");
  EXPECT_EQ(ReadText(file), "first\n");
  WriteFileAtomically(file, std::string(100000, 'x'));
  EXPECT_EQ(ReadText(file), std::string(100000, 'x'));
  EXPECT_EQ(Names(folder.path()), std::set<std::string>{"summary.json"});
}

TEST(AtomicWrite, AFailedWriteKeepsTheOldFile) {
  const testing_files::TempFolder folder("file_io_test");
  const fs::path file = folder.path() / "report.md";
  WriteFileAtomically(file, "old");
  {
    // A writer that stops midway (an exception, an error of libpng or giflib).
    AtomicFile atomic(file);
    std::ofstream(atomic.temp_path()) << "half of the n";
    EXPECT_EQ(ReadText(file), "old");  // nobody sees the new bytes before Commit
  }
  EXPECT_EQ(ReadText(file), "old");
  EXPECT_EQ(Names(folder.path()), std::set<std::string>{"report.md"});

  // The target cannot be replaced: a folder of that name.
  const fs::path taken = folder.path() / "taken";
  fs::create_directories(taken / "inside");
  EXPECT_THAT(DataErrorOf([&] { WriteFileAtomically(taken, "bytes"); }),
              HasSubstr(taken.string() + ": cannot replace it with taken.tmp."));
  EXPECT_TRUE(fs::is_directory(taken / "inside"));
  EXPECT_EQ(Names(folder.path()), (std::set<std::string>{"report.md", "taken"}));

  EXPECT_THAT(DataErrorOf([&] { WriteFileAtomically(folder.path() / "no" / "x.json", "{}"); }),
              HasSubstr("x.json: cannot open for writing"));
}

TEST(CreateFolder, MakesParentsAndNamesTheFolderItCannotMake) {
  const testing_files::TempFolder folder("file_io_test");
  CreateFolder(folder.path() / "a" / "b");
  EXPECT_TRUE(fs::is_directory(folder.path() / "a" / "b"));
  CreateFolder(folder.path() / "a" / "b");  // already there: nothing to do
  const fs::path file = folder.path() / "file";
  WriteFileAtomically(file, "x");
  EXPECT_THAT(DataErrorOf([&] { CreateFolder(file / "sub"); }),
              HasSubstr((file / "sub").string() + ": cannot create the folder: "));
}

TEST(AtomicWrite, StaleTemporaryFilesOfDeadWritersAreRemoved) {
  const testing_files::TempFolder folder("file_io_test");
  const pid_t child = fork();
  if (child == 0) _exit(0);
  waitpid(child, nullptr, 0);  // a writer that is gone: its pid runs nothing now
  const std::string dead = std::to_string(child), alive = std::to_string(getpid());
  const std::vector<std::string> names = {"a.json.tmp." + dead,
                                          "b.csv.tmp." + alive,
                                          "c.json.tmp.1",
                                          "notes.tmp.txt",
                                          "d.json",
                                          "e.tmp."};
  for (const std::string& name : names) folder.Write(name, "x");
  EXPECT_EQ(RemoveStaleTemporaryFiles(folder.path()), 1);
  // This process's own, init's (pid 1 runs) and files that only look alike stay.
  EXPECT_EQ(Names(folder.path()), (std::set<std::string>{"b.csv.tmp." + alive, "c.json.tmp.1",
                                                         "notes.tmp.txt", "d.json", "e.tmp."}));
  EXPECT_EQ(RemoveStaleTemporaryFiles(folder.path() / "missing"), 0);
}

}  // namespace
}  // namespace handtrack::datasets
