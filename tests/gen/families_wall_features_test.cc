// Checks of the wall_features family (families_wall_features.h): every planned feature is
// in the part as its own INNER_PROTRUSION group, attached where the plan puts it (corner
// bosses in both walls of their corner, gussets on wall and floor, hooks with their barb,
// the rib from wall to wall), while the shell around them keeps its labels. Geometry is
// used only to verify labels made from the construction history.
#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "gtest/gtest.h"
#include "tests/gen/families_wall_features.h"
#include "tests/gen/generator.h"
#include "tests/gen/part_checks.h"

namespace shellseg::gen {
namespace {

using testing::CountAccepting;
using testing::FaceMapOf;
using testing::GeometryOf;
using testing::IsExactly;
using T = FaceType;

constexpr uint32_t kSeeds[] = {1, 3, 7};
constexpr int kVariants = 4;

struct Neighbourhood {
  const LabeledPart& part;
  TopTools_IndexedMapOfShape faces;
  TopTools_IndexedDataMapOfShapeListOfShape edge_faces;
  explicit Neighbourhood(const LabeledPart& p) : part(p), faces(FaceMapOf(p)) {
    TopExp::MapShapesAndAncestors(p.part.shape, TopAbs_EDGE, TopAbs_FACE, edge_faces);
  }
  std::vector<int> Of(int i) const { return testing::AdjacentFaceIndices(faces, edge_faces, i); }
  testing::FaceGeometry Geometry(int i) const { return GeometryOf(TopoDS::Face(faces(i + 1))); }
};

int GroupOf(const LabeledPart& part, int face) {
  for (size_t g = 0; g < part.protrusion_groups.size(); ++g) {
    const std::vector<int>& f = part.protrusion_groups[g].faces;
    if (std::find(f.begin(), f.end(), face) != f.end()) return static_cast<int>(g);
  }
  return -1;
}

// Whether `origin` names the feature `name` at position `at` (npos: anywhere): the name
// is not the start of a longer one ("gusset ... at 4" in "gusset ... at 40").
bool NamesFeature(const std::string& origin, const std::string& name, bool at_start) {
  for (size_t at = origin.find(name); at != std::string::npos; at = origin.find(name, at + 1)) {
    const size_t end = at + name.size();
    const bool whole = end == origin.size() || std::string("0123456789.").find(origin[end]) ==
                                                   std::string::npos;
    if (whole && (!at_start || at == 0)) return true;
  }
  return false;
}

// The faces made by one feature (origin starts with its name; foot fillets excluded),
// and what the feature with its foot fillets touches.
struct FeatureFaces {
  std::vector<int> faces;
  std::set<std::string> wall_neighbours;  // sides ("+X", ...) of flat inner walls touched
  bool touches_floor = false;             // touches an INNER_BOTTOM face
};
FeatureFaces Collect(const Neighbourhood& n, const std::string& name) {
  FeatureFaces out;
  for (size_t i = 0; i < n.part.faces.size(); ++i) {
    const FaceLabel& l = n.part.faces[i];
    const bool own_fillet = l.fillet && IsExactly(l, T::kInnerProtrusion) &&
                            NamesFeature(l.origin, name, /*at_start=*/false);
    if (!own_fillet && (l.fillet || !NamesFeature(l.origin, name, /*at_start=*/true))) continue;
    if (!own_fillet) out.faces.push_back(static_cast<int>(i));
    for (int j : n.Of(static_cast<int>(i))) {
      const FaceLabel& m = n.part.faces[j];
      if (IsExactly(m, T::kInnerWall) && !m.fillet) {
        out.wall_neighbours.insert(m.origin.substr(m.origin.size() - 2));
      }
      out.touches_floor = out.touches_floor || IsExactly(m, T::kInnerBottom);
    }
  }
  return out;
}

// Every face of a feature: INNER_PROTRUSION, one group, inside the cavity, touching only
// inner faces and never the rim.
void ExpectOneBuriedGroup(const Neighbourhood& n, const WallFeaturesPlan& plan,
                          const std::string& name, const FeatureFaces& f) {
  SCOPED_TRACE(name);
  ASSERT_FALSE(f.faces.empty()) << "feature missing";
  const int group = GroupOf(n.part, f.faces[0]);
  EXPECT_GE(group, 0);
  for (int i : f.faces) {
    EXPECT_TRUE(IsExactly(n.part.faces[i], T::kInnerProtrusion)) << "face " << i;
    EXPECT_EQ(GroupOf(n.part, i), group) << "face " << i;
    const double z = n.Geometry(i).centroid.Z();
    EXPECT_GT(z, plan.box.thickness);
    EXPECT_LT(z, plan.box.height - 1.0);
    for (int j : n.Of(i)) {
      EXPECT_EQ(SideOf(n.part.faces[j].accepted[0]), Side::kInner) << "face " << i;
      EXPECT_FALSE(IsExactly(n.part.faces[j], T::kTransition)) << "face " << i;
    }
  }
}

// A boss flush with the rim: its top is part of the rim face (the part keeps exactly the
// open box's TRANSITION faces, checked elsewhere), so its side and its blind hole are
// two INNER_PROTRUSION groups, both touching the rim.
void ExpectFlushBoss(const Neighbourhood& n, const std::string& name, const FeatureFaces& f) {
  SCOPED_TRACE(name + " (flush with the rim)");
  std::set<int> side_groups, hole_groups;
  bool side_at_rim = false, hole_at_rim = false;
  for (int i : f.faces) {
    const FaceLabel& l = n.part.faces[i];
    ASSERT_TRUE(IsExactly(l, T::kInnerProtrusion)) << "face " << i << " " << l.origin;
    const bool hole = l.origin == name + ", blind hole";
    (hole ? hole_groups : side_groups).insert(GroupOf(n.part, i));
    for (int j : n.Of(i)) {
      const bool rim = IsExactly(n.part.faces[j], T::kTransition);
      (hole ? hole_at_rim : side_at_rim) |= rim;
      EXPECT_EQ(SideOf(n.part.faces[j].accepted[0]), Side::kInner) << "face " << i;
    }
  }
  ASSERT_EQ(side_groups.size(), 1u);
  ASSERT_EQ(hole_groups.size(), 1u);
  EXPECT_GE(*side_groups.begin(), 0);
  EXPECT_GE(*hole_groups.begin(), 0);
  EXPECT_NE(*side_groups.begin(), *hole_groups.begin());
  EXPECT_TRUE(side_at_rim);
  EXPECT_TRUE(hole_at_rim);
}

TEST(WallFeaturesTest, VariantsMixTheFeatureKinds) {
  for (uint32_t seed : kSeeds) {
    for (int v = 0; v < kVariants; ++v) {
      SCOPED_TRACE("variant " + std::to_string(v) + " seed " + std::to_string(seed));
      const WallFeaturesPlan plan = PlanWallFeatures(v, seed);
      const bool bosses_and_gussets = v != 1, hooks_and_rib = v != 0;
      EXPECT_EQ(!plan.corner_bosses.empty(), bosses_and_gussets);
      EXPECT_EQ(!plan.gussets.empty(), bosses_and_gussets);
      EXPECT_EQ(!plan.hooks.empty(), hooks_and_rib);
      EXPECT_EQ(plan.wall_rib.has_value(), hooks_and_rib);
      if (v == 3) {
        EXPECT_GT(plan.foot_fillet, 0);
      } else if (v != 0) {
        EXPECT_EQ(plan.foot_fillet, 0);
      }
      EXPECT_EQ(plan.flush_bosses, v == 2);
      if (plan.flush_bosses) {
        EXPECT_EQ(plan.box.rim_inner_fillet, 0);
      }
      for (const BossSpec& b : plan.corner_bosses) {
        EXPECT_GT(b.hole_radius, 0) << "screw bosses have a pilot hole";
        if (plan.flush_bosses) {
          EXPECT_EQ(b.top_z, plan.box.height);
        } else {
          EXPECT_LT(b.top_z, plan.box.height - 1.0);
        }
      }
    }
  }
}

TEST(WallFeaturesTest, PartsAreWellFormedWithTheShellLabelsKept) {
  for (uint32_t seed : kSeeds) {
    for (int v = 0; v < kVariants; ++v) {
      const WallFeaturesPlan plan = PlanWallFeatures(v, seed);
      const LabeledPart* part = testing::CachedPart("wall_features", v, seed);
      ASSERT_NE(part, nullptr);
      SCOPED_TRACE(part->name + " seed " + std::to_string(seed));
      testing::ExpectWellFormed(*part);
      const BoxShellParams& p = plan.box;
      EXPECT_EQ(part->transition, TransitionType::kSimple);
      // Features stay below the rim: the transition is the open box's.
      EXPECT_EQ(CountAccepting(*part, T::kTransition), RimTransitionFaceCount(p));
      // One group per feature (a blind hole is in its boss's group unless it opens in the
      // rim, a foot fillet in its feature's).
      EXPECT_EQ(static_cast<int>(part->protrusion_groups.size()), plan.ExpectedGroups());
      for (const GroupLabel& g : part->protrusion_groups) EXPECT_EQ(g.side, Side::kInner);

      const Neighbourhood n(*part);
      const double tol = 1e-6 * (p.length + p.width + p.height);
      const double sin_draft = std::sin(p.draft_deg * M_PI / 180);
      int inner_walls = 0, outer_walls = 0, floors = 0, outer_bottoms = 0;
      for (size_t i = 0; i < part->faces.size(); ++i) {
        const FaceLabel& l = part->faces[i];
        if (l.fillet) continue;
        const testing::FaceGeometry g = n.Geometry(static_cast<int>(i));
        if (IsExactly(l, T::kInnerWall)) {
          // The walls keep one face each: features notch or pierce them, never split them.
          ++inner_walls;
          EXPECT_NEAR(g.normal.Z(), sin_draft, 1e-6) << l.origin;
        } else if (IsExactly(l, T::kOuterWall)) {
          ++outer_walls;
          EXPECT_NEAR(g.normal.Z(), -sin_draft, 1e-6) << l.origin;
        } else if (IsExactly(l, T::kInnerBottom)) {
          ++floors;
          EXPECT_NEAR(g.normal.Z(), 1, 1e-9);
          EXPECT_NEAR(g.centroid.Z(), p.thickness, tol);
        } else if (IsExactly(l, T::kOuterBottom)) {
          ++outer_bottoms;
          EXPECT_NEAR(g.centroid.Z(), 0, tol);
        }
      }
      EXPECT_EQ(inner_walls, 4);
      EXPECT_EQ(outer_walls, 4);
      EXPECT_EQ(outer_bottoms, 1);
      // The wall-to-wall rib cuts the floor in two; nothing else splits it.
      EXPECT_EQ(floors, plan.wall_rib.has_value() ? 2 : 1);
    }
  }
}

TEST(WallFeaturesTest, CornerBossesMergeIntoBothWallsWithTheirBlindHole) {
  int bosses = 0;
  for (uint32_t seed : kSeeds) {
    for (int v = 0; v < kVariants; ++v) {
      const WallFeaturesPlan plan = PlanWallFeatures(v, seed);
      const LabeledPart* part = testing::CachedPart("wall_features", v, seed);
      ASSERT_NE(part, nullptr);
      const Neighbourhood n(*part);
      for (const BossSpec& b : plan.corner_bosses) {
        const std::string name = CornerBossName(b);
        SCOPED_TRACE(part->name + " seed " + std::to_string(seed) + " " + name);
        const FeatureFaces f = Collect(n, name);
        ++bosses;
        if (plan.flush_bosses) {
          ExpectFlushBoss(n, name, f);
        } else {
          ExpectOneBuriedGroup(n, plan, name, f);
        }
        // Merged into the corner: it meets the flat walls on both sides of its corner.
        const std::string x_wall = b.x > 0 ? "+X" : "-X", y_wall = b.y > 0 ? "+Y" : "-Y";
        EXPECT_EQ(f.wall_neighbours, (std::set<std::string>{x_wall, y_wall}));
        // 4.3.4 (1): the blind hole (side and floor) is part of the boss's group; its
        // floor faces up at the planned depth.
        int hole_faces = 0, hole_floors = 0;
        for (int i : f.faces) {
          if (part->faces[i].origin != name + ", blind hole") continue;
          ++hole_faces;
          const testing::FaceGeometry g = n.Geometry(i);
          if (g.type == GeomAbs_Plane) {
            ++hole_floors;
            EXPECT_NEAR(g.normal.Z(), 1, 1e-9);
            EXPECT_NEAR(g.centroid.Z(), b.top_z - b.hole_depth, 1e-6 * plan.box.length);
          }
        }
        EXPECT_EQ(hole_faces, 2);
        EXPECT_EQ(hole_floors, 1);
      }
    }
  }
  EXPECT_GE(bosses, 12);
}

TEST(WallFeaturesTest, GussetsJoinTheirWallAndTheFloorWithASlopedFace) {
  int gussets = 0;
  for (uint32_t seed : kSeeds) {
    for (int v = 0; v < kVariants; ++v) {
      const WallFeaturesPlan plan = PlanWallFeatures(v, seed);
      const LabeledPart* part = testing::CachedPart("wall_features", v, seed);
      ASSERT_NE(part, nullptr);
      const Neighbourhood n(*part);
      for (const GussetSpec& g : plan.gussets) {
        const std::string name = GussetName(g);
        SCOPED_TRACE(part->name + " seed " + std::to_string(seed) + " " + name);
        const FeatureFaces f = Collect(n, name);
        ExpectOneBuriedGroup(n, plan, name, f);
        ++gussets;
        EXPECT_EQ(f.wall_neighbours, std::set<std::string>{g.wall.Name()});
        EXPECT_TRUE(f.touches_floor || plan.foot_fillet > 0);
        // The hypotenuse faces up and away from its wall (into the cavity).
        int sloped = 0;
        for (int i : f.faces) {
          const testing::FaceGeometry geo = n.Geometry(i);
          const double out = g.wall.sign * (g.wall.x_wall ? geo.normal.X() : geo.normal.Y());
          sloped += geo.type == GeomAbs_Plane && geo.normal.Z() > 0.2 && out < -0.2;
        }
        EXPECT_EQ(sloped, 1);
      }
    }
  }
  EXPECT_GE(gussets, 12);
}

TEST(WallFeaturesTest, SnapHooksHaveTheirBarbAndStandWherePlanned) {
  int standing = 0, hanging = 0;
  for (uint32_t seed : kSeeds) {
    for (int v = 0; v < kVariants; ++v) {
      const WallFeaturesPlan plan = PlanWallFeatures(v, seed);
      const LabeledPart* part = testing::CachedPart("wall_features", v, seed);
      ASSERT_NE(part, nullptr);
      const Neighbourhood n(*part);
      for (const SnapHookSpec& h : plan.hooks) {
        const std::string name = h.Name();
        SCOPED_TRACE(part->name + " seed " + std::to_string(seed) + " " + name);
        const FeatureFaces f = Collect(n, name);
        ExpectOneBuriedGroup(n, plan, name, f);
        // The barb's catch face: down on a standing hook, up on a hanging one.
        const double catch_z = h.hanging ? h.tip_z + h.barb_height : h.tip_z - h.barb_height;
        const double catch_normal = h.hanging ? 1 : -1;
        int catches = 0;
        for (int i : f.faces) {
          const testing::FaceGeometry g = n.Geometry(i);
          catches += g.type == GeomAbs_Plane && std::abs(g.normal.Z() - catch_normal) < 1e-9 &&
                     std::abs(g.centroid.Z() - catch_z) < 1e-6 * plan.box.length;
        }
        EXPECT_EQ(catches, 1);
        if (h.hanging) {
          ++hanging;
          EXPECT_EQ(f.wall_neighbours, std::set<std::string>{h.wall.Name()});
          EXPECT_FALSE(f.touches_floor);
        } else {
          ++standing;
          EXPECT_TRUE(f.wall_neighbours.empty()) << "a standing hook keeps its gap to the wall";
          EXPECT_TRUE(f.touches_floor || plan.foot_fillet > 0);
        }
      }
    }
  }
  EXPECT_GE(standing, 6);
  EXPECT_GE(hanging, 3);
}

TEST(WallFeaturesTest, TheWallRibMeetsBothLongWalls) {
  int full_height = 0, ribs = 0;
  for (uint32_t seed : kSeeds) {
    for (int v = 0; v < kVariants; ++v) {
      const WallFeaturesPlan plan = PlanWallFeatures(v, seed);
      if (!plan.wall_rib.has_value()) continue;
      const LabeledPart* part = testing::CachedPart("wall_features", v, seed);
      ASSERT_NE(part, nullptr);
      const Neighbourhood n(*part);
      const std::string name = WallRibName(*plan.wall_rib);
      SCOPED_TRACE(part->name + " seed " + std::to_string(seed) + " " + name);
      const FeatureFaces f = Collect(n, name);
      ExpectOneBuriedGroup(n, plan, name, f);
      ++ribs;
      full_height += plan.full_height_rib;
      EXPECT_EQ(f.wall_neighbours, (std::set<std::string>{"+Y", "-Y"}));
      EXPECT_TRUE(f.touches_floor || plan.foot_fillet > 0);
    }
  }
  EXPECT_GE(ribs, 6);
  EXPECT_GT(full_height, 0);
  EXPECT_LT(full_height, ribs);
}

TEST(WallFeaturesTest, FootFilletsOnlyWherePlannedAndInTheirFeaturesGroup) {
  int filleted_parts = 0;
  for (uint32_t seed : kSeeds) {
    for (int v = 0; v < kVariants; ++v) {
      const WallFeaturesPlan plan = PlanWallFeatures(v, seed);
      const LabeledPart* part = testing::CachedPart("wall_features", v, seed);
      ASSERT_NE(part, nullptr);
      SCOPED_TRACE(part->name + " seed " + std::to_string(seed));
      int foot_fillets = 0;
      for (size_t i = 0; i < part->faces.size(); ++i) {
        const FaceLabel& l = part->faces[i];
        if (!l.fillet || !IsExactly(l, T::kInnerProtrusion)) continue;
        ++foot_fillets;
        // 4.3 intro (protrusion > bottom > wall): the fillet joins its feature's group.
        EXPECT_GE(GroupOf(*part, static_cast<int>(i)), 0) << l.origin;
        if (plan.fillet_boss_feet_only) {
          EXPECT_NE(l.origin.find("boss at"), std::string::npos);
        }
      }
      if (plan.foot_fillet == 0) {
        EXPECT_EQ(foot_fillets, 0);
      }
      filleted_parts += foot_fillets > 0;
    }
  }
  // OCCT may fail to blend a variant's feet (the builder then leaves them sharp), but
  // not all of them.
  EXPECT_GE(filleted_parts, 2);
}

}  // namespace
}  // namespace shellseg::gen
