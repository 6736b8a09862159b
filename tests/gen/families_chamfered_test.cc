// Checks of the chamfered family (families_chamfered.h): the plans keep every feature on
// the flat inner bottom, apart, below the rim and the holes below l_max, and the parts
// are valid, closed, fully labeled solids hollowed by MakeThickSolid in which every
// chamfer is a plane or cone (no blend) with the type the header gives it. Geometry is
// used only to verify labels made from the history.
#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include <TopoDS.hxx>

#include "core/params.h"
#include "gtest/gtest.h"
#include "tests/gen/families_chamfered.h"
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
constexpr char kFamily[] = "chamfered";

TEST(ChamferedTest, PlansKeepEveryFeatureOnTheFlatFloorApartAndBelowTheRim) {
  const Params params;
  std::map<std::string, int> seen;
  for (uint32_t seed = 1; seed <= kPlanSeeds; ++seed) {
    for (int v = 0; v < kVariants; ++v) {
      SCOPED_TRACE("variant " + std::to_string(v) + " seed " + std::to_string(seed));
      const ChamferedPlan p = PlanChamfered(v, seed);
      const double t = p.dims.thickness, H = p.dims.height;
      const double fx = p.FlatHalfX(), fy = p.FlatHalfY();
      // Every chamfer keeps an inner twin (wider than (2 - sqrt2) t).
      EXPECT_GT(p.bottom_chamfer, 0.6 * t);
      if (p.chamfer_corners) { EXPECT_GT(p.corner_chamfer, t + 1); }
      EXPECT_LT(p.rim_chamfer, 0.5 * t);
      ++seen[p.chamfer_corners ? "chamfered corners" : "rounded corners"];
      if (p.bottom_chamfer > 1.8 * t - 1e-9) ++seen["large bottom chamfer"];
      if (p.rim_chamfer > 0) ++seen["rim chamfer"];
      if (p.root_chamfer > 0) ++seen["root chamfer"];
      for (const ChamferedRib& r : p.ribs) {
        EXPECT_LT(r.top_z, H - 2);
        EXPECT_LT(2 * r.top_chamfer, r.thickness);
      }
      for (const ChamferedBoss& b : p.bosses) {
        ++seen[b.square ? "standoff" : "boss"];
        const double reach = b.radius + p.root_chamfer + 1;
        EXPECT_LT(std::abs(b.x) + reach, fx);
        EXPECT_LT(std::abs(b.y) + reach, fy);
        EXPECT_LT(b.top_z, H - 2);
        for (const ChamferedRib& r : p.ribs) {
          EXPECT_GT(std::abs(b.x - r.x), b.radius * std::sqrt(2.0) + r.thickness / 2 + 2);
        }
        if (!b.square) { EXPECT_GT(b.top_z - b.hole_depth, t + 0.5); }
      }
      for (const ChamferedHole& h : p.holes) {
        ++seen[h.outer_chamfer ? "outer hole chamfer" : "inner hole chamfer"];
        EXPECT_LT(h.Perimeter(), params.hole_max_perimeter_mm);
        EXPECT_LT(h.chamfer, 0.5 * t);
        EXPECT_LT(std::abs(h.x) + h.radius * std::sqrt(2.0) + 1, fx);
        for (const ChamferedBoss& b : p.bosses) {
          EXPECT_GT(std::hypot(h.x - b.x, h.y - b.y),
                    (h.radius + b.radius) * std::sqrt(2.0) + p.root_chamfer + 1);
        }
      }
    }
  }
  for (const char* key : {"chamfered corners", "rounded corners", "large bottom chamfer",
                          "rim chamfer", "root chamfer", "standoff", "boss",
                          "outer hole chamfer", "inner hole chamfer"}) {
    EXPECT_GT(seen[key], 0) << key;
  }
}

TEST(ChamferedTest, PartsAreValidLabeledSolidsWithEveryPlannedChamfer) {
  int root_chamfers = 0;
  for (uint32_t seed : kSeeds) {
    for (int v = 0; v < kVariants; ++v) {
      const ChamferedPlan plan = PlanChamfered(v, seed);
      const LabeledPart* part = testing::CachedPart(kFamily, v, seed);
      ASSERT_NE(part, nullptr);
      SCOPED_TRACE(part->name + " seed " + std::to_string(seed));
      testing::ExpectWellFormed(*part);  // BRepCheck, one closed solid, every face labeled
      testing::ExpectJsonRoundTrip(*part);
      EXPECT_EQ(part->transition, TransitionType::kSimple);
      const TopTools_IndexedMapOfShape faces = FaceMapOf(*part);

      // No chamfer is a blend: planes (cones on round edges), never marked fillet.
      for (size_t i = 0; i < part->faces.size(); ++i) {
        const FaceLabel& l = part->faces[i];
        // " chamfer" as a word ("chamfered ..." names the family's features).
        const size_t at = l.origin.find(" chamfer");
        const bool chamfer =
            (at != std::string::npos && l.origin.compare(at, 10, " chamfered") != 0) ||
            l.origin.find("countersink") != std::string::npos;
        // Fillets named after the chamfers they blend (the rounded corners) are blends.
        if (!chamfer || testing::StartsWith(l.origin, "fillet between") ||
            testing::StartsWith(l.origin, "corner blend") ||
            testing::StartsWith(l.origin, "inner offset of fillet") ||
            testing::StartsWith(l.origin, "inner offset of corner blend")) {
          continue;
        }
        EXPECT_FALSE(l.fillet) << l.origin;
        // Along straight edges a chamfer is a plane.
        if (testing::StartsWith(l.origin, kOuterCornerChamfer) ||
            (plan.chamfer_corners && testing::StartsWith(l.origin, kOuterBottomChamfer))) {
          EXPECT_EQ(GeometryOf(TopoDS::Face(faces(i + 1))).type, GeomAbs_Plane) << l.origin;
        }
      }
      // Outer skin and its inner twin (MakeThickSolid or the same skin cut out).
      if (plan.chamfer_corners) {
        ExpectFeature(*part, kOuterCornerChamfer, T::kOuterWall, 4);
      }
      const std::vector<int> bottom_chamfer = FacesWithPrefix(*part, kOuterBottomChamfer);
      EXPECT_GE(bottom_chamfer.size(), 4u);
      for (int f : bottom_chamfer) {
        EXPECT_EQ(part->faces[f].accepted,
                  (std::vector<FaceType>{T::kOuterWall, T::kOuterBottom}));
        const double nz = GeometryOf(TopoDS::Face(faces(f + 1))).normal.Z();
        EXPECT_LT(nz, -0.5);  // about 45 deg down
        EXPECT_GT(nz, -0.9);
      }
      int inner_bottom_chamfers = 0, inner_corner_chamfers = 0;
      for (const FaceLabel& l : part->faces) {
        const bool inner_twin = testing::StartsWith(l.origin, "inner offset of") ||
                                testing::StartsWith(l.origin, "inner ");
        if (!inner_twin) continue;
        if (l.origin.find("bottom chamfer") != std::string::npos) {
          EXPECT_TRUE(testing::IsExactly(l, T::kInnerBottom)) << l.origin;
          ++inner_bottom_chamfers;
        }
        if (l.origin.find("corner chamfer") != std::string::npos) {
          EXPECT_TRUE(testing::IsExactly(l, T::kInnerWall)) << l.origin;
          ++inner_corner_chamfers;
        }
      }
      EXPECT_GE(inner_bottom_chamfers, 4);
      if (plan.chamfer_corners) { EXPECT_GE(inner_corner_chamfers, 4); }
      if (plan.rim_chamfer > 0) ExpectFeature(*part, kRimChamfer, T::kTransition, 4);

      for (size_t i = 0; i < plan.ribs.size(); ++i) {
        const std::string name = ChamferedRibName(static_cast<int>(i));
        ExpectFeature(*part, name + " top chamfer", T::kInnerProtrusion, 2);
        ExpectFeature(*part, name, T::kInnerProtrusion, 5);  // 2 sides, top, 2 chamfers
      }
      for (size_t i = 0; i < plan.bosses.size(); ++i) {
        const ChamferedBoss& b = plan.bosses[i];
        const std::string name = ChamferedBossName(static_cast<int>(i));
        ExpectFeature(*part, name + " top chamfer", T::kInnerProtrusion, b.square ? 8 : 1);
        if (b.square) ExpectFeature(*part, name + " edge chamfer", T::kInnerProtrusion, 4);
        if (!b.square) ExpectFeature(*part, name + " screw hole", T::kInnerProtrusion, 2);
      }
      if (plan.bosses.size() > static_cast<size_t>(std::count_if(
              plan.bosses.begin(), plan.bosses.end(),
              [](const ChamferedBoss& b) { return b.square; }))) {
        ExpectFeature(*part, "chamfered boss countersink", T::kInnerProtrusion, 1);
      }
      for (size_t i = 0; i < plan.holes.size(); ++i) {
        ExpectFeature(*part, ChamferedHoleName(static_cast<int>(i)), T::kThroughHole,
                      plan.holes[i].square ? 4 : 1);
      }
      if (!plan.holes.empty()) {
        ExpectFeature(*part, "chamfered hole chamfer", T::kThroughHole, plan.holes.size());
      }
      if (!FacesWithPrefix(*part, "chamfered rib/boss root chamfer").empty()) {
        EXPECT_GT(plan.root_chamfer, 0);
        ++root_chamfers;
      }
      EXPECT_EQ(static_cast<int>(part->protrusion_groups.size()), plan.ExpectedGroups());
      // Nothing else is a through hole or a protrusion; no outer protrusion at all.
      for (size_t i = 0; i < part->faces.size(); ++i) {
        const FaceLabel& l = part->faces[i];
        EXPECT_EQ(testing::Accepts(l, T::kThroughHole),
                  testing::StartsWith(l.origin, "chamfered hole"))
            << "face " << i << " " << l.origin;
        EXPECT_EQ(testing::Accepts(l, T::kInnerProtrusion),
                  testing::StartsWith(l.origin, "chamfered rib") ||
                      testing::StartsWith(l.origin, "chamfered boss"))
            << "face " << i << " " << l.origin;
        EXPECT_FALSE(testing::Accepts(l, T::kOuterProtrusion)) << "face " << i << " " << l.origin;
      }
    }
  }
  EXPECT_GT(root_chamfers, 0) << "some part has root chamfers";
}

TEST(ChamferedTest, SameSeedGivesTheSamePart) {
  testing::ExpectSameSeedGivesTheSamePart(kFamily, kVariants, 11);
}

}  // namespace
}  // namespace shellseg::gen
