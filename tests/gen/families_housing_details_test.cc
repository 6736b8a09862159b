// Checks of the housing_details family (families_housing_details.h): the plans give every
// variant its features within the limits the labels rely on (ears, knuckles and the gland
// below the rim and clear of the bottom blend, holes inside their features and below
// l_max, blends above r_max where the variant says so), and the parts are valid, closed,
// fully labeled solids in which every planned feature has the types the header gives it.
// Geometry is used only to verify labels made from the construction history.
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include <TopoDS.hxx>

#include "core/params.h"
#include "gtest/gtest.h"
#include "tests/gen/families_housing_details.h"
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
constexpr char kFamily[] = "housing_details";

TEST(HousingDetailsTest, PlansGiveEveryVariantItsFeaturesWithinTheLimits) {
  const Params params;
  std::map<std::string, int> seen;
  for (uint32_t seed = 1; seed <= kPlanSeeds; ++seed) {
    for (int v = 0; v < kVariants; ++v) {
      SCOPED_TRACE("variant " + std::to_string(v) + " seed " + std::to_string(seed));
      const HousingDetailsPlan plan = PlanHousingDetails(v, seed);
      const shell_blocks::ShellDims& d = plan.dims;
      const double t = d.thickness;
      const std::string k = std::to_string(v) + ":";
      EXPECT_EQ(plan.large_blends, v == 1 || v == 2);
      if (plan.large_blends) {
        // The cavity's blends are too large for the fillet stage (r_max).
        EXPECT_GT(d.plan.corner_radius - t, params.fillet_max_radius_mm);
        EXPECT_GT(d.bottom_radius - t, params.fillet_max_radius_mm);
      }
      // Ears: on both X walls, below the rim, the screw hole off the wall, flush on 1, 3.
      EXPECT_GE(plan.ears.size(), 2u);
      for (const MountingEar& e : plan.ears) {
        EXPECT_EQ(e.Flush(), v == 1 || v == 3);
        EXPECT_LE(e.z0 + e.thickness, d.height - 4);
        EXPECT_GE(e.reach - e.width / 2 - e.hole_radius, 1.5);
        EXPECT_LE(std::abs(e.u) + e.width / 2, d.plan.half_y - d.plan.corner_radius - 1.9);
        if (!e.Flush()) {
          EXPECT_GE(e.z0 - (e.gusset ? e.gusset_drop : 0), d.bottom_radius + 1.9);
        }
        if (e.gusset) {
          EXPECT_FALSE(e.Flush());
          EXPECT_LT(e.gusset_reach, e.reach - e.width / 2 - e.hole_radius) << "clear of the hole";
          ++seen[k + "gusset"];
        }
        EXPECT_LT(2 * M_PI * e.hole_radius, 0.5 * params.hole_max_perimeter_mm);
      }
      // Knuckles: 2-3 on variants 1-3, below the rim, the pin bore inside the bar.
      EXPECT_EQ(plan.knuckles.empty(), v == 0);
      if (!plan.knuckles.empty()) {
        EXPECT_GE(plan.knuckles.size(), 2u);
        EXPECT_LE(plan.knuckles.size(), 3u);
      }
      for (const HingeKnuckle& kn : plan.knuckles) {
        EXPECT_LE(kn.zc + kn.radius, d.height - 2.9);
        EXPECT_GE(kn.zc - kn.radius, d.bottom_radius + 1.9);
        EXPECT_LE(kn.pin_radius, kn.radius - 1.2);
        EXPECT_GT(kn.offset, kn.pin_radius + 1.2) << "pin bore outside the wall";
        EXPECT_LE(std::max(std::abs(kn.x0), std::abs(kn.x1)),
                  d.plan.half_x - d.plan.corner_radius - 2.9);
        EXPECT_GT(kn.x1 - kn.x0, 3.0);
      }
      // Gland: variants 0, 2, 3, on the Y wall the knuckles are not on.
      EXPECT_EQ(plan.glands.empty(), v == 1);
      for (const GlandBoss& g : plan.glands) {
        EXPECT_LE(g.bore_radius, g.radius - 1.5);
        EXPECT_LE(g.zc + g.radius, d.height - 3.9);
        EXPECT_GE(g.zc - g.radius, d.bottom_radius + 1.9);
        EXPECT_LT(2 * M_PI * g.bore_radius, 0.5 * params.hole_max_perimeter_mm);
        for (const HingeKnuckle& kn : plan.knuckles) EXPECT_NE(kn.side, g.side);
      }
      // Card guides: variants 0, 2, 3, opposite pairs on both X walls, below the rim.
      EXPECT_EQ(plan.guides.empty(), v == 1);
      int plus = 0;
      for (const CardGuide& c : plan.guides) {
        EXPECT_LE(c.top_z, d.height - t - 2.4);
        EXPECT_GE(c.top_z, t + 7.9);
        EXPECT_GT(c.side_draft_rad, 0);
        EXPECT_GT(c.gap, 1.5);
        plus += c.side > 0;
      }
      EXPECT_EQ(2 * plus, static_cast<int>(plan.guides.size()));
      if (plan.guides.size() == 4) ++seen[k + "two guide pairs"];
      if (plan.ears.size() == 4) ++seen[k + "four ears"];
    }
  }
  // Random choices occur: gussets on variant 0 always, on 2 by chance; two ears or two
  // guide pairs a wall in some plans.
  EXPECT_GE(seen["0:gusset"], static_cast<int>(kPlanSeeds) * 2 * 3 / 4);
  EXPECT_GT(seen["2:gusset"], 0);
  EXPECT_GT(seen["0:four ears"] + seen["1:four ears"], 0);
  EXPECT_GT(seen["0:two guide pairs"] + seen["3:two guide pairs"], 0);
}

TEST(HousingDetailsTest, PartsAreValidLabeledSolidsWithEveryPlannedFeature) {
  for (uint32_t seed : kSeeds) {
    for (int v = 0; v < kVariants; ++v) {
      const HousingDetailsPlan plan = PlanHousingDetails(v, seed);
      const LabeledPart* part = testing::CachedPart(kFamily, v, seed);
      ASSERT_NE(part, nullptr);
      SCOPED_TRACE(part->name + " seed " + std::to_string(seed));
      testing::ExpectWellFormed(*part);  // BRepCheck, one closed solid, every face labeled
      testing::ExpectJsonRoundTrip(*part);
      EXPECT_EQ(part->transition, TransitionType::kSimple);
      EXPECT_EQ(part->outer_bottom, ConcavityType::kNonConcave);
      EXPECT_EQ(part->outer_wall, ConcavityType::kNonConcave);
      const TopTools_IndexedMapOfShape faces = FaceMapOf(*part);
      for (size_t i = 0; i < plan.ears.size(); ++i) {
        const std::string name = EarName(static_cast<int>(i));
        const bool flush = plan.ears[i].Flush();
        // Top, two sides and the round end; a raised ear also its underside.
        ExpectFeature(*part, name + ":", T::kOuterProtrusion, flush ? 4 : 5);
        ExpectFeature(*part, name + " screw hole", T::kThroughHole, 1);
        if (plan.ears[i].gusset) {
          ExpectFeature(*part, name + " gusset", T::kOuterProtrusion, 3);
        }
        for (int f : FacesWithPrefix(*part, name + ":")) {
          const testing::FaceGeometry g = GeometryOf(TopoDS::Face(faces(f + 1)));
          // A flush ear has no underside of its own: it is one face with the bottom.
          if (flush) { EXPECT_GT(g.normal.Z(), -0.9) << "face " << f; }
          EXPECT_GT(std::abs(g.centroid.X()), plan.dims.plan.half_x - 1) << "face " << f;
        }
      }
      // The outer bottom stays one face (flush ears merge into it).
      EXPECT_EQ(FacesWithPrefix(*part, "outer bottom").size(), 1u);
      for (size_t i = 0; i < plan.knuckles.size(); ++i) {
        const std::string name = KnuckleName(static_cast<int>(i));
        // Top, underside, half cylinder, two ends.
        ExpectFeature(*part, name + ":", T::kOuterProtrusion, 5);
        ExpectFeature(*part, name + " pin bore", T::kThroughHole, 1);
      }
      for (size_t i = 0; i < plan.glands.size(); ++i) {
        const std::string name = GlandName(static_cast<int>(i));
        ExpectFeature(*part, name + " boss", T::kOuterProtrusion, 2);  // side and end
        ExpectFeature(*part, name + " bore", T::kThroughHole, 1);
      }
      for (size_t g = 0; g < plan.guides.size(); ++g) {
        for (int r = 0; r < 2; ++r) {
          // Front, two sides, top.
          ExpectFeature(*part, RailName(static_cast<int>(g), r), T::kInnerProtrusion, 4);
        }
      }
      EXPECT_EQ(static_cast<int>(part->protrusion_groups.size()), plan.ExpectedGroups());
      // Nothing else is a through hole or a protrusion.
      for (size_t i = 0; i < part->faces.size(); ++i) {
        const FaceLabel& l = part->faces[i];
        if (l.fillet) continue;
        const bool hole = l.origin.find("screw hole") != std::string::npos ||
                          l.origin.find("pin bore") != std::string::npos ||
                          l.origin.find(" bore:") != std::string::npos;
        EXPECT_EQ(testing::Accepts(l, T::kThroughHole), hole) << "face " << i << " " << l.origin;
        EXPECT_EQ(testing::Accepts(l, T::kInnerProtrusion), testing::StartsWith(l.origin, "card guide"))
            << "face " << i << " " << l.origin;
        const bool outer = testing::StartsWith(l.origin, "mounting ear") ||
                           testing::StartsWith(l.origin, "hinge knuckle") ||
                           testing::StartsWith(l.origin, "cable gland");
        EXPECT_EQ(testing::Accepts(l, T::kOuterProtrusion), outer && !hole)
            << "face " << i << " " << l.origin;
      }
    }
  }
}

// Large-blend variants: the cavity's blend faces are there (they are not lost to the
// modelling) and are typed by what they blend (INNER_BOTTOM / INNER_WALL).
TEST(HousingDetailsTest, LargeBlendsKeepTheirSkinTypes) {
  for (uint32_t seed : kSeeds) {
    for (int v : {1, 2}) {
      const LabeledPart* part = testing::CachedPart(kFamily, v, seed);
      ASSERT_NE(part, nullptr);
      SCOPED_TRACE(part->name + " seed " + std::to_string(seed));
      int inner_blends = 0;
      for (const FaceLabel& l : part->faces) {
        if (!l.fillet) continue;
        EXPECT_EQ(l.accepted.size(), testing::Accepts(l, T::kOuterBottom) ? 2u : 1u) << l.origin;
        inner_blends += testing::IsExactly(l, T::kInnerBottom) || testing::IsExactly(l, T::kInnerWall);
      }
      EXPECT_GE(inner_blends, 8) << "four bottom edges and four corners of the cavity";
    }
  }
}

TEST(HousingDetailsTest, SameSeedGivesTheSamePart) {
  testing::ExpectSameSeedGivesTheSamePart(kFamily, kVariants, 11);
}

}  // namespace
}  // namespace shellseg::gen
