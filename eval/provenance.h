// What produced a result: the code's git revision and a hash of the dataset's files.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace handtrack::eval {

// `git describe --always` of the source tree, with "-dirty" when a tracked file outside
// results/ differs from the commit; "unknown" outside a checkout.
std::string GitRevision(const std::filesystem::path& source_dir);

// FNV-1a 64, over 8-byte words ("fnv1a64w:..."), of the relative path and bytes of the
// data files under `dir` (everything inside its sub-folders, and camera.json), in sorted
// order: the same data gives the same hash wherever it is stored. With top_level_files,
// the files directly in `dir` too (a plain folder of depth frames, datasets/depth_sequence.h).
std::string DatasetHash(const std::filesystem::path& dir, bool top_level_files = false);

// The same hash over the given files (paths relative to `dir`, hashed in sorted order).
std::string FilesHash(const std::filesystem::path& dir,
                      std::vector<std::filesystem::path> relative_files);

// FilesHash of the running program's bytes (/proc/self/exe); "unknown" when it cannot be
// read. Two runs with the same hash ran the same code, which a git revision does not
// promise ("-dirty" does not say which edits).
std::string ProgramHash();

// What a dataset says of itself: its synth_info.json (the synthetic sets write one, with
// "role": "development" or "test", the subjects and the motion); an empty object when it
// has none. DataError-free: a file that is not JSON is reported as {"error": ...}.
nlohmann::json DatasetInfo(const std::filesystem::path& dir);

}  // namespace handtrack::eval
