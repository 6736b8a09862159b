// Checks of the large_openings family (families_openings.h): the plans give each variant
// its openings (all larger than l_max, apart from each other and the walls), and in the
// parts every opening is lined by TRANSITION faces across the shell's thickness, with its
// finishes, collar, screw holes and ribs labelled as the header's convention says, while
// the shell round them keeps its labels. Geometry is used only to verify labels made
// from the construction history.
#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <vector>

#include <BRepBndLib.hxx>
#include <Bnd_Box.hxx>

#include "core/params.h"
#include "gtest/gtest.h"
#include "tests/gen/families_openings.h"
#include "tests/gen/generator.h"
#include "tests/gen/part_checks.h"

namespace shellseg::gen {
namespace {

using testing::CountAccepting;
using testing::CountExactly;
using testing::FaceMapOf;
using testing::IsExactly;
using Kind = LargeOpeningSpec::Kind;
using T = FaceType;

constexpr uint32_t kSeeds[] = {1, 7, 21};
constexpr int kVariants = 4;
// Plans are cheap: many seeds show every variant gets its openings.
constexpr uint32_t kPlanSeeds = 60;

int GroupOf(const LabeledPart& part, int face) {
  for (size_t g = 0; g < part.protrusion_groups.size(); ++g) {
    const std::vector<int>& f = part.protrusion_groups[g].faces;
    if (std::find(f.begin(), f.end(), face) != f.end()) return static_cast<int>(g);
  }
  return -1;
}

std::vector<int> FacesWithOrigin(const LabeledPart& part, const std::string& origin) {
  std::vector<int> out;
  for (size_t i = 0; i < part.faces.size(); ++i) {
    if (part.faces[i].origin == origin) out.push_back(static_cast<int>(i));
  }
  return out;
}

TEST(LargeOpeningsTest, PlansGiveEachVariantItsOpenings) {
  const double l_max = Params{}.hole_max_perimeter_mm;
  int inner_chamfers = 0, inner_fillets = 0, outer_finishes = 0, ribs = 0, root_fillets = 0,
      two_wall_windows = 0;
  for (uint32_t seed = 1; seed <= kPlanSeeds; ++seed) {
    for (int v = 0; v < kVariants; ++v) {
      SCOPED_TRACE("variant " + std::to_string(v) + " seed " + std::to_string(seed));
      const LargeOpeningsPlan plan = PlanLargeOpenings(v, seed);
      const BoxShellParams& p = plan.box;
      const double t = p.thickness;
      const int balls = plan.CountOf(Kind::kBallHole), slots = plan.CountOf(Kind::kUSlot);
      const int windows = plan.CountOf(Kind::kBottomWindow);
      const int wall_windows = plan.CountOf(Kind::kWallWindow);
      switch (v) {
        case 0:
          EXPECT_EQ(balls, 1);
          EXPECT_EQ(slots + windows + wall_windows, 0);
          EXPECT_GE(plan.screw_holes.size(), 2u);
          break;
        case 1:
          EXPECT_EQ(balls, 1);
          EXPECT_GE(slots, 1);
          EXPECT_EQ(windows + wall_windows, 0);
          EXPECT_TRUE(plan.ribs.empty());
          break;
        case 2:
          EXPECT_EQ(windows, 1);
          EXPECT_GE(slots, 1);
          EXPECT_EQ(balls + wall_windows, 0);
          break;
        default:
          EXPECT_GE(wall_windows, 1);
          EXPECT_EQ(windows, 1);
          EXPECT_EQ(balls + slots, 0);
          EXPECT_GE(plan.screw_holes.size(), 2u);
          two_wall_windows += wall_windows == 2;
          break;
      }
      ribs += static_cast<int>(plan.ribs.size());
      for (const LargeOpeningSpec& o : plan.openings) {
        SCOPED_TRACE(o.Name());
        // Larger than l_max: not a hole of paper 3 but a free edge of the shell.
        EXPECT_GT(o.Perimeter(), 1.05 * l_max);
        if (o.kind == Kind::kBallHole) {
          EXPECT_GE(o.radius, 17.5);  // 35-60 mm balls
          EXPECT_LE(o.radius, 30.0);
          EXPECT_EQ(v == 0, o.inner_edge.present()) << "a collar bore has no inner edge";
          EXPECT_EQ(v == 1, o.collar_height > 0);
          root_fillets += o.collar_root_fillet > 0;
          if (o.collar_height > 0) {
            EXPECT_LT(t + o.collar_height, p.height - 4);
          }
        }
        if (o.kind == Kind::kUSlot) {
          EXPECT_GE(o.slot_width, 1.0);
          EXPECT_LE(o.slot_width, 2.0);
        }
        if (v == 2 && o.kind == Kind::kBottomWindow) {
          EXPECT_TRUE(o.inner_edge.present());
        }
        // Finishes fit in the wall together.
        EXPECT_LT(o.inner_edge.size + o.outer_edge.size, 0.9 * t);
        inner_chamfers += o.inner_edge.kind == EdgeFinish::Kind::kChamfer;
        inner_fillets += o.inner_edge.kind == EdgeFinish::Kind::kFillet;
        outer_finishes += o.outer_edge.present();
        if (o.kind == Kind::kWallWindow) {
          // In the flat part of its wall: clear of the bottom fillets, the rim and the
          // vertical corners by at least two wall thicknesses.
          const double bottom_zone = std::max(p.bottom_fillet, t + InnerBottomRadius(p));
          EXPECT_GT(o.z - o.width / 2, bottom_zone + 2 * t);
          EXPECT_LE(o.z + o.width / 2, p.height - 3 * t);
          EXPECT_LT(std::abs(o.x) + o.length / 2, p.length / 2 - p.vertical_fillet - 2 * t);
          continue;
        }
        // On the flat floor, a few wall thicknesses from the walls' fillets.
        const PlanRect f = o.Footprint();
        const double bottom_zone = std::max(p.bottom_fillet, t + InnerBottomRadius(p));
        EXPECT_LE(std::max(std::abs(f.x0), std::abs(f.x1)), p.length / 2 - bottom_zone - 3 * t);
        EXPECT_LE(std::max(std::abs(f.y0), std::abs(f.y1)), p.width / 2 - bottom_zone - 3 * t);
        for (const LargeOpeningSpec& other : plan.openings) {
          if (&other == &o || !other.InBottom()) continue;
          EXPECT_FALSE(f.Overlaps(other.Footprint(), 3 * t - 1e-9)) << other.Name();
        }
        for (const ScrewHoleSpec& h : plan.screw_holes) {
          const PlanRect hr{h.x - h.radius, h.x + h.radius, h.y - h.radius, h.y + h.radius};
          EXPECT_FALSE(f.Overlaps(hr, 3 * t - 1e-9)) << h.Name();
        }
        for (const FloorRibSpec& r : plan.ribs) {
          const PlanRect rr{std::min(r.x_wall, r.x_end), std::max(r.x_wall, r.x_end),
                            r.y - r.width / 2, r.y + r.width / 2};
          EXPECT_FALSE(f.Overlaps(rr, 3.0)) << r.Name() << " must stop short of " << o.Name();
        }
      }
      for (const ScrewHoleSpec& h : plan.screw_holes) {
        EXPECT_LT(2 * M_PI * h.radius, 0.5 * l_max) << "screw holes stay holes (paper 3)";
      }
    }
  }
  // Both finishes, outer finishes, collar root fillets, ribs and a second wall window all
  // occur over the seeds.
  EXPECT_GT(inner_chamfers, 10);
  EXPECT_GT(inner_fillets, 10);
  EXPECT_GT(outer_finishes, 10);
  EXPECT_GT(root_fillets, 5);
  EXPECT_GT(ribs, 20);
  EXPECT_GT(two_wall_windows, 3);
  EXPECT_LT(two_wall_windows, static_cast<int>(kPlanSeeds));
}

TEST(LargeOpeningsTest, PartsAreWellFormedWithTheShellLabelsKept) {
  for (uint32_t seed : kSeeds) {
    for (int v = 0; v < kVariants; ++v) {
      const LargeOpeningsPlan plan = PlanLargeOpenings(v, seed);
      const LabeledPart* part = testing::CachedPart("large_openings", v, seed);
      ASSERT_NE(part, nullptr);
      SCOPED_TRACE(part->name + " seed " + std::to_string(seed));
      testing::ExpectWellFormed(*part);
      EXPECT_EQ(part->transition, TransitionType::kSimple);
      EXPECT_EQ(part->outer_bottom, ConcavityType::kNonConcave);
      // TRANSITION: the rim's faces plus every opening's lining and finishes.
      int opening_faces = 0, outer_finish_faces = 0, collars = 0;
      for (const LargeOpeningSpec& o : plan.openings) {
        opening_faces += o.LiningFaces() * (1 + (o.inner_edge.present() ? 1 : 0));
        outer_finish_faces += o.outer_edge.present() ? o.LiningFaces() : 0;
        collars += o.collar_height > 0;
      }
      EXPECT_EQ(CountExactly(*part, T::kTransition), RimTransitionFaceCount(plan.box) + opening_faces);
      EXPECT_EQ(CountAccepting(*part, T::kTransition),
                RimTransitionFaceCount(plan.box) + opening_faces + outer_finish_faces);
      // Only the small screw holes are THROUGH_HOLE: one cylinder each.
      EXPECT_EQ(CountAccepting(*part, T::kThroughHole), static_cast<int>(plan.screw_holes.size()));
      // One group per rib and per collar.
      EXPECT_EQ(part->protrusion_groups.size(), plan.ribs.size() + collars);
      for (const GroupLabel& g : part->protrusion_groups) EXPECT_EQ(g.side, Side::kInner);
      // Openings make holes in the skins but split none of them: one floor (the tongue of
      // a U slot stays part of it), one outer bottom, four walls on each side.
      int floors = 0, outer_bottoms = 0, inner_walls = 0, outer_walls = 0;
      for (const FaceLabel& l : part->faces) {
        if (l.fillet) continue;
        floors += IsExactly(l, T::kInnerBottom);
        outer_bottoms += IsExactly(l, T::kOuterBottom);
        inner_walls += IsExactly(l, T::kInnerWall);
        outer_walls += IsExactly(l, T::kOuterWall);
      }
      EXPECT_EQ(floors, 1);
      EXPECT_EQ(outer_bottoms, 1);
      EXPECT_EQ(inner_walls, 4);
      EXPECT_EQ(outer_walls, 4);
    }
  }
}

// What the faces round one opening are: its lining, finishes and collar, found by origin.
struct OpeningFaces {
  std::vector<int> lining, inner_finish, outer_finish, collar;
  std::set<int> All() const {
    std::set<int> all(lining.begin(), lining.end());
    all.insert(inner_finish.begin(), inner_finish.end());
    all.insert(outer_finish.begin(), outer_finish.end());
    return all;
  }
};
OpeningFaces Collect(const LabeledPart& part, const LargeOpeningSpec& o) {
  OpeningFaces f;
  f.lining = FacesWithOrigin(part, o.LiningOrigin());
  if (o.inner_edge.present()) f.inner_finish = FacesWithOrigin(part, o.InnerFinishOrigin());
  if (o.outer_edge.present()) f.outer_finish = FacesWithOrigin(part, o.OuterFinishOrigin());
  for (size_t i = 0; i < part.faces.size(); ++i) {
    if (part.faces[i].origin.find(o.CollarOrigin()) != std::string::npos) {
      f.collar.push_back(static_cast<int>(i));
    }
  }
  return f;
}

TEST(LargeOpeningsTest, EveryOpeningIsLinedByTransitionFacesAcrossTheShell) {
  int openings = 0, collars = 0;
  for (uint32_t seed : kSeeds) {
    for (int v = 0; v < kVariants; ++v) {
      const LargeOpeningsPlan plan = PlanLargeOpenings(v, seed);
      const LabeledPart* part = testing::CachedPart("large_openings", v, seed);
      ASSERT_NE(part, nullptr);
      const TopTools_IndexedMapOfShape faces = FaceMapOf(*part);
      TopTools_IndexedDataMapOfShapeListOfShape edge_faces;
      TopExp::MapShapesAndAncestors(part->part.shape, TopAbs_EDGE, TopAbs_FACE, edge_faces);
      const double t = plan.box.thickness;
      const double tol = 1e-3 * t;
      for (const LargeOpeningSpec& o : plan.openings) {
        SCOPED_TRACE(part->name + " seed " + std::to_string(seed) + " " + o.Name());
        ++openings;
        const OpeningFaces f = Collect(*part, o);
        const bool wall = o.kind == Kind::kWallWindow;
        const T inner_skin = wall ? T::kInnerWall : T::kInnerBottom;
        const T outer_skin = wall ? T::kOuterWall : T::kOuterBottom;
        ASSERT_EQ(static_cast<int>(f.lining.size()), o.LiningFaces());
        EXPECT_EQ(static_cast<int>(f.inner_finish.size()),
                  o.inner_edge.present() ? o.LiningFaces() : 0);
        EXPECT_EQ(static_cast<int>(f.outer_finish.size()),
                  o.outer_edge.present() ? o.LiningFaces() : 0);
        for (int i : f.lining) EXPECT_TRUE(IsExactly(part->faces[i], T::kTransition)) << i;
        for (int i : f.inner_finish) {
          EXPECT_TRUE(IsExactly(part->faces[i], T::kTransition)) << i;
          EXPECT_EQ(part->faces[i].fillet, o.inner_edge.kind == EdgeFinish::Kind::kFillet);
        }
        for (int i : f.outer_finish) {
          EXPECT_EQ(part->faces[i].accepted, (std::vector<T>{T::kTransition, outer_skin})) << i;
        }
        // The opening's faces touch only each other, the two skins round it and (a ball
        // hole's bore) the collar; they reach both skins, so they span the thickness.
        const std::set<int> own = f.All();
        const std::set<int> collar(f.collar.begin(), f.collar.end());
        bool touches_inner = false, touches_outer = false;
        for (int i : own) {
          for (int j : testing::AdjacentFaceIndices(faces, edge_faces, i)) {
            if (own.count(j)) continue;
            const FaceLabel& n = part->faces[j];
            const bool inner = IsExactly(n, inner_skin) && !n.fillet;
            const bool outer = IsExactly(n, outer_skin) && !n.fillet;
            const bool on_collar = collar.count(j) > 0;
            EXPECT_TRUE(inner || outer || on_collar)
                << "face " << i << " touches face " << j << " (" << n.origin << ")";
            touches_inner = touches_inner || inner || on_collar;
            touches_outer = touches_outer || outer;
          }
        }
        EXPECT_TRUE(touches_inner);
        EXPECT_TRUE(touches_outer);
        // Across the shell: bottom openings from the outer bottom (z = 0) to the floor
        // (z = t) or the collar top; a wall window through the whole wall.
        Bnd_Box box;
        for (int i : own) BRepBndLib::AddOptimal(faces(i + 1), box, false, false);
        double x0, y0, z0, x1, y1, z1;
        box.Get(x0, y0, z0, x1, y1, z1);
        if (wall) {
          // Centred on the drafted wall's mid-surface at the window's height.
          const double mid = plan.box.width / 2 +
                             o.z * std::tan(plan.box.draft_deg * M_PI / 180) - t / 2;
          EXPECT_GT(y1 - y0, 0.99 * t);
          EXPECT_LT(std::abs(o.wall_sign * (y0 + y1) / 2 - mid), t);
        } else {
          EXPECT_NEAR(z0, 0, tol);
          EXPECT_NEAR(z1, t + o.collar_height, tol);
        }
        if (o.collar_height > 0) {
          // Outer side, top and root fillet: INNER_PROTRUSION, one group without the bore.
          ++collars;
          EXPECT_EQ(f.collar.size(), o.collar_root_fillet > 0 ? 3u : 2u);
          const int group = f.collar.empty() ? -1 : GroupOf(*part, f.collar[0]);
          EXPECT_GE(group, 0);
          for (int i : f.collar) {
            EXPECT_TRUE(IsExactly(part->faces[i], T::kInnerProtrusion)) << i;
            EXPECT_EQ(GroupOf(*part, i), group);
          }
          EXPECT_EQ(GroupOf(*part, f.lining[0]), -1);
        } else {
          EXPECT_TRUE(f.collar.empty());
        }
      }
    }
  }
  EXPECT_GE(openings, 20);
  EXPECT_EQ(collars, 3);
}

TEST(LargeOpeningsTest, ScrewHolesAndRibsKeepTheirOwnLabels) {
  int holes = 0, ribs = 0;
  for (uint32_t seed : kSeeds) {
    for (int v = 0; v < kVariants; ++v) {
      const LargeOpeningsPlan plan = PlanLargeOpenings(v, seed);
      const LabeledPart* part = testing::CachedPart("large_openings", v, seed);
      ASSERT_NE(part, nullptr);
      SCOPED_TRACE(part->name + " seed " + std::to_string(seed));
      const TopTools_IndexedMapOfShape faces = FaceMapOf(*part);
      TopTools_IndexedDataMapOfShapeListOfShape edge_faces;
      TopExp::MapShapesAndAncestors(part->part.shape, TopAbs_EDGE, TopAbs_FACE, edge_faces);
      for (const ScrewHoleSpec& h : plan.screw_holes) {
        const std::vector<int> f = FacesWithOrigin(*part, h.Name());
        ASSERT_EQ(f.size(), 1u) << h.Name();
        ++holes;
        EXPECT_TRUE(IsExactly(part->faces[f[0]], T::kThroughHole));
        // Straight through the flat bottom: between the outer bottom and the floor.
        std::set<T> around;
        for (int j : testing::AdjacentFaceIndices(faces, edge_faces, f[0])) {
          around.insert(part->faces[j].accepted[0]);
        }
        EXPECT_EQ(around, (std::set<T>{T::kInnerBottom, T::kOuterBottom})) << h.Name();
      }
      for (const FloorRibSpec& r : plan.ribs) {
        const std::vector<int> f = FacesWithOrigin(*part, r.Name());
        SCOPED_TRACE(r.Name());
        // Top, two sides and the free end (its wall end and foot are buried).
        ASSERT_EQ(f.size(), 4u);
        ++ribs;
        const int group = GroupOf(*part, f[0]);
        EXPECT_GE(group, 0);
        bool on_wall = false, on_floor = false;
        for (int i : f) {
          EXPECT_TRUE(IsExactly(part->faces[i], T::kInnerProtrusion));
          EXPECT_EQ(GroupOf(*part, i), group);
          for (int j : testing::AdjacentFaceIndices(faces, edge_faces, i)) {
            const FaceLabel& n = part->faces[j];
            on_wall = on_wall || IsExactly(n, T::kInnerWall);
            on_floor = on_floor || IsExactly(n, T::kInnerBottom);
            // Short of every opening.
            EXPECT_FALSE(testing::Accepts(n, T::kTransition)) << n.origin;
            EXPECT_FALSE(IsExactly(n, T::kThroughHole)) << n.origin;
          }
        }
        EXPECT_TRUE(on_wall);
        EXPECT_TRUE(on_floor);
      }
    }
  }
  EXPECT_GE(holes, 10);
  EXPECT_GE(ribs, 4);
}

}  // namespace
}  // namespace shellseg::gen
