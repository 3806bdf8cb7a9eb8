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
  for (size_t i = 1; i < config_files.size(); ++i) {
    methods.push_back(TrackerMethod(ReadTrackerConfig(config_files[i]),
                                    std::filesystem::path(config_files[i]).stem().string()));
  }
  for (const MethodFactory& make : RegisteredMethods()) methods.push_back(make(primary));
  return methods;
}

}  // namespace handtrack::eval
