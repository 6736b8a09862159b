// Family contoured_rim: enclosure halves whose parting line is not planar. Every other
// family has a flat rim at one height; real handheld / remote / mouse half-shells have a
// rim that slopes or curves along the part, a split line that jumps in height (taller at
// one end) and lids whose rim dips round a cable exit.
//
// Construction (real OCCT modelling, labels from the construction only):
//  - a drafted, filleted box shell (box_shell.h) is made taller than the part, with its
//    flat rim above every point of the parting surface; variant 3 has a domed outer
//    bottom instead, as the top half of a mouse or a remote has: the drafted, rounded
//    box in common with a large sphere, minus the cavity built the same way from the
//    skin offset by the thickness (sides moved in by t / cos(draft), radii and the
//    sphere's radius less t), since OCCT does not hollow the domed blank;
//  - ribs and bosses are fused inside, each with its top below the rim over its own
//    footprint (they reach to different heights as the rim does);
//  - the rim tool, the solid above the parting surface z = RimZ(x, y), is cut away:
//      kSloped    a plane tilted about the X or Y axis (a prism of the profile);
//      kStepped   two horizontal levels joined by a riser across the part (vertical or
//                 slanted like a mould shut-off), the high level at one end;
//      kCylinder  a cylinder with its axis along Y: the rim curves up towards both ends
//                 (concave up) or arches over the middle (concave down);
//      kSaddle    a B-spline surface z = base + a (x/hx)^2 - b (y/hy)^2;
//    optionally a cable dip: a cylinder along a ±Y wall's normal scoops a round notch
//    down from the rim;
//  - optional rim fillets on the rim's outer and inner edges (OCCT may refuse them on a
//    stepped or scooped rim: then they are left out, deterministically).
//
// Labels (what the mould does). The parting surface of the mould follows the rim: the
// core shapes the inner skin, the cavity the outer skin, and where the two halves shut
// off against each other across the wall they shape the rim faces. So every face the
// rim tool leaves on the part crosses the wall from the inner skin to the outer one and
// is TRANSITION (paper 3: "a face that directly connects to inner and outer wall faces
// simultaneously"), whether it is horizontal or not: the sloped, curved and B-spline rim
// faces, both levels of a stepped rim and its riser faces (each a wall thickness wide,
// like rim_details' notch sides), and the surface of a cable dip. Rim fillets are
// TRANSITION (4.2.4). Every cross section of the rim is one face (plus fillets), so the
// transition type is SIMPLE (3 (1), Fig. 2a): a jump in height along the rim is no step
// of the cross section (3 (2)) and no open step (4.2.1: G_ut is empty, no rim face lies
// above the highest rim level). Drafted walls OUTER_WALL / INNER_WALL, the bottom
// OUTER_BOTTOM / INNER_BOTTOM (also when domed), wall/bottom fillets by BlendRoles (outer:
// {OUTER_WALL, OUTER_BOTTOM}, inner: INNER_BOTTOM), ribs and bosses and their foot
// fillets INNER_PROTRUSION (inner_features.h). Part types: SIMPLE, NON_CONCAVE,
// NON_CONCAVE.
//
// Limits the plan keeps (so the part stays a moldable thin shell the paper covers): wall
// draft in [3°, 5°] (>= the paper's ε = 3°, 4.1.1); every rim face tilts at most
// kMaxRimTiltDeg from +Z (it faces up, 4.1.1 Region I, well clear of 90° + ε); the rim
// stays above 40 % of the tall box's height and at least 2 mm below its flat top
// everywhere (so the cut removes that top entirely); rib and boss tops stay
// kFeatureClearance below the rim over their footprint (a rib's: over its whole length).
//
// Variants (mod 4): 0 sloped rim + cable dip + ribs; 1 stepped rim + bosses (taller
// under the high level); 2 cylindrical rim (concave up or down) + ribs and bosses with
// foot fillets; 3 domed bottom + saddle (B-spline) rim + bosses. Rim fillets by chance.
#ifndef SHELLSEG_TESTS_GEN_FAMILIES_CONTOURED_RIM_H_
#define SHELLSEG_TESTS_GEN_FAMILIES_CONTOURED_RIM_H_

#include <cstdint>
#include <optional>
#include <vector>

#include "absl/status/statusor.h"
#include "tests/gen/box_shell.h"
#include "tests/gen/inner_features.h"
#include "tests/gen/labeled_shape.h"

namespace shellseg::gen {

inline constexpr double kMaxRimTiltDeg = 15;
inline constexpr double kFeatureClearance = 3;  // mm below the rim

enum class RimCut { kSloped, kStepped, kCylinder, kSaddle };
const char* RimCutName(RimCut c);  // "sloped", "stepped", "cylinder", "saddle"

// A round cable dip scooped down from the rim through a ±Y wall.
struct CableDip {
  int wall_sign = 1;  // +Y or -Y wall
  double x = 0;       // centre along the wall
  double radius = 5;
  double depth = 4;   // below the rim at x
};

struct ContouredRimPlan {
  BoxShellParams box;      // the tall shell: box.height is above the whole rim
  RimCut cut = RimCut::kSloped;
  double base_z = 30;      // rim height at the part's centre (kStepped: the low level)
  // kSloped: z = base_z + tan(slope) * (along_x ? x : y).
  double slope_rad = 0.1;
  bool slope_along_x = true;
  // kStepped: high level base_z + step_rise where step_sign * x < step_sign * step_x
  // (minus the riser), the riser slanted by step_slant_rad from vertical.
  double step_x = 0;
  int step_sign = 1;
  double step_rise = 6;
  double step_slant_rad = 0;
  // kCylinder: axis along Y; concave up: z = base_z + R - sqrt(R^2 - x^2), concave down:
  // z = base_z - R + sqrt(R^2 - x^2).
  double cylinder_radius = 300;
  bool concave_up = true;
  // kSaddle: z = base_z + saddle_a (x/hx)^2 - saddle_b (y/hy)^2, hx, hy the half extents.
  double saddle_a = 3, saddle_b = 2;
  // Domed outer bottom: the blank in common with a sphere of this radius whose lowest
  // point is at z = 0 (0 = flat bottom).
  double dome_radius = 0;
  std::optional<CableDip> dip;
  std::vector<RibSpec> ribs;
  std::vector<BossSpec> bosses;
  double foot_fillet = 0;
  double rim_outer_fillet = 0, rim_inner_fillet = 0;

  // Height of the parting surface at (x, y).
  double RimZ(double x, double y) const;
  // Lowest RimZ over the axis-aligned rectangle [x0, x1] x [y0, y1] (sampled finely
  // enough for the smooth surfaces and exact for the step).
  double MinRimZ(double x0, double x1, double y0, double y1) const;
  // Largest tilt of the parting surface from horizontal over the part, degrees.
  double MaxTiltDeg() const;
  // Half extents of the outer skin at the top of the tall box (the part lies inside).
  double OuterHalfX() const;
  double OuterHalfY() const;
  // z of the outer bottom at (x, y) (0 when flat).
  double BottomZ(double x, double y) const;
};

ContouredRimPlan PlanContouredRim(int variant, uint32_t seed);

// The labeled part of `plan` before FinishPart.
absl::StatusOr<LabeledShape> MakeContouredRimShell(const ContouredRimPlan& plan);

// Origins of the rim tool's faces (every rim face's origin starts with kRimOrigin).
inline constexpr char kRimOrigin[] = "rim";
inline constexpr char kRimRiserOrigin[] = "rim step riser";
inline constexpr char kCableDipOrigin[] = "rim cable dip";

}  // namespace shellseg::gen

#endif  // SHELLSEG_TESTS_GEN_FAMILIES_CONTOURED_RIM_H_
