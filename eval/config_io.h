// Tracker config files (JSON). Keys are the dotted names of ForEachConfigField, nested
// as objects: {"weights": {"col": 1.0}, "iterations": 10}. Keys not given keep their
// defaults; an unknown key or a value out of range is an error naming the file and key.
// One more top-level key, "description" (a string), says in a line what the config is
// (the report's legend of its rows); it is not a tracker setting.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "tracker/tracker_config.h"

namespace handtrack::eval {

nlohmann::json ConfigToJson(const TrackerConfig& config);

// Applies the keys of `json` to `config` ("description" aside); `origin` names the source
// in error messages.
void ApplyConfigJson(const nlohmann::json& json, TrackerConfig& config, const std::string& origin);

struct TrackerConfigFile {
  TrackerConfig config;
  std::string description;  // empty when the file has none
};

// The file's keys applied to `base` (default: the defaults of tracker/tracker_config.h).
// Throws std::runtime_error naming the file on unreadable JSON, unknown keys or bad values.
TrackerConfigFile ReadTrackerConfigFile(const std::filesystem::path& file, TrackerConfig base = {});
// Its config alone.
TrackerConfig ReadTrackerConfig(const std::filesystem::path& file, TrackerConfig base = {});

// The commands' --config: an empty path is the defaults, else ReadTrackerConfig.
TrackerConfig ReadTrackerConfigOrDefault(const std::filesystem::path& file);

}  // namespace handtrack::eval
