// Checks of the freeform family (families_freeform.h): valid single solids, every face
// labeled, B-spline skins really present after the STEP round trip, labels that match the
// geometry they were made for, and determinism. Geometry is used only to verify labels
// that come from the construction history.
#include <algorithm>
#include <cmath>
#include <set>

#include <BRepAdaptor_Surface.hxx>
#include <TopoDS.hxx>

#include "gtest/gtest.h"
#include "tests/gen/families_freeform.h"
#include "tests/gen/generator.h"
#include "tests/gen/part_checks.h"

namespace shellseg::gen {
namespace {

using testing::FaceMapOf;
using testing::GeometryOf;
using testing::IsExactly;
using T = FaceType;

constexpr uint32_t kSeed = 1;
// generator_test.cc runs its invariants on variants 0 and 1 of every family; these two
// add coverage (a freeform part takes ~10 s of modelling, so only two). Together they
// have crossing ribs, bosses, a hole through the dome, bottom and rim blends on B-spline
// edges, and sections with and without waves.
constexpr int kVariants[] = {2, 3};

int CountPlain(const LabeledPart& p, T type) {
  int n = 0;
  for (const FaceLabel& l : p.faces) n += !l.fillet && IsExactly(l, type);
  return n;
}

int CountFillets(const LabeledPart& p, std::vector<T> accepted) {
  std::sort(accepted.begin(), accepted.end());
  int n = 0;
  for (const FaceLabel& l : p.faces) n += l.fillet && l.accepted == accepted;
  return n;
}

// Expected protrusion groups: ribs along X and along Y cross inside the cavity (one
// group); parallel ribs stay apart; every boss is its own group (placed clear of ribs).
size_t ExpectedGroups(const FreeformPlan& plan) {
  int along_x = 0, along_y = 0;
  for (const RibSpec& r : plan.ribs) (r.along_x ? along_x : along_y)++;
  const size_t rib_groups = along_x > 0 && along_y > 0 ? 1 : along_x + along_y;
  return rib_groups + plan.bosses.size();
}

TEST(FreeformPlanTest, VariantsStayInTheFamilyRanges) {
  for (int v = 0; v < 60; ++v) {
    SCOPED_TRACE(v);
    const FreeformPlan p = PlanFreeform(v, kSeed);
    EXPECT_GE(p.thickness, 1);
    EXPECT_LE(p.thickness, 3);
    for (double d : {p.draft_bottom_deg, p.draft_top_deg}) {
      EXPECT_GE(d, 1);
      EXPECT_LE(d, 5);
    }
    EXPECT_GE(p.wall_segments, p.bottom_fillet > 0 ? 5 : 8) << "at least 20 faces";
    EXPECT_GT(p.dome_height, 0);
    // Moldable along +Z: the wave changes slower with height than the draft widens.
    const double min_slope =
        std::tan(std::min(p.draft_bottom_deg, p.draft_top_deg) * M_PI / 180);
    EXPECT_LT(std::abs(p.wave_top - p.wave_bottom) / p.height, min_slope);
    EXPECT_FALSE(p.ribs.empty() && p.bosses.empty()) << "every variant has a feature";
    for (const BossSpec& b : p.bosses) {
      EXPECT_LT(b.top_z, p.height - p.thickness);
      if (b.hole_radius > 0) {
        // The blind hole's floor stays above the domed inner bottom under the boss.
        EXPECT_GT(b.top_z - b.hole_depth, p.thickness + p.DomeZ(b.x, b.y));
      }
    }
    if (p.hole.has_value()) {
      for (const BossSpec& b : p.bosses) {
        EXPECT_GT(std::hypot(p.hole->x - b.x, p.hole->y - b.y), p.hole->radius + b.radius);
      }
      for (const RibSpec& r : p.ribs) {
        EXPECT_GT(std::abs((r.along_x ? p.hole->y : p.hole->x) - r.offset),
                  p.hole->radius + r.width / 2);
      }
    }
  }
  // Variety: the family really has waves, holes and bottom fillets.
  int waves = 0, holes = 0, fillets = 0;
  for (int v = 0; v < 20; ++v) {
    const FreeformPlan p = PlanFreeform(v, kSeed);
    waves += p.wave_lobes > 0;
    holes += p.hole.has_value();
    fillets += p.bottom_fillet > 0;
  }
  EXPECT_GT(waves, 5);
  EXPECT_GT(holes, 5);
  EXPECT_GT(fillets, 5);
}

TEST(FreeformTest, WellFormedAndLabelsSurviveTheRoundTrip) {
  for (int v : kVariants) {
    const LabeledPart* part = testing::CachedPart("freeform", v, kSeed);
    ASSERT_NE(part, nullptr);
    testing::ExpectWellFormed(*part);
    testing::ExpectJsonRoundTrip(*part);
    EXPECT_LE(part->faces.size(), 300u);
    EXPECT_EQ(part->transition, TransitionType::kSimple);
    EXPECT_EQ(part->outer_bottom, ConcavityType::kNonConcave);
    EXPECT_EQ(part->outer_wall, ConcavityType::kNonConcave);
  }
}

TEST(FreeformTest, SkinsAreBSplineFacesWhereTheirLabelsSay) {
  for (int v : kVariants) {
    const FreeformPlan plan = PlanFreeform(v, kSeed);
    const LabeledPart* part = testing::CachedPart("freeform", v, kSeed);
    ASSERT_NE(part, nullptr);
    SCOPED_TRACE(part->name);
    const TopTools_IndexedMapOfShape faces = FaceMapOf(*part);
    const double tol = 1e-6 * (plan.half_x + plan.half_y + plan.height);
    const double max_tilt = std::sin(6 * M_PI / 180);  // draft <= 5 deg plus waves
    int bspline = 0;
    for (int i = 0; i < faces.Extent(); ++i) {
      const FaceLabel& l = part->faces[i];
      const testing::FaceGeometry g = GeometryOf(TopoDS::Face(faces(i + 1)));
      bspline += g.type == GeomAbs_BSplineSurface;
      if (l.fillet) continue;
      const double outward = g.normal.X() * g.centroid.X() + g.normal.Y() * g.centroid.Y();
      if (IsExactly(l, T::kOuterWall)) {
        EXPECT_EQ(g.type, GeomAbs_BSplineSurface) << l.origin;
        EXPECT_GT(outward, 0) << l.origin << ": outer wall faces away from the part";
        // Drafted outwards going up: the outward normal dips, the part releases along +Z.
        EXPECT_LT(g.normal.Z(), 0) << l.origin;
        EXPECT_GT(g.normal.Z(), -max_tilt) << l.origin;
      } else if (IsExactly(l, T::kInnerWall)) {
        EXPECT_EQ(g.type, GeomAbs_BSplineSurface) << l.origin;
        EXPECT_LT(outward, 0) << l.origin << ": inner wall faces the cavity";
        EXPECT_GT(g.normal.Z(), 0) << l.origin;
        EXPECT_LT(g.normal.Z(), max_tilt) << l.origin;
      } else if (IsExactly(l, T::kOuterBottom)) {
        EXPECT_EQ(g.type, GeomAbs_BSplineSurface) << l.origin;
        EXPECT_LT(g.normal.Z(), -0.95) << l.origin << ": outer bottom faces -Z";
        EXPECT_LT(g.centroid.Z(), 3 * plan.dome_height);
      } else if (IsExactly(l, T::kInnerBottom)) {
        EXPECT_EQ(g.type, GeomAbs_BSplineSurface) << l.origin;
        EXPECT_GT(g.normal.Z(), 0.95) << l.origin << ": inner bottom faces the opening";
        EXPECT_GT(g.centroid.Z(), plan.thickness * 0.9);
      } else if (IsExactly(l, T::kTransition)) {
        EXPECT_EQ(g.type, GeomAbs_Plane) << l.origin;
        EXPECT_NEAR(g.normal.Z(), 1, 1e-9) << "rim faces the opening (+Z)";
        EXPECT_NEAR(g.centroid.Z(), plan.height, tol);
      } else if (IsExactly(l, T::kThroughHole)) {
        ASSERT_TRUE(plan.hole.has_value());
        EXPECT_EQ(g.type, GeomAbs_Cylinder);
        const BRepAdaptor_Surface s(TopoDS::Face(faces(i + 1)));
        EXPECT_NEAR(std::abs(s.Cylinder().Axis().Direction().Z()), 1, 1e-9);
        EXPECT_NEAR(s.Cylinder().Radius(), plan.hole->radius, tol);
      } else {
        EXPECT_TRUE(IsExactly(l, T::kInnerProtrusion)) << "unexpected face " << i << " " << l.origin;
      }
    }
    // One outer face per lofted wall segment; the cavity's too (features only add
    // edges to them); one rim, one domed outer bottom.
    EXPECT_EQ(CountPlain(*part, T::kOuterWall), plan.wall_segments);
    EXPECT_EQ(CountPlain(*part, T::kInnerWall), plan.wall_segments);
    EXPECT_EQ(CountPlain(*part, T::kOuterBottom), 1);
    EXPECT_GE(CountPlain(*part, T::kInnerBottom), 1);
    EXPECT_EQ(CountPlain(*part, T::kTransition), 1);
    EXPECT_EQ(CountPlain(*part, T::kThroughHole), plan.hole.has_value() ? 1 : 0);
    EXPECT_GE(bspline, 2 * plan.wall_segments + 2);
    // Fillet chains follow the segments: none or one blend per segment and loop.
    const int n = plan.wall_segments;
    const int bottom_blends = CountFillets(*part, {T::kOuterWall, T::kOuterBottom});
    EXPECT_TRUE(bottom_blends == 0 || bottom_blends == n) << bottom_blends;
    if (plan.bottom_fillet == 0) {
      EXPECT_EQ(bottom_blends, 0);
    }
    const int rim_blends = CountFillets(*part, {T::kTransition});
    const int planned_rim =
        n * ((plan.rim_outer_fillet > 0 ? 1 : 0) + (plan.rim_inner_fillet > 0 ? 1 : 0));
    EXPECT_TRUE(rim_blends == 0 || rim_blends == planned_rim) << rim_blends;
    EXPECT_EQ(part->protrusion_groups.size(), ExpectedGroups(plan));
  }
}

TEST(FreeformTest, DeterministicForASeed) {
  const LabeledPart* first = testing::CachedPart("freeform", kVariants[1], kSeed);
  ASSERT_NE(first, nullptr);
  absl::StatusOr<LabeledPart> again = Generate("freeform", kVariants[1], kSeed);
  ASSERT_TRUE(again.ok()) << again.status();
  EXPECT_EQ(LabelsToJson(*again), LabelsToJson(*first));
  EXPECT_EQ(testing::StepData(again->step), testing::StepData(first->step));
}

}  // namespace
}  // namespace shellseg::gen
