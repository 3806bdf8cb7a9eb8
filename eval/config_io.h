// Tracker config files (JSON). Keys are the dotted names of ForEachConfigField, nested
// as objects: {"weights": {"col": 1.0}, "iterations": 10}. Keys not given keep their
// defaults; an unknown key or a value out of range is an error naming the file and key.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>

#include "tracker/tracker_config.h"

namespace handtrack::eval {

nlohmann::json ConfigToJson(const TrackerConfig& config);

// Applies the keys of `json` to `config`; `origin` names the source in error messages.
void ApplyConfigJson(const nlohmann::json& json, TrackerConfig& config, const std::string& origin);

// The file's keys applied to `base` (default: the paper's settings). Throws
// std::runtime_error naming the file on unreadable JSON, unknown keys or bad values.
TrackerConfig ReadTrackerConfig(const std::filesystem::path& file, TrackerConfig base = {});

// The commands' --config: an empty path is the paper's settings, else ReadTrackerConfig.
TrackerConfig ReadTrackerConfigOrDefault(const std::filesystem::path& file);

}  // namespace handtrack::eval
