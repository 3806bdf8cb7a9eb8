// The depth frames of one sequence, decoded in order as the evaluation consumes them, so
// that a sequence never sits in memory whole (300 KB a frame).
//
// A thread that has no sequence of its own left may decode frames ahead (DecodeAhead):
// decoding is about 40% of an evaluation's time, so this keeps both cores busy while the
// last sequence runs. The frames are the same whoever decodes them, so the results do
// not depend on it.
#pragma once

#include <condition_variable>
#include <exception>
#include <map>
#include <mutex>
#include <optional>

#include "datasets/data_error.h"
#include "datasets/dexter_reader.h"

namespace handtrack::eval {

class FrameStream {
 public:
  explicit FrameStream(datasets::Sequence seq, size_t max_ahead = 8);

  const datasets::Sequence& sequence() const { return seq_; }
  size_t size() const { return seq_.depth_files.size(); }

  // The next frame, in order; decoded here unless a helper has decoded or is decoding it.
  // Throws what decoding it threw (datasets::DataError naming the frame and file).
  DepthImage Next();

  // Decodes the first frame nobody has claimed yet. False when none is left or max_ahead
  // decoded frames are waiting already.
  bool DecodeAhead();

 private:
  struct Decoded {
    std::optional<DepthImage> image;
    std::exception_ptr error;
  };
  Decoded Decode(size_t f) const;

  const datasets::Sequence seq_;
  const size_t max_ahead_;
  std::mutex mutex_;
  std::condition_variable decoded_;
  size_t next_ = 0;                  // the frame Next() returns next
  size_t claimed_ = 0;               // frames below this are decoded, being decoded, or consumed
  std::map<size_t, Decoded> ready_;  // decoded by a helper, not yet consumed
};

}  // namespace handtrack::eval
