// Per-family sanity checks of GEN-A's families: checks that would catch a broken labeler
// (wrong counts, a face type on the wrong geometry, a hole face not THROUGH_HOLE).
// They use geometry only to verify labels made from the construction history.
#include <cmath>
#include <set>

#include <BRepBndLib.hxx>
#include <Bnd_Box.hxx>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/gen/box_shell.h"
#include "tests/gen/generator.h"
#include "tests/gen/part_checks.h"
#include "tests/gen/plans.h"

namespace shellseg::gen {
namespace {

using testing::CountExactly;
using testing::FaceMapOf;
using testing::GeometryOf;
using testing::IsExactly;
using T = FaceType;

constexpr uint32_t kSeed = 1;

// A wall's origin ends with the side it was made from ("... wall +X"); its normal points
// that way (outer skin, sign +1) or the opposite way (inner offset, sign -1).
void ExpectOriginNamesSide(const std::string& origin, const gp_Dir& normal, int sign) {
  ASSERT_GE(origin.size(), 2u);
  const std::string side = origin.substr(origin.size() - 2);
  const double along = side[1] == 'X' ? normal.X() : normal.Y();
  const double expected_sign = (side[0] == '+' ? 1 : -1) * sign;
  EXPECT_GT(along * expected_sign, 0.9) << origin;
}

// Geometry of the plain (non-fillet) faces of a box shell built from `p`. With
// `inner_features`, faces of ribs/bosses/step layers are skipped and the inner bottom may
// be split.
void ExpectBoxShellGeometry(const LabeledPart& part, const BoxShellParams& p,
                            bool inner_features = false) {
  SCOPED_TRACE(part.name);
  const TopTools_IndexedMapOfShape faces = FaceMapOf(part);
  const double tol = 1e-6 * (p.length + p.width + p.height);
  const double sin_draft = std::sin(p.draft_deg * M_PI / 180);
  int rims = 0, outer_bottoms = 0, inner_bottoms = 0, outer_walls = 0, inner_walls = 0;
  for (int i = 0; i < faces.Extent(); ++i) {
    const FaceLabel& l = part.faces[i];
    if (l.fillet ||
        (inner_features &&
         (IsExactly(l, T::kInnerProtrusion) || IsExactly(l, T::kInnerStepWall))) ||
        IsExactly(l, T::kThroughHole)) {
      continue;
    }
    const testing::FaceGeometry g = GeometryOf(TopoDS::Face(faces(i + 1)));
    if (IsExactly(l, T::kTransition)) {
      ++rims;
      EXPECT_EQ(g.type, GeomAbs_Plane);
      EXPECT_NEAR(g.normal.Z(), 1, 1e-9) << "rim faces the opening (+Z)";
      EXPECT_NEAR(g.centroid.Z(), p.height, tol);
    } else if (IsExactly(l, T::kOuterBottom)) {
      ++outer_bottoms;
      EXPECT_NEAR(g.normal.Z(), -1, 1e-9);
      EXPECT_NEAR(g.centroid.Z(), 0, tol);
    } else if (IsExactly(l, T::kInnerBottom)) {
      ++inner_bottoms;
      EXPECT_NEAR(g.normal.Z(), 1, 1e-9);
      EXPECT_NEAR(g.centroid.Z(), p.thickness, tol);
    } else if (IsExactly(l, T::kOuterWall)) {
      ++outer_walls;
      // Drafted outwards going up: the outward normal dips by the draft angle, so the
      // part releases along +Z.
      EXPECT_NEAR(g.normal.Z(), -sin_draft, 1e-6);
      EXPECT_GT(g.normal.X() * g.centroid.X() + g.normal.Y() * g.centroid.Y(), 0);
      ExpectOriginNamesSide(l.origin, g.normal, +1);
    } else if (IsExactly(l, T::kInnerWall)) {
      ++inner_walls;
      EXPECT_NEAR(g.normal.Z(), sin_draft, 1e-6);
      EXPECT_LT(g.normal.X() * g.centroid.X() + g.normal.Y() * g.centroid.Y(), 0)
          << "inner wall faces the cavity";
      ExpectOriginNamesSide(l.origin, g.normal, -1);
    } else {
      ADD_FAILURE() << "unexpected plain face " << i << " " << l.origin;
    }
  }
  EXPECT_EQ(rims, 1);
  EXPECT_EQ(outer_bottoms, 1);
  if (inner_features) {
    EXPECT_GE(inner_bottoms, 1);  // ribs wall to wall split the inner bottom
  } else {
    EXPECT_EQ(inner_bottoms, 1);
  }
  EXPECT_EQ(outer_walls, 4);
  EXPECT_EQ(inner_walls, 4);
}

TEST(OpenBoxTest, TransitionFacesAreTheRimAndItsFillets) {
  int with_rim_fillets = 0;
  for (int v = 0; v < 6; ++v) {
    const BoxShellParams p = PlanOpenBox(v, kSeed);
    const LabeledPart* part = testing::CachedPart("open_box", v, kSeed);
    ASSERT_NE(part, nullptr);
    EXPECT_EQ(part->transition, TransitionType::kSimple);
    EXPECT_EQ(testing::CountAccepting(*part, T::kTransition), RimTransitionFaceCount(p))
        << part->name;
    EXPECT_EQ(CountExactly(*part, T::kTransition, /*fillet_only=*/true),
              RimTransitionFaceCount(p) - 1);
    with_rim_fillets += RimTransitionFaceCount(p) > 1;
    ExpectBoxShellGeometry(*part, p);
    EXPECT_TRUE(part->protrusion_groups.empty());
  }
  EXPECT_GT(with_rim_fillets, 0) << "no variant exercises rim fillets";
}

TEST(OpenBoxTest, FilletTypesFollowThePaperPriorities) {
  for (int v = 0; v < 6; ++v) {
    const BoxShellParams p = PlanOpenBox(v, kSeed);
    const LabeledPart* part = testing::CachedPart("open_box", v, kSeed);
    ASSERT_NE(part, nullptr);
    const TopTools_IndexedMapOfShape faces = FaceMapOf(*part);
    const double bottom_zone = p.thickness + std::max(p.bottom_fillet, p.inner_bottom_fillet);
    for (int i = 0; i < faces.Extent(); ++i) {
      const FaceLabel& l = part->faces[i];
      if (!l.fillet) continue;
      const double z = GeometryOf(TopoDS::Face(faces(i + 1))).centroid.Z();
      SCOPED_TRACE(part->name + " face " + std::to_string(i) + " " + l.origin);
      const std::vector<T>& a = l.accepted;
      if (a == std::vector<T>{T::kTransition}) {
        // 4.2.4: rim fillets (radius < t/2) sit at the opening.
        EXPECT_GT(z, p.height - p.thickness);
      } else if (a == std::vector<T>{T::kOuterWall, T::kOuterBottom} ||
                 a == std::vector<T>{T::kInnerBottom}) {
        // Fillets touching a bottom (corner patches included): outer ones ambiguous,
        // inner ones INNER_BOTTOM by 4.3's bottom > wall.
        EXPECT_LT(z, bottom_zone);
      } else if (a == std::vector<T>{T::kOuterWall} || a == std::vector<T>{T::kInnerWall}) {
        // Vertical corner fillets between two walls.
        EXPECT_GT(z, 0.3 * p.height);
      } else {
        ADD_FAILURE() << "unexpected fillet label";
      }
    }
  }
}

// Faces adjacent to face i (read-back indices).
std::vector<int> Neighbours(const LabeledPart& part, int i) {
  const TopTools_IndexedMapOfShape faces = FaceMapOf(part);
  TopTools_IndexedDataMapOfShapeListOfShape edge_faces;
  TopExp::MapShapesAndAncestors(part.part.shape, TopAbs_EDGE, TopAbs_FACE, edge_faces);
  return testing::AdjacentFaceIndices(faces, edge_faces, i);
}

int GroupOf(const LabeledPart& part, int face) {
  for (size_t g = 0; g < part.protrusion_groups.size(); ++g) {
    const std::vector<int>& f = part.protrusion_groups[g].faces;
    if (std::find(f.begin(), f.end(), face) != f.end()) return static_cast<int>(g);
  }
  return -1;
}

// Ribs span the cavity, so every rib along X crosses every rib along Y: all ribs form
// one group if both directions exist, else one group per rib. Bosses stand clear of
// ribs and of each other: one group each.
int ExpectedInnerGroups(const InnerLayout& layout) {
  int along_x = 0, along_y = 0;
  for (const RibSpec& r : layout.ribs) (r.along_x ? along_x : along_y)++;
  const int rib_groups = (along_x > 0 && along_y > 0) ? 1 : along_x + along_y;
  return rib_groups + static_cast<int>(layout.bosses.size());
}

TEST(RibsBossesTest, FeaturesAreInnerProtrusionGroupsBuriedInTheShell) {
  int with_foot_fillets = 0, with_holes = 0;
  for (int v = 0; v < 4; ++v) {
    const RibsBossesPlan plan = PlanRibsBosses(v, kSeed);
    const LabeledPart* part = testing::CachedPart("ribs_bosses", v, kSeed);
    ASSERT_NE(part, nullptr);
    SCOPED_TRACE(part->name);
    const BoxShellParams& p = plan.box;
    ExpectBoxShellGeometry(*part, p, /*inner_features=*/true);
    // Features stay below the rim: the transition is the open box's.
    EXPECT_EQ(testing::CountAccepting(*part, T::kTransition), RimTransitionFaceCount(p));
    EXPECT_EQ(static_cast<int>(part->protrusion_groups.size()), ExpectedInnerGroups(plan.layout));
    for (const GroupLabel& g : part->protrusion_groups) EXPECT_EQ(g.side, Side::kInner);

    const TopTools_IndexedMapOfShape faces = FaceMapOf(*part);
    int hole_faces = 0, foot_fillets = 0;
    for (int i = 0; i < faces.Extent(); ++i) {
      const FaceLabel& l = part->faces[i];
      if (!IsExactly(l, T::kInnerProtrusion)) continue;
      SCOPED_TRACE("face " + std::to_string(i) + " " + l.origin);
      // Buried: a feature touches inner faces only, never the outer skin or the rim.
      for (int n : Neighbours(*part, i)) {
        EXPECT_EQ(SideOf(part->faces[n].accepted[0]), Side::kInner);
        EXPECT_FALSE(IsExactly(part->faces[n], T::kTransition));
      }
      const testing::FaceGeometry g = GeometryOf(TopoDS::Face(faces(i + 1)));
      EXPECT_GT(g.centroid.Z(), p.thickness);
      EXPECT_LT(g.centroid.Z(), p.height - p.thickness);
      foot_fillets += l.fillet;
      if (l.origin.find("blind hole") != std::string::npos) {
        ++hole_faces;
        // 4.3.4 (1): the hole is in its boss's group.
        const std::string boss = l.origin.substr(0, l.origin.find(", blind hole"));
        bool grouped_with_boss = false;
        for (int j = 0; j < faces.Extent(); ++j) {
          grouped_with_boss = grouped_with_boss ||
                              (part->faces[j].origin == boss && GroupOf(*part, j) == GroupOf(*part, i));
        }
        EXPECT_TRUE(grouped_with_boss);
      }
    }
    int holes = 0;
    for (const BossSpec& b : plan.layout.bosses) holes += b.hole_radius > 0;
    EXPECT_EQ(hole_faces, 2 * holes) << "a blind hole is its side and its floor";
    // Foot fillets only where planned (OCCT may fail to blend some; see AddInnerFeatures).
    if (plan.foot_fillet == 0) {
      EXPECT_EQ(foot_fillets, 0);
    }
    with_foot_fillets += foot_fillets > 0;
    with_holes += holes > 0;
  }
  EXPECT_GT(with_foot_fillets, 0);
  EXPECT_GT(with_holes, 0);
}

TEST(ThroughHolesTest, OpeningFacesAreThroughHoleAndGoThrough) {
  int across = 0, slots_or_windows = 0;
  for (int v = 0; v < 4; ++v) {
    const ThroughHolesPlan plan = PlanThroughHoles(v, kSeed);
    const LabeledPart* part = testing::CachedPart("through_holes", v, kSeed);
    ASSERT_NE(part, nullptr);
    SCOPED_TRACE(part->name);
    ExpectBoxShellGeometry(*part, plan.box);
    EXPECT_EQ(testing::CountAccepting(*part, T::kTransition), RimTransitionFaceCount(plan.box));
    EXPECT_TRUE(part->protrusion_groups.empty());
    int expected = 0;
    for (const HoleSpec& h : plan.holes) {
      expected += h.ExpectedFaces();
      across += h.AcrossFaces();
      slots_or_windows += h.ExpectedFaces() > 1;
    }
    EXPECT_EQ(CountExactly(*part, T::kThroughHole), expected);
    EXPECT_EQ(testing::CountAccepting(*part, T::kThroughHole), expected) << "never in a set";
    for (size_t i = 0; i < part->faces.size(); ++i) {
      const FaceLabel& l = part->faces[i];
      if (!IsExactly(l, T::kThroughHole)) continue;
      SCOPED_TRACE("face " + std::to_string(i) + " " + l.origin);
      // Through: the opening's side joins the inner skin to the outer skin.
      std::set<int> inner, outer;
      for (int n : Neighbours(*part, static_cast<int>(i))) {
        const Side side = SideOf(part->faces[n].accepted[0]);
        if (side == Side::kInner) inner.insert(n);
        if (side == Side::kOuter) outer.insert(n);
      }
      EXPECT_FALSE(inner.empty());
      EXPECT_FALSE(outer.empty());
      if (l.origin.find("across") != std::string::npos) {
        // Across several faces: a wall, its fillet and the next wall or bottom, each side.
        EXPECT_GE(inner.size(), 2u);
        EXPECT_GE(outer.size(), 2u);
      }
    }
  }
  EXPECT_GT(across, 0) << "no tested variant has a hole across several faces";
  EXPECT_GT(slots_or_windows, 0);
}

TEST(StepWallTest, LayersBelowTheLedgesAreStepWalls) {
  int two_ledges = 0;
  for (int v = 0; v < 4; ++v) {
    const StepWallPlan plan = PlanStepWall(v, kSeed);
    const LabeledPart* part = testing::CachedPart("step_wall", v, kSeed);
    ASSERT_NE(part, nullptr);
    SCOPED_TRACE(part->name);
    const BoxShellParams& p = plan.box;
    ExpectBoxShellGeometry(*part, p, /*inner_features=*/true);
    EXPECT_EQ(testing::CountAccepting(*part, T::kTransition), RimTransitionFaceCount(p));
    EXPECT_EQ(testing::CountAccepting(*part, T::kInnerProtrusion), 0);
    EXPECT_TRUE(part->protrusion_groups.empty());
    two_ledges += plan.ledges.size() == 2;
    const double tol = 1e-6 * (p.length + p.width + p.height);
    const double sin_draft = std::sin(p.draft_deg * M_PI / 180);
    const TopTools_IndexedMapOfShape faces = FaceMapOf(*part);
    std::vector<int> ledges(plan.ledges.size(), 0), layers(plan.ledges.size(), 0);
    for (int i = 0; i < faces.Extent(); ++i) {
      const FaceLabel& l = part->faces[i];
      if (l.fillet) continue;
      SCOPED_TRACE("face " + std::to_string(i) + " " + l.origin);
      const testing::FaceGeometry g = GeometryOf(TopoDS::Face(faces(i + 1)));
      if (IsExactly(l, T::kInnerWall)) {
        // The upper layer: entirely above the first ledge.
        EXPECT_GT(g.centroid.Z(), plan.ledges[0].z);
      }
      if (!IsExactly(l, T::kInnerStepWall)) continue;
      bool known = false;
      for (size_t k = 0; k < plan.ledges.size(); ++k) {
        const double below = k + 1 < plan.ledges.size() ? plan.ledges[k + 1].z : p.thickness;
        if (l.origin == "ledge " + std::to_string(k + 1)) {
          known = true;
          ++ledges[k];
          EXPECT_NEAR(g.normal.Z(), 1, 1e-9) << "a ledge faces up";
          EXPECT_NEAR(g.centroid.Z(), plan.ledges[k].z, tol);
        } else if (l.origin == "step-wall layer " + std::to_string(k + 2)) {
          known = true;
          ++layers[k];
          EXPECT_NEAR(g.normal.Z(), sin_draft, 1e-6) << "drafted like the walls";
          EXPECT_LT(g.centroid.Z(), plan.ledges[k].z);
          EXPECT_GT(g.centroid.Z(), below);
        }
      }
      EXPECT_TRUE(known);
    }
    for (size_t k = 0; k < plan.ledges.size(); ++k) {
      EXPECT_EQ(ledges[k], 1) << "one ring-shaped ledge face per step";
      EXPECT_EQ(layers[k], 4) << "four drafted sides per lower layer";
    }
  }
  EXPECT_GT(two_ledges, 0) << "no tested variant has three wall layers";
}

// Features on the inside touch inner faces only, never the outer skin or the rim.
void ExpectProtrusionsBuried(const LabeledPart& part) {
  for (size_t i = 0; i < part.faces.size(); ++i) {
    if (!IsExactly(part.faces[i], T::kInnerProtrusion)) continue;
    for (int n : Neighbours(part, static_cast<int>(i))) {
      EXPECT_EQ(SideOf(part.faces[n].accepted[0]), Side::kInner) << "face " << i;
      EXPECT_FALSE(IsExactly(part.faces[n], T::kTransition)) << "face " << i;
    }
  }
}

TEST(CurvedTest, CupAndObroundSkinsAndFeatures) {
  bool cup = false, obround = false;
  for (int v = 0; v < 2; ++v) {
    const CurvedPlan c = PlanCurved(v, kSeed);
    const LabeledPart* part = testing::CachedPart("curved", v, kSeed);
    ASSERT_NE(part, nullptr);
    SCOPED_TRACE(part->name);
    const bool is_cup = c.kind == CurvedPlan::Kind::kCup;
    (is_cup ? cup : obround) = true;
    // Rim loops: one circle (cup) or two lines and two arcs (obround) per side.
    const int loop = is_cup ? 1 : 4;
    EXPECT_EQ(testing::CountAccepting(*part, T::kTransition),
              1 + (c.rim_outer_fillet > 0 ? loop : 0) + (c.rim_inner_fillet > 0 ? loop : 0));
    const double tol = 1e-6 * (c.radius + c.straight + c.height);
    const double sin_draft = std::sin(c.draft_deg * M_PI / 180);
    const TopTools_IndexedMapOfShape faces = FaceMapOf(*part);
    int outer_walls = 0, inner_walls = 0, outer_bottoms = 0, inner_bottoms = 0;
    for (int i = 0; i < faces.Extent(); ++i) {
      const FaceLabel& l = part->faces[i];
      if (l.fillet) continue;
      SCOPED_TRACE("face " + std::to_string(i) + " " + l.origin);
      const testing::FaceGeometry g = GeometryOf(TopoDS::Face(faces(i + 1)));
      if (IsExactly(l, T::kOuterWall)) {
        ++outer_walls;
        EXPECT_NEAR(g.normal.Z(), -sin_draft, 1e-6);
        if (!is_cup) {
          EXPECT_EQ(l.origin.find("straight") != std::string::npos, g.type == GeomAbs_Plane);
        }
      } else if (IsExactly(l, T::kInnerWall)) {
        ++inner_walls;
        EXPECT_NEAR(g.normal.Z(), sin_draft, 1e-6);
      } else if (IsExactly(l, T::kOuterBottom)) {
        ++outer_bottoms;
        EXPECT_NEAR(g.normal.Z(), -1, 1e-9);
        EXPECT_NEAR(g.centroid.Z(), 0, tol);
      } else if (IsExactly(l, T::kInnerBottom)) {
        ++inner_bottoms;
        EXPECT_NEAR(g.normal.Z(), 1, 1e-9);
        EXPECT_NEAR(g.centroid.Z(), c.thickness, tol);
      }
    }
    EXPECT_EQ(outer_walls, is_cup ? 1 : 4);
    EXPECT_EQ(inner_walls, is_cup ? 1 : 4);
    EXPECT_EQ(outer_bottoms, 1);
    EXPECT_GE(inner_bottoms, 1);
    // Cup: radial ribs and the central boss are one group; obround: one per cross rib.
    EXPECT_EQ(part->protrusion_groups.size(), is_cup ? 1u : c.ribs.size());
    ExpectProtrusionsBuried(*part);
  }
  EXPECT_TRUE(cup && obround);
}

// Curved-0, seed 38: OCCT's root fillets where the eight radial ribs meet round the
// central boss came out with blend faces tens of millimetres long hanging under the cup,
// in a solid BRepCheck passes; they hid the whole outer bottom from the recognizer's
// ±X/±Y lines (4.4.1). FilletEdges refuses a blend that reaches past the solid's bounds,
// and AddInnerFeatures falls back as for a failed blend: the part stays inside the cup.
TEST(CurvedTest, RootFilletsStayInsideTheCup) {
  const CurvedPlan c = PlanCurved(0, 38);
  ASSERT_EQ(c.kind, CurvedPlan::Kind::kCup);
  ASSERT_GT(c.foot_fillet, 0);
  const LabeledPart* part = testing::CachedPart("curved", 0, 38);
  ASSERT_NE(part, nullptr);
  Bnd_Box box;
  BRepBndLib::AddOptimal(part->part.shape, box, /*useTriangulation=*/false,
                         /*useShapeTolerance=*/false);
  double x0, y0, z0, x1, y1, z1;
  box.Get(x0, y0, z0, x1, y1, z1);
  const double tol = 1e-3 * (c.radius + c.height);
  const double top_radius = c.radius + c.height * std::tan(c.draft_deg * M_PI / 180);
  EXPECT_GE(z0, -tol);
  EXPECT_LE(z1, c.height + tol);
  for (double v : {x0, y0, x1, y1}) EXPECT_LE(std::abs(v), top_radius + tol);
}

TEST(LargeTest, BenchmarkSizedWithEveryFeatureLabeled) {
  const LargePlan plan = PlanLarge(0, kSeed);
  const LabeledPart* part = testing::CachedPart("large", 0, kSeed);
  ASSERT_NE(part, nullptr);
  EXPECT_GE(part->faces.size(), 500u);
  EXPECT_LE(part->faces.size(), 1000u);
  ExpectBoxShellGeometry(*part, plan.box, /*inner_features=*/true);
  EXPECT_EQ(testing::CountAccepting(*part, T::kTransition), RimTransitionFaceCount(plan.box));
  EXPECT_GE(CountExactly(*part, T::kThroughHole), static_cast<int>(plan.holes.size()));
  EXPECT_EQ(CountExactly(*part, T::kThroughHole), testing::CountAccepting(*part, T::kThroughHole));
  EXPECT_EQ(static_cast<int>(part->protrusion_groups.size()), ExpectedInnerGroups(plan.layout));
  ExpectProtrusionsBuried(*part);
  for (size_t i = 0; i < part->faces.size(); ++i) {
    if (!IsExactly(part->faces[i], T::kThroughHole)) continue;
    bool inner = false, outer = false;
    for (int n : Neighbours(*part, static_cast<int>(i))) {
      inner = inner || SideOf(part->faces[n].accepted[0]) == Side::kInner;
      outer = outer || SideOf(part->faces[n].accepted[0]) == Side::kOuter;
    }
    EXPECT_TRUE(inner && outer) << "hole face " << i << " does not go through";
  }
}

}  // namespace
}  // namespace shellseg::gen
