#include "eval/method_list.h"

#include <filesystem>

#include "eval/baseline.h"
#include "eval/config_io.h"
#include "eval/tracker_method.h"

namespace handtrack::eval {

const std::vector<MethodFactory>& RegisteredMethods() {
  // One line per method; the registration point of `handtrack eval`.
  static const std::vector<MethodFactory> methods = {
      [](const TrackerConfig& c) {
        return RestPoseBaseline(c.preprocess.near_mm, c.preprocess.far_mm);
      },
  };
  return methods;
}

std::vector<Method> EvalMethods(const TrackerConfig& primary,
                                const std::vector<std::string>& config_files) {
  std::vector<Method> methods = {TrackerMethod(primary)};
  if (!config_files.empty())
    methods[0].description = ReadTrackerConfigFile(config_files[0]).description;
  if (methods[0].description.empty() && methods[0].config == ConfigToJson(TrackerConfig{}))
    methods[0].description =
        "the project's default tracker: every default of tracker/tracker_config.h";
  for (size_t i = 1; i < config_files.size(); ++i) {
    const TrackerConfigFile file = ReadTrackerConfigFile(config_files[i]);
    methods.push_back(
        TrackerMethod(file.config, std::filesystem::path(config_files[i]).stem().string()));
    methods.back().description = file.description;
  }
  for (const MethodFactory& make : RegisteredMethods()) methods.push_back(make(primary));
  return methods;
}

}  // namespace handtrack::eval
