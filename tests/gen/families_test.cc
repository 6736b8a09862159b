// Per-family sanity checks of GEN-A's families: checks that would catch a broken labeler
// (wrong counts, a face type on the wrong geometry, a hole face not THROUGH_HOLE).
// They use geometry only to verify labels made from the construction history.
#include <cmath>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/gen/box_shell.h"
#include "tests/gen/generator.h"
#include "tests/gen/part_checks.h"

namespace shellseg::gen {
namespace {

using testing::CountExactly;
using testing::FaceMapOf;
using testing::GeometryOf;
using testing::IsExactly;
using T = FaceType;

constexpr uint32_t kSeed = 1;

// Geometry of the plain (non-fillet) faces of a box shell built from `p`.
void ExpectBoxShellGeometry(const LabeledPart& part, const BoxShellParams& p) {
  SCOPED_TRACE(part.name);
  const TopTools_IndexedMapOfShape faces = FaceMapOf(part);
  const double tol = 1e-6 * (p.length + p.width + p.height);
  const double sin_draft = std::sin(p.draft_deg * M_PI / 180);
  int rims = 0, outer_bottoms = 0, inner_bottoms = 0, outer_walls = 0, inner_walls = 0;
  for (int i = 0; i < faces.Extent(); ++i) {
    const FaceLabel& l = part.faces[i];
    if (l.fillet) continue;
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
    } else if (IsExactly(l, T::kInnerWall)) {
      ++inner_walls;
      EXPECT_NEAR(g.normal.Z(), sin_draft, 1e-6);
      EXPECT_LT(g.normal.X() * g.centroid.X() + g.normal.Y() * g.centroid.Y(), 0)
          << "inner wall faces the cavity";
    } else {
      ADD_FAILURE() << "unexpected plain face " << i << " " << l.origin;
    }
  }
  EXPECT_EQ(rims, 1);
  EXPECT_EQ(outer_bottoms, 1);
  EXPECT_EQ(inner_bottoms, 1);
  EXPECT_EQ(outer_walls, 4);
  EXPECT_EQ(inner_walls, 4);
}

// Rim fillet chains follow the rim's edge loops: 4 straight edges plus one arc per
// rounded vertical corner on that side.
int ExpectedTransitionFaces(const BoxShellParams& p) {
  const bool outer_corners = p.vertical_fillet > 0;
  const bool inner_corners =
      p.fillet_before_shell ? p.vertical_fillet > 0 : p.inner_vertical_fillet > 0;
  int n = 1;
  if (p.rim_outer_fillet > 0) n += outer_corners ? 8 : 4;
  if (p.rim_inner_fillet > 0) n += inner_corners ? 8 : 4;
  return n;
}

TEST(OpenBoxTest, TransitionFacesAreTheRimAndItsFillets) {
  int with_rim_fillets = 0;
  for (int v = 0; v < 6; ++v) {
    Rng rng("open_box", v, kSeed);
    const BoxShellParams p = RandomBoxShellParams(rng);
    const LabeledPart* part = testing::CachedPart("open_box", v, kSeed);
    ASSERT_NE(part, nullptr);
    EXPECT_EQ(part->transition, TransitionType::kSimple);
    EXPECT_EQ(testing::CountAccepting(*part, T::kTransition), ExpectedTransitionFaces(p))
        << part->name;
    EXPECT_EQ(CountExactly(*part, T::kTransition, /*fillet_only=*/true),
              ExpectedTransitionFaces(p) - 1);
    with_rim_fillets += ExpectedTransitionFaces(p) > 1;
    ExpectBoxShellGeometry(*part, p);
    EXPECT_TRUE(part->protrusion_groups.empty());
  }
  EXPECT_GT(with_rim_fillets, 0) << "no variant exercises rim fillets";
}

TEST(OpenBoxTest, FilletTypesFollowThePaperPriorities) {
  for (int v = 0; v < 6; ++v) {
    Rng rng("open_box", v, kSeed);
    const BoxShellParams p = RandomBoxShellParams(rng);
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

}  // namespace
}  // namespace shellseg::gen
