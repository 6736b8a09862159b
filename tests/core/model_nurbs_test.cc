// Model on B-reps written the way NURBS-only exporters write them (every surface a
// B-spline): planes and cylinders are still recognised as such by their geometry, with
// the cylinder's axis and radius, so the rules that ask for them (pieces of one wall,
// holes, fillet radii) see what the native B-rep would give.
#include <cmath>

#include <BRepAlgoAPI_Cut.hxx>
#include <BRep_Tool.hxx>
#include <BRepBuilderAPI_NurbsConvert.hxx>
#include <BRepFilletAPI_MakeFillet.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRepPrimAPI_MakeSphere.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <gp_Ax2.hxx>

#include "core/model.h"
#include "core/step_loader.h"
#include "gtest/gtest.h"

namespace shellseg {
namespace {

// A 40 x 30 x 4 plate with a radius-3 through hole along Z at (5, 0).
TopoDS_Shape PlateWithHole() {
  const TopoDS_Shape plate = BRepPrimAPI_MakeBox(gp_Pnt(-20, -15, 0), 40, 30, 4).Shape();
  const TopoDS_Shape pin =
      BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(5, 0, -1), gp_Dir(0, 0, 1)), 3, 6).Shape();
  return BRepAlgoAPI_Cut(plate, pin).Shape();
}

// `shape` with every surface converted to B-spline, written to STEP and read back.
TopoDS_Shape AsNurbsFile(const TopoDS_Shape& shape) {
  BRepBuilderAPI_NurbsConvert convert(shape, /*Copy=*/Standard_True);
  EXPECT_TRUE(convert.IsDone());
  absl::StatusOr<std::string> step = WriteStep(convert.Shape());
  EXPECT_TRUE(step.ok()) << step.status();
  absl::StatusOr<LoadedStep> loaded = LoadStep(*step);
  EXPECT_TRUE(loaded.ok()) << loaded.status();
  EXPECT_EQ(loaded->parts.size(), 1u);
  return loaded->parts[0].shape;
}

TEST(ModelNurbsTest, BSplinePlanesAndCylindersAreRecognisedByGeometry) {
  auto model = Model::Build(AsNurbsFile(PlateWithHole()), Params{});
  ASSERT_TRUE(model.ok()) << model.status();
  const Model& m = **model;
  ASSERT_EQ(m.FaceCount(), 7);
  int planes = 0, cylinders = 0;
  for (int f = 0; f < m.FaceCount(); ++f) {
    const FaceInfo& fi = m.face(f);
    if (fi.surface == SurfaceKind::kPlane) {
      ++planes;
    } else if (fi.surface == SurfaceKind::kCylinder) {
      ++cylinders;
      ASSERT_TRUE(fi.has_axis);
      EXPECT_NEAR(fi.radius, 3.0, 1e-4);
      EXPECT_NEAR(std::abs(fi.axis_dir.z), 1.0, 1e-6);
      // The axis passes through (5, 0): its origin is off it only along Z.
      EXPECT_NEAR(fi.axis_origin.x, 5.0, 1e-4);
      EXPECT_NEAR(fi.axis_origin.y, 0.0, 1e-4);
    } else {
      ADD_FAILURE() << "face " << f << " is " << SurfaceKindName(fi.surface);
    }
  }
  EXPECT_EQ(planes, 6);
  EXPECT_EQ(cylinders, 1);
}

TEST(ModelNurbsTest, CurvedBSplinesStayGeneral) {
  // A sphere's B-spline patches are neither flat nor cylindrical.
  auto model = Model::Build(AsNurbsFile(BRepPrimAPI_MakeSphere(10).Shape()), Params{});
  ASSERT_TRUE(model.ok()) << model.status();
  for (int f = 0; f < (*model)->FaceCount(); ++f) {
    EXPECT_EQ((*model)->face(f).surface, SurfaceKind::kBSpline);
    EXPECT_FALSE((*model)->face(f).has_axis);
  }
}

TEST(ModelNurbsTest, BSplineEdgeLengthsMatchTheNativeCurves) {
  // A 40 x 30 x 10 box with its four vertical edges rounded (radius 8): the rounds' top
  // and bottom edges are quarter circles, B-splines once converted. Their lengths weigh
  // rules (perimeters, parting-line shares), so they should match the native curves'
  // exact lengths (lines, and circles by radius x angle) to well within 1e-4; an
  // 8-chord polyline falls ~1.5e-3 short on a quarter circle.
  const TopoDS_Shape box = BRepPrimAPI_MakeBox(gp_Pnt(0, 0, 0), 40, 30, 10).Shape();
  BRepFilletAPI_MakeFillet fillet(box);
  for (TopExp_Explorer it(box, TopAbs_EDGE); it.More(); it.Next()) {
    const TopoDS_Edge& edge = TopoDS::Edge(it.Current());
    TopExp_Explorer v(edge, TopAbs_VERTEX);
    const gp_Pnt a = BRep_Tool::Pnt(TopoDS::Vertex(v.Current()));
    v.Next();
    const gp_Pnt b = BRep_Tool::Pnt(TopoDS::Vertex(v.Current()));
    if (std::abs(a.Z() - b.Z()) > 1) fillet.Add(8.0, edge);  // the vertical ones
  }
  fillet.Build();
  ASSERT_TRUE(fillet.IsDone());
  auto native = Model::Build(fillet.Shape(), Params{});
  auto nurbs = Model::Build(AsNurbsFile(fillet.Shape()), Params{});
  ASSERT_TRUE(native.ok()) << native.status();
  ASSERT_TRUE(nurbs.ok()) << nurbs.status();
  const Model& n = **native;
  const Model& b = **nurbs;
  ASSERT_EQ(n.EdgeCount(), b.EdgeCount());
  int arcs = 0;
  for (int e = 0; e < b.EdgeCount(); ++e) {
    const EdgeInfo& be = b.edge(e);
    // The native edge with the same end points (in either order).
    const Vec3 p0 = b.vertex(be.vertex0), p1 = b.vertex(be.vertex1);
    int match = -1;
    for (int k = 0; k < n.EdgeCount(); ++k) {
      const Vec3 q0 = n.vertex(n.edge(k).vertex0), q1 = n.vertex(n.edge(k).vertex1);
      if (((p0 - q0).Norm() < 1e-6 && (p1 - q1).Norm() < 1e-6) ||
          ((p0 - q1).Norm() < 1e-6 && (p1 - q0).Norm() < 1e-6)) {
        match = k;
        break;
      }
    }
    ASSERT_GE(match, 0) << "edge " << e;
    const double exact = n.edge(match).length;
    EXPECT_NEAR(be.length, exact, 1e-4 * exact) << "edge " << e;
    // A quarter circle of radius 8.
    if (std::abs(exact - 4 * M_PI) < 1e-9) ++arcs;
  }
  EXPECT_EQ(arcs, 8);
}

}  // namespace
}  // namespace shellseg
