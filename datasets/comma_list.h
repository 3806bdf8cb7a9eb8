// Comma-separated names on the command line ("a,b,c"), e.g. a subset of sequences.
#pragma once

#include <string>
#include <vector>

namespace handtrack::datasets {

// "a,,b" -> {"a", "b"}: empty items are dropped, so "" is the empty list (= all).
std::vector<std::string> SplitCommaList(const std::string& text);

}  // namespace handtrack::datasets
