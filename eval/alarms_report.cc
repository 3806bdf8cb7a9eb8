#include "eval/alarms_report.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <string_view>

#include "tracker/failure_detector.h"

namespace handtrack::eval {

namespace {

// Whether "+"-joined names hold `name`.
bool HasAlarm(std::string_view names, std::string_view name) {
  while (!names.empty()) {
    const size_t end = std::min(names.find('+'), names.size());
    if (names.substr(0, end) == name) return true;
    names.remove_prefix(std::min(end + 1, names.size()));
  }
  return false;
}

// A table row: `name`, then over `sequences`' frames how many there are, and the share
// of them on which any trigger and each trigger fired; empty when none fired.
std::string Row(const std::string& name, const std::vector<const SequenceRun*>& sequences) {
  int frames = 0, any = 0;
  std::array<int, kAlarmBits.size()> fired = {};  // the table's columns, in kAlarmBits' order
  for (const SequenceRun* s : sequences) {
    for (const MethodFrame& f : s->frames) {
      ++frames;
      if (f.alarms.empty()) continue;
      ++any;
      for (size_t k = 0; k < kAlarmBits.size(); ++k)
        fired[k] += HasAlarm(f.alarms, AlarmName(kAlarmBits[k]));
    }
  }
  if (any == 0) return "";
  const auto pct = [&](int n) { return fmt::format(" {:.1f}% |", 100.0 * n / frames); };
  std::string row = fmt::format("| {} | {} |", name, frames) + pct(any);
  for (const int n : fired) row += pct(n);
  return row + "\n";
}

std::string Table(const std::string& first_column, const std::string& rows) {
  if (rows.empty()) return "";
  std::string columns, rules;  // a column per trigger, in kAlarmBits' order (as Row's)
  for (const AlarmBit bit : kAlarmBits)
    columns += fmt::format(" {} |", AlarmName(bit)), rules += "---:|";
  return "## Failure triggers\n\nWhich of the failure detector's triggers "
         "(`tracker/failure_detector.h`) fired on the tracked pose, before any second look: the "
         "share of all frames (a frame can raise several; of two hands, either hand's; "
         "the per-frame CSV's `alarms` column has them per frame, `summary.json`'s "
         "`alarm_frames` per hand). min_iou: IoU below `recovery.min_iou`; col: E_col of the "
         "hand's own fingers above `recovery.max_col`; sim: E_sim below `recovery.sim_ratio` "
         "times its median; iou_drop: IoU `recovery.iou_drop` below its median.\n\n"
         "| " +
         first_column + " | frames | any |" + columns + "\n|---|---:|---:|" + rules + "\n" + rows +
         "\n";
}

}  // namespace

std::string AlarmsMarkdown(const std::vector<MethodRun>& methods) {
  std::string rows;
  for (const MethodRun& m : methods) {
    std::vector<const SequenceRun*> sequences;
    for (const SequenceRun& s : m.sequences) sequences.push_back(&s);
    rows += Row(m.name, sequences);
  }
  return Table("method", rows);
}

std::string SequenceAlarmsMarkdown(const MethodRun& method) {
  std::string rows;
  for (const SequenceRun& s : method.sequences) rows += Row(s.name, {&s});
  return Table("sequence", rows);
}

}  // namespace handtrack::eval
