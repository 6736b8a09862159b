// Family freeform (gen_common "freeform"): a thin-shell tub whose skins are B-spline faces.
//
// Construction (no offset of B-spline faces, which OCCT 7.6 cannot do robustly on lofts):
//  - the outer solid is a loft (BRepOffsetAPI_ThruSections) through closed, drafted, wavy
//    sections, each split into `wall_segments` tangent-continuous B-spline edges, cut from
//    below by a gently domed B-spline surface (GeomAPI_PointsToBSplineSurface) that becomes
//    the outer bottom; its planar top cap becomes the rim;
//  - the cavity is an independent loft through the same sections offset inwards by the
//    thickness (and above the rim plane), cut from below by the dome's offset surface;
//  - shell = outer - cavity. Every face's role comes from the solid and the face it was
//    made from (outer loft side / cavity loft side / dome / cap), carried through the cut's
//    history: outer skin OUTER_WALL / OUTER_BOTTOM, cavity INNER_WALL / INNER_BOTTOM, rim
//    TRANSITION (simple transition, paper Fig. 2a); fillets by BlendRoles; ribs and bosses
//    INNER_PROTRUSION (inner_features.h); the hole through the domed bottom THROUGH_HOLE.
// Mold opening +Z: the walls widen going up (draft 1-5 deg, varying along the height).
#ifndef SHELLSEG_TESTS_GEN_FAMILIES_FREEFORM_H_
#define SHELLSEG_TESTS_GEN_FAMILIES_FREEFORM_H_

#include <cstdint>
#include <optional>
#include <vector>

#include "absl/status/statusor.h"
#include "tests/gen/inner_features.h"
#include "tests/gen/labeled_shape.h"

namespace shellseg::gen {

struct FreeformPlan {
  // Plan outline of the outer wall at z = 0, in polar form:
  //   r(θ) = (|cos θ / half_x|^n + |sin θ / half_y|^n)^(-1/n) + w(z) cos(k θ + wave_phase)
  // with n = squareness (2: ellipse, larger: rounder box), k = wave_lobes (0: no wave) and
  // w(z) varying linearly from wave_bottom (z = 0) to wave_top (z = height).
  double half_x = 50, half_y = 35;
  double squareness = 2.5;
  int wave_lobes = 0;
  double wave_bottom = 0, wave_top = 0;
  double wave_phase = 0;
  int wall_segments = 6;  // B-spline faces per wall skin (tangent-continuous)
  double height = 40;     // rim plane z
  // The wall is the outline offset outwards by s(z), with s'(0) = tan(draft_bottom) and
  // s'(height) = tan(draft_top) (quadratic s): the draft varies along the height.
  double draft_bottom_deg = 2, draft_top_deg = 3;
  double thickness = 2;
  // Outer bottom: z = dome_height * (u² + v² + dome_twist u v), u = x / half_x,
  // v = y / half_y (a convex paraboloid, lowest point z = 0 at the centre, facing -Z).
  double dome_height = 2;
  double dome_twist = 0;
  double bottom_fillet = 0;  // outer radius of the wall / bottom edge loop (0 = sharp)
  double rim_outer_fillet = 0, rim_inner_fillet = 0;
  std::vector<RibSpec> ribs;      // wall to wall
  std::vector<BossSpec> bosses;   // on the domed inner bottom
  double foot_fillet = 0;
  struct Hole {
    double x = 0, y = 0, radius = 2;
  };
  std::optional<Hole> hole;  // round hole through the domed bottom

  // Height of the outer bottom surface at (x, y).
  double DomeZ(double x, double y) const;
  // Box parameters with the part's overall size and thickness (feature helpers use them
  // for extents and checks).
  BoxShellParams Extents() const;
};

FreeformPlan PlanFreeform(int variant, uint32_t seed);

// The labeled shell of `plan` (before FinishPart). Fillets OCCT cannot build on the
// B-spline edges are left out, deterministically: bottom fillets (outer and inner
// together), then rim fillets, then feet (AddInnerFeatures' own fallback).
absl::StatusOr<LabeledShape> MakeFreeformShell(const FreeformPlan& plan);

}  // namespace shellseg::gen

#endif  // SHELLSEG_TESTS_GEN_FAMILIES_FREEFORM_H_
