// The random plan of each GEN-A family: what a variant is made of, drawn from the
// family's Rng. Builders turn a plan into a part; tests read the same plan to know what
// to expect (e.g. how many TRANSITION faces, how many protrusion groups).
#ifndef SHELLSEG_TESTS_GEN_PLANS_H_
#define SHELLSEG_TESTS_GEN_PLANS_H_

#include <cstdint>
#include <optional>
#include <vector>

#include <gp_Dir.hxx>
#include <gp_Pnt.hxx>

#include "tests/gen/box_shell.h"
#include "tests/gen/inner_features.h"

namespace shellseg::gen {

BoxShellParams PlanOpenBox(int variant, uint32_t seed);

struct RibsBossesPlan {
  BoxShellParams box;
  InnerLayout layout;
  double foot_fillet = 0;  // fillet radius at the feet of ribs and bosses (0 = none)
};
RibsBossesPlan PlanRibsBosses(int variant, uint32_t seed);

// An opening through the shell (paper 3: holes, incl. "holes that lie across multiple
// faces"). Every face the tool leaves in the part is THROUGH_HOLE.
struct HoleSpec {
  enum class Kind {
    kBottomRound,   // round hole in the flat inner/outer bottom
    kBottomSlot,    // stadium slot in the bottom
    kWallRound,     // round hole in a flat side wall
    kWallWindow,    // rectangular window in a side wall
    kEdgeRound,     // round hole through the wall/bottom edge and its fillets
    kCornerRound,   // round hole through a vertical corner and its fillets
  };
  Kind kind = Kind::kBottomRound;
  gp_Pnt center;     // a point on the axis inside the wall
  gp_Dir axis;       // through the wall, pointing outwards
  double radius = 2;           // round: radius; slot: end radius
  double length = 0;           // slot: centre distance of the ends; window: width
  double height = 0;           // window: height (along Z)
  double reach = 10;           // the tool spans center -/+ reach along the axis
  double clearance = 5;        // radius of the region the hole occupies (placement)
  // THROUGH_HOLE faces the tool leaves: 1 for a round hole, 4 for a slot or a window.
  int ExpectedFaces() const { return kind == Kind::kBottomSlot || kind == Kind::kWallWindow ? 4 : 1; }
  // Whether the opening crosses several shell faces (edge and corner holes).
  bool AcrossFaces() const { return kind == Kind::kEdgeRound || kind == Kind::kCornerRound; }
};
struct ThroughHolesPlan {
  BoxShellParams box;
  std::vector<HoleSpec> holes;
};
ThroughHolesPlan PlanThroughHoles(int variant, uint32_t seed);

// A multi-layer inner wall (paper Fig. 1b): the upper layer is INNER_WALL; below each
// ledge the inner side is an INNER_STEP_WALL layer. Each ledge is a ring of material
// added inside the shell's lower part, so the outer skin stays a plain drafted box.
struct StepLedge {
  double z = 10;          // height of the ledge (its upward face)
  double inset = 2;       // distance from the inner wall to the layer below, at the ledge
  double corner_radius = 1;  // vertical corner radius of the layer below
};
struct StepWallPlan {
  BoxShellParams box;
  std::vector<StepLedge> ledges;  // top to bottom: z and inset grow downwards / inwards
  double concave_fillet = 0;  // ledge / wall above, lowest layer / bottom (0 = sharp)
  double convex_fillet = 0;   // ledge / its own layer below (0 = sharp)
};
StepWallPlan PlanStepWall(int variant, uint32_t seed);

// Curved shells (gen_common "curved"): a revolved cup (conical drafted wall, toroidal
// bottom fillet) with radial ribs meeting at a central boss, or an obround tub (a stadium
// outline swept up with drafted planar and cylindrical sides) with cross ribs.
struct CurvedPlan {
  enum class Kind { kCup, kObround };
  Kind kind = Kind::kCup;
  double radius = 40;        // cup: bottom radius; obround: radius of the round ends
  double straight = 0;       // obround: length of the straight sides
  double height = 40;
  double draft_deg = 2;
  double thickness = 2;
  double bottom_fillet = 4;  // outer radius of the bottom edge loop
  double rim_outer_fillet = 0, rim_inner_fillet = 0;
  std::vector<RibSpec> ribs;     // cup: diametral ribs through the centre (rotated, see
                                 // rib_angles_deg); obround: cross ribs along Y
  std::vector<double> rib_angles_deg;  // cup only, one per rib
  std::optional<BossSpec> boss;        // cup only: the central boss
  double foot_fillet = 0;
  // Box parameters with the same overall size and thickness (feature helpers use them
  // for extents and checks).
  BoxShellParams Extents() const;
};
CurvedPlan PlanCurved(int variant, uint32_t seed);

// A large part for benchmarks (500-1000 faces): a big box shell with a dense rib grid,
// bosses with blind holes in the cells and round through holes in the bottom cells.
struct LargePlan {
  BoxShellParams box;
  InnerLayout layout;
  // kBottomRound only, clear of ribs and bosses. A part below 500 faces gets more
  // holes of the same kind at build time (see BuildLarge).
  std::vector<HoleSpec> holes;
  double foot_fillet = 0;
};
LargePlan PlanLarge(int variant, uint32_t seed);

}  // namespace shellseg::gen

#endif  // SHELLSEG_TESTS_GEN_PLANS_H_
