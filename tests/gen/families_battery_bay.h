// Family battery_bay: the battery end of a handheld housing (remote controls, meters,
// toys), on a drafted, filleted rounded-rectangle shell of the block kit (shell_blocks.h:
// outer body minus an inset cavity, simple flat rim, planar parting line at z = height):
//  - a battery bay: one ±X end of the cavity walled off by a drafted partition across the
//    whole width, tied to both ±Y walls, its top a few mm below the rim, optionally split
//    into two cells by a lower divider along X from the partition to the end wall. A
//    partition lower than the rim is a rib (paper 3, "the remaining faces"; as in
//    families_compartments.h): the ray along -n_f from its sides meets its other side, an
//    inner face (4.3.1 (3) drops it from the walls, 4.3.4 (2)(a) makes it protrusion), so
//    its sides, top and ends are INNER_PROTRUSION, the divider's too;
//  - spring-contact slots: narrow vertical slits cut down from the partition's top through
//    its thickness, one per cell (the battery contact's tab drops into them). Their faces
//    are faces of the rib, edge-connected to it: INNER_PROTRUSION (4.3.4 (1));
//  - hex-pocket standoffs: cylindrical bosses on the floor of the main cavity with a blind
//    hexagonal nut pocket in their top. Boss side and top INNER_PROTRUSION (4.3.4); the
//    pocket's six sides and floor lie inside the boss, edge-connected to its top:
//    INNER_PROTRUSION, as the blind hole of inner_features.cc (4.3.4 (1));
//  - snap-fit windows: small rectangular openings through both ±Y walls just below the
//    rim (a lid's snap hooks latch into them). Their perimeter stays below half of l_max
//    (Params::hole_max_perimeter_mm): THROUGH_HOLE (paper 3, holes).
// Foot fillets of the partition, divider and standoffs on the floor by chance:
// INNER_PROTRUSION (4.3 intro: protrusion > bottom), left out if OCCT cannot build them.
// A partition's foot fillet runs on (tangent chain) round the bottom blend and up its
// roots on the ±Y walls: INNER_PROTRUSION there too (protrusion > wall).
// Partitions, dividers and standoffs are clipped to the shell's mid-surface solid so their
// roots are buried in the walls and the floor. A rim fillet on the cavity side by chance
// (TRANSITION, 4.2.4). Sparse features: NON_CONCAVE wall (3, Fig. 3b) and bottom (4.4.2).
//
// Variants (mod 4): 0 bay with divider + standoffs; 1 bay without divider + windows;
// 2 bay with divider + standoffs + windows; 3 bay (divider by chance) + standoffs +
// windows, two window pairs.
#ifndef SHELLSEG_TESTS_GEN_FAMILIES_BATTERY_BAY_H_
#define SHELLSEG_TESTS_GEN_FAMILIES_BATTERY_BAY_H_

#include <cstdint>
#include <string>
#include <vector>

#include "tests/gen/shell_blocks.h"

namespace shellseg::gen {

// The bay's partition: across the cavity at x = x (normal along X), `thickness` thick at
// its top (drafted sides widen downwards), top at top_z; the bay lies on the side `side`.
struct BayPartition {
  int side = 1;
  double x = 20;
  double thickness = 1.5, top_z = 20, draft_rad = 0.015;
};

// A divider along X at y = y from the partition to the bay's end wall.
struct BayDivider {
  double y = 0;
  double thickness = 1.2, top_z = 16, draft_rad = 0.015;
};

// A vertical slit down from the partition top at y = y, `width` wide, `depth` deep.
struct SpringSlot {
  double y = 0, width = 1.4, depth = 4;
};

// A standoff on the floor at (x, y): radius, top at top_z, hex pocket of circumradius
// hex_radius and depth pocket_depth from its top.
struct HexStandoff {
  double x = 0, y = 0;
  double radius = 4, top_z = 12, hex_radius = 2.5, pocket_depth = 3;
};

// A rectangular window through the ±Y wall (side), centred at x = x, `width` along X,
// from top_z - height up to top_z.
struct SnapWindow {
  int side = 1;
  double x = 0, width = 8, height = 3, top_z = 25;
  double Perimeter() const { return 2 * (width + height); }
};

struct BatteryBayPlan {
  shell_blocks::ShellDims dims;
  BayPartition partition;
  bool has_divider = false;
  BayDivider divider;
  std::vector<SpringSlot> slots;
  std::vector<HexStandoff> standoffs;
  std::vector<SnapWindow> windows;
  double rim_inner_fillet = 0;  // rim / inner wall (TRANSITION, 4.2.4)
  double foot_fillet = 0;       // rib and standoff feet on the floor (0 = none)
  // Protrusion groups: the partition with its divider and slots, and one per standoff.
  int ExpectedGroups() const { return 1 + static_cast<int>(standoffs.size()); }
};
BatteryBayPlan PlanBatteryBay(int variant, uint32_t seed);

// Origins (the name every face of a feature starts with).
inline constexpr char kBayPartitionName[] = "battery bay partition";
inline constexpr char kBayDividerName[] = "battery bay divider";
std::string SpringSlotName(int index);  // "spring slot 0"
std::string StandoffName(int index);    // "hex standoff 0"
std::string WindowName(int index);      // "snap window 0"

}  // namespace shellseg::gen

#endif  // SHELLSEG_TESTS_GEN_FAMILIES_BATTERY_BAY_H_
