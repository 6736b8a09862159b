// Checks of the handheld family (families_handheld.h): the plans give every variant its
// features within the limits the labels rely on (radii on both sides of r_max, inner
// blends that vanish, joints narrower than the wall, ribs and bosses below the rim and
// apart, openings clear of the blends, the buttons below l_max, door and window above it),
// and the parts are valid, closed, fully labeled solids hollowed by MakeThickSolid in
// which every planned feature has the types the header gives it. Geometry is used only to
// verify labels made from the history.
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include <TopoDS.hxx>

#include "core/params.h"
#include "gtest/gtest.h"
#include "tests/gen/families_handheld.h"
#include "tests/gen/generator.h"
#include "tests/gen/part_checks.h"

namespace shellseg::gen {
namespace {

using testing::ExpectFeature;
using testing::FaceMapOf;
using testing::FacesWithPrefix;
using testing::GeometryOf;
using T = FaceType;

constexpr uint32_t kSeeds[] = {7, 1};
constexpr int kVariants = 4;
constexpr uint32_t kPlanSeeds = 40;
constexpr char kFamily[] = "handheld";

// Whether the rounded rectangle stays `margin` clear of the inner bottom blend (whose
// outer offset reaches bottom_radius in from the inner wall) and inside the square the
// inner corner arcs leave, so every point is that far from the rounded wall.
void ExpectClearOfBlends(const HandheldPlan& plan, const PlanRoundRect& r, double margin) {
  const shell_blocks::ShellDims& d = plan.dims;
  const double t = d.thickness;
  const double ihx = shell_blocks::HalfExtentAt(d.plan.half_x, d.plan, t, t);
  const double ihy = shell_blocks::HalfExtentAt(d.plan.half_y, d.plan, t, t);
  const double e = std::max(d.bottom_radius + margin, d.plan.corner_radius - t);
  EXPECT_LT(std::abs(r.cx) + r.hx, ihx - e + 1e-9);
  EXPECT_LT(std::abs(r.cy) + r.hy, ihy - e + 1e-9);
  EXPECT_GT(std::abs(r.cx) - r.hx, 0.29 * ihx) << "clear of the ribs and bosses";
}

TEST(HandheldTest, PlansGiveEveryVariantItsFeaturesWithinTheLimits) {
  const Params params;
  const double r_max = params.fillet_max_radius_mm, l_max = params.hole_max_perimeter_mm;
  std::map<std::string, int> seen;
  for (uint32_t seed = 1; seed <= kPlanSeeds; ++seed) {
    for (int v = 0; v < kVariants; ++v) {
      SCOPED_TRACE("variant " + std::to_string(v) + " seed " + std::to_string(seed));
      const HandheldPlan plan = PlanHandheld(v, seed);
      const shell_blocks::ShellDims& d = plan.dims;
      const double t = d.thickness;
      // Blends: the large ones above r_max on the outside, inner offsets on both sides.
      if (v == 2) { EXPECT_TRUE(plan.large_blends); }
      if (v < 2) { EXPECT_FALSE(plan.large_blends); }
      if (plan.large_blends) {
        EXPECT_GT(d.plan.corner_radius, r_max);
        EXPECT_GT(d.bottom_radius, r_max);
        ++seen[d.plan.corner_radius - t > r_max ? "inner corner > r_max" : "inner corner < r_max"];
      } else {
        EXPECT_LT(d.plan.corner_radius, r_max);
        EXPECT_LT(d.bottom_radius, r_max);
        EXPECT_GT(d.plan.corner_radius - t, 1.4) << "the inner corner keeps a round";
        if (d.bottom_radius <= t) ++seen["inner bottom blend vanishes"];
      }
      if (plan.dome_radius > 0) {
        ++seen["dome"];
        // Shallow: the sag at the footprint's corner at most a fifth of the height.
        const double r2 = d.plan.half_x * d.plan.half_x + d.plan.half_y * d.plan.half_y;
        EXPECT_LE(r2 / (2 * plan.dome_radius), 0.2 * d.height + 1e-9);
      } else {
        ++seen["flat"];
        EXPECT_EQ(v, 2) << "only variant 2 may have a flat bottom";
      }
      // The joint: tongue and groove narrower than the wall (so than d_w) and inside it.
      const RimJointPlan& j = plan.joint;
      const TransitionType tt = plan.Transition();
      if (v == 0) { EXPECT_EQ(tt, TransitionType::kExtrudedRidge); }
      if (v == 1) { EXPECT_EQ(tt, TransitionType::kDepressedRidge); }
      if (v == 2) { EXPECT_EQ(tt, TransitionType::kStep); }
      if (v == 3) ++seen[tt == TransitionType::kExtrudedRidge ? "3:tongue" : "3:groove"];
      EXPECT_GT(j.outside, 0.1 * t);
      EXPECT_LT(j.outside + j.width, 0.95 * t);
      EXPECT_LT(j.width, params.ridge_max_width_mm);
      EXPECT_GE(j.height, 0.8);
      // Ribs: below the joint, apart from the bosses, a real rounded top.
      EXPECT_EQ(plan.ribs.size(), v == 2 ? 0u : v == 1 ? 1u : 2u);
      for (const HandheldRib& r : plan.ribs) {
        EXPECT_LE(r.top_z, d.height - j.height - 1.9);
        EXPECT_GE(r.top_z, t + 6);
        EXPECT_GT(r.draft_rad, 0);
        EXPECT_GT(r.top_round, 0.25 * r.thickness);
        EXPECT_LT(r.top_round, 0.5 * r.thickness) << "the top stays a face";
        for (const ScrewBoss& b : plan.bosses) {
          const double foot = b.top_radius + b.top_z * std::tan(b.draft_rad);
          const double rib_foot = r.thickness / 2 + r.top_z * std::tan(r.draft_rad);
          EXPECT_GT(std::abs(r.x - b.x), foot + rib_foot + plan.root_fillet * 2 + 0.5);
        }
      }
      if (plan.ribs.size() == 2) { EXPECT_LT(plan.ribs[0].x * plan.ribs[1].x, 0); }
      // Bosses: a pair merged into the ±Y walls, tops below the joint, blind holes inside.
      ASSERT_EQ(plan.bosses.size(), 2u);
      for (const ScrewBoss& b : plan.bosses) {
        const double wall = shell_blocks::HalfExtentAt(d.plan.half_y, d.plan, t, b.top_z);
        EXPECT_GT(b.side * b.y + b.top_radius, wall + 0.4 * b.top_radius) << "merged";
        EXPECT_LT(b.side * b.y, wall) << "axis inside the cavity";
        EXPECT_LT(b.hole_radius + b.hole_depth * std::tan(b.draft_rad), wall - b.side * b.y)
            << "the hole stays off the wall";
        EXPECT_LE(b.top_z, d.height - j.height - 1.9);
        EXPECT_GE(b.top_z - b.hole_depth, t + 2.9);
      }
      // Openings: buttons below l_max, door and window above it, all clear of the blends.
      EXPECT_EQ(plan.has_window, v != 1);
      EXPECT_EQ(plan.has_door, v == 1 || v == 2);
      EXPECT_EQ(plan.buttons.empty(), v == 2);
      if (plan.has_window) {
        EXPECT_GT(plan.window.Perimeter(), 1.1 * l_max);
        ExpectClearOfBlends(plan, plan.window, 3.9);
      }
      if (plan.has_door) {
        EXPECT_GT(plan.door.Perimeter(), 1.1 * l_max);
        EXPECT_GE(plan.ledge, 1.5);
        EXPECT_LE(plan.recess_depth, 0.5 * t);
        PlanRoundRect recess = plan.door;
        recess.hx += plan.ledge;
        recess.hy += plan.ledge;
        ExpectClearOfBlends(plan, recess, 3.9);
      }
      if (plan.has_door && plan.has_window) {
        EXPECT_LT(plan.door.cx * plan.window.cx, 0) << "opposite bands";
      }
      for (const ButtonHole& h : plan.buttons) {
        EXPECT_LT(h.Perimeter(), 0.5 * l_max);
        // The drill goes through: it ends above the inner skin over the whole disk.
        EXPECT_GE(h.top_z, InnerSkinZ(plan, std::hypot(h.x, h.y) + h.radius) + 0.9);
        EXPECT_LT(h.chamfer, 0.4 * t);
        PlanRoundRect r{h.x, h.y, h.radius, h.radius, h.radius};
        ExpectClearOfBlends(plan, r, 3.9);
        if (plan.has_window) { EXPECT_LT(h.x * plan.window.cx, 0); }
        if (plan.has_door) { EXPECT_LT(h.x * plan.door.cx, 0); }
      }
      for (size_t k = 1; k < plan.buttons.size(); ++k) {
        EXPECT_GT(std::abs(plan.buttons[k].y - plan.buttons[k - 1].y),
                  2 * plan.buttons[k].radius + 3);
      }
    }
  }
  for (const char* key : {"inner corner > r_max", "inner corner < r_max",
                          "inner bottom blend vanishes", "dome", "flat", "3:tongue",
                          "3:groove"}) {
    EXPECT_GT(seen[key], 0) << key;
  }
}

TEST(HandheldTest, PartsAreValidLabeledSolidsWithEveryPlannedFeature) {
  int chamfered = 0, root_fillets = 0;
  for (uint32_t seed : kSeeds) {
    for (int v = 0; v < kVariants; ++v) {
      const HandheldPlan plan = PlanHandheld(v, seed);
      const LabeledPart* part = testing::CachedPart(kFamily, v, seed);
      ASSERT_NE(part, nullptr);
      SCOPED_TRACE(part->name + " seed " + std::to_string(seed));
      testing::ExpectWellFormed(*part);  // BRepCheck, one closed solid, every face labeled
      testing::ExpectJsonRoundTrip(*part);
      EXPECT_EQ(part->transition, plan.Transition());
      EXPECT_EQ(part->outer_bottom, ConcavityType::kNonConcave);
      EXPECT_EQ(part->outer_wall, ConcavityType::kNonConcave);
      const TopTools_IndexedMapOfShape faces = FaceMapOf(*part);
      const double t = plan.dims.thickness;

      // Hollowed by MakeThickSolid: the inner skin is made of offset twins of the outer.
      EXPECT_FALSE(FacesWithPrefix(*part, "inner offset of").empty());
      // The inner bottom blend exists exactly when the outer one is thicker than t
      // (an r - t round; at r <= t it vanishes into a sharp edge).
      int inner_bottom_blends = 0;
      for (const FaceLabel& l : part->faces) {
        inner_bottom_blends += l.fillet && testing::IsExactly(l, T::kInnerBottom) &&
                               testing::StartsWith(l.origin, "inner offset of");
      }
      if (plan.dims.bottom_radius <= t) { EXPECT_EQ(inner_bottom_blends, 0); }

      // Rim joint: its faces are transition faces.
      ExpectFeature(*part, kRimJointName, T::kTransition,
                    plan.joint.kind == RimJoint::kStep ? 2 : 3);
      for (size_t i = 0; i < plan.ribs.size(); ++i) {
        const std::string name = HandheldRibName(static_cast<int>(i));
        ExpectFeature(*part, name, T::kInnerProtrusion, 3);  // two sides, top
      }
      for (size_t i = 0; i < plan.bosses.size(); ++i) {
        const std::string name = ScrewBossName(static_cast<int>(i));
        ExpectFeature(*part, name + ":", T::kInnerProtrusion, 2);            // side, top
        ExpectFeature(*part, name + " screw hole", T::kInnerProtrusion, 2);  // bore, floor
        for (int f : FacesWithPrefix(*part, name + ":")) {
          const testing::FaceGeometry g = GeometryOf(TopoDS::Face(faces(f + 1)));
          EXPECT_GT(std::abs(g.centroid.Y()), plan.dims.plan.half_y / 2) << "at the wall";
        }
      }
      if (plan.has_window) ExpectFeature(*part, kDisplayWindowName, T::kTransition, 4);
      if (plan.has_door) {
        ExpectFeature(*part, kBatteryDoorName, T::kTransition, 4);
        ExpectFeature(*part, kDoorRecessName, T::kOuterBottom, 5);  // 4 sides, ledge
      }
      for (size_t i = 0; i < plan.buttons.size(); ++i) {
        ExpectFeature(*part, ButtonHoleName(static_cast<int>(i)), T::kThroughHole, 1);
      }
      if (!FacesWithPrefix(*part, "button hole chamfer").empty()) ++chamfered;
      // Every rib / boss root fillet and rib top round is an inner protrusion.
      for (const FaceLabel& l : part->faces) {
        if (l.fillet && testing::Accepts(l, T::kInnerProtrusion)) {
          EXPECT_TRUE(testing::IsExactly(l, T::kInnerProtrusion)) << l.origin;
        }
      }
      if (plan.root_fillet > 0 &&
          testing::CountExactly(*part, T::kInnerProtrusion, /*fillet_only=*/true) >
              static_cast<int>(2 * plan.ribs.size())) {
        ++root_fillets;
      }
      EXPECT_EQ(static_cast<int>(part->protrusion_groups.size()), plan.ExpectedGroups());
      // Nothing else is a through hole or a protrusion; no outer protrusion at all.
      for (size_t i = 0; i < part->faces.size(); ++i) {
        const FaceLabel& l = part->faces[i];
        EXPECT_EQ(testing::Accepts(l, T::kThroughHole),
                  testing::StartsWith(l.origin, "button hole"))
            << "face " << i << " " << l.origin;
        if (!l.fillet) {
          const bool inner = testing::StartsWith(l.origin, "handheld rib") ||
                             testing::StartsWith(l.origin, "screw boss");
          EXPECT_EQ(testing::Accepts(l, T::kInnerProtrusion), inner)
              << "face " << i << " " << l.origin;
        }
        EXPECT_FALSE(testing::Accepts(l, T::kOuterProtrusion)) << "face " << i << " " << l.origin;
      }
    }
  }
  EXPECT_GT(chamfered, 0) << "some part has chamfered button holes";
  EXPECT_GT(root_fillets, 0) << "some part has root fillets";
}

// The drills of the button holes pierce the domed bottom: each hole is its bore alone
// (and its chamfer), no end face of the drill left inside the part. Seeds where the inner
// dome rose above a drill of fixed height: handheld-1 seed 17 (sealed floors under two
// buttons, slivers under two), handheld-0 seed 19 (slivers of the drill's end face).
TEST(HandheldTest, ButtonHolesPierceTheDomedBottom) {
  for (const auto& [v, seed] : {std::pair<int, uint32_t>{1, 17}, {0, 19}}) {
    const HandheldPlan plan = PlanHandheld(v, seed);
    ASSERT_FALSE(plan.buttons.empty());
    const LabeledPart* part = testing::CachedPart(kFamily, v, seed);
    ASSERT_NE(part, nullptr);
    SCOPED_TRACE(part->name + " seed " + std::to_string(seed));
    const TopTools_IndexedMapOfShape faces = FaceMapOf(*part);
    for (size_t i = 0; i < plan.buttons.size(); ++i) {
      const std::string name = ButtonHoleName(static_cast<int>(i));
      const std::vector<int> hole = FacesWithPrefix(*part, name + ":");
      ASSERT_EQ(hole.size(), 1u) << name;
      EXPECT_EQ(GeometryOf(TopoDS::Face(faces(hole[0] + 1))).type, GeomAbs_Cylinder);
    }
  }
}

TEST(HandheldTest, SameSeedGivesTheSamePart) {
  testing::ExpectSameSeedGivesTheSamePart(kFamily, kVariants, 11);
}

}  // namespace
}  // namespace shellseg::gen
