// Family revolved: parts of revolution, the most common molded parts after boxes (screw
// caps, cups, buckets, bowls, knobs), whose B-rep differs from every other family's: full
// 360-degree faces with seam edges (cylinders, cones, tori, surfaces of revolution of a
// B-spline profile), few planes, circles everywhere, and face centroids on the axis, off
// the face. Built the way CAD users build them: a drafted wall profile (outer skin, rim,
// inner skin, closed along the axis) revolved with BRepPrimAPI_MakeRevol, each profile
// edge giving one face (its role from the edge, through MakeRevol's Generated history),
// then features fused or cut and clipped to the shell's mid-surface solid. The cavity
// opens along +Z (rim at the top), as in every family.
//  - outer skin: the bottom (a disc, a B-spline dish, or a sunken disc inside a foot
//    ring) OUTER_BOTTOM, the drafted skirt / wall cone OUTER_WALL (paper 3); the torus
//    blending them {OUTER_WALL, OUTER_BOTTOM} (the paper orders no outer pair, as
//    BlendRoles);
//  - rim: the annulus (or the rolled bead) joining the inner and outer wall: TRANSITION
//    (3: "a face that directly connects to inner and outer wall faces"; 4.2.4), SIMPLE (a
//    bead's cross section is one arc, Fig. 2a: "a line and arcs");
//  - inner skin: the wall cone INNER_WALL (4.3.1 (1): convex edge to the rim), the bottom
//    INNER_BOTTOM (4.3.2), the torus between them INNER_BOTTOM (4.3: bottom > wall);
//  - screw cap (variant 0): an internal thread, a helical rib swept along a helix on the
//    inner skirt (BRepOffsetAPI_MakePipeShell, the profile kept in the axis plane by a
//    fixed binormal; where OCCT's sweep or fuse fails, stacked ring ribs of the same
//    profile, origin "thread ring"), its root buried in the skirt: INNER_PROTRUSION (3: "the
//    remaining faces"; 4.3.4 (2)(a): the ray along -n_f from a flank meets the other
//    flank or the skirt); a plug-seal ring standing on the inner bottom (two cylinders and
//    its top) INNER_PROTRUSION (4.3.4); knurl ribs on the outer skirt (24-40 small
//    vertical ribs, clear of the rim and of the top blend, so the skirt stays one face
//    round them) OUTER_PROTRUSION (4.4.5.2: the ray along -n_f from a rib face meets the
//    rib or the skirt, outer faces). The ribs do not partition the skirt into regions
//    (3, Fig. 3a's condition), so the outer wall stays NON_CONCAVE;
//  - cup / bucket (variant 1): a steep drafted cone; a rolled bead rim; a stacking
//    shoulder, the inner wall stepping in (the lower wall thicker, the outer cone
//    straight): upper wall INNER_WALL, the ledge and the lower wall INNER_STEP_WALL (3,
//    Fig. 1b; 4.3.3; the ledge as families_step.cc's); a foot ring, the wall continued
//    below the bottom: its foot OUTER_BOTTOM, its inner side OUTER_WALL (the concave wall
//    faces of 4.4.2 (5)) and the sunken bottom inside it OUTER_BOTTOM, the bottom type
//    CONCAVE (3, Fig. 3c; as families_outer.cc's concave_bottom); two handle lugs on the
//    outer wall below the bead, OUTER_PROTRUSION (4.4.5.2), each with a pin hole through
//    it, THROUGH_HOLE (3: holes; perimeter far below l_max);
//  - bowl (variant 2): the bottom a flat centre and round it a B-spline dish of revolution
//    (horizontal at the centre) blending tangentially into a flared cone, the inner dish
//    its normal offset, both OUTER_BOTTOM / INNER_BOTTOM; a hub at
//    the axis with a D-shaped blind bore, radial ribs from the hub to the wall: every
//    face of hub, bore and ribs INNER_PROTRUSION (4.3.4 (1): the blind bore joins the
//    hub's group, the ribs are edge-connected to it: one group);
//  - knob (variant 3): a flat top, a torus blend into a near-cylindrical skirt, hub with a
//    D-bore and radial ribs as the bowl, grip ribs on the skirt by chance (as the knurl).
// Every feature stays a few mm clear of the blends and of the rim, so no face is in doubt.
#ifndef SHELLSEG_TESTS_GEN_FAMILIES_REVOLVED_H_
#define SHELLSEG_TESTS_GEN_FAMILIES_REVOLVED_H_

#include <cstdint>
#include <string>

namespace shellseg::gen {

enum class RevolvedKind { kScrewCap = 0, kCup = 1, kBowl = 2, kKnob = 3 };

// Radii are at z = 0 of the outer skin's wall line r = radius + z tan(draft_rad) (the
// line the skirt lies on, extended down to the bottom plane).
struct RevolvedPlan {
  RevolvedKind kind = RevolvedKind::kScrewCap;
  double thickness = 2, height = 20, radius = 20, draft_rad = 0.02;
  double corner_radius = 0;  // outer bottom blend (cap, knob); 0 = none
  // Screw cap.
  bool has_thread = false;
  double thread_z0 = 0, thread_pitch = 3, thread_turns = 1.5, thread_depth = 0.8;
  bool has_plug_ring = false;
  double plug_radius = 10, plug_width = 1, plug_height = 3;  // plug_radius: outer side
  // Knurl / grip ribs on the outer skirt (cap, knob): count, width, radial height, z span.
  int knurl_ribs = 0;
  double knurl_width = 1, knurl_height = 0.6, knurl_z0 = 3, knurl_z1 = 12;
  // Cup.
  double bead_radius = 0;       // rolled bead at the rim (0 = flat rim)
  double shoulder_z = 0, shoulder_width = 0;  // inner step (0 = none)
  double foot_height = 0;       // foot ring below the sunken bottom (0 = none)
  double foot_width = 2;
  int lugs = 0;
  double lug_width = 8, lug_length = 6, lug_height = 6, lug_z = 30, lug_hole_radius = 1.5;
  // Bowl: the dish meets the wall cone at (dish_radius, dish_height).
  double dish_radius = 0, dish_height = 0, dish_flat = 10;  // flat centre's radius
  // Bowl, knob: the hub at the axis with a D-shaped blind bore, radial ribs.
  bool has_hub = false;
  double hub_radius = 4, hub_top_z = 10, bore_radius = 2, bore_flat = 0.5, bore_depth = 5;
  int radial_ribs = 0;
  double rib_thickness = 1.2, rib_top_z = 8;

  double RimZ() const { return height; }
  double OuterRadiusAt(double z) const;
  double InnerRadiusAt(double z) const;  // the upper inner wall
  double LugHolePerimeter() const;
  // Inner protrusion groups (thread or each ring, plug ring, hub with bore and ribs) plus
  // outer ones (each knurl rib, each lug).
  int ExpectedGroups() const;
};
RevolvedPlan PlanRevolved(int variant, uint32_t seed);

// Origins (the name every face of a feature starts with).
inline constexpr char kThreadName[] = "thread";              // "thread (helical rib)" / "thread ring k"
inline constexpr char kPlugRingName[] = "plug-seal ring";
inline constexpr char kKnurlName[] = "knurl rib";            // "knurl rib k"
inline constexpr char kBeadName[] = "rolled bead";
inline constexpr char kLedgeName[] = "stacking shoulder";   // ledge and lower wall
inline constexpr char kFootName[] = "foot ring";
inline constexpr char kLugName[] = "handle lug";             // "handle lug k", "... hole"
inline constexpr char kHubName[] = "hub";                    // hub, "hub D-bore"
inline constexpr char kRadialRibName[] = "radial rib";       // "radial rib k"

}  // namespace shellseg::gen

#endif  // SHELLSEG_TESTS_GEN_FAMILIES_REVOLVED_H_
