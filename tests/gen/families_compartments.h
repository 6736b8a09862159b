// Family compartments: thin-shell trays and housings divided into several cavities, as
// real organiser trays, battery boxes and connector housings are, and no other family has
// them: full-height partition walls, a compartment open at the bottom (a walled through
// opening in the floor, a "chimney"), a tube rising from the floor through a slotted
// collar to the outside, and low ribs mixed with the partitions.
//
// Reading (paper 3, 4.1-4.3), chosen where the paper is vague for what a mould-flow user
// needs: which faces are the thin shell (transition, wall, bottom) and which are
// protrusions standing on it.
//  - A partition of full height (its top in the plane of the rim) divides the cavity into
//    compartments, but it is no wall of the shell: 4.3.1 (3) keeps a wall face only if
//    the line from it along -n_f meets an outer face first, and from a partition side it
//    meets the partition's other side, an inner face; 4.3.4 (2)(a) then makes the group
//    protrusion faces ("if any intersection face f_c is an inner face"). So its sides and
//    ends are INNER_PROTRUSION, as a rib's: for mould flow a partition is a rib standing
//    on the floor (its own sheet, fed from the shell), not a part of the skin. Its top is
//    one face with the rim (CAD merges coplanar faces): TRANSITION, the rim running across
//    the tray (4.2: the faces on the parting line's side of the shell). Foot fillets and
//    fillets to the side walls are INNER_PROTRUSION (4.3 intro: protrusion > bottom >
//    wall), rim fillets along its top TRANSITION (4.2.4). Protrusion groups go by
//    adjacency (4.3.4 (1)): with its top in the rim nothing joins a partition's two
//    sides, so each side, with the partition and rib sides it meets, rings one
//    compartment and is a group of its own.
//  - A partition lower than the rim is a rib (3: "the remaining faces"): INNER_PROTRUSION,
//    foot fillets too; a rib crossing or running into a full partition joins the group of
//    the partition side it meets.
//  - A compartment open at the bottom (a chimney: four drafted partitions of full height
//    round a window cut through the floor, tied to the ±Y walls by partitions or free):
//    a tube standing on the floor round a through opening, as the collar round a ball
//    hole of families_openings.h, only as tall as the rim. Its outside is INNER_PROTRUSION
//    (4.3.1 (3) as above). Its lining runs from the outer bottom to the top as one face a
//    side (window and tube cut in one go): THROUGH_HOLE when the window's perimeter is
//    below l_max (section 3 holes, 4.1.5 (c) drops the loop), else TRANSITION by the
//    large-opening convention of families_openings.h (4.1.5 (c) keeps the loop as "a
//    large through hole"). Plans keep the perimeter 25 % or more away from l_max. Its
//    top is one face with the rim when partitions tie it to the walls (TRANSITION), else
//    a ring in the rim's plane on no parting line: the top of a protrusion,
//    INNER_PROTRUSION (the collar top of families_openings.h).
//  - A tube rising from a slotted collar (the Shapr3D connector housing of the corpus): a
//    rectangular tube open at both ends on a foot collar plate, the bore cut through the
//    plate, and a slit down the middle of one end wall through the tube and the collar.
//    It is a sleeve (families_sleeves.h): bore INNER_WALL, tube outside OUTER_WALL, +Z end
//    TRANSITION, collar top and rim OUTER_WALL (4.4.1 Region I, no flange: no transition
//    above or below it across a gap, 4.4.3.3), collar underside and the tube's far end one
//    face, OUTER_BOTTOM. The slit's two sides cross the shell from the bore to the outside
//    over the whole height: TRANSITION, as a cable notch's sides (families_rim_details.cc,
//    paper 3: a face that directly connects the inner and the outer faces); each is one
//    face through tube wall and collar (one cut).
//
// Every wall is drafted (outer skin 1-4°, the slotted tube's 1-2.5° (within ε, see
// PlanCompartments), partitions 0.5-1.5° on each side, widening
// going down so the core releases along +Z), thickness 1.2-3 mm; partitions, ribs and the
// chimney are clipped to the shell's mid-surface before they are fused, so their feet and
// ends are buried in the floor and the walls and no face of theirs is coplanar with a
// skin face except the tops of full-height partitions (merged with the rim).
//
// Variants (mod 4): 0 a tray with 1-3 full-height partitions (2-6 compartments, a cross
// by chance), rim and foot fillets by chance; 1 a tray with a chimney (compartment open
// at the bottom) tied to the ±Y walls by two partitions, or free-standing beside a
// partition; 2 a slotted tube on a foot collar (connector housing); 3 full-height
// partitions mixed with 1-3 lower ribs (wall to wall across the partitions or from a wall
// into the first partition).
#ifndef SHELLSEG_TESTS_GEN_FAMILIES_COMPARTMENTS_H_
#define SHELLSEG_TESTS_GEN_FAMILIES_COMPARTMENTS_H_

#include <cstdint>
#include <string>
#include <vector>

#include "tests/gen/shell_blocks.h"

namespace shellseg::gen {

// A straight partition or rib: runs along X at y = offset (along_x) or along Y at
// x = offset, from run_lo to run_hi (beyond the cavity = wall to wall; the mid-surface
// clips it), `width_top` wide at its top (it widens going down by the partition draft).
struct CompartmentWall {
  bool along_x = true;
  double offset = 0;
  double run_lo = -1000, run_hi = 1000;
  double width_top = 1.5;
  double top_z = 30;
  bool full_height = true;  // top in the rim's plane: a partition; else a rib
};

// The open compartment: a rectangular chimney round a window through the floor, centred
// at (cx, cy), half extents of its outside at the rim, wall width at the rim.
struct Chimney {
  double cx = 0, cy = 0;
  double half_x = 10, half_y = 8;
  double wall = 1.5;
  double corner_radius = 2;  // outside; the window's is corner_radius - wall (or sharp)
};

// Variant 2: a rectangular tube (plan `tube`, the outer skin at z = 0) from z = 0 to
// `height` on a foot collar plate (plan `collar`, z = 0 to collar_thickness), the bore
// (tube inset by the thickness) through both, a slit `slit_width` wide down the middle
// of the +X end wall through tube and collar.
struct SlottedTube {
  shell_blocks::Plan tube;
  shell_blocks::Plan collar;
  double height = 25;
  double thickness = 1.5;
  double collar_thickness = 2;
  double slit_width = 1.5;
};

struct CompartmentsPlan {
  int kind = 0;  // variant mod 4
  shell_blocks::ShellDims dims;
  double partition_draft_rad = 0.015;
  std::vector<CompartmentWall> walls;  // partitions and ribs, fused in this order
  bool has_chimney = false;
  Chimney chimney;
  bool chimney_tied = false;  // partitions tie it to the ±Y walls: its top is the rim's
  double l_max = 100;         // Params::hole_max_perimeter_mm the lining's label used
  bool has_tube = false;
  SlottedTube tube;
  double foot_fillet = 0;       // partition / rib feet on the floor (0 = none)
  double rim_inner_fillet = 0;  // rim's inner edges, along partition tops too (TRANSITION)
  int FullHeightPartitions() const;
  int Ribs() const;
  // Perimeter of the chimney's window at the outer bottom (z = 0), mm.
  double ChimneyWindowPerimeter() const;
  bool ChimneyWindowIsLarge() const { return ChimneyWindowPerimeter() > l_max; }
};
CompartmentsPlan PlanCompartments(int variant, uint32_t seed);

// Origins (what every face of a feature's origin starts with).
inline constexpr char kPartitionOrigin[] = "partition";
inline constexpr char kRibOrigin[] = "low rib";
inline constexpr char kChimneyOrigin[] = "chimney outside";
inline constexpr char kChimneyLiningOrigin[] = "chimney lining";
inline constexpr char kSlitOrigin[] = "slit side";

}  // namespace shellseg::gen

#endif  // SHELLSEG_TESTS_GEN_FAMILIES_COMPARTMENTS_H_
