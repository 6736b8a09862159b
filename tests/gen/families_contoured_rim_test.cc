// Checks of the contoured_rim family (families_contoured_rim.h): the plans keep the
// limits the labels rely on (moldable draft, rim faces facing up, features under the
// rim), and the parts are valid, fully labeled solids whose rim is the planned parting
// surface: every rim face TRANSITION, tilted as planned, at the planned height. Geometry
// is used only to verify labels made from the construction history.
#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include <BRepBndLib.hxx>
#include <Bnd_Box.hxx>
#include <TopoDS.hxx>

#include "gtest/gtest.h"
#include "tests/gen/families_contoured_rim.h"
#include "tests/gen/generator.h"
#include "tests/gen/part_checks.h"

namespace shellseg::gen {
namespace {

using testing::FaceMapOf;
using testing::StartsWith;
using testing::GeometryOf;
using testing::IsExactly;
using T = FaceType;

constexpr uint32_t kSeeds[] = {7, 1};
constexpr int kVariants = 4;
constexpr uint32_t kPlanSeeds = 40;

// A face the rim tool or the cable dip left on the part (not a fillet).
bool IsRimFace(const FaceLabel& l) {
  return !l.fillet && StartsWith(l.origin, std::string(kRimOrigin) + " ") &&
         l.origin.find("outside the part") == std::string::npos;
}

TEST(ContouredRimTest, PlansKeepTheRimMoldableAndTheFeaturesUnderIt) {
  std::map<std::string, int> seen;
  for (uint32_t seed = 1; seed <= kPlanSeeds; ++seed) {
    for (int v = 0; v < kVariants; ++v) {
      SCOPED_TRACE("variant " + std::to_string(v) + " seed " + std::to_string(seed));
      const ContouredRimPlan p = PlanContouredRim(v, seed);
      EXPECT_EQ(static_cast<int>(p.cut), v % 4);
      EXPECT_GE(p.box.draft_deg, 3.0);  // paper 4.1.1: ε = 3°
      EXPECT_LE(p.box.draft_deg, 5.0);
      EXPECT_LE(p.MaxTiltDeg(), kMaxRimTiltDeg);
      // The parting surface over the whole part: above 40 % of the tall box, below its
      // flat top (which the cut removes entirely).
      const double hx = p.OuterHalfX(), hy = p.OuterHalfY();
      const double lowest = p.MinRimZ(-hx, hx, -hy, hy);
      EXPECT_GE(lowest, 0.4 * p.box.height);
      double highest = 0;
      for (int i = 0; i <= 20; ++i) {
        for (int j = 0; j <= 20; ++j) {
          highest = std::max(highest, p.RimZ(-hx + hx * i / 10, -hy + hy * j / 10));
        }
      }
      EXPECT_LE(highest, p.box.height - 2);
      EXPECT_GT(highest - lowest, 1.0) << "the rim is not flat";
      for (const RibSpec& r : p.ribs) {
        const double a = r.offset - r.width / 2, c = r.offset + r.width / 2;
        const double ceiling = r.along_x ? p.MinRimZ(-hx, hx, a, c) : p.MinRimZ(a, c, -hy, hy);
        EXPECT_LE(r.top_z + kFeatureClearance, ceiling + 1e-9);
        EXPECT_GT(r.top_z, p.box.thickness);
      }
      for (const BossSpec& b : p.bosses) {
        EXPECT_LE(b.top_z + kFeatureClearance,
                  p.MinRimZ(b.x - b.radius, b.x + b.radius, b.y - b.radius, b.y + b.radius) +
                      1e-9);
        EXPECT_GT(b.top_z, p.box.thickness + p.BottomZ(b.x, b.y) + 2);
      }
      if (p.cut == RimCut::kStepped) {
        EXPECT_GT(p.step_rise, 0.1 * p.base_z);
        EXPECT_LT(std::abs(p.step_x), 0.5 * p.box.length / 2);
      }
      EXPECT_EQ(p.dome_radius > 0, v % 4 == 3);
      const std::string k = std::to_string(v) + ":";
      if (p.dip.has_value()) ++seen[k + "dip"];
      if (!p.ribs.empty()) ++seen[k + "ribs"];
      if (!p.bosses.empty()) ++seen[k + "bosses"];
      if (p.rim_outer_fillet > 0 || p.rim_inner_fillet > 0) ++seen[k + "rim fillets"];
      if (p.cut == RimCut::kCylinder) ++seen[k + (p.concave_up ? "up" : "down")];
      if (p.cut == RimCut::kStepped && p.step_slant_rad > 0) ++seen[k + "slanted riser"];
    }
  }
  // Every variant has its kind of features in most plans.
  EXPECT_GE(seen["0:dip"], 30);
  EXPECT_EQ(seen["0:ribs"], static_cast<int>(kPlanSeeds));
  EXPECT_GE(seen["1:bosses"], 30);
  EXPECT_GE(seen["2:ribs"], 30);
  EXPECT_GE(seen["2:bosses"], 20);
  EXPECT_GE(seen["3:bosses"], 30);
  EXPECT_GE(seen["2:up"], 10);
  EXPECT_GE(seen["2:down"], 10);
  EXPECT_GE(seen["1:slanted riser"], 10);
  for (int v = 0; v < kVariants; ++v) EXPECT_GE(seen[std::to_string(v) + ":rim fillets"], 10);
}

TEST(ContouredRimTest, PartsAreValidAndTheirRimIsThePlannedPartingSurface) {
  for (uint32_t seed : kSeeds) {
    for (int v = 0; v < kVariants; ++v) {
      const ContouredRimPlan plan = PlanContouredRim(v, seed);
      const LabeledPart* part = testing::CachedPart("contoured_rim", v, seed);
      ASSERT_NE(part, nullptr);
      SCOPED_TRACE(part->name + " seed " + std::to_string(seed));
      testing::ExpectWellFormed(*part);  // BRepCheck, one closed solid, every face labeled
      EXPECT_EQ(part->transition, TransitionType::kSimple);
      EXPECT_EQ(part->outer_bottom, ConcavityType::kNonConcave);
      const TopTools_IndexedMapOfShape faces = FaceMapOf(*part);
      const double tol = 1e-3 * plan.box.length;
      int rim = 0, tilted = 0, risers = 0, dips = 0, high = 0, low = 0;
      Bnd_Box rim_tops;  // the rim faces other than risers and dips
      for (size_t i = 0; i < part->faces.size(); ++i) {
        const FaceLabel& l = part->faces[i];
        EXPECT_EQ(l.origin.find("outside the part"), std::string::npos)
            << "face " << i << ": a rim tool face that should lie in the air";
        EXPECT_EQ(l.origin.find("rim of the opening"), std::string::npos)
            << "face " << i << ": the tall shell's flat rim survived the cut";
        if (!IsRimFace(l)) continue;
        ++rim;
        EXPECT_TRUE(IsExactly(l, T::kTransition)) << "face " << i << " " << l.origin;
        const testing::FaceGeometry g = GeometryOf(TopoDS::Face(faces(static_cast<int>(i) + 1)));
        const double tilt = std::acos(std::clamp(g.normal.Z(), -1.0, 1.0)) * 180 / M_PI;
        if (StartsWith(l.origin, kRimRiserOrigin)) {
          ++risers;
          EXPECT_GT(tilt, 45) << "face " << i;  // a riser faces along the part
          continue;
        }
        if (StartsWith(l.origin, kCableDipOrigin)) {
          ++dips;
          continue;
        }
        BRepBndLib::Add(faces(static_cast<int>(i) + 1), rim_tops);
        // Every rim top faces up within the plan's limit (4.1.1 Region I).
        EXPECT_LE(tilt, kMaxRimTiltDeg + 0.5) << "face " << i << " " << l.origin;
        if (tilt > 1) ++tilted;
        if (plan.cut == RimCut::kSloped) {
          EXPECT_NEAR(tilt, plan.slope_rad * 180 / M_PI, 0.05) << "face " << i;
          EXPECT_NEAR(g.centroid.Z(), plan.RimZ(g.centroid.X(), g.centroid.Y()), tol);
        }
        if (plan.cut == RimCut::kStepped) {
          EXPECT_LT(tilt, 0.01) << "face " << i;
          if (std::abs(g.centroid.Z() - plan.base_z) < tol) ++low;
          if (std::abs(g.centroid.Z() - plan.base_z - plan.step_rise) < tol) ++high;
        }
      }
      EXPECT_GE(rim, 1);
      if (plan.cut == RimCut::kStepped) {
        EXPECT_EQ(tilted, 0);
        EXPECT_GE(low, 1);
        EXPECT_GE(high, 1);
        EXPECT_EQ(risers, 2) << "the riser crosses the two side walls";
      } else {
        // The rim climbs and falls with the parting surface: at least half its planned
        // height range over the outer skin's outline at the top of the part.
        ASSERT_FALSE(rim_tops.IsVoid());
        double x0, y0, z0, x1, y1, z1;
        rim_tops.Get(x0, y0, z0, x1, y1, z1);
        const double hx = plan.box.length / 2, hy = plan.box.width / 2;
        double lo = plan.RimZ(0, 0), hi = lo;
        for (double u : {-1.0, 0.0, 1.0}) {
          for (double w : {-1.0, 0.0, 1.0}) {
            lo = std::min(lo, plan.RimZ(u * hx, w * hy));
            hi = std::max(hi, plan.RimZ(u * hx, w * hy));
          }
        }
        EXPECT_GE(z1 - z0, 0.5 * (hi - lo)) << "the rim is not contoured";
        if (plan.cut == RimCut::kSloped) { EXPECT_GE(tilted, 1); }
        EXPECT_EQ(risers, 0);
      }
      EXPECT_EQ(dips > 0, plan.dip.has_value());
      // Features: ribs and bosses are the only inner protrusions.
      const int protrusions = testing::CountAccepting(*part, T::kInnerProtrusion);
      EXPECT_EQ(protrusions > 0, !plan.ribs.empty() || !plan.bosses.empty());
      EXPECT_EQ(testing::CountAccepting(*part, T::kOuterProtrusion), 0);
      EXPECT_EQ(testing::CountAccepting(*part, T::kThroughHole), 0);
      EXPECT_GE(testing::CountAccepting(*part, T::kInnerBottom), 1);
      EXPECT_GE(testing::CountAccepting(*part, T::kOuterBottom), 1);
    }
  }
}

// The domed variant's outer bottom is the sphere: its lowest point at z = 0 under the
// centre, its faces facing down but tilted towards the walls.
TEST(ContouredRimTest, DomedVariantHasASphericalOuterBottom) {
  for (uint32_t seed : kSeeds) {
    const LabeledPart* part = testing::CachedPart("contoured_rim", 3, seed);
    ASSERT_NE(part, nullptr);
    const TopTools_IndexedMapOfShape faces = FaceMapOf(*part);
    int spheres = 0;
    for (size_t i = 0; i < part->faces.size(); ++i) {
      const FaceLabel& l = part->faces[i];
      if (l.fillet || l.origin != "domed outer bottom") continue;
      const testing::FaceGeometry g = GeometryOf(TopoDS::Face(faces(static_cast<int>(i) + 1)));
      EXPECT_EQ(g.type, GeomAbs_Sphere);
      EXPECT_TRUE(IsExactly(l, T::kOuterBottom));
      EXPECT_GT(g.centroid.Z(), 0);
      ++spheres;
    }
    EXPECT_EQ(spheres, 1);
  }
}

}  // namespace
}  // namespace shellseg::gen
