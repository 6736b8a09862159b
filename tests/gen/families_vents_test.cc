// Checks of the vents family (families_vents.h): the plans give every variant its
// features within the limits the labels rely on (slot openings below l_max, recesses
// shallower than the bottom and small against it, louver hoods clear of their slots),
// and the parts are valid, closed, fully labeled solids in which every planned feature
// is present with the types the header gives it. Geometry is used only to verify labels
// made from the construction history.
#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include <TopoDS.hxx>

#include "core/params.h"
#include "gtest/gtest.h"
#include "tests/gen/families_vents.h"
#include "tests/gen/generator.h"
#include "tests/gen/part_checks.h"

namespace shellseg::gen {
namespace {

using testing::FaceMapOf;
using testing::ExpectFeature;
using testing::FacesWithPrefix;
using testing::GeometryOf;
using testing::IsExactly;
using T = FaceType;

constexpr uint32_t kSeeds[] = {7, 1};
constexpr int kVariants = 4;
constexpr uint32_t kPlanSeeds = 40;

int Count(const std::vector<BottomRecess>& v, BottomRecess::Kind k) {
  return static_cast<int>(
      std::count_if(v.begin(), v.end(), [&](const BottomRecess& r) { return r.kind == k; }));
}
int Count(const std::vector<BottomRelief>& v, BottomRelief::Kind k) {
  return static_cast<int>(
      std::count_if(v.begin(), v.end(), [&](const BottomRelief& r) { return r.kind == k; }));
}

TEST(VentsTest, PlansGiveEveryVariantItsFeaturesWithinTheLimits) {
  const double l_max = Params{}.hole_max_perimeter_mm;
  // How many plans (of kPlanSeeds) of each variant kind have a feature.
  std::map<std::string, int> seen;
  for (uint32_t seed = 1; seed <= kPlanSeeds; ++seed) {
    for (int v = 0; v < kVariants; ++v) {
      SCOPED_TRACE("variant " + std::to_string(v) + " seed " + std::to_string(seed));
      const VentsPlan plan = PlanVents(v, seed);
      const double t = plan.dims.thickness;
      const std::string k = std::to_string(v) + ":";
      // Slots: openings well below l_max, shapes and surfaces as the variant says.
      for (const VentSlot& s : plan.slots) {
        EXPECT_LT(s.Perimeter(), 0.75 * l_max);
        EXPECT_GT(s.length, s.width);
        if (v == 0) { EXPECT_EQ(s.shape, SlotShape::kObround); }
        if (v == 1) { EXPECT_EQ(s.shape, SlotShape::kRectangular); }
        if (v == 0) { EXPECT_EQ(s.surface, VentSurface::kBottom); }
        if (v == 1) { EXPECT_NE(s.surface, VentSurface::kBottom); }
        if (v == 2) {
          EXPECT_EQ(s.shape, s.surface == VentSurface::kBottom ? SlotShape::kRectangular
                                                               : SlotShape::kObround);
        }
        if (s.surface == VentSurface::kBottom) {
          EXPECT_LE(std::abs(s.u) + (s.long_along_u ? s.length : s.width) / 2, plan.flat_half_x);
          EXPECT_LE(std::abs(s.v) + (s.long_along_u ? s.width : s.length) / 2, plan.flat_half_y);
        }
      }
      if (plan.BottomSlots() >= 3) ++seen[k + "bottom slots"];
      if (plan.WallSlots() >= 2) ++seen[k + "wall slots"];
      // Louvers: only on variants 1 and 3, the hood's root above the slot's top, its top
      // below the rim.
      if (v == 0 || v == 2) { EXPECT_TRUE(plan.louvers.empty()); }
      for (const Louver& l : plan.louvers) {
        EXPECT_EQ(l.slot.shape, SlotShape::kRectangular);
        EXPECT_NE(l.slot.surface, VentSurface::kBottom);
        EXPECT_GT(l.root_z, l.slot.v + l.slot.width / 2 + 1.0);
        EXPECT_LT(l.root_z + l.hood_thickness, plan.dims.height - t - 2);
        EXPECT_GT(l.angle_rad, 20 * M_PI / 180) << "the hood's top is no near-horizontal face";
        EXPECT_LT(l.slot.Perimeter(), 0.75 * l_max);
        for (const VentSlot& s : plan.slots) EXPECT_NE(s.surface, l.slot.surface);
      }
      if (!plan.louvers.empty()) ++seen[k + "louvers"];
      // Screw holes: heads as the variant says, countersinks and counterbores in a plain
      // bottom shallower than it, bosses tall enough to keep a top round the hole.
      for (const ScrewHole& h : plan.screws) {
        if (v == 0) {
          EXPECT_EQ(h.head, ScrewHole::Head::kCountersunk);
          EXPECT_FALSE(h.boss);
        }
        if (v == 1) {
          EXPECT_EQ(h.head, ScrewHole::Head::kCounterbored);
          EXPECT_TRUE(h.boss);
        }
        if (h.head == ScrewHole::Head::kCounterbored) { EXPECT_GT(h.head_radius, h.radius + 0.9); }
        if (!h.boss) {
          EXPECT_LT(h.head_depth, 0.65 * t);
        } else {
          EXPECT_LT(h.head_depth, h.boss_top_z - 1.5);
          EXPECT_GT(h.boss_radius, h.Footprint() + 1.0);
          EXPECT_GT(h.boss_top_z, t + 3.9);
        }
        EXPECT_LE(std::abs(h.x) + h.Footprint(), plan.flat_half_x);
        EXPECT_LE(std::abs(h.y) + h.Footprint(), plan.flat_half_y);
        if (h.boss) ++seen[k + "boss"];
        ++seen[k + (h.head == ScrewHole::Head::kCountersunk ? "countersunk" : "counterbored")];
      }
      // Recesses: shallower than the bottom, together small against it (so the bottom is
      // not a concave one, 4.4.2).
      for (const BottomRecess& r : plan.recesses) {
        EXPECT_LE(r.depth, 0.55 * t + 1e-9) << r.Name();
        EXPECT_GT(r.depth, 0.25 * t) << r.Name();
      }
      EXPECT_LE(plan.RecessFloorArea(),
                0.03 * (2 * plan.flat_half_x) * (2 * plan.flat_half_y) + 1e-6);
      const int pockets = Count(plan.recesses, BottomRecess::Kind::kFootPocket);
      const int feet = Count(plan.reliefs, BottomRelief::Kind::kFoot);
      EXPECT_TRUE(pockets == 0 || pockets == 4);
      EXPECT_TRUE(feet == 0 || feet == 4);
      EXPECT_FALSE(pockets > 0 && feet > 0) << "rubber feet in pockets or moulded feet";
      if (v == 0 || v == 2) { EXPECT_EQ(pockets, 0); }
      if (v == 1 || v == 2) { EXPECT_EQ(feet, 0); }
      if (pockets > 0) ++seen[k + "pockets"];
      if (feet > 0) ++seen[k + "feet"];
      if (Count(plan.recesses, BottomRecess::Kind::kLogo) > 0) ++seen[k + "logo"];
      if (Count(plan.recesses, BottomRecess::Kind::kGripRamp) > 0) ++seen[k + "ramp"];
      if (Count(plan.reliefs, BottomRelief::Kind::kBar) >= 2) ++seen[k + "bars"];
      if (Count(plan.reliefs, BottomRelief::Kind::kPad) > 0) ++seen[k + "pad"];
      for (const BottomRelief& r : plan.reliefs) EXPECT_GT(r.height, 0.3) << r.Name();
    }
  }
  // Each variant's features occur in most of its plans (a feature may be left out when
  // the part has no room for it).
  const int most = kPlanSeeds * 3 / 4;
  for (const char* key : {"0:bottom slots", "0:countersunk", "0:logo", "0:feet",
                          "1:wall slots", "1:louvers", "1:counterbored", "1:boss", "1:pockets",
                          "1:bars", "2:bottom slots", "2:wall slots", "2:boss", "2:ramp",
                          "2:pad", "3:bottom slots", "3:wall slots", "3:louvers", "3:boss",
                          "3:logo", "3:countersunk", "3:counterbored"}) {
    EXPECT_GE(seen[key], most) << key;
  }
  // Variant 3 mixes: pockets or feet, a ramp when there are no pockets, bars or a pad.
  EXPECT_GT(seen["3:pockets"], 0);
  EXPECT_GT(seen["3:feet"], 0);
  EXPECT_GT(seen["3:ramp"], 0);
  EXPECT_GT(seen["3:bars"], 0);
  EXPECT_GT(seen["3:pad"], 0);
}

TEST(VentsTest, PartsAreValidLabeledSolidsWithEveryPlannedFeature) {
  for (uint32_t seed : kSeeds) {
    for (int v = 0; v < kVariants; ++v) {
      const VentsPlan plan = PlanVents(v, seed);
      const LabeledPart* part = testing::CachedPart("vents", v, seed);
      ASSERT_NE(part, nullptr);
      SCOPED_TRACE(part->name + " seed " + std::to_string(seed));
      testing::ExpectWellFormed(*part);  // BRepCheck, one closed solid, every face labeled
      EXPECT_EQ(part->transition, TransitionType::kSimple);
      EXPECT_EQ(part->outer_bottom, ConcavityType::kNonConcave);
      EXPECT_EQ(part->outer_wall, ConcavityType::kNonConcave);
      for (size_t i = 0; i < plan.slots.size(); ++i) {
        // A rectangular slot has four sides; an obround one two sides and two round ends.
        ExpectFeature(*part, SlotName(plan.slots[i], static_cast<int>(i)), T::kThroughHole, 4);
      }
      for (size_t i = 0; i < plan.louvers.size(); ++i) {
        const std::string name = LouverName(static_cast<int>(i));
        ExpectFeature(*part, name + " slot", T::kThroughHole, 4);
        // The hood: top, underside, tip and two ends out of the wall.
        ExpectFeature(*part, name + " hood", T::kOuterProtrusion, 5);
      }
      for (size_t i = 0; i < plan.screws.size(); ++i) {
        const ScrewHole& h = plan.screws[i];
        const std::string name = ScrewName(h, static_cast<int>(i));
        ExpectFeature(*part, name + " bore", T::kThroughHole, 1);
        // Countersink: the cone; counterbore: its cylinder and the annular step.
        ExpectFeature(*part, name + " head", T::kThroughHole,
                      h.head == ScrewHole::Head::kCountersunk ? 1 : 2);
        // The boss: its side and its top (round the hole).
        if (h.boss) ExpectFeature(*part, BossName(static_cast<int>(i)), T::kInnerProtrusion, 2);
      }
      for (size_t i = 0; i < plan.recesses.size(); ++i) {
        const BottomRecess& r = plan.recesses[i];
        const std::string name = r.Name() + " " + std::to_string(i);
        ExpectFeature(*part, name + " floor", T::kOuterBottom, 1);
        ExpectFeature(*part, name + " side", T::kOuterBottom,
                      r.kind == BottomRecess::Kind::kLogo ? 4 : 1);
        if (r.kind == BottomRecess::Kind::kGripRamp) {
          ExpectFeature(*part, name + " deep end", T::kOuterBottom, 1);
        }
      }
      for (size_t i = 0; i < plan.reliefs.size(); ++i) {
        const BottomRelief& r = plan.reliefs[i];
        // A foot: its side and its underside; a bar or pad: underside and four sides.
        ExpectFeature(*part, r.Name() + " " + std::to_string(i), T::kOuterProtrusion,
                      r.kind == BottomRelief::Kind::kFoot ? 2 : 5);
      }
      EXPECT_EQ(static_cast<int>(part->protrusion_groups.size()), plan.ExpectedGroups());
      // Nothing else is a through hole, an inner or an outer protrusion.
      for (size_t i = 0; i < part->faces.size(); ++i) {
        const FaceLabel& l = part->faces[i];
        if (l.fillet) continue;
        const bool opening = l.origin.find("vent slot") != std::string::npos ||
                             l.origin.find(" slot:") != std::string::npos ||
                             l.origin.find("screw hole") != std::string::npos;
        EXPECT_EQ(testing::Accepts(l, T::kThroughHole), opening) << "face " << i << " " << l.origin;
        EXPECT_EQ(testing::Accepts(l, T::kInnerProtrusion), l.origin.rfind("screw boss", 0) == 0)
            << "face " << i << " " << l.origin;
      }
    }
  }
}

// The labels agree with the geometry the header describes: recess floors face down
// inside the bottom (above the outer bottom, below the inner bottom), recess sides lie in
// the bottom slab, raised features below the outer bottom, louver hoods outside the wall.
TEST(VentsTest, RecessesLieInTheBottomAndReliefsBelowIt) {
  for (uint32_t seed : kSeeds) {
    for (int v = 0; v < kVariants; ++v) {
      const VentsPlan plan = PlanVents(v, seed);
      const LabeledPart* part = testing::CachedPart("vents", v, seed);
      ASSERT_NE(part, nullptr);
      SCOPED_TRACE(part->name + " seed " + std::to_string(seed));
      const double t = plan.dims.thickness;
      const TopTools_IndexedMapOfShape faces = FaceMapOf(*part);
      int reliefs = 0;
      for (size_t i = 0; i < part->faces.size(); ++i) {
        const FaceLabel& l = part->faces[i];
        if (l.fillet) continue;
        const testing::FaceGeometry g = GeometryOf(TopoDS::Face(faces(static_cast<int>(i) + 1)));
        if (l.origin.find("shallow recess") != std::string::npos) {
          EXPECT_GT(g.centroid.Z(), 0) << "face " << i << " " << l.origin;
          EXPECT_LT(g.centroid.Z(), 0.6 * t) << "face " << i << " " << l.origin;
        }
        if (l.origin.find("raised on the outer bottom") != std::string::npos) {
          EXPECT_LT(g.centroid.Z(), 0) << "face " << i << " " << l.origin;
          ++reliefs;
        }
      }
      int floors = 0;
      for (size_t r = 0; r < plan.recesses.size(); ++r) {
        // Facing down, within 8° (the grip ramp's slope) of -Z.
        for (int f : FacesWithPrefix(*part, plan.recesses[r].Name() + " " + std::to_string(r) + " floor")) {
          const testing::FaceGeometry g = GeometryOf(TopoDS::Face(faces(f + 1)));
          EXPECT_LT(g.normal.Z(), -0.99) << "face " << f << " " << part->faces[f].origin;
          ++floors;
        }
      }
      EXPECT_EQ(floors, static_cast<int>(plan.recesses.size()));
      EXPECT_GE(reliefs, 2 * static_cast<int>(plan.reliefs.size()));
    }
  }
}

}  // namespace
}  // namespace shellseg::gen
