// Family vents: the small features of real vented enclosures and battery or bottom covers
// that no other family has, on a drafted, filleted rounded-rectangle shell (the block kit
// of shell_blocks.h: outer body minus an inset cavity, simple flat rim):
//  - vent slot arrays through the bottom and through a side wall: obround (rounded-end)
//    and rectangular slots, every slot's opening below l_max (Params::hole_max_perimeter_mm,
//    100 mm), so each is a through hole of the holes stage: THROUGH_HOLE (paper 3, 4.1.1
//    (3), 4.1.4: hole faces are set apart before faces are typed);
//  - louvers: a horizontal rectangular slot through a side wall with a thin hood above it,
//    rooted in the wall a little above the slot and sloping out and down over it. The
//    slot is THROUGH_HOLE; the hood stands out of the outer wall and is an outer protrusion
//    (4.4.5.2: every hood face's ray along -n_f meets the hood itself or the wall, an outer
//    face), OUTER_PROTRUSION; the hoods are few and apart, so the wall type stays
//    NON_CONCAVE (3, Fig. 3b; 4.4.3.5: no hood face is near horizontal facing up);
//  - screw holes through the bottom, opening on the outer bottom with a countersink (a
//    90° cone) or a counterbore (a wider cylinder and its flat annular step): coaxial
//    holes, one through hole with all its faces THROUGH_HOLE (paper 3: "coaxial holes can
//    also be detected"). Some rise through a boss standing on the inner bottom: the boss's
//    side and top (and its foot fillet, 4.3 intro: protrusion > bottom) are
//    INNER_PROTRUSION (4.3.4), the hole through boss and bottom THROUGH_HOLE;
//  - on the outer bottom: a debossed logo/label recess (a shallow rounded-rectangle
//    pocket), rubber-foot pockets (short blind round recesses) and a finger-grip ramp (a
//    wedge cut into the bottom, deepest at one end, as on a battery door). Every recess is
//    shallower than the bottom (depth at most 0.55 t) and together they are small against
//    the bottom (floors below 3 % of its flat area), so they do not make the bottom a
//    concave one (4.4.2: the sunken region of a concave bottom is the part's bottom, not a
//    pocket in it). Their floors face down like the bottom around them; their sides are a
//    wall group that touches neither flange nor transition, which 4.4.3.4 Step 6 (1)
//    turns into outer bottom faces. So sides, floors and the fillets between them are
//    OUTER_BOTTOM;
//  - raised on the outer bottom: an embossed label pad, a row of raised lettering-like
//    bars, or short round feet: OUTER_PROTRUSION (paper 1: logos and the like are
//    protrusions; 4.4.5.2), their root fillets too (4.4.5 (5)).
// Fillets by chance: relief roots and foot edges (OUTER_PROTRUSION), hood roots
// (OUTER_PROTRUSION, 4.4.5 (5)), the logo's floor and mouth (OUTER_BOTTOM: both neighbours
// are), the outer mouths of obround slots (THROUGH_HOLE), boss feet (INNER_PROTRUSION), the
// rim's inner edge (TRANSITION). An optional fillet OCCT cannot build is left out (the part
// stays valid and deterministic).
// Every face gets its role from the construction (labeled_shape.h); the plan keeps every
// feature clear of the others, of the corner and bottom fillet bands and of the rim.
//
// Variants (mod 4): 0 bottom obround slots + countersunk holes + logo recess + feet;
// 1 wall rectangular slots + louvers + counterbored boss holes + foot pockets + raised bars;
// 2 bottom rectangular slots + wall obround slots + plain and boss screw holes + grip ramp
//   + label pad; 3 all feature kinds (louvers, both slot arrays, both screw kinds, recesses
//   and raised features), as far as the part has room.
#ifndef SHELLSEG_TESTS_GEN_FAMILIES_VENTS_H_
#define SHELLSEG_TESTS_GEN_FAMILIES_VENTS_H_

#include <cstdint>
#include <string>
#include <vector>

#include "tests/gen/shell_blocks.h"

namespace shellseg::gen {

// Where a vent feature lies: the bottom or one of the four side walls.
enum class VentSurface { kBottom, kWallXPos, kWallXNeg, kWallYPos, kWallYNeg };
const char* VentSurfaceName(VentSurface s);  // "bottom", "+X wall", ...

enum class SlotShape { kObround, kRectangular };

// A slot through the bottom (opening along Z) or a side wall (opening along the wall's
// normal). (u, v): centre; on the bottom (x, y), on a wall (along the wall's tangent, z).
struct VentSlot {
  VentSurface surface = VentSurface::kBottom;
  SlotShape shape = SlotShape::kObround;
  double u = 0, v = 0;
  double length = 10, width = 2;  // long and short side (obround: width = 2 x end radius)
  bool long_along_u = true;       // long side along u (x on the bottom, the wall's tangent)
  // Length of the opening's outline (its mouth), mm.
  double Perimeter() const;
};

// A louver: a horizontal rectangular wall slot and a hood over it. The hood is a plate
// `hood_thickness` thick (measured vertically at the root), rooted in the wall from
// `root_z` up (its root buried to the wall's mid-surface), sloping out and down at
// `angle_rad` below horizontal and ending `reach` out of the wall in a vertical tip face;
// it is `overhang` longer than the slot at each end.
struct Louver {
  VentSlot slot;  // surface is a wall, shape rectangular, long_along_u
  double root_z = 10;
  double hood_thickness = 1.5;
  double angle_rad = 0.5;
  double reach = 3;
  double overhang = 1;
};

// A screw hole through the bottom: a cylinder of `radius` opening on the outer bottom
// into a countersink (90° cone, radius + head_depth at z = 0) or a counterbore
// (head_radius, head_depth deep). With a boss: the hole rises through a drafted boss on
// the inner bottom (top radius boss_radius, top at boss_top_z).
struct ScrewHole {
  enum class Head { kCountersunk, kCounterbored };
  Head head = Head::kCountersunk;
  double x = 0, y = 0;
  double radius = 1.5;
  double head_radius = 3;  // counterbore radius (countersink: radius + head_depth)
  double head_depth = 1;
  bool boss = false;
  double boss_radius = 0, boss_top_z = 0;
  double Footprint() const;  // radius of the outer-bottom opening
};

// A recess in the outer bottom (depth measured up from z = 0).
struct BottomRecess {
  enum class Kind { kLogo, kFootPocket, kGripRamp };
  Kind kind = Kind::kLogo;
  double x = 0, y = 0;
  double half_x = 5, half_y = 3;  // logo and grip ramp; foot pocket: radius = half_x
  double corner_radius = 1;       // logo only
  double depth = 0.5;             // deepest point (the ramp's deep end)
  bool ramp_along_x = true;       // grip ramp: slopes along X (else Y)
  int ramp_deep_side = 1;         // the ramp's deep end at +1 or -1 along its slope
  double floor_fillet = 0;        // logo: fillet between floor and sides (0 = none)
  double mouth_fillet = 0;        // logo: fillet between sides and the outer bottom
  double FloorArea() const;
  std::string Name() const;       // "logo recess 0", "foot pocket 2", "grip ramp 0"
};

// A raised feature on the outer bottom (height below z = 0).
struct BottomRelief {
  enum class Kind { kPad, kBar, kFoot };
  Kind kind = Kind::kPad;
  double x = 0, y = 0;
  double half_x = 4, half_y = 3;  // pad and bar; foot: radius = half_x
  double height = 1;
  std::string Name() const;       // "label pad 0", "raised bar 3", "foot 1"
};

struct VentsPlan {
  shell_blocks::ShellDims dims;
  std::vector<VentSlot> slots;  // bottom and wall slot arrays (louver slots not here)
  std::vector<Louver> louvers;
  std::vector<ScrewHole> screws;
  std::vector<BottomRecess> recesses;
  std::vector<BottomRelief> reliefs;
  double relief_root_fillet = 0;  // root fillet of the raised features (0 = none)
  double foot_edge_fillet = 0;    // round edge at the underside of the feet (0 = none)
  double hood_root_fillet = 0;    // fillet where the louver hoods meet the wall (0 = none)
  // Fillet round the outer-skin mouth of the obround slots (THROUGH_HOLE: a fillet on a
  // through hole's edge is part of the opening, paper 3 "coaxial holes"; 0 = none).
  double slot_mouth_fillet = 0;
  double boss_foot_fillet = 0;    // fillet at the feet of the screw bosses (0 = none)
  double rim_inner_fillet = 0;    // rim/inner wall fillet (TRANSITION, 4.2.4)
  // Flat part of the outer bottom (half extents at z = 0) every bottom feature lies in.
  double flat_half_x = 0, flat_half_y = 0;
  int BottomSlots() const;
  int WallSlots() const;
  int Bosses() const;
  double RecessFloorArea() const;
  // Protrusion groups: one per boss, per relief and per louver hood.
  int ExpectedGroups() const;
};
VentsPlan PlanVents(int variant, uint32_t seed);

// Origins (the name every face of a feature starts with).
std::string SlotName(const VentSlot& s, int index);   // "bottom vent slot 2 (obround)"
std::string LouverName(int index);                    // "louver 1"
std::string ScrewName(const ScrewHole& h, int index);  // "countersunk screw hole 0"
std::string BossName(int index);                      // "screw boss 0"

}  // namespace shellseg::gen

#endif  // SHELLSEG_TESTS_GEN_FAMILIES_VENTS_H_
