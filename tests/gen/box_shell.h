// The drafted, filleted open box shell that several families start from (open_box,
// ribs_bosses, through_holes, large; GEN-B's rims may use it too).
//
// Geometry: outer skin of a box centred on the Z axis, outer bottom at z = 0 (faces -Z),
// opening at z = height (faces +Z), side walls drafted outwards going up so the part
// releases along +Z (paper 4.3.1: walls are "tilted slightly"). Labels: side skin
// OUTER_WALL, bottom skin OUTER_BOTTOM, their inner offsets INNER_WALL / INNER_BOTTOM,
// the rim of the opening TRANSITION (simple transition, Fig. 2a), fillets per BlendRoles.
#ifndef SHELLSEG_TESTS_GEN_BOX_SHELL_H_
#define SHELLSEG_TESTS_GEN_BOX_SHELL_H_

#include <algorithm>

#include "absl/status/statusor.h"
#include "tests/gen/labeled_shape.h"

namespace shellseg::gen {

struct BoxShellParams {
  double length = 120;          // X extent of the outer bottom, mm
  double width = 80;            // Y extent of the outer bottom, mm
  double height = 40;           // Z extent, mm
  double draft_deg = 2;         // side wall draft, degrees
  double thickness = 2;         // wall thickness, mm
  double vertical_fillet = 6;   // outer radius of the 4 vertical corner edges (0 = sharp)
  double bottom_fillet = 4;     // outer radius of the 4 bottom edges (0 = sharp)
  // true: fillet the solid blank, then shell (inner fillets are offsets of the outer
  // ones, radius - thickness). false: shell the sharp-cornered blank, then fillet inner
  // and outer edges separately (inner radii below).
  bool fillet_before_shell = true;
  double inner_vertical_fillet = 3;  // used when !fillet_before_shell (0 = sharp)
  double inner_bottom_fillet = 2;    // used when !fillet_before_shell (0 = sharp)
  double rim_outer_fillet = 0;  // fillet on the rim's outer edge loop (0 = none)
  double rim_inner_fillet = 0;  // fillet on the rim's inner edge loop (0 = none)
};

// Random parameters in the ranges of gen_common.md (draft 1-5 deg, thickness 1-3 mm),
// with fillet radii kept compatible with the thickness and size.
BoxShellParams RandomBoxShellParams(Rng& rng);

// The solid blank: drafted box with the outer fillets, the top cap labeled TRANSITION
// ("opening cap", it becomes the rim when shelled).
absl::StatusOr<LabeledShape> MakeBoxBlank(const BoxShellParams& p);

// The shell (blank hollowed through its top cap) with all fillets of `p`.
absl::StatusOr<LabeledShape> MakeBoxShell(const BoxShellParams& p);

// Hollows any blank whose opening cap accepts TRANSITION (InnerTwinRole, SimpleRimRole).
absl::StatusOr<LabeledShape> ShellThroughCap(const LabeledShape& blank, double thickness);

// Fillets the rim's outer edge loop (rim / OUTER_WALL edges) and inner edge loop (rim /
// INNER_WALL edges); 0 skips a loop. Paper 4.2.4: these fillets are TRANSITION.
absl::StatusOr<LabeledShape> FilletRim(const LabeledShape& shell, double outer_radius,
                                       double inner_radius);

// z of the inner bottom face of the shell built from `p`.
inline double InnerBottomZ(const BoxShellParams& p) { return p.thickness; }

// Radii of the shell's inner edge loops: the offsets of the outer ones, or the radii the
// shell was filleted with.
inline double InnerVerticalRadius(const BoxShellParams& p) {
  return p.fillet_before_shell ? std::max(0.0, p.vertical_fillet - p.thickness)
                               : p.inner_vertical_fillet;
}
inline double InnerBottomRadius(const BoxShellParams& p) {
  return p.fillet_before_shell ? std::max(0.0, p.bottom_fillet - p.thickness)
                               : p.inner_bottom_fillet;
}

// Faces of the rim of a box shell: the rim face plus 4 straight fillets and one arc per
// rounded vertical corner on each filleted side (the rim fillet chains follow its loops).
inline int RimTransitionFaceCount(const BoxShellParams& p) {
  const bool inner_corners =
      p.fillet_before_shell ? p.vertical_fillet > 0 : p.inner_vertical_fillet > 0;
  int n = 1;
  if (p.rim_outer_fillet > 0) n += p.vertical_fillet > 0 ? 8 : 4;
  if (p.rim_inner_fillet > 0) n += inner_corners ? 8 : 4;
  return n;
}

}  // namespace shellseg::gen

#endif  // SHELLSEG_TESTS_GEN_BOX_SHELL_H_
