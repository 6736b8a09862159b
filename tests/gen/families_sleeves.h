// Family sleeves: parts open at both ends (sleeves, tubes, collars, bezels and picture
// frames), which the paper's method reads wrongly because it assumes a shell with a bottom
// (4.1: the inner side is a cavity closed below, 4.1.4 (2) finds it by an up-facing face
// that sees the sky). No other family has them.
//
// Reading, from mould design. The mould opens along the tube axis (+Z, the generator's
// convention): one half forms the bore and the end seen from +Z, the other the outside and
// the end facing -Z. With no bottom the cavity of the shell is the bore itself, so:
//  - the bore walls are the inner skin: INNER_WALL (paper 3: "faces on the side wall");
//    keys or ribs standing in the bore are INNER_PROTRUSION (3: "the remaining faces"),
//    one protrusion group each (4.3.4);
//  - the outside of the tube is the outer skin: OUTER_WALL (3, Fig. 1c), a boss standing
//    out of it OUTER_PROTRUSION (4.4.5);
//  - the end face on the opening side (+Z) joins the inner and the outer skin at the
//    free edge of the shell, as a box's rim does: TRANSITION (simple transition, Fig. 2a);
//  - the end face facing away from the opening (-Z) is the outer skin seen from below, the
//    shell's bottom shrunk to a ring: OUTER_BOTTOM (4.1.1 makes it a candidate outer face;
//    4.4.1 Region II, θ_f > 170°). A key's end lying in that plane is part of it (the same
//    mould face forms both; the two are one face);
//  - a collar plate round the tube's foot is the part's base, outer skin throughout: its
//    underside (one face with the tube's far end) faces away from the opening and is the
//    bottom, OUTER_BOTTOM (as above). Its rim and its top are OUTER_WALL: outer faces in
//    Region I of 4.4.1 (θ_f <= 90° + ε) whose rays escape (C5 < 5), which 4.4.1 makes
//    outer wall. Neither is FLANGE: the paper's flange lies between the outer wall and the
//    transition (3) and is found below a transition face or above an outer bottom face
//    across a small gap (4.4.3.3 (A)/(B)); the collar meets neither (the transition is
//    the tube's other end). A fillet at the root of its top is OUTER_WALL (both
//    neighbours are);
//  - a collar at mid-height stands out of the outer wall with outer wall above and below
//    it: a girdle, as the girdle ribs of outer_ribs, so all its faces (top, rim, underside,
//    root fillet) are OUTER_PROTRUSION (4.4.5; 4.4.5 (5) for the fillet), one group. The
//    tube's far end ring stays the bottom;
//  - a display bezel or picture frame is a rectangular ring frame with a narrow lip at its
//    front (-Z) round a large window and no bottom. Frame and lip are a box shell whose
//    bottom is the lip: outer sides OUTER_WALL, front OUTER_BOTTOM, inner sides
//    INNER_WALL, the lip's back INNER_BOTTOM, the back edge TRANSITION, and the window's
//    lining (perimeter far above l_max) TRANSITION by the large-opening convention of
//    families_openings.h (4.1.5 (c) keeps its loop as "a large through hole").
// Every wall is drafted 1-4° so the part releases along +Z (outer and bore skins widen
// going up, a constant thickness). Keys and bosses are clipped to the wall's mid-surface
// before they are fused, so no face of theirs is left coplanar with a skin face.
//
// Variants (mod 4): 0 a round or rectangular tube open at both ends with 2-4 keys in the
// bore (from the -Z end to below the +Z end) and 0-2 outside bosses; 1 a rectangular tube
// on a collar plate at its foot (root fillet by chance); 2 a round or rectangular tube with
// a collar at mid-height, keys and a boss by chance; 3 a display bezel (rectangular frame
// with a lip round a window, edges by chance).
#ifndef SHELLSEG_TESTS_GEN_FAMILIES_SLEEVES_H_
#define SHELLSEG_TESTS_GEN_FAMILIES_SLEEVES_H_

#include <cstdint>
#include <string>
#include <vector>

#include "tests/gen/shell_blocks.h"

namespace shellseg::gen {

enum class SleeveShape { kRound, kRectangular };
enum class CollarPlace { kNone, kFoot, kMidHeight };

// A key (axial rib) in the bore: at polar angle `angle_rad` (round tubes) or on the
// middle of a side (rectangular: angle 0, π/2, π, 3π/2 = +X, +Y, -X, -Y), from z = 0 to
// `top_z`, standing `depth` out of the bore at z = 0, `width` wide.
struct SleeveKey {
  double angle_rad = 0;
  double width = 2;
  double depth = 1.5;
  double top_z = 20;
};

// A round boss on the outside: axis horizontal at polar angle `angle_rad` and height z,
// reaching `reach` out of the outer wall.
struct SleeveBoss {
  double angle_rad = 0;
  double z = 10;
  double radius = 2.5;
  double reach = 3;
};

struct SleevesPlan {
  SleeveShape shape = SleeveShape::kRound;
  bool bezel = false;          // variant 3: frame with a lip, `tube` its outer plan
  // The outer skin: round tubes use tube.half_x as the radius at z = 0 (corner_radius
  // unused); the draft of every wall is tube.draft_rad.
  shell_blocks::Plan tube;
  double height = 40;          // the part's Z extent (the tube's length)
  double thickness = 2;
  CollarPlace collar = CollarPlace::kNone;
  shell_blocks::Plan collar_plan;  // rectangular collar plate round the tube
  double collar_z0 = 0, collar_thickness = 3;
  double collar_root_fillet = 0;   // fillet between the tube's outside and the collar top
  std::vector<SleeveKey> keys;
  std::vector<SleeveBoss> bosses;
  // Bezel: lip width beyond the frame's inner wall, the front edge fillet (outer bottom
  // radius) and the back edge's inner fillet (TRANSITION, 4.2.4).
  double lip_width = 5;
  double front_radius = 0;
  double rim_inner_fillet = 0;
  // Outer radius (round) or half extents (rectangular) of the outer skin at height z.
  double OuterHalfX(double z) const;
  double OuterHalfY(double z) const;
  // Protrusion groups: one per key and per boss, and the collar at mid-height.
  int ExpectedGroups() const {
    return static_cast<int>(keys.size() + bosses.size()) +
           (collar == CollarPlace::kMidHeight ? 1 : 0);
  }
};
SleevesPlan PlanSleeves(int variant, uint32_t seed);

// Origins (the name every face of a feature starts with).
std::string KeyName(int index);   // "bore key 1"
std::string SleeveBossName(int index);  // "outside boss 0"

}  // namespace shellseg::gen

#endif  // SHELLSEG_TESTS_GEN_FAMILIES_SLEEVES_H_
