// Checks of the grids family (families_grids.h): the plans give every variant its
// features within the limits the labels rely on (grille holes and coring pockets below
// l_max, recesses and the hinge groove shallower than the bottom, recesses small against
// it, blends above r_max on some parts, some parts turned off +Z), and the parts (seeds 7,
// 1 and 11) are valid, closed, fully labeled solids in which every planned feature is
// present with the types the header gives it; the same seed gives the same part. Geometry
// is used only to verify labels made from the construction history.
#include "tests/gen/families_grids.h"

#include <TopoDS.hxx>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "core/params.h"
#include "gtest/gtest.h"
#include "tests/gen/generator.h"
#include "tests/gen/part_checks.h"

namespace shellseg::gen {
namespace {

using testing::ExpectFeature;
using testing::FaceMapOf;
using testing::FacesWithPrefix;
using testing::GeometryOf;
using T = FaceType;

constexpr uint32_t kSeeds[] = {7, 1, 11};
constexpr int kVariants = 4;
constexpr uint32_t kPlanSeeds = 40;
constexpr char kFamily[] = "grids";

TEST(GridsTest, PlansGiveEveryVariantItsFeaturesWithinTheLimits) {
  const Params params;
  const double l_max = params.hole_max_perimeter_mm;
  std::map<std::string, int> seen;
  for (uint32_t seed = 1; seed <= kPlanSeeds; ++seed) {
    for (int v = 0; v < kVariants; ++v) {
      SCOPED_TRACE("variant " + std::to_string(v) + " seed " + std::to_string(seed));
      const GridsPlan plan = PlanGrids(v, seed);
      const double t = plan.dims.thickness, h = plan.dims.height;
      const std::string k = std::to_string(v) + ":";
      const RibGrid& g = plan.grid;
      if (v == 0) {
        EXPECT_EQ(g.kind, GridKind::kHoneycomb);
      }
      if (v == 1) {
        EXPECT_EQ(g.kind, GridKind::kDiagonal);
      }
      if (v == 2) {
        EXPECT_EQ(g.kind, GridKind::kNone);
      }
      if (v == 3) {
        EXPECT_NE(g.kind, GridKind::kNone);
      }
      EXPECT_EQ(g.has_boundary, v == 3);
      if (g.kind != GridKind::kNone) {
        EXPECT_LT(g.top_z, h - t - 2) << "ribs below the rim";
        EXPECT_GT(g.top_z, t + 2);
        EXPECT_GE(g.width, 1.0);
        EXPECT_GT(g.pitch, 2 * g.width + 2) << "cells wider than the ribs";
        ++seen[k + (g.kind == GridKind::kHoneycomb ? "honeycomb" : "diagonal")];
        if (g.clear_of_walls) ++seen[k + "clear"];
      }
      if (v == 0) {
        EXPECT_FALSE(g.low_cells.empty());
      }  // half a grid may have no room
      if (g.kind == GridKind::kHoneycomb) {
        EXPECT_LT(g.low_top_z, g.top_z - 0.5);
        EXPECT_GT(g.low_top_z, t + 0.5);
      } else {
        EXPECT_TRUE(g.low_cells.empty());
      }
      if (g.ring_radius > 0) ++seen[k + "ring"];
      // Grille: each opening below l_max, inside the flat floor (the dome inside it too).
      if (plan.has_grille) {
        const Grille& s = plan.grille;
        EXPECT_LT(s.HolePerimeter(), 0.2 * l_max);
        EXPECT_GT(s.pitch, 2 * s.radius + 0.9) << "holes apart";
        const double reach = s.domed ? s.dome_radius : s.Extent();
        EXPECT_LE(std::abs(s.x) + reach, plan.flat_half_x + 1e-9);
        EXPECT_LE(std::abs(s.y) + reach, plan.flat_half_y + 1e-9);
        if (s.domed) {
          EXPECT_GT(s.dome_radius, s.Extent() + 1);
          EXPECT_LT(s.dome_height, 0.3 * s.dome_radius) << "a shallow dome";
          ++seen[k + "dome"];
        } else {
          ++seen[k + "flat grille"];
        }
        if (s.hex_holes) ++seen[k + "hex holes"];
        EXPECT_GE(s.Holes().size(), 7u);
        if (v == 1) {
          EXPECT_GT(g.ring_radius, s.Extent());
        }
      }
      if (v == 0) {
        EXPECT_FALSE(plan.has_grille);
      }
      // Coring pockets: blind holes below l_max, floors above the inner bottom, webs real.
      for (const CoredPad& p : plan.pads) {
        EXPECT_LT(p.PocketPerimeter(), 0.8 * l_max);
        EXPECT_GE(p.PocketHalfX(), 1.5);
        EXPECT_GE(p.PocketHalfY(), 1.5);
        EXPECT_LT(t + p.floor_web, p.top_z - 1) << "pockets have depth";
        EXPECT_GE(p.web, 1.0);
        ++seen[k + "pad"];
      }
      for (const CoredBoss& b : plan.bosses) {
        EXPECT_LT(b.PocketPerimeter(), 0.8 * l_max);
        EXPECT_GT(b.r_out - b.r_in, 1.5);
        EXPECT_GT(b.r_in, b.bore_radius + 0.9);
        EXPECT_LT(t + b.floor_web, b.top_z - 1);
        EXPECT_LT(b.top_z - b.bore_depth, b.top_z - 1);
        EXPECT_GT(b.top_z - b.bore_depth, t + 0.5) << "blind bore";
        ++seen[k + "boss"];
      }
      if (v < 2) {
        EXPECT_TRUE(plan.pads.empty() && plan.bosses.empty());
      }
      // Recesses: shallower than the bottom, small against it (4.4.2).
      double recess_area = 0;
      for (const FootRecess& f : plan.recesses) {
        EXPECT_LE(f.depth, 0.55 * t + 1e-9);
        EXPECT_GT(f.depth, 0.3 * t);
        recess_area += M_PI * f.radius * f.radius;
        if (f.plug_radius > 0) ++seen[k + "plug"];
      }
      EXPECT_LE(recess_area, 0.031 * 4 * plan.flat_half_x * plan.flat_half_y);
      if (!plan.recesses.empty()) ++seen[k + "recesses"];
      if (plan.has_hinge) {
        EXPECT_LT(plan.hinge.depth, 0.65 * t) << "the hinge keeps a thin web";
        EXPECT_GT(plan.hinge.half_angle_rad, 25 * M_PI / 180) << "flanks in Region II";
        ++seen[k + "hinge"];
      }
      if (plan.LargeBlends()) ++seen[k + "large blends"];
      if (plan.opening != 0) ++seen[k + "turned"];
      if (v < 2) {
        EXPECT_EQ(plan.opening, 0);
      }
    }
  }
  const int most = kPlanSeeds * 3 / 4;
  for (const char* key :
       {"0:honeycomb", "0:recesses", "1:diagonal", "1:ring", "1:flat grille", "2:pad", "2:boss",
        "2:dome", "2:hinge", "2:recesses", "3:boss", "0:clear", "1:clear", "3:clear"}) {
    EXPECT_GE(seen[key], most) << key;
  }
  for (const char* key :
       {"0:large blends", "2:hex holes", "2:plug", "2:turned", "3:turned", "3:honeycomb",
        "3:diagonal", "3:dome", "3:flat grille", "3:hinge", "3:large blends"}) {
    EXPECT_GT(seen[key], 0) << key;
  }
}

TEST(GridsTest, PartsAreValidLabeledSolidsWithEveryPlannedFeature) {
  for (uint32_t seed : kSeeds) {
    for (int v = 0; v < kVariants; ++v) {
      const GridsPlan plan = PlanGrids(v, seed);
      const LabeledPart* part = testing::CachedPart(kFamily, v, seed);
      ASSERT_NE(part, nullptr);
      SCOPED_TRACE(part->name + " seed " + std::to_string(seed));
      testing::ExpectWellFormed(*part);  // BRepCheck, one closed solid, every face labeled
      EXPECT_EQ(part->transition, TransitionType::kSimple);
      EXPECT_EQ(part->outer_bottom, ConcavityType::kNonConcave);
      EXPECT_EQ(part->outer_wall, ConcavityType::kNonConcave);
      const RibGrid& g = plan.grid;
      if (g.kind != GridKind::kNone) {
        // Many rib faces; the floor split into many cells.
        ExpectFeature(*part, g.kind == GridKind::kHoneycomb ? kHoneycombName : kDiagonalName,
                      T::kInnerProtrusion, 20);
        int floors = 0;
        for (const FaceLabel& l : part->faces) floors += !l.fillet && l.origin == "inner bottom";
        EXPECT_GE(floors, 8);
      }
      if (g.has_boundary) ExpectFeature(*part, kBoundaryRibName, T::kInnerProtrusion, 2);
      if (g.ring_radius > 0) ExpectFeature(*part, kRingRibName, T::kInnerProtrusion, 2);
      if (plan.has_grille) {
        const int n = static_cast<int>(plan.grille.Holes().size());
        ExpectFeature(*part, kGrilleHoleName, T::kThroughHole, plan.grille.hex_holes ? 6 * n : n);
        if (plan.grille.domed) {
          ExpectFeature(*part, kDomeOuterName, T::kOuterBottom, 1);
          ExpectFeature(*part, kDomeInnerName, T::kInnerBottom, 1);
        }
      }
      for (size_t i = 0; i < plan.pads.size(); ++i) {
        const std::string name = CoredPadName(static_cast<int>(i));
        ExpectFeature(*part, name + ":", T::kInnerProtrusion, 2);
        for (int k = 0; k < plan.pads[i].nx * plan.pads[i].ny; ++k) {
          // Floor and four sides at least.
          ExpectFeature(*part, name + " pocket " + std::to_string(k), T::kInnerProtrusion, 5);
        }
      }
      for (size_t i = 0; i < plan.bosses.size(); ++i) {
        const std::string name = CoredBossName(static_cast<int>(i));
        ExpectFeature(*part, name + ":", T::kInnerProtrusion, 2);
        ExpectFeature(*part, name + " bore", T::kInnerProtrusion, 2);
        for (int k = 0; k < 4; ++k) {
          // Floor, inner and outer arcs, two sides.
          ExpectFeature(*part, name + " pocket " + std::to_string(k), T::kInnerProtrusion, 5);
        }
      }
      for (size_t i = 0; i < plan.recesses.size(); ++i) {
        const std::string name = FootRecessName(static_cast<int>(i));
        // With a plug hole the recess is the hole's counterbore (coaxial holes, paper 3).
        const bool plug = plan.recesses[i].plug_radius > 0;
        ExpectFeature(*part, name + " floor", plug ? T::kThroughHole : T::kOuterBottom, 1);
        ExpectFeature(*part, name + " side", plug ? T::kThroughHole : T::kOuterBottom, 1);
        if (plug) ExpectFeature(*part, name + " plug hole", T::kThroughHole, 1);
      }
      if (plan.has_hinge) ExpectFeature(*part, kHingeName, T::kOuterBottom, 2);
      // The grid may leave a rib piece in a corner joined to the rest only through the
      // walls: a group of its own.
      EXPECT_GE(static_cast<int>(part->protrusion_groups.size()), plan.ExpectedGroups());
      // No outer protrusion; through holes only where planned.
      for (size_t i = 0; i < part->faces.size(); ++i) {
        const FaceLabel& l = part->faces[i];
        EXPECT_FALSE(testing::Accepts(l, T::kOuterProtrusion)) << "face " << i << " " << l.origin;
        if (l.fillet) continue;
        const bool hole = l.origin.find(kGrilleHoleName) == 0 ||
                          l.origin.find(" plug hole") != std::string::npos ||
                          l.origin.find("counterbore of the plug hole") != std::string::npos;
        EXPECT_EQ(testing::Accepts(l, T::kThroughHole), hole) << "face " << i << " " << l.origin;
      }
    }
  }
}

// The labels agree with the geometry the header describes (in the modelling frame: the
// part turned back to +Z): the hinge flanks and the outer dome face down, rib and pocket
// faces lie above the inner bottom, recess floors inside the bottom slab.
TEST(GridsTest, FeaturesLieWhereTheLabelsSay) {
  for (uint32_t seed : kSeeds) {
    for (int v = 0; v < kVariants; ++v) {
      const GridsPlan plan = PlanGrids(v, seed);
      if (plan.opening != 0) continue;  // the frame checks below are in the modelling frame
      const LabeledPart* part = testing::CachedPart(kFamily, v, seed);
      ASSERT_NE(part, nullptr);
      SCOPED_TRACE(part->name + " seed " + std::to_string(seed));
      const double t = plan.dims.thickness;
      const TopTools_IndexedMapOfShape faces = FaceMapOf(*part);
      int checked = 0;
      for (size_t i = 0; i < part->faces.size(); ++i) {
        const FaceLabel& l = part->faces[i];
        if (l.fillet) continue;
        const testing::FaceGeometry geo = GeometryOf(TopoDS::Face(faces(static_cast<int>(i) + 1)));
        if (l.origin.rfind(kHingeName, 0) == 0) {
          // 45-60 deg off -Z.
          EXPECT_LT(geo.normal.Z(), -0.49) << "face " << i;
          EXPECT_GT(geo.normal.Z(), -0.71) << "face " << i;
          EXPECT_LT(geo.centroid.Z(), 0.65 * t) << "face " << i;
          ++checked;
        }
        if (l.origin.rfind(kDomeOuterName, 0) == 0) {
          EXPECT_LT(geo.centroid.Z(), 0) << "face " << i;
          ++checked;
        }
        if (l.origin.rfind("cored ", 0) == 0 || l.origin.rfind(kHoneycombName, 0) == 0 ||
            l.origin.rfind(kDiagonalName, 0) == 0) {
          EXPECT_GT(geo.centroid.Z(), t / 2) << "face " << i << " " << l.origin;
          ++checked;
        }
        if (l.origin.find(" floor (shallow recess") != std::string::npos) {
          EXPECT_LT(geo.normal.Z(), -0.99) << "face " << i;
          EXPECT_GT(geo.centroid.Z(), 0);
          EXPECT_LT(geo.centroid.Z(), 0.6 * t);
          ++checked;
        }
      }
      EXPECT_GT(checked, 0);
    }
  }
}

// Seed 2's variant-0 honeycomb at the planned cell size passes 1000 faces (1042): the part
// is built with a coarser grid and stays within the generator's face range.
TEST(GridsTest, AFineGridOnALargeFloorIsBuiltCoarser) {
  EXPECT_GT(PlanGrids(0, 2, 1).grid.pitch, 1.2 * PlanGrids(0, 2, 0).grid.pitch);
  const LabeledPart* part = testing::CachedPart(kFamily, 0, 2);
  ASSERT_NE(part, nullptr);
  EXPECT_LE(part->faces.size(), 1000u);
  EXPECT_GE(part->faces.size(), 300u) << "still a full grid";
}

TEST(GridsTest, SameSeedGivesTheSamePart) {
  testing::ExpectSameSeedGivesTheSamePart(kFamily, kVariants, 7);
}

}  // namespace
}  // namespace shellseg::gen
