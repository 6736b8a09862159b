// A mesh turned into a solid in a test: what an STL converted to STEP looks like (every
// face a planar triangle), built from an OCCT-modelled shape's BRepMesh triangulation.
#ifndef SHELLSEG_TESTS_CORE_FACETED_FIXTURE_H_
#define SHELLSEG_TESTS_CORE_FACETED_FIXTURE_H_

#include <functional>
#include <utility>

#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakePolygon.hxx>
#include <BRepBuilderAPI_MakeSolid.hxx>
#include <BRepBuilderAPI_Sewing.hxx>
#include <BRepMesh_IncrementalMesh.hxx>
#include <BRep_Tool.hxx>
#include <Poly_Triangulation.hxx>
#include <ShapeFix_Solid.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Face.hxx>
#include <TopoDS_Shape.hxx>
#include <TopoDS_Shell.hxx>
#include <gp_Pnt.hxx>

namespace shellseg::faceted_test {

// The triangles of `shape`'s mesh (linear deflection `linear`, angular `angular` radians)
// as planar faces sewn into a solid; `on_triangle(source face, a, b, c)` sees each triangle
// kept (degenerate ones are dropped). Null when the sewing gives no shell.
inline TopoDS_Shape FacetedSolid(
    const TopoDS_Shape& shape, double linear, double angular,
    const std::function<void(const TopoDS_Face&, const gp_Pnt&, const gp_Pnt&, const gp_Pnt&)>&
        on_triangle = {}) {
  BRepMesh_IncrementalMesh mesh(shape, linear, false, angular);
  BRepBuilderAPI_Sewing sewing(1e-4);
  for (TopExp_Explorer ex(shape, TopAbs_FACE); ex.More(); ex.Next()) {
    const TopoDS_Face face = TopoDS::Face(ex.Current());
    TopLoc_Location loc;
    const Handle(Poly_Triangulation) tri = BRep_Tool::Triangulation(face, loc);
    if (tri.IsNull()) continue;
    for (int i = 1; i <= tri->NbTriangles(); ++i) {
      int a, b, c;
      tri->Triangle(i).Get(a, b, c);
      if (face.Orientation() == TopAbs_REVERSED) std::swap(b, c);
      const gp_Pnt pa = tri->Node(a).Transformed(loc);
      const gp_Pnt pb = tri->Node(b).Transformed(loc);
      const gp_Pnt pc = tri->Node(c).Transformed(loc);
      if (pa.Distance(pb) < 1e-6 || pb.Distance(pc) < 1e-6 || pc.Distance(pa) < 1e-6) continue;
      BRepBuilderAPI_MakeFace triangle(BRepBuilderAPI_MakePolygon(pa, pb, pc, true).Wire(), true);
      if (!triangle.IsDone()) continue;
      sewing.Add(triangle.Face());
      if (on_triangle) on_triangle(face, pa, pb, pc);
    }
  }
  sewing.Perform();
  TopExp_Explorer shell(sewing.SewedShape(), TopAbs_SHELL);
  if (!shell.More()) return TopoDS_Shape();
  ShapeFix_Solid fix;
  fix.Init(BRepBuilderAPI_MakeSolid(TopoDS::Shell(shell.Current())).Solid());
  fix.Perform();
  return fix.Solid();
}

}  // namespace shellseg::faceted_test

#endif  // SHELLSEG_TESTS_CORE_FACETED_FIXTURE_H_
