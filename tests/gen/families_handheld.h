// Family handheld: consumer handheld housings (remote controls, meters, phones, game
// pads) built the way CAD users build them: a solid blank, every outer edge rounded, then
// hollowed through its top (the opening, +Z) with a wall of constant thickness t.
//  - the blank: a drafted rounded-rectangle footprint (sides drafted 1-5 deg about z = 0,
//    vertical corners rounded) whose closed face, the outer bottom in the recognizer's
//    frame, is pillowed: a shallow spherical dome (radius 350-900 mm) on most variants,
//    and the bottom edges rounded with a blend that runs into the dome. Radii lie below
//    r_max (6.5 mm, Params::fillet_max_radius_mm) on variants 0, 1 and above it on
//    variant 2 (3: by chance). Outer sides OUTER_WALL, the dome OUTER_BOTTOM, the corner
//    blends OUTER_WALL (both neighbours are), the bottom blend {OUTER_WALL, OUTER_BOTTOM}
//    (the paper leaves it ambiguous; labeled_shape.h BlendRoles);
//  - shelled with BRepOffsetAPI_MakeThickSolid through the top: the inner skin is the
//    offset of the outer one, so its rounds are r - t and a blend with r <= t vanishes (a
//    sharp inner edge). Where OCCT cannot hollow the blank (offsets of sphere/plane
//    blends), the same inner skin is built directly (sides offset by t, dome radius less
//    t, blends less t) and cut out of the blank: the same solid. Inner sides INNER_WALL,
//    the inner dome INNER_BOTTOM, inner corner blends INNER_WALL, the inner bottom blend
//    INNER_BOTTOM (4.3 intro: bottom > wall);
//  - a lip-and-groove joint on the rim, drafted like the walls: a tongue (an extruded
//    ridge between two ledges, 3 (4), 4.2.2), a groove (a depressed ridge between two
//    lands, 3 (5), 4.2.3) or a plain step (two rim faces of different heights and the
//    riser, 3 (2)). Every rim face TRANSITION, the transition type accordingly;
//  - ribs across the cavity from wall to wall, lower than the rim, drafted (thinner at the
//    top) with a rounded top (both top edges filleted) and root fillets by chance: the ray
//    along -n_f from a rib side meets its other side, an inner face (4.3.1 (3) drops it
//    from the walls, 4.3.4 (2)(a)): INNER_PROTRUSION, the top rounds too (4.3.4 (1):
//    edge-connected), the root fillets too (4.3 intro: protrusion > bottom > wall). Ribs
//    are clipped to the shell's mid-surface solid so their roots are buried in the shell;
//  - screw bosses with drafted (conical) sides merged into the ±Y walls at mid length,
//    their tops below the rim, a blind screw hole in the top: side, top and hole
//    INNER_PROTRUSION (4.3.4; the hole as the blind hole of inner_features.cc, 4.3.4 (1));
//  - through the bottom: a battery-door opening (perimeter above l_max,
//    Params::hole_max_perimeter_mm) inside a recess from the outside (the ledge the door
//    rests on): the opening's lining TRANSITION (families_openings.h convention: a large
//    through opening is kept as "a large through hole" by 4.1.5 (c) and its lining joins
//    the two skins at a free edge like the rim), the recess's ledge (concentric with the
//    dome: constant depth) and sides OUTER_BOTTOM (as the recesses of families_vents.h:
//    faces facing down with the bottom, sides a wall group touching neither flange nor
//    transition, 4.4.3.4 Step 6 (1)); button holes (round, perimeter below l_max) with an
//    outer-edge chamfer: THROUGH_HOLE (paper 3, holes; the chamfer is part of the
//    opening); a display window (rounded rectangle, perimeter above l_max): lining
//    TRANSITION (as the battery-door opening).
// Few, separate features: NON_CONCAVE wall (3, Fig. 3b) and bottom (4.4.2).
//
// Layout along X (the part's long axis): the bosses and ribs in the middle third, the
// openings in the two end bands, clear of the bottom blend and the corner blends.
// Variants (mod 4): 0 tongue, two ribs, bosses, buttons + display window; 1 groove, one
// rib, bosses, battery door + buttons; 2 step, bosses, battery door + window, large
// blends, flat bottom by chance; 3 tongue or groove, two ribs, bosses, buttons + window,
// large blends by chance.
#ifndef SHELLSEG_TESTS_GEN_FAMILIES_HANDHELD_H_
#define SHELLSEG_TESTS_GEN_FAMILIES_HANDHELD_H_

#include <cstdint>
#include <string>
#include <vector>

#include "core/face_type.h"
#include "tests/gen/shell_blocks.h"

namespace shellseg::gen {

enum class RimJoint { kTongue, kGroove, kStep };

// The rim joint: `outside` is the width of the outer ledge / land / lowered face from
// the outer wall, `width` the tongue's or groove's width, `height` the tongue's height,
// the groove's depth or the riser's height. Step: `outer_low` lowers the outer part.
struct RimJointPlan {
  RimJoint kind = RimJoint::kTongue;
  double outside = 0.8, width = 0.8, height = 1.5;
  bool outer_low = true;
};

// A rib across the cavity at x = x (normal along X): `thickness` at its top, drafted
// sides (widen downwards), top at top_z, both top edges rounded with top_round.
struct HandheldRib {
  double x = 0, thickness = 1.4, top_z = 12, draft_rad = 0.02, top_round = 0.4;
};

// A conical screw boss merged into the ±Y wall (side): axis at (x, y), top radius
// top_radius at top_z, sides drafted by draft_rad (wider at the foot), a blind hole of
// hole_radius and hole_depth from the top.
struct ScrewBoss {
  int side = 1;
  double x = 0, y = 0;
  double top_radius = 3, top_z = 12, draft_rad = 0.03, hole_radius = 1, hole_depth = 3;
};

// A round button hole through the bottom at (x, y) with an outer-edge chamfer, drilled
// from below the part up to top_z (above the inner skin over its disk).
struct ButtonHole {
  double x = 0, y = 0, radius = 3, chamfer = 0.5, top_z = 5;
  double Perimeter() const { return 2 * M_PI * radius; }
};

// A rounded rectangle on the floor plan: centre, half extents, corner radius.
struct PlanRoundRect {
  double cx = 0, cy = 0, hx = 10, hy = 10, corner = 2;
  double Perimeter() const { return 4 * (hx + hy) - (8 - 2 * M_PI) * corner; }
};

struct HandheldPlan {
  shell_blocks::ShellDims dims;  // outer corner radius, outer bottom blend, t, height
  double dome_radius = 0;        // 0: flat outer bottom
  bool large_blends = false;     // radii above r_max
  RimJointPlan joint;
  std::vector<HandheldRib> ribs;
  double root_fillet = 0;  // rib and boss roots (0 = none)
  std::vector<ScrewBoss> bosses;
  std::vector<ButtonHole> buttons;
  bool has_window = false;
  PlanRoundRect window;
  bool has_door = false;
  PlanRoundRect door;         // the opening
  double ledge = 2;           // recess beyond the opening on every side
  double recess_depth = 1;    // from the outer bottom, along the dome's normal
  TransitionType Transition() const;
  // One group per rib and per boss (they are apart).
  int ExpectedGroups() const { return static_cast<int>(ribs.size() + bosses.size()); }
};
HandheldPlan PlanHandheld(int variant, uint32_t seed);
// Height of the inner skin of the bottom (inner dome, or the flat inner bottom at z = t)
// at distance rho from the part's axis, inside the bottom blend.
double InnerSkinZ(const HandheldPlan& plan, double rho);

// Origins (the name every face of a feature starts with).
std::string HandheldRibName(int index);    // "handheld rib 0"
std::string ScrewBossName(int index);      // "screw boss 0"
std::string ButtonHoleName(int index);     // "button hole 0"
inline constexpr char kDisplayWindowName[] = "display window";
inline constexpr char kBatteryDoorName[] = "battery door opening";
inline constexpr char kDoorRecessName[] = "battery door recess";
inline constexpr char kRimJointName[] = "rim joint";

}  // namespace shellseg::gen

#endif  // SHELLSEG_TESTS_GEN_FAMILIES_HANDHELD_H_
