// Which hand: the tracker's model comes in both chiralities (the left one is the mirror
// image of the right one in the hand frame's x; hand_skeleton.h), and datasets say which
// hand each label set belongs to (dexter_reader.h).
#pragma once

#include <optional>
#include <string_view>

namespace handtrack {

enum class HandSide { kRight, kLeft };

constexpr std::string_view HandSideName(HandSide side) {
  return side == HandSide::kLeft ? "left" : "right";
}

// "right" or "left"; nothing for anything else.
constexpr std::optional<HandSide> ParseHandSide(std::string_view name) {
  if (name == "right") return HandSide::kRight;
  if (name == "left") return HandSide::kLeft;
  return std::nullopt;
}

constexpr HandSide OtherSide(HandSide side) {
  return side == HandSide::kLeft ? HandSide::kRight : HandSide::kLeft;
}

}  // namespace handtrack
