// The exception of every reader and writer in datasets/: bad input or a failed file
// operation, with a message naming the file, the frame (or line) and the problem.
#pragma once

#include <stdexcept>

namespace handtrack::datasets {

struct DataError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace handtrack::datasets
