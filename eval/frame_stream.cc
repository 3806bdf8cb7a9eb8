#include "eval/frame_stream.h"

#include <utility>

namespace handtrack::eval {

FrameStream::FrameStream(datasets::Sequence seq, size_t max_ahead)
    : seq_(std::move(seq)), max_ahead_(max_ahead) {}

FrameStream::Decoded FrameStream::Decode(size_t f) const {
  Decoded d;
  try {
    d.image = datasets::ReadSequenceFrame(seq_, f);
  } catch (...) {
    d.error = std::current_exception();
  }
  return d;
}

DepthImage FrameStream::Next() {
  std::unique_lock lock(mutex_);
  const size_t f = next_++;
  Decoded d;
  if (f < claimed_) {  // a helper has it
    decoded_.wait(lock, [&] { return ready_.count(f) > 0; });
    d = std::move(ready_.at(f));
    ready_.erase(f);
  } else {
    claimed_ = f + 1;
    lock.unlock();
    d = Decode(f);
  }
  if (d.error) std::rethrow_exception(d.error);
  return std::move(*d.image);
}

bool FrameStream::DecodeAhead() {
  std::unique_lock lock(mutex_);
  if (claimed_ >= size() || claimed_ - next_ >= max_ahead_) return false;
  const size_t f = claimed_++;
  lock.unlock();
  Decoded d = Decode(f);
  lock.lock();
  ready_.emplace(f, std::move(d));
  decoded_.notify_all();
  return true;
}

}  // namespace handtrack::eval
