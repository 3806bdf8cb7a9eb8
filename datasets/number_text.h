// Numbers in the text files that the readers parse (labels, predictions): one place that
// decides what a number looks like, locale-independent.
#pragma once

#include <optional>
#include <string_view>

namespace handtrack::datasets {

// The whole of `text` as a double; nullopt when anything is left over or it is empty.
// std::from_chars is locale-independent and accepts "3.2001e+007", "nan" and "inf" (the
// caller decides about those); a leading '+' is skipped (but not "+-1").
std::optional<double> ParseDouble(std::string_view text);

}  // namespace handtrack::datasets
