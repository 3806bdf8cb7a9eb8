// The reports' table of failure triggers: per method (or per sequence) that says which of
// its triggers fired on a frame (MethodFrame::alarms), the share of the frames on which
// each fired.
#pragma once

#include <string>
#include <vector>

#include "eval/evaluation.h"

namespace handtrack::eval {

// A "## Failure triggers" section with a row per method that names any; empty when none does.
std::string AlarmsMarkdown(const std::vector<MethodRun>& methods);

// The same with a row per sequence of one method (handtrack track's report).
std::string SequenceAlarmsMarkdown(const MethodRun& method);

}  // namespace handtrack::eval
