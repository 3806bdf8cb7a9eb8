// The report's table of failure triggers: per method that says which of its triggers
// fired on a frame (MethodFrame::alarms), the share of all frames on which each fired.
#pragma once

#include <string>
#include <vector>

#include "eval/evaluation.h"

namespace handtrack::eval {

// A "## Failure triggers" section with a row per method that names any; empty when none does.
std::string AlarmsMarkdown(const std::vector<MethodRun>& methods);

}  // namespace handtrack::eval
