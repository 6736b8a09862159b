#include "core/model.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <numeric>
#include <optional>

#include <BRepAdaptor_Curve.hxx>
#include <BRepAdaptor_Surface.hxx>
#include <BRepBndLib.hxx>
#include <BRepGProp.hxx>
#include <BRepMesh_IncrementalMesh.hxx>
#include <BRep_Tool.hxx>
#include <Bnd_Box.hxx>
#include <BndLib_Add3dCurve.hxx>
#include <Poly_Polygon3D.hxx>
#include <TColgp_Array1OfPnt.hxx>
#include <GProp_GProps.hxx>
#include <Geom2d_Curve.hxx>
#include <Poly_Triangulation.hxx>
#include <Standard_Failure.hxx>
#include <TopAbs.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Iterator.hxx>
#include <TopoDS_Vertex.hxx>
#include <TopoDS_Wire.hxx>
#include <gp_Cone.hxx>
#include <gp_Cylinder.hxx>
#include <gp_Sphere.hxx>
#include <gp_Torus.hxx>

#include "absl/strings/str_cat.h"
#include "absl/types/span.h"
#include "core/edge_geometry.h"
#include "core/face_bounds.h"
#include "core/face_sampling.h"
#include "core/face_wires.h"
#include "core/occt_vec.h"
#include "core/surface_fit.h"

namespace shellseg {
namespace {

double MsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
      .count();
}

}  // namespace

// Builds a Model in phases; a friend of Model so the result stays immutable to users.
class ModelBuilder {
 public:
  ModelBuilder(const TopoDS_Shape& shape, const Params& params)
      : params_(params), model_(new Model()) {
    model_->shape_ = shape;
  }

  absl::StatusOr<std::unique_ptr<Model>> Run() {
    auto t0 = std::chrono::steady_clock::now();
    MapSubShapes(model_->shape_);
    if (face_map_.IsEmpty()) return absl::InvalidArgumentError("solid has no faces");
    // The one place where OCCT's 1-based maps become 0-based indices.
    for (int i = 1; i <= face_map_.Extent(); ++i) {
      model_->occ_faces_.push_back(TopoDS::Face(face_map_(i)));
    }
    for (int i = 1; i <= edge_map_.Extent(); ++i) {
      model_->occ_edges_.push_back(TopoDS::Edge(edge_map_(i)));
    }
    model_->faces_.resize(face_map_.Extent());
    // The topology first: the exact box bounds a plane by the edges it lists.
    BuildVertices();
    BuildFaceTopology();
    Bnd_Box bb;
    AddExactBox(&bb);
    if (bb.IsVoid()) return absl::InvalidArgumentError("solid has an empty bounding box");
    double x0, y0, z0, x1, y1, z1;
    bb.Get(x0, y0, z0, x1, y1, z1);
    model_->box_.Add(Vec3{x0, y0, z0});
    model_->box_.Add(Vec3{x1, y1, z1});
    diag_ = std::max(model_->box_.Diagonal(), 1e-9);
    model_->topology_ms = MsSince(t0);
    t0 = std::chrono::steady_clock::now();
    BuildEdges();
    model_->edges_ms = MsSince(t0);

    t0 = std::chrono::steady_clock::now();
    BRepMesh_IncrementalMesh mesher(model_->shape_, params_.linear_deflection_rel * diag_,
                                    /*isRelative=*/false,
                                    params_.angular_deflection_deg * M_PI / 180.0,
                                    /*isInParallel=*/false);
    (void)mesher;
    model_->mesh_ms = MsSince(t0);

    t0 = std::chrono::steady_clock::now();
    BuildFaceGeometryAndMesh();
    model_->face_geometry_ms = MsSince(t0);
    return std::move(model_);
  }

 private:
  // The face, edge and vertex maps in one depth-first walk, in exactly the order of
  // TopExp::MapShapes(shape, FACE / EDGE / VERTEX) (TopExp_Explorer is this pre-order
  // walk with composed orientations and locations, filtered by type), which walks the
  // shape three times. An edge met again (its second face) adds no new vertex, so it is
  // not descended into; the maps keep the first occurrence of each shape either way.
  // The same walk keeps the edges outside faces and the vertices outside edges that the
  // exact box adds (TopExp_Explorer(shape, EDGE, FACE) and (shape, VERTEX, EDGE) find
  // them, in another order, which a box does not depend on).
  void MapSubShapes(const TopoDS_Shape& shape, bool in_face = false, bool in_edge = false) {
    switch (shape.ShapeType()) {
      case TopAbs_FACE:
        face_map_.Add(shape);
        in_face = true;
        break;
      case TopAbs_EDGE: {
        if (!in_face) loose_edges_.push_back(TopoDS::Edge(shape));
        const int before = edge_map_.Extent();
        if (edge_map_.Add(shape) <= before) return;
        in_edge = true;
        break;
      }
      case TopAbs_VERTEX:
        if (!in_edge) loose_vertices_.push_back(TopoDS::Vertex(shape));
        vertex_map_.Add(shape);
        return;
      default:
        break;
    }
    for (TopoDS_Iterator it(shape); it.More(); it.Next()) {
      MapSubShapes(it.Value(), in_face, in_edge);
    }
  }

  // BRepBndLib::Add(shape, box, /*useTriangulation=*/false), the same OCCT calls on the
  // same faces, edges and vertices (a box only grows, so visiting a face shared by two
  // shells once gives the same box), keeping each curved face's UV bounds: the
  // restricted adaptor it builds bounds every pcurve of the face, which fillet
  // recognition needed again. A plane is bounded by its edges' curves, and an edge
  // between two planes (or used twice by one) is added once: adding the same curve box
  // again leaves a box as it is (the union of the extents, the largest gap).
  void AddExactBox(Bnd_Box* box) {
    BRepAdaptor_Surface surface;
    BRepAdaptor_Curve curve;
    std::vector<int> hull_faces;  // B-spline faces, bounded after everything else
    // Cylinders and cones with UV bounds from their pcurves, bounded last (after the
    // B-splines) for the same reason: most lie inside the rest, which a box around their
    // bounding circles shows without BndLib's arcs.
    std::vector<int> analytic_faces;
    std::vector<char> edge_in_box(model_->occ_edges_.size(), 0);
    for (int fi = 0; fi < static_cast<int>(model_->occ_faces_.size()); ++fi) {
      const TopoDS_Face& face = model_->occ_faces_[fi];
      TopLoc_Location triangulation_location, surface_location;
      const Handle(Poly_Triangulation)& triangulation =
          BRep_Tool::Triangulation(face, triangulation_location);
      const Handle(Geom_Surface)& geometry = BRep_Tool::Surface(face, surface_location);
      if (geometry.IsNull()) {
        if (!triangulation.IsNull() && triangulation->MinMax(*box, triangulation_location)) {
          box->Enlarge(triangulation->Deflection() + BRep_Tool::Tolerance(face));
        }
        continue;
      }
      surface.Initialize(face, /*Restriction=*/false);
      // A plane's edges: those its wires list (the explorer's, see FaceEdges, for a face
      // of wires of edges; the explorer's own otherwise); curved faces need none.
      const bool plane = surface.GetType() == GeomAbs_Plane;
      const bool listed = wires_of_edges_[fi] != 0;
      face_edges_.clear();
      if (plane && !listed) FaceEdges(face, &face_edges_);
      const bool no_edges = listed ? model_->faces_[fi].edges.empty() : face_edges_.empty();
      if (!plane || no_edges) {
        // BRepAdaptor_Surface(face, true): the surface loaded with the face's UV bounds.
        double u0, u1, v0, v1;
        const bool from_pcurves = FaceUVBounds(face, &u0, &u1, &v0, &v1, &face_edges_);
        if (from_pcurves) {
          surface.ChangeSurface().Load(geometry, u0, u1, v0, v1);
        } else {
          surface.Initialize(face);
        }
        FaceInfo& info = model_->faces_[fi];
        info.has_uv_bounds = true;
        info.u_min = surface.FirstUParameter();
        info.u_max = surface.LastUParameter();
        info.v_min = surface.FirstVParameter();
        info.v_max = surface.LastVParameter();
        if (surface.GetType() == GeomAbs_BSplineSurface) {
          hull_faces.push_back(fi);  // bounded last, when it most likely adds nothing
        } else if (from_pcurves && (surface.GetType() == GeomAbs_Cylinder ||
                                    surface.GetType() == GeomAbs_Cone)) {
          analytic_faces.push_back(fi);
        } else {
          AddSurfaceToBox(surface, BRep_Tool::Tolerance(face), box);
        }
        continue;
      }
      // A plane is bounded by its edges' 3D curves (the map's edge is the face's: the
      // same TShape and location; the orientation does not move the 3D curve).
      const auto add_edge = [&](const TopoDS_Edge& edge) {
        if (!BRep_Tool::IsGeometric(edge)) return;
        curve.Initialize(edge);
        BndLib_Add3dCurve::Add(curve, BRep_Tool::Tolerance(edge), *box);
      };
      if (listed) {
        for (int e : model_->faces_[fi].edges) {
          if (edge_in_box[e]) continue;
          edge_in_box[e] = 1;
          add_edge(model_->occ_edges_[e]);
        }
      } else {
        for (const TopoDS_Edge& edge : face_edges_) add_edge(edge);
      }
      box->Enlarge(BRep_Tool::Tolerance(face));
    }
    // Edges outside faces and vertices outside edges (none in a solid read from STEP).
    for (const TopoDS_Edge& edge : loose_edges_) {
      TopLoc_Location location;
      const Handle(Poly_Polygon3D) polygon = BRep_Tool::Polygon3D(edge, location);
      if (!polygon.IsNull() && polygon->NbNodes() > 0) {
        const TColgp_Array1OfPnt& nodes = polygon->Nodes();
        for (int i = nodes.Lower(); i <= nodes.Upper(); ++i) {
          box->Add(location.IsIdentity() ? nodes(i) : nodes(i).Transformed(location.Transformation()));
        }
        box->Enlarge(polygon->Deflection() + BRep_Tool::Tolerance(edge));
      } else if (BRep_Tool::IsGeometric(edge)) {
        curve.Initialize(edge);
        BndLib_Add3dCurve::Add(curve, BRep_Tool::Tolerance(edge), *box);
      }
    }
    for (const TopoDS_Vertex& vertex : loose_vertices_) {
      box->Add(BRep_Tool::Pnt(vertex));
      box->Enlarge(BRep_Tool::Tolerance(vertex));
    }
    // The B-spline faces last (a box is the same in any order): most lie inside the box
    // of the rest, and their poles show it without BndLib's copy of the surface or its
    // grid of surface points.
    // Each face of `faces` is added unless `within` shows from its surface that BndLib would
    // leave the box as it is.
    const auto add_unless_within = [&](const std::vector<int>& faces, auto within) {
      for (int fi : faces) {
        const TopoDS_Face& face = model_->occ_faces_[fi];
        const FaceInfo& info = model_->faces_[fi];
        TopLoc_Location surface_location;
        const Handle(Geom_Surface)& geometry = BRep_Tool::Surface(face, surface_location);
        surface.Initialize(face, /*Restriction=*/false);
        surface.ChangeSurface().Load(geometry, info.u_min, info.u_max, info.v_min, info.v_max);
        const double tol = BRep_Tool::Tolerance(face);
        if (within(surface, tol, *box)) continue;
        AddSurfaceToBox(surface, tol, box);
      }
    };
    add_unless_within(hull_faces, BSplineHullWithinBox);
    add_unless_within(analytic_faces, AnalyticWithinBox);
  }

  void BuildVertices() {
    const int nv = vertex_map_.Extent();
    model_->vertex_faces_.assign(nv, {});
    model_->vertex_points_.resize(nv);
    for (int i = 1; i <= nv; ++i) {
      model_->vertex_points_[i - 1] = ToVec(BRep_Tool::Pnt(TopoDS::Vertex(vertex_map_(i))));
    }
  }

  void BuildFaceTopology() {
    const int nf = face_map_.Extent();
    adaptors_.resize(nf);
    wires_of_edges_.assign(nf, 1);
    // The vertices of each edge (in TopoDS_Iterator order, at most two), looked up in
    // the vertex map once per edge rather than once per use: -1 not looked up yet.
    const int ne = edge_map_.Extent();
    std::vector<std::array<int, 2>> edge_vertices(ne, {-1, -1});
    std::vector<int> edge_vertex_count(ne, -1);
    edge_ends_.assign(ne, {-1, -1});
    edge_ends_known_.assign(ne, 0);
    // Orientation of each edge as face0 (its lowest-index face) uses it, composed with
    // the face's own orientation (what TopExp_Explorer returns): its first use in that
    // face's wires, which is its first use met at all (faces in index order; an edge
    // in a face's wires is in that face's edge list, so face0 is the first face met).
    orientation_in_face0_.assign(ne, TopAbs_FORWARD);
    std::vector<char> orientation_known(ne, 0);
    // Lists without repeats, kept in order of first occurrence: an entry is new when
    // its stamp is not the current list's (one compare instead of a scan of the list;
    // the lists are built in scratch and copied out once, at their size).
    std::vector<int> edge_stamp(ne, -1), loop_stamp(ne, -1);
    std::vector<int> vertex_stamp(model_->vertex_faces_.size(), -1);
    std::vector<int> vertex_uses, face_edges, face_vertices;
    std::vector<int> loop;  // one wire's edges, scratch reused by every wire
    int wire_count = 0;
    for (int fi = 0; fi < nf; ++fi) {
      const TopoDS_Face& face = model_->occ_faces_[fi];
      FaceInfo& info = model_->faces_[fi];
      const TopoDS_Wire outer = OuterWireOf(face);
      // The face's vertices in the order TopExp_Explorer(face, TopAbs_VERTEX) finds
      // them (depth first: wires, their edges, the edges' vertices), gathered from the
      // walk below when the face holds wires of edges of at most two vertices only
      // (`plain`); the explorer, with its stack of composed locations, is asked
      // otherwise. A vertex's index depends on its TShape and composed location, which
      // are those of the edge (the map's key) and not of its orientation in the use.
      bool plain = true;
      vertex_uses.clear();
      face_edges.clear();
      face_vertices.clear();
      for (TopoDS_Iterator wit(face); wit.More(); wit.Next()) {
        if (wit.Value().ShapeType() != TopAbs_WIRE) {
          plain = false;
          wires_of_edges_[fi] = 0;
          continue;
        }
        loop.clear();
        const int wire = wire_count++;
        // Iterating the wire with the composed orientation gives each edge's use in
        // the face (TopoDS_Iterator composes by default).
        for (TopoDS_Iterator eit(wit.Value()); eit.More(); eit.Next()) {
          if (eit.Value().ShapeType() != TopAbs_EDGE) {
            plain = false;
            wires_of_edges_[fi] = 0;
            continue;
          }
          const int e = edge_map_.FindIndex(eit.Value()) - 1;
          if (e < 0) {
            plain = false;
            wires_of_edges_[fi] = 0;
            continue;
          }
          if (plain && edge_vertex_count[e] < 0) {
            int count = 0;
            for (TopoDS_Iterator vit(eit.Value()); vit.More(); vit.Next()) {
              if (count == 2 || vit.Value().ShapeType() != TopAbs_VERTEX) {
                count = 3;
                break;
              }
              const int v = vertex_map_.FindIndex(vit.Value()) - 1;
              edge_vertices[e][count++] = v;
              // TopExp::Vertices' first and last vertex (BuildEdges): the ones stored
              // FORWARD and REVERSED in the edge, the last of each found winning; the
              // use's orientation is composed into the iterated one, so undone here.
              TopAbs_Orientation stored = vit.Value().Orientation();
              if (eit.Value().Orientation() == TopAbs_REVERSED) stored = TopAbs::Reverse(stored);
              if (stored == TopAbs_FORWARD) edge_ends_[e][0] = v;
              if (stored == TopAbs_REVERSED) edge_ends_[e][1] = v;
            }
            edge_vertex_count[e] = count;
            edge_ends_known_[e] = count <= 2;
          }
          if (plain && edge_vertex_count[e] > 2) plain = false;
          if (plain) {
            for (int k = 0; k < edge_vertex_count[e]; ++k) vertex_uses.push_back(edge_vertices[e][k]);
          }
          if (!orientation_known[e]) {
            orientation_in_face0_[e] = eit.Value().Orientation();
            orientation_known[e] = 1;
          }
          if (loop_stamp[e] != wire) {
            loop_stamp[e] = wire;
            loop.push_back(e);
          }
        }
        if (wit.Value().IsSame(outer)) {
          info.outer_loop = loop;
        } else {
          info.inner_loops.push_back(loop);
        }
        for (int e : loop) {
          if (edge_stamp[e] != fi) {
            edge_stamp[e] = fi;
            face_edges.push_back(e);
          }
        }
      }
      info.edges = face_edges;
      const auto add_vertex = [&](int v) {
        if (v >= 0 && vertex_stamp[v] != fi) {
          vertex_stamp[v] = fi;
          face_vertices.push_back(v);
        }
      };
      if (plain) {
        for (int v : vertex_uses) add_vertex(v);
      } else {
        for (TopExp_Explorer ex(face, TopAbs_VERTEX); ex.More(); ex.Next()) {
          add_vertex(vertex_map_.FindIndex(ex.Current()) - 1);
        }
      }
      info.vertices = face_vertices;
    }
    // Each vertex's faces in face order, every list allocated once at its size.
    std::vector<int> vertex_face_count(model_->vertex_faces_.size(), 0);
    for (const FaceInfo& info : model_->faces_) {
      for (int v : info.vertices) ++vertex_face_count[v];
    }
    for (size_t v = 0; v < vertex_face_count.size(); ++v) {
      model_->vertex_faces_[v].reserve(vertex_face_count[v]);
    }
    for (int fi = 0; fi < nf; ++fi) {
      for (int v : model_->faces_[fi].vertices) model_->vertex_faces_[v].push_back(fi);
    }
  }

  // One surface adaptor per face, shared by all its edges (building one is costly for
  // B-spline surfaces).
  const BRepAdaptor_Surface& SurfaceOf(int f) {
    if (!adaptors_[f]) adaptors_[f] = std::make_unique<BRepAdaptor_Surface>(model_->occ_faces_[f], false);
    return *adaptors_[f];
  }

  void BuildEdges() {
    const int ne = edge_map_.Extent();
    model_->edges_.resize(ne);
    // The first two faces of each edge in face order and how many there are: all that
    // is read of an edge's faces (a list per edge was ~1e6 instructions of allocation).
    std::vector<std::array<int, 2>> edge_faces(ne, {-1, -1});
    std::vector<int> edge_face_count(ne, 0);
    for (int fi = 0; fi < static_cast<int>(model_->faces_.size()); ++fi) {
      for (int e : model_->faces_[fi].edges) {
        if (edge_face_count[e] < 2) edge_faces[e][edge_face_count[e]] = fi;
        ++edge_face_count[e];
      }
    }
    for (int ei = 0; ei < ne; ++ei) {
      const TopoDS_Edge& edge = model_->occ_edges_[ei];
      EdgeInfo& info = model_->edges_[ei];
      if (edge_ends_known_[ei]) {
        info.vertex0 = edge_ends_[ei][0];
        info.vertex1 = edge_ends_[ei][1];
      } else {
        TopoDS_Vertex v0, v1;
        TopExp::Vertices(edge, v0, v1);
        if (!v0.IsNull()) info.vertex0 = vertex_map_.FindIndex(v0) - 1;
        if (!v1.IsNull()) info.vertex1 = vertex_map_.FindIndex(v1) - 1;
      }
      info.is_degenerate = BRep_Tool::Degenerated(edge);
      const std::array<int, 2>& fs = edge_faces[ei];
      const int face_count = edge_face_count[ei];
      if (face_count >= 1) info.face0 = fs[0];
      if (face_count >= 2) info.face1 = fs[1];
      if (face_count == 1 && BRep_Tool::IsClosed(edge, model_->occ_faces_[fs[0]])) {
        info.face1 = fs[0];
      }
      info.is_seam = info.face0 >= 0 && info.face0 == info.face1;
      if (info.is_degenerate) continue;
      try {
        BRepAdaptor_Curve curve(edge);
        gp_Pnt midpoint;
        info.length = CurveLength(curve, &midpoint);
        info.midpoint = ToVec(midpoint);
        if (info.face0 >= 0 && info.face1 >= 0 && !info.is_seam) MeasureDihedral(ei, curve);
      } catch (const Standard_Failure&) {
        // Leave the edge as G0/smooth with zero length; the recognizer treats it as
        // a plain adjacency. Such edges are rare (broken pcurves) and are counted.
        ++bad_edges_;
      }
    }
    // Adjacency from the edge table (seams and free edges excluded), each face's list
    // reserved once (its growth was ~0.5e6 instructions on a 1000-face part).
    std::vector<int> adjacent_count(model_->faces_.size(), 0);
    for (const EdgeInfo& e : model_->edges_) {
      if (e.face0 < 0 || e.face1 < 0 || e.face0 == e.face1) continue;
      ++adjacent_count[e.face0];
      ++adjacent_count[e.face1];
    }
    for (size_t f = 0; f < model_->faces_.size(); ++f) {
      model_->faces_[f].adjacent.reserve(adjacent_count[f]);
    }
    for (const EdgeInfo& e : model_->edges_) {
      if (e.face0 < 0 || e.face1 < 0 || e.face0 == e.face1) continue;
      model_->faces_[e.face0].adjacent.push_back(e.face1);
      model_->faces_[e.face1].adjacent.push_back(e.face0);
    }
    for (FaceInfo& f : model_->faces_) {
      std::sort(f.adjacent.begin(), f.adjacent.end());
      f.adjacent.erase(std::unique(f.adjacent.begin(), f.adjacent.end()), f.adjacent.end());
    }
  }

  // Convexity and continuity measured geometrically at several points (the flags in
  // files are often missing): at each point, n0 x t0 points into face0, and the edge
  // is convex where face1's outward normal points away from face0 (n1 . (n0 x t0) < 0).
  void MeasureDihedral(int ei, const BRepAdaptor_Curve& curve) {
    EdgeInfo& info = model_->edges_[ei];
    const TopoDS_Edge& edge = model_->occ_edges_[ei];
    const TopoDS_Face& f0 = model_->occ_faces_[info.face0];
    const TopoDS_Face& f1 = model_->occ_faces_[info.face1];
    const BRepAdaptor_Surface& s0 = SurfaceOf(info.face0);
    const BRepAdaptor_Surface& s1 = SurfaceOf(info.face1);
    const bool rev0 = f0.Orientation() == TopAbs_REVERSED;
    const bool rev1 = f1.Orientation() == TopAbs_REVERSED;
    // A plane's normal is the same at every point (its D1 is the plane's axes wherever
    // it is evaluated), so a planar side needs no pcurve: BRep_Tool::CurveOnSurface
    // projects the 3D curve onto the plane anew on every call when the file stores no
    // pcurve there, which was a third of this phase.
    double a0 = 0, b0 = 0, a1 = 0, b1 = 0;
    Handle(Geom2d_Curve) pc0, pc1;
    const bool plane0 = s0.GetType() == GeomAbs_Plane, plane1 = s1.GetType() == GeomAbs_Plane;
    if (!plane0) pc0 = BRep_Tool::CurveOnSurface(edge, f0, a0, b0);
    if (!plane1) pc1 = BRep_Tool::CurveOnSurface(edge, f1, a1, b1);
    if ((!plane0 && pc0.IsNull()) || (!plane1 && pc1.IsNull())) return;
    Vec3 plane_normal0, plane_normal1;
    bool plane_ok0 = false, plane_ok1 = false;
    if (plane0) {
      gp_Pnt unused;
      plane_ok0 = OutwardNormal(s0, rev0, 0, 0, &unused, &plane_normal0);
    }
    if (plane1) {
      gp_Pnt unused;
      plane_ok1 = OutwardNormal(s1, rev1, 0, 0, &unused, &plane_normal1);
    }
    const bool edge_rev0 = orientation_in_face0_[ei] == TopAbs_REVERSED;
    // Where both faces meet the edge at the same angle all along it, every sample below
    // would measure the same angle and vote the same way: one (the middle one, also
    // the middle of five) stands for all (the angle, the winning side and hence the
    // verdicts are the same).
    const bool uniform =
        ConstantAngleAlong(curve, s0, diag_) && ConstantAngleAlong(curve, s1, diag_);
    const int n = uniform ? 1 : std::max(1, params_.edge_samples);
    const double first = curve.FirstParameter(), last = curve.LastParameter();
    // Sample k at t = first + (last - first) (k + 0.5) / n.
    using Sample = DihedralSample;
    samples_.assign(n, Sample{});
    auto measure = [&](int k) {
      Sample& out = samples_[k];
      const double t = first + (last - first) * (k + 0.5) / n;
      gp_Pnt p;
      gp_Vec tangent;
      curve.D1(t, p, tangent);
      if (tangent.Magnitude() < 1e-12) return;
      // The pcurves share the 3D curve's parameter (SameParameter edges).
      Vec3 n0 = plane_normal0, n1 = plane_normal1;
      if (plane0) {
        if (!plane_ok0) return;
      } else {
        const gp_Pnt2d uv0 = pc0->Value(a0 + (b0 - a0) * (t - first) / (last - first));
        gp_Pnt q0;
        if (!OutwardNormal(s0, rev0, uv0.X(), uv0.Y(), &q0, &n0)) return;
      }
      if (plane1) {
        if (!plane_ok1) return;
      } else {
        const gp_Pnt2d uv1 = pc1->Value(a1 + (b1 - a1) * (t - first) / (last - first));
        gp_Pnt q1;
        if (!OutwardNormal(s1, rev1, uv1.X(), uv1.Y(), &q1, &n1)) return;
      }
      Vec3 t0 = ToVec(tangent).Normalized();
      if (edge_rev0) t0 = -t0;
      const double angle = AngleDeg(n0, n1);
      double side = n1.Dot(n0.Cross(t0));
      if (angle > kFoldAngleDeg) {
        // Near-opposite normals: a knife edge (the faces fold back onto each other, the
        // sharpest edge there is) or a failed evaluation (a singular point of an offset
        // surface, a pcurve run off its face). n1 . (n0 x t0) vanishes there, so the
        // side comes from the faces themselves; an evaluation that does not show two
        // faces leaving the edge the same way is no measurement.
        const std::optional<double> fold = FoldSide(ei, (t - first) / (last - first), p, n0);
        if (!fold) return;
        side = *fold;
      }
      out.measured = true;
      out.angle = angle;
      out.side = side;
    };
    // Every other sample first (both ends and the middle for five). Where those agree on
    // the verdict and either measure the same angle (to 1e-6 degree: a plane or a cone
    // met along a line or a circle, the usual case), or all lie within a quarter of the
    // smooth angle (a tangent join), or all lie 5 degrees or more past the inclined
    // angle and below 170 (a sharp edge: the measured angle is read only against the
    // smooth and inclined angles and the 175-degree cut), the samples between them would
    // not change it: the angle of a real edge does not jump between neighbouring
    // samples. Only then are they skipped; the votes are summed in sample order either way.
    auto verdict = [&](const Sample& x) {
      return x.angle < params_.smooth_angle_deg ? 0 : (x.side < 0 ? 1 : 2);
    };
    for (int k = 0; k < n; k += 2) measure(k);
    bool settled = n >= 5;
    double coarse_min = std::numeric_limits<double>::max(), coarse_max = 0;
    for (int k = 0; k < n && settled; k += 2) {
      const Sample& x = samples_[k];
      settled = x.measured && verdict(x) == verdict(samples_[0]);
      coarse_min = std::min(coarse_min, x.angle);
      coarse_max = std::max(coarse_max, x.angle);
    }
    const bool sharp_far_from_thresholds =
        verdict(samples_[0]) != 0 && coarse_min >= params_.inclined_angle_deg + 5.0 &&
        coarse_max <= 170.0;
    settled = settled && (coarse_max - coarse_min <= 1e-6 ||
                          (verdict(samples_[0]) == 0 &&
                           coarse_max < 0.25 * params_.smooth_angle_deg) ||
                          sharp_far_from_thresholds);
    if (!settled) {
      for (int k = 1; k < n; k += 2) measure(k);
    }
    double max_angle = 0, convex_votes = 0, concave_votes = 0;
    for (const Sample& x : samples_) {
      if (!x.measured) continue;
      max_angle = std::max(max_angle, x.angle);
      if (x.angle < params_.smooth_angle_deg) continue;
      // Weight by the angle so near-tangent samples (noise) count little.
      if (x.side < 0) convex_votes += x.angle; else concave_votes += x.angle;
    }
    info.normal_angle_deg = max_angle;
    if (max_angle < params_.smooth_angle_deg) {
      info.convexity = EdgeConvexity::kSmooth;
      info.continuity = Continuity::kG1;
    } else {
      info.convexity =
          convex_votes >= concave_votes ? EdgeConvexity::kConvex : EdgeConvexity::kConcave;
      info.continuity = Continuity::kG0;
    }
    // The file's regularity flag of the edge between the two faces, trusted only where
    // the measurement agrees it is tangent, so asked only there; Continuity answers C0
    // where the file records none (the same search as HasContinuity, done once).
    if (info.convexity == EdgeConvexity::kSmooth) {
      const GeomAbs_Shape c = BRep_Tool::Continuity(edge, f0, f1);
      if (c != GeomAbs_C0) {
        info.continuity = (c == GeomAbs_G1 || c == GeomAbs_C1) ? Continuity::kG1
                                                                 : Continuity::kG2;
      }
    }
  }

  // Past this angle between two faces' outward normals, MeasureDihedral reads the
  // edge's side from FoldSide.
  static constexpr double kFoldAngleDeg = 175.0;

  // Where the normals of edge `ei`'s faces are near-opposite at `p` (the edge's point
  // at fraction `s` of its parameter range): which side of face0 face1 runs on, as
  // n1 . (n0 x t0) would tell (< 0: convex), read from a point of each face a short
  // step across the edge into it (StepIntoFace): face1's point behind face0's tangent
  // plane, on the material's side, is a convex fold (a fin, a cusp), in front of it a
  // concave one (a slit). nullopt when the evaluation is not a fold: a pcurve's point
  // off `p`, no step, or the two faces leaving the edge in different directions (a
  // tangent join whose normal was evaluated the wrong way round).
  std::optional<double> FoldSide(int ei, double s, const gp_Pnt& p, const Vec3& n0) {
    const EdgeInfo& info = model_->edges_[ei];
    const TopoDS_Edge& edge = model_->occ_edges_[ei];
    // An offset surface's normal fails at its singular points (where the offset
    // collapses), which is where near-opposite normals come from on it: no fold read.
    if (SurfaceOf(info.face0).GetType() == GeomAbs_OffsetSurface ||
        SurfaceOf(info.face1).GetType() == GeomAbs_OffsetSurface) {
      return std::nullopt;
    }
    // On the edge within its tolerance (and far below any feature of the part).
    const double on_edge = std::max(10 * BRep_Tool::Tolerance(edge), 1e-5 * diag_);
    // A thousandth of the part, less along a short edge (a sliver's): the side is read
    // at the edge, where the faces' surfaces stay close to the faces.
    const double step = std::max(std::min(1e-3 * diag_, 0.25 * info.length), 1e-6 * diag_);
    Vec3 probe[2], away[2];
    for (int i = 0; i < 2; ++i) {
      const int f = i == 0 ? info.face0 : info.face1;
      gp_Pnt q, inside;
      if (!StepIntoFace(model_->occ_faces_[f], edge, SurfaceOf(f), s, step, &q, &inside) ||
          q.Distance(p) > on_edge) {
        return std::nullopt;
      }
      probe[i] = ToVec(inside);
      away[i] = probe[i] - ToVec(p);
    }
    // Both faces run away from the edge on the same side: their steps make an acute
    // angle (under 5 degrees apart at a fold, plus the faces' curvature over the step).
    if (away[0].Dot(away[1]) <= 0.5 * away[0].Norm() * away[1].Norm()) return std::nullopt;
    return (probe[1] - probe[0]).Dot(n0);
  }

  // Area, centroid, on-face samples with outward normals, analytic data, and the
  // tessellation copied out of OCCT's per-face triangulations.
  void BuildFaceGeometryAndMesh() {
    Mesh& mesh = model_->mesh_;
    // The whole tessellation's size first, so the mesh arrays grow once.
    size_t node_total = 0, triangle_total = 0;
    for (const TopoDS_Face& face : model_->occ_faces_) {
      TopLoc_Location loc;
      const Handle(Poly_Triangulation)& tri = BRep_Tool::Triangulation(face, loc);
      if (tri.IsNull()) continue;
      node_total += tri->NbNodes();
      triangle_total += tri->NbTriangles();
    }
    mesh.positions.reserve(3 * node_total);
    mesh.indices.reserve(3 * triangle_total);
    mesh.triangle_face.reserve(triangle_total);
    FaceSampler sampler(params_.samples_per_face, diag_);
    for (int fi = 0; fi < static_cast<int>(model_->faces_.size()); ++fi) {
      const TopoDS_Face& face = model_->occ_faces_[fi];
      FaceInfo& info = model_->faces_[fi];
      try {
        const BRepAdaptor_Surface& surf = SurfaceOf(fi);
        // 1e-6 of the part: far below any feature, above STEP's coordinate noise.
        gp_Ax1 fitted_axis;
        double fitted_radius = 0, fitted_major = 0;
        info.surface =
            KindOfGeometry(surf, 1e-6 * diag_, &fitted_axis, &fitted_radius, &fitted_major);
        FillAnalytic(surf, &info);
        gp_Ax1 rev_axis;
        double rev_radius = 0, rev_major = 0;
        SurfaceKind rev_kind;
        if (info.surface == SurfaceKind::kRevolution &&
            RevolutionAsAnalytic(surf, 1e-6 * diag_, &rev_kind, &rev_axis, &rev_radius,
                                 &rev_major)) {
          // A revolved arc or line is the torus / sphere / cone / cylinder it sweeps:
          // the same axis and radii as the native surface (4.3.1 (1) reads a tangent
          // edge's convexity from them).
          info.surface = rev_kind;
          info.has_axis = true;
          info.axis_origin = ToVec(rev_axis.Location());
          info.axis_dir = ToVec(rev_axis.Direction());
          info.radius = rev_radius;
          info.major_radius = rev_major;
        }
        if ((info.surface == SurfaceKind::kCylinder || info.surface == SurfaceKind::kCone ||
             info.surface == SurfaceKind::kSphere || info.surface == SurfaceKind::kTorus) &&
            !info.has_axis) {
          // A B-spline the fit read as a cylinder, cone, sphere or torus: its axis and
          // radii as FillAnalytic gives them for the native surface.
          info.has_axis = true;
          info.axis_origin = ToVec(fitted_axis.Location());
          info.axis_dir = ToVec(fitted_axis.Direction());
          info.radius = fitted_radius;
          info.major_radius = fitted_major;
        }
        const absl::Span<SampleCandidate> candidates = AppendTriangles(fi, &mesh, &info.box);
        // Area and centroid from the tessellation: within the deflection of the exact
        // values, and a hundred times cheaper than Gauss integration on B-splines.
        double area = 0;
        Vec3 weighted;
        for (const SampleCandidate& c : candidates) {
          area += c.area;
          weighted = weighted + c.point * c.area;
        }
        if (area > 0) {
          info.area = area;
          info.centroid = weighted * (1.0 / area);
        } else {
          GProp_GProps props;
          BRepGProp::SurfaceProperties(face, props);
          info.area = props.Mass();
          info.centroid = ToVec(props.CentreOfMass());
          Bnd_Box fb;
          BRepBndLib::Add(face, fb, false);
          if (!fb.IsVoid()) {
            double x0, y0, z0, x1, y1, z1;
            fb.Get(x0, y0, z0, x1, y1, z1);
            info.box.Add(Vec3{x0, y0, z0});
            info.box.Add(Vec3{x1, y1, z1});
          }
        }
        sampler.Choose(face, surf, candidates, &info);
      } catch (const Standard_Failure&) {
        ++bad_faces_;
      }
      if (info.samples.empty()) {
        // No usable geometry: keep the face, pointing nowhere in particular.
        info.primary = MakeSample(gp_Pnt(info.centroid.x, info.centroid.y, info.centroid.z),
                                  Vec3{0, 0, 1}, 1.0);
        info.samples.push_back(info.primary);
      }
    }
  }

  void FillAnalytic(const BRepAdaptor_Surface& surf, FaceInfo* info) {
    auto set_axis = [&](const gp_Ax1& ax) {
      info->has_axis = true;
      info->axis_origin = ToVec(ax.Location());
      info->axis_dir = ToVec(ax.Direction());
    };
    switch (surf.GetType()) {
      case GeomAbs_Cylinder: {
        const gp_Cylinder c = surf.Cylinder();
        set_axis(c.Axis());
        info->radius = c.Radius();
        break;
      }
      case GeomAbs_Cone: {
        const gp_Cone c = surf.Cone();
        set_axis(c.Axis());
        info->radius = c.RefRadius();
        break;
      }
      case GeomAbs_Sphere: {
        const gp_Sphere s = surf.Sphere();
        set_axis(s.Position().Axis());
        info->radius = s.Radius();
        break;
      }
      case GeomAbs_Torus: {
        const gp_Torus t = surf.Torus();
        set_axis(t.Axis());
        info->radius = t.MinorRadius();
        info->major_radius = t.MajorRadius();
        break;
      }
      default:
        break;
    }
  }

  // The face's triangles appended to the mesh (positions in single precision, indices,
  // face of each triangle) and, per triangle, its spread candidate, returned over
  // scratch that the next call overwrites; the face's box grows by its nodes. Arrays
  // are sized once per face and written in place.
  absl::Span<SampleCandidate> AppendTriangles(int fi, Mesh* mesh, Box3* box) {
    const TopoDS_Face& face = model_->occ_faces_[fi];
    TopLoc_Location loc;
    Handle(Poly_Triangulation) tri = BRep_Tool::Triangulation(face, loc);
    if (tri.IsNull() || tri->NbTriangles() == 0) {
      ++unmeshed_faces_;
      return {};
    }
    const gp_Trsf trsf = loc.Transformation();
    const int node_count = tri->NbNodes(), triangle_count = tri->NbTriangles();
    const size_t first_position = mesh->positions.size();
    const uint32_t base = static_cast<uint32_t>(first_position / 3);
    // Scratch grown only (shrinking and growing it again re-zeroed the difference each
    // face); every entry below node_count is written before it is read.
    if (nodes_.size() < static_cast<size_t>(node_count)) nodes_.resize(node_count);
    mesh->positions.resize(first_position + 3 * static_cast<size_t>(node_count));
    float* position = mesh->positions.data() + first_position;
    // gp_Pnt::Transform leaves a point alone under the identity, so the call is skipped.
    const bool moved = trsf.Form() != gp_Identity;
    for (int i = 1; i <= node_count; ++i) {
      const gp_Pnt p = moved ? tri->Node(i).Transformed(trsf) : tri->Node(i);
      nodes_[i - 1] = p.XYZ();
      box->Add(ToVec(p));
      *position++ = static_cast<float>(p.X());
      *position++ = static_cast<float>(p.Y());
      *position++ = static_cast<float>(p.Z());
    }
    const bool has_uv = tri->HasUVNodes();
    // Each node's parameters read once (the triangles share their nodes).
    if (has_uv) {
      if (uv_nodes_.size() < static_cast<size_t>(node_count)) uv_nodes_.resize(node_count);
      for (int i = 1; i <= node_count; ++i) uv_nodes_[i - 1] = tri->UVNode(i);
    }
    const size_t first_index = mesh->indices.size();
    mesh->indices.resize(first_index + 3 * static_cast<size_t>(triangle_count));
    uint32_t* index = mesh->indices.data() + first_index;
    mesh->triangle_face.resize(mesh->triangle_face.size() + triangle_count, fi);
    // Every field of every candidate is written below, into scratch that only grows
    // (constructing candidates anew per face was a third of this function).
    if (candidates_.size() < static_cast<size_t>(triangle_count)) {
      candidates_.resize(triangle_count);
    }
    const absl::Span<SampleCandidate> out(candidates_.data(), triangle_count);
    for (int t = 1; t <= triangle_count; ++t) {
      int a, b, c;
      tri->Triangle(t).Get(a, b, c);
      *index++ = base + a - 1;
      *index++ = base + b - 1;
      *index++ = base + c - 1;
      const gp_XYZ& pa = nodes_[a - 1];
      const gp_XYZ& pb = nodes_[b - 1];
      const gp_XYZ& pc = nodes_[c - 1];
      SampleCandidate& cand = out[t - 1];
      cand.area = 0.5 * (pb - pa).Crossed(pc - pa).Modulus();
      cand.point = ToVec((pa + pb + pc) / 3.0);
      if (has_uv) {
        const gp_Pnt2d ua = uv_nodes_[a - 1], ub = uv_nodes_[b - 1], uc = uv_nodes_[c - 1];
        cand.u = (ua.X() + ub.X() + uc.X()) / 3.0;
        cand.v = (ua.Y() + ub.Y() + uc.Y()) / 3.0;
        cand.ua = ua.X(), cand.va = ua.Y();
        cand.ub = ub.X(), cand.vb = ub.Y();
        cand.uc = uc.X(), cand.vc = uc.Y();
        cand.has_corner_uv = true;
      } else {
        cand.u = cand.v = std::numeric_limits<double>::quiet_NaN();
        cand.ua = cand.va = cand.ub = cand.vb = cand.uc = cand.vc = 0;
        cand.has_corner_uv = false;
      }
      cand.a = ToVec(pa);
      cand.b = ToVec(pb);
      cand.c = ToVec(pc);
    }
    return out;
  }

  // Lines and circles exactly; other curves by the 4- and 2-segment polylines through
  // five points, extrapolated (Richardson: n chords of a smooth arc fall short by
  // c / n^2 + O(1 / n^4), so (4 L4 - L2) / 3 cancels the 1 / n^2 term; for a circular arc
  // turning by theta the rest is ~8e-6 theta^4, 2e-5 at 70 degrees, where the former
  // 8-segment polyline fell 1e-3 short). The result is never below the 4-segment
  // polyline (L4 >= L2), so never below the chord; a straight curve gives its chord. The
  // edge's length only weighs rules, and numerical integration over B-splines is not
  // worth its cost. `midpoint` gets the curve's point at the middle parameter, which the
  // five points include (one evaluation fewer per edge).
  static double CurveLength(const BRepAdaptor_Curve& c, gp_Pnt* midpoint) {
    const double a = c.FirstParameter(), b = c.LastParameter();
    const double mid = 0.5 * (a + b);
    if (c.GetType() == GeomAbs_Line || c.GetType() == GeomAbs_Circle) {
      *midpoint = c.Value(mid);
      if (c.GetType() == GeomAbs_Circle) return c.Circle().Radius() * std::abs(b - a);
      return c.Value(a).Distance(c.Value(b));
    }
    const gp_Pnt p0 = c.Value(a), p1 = c.Value(a + 0.25 * (b - a)), p2 = c.Value(mid),
                 p3 = c.Value(a + 0.75 * (b - a)), p4 = c.Value(b);
    *midpoint = p2;
    const double l4 = p0.Distance(p1) + p1.Distance(p2) + p2.Distance(p3) + p3.Distance(p4);
    const double l2 = p0.Distance(p2) + p2.Distance(p4);
    return l4 + (l4 - l2) / 3.0;
  }

  const Params& params_;
  std::unique_ptr<Model> model_;
  std::vector<TopAbs_Orientation> orientation_in_face0_;  // per edge, see BuildFaceTopology
  // Per edge: the vertices TopExp::Vertices would give (first, last; -1: none), found
  // by the topology walk where edge_ends_known_ (BuildFaceTopology).
  std::vector<std::array<int, 2>> edge_ends_;
  std::vector<char> edge_ends_known_;
  std::vector<std::unique_ptr<BRepAdaptor_Surface>> adaptors_;
  // Scratch of MeasureDihedral, kept between edges for its capacity.
  struct DihedralSample {
    bool measured = false;
    double angle = 0, side = 0;  // angle between the normals; face1's side across face0
  };
  std::vector<DihedralSample> samples_;
  // Scratch of AppendTriangles, kept between faces; it only grows.
  std::vector<SampleCandidate> candidates_;
  std::vector<gp_XYZ> nodes_;
  std::vector<gp_Pnt2d> uv_nodes_;
  std::vector<TopoDS_Edge> face_edges_;  // scratch of AddExactBox (FaceEdges)
  // Per face: 1 when it holds wires of edges only, so that FaceInfo::edges lists every
  // edge TopExp_Explorer(face, TopAbs_EDGE) finds (BuildFaceTopology).
  std::vector<char> wires_of_edges_;
  TopTools_IndexedMapOfShape face_map_, edge_map_, vertex_map_;
  // Edges outside faces, vertices outside edges (MapSubShapes; none in a solid from STEP).
  std::vector<TopoDS_Edge> loose_edges_;
  std::vector<TopoDS_Vertex> loose_vertices_;
  double diag_ = 1;
  int bad_edges_ = 0, bad_faces_ = 0, unmeshed_faces_ = 0;
};

absl::StatusOr<std::unique_ptr<Model>> Model::Build(const TopoDS_Shape& shape,
                                                    const Params& params) {
  if (shape.IsNull()) return absl::InvalidArgumentError("shape is null");
  try {
    return ModelBuilder(shape, params).Run();
  } catch (const Standard_Failure& e) {
    return absl::InternalError(
        absl::StrCat("building the face/edge database failed: ", e.GetMessageString()));
  }
}

std::vector<int> Model::EdgesBetween(int a, int b) const {
  std::vector<int> out;
  for (int e : faces_[a].edges) {
    const EdgeInfo& ei = edges_[e];
    if ((ei.face0 == a && ei.face1 == b) || (ei.face0 == b && ei.face1 == a)) out.push_back(e);
  }
  return out;
}

std::vector<int> Model::VertexNeighbours(int f) const {
  std::vector<int> out;
  for (int v : faces_[f].vertices) {
    for (int g : vertex_faces_[v]) {
      if (g != f) out.push_back(g);
    }
  }
  for (int g : faces_[f].adjacent) out.push_back(g);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}


std::unique_ptr<Model> Model::Rotated(const gp_Trsf& rotation) const {
  auto out = std::unique_ptr<Model>(new Model(*this));
  const TopLoc_Location loc(rotation);
  auto point = [&](const Vec3& v) {
    gp_Pnt p(v.x, v.y, v.z);
    p.Transform(rotation);
    return Vec3{p.X(), p.Y(), p.Z()};
  };
  auto direction = [&](const Vec3& v) {
    gp_Vec d(v.x, v.y, v.z);
    d.Transform(rotation);
    return Vec3{d.X(), d.Y(), d.Z()};
  };
  auto sample = [&](FaceSample* s) {
    s->point = point(s->point);
    s->normal = direction(s->normal);
    s->theta_deg = AngleDeg(s->normal, Vec3{0, 0, 1});
  };
  out->shape_ = shape_.Moved(loc);
  for (TopoDS_Face& f : out->occ_faces_) f = TopoDS::Face(f.Moved(loc));
  for (TopoDS_Edge& e : out->occ_edges_) e = TopoDS::Edge(e.Moved(loc));
  for (Vec3& v : out->vertex_points_) v = point(v);
  for (EdgeInfo& e : out->edges_) e.midpoint = point(e.midpoint);
  // The mesh, and the boxes from it (a rotated box's corners would overstate a turned
  // part's extent).
  std::vector<float>& pos = out->mesh_.positions;
  for (size_t i = 0; i + 2 < pos.size(); i += 3) {
    const Vec3 q = point(Vec3{pos[i], pos[i + 1], pos[i + 2]});
    pos[i] = static_cast<float>(q.x);
    pos[i + 1] = static_cast<float>(q.y);
    pos[i + 2] = static_cast<float>(q.z);
  }
  std::vector<Box3> face_box(faces_.size());
  std::vector<bool> meshed(faces_.size(), false);
  Box3 box;
  const Mesh& mesh = out->mesh_;
  for (size_t t = 0; t < mesh.TriangleCount(); ++t) {
    const int f = mesh.triangle_face[t];
    for (int k = 0; k < 3; ++k) {
      const uint32_t v = mesh.indices[3 * t + k];
      const Vec3 q{pos[3 * v], pos[3 * v + 1], pos[3 * v + 2]};
      face_box[f].Add(q);
      box.Add(q);
    }
    meshed[f] = true;
  }
  for (size_t f = 0; f < out->faces_.size(); ++f) {
    FaceInfo& fi = out->faces_[f];
    fi.centroid = point(fi.centroid);
    sample(&fi.primary);
    for (FaceSample& s : fi.samples) sample(&s);
    if (fi.has_axis) {
      fi.axis_origin = point(fi.axis_origin);
      fi.axis_dir = direction(fi.axis_dir);
    }
    if (meshed[f]) {
      fi.box = face_box[f];
    } else if (!fi.box.IsEmpty()) {
      Box3 b;
      for (int c = 0; c < 8; ++c) {
        b.Add(point(Vec3{c & 1 ? fi.box.max.x : fi.box.min.x, c & 2 ? fi.box.max.y : fi.box.min.y,
                         c & 4 ? fi.box.max.z : fi.box.min.z}));
      }
      fi.box = b;
    }
    box.Add(fi.box);
  }
  out->box_ = box;
  return out;
}

}  // namespace shellseg