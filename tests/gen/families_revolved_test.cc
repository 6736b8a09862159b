// Checks of the revolved family (families_revolved.h): the plans give every variant its
// features within the limits the labels rely on (thread clear of the blend and the rim,
// knurls clear of both, a bead that reaches the outer wall, lug holes outside the wall and
// below l_max, the hub on the flat centre with its bore inside it), and the parts are
// valid, closed, fully labeled solids of revolution (full-turn faces: cones, surfaces of
// revolution, B-splines) in which every planned feature has the types the header gives
// it, and whose labels round-trip. Geometry is used only to verify labels made from the
// history.
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <TopoDS.hxx>

#include "core/params.h"
#include "gtest/gtest.h"
#include "tests/gen/families_revolved.h"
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
constexpr char kFamily[] = "revolved";

TEST(RevolvedTest, PlansGiveEveryVariantItsFeaturesWithinTheLimits) {
  const Params params;
  const double l_max = params.hole_max_perimeter_mm, r_max = params.fillet_max_radius_mm;
  std::map<std::string, int> seen;
  for (uint32_t seed = 1; seed <= kPlanSeeds; ++seed) {
    for (int v = 0; v < kVariants; ++v) {
      SCOPED_TRACE("variant " + std::to_string(v) + " seed " + std::to_string(seed));
      const RevolvedPlan p = PlanRevolved(v, seed);
      const double t = p.thickness, h = p.height;
      EXPECT_EQ(static_cast<int>(p.kind), v);
      EXPECT_GT(p.draft_rad, 0) << "drafted";
      EXPECT_LT(p.corner_radius, r_max);
      switch (p.kind) {
        case RevolvedKind::kScrewCap: {
          EXPECT_TRUE(p.has_thread);
          EXPECT_GT(p.corner_radius - t, 0.3) << "the inner blend exists";
          const double bottom = p.thread_z0 - 0.3 * p.thread_pitch;
          const double top = p.thread_z0 + p.thread_turns * p.thread_pitch + 0.3 * p.thread_pitch;
          EXPECT_GE(bottom, p.corner_radius + 1.5 - 1e-9) << "clear of the inner blend";
          EXPECT_LE(top, h - 2.5 + 1e-9) << "clear of the rim";
          EXPECT_LT(p.thread_depth, 0.5 * p.InnerRadiusAt(h));
          if (p.has_plug_ring) {
            ++seen["plug ring"];
            EXPECT_LT(p.plug_radius,
                      p.InnerRadiusAt(t) - (p.corner_radius - t) - 2 + 1e-9);
            EXPECT_GT(p.plug_radius - p.plug_width, 3);
          }
          if (p.knurl_ribs > 0) ++seen["knurled cap"];
          break;
        }
        case RevolvedKind::kCup: {
          EXPECT_GE(h, 45);
          if (p.bead_radius > 0) {
            ++seen["bead"];
            EXPECT_GT(p.bead_radius, 0.5 * t) << "the bead reaches the outer wall";
            EXPECT_LT(p.bead_radius, t);
          }
          if (p.shoulder_width > 0) {
            ++seen["shoulder"];
            EXPECT_GT(p.shoulder_z, 0.5 * h);
            EXPECT_LT(p.shoulder_z, 0.75 * h);
          }
          if (p.foot_height > 0) {
            ++seen["foot"];
            EXPECT_GT(p.foot_width, 0.8 * t);
          }
          EXPECT_EQ(p.lugs, 2);
          EXPECT_LT(p.LugHolePerimeter(), 0.2 * l_max);
          EXPECT_LT(p.lug_hole_radius, 0.45 * p.lug_length - 0.8) << "hole outside the wall";
          EXPECT_LT(p.lug_hole_radius, p.lug_height / 2 - 1);
          EXPECT_LE(p.lug_z + p.lug_height / 2, h - 4 + 1e-9) << "below the rim";
          break;
        }
        case RevolvedKind::kBowl:
          EXPECT_GT(p.dish_height, 0.25 * h);
          EXPECT_GT(p.dish_flat, p.hub_radius + 3) << "the hub on the flat centre";
          EXPECT_GT(p.dish_radius, p.dish_flat + 10);
          break;
        case RevolvedKind::kKnob:
          EXPECT_GT(p.corner_radius - t, 0.3);
          if (p.knurl_ribs > 0) ++seen["grip ribs"];
          break;
      }
      if (p.knurl_ribs > 0) {
        EXPECT_GE(p.knurl_z0, p.corner_radius + 1.2 - 1e-9) << "clear of the outer blend";
        EXPECT_LE(p.knurl_z1, h - 1.2 + 1e-9) << "clear of the rim: the skirt stays one face";
        EXPECT_LT(p.knurl_ribs * p.knurl_width, 0.6 * 2 * M_PI * p.radius) << "apart";
      }
      EXPECT_EQ(p.has_hub, v >= 2);
      if (p.has_hub) {
        EXPECT_GT(p.hub_radius - p.bore_radius, 1.5);
        EXPECT_LT(p.bore_flat, 0.5 * p.bore_radius) << "a D, not a slot";
        EXPECT_GE(p.hub_top_z - p.bore_depth, t + 0.3) << "a blind bore";
        EXPECT_LT(p.rib_top_z, p.hub_top_z);
        EXPECT_LE(p.hub_top_z, h - 2.5 + 1e-9);
        EXPECT_GE(p.radial_ribs, 3);
      }
    }
  }
  for (const char* key : {"plug ring", "knurled cap", "bead", "shoulder", "foot", "grip ribs"}) {
    EXPECT_GT(seen[key], 0) << key;
  }
}

TEST(RevolvedTest, PartsAreValidLabeledSolidsWithEveryPlannedFeature) {
  int helical = 0, revolution_faces = 0;
  for (uint32_t seed : kSeeds) {
    for (int v = 0; v < kVariants; ++v) {
      const RevolvedPlan plan = PlanRevolved(v, seed);
      const LabeledPart* part = testing::CachedPart(kFamily, v, seed);
      ASSERT_NE(part, nullptr);
      SCOPED_TRACE(part->name + " seed " + std::to_string(seed));
      testing::ExpectWellFormed(*part);  // BRepCheck, one closed solid, every face labeled
      testing::ExpectJsonRoundTrip(*part);
      EXPECT_EQ(part->transition, TransitionType::kSimple);
      EXPECT_EQ(part->outer_bottom, plan.foot_height > 0 ? ConcavityType::kConcave
                                                         : ConcavityType::kNonConcave);
      EXPECT_EQ(part->outer_wall, ConcavityType::kNonConcave);
      const TopTools_IndexedMapOfShape faces = FaceMapOf(*part);
      const double h = plan.height;
      // Faces of revolution: the skins are full turns about Z (no planes among the walls).
      for (size_t i = 0; i < part->faces.size(); ++i) {
        const testing::FaceGeometry g = GeometryOf(TopoDS::Face(faces(static_cast<int>(i) + 1)));
        if (g.type == GeomAbs_SurfaceOfRevolution || g.type == GeomAbs_Cone ||
            g.type == GeomAbs_BSplineSurface) {
          ++revolution_faces;
        }
      }
      // The rim: one face (annulus or bead), TRANSITION, at the top.
      int rims = 0;
      for (const FaceLabel& l : part->faces) {
        if (testing::IsExactly(l, T::kTransition)) ++rims;
      }
      EXPECT_EQ(rims, 1);
      switch (plan.kind) {
        case RevolvedKind::kScrewCap: {
          const std::vector<int> thread = FacesWithPrefix(*part, kThreadName);
          EXPECT_GE(thread.size(), 3u) << "flanks and crest";
          bool rings = false;
          for (int f : thread) {
            EXPECT_TRUE(testing::IsExactly(part->faces[f], T::kInnerProtrusion));
            rings |= part->faces[f].origin.find("ring") != std::string::npos;
          }
          if (!rings) ++helical;
          if (plan.has_plug_ring) ExpectFeature(*part, kPlugRingName, T::kInnerProtrusion, 3);
          break;
        }
        case RevolvedKind::kCup:
          if (plan.bead_radius > 0) ExpectFeature(*part, kBeadName, T::kTransition, 1);
          if (plan.shoulder_width > 0) ExpectFeature(*part, kLedgeName, T::kInnerStepWall, 2);
          if (plan.foot_height > 0) {
            ExpectFeature(*part, std::string(kFootName) + " foot", T::kOuterBottom, 1);
            ExpectFeature(*part, std::string(kFootName) + " inner side", T::kOuterWall, 1);
          }
          for (int k = 0; k < plan.lugs; ++k) {
            const std::string name = std::string(kLugName) + " " + std::to_string(k);
            ExpectFeature(*part, name + " (", T::kOuterProtrusion, 5);
            ExpectFeature(*part, name + " hole", T::kThroughHole, 1);
          }
          break;
        case RevolvedKind::kBowl:
        case RevolvedKind::kKnob: {
          ExpectFeature(*part, std::string(kHubName) + " (", T::kInnerProtrusion, 2);
          ExpectFeature(*part, std::string(kHubName) + " D-bore", T::kInnerProtrusion, 3);
          for (int k = 0; k < plan.radial_ribs; ++k) {
            ExpectFeature(*part, std::string(kRadialRibName) + " " + std::to_string(k),
                          T::kInnerProtrusion, 3);
          }
          if (plan.kind == RevolvedKind::kBowl) {
            bool bspline = false;
            for (int f : FacesWithPrefix(*part, "B-spline dish")) {
              bspline |= GeometryOf(TopoDS::Face(faces(f + 1))).type != GeomAbs_Plane;
            }
            EXPECT_TRUE(bspline) << "the dish is a surface of revolution of a B-spline";
          }
          break;
        }
      }
      for (int k = 0; k < plan.knurl_ribs; ++k) {
        ExpectFeature(*part, std::string(kKnurlName) + " " + std::to_string(k) + " (",
                      T::kOuterProtrusion, 3);
      }
      // Protrusion groups: every planned one, plus the thread's (one helix or a ring each).
      std::set<std::string> thread_groups;
      for (const FaceLabel& l : part->faces) {
        if (testing::StartsWith(l.origin, kThreadName)) thread_groups.insert(l.origin);
      }
      EXPECT_EQ(static_cast<int>(part->protrusion_groups.size()),
                plan.ExpectedGroups() + static_cast<int>(thread_groups.size()));
      // Nothing else is a through hole or a protrusion; nothing is above the rim.
      for (size_t i = 0; i < part->faces.size(); ++i) {
        const FaceLabel& l = part->faces[i];
        const std::string& o = l.origin;
        const bool hole = o.find(" hole (") != std::string::npos;
        EXPECT_EQ(testing::Accepts(l, T::kOuterProtrusion),
                  testing::StartsWith(o, kKnurlName) || (testing::StartsWith(o, kLugName) && !hole))
            << "face " << i << " " << o;
        EXPECT_EQ(testing::Accepts(l, T::kThroughHole), hole) << "face " << i << " " << o;
        const bool inner = testing::StartsWith(o, kThreadName) ||
                           testing::StartsWith(o, kPlugRingName) ||
                           testing::StartsWith(o, kHubName) ||
                           testing::StartsWith(o, kRadialRibName);
        EXPECT_EQ(testing::Accepts(l, T::kInnerProtrusion), inner) << "face " << i << " " << o;
        const testing::FaceGeometry g = GeometryOf(TopoDS::Face(faces(static_cast<int>(i) + 1)));
        EXPECT_LE(g.centroid.Z(), h + plan.bead_radius + 1e-6) << o;
      }
    }
  }
  EXPECT_GT(helical, 0) << "some cap has its thread swept along a helix";
  EXPECT_GT(revolution_faces, 0);
}

TEST(RevolvedTest, SameSeedGivesTheSamePart) {
  testing::ExpectSameSeedGivesTheSamePart(kFamily, kVariants, 11);
}

}  // namespace
}  // namespace shellseg::gen
