#include "eval/config_io.h"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <stdexcept>

namespace handtrack::eval {
namespace {

void Flatten(const nlohmann::json& j, const std::string& prefix,
             std::vector<std::pair<std::string, nlohmann::json>>& out) {
  for (const auto& [key, value] : j.items()) {
    const std::string full = prefix.empty() ? key : prefix + "." + key;
    if (value.is_object()) {
      Flatten(value, full, out);
    } else {
      out.emplace_back(full, value);
    }
  }
}

constexpr const char* kDescriptionKey = "description";

nlohmann::json ReadJsonFile(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(fmt::format("{}: cannot open the config file", file.string()));
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {  // parse_error, or out_of_range for 1e400
    throw std::runtime_error(fmt::format("{}: not valid JSON: {}", file.string(), e.what()));
  }
}

}  // namespace

nlohmann::json ConfigToJson(const TrackerConfig& config) {
  TrackerConfig copy = config;
  nlohmann::json j = nlohmann::json::object();
  ForEachConfigField(copy, [&](std::string_view key, ConfigValue v) {
    nlohmann::json value = std::visit([](auto* p) { return nlohmann::json(*p); }, v);
    j[nlohmann::json::json_pointer("/" + [&] {
      std::string k(key);
      for (char& c : k) c = c == '.' ? '/' : c;
      return k;
    }())] = value;
  });
  return j;
}

void ApplyConfigJson(const nlohmann::json& json, TrackerConfig& config, const std::string& origin) {
  if (!json.is_object())
    throw std::runtime_error(fmt::format("{}: a config must be a JSON object", origin));
  nlohmann::json settings = json;
  if (settings.contains(kDescriptionKey)) {
    if (!settings[kDescriptionKey].is_string())
      throw std::runtime_error(fmt::format("{}: \"{}\" must be a string", origin, kDescriptionKey));
    settings.erase(kDescriptionKey);
  }
  std::vector<std::pair<std::string, nlohmann::json>> entries;
  Flatten(settings, "", entries);
  for (const auto& [key, value] : entries) {
    bool found = false;
    ForEachConfigField(config, [&](std::string_view k, ConfigValue v) {
      if (k != key) return;
      found = true;
      const bool ok = std::visit(
          [&](auto* p) {
            using T = std::remove_pointer_t<decltype(p)>;
            if constexpr (std::is_same_v<T, bool>) {
              if (!value.is_boolean()) return false;
            } else if constexpr (std::is_same_v<T, std::string>) {
              if (!value.is_string()) return false;
            } else if constexpr (std::is_same_v<T, int>) {
              if (!value.is_number_integer()) return false;
              // get<int>() would wrap: 4294967306 would become 10.
              const bool fits = value.is_number_unsigned()
                                    ? value.get<uint64_t>() <= std::numeric_limits<int>::max()
                                    : value.get<int64_t>() >= std::numeric_limits<int>::min() &&
                                          value.get<int64_t>() <= std::numeric_limits<int>::max();
              if (!fits) {
                throw std::runtime_error(
                    fmt::format("{}: config key {} = {}: out of range for an integer", origin, key,
                                value.dump()));
              }
            } else {
              if (!value.is_number()) return false;
              if (!std::isfinite(value.get<double>())) {
                throw std::runtime_error(fmt::format("{}: config key {} = {}: not a finite number",
                                                     origin, key, value.get<double>()));
              }
            }
            *p = value.get<T>();
            return true;
          },
          v);
      if (!ok)
        throw std::runtime_error(
            fmt::format("{}: config key {} has the wrong type: {}", origin, key, value.dump()));
    });
    if (!found) throw std::runtime_error(fmt::format("{}: unknown config key '{}'", origin, key));
  }
  if (auto e = config.Check()) throw std::runtime_error(fmt::format("{}: {}", origin, *e));
}

TrackerConfigFile ReadTrackerConfigFile(const std::filesystem::path& file, TrackerConfig base) {
  const nlohmann::json j = ReadJsonFile(file);
  ApplyConfigJson(j, base, file.string());
  return {base, j.value(kDescriptionKey, std::string())};
}

TrackerConfig ReadTrackerConfig(const std::filesystem::path& file, TrackerConfig base) {
  return ReadTrackerConfigFile(file, base).config;
}

TrackerConfig ReadTrackerConfigOrDefault(const std::filesystem::path& file) {
  return file.empty() ? TrackerConfig{} : ReadTrackerConfig(file);
}

}  // namespace handtrack::eval
