// The prediction format: what another tracker writes for `handtrack score` to read, and
// what `handtrack eval --write-predictions` writes for its own methods.
//
//   <pred>/<sequence>.txt   one line per frame, from frame 0: whitespace-separated numbers,
//                           the 3D joints of one hand, x y z of joint 1, of joint 2, ...
//                           (mm, camera frame)
//   <pred>/right/<sequence>.txt, <pred>/left/<sequence>.txt: the same, of a hand with a
//                           side, or of two hands (the folders: eval/score.h)
//
// Every line has the same number of joints. Blank lines are allowed only at the end of
// the file. The reader throws DataError naming the file, the line (1-based), the frame
// (0-based) and the problem: a token that is not a number, a number that is not finite, a
// count of numbers that is not a multiple of 3, fewer joints than the caller needs, or a
// line with another count of joints than the first.
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "datasets/data_error.h"

namespace handtrack::datasets {

using JointsFrame = std::vector<Eigen::Vector3d>;  // one frame's joints, mm

// `min_joints`: the fewest joints a line may have (the largest joint index the caller
// reads, 1-based). `source_name` names the text in messages.
std::vector<JointsFrame> ParsePredictionText(std::string_view text, const std::string& source_name,
                                             int min_joints);
std::vector<JointsFrame> ReadPredictionText(const std::filesystem::path& file, int min_joints);

// Writes each number in its shortest form that reads back to the same double, so that a
// score of the written file equals the score of the numbers in memory. Throws DataError
// naming the file and frame for a non-finite coordinate or frames of unequal joint counts.
void WritePredictionText(const std::filesystem::path& file, const std::vector<JointsFrame>& frames);

}  // namespace handtrack::datasets
