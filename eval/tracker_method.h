// The tracker (tracker/tracker.h) as a method of the evaluation runner.
#pragma once

#include "eval/method.h"
#include "tracker/tracker_config.h"

namespace handtrack::eval {

Method TrackerMethod(const TrackerConfig& config, const std::string& name = "tracker");

}  // namespace handtrack::eval
