// Checks of the clips family (families_clips.h): the plans give every variant its
// features within the limits the labels rely on (hooks standing on the floor or on the
// rim with a real undercut, windows and pin holes below l_max, knuckles sunk into the
// wall below the rim with the pin hole outside the wall, locating bosses with a socket
// inside the shell or a pin, crush ribs inside the bore, lids shallow with a recess
// shallower than half the wall), and the parts are valid, closed, fully labeled solids
// in which every planned feature has the types the header gives it. Geometry is used only
// to verify labels made from the history.
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include <TopoDS.hxx>

#include "core/params.h"
#include "gtest/gtest.h"
#include "tests/gen/families_clips.h"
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
constexpr char kFamily[] = "clips";

double InnerHalf(const ClipsPlan& p, double half, double z) {
  return shell_blocks::HalfExtentAt(half, p.dims.plan, p.dims.thickness, z);
}

TEST(ClipsTest, PlansGiveEveryVariantItsFeaturesWithinTheLimits) {
  const Params params;
  const double l_max = params.hole_max_perimeter_mm, r_max = params.fillet_max_radius_mm;
  std::map<std::string, int> seen;
  for (uint32_t seed = 1; seed <= kPlanSeeds; ++seed) {
    for (int v = 0; v < kVariants; ++v) {
      SCOPED_TRACE("variant " + std::to_string(v) + " seed " + std::to_string(seed));
      const ClipsPlan plan = PlanClips(v, seed);
      const shell_blocks::ShellDims& d = plan.dims;
      const double t = d.thickness, h = d.height;
      EXPECT_EQ(plan.lid, v % 2 == 1);
      EXPECT_LT(d.plan.corner_radius, r_max);
      EXPECT_LT(d.bottom_radius, r_max);
      if (plan.lid) {
        EXPECT_LE(h, 12.0) << "a lid is shallow";
      } else {
        EXPECT_GE(h, 18.0);
      }
      // Hooks: floor hooks on bases, rim hooks on lids; a real undercut at the tip, the
      // tip still a face, the beam drafted.
      ASSERT_EQ(plan.hooks.size(), 2u);
      for (const ClipHook& k : plan.hooks) {
        EXPECT_EQ(k.on_rim, plan.lid);
        EXPECT_GT(k.draft_rad, 0);
        EXPECT_GE(k.barb_depth, 0.7);
        EXPECT_LT(k.barb_height, 0.5 * k.length);
        EXPECT_GT(k.thickness - 2 * k.length * std::tan(k.draft_rad), 0.5) << "tip width";
        const double root_z = k.on_rim ? h : t;
        if (k.on_rim) {
          // Standing on the rim: the beam's back inside the outer wall by >= 0.15 t.
          const double rim = t / std::cos(d.plan.draft_rad);
          EXPECT_LT(k.back + k.thickness, 0);
          EXPECT_GT(k.back, -0.9 * rim);
          ++seen["rim hook"];
          if (k.root_fillet > 0) ++seen["rim hook root fillet"];
        } else {
          // In front of the wall, clear of the bottom blend; the tip below the rim.
          EXPECT_GT(k.back, std::max(0.0, d.bottom_radius - t) + 1.9);
          EXPECT_LT(root_z + k.length, h - 2);
          ++seen["floor hook"];
          if (k.root_fillet > 0) ++seen["floor hook root fillet"];
        }
        const double along_half = k.wall < 2 ? d.plan.half_y : d.plan.half_x;
        EXPECT_LT(std::abs(k.along) + k.width / 2,
                  InnerHalf(plan, along_half, t) - (d.plan.corner_radius - t) - 2)
            << "on the straight stretch of the wall";
      }
      // Latch windows (bases) below the rim, below l_max.
      EXPECT_EQ(plan.windows.empty(), plan.lid);
      for (const LatchWindow& w : plan.windows) {
        EXPECT_LT(w.Perimeter(), 0.5 * l_max);
        EXPECT_LE(w.top_z, h - 2.5);
        for (const ClipHook& k : plan.hooks) {
          if (k.wall == w.wall) {
            EXPECT_GT(std::abs(k.along - w.along), (k.width + w.width) / 2 + 3);
          }
        }
      }
      // Hinge knuckles: sunk into the wall, below the rim, above the bottom blend, the pin
      // hole outside the outer wall.
      EXPECT_EQ(plan.has_hinge, v >= 2);
      if (plan.has_hinge) {
        const HingePlan& g = plan.hinge;
        EXPECT_LT(g.offset, g.radius) << "sunk into the wall";
        EXPECT_GE(g.offset - g.pin_radius, 0.99) << "pin hole outside the wall";
        EXPECT_LE(g.z + g.radius, h - 1.2 + 1e-9);
        EXPECT_GE(g.z - g.radius, d.bottom_radius + 0.8 - 1e-9);
        EXPECT_LT(g.PinPerimeter(), 0.2 * l_max);
        EXPECT_GE(g.x0.size(), 2u);
        for (size_t k = 1; k < g.x0.size(); ++k) EXPECT_GT(g.x0[k] - g.x0[k - 1], g.length + 5);
        EXPECT_GT(g.x0.front(), -(d.plan.half_x - d.plan.corner_radius));
        EXPECT_LT(g.x0.back() + g.length, d.plan.half_x - d.plan.corner_radius);
        ++seen[g.x0.size() == 3 ? "3 knuckles" : "2 knuckles"];
      }
      // Locating bosses: sockets on bases, pins on lids, diagonal to each other.
      EXPECT_EQ(plan.locators.size(), v < 2 ? 2u : 0u);
      for (const LocatingBoss& b : plan.locators) {
        EXPECT_EQ(b.pin, plan.lid);
        EXPECT_LT(b.inset, b.radius) << "merged into the wall";
        EXPECT_LT(b.socket_radius, b.radius - 1.0) << "the socket stays in the boss";
        EXPECT_LT(b.socket_radius, b.inset + t - 0.6) << "and off the outer wall";
        EXPECT_LE(b.socket_depth, h - t - 4 + 1e-9);
      }
      if (plan.locators.size() == 2) {
        EXPECT_LT(plan.locators[0].x * plan.locators[1].x, 0);
        EXPECT_LT(plan.locators[0].side * plan.locators[1].side, 0);
      }
      // Crush-rib bosses: ribs inside the bore, the bore inside the boss.
      for (const CrushBoss& c : plan.crush_bosses) {
        const double top_r = c.radius - (c.top_z - t) * std::tan(c.draft_rad);
        EXPECT_GT(top_r - c.bore_radius, 0.4 + 0.6) << "the ribs' backs buried in the boss";
        EXPECT_GT(c.bore_radius - c.rib_height, 0.8);
        EXPECT_GE(c.ribs, 3);
        EXPECT_GE(c.top_z - c.bore_depth, t + 1.5 - 1e-9);
        if (c.gussets > 0) ++seen["gussets"];
      }
      EXPECT_EQ(plan.crush_bosses.size(), plan.lid ? (v == 3 ? 1u : 0u) : 2u);
      // Lids: the thumb recess shallower than half the wall and on the flat top; the
      // notch above the floor.
      EXPECT_EQ(plan.has_thumb_recess, plan.lid);
      if (plan.has_thumb_recess) {
        EXPECT_LT(plan.thumb_depth, 0.5 * t);
        EXPECT_LT(std::abs(plan.thumb_x) + plan.thumb_radius, d.plan.half_x - d.bottom_radius - 3);
        EXPECT_LT(std::abs(plan.thumb_y) + plan.thumb_radius, d.plan.half_y - d.bottom_radius - 3);
      }
      if (plan.has_notch) {
        EXPECT_TRUE(plan.lid);
        EXPECT_LE(plan.notch_radius, h - t - 3 + 1e-9);
        for (const LocatingBoss& b : plan.locators) {
          if (b.side == plan.notch_side) {
            EXPECT_GT(std::abs(b.x - plan.notch_x), plan.notch_radius + b.radius + 3);
          }
        }
        for (const ClipHook& k : plan.hooks) {
          if (k.wall == (plan.notch_side > 0 ? 3 : 2)) {
            EXPECT_GT(std::abs(k.along - plan.notch_x), plan.notch_radius + k.width / 2 + 3);
          }
        }
        ++seen["notch"];
      }
    }
  }
  for (const char* key : {"rim hook", "rim hook root fillet", "floor hook",
                          "floor hook root fillet", "3 knuckles", "2 knuckles", "gussets",
                          "notch"}) {
    EXPECT_GT(seen[key], 0) << key;
  }
}

TEST(ClipsTest, PartsAreValidLabeledSolidsWithEveryPlannedFeature) {
  int chamfered_pins = 0, rim_fillets = 0;
  for (uint32_t seed : kSeeds) {
    for (int v = 0; v < kVariants; ++v) {
      const ClipsPlan plan = PlanClips(v, seed);
      const LabeledPart* part = testing::CachedPart(kFamily, v, seed);
      ASSERT_NE(part, nullptr);
      SCOPED_TRACE(part->name + " seed " + std::to_string(seed));
      testing::ExpectWellFormed(*part);  // BRepCheck, one closed solid, every face labeled
      testing::ExpectJsonRoundTrip(*part);
      EXPECT_EQ(part->transition, TransitionType::kSimple);
      EXPECT_EQ(part->outer_bottom, ConcavityType::kNonConcave);
      EXPECT_EQ(part->outer_wall, ConcavityType::kNonConcave);
      const TopTools_IndexedMapOfShape faces = FaceMapOf(*part);
      const double h = plan.dims.height;

      for (size_t i = 0; i < plan.hooks.size(); ++i) {
        const ClipHook& k = plan.hooks[i];
        const std::string name =
            (k.on_rim ? RimHookName(static_cast<int>(i)) : SnapHookName(static_cast<int>(i))) + ":";
        // Back, front, two ends, top, ramp, land, catch face.
        ExpectFeature(*part, name, T::kInnerProtrusion, 8);
        bool catch_face = false;
        for (int f : FacesWithPrefix(*part, name)) {
          const testing::FaceGeometry g = GeometryOf(TopoDS::Face(faces(f + 1)));
          if (k.on_rim) { EXPECT_GT(g.centroid.Z(), h - 1e-6) << "above the rim"; }
          catch_face |= g.normal.Z() < -0.99;  // the undercut faces down
        }
        EXPECT_TRUE(catch_face) << name;
      }
      for (size_t i = 0; i < plan.windows.size(); ++i) {
        ExpectFeature(*part, LatchWindowName(static_cast<int>(i)), T::kThroughHole, 4);
      }
      if (plan.has_hinge) {
        for (size_t i = 0; i < plan.hinge.x0.size(); ++i) {
          // The cylinder and its two end faces.
          ExpectFeature(*part, HingeKnuckleName(static_cast<int>(i)), T::kOuterProtrusion, 3);
          ExpectFeature(*part, HingePinHoleName(static_cast<int>(i)), T::kThroughHole, 1);
        }
      }
      for (size_t i = 0; i < plan.locators.size(); ++i) {
        const std::string name = LocatingBossName(static_cast<int>(i));
        ExpectFeature(*part, name + ":", T::kInnerProtrusion, 1);
        if (plan.locators[i].pin) {
          ExpectFeature(*part, name + " pin", T::kInnerProtrusion, 2);  // side, top
        } else {
          ExpectFeature(*part, name + " socket", T::kInnerProtrusion, 2);  // bore, floor
        }
      }
      // The locating bosses' tops are one face with the rim (Unify): one planar face
      // facing up at the rim's height, TRANSITION.
      int rim_faces = 0;
      for (size_t i = 0; i < part->faces.size(); ++i) {
        const testing::FaceGeometry g = GeometryOf(TopoDS::Face(faces(static_cast<int>(i) + 1)));
        if (g.type == GeomAbs_Plane && g.normal.Z() > 0.999 && std::abs(g.centroid.Z() - h) < 1e-6) {
          ++rim_faces;
          EXPECT_TRUE(testing::IsExactly(part->faces[i], T::kTransition)) << part->faces[i].origin;
        }
      }
      EXPECT_EQ(rim_faces, 1);
      if (!FacesWithPrefix(*part, "locating pin chamfer").empty()) ++chamfered_pins;
      for (size_t i = 0; i < plan.crush_bosses.size(); ++i) {
        const CrushBoss& c = plan.crush_bosses[i];
        const std::string name = CrushBossName(static_cast<int>(i));
        ExpectFeature(*part, name + ":", T::kInnerProtrusion, 2);       // side, top
        ExpectFeature(*part, name + " bore", T::kInnerProtrusion, 2);   // wall, floor
        for (int r = 0; r < c.ribs; ++r) {
          // Front, two sides, top (the lead-in).
          ExpectFeature(*part, name + " crush rib " + std::to_string(r), T::kInnerProtrusion, 4);
        }
        for (int g = 0; g < c.gussets; ++g) {
          ExpectFeature(*part, name + " gusset " + std::to_string(g), T::kInnerProtrusion, 3);
        }
      }
      if (plan.has_thumb_recess) ExpectFeature(*part, kThumbRecessName, T::kOuterBottom, 1);
      if (plan.has_notch) ExpectFeature(*part, kFingerNotchName, T::kTransition, 1);
      // Fillets: the rim hooks' root fillets are the ambiguous pair, every other one on a
      // feature an exact protrusion.
      for (const FaceLabel& l : part->faces) {
        if (!l.fillet || !testing::Accepts(l, T::kInnerProtrusion)) continue;
        if (testing::StartsWith(l.origin, "rim hook")) {
          ++rim_fillets;
          EXPECT_EQ(l.accepted, (std::vector<FaceType>{T::kTransition, T::kInnerProtrusion}))
              << l.origin;
        } else {
          EXPECT_TRUE(testing::IsExactly(l, T::kInnerProtrusion)) << l.origin;
        }
      }
      EXPECT_EQ(static_cast<int>(part->protrusion_groups.size()), plan.ExpectedGroups());
      // Nothing else is a through hole or a protrusion.
      for (size_t i = 0; i < part->faces.size(); ++i) {
        const FaceLabel& l = part->faces[i];
        const std::string& o = l.origin;
        EXPECT_EQ(testing::Accepts(l, T::kThroughHole),
                  testing::StartsWith(o, "latch window") || testing::StartsWith(o, "hinge pin hole"))
            << "face " << i << " " << o;
        EXPECT_EQ(testing::Accepts(l, T::kOuterProtrusion), testing::StartsWith(o, "hinge knuckle"))
            << "face " << i << " " << o;
        if (!l.fillet) {
          const bool inner = testing::StartsWith(o, "snap hook") ||
                             testing::StartsWith(o, "rim hook") ||
                             testing::StartsWith(o, "crush-rib boss") ||
                             (testing::StartsWith(o, "locating") && o.find(" top") == std::string::npos);
          EXPECT_EQ(testing::Accepts(l, T::kInnerProtrusion), inner) << "face " << i << " " << o;
        }
      }
    }
  }
  EXPECT_GT(chamfered_pins, 0) << "some lid has chamfered locating pins";
  EXPECT_GT(rim_fillets, 0) << "some lid has rim hooks with root fillets";
}

TEST(ClipsTest, SameSeedGivesTheSamePart) {
  testing::ExpectSameSeedGivesTheSamePart(kFamily, kVariants, 11);
}

}  // namespace
}  // namespace shellseg::gen
