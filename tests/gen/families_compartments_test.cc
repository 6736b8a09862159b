// Checks of the compartments family (families_compartments.h): the plans give every
// variant its kind of part within the limits the labels rely on (partitions inside the
// cavity, a chimney window whose perimeter is well off l_max, a slotted tube drafted
// within ε), and the parts are valid, closed, fully labeled solids whose faces carry the
// reading of the header. Geometry is used only to verify labels made from the
// construction history.
#include <cmath>
#include <string>
#include <vector>

#include <TopoDS.hxx>

#include "absl/strings/str_cat.h"
#include "core/params.h"
#include "gtest/gtest.h"
#include "tests/gen/families_compartments.h"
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

// Protrusion groups are the edge-connected sets of protrusion faces (4.3.4 (1)). A
// full-height partition's top is the rim's (TRANSITION), so nothing joins its two sides
// over the top: each side, with the sides of the partitions and ribs it meets, rings one
// compartment. Every group holds faces of partitions, ribs or the chimney only, and every
// side of a full-height partition is in one.
void ExpectGroupsOfTheWalls(const LabeledPart& part, const CompartmentsPlan& p) {
  if (p.has_tube) {
    EXPECT_TRUE(part.protrusion_groups.empty());
    return;
  }
  std::vector<int> group_of(part.faces.size(), -1);
  for (size_t g = 0; g < part.protrusion_groups.size(); ++g) {
    for (int f : part.protrusion_groups[g].faces) {
      EXPECT_EQ(group_of[f], -1) << "face " << f << " in two groups";
      group_of[f] = static_cast<int>(g);
      const std::string& o = part.faces[f].origin;
      EXPECT_TRUE(o.find(kPartitionOrigin) != std::string::npos ||
                  o.find(kRibOrigin) != std::string::npos ||
                  o.find("chimney") != std::string::npos)
          << "face " << f << " " << o;
    }
  }
  for (size_t i = 0; i < p.walls.size(); ++i) {
    if (!p.walls[i].full_height) continue;
    for (int f : FacesWithPrefix(part, absl::StrCat(kPartitionOrigin, " ", i, " side"))) {
      EXPECT_GE(group_of[f], 0) << "face " << f;
    }
  }
  // At least one group per full-height partition side facing a compartment of its own.
  EXPECT_GE(static_cast<int>(part.protrusion_groups.size()), p.FullHeightPartitions());
}

TEST(CompartmentsTest, PlansGiveEveryVariantItsKindWithinTheLimits) {
  const double l_max = Params{}.hole_max_perimeter_mm;
  for (uint32_t seed = 1; seed <= kPlanSeeds; ++seed) {
    for (int v = 0; v < kVariants; ++v) {
      SCOPED_TRACE("variant " + std::to_string(v) + " seed " + std::to_string(seed));
      const CompartmentsPlan p = PlanCompartments(v, seed);
      const double t = p.dims.thickness;
      EXPECT_EQ(p.kind, v);
      EXPECT_GE(t, 1.2);
      EXPECT_LE(t, 3.0);
      EXPECT_GE(p.dims.plan.draft_rad, 1.0 * M_PI / 180 - 1e-12);
      EXPECT_LE(p.dims.plan.draft_rad, 4.0 * M_PI / 180 + 1e-12);
      EXPECT_GE(p.partition_draft_rad, 0.5 * M_PI / 180 - 1e-12);
      EXPECT_LE(p.partition_draft_rad, 1.5 * M_PI / 180 + 1e-12);
      EXPECT_EQ(p.has_chimney, v == 1);
      EXPECT_EQ(p.has_tube, v == 2);
      EXPECT_DOUBLE_EQ(p.l_max, l_max);
      const double hx = p.dims.plan.half_x - t, hy = p.dims.plan.half_y - t;
      for (const CompartmentWall& w : p.walls) {
        EXPECT_GE(w.width_top, 0.8);
        EXPECT_LE(w.width_top, t + 1e-9);
        // Inside the cavity and clear of its corner fillets.
        EXPECT_LT(std::abs(w.offset), (w.along_x ? hy : hx) - p.dims.plan.corner_radius);
        if (w.full_height) {
          EXPECT_DOUBLE_EQ(w.top_z, p.dims.height);
        } else {
          EXPECT_LT(w.top_z, 0.8 * p.dims.height);
          EXPECT_GT(w.top_z, 0.3 * p.dims.height);
        }
      }
      switch (v) {
        case 0:
          EXPECT_GE(p.FullHeightPartitions(), 1);
          EXPECT_LE(p.FullHeightPartitions(), 3);
          EXPECT_EQ(p.Ribs(), 0);
          break;
        case 1: {
          // The window's perimeter keeps 25 % off l_max, so its lining has one reading.
          const double perimeter = p.ChimneyWindowPerimeter();
          EXPECT_TRUE(perimeter > 1.25 * l_max || perimeter < 0.75 * l_max) << perimeter;
          EXPECT_GT(p.chimney.half_x - p.chimney.wall, 2.0);
          EXPECT_GT(p.chimney.half_y - p.chimney.wall, 2.0);
          // The chimney stands inside the cavity, off its walls.
          EXPECT_LT(std::abs(p.chimney.cx) + p.chimney.half_x, hx);
          EXPECT_LT(p.chimney.half_y, hy);
          if (p.chimney_tied) {
            EXPECT_EQ(p.FullHeightPartitions(), 2);
          }
          break;
        }
        case 2:
          EXPECT_TRUE(p.walls.empty());
          EXPECT_LE(p.tube.tube.draft_rad, Params{}.draft_angle_deg * M_PI / 180);
          EXPECT_GT(p.tube.tube.corner_radius, p.tube.thickness);
          EXPECT_LT(p.tube.slit_width, p.tube.tube.half_y - p.tube.tube.corner_radius + 1e-9);
          EXPECT_GT(p.tube.collar.half_x, p.tube.tube.half_x + 1.9);
          break;
        default:
          EXPECT_GE(p.FullHeightPartitions(), 1);
          EXPECT_GE(p.Ribs(), 1);
          EXPECT_LE(p.Ribs(), 3);
          break;
      }
    }
  }
}

TEST(CompartmentsTest, PartsAreValidLabeledSolidsWithTheHeadersReading) {
  for (uint32_t seed : kSeeds) {
    for (int v = 0; v < kVariants; ++v) {
      const CompartmentsPlan plan = PlanCompartments(v, seed);
      const LabeledPart* part = testing::CachedPart("compartments", v, seed);
      ASSERT_NE(part, nullptr);
      SCOPED_TRACE(part->name + " seed " + std::to_string(seed));
      testing::ExpectWellFormed(*part);  // BRepCheck, one closed solid, every face labeled
      testing::ExpectJsonRoundTrip(*part);
      EXPECT_EQ(part->transition, TransitionType::kSimple);
      EXPECT_EQ(part->outer_bottom, ConcavityType::kNonConcave);
      EXPECT_EQ(part->outer_wall, ConcavityType::kNonConcave);
      // The rim is one flat face; the partitions' tops are part of it.
      EXPECT_EQ(FacesWithPrefix(*part, "rim:").size(), 1u);
      ExpectFeature(*part, "rim:", T::kTransition, 1);
      EXPECT_TRUE(FacesWithPrefix(*part, std::string(kPartitionOrigin) + " 0 top").empty())
          << "a partition's top is merged with the rim";
      for (size_t i = 0; i < plan.walls.size(); ++i) {
        const std::string name =
            plan.walls[i].full_height ? absl::StrCat(kPartitionOrigin, " ", i)
                                      : absl::StrCat(kRibOrigin, " ", i);
        // Both sides at least (a rib cut by a partition has more pieces).
        ExpectFeature(*part, name + " ", T::kInnerProtrusion, 2);
      }
      EXPECT_TRUE(FacesWithPrefix(*part, "partition end").empty()) << "ends are buried";
      if (plan.has_chimney) {
        ExpectFeature(*part, kChimneyOrigin, T::kInnerProtrusion, 4);
        ExpectFeature(*part, kChimneyLiningOrigin,
                      plan.ChimneyWindowIsLarge() ? T::kTransition : T::kThroughHole, 4);
        const std::vector<int> tops = FacesWithPrefix(*part, "chimney top");
        if (plan.chimney_tied) {
          EXPECT_TRUE(tops.empty()) << "a tied chimney's top is the rim's";
        } else {
          ExpectFeature(*part, "chimney top", T::kInnerProtrusion, 1);
        }
      }
      if (plan.has_tube) {
        ExpectFeature(*part, "tube outside", T::kOuterWall, 4);
        ExpectFeature(*part, "bore wall", T::kInnerWall, 4);
        ExpectFeature(*part, "collar top", T::kOuterWall, 1);
        ExpectFeature(*part, "collar rim", T::kOuterWall, 4);
        ExpectFeature(*part, "collar underside", T::kOuterBottom, 1);
        EXPECT_EQ(FacesWithPrefix(*part, "collar underside").size(), 1u);
        ExpectFeature(*part, kSlitOrigin, T::kTransition, 2);
        EXPECT_EQ(FacesWithPrefix(*part, kSlitOrigin).size(), 2u) << "one face a side";
      } else {
        ExpectFeature(*part, "inner bottom", T::kInnerBottom, 1);
        ExpectFeature(*part, "outer bottom", T::kOuterBottom, 1);
        ExpectFeature(*part, "outer wall", T::kOuterWall, 4);
        ExpectFeature(*part, "inner wall", T::kInnerWall, 4);
      }
      ExpectGroupsOfTheWalls(*part, plan);
      // Partition sides stand upright across the cavity; the rim is the top of the part.
      const TopTools_IndexedMapOfShape faces = FaceMapOf(*part);
      for (size_t i = 0; i < part->faces.size(); ++i) {
        const FaceLabel& l = part->faces[i];
        EXPECT_FALSE(testing::Accepts(l, T::kFlange)) << "face " << i << " " << l.origin;
        EXPECT_FALSE(testing::Accepts(l, T::kInnerStepWall)) << "face " << i << " " << l.origin;
        const testing::FaceGeometry g = GeometryOf(TopoDS::Face(faces(static_cast<int>(i) + 1)));
        if (!l.fillet && StartsWith(l.origin, "rim:")) {
          EXPECT_GT(g.normal.Z(), 0.999);
          EXPECT_NEAR(g.centroid.Z(), plan.has_tube ? plan.tube.height : plan.dims.height, 1e-3);
        }
        if (!l.fillet && StartsWith(l.origin, kPartitionOrigin) && g.type == GeomAbs_Plane) {
          EXPECT_LT(std::abs(g.normal.Z()), std::sin(2.0 * M_PI / 180)) << "face " << i;
        }
        if (!testing::Accepts(l, T::kThroughHole) && !testing::Accepts(l, T::kTransition) &&
            StartsWith(l.origin, kChimneyLiningOrigin)) {
          ADD_FAILURE() << "face " << i << " lining of another type";
        }
      }
    }
  }
}

TEST(CompartmentsTest, SameSeedGivesTheSamePart) {
  testing::ExpectSameSeedGivesTheSamePart("compartments", kVariants, 11);
}

}  // namespace
}  // namespace shellseg::gen
