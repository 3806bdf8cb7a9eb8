// `handtrack regress`: the short accuracy regression. The tracker on the first frames of
// every sequence, checked against (or, with update, written to) the reference file
// (regression.h).
#pragma once

#include <string>

namespace handtrack::eval {

struct RegressCommandOptions {
  std::string data_dir;
  std::string reference_file;  // e.g. results/synthdexter/regression.json
  int frames = 150;            // first N frames of each sequence
  bool update = false;         // write the reference instead of checking
  std::string source_dir;      // source tree, for the git revision
};

// The comparison on stdout, failures on stderr; returns 0 when passed (or updated), 1
// when not. Throws std::runtime_error for a reference that cannot be read or written.
int RunRegressCommand(const RegressCommandOptions& options);

}  // namespace handtrack::eval
