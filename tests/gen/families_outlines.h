// Family outlines: open shells whose footprint is not a rectangle, as most real housings
// are, with the inner features real housings have. Every other family is a rectangular
// or round box; this one has
//  - footprints: L, U (C), T (concave vertical corners: the outer skin has a concave
//    vertical edge there, the inner skin a convex one), elongated hexagon and octagon
//    (obtuse convex corners, walls at 45° / 60° to the axes), and a rounded rectangle
//    with one rectangular notch cut into a corner;
//  - walls drafted 1-4° about the outer bottom (z = 0), every vertical corner filleted
//    (convex corners t + 0.5 to t + 11 mm outside, r - t inside; concave ones 0.8-6 mm
//    outside, r + t inside; so corner radii fall both below and above r_max = 6.5 mm),
//    the bottom edge loop filleted, a flat rim (simple transition, planar parting line at
//    z = height), rim fillets by chance;
//  - inner features (INNER_PROTRUSION): a rib grid (ribs along X and Y crossing in
//    + joints, a rib ending on another in a T joint, every rib running into the walls),
//    screw bosses with 2-4 gussets (triangular ribs joining the boss to the floor), a
//    boss joined to a wall by a rib, snap-fit hooks (a cantilever standing on the floor in
//    front of a wall, its barb at the tip facing the wall), and small round through holes
//    in the floor (THROUGH_HOLE).
// Labels by construction, with the conventions of box_shell.h and inner_features.h: the
// prism's sides OUTER_WALL, its bottom OUTER_BOTTOM, their shell offsets INNER_WALL /
// INNER_BOTTOM, the rim TRANSITION, fillets by BlendRoles (vertical corner fillets the
// wall type of their side, bottom fillets {OUTER_BOTTOM, OUTER_WALL} outside and
// INNER_BOTTOM inside (4.3: bottom > wall), rim fillets TRANSITION (4.2.4)), every face of
// a feature INNER_PROTRUSION (a boss's blind hole too, 4.3.4 (1); foot fillets by
// BlendRoles, 4.3 intro: protrusion > bottom > wall), floor holes THROUGH_HOLE. Features
// are clipped to the mid-surface solid so their roots are buried in the wall (no face
// coplanar with a skin), and stay clear of each other, of the corner fillets and of the
// rim, so no face is in doubt.
//
// Variants (mod 6) pick the footprint: 0 L, 1 U, 2 T, 3 hexagon, 4 octagon, 5 notched
// rounded rectangle. Every variant has a rib grid (1-2 ribs along X, 1-2 along Y, a T
// joint by chance), 1-2 gusseted bosses, a wall boss with its rib, 1-2 snap hooks and
// 0-3 floor holes, as far as the floor has room for them.
#ifndef SHELLSEG_TESTS_GEN_FAMILIES_OUTLINES_H_
#define SHELLSEG_TESTS_GEN_FAMILIES_OUTLINES_H_

#include <cstdint>
#include <string>
#include <vector>

namespace shellseg::gen {

enum class OutlineKind { kL, kU, kT, kHexagon, kOctagon, kNotched };
const char* OutlineKindName(OutlineKind kind);  // "L", "U", "T", "hexagon", ...

// A vertex of the footprint (outer skin at z = 0, counter-clockwise) and the outer radius
// of the vertical corner fillet there.
struct OutlineVertex {
  double x = 0, y = 0;
  bool concave = false;  // interior angle above 180°
  double radius = 5;     // outer skin radius; the inner skin's is radius -/+ thickness
  // Radius of the inner skin's corner: offset of the outer fillet (convex: r - t, concave
  // corners become convex inside with r + t).
  double InnerRadius(double thickness) const {
    return concave ? radius + thickness : radius - thickness;
  }
};

// A straight rib of the grid: along X at y = offset, or along Y at x = offset. A full rib
// runs across the whole cavity (wall to wall, possibly in several pieces where the
// footprint is concave); a T rib runs from the walls on one side (`t_side` -1 or +1: the
// side of the crossing coordinate it lies on) to the middle of the rib it ends on, at
// `t_end` (the other rib's offset).
struct GridRib {
  bool along_x = true;
  double offset = 0;
  double width = 1.2;
  double top_z = 15;
  bool t_joint = false;
  int t_side = -1;
  double t_end = 0;
  std::string Name() const;  // "grid rib along X at y=..."
};

// A cylindrical screw boss on the floor with a blind hole and gussets: triangular ribs
// in vertical planes through the boss axis, from the boss side (at gusset_z) down to the
// floor `gusset_leg` out from the side, with a flat top `gusset_land` wide.
struct GussetedBoss {
  double x = 0, y = 0, radius = 3.5, top_z = 15;
  double hole_radius = 1.2, hole_depth = 8;
  std::vector<double> gusset_angles_deg;  // directions of the gussets on the floor plan
  double gusset_thickness = 1, gusset_z = 8, gusset_leg = 5, gusset_land = 0.6;
  std::string Name() const;  // "screw boss at (x,y)"
  std::string GussetName(int i) const;  // "screw boss at (x,y) gusset i"
  double Reach() const { return radius + gusset_leg; }  // footprint radius on the floor
};

// A boss standing `distance` in front of wall `edge` (the footprint's edge from vertex
// edge to edge + 1), at `along` mm from the edge's start, joined to the wall by a rib
// along the wall normal (from inside the boss into the wall).
struct WallBoss {
  int edge = 0;
  double along = 0;
  double distance = 6;  // between the boss side and the inner skin at the floor
  double radius = 3.5, top_z = 15, hole_radius = 1.2, hole_depth = 8;
  double rib_width = 1.2, rib_top_z = 10;
  std::string Name() const;  // "wall boss on edge i"
  std::string RibName() const;  // "wall boss on edge i rib"
};

// A snap-fit hook: a cantilever tongue standing on the floor parallel to wall `edge`,
// `gap` in front of the wall/floor fillet, up to tip_z; the barb at the tip stands
// barb_depth off the tongue's back towards the wall, its catch face (facing down) is
// barb_height below the tip and a ramp runs from the barb's land up to the tip.
struct SnapHook {
  int edge = 0;
  double along = 0;
  double width = 6, tongue_thickness = 1.2, gap = 3, tip_z = 15;
  double barb_depth = 1, barb_height = 2.5;
  std::string Name() const;  // "snap hook on edge i"
  // Origins of the hook's faces by the profile edge that swept them.
  std::string FaceName(const std::string& part) const { return Name() + " " + part; }
};

struct FloorHole {
  double x = 0, y = 0, radius = 1.5;
  std::string Name() const;  // "floor hole at (x,y)"
};

struct OutlinesPlan {
  OutlineKind kind = OutlineKind::kL;
  std::vector<OutlineVertex> vertices;  // counter-clockwise
  double height = 30, draft_deg = 2, thickness = 2;
  double bottom_fillet = 4;  // outer radius of the bottom edge loop (inner: - thickness)
  double rim_outer_fillet = 0, rim_inner_fillet = 0;
  std::vector<GridRib> ribs;
  std::vector<GussetedBoss> bosses;
  std::vector<WallBoss> wall_bosses;
  std::vector<SnapHook> hooks;
  std::vector<FloorHole> holes;
  double foot_fillet = 0;  // fillet at the feet of the features on the floor (0 = none)

  int ConcaveCorners() const;
  double InnerBottomRadius() const { return bottom_fillet - thickness; }
};
OutlinesPlan PlanOutlines(int variant, uint32_t seed);

}  // namespace shellseg::gen

#endif  // SHELLSEG_TESTS_GEN_FAMILIES_OUTLINES_H_
