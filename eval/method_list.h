// The rows of `handtrack eval`: the tracker configs, then every registered method.
//
// Adding a method of your own: write eval/my_method.{h,cc} returning a Method (see
// method.h; eval/baseline.cc is a complete example), and add one line to
// RegisteredMethods() in method_list.cc.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "eval/method.h"
#include "tracker/tracker_config.h"

namespace handtrack::eval {

// A registered method, made for a run from the primary tracker config (e.g. for its
// depth range, so that every method sees the same hand).
using MethodFactory = std::function<Method(const TrackerConfig& primary)>;

// The methods after the tracker rows, in report order.
const std::vector<MethodFactory>& RegisteredMethods();

// "tracker" (primary), one row per further config file named after the file's stem
// (config_files[0] is the primary's own file: only its description is read), then the
// registered methods. Each tracker row's description is its file's; a primary without
// one that holds every default is described as the project's default tracker.
std::vector<Method> EvalMethods(const TrackerConfig& primary,
                                const std::vector<std::string>& config_files);

}  // namespace handtrack::eval
