// Faceted B-reps (core/faceted.h): a mesh turned into a solid of triangles is flagged, the
// B-rep it was meshed from and every real CAD part of the corpus are not.
#include "core/faceted.h"

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include <BRepBuilderAPI_MakePolygon.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakeSolid.hxx>
#include <BRepBuilderAPI_Sewing.hxx>
#include <BRepFilletAPI_MakeFillet.hxx>
#include <BRepMesh_IncrementalMesh.hxx>
#include <BRepOffsetAPI_MakeThickSolid.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRep_Tool.hxx>
#include <Poly_Triangulation.hxx>
#include <ShapeFix_Solid.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_ListOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Face.hxx>
#include <TopoDS_Shell.hxx>
#include <TopoDS_Solid.hxx>

#include "core/recognition.h"
#include "core/step_loader.h"
#include "tests/core/faceted_fixture.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/core/corpus.h"
#include "tests/core/model_fixture.h"

namespace shellseg {
namespace {

using ::testing::HasSubstr;

// An open box 60 x 40 x 25 mm, walls 2 mm, outer edges rounded (r 4): a B-rep thin shell.
TopoDS_Shape RoundedOpenBox() {
  TopoDS_Shape box = BRepPrimAPI_MakeBox(gp_Pnt(-30, -20, 0), gp_Pnt(30, 20, 25)).Shape();
  BRepFilletAPI_MakeFillet fillet(box);
  TopoDS_Face top;
  for (TopExp_Explorer ex(box, TopAbs_FACE); ex.More(); ex.Next()) {
    const TopoDS_Face f = TopoDS::Face(ex.Current());
    Bnd_Box b;
    for (TopExp_Explorer v(f, TopAbs_VERTEX); v.More(); v.Next()) {
      b.Add(BRep_Tool::Pnt(TopoDS::Vertex(v.Current())));
    }
    double x0, y0, z0, x1, y1, z1;
    b.Get(x0, y0, z0, x1, y1, z1);
    if (z0 > 24.9) top = f;
  }
  for (TopExp_Explorer ex(box, TopAbs_EDGE); ex.More(); ex.Next()) {
    const TopoDS_Edge e = TopoDS::Edge(ex.Current());
    // Every edge not on the top face (the rim stays sharp, the shell is opened there).
    bool on_top = false;
    for (TopExp_Explorer te(top, TopAbs_EDGE); te.More(); te.Next()) {
      if (te.Current().IsSame(e)) on_top = true;
    }
    if (!on_top) fillet.Add(4.0, e);
  }
  TopoDS_Shape rounded = fillet.Shape();
  TopoDS_Face rounded_top;
  for (TopExp_Explorer ex(rounded, TopAbs_FACE); ex.More(); ex.Next()) {
    const TopoDS_Face f = TopoDS::Face(ex.Current());
    bool all_top = true;
    for (TopExp_Explorer v(f, TopAbs_VERTEX); v.More(); v.Next()) {
      if (BRep_Tool::Pnt(TopoDS::Vertex(v.Current())).Z() < 24.9) all_top = false;
    }
    if (all_top) rounded_top = f;
  }
  TopTools_ListOfShape removed;
  removed.Append(rounded_top);
  BRepOffsetAPI_MakeThickSolid thick;
  thick.MakeThickSolidByJoin(rounded, removed, -2.0, 1e-4);
  return thick.Shape();
}

// The triangles of the shape's mesh as planar faces, sewn into a solid: what an STL
// converted to STEP looks like.
TopoDS_Shape Faceted(const TopoDS_Shape& shape) {
  return faceted_test::FacetedSolid(shape, 0.05, 0.25);
}

TEST(FacetedTest, MeshTurnedIntoASolidIsFlaggedAndWarned) {
  const TopoDS_Shape brep = RoundedOpenBox();
  ASSERT_FALSE(brep.IsNull());
  const TopoDS_Shape faceted = Faceted(brep);
  ASSERT_FALSE(faceted.IsNull());

  auto brep_model = model_test::BuildOrDie(brep);
  ASSERT_NE(brep_model, nullptr);
  const FacetedReport brep_report = DetectFaceted(*brep_model);
  EXPECT_FALSE(brep_report.faceted);
  EXPECT_EQ(brep_report.planar_triangles, 0);
  EXPECT_FALSE(FacetedWarning(brep_report).has_value());

  auto faceted_model = model_test::BuildOrDie(faceted);
  ASSERT_NE(faceted_model, nullptr);
  const FacetedReport report = DetectFaceted(*faceted_model);
  EXPECT_GT(report.faces, 100);
  EXPECT_EQ(report.planar_triangles, report.faces);
  EXPECT_TRUE(report.faceted);
  RecordProperty("faceted_faces", report.faces);

  // The pipeline still types every face, and says why the result is doubtful.
  Part part;
  part.shape = faceted;
  part.face_count = report.faces;
  auto recognition = Recognize(part, Params{}, Progress{});
  ASSERT_TRUE(recognition.ok()) << recognition.status();
  EXPECT_EQ(static_cast<int>(recognition->faces.size()), report.faces);
  EXPECT_THAT(recognition->warnings, ::testing::Contains(HasSubstr("looks faceted")));

  Part brep_part;
  brep_part.shape = brep;
  auto brep_recognition = Recognize(brep_part, Params{}, Progress{});
  ASSERT_TRUE(brep_recognition.ok()) << brep_recognition.status();
  EXPECT_THAT(brep_recognition->warnings,
              ::testing::Not(::testing::Contains(HasSubstr("faceted"))));
}

// Real parts from seven CAD systems: none is faceted, and none comes near the threshold
// (the largest share of planar triangles stays below a quarter).
TEST(FacetedTest, NoRealCadPartIsFlagged) {
  double largest_share = 0;
  int solids = 0;
  model_test::ForEachCorpusModel([&](const Model& model, const Part& p, const std::string& name) {
    const FacetedReport r = DetectFaceted(model);
    EXPECT_FALSE(r.faceted) << name << " solid " << p.solid_index;
    largest_share = std::max(largest_share, double(r.planar_triangles) / std::max(1, r.faces));
    ++solids;
  });
  EXPECT_GT(solids, 50);
  EXPECT_LT(largest_share, 0.25);
  RecordProperty("largest_planar_triangle_share", std::to_string(largest_share));
}

}  // namespace
}  // namespace shellseg
