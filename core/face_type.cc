#include "core/face_type.h"

#include <array>

namespace shellseg {
namespace {

constexpr std::array<std::string_view, kFaceTypeCount> kFaceTypeNames = {
    "TRANSITION",  "INNER_WALL",   "INNER_STEP_WALL", "INNER_BOTTOM",     "INNER_PROTRUSION",
    "OUTER_WALL",  "OUTER_BOTTOM", "FLANGE",          "OUTER_PROTRUSION", "THROUGH_HOLE"};
constexpr std::array<std::string_view, 5> kTransitionNames = {
    "SIMPLE", "STEP", "OPEN_STEP", "EXTRUDED_RIDGE", "DEPRESSED_RIDGE"};
constexpr std::array<std::string_view, 2> kConcavityNames = {"NON_CONCAVE", "CONCAVE"};

template <typename Enum, size_t N>
bool ParseName(const std::array<std::string_view, N>& names, std::string_view name, Enum* out) {
  for (size_t i = 0; i < N; ++i) {
    if (names[i] == name) {
      *out = static_cast<Enum>(i);
      return true;
    }
  }
  return false;
}

}  // namespace

std::string_view FaceTypeName(FaceType t) { return kFaceTypeNames[static_cast<int>(t)]; }
std::string_view SideName(Side s) {
  switch (s) {
    case Side::kInner: return "INNER";
    case Side::kOuter: return "OUTER";
    case Side::kThroughHole: return "THROUGH_HOLE";
  }
  return "?";
}
std::string_view TransitionTypeName(TransitionType t) {
  return kTransitionNames[static_cast<int>(t)];
}
std::string_view ConcavityTypeName(ConcavityType t) {
  return kConcavityNames[static_cast<int>(t)];
}
bool ParseFaceType(std::string_view name, FaceType* out) {
  return ParseName(kFaceTypeNames, name, out);
}
bool ParseTransitionType(std::string_view name, TransitionType* out) {
  return ParseName(kTransitionNames, name, out);
}
bool ParseConcavityType(std::string_view name, ConcavityType* out) {
  return ParseName(kConcavityNames, name, out);
}

}  // namespace shellseg
