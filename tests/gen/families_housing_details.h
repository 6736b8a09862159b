// Family housing_details: details of real injection-molded housings that no other family
// has, on a drafted, filleted rounded-rectangle shell of the block kit (shell_blocks.h:
// outer body minus an inset cavity, simple flat rim, planar parting line at z = height):
//  - mounting ears: tabs with a rounded end and a screw hole standing out of the ±X outer
//    walls, either raised (underside at mid-height, optionally carried by a triangular
//    gusset under it) or flush with the base (underside in the plane of the outer bottom,
//    as on flanged enclosures). Ears sit below the rim, clear of the transition, so they
//    are no flange (paper 3: flange faces lie between the outer wall and the transition;
//    families_outer.cc's rim tabs are). Every ear face is OUTER_PROTRUSION (4.4.5.2: the
//    ray along -n_f from its top, sides and underside meets the ear itself, an outer face;
//    its end is convexly joined to them, (C)), the gusset's too, root fillets too (4.4.5
//    (5)). A flush ear's underside is one face with the outer bottom (CAD merges coplanar
//    faces; the same mould face forms both): OUTER_BOTTOM. The screw hole: THROUGH_HOLE
//    (paper 3, holes: opening below l_max);
//  - hinge knuckles on one ±Y outer wall below the rim: 2-3 D-section bars along X (a flat
//    top and underside running into a half cylinder), each with a pin bore along X.
//    Knuckle faces OUTER_PROTRUSION (4.4.5.2), the pin bore THROUGH_HOLE (a hole through
//    the knuckle, perimeter far below l_max: paper 3 holes);
//  - a cable gland boss: a tube standing out of the other ±Y outer wall, its bore running
//    through the boss and the wall as one face: bore THROUGH_HOLE (paper 3, coaxial holes;
//    the opening's perimeter is below l_max), boss side and end face OUTER_PROTRUSION
//    (4.4.5.2), root fillet too (4.4.5 (5));
//  - PCB card guides: pairs of thin vertical rails on the inner ±X walls, from the floor to
//    a few mm below the rim, with a board-thickness slot between the two rails of a pair;
//    their sides drafted (thinner at the top), their front vertical (the board slides in
//    vertically). Rails are INNER_PROTRUSION (4.3.4: the ray along -n_f from a rail side
//    meets the other rail or the rail's other side, inner faces), foot fillets too (4.3
//    intro: protrusion > bottom > wall). Rails are clipped to the shell's mid-surface solid
//    so their roots are buried in the wall and the floor;
//  - large blends: on variants 1 and 2 the vertical corners and the bottom edges are
//    rounded with radii whose inner (cavity) offsets exceed r_max (6.5 mm,
//    Params::fillet_max_radius_mm), so the fillet stage cannot take them for blends. By
//    construction they stay what they blend: outer corner blends OUTER_WALL, the outer
//    bottom blend {OUTER_WALL, OUTER_BOTTOM} (the paper leaves it ambiguous), the inner
//    bottom blend INNER_BOTTOM (4.3 intro: bottom > wall), inner corner blends INNER_WALL.
// Sparse features: NON_CONCAVE wall (3, Fig. 3b; 4.4.3.5) and NON_CONCAVE bottom (4.4.2).
//
// Variants (mod 4): 0 raised ears with gussets + gland boss + card guides; 1 flush ears +
// hinge knuckles, large blends; 2 raised ears (gussets by chance) + knuckles + gland +
// card guides, large blends; 3 flush ears + knuckles + gland + card guides.
#ifndef SHELLSEG_TESTS_GEN_FAMILIES_HOUSING_DETAILS_H_
#define SHELLSEG_TESTS_GEN_FAMILIES_HOUSING_DETAILS_H_

#include <cstdint>
#include <string>
#include <vector>

#include "tests/gen/shell_blocks.h"

namespace shellseg::gen {

// A mounting ear on the +X (side = 1) or -X (side = -1) outer wall, centred at y = u. The
// ear is a slab `thickness` thick from z0 up; it leaves the wall and reaches `reach` out
// of it (measured from the wall at the ear's top), ending in a half circle of radius
// width / 2 whose centre carries the screw hole.
struct MountingEar {
  int side = 1;
  double u = 0;
  double width = 10, reach = 9, thickness = 2.5;
  double z0 = 10;  // 0: flush with the outer bottom
  double hole_radius = 1.8;
  bool gusset = false;
  double gusset_thickness = 1.5;
  double gusset_drop = 6;   // down the wall from the ear's underside
  double gusset_reach = 4;  // out along the underside from the wall
  bool Flush() const { return z0 == 0; }
};

// A hinge knuckle on a ±Y outer wall (side): axis along X at height zc, `offset` out of
// the wall (at zc), from x0 to x1; D section of radius `radius`, pin bore `pin_radius`.
struct HingeKnuckle {
  int side = 1;
  double x0 = -5, x1 = 5;
  double zc = 20, radius = 3, offset = 3.5, pin_radius = 1.2;
};

// A cable gland boss on a ±Y outer wall: a tube along the wall's normal at (x = u, zc),
// outer radius `radius`, standing `length` out of the wall; bore `bore_radius` through
// boss and wall.
struct GlandBoss {
  int side = -1;
  double u = 0, zc = 15;
  double radius = 5, bore_radius = 3, length = 6;
  double root_fillet = 0;
};

// A pair of card-guide rails on the inner +X / -X wall (side), centred at y = u: rails
// `rail_thickness` thick (at their top; the drafted sides widen downwards), `gap` apart
// (at the top), standing `depth` out of the inner wall at the floor, up to top_z.
struct CardGuide {
  int side = 1;
  double u = 0;
  double gap = 1.8, rail_thickness = 1.2, depth = 3, top_z = 20;
  double side_draft_rad = 0.01;
};

struct HousingDetailsPlan {
  shell_blocks::ShellDims dims;
  bool large_blends = false;
  std::vector<MountingEar> ears;
  std::vector<HingeKnuckle> knuckles;
  std::vector<GlandBoss> glands;
  std::vector<CardGuide> guides;
  double ear_root_fillet = 0;   // ear (and gusset) roots on the wall (0 = none)
  double rail_foot_fillet = 0;  // rails on the floor (0 = none; left out if OCCT fails)
  double rim_inner_fillet = 0;  // rim / inner wall (TRANSITION, 4.2.4)
  // Protrusion groups: one per ear (with its gusset), knuckle, gland and rail.
  int ExpectedGroups() const;
};
HousingDetailsPlan PlanHousingDetails(int variant, uint32_t seed);

// Origins (the name every face of a feature starts with).
std::string EarName(int index);       // "mounting ear 0"
std::string KnuckleName(int index);   // "hinge knuckle 0"
std::string GlandName(int index);     // "cable gland 0"
std::string RailName(int guide, int rail);  // "card guide 0 rail 1"

}  // namespace shellseg::gen

#endif  // SHELLSEG_TESTS_GEN_FAMILIES_HOUSING_DETAILS_H_
