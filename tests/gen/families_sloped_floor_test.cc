// Checks of the sloped_floor family (families_sloped_floor.h): the plans keep the slope
// below theta_t, every feature on the sloped floor's plane region, below the rim and
// apart, the holes below l_max; the parts are valid, closed, fully labeled solids whose
// bottoms are inclined planes and whose features have the types the header gives them.
// Geometry is used only to verify labels made from the history.
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include <TopoDS.hxx>

#include "core/params.h"
#include "gtest/gtest.h"
#include "tests/gen/families_sloped_floor.h"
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
constexpr char kFamily[] = "sloped_floor";

TEST(SlopedFloorTest, PlansKeepTheSlopeSmallAndEveryFeatureOnTheFloor) {
  const Params params;
  std::map<std::string, int> seen;
  for (uint32_t seed = 1; seed <= kPlanSeeds; ++seed) {
    for (int v = 0; v < kVariants; ++v) {
      SCOPED_TRACE("variant " + std::to_string(v) + " seed " + std::to_string(seed));
      const SlopedFloorPlan p = PlanSlopedFloor(v, seed);
      const double H = p.dims.height;
      EXPECT_GE(p.slope_rad, 3 * M_PI / 180 - 1e-9);
      EXPECT_LT(p.slope_rad, 10 * M_PI / 180) << "below theta_t (4.3.2)";
      EXPECT_NEAR(std::hypot(p.dir_x, p.dir_y), 1, 1e-9);
      ++seen[p.dir_y == 0 ? "along X" : p.dir_x == 0 ? "along Y" : "diagonal"];
      // The lowest outer point at z = 0, the shallow end at least 14 deep.
      const double hx = p.dims.plan.half_x, hy = p.dims.plan.half_y;
      double lo = 1e9, hi = -1e9;
      for (double sx : {-1.0, 1.0}) {
        for (double sy : {-1.0, 1.0}) {
          lo = std::min(lo, p.OuterZ(sx * hx, sy * hy));
          hi = std::max(hi, p.OuterZ(sx * hx, sy * hy));
        }
      }
      EXPECT_NEAR(lo, 0, 1e-9);
      EXPECT_GT(H - hi, 14);
      const double fx = p.FlatHalfX(), fy = p.FlatHalfY();
      for (const SlopedRib& r : p.ribs) {
        ++seen[r.along_x ? "rib down the slope" : "rib across the slope"];
        EXPECT_LT(r.top_z, H - 2);
        const double floor = r.along_x ? std::max(p.InnerZ(-fx, r.offset), p.InnerZ(fx, r.offset))
                                       : std::max(p.InnerZ(r.offset, -fy), p.InnerZ(r.offset, fy));
        EXPECT_GT(r.top_z, floor + 2) << "the rib stands above the floor everywhere";
        EXPECT_EQ(r.along_x, p.ribs[0].along_x) << "ribs are parallel";
      }
      for (const SlopedBoss& b : p.bosses) {
        ++seen["boss"];
        EXPECT_LT(std::abs(b.x) + b.radius + p.root_fillet + 1, fx);
        EXPECT_LT(std::abs(b.y) + b.radius + p.root_fillet + 1, fy);
        EXPECT_LT(b.top_z, H - 2);
        const double foot = p.InnerZ(b.x, b.y) + b.radius * std::tan(p.slope_rad);
        EXPECT_GT(b.top_z - b.hole_depth, foot + 0.5) << "blind hole";
        for (const SlopedRib& r : p.ribs) {
          const double d = r.along_x ? std::abs(b.y - r.offset) : std::abs(b.x - r.offset);
          EXPECT_GT(d, b.radius + r.thickness / 2 + 2);
        }
      }
      for (const SlopedHole& h : p.holes) {
        ++seen["hole"];
        EXPECT_LT(2 * M_PI * h.radius, params.hole_max_perimeter_mm);
        for (const SlopedBoss& b : p.bosses) {
          EXPECT_GT(std::hypot(h.x - b.x, h.y - b.y), h.radius + b.radius + p.root_fillet + 2);
        }
      }
      if (p.root_fillet > 0) ++seen["root fillet"];
      if (p.rim_fillet > 0) ++seen["rim fillet"];
    }
  }
  for (const char* key : {"along X", "along Y", "diagonal", "rib down the slope",
                          "rib across the slope", "boss", "hole", "root fillet", "rim fillet"}) {
    EXPECT_GT(seen[key], 0) << key;
  }
}

TEST(SlopedFloorTest, PartsAreValidLabeledSolidsWithInclinedBottoms) {
  for (uint32_t seed : kSeeds) {
    for (int v = 0; v < kVariants; ++v) {
      const SlopedFloorPlan plan = PlanSlopedFloor(v, seed);
      const LabeledPart* part = testing::CachedPart(kFamily, v, seed);
      ASSERT_NE(part, nullptr);
      SCOPED_TRACE(part->name + " seed " + std::to_string(seed));
      testing::ExpectWellFormed(*part);  // BRepCheck, one closed solid, every face labeled
      testing::ExpectJsonRoundTrip(*part);
      EXPECT_EQ(part->transition, TransitionType::kSimple);
      const TopTools_IndexedMapOfShape faces = FaceMapOf(*part);
      // Outer bottom and its inner twin: planes inclined by the slope, down and up.
      int outer = 0, inner = 0;
      for (size_t i = 0; i < part->faces.size(); ++i) {
        const FaceLabel& l = part->faces[i];
        const bool bottom =
            testing::StartsWith(l.origin, kSlopedOuterBottom) ||
            testing::StartsWith(l.origin, std::string("inner offset of ") + kSlopedOuterBottom) ||
            testing::StartsWith(l.origin, "sloped inner bottom");
        if (l.fillet || !bottom) continue;
        const testing::FaceGeometry g = GeometryOf(TopoDS::Face(faces(i + 1)));
        EXPECT_EQ(g.type, GeomAbs_Plane) << l.origin;
        if (testing::IsExactly(l, T::kOuterBottom)) {
          ++outer;
          EXPECT_NEAR(g.normal.Z(), -std::cos(plan.slope_rad), 1e-6) << l.origin;
        } else {
          EXPECT_TRUE(testing::IsExactly(l, T::kInnerBottom)) << l.origin;
          ++inner;
          EXPECT_NEAR(g.normal.Z(), std::cos(plan.slope_rad), 1e-6) << l.origin;
        }
      }
      EXPECT_EQ(outer, 1);
      EXPECT_GE(inner, 1);
      for (size_t i = 0; i < plan.ribs.size(); ++i) {
        ExpectFeature(*part, SlopedRibName(static_cast<int>(i)), T::kInnerProtrusion, 3);
      }
      for (size_t i = 0; i < plan.bosses.size(); ++i) {
        const std::string name = SlopedBossName(static_cast<int>(i));
        ExpectFeature(*part, name + ":", T::kInnerProtrusion, 2);            // side, top
        ExpectFeature(*part, name + " screw hole", T::kInnerProtrusion, 2);  // bore, floor
      }
      for (size_t i = 0; i < plan.holes.size(); ++i) {
        ExpectFeature(*part, SlopedHoleName(static_cast<int>(i)), T::kThroughHole, 1);
      }
      EXPECT_EQ(static_cast<int>(part->protrusion_groups.size()), plan.ExpectedGroups());
      for (size_t i = 0; i < part->faces.size(); ++i) {
        const FaceLabel& l = part->faces[i];
        EXPECT_EQ(testing::Accepts(l, T::kThroughHole),
                  testing::StartsWith(l.origin, "sloped-floor hole"))
            << "face " << i << " " << l.origin;
        if (!l.fillet) {
          EXPECT_EQ(testing::Accepts(l, T::kInnerProtrusion),
                    testing::StartsWith(l.origin, "sloped-floor rib") ||
                        testing::StartsWith(l.origin, "sloped-floor boss"))
              << "face " << i << " " << l.origin;
        }
        EXPECT_FALSE(testing::Accepts(l, T::kOuterProtrusion)) << "face " << i << " " << l.origin;
      }
    }
  }
}

TEST(SlopedFloorTest, SameSeedGivesTheSamePart) {
  testing::ExpectSameSeedGivesTheSamePart(kFamily, kVariants, 11);
}

}  // namespace
}  // namespace shellseg::gen
