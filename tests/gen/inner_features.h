// Features fused to the inside of a box shell (box_shell.h): ribs and bosses with blind
// holes (paper 3: "the remaining faces belong to protrusion faces"; 4.3.4 (1): a blind
// hole in a boss is part of the boss's group). Every face of a feature is
// INNER_PROTRUSION; fillets at its foot become INNER_PROTRUSION by BlendRoles (4.3).
//
// A feature is clipped to the shell's mid-surface solid before it is fused, so its foot
// and its ends are buried half-way in the wall: no face of it is left coplanar with a
// skin face, and nothing pokes through the outer skin.
#ifndef SHELLSEG_TESTS_GEN_INNER_FEATURES_H_
#define SHELLSEG_TESTS_GEN_INNER_FEATURES_H_

#include <vector>

#include <TopoDS_Shape.hxx>

#include "absl/status/statusor.h"
#include "tests/gen/box_shell.h"
#include "tests/gen/labeled_shape.h"

namespace shellseg::gen {

// A solid offset by `offset` (negative = inwards), as a solid.
absl::StatusOr<TopoDS_Shape> OffsetSolid(const TopoDS_Shape& solid, double offset);

// The blank of `p` (with its outer fillets) offset inwards by half the thickness.
absl::StatusOr<TopoDS_Shape> MakeMidSolid(const BoxShellParams& p);

// A straight rib across the whole cavity, wall to wall.
struct RibSpec {
  bool along_x = true;  // true: runs along X at y = offset; false: along Y at x = offset
  double offset = 0;
  double width = 1.2;
  double top_z = 20;    // height of the rib's top face
};
absl::StatusOr<LabeledShape> MakeRib(const BoxShellParams& p, const TopoDS_Shape& mid_solid,
                                     const RibSpec& rib);

// A cylindrical boss standing on the inner bottom, with an optional blind hole.
struct BossSpec {
  double x = 0, y = 0;
  double radius = 4;
  double top_z = 15;
  double hole_radius = 0;  // 0 = no hole
  double hole_depth = 0;   // from the top; the hole's floor stays above the inner bottom
};
absl::StatusOr<LabeledShape> MakeBoss(const BoxShellParams& p, const TopoDS_Shape& mid_solid,
                                      const BossSpec& boss);

// Fuses every feature into `shell`, then (radius > 0) fillets the feet of the features:
// every edge between an INNER_PROTRUSION face and an INNER_BOTTOM or INNER_WALL face.
// OCCT cannot always blend rib feet where ribs cross other fillets; then only the boss
// feet are filleted, and if that fails too, none (deterministic for the same input).
// `filleted_feet` (optional) receives how many foot edges were filleted.
// `disjoint_features` (bosses clear of everything else) are fused in one boolean.
absl::StatusOr<LabeledShape> AddInnerFeatures(const LabeledShape& shell,
                                              const std::vector<LabeledShape>& features,
                                              double foot_fillet, int* filleted_feet = nullptr,
                                              const std::vector<LabeledShape>& disjoint_features = {});

// Random rib grid and bosses for a box shell: `ribs_x` ribs along X, `ribs_y` along Y
// (spread over the cavity), `bosses` bosses placed clear of the ribs and walls. Bosses
// that find no free spot are left out.
struct InnerLayout {
  std::vector<RibSpec> ribs;
  std::vector<BossSpec> bosses;
};
InnerLayout RandomInnerLayout(const BoxShellParams& p, int ribs_x, int ribs_y, int bosses,
                              Rng& rng);

}  // namespace shellseg::gen

#endif  // SHELLSEG_TESTS_GEN_INNER_FEATURES_H_
