#include "tests/gen/labeled_shape.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include <BRepAdaptor_Surface.hxx>
#include <BRepAlgoAPI_Common.hxx>
#include <BRepAlgoAPI_Cut.hxx>
#include <BRepAlgoAPI_Fuse.hxx>
#include <BRepBndLib.hxx>
#include <BRepBuilderAPI_Transform.hxx>
#include <BRepCheck_Analyzer.hxx>
#include <BRepFilletAPI_MakeChamfer.hxx>
#include <BRepFilletAPI_MakeFillet.hxx>
#include <BRepGProp.hxx>
#include <BRepOffsetAPI_DraftAngle.hxx>
#include <BRepOffsetAPI_MakeThickSolid.hxx>
#include <BRepTools_History.hxx>
#include <BRep_Builder.hxx>
#include <BRep_Tool.hxx>
#include <TopoDS_Compound.hxx>
#include <Bnd_Box.hxx>
#include <GProp_GProps.hxx>
#include <ShapeAnalysis_FreeBounds.hxx>
#include <ShapeUpgrade_UnifySameDomain.hxx>
#include <Standard_Failure.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_IndexedDataMapOfShapeListOfShape.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopTools_ListOfShape.hxx>
#include <TopoDS.hxx>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"
#include "core/step_loader.h"

namespace shellseg::gen {

std::string OcctMessage(const Standard_Failure& e) {
  const char* msg = e.GetMessageString();
  return absl::StrCat(e.DynamicType()->Name(), ": ", msg != nullptr ? msg : "");
}

TopTools_IndexedMapOfShape FaceMap(const TopoDS_Shape& s) {
  TopTools_IndexedMapOfShape m;
  TopExp::MapShapes(s, TopAbs_FACE, m);
  return m;
}

namespace {

std::string TypesString(const std::vector<FaceType>& types) {
  return absl::StrJoin(types, ",", [](std::string* out, FaceType t) {
    absl::StrAppend(out, std::string(FaceTypeName(t)));
  });
}

// Assigns `role` to `face` in `out`; a face reached twice must get the same types.
absl::Status Assign(const TopoDS_Shape& face, const FaceRole& role, const std::string& op,
                    FaceRoleMap* out) {
  auto it = out->find(face);
  if (it == out->end()) {
    out->emplace(face, role);
    return absl::OkStatus();
  }
  if (it->second.accepted != role.accepted) {
    return absl::InternalError(absl::StrCat(
        op, ": one result face inherits two different roles (", it->second.origin, " [",
        TypesString(it->second.accepted), "] and ", role.origin, " [",
        TypesString(role.accepted), "]); the operation merged faces of different types"));
  }
  return absl::OkStatus();
}

// Carries the roles of `in` to the faces of `result` through a history: a face kept as
// is keeps its role, the faces Modified from it (splits, trims) inherit it. `History`
// is BRepBuilderAPI_MakeShape or BRepTools_History (both have Modified(shape)).
template <typename History>
absl::Status CarryRoles(const LabeledShape& in, History& history,
                        const TopTools_IndexedMapOfShape& result_faces, const std::string& op,
                        FaceRoleMap* out) {
  for (const TopoDS_Face& f : in.Faces()) {
    const FaceRole* role = in.RoleOf(f);
    if (role == nullptr) {
      return absl::InternalError(absl::StrCat(op, ": input face without role"));
    }
    if (result_faces.Contains(f)) {
      if (absl::Status s = Assign(f, *role, op, out); !s.ok()) return s;
    }
    for (const TopoDS_Shape& m : history.Modified(f)) {
      if (m.ShapeType() != TopAbs_FACE || !result_faces.Contains(m)) continue;
      if (absl::Status s = Assign(m, *role, op, out); !s.ok()) return s;
    }
  }
  return absl::OkStatus();
}

// Builds the labeled result: every face of `result` must have received a role.
absl::StatusOr<LabeledShape> MakeResult(const TopoDS_Shape& result, FaceRoleMap roles,
                                        const std::string& op) {
  LabeledShape out;
  out.shape = result;
  const TopTools_IndexedMapOfShape faces = FaceMap(result);
  for (int i = 1; i <= faces.Extent(); ++i) {
    auto it = roles.find(faces(i));
    if (it != roles.end()) out.roles.emplace(faces(i), std::move(it->second));
  }
  if (absl::Status s = out.Validate(op); !s.ok()) return s;
  return out;
}

// Pairwise blend of two single types (see BlendRoles); empty result = not allowed.
std::vector<FaceType> BlendTypes(FaceType a, FaceType b) {
  using T = FaceType;
  if (a == b) return {a};
  auto is = [&](T x, T y) { return (a == x && b == y) || (a == y && b == x); };
  auto has = [&](T x) { return a == x || b == x; };
  // A fillet on a through-hole edge belongs to the opening.
  if (has(T::kThroughHole)) return {T::kThroughHole};
  // 4.2.4: fillets on a (simple) transition are transition faces.
  if (has(T::kTransition)) return {T::kTransition};
  const bool inner = SideOf(a) == Side::kInner && SideOf(b) == Side::kInner;
  const bool outer = SideOf(a) == Side::kOuter && SideOf(b) == Side::kOuter;
  if (inner) {
    // 4.3 intro: protrusion > bottom > wall.
    if (has(T::kInnerProtrusion)) return {T::kInnerProtrusion};
    if (has(T::kInnerBottom)) return {T::kInnerBottom};
    // Wall vs step wall: the paper orders protrusion > bottom > wall and treats step
    // walls as lower wall layers; a fillet between the two layers is either.
    if (is(T::kInnerWall, T::kInnerStepWall)) return {T::kInnerWall, T::kInnerStepWall};
    return {};
  }
  if (outer) {
    // 4.4.5 (5): a fillet between an outer protrusion and other outer faces is protrusion.
    if (has(T::kOuterProtrusion)) return {T::kOuterProtrusion};
    // The paper types these fillets only through its outer wall/bottom rules (4.4.1,
    // angle-based), so both neighbours' types are accepted.
    return a < b ? std::vector<T>{a, b} : std::vector<T>{b, a};
  }
  return {};
}

}  // namespace

FaceRole Role(FaceType type, std::string origin, bool fillet) {
  return FaceRole{{type}, fillet, std::move(origin)};
}

FaceRole RoleSet(std::vector<FaceType> types, std::string origin, bool fillet) {
  std::sort(types.begin(), types.end());
  types.erase(std::unique(types.begin(), types.end()), types.end());
  return FaceRole{std::move(types), fillet, std::move(origin)};
}

const FaceRole* LabeledShape::RoleOf(const TopoDS_Shape& face) const {
  auto it = roles.find(face);
  return it == roles.end() ? nullptr : &it->second;
}

std::vector<TopoDS_Face> LabeledShape::Faces() const {
  const TopTools_IndexedMapOfShape m = FaceMap(shape);
  std::vector<TopoDS_Face> out;
  out.reserve(m.Extent());
  for (int i = 1; i <= m.Extent(); ++i) out.push_back(TopoDS::Face(m(i)));
  return out;
}

std::vector<TopoDS_Face> LabeledShape::FacesWith(FaceType type) const {
  std::vector<TopoDS_Face> out;
  for (const TopoDS_Face& f : Faces()) {
    const FaceRole* r = RoleOf(f);
    if (r != nullptr && std::find(r->accepted.begin(), r->accepted.end(), type) !=
                            r->accepted.end()) {
      out.push_back(f);
    }
  }
  return out;
}

absl::Status LabeledShape::Validate(std::string_view context_view) const {
  const std::string context(context_view);
  if (shape.IsNull()) return absl::InternalError(absl::StrCat(context, ": null shape"));
  int missing = 0;
  for (const TopoDS_Face& f : Faces()) {
    const FaceRole* r = RoleOf(f);
    if (r == nullptr || r->accepted.empty()) ++missing;
  }
  if (missing > 0) {
    return absl::InternalError(
        absl::StrCat(context, ": ", missing, " face(s) without a role after the operation"));
  }
  return absl::OkStatus();
}

std::vector<TopoDS_Edge> EdgesWhere(const LabeledShape& s, const EdgePredicate& pred) {
  TopTools_IndexedDataMapOfShapeListOfShape edge_faces;
  TopExp::MapShapesAndAncestors(s.shape, TopAbs_EDGE, TopAbs_FACE, edge_faces);
  std::vector<TopoDS_Edge> out;
  for (int i = 1; i <= edge_faces.Extent(); ++i) {
    const TopTools_ListOfShape& faces = edge_faces(i);
    if (faces.Extent() != 2 || faces.First().IsSame(faces.Last())) continue;  // seams
    const FaceRole* r1 = s.RoleOf(faces.First());
    const FaceRole* r2 = s.RoleOf(faces.Last());
    if (r1 == nullptr || r2 == nullptr) continue;
    if (pred(*r1, *r2) || pred(*r2, *r1)) out.push_back(TopoDS::Edge(edge_faces.FindKey(i)));
  }
  return out;
}

std::vector<TopoDS_Edge> EdgesBetween(const LabeledShape& s, FaceType a, FaceType b) {
  auto accepts = [](const FaceRole& r, FaceType t) {
    return std::find(r.accepted.begin(), r.accepted.end(), t) != r.accepted.end();
  };
  return EdgesWhere(s, [&](const FaceRole& r1, const FaceRole& r2) {
    return accepts(r1, a) && accepts(r2, b);
  });
}

absl::StatusOr<LabeledShape> LabelShape(const TopoDS_Shape& shape, const RoleOfFace& role_of) {
  FaceRoleMap roles;
  const TopTools_IndexedMapOfShape faces = FaceMap(shape);
  for (int i = 1; i <= faces.Extent(); ++i) {
    std::optional<FaceRole> r = role_of(TopoDS::Face(faces(i)));
    if (!r.has_value() || r->accepted.empty()) {
      return absl::InternalError(absl::StrCat("LabelShape: no role for face ", i));
    }
    roles.emplace(faces(i), std::move(*r));
  }
  return MakeResult(shape, std::move(roles), "LabelShape");
}

absl::StatusOr<LabeledShape> LabelAll(const TopoDS_Shape& shape, const FaceRole& role) {
  return LabelShape(shape, [&](const TopoDS_Face&) { return std::optional<FaceRole>(role); });
}

absl::StatusOr<FaceRole> BlendRoles(const FaceRole& a, const FaceRole& b) {
  std::vector<FaceType> types;
  for (FaceType ta : a.accepted) {
    for (FaceType tb : b.accepted) {
      std::vector<FaceType> t = BlendTypes(ta, tb);
      if (t.empty()) {
        return absl::InternalError(absl::StrCat("no fillet rule between ", std::string(FaceTypeName(ta)),
                                                " (", a.origin, ") and ", std::string(FaceTypeName(tb)),
                                                " (", b.origin, ")"));
      }
      types.insert(types.end(), t.begin(), t.end());
    }
  }
  return RoleSet(std::move(types), absl::StrCat("fillet between ", a.origin, " and ", b.origin),
                 /*fillet=*/true);
}

namespace {

template <typename Op>
absl::StatusOr<LabeledShape> Boolean(const LabeledShape& a, const LabeledShape& b,
                                     const std::string& name) {
  try {
    Op op(a.shape, b.shape);
    if (!op.IsDone() || op.HasErrors()) {
      std::ostringstream report;
      op.DumpErrors(report);
      return absl::InternalError(absl::StrCat(name, " failed: ", report.str()));
    }
    const TopoDS_Shape result = op.Shape();
    const TopTools_IndexedMapOfShape result_faces = FaceMap(result);
    FaceRoleMap roles;
    if (absl::Status s = CarryRoles(a, op, result_faces, name, &roles); !s.ok()) return s;
    if (absl::Status s = CarryRoles(b, op, result_faces, name, &roles); !s.ok()) return s;
    return MakeResult(result, std::move(roles), name);
  } catch (const Standard_Failure& e) {
    return absl::InternalError(absl::StrCat(name, ": ", OcctMessage(e)));
  }
}

}  // namespace

absl::StatusOr<LabeledShape> Fuse(const LabeledShape& a, const LabeledShape& b) {
  return Boolean<BRepAlgoAPI_Fuse>(a, b, "Fuse");
}

absl::StatusOr<LabeledShape> Cut(const LabeledShape& a, const LabeledShape& tool) {
  return Boolean<BRepAlgoAPI_Cut>(a, tool, "Cut");
}

LabeledShape MakeCompound(const std::vector<LabeledShape>& members) {
  LabeledShape out;
  TopoDS_Compound compound;
  BRep_Builder builder;
  builder.MakeCompound(compound);
  for (const LabeledShape& m : members) {
    builder.Add(compound, m.shape);
    for (const auto& [face, role] : m.roles) out.roles.emplace(face, role);
  }
  out.shape = compound;
  return out;
}

absl::StatusOr<LabeledShape> Common(const LabeledShape& a, const LabeledShape& b) {
  return Boolean<BRepAlgoAPI_Common>(a, b, "Common");
}

absl::StatusOr<LabeledShape> Unify(const LabeledShape& s) {
  try {
    ShapeUpgrade_UnifySameDomain unify(s.shape, /*UnifyEdges=*/true, /*UnifyFaces=*/true,
                                       /*ConcatBSplines=*/false);
    unify.Build();
    const TopoDS_Shape result = unify.Shape();
    Handle(BRepTools_History) history = unify.History();
    const TopTools_IndexedMapOfShape result_faces = FaceMap(result);
    FaceRoleMap roles;
    if (absl::Status st = CarryRoles(s, *history, result_faces, "Unify", &roles); !st.ok()) {
      return st;
    }
    return MakeResult(result, std::move(roles), "Unify");
  } catch (const Standard_Failure& e) {
    return absl::InternalError(absl::StrCat("Unify: ", OcctMessage(e)));
  }
}

absl::StatusOr<LabeledShape> FilletEdges(const LabeledShape& s,
                                         const std::vector<FilletEdge>& edges,
                                         const BlendFn& blend) {
  if (edges.empty()) return s;
  try {
    BRepFilletAPI_MakeFillet fillet(s.shape);
    for (const FilletEdge& e : edges) {
      if (!(e.radius > 0)) return absl::InvalidArgumentError("fillet radius must be > 0");
      fillet.Add(e.radius, e.edge);
    }
    fillet.Build();
    if (!fillet.IsDone()) {
      return absl::InternalError(absl::StrCat("FilletEdges: fillet of ", edges.size(),
                                              " edge(s) failed (", fillet.NbFaultyContours(),
                                              " faulty contour(s))"));
    }
    const TopoDS_Shape result = fillet.Shape();
    // MakeFillet can report success on a self-intersecting result (e.g. a fillet chain
    // running into a sharp corner); callers may retry with other edges.
    if (!BRepCheck_Analyzer(result).IsValid()) {
      return absl::InternalError(absl::StrCat("FilletEdges: fillet of ", edges.size(),
                                              " edge(s) gave an invalid solid"));
    }
    // A blend only rounds material off (a convex edge) or fills a corner in (a concave
    // one): it never reaches past the solid's bounds. MakeFillet can also report success,
    // with a solid BRepCheck passes, where some blend faces came out wrong: the foot
    // fillets where many ribs meet round a boss (curved-0, seed 38) gave faces tens of
    // millimetres long hanging under the part, which hid its whole outer bottom from
    // the recognizer's rays. The blend faces' exact bounds (their surfaces over their
    // trimmed domains) must lie within the input's bounds (BRepBndLib's quick ones, which
    // only ever enclose the exact), up to a small fraction of its size.
    {
      Bnd_Box input, blends;
      BRepBndLib::Add(s.shape, input, /*useTriangulation=*/false);
      TopTools_IndexedMapOfShape blend_faces;
      for (int ic = 1; ic <= fillet.NbContours(); ++ic) {
        for (int j = 1; j <= fillet.NbEdges(ic); ++j) {
          const TopoDS_Edge& edge = fillet.Edge(ic, j);
          for (const TopoDS_Shape& g : fillet.Generated(edge)) {
            if (g.ShapeType() == TopAbs_FACE) blend_faces.Add(g);
          }
          for (TopExp_Explorer v(edge, TopAbs_VERTEX); v.More(); v.Next()) {
            for (const TopoDS_Shape& g : fillet.Generated(v.Current())) {
              if (g.ShapeType() == TopAbs_FACE) blend_faces.Add(g);
            }
          }
        }
      }
      for (int k = 1; k <= blend_faces.Extent(); ++k) {
        BRepBndLib::AddOptimal(blend_faces(k), blends, /*useTriangulation=*/false,
                               /*useShapeTolerance=*/false);
      }
      if (!blends.IsVoid() && !input.IsVoid()) {
        double b[6], a[6];
        input.Get(b[0], b[1], b[2], b[3], b[4], b[5]);
        blends.Get(a[0], a[1], a[2], a[3], a[4], a[5]);
        const double slack = 1e-3 * std::sqrt(input.SquareExtent());
        for (int k = 0; k < 3; ++k) {
          if (a[k] < b[k] - slack || a[k + 3] > b[k + 3] + slack) {
            return absl::InternalError(absl::StrCat("FilletEdges: fillet of ", edges.size(),
                                                    " edge(s) reaches outside the solid's bounds"));
          }
        }
      }
    }
    const TopTools_IndexedMapOfShape result_faces = FaceMap(result);
    FaceRoleMap roles;
    if (absl::Status st = CarryRoles(s, fillet, result_faces, "FilletEdges", &roles);
        !st.ok()) {
      return st;
    }
    TopTools_IndexedDataMapOfShapeListOfShape edge_faces, vertex_faces;
    TopExp::MapShapesAndAncestors(s.shape, TopAbs_EDGE, TopAbs_FACE, edge_faces);
    TopExp::MapShapesAndAncestors(s.shape, TopAbs_VERTEX, TopAbs_FACE, vertex_faces);
    TopTools_IndexedMapOfShape blended_vertices;
    // Edge blends: the role comes from the two faces the edge separates. Contours hold
    // the edges added by tangent propagation too.
    for (int ic = 1; ic <= fillet.NbContours(); ++ic) {
      for (int j = 1; j <= fillet.NbEdges(ic); ++j) {
        const TopoDS_Edge& edge = fillet.Edge(ic, j);
        TopExp::MapShapes(edge, TopAbs_VERTEX, blended_vertices);
        std::vector<const FaceRole*> sides;
        for (const TopoDS_Shape& f : edge_faces.FindFromKey(edge)) {
          const FaceRole* r = s.RoleOf(f);
          if (r == nullptr) return absl::InternalError("FilletEdges: input face without role");
          sides.push_back(r);
        }
        if (sides.size() != 2) {
          return absl::InternalError(absl::StrCat("FilletEdges: filleted edge has ",
                                                  sides.size(), " faces, expected 2"));
        }
        absl::StatusOr<FaceRole> role = blend(*sides[0], *sides[1]);
        if (!role.ok()) return role.status();
        for (const TopoDS_Shape& g : fillet.Generated(edge)) {
          if (g.ShapeType() != TopAbs_FACE || !result_faces.Contains(g)) continue;
          if (absl::Status st = Assign(g, *role, "FilletEdges", &roles); !st.ok()) return st;
        }
      }
    }
    // Vertex blends (corner patches): all faces meeting at the vertex, folded by `blend`.
    for (int i = 1; i <= blended_vertices.Extent(); ++i) {
      const TopTools_ListOfShape& generated = fillet.Generated(blended_vertices(i));
      if (generated.IsEmpty()) continue;
      std::optional<FaceRole> role;
      std::vector<std::string> around;
      for (const TopoDS_Shape& f : vertex_faces.FindFromKey(blended_vertices(i))) {
        const FaceRole* r = s.RoleOf(f);
        if (r == nullptr) return absl::InternalError("FilletEdges: input face without role");
        if (std::find(around.begin(), around.end(), r->origin) == around.end()) {
          around.push_back(r->origin);
        }
        if (!role.has_value()) {
          role = *r;
          continue;
        }
        absl::StatusOr<FaceRole> folded = blend(*role, *r);
        if (!folded.ok()) return folded.status();
        role = *folded;
      }
      if (!role.has_value()) continue;
      role->fillet = true;
      role->origin = absl::StrCat("corner blend of ", absl::StrJoin(around, " / "));
      for (const TopoDS_Shape& g : generated) {
        if (g.ShapeType() != TopAbs_FACE || !result_faces.Contains(g)) continue;
        if (absl::Status st = Assign(g, *role, "FilletEdges", &roles); !st.ok()) return st;
      }
    }
    return MakeResult(result, std::move(roles), "FilletEdges");
  } catch (const Standard_Failure& e) {
    return absl::InternalError(absl::StrCat("FilletEdges: ", OcctMessage(e)));
  }
}

absl::StatusOr<LabeledShape> ChamferEdges(const LabeledShape& s,
                                          const std::vector<FilletEdge>& edges,
                                          const FaceRole& role) {
  if (edges.empty()) return s;
  try {
    BRepFilletAPI_MakeChamfer chamfer(s.shape);
    for (const FilletEdge& e : edges) {
      if (!(e.radius > 0)) return absl::InvalidArgumentError("chamfer distance must be > 0");
      chamfer.Add(e.radius, e.edge);
    }
    chamfer.Build();
    if (!chamfer.IsDone()) {
      return absl::InternalError(absl::StrCat("ChamferEdges: chamfer of ", edges.size(),
                                              " edge(s) failed"));
    }
    const TopoDS_Shape result = chamfer.Shape();
    if (!BRepCheck_Analyzer(result).IsValid()) {
      return absl::InternalError(absl::StrCat("ChamferEdges: chamfer of ", edges.size(),
                                              " edge(s) gave an invalid solid"));
    }
    const TopTools_IndexedMapOfShape result_faces = FaceMap(result);
    FaceRoleMap roles;
    if (absl::Status st = CarryRoles(s, chamfer, result_faces, "ChamferEdges", &roles);
        !st.ok()) {
      return st;
    }
    // Chamfer faces are generated from the edges (and, at corners, their vertices).
    TopTools_IndexedMapOfShape sources;
    for (int ic = 1; ic <= chamfer.NbContours(); ++ic) {
      for (int j = 1; j <= chamfer.NbEdges(ic); ++j) {
        sources.Add(chamfer.Edge(ic, j));
        TopExp::MapShapes(chamfer.Edge(ic, j), TopAbs_VERTEX, sources);
      }
    }
    for (int i = 1; i <= sources.Extent(); ++i) {
      for (const TopoDS_Shape& g : chamfer.Generated(sources(i))) {
        if (g.ShapeType() != TopAbs_FACE || !result_faces.Contains(g)) continue;
        if (absl::Status st = Assign(g, role, "ChamferEdges", &roles); !st.ok()) return st;
      }
    }
    return MakeResult(result, std::move(roles), "ChamferEdges");
  } catch (const Standard_Failure& e) {
    return absl::InternalError(absl::StrCat("ChamferEdges: ", OcctMessage(e)));
  }
}

absl::StatusOr<LabeledShape> ThickSolid(const LabeledShape& s,
                                        const std::vector<TopoDS_Face>& open_faces,
                                        double offset, const RoleMapFn& twin_role,
                                        const RoleMapFn& rim_role) {
  if (open_faces.empty()) return absl::InvalidArgumentError("ThickSolid: no open face");
  if (offset == 0) return absl::InvalidArgumentError("ThickSolid: zero thickness");
  try {
    TopTools_ListOfShape closing;
    TopTools_IndexedMapOfShape closing_map;
    for (const TopoDS_Face& f : open_faces) {
      closing.Append(f);
      closing_map.Add(f);
    }
    BRepOffsetAPI_MakeThickSolid thick;
    // Join by intersection: offset faces meet in sharp edges like the skin's, so no
    // pipe/sphere faces appear that no role was planned for.
    const double tol = 1e-4 * std::abs(offset);
    thick.MakeThickSolidByJoin(s.shape, closing, offset, tol, BRepOffset_Skin,
                               /*Intersection=*/false, /*SelfInter=*/false,
                               GeomAbs_Intersection);
    if (!thick.IsDone()) return absl::InternalError("ThickSolid: offset failed");
    const TopoDS_Shape result = thick.Shape();
    const TopTools_IndexedMapOfShape result_faces = FaceMap(result);
    FaceRoleMap roles;
    for (const TopoDS_Face& f : s.Faces()) {
      const FaceRole* role = s.RoleOf(f);
      if (role == nullptr) return absl::InternalError("ThickSolid: input face without role");
      if (closing_map.Contains(f)) {
        // MakeThickSolid reports the face closing the offset at a removed face (the rim
        // of the opening) as Modified from the removed face.
        absl::StatusOr<FaceRole> rim = rim_role(*role);
        if (!rim.ok()) return rim.status();
        for (const TopoDS_Shape& m : thick.Modified(f)) {
          if (!result_faces.Contains(m)) continue;
          if (absl::Status st = Assign(m, *rim, "ThickSolid", &roles); !st.ok()) return st;
        }
        continue;
      }
      // The skin face stays (possibly trimmed); its offset twin is Generated.
      if (result_faces.Contains(f)) {
        if (absl::Status st = Assign(f, *role, "ThickSolid", &roles); !st.ok()) return st;
      }
      absl::StatusOr<FaceRole> twin = twin_role(*role);
      if (!twin.ok()) return twin.status();
      for (const TopoDS_Shape& g : thick.Generated(f)) {
        if (g.ShapeType() != TopAbs_FACE || !result_faces.Contains(g)) continue;
        if (absl::Status st = Assign(g, *twin, "ThickSolid", &roles); !st.ok()) return st;
      }
    }
    return MakeResult(result, std::move(roles), "ThickSolid");
  } catch (const Standard_Failure& e) {
    return absl::InternalError(absl::StrCat("ThickSolid: ", OcctMessage(e)));
  }
}

absl::StatusOr<FaceRole> InnerTwinRole(const FaceRole& outer) {
  std::vector<FaceType> types;
  for (FaceType t : outer.accepted) {
    switch (t) {
      case FaceType::kOuterWall: types.push_back(FaceType::kInnerWall); break;
      case FaceType::kOuterBottom: types.push_back(FaceType::kInnerBottom); break;
      default:
        return absl::InternalError(absl::StrCat("InnerTwinRole: no inner twin for ",
                                                std::string(FaceTypeName(t)), " (", outer.origin, ")"));
    }
  }
  // A twin of a wall/bottom fillet blends inner wall and inner bottom: 4.3 gives the
  // bottom priority, so the set collapses to INNER_BOTTOM.
  if (std::find(types.begin(), types.end(), FaceType::kInnerBottom) != types.end()) {
    types = {FaceType::kInnerBottom};
  }
  return RoleSet(std::move(types), absl::StrCat("inner offset of ", outer.origin),
                 outer.fillet);
}

absl::StatusOr<FaceRole> SimpleRimRole(const FaceRole& removed) {
  return Role(FaceType::kTransition, "rim of the opening (simple transition)");
}

absl::StatusOr<LabeledShape> Draft(const LabeledShape& s, const std::vector<TopoDS_Face>& faces,
                                   const gp_Dir& direction, double angle_rad,
                                   const gp_Pln& neutral) {
  try {
    BRepOffsetAPI_DraftAngle draft(s.shape);
    for (const TopoDS_Face& f : faces) {
      draft.Add(f, direction, angle_rad, neutral);
      if (!draft.AddDone()) return absl::InternalError("Draft: face cannot be drafted");
    }
    draft.Build();
    if (!draft.IsDone()) return absl::InternalError("Draft: failed");
    const TopoDS_Shape result = draft.Shape();
    const TopTools_IndexedMapOfShape result_faces = FaceMap(result);
    FaceRoleMap roles;
    // DraftAngle's Modified() lists only some faces; ModifiedShape() maps every one.
    for (const TopoDS_Face& f : s.Faces()) {
      const TopoDS_Shape m = draft.ModifiedShape(f);
      if (!result_faces.Contains(m)) continue;
      if (absl::Status st = Assign(m, *s.RoleOf(f), "Draft", &roles); !st.ok()) return st;
    }
    return MakeResult(result, std::move(roles), "Draft");
  } catch (const Standard_Failure& e) {
    return absl::InternalError(absl::StrCat("Draft: ", OcctMessage(e)));
  }
}

absl::StatusOr<LabeledShape> Transform(const LabeledShape& s, const gp_Trsf& trsf) {
  try {
    BRepBuilderAPI_Transform transform(s.shape, trsf, /*Copy=*/true);
    if (!transform.IsDone()) return absl::InternalError("Transform: failed");
    const TopoDS_Shape result = transform.Shape();
    const TopTools_IndexedMapOfShape result_faces = FaceMap(result);
    FaceRoleMap roles;
    for (const TopoDS_Face& f : s.Faces()) {
      const TopoDS_Shape m = transform.ModifiedShape(f);
      if (!result_faces.Contains(m)) continue;
      if (absl::Status st = Assign(m, *s.RoleOf(f), "Transform", &roles); !st.ok()) return st;
    }
    return MakeResult(result, std::move(roles), "Transform");
  } catch (const Standard_Failure& e) {
    return absl::InternalError(absl::StrCat("Transform: ", OcctMessage(e)));
  }
}

// ---- Rng ---------------------------------------------------------------------------

Rng::Rng(std::string_view family, int variant, uint32_t seed) {
  // FNV-1a of the family name, so two families with the same seed differ.
  uint32_t h = 2166136261u;
  for (char c : family) {
    h ^= static_cast<uint8_t>(c);
    h *= 16777619u;
  }
  std::seed_seq seq{h, static_cast<uint32_t>(variant), seed};
  engine_.seed(seq);
}

double Rng::Uniform(double lo, double hi) {
  // 32 random bits -> [0, 1).
  const double u = static_cast<double>(engine_()) / 4294967296.0;
  return lo + (hi - lo) * u;
}

int Rng::UniformInt(int lo, int hi) {
  if (hi <= lo) return lo;
  const uint64_t span = static_cast<uint64_t>(hi - lo) + 1;
  return lo + static_cast<int>(static_cast<uint64_t>(engine_()) % span);
}

bool Rng::Chance(double p) { return Uniform(0, 1) < p; }

// ---- Finishing ---------------------------------------------------------------------

namespace {

struct FaceKey {
  GeomAbs_SurfaceType type = GeomAbs_OtherSurface;
  double area = 0;
  gp_Pnt centroid;
  Bnd_Box box;
  double size = 0;               // diagonal of `box`
  std::vector<gp_Pnt> vertices;  // STEP keeps vertex points exactly (to ~1e-12 relative)
};

FaceKey KeyOf(const TopoDS_Face& f) {
  FaceKey k;
  k.type = BRepAdaptor_Surface(f, /*R=*/false).GetType();
  GProp_GProps props;
  BRepGProp::SurfaceProperties(f, props);
  k.area = props.Mass();
  k.centroid = props.CentreOfMass();
  BRepBndLib::AddOptimal(f, k.box, /*useTriangulation=*/false, /*useShapeTolerance=*/false);
  k.size = k.box.IsVoid() ? 0 : std::sqrt(k.box.SquareExtent());
  TopTools_IndexedMapOfShape vertices;
  TopExp::MapShapes(f, TopAbs_VERTEX, vertices);
  for (int i = 1; i <= vertices.Extent(); ++i) {
    k.vertices.push_back(BRep_Tool::Pnt(TopoDS::Vertex(vertices(i))));
  }
  return k;
}

bool IsGeneralForm(GeomAbs_SurfaceType t) {
  return t == GeomAbs_SurfaceOfRevolution || t == GeomAbs_SurfaceOfExtrusion ||
         t == GeomAbs_BSplineSurface || t == GeomAbs_BezierSurface ||
         t == GeomAbs_OffsetSurface || t == GeomAbs_OtherSurface;
}

bool SameVertices(const FaceKey& a, const FaceKey& b, double tol) {
  if (a.vertices.size() != b.vertices.size()) return false;
  for (const gp_Pnt& p : a.vertices) {
    bool found = false;
    for (const gp_Pnt& q : b.vertices) found = found || p.Distance(q) <= tol;
    if (!found) return false;
  }
  return true;
}

bool BoxesClose(const Bnd_Box& a, const Bnd_Box& b, double tol) {
  if (a.IsVoid() || b.IsVoid()) return a.IsVoid() == b.IsVoid();
  double a0, a1, a2, a3, a4, a5, b0, b1, b2, b3, b4, b5;
  a.Get(a0, a1, a2, a3, a4, a5);
  b.Get(b0, b1, b2, b3, b4, b5);
  return std::abs(a0 - b0) <= tol && std::abs(a1 - b1) <= tol && std::abs(a2 - b2) <= tol &&
         std::abs(a3 - b3) <= tol && std::abs(a4 - b4) <= tol && std::abs(a5 - b5) <= tol;
}

double Diagonal(const TopoDS_Shape& s) {
  Bnd_Box box;
  BRepBndLib::Add(s, box);
  if (box.IsVoid()) return 0;
  return std::sqrt(box.SquareExtent());
}

absl::Status CheckSolid(const TopoDS_Shape& shape) {
  if (!BRepCheck_Analyzer(shape).IsValid()) {
    return absl::InternalError("generated solid is not valid (BRepCheck_Analyzer)");
  }
  TopTools_IndexedMapOfShape solids, shells;
  TopExp::MapShapes(shape, TopAbs_SOLID, solids);
  TopExp::MapShapes(shape, TopAbs_SHELL, shells);
  if (solids.Extent() != 1) {
    return absl::InternalError(absl::StrCat("generated shape has ", solids.Extent(),
                                            " solids, expected 1"));
  }
  if (shells.Extent() != 1) {
    return absl::InternalError(absl::StrCat("generated solid has ", shells.Extent(),
                                            " shells, expected 1 (a void inside?)"));
  }
  ShapeAnalysis_FreeBounds free_bounds(shape);
  TopTools_IndexedMapOfShape open_wires;
  TopExp::MapShapes(free_bounds.GetOpenWires(), TopAbs_EDGE, open_wires);
  TopTools_IndexedMapOfShape closed_wires;
  TopExp::MapShapes(free_bounds.GetClosedWires(), TopAbs_EDGE, closed_wires);
  if (!open_wires.IsEmpty() || !closed_wires.IsEmpty()) {
    return absl::InternalError("generated solid is not closed (free edges)");
  }
  return absl::OkStatus();
}

}  // namespace

std::vector<GroupLabel> ProtrusionGroups(const TopoDS_Shape& shape,
                                         const std::vector<FaceLabel>& faces) {
  const TopTools_IndexedMapOfShape face_map = FaceMap(shape);
  TopTools_IndexedDataMapOfShapeListOfShape edge_faces;
  TopExp::MapShapesAndAncestors(shape, TopAbs_EDGE, TopAbs_FACE, edge_faces);
  auto protrusion_side = [&](int i) -> std::optional<Side> {
    if (i < 0 || i >= static_cast<int>(faces.size())) return std::nullopt;
    const std::vector<FaceType>& a = faces[i].accepted;
    if (a.size() != 1) return std::nullopt;
    if (a[0] == FaceType::kInnerProtrusion) return Side::kInner;
    if (a[0] == FaceType::kOuterProtrusion) return Side::kOuter;
    return std::nullopt;
  };
  std::vector<int> component(face_map.Extent(), -1);
  std::vector<GroupLabel> groups;
  for (int seed = 0; seed < face_map.Extent(); ++seed) {
    const std::optional<Side> side = protrusion_side(seed);
    if (!side.has_value() || component[seed] >= 0) continue;
    GroupLabel group;
    group.side = *side;
    std::vector<int> stack = {seed};
    component[seed] = static_cast<int>(groups.size());
    while (!stack.empty()) {
      const int f = stack.back();
      stack.pop_back();
      group.faces.push_back(f);
      for (TopExp_Explorer ex(face_map(f + 1), TopAbs_EDGE); ex.More(); ex.Next()) {
        const int ei = edge_faces.FindIndex(ex.Current());
        if (ei == 0) continue;
        for (const TopoDS_Shape& n : edge_faces(ei)) {
          const int ni = face_map.FindIndex(n) - 1;
          if (ni < 0 || component[ni] >= 0 || protrusion_side(ni) != side) continue;
          component[ni] = component[seed];
          stack.push_back(ni);
        }
      }
    }
    std::sort(group.faces.begin(), group.faces.end());
    groups.push_back(std::move(group));
  }
  return groups;
}

absl::StatusOr<LabeledPart> FinishPart(std::string_view family, int variant, uint32_t seed,
                                       const LabeledShape& s, const PartTypes& types) {
  const std::string name = absl::StrCat(std::string(family), "-", variant);
  auto fail = [&](const absl::Status& st) {
    return absl::Status(st.code(), absl::StrCat(name, ": ", st.message()));
  };
  if (absl::Status st = s.Validate("FinishPart"); !st.ok()) return fail(st);
  LabeledPart out;
  out.name = name;
  out.family = std::string(family);
  out.seed = seed;
  out.transition = types.transition;
  out.outer_bottom = types.outer_bottom;
  out.outer_wall = types.outer_wall;
  try {
    if (absl::Status st = CheckSolid(s.shape); !st.ok()) return fail(st);
    absl::StatusOr<std::string> step = WriteStep(s.shape);
    if (!step.ok()) return fail(step.status());
    out.step = *std::move(step);
    absl::StatusOr<LoadedStep> loaded = LoadStep(out.step);
    if (!loaded.ok()) return fail(loaded.status());
    if (loaded->parts.size() != 1) {
      return fail(absl::InternalError(
          absl::StrCat("STEP read back gave ", loaded->parts.size(), " solids, expected 1")));
    }
    out.part = std::move(loaded->parts[0]);

    const std::vector<TopoDS_Face> mine = s.Faces();
    const TopTools_IndexedMapOfShape theirs = FaceMap(out.part.shape);
    if (theirs.Extent() != static_cast<int>(mine.size())) {
      return fail(absl::InternalError(absl::StrCat("STEP round trip changed the face count: ",
                                                   mine.size(), " -> ", theirs.Extent())));
    }
    // STEP stores coordinates with ~1e-7 relative precision (and OCCT re-approximates
    // nothing for analytic and B-spline faces), so 1e-5 of the part size is generous yet
    // far below any feature size.
    const double diag = Diagonal(s.shape);
    const double pos_tol = 1e-5 * diag;
    const double area_tol_rel = 1e-5;
    std::vector<FaceKey> my_keys;
    my_keys.reserve(mine.size());
    for (const TopoDS_Face& f : mine) my_keys.push_back(KeyOf(f));
    std::vector<bool> used(mine.size(), false);
    out.faces.resize(theirs.Extent());
    for (int i = 1; i <= theirs.Extent(); ++i) {
      const FaceKey k = KeyOf(TopoDS::Face(theirs(i)));
      // Strict: every property equal to STEP precision. Loose: same vertices, area and
      // centroid within a few percent of the face -- for offset and B-spline faces, whose
      // area and centroid OCCT integrates numerically and which drift by up to ~2% on
      // read-back. A loose match must be unique among the unmatched faces.
      // Last resort (`by_vertices`): same surface type and exactly the same vertices,
      // unique among the unmatched faces; OCCT's surface integration is occasionally off
      // on one side of the round trip (seen on fillets of transformed features).
      auto find_by_vertices = [&]() {
        std::vector<int> found;
        for (size_t j = 0; j < mine.size(); ++j) {
          if (!used[j] && my_keys[j].type == k.type && !k.vertices.empty() &&
              SameVertices(my_keys[j], k, pos_tol)) {
            found.push_back(static_cast<int>(j));
          }
        }
        return found;
      };
      auto find_candidates = [&](bool strict) {
        std::vector<int> found;
        for (size_t j = 0; j < mine.size(); ++j) {
          const FaceKey& m = my_keys[j];
          if (used[j] || !SameVertices(m, k, pos_tol)) continue;
          // STEP may re-encode a surface (e.g. a torus whose minor radius exceeds its
          // major one comes back as a surface of revolution): a strict match needs the
          // same type unless one side is such a general form.
          if (m.type != k.type && !(strict && (IsGeneralForm(m.type) || IsGeneralForm(k.type)))) {
            continue;
          }
          const double area_tol = strict ? area_tol_rel : 0.05;
          const double centroid_tol = strict ? pos_tol : pos_tol + 0.05 * m.size;
          if (std::abs(m.area - k.area) > area_tol * std::max(m.area, k.area) + pos_tol * pos_tol) {
            continue;
          }
          if (m.centroid.Distance(k.centroid) > centroid_tol) continue;
          if (strict && !BoxesClose(m.box, k.box, 10 * pos_tol)) continue;
          found.push_back(static_cast<int>(j));
        }
        return found;
      };
      std::vector<int> candidates = find_candidates(/*strict=*/true);
      if (candidates.empty()) {
        candidates = find_candidates(/*strict=*/false);
        if (candidates.empty()) candidates = find_by_vertices();
        if (candidates.size() > 1) {
          return fail(absl::InternalError(absl::StrCat(
              "read-back face ", i - 1, " matches ", candidates.size(),
              " generated faces only loosely; the mapping would be a guess")));
        }
      }
      if (candidates.empty()) {
        // Name the nearest generated face, to tell a tolerance problem from a real one.
        int nearest = -1;
        for (size_t j = 0; j < mine.size(); ++j) {
          if (nearest < 0 || my_keys[j].centroid.Distance(k.centroid) <
                                 my_keys[nearest].centroid.Distance(k.centroid)) {
            nearest = static_cast<int>(j);
          }
        }
        const FaceKey& n = my_keys[nearest];
        return fail(absl::InternalError(absl::StrCat(
            "read-back face ", i - 1, " (surface type ", static_cast<int>(k.type), ", centroid ",
            k.centroid.X(), ",", k.centroid.Y(), ",", k.centroid.Z(), ", area ", k.area,
            ") matches no generated face; nearest: ", s.RoleOf(mine[nearest])->origin,
            " (type ", static_cast<int>(n.type), ", used ", static_cast<int>(used[nearest]),
            ", centroid off by ", n.centroid.Distance(k.centroid), ", area ", n.area,
            ", tolerance ", pos_tol, ")")));
      }
      // Several candidates only for congruent coincident faces; harmless iff they carry
      // the same label, otherwise the mapping would be a guess.
      const FaceRole* first = s.RoleOf(mine[candidates[0]]);
      for (int c : candidates) {
        const FaceRole* r = s.RoleOf(mine[c]);
        if (r->accepted != first->accepted) {
          return fail(absl::InternalError(absl::StrCat(
              "read-back face ", i - 1, " matches ", candidates.size(),
              " generated faces with different labels (", first->origin, " / ", r->origin,
              ")")));
        }
      }
      used[candidates[0]] = true;
      out.faces[i - 1] = FaceLabel{first->accepted, first->fillet, first->origin};
    }
  } catch (const Standard_Failure& e) {
    return fail(absl::InternalError(absl::StrCat("FinishPart: ", OcctMessage(e))));
  }
  out.protrusion_groups = ProtrusionGroups(out.part.shape, out.faces);
  return out;
}

}  // namespace shellseg::gen
