#include "tests/gen/dialect.h"

#include <array>
#include <cmath>
#include <map>
#include <tuple>
#include <sstream>
#include <string>
#include <utility>

#include <BRepBndLib.hxx>
#include <BRepBuilderAPI_MakeEdge.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakeVertex.hxx>
#include <BRepBuilderAPI_NurbsConvert.hxx>
#include <BRepMesh_IncrementalMesh.hxx>
#include <IMeshTools_Parameters.hxx>
#include <BRepTools.hxx>
#include <BRep_Builder.hxx>
#include <Bnd_Box.hxx>
#include <Poly_Triangulation.hxx>
#include <TopoDS_Shell.hxx>
#include <TopoDS_Solid.hxx>
#include <TopoDS_Wire.hxx>
#include <gp_Pln.hxx>
#include <BRepAdaptor_Surface.hxx>
#include <BRepCheck.hxx>
#include <BRepCheck_Analyzer.hxx>
#include <BRepCheck_ListOfStatus.hxx>
#include <BRepCheck_Result.hxx>
#include <TopAbs.hxx>
#include <BRepGProp.hxx>
#include <BRepLib.hxx>
#include <Precision.hxx>
#include <BRepTools_History.hxx>
#include <BRep_Tool.hxx>
#include <TopExp_Explorer.hxx>
#include <GProp_GProps.hxx>
#include <ShapeBuild_ReShape.hxx>
#include <ShapeFix_Edge.hxx>
#include <ShapeFix_Shape.hxx>
#include <ShapeUpgrade_ShapeDivide.hxx>
#include <ShapeUpgrade_ShapeDivideArea.hxx>
#include <ShapeUpgrade_ClosedFaceDivide.hxx>
#include <ShapeUpgrade_ShapeDivideClosed.hxx>
#include <ShapeUpgrade_WireDivide.hxx>
#include <Standard_Failure.hxx>
#include <TopExp.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopTools_ListOfShape.hxx>
#include <TopoDS.hxx>

#include "absl/strings/str_cat.h"

namespace shellseg::gen {
namespace {

double FaceArea(const TopoDS_Shape& face) {
  GProp_GProps props;
  BRepGProp::SurfaceProperties(face, props);
  return props.Mass();
}

// Gives every face of `result` the role of the input face it descends from. `modified`
// lists the shapes a face was turned into (a converted face, the pieces of a split
// face); a face of `result` reached from two input faces must get equal types (it
// cannot: no dialect merges faces, but a history bug must not go unnoticed).
template <typename ModifiedFn>
absl::StatusOr<LabeledShape> CarryLabels(const LabeledShape& in, const TopoDS_Shape& result,
                                         ModifiedFn modified, const std::string& op,
                                         bool check_area) {
  const TopTools_IndexedMapOfShape result_faces = FaceMap(result);
  LabeledShape out;
  out.shape = result;
  for (const TopoDS_Face& f : in.Faces()) {
    const FaceRole* role = in.RoleOf(f);
    if (role == nullptr) {
      return absl::InternalError(absl::StrCat(op, ": input face without a role"));
    }
    std::vector<TopoDS_Shape> targets;
    if (result_faces.Contains(f)) targets.push_back(f);
    for (const TopoDS_Shape& m : modified(f)) {
      if (m.ShapeType() != TopAbs_FACE || !result_faces.Contains(m)) continue;
      bool listed = false;
      for (const TopoDS_Shape& t : targets) listed = listed || t.IsSame(m);
      if (!listed) targets.push_back(m);
    }
    // A split face covers the same region: its pieces' areas add up to its own (a
    // dialect changes how a surface is written, never where it is). 2 %: OCCT's default
    // integration is off by up to ~0.5 % on rational B-splines, while a piece rebuilt
    // on the wrong side of a surface is off by tens of percent. (A converted face keeps
    // its edges, and BRepCheck checks its pcurves against them; its integrated area
    // drifts by several percent on small B-spline torus pieces, so it is not compared.)
    if (check_area && !(targets.size() == 1 && targets[0].IsSame(f))) {
      double pieces_area = 0;
      for (const TopoDS_Shape& t : targets) pieces_area += FaceArea(t);
      const double area = FaceArea(f);
      if (std::abs(pieces_area - area) > 0.02 * area + 1e-6) {
        return absl::InternalError(absl::StrCat(op, ": ", role->origin, " has area ", area,
                                                " but its ", targets.size(),
                                                " piece(s) have ", pieces_area));
      }
    }
    for (const TopoDS_Shape& t : targets) {
      auto [it, inserted] = out.roles.emplace(t, *role);
      if (!inserted && it->second.accepted != role->accepted) {
        return absl::InternalError(absl::StrCat(op, ": a result face descends from two faces "
                                                "of different types (", it->second.origin,
                                                " / ", role->origin, ")"));
      }
    }
  }
  if (absl::Status st = out.Validate(op); !st.ok()) return st;
  return out;
}

// Every BRepCheck status of `sub`: its own and those in the context of its parents (an
// edge whose pcurve on one face is off is flagged only in that face's context).
std::vector<BRepCheck_Status> CheckStatuses(const BRepCheck_Analyzer& analyzer,
                                            const TopoDS_Shape& sub) {
  std::vector<BRepCheck_Status> out;
  const Handle(BRepCheck_Result)& result = analyzer.Result(sub);
  if (result.IsNull()) return out;
  for (const BRepCheck_Status status : result->Status()) {
    if (status != BRepCheck_NoError) out.push_back(status);
  }
  for (result->InitContextIterator(); result->MoreShapeInContext();
       result->NextShapeInContext()) {
    for (const BRepCheck_Status status : result->StatusOnShape()) {
      if (status != BRepCheck_NoError) out.push_back(status);
    }
  }
  return out;
}

// The first few BRepCheck statuses of invalid sub-shapes, e.g. "EDGE 12: BRepCheck_FreeEdge",
// so a failure says what is broken.
std::string InvalidityReport(const TopoDS_Shape& shape, const BRepCheck_Analyzer& analyzer) {
  std::string out;
  int reported = 0;
  for (TopAbs_ShapeEnum type : {TopAbs_VERTEX, TopAbs_EDGE, TopAbs_WIRE, TopAbs_FACE,
                                TopAbs_SHELL, TopAbs_SOLID, TopAbs_COMPSOLID, TopAbs_COMPOUND}) {
    TopTools_IndexedMapOfShape subs;
    TopExp::MapShapes(shape, type, subs);
    for (int i = 1; i <= subs.Extent() && reported < 6; ++i) {
      const std::vector<BRepCheck_Status> statuses = CheckStatuses(analyzer, subs(i));
      if (statuses.empty()) continue;
      std::ostringstream status_name;
      BRepCheck::Print(statuses[0], status_name);
      std::string name = status_name.str();
      while (!name.empty() && (name.back() == '\n' || name.back() == ' ')) name.pop_back();
      absl::StrAppend(&out, reported > 0 ? "; " : "", TopAbs::ShapeTypeToString(type), " ", i);
      if (type == TopAbs_FACE) {
        absl::StrAppend(&out, " (surface type ",
                        static_cast<int>(BRepAdaptor_Surface(TopoDS::Face(subs(i))).GetType()),
                        ")");
      }
      absl::StrAppend(&out, ": ", name);
      ++reported;
    }
  }
  return out.empty() ? "no sub-shape status" : out;
}

absl::Status CheckValidSolid(const TopoDS_Shape& shape, const std::string& op) {
  if (shape.IsNull()) return absl::InternalError(absl::StrCat(op, ": null result"));
  BRepCheck_Analyzer analyzer(shape);
  if (!analyzer.IsValid()) {
    return absl::InternalError(absl::StrCat(op, ": result is not valid (BRepCheck_Analyzer: ",
                                            InvalidityReport(shape, analyzer), ")"));
  }
  TopTools_IndexedMapOfShape solids;
  TopExp::MapShapes(shape, TopAbs_SOLID, solids);
  if (solids.Extent() != 1) {
    return absl::InternalError(
        absl::StrCat(op, ": result has ", solids.Extent(), " solids, expected 1"));
  }
  return absl::OkStatus();
}

// Carries labels from `s` to `result` through a re-shape context: a split face is
// replaced by the compound of its pieces, a face only re-built because its edges were
// split (a plane around a split hole) by its re-built copy. Chains of replacements are
// followed to the faces of the result.
absl::StatusOr<LabeledShape> CarryThroughContext(const LabeledShape& s,
                                                 const TopoDS_Shape& result,
                                                 const Handle(ShapeBuild_ReShape)& context,
                                                 const std::string& op, bool check_area) {
  const TopTools_IndexedMapOfShape result_faces = FaceMap(result);
  Handle(BRepTools_History) history = context->History();
  auto descendants = [&](const TopoDS_Shape& f) {
    TopTools_ListOfShape out;
    std::vector<TopoDS_Shape> stack = {f};
    TopTools_IndexedMapOfShape seen;
    while (!stack.empty()) {
      const TopoDS_Shape cur = stack.back();
      stack.pop_back();
      if (seen.Contains(cur)) continue;
      seen.Add(cur);
      bool replaced = false;
      if (!history.IsNull()) {
        for (const TopoDS_Shape& m : history->Modified(cur)) {
          replaced = true;
          if (!m.IsSame(cur)) stack.push_back(m);
        }
      }
      if (!replaced) {
        // Not in the history: ShapeBuild_ReShape::Value still knows a replacement when
        // the face was re-built as part of its parent (and returns the face otherwise).
        const TopoDS_Shape value = context->Value(cur);
        if (!value.IsNull() && !value.IsSame(cur)) {
          const TopTools_IndexedMapOfShape pieces = FaceMap(value);
          for (int i = 1; i <= pieces.Extent(); ++i) stack.push_back(pieces(i));
        }
      }
      if (result_faces.Contains(cur)) out.Append(cur);
    }
    return out;
  };
  return CarryLabels(s, result, descendants, op, check_area);
}

// Makes `s` a valid solid again where a dialect's conversion left it invalid (a face
// whose converted surface flipped against its neighbours, an edge off its pcurves), as
// an exporter writing a valid B-rep does: ShapeFix_Shape, labels carried through its
// context. A valid `s` is returned as is.
absl::StatusOr<LabeledShape> Repair(const LabeledShape& s, const std::string& op) {
  if (BRepCheck_Analyzer(s.shape).IsValid()) return s;
  Handle(ShapeBuild_ReShape) context = new ShapeBuild_ReShape;
  ShapeFix_Shape fix(s.shape);
  fix.SetContext(context);
  fix.Perform();
  const TopoDS_Shape result = fix.Shape();
  if (absl::Status st = CheckValidSolid(result, op); !st.ok()) return st;
  return CarryThroughContext(s, result, context, op, /*check_area=*/false);
}

// Runs a ShapeUpgrade divider; labels follow its re-shape context.
absl::StatusOr<LabeledShape> Divide(const LabeledShape& s, ShapeUpgrade_ShapeDivide& divider,
                                    const std::string& op) {
  Handle(ShapeBuild_ReShape) context = new ShapeBuild_ReShape;
  divider.SetContext(context);
  // Perform returns false when nothing was divided (no closed / large face): the shape
  // is then already in the dialect.
  if (!divider.Perform(/*newContext=*/Standard_False)) return s;
  if (divider.Status(ShapeExtend_FAIL)) {
    return absl::InternalError(absl::StrCat(op, ": ShapeUpgrade failed"));
  }
  const TopoDS_Shape result = divider.Result();
  // The dividers cut edges but leave the new pieces' SameParameter flags unset (pcurve
  // and 3D curve not re-checked against each other): re-establish them, as an exporter
  // writing a valid B-rep would. Geometry and topology stay as they are.
  BRepLib::SameParameter(result, Precision::Confusion(), /*forced=*/Standard_True);
  // Where BRepLib gives up (a pcurve cut on a surface of revolution), ShapeFix
  // re-projects: it only raises the edge's tolerance / re-approximates its pcurves.
  {
    BRepCheck_Analyzer analyzer(result);
    if (!analyzer.IsValid()) {
      TopTools_IndexedMapOfShape edges;
      TopExp::MapShapes(result, TopAbs_EDGE, edges);
      ShapeFix_Edge fix_edge;
      for (int i = 1; i <= edges.Extent(); ++i) {
        if (!CheckStatuses(analyzer, edges(i)).empty()) {
          fix_edge.FixSameParameter(TopoDS::Edge(edges(i)));
        }
      }
    }
  }
  BRepLib::UpdateTolerances(result, /*verifyFaceTolerance=*/Standard_False);
  if (absl::Status st = CheckValidSolid(result, op); !st.ok()) return st;
  return CarryThroughContext(s, result, context, op, /*check_area=*/true);
}

absl::StatusOr<LabeledShape> ConvertToNurbs(const LabeledShape& s, const std::string& op) {
  // Copy=true: the converter must not share (and so keep) any analytic geometry.
  BRepBuilderAPI_NurbsConvert convert(s.shape, /*Copy=*/Standard_True);
  if (!convert.IsDone()) return absl::InternalError(absl::StrCat(op, ": conversion failed"));
  absl::StatusOr<LabeledShape> converted = CarryLabels(
      s, convert.Shape(),
      [&](const TopoDS_Shape& f) -> TopTools_ListOfShape { return convert.Modified(f); }, op,
      /*check_area=*/false);
  if (!converted.ok()) return converted.status();
  // Converting a face across a periodic surface's seam can leave its pcurves off the
  // B-spline's period (BRepCheck: curve on closed surface, then an unorientable shell);
  // Repair re-projects them.
  return Repair(*converted, op);
}

absl::StatusOr<LabeledShape> SplitClosed(const LabeledShape& s);

absl::StatusOr<LabeledShape> ToNurbs(const LabeledShape& s) {
  const std::string op = "dialect nurbs";
  absl::StatusOr<LabeledShape> direct = ConvertToNurbs(s, op);
  if (direct.ok()) return direct;
  // OCCT 7.6's converter cannot keep some seamed faces valid (a pcurve that straddles
  // the seam comes out self-intersecting, and ShapeFix cannot untangle it). Such faces
  // are written as two seamless B-spline halves instead -- what exporters that write
  // no periodic B-splines do anyway.
  absl::StatusOr<LabeledShape> split = SplitClosed(s);
  if (!split.ok()) return direct.status();
  absl::StatusOr<LabeledShape> converted = ConvertToNurbs(*split, op);
  if (!converted.ok()) {
    return absl::Status(converted.status().code(),
                        absl::StrCat(direct.status().message(), "; after splitting closed faces: ",
                                     converted.status().message()));
  }
  return converted;
}

// ShapeUpgrade_ClosedFaceDivide restricted to faces with a seam edge: a full cylinder,
// cone or revolved face, which exporters that avoid periodic faces write as halves.
// The stock tool also cuts faces that are merely "geometrically closed" by their
// parameter bounds -- a torus fillet piece whose pcurves straddle the tube's seam --
// and there ShapeFix_ComposeShell rebuilds the halves on the wrong side of the tube
// (more area than the face had: a different surface region).
class SeamFaceDivide : public ShapeUpgrade_ClosedFaceDivide {
 public:
  Standard_Boolean SplitSurface() override {
    if (myResult.IsNull() || myResult.ShapeType() != TopAbs_FACE) return Standard_False;
    const TopoDS_Face face = TopoDS::Face(myResult);
    bool seam = false;
    for (TopExp_Explorer ex(face, TopAbs_EDGE); ex.More() && !seam; ex.Next()) {
      seam = BRep_Tool::IsClosed(TopoDS::Edge(ex.Current()), face);
    }
    return seam && ShapeUpgrade_ClosedFaceDivide::SplitSurface();
  }
  DEFINE_STANDARD_RTTI_INLINE(SeamFaceDivide, ShapeUpgrade_ClosedFaceDivide)
};

absl::StatusOr<LabeledShape> SplitClosed(const LabeledShape& s) {
  ShapeUpgrade_ShapeDivideClosed divider(s.shape);
  // One cut: each closed face becomes two halves (num + 1 pieces), the usual exporter
  // convention for cylinders.
  Handle(SeamFaceDivide) tool = new SeamFaceDivide;
  tool->SetNbSplitPoints(1);
  // As ShapeUpgrade_ShapeDivideClosed: no wire splits.
  tool->SetWireDivideTool(Handle(ShapeUpgrade_WireDivide)());
  divider.SetSplitFaceTool(tool);
  return Divide(s, divider, "dialect split_closed");
}

absl::StatusOr<LabeledShape> SplitLarge(const LabeledShape& s) {
  GProp_GProps props;
  BRepGProp::SurfaceProperties(s.shape, props);
  const double total_area = props.Mass();
  if (!(total_area > 0)) return absl::InternalError("dialect split_large: part has no area");
  ShapeUpgrade_ShapeDivideArea divider(s.shape);
  divider.MaxArea() = kSplitLargeAreaFraction * total_area;
  return Divide(s, divider, "dialect split_large");
}

// The part as the planar triangles of its mesh (BRepMesh with the kFaceted* sizes),
// every triangle labeled with the face it was meshed from. BRepMesh discretizes each
// edge once for both its faces, so the triangles of neighbouring faces meet node to
// node: nodes are merged by position, every triangle side becomes one edge shared by
// the two triangles on it, and the triangles (oriented outward as their faces were)
// make a closed shell directly, without a sewing pass over thousands of faces.
absl::StatusOr<LabeledShape> Facet(const LabeledShape& s) {
  const std::string op = "dialect faceted";
  Bnd_Box bounds;
  BRepBndLib::Add(s.shape, bounds);
  if (bounds.IsVoid()) return absl::InternalError(absl::StrCat(op, ": empty part"));
  const double diagonal = std::sqrt(bounds.SquareExtent());
  BRepTools::Clean(s.shape);
  IMeshTools_Parameters mesh_params;
  mesh_params.Deflection = kFacetedLinearDeflectionRel * diagonal;
  mesh_params.Angle = kFacetedAngularDeflectionDeg * M_PI / 180.0;
  mesh_params.InParallel = Standard_False;
  // Small B-spline blends would otherwise be cut into thousands of slivers (curved-0's
  // rib fillets: 10.7k triangles for 147 faces without it, 4.9k with it).
  mesh_params.MinSize = kFacetedMinSizeRel * diagonal;
  BRepMesh_IncrementalMesh mesh(s.shape, mesh_params);
  // Nodes closer than this are one vertex (a shared edge's nodes coincide to rounding).
  const double merge = 1e-6 * diagonal;
  std::map<std::tuple<int64_t, int64_t, int64_t>, std::vector<int>> cells;
  std::vector<gp_Pnt> points;
  std::vector<TopoDS_Vertex> vertices;
  auto vertex_of = [&](const gp_Pnt& p) {
    const int64_t x = std::llround(p.X() / merge), y = std::llround(p.Y() / merge),
                  z = std::llround(p.Z() / merge);
    for (int64_t dx = -1; dx <= 1; ++dx) {
      for (int64_t dy = -1; dy <= 1; ++dy) {
        for (int64_t dz = -1; dz <= 1; ++dz) {
          auto it = cells.find({x + dx, y + dy, z + dz});
          if (it == cells.end()) continue;
          for (int v : it->second) {
            if (points[v].Distance(p) <= merge) return v;
          }
        }
      }
    }
    const int v = static_cast<int>(points.size());
    points.push_back(p);
    vertices.push_back(BRepBuilderAPI_MakeVertex(p).Vertex());
    cells[{x, y, z}].push_back(v);
    return v;
  };
  std::map<std::pair<int, int>, TopoDS_Edge> edges;  // (low, high) vertex -> edge low->high
  auto side = [&](int a, int b) {
    const std::pair<int, int> key{std::min(a, b), std::max(a, b)};
    auto it = edges.find(key);
    if (it == edges.end()) {
      it = edges
               .emplace(key, BRepBuilderAPI_MakeEdge(vertices[key.first], vertices[key.second])
                                 .Edge())
               .first;
    }
    return a < b ? it->second : TopoDS::Edge(it->second.Reversed());
  };
  BRep_Builder builder;
  TopoDS_Shell shell;
  builder.MakeShell(shell);
  LabeledShape out;
  for (const TopoDS_Face& face : s.Faces()) {
    const FaceRole* role = s.RoleOf(face);
    if (role == nullptr) return absl::InternalError(absl::StrCat(op, ": face without a role"));
    TopLoc_Location loc;
    const Handle(Poly_Triangulation) tri = BRep_Tool::Triangulation(face, loc);
    if (tri.IsNull() || tri->NbTriangles() == 0) {
      return absl::InternalError(absl::StrCat(op, ": ", role->origin, " was not meshed"));
    }
    std::vector<int> node_vertex(tri->NbNodes() + 1);
    for (int i = 1; i <= tri->NbNodes(); ++i) {
      node_vertex[i] = vertex_of(tri->Node(i).Transformed(loc));
    }
    for (int i = 1; i <= tri->NbTriangles(); ++i) {
      int n0, n1, n2;
      tri->Triangle(i).Get(n0, n1, n2);
      // The mesh's triangles follow the surface's parameterization; a reversed face's
      // outward side is the other one.
      if (face.Orientation() == TopAbs_REVERSED) std::swap(n1, n2);
      const std::array<int, 3> v = {node_vertex[n0], node_vertex[n1], node_vertex[n2]};
      // A triangle on a collapsed edge (a cone's apex, a pole) has two corners in one
      // vertex: it has no area and no place in the shell.
      if (v[0] == v[1] || v[1] == v[2] || v[2] == v[0]) continue;
      const gp_Vec normal =
          gp_Vec(points[v[0]], points[v[1]]).Crossed(gp_Vec(points[v[0]], points[v[2]]));
      if (normal.Magnitude() <= merge * merge) {
        return absl::InternalError(
            absl::StrCat(op, ": a triangle of ", role->origin, " has no area"));
      }
      TopoDS_Wire wire;
      builder.MakeWire(wire);
      for (int k = 0; k < 3; ++k) builder.Add(wire, side(v[k], v[(k + 1) % 3]));
      wire.Closed(Standard_True);
      BRepBuilderAPI_MakeFace triangle(gp_Pln(points[v[0]], gp_Dir(normal)), wire,
                                       /*Inside=*/Standard_True);
      if (!triangle.IsDone()) {
        return absl::InternalError(absl::StrCat(op, ": a triangle of ", role->origin,
                                                " could not be made a face"));
      }
      builder.Add(shell, triangle.Face());
      out.roles.emplace(triangle.Face(), *role);
    }
  }
  // The triangulation lives on the input's faces (shared with the native part): drop it
  // so nothing downstream meshes the native part at this deflection.
  BRepTools::Clean(s.shape);
  shell.Closed(Standard_True);
  TopoDS_Solid solid;
  builder.MakeSolid(solid);
  builder.Add(solid, shell);
  BRepLib::OrientClosedSolid(solid);
  if (absl::Status st = CheckValidSolid(solid, op); !st.ok()) return st;
  out.shape = solid;
  if (absl::Status st = out.Validate(op); !st.ok()) return st;
  return out;
}

// kFaceted, coplanar triangles of one face merged back into polygons (Unify refuses to
// merge faces of different types: no boundary between types disappears).
absl::StatusOr<LabeledShape> FacetMerged(const LabeledShape& s) {
  absl::StatusOr<LabeledShape> faceted = Facet(s);
  if (!faceted.ok()) return faceted.status();
  absl::StatusOr<LabeledShape> merged = Unify(*faceted);
  if (!merged.ok()) return merged.status();
  if (absl::Status st = CheckValidSolid(merged->shape, "dialect faceted_merged"); !st.ok()) {
    return st;
  }
  return merged;
}

}  // namespace

std::string_view DialectName(Dialect d) {
  switch (d) {
    case Dialect::kNative: return "native";
    case Dialect::kNurbs: return "nurbs";
    case Dialect::kSplitClosed: return "split_closed";
    case Dialect::kSplitLarge: return "split_large";
    case Dialect::kFaceted: return "faceted";
    case Dialect::kFacetedMerged: return "faceted_merged";
  }
  return "unknown";
}

bool ParseDialect(std::string_view name, Dialect* out) {
  for (Dialect d : AllDialects()) {
    if (name == DialectName(d)) {
      *out = d;
      return true;
    }
  }
  return false;
}

std::vector<Dialect> AllDialects() {
  return {Dialect::kNative,     Dialect::kNurbs,   Dialect::kSplitClosed,
          Dialect::kSplitLarge, Dialect::kFaceted, Dialect::kFacetedMerged};
}

absl::StatusOr<LabeledShape> ApplyDialect(const LabeledShape& s, Dialect d) {
  if (absl::Status st = s.Validate("ApplyDialect input"); !st.ok()) return st;
  try {
    switch (d) {
      case Dialect::kNative: return s;
      case Dialect::kNurbs: return ToNurbs(s);
      case Dialect::kSplitClosed: return SplitClosed(s);
      case Dialect::kSplitLarge: return SplitLarge(s);
      case Dialect::kFaceted: return Facet(s);
      case Dialect::kFacetedMerged: return FacetMerged(s);
    }
  } catch (const Standard_Failure& e) {
    return absl::InternalError(
        absl::StrCat("dialect ", std::string(DialectName(d)), ": ", OcctMessage(e)));
  }
  return absl::InvalidArgumentError("unknown dialect");
}

absl::StatusOr<LabeledShape> ToLabeledShape(const LabeledPart& part) {
  const TopTools_IndexedMapOfShape faces = FaceMap(part.part.shape);
  if (faces.Extent() != static_cast<int>(part.faces.size())) {
    return absl::InvalidArgumentError(absl::StrCat(part.name, ": ", part.faces.size(),
                                                   " labels for ", faces.Extent(), " faces"));
  }
  LabeledShape out;
  out.shape = part.part.shape;
  for (int i = 1; i <= faces.Extent(); ++i) {
    const FaceLabel& label = part.faces[i - 1];
    out.roles.emplace(faces(i), FaceRole{label.accepted, label.fillet, label.origin});
  }
  if (absl::Status st = out.Validate(part.name); !st.ok()) return st;
  return out;
}

absl::StatusOr<LabeledPart> ReexpressPart(const LabeledPart& native, int variant,
                                          Dialect dialect) {
  if (dialect == Dialect::kNative) return native;
  absl::StatusOr<LabeledShape> shape = ToLabeledShape(native);
  if (!shape.ok()) return shape.status();
  absl::StatusOr<LabeledShape> converted = ApplyDialect(*shape, dialect);
  if (!converted.ok()) {
    return absl::Status(converted.status().code(),
                        absl::StrCat(native.name, ": ", converted.status().message()));
  }
  PartTypes types;
  types.transition = native.transition;
  types.outer_bottom = native.outer_bottom;
  types.outer_wall = native.outer_wall;
  return FinishPart(native.family, variant, native.seed, *converted, types);
}

absl::StatusOr<LabeledPart> GenerateInDialect(std::string_view family, int variant,
                                              uint32_t seed, Dialect dialect) {
  absl::StatusOr<LabeledPart> native = Generate(family, variant, seed);
  if (!native.ok()) return native;
  return ReexpressPart(*native, variant, dialect);
}

}  // namespace shellseg::gen
