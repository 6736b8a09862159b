// Checks of the sleeves family (families_sleeves.h): the plans give every variant its
// kind of part within the limits the labels rely on (keys inside the bore, bosses clear
// of the ends and the collar, a collar beyond the tube, a bezel window above l_max), and
// the parts are valid, closed, fully labeled solids whose faces carry the reading of the
// header. Geometry is used only to verify labels made from the construction history.
#include <cmath>
#include <string>
#include <vector>

#include <TopoDS.hxx>

#include "core/params.h"
#include "gtest/gtest.h"
#include "tests/gen/families_sleeves.h"
#include "tests/gen/generator.h"
#include "tests/gen/part_checks.h"

namespace shellseg::gen {
namespace {

using testing::FaceMapOf;
using testing::ExpectFeature;
using testing::FacesWithPrefix;
using testing::StartsWith;
using testing::GeometryOf;
using testing::IsExactly;
using T = FaceType;

constexpr uint32_t kSeeds[] = {7, 1};
constexpr int kVariants = 4;
constexpr uint32_t kPlanSeeds = 40;

TEST(SleevesTest, PlansGiveEveryVariantItsKindWithinTheLimits) {
  const double l_max = Params{}.hole_max_perimeter_mm;
  for (uint32_t seed = 1; seed <= kPlanSeeds; ++seed) {
    for (int v = 0; v < kVariants; ++v) {
      SCOPED_TRACE("variant " + std::to_string(v) + " seed " + std::to_string(seed));
      const SleevesPlan p = PlanSleeves(v, seed);
      const double t = p.thickness;
      EXPECT_GE(t, 1.2);
      EXPECT_LE(t, 3.0);
      EXPECT_GE(p.tube.draft_rad, 1.0 * M_PI / 180 - 1e-12);
      EXPECT_LE(p.tube.draft_rad, 4.0 * M_PI / 180 + 1e-12);
      EXPECT_EQ(p.bezel, v == 3);
      EXPECT_EQ(p.collar, v == 1 ? CollarPlace::kFoot
                                 : v == 2 ? CollarPlace::kMidHeight : CollarPlace::kNone);
      if (p.shape == SleeveShape::kRectangular && !p.bezel) {
        // The bore keeps a real corner fillet (corner radius above the thickness).
        EXPECT_GT(p.tube.corner_radius, t);
      }
      if (v == 0) {
        EXPECT_GE(p.keys.size(), 2u);
        if (p.shape == SleeveShape::kRound) {
          EXPECT_GE(p.bosses.size(), 1u);
        }
      }
      const double bore = std::min(p.OuterHalfX(0), p.OuterHalfY(0)) - t;
      for (const SleeveKey& k : p.keys) {
        EXPECT_GT(k.depth, 0);
        EXPECT_LT(k.depth, 0.5 * bore);
        EXPECT_LT(k.top_z, p.height - 2 * t);  // the key ends inside the bore
        EXPECT_GT(k.top_z, 0.4 * p.height);
      }
      for (const SleeveBoss& b : p.bosses) {
        EXPECT_GE(b.z - b.radius, 3 - 1e-9);
        EXPECT_LE(b.z + b.radius, p.height - 3 + 1e-9);
        if (p.collar != CollarPlace::kNone) {
          const double c0 = p.collar_z0, c1 = p.collar_z0 + p.collar_thickness;
          EXPECT_TRUE(b.z + b.radius <= c0 - 3 + 1e-9 || b.z - b.radius >= c1 + 3 - 1e-9);
        }
      }
      if (p.collar != CollarPlace::kNone) {
        const double top = p.collar_z0 + p.collar_thickness;
        const double tan_d = std::tan(p.collar_plan.draft_rad);
        // The collar stands 4 mm or more beyond the tube's outside.
        EXPECT_GE(p.collar_plan.half_x + top * tan_d - p.OuterHalfX(top), 4 - 1e-9);
        EXPECT_GE(p.collar_plan.half_y + top * tan_d - p.OuterHalfY(top), 4 - 1e-9);
        if (p.collar == CollarPlace::kMidHeight) {
          // In the lower part, so the shape tells the opening (families_sleeves.h).
          EXPECT_GE(p.collar_z0, 0.2 * p.height - 1e-9);
          EXPECT_LE(p.collar_z0, 0.4 * p.height + 1e-9);
        }
      }
      if (p.bezel) {
        EXPECT_TRUE(p.keys.empty() && p.bosses.empty());
        // The lip reaches past the cavity's bottom fillet; the window is a large opening.
        EXPECT_GT(p.lip_width, p.front_radius - t);
        const double inset = t + p.lip_width;
        const double window = 4 * (p.tube.half_x + p.tube.half_y - 2 * inset);
        EXPECT_GT(window, l_max);
      }
    }
  }
}

TEST(SleevesTest, PartsAreValidLabeledSolidsWithTheHeadersReading) {
  for (uint32_t seed : kSeeds) {
    for (int v = 0; v < kVariants; ++v) {
      const SleevesPlan plan = PlanSleeves(v, seed);
      const LabeledPart* part = testing::CachedPart("sleeves", v, seed);
      ASSERT_NE(part, nullptr);
      SCOPED_TRACE(part->name + " seed " + std::to_string(seed));
      testing::ExpectWellFormed(*part);  // BRepCheck, one closed solid, every face labeled
      testing::ExpectJsonRoundTrip(*part);
      EXPECT_EQ(part->transition, TransitionType::kSimple);
      EXPECT_EQ(part->outer_bottom, ConcavityType::kNonConcave);
      EXPECT_EQ(part->outer_wall, ConcavityType::kNonConcave);
      // The rim at the opening side: one flat face, TRANSITION.
      ExpectFeature(*part, "opening-side end (+Z)", T::kTransition, 1);
      EXPECT_EQ(FacesWithPrefix(*part, "opening-side end (+Z)").size(), 1u);
      ExpectFeature(*part, "outer wall", T::kOuterWall, 1);
      if (plan.bezel) {
        ExpectFeature(*part, "inner wall", T::kInnerWall, 4);
        ExpectFeature(*part, "inner bottom", T::kInnerBottom, 1);
        ExpectFeature(*part, "outer bottom", T::kOuterBottom, 1);
        ExpectFeature(*part, "display window lining", T::kTransition, 4);
      } else {
        ExpectFeature(*part, "bore wall", T::kInnerWall, 1);
        EXPECT_TRUE(FacesWithPrefix(*part, "inner bottom").empty()) << "a sleeve has no floor";
      }
      for (size_t i = 0; i < plan.keys.size(); ++i) {
        // Two sides, the face in the bore and the top (the end lies in the far end face).
        ExpectFeature(*part, KeyName(static_cast<int>(i)) + " (", T::kInnerProtrusion, 4);
      }
      for (size_t i = 0; i < plan.bosses.size(); ++i) {
        ExpectFeature(*part, SleeveBossName(static_cast<int>(i)), T::kOuterProtrusion, 2);
      }
      if (plan.collar == CollarPlace::kFoot) {
        ExpectFeature(*part, "collar underside", T::kOuterBottom, 1);
        ExpectFeature(*part, "collar top", T::kOuterWall, 1);
        ExpectFeature(*part, "collar rim", T::kOuterWall, 4);
      } else if (plan.collar == CollarPlace::kMidHeight) {
        // Top, underside and four sides.
        ExpectFeature(*part, "collar at mid-height", T::kOuterProtrusion, 6);
      }
      EXPECT_EQ(static_cast<int>(part->protrusion_groups.size()), plan.ExpectedGroups());
      // Nothing is a hole, a flange or a step wall; exactly one face faces away from the
      // opening at z = 0, and it is the bottom.
      const TopTools_IndexedMapOfShape faces = FaceMapOf(*part);
      int far_end = 0;
      for (size_t i = 0; i < part->faces.size(); ++i) {
        const FaceLabel& l = part->faces[i];
        EXPECT_FALSE(testing::Accepts(l, T::kThroughHole)) << "face " << i << " " << l.origin;
        EXPECT_FALSE(testing::Accepts(l, T::kFlange)) << "face " << i << " " << l.origin;
        EXPECT_FALSE(testing::Accepts(l, T::kInnerStepWall)) << "face " << i << " " << l.origin;
        const testing::FaceGeometry g = GeometryOf(TopoDS::Face(faces(static_cast<int>(i) + 1)));
        if (g.type == GeomAbs_Plane && g.normal.Z() < -0.999 && std::abs(g.centroid.Z()) < 1e-3) {
          ++far_end;
          EXPECT_TRUE(IsExactly(l, T::kOuterBottom)) << "face " << i << " " << l.origin;
        }
        // The rim is the top of the part, facing up; bore walls face the axis and outer
        // walls away from it.
        if (!l.fillet && StartsWith(l.origin, "opening-side end")) {
          EXPECT_GT(g.normal.Z(), 0.999);
          EXPECT_NEAR(g.centroid.Z(), plan.height, 1e-3);
        }
        const double radial = g.normal.X() * g.centroid.X() + g.normal.Y() * g.centroid.Y();
        const bool inner_skin =
            StartsWith(l.origin, "bore wall") || StartsWith(l.origin, "inner wall");
        if (!l.fillet && inner_skin && g.type == GeomAbs_Plane) {
          EXPECT_LT(radial, 0) << "face " << i;
        }
        if (!l.fillet && StartsWith(l.origin, "outer wall") && g.type == GeomAbs_Plane) {
          EXPECT_GT(radial, 0) << "face " << i;
        }
      }
      EXPECT_EQ(far_end, 1);
    }
  }
}

TEST(SleevesTest, SameSeedGivesTheSamePart) {
  testing::ExpectSameSeedGivesTheSamePart("sleeves", kVariants, 11);
}

}  // namespace
}  // namespace shellseg::gen
