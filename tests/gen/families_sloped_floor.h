// Family sloped_floor: wedge housings whose bottom is inclined to the parting plane (desk
// stands, keyboard and instrument housings, wall-mount boxes: the rim is flat, the floor
// falls towards one end or corner), with the inner features standing on the sloped floor
// along the mold's opening direction (+Z), as molded bosses and ribs must:
//  - the outer skin: a drafted (1-4 deg), corner-rounded block cut from below by a plane
//    inclined 3-8 deg (below the paper's theta_t = 10 deg: 4.3.2 allows a small
//    inclination) along X, Y or a diagonal, its bottom loop filleted. Sides OUTER_WALL,
//    the sloped bottom OUTER_BOTTOM (4.4.1 Region II: theta_f above 170 deg, no sideways
//    ray meets an inner face), the bottom blend {OUTER_WALL, OUTER_BOTTOM} (BlendRoles);
//  - hollowed through the top with BRepOffsetAPI_MakeThickSolid: inner sides INNER_WALL,
//    the sloped inner bottom INNER_BOTTOM (4.3.2 (1): concave outer loop, a small
//    inclination), the inner bottom blend INNER_BOTTOM (4.3 intro: bottom > wall); the rim
//    flat (simple transition), rounded inside by chance (TRANSITION, 4.2.4);
//  - vertical screw bosses standing on the sloped floor (their feet are ellipse-like
//    curves on the plane; a blind hole from the horizontal top), and ribs with horizontal
//    tops: across the slope (constant height over the floor) or along it (wall to wall
//    down the slope, taller at the low end): every face INNER_PROTRUSION (4.3.1 (3),
//    4.3.4; blind holes 4.3.4 (1)); root fillets by chance (4.3 intro: protrusion first).
//    Features are clipped to the shell's mid-surface solid (roots buried in the shell);
//  - round holes drilled along +Z through the sloped bottom (oblique to the face,
//    perimeter below l_max): THROUGH_HOLE (paper 3, holes).
// Few, separate features: NON_CONCAVE wall (3, Fig. 3b) and bottom (4.4.2).
//
// Variants (mod 4): 0 slope along X (3-6 deg), two ribs across it, four bosses, holes;
// 1 slope along X (5-8 deg), a rib down the slope, bosses, root fillets; 2 slope along
// Y, a rib across and one down the slope apart, bosses, holes, rim fillet; 3 a diagonal
// slope, bosses and holes, ribs, fillets by chance.
#ifndef SHELLSEG_TESTS_GEN_FAMILIES_SLOPED_FLOOR_H_
#define SHELLSEG_TESTS_GEN_FAMILIES_SLOPED_FLOOR_H_

#include <cstdint>
#include <string>
#include <vector>

#include "tests/gen/shell_blocks.h"

namespace shellseg::gen {

// A rib with a horizontal top at top_z: along_x (its length along X at y = offset) or
// along Y at x = offset, wall to wall.
struct SlopedRib {
  bool along_x = false;
  double offset = 0, thickness = 1.6, top_z = 20;
};
// A vertical round boss at (x, y) standing on the floor, top at top_z, a blind hole.
struct SlopedBoss {
  double x = 0, y = 0, radius = 3.5, top_z = 20, hole_radius = 1.2, hole_depth = 5;
};
// A round hole drilled along Z through the bottom at (x, y).
struct SlopedHole {
  double x = 0, y = 0, radius = 2;
};

struct SlopedFloorPlan {
  shell_blocks::ShellDims dims;  // height: the rim at z = height
  double slope_rad = 0.08;
  double dir_x = 1, dir_y = 0;   // unit plan direction the floor rises along
  double z0 = 5;                 // outer bottom's height at x = y = 0
  double rim_fillet = 0, root_fillet = 0;
  std::vector<SlopedRib> ribs;
  std::vector<SlopedBoss> bosses;
  std::vector<SlopedHole> holes;
  double OuterZ(double x, double y) const;  // outer bottom plane
  double InnerZ(double x, double y) const;  // inner bottom plane (t along its normal above)
  // Half extents of the inner bottom's plane region inside the inner bottom blend (at the
  // lowest floor point, where the drafted inner wall is innermost).
  double FlatHalfX() const;
  double FlatHalfY() const;
  int ExpectedGroups() const;  // ribs that cross count once
};
SlopedFloorPlan PlanSlopedFloor(int variant, uint32_t seed);

inline constexpr char kSlopedOuterBottom[] = "sloped outer bottom";
std::string SlopedRibName(int index);   // "sloped-floor rib 0"
std::string SlopedBossName(int index);  // "sloped-floor boss 0"
std::string SlopedHoleName(int index);  // "sloped-floor hole 0"

}  // namespace shellseg::gen

#endif  // SHELLSEG_TESTS_GEN_FAMILIES_SLOPED_FLOOR_H_
