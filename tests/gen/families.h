// One function per family. Each builds variant `variant` from `seed` (its own Rng from
// (family, variant, seed)) and returns FinishPart(...) of its labeled shape.
// GEN-A: families_*.cc except the two below; GEN-B: families_outer.cc, families_rim.cc.
#ifndef SHELLSEG_TESTS_GEN_FAMILIES_H_
#define SHELLSEG_TESTS_GEN_FAMILIES_H_

#include <cstdint>

#include "absl/status/statusor.h"
#include "tests/gen/generator.h"

namespace shellseg::gen {

// GEN-A (families_box.cc, families_features.cc, families_step.cc, families_curved.cc,
// families_large.cc)
absl::StatusOr<LabeledPart> BuildOpenBox(int variant, uint32_t seed);
absl::StatusOr<LabeledPart> BuildRibsBosses(int variant, uint32_t seed);
absl::StatusOr<LabeledPart> BuildThroughHoles(int variant, uint32_t seed);
absl::StatusOr<LabeledPart> BuildStepWall(int variant, uint32_t seed);
absl::StatusOr<LabeledPart> BuildCurved(int variant, uint32_t seed);
absl::StatusOr<LabeledPart> BuildLarge(int variant, uint32_t seed);
// families_rim_details.cc (cable notches cut down from the rim, chamfered rims)
absl::StatusOr<LabeledPart> BuildRimDetails(int variant, uint32_t seed);
// families_freeform.cc (B-spline walls and domed bottom; plan in families_freeform.h)
absl::StatusOr<LabeledPart> BuildFreeform(int variant, uint32_t seed);
// families_wall_features.cc (corner screw bosses, gussets, snap hooks, wall-to-wall rib;
// plan in families_wall_features.h)
absl::StatusOr<LabeledPart> BuildWallFeatures(int variant, uint32_t seed);
// families_openings.cc (through openings larger than l_max: ball holes with or without a
// collar, U-slot buttons, bottom and wall windows; plan and labels in families_openings.h)
absl::StatusOr<LabeledPart> BuildLargeOpenings(int variant, uint32_t seed);
// families_outlines.cc (L, U, T, hexagon, octagon and notched footprints with a rib grid,
// gusseted bosses, a wall boss, snap hooks and floor holes; plan in families_outlines.h)
absl::StatusOr<LabeledPart> BuildOutlines(int variant, uint32_t seed);
// families_vents.cc (vent slot arrays, louvers, countersunk and counterbored screw holes,
// bosses, shallow recesses and raised features on the outer bottom; plan in
// families_vents.h)
absl::StatusOr<LabeledPart> BuildVents(int variant, uint32_t seed);
// families_sleeves.cc (parts open at both ends: tubes with keys and bosses, tubes on a
// collar at the foot or mid-height, display bezels; plan and labels in families_sleeves.h)
absl::StatusOr<LabeledPart> BuildSleeves(int variant, uint32_t seed);
// families_contoured_rim.cc (non-planar parting lines: sloped, stepped, cylindrical and
// saddle rims, cable dips, a domed bottom; plan and labels in families_contoured_rim.h)
absl::StatusOr<LabeledPart> BuildContouredRim(int variant, uint32_t seed);
// families_compartments.cc (trays divided by full-height partitions, a compartment open at
// the bottom, a tube through a slotted collar, partitions mixed with low ribs; plan and
// labels in families_compartments.h; on the block kit of families_outer.cc)
absl::StatusOr<LabeledPart> BuildCompartments(int variant, uint32_t seed);
// families_housing_details.cc (mounting ears raised or flush with the base, hinge knuckles,
// a cable gland boss, PCB card-guide rails, blends above r_max; plan and labels in
// families_housing_details.h; on the block kit of families_outer.cc)
absl::StatusOr<LabeledPart> BuildHousingDetails(int variant, uint32_t seed);
// families_battery_bay.cc (a battery bay walled off by a partition lower than the rim with
// spring-contact slots, hex-pocket standoffs, snap-fit windows below the rim; plan and
// labels in families_battery_bay.h; on the block kit of families_outer.cc)
absl::StatusOr<LabeledPart> BuildBatteryBay(int variant, uint32_t seed);
// families_handheld.cc (consumer handheld housings: a pillowed, fully rounded blank hollowed
// with MakeThickSolid, a tongue / groove / step rim, drafted ribs with rounded tops, conical
// screw bosses merged into the walls, a recessed battery door, chamfered button holes and
// a display window; plan and labels in families_handheld.h; on the block kit of
// families_outer.cc)
absl::StatusOr<LabeledPart> BuildHandheld(int variant, uint32_t seed);
// families_clips.cc (snap hooks on the floor and on the rim, latch windows, hinge knuckles,
// locating bosses with sockets or pins, crush-rib bosses with gussets, lids with a thumb
// recess and a finger-pull notch; plan and labels in families_clips.h; on the block kit
// of families_outer.cc)
absl::StatusOr<LabeledPart> BuildClips(int variant, uint32_t seed);
// families_revolved.cc (parts of revolution from a revolved wall profile: screw caps with
// a helical thread, knurls and a plug seal; cups with a bead, a stacking shoulder, a foot
// ring and handle lugs; bowls with a B-spline dish and knobs, both with a D-bored hub and
// radial ribs; plan and labels in families_revolved.h)
absl::StatusOr<LabeledPart> BuildRevolved(int variant, uint32_t seed);
// families_grids.cc (honeycomb and diagonal rib grids into the walls with lower cells,
// cored pads and bosses, speaker grilles in a flat or domed bottom region, rubber-foot
// recesses and a living-hinge V-groove in the outer bottom, blends above r_max, parts
// turned off +Z; plan and labels in families_grids.h; on the block kit of
// families_outer.cc)
absl::StatusOr<LabeledPart> BuildGrids(int variant, uint32_t seed);
// families_chamfered.cc (chamfers where the other families have rounds: chamfered
// corners and bottom edges hollowed with MakeThickSolid, ribs, bosses and standoffs with
// chamfered tops and roots, holes with chamfered edges; plan and labels in
// families_chamfered.h; on the block kit of families_outer.cc)
absl::StatusOr<LabeledPart> BuildChamfered(int variant, uint32_t seed);
// families_sloped_floor.cc (wedge housings: a floor inclined 3-8 deg to the flat rim
// along X, Y or a diagonal, vertical bosses and horizontal-topped ribs standing on it,
// holes drilled along +Z through it; plan and labels in families_sloped_floor.h; on the
// block kit of families_outer.cc)
absl::StatusOr<LabeledPart> BuildSlopedFloor(int variant, uint32_t seed);

// GEN-B (families_outer.cc: compiled when it exists, SHELLSEG_GEN_HAS_OUTER)
absl::StatusOr<LabeledPart> BuildOuterSparse(int variant, uint32_t seed);
absl::StatusOr<LabeledPart> BuildOuterRibs(int variant, uint32_t seed);
absl::StatusOr<LabeledPart> BuildFlange(int variant, uint32_t seed);
absl::StatusOr<LabeledPart> BuildConcaveBottom(int variant, uint32_t seed);
// GEN-B (families_rim.cc: compiled when it exists, SHELLSEG_GEN_HAS_RIM)
absl::StatusOr<LabeledPart> BuildRimStep(int variant, uint32_t seed);
absl::StatusOr<LabeledPart> BuildRimOpenStep(int variant, uint32_t seed);
absl::StatusOr<LabeledPart> BuildRimExtrudedRidge(int variant, uint32_t seed);
absl::StatusOr<LabeledPart> BuildRimDepressedRidge(int variant, uint32_t seed);

}  // namespace shellseg::gen

#endif  // SHELLSEG_TESTS_GEN_FAMILIES_H_
