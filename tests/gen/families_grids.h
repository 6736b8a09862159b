// Family grids: the stiffening and weight-saving features of real molded housings that no
// other family has, on a drafted, filleted rounded-rectangle shell of the block kit
// (shell_blocks.h: outer body minus an inset cavity, flat rim, planar parting line):
//  - a honeycomb rib grid on the inner bottom: a slab standing on the floor with
//    hexagonal cells cut out of it, ribs running into the walls (the slab is clipped to
//    the shell's mid-surface solid, so rib ends are buried in the walls); the ribs round
//    some cells are lower than the rest (a hexagon round those cells cut down from the
//    top, stepping the rib tops). Every rib face INNER_PROTRUSION (paper 3 "the remaining
//    faces"; 4.3.4 (2)(a): the ray along -n_f from a rib side meets the rib's other side,
//    an inner face); the cell floors are the inner bottom split by the ribs, INNER_BOTTOM
//    (4.3.2 (1): every edge of a cell floor is concave; (3) for bottom blends between ribs);
//  - a diagonal cross-hatch rib grid: two families of straight ribs at +-45 deg to the
//    walls crossing in + joints, running into the walls: the same labels;
//  - on variant 3 the grid covers one end of the floor only and ends on a boundary rib
//    across the part (INNER_PROTRUSION); on variant 1 the grid stops at a ring rib round a
//    flat speaker grille (INNER_PROTRUSION);
//  - cored-out thick sections: a solid pad on the floor cored from its top by an array of
//    drafted rectangular pockets, and thick bosses cored by four quadrant pockets round a
//    blind screw bore (coring ribs between them). 4.3: the coring walls are inner
//    protrusion faces, not inner walls: 4.3.1 (1) starts the walls from faces joined to
//    a transition face by a convex edge and (2) grows them only through walls, and the
//    coring walls touch only the pad's or boss's own faces (its top, the pocket floors);
//    the pockets (perimeter below l_max) are blind holes, which 4.3.4 (1) puts in the
//    group of the protrusion they open on, so pocket sides, floors and the bore are
//    INNER_PROTRUSION like the pad's sides and top;
//  - a speaker grille: a hexagonal array of small round or hexagonal through holes, each
//    opening below l_max (Params::hole_max_perimeter_mm), in a flat floor region (variant
//    1, 3 by chance) or in a shallow dome bulging out of the bottom (variant 2, 3 by
//    chance): THROUGH_HOLE (paper 3, holes; 4.1.1 (3)). The dome is a spherical shell of
//    the wall thickness: its outside faces down with the bottom round it, OUTER_BOTTOM
//    (4.4.1 Region II: no sideways ray from it meets an inner face, C_4 = 0; 4.4.5.2 (1):
//    the ray along -n_f meets the inner dome, an inner face, so it is no protrusion), its
//    inside INNER_BOTTOM (4.3.2 (2)(b): it joins the flat inner bottom convexly);
//  - rubber-foot recesses: four shallow round pockets in the outer bottom near the
//    corners (depth at most 0.55 t, small against the bottom), some with a small plug hole
//    through the bottom at the centre: then the recess is the counterbore of a coaxial
//    through hole (paper 3: coaxial holes), floor, side and plug hole THROUGH_HOLE (as the
//    counterbored screw holes of families_vents.h). Without a plug hole sides and floors
//    OUTER_BOTTOM:
//    4.4.2 keeps the bottom NON_CONCAVE (no sunken bottom region: the floors face down
//    like the bottom and the recesses are small), and 4.4.3.4 Step 6 (1) turns a wall
//    group touching neither flange nor transition (the recess sides) into outer bottom;
//  - a living-hinge V-groove across the whole outer bottom (through the bottom blends and
//    the foot of the walls), depth 0.45-0.6 t. Its two flanks face down and sideways,
//    45-60 deg off -Z: OUTER_BOTTOM. 4.4.1 Region II (theta_f > 93 deg): the rays along
//    +-X, +-Y from a flank run inside the bottom slab below the inner bottom and meet no
//    inner face (C_4 = 0: outer bottom); they are not outer wall (4.4.3.4 Step 6: they
//    join the two bottom halves into one group, Max(GB_i)) and not protrusion (4.4.5.2
//    (1): the ray along -n_f meets the inner bottom, an inner face). The apex is rounded
//    by chance (a fillet of two outer bottom faces: OUTER_BOTTOM).
// Dimensions vary with the seed: wall draft 1-5 deg, thickness 1.6-3 mm, corner and bottom
// blends above r_max (Params::fillet_max_radius_mm, 6.5 mm) on some parts (then their
// inner offsets are no fillets to the recognizer; by construction they stay what they
// blend: OUTER_WALL corners, {OUTER_WALL, OUTER_BOTTOM} bottom blend, INNER_BOTTOM inner
// bottom blend, 4.3 intro), rib foot fillets, pocket corner and floor radii, rim fillet
// (TRANSITION, 4.2.4). Variants 2 and 3 are turned, by chance, so that the mold opens
// along +-X, +-Y or -Z (labels do not depend on the frame; the recognizer must find the
// direction, core/opening_direction.h).
// Few, separate outer features: NON_CONCAVE wall (3, Fig. 3b) and bottom (4.4.2); flat
// rim: SIMPLE transition.
//
// Variants (mod 4): 0 honeycomb grid over the floor with lower cells + foot recesses,
// large blends by chance; 1 diagonal grid over the floor ending on a ring rib round a flat
// round-hole grille; 2 cored pads and cored bosses + domed grille (round or hex holes) +
// living hinge + foot recesses with plug holes by chance, turned by chance; 3 a honeycomb
// or diagonal grid on one end ending on a boundary rib, a cored boss and a grille (flat or
// domed) on the other, living hinge and foot recesses by chance, turned by chance.
#ifndef SHELLSEG_TESTS_GEN_FAMILIES_GRIDS_H_
#define SHELLSEG_TESTS_GEN_FAMILIES_GRIDS_H_

#include <cstdint>
#include <string>
#include <vector>

#include "tests/gen/shell_blocks.h"

namespace shellseg::gen {

enum class GridKind { kNone, kHoneycomb, kDiagonal };

// A rib grid on the floor. Honeycomb: flat-topped hexagonal lattice of circumradius
// `pitch` (cell centres in columns 1.5 pitch apart), origin (x0, y0). Diagonal: ribs on
// the lines (y - x) / sqrt2 = u0 + k pitch and (x + y) / sqrt2 = v0 + k pitch.
struct RibGrid {
  GridKind kind = GridKind::kNone;
  double pitch = 8, width = 1.4, top_z = 10;
  double x0 = 0, y0 = 0;  // honeycomb lattice origin
  double u0 = 0, v0 = 0;  // diagonal rib offsets
  // Honeycomb: the cells whose ribs are lowered to low_top_z (centres).
  std::vector<std::pair<double, double>> low_cells;
  double low_top_z = 6;
  // The grid covers x < boundary_x only, ending on a boundary rib across the part
  // (has_boundary); else the whole floor.
  bool has_boundary = false;
  double boundary_x = 0;
  // A ring rib round a round region kept free of the grid (ring_radius > 0: its centre
  // line's radius).
  double ring_x = 0, ring_y = 0, ring_radius = 0;
  double foot_fillet = 0;  // rib feet on the floor (0 = none)
  // The lattice search found offsets whose cells the walls cut into no sliver (else the
  // last offsets tried are kept).
  bool clear_of_walls = false;
};

// A pad on the floor cored from its top: half extents and corner radius at the top,
// sides drafted (narrower at the top), nx x ny drafted pockets separated by `web`-thick
// walls, pocket floors `floor_web` above the inner bottom.
struct CoredPad {
  double x = 0, y = 0, half_x = 10, half_y = 7, corner_radius = 1, top_z = 10;
  double draft_rad = 0.02;
  int nx = 2, ny = 2;
  double web = 2, floor_web = 2, pocket_corner_radius = 0.8, pocket_floor_radius = 0;
  double PocketHalfX() const;  // at the top
  double PocketHalfY() const;
  double PocketPerimeter() const;
};

// A thick boss cored by four quadrant pockets between radius r_in and r_out round a
// blind bore, separated by a cross of `web`-wide coring ribs turned by `phase`.
struct CoredBoss {
  double x = 0, y = 0, radius = 7, draft_rad = 0.02, top_z = 12;
  double bore_radius = 1.5, bore_depth = 6;
  double r_in = 3.5, r_out = 5.5, web = 1.6, floor_web = 2, phase = 0;
  double PocketPerimeter() const;
};

// A speaker grille: holes on a hexagonal lattice of `pitch` within `rings` rings round
// (x, y), round (radius) or hexagonal (circumradius `radius`). domed: the region bulges
// out of the bottom as a spherical shell, its outside circle of radius dome_radius at
// z = 0 and dome_height deep.
struct Grille {
  double x = 0, y = 0;
  bool hex_holes = false;
  double radius = 1.2, pitch = 4;
  int rings = 3;
  bool domed = false;
  double dome_radius = 15, dome_height = 2;
  std::vector<std::pair<double, double>> Holes() const;
  double HolePerimeter() const;
  double SphereRadius() const;  // of the outer dome surface
  double Extent() const;        // radius of the hole pattern (to the holes' outer edge)
};

// A rubber-foot recess in the outer bottom; plug_radius > 0: a through hole at its centre.
struct FootRecess {
  double x = 0, y = 0, radius = 4, depth = 1, plug_radius = 0;
};

// A V-groove across the outer bottom along Y at x = position (along_y) or along X at
// y = position, `depth` deep, flanks at half_angle_rad from the vertical.
struct HingeGroove {
  bool along_y = true;
  double position = 0, depth = 1, half_angle_rad = 0.7, apex_radius = 0;
  double HalfWidth() const;  // at z = 0
};

struct GridsPlan {
  shell_blocks::ShellDims dims;
  RibGrid grid;
  std::vector<CoredPad> pads;
  std::vector<CoredBoss> bosses;
  bool has_grille = false;
  Grille grille;
  std::vector<FootRecess> recesses;
  bool has_hinge = false;
  HingeGroove hinge;
  double rim_inner_fillet = 0;     // TRANSITION (4.2.4)
  double feature_foot_fillet = 0;  // pads and bosses on the floor (0 = none)
  // Opening direction of the finished part: 0 +Z (as modelled), 1 +X, 2 -X, 3 +Y, 4 -Y,
  // 5 -Z.
  int opening = 0;
  // Flat part of the bottom (half extents, inner and outer) every feature lies in.
  double flat_half_x = 0, flat_half_y = 0;
  bool LargeBlends() const;  // a corner or bottom blend's inner offset above r_max
  // Protrusion groups at least: the grid (with its boundary or ring rib) one, each pad and
  // boss one (a rib piece in a corner, joined to the grid only through the walls, is one
  // more).
  int ExpectedGroups() const;
};
// `coarser` > 0: the grid's cells 1.25^coarser times larger (BuildGrids uses it when a part
// would pass 1000 faces).
GridsPlan PlanGrids(int variant, uint32_t seed, int coarser = 0);

// Origins (the name every face of a feature starts with).
inline constexpr char kHoneycombName[] = "honeycomb rib grid";
inline constexpr char kDiagonalName[] = "diagonal rib grid";
inline constexpr char kBoundaryRibName[] = "grid boundary rib";
inline constexpr char kRingRibName[] = "grille ring rib";
inline constexpr char kGrilleHoleName[] = "grille hole";
inline constexpr char kDomeOuterName[] = "grille dome outside";
inline constexpr char kDomeInnerName[] = "grille dome inside";
inline constexpr char kHingeName[] = "living hinge groove";
std::string CoredPadName(int index);    // "cored pad 0" (+ " pocket k")
std::string CoredBossName(int index);   // "cored boss 0" (+ " pocket k", " bore")
std::string FootRecessName(int index);  // "foot recess 0" (+ " floor", " side", " plug hole")

}  // namespace shellseg::gen

#endif  // SHELLSEG_TESTS_GEN_FAMILIES_GRIDS_H_
