// IntoFaceFromEdge on OCCT-modelled solids whose faces' directions are known: it must
// point into the face (also on the REVERSED faces a boolean cut makes, on inner wires and
// on curved faces) and turn with the model.
#include "core/edge_geometry.h"

#include <BRepAdaptor_Curve.hxx>
#include <BRepAdaptor_Surface.hxx>
#include <BRepAlgoAPI_Cut.hxx>
#include <BRepBuilderAPI_NurbsConvert.hxx>
#include <BRepFilletAPI_MakeFillet.hxx>
#include <BRepPrimAPI_MakeCone.hxx>
#include <BRepPrimAPI_MakeTorus.hxx>
#include <BRep_Tool.hxx>
#include <BRepClass_FaceClassifier.hxx>
#include <gp_Pnt2d.hxx>
#include <Geom2d_Curve.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <gp_Ax1.hxx>
#include <gp_Ax2.hxx>
#include <gp_Trsf.hxx>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <memory>
#include <vector>

#include "core/model.h"
#include "core/step_loader.h"
#include "tests/core/corpus.h"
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

// The angle between the two faces' outward normals at `count` points along edge `e`
// (by its faces' pcurves, as the model measures it), and the sign of face1's side.
std::vector<double> AnglesAlong(const Model& m, int e, int count, std::vector<int>* sides) {
  std::vector<double> out;
  const EdgeInfo& info = m.edge(e);
  const TopoDS_Edge& edge = m.occ_edge(e);
  BRepAdaptor_Curve curve(edge);
  const double a = curve.FirstParameter(), b = curve.LastParameter();
  for (int k = 0; k < count; ++k) {
    const double t = a + (b - a) * (k + 0.5) / count;
    gp_Pnt p;
    gp_Vec tangent;
    curve.D1(t, p, tangent);
    gp_Vec normals[2];
    for (int side = 0; side < 2; ++side) {
      const TopoDS_Face& face = m.occ_face(side == 0 ? info.face0 : info.face1);
      double f = 0, l = 0;
      const Handle(Geom2d_Curve) pcurve = BRep_Tool::CurveOnSurface(edge, face, f, l);
      const gp_Pnt2d uv = pcurve->Value(f + (l - f) * (t - a) / (b - a));
      BRepAdaptor_Surface surface(face, false);
      gp_Pnt q;
      gp_Vec du, dv;
      surface.D1(uv.X(), uv.Y(), q, du, dv);
      normals[side] = du.Crossed(dv).Normalized();
      if (face.Orientation() == TopAbs_REVERSED) normals[side].Reverse();
    }
    out.push_back(normals[0].Angle(normals[1]) * 180 / M_PI);
    sides->push_back(normals[1].Dot(normals[0].Crossed(tangent)) < 0 ? -1 : 1);
  }
  return out;
}

// ConstantAngleAlong lets the model measure an edge at one point instead of five: where
// it holds on both faces, the two faces must meet at one angle, on one side, all along
// the edge. Checked on a box with every edge rounded (lines on cylinders and planes,
// circle arcs on cylinders, planes and the corner spheres), a cone frustum (circles on
// a cone and planes, its ruling seam excluded), a quarter torus (its parallels hold,
// its meridians against the end caps do not: not coaxial) and the rounded box converted
// to B-splines (none).
TEST(ConstantAngleAlongTest, HoldsOnlyWhereTheAngleIsTheSameAllAlong) {
  const TopoDS_Shape box = BRepPrimAPI_MakeBox(40, 30, 10).Shape();
  BRepFilletAPI_MakeFillet fillet(box);
  for (TopExp_Explorer it(box, TopAbs_EDGE); it.More(); it.Next()) {
    fillet.Add(3.0, TopoDS::Edge(it.Current()));
  }
  fillet.Build();
  ASSERT_TRUE(fillet.IsDone());
  BRepBuilderAPI_NurbsConvert nurbs(fillet.Shape(), Standard_True);
  const TopoDS_Shape shapes[] = {
      fillet.Shape(), BRepPrimAPI_MakeCone(8, 3, 10).Shape(),
      BRepPrimAPI_MakeTorus(20, 4, M_PI / 2).Shape(), nurbs.Shape()};
  int constant = 0, not_constant = 0;
  for (const TopoDS_Shape& shape : shapes) {
    const std::unique_ptr<Model> m = BuildOrDie(shape);
    ASSERT_NE(m, nullptr);
    const double size = m->box().Diagonal();
    for (int e = 0; e < m->EdgeCount(); ++e) {
      const EdgeInfo& info = m->edge(e);
      if (info.is_seam || info.is_degenerate || info.face0 < 0 || info.face1 < 0) continue;
      BRepAdaptor_Curve curve(m->occ_edge(e));
      const bool holds =
          ConstantAngleAlong(curve, BRepAdaptor_Surface(m->occ_face(info.face0), false), size) &&
          ConstantAngleAlong(curve, BRepAdaptor_Surface(m->occ_face(info.face1), false), size);
      if (!holds) {
        ++not_constant;
        continue;
      }
      ++constant;
      std::vector<int> sides;
      const std::vector<double> angles = AnglesAlong(*m, e, 9, &sides);
      for (size_t k = 1; k < angles.size(); ++k) {
        EXPECT_NEAR(angles[k], angles[0], 1e-6) << "edge " << e << " sample " << k;
        if (angles[0] > 1e-3) {
          EXPECT_EQ(sides[k], sides[0]) << "edge " << e;
        }
      }
    }
  }
  // The rounded box's 48 edges between its planes, rounds and corner spheres and the
  // frustum's two circles hold; the torus's meridians and the B-spline box's edges not.
  EXPECT_GE(constant, 48);
  EXPECT_GE(not_constant, 48);
}

}  // namespace
}  // namespace shellseg

namespace shellseg {
namespace {

// StepIntoFace's side of every two-face edge of a model, against OCCT's face
// classifier: the point a short step across the edge must not lie outside the face
// while its mirror image across the edge lies inside (the wrong side). Returns how many
// steps the classifier confirmed inside.
int ExpectStepsIntoTheFace(const Model& m, const std::string& what) {
  int confirmed = 0;
  for (int e = 0; e < m.EdgeCount(); ++e) {
    const EdgeInfo& info = m.edge(e);
    if (info.is_seam || info.is_degenerate || info.face0 < 0 || info.face1 < 0) continue;
    for (const int f : {info.face0, info.face1}) {
      const TopoDS_Face& face = m.occ_face(f);
      const BRepAdaptor_Surface surface(face, false);
      const double step = std::min(1e-4 * m.Diagonal(), 0.05 * info.length);
      gp_Pnt on_edge, inside;
      gp_Pnt2d uv_edge, uv_inside;
      if (!StepIntoFace(face, m.occ_edge(e), surface, 0.5, step, &on_edge, &inside, &uv_edge,
                        &uv_inside)) {
        continue;
      }
      EXPECT_LT(on_edge.Distance(gp_Pnt(info.midpoint.x, info.midpoint.y, info.midpoint.z)),
                1e-3 * m.Diagonal() + info.length)
          << what << " edge " << e;
      const gp_Pnt2d mirror(2 * uv_edge.X() - uv_inside.X(), 2 * uv_edge.Y() - uv_inside.Y());
      const bool in = BRepClass_FaceClassifier(face, uv_inside, 1e-9).State() == TopAbs_IN;
      const bool mirror_in = BRepClass_FaceClassifier(face, mirror, 1e-9).State() == TopAbs_IN;
      EXPECT_FALSE(!in && mirror_in) << what << " edge " << e << " face " << f;
      confirmed += in ? 1 : 0;
    }
  }
  return confirmed;
}

TEST(StepIntoFaceTest, StepsOntoTheFaceSideOfEveryEdge) {
  const TopoDS_Shape block = PocketedBlock();
  const std::unique_ptr<Model> m = BuildOrDie(block);
  ASSERT_NE(m, nullptr);
  EXPECT_EQ(ExpectStepsIntoTheFace(*m, "pocketed block"), 2 * m->EdgeCount());
  const std::unique_ptr<Model> flipped = BuildOrDie(block.Reversed());
  ASSERT_NE(flipped, nullptr);
  EXPECT_EQ(ExpectStepsIntoTheFace(*flipped, "reversed block"), 2 * flipped->EdgeCount());
  // Three real parts of different exporters (B-spline faces, holes, reversed faces).
  int confirmed = 0, edges = 0;
  model_test::ForEachCorpusModel(
      [&](const Model& model, const Part&, const std::string& name) {
        confirmed += ExpectStepsIntoTheFace(model, name);
        edges += model.EdgeCount();
      },
      3);
  EXPECT_GT(confirmed, edges);  // most of the two steps per edge land inside
}

}  // namespace
}  // namespace shellseg
