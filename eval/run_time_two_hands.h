// `handtrack time-two-hands`: the frame time of the two-hand tracker against each hand
// alone, measured in one process. Two evaluations run minutes apart on a shared machine
// differ by more than the effect (the same single-hand code gave a median of 1.13 ms in one
// run of `make eval-two-hands-dev` and 1.56 ms in the next), so the ratio two hands / one
// hand is timed here frame by frame: for each sequence S of the two-hand set, frame k of S
// (the two-hand tracker), of S_right and of S_left (the single-hand tracker on each hand
// alone, synthtwohands_alone), one after the other, in an order that rotates with k, so that
// whatever slows the machine slows all three alike. Beside it, what two single-hand trackers
// (one per hand) take: the median over frames of the right alone plus the left alone, and
// how often each setup tried recovery, for what the two-hand tracker adds to that.
#pragma once

#include <string>

namespace handtrack::eval {

struct TimeTwoHandsOptions {
  std::string two_hands_dir;  // e.g. data/synthtwohands
  std::string alone_dir;      // its hands alone: <seq>_right, <seq>_left
  std::string two_hands_config_file;
  std::string right_config_file, left_config_file;  // the single-hand tracker on each side
  std::string sequences;  // comma-separated two-hand sequences; empty = all
  int max_frames = -1;
  std::string out_file;  // JSON: per sequence and overall medians, the ratio
  std::string source_dir;
};

// A line per sequence on stderr, the overall medians and ratio on stdout; returns 0.
// Throws datasets::DataError for a missing alone sequence or one whose frame count differs.
int RunTimeTwoHandsCommand(const TimeTwoHandsOptions& options);

}  // namespace handtrack::eval
