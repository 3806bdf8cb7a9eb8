// Whole files in, checked files out: the file access that the label, camera and depth
// readers and writers share, and every result file of eval/. Every function throws
// DataError naming the file.
//
// Files are written atomically: into a temporary file beside the target,
// <file>.tmp.<pid>, then renamed over it (a rename within a folder is atomic). A reader,
// or a run started again after a kill, sees the old file or the whole new one, never a
// part. There is no fsync: a kill cannot leave a part of a file, a power cut before the
// system has written its cache can. One writer per file at a time.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "datasets/data_error.h"

namespace handtrack::datasets {

// The bytes of a file; DataError naming it when it is missing, not a regular file or
// cannot be read.
std::string ReadWholeFile(const std::filesystem::path& file);

// Writes `bytes` to `file`, atomically. When anything fails, `file` keeps what it held
// before (or stays absent) and no temporary file is left.
void WriteFileAtomically(const std::filesystem::path& file, std::string_view bytes);

// The same for writers that open the file themselves (libpng, giflib): they write to
// temp_path(), close it, and Commit() renames it to the file. Destroyed uncommitted (an
// error, an exception), it removes the temporary file.
class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path file);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  const std::filesystem::path& temp_path() const { return temp_; }
  void Commit();

 private:
  std::filesystem::path file_, temp_;
  bool committed_ = false;
};

// Creates `dir` and its parents (nothing when it exists); DataError "<dir>: cannot create
// the folder: <why>" when that fails.
void CreateFolder(const std::filesystem::path& dir);

// Removes the temporary files that a killed writer left directly in `dir`
// (<name>.tmp.<pid> of a process that no longer runs); returns how many.
int RemoveStaleTemporaryFiles(const std::filesystem::path& dir);

}  // namespace handtrack::datasets
