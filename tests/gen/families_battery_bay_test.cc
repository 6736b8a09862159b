// Checks of the battery_bay family (families_battery_bay.h): the plans give every variant
// its features within the limits the labels rely on (partition and divider below the rim,
// slots inside the partition and clear of the divider, hex pockets inside their bosses,
// windows below the rim, below l_max and clear of corners and partition), and the parts
// are valid, closed, fully labeled solids in which every planned feature has the types
// the header gives it. Geometry is used only to verify labels made from the history.
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include <TopoDS.hxx>

#include "core/params.h"
#include "gtest/gtest.h"
#include "tests/gen/families_battery_bay.h"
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
constexpr char kFamily[] = "battery_bay";

TEST(BatteryBayTest, PlansGiveEveryVariantItsFeaturesWithinTheLimits) {
  const Params params;
  std::map<std::string, int> seen;
  for (uint32_t seed = 1; seed <= kPlanSeeds; ++seed) {
    for (int v = 0; v < kVariants; ++v) {
      SCOPED_TRACE("variant " + std::to_string(v) + " seed " + std::to_string(seed));
      const BatteryBayPlan plan = PlanBatteryBay(v, seed);
      const shell_blocks::ShellDims& d = plan.dims;
      const double t = d.thickness;
      const double ihx = shell_blocks::HalfExtentAt(d.plan.half_x, d.plan, t, t);
      const double ihy = shell_blocks::HalfExtentAt(d.plan.half_y, d.plan, t, t);
      const double inner_corner = d.plan.corner_radius - t;
      // Blends the fillet stage can take (below r_max).
      EXPECT_LT(inner_corner, params.fillet_max_radius_mm);
      EXPECT_LT(d.bottom_radius - t, params.fillet_max_radius_mm);
      // Partition: below the rim (a rib, not a full-height partition), inside the cavity.
      const BayPartition& p = plan.partition;
      EXPECT_LE(p.top_z, d.height - t - 2.9);
      EXPECT_GE(p.top_z, t + 8.9);
      EXPECT_GT(p.draft_rad, 0);
      EXPECT_LT(std::abs(p.x), ihx - 10);
      if (v != 3) {
        EXPECT_EQ(plan.has_divider, v != 1);
      }
      if (v == 3) ++seen[plan.has_divider ? "3:divider" : "3:none"];
      if (plan.has_divider) {
        EXPECT_LT(plan.divider.top_z, p.top_z - 1.9);
        EXPECT_LT(std::abs(plan.divider.y), 0.2 * ihy);
      }
      // One slot per cell, inside the partition, clear of the divider and the walls.
      EXPECT_EQ(plan.slots.size(), plan.has_divider ? 2u : 1u);
      for (const SpringSlot& s : plan.slots) {
        EXPECT_LE(s.depth, p.top_z - t - 3.9);
        EXPECT_LT(std::abs(s.y) + s.width / 2, ihy - inner_corner - 2);
        if (plan.has_divider) {
          EXPECT_GT(std::abs(s.y - plan.divider.y),
                    s.width / 2 + plan.divider.thickness / 2 + 3);
        }
      }
      // Standoffs: two on variants 0, 2, 3, in the main cavity, pockets inside them.
      EXPECT_EQ(plan.standoffs.size(), v == 1 ? 0u : 2u);
      for (const HexStandoff& h : plan.standoffs) {
        EXPECT_LT(h.hex_radius, h.radius - 0.8);
        EXPECT_GE(h.top_z - h.pocket_depth, t + 2.9);
        EXPECT_LE(h.top_z, d.height - t - 3.9);
        EXPECT_GT(p.side * (p.x - h.x), h.radius + 3) << "in the main cavity";
        EXPECT_LT(std::abs(h.x), ihx - h.radius - 3);
        EXPECT_LT(std::abs(h.y), ihy - h.radius - 3);
      }
      // Windows: variants 1-3 (two pairs on 3), through both Y walls below the rim.
      EXPECT_EQ(plan.windows.size(), v == 0 ? 0u : v == 3 ? 4u : 2u);
      for (const SnapWindow& w : plan.windows) {
        EXPECT_LT(w.Perimeter(), 0.5 * params.hole_max_perimeter_mm);
        EXPECT_LE(w.top_z, d.height - 2.4);
        EXPECT_GE(w.top_z - w.height, d.bottom_radius + 2);
        EXPECT_LT(std::abs(w.x) + w.width / 2, ihx - inner_corner - 2) << "clear of corners";
        EXPECT_GT(std::abs(w.x - p.x), w.width / 2 + 3) << "clear of the partition";
        EXPECT_GT(p.side * (p.x - w.x), 0) << "in the main cavity";
      }
    }
  }
  // The divider on variant 3 comes by chance.
  EXPECT_GT(seen["3:divider"], 0);
  EXPECT_GT(seen["3:none"], 0);
}

TEST(BatteryBayTest, PartsAreValidLabeledSolidsWithEveryPlannedFeature) {
  int feet_seen = 0;
  for (uint32_t seed : kSeeds) {
    for (int v = 0; v < kVariants; ++v) {
      const BatteryBayPlan plan = PlanBatteryBay(v, seed);
      const LabeledPart* part = testing::CachedPart(kFamily, v, seed);
      ASSERT_NE(part, nullptr);
      SCOPED_TRACE(part->name + " seed " + std::to_string(seed));
      testing::ExpectWellFormed(*part);  // BRepCheck, one closed solid, every face labeled
      testing::ExpectJsonRoundTrip(*part);
      EXPECT_EQ(part->transition, TransitionType::kSimple);
      EXPECT_EQ(part->outer_bottom, ConcavityType::kNonConcave);
      EXPECT_EQ(part->outer_wall, ConcavityType::kNonConcave);
      const TopTools_IndexedMapOfShape faces = FaceMapOf(*part);
      // Partition: two sides and the top at least (the slots split the top).
      ExpectFeature(*part, std::string(kBayPartitionName) + ":", T::kInnerProtrusion,
                    3 + plan.slots.size());
      if (plan.has_divider) {
        // Two sides and the top (its ends are buried in the partition and the end wall).
        ExpectFeature(*part, std::string(kBayDividerName) + ":", T::kInnerProtrusion, 3);
      }
      for (size_t i = 0; i < plan.slots.size(); ++i) {
        // Two sides and the floor.
        ExpectFeature(*part, SpringSlotName(static_cast<int>(i)), T::kInnerProtrusion, 3);
      }
      for (size_t i = 0; i < plan.standoffs.size(); ++i) {
        const std::string name = StandoffName(static_cast<int>(i));
        ExpectFeature(*part, name + ":", T::kInnerProtrusion, 2);  // side and top
        ExpectFeature(*part, name + " hex pocket", T::kInnerProtrusion, 7);  // 6 sides, floor
      }
      for (size_t i = 0; i < plan.windows.size(); ++i) {
        const std::string name = WindowName(static_cast<int>(i));
        ExpectFeature(*part, name, T::kThroughHole, 4);
        for (int f : FacesWithPrefix(*part, name)) {
          const testing::FaceGeometry g = GeometryOf(TopoDS::Face(faces(f + 1)));
          EXPECT_GT(std::abs(g.centroid.Y()), plan.dims.plan.half_y - plan.dims.thickness - 1)
              << "face " << f << " in the wall";
        }
      }
      // Foot fillets, when built, take the protrusion's type (4.3 intro).
      int foot_fillets = 0;
      for (const FaceLabel& l : part->faces) {
        if (l.fillet && testing::Accepts(l, T::kInnerProtrusion)) {
          EXPECT_TRUE(testing::IsExactly(l, T::kInnerProtrusion)) << l.origin;
          ++foot_fillets;
        }
      }
      if (plan.foot_fillet == 0) {
        EXPECT_EQ(foot_fillets, 0);
      }
      if (foot_fillets > 0) ++feet_seen;
      EXPECT_EQ(static_cast<int>(part->protrusion_groups.size()), plan.ExpectedGroups());
      // Nothing else is a through hole or a protrusion.
      for (size_t i = 0; i < part->faces.size(); ++i) {
        const FaceLabel& l = part->faces[i];
        if (l.fillet) continue;
        EXPECT_EQ(testing::Accepts(l, T::kThroughHole), testing::StartsWith(l.origin, "snap window"))
            << "face " << i << " " << l.origin;
        const bool inner = testing::StartsWith(l.origin, "battery bay") ||
                           testing::StartsWith(l.origin, "spring slot") ||
                           testing::StartsWith(l.origin, "hex standoff");
        EXPECT_EQ(testing::Accepts(l, T::kInnerProtrusion), inner)
            << "face " << i << " " << l.origin;
        EXPECT_FALSE(testing::Accepts(l, T::kOuterProtrusion)) << "face " << i << " " << l.origin;
      }
    }
  }
  EXPECT_GT(feet_seen, 0) << "some part has foot fillets";
}

TEST(BatteryBayTest, SameSeedGivesTheSamePart) {
  testing::ExpectSameSeedGivesTheSamePart(kFamily, kVariants, 11);
}

}  // namespace
}  // namespace shellseg::gen
