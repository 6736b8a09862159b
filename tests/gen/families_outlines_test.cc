// Checks of the outlines family (families_outlines.h): the plans give every footprint
// kind its concave corners and radii on both sides of r_max, and the parts are closed,
// fully labeled solids whose outline has concave vertical corners exactly where the plan
// has them (the outer skin concave, the inner skin convex there), with every feature's
// faces present and labeled as the header says. Geometry is used only to verify labels
// made from the construction history.
#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <BRepAdaptor_Surface.hxx>
#include <BRepBndLib.hxx>
#include <Bnd_Box.hxx>
#include <gp_Cylinder.hxx>

#include "core/params.h"
#include "gtest/gtest.h"
#include "tests/gen/families_outlines.h"
#include "tests/gen/generator.h"
#include "tests/gen/part_checks.h"

namespace shellseg::gen {
namespace {

using testing::CountAccepting;
using testing::CountExactly;
using testing::FaceMapOf;
using testing::GeometryOf;
using testing::IsExactly;
using T = FaceType;

constexpr uint32_t kSeeds[] = {1, 7};
constexpr int kVariants = 6;
constexpr uint32_t kPlanSeeds = 40;

std::vector<int> FacesWithOrigin(const LabeledPart& part, const std::string& origin) {
  std::vector<int> out;
  for (size_t i = 0; i < part.faces.size(); ++i) {
    if (part.faces[i].origin == origin) out.push_back(static_cast<int>(i));
  }
  return out;
}
std::vector<int> FacesWithOriginPrefix(const LabeledPart& part, const std::string& prefix) {
  std::vector<int> out;
  for (size_t i = 0; i < part.faces.size(); ++i) {
    if (part.faces[i].origin.rfind(prefix, 0) == 0) out.push_back(static_cast<int>(i));
  }
  return out;
}
int GroupOf(const LabeledPart& part, int face) {
  for (size_t g = 0; g < part.protrusion_groups.size(); ++g) {
    const std::vector<int>& f = part.protrusion_groups[g].faces;
    if (std::find(f.begin(), f.end(), face) != f.end()) return static_cast<int>(g);
  }
  return -1;
}

TEST(OutlinesTest, PlansGiveEveryFootprintItsCornersAndFeatures) {
  const int expected_concave[6] = {1, 2, 2, 0, 0, 1};
  const double r_max = Params{}.fillet_max_radius_mm;
  int inner_below = 0, inner_above = 0, t_joints = 0, holes = 0, foot_fillets = 0;
  std::map<int, int> gusset_counts;
  for (uint32_t seed = 1; seed <= kPlanSeeds; ++seed) {
    for (int v = 0; v < kVariants; ++v) {
      SCOPED_TRACE("variant " + std::to_string(v) + " seed " + std::to_string(seed));
      const OutlinesPlan plan = PlanOutlines(v, seed);
      const double t = plan.thickness;
      EXPECT_EQ(static_cast<int>(plan.kind), v % 6);
      EXPECT_EQ(plan.ConcaveCorners(), expected_concave[v % 6]);
      EXPECT_GE(plan.draft_deg, 1);
      EXPECT_LE(plan.draft_deg, 4);
      EXPECT_GT(plan.InnerBottomRadius(), 0);
      for (const OutlineVertex& c : plan.vertices) {
        // Every corner keeps a real fillet inside and out.
        EXPECT_GT(c.radius, 0.3);
        EXPECT_GE(c.InnerRadius(t), 0.5 - 1e-9);
        (c.InnerRadius(t) < r_max ? inner_below : inner_above) += 1;
      }
      // A rib grid with at least one crossing, and the feature kinds.
      int along_x = 0, along_y = 0;
      for (const GridRib& r : plan.ribs) {
        (r.along_x ? along_x : along_y) += 1;
        t_joints += r.t_joint;
        EXPECT_LT(r.top_z, plan.height - t - 2);
      }
      EXPECT_GE(along_x, 1);
      EXPECT_GE(along_y, 1);
      EXPECT_GE(plan.bosses.size(), 1u);
      EXPECT_EQ(plan.wall_bosses.size(), 1u);
      EXPECT_GE(plan.hooks.size(), 1u);
      for (const GussetedBoss& b : plan.bosses) {
        EXPECT_GE(b.gusset_angles_deg.size(), 2u);
        EXPECT_LE(b.gusset_angles_deg.size(), 4u);
        ++gusset_counts[static_cast<int>(b.gusset_angles_deg.size())];
        EXPECT_LT(b.gusset_z, b.top_z);
        EXPECT_LT(b.hole_radius, 0.75 * b.radius) << "the gussets start outside the hole";
        EXPECT_GT(b.top_z - b.hole_depth, t) << "blind, not through";
      }
      for (const SnapHook& k : plan.hooks) {
        EXPECT_GT(k.gap, k.barb_depth) << "the barb stands free of the wall";
        EXPECT_LT(k.tip_z, plan.height - plan.rim_inner_fillet - 2);
      }
      holes += static_cast<int>(plan.holes.size());
      foot_fillets += plan.foot_fillet > 0;
    }
  }
  // Inner corner radii on both sides of r_max, T joints, 2-4 gussets, holes and foot
  // fillets all occur over the seeds.
  EXPECT_GT(inner_below, 0);
  EXPECT_GT(inner_above, 0);
  EXPECT_GT(t_joints, 0);
  EXPECT_GT(gusset_counts[2] * gusset_counts[3] * gusset_counts[4], 0);
  EXPECT_GT(holes, 0);
  EXPECT_GT(foot_fillets, 0);
}

TEST(OutlinesTest, PartsAreClosedFullyLabeledSolidsOfEveryKind) {
  std::set<OutlineKind> kinds;
  for (uint32_t seed : kSeeds) {
    for (int v = 0; v < kVariants; ++v) {
      const OutlinesPlan plan = PlanOutlines(v, seed);
      const LabeledPart* part = testing::CachedPart("outlines", v, seed);
      ASSERT_NE(part, nullptr);
      SCOPED_TRACE(part->name + " seed " + std::to_string(seed) + " " +
                   OutlineKindName(plan.kind));
      testing::ExpectWellFormed(*part);
      kinds.insert(plan.kind);
      EXPECT_EQ(part->transition, TransitionType::kSimple);
      EXPECT_EQ(part->outer_bottom, ConcavityType::kNonConcave);
      EXPECT_EQ(part->outer_wall, ConcavityType::kNonConcave);
      // The skins: one outer bottom (holes pierce it, nothing splits it), the floor in one
      // or more pieces (ribs running wall to wall split it), one outer wall face per
      // footprint edge and at least one inner wall face per edge (a rib running into a
      // wall may split it).
      int outer_walls = 0, inner_walls = 0, outer_bottoms = 0;
      for (const FaceLabel& l : part->faces) {
        if (l.fillet) continue;
        outer_walls += IsExactly(l, T::kOuterWall) && l.origin.rfind("outer wall edge", 0) == 0;
        inner_walls += IsExactly(l, T::kInnerWall);
        outer_bottoms += IsExactly(l, T::kOuterBottom);
      }
      const int edges = static_cast<int>(plan.vertices.size());
      EXPECT_EQ(outer_walls, edges);
      EXPECT_GE(inner_walls, edges);
      EXPECT_EQ(outer_bottoms, 1);
      EXPECT_GE(CountExactly(*part, T::kInnerBottom), 1);
      EXPECT_EQ(CountAccepting(*part, T::kThroughHole), static_cast<int>(plan.holes.size()));
      for (const FloorHole& h : plan.holes) {
        EXPECT_EQ(FacesWithOrigin(*part, h.Name()).size(), 1u) << h.Name();
      }
      // The flat rim plus its fillet chains: TRANSITION only there.
      for (size_t i = 0; i < part->faces.size(); ++i) {
        const FaceLabel& l = part->faces[i];
        if (!testing::Accepts(l, T::kTransition)) continue;
        EXPECT_TRUE(IsExactly(l, T::kTransition)) << l.origin;
        EXPECT_TRUE(l.origin.find("rim of the opening") != std::string::npos)
            << "face " << i << " " << l.origin;
      }
      EXPECT_GE(CountExactly(*part, T::kTransition), 1);
    }
  }
  EXPECT_EQ(kinds.size(), 6u) << "every footprint kind appears";
}

// The vertical corner fillets (cylinders with a near-vertical axis on the skins): convex
// or concave seen from outside the material. The outline's concave corners are concave on
// the outer skin and convex on the inner one.
struct CornerFillet {
  bool outer = false, concave = false;
  double x = 0, y = 0;
};
std::vector<CornerFillet> VerticalCornerFillets(const LabeledPart& part, double max_tilt_deg) {
  std::vector<CornerFillet> out;
  const TopTools_IndexedMapOfShape faces = FaceMapOf(part);
  for (int i = 0; i < faces.Extent(); ++i) {
    const FaceLabel& l = part.faces[i];
    const bool outer = IsExactly(l, T::kOuterWall), inner = IsExactly(l, T::kInnerWall);
    if (!l.fillet || !(outer || inner)) continue;
    const TopoDS_Face& f = TopoDS::Face(faces(i + 1));
    BRepAdaptor_Surface s(f, false);
    if (s.GetType() != GeomAbs_Cylinder) continue;
    const gp_Ax1 axis = s.Cylinder().Axis();
    if (axis.Direction().Angle(gp_Dir(0, 0, 1)) > max_tilt_deg * M_PI / 180 &&
        axis.Direction().Angle(gp_Dir(0, 0, -1)) > max_tilt_deg * M_PI / 180) {
      continue;
    }
    const testing::FaceGeometry g = GeometryOf(f);
    // Away from the axis at the centroid: the outward normal points away from the axis
    // on a convex fillet, towards it on a concave one.
    const gp_Vec to_axis(g.centroid, axis.Location());
    const gp_Vec radial = to_axis - gp_Vec(axis.Direction()) * to_axis.Dot(gp_Vec(axis.Direction()));
    out.push_back({outer, radial.Dot(gp_Vec(g.normal)) > 0, g.centroid.X(), g.centroid.Y()});
  }
  return out;
}

// Outlines-3 (octagon), seed 34: OCCT's root fillets of all the features at once gave
// faces reaching 17 mm under the part, and the rim fillets after them an invalid solid
// (the part was skipped). FilletEdges refuses a blend that reaches past the solid's
// bounds, so AddInnerFeatures falls back (boss feet only, else none) and the part is a
// valid solid within its blank: the footprint swept to the rim height.
TEST(OutlinesTest, RootFilletsReachingOutOfThePartAreLeftOut) {
  const OutlinesPlan plan = PlanOutlines(3, 34);
  ASSERT_GT(plan.foot_fillet, 0);
  const LabeledPart* part = testing::CachedPart("outlines", 3, 34);
  ASSERT_NE(part, nullptr);
  testing::ExpectWellFormed(*part);
  Bnd_Box box;
  BRepBndLib::AddOptimal(part->part.shape, box, /*useTriangulation=*/false,
                         /*useShapeTolerance=*/false);
  double x0, y0, z0, x1, y1, z1;
  box.Get(x0, y0, z0, x1, y1, z1);
  const double tol = 1e-3 * plan.height;
  EXPECT_GE(z0, -tol);
  EXPECT_LE(z1, plan.height + tol);
}

TEST(OutlinesTest, ConcaveCornersOfTheOutlineAreWhereThePlanHasThem) {
  for (uint32_t seed : kSeeds) {
    for (int v = 0; v < kVariants; ++v) {
      const OutlinesPlan plan = PlanOutlines(v, seed);
      const LabeledPart* part = testing::CachedPart("outlines", v, seed);
      ASSERT_NE(part, nullptr);
      SCOPED_TRACE(part->name + " " + OutlineKindName(plan.kind));
      const std::vector<CornerFillet> fillets = VerticalCornerFillets(*part, 2.5 * plan.draft_deg + 1);
      int outer_concave = 0, outer_convex = 0, inner_concave = 0, inner_convex = 0;
      for (const CornerFillet& c : fillets) {
        (c.outer ? (c.concave ? outer_concave : outer_convex)
                 : (c.concave ? inner_concave : inner_convex)) += 1;
        // Each near one of the plan's corners of the same kind: concave outside <->
        // concave corner, convex inside at a concave corner too.
        double best = 1e9, best_radius = 0;
        bool best_concave = false;
        for (const OutlineVertex& p : plan.vertices) {
          const double d = std::hypot(c.x - p.x, c.y - p.y);
          if (d < best) best = d, best_concave = p.concave, best_radius = p.radius;
        }
        // Within the fillet's reach of the corner, the draft's lean and the wall.
        EXPECT_LT(best, 2 * best_radius + plan.height * std::tan(plan.draft_deg * M_PI / 180) +
                            2 * plan.thickness + 1);
        if (c.outer) {
          EXPECT_EQ(c.concave, best_concave) << "outer corner fillet at " << c.x << "," << c.y;
        } else {
          // The cavity's corner: concave at a convex corner of the outline, convex at a
          // concave one.
          EXPECT_NE(c.concave, best_concave) << "inner corner fillet at " << c.x << "," << c.y;
        }
      }
      const int concave = plan.ConcaveCorners();
      const int convex = static_cast<int>(plan.vertices.size()) - concave;
      EXPECT_EQ(outer_concave, concave);
      EXPECT_EQ(outer_convex, convex);
      // Inside, a concave corner of the outline is a convex edge of the cavity; the convex
      // corners' fillets are concave seen from the cavity. Features may split an inner
      // corner fillet, never remove one.
      EXPECT_GE(inner_convex, concave);
      EXPECT_GE(inner_concave, convex);
      EXPECT_EQ(inner_convex > 0, concave > 0);
    }
  }
}

TEST(OutlinesTest, EveryFeatureIsPresentAndAnInnerProtrusion) {
  int barbs = 0;
  for (uint32_t seed : kSeeds) {
    for (int v = 0; v < kVariants; ++v) {
      const OutlinesPlan plan = PlanOutlines(v, seed);
      const LabeledPart* part = testing::CachedPart("outlines", v, seed);
      ASSERT_NE(part, nullptr);
      SCOPED_TRACE(part->name);
      const TopTools_IndexedMapOfShape faces = FaceMapOf(*part);
      auto all_protrusion = [&](const std::vector<int>& ids, const std::string& what) {
        EXPECT_FALSE(ids.empty()) << what << ": no faces";
        for (int f : ids) {
          EXPECT_TRUE(IsExactly(part->faces[f], T::kInnerProtrusion))
              << what << " face " << f << " " << part->faces[f].origin;
        }
      };
      for (const GridRib& r : plan.ribs) all_protrusion(FacesWithOriginPrefix(*part, r.Name()), r.Name());
      for (const GussetedBoss& b : plan.bosses) {
        SCOPED_TRACE(b.Name());
        const std::vector<int> body = FacesWithOrigin(*part, b.Name());
        all_protrusion(body, "boss");
        all_protrusion(FacesWithOrigin(*part, b.Name() + ", blind hole"), "blind hole");
        // Each gusset keeps its sloped face and both sides, and joins the boss's group.
        for (size_t g = 0; g < b.gusset_angles_deg.size(); ++g) {
          const std::vector<int> gusset = FacesWithOrigin(*part, b.GussetName(static_cast<int>(g)));
          all_protrusion(gusset, b.GussetName(static_cast<int>(g)));
          EXPECT_GE(gusset.size(), 3u);
          for (int f : gusset) EXPECT_EQ(GroupOf(*part, f), GroupOf(*part, body[0]));
          // The sloped face looks up and away from the boss.
          int sloped = 0;
          for (int f : gusset) {
            const testing::FaceGeometry geo = GeometryOf(TopoDS::Face(faces(f + 1)));
            const double a = b.gusset_angles_deg[g] * M_PI / 180;
            const double out = geo.normal.X() * std::cos(a) + geo.normal.Y() * std::sin(a);
            sloped += geo.normal.Z() > 0.1 && out > 0.1;
          }
          EXPECT_EQ(sloped, 1);
        }
      }
      for (const WallBoss& b : plan.wall_bosses) {
        const std::vector<int> body = FacesWithOrigin(*part, b.Name());
        const std::vector<int> rib = FacesWithOrigin(*part, b.RibName());
        all_protrusion(body, b.Name());
        all_protrusion(rib, b.RibName());
        for (int f : rib) EXPECT_EQ(GroupOf(*part, f), GroupOf(*part, body[0]));
      }
      for (const SnapHook& k : plan.hooks) {
        SCOPED_TRACE(k.Name());
        for (const char* what : {"tongue back", "tongue front", "tip", "barb catch face",
                                 "barb land", "barb ramp", "side"}) {
          all_protrusion(FacesWithOrigin(*part, k.FaceName(what)), what);
        }
        // The catch face faces down, the ramp up and towards the wall (the barb faces
        // the wall): the wall's outward normal is the footprint edge's right-hand side.
        const OutlineVertex& a = plan.vertices[k.edge];
        const OutlineVertex& b = plan.vertices[(k.edge + 1) % plan.vertices.size()];
        const double l = std::hypot(b.x - a.x, b.y - a.y);
        const gp_Vec to_wall((b.y - a.y) / l, -(b.x - a.x) / l, 0);
        for (int f : FacesWithOrigin(*part, k.FaceName("barb catch face"))) {
          EXPECT_LT(GeometryOf(TopoDS::Face(faces(f + 1))).normal.Z(), -0.99);
          ++barbs;
        }
        for (int f : FacesWithOrigin(*part, k.FaceName("barb ramp"))) {
          const gp_Dir n = GeometryOf(TopoDS::Face(faces(f + 1))).normal;
          EXPECT_GT(n.Z(), 0.1);
          EXPECT_GT(gp_Vec(n).Dot(to_wall), 0.1);
        }
        for (int f : FacesWithOrigin(*part, k.FaceName("barb land"))) {
          EXPECT_GT(gp_Vec(GeometryOf(TopoDS::Face(faces(f + 1))).normal).Dot(to_wall), 0.99);
        }
      }
    }
  }
  EXPECT_GT(barbs, 0);
}

}  // namespace
}  // namespace shellseg::gen
