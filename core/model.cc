#include "core/model.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <numeric>

#include <BRepAdaptor_Curve.hxx>
#include <BRepAdaptor_Surface.hxx>
#include <BRepBndLib.hxx>
#include <BRepClass_FaceClassifier.hxx>
#include <BRepGProp.hxx>
#include <BRepLProp_SLProps.hxx>
#include <BRepMesh_IncrementalMesh.hxx>
#include <BRepTools.hxx>
#include <BRep_CurveRepresentation.hxx>
#include <BRep_ListIteratorOfListOfCurveRepresentation.hxx>
#include <BRep_TEdge.hxx>
#include <BRep_Tool.hxx>
#include <Bnd_Box.hxx>
#include <Bnd_Box2d.hxx>
#include <BndLib_Add2dCurve.hxx>
#include <Geom_RectangularTrimmedSurface.hxx>
#include <BndLib_Add3dCurve.hxx>
#include <BndLib_AddSurface.hxx>
#include <Poly_Polygon3D.hxx>
#include <TColgp_Array1OfPnt.hxx>
#include <TColgp_Array2OfPnt.hxx>
#include <ElSLib.hxx>
#include <GeomAdaptor_Curve.hxx>
#include <Geom_Curve.hxx>
#include <Geom_BSplineCurve.hxx>
#include <Geom_BSplineSurface.hxx>
#include <Precision.hxx>
#include <TColStd_Array1OfReal.hxx>
#include <Geom_BezierCurve.hxx>
#include <Geom_Plane.hxx>
#include <GeomLib_IsPlanarSurface.hxx>
#include <gp_Elips.hxx>
#include <GProp_GProps.hxx>
#include <Geom2d_Curve.hxx>
#include <Poly_Triangulation.hxx>
#include <ShapeAnalysis_Surface.hxx>
#include <Standard_Failure.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_IndexedDataMapOfShapeListOfShape.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopTools_ListOfShape.hxx>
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

namespace shellseg {
namespace {

Vec3 ToVec(const gp_XYZ& p) { return {p.X(), p.Y(), p.Z()}; }
Vec3 ToVec(const gp_Pnt& p) { return {p.X(), p.Y(), p.Z()}; }
Vec3 ToVec(const gp_Dir& d) { return {d.X(), d.Y(), d.Z()}; }
Vec3 ToVec(const gp_Vec& d) { return {d.X(), d.Y(), d.Z()}; }

double MsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
      .count();
}

SurfaceKind KindOf(GeomAbs_SurfaceType t) {
  switch (t) {
    case GeomAbs_Plane: return SurfaceKind::kPlane;
    case GeomAbs_Cylinder: return SurfaceKind::kCylinder;
    case GeomAbs_Cone: return SurfaceKind::kCone;
    case GeomAbs_Sphere: return SurfaceKind::kSphere;
    case GeomAbs_Torus: return SurfaceKind::kTorus;
    case GeomAbs_BSplineSurface: return SurfaceKind::kBSpline;
    case GeomAbs_BezierSurface: return SurfaceKind::kBezier;
    case GeomAbs_SurfaceOfRevolution: return SurfaceKind::kRevolution;
    case GeomAbs_SurfaceOfExtrusion: return SurfaceKind::kExtrusion;
    case GeomAbs_OffsetSurface: return SurfaceKind::kOffset;
    default: return SurfaceKind::kOther;
  }
}

// Forms a file may use for a surface whose canonical type it does not say.
bool IsGeneralForm(SurfaceKind kind) {
  return kind == SurfaceKind::kBSpline || kind == SurfaceKind::kBezier ||
         kind == SurfaceKind::kExtrusion || kind == SurfaceKind::kOffset;
}

// AddUVBounds' second B-spline periodicity check along one parameter: the surface at
// three points of each overrun of [s0, s1] by the pcurve box [lo, hi] (its end, middle
// and the bound) matches itself one period back; `at` evaluates the surface along it.
template <typename At>
bool PeriodicInOverrun(double lo, double hi, double s0, double s1, const At& at) {
  const double kTol2 = 100 * Precision::Confusion() * Precision::Confusion();
  double ts[6], shifted[6];
  int count = 0;
  if (lo < s0) {
    ts[0] = lo;
    ts[1] = (lo + s0) * 0.5;
    ts[2] = s0;
    for (int i = 0; i < 3; ++i) shifted[i] = ts[i] + s1 - s0;
    count += 3;
  }
  if (hi > s1) {
    ts[count] = s1;
    ts[count + 1] = (hi + s1) * 0.5;
    ts[count + 2] = hi;
    for (int i = count; i < count + 3; ++i) shifted[i] = ts[i] - s1 + s0;
    count += 3;
  }
  for (int i = 0; i < count; ++i) {
    if (at(ts[i]).SquareDistance(at(shifted[i])) > kTol2) return false;
  }
  return true;
}


// BRepTools::UVBounds(face) as OCCT 7.6 computes it (BRepTools.cxx, UVBounds and
// AddUVBounds of a face and of an edge), the same calls in the same order, with what is
// the same for every edge of the face asked once: the surface, its bounds and
// periodicity, and the first of AddUVBounds' two B-spline periodicity checks (1. the
// surface is U- or V-closed, or its opposite boundaries meet at two points), which
// depends on the surface alone. AddUVBounds asks it again for every edge whose pcurve
// box overruns the surface's bounds, and Geom_BSplineSurface::IsUClosed/IsVClosed build
// and compare two iso curves each time: a third of the restricted adaptors' cost on a
// B-spline part. The second check (points at the edge's own overrun) stays per edge.
// Returns false where it does not follow OCCT's common path (no surface, no pcurve
// anywhere); the caller then asks BRepTools::UVBounds itself. model_test
// ExactBoxAndUVBoundsMatchOcctOnTheCorpus compares every curved face's bounds with
// BRepTools::UVBounds bit for bit.
bool FaceUVBounds(const TopoDS_Face& face, double* u_min, double* u_max, double* v_min,
                  double* v_max, std::vector<TopoDS_Edge>* edges) {
  TopoDS_Face forward = face;
  forward.Orientation(TopAbs_FORWARD);
  TopLoc_Location location;
  const Handle(Geom_Surface)& geometry = BRep_Tool::Surface(forward, location);
  if (geometry.IsNull()) return false;
  double su0, su1, sv0, sv1;
  geometry->Bounds(su0, su1, sv0, sv1);
  Handle(Geom_Surface) basis = geometry;
  if (basis->DynamicType() == STANDARD_TYPE(Geom_RectangularTrimmedSurface)) {
    basis = Handle(Geom_RectangularTrimmedSurface)::DownCast(basis)->BasisSurface();
  }
  const bool u_periodic = basis->IsUPeriodic(), v_periodic = basis->IsVPeriodic();
  const bool bspline = basis->DynamicType() == STANDARD_TYPE(Geom_BSplineSurface);
  const double kTol2 = 100 * Precision::Confusion() * Precision::Confusion();
  // Check 1 of each direction: -1 not asked yet, else its answer.
  int u_closed = -1, v_closed = -1;
  const auto closed_in_u = [&] {
    if (u_closed < 0) {
      u_closed = 1;
      if (!basis->IsUClosed()) {
        const double step = sv1 - sv0;
        for (double v = sv0; v <= sv1; v += step) {
          if (basis->Value(su0, v).SquareDistance(basis->Value(su1, v)) > kTol2) {
            u_closed = 0;
            break;
          }
        }
      }
    }
    return u_closed == 1;
  };
  const auto closed_in_v = [&] {
    if (v_closed < 0) {
      v_closed = 1;
      if (!basis->IsVClosed()) {
        const double step = su1 - su0;
        for (double u = su0; u <= su1; u += step) {
          if (basis->Value(u, sv0).SquareDistance(basis->Value(u, sv1)) > kTol2) {
            v_closed = 0;
            break;
          }
        }
      }
    }
    return v_closed == 1;
  };
  Bnd_Box2d box;
  FaceEdges(forward, edges);  // the explorer's edges, orientations included (seams)
  for (const TopoDS_Edge& edge : *edges) {
    double t1, t2;
    const Handle(Geom2d_Curve) pcurve = BRep_Tool::CurveOnSurface(edge, forward, t1, t2);
    if (pcurve.IsNull()) continue;
    Bnd_Box2d curve_box;
    BndLib_Add2dCurve::Add(pcurve, t1, t2, 0., curve_box);
    double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    if (!curve_box.IsVoid()) curve_box.Get(x0, y0, x1, y1);
    if (!u_periodic) {
      const bool periodic = bspline && (x0 < su0 || x1 > su1) && closed_in_u() &&
                            PeriodicInOverrun(x0, x1, su0, su1, [&](double u) {
                              return basis->Value(u, (sv0 + sv1) * 0.5);
                            });
      if (!periodic) {  // 2. periodic inside the edge's U overrun, else clipped
        if (x0 < su0 && su0 < x1) x0 = su0;
        if (x0 < su1 && su1 < x1) x1 = su1;
      }
    }
    if (!v_periodic) {
      const bool periodic = bspline && (y0 < sv0 || y1 > sv1) && closed_in_v() &&
                            PeriodicInOverrun(y0, y1, sv0, sv1, [&](double v) {
                              return basis->Value((su0 + su1) * 0.5, v);
                            });
      if (!periodic) {  // likewise in V
        if (y0 < sv0 && sv0 < y1) y0 = sv0;
        if (y0 < sv1 && sv1 < y1) y1 = sv1;
      }
    }
    Bnd_Box2d edge_box;
    edge_box.Update(x0, y0, x1, y1);
    box.Add(edge_box);
  }
  if (box.IsVoid()) return false;
  box.Get(*u_min, *v_min, *u_max, *v_max);
  return true;
}

// A general-form surface that is a piece of a circular cylinder, by its geometry: on a
// cylinder every normal is perpendicular to the axis and every point lies at the
// radius from it along its normal. A 5 x 5 grid over the face's parameter range is
// fitted (least squares for the axis point and the radius in the plane across the
// axis) and accepted when every sample is within `tol`.
bool FitCylinder(const BRepAdaptor_Surface& surf, double tol, gp_Ax1* axis, double* radius) {
  constexpr int kGrid = 5;
  const double u0 = surf.FirstUParameter(), u1 = surf.LastUParameter();
  const double v0 = surf.FirstVParameter(), v1 = surf.LastVParameter();
  if (Precision::IsInfinite(u0) || Precision::IsInfinite(u1) || Precision::IsInfinite(v0) ||
      Precision::IsInfinite(v1)) {
    return false;
  }
  std::vector<Vec3> points, normals;
  for (int i = 0; i < kGrid; ++i) {
    for (int j = 0; j < kGrid; ++j) {
      gp_Pnt p;
      gp_Vec du, dv;
      surf.D1(u0 + (u1 - u0) * i / (kGrid - 1), v0 + (v1 - v0) * j / (kGrid - 1), p, du, dv);
      const gp_Vec n = du.Crossed(dv);
      if (n.Magnitude() < 1e-12) continue;
      points.push_back(ToVec(p));
      normals.push_back(ToVec(n.Normalized()));
      // Early rejection, the same verdict without the rest of the grid (B-spline D1
      // near the patch's bounds and across its spans costs thousands of instructions a
      // point, and most general-form faces are not cylinders). Accepting needs every
      // unit normal within 1e-5 of the plane across the unit axis; then the triple
      // product of any three of them is at most 3e-5 in magnitude (each normal is its
      // component in that plane, whose triple product is 0, plus at most 1e-5 along
      // the axis, and the determinant is linear in each column). Three normals with a
      // triple product above 1e-3 (rounding is ~1e-15) therefore mean the full fit
      // would fail. Checked among the first kTripleChecked normals only, so that a
      // true cylinder pays a bounded number of determinants.
      constexpr size_t kTripleChecked = 10;
      const size_t k = normals.size() - 1;
      if (k >= 2 && k < kTripleChecked) {
        for (size_t a = 0; a + 1 < k; ++a) {
          for (size_t b = a + 1; b < k; ++b) {
            if (std::abs(normals[a].Cross(normals[b]).Dot(normals[k])) > 1e-3) return false;
          }
        }
      }
    }
  }
  if (points.size() < 9) return false;
  // The axis: across the first normal and the one most unlike it.
  Vec3 dir;
  for (const Vec3& n : normals) {
    const Vec3 c = normals[0].Cross(n);
    if (c.Norm() > dir.Norm()) dir = c;
  }
  if (dir.Norm() < 1e-3) return false;  // normals all alike: flat, no axis
  dir = dir.Normalized();
  for (const Vec3& n : normals) {
    if (std::abs(n.Dot(dir)) > 1e-5) return false;
  }
  const Vec3 e1 = normals[0];
  const Vec3 e2 = dir.Cross(e1);
  // p_i = c + r n_i in the (e1, e2) plane: normal equations for (cx, cy, r).
  double a[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}}, b[3] = {0, 0, 0};
  for (size_t i = 0; i < points.size(); ++i) {
    const double px = points[i].Dot(e1), py = points[i].Dot(e2);
    const double nx = normals[i].Dot(e1), ny = normals[i].Dot(e2);
    const double rows[2][3] = {{1, 0, nx}, {0, 1, ny}};
    const double rhs[2] = {px, py};
    for (int r = 0; r < 2; ++r) {
      for (int x = 0; x < 3; ++x) {
        for (int y = 0; y < 3; ++y) a[x][y] += rows[r][x] * rows[r][y];
        b[x] += rows[r][x] * rhs[r];
      }
    }
  }
  const auto det3 = [](const double m[3][3]) {
    return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
           m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
           m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  };
  const double det = det3(a);
  if (std::abs(det) < 1e-12) return false;
  double x[3];
  for (int k = 0; k < 3; ++k) {
    double m[3][3];
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) m[r][c] = c == k ? b[r] : a[r][c];
    }
    x[k] = det3(m) / det;
  }
  const double r = x[2];
  if (!(std::abs(r) > tol)) return false;
  const Vec3 centre = e1 * x[0] + e2 * x[1];
  for (size_t i = 0; i < points.size(); ++i) {
    const Vec3 across = points[i] - normals[i] * r - centre;
    if (std::abs(across.Dot(e1)) > tol || std::abs(across.Dot(e2)) > tol) return false;
  }
  *axis = gp_Ax1(gp_Pnt(centre.x, centre.y, centre.z), gp_Dir(dir.x, dir.y, dir.z));
  *radius = std::abs(r);
  return true;
}

// The kind of a face's surface by its geometry where the file's type hides it:
// exporters that write every surface as a B-spline (NURBS-only systems, IGES round
// trips) turn planes and cylinders into B-spline patches, and the rules that ask for a
// plane or an axis (pieces of one wall, SameSurfaceFaces; holes; fillet radii;
// tangent-edge convexity) must still see one. Planes: GeomLib_IsPlanarSurface (a
// B-spline's poles against a plane within `tol`); cylinders: FitCylinder, which also
// gives the axis and radius.
SurfaceKind KindOfGeometry(const BRepAdaptor_Surface& surf, double tol, gp_Ax1* axis,
                           double* radius) {
  const SurfaceKind kind = KindOf(surf.GetType());
  if (!IsGeneralForm(kind)) return kind;
  if (GeomLib_IsPlanarSurface(surf.Surface().Surface(), tol).IsPlanar()) {
    return SurfaceKind::kPlane;
  }
  if (FitCylinder(surf, tol, axis, radius)) return SurfaceKind::kCylinder;
  return kind;
}

// Outward unit normal of `face` at (u, v): the surface normal, flipped for a
// REVERSED face so it points out of the material. Returns false where undefined.
bool OutwardNormal(const BRepAdaptor_Surface& surf, bool reversed, double u, double v,
                   gp_Pnt* p, Vec3* n) {
  gp_Vec du, dv;
  surf.D1(u, v, *p, du, dv);
  gp_Vec nv = du.Crossed(dv);
  if (nv.Magnitude() < 1e-12) {
    // Singular point (cone apex, sphere pole): take the normal slightly inside.
    const double eu = 1e-4 * (surf.LastUParameter() - surf.FirstUParameter());
    const double ev = 1e-4 * (surf.LastVParameter() - surf.FirstVParameter());
    gp_Pnt q;
    surf.D1(u + eu, v + ev, q, du, dv);
    nv = du.Crossed(dv);
    if (nv.Magnitude() < 1e-12) return false;
  }
  nv.Normalize();
  if (reversed) nv.Reverse();
  *n = ToVec(nv);
  return true;
}

double SquaredDistance(const Vec3& a, const Vec3& b) {
  const Vec3 d = a - b;
  return d.Dot(d);
}

// The points a face's sample spread chooses from (triangle centroids, or centroids of the
// pieces a large triangle is cut into), as structure of arrays so that the distance
// passes over them run several points at a time. Coordinates and areas are padded to a
// multiple of kPadLanes with points of zero area, which no pass may choose; parent,
// piece and (s, r) hold the n real points only.
constexpr size_t kPadLanes = 4;

struct SpreadSet {
  std::vector<double> x, y, z, area;
  std::vector<int> parent;   // index of the triangle's candidate
  std::vector<char> piece;   // a piece of the parent (0: the parent itself)
  std::vector<double> s, r;  // a piece's centroid: parent.a + s (b - a) + r (c - a)
  size_t n = 0;

  // `count` points, their coordinates and areas padded with zeros; Set fills them.
  void Reset(size_t count) {
    const size_t padded = (count + kPadLanes - 1) / kPadLanes * kPadLanes;
    for (std::vector<double>* v : {&x, &y, &z, &area}) {
      v->resize(padded);
      std::fill(v->begin() + count, v->end(), 0.0);
    }
    for (std::vector<double>* v : {&s, &r}) v->resize(count);
    parent.resize(count);
    piece.resize(count);
    n = count;
  }
  void Set(size_t i, const Vec3& p, double a, int parent_index, bool is_piece, double ps,
           double pr) {
    x[i] = p.x;
    y[i] = p.y;
    z[i] = p.z;
    area[i] = a;
    parent[i] = parent_index;
    piece[i] = is_piece ? 1 : 0;
    s[i] = ps;
    r[i] = pr;
  }
  size_t Padded() const { return x.size(); }
  Vec3 Point(size_t i) const { return {x[i], y[i], z[i]}; }
};

// The distance passes, written once over N lanes of GCC's generic vectors: the compiler
// maps them to SSE2 or AVX registers with the same IEEE operations in the same order as
// the scalar SquaredDistance, so every distance, comparison and choice is bit for bit
// the scalar one. They are instantiated twice: two lanes for any x86-64 (one SSE2
// register) and four lanes inside functions compiled for AVX2 (one register; AVX2
// brings no fused multiply-add, which is the separate FMA target, so both round alike),
// chosen once by the CPU (SpreadKernels below).
// Vectors wider than the baseline registers only ever live inside the AVX2 functions
// and the helpers inlined into them, so GCC's note that their ABI differs without AVX
// does not concern any call.
#pragma GCC diagnostic ignored "-Wpsabi"
#define SHELLSEG_LANES_INLINE inline __attribute__((always_inline))

typedef double Double2 __attribute__((vector_size(2 * sizeof(double))));
typedef int64_t Index2 __attribute__((vector_size(2 * sizeof(int64_t))));
typedef double Double4 __attribute__((vector_size(4 * sizeof(double))));
typedef int64_t Index4 __attribute__((vector_size(4 * sizeof(int64_t))));

// D: N doubles, I: N 64-bit integers (comparison masks and point indices).
template <typename D, typename I, size_t N>
struct Lanes {
  static_assert(sizeof(D) == N * sizeof(double) && sizeof(I) == N * sizeof(int64_t),
                "lane types and count disagree");

  static SHELLSEG_LANES_INLINE D Load(const double* p) {
    D v;
    std::memcpy(&v, p, sizeof v);
    return v;
  }
  static SHELLSEG_LANES_INLINE I Load(const int64_t* p) {
    I v;
    std::memcpy(&v, p, sizeof v);
    return v;
  }
  static SHELLSEG_LANES_INLINE void Store(const D& v, double* p) { std::memcpy(p, &v, sizeof v); }
  static SHELLSEG_LANES_INLINE void Store(const I& v, int64_t* p) { std::memcpy(p, &v, sizeof v); }
  static SHELLSEG_LANES_INLINE D All(double v) {
    D out;
    for (size_t l = 0; l < N; ++l) out[l] = v;
    return out;
  }
  static SHELLSEG_LANES_INLINE I AllIndex(int64_t v) {
    I out;
    for (size_t l = 0; l < N; ++l) out[l] = v;
    return out;
  }
  static SHELLSEG_LANES_INLINE I Indices(size_t i) {
    I out;
    for (size_t l = 0; l < N; ++l) out[l] = static_cast<int64_t>(i + l);
    return out;
  }
  // mask ? a : b per lane (mask lanes all ones or all zeros, as comparisons give), with
  // bitwise operations, which GCC lowers well at any width.
  static SHELLSEG_LANES_INLINE I Select(const I& mask, const I& a, const I& b) {
    return (mask & a) | (~mask & b);
  }
  static SHELLSEG_LANES_INLINE D Select(const I& mask, const D& a, const D& b) {
    I ia, ib;
    std::memcpy(&ia, &a, sizeof ia);
    std::memcpy(&ib, &b, sizeof ib);
    const I r = Select(mask, ia, ib);
    D out;
    std::memcpy(&out, &r, sizeof out);
    return out;
  }
  // Squared distances of points i .. i + N - 1 to c: SquaredDistance(p_i, c).
  static SHELLSEG_LANES_INLINE D SquaredDistances(const SpreadSet& set, size_t i, const D& cx,
                                                  const D& cy, const D& cz) {
    const D dx = Load(&set.x[i]) - cx;
    const D dy = Load(&set.y[i]) - cy;
    const D dz = Load(&set.z[i]) - cz;
    return dx * dx + dy * dy + dz * dz;
  }
  // Among lanes holding (value, first index of it in that lane; -1 for none), the
  // smallest index of the value `better` prefers: the first such point of the whole
  // pass, since each lane kept the first of its own points.
  template <typename Better>
  static SHELLSEG_LANES_INLINE int Merge(const D& value, const I& index, Better better) {
    int best = -1;
    double best_value = 0;
    for (size_t l = 0; l < N; ++l) {
      if (index[l] < 0) continue;
      if (best < 0 || better(value[l], best_value) ||
          (value[l] == best_value && index[l] < best)) {
        best = static_cast<int>(index[l]);
        best_value = value[l];
      }
    }
    return best;
  }

  // One step of the farthest-point spread: dist[i] becomes min(dist[i], |p_i - c|^2)
  // and label[i] becomes `centre` where that is a strict decrease (`first`: every point
  // takes the distance to c and label `centre`), so that label[i] is the first of the
  // centres so far nearest to p_i. Returns the first point of positive area farthest
  // from every centre (dist > 0; -1 if none) and its squared distance in *far_d.
  static SHELLSEG_LANES_INLINE int SpreadStep(const SpreadSet& set, const Vec3& c,
                                              int64_t centre, bool first, double* dist,
                                              int64_t* label, double* far_d) {
    const D cx = All(c.x), cy = All(c.y), cz = All(c.z);
    const D zero = All(0.0);
    const I centre_lanes = AllIndex(centre);
    D far_value = zero;
    I far_index = AllIndex(-1);
    for (size_t i = 0; i < set.Padded(); i += N) {
      const D d = SquaredDistances(set, i, cx, cy, cz);
      D nearest = d;
      I nearest_label = centre_lanes;
      if (!first) {
        const D old = Load(&dist[i]);
        const I closer = d < old;
        nearest = Select(closer, d, old);
        nearest_label = Select(closer, centre_lanes, Load(&label[i]));
      }
      Store(nearest, &dist[i]);
      Store(nearest_label, &label[i]);
      const I farther = (Load(&set.area[i]) > zero) & (nearest > far_value);
      far_value = Select(farther, nearest, far_value);
      far_index = Select(farther, Indices(i), far_index);
    }
    const int far = Merge(far_value, far_index, [](double a, double b) { return a > b; });
    *far_d = far < 0 ? 0 : dist[far];
    return far;
  }

  // label[i]: the first of the centres nearest to p_i (every point, whatever its area).
  static SHELLSEG_LANES_INLINE void NearestCentres(const SpreadSet& set, const Vec3* centres,
                                                   size_t count, int64_t* label) {
    const D none = All(std::numeric_limits<double>::max());
    for (size_t i = 0; i < set.Padded(); i += N) {
      D best = none;
      I best_label = AllIndex(0);
      for (size_t k = 0; k < count; ++k) {
        const D d =
            SquaredDistances(set, i, All(centres[k].x), All(centres[k].y), All(centres[k].z));
        const I closer = d < best;
        best = Select(closer, d, best);
        best_label = Select(closer, AllIndex(static_cast<int64_t>(k)), best_label);
      }
      Store(best_label, &label[i]);
    }
  }

  // The first point of positive area nearest to t (-1 if none is nearer than the
  // largest double).
  static SHELLSEG_LANES_INLINE int NearestPoint(const SpreadSet& set, const Vec3& t) {
    const D tx = All(t.x), ty = All(t.y), tz = All(t.z);
    const D zero = All(0.0);
    D best = All(std::numeric_limits<double>::max());
    I best_index = AllIndex(-1);
    for (size_t i = 0; i < set.Padded(); i += N) {
      const D d = SquaredDistances(set, i, tx, ty, tz);
      const I nearer = (Load(&set.area[i]) > zero) & (d < best);
      best = Select(nearer, d, best);
      best_index = Select(nearer, Indices(i), best_index);
    }
    return Merge(best, best_index, [](double a, double b) { return a < b; });
  }

  // out[j] = NearestPoint(set, targets[j]) for j < M, in one pass over the points: each
  // target keeps its own lanes, comparisons and merge, so every answer is NearestPoint's.
  template <size_t M>
  static SHELLSEG_LANES_INLINE void NearestPointsOf(const SpreadSet& set, const Vec3* targets,
                                                    int* out) {
    const D zero = All(0.0);
    D tx[M], ty[M], tz[M], best[M];
    I best_index[M];
    for (size_t j = 0; j < M; ++j) {
      tx[j] = All(targets[j].x);
      ty[j] = All(targets[j].y);
      tz[j] = All(targets[j].z);
      best[j] = All(std::numeric_limits<double>::max());
      best_index[j] = AllIndex(-1);
    }
    for (size_t i = 0; i < set.Padded(); i += N) {
      const D x = Load(&set.x[i]), y = Load(&set.y[i]), z = Load(&set.z[i]);
      const I positive = Load(&set.area[i]) > zero;
      const I indices = Indices(i);
      for (size_t j = 0; j < M; ++j) {
        const D dx = x - tx[j], dy = y - ty[j], dz = z - tz[j];
        const D d = dx * dx + dy * dy + dz * dz;
        const I nearer = positive & (d < best[j]);
        best[j] = Select(nearer, d, best[j]);
        best_index[j] = Select(nearer, indices, best_index[j]);
      }
    }
    for (size_t j = 0; j < M; ++j) {
      out[j] = Merge(best[j], best_index[j], [](double a, double b) { return a < b; });
    }
  }
  // NearestPoint of `count` targets, up to four per pass.
  static SHELLSEG_LANES_INLINE void NearestPoints(const SpreadSet& set, const Vec3* targets,
                                                  size_t count, int* out) {
    for (; count >= 4; count -= 4, targets += 4, out += 4) NearestPointsOf<4>(set, targets, out);
    switch (count) {
      case 3: NearestPointsOf<3>(set, targets, out); break;
      case 2: NearestPointsOf<2>(set, targets, out); break;
      case 1: NearestPointsOf<1>(set, targets, out); break;
      default: break;
    }
  }
};
static_assert(kPadLanes % 2 == 0 && kPadLanes % 4 == 0, "padding must fit every lane count");

// The kernels of one instruction set, as plain function pointers.
struct SpreadKernels {
  int (*spread_step)(const SpreadSet&, const Vec3&, int64_t, bool, double*, int64_t*, double*);
  void (*nearest_centres)(const SpreadSet&, const Vec3*, size_t, int64_t*);
  int (*nearest_point)(const SpreadSet&, const Vec3&);
  void (*nearest_points)(const SpreadSet&, const Vec3*, size_t, int*);
};

int SpreadStep2(const SpreadSet& set, const Vec3& c, int64_t centre, bool first, double* dist,
                int64_t* label, double* far_d) {
  return Lanes<Double2, Index2, 2>::SpreadStep(set, c, centre, first, dist, label, far_d);
}
void NearestCentres2(const SpreadSet& set, const Vec3* centres, size_t count, int64_t* label) {
  Lanes<Double2, Index2, 2>::NearestCentres(set, centres, count, label);
}
int NearestPoint2(const SpreadSet& set, const Vec3& t) { return Lanes<Double2, Index2, 2>::NearestPoint(set, t); }
void NearestPoints2(const SpreadSet& set, const Vec3* targets, size_t count, int* out) {
  Lanes<Double2, Index2, 2>::NearestPoints(set, targets, count, out);
}

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define SHELLSEG_HAVE_AVX2_KERNELS 1
__attribute__((target("avx2"))) int SpreadStep4(const SpreadSet& set, const Vec3& c,
                                                int64_t centre, bool first, double* dist,
                                                int64_t* label, double* far_d) {
  return Lanes<Double4, Index4, 4>::SpreadStep(set, c, centre, first, dist, label, far_d);
}
__attribute__((target("avx2"))) void NearestCentres4(const SpreadSet& set, const Vec3* centres,
                                                     size_t count, int64_t* label) {
  Lanes<Double4, Index4, 4>::NearestCentres(set, centres, count, label);
}
__attribute__((target("avx2"))) int NearestPoint4(const SpreadSet& set, const Vec3& t) {
  return Lanes<Double4, Index4, 4>::NearestPoint(set, t);
}
__attribute__((target("avx2"))) void NearestPoints4(const SpreadSet& set, const Vec3* targets,
                                                    size_t count, int* out) {
  Lanes<Double4, Index4, 4>::NearestPoints(set, targets, count, out);
}
#endif

const SpreadKernels& ChosenSpreadKernels() {
  static const SpreadKernels kernels = [] {
#ifdef SHELLSEG_HAVE_AVX2_KERNELS
    if (__builtin_cpu_supports("avx2")) {
      return SpreadKernels{SpreadStep4, NearestCentres4, NearestPoint4, NearestPoints4};
    }
#endif
    return SpreadKernels{SpreadStep2, NearestCentres2, NearestPoint2, NearestPoints2};
  }();
  return kernels;
}

FaceSample MakeSample(const gp_Pnt& p, const Vec3& n, double weight) {
  FaceSample s;
  s.point = ToVec(p);
  s.normal = n;
  s.theta_deg = AngleDeg(n, Vec3{0, 0, 1});
  s.weight = weight;
  return s;
}

}  // namespace

const char* SurfaceKindName(SurfaceKind k) {
  switch (k) {
    case SurfaceKind::kPlane: return "PLANE";
    case SurfaceKind::kCylinder: return "CYLINDER";
    case SurfaceKind::kCone: return "CONE";
    case SurfaceKind::kSphere: return "SPHERE";
    case SurfaceKind::kTorus: return "TORUS";
    case SurfaceKind::kBSpline: return "BSPLINE";
    case SurfaceKind::kBezier: return "BEZIER";
    case SurfaceKind::kRevolution: return "REVOLUTION";
    case SurfaceKind::kExtrusion: return "EXTRUSION";
    case SurfaceKind::kOffset: return "OFFSET";
    case SurfaceKind::kOther: return "OTHER";
  }
  return "OTHER";
}

// The parameters of the grid BndLib_AddSurface bounds a B-spline face by when its UV
// bounds run past the surface's: twice the points of a span's basis per span, 50 at most
// each way, spaced as BndLib spaces them.
void BndLibGrid(const Geom_BSplineSurface& spline, double u0, double u1, double v0, double v1,
                std::vector<double>* us, std::vector<double>* vs) {
  const int nu = std::min(50, 2 * (spline.UDegree() + 1) * (spline.NbUKnots() - 1));
  const int nv = std::min(50, 2 * (spline.VDegree() + 1) * (spline.NbVKnots() - 1));
  us->resize(nu);
  vs->resize(nv);
  for (int i = 1; i <= nu; ++i) (*us)[i - 1] = u0 + ((u1 - u0) * (i - 1) / (nu - 1));
  for (int j = 1; j <= nv; ++j) (*vs)[j - 1] = v0 + ((v1 - v0) * (j - 1) / (nv - 1));
}

// BndLib_AddSurface::Add(surface, tol, *box) (see model.h). Where the face's UV bounds run past a
// B-spline surface's own (pcurves often overshoot them by a hair), BndLib bounds the
// face by a grid of surface points in row order, and the evaluator, which caches one
// knot span at a time, rebuilds its cache at nearly every point; this evaluates the
// same grid (the same sample counts and parameters) span by span. A box is the same
// whatever order its points come in, and a cached evaluation depends on the point
// alone. Everything else is BndLib's own.
void AddSurfaceToBox(const BRepAdaptor_Surface& surface, double tol, Bnd_Box* box) {
  const double u0 = surface.FirstUParameter(), u1 = surface.LastUParameter();
  const double v0 = surface.FirstVParameter(), v1 = surface.LastVParameter();
  if (surface.GetType() != GeomAbs_BSplineSurface || Precision::IsInfinite(u0) ||
      Precision::IsInfinite(u1) || Precision::IsInfinite(v0) || Precision::IsInfinite(v1)) {
    BndLib_AddSurface::Add(surface, tol, *box);
    return;
  }
  // The surface in its own frame (knots, degrees and bounds do not move; the
  // adaptor's BSpline() would copy it transformed).
  const Handle(Geom_BSplineSurface) spline = surface.Surface().BSpline();
  double su0, su1, sv0, sv1;
  spline->Bounds(su0, su1, sv0, sv1);
  const double ptol = Precision::Parametric(Precision::Confusion());
  const bool outside = (u0 - su0) < -ptol || (v0 - sv0) < -ptol || (u1 - su1) > ptol ||
                       (v1 - sv1) > ptol;
  if (!outside) {
    BndLib_AddSurface::Add(surface, tol, *box);  // the poles of the spans covered
    return;
  }
  std::vector<double> us, vs;
  BndLibGrid(*spline, u0, u1, v0, v1, &us, &vs);
  // Runs of consecutive samples in one knot span (any grouping gives the same box; this
  // one keeps the evaluator's cache).
  auto runs = [](const std::vector<double>& params, const TColStd_Array1OfReal& knots) {
    std::vector<std::pair<int, int>> out;  // [first, last) sample index
    int span_of_run = -1;
    for (int k = 0; k < static_cast<int>(params.size()); ++k) {
      int span = knots.Lower();
      while (span < knots.Upper() && params[k] >= knots(span + 1)) ++span;
      if (out.empty() || span != span_of_run) {
        out.push_back({k, k + 1});
        span_of_run = span;
      } else {
        out.back().second = k + 1;
      }
    }
    return out;
  };
  const std::vector<std::pair<int, int>> u_runs = runs(us, spline->UKnots());
  const std::vector<std::pair<int, int>> v_runs = runs(vs, spline->VKnots());
  gp_Pnt p;
  for (const auto& [ui0, ui1] : u_runs) {
    for (const auto& [vj0, vj1] : v_runs) {
      for (int i = ui0; i < ui1; ++i) {
        for (int j = vj0; j < vj1; ++j) {
          surface.D0(us[i], vs[j], p);
          box->Add(p);
        }
      }
    }
  }
  box->Enlarge(tol);
}

// Whether AddSurfaceToBox(surface, tol, box) would leave `box` as it is, known without
// bounding the whole face. A box is the min/max of the points added and the largest gap,
// so a face adds nothing when every point it would add lies within the box's extent (its
// gap aside) and tol within its gap. A B-spline face within its surface's own bounds is
// bounded by BndLib by the poles of the knot spans it covers (a subset of the surface's
// poles, moved by the face's location as BRepAdaptor_Surface::BSpline() moves them).
// One whose UV bounds run past the surface's is bounded by a grid of surface points: those
// at parameters inside the surface's bounds lie in the poles' convex hull (a B-spline
// point is a convex combination of its poles, weights being positive), so within the
// poles' box up to the evaluation's rounding, which the margin covers (1e-10 of the
// coordinates, some 1e5 times any rounding); those outside are evaluated as the grid
// evaluates them (the same parameters, the same call) and compared exactly. Any other
// face answers false (it has to be bounded).
bool BSplineHullWithinBox(const BRepAdaptor_Surface& surface, double tol, const Bnd_Box& box) {
  if (box.IsVoid() || box.IsOpen() || tol > box.GetGap()) return false;
  if (surface.GetType() != GeomAbs_BSplineSurface) return false;
  const double u0 = surface.FirstUParameter(), u1 = surface.LastUParameter();
  const double v0 = surface.FirstVParameter(), v1 = surface.LastVParameter();
  if (Precision::IsInfinite(u0) || Precision::IsInfinite(u1) || Precision::IsInfinite(v0) ||
      Precision::IsInfinite(v1)) {
    return false;
  }
  const Handle(Geom_BSplineSurface) spline = surface.Surface().BSpline();
  double su0, su1, sv0, sv1;
  spline->Bounds(su0, su1, sv0, sv1);
  const double ptol = Precision::Parametric(Precision::Confusion());
  const bool grid =
      (u0 - su0) < -ptol || (v0 - sv0) < -ptol || (u1 - su1) > ptol || (v1 - sv1) > ptol;
  // The extent without the gap: Get() returns it widened by the gap.
  Bnd_Box extent = box;
  extent.SetGap(0.0);
  double x0, y0, z0, x1, y1, z1;
  extent.Get(x0, y0, z0, x1, y1, z1);
  auto within = [&](const gp_Pnt& p, double margin) {
    return x0 + margin <= p.X() && p.X() <= x1 - margin && y0 + margin <= p.Y() &&
           p.Y() <= y1 - margin && z0 + margin <= p.Z() && p.Z() <= z1 - margin;
  };
  double margin = 0;
  if (grid) {
    const double reach = std::max({std::abs(x0), std::abs(x1), std::abs(y0), std::abs(y1),
                                   std::abs(z0), std::abs(z1), x1 - x0, y1 - y0, z1 - z0});
    margin = 1e-10 * reach;
  }
  const gp_Trsf& trsf = surface.Trsf();
  const bool moved = trsf.Form() != gp_Identity;
  const TColgp_Array2OfPnt& poles = spline->Poles();
  for (int i = poles.LowerRow(); i <= poles.UpperRow(); ++i) {
    for (int j = poles.LowerCol(); j <= poles.UpperCol(); ++j) {
      if (!within(moved ? poles(i, j).Transformed(trsf) : poles(i, j), margin)) return false;
    }
  }
  if (!grid) return true;
  std::vector<double> us, vs;
  BndLibGrid(*spline, u0, u1, v0, v1, &us, &vs);
  auto inside = [](double t, double lo, double hi) { return lo <= t && t <= hi; };
  gp_Pnt p;
  for (double u : us) {
    const bool u_inside = inside(u, su0, su1);
    for (double v : vs) {
      if (u_inside && inside(v, sv0, sv1)) continue;  // in the poles' hull
      surface.D0(u, v, p);
      if (!within(p, 0.0)) return false;
    }
  }
  return true;
}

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
    Bnd_Box bb;
    AddExactBox(&bb);
    if (bb.IsVoid()) return absl::InvalidArgumentError("solid has an empty bounding box");
    double x0, y0, z0, x1, y1, z1;
    bb.Get(x0, y0, z0, x1, y1, z1);
    model_->box_.Add(Vec3{x0, y0, z0});
    model_->box_.Add(Vec3{x1, y1, z1});
    diag_ = std::max(model_->box_.Diagonal(), 1e-9);

    BuildVertices();
    BuildFaceTopology();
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
  void MapSubShapes(const TopoDS_Shape& shape) {
    switch (shape.ShapeType()) {
      case TopAbs_FACE:
        face_map_.Add(shape);
        break;
      case TopAbs_EDGE: {
        const int before = edge_map_.Extent();
        if (edge_map_.Add(shape) <= before) return;
        break;
      }
      case TopAbs_VERTEX:
        vertex_map_.Add(shape);
        return;
      default:
        break;
    }
    for (TopoDS_Iterator it(shape); it.More(); it.Next()) MapSubShapes(it.Value());
  }

  // BRepBndLib::Add(shape, box, /*useTriangulation=*/false), the same OCCT calls on the
  // same faces, edges and vertices (a box only grows, so visiting a face shared by two
  // shells once gives the same box), keeping each curved face's UV bounds: the
  // restricted adaptor it builds bounds every pcurve of the face, which fillet
  // recognition needed again.
  void AddExactBox(Bnd_Box* box) {
    BRepAdaptor_Surface surface;
    BRepAdaptor_Curve curve;
    std::vector<int> hull_faces;  // B-spline faces, bounded after everything else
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
      // A plane's edges (the explorer's, see FaceEdges); curved faces need none.
      const bool plane = surface.GetType() == GeomAbs_Plane;
      if (plane) FaceEdges(face, &face_edges_);
      if (!plane || face_edges_.empty()) {
        // BRepAdaptor_Surface(face, true): the surface loaded with the face's UV bounds.
        double u0, u1, v0, v1;
        if (FaceUVBounds(face, &u0, &u1, &v0, &v1, &face_edges_)) {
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
        } else {
          AddSurfaceToBox(surface, BRep_Tool::Tolerance(face), box);
        }
        continue;
      }
      // A plane is bounded by its edges' 3D curves.
      for (const TopoDS_Edge& edge : face_edges_) {
        if (!BRep_Tool::IsGeometric(edge)) continue;
        curve.Initialize(edge);
        BndLib_Add3dCurve::Add(curve, BRep_Tool::Tolerance(edge), *box);
      }
      box->Enlarge(BRep_Tool::Tolerance(face));
    }
    // Edges outside faces and vertices outside edges (none in a solid read from STEP).
    for (TopExp_Explorer ex(model_->shape_, TopAbs_EDGE, TopAbs_FACE); ex.More(); ex.Next()) {
      const TopoDS_Edge& edge = TopoDS::Edge(ex.Current());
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
    for (TopExp_Explorer ex(model_->shape_, TopAbs_VERTEX, TopAbs_EDGE); ex.More(); ex.Next()) {
      const TopoDS_Vertex& vertex = TopoDS::Vertex(ex.Current());
      box->Add(BRep_Tool::Pnt(vertex));
      box->Enlarge(BRep_Tool::Tolerance(vertex));
    }
    // The B-spline faces last (a box is the same in any order): most lie inside the box
    // of the rest, and their poles show it without BndLib's copy of the surface or its
    // grid of surface points.
    for (int fi : hull_faces) {
      const TopoDS_Face& face = model_->occ_faces_[fi];
      const FaceInfo& info = model_->faces_[fi];
      TopLoc_Location surface_location;
      const Handle(Geom_Surface)& geometry = BRep_Tool::Surface(face, surface_location);
      surface.Initialize(face, /*Restriction=*/false);
      surface.ChangeSurface().Load(geometry, info.u_min, info.u_max, info.v_min, info.v_max);
      const double tol = BRep_Tool::Tolerance(face);
      if (BSplineHullWithinBox(surface, tol, *box)) continue;
      AddSurfaceToBox(surface, tol, box);
    }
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
    edge_orientation_.resize(nf);
    adaptors_.resize(nf);
    // The vertices of each edge (in TopoDS_Iterator order, at most two), looked up in
    // the vertex map once per edge rather than once per use: -1 not looked up yet.
    const int ne = edge_map_.Extent();
    std::vector<std::array<int, 2>> edge_vertices(ne, {-1, -1});
    std::vector<int> edge_vertex_count(ne, -1);
    std::vector<int> vertex_uses;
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
      for (TopoDS_Iterator wit(face); wit.More(); wit.Next()) {
        if (wit.Value().ShapeType() != TopAbs_WIRE) {
          plain = false;
          continue;
        }
        std::vector<int> loop;
        // Iterating the wire with the composed orientation gives each edge's use in
        // the face (TopoDS_Iterator composes by default).
        for (TopoDS_Iterator eit(wit.Value()); eit.More(); eit.Next()) {
          if (eit.Value().ShapeType() != TopAbs_EDGE) {
            plain = false;
            continue;
          }
          const int e = edge_map_.FindIndex(eit.Value()) - 1;
          if (e < 0) {
            plain = false;
            continue;
          }
          if (plain && edge_vertex_count[e] < 0) {
            int count = 0;
            for (TopoDS_Iterator vit(eit.Value()); vit.More(); vit.Next()) {
              if (count == 2 || vit.Value().ShapeType() != TopAbs_VERTEX) {
                count = 3;
                break;
              }
              edge_vertices[e][count++] = vertex_map_.FindIndex(vit.Value()) - 1;
            }
            edge_vertex_count[e] = count;
          }
          if (plain && edge_vertex_count[e] > 2) plain = false;
          if (plain) {
            for (int k = 0; k < edge_vertex_count[e]; ++k) vertex_uses.push_back(edge_vertices[e][k]);
          }
          edge_orientation_[fi].push_back({e, eit.Value().Orientation()});
          if (std::find(loop.begin(), loop.end(), e) == loop.end()) loop.push_back(e);
        }
        if (wit.Value().IsSame(outer)) {
          info.outer_loop = loop;
        } else {
          info.inner_loops.push_back(loop);
        }
        for (int e : loop) {
          if (std::find(info.edges.begin(), info.edges.end(), e) == info.edges.end()) {
            info.edges.push_back(e);
          }
        }
      }
      const auto add_vertex = [&](int v) {
        if (v >= 0 && std::find(info.vertices.begin(), info.vertices.end(), v) ==
                          info.vertices.end()) {
          info.vertices.push_back(v);
          model_->vertex_faces_[v].push_back(fi);
        }
      };
      if (plain) {
        for (int v : vertex_uses) add_vertex(v);
      } else {
        for (TopExp_Explorer ex(face, TopAbs_VERTEX); ex.More(); ex.Next()) {
          add_vertex(vertex_map_.FindIndex(ex.Current()) - 1);
        }
      }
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
    std::vector<std::vector<int>> edge_faces(ne);
    for (int fi = 0; fi < static_cast<int>(model_->faces_.size()); ++fi) {
      for (int e : model_->faces_[fi].edges) edge_faces[e].push_back(fi);
    }
    // Orientation of each edge as face0 (its lowest-index face) uses it, composed with
    // the face's own orientation (what TopExp_Explorer returns): the first use in that
    // face's wires. Looked up per edge, a scan of face0's uses was O(E^2) on a face
    // with E edges (a floor carrying hundreds of hole loops).
    orientation_in_face0_.assign(ne, TopAbs_FORWARD);
    std::vector<char> orientation_known(ne, 0);
    for (int fi = 0; fi < static_cast<int>(edge_orientation_.size()); ++fi) {
      for (const auto& [e, orientation] : edge_orientation_[fi]) {
        if (orientation_known[e] || edge_faces[e].empty() || edge_faces[e][0] != fi) continue;
        orientation_in_face0_[e] = orientation;
        orientation_known[e] = 1;
      }
    }
    for (int ei = 0; ei < ne; ++ei) {
      const TopoDS_Edge& edge = model_->occ_edges_[ei];
      EdgeInfo& info = model_->edges_[ei];
      TopoDS_Vertex v0, v1;
      TopExp::Vertices(edge, v0, v1);
      if (!v0.IsNull()) info.vertex0 = vertex_map_.FindIndex(v0) - 1;
      if (!v1.IsNull()) info.vertex1 = vertex_map_.FindIndex(v1) - 1;
      info.is_degenerate = BRep_Tool::Degenerated(edge);
      const std::vector<int>& fs = edge_faces[ei];
      if (!fs.empty()) info.face0 = fs[0];
      if (fs.size() >= 2) info.face1 = fs[1];
      if (fs.size() == 1 && BRep_Tool::IsClosed(edge, model_->occ_faces_[fs[0]])) {
        info.face1 = fs[0];
      }
      info.is_seam = info.face0 >= 0 && info.face0 == info.face1;
      if (info.is_degenerate) continue;
      try {
        BRepAdaptor_Curve curve(edge);
        info.length = CurveLength(curve);
        const double mid = 0.5 * (curve.FirstParameter() + curve.LastParameter());
        info.midpoint = ToVec(curve.Value(mid));
        if (info.face0 >= 0 && info.face1 >= 0 && !info.is_seam) MeasureDihedral(ei, curve);
      } catch (const Standard_Failure&) {
        // Leave the edge as G0/smooth with zero length; the recognizer treats it as
        // a plain adjacency. Such edges are rare (broken pcurves) and are counted.
        ++bad_edges_;
      }
    }
    // Adjacency from the edge table (seams and free edges excluded).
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
    // A straight edge between two planes has the same normals and tangent at every
    // point (a line's D1 is its direction wherever it is evaluated), so every sample
    // below would measure the same angle and vote the same way: one stands for all
    // (the angle, the winning side and hence the verdicts are the same).
    const bool uniform = plane0 && plane1 && curve.GetType() == GeomAbs_Line;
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
      // Two faces of a valid solid never fold back onto each other across an edge: a
      // near-opposite pair of normals is a failed evaluation (a singular point of an
      // offset surface, a pcurve run off its face), not a measurement.
      if (angle > 175.0) return;
      out.measured = true;
      out.angle = angle;
      out.side = n1.Dot(n0.Cross(t0));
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
    // The file's regularity flag of the edge between the two faces; Continuity answers
    // C0 where the file records none (the same search as HasContinuity, done once).
    const GeomAbs_Shape c = BRep_Tool::Continuity(edge, f0, f1);
    if (c != GeomAbs_C0) {
      info.continuity_from_file = true;
      // A file's G1/G2 flag is trusted only where the measurement agrees it is tangent.
      if (info.convexity == EdgeConvexity::kSmooth) {
        info.continuity = (c == GeomAbs_G1 || c == GeomAbs_C1) ? Continuity::kG1
                                                                 : Continuity::kG2;
      }
    }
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
    for (int fi = 0; fi < static_cast<int>(model_->faces_.size()); ++fi) {
      const TopoDS_Face& face = model_->occ_faces_[fi];
      FaceInfo& info = model_->faces_[fi];
      try {
        const BRepAdaptor_Surface& surf = SurfaceOf(fi);
        // 1e-6 of the part: far below any feature, above STEP's coordinate noise.
        gp_Ax1 fitted_axis;
        double fitted_radius = 0;
        info.surface = KindOfGeometry(surf, 1e-6 * diag_, &fitted_axis, &fitted_radius);
        FillAnalytic(surf, &info);
        if (info.surface == SurfaceKind::kCylinder && !info.has_axis) {
          info.has_axis = true;
          info.axis_origin = ToVec(fitted_axis.Location());
          info.axis_dir = ToVec(fitted_axis.Direction());
          info.radius = fitted_radius;
        }
        const absl::Span<Candidate> candidates = AppendTriangles(fi, &mesh, &info.box);
        // Area and centroid from the tessellation: within the deflection of the exact
        // values, and a hundred times cheaper than Gauss integration on B-splines.
        double area = 0;
        Vec3 weighted;
        for (const Candidate& c : candidates) {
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
        ChooseSamples(face, surf, candidates, &info);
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

  struct Candidate {
    double u, v;   // parameters of a triangle's centroid (NaN: not known yet)
    Vec3 point;    // the triangle centroid (on the mesh)
    double area;
    Vec3 a, b, c;  // the triangle's corners
    // Parameters of the corners a, b, c (meshed triangles with UV nodes): where the
    // projection of a piece of the triangle starts.
    double ua = 0, va = 0, ub = 0, vb = 0, uc = 0, vc = 0;
    bool has_corner_uv = false;
  };

  // Whether p (in the triangle's plane, up to tol) lies inside the triangle.
  static bool InTriangle(const Candidate& t, const Vec3& p, double tol) {
    const Vec3 n = (t.b - t.a).Cross(t.c - t.a);
    const double nn = n.Dot(n);
    if (nn <= 0) return false;
    if (std::abs((p - t.a).Dot(n)) > tol * std::sqrt(nn)) return false;
    const double w0 = (t.b - p).Cross(t.c - p).Dot(n) / nn;
    const double w1 = (t.c - p).Cross(t.a - p).Dot(n) / nn;
    return w0 >= 0 && w1 >= 0 && w0 + w1 <= 1;
  }

  // The face's triangles appended to the mesh (positions in single precision, indices,
  // face of each triangle) and, per triangle, its spread candidate, returned over
  // scratch that the next call overwrites; the face's box grows by its nodes. Arrays
  // are sized once per face and written in place.
  absl::Span<Candidate> AppendTriangles(int fi, Mesh* mesh, Box3* box) {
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
    nodes_.resize(node_count);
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
      uv_nodes_.resize(node_count);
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
    const absl::Span<Candidate> out(candidates_.data(), triangle_count);
    for (int t = 1; t <= triangle_count; ++t) {
      int a, b, c;
      tri->Triangle(t).Get(a, b, c);
      *index++ = base + a - 1;
      *index++ = base + b - 1;
      *index++ = base + c - 1;
      const gp_XYZ& pa = nodes_[a - 1];
      const gp_XYZ& pb = nodes_[b - 1];
      const gp_XYZ& pc = nodes_[c - 1];
      Candidate& cand = out[t - 1];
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

  // The candidates with every triangle larger than max_area cut into k x k similar
  // pieces (their centroids; parameters are projected when a piece is chosen), into
  // *out. At most 8 x 8 pieces per triangle and about 512 candidates per face.
  static void Refined(absl::Span<const Candidate> cands, double max_area, SpreadSet* out,
                      std::vector<int>* cuts) {
    // Each triangle's cut first (1: kept whole; k: k x k pieces), so that the set is
    // sized once and filled in place.
    const bool refine = max_area > 0 && cands.size() < 512;
    cuts->assign(cands.size(), 1);
    size_t count = 0;
    for (size_t ti = 0; ti < cands.size(); ++ti) {
      int k = 1;
      if (refine && cands[ti].area > max_area) {
        k = std::min(8, static_cast<int>(std::ceil(std::sqrt(cands[ti].area / max_area))));
      }
      if (count + cands.size() > 512) k = 1;
      (*cuts)[ti] = k;
      count += static_cast<size_t>(k) * k;
    }
    out->Reset(count);
    size_t next = 0;
    for (int ti = 0; ti < static_cast<int>(cands.size()); ++ti) {
      const Candidate& t = cands[ti];
      const int k = (*cuts)[ti];
      if (k == 1) {
        out->Set(next++, t.point, t.area, ti, false, 0, 0);
        continue;
      }
      const Vec3 du = (t.b - t.a) * (1.0 / k), dv = (t.c - t.a) * (1.0 / k);
      const double area = t.area / (k * k);
      auto piece = [&](const Vec3& a, const Vec3& b, const Vec3& c, double s, double r) {
        out->Set(next++, (a + b + c) * (1.0 / 3.0), area, ti, true, s, r);
      };
      for (int i = 0; i < k; ++i) {
        for (int j = 0; i + j < k; ++j) {
          const Vec3 o = t.a + du * i + dv * j;
          piece(o, o + du, o + dv, (i + 1.0 / 3) / k, (j + 1.0 / 3) / k);  // upright piece
          if (i + j + 1 < k) {
            piece(o + du, o + du + dv, o + dv, (i + 2.0 / 3) / k, (j + 2.0 / 3) / k);
          }
        }
      }
    }
  }

  // Primary sample: the area centroid when it projects inside the face, else the
  // triangle centroid nearest to it. Further samples: farthest-point spread over the
  // triangles, each weighted by the area of the triangles nearest to it.
  void ChooseSamples(const TopoDS_Face& face, const BRepAdaptor_Surface& surf,
                     absl::Span<Candidate> cands, FaceInfo* info) {
    const bool reversed = face.Orientation() == TopAbs_REVERSED;
    const double tol = 1e-7 * diag_ + BRep_Tool::Tolerance(face);
    Handle(ShapeAnalysis_Surface) sas;
    TopLoc_Location loc;
    // Parameters of the surface point nearest to p, for triangulations without UV nodes
    // (BRepMesh always stores them).
    auto uv_of = [&](const Vec3& p) {
      // The surface in the face's own frame (the two-argument BRep_Tool::Surface; the
      // one-argument form returns it already moved by the location), the point taken there.
      if (sas.IsNull()) sas = new ShapeAnalysis_Surface(BRep_Tool::Surface(face, loc));
      gp_Pnt q(p.x, p.y, p.z);
      if (!loc.IsIdentity()) q.Transform(loc.Transformation().Inverted());
      return sas->ValueOfUV(q, tol);
    };
    for (Candidate& c : cands) {
      if (std::isnan(c.u)) {
        const gp_Pnt2d uv = uv_of(c.point);
        c.u = uv.X();
        c.v = uv.Y();
      }
    }

    // The area centroid, if it lies on the face. On a plane that is decided exactly by
    // the tessellation (planar faces are meshed without deviation); a curved face's
    // centroid lies off its surface, so its nearest on-face point is taken below.
    bool have_primary = false;
    if (surf.GetType() == GeomAbs_Plane && !cands.empty()) {
      for (const Candidate& c : cands) {
        if (!InTriangle(c, info->centroid, tol)) continue;
        double u = 0, v = 0;
        ElSLib::Parameters(surf.Plane(), gp_Pnt(info->centroid.x, info->centroid.y,
                                                info->centroid.z), u, v);
        gp_Pnt p;
        Vec3 n;
        if (OutwardNormal(surf, reversed, u, v, &p, &n)) {
          info->primary = MakeSample(p, n, 1.0);
          have_primary = true;
        }
        break;
      }
    }
    if (cands.empty()) {
      if (have_primary) info->samples.push_back(info->primary);
      return;
    }
    double total_area = 0;
    for (const Candidate& c : cands) total_area += c.area;
    auto sample_at = [&](double u, double v, double weight, FaceSample* s) {
      gp_Pnt p;
      Vec3 n;
      if (!OutwardNormal(surf, reversed, u, v, &p, &n)) return false;
      *s = MakeSample(p, n, weight);
      return true;
    };
    // A chosen spread point: its parent's parameters, or a piece's: the parent's corner
    // parameters interpolated at it, as a whole triangle's sample is taken at the mean
    // of its corners' parameters. The piece lies inside its triangle's parameter-space
    // triangle, so inside the meshed face; projecting its 3D centroid instead (Newton,
    // and on B-splines near C0 knots a whole-surface search) moved the point by less
    // than the mesh deflection and was a quarter of the face database on B-spline parts.
    const SpreadSet& spread = spread_;
    auto sample_at_spread = [&](size_t i, double weight, FaceSample* s) {
      const Candidate& t = cands[spread.parent[i]];
      if (!spread.piece[i]) return sample_at(t.u, t.v, weight, s);
      if (t.has_corner_uv) {
        const double ps = spread.s[i], pr = spread.r[i];
        return sample_at(t.ua + (t.ub - t.ua) * ps + (t.uc - t.ua) * pr,
                         t.va + (t.vb - t.va) * ps + (t.vc - t.va) * pr, weight, s);
      }
      const gp_Pnt2d uv = uv_of(spread.Point(i));
      return sample_at(uv.X(), uv.Y(), weight, s);
    };
    std::vector<int> chosen;  // spread index of every centre after the first
    Vec3 seed_point = info->centroid;
    if (!have_primary) {
      int best = -1;
      double best_d = std::numeric_limits<double>::max();
      for (int i = 0; i < static_cast<int>(cands.size()); ++i) {
        const double d = SquaredDistance(cands[i].point, info->centroid);
        if (cands[i].area > 0 && d < best_d) best_d = d, best = i;
      }
      if (best < 0) best = 0;
      if (sample_at(cands[best].u, cands[best].v, 1.0, &info->primary)) {
        FillCurvature(surf, cands[best].u, cands[best].v, info);
        have_primary = true;
        seed_point = cands[best].point;
      }
    }
    if (!have_primary) return;
    // Farthest-point spread over the triangles, the large ones cut into pieces first: a
    // plane meshed as a few big triangles would otherwise offer only their centroids,
    // the spread would pick the slivers at the corners and the centre sample would carry
    // nearly all the area (votes resting on one point).
    const int want = std::max(1, params_.samples_per_face);
    Refined(cands, total_area / (8.0 * want), &spread_, &spread_cuts_);
    const size_t n = spread.n;
    // Squared distances throughout: the same nearest and farthest choices as distances
    // (the square root is monotonic) without a square root per triangle and centre.
    // Each pass over the points also finds the farthest one for the next centre, and
    // keeps each point's nearest centre (the first of equally near ones) for the first
    // Lloyd step.
    std::vector<double>& dist = spread_dist_;
    std::vector<int64_t>& label = spread_label_;
    dist.resize(spread.Padded());
    label.resize(spread.Padded());
    double far_d = 0;
    const SpreadKernels& kernels = ChosenSpreadKernels();
    int far = kernels.spread_step(spread, seed_point, 0, /*first=*/true, dist.data(),
                                  label.data(), &far_d);
    const double min_spread = 1e-6 * diag_;
    std::vector<Vec3> centres = {seed_point};
    while (static_cast<int>(centres.size()) < want) {
      if (far < 0 || far_d < min_spread * min_spread) break;
      const Vec3 centre = spread.Point(far);
      chosen.push_back(far);
      centres.push_back(centre);
      far = kernels.spread_step(spread, centre, static_cast<int64_t>(centres.size() - 1),
                                /*first=*/false, dist.data(), label.data(), &far_d);
    }
    const size_t kc = centres.size();
    // Two Lloyd steps: each centre but the primary moves to the piece nearest to the area
    // centroid of the pieces it stands for, so samples sit inside their share of the face
    // rather than at its rim (where rays graze the neighbours).
    // `settled`: no centre moved in the last step, so `label` already holds the nearest
    // centre of every point for the centres as they are (after the spread passes, which
    // keep the first of equally near centres with the same strict comparisons as
    // nearest_centres, and after an assignment pass). A step from settled centres would
    // assign, sum and move exactly as the one before, and the final assignment would
    // repeat the last one: both are skipped, with the same labels, centres and shares.
    bool settled = false;
    std::vector<Vec3> sum(kc);
    std::vector<double> mass(kc);
    std::vector<Vec3>& targets = lloyd_targets_;
    std::vector<int>& target_of = lloyd_target_of_;
    std::vector<int>& nearest = lloyd_nearest_;
    for (int step = 0; step < 2 && kc > 1; ++step) {
      if (step > 0) {
        if (settled) break;
        kernels.nearest_centres(spread, centres.data(), kc, label.data());
      }
      // Per centre, sum += p a and mass += a over its pieces in index order, the four
      // as one vector (x, y, z, 1) a: the same products and sums (1 a is a exactly).
      lloyd_sums_.assign(kc, Double4{0, 0, 0, 0});
      Double4* acc = lloyd_sums_.data();
      for (size_t i = 0; i < n; ++i) {
        const Double4 p = {spread.x[i], spread.y[i], spread.z[i], 1.0};
        acc[label[i]] += p * spread.area[i];
      }
      for (size_t k = 0; k < kc; ++k) {
        sum[k] = Vec3{acc[k][0], acc[k][1], acc[k][2]};
        mass[k] = acc[k][3];
      }
      // The piece nearest to each centroid, every centroid in one pass over the pieces.
      std::vector<int> moved(kc, -1);
      targets.clear();
      target_of.clear();
      for (size_t k = 1; k < kc; ++k) {
        if (mass[k] <= 0) continue;
        targets.push_back(sum[k] * (1.0 / mass[k]));
        target_of.push_back(static_cast<int>(k));
      }
      nearest.resize(targets.size());
      kernels.nearest_points(spread, targets.data(), targets.size(), nearest.data());
      for (size_t j = 0; j < targets.size(); ++j) moved[target_of[j]] = nearest[j];
      settled = true;
      for (size_t k = 1; k < kc; ++k) {
        if (moved[k] < 0) continue;
        if (moved[k] != chosen[k - 1]) settled = false;
        chosen[k - 1] = moved[k];
        centres[k] = spread.Point(moved[k]);
      }
    }
    // Area share of each centre (nearest-centre assignment of triangles).
    if (kc > 1 && !settled) kernels.nearest_centres(spread, centres.data(), kc, label.data());
    std::vector<double> share(kc, 0.0);
    for (size_t i = 0; i < n; ++i) share[kc > 1 ? label[i] : 0] += spread.area[i];
    const double denom = total_area > 0 ? total_area : 1.0;
    info->primary.weight = share[0] / denom;
    info->samples.push_back(info->primary);
    for (size_t k = 1; k < kc; ++k) {
      FaceSample s;
      if (sample_at_spread(chosen[k - 1], share[k] / denom, &s)) info->samples.push_back(s);
    }
  }

  void FillCurvature(const BRepAdaptor_Surface& surf, double u, double v, FaceInfo* info) {
    BRepLProp_SLProps props(surf, u, v, 2, 1e-9);
    if (props.IsCurvatureDefined()) {
      const double k1 = std::abs(props.MinCurvature()), k2 = std::abs(props.MaxCurvature());
      info->min_curvature = std::min(k1, k2);
      info->max_curvature = std::max(k1, k2);
    }
  }

  // Lines and circles exactly; other curves by an 8-segment polyline (the edge's
  // length only weighs rules, so 1e-3 relative accuracy is plenty and numerical
  // integration over B-splines is not worth its cost: n chords of an arc turning by
  // theta fall short by about theta^2 / (24 n^2), 1e-3 at 70 degrees for 8; 16 segments
  // gave the same results over the corpus, the grids and the evaluation's families).
  static double CurveLength(const BRepAdaptor_Curve& c) {
    const double a = c.FirstParameter(), b = c.LastParameter();
    if (c.GetType() == GeomAbs_Line) return c.Value(a).Distance(c.Value(b));
    if (c.GetType() == GeomAbs_Circle) return c.Circle().Radius() * std::abs(b - a);
    constexpr int kSegments = 8;
    double len = 0;
    gp_Pnt prev = c.Value(a);
    for (int i = 1; i <= kSegments; ++i) {
      const gp_Pnt p = c.Value(a + (b - a) * i / kSegments);
      len += prev.Distance(p);
      prev = p;
    }
    return len;
  }

  const Params& params_;
  std::unique_ptr<Model> model_;
  // Per face, each use of an edge in its wires: (edge, orientation).
  std::vector<std::vector<std::pair<int, TopAbs_Orientation>>> edge_orientation_;
  std::vector<TopAbs_Orientation> orientation_in_face0_;  // per edge, see BuildEdges
  std::vector<std::unique_ptr<BRepAdaptor_Surface>> adaptors_;
  // Scratch of MeasureDihedral, kept between edges for its capacity.
  struct DihedralSample {
    bool measured = false;
    double angle = 0, side = 0;  // angle between the normals; face1's side across face0
  };
  std::vector<DihedralSample> samples_;
  // Scratch of ChooseSamples, kept between faces for its capacity.
  SpreadSet spread_;
  std::vector<double> spread_dist_;
  std::vector<int64_t> spread_label_;
  std::vector<int> spread_cuts_;
  std::vector<Double4> lloyd_sums_;  // per centre (sum of p a, sum of a) of a Lloyd step
  std::vector<Vec3> lloyd_targets_;  // the Lloyd step's centroids, their centres, answers
  std::vector<int> lloyd_target_of_, lloyd_nearest_;
  // Scratch of AppendTriangles and ChooseSamples, kept between faces; it only grows.
  std::vector<Candidate> candidates_;
  std::vector<gp_XYZ> nodes_;
  std::vector<gp_Pnt2d> uv_nodes_;
  std::vector<TopoDS_Edge> face_edges_;  // scratch of AddExactBox (FaceEdges)
  TopTools_IndexedMapOfShape face_map_, edge_map_, vertex_map_;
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

namespace {

// An axis-aligned box in a plane's (u, v) coordinates.
struct UVBox {
  double u0 = std::numeric_limits<double>::max(), v0 = std::numeric_limits<double>::max();
  double u1 = std::numeric_limits<double>::lowest(), v1 = std::numeric_limits<double>::lowest();
  void Add(double u, double v, double r = 0) {
    u0 = std::min(u0, u - r);
    v0 = std::min(v0, v - r);
    u1 = std::max(u1, u + r);
    v1 = std::max(v1, v + r);
  }
  // Holds `inner` with more than `margin` to spare on all four sides.
  bool StrictlyHolds(const UVBox& inner, double margin) const {
    return u0 < inner.u0 - margin && v0 < inner.v0 - margin && u1 > inner.u1 + margin &&
           v1 > inner.v1 + margin;
  }
};

// The (u, v) extents on `plane` of the conic arc c + cos t X + sin t Y, t in
// [first, last] (X, Y the axes scaled by the radii): the ends and each coordinate's
// stationary points inside the range. ElSLib's plane parameters are the dot products
// with the plane's axes, so this is the arc's orthogonal projection exactly.
UVBox ConicArcExtents(const gp_Pnt& centre, const gp_Vec& x, const gp_Vec& y, double first,
                      double last, const gp_Pln& plane) {
  const gp_Vec du(plane.XAxis().Direction()), dv(plane.YAxis().Direction());
  double cu = 0, cv = 0;
  ElSLib::Parameters(plane, centre, cu, cv);
  const double xu = x.Dot(du), yu = y.Dot(du), xv = x.Dot(dv), yv = y.Dot(dv);
  UVBox box;
  auto add = [&](double t) {
    box.Add(cu + std::cos(t) * xu + std::sin(t) * yu, cv + std::cos(t) * xv + std::sin(t) * yv);
  };
  add(first);
  add(last);
  for (double stationary : {std::atan2(yu, xu), std::atan2(yv, xv)}) {
    for (double t0 : {stationary, stationary + M_PI}) {
      // Every t0 + 2 pi k inside the arc.
      for (double t = t0 + 2 * M_PI * std::ceil((first - t0) / (2 * M_PI)); t <= last;
           t += 2 * M_PI) {
        add(t);
      }
    }
  }
  return box;
}

// Bounds of the UV box BRepTools::UVBounds gives wire `wire` of a planar face whose
// surface is `plane` (global frame): `inside` lies within it, `outside` contains it,
// both up to the rounding of the projections. That box is the union of the edges'
// pcurve boxes (BndLib_Add2dCurve, no tolerance: a line's or conic's extents, a
// B-spline's segment poles; a plane is neither periodic nor bounded, so nothing is
// clipped), and on a plane without a stored pcurve the pcurve is the 3D curve projected
// along the normal (BRep_Tool::CurveOnPlane). False when an edge is anything this does
// not bound (a stored pcurve, another curve type, no 3D curve, a scaled location): the
// caller then asks OCCT.
bool PlanarWireBounds(const TopoDS_Wire& wire, const Handle(Geom_Surface)& surface,
                      const TopLoc_Location& surface_location, const gp_Pln& plane,
                      UVBox* inside, UVBox* outside, double* extent) {
  const gp_Dir& normal = plane.Axis().Direction();
  for (TopExp_Explorer ex(wire, TopAbs_EDGE); ex.More(); ex.Next()) {
    const TopoDS_Edge& edge = TopoDS::Edge(ex.Current());
    if (BRep_Tool::Degenerated(edge)) return false;
    // A stored pcurve on this face (what BRep_Tool::CurveOnSurface looks up first) may
    // be any 2D curve: only the projected ones are known here.
    const auto* tedge = dynamic_cast<const BRep_TEdge*>(edge.TShape().get());
    if (tedge == nullptr) return false;
    const TopLoc_Location pcurve_location = surface_location.Predivided(edge.Location());
    for (BRep_ListIteratorOfListOfCurveRepresentation it(tedge->Curves()); it.More();
         it.Next()) {
      if (it.Value()->IsCurveOnSurface(surface, pcurve_location)) return false;
    }
    TopLoc_Location curve_location;
    double first = 0, last = 0;
    const Handle(Geom_Curve) curve = BRep_Tool::Curve(edge, curve_location, first, last);
    if (curve.IsNull() || !(first <= last)) return false;
    const gp_Trsf& to_global = curve_location.Transformation();
    if (std::abs(to_global.ScaleFactor() - 1.0) > 1e-12) return false;
    const GeomAdaptor_Curve adaptor(curve, first, last);
    auto add_point = [&](gp_Pnt p, UVBox* box, double grow) {
      p.Transform(to_global);
      double u = 0, v = 0;
      ElSLib::Parameters(plane, p, u, v);
      box->Add(u, v, grow);
      *extent = std::max({*extent, std::abs(p.X()), std::abs(p.Y()), std::abs(p.Z())});
    };
    switch (adaptor.GetType()) {
      case GeomAbs_Line:
        // Any form of a projected segment (a line, a degree-1 B-spline) is bounded by
        // its ends.
        for (double t : {first, last}) {
          add_point(adaptor.Value(t), inside, 0);
          add_point(adaptor.Value(t), outside, 0);
        }
        break;
      case GeomAbs_Circle:
      case GeomAbs_Ellipse: {
        gp_Ax2 axes;
        double a = 0, b = 0;
        if (adaptor.GetType() == GeomAbs_Circle) {
          const gp_Circ c = adaptor.Circle().Transformed(to_global);
          axes = c.Position();
          a = b = c.Radius();
        } else {
          const gp_Elips e = adaptor.Ellipse().Transformed(to_global);
          axes = e.Position();
          a = e.MajorRadius();
          b = e.MinorRadius();
        }
        if (last - first > 2 * M_PI + 1e-9) return false;
        const UVBox arc = ConicArcExtents(axes.Location(), gp_Vec(axes.XDirection()) * a,
                                          gp_Vec(axes.YDirection()) * b, first, last, plane);
        *extent = std::max({*extent, std::abs(axes.Location().X()) + a,
                            std::abs(axes.Location().Y()) + a,
                            std::abs(axes.Location().Z()) + a});
        inside->Add(arc.u0, arc.v0);
        inside->Add(arc.u1, arc.v1);
        // Square to the plane's normal, ProjLib keeps the conic (a 2D circle or ellipse
        // of the same parameter) and BndLib bounds its arc by these extents. Tilted, the
        // projection may come as a B-spline whose poles lie on polygons about the
        // conic: within twice the major radius for spans of up to 120 degrees.
        const bool square =
            gp_Vec(axes.Direction()).Crossed(gp_Vec(normal)).Magnitude() <= 1e-14;
        if (square) {
          outside->Add(arc.u0, arc.v0);
          outside->Add(arc.u1, arc.v1);
        } else {
          add_point(axes.Location(), outside, 2.0 * a);
        }
        break;
      }
      case GeomAbs_BSplineCurve:
      case GeomAbs_BezierCurve: {
        // Points of the curve are points of its projection.
        constexpr int kSamples = 8;
        for (int k = 0; k <= kSamples; ++k) {
          add_point(adaptor.Value(first + (last - first) * k / kSamples), inside, 0);
        }
        // The projection of a B-spline onto a plane is the B-spline of its projected
        // poles, and BndLib bounds a piece of a 2D B-spline by its segment's poles,
        // which lie in the hull of the poles whose spans the piece covers: inside their
        // box, grown by a thousandth of it and the edge's tolerance against any
        // approximation on the way.
        UVBox pole_box;
        if (adaptor.GetType() == GeomAbs_BezierCurve) {
          const Handle(Geom_BezierCurve) bezier = adaptor.Bezier();
          for (int i = 1; i <= bezier->NbPoles(); ++i) add_point(bezier->Pole(i), &pole_box, 0);
        } else {
          const Handle(Geom_BSplineCurve) spline = adaptor.BSpline();
          int lo = 1, hi = spline->NbPoles();
          if (!spline->IsPeriodic()) {
            // Flat knot span k carries poles k - degree .. k; the piece covers the
            // spans from first's to last's.
            int i1 = 0, i2 = 0, j1 = 0, j2 = 0;
            spline->LocateU(first, 0.0, i1, i2, /*WithKnotRepetition=*/true);
            spline->LocateU(last, 0.0, j1, j2, /*WithKnotRepetition=*/true);
            // One pole more on either side covers a parameter on a knot.
            lo = std::max(1, std::min(i1, i2) - spline->Degree() - 1);
            hi = std::min(spline->NbPoles(), std::max(j1, j2) + 1);
            if (lo > hi) lo = 1, hi = spline->NbPoles();
          }
          for (int i = lo; i <= hi; ++i) add_point(spline->Pole(i), &pole_box, 0);
        }
        const double slack =
            1e-3 * std::max(pole_box.u1 - pole_box.u0, pole_box.v1 - pole_box.v0) +
            BRep_Tool::Tolerance(edge);
        outside->Add(pole_box.u0, pole_box.v0, slack);
        outside->Add(pole_box.u1, pole_box.v1, slack);
        break;
      }
      default:
        return false;
    }
  }
  return true;
}

}  // namespace

// For a face of wires of edges (every face read from STEP) the two-level TopoDS_Iterator
// walk composes locations and orientations as the explorer does, without its stack
// allocation per face (a tenth of the part box's cost before this).
void FaceEdges(const TopoDS_Face& face, std::vector<TopoDS_Edge>* out) {
  out->clear();
  bool plain = true;
  for (TopoDS_Iterator wit(face); wit.More() && plain; wit.Next()) {
    if (wit.Value().ShapeType() != TopAbs_WIRE) {
      plain = false;
      break;
    }
    for (TopoDS_Iterator eit(wit.Value()); eit.More(); eit.Next()) {
      if (eit.Value().ShapeType() != TopAbs_EDGE) {
        plain = false;
        break;
      }
      out->push_back(TopoDS::Edge(eit.Value()));
    }
  }
  if (plain) return;
  out->clear();
  for (TopExp_Explorer ex(face, TopAbs_EDGE); ex.More(); ex.Next()) {
    out->push_back(TopoDS::Edge(ex.Current()));
  }
}

TopoDS_Wire OuterWireOf(const TopoDS_Face& face, bool* from_edges) {
  if (from_edges != nullptr) *from_edges = false;
  std::vector<TopoDS_Wire> wires;
  for (TopExp_Explorer ex(face, TopAbs_WIRE); ex.More(); ex.Next()) {
    wires.push_back(TopoDS::Wire(ex.Current()));
  }
  if (wires.size() < 2) return wires.empty() ? TopoDS_Wire() : wires[0];
  TopLoc_Location surface_location;
  const Handle(Geom_Surface)& surface = BRep_Tool::Surface(face, surface_location);
  const Handle(Geom_Plane) geom_plane = Handle(Geom_Plane)::DownCast(surface);
  if (geom_plane.IsNull() ||
      std::abs(surface_location.Transformation().ScaleFactor() - 1.0) > 1e-12) {
    return BRepTools::OuterWire(face);
  }
  const gp_Pln plane = geom_plane->Pln().Transformed(surface_location.Transformation());
  std::vector<UVBox> inside(wires.size()), outside(wires.size());
  double extent = 0;
  for (size_t w = 0; w < wires.size(); ++w) {
    if (!PlanarWireBounds(wires[w], surface, surface_location, plane, &inside[w],
                          &outside[w], &extent)) {
      return BRepTools::OuterWire(face);
    }
  }
  // OuterWire keeps the last wire whose box contains the kept one's (within
  // Precision::PConfusion()), so a wire whose box holds every other strictly, by more
  // than that and the rounding of the projections here and in OCCT, is what it returns
  // wherever that wire stands in the list. Otherwise (a hole touching the outer
  // boundary's extent, boxes too close to call) OCCT decides.
  const double margin = 1e-7 + 1e-9 * extent;
  for (size_t c = 0; c < wires.size(); ++c) {
    bool holds_all = true;
    for (size_t w = 0; w < wires.size() && holds_all; ++w) {
      holds_all = w == c || inside[c].StrictlyHolds(outside[w], margin);
    }
    if (holds_all) {
      if (from_edges != nullptr) *from_edges = true;
      return wires[c];
    }
  }
  return BRepTools::OuterWire(face);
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
