// Model on B-reps written the way NURBS-only exporters write them (every surface a
// B-spline): planes and cylinders are still recognised as such by their geometry, with
// the cylinder's axis and radius, so the rules that ask for them (pieces of one wall,
// holes, fillet radii) see what the native B-rep would give.
#include <cmath>

#include <BRepAlgoAPI_Cut.hxx>
#include <BRepBuilderAPI_NurbsConvert.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRepPrimAPI_MakeSphere.hxx>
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

}  // namespace
}  // namespace shellseg
