// IntoFaceFromEdge on OCCT-modelled solids whose faces' directions are known: it must
// point into the face (also on the REVERSED faces a boolean cut makes, on inner wires and
// on curved faces) and turn with the model.
#include "core/edge_geometry.h"

#include <BRepAlgoAPI_Cut.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <gp_Ax1.hxx>
#include <gp_Ax2.hxx>
#include <gp_Trsf.hxx>

#include <cmath>
#include <memory>

#include "core/model.h"
#include "gtest/gtest.h"
#include "tests/core/model_fixture.h"

namespace shellseg {
namespace {

using model_test::BuildOrDie;

// A 40 x 30 x 10 block with a 10 x 10 x 4 pocket sunk into its top: the cut makes
// REVERSED faces (the pocket's walls and floor) and an inner wire on the top face.
TopoDS_Shape PocketedBlock() {
  const TopoDS_Shape block = BRepPrimAPI_MakeBox(40, 30, 10).Shape();
  const TopoDS_Shape pocket = BRepPrimAPI_MakeBox(gp_Pnt(15, 10, 6), 10, 10, 10).Shape();
  return BRepAlgoAPI_Cut(block, pocket).Shape();
}

// Every face is planar and convex except the top (which holds the pocket's square):
// from the middle of each outer-wire edge the face lies towards its own centroid, and
// from the pocket's square the top runs away from the pocket's axis.
TEST(IntoFaceFromEdgeTest, PointsIntoEveryPlanarFace) {
  const std::unique_ptr<Model> m = BuildOrDie(PocketedBlock());
  ASSERT_NE(m, nullptr);
  int checked = 0;
  for (int f = 0; f < m->FaceCount(); ++f) {
    const FaceInfo& face = m->face(f);
    for (int e : face.outer_loop) {
      const std::optional<Vec3> into = IntoFaceFromEdge(*m, f, e);
      ASSERT_TRUE(into.has_value()) << "face " << f << " edge " << e;
      EXPECT_NEAR(into->Norm(), 1, 1e-9);
      EXPECT_NEAR(into->Dot(face.primary.normal), 0, 1e-9) << "tangent to the face";
      EXPECT_GT(into->Dot((face.centroid - m->edge(e).midpoint).Normalized()), 0.99)
          << "face " << f << " edge " << e;
      ++checked;
    }
    for (const std::vector<int>& loop : face.inner_loops) {
      for (int e : loop) {
        const std::optional<Vec3> into = IntoFaceFromEdge(*m, f, e);
        ASSERT_TRUE(into.has_value());
        const Vec3 away = m->edge(e).midpoint - Vec3{20, 15, m->edge(e).midpoint.z};
        EXPECT_GT(into->Dot(away.Normalized()), 0.99) << "face " << f << " edge " << e;
        ++checked;
      }
    }
  }
  EXPECT_EQ(checked, 6 * 4 + 5 * 4 + 4);  // block's faces, pocket's faces, the square
}

// A cylinder's side runs down from its top circle and up from its bottom one; a turn
// of the model turns the direction with it.
TEST(IntoFaceFromEdgeTest, CurvedFaceAndTurnedModel) {
  const std::unique_ptr<Model> m =
      BuildOrDie(BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1)), 8, 20).Shape());
  ASSERT_NE(m, nullptr);
  gp_Trsf turn;
  turn.SetRotation(gp_Ax1(gp_Pnt(0, 0, 0), gp_Dir(1, 0, 0)), M_PI / 2);  // +Z -> -Y
  const std::unique_ptr<Model> turned = m->Rotated(turn);
  int circles = 0;
  for (int f = 0; f < m->FaceCount(); ++f) {
    if (m->face(f).surface != SurfaceKind::kCylinder) continue;
    for (int e : m->face(f).edges) {
      if (m->edge(e).is_seam) {
        EXPECT_FALSE(IntoFaceFromEdge(*m, f, e).has_value()) << "a seam has the face both sides";
        continue;
      }
      const double z = m->edge(e).midpoint.z;
      const std::optional<Vec3> into = IntoFaceFromEdge(*m, f, e);
      const std::optional<Vec3> into_turned = IntoFaceFromEdge(*turned, f, e);
      ASSERT_TRUE(into.has_value() && into_turned.has_value());
      const double down = z > 10 ? -1 : 1;
      EXPECT_NEAR(into->z, down, 1e-9);
      EXPECT_NEAR(into_turned->y, -down, 1e-9);
      ++circles;
    }
  }
  EXPECT_EQ(circles, 2);
  EXPECT_FALSE(IntoFaceFromEdge(*m, 0, m->EdgeCount()).has_value());
}

}  // namespace
}  // namespace shellseg
