// The vocabulary of the recognizer: face types, sides and part-level types
// (paper section 3, Figs. 1-3).
#ifndef SHELLSEG_CORE_FACE_TYPE_H_
#define SHELLSEG_CORE_FACE_TYPE_H_

#include <string_view>

namespace shellseg {

enum class FaceType {
  kTransition,        // inner face joining inner and outer shell (Fig. 1a, Fig. 2), at the
                      // rim or lining an opening above l_max (core/transition.h)
  kInnerWall,         // upper layer of the inner side wall
  kInnerStepWall,     // lower layers of a multi-layer inner wall (Fig. 1b)
  kInnerBottom,       // bottom of the inner region
  kInnerProtrusion,   // ribs, bosses, tubes... on the inside
  kOuterWall,
  kOuterBottom,
  kFlange,            // between outer wall and transition faces (Fig. 1c)
  kOuterProtrusion,
  kThroughHole,       // faces of a through hole (neither inner nor outer)
};
inline constexpr int kFaceTypeCount = 10;

enum class Side { kInner, kOuter, kThroughHole };

// Paper section 3, Fig. 2.
enum class TransitionType { kSimple, kStep, kOpenStep, kExtrudedRidge, kDepressedRidge };

// Paper section 3, Fig. 3 (shared by the outer bottom type and the outer wall type).
enum class ConcavityType { kNonConcave, kConcave };

inline Side SideOf(FaceType t) {
  switch (t) {
    case FaceType::kTransition:
    case FaceType::kInnerWall:
    case FaceType::kInnerStepWall:
    case FaceType::kInnerBottom:
    case FaceType::kInnerProtrusion:
      return Side::kInner;
    case FaceType::kThroughHole:
      return Side::kThroughHole;
    default:
      return Side::kOuter;
  }
}

// Upper-case names used in labels, JSON and tables (match the proto enum suffixes).
std::string_view FaceTypeName(FaceType t);
std::string_view SideName(Side s);
std::string_view TransitionTypeName(TransitionType t);
std::string_view ConcavityTypeName(ConcavityType t);
// Parses a FaceTypeName; returns false if unknown.
bool ParseFaceType(std::string_view name, FaceType* out);
bool ParseTransitionType(std::string_view name, TransitionType* out);
bool ParseConcavityType(std::string_view name, ConcavityType* out);

}  // namespace shellseg

#endif  // SHELLSEG_CORE_FACE_TYPE_H_
