// Family wall_features: the features of real injection-molded enclosures that sit ON the
// inner walls of a box shell (box_shell.h), which ribs_bosses (free-standing ribs and
// bosses) does not have:
//  - screw bosses merged into the inner vertical corners (a cylinder fused into both
//    walls of a corner, from the floor to below or up to the rim, with a blind hole);
//  - gussets: triangular ribs joining an inner wall and the floor, several along a wall;
//  - snap-fit hooks: a cantilever tongue with a barb (a wedge) at its tip, either standing
//    on the floor in front of a wall or hanging from a pad on the wall;
//  - a wall-to-wall rib across the cavity (Y direction), meeting both long (±Y) walls.
// Labels by construction (paper 4.3): every face of a feature INNER_PROTRUSION, the blind
// hole's faces too (4.3.4 (1): they join the boss's group), foot fillets INNER_PROTRUSION
// (4.3 intro: protrusion > bottom > wall, via BlendRoles); the inner walls stay
// INNER_WALL (also behind a hook, and the corner fillets above a boss), the floor
// INNER_BOTTOM, the outer skin OUTER_WALL / OUTER_BOTTOM, the rim TRANSITION. Every
// feature but the flush corner bosses of variant 2 stays at least 1 mm below the rim and
// its fillets (clear of the transition). A flush boss's top lies in the rim plane and is
// one face with the rim, so it is TRANSITION (the rim, 4.2.4); its side and its hole
// (which now opens in the rim) stay INNER_PROTRUSION.
//
// Variants (mod 4): 0 corner bosses + gussets (boss feet filleted by chance), 1 snap hooks
// + wall rib, 2 all of them with the bosses flush with the rim, 3 all of them (bosses
// below the rim) with fillets at every foot on the floor.
#ifndef SHELLSEG_TESTS_GEN_FAMILIES_WALL_FEATURES_H_
#define SHELLSEG_TESTS_GEN_FAMILIES_WALL_FEATURES_H_

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "tests/gen/box_shell.h"
#include "tests/gen/inner_features.h"

namespace shellseg::gen {

// One of the four side walls: the ±X walls (x_wall) or the ±Y walls.
struct WallSide {
  bool x_wall = true;
  int sign = 1;
  std::string Name() const;  // "+X", "-Y", ...
};

// A triangular rib in the corner between a wall and the floor (profile in the plane
// normal to the wall: vertical edge on the wall up to top_z, a short flat top `land`
// wide, a hypotenuse down to the floor `leg` in front of the wall).
struct GussetSpec {
  WallSide wall;
  double along = 0;      // centre along the wall (y for an X wall, x for a Y wall)
  double thickness = 1;  // across, along the wall
  double top_z = 10;     // height where it meets the wall
  double leg = 8;        // reach on the floor from the wall (at floor height)
  double land = 1;       // flat top width
};

// A snap-fit hook: a cantilever tongue parallel to a wall, `gap` in front of it, with a
// barb on its cavity side at the free tip. Floor-standing: the tongue stands on the floor
// (clear of the wall/floor fillet) up to tip_z, the barb's catch face faces down.
// Wall-hanging: a pad on the wall from pad_z0 to pad_z1 carries the tongue, which hangs
// down to tip_z; the barb's catch face faces up.
struct SnapHookSpec {
  WallSide wall;
  bool hanging = false;
  double along = 0;
  double width = 6;            // along the wall
  double tongue_thickness = 1.2;
  double gap = 1.5;            // between the tongue's back and the wall (at its lowest point)
  double tip_z = 15;           // free end of the tongue
  double pad_z0 = 0, pad_z1 = 0;  // hanging only
  double barb_depth = 1;       // how far the barb stands off the tongue
  double barb_height = 2.5;    // along the tongue, catch face to tip
  std::string Name() const;
};

struct WallFeaturesPlan {
  BoxShellParams box;
  std::vector<BossSpec> corner_bosses;  // hole_radius > 0 always (screw bosses)
  // The bosses rise to the rim: their tops join the rim face (TRANSITION), their blind
  // holes open in the rim and are protrusion groups of their own.
  bool flush_bosses = false;
  std::vector<GussetSpec> gussets;
  std::vector<SnapHookSpec> hooks;
  std::optional<RibSpec> wall_rib;      // along Y (along_x false), wall to wall
  bool full_height_rib = false;         // the rib rises to just below the rim
  double foot_fillet = 0;               // radius of the feet on the floor (0 = none)
  bool fillet_boss_feet_only = false;   // foot fillets only where bosses meet the floor
  // Protrusion groups: one per feature, plus one per blind hole opening in the rim.
  int ExpectedGroups() const {
    return static_cast<int>(corner_bosses.size() * (flush_bosses ? 2 : 1) + gussets.size() +
                            hooks.size()) +
           (wall_rib.has_value() ? 1 : 0);
  }
};
WallFeaturesPlan PlanWallFeatures(int variant, uint32_t seed);

// Origins of the feature faces (the name every face of the feature carries, followed by
// qualifiers such as ", blind hole" or " (buried in the wall)").
std::string GussetName(const GussetSpec& g);
std::string CornerBossName(const BossSpec& b);  // MakeBoss's naming: "boss at (x,y)"
std::string WallRibName(const RibSpec& r);      // MakeRib's naming

}  // namespace shellseg::gen

#endif  // SHELLSEG_TESTS_GEN_FAMILIES_WALL_FEATURES_H_
