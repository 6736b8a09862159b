// Model on B-reps written the way NURBS-only exporters write them (every surface a
// B-spline): planes and cylinders are still recognised as such by their geometry, with
// the cylinder's axis and radius, so the rules that ask for them (pieces of one wall,
// holes, fillet radii) see what the native B-rep would give. Likewise surfaces of
// revolution of an arc or a line read as the torus or cone they sweep.
#include <cmath>

#include <BRepAlgoAPI_Cut.hxx>
#include <BRep_Tool.hxx>
#include <BRepBuilderAPI_NurbsConvert.hxx>
#include <BRepFilletAPI_MakeFillet.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRepPrimAPI_MakeCone.hxx>
#include <BRepPrimAPI_MakeSphere.hxx>
#include <BRepPrimAPI_MakeTorus.hxx>
#include <GeomAPI_PointsToBSplineSurface.hxx>
#include <Geom_BSplineSurface.hxx>
#include <TColgp_Array2OfPnt.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <Geom_Circle.hxx>
#include <Geom_Line.hxx>
#include <Geom_SurfaceOfRevolution.hxx>
#include <Geom_ToroidalSurface.hxx>
#include <Geom_TrimmedCurve.hxx>
#include <gp_Ax2.hxx>
#include <gp_Ax3.hxx>

#include "core/model.h"
#include "core/stage_context.h"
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

// The one face of `shape` converted to B-spline (no file round trip: a face of a
// primitive may be cut at its seam there).
FaceInfo NurbsFaceOf(const TopoDS_Shape& shape, SurfaceKind native_kind) {
  BRepBuilderAPI_NurbsConvert convert(shape, /*Copy=*/Standard_True);
  EXPECT_TRUE(convert.IsDone());
  auto model = Model::Build(convert.Shape(), Params{});
  EXPECT_TRUE(model.ok()) << model.status();
  auto native = Model::Build(shape, Params{});
  EXPECT_TRUE(native.ok()) << native.status();
  // The face that is curved natively (the caps of a cone are planes).
  for (int f = 0; f < (*native)->FaceCount(); ++f) {
    if ((*native)->face(f).surface == native_kind) return (*model)->face(f);
  }
  ADD_FAILURE() << "no " << SurfaceKindName(native_kind) << " face";
  return FaceInfo{};
}

TEST(ModelNurbsTest, BSplineConesSpheresAndToriAreRecognisedByGeometry) {
  // Exporters write revolved walls, domes and blends as B-splines too; their axis and
  // radii must read as the native surface's (tangent-edge convexity, 4.3.1 (1)).
  const gp_Ax2 frame(gp_Pnt(3, -2, 1), gp_Dir(0, 0, 1));
  const FaceInfo cone =
      NurbsFaceOf(BRepPrimAPI_MakeCone(frame, 12, 9, 20).Shape(), SurfaceKind::kCone);
  EXPECT_EQ(cone.surface, SurfaceKind::kCone) << SurfaceKindName(cone.surface);
  ASSERT_TRUE(cone.has_axis);
  EXPECT_NEAR(std::abs(cone.axis_dir.z), 1.0, 1e-6);
  EXPECT_NEAR(cone.axis_origin.x, 3.0, 1e-5);
  EXPECT_NEAR(cone.axis_origin.y, -2.0, 1e-5);
  // The radius at the axis point: 12 at z = 1 shrinking 3 over 20.
  EXPECT_NEAR(cone.radius, 12 - 3 * (cone.axis_origin.z - 1) / 20, 1e-5);

  const FaceInfo sphere =
      NurbsFaceOf(BRepPrimAPI_MakeSphere(gp_Pnt(3, -2, 1), 10).Shape(), SurfaceKind::kSphere);
  EXPECT_EQ(sphere.surface, SurfaceKind::kSphere) << SurfaceKindName(sphere.surface);
  ASSERT_TRUE(sphere.has_axis);
  EXPECT_NEAR(sphere.radius, 10, 1e-5);
  EXPECT_NEAR((sphere.axis_origin - Vec3{3, -2, 1}).Norm(), 0.0, 1e-5);

  const FaceInfo torus =
      NurbsFaceOf(BRepPrimAPI_MakeTorus(frame, 40, 1.5).Shape(), SurfaceKind::kTorus);
  EXPECT_EQ(torus.surface, SurfaceKind::kTorus) << SurfaceKindName(torus.surface);
  ASSERT_TRUE(torus.has_axis);
  EXPECT_NEAR(torus.radius, 1.5, 1e-5);
  EXPECT_NEAR(torus.major_radius, 40, 1e-5);
  EXPECT_NEAR(std::abs(torus.axis_dir.z), 1.0, 1e-6);
  EXPECT_NEAR((torus.axis_origin - Vec3{3, -2, 1}).Norm(), 0.0, 1e-5);
}

TEST(ModelNurbsTest, FreeFormBSplinesStayGeneral) {
  // A bump z = 2 sin(x / 7) cos(y / 5) is no surface of revolution: no axis.
  TColgp_Array2OfPnt poles(1, 8, 1, 8);
  for (int i = 1; i <= 8; ++i) {
    for (int j = 1; j <= 8; ++j) {
      const double x = 4.0 * i, y = 3.0 * j;
      poles(i, j) = gp_Pnt(x, y, 2 * std::sin(x / 7) * std::cos(y / 5));
    }
  }
  Handle(Geom_BSplineSurface) bump = GeomAPI_PointsToBSplineSurface(poles).Surface();
  auto model = Model::Build(BRepBuilderAPI_MakeFace(bump, 1e-7).Face(), Params{});
  ASSERT_TRUE(model.ok()) << model.status();
  ASSERT_EQ((*model)->FaceCount(), 1);
  EXPECT_EQ((*model)->face(0).surface, SurfaceKind::kBSpline)
      << SurfaceKindName((*model)->face(0).surface);
  EXPECT_FALSE((*model)->face(0).has_axis);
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

// A rolled bead's outer half (tube radius 1.5 on a ring of radius 40 about the Z axis
// through (3, -2, 0)): as a Geom_ToroidalSurface, or as the revolution of the profile
// arc that revolving modellers and some CAD systems write (a trimmed Geom_Circle in a
// plane through the axis). One face each.
TopoDS_Shape BeadFace(bool as_revolution) {
  const gp_Pnt centre(3, -2, 0);
  const double major = 40, minor = 1.5;
  const double v0 = -M_PI / 2, v1 = M_PI / 2;
  TopoDS_Shape face;
  if (as_revolution) {
    // Circle at (R, 0) in the XZ plane, parametrised like the torus's tube: its normal
    // -Y makes its Y direction +Z.
    Handle(Geom_Circle) arc = new Geom_Circle(
        gp_Ax2(centre.Translated(gp_Vec(major, 0, 0)), gp_Dir(0, -1, 0), gp_Dir(1, 0, 0)),
        minor);
    Handle(Geom_TrimmedCurve) trimmed = new Geom_TrimmedCurve(arc, v0, v1);
    Handle(Geom_SurfaceOfRevolution) surf =
        new Geom_SurfaceOfRevolution(trimmed, gp_Ax1(centre, gp_Dir(0, 0, 1)));
    face = BRepBuilderAPI_MakeFace(surf, 0, 2 * M_PI, v0, v1, 1e-7).Face();
  } else {
    Handle(Geom_ToroidalSurface) surf =
        new Geom_ToroidalSurface(gp_Ax3(centre, gp_Dir(0, 0, 1), gp_Dir(1, 0, 0)), major, minor);
    face = BRepBuilderAPI_MakeFace(surf, 0, 2 * M_PI, v0, v1, 1e-7).Face();
  }
  return face;
}

TEST(ModelNurbsTest, RevolvedArcReadsAsTheTorusItSweeps) {
  auto torus = Model::Build(BeadFace(/*as_revolution=*/false), Params{});
  auto revolved = Model::Build(BeadFace(/*as_revolution=*/true), Params{});
  ASSERT_TRUE(torus.ok()) << torus.status();
  ASSERT_TRUE(revolved.ok()) << revolved.status();
  ASSERT_EQ((*torus)->FaceCount(), 1);
  ASSERT_EQ((*revolved)->FaceCount(), 1);
  const FaceInfo& t = (*torus)->face(0);
  const FaceInfo& r = (*revolved)->face(0);
  ASSERT_EQ(t.surface, SurfaceKind::kTorus);
  EXPECT_EQ(r.surface, SurfaceKind::kTorus) << SurfaceKindName(r.surface);
  ASSERT_TRUE(r.has_axis);
  EXPECT_NEAR(r.radius, 1.5, 1e-6);
  EXPECT_NEAR(r.major_radius, 40, 1e-6);
  EXPECT_NEAR(std::abs(r.axis_dir.Dot(t.axis_dir)), 1.0, 1e-9);
  EXPECT_NEAR((r.axis_origin - t.axis_origin).Norm(), 0.0, 1e-6);
  // The same face, so the same convexity verdict (what 4.3.1 (1) reads a tangent edge
  // onto the bead by): the natural normals of both point out of the tube.
  EXPECT_EQ(BulgesOutward(**revolved, 0), BulgesOutward(**torus, 0));
  EXPECT_TRUE(BulgesOutward(**torus, 0));
}

TEST(ModelNurbsTest, RevolvedLineReadsAsACone) {
  // The line from (10, 0, 0) to (8, 0, 20) in the XZ plane swept about Z: a drafted
  // wall, the same axis as the native cone.
  const gp_Pnt a(10, 0, 0), b(8, 0, 20);
  Handle(Geom_Line) line = new Geom_Line(a, gp_Dir(gp_Vec(a, b)));
  Handle(Geom_SurfaceOfRevolution) surf = new Geom_SurfaceOfRevolution(
      new Geom_TrimmedCurve(line, 0, a.Distance(b)), gp_Ax1(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1)));
  const TopoDS_Shape face =
      BRepBuilderAPI_MakeFace(surf, 0, 2 * M_PI, 0, a.Distance(b), 1e-7).Face();
  auto model = Model::Build(face, Params{});
  ASSERT_TRUE(model.ok()) << model.status();
  ASSERT_EQ((*model)->FaceCount(), 1);
  const FaceInfo& fi = (*model)->face(0);
  EXPECT_EQ(fi.surface, SurfaceKind::kCone) << SurfaceKindName(fi.surface);
  ASSERT_TRUE(fi.has_axis);
  EXPECT_NEAR(std::abs(fi.axis_dir.z), 1.0, 1e-9);
  EXPECT_NEAR(fi.axis_origin.x, 0.0, 1e-6);
  EXPECT_NEAR(fi.axis_origin.y, 0.0, 1e-6);
}

TEST(ModelNurbsTest, RevolvedArcOffTheAxisPlaneStaysGeneral) {
  // A circle whose plane does not hold the axis sweeps no torus.
  Handle(Geom_Circle) arc = new Geom_Circle(
      gp_Ax2(gp_Pnt(20, 0, 0), gp_Dir(0, -1, 1), gp_Dir(1, 0, 0)), 2);
  Handle(Geom_SurfaceOfRevolution) surf = new Geom_SurfaceOfRevolution(
      new Geom_TrimmedCurve(arc, 0, M_PI / 2), gp_Ax1(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1)));
  const TopoDS_Shape face = BRepBuilderAPI_MakeFace(surf, 0, M_PI, 0, M_PI / 2, 1e-7).Face();
  auto model = Model::Build(face, Params{});
  ASSERT_TRUE(model.ok()) << model.status();
  ASSERT_EQ((*model)->FaceCount(), 1);
  EXPECT_EQ((*model)->face(0).surface, SurfaceKind::kRevolution);
}

}  // namespace
}  // namespace shellseg
