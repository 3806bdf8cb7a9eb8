// The real-frames report: report.json (every number of every frame) and report.md (the
// same as tables), with the code's revision and the data's hash.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "eval/real_frames.h"

namespace handtrack::eval {

struct RealFramesRun {
  std::string git_revision;
  std::string data_dir;   // as given on the command line
  std::string data_hash;  // DatasetHash of the data folder
  nlohmann::json config;  // the base tracker config
  nlohmann::json sensor_overrides = nlohmann::json::object();  // sensor -> its tracker.json
  std::vector<RealFrameScore> frames;
  // The same frames with the base config alone (no tracker.json), when run: shows what
  // the per-sensor settings change.
  std::vector<RealFrameScore> base_config_frames;
};

nlohmann::json RealFramesJson(const RealFramesRun& run);
std::string RealFramesMarkdown(const RealFramesRun& run);

// Writes report.json and report.md into out_dir (created when missing).
void WriteRealFramesReport(const RealFramesRun& run, const std::filesystem::path& out_dir);

}  // namespace handtrack::eval
