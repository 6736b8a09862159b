// Family large_openings: through openings in a box shell (box_shell.h) whose perimeter
// exceeds l_max (Params::hole_max_perimeter_mm, 100 mm), as real enclosures have them and no other family
// does (through_holes keeps every opening below l_max):
//  - a trackball's ball hole in the bottom (diameter 35-60 mm), optionally with a collar
//    tube standing on the floor round it, coaxial with the hole;
//  - U-shaped flexure slots (1-2 mm wide, round slot ends) cut round a cantilever button
//    tongue in the bottom;
//  - a rectangular display window (rounded corners) in the bottom;
//  - a large window (rounded corners, e.g. 45 x 12 mm) in a long (±Y) side wall;
//  - inner-edge chamfers (45°, 0.5-1.5 mm) or fillets on ball holes and windows, sometimes
//    also an outer-edge one;
//  - small screw holes (perimeter < l_max) for contrast, and floor ribs that run from an X
//    wall towards an opening and stop short of it.
//
// Label convention (decided by the lead): the faces lining a through opening whose
// perimeter exceeds l_max, i.e. the faces spanning the shell's thickness between the outer
// and the inner skin round the opening, including an inner-edge chamfer or fillet and the
// slot-end rounds of a U slot, are TRANSITION: they join the inner and the outer skin at a
// free edge of the shell, as the rim faces do (paper 4.1.5 (c) keeps such a loop as "a
// large through hole", not a hole of section 3). An outer-edge chamfer or fillet of such
// an opening is {TRANSITION, OUTER_BOTTOM} ({TRANSITION, OUTER_WALL} for a wall window):
// it blends the transition into the outer skin, and the paper types neither reading. The
// floor round an opening stays INNER_BOTTOM (the tongue of a U slot too: it is part of
// the floor), the outer skin OUTER_BOTTOM / OUTER_WALL, the inner walls INNER_WALL. A
// collar tube's outer side, top and root fillet are INNER_PROTRUSION (a tube on the
// inside, paper 3); its bore runs from the outer skin through the floor up to the collar
// top as ONE face (tube and hole are coaxial and cut in one go) and lines the opening:
// TRANSITION. Small holes (perimeter < l_max) are THROUGH_HOLE as in through_holes, floor
// ribs INNER_PROTRUSION (one group each). Every opening, hole and rib stays clear of the
// walls' fillets and of the others by a few wall thicknesses, so no face is in doubt.
//
// Variants (mod 4): 0 ball hole without collar (inner edge chamfered or filleted, outer
// edge by chance) + 2-4 screw holes + ribs by chance; 1 ball hole with collar (root fillet
// by chance, outer edge by chance) + 1-2 U-slot buttons + at most one screw hole; 2 1-3
// U-slot buttons + a bottom window with an inner chamfer or fillet (outer edge by chance)
// + 0-2 screw holes + ribs by chance; 3 a window in a long side wall (sometimes one in
// each; edges by chance) + a bottom window (edges by chance) + 2-3 screw holes + ribs by
// chance.
#ifndef SHELLSEG_TESTS_GEN_FAMILIES_OPENINGS_H_
#define SHELLSEG_TESTS_GEN_FAMILIES_OPENINGS_H_

#include <cstdint>
#include <string>
#include <vector>

#include "tests/gen/box_shell.h"

namespace shellseg::gen {

// How an edge loop of an opening is finished.
struct EdgeFinish {
  enum class Kind { kNone, kChamfer, kFillet };
  Kind kind = Kind::kNone;
  double size = 0;  // chamfer distance or fillet radius, mm
  bool present() const { return kind != Kind::kNone; }
};

// Axis-aligned rectangle on the floor plan (x0 <= x1, y0 <= y1).
struct PlanRect {
  double x0 = 0, x1 = 0, y0 = 0, y1 = 0;
  bool Overlaps(const PlanRect& o, double margin) const {
    return x0 < o.x1 + margin && o.x0 < x1 + margin && y0 < o.y1 + margin && o.y0 < y1 + margin;
  }
};

struct LargeOpeningSpec {
  enum class Kind { kBallHole, kUSlot, kBottomWindow, kWallWindow };
  Kind kind = Kind::kBallHole;
  int index = 1;  // 1-based per kind, for the name
  // Bottom openings: centre on the floor plan (U slot: middle of the tongue's root line).
  // Wall window: x = centre along the wall, z = centre height, y unused.
  double x = 0, y = 0, z = 0;
  double radius = 0;  // ball hole
  // Ball hole collar: tube from the floor up to collar_height above it (0 = no collar),
  // wall collar_wall thick, root fillet radius collar_root_fillet (0 = none).
  double collar_height = 0, collar_wall = 0, collar_root_fillet = 0;
  // Windows: full extents along X (along the wall) and along Y (up, for a wall window),
  // corner radius. U slot: tongue length (along `direction`) and width.
  double length = 0, width = 0, corner_radius = 0;
  double slot_width = 0;  // U slot
  int direction = 0;      // U slot: the tongue points +X (0), -X (1), +Y (2), -Y (3)
  int wall_sign = 1;      // wall window: in the +Y (1) or -Y (-1) wall
  EdgeFinish inner_edge, outer_edge;

  std::string Name() const;  // "ball hole 1", "U slot 2", "bottom window 1", "wall window 1"
  // Origins of the faces made for it (exact strings; the collar's root fillet is named by
  // BlendRoles and contains CollarOrigin()).
  std::string LiningOrigin() const { return Name() + " lining"; }
  std::string InnerFinishOrigin() const;
  std::string OuterFinishOrigin() const;
  std::string CollarOrigin() const { return Name() + " collar"; }
  // Length of the opening's outline on the outer skin, mm.
  double Perimeter() const;
  // Faces of the lining: 1 (ball hole), 8 (U slot: 3 tongue sides, 3 outer sides, 2 round
  // slot ends; rounded-corner windows: 4 sides and 4 corners).
  int LiningFaces() const { return kind == Kind::kBallHole ? 1 : 8; }
  // Bottom openings: the region of the floor plan it occupies, finishes and collar
  // included.
  PlanRect Footprint() const;
  bool InBottom() const { return kind != Kind::kWallWindow; }
};

struct ScrewHoleSpec {
  double x = 0, y = 0, radius = 1.5;
  std::string Name() const;  // "screw hole at (x,y)"
};

// A rib along X at y, from inside the wall at x_wall (buried in the wall by the mid-solid
// clip) to its free end at x_end, short of the opening it points at.
struct FloorRibSpec {
  double y = 0, x_wall = 0, x_end = 0, width = 1.2, top_z = 10;
  std::string Name() const;  // "floor rib at y=..."
};

struct LargeOpeningsPlan {
  BoxShellParams box;
  std::vector<LargeOpeningSpec> openings;
  std::vector<ScrewHoleSpec> screw_holes;
  std::vector<FloorRibSpec> ribs;
  int CountOf(LargeOpeningSpec::Kind kind) const;
};
LargeOpeningsPlan PlanLargeOpenings(int variant, uint32_t seed);

}  // namespace shellseg::gen

#endif  // SHELLSEG_TESTS_GEN_FAMILIES_OPENINGS_H_
