// Family chamfered: housings modelled with chamfers where the other families have rounds
// (industrial enclosures, instrument cases, DIN-rail boxes: a chamfer is cheaper to
// machine into the mold than a round). A chamfer is a plane (a cone on a round edge),
// not a blend: no fillet test marks it, so it must take its type from the faces it
// joins, as the paper does for fillets (4.3 intro), by the reading below.
//  - the outer skin: a drafted box (1-5 deg), its vertical corners chamfered (variants
//    0, 2; by chance on 3) or rounded (1; 3 by chance), its bottom edges chamfered all
//    round (through the corner chamfers or rounds). Sides and corner chamfers
//    OUTER_WALL (vertical faces in a wall group); bottom OUTER_BOTTOM; the bottom
//    chamfer {OUTER_WALL, OUTER_BOTTOM}, as the outer bottom blend it replaces
//    (labeled_shape.h BlendRoles: the paper leaves that face ambiguous, 4.4.1);
//  - hollowed through the top with BRepOffsetAPI_MakeThickSolid (join by intersection):
//    the inner skin is the offset of the outer one, so every chamfer has a (narrower)
//    planar inner twin. Inner sides and inner corner chamfers INNER_WALL (4.3.1 (1):
//    they meet the rim by convex edges); the inner bottom chamfer INNER_BOTTOM (reading:
//    every edge of its outer loop is concave, 4.3.2 (1)(b), and 4.3.1 (2) cannot reach it
//    from the walls, whose edge to it is concave; it stands where the inner bottom
//    blend would, which 4.3 intro gives to the bottom);
//  - the rim's inner edge chamfered by chance: TRANSITION (as rim fillets, 4.2.4; the
//    corpus' DMX box, families_rim_details);
//  - ribs from wall to wall, lower than the rim, both top edges chamfered, and by chance
//    chamfered roots (a 45 deg "weld" at the floor and the walls): every face
//    INNER_PROTRUSION (4.3.1 (3): the ray along -n_f from a rib side meets the rib's
//    other side; 4.3.4 (1): the chamfers are edge-connected to the rib; 4.3 intro:
//    protrusion first);
//  - round screw bosses with a chamfered top edge and a countersunk (chamfered) blind
//    hole, and square standoffs with chamfered vertical edges and top: INNER_PROTRUSION
//    (4.3.4; the blind hole and its countersink in the boss's group, 4.3.4 (1)); root
//    chamfers as for ribs;
//  - through the bottom: round and square holes (perimeter below l_max,
//    Params::hole_max_perimeter_mm) with the outer or the inner edge chamfered:
//    THROUGH_HOLE (paper 3, holes: the chamfer is part of the opening, as the button
//    holes of families_handheld.h).
// Few, separate features: NON_CONCAVE wall (3, Fig. 3b) and bottom (4.4.2); flat rim:
// SIMPLE transition.
//
// Variants (mod 4): 0 chamfered corners, two ribs, round bosses, round holes with outer
// chamfers; 1 rounded corners, a rib with root chamfers, square standoffs, square holes
// with inner chamfers, rim chamfer; 2 chamfered corners, a large bottom chamfer (up to
// 2.5 t), round bosses and square standoffs with root chamfers, both kinds of hole;
// 3 corners, ribs, bosses, holes and the rim chamfer by chance.
#ifndef SHELLSEG_TESTS_GEN_FAMILIES_CHAMFERED_H_
#define SHELLSEG_TESTS_GEN_FAMILIES_CHAMFERED_H_

#include <cstdint>
#include <string>
#include <vector>

#include "tests/gen/shell_blocks.h"

namespace shellseg::gen {

// A rib across the cavity at x (normal along X), `thickness` wide, top at top_z, both top
// edges chamfered by top_chamfer.
struct ChamferedRib {
  double x = 0, thickness = 1.6, top_z = 12, top_chamfer = 0.4;
};

// A boss on the floor at (x, y): round (radius) or a square standoff (half side
// `radius`, vertical edges chamfered by edge_chamfer), top at top_z, its top edges
// chamfered by top_chamfer; round ones have a blind hole (hole_radius, hole_depth) with a
// countersink chamfer hole_chamfer.
struct ChamferedBoss {
  bool square = false;
  double x = 0, y = 0, radius = 3.5, top_z = 12, top_chamfer = 0.5, edge_chamfer = 0.8;
  double hole_radius = 1.2, hole_depth = 5, hole_chamfer = 0.4;
};

// A hole through the flat bottom at (x, y): round (radius) or square (half side
// `radius`), its outer (outer_chamfer) or inner edge chamfered by `chamfer`.
struct ChamferedHole {
  bool square = false;
  double x = 0, y = 0, radius = 2.5, chamfer = 0.5;
  bool outer_chamfer = true;
  double Perimeter() const;
};

struct ChamferedPlan {
  shell_blocks::ShellDims dims;  // dims.bottom_radius unused (chamfers below)
  bool chamfer_corners = true;   // else dims.plan.corner_radius rounds them
  double corner_chamfer = 4;     // distance, outer skin
  double bottom_chamfer = 3;     // distance, outer skin
  double rim_chamfer = 0;        // rim's inner edge (0 = none)
  double root_chamfer = 0;       // rib and boss roots (0 = none)
  std::vector<ChamferedRib> ribs;
  std::vector<ChamferedBoss> bosses;
  std::vector<ChamferedHole> holes;
  // Half extents of the flat inner bottom (inside the inner bottom chamfer) at z = t.
  double FlatHalfX() const;
  double FlatHalfY() const;
  // One group per rib and per boss (they are apart).
  int ExpectedGroups() const { return static_cast<int>(ribs.size() + bosses.size()); }
};
ChamferedPlan PlanChamfered(int variant, uint32_t seed);

// Origins (the name every face of a feature starts with).
inline constexpr char kOuterCornerChamfer[] = "outer corner chamfer";
inline constexpr char kOuterBottomChamfer[] = "outer bottom chamfer";
inline constexpr char kRimChamfer[] = "rim chamfer";
std::string ChamferedRibName(int index);   // "chamfered rib 0"
std::string ChamferedBossName(int index);  // "chamfered boss 0" (round or square)
std::string ChamferedHoleName(int index);  // "chamfered hole 0"

}  // namespace shellseg::gen

#endif  // SHELLSEG_TESTS_GEN_FAMILIES_CHAMFERED_H_
