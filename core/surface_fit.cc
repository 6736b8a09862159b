#include "core/surface_fit.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <Adaptor3d_Curve.hxx>
#include <BRepAdaptor_Surface.hxx>
#include <gp_Circ.hxx>
#include <gp_Lin.hxx>
#include <GeomLib_IsPlanarSurface.hxx>
#include <Precision.hxx>
#include <gp_Ax1.hxx>
#include <gp_Pnt.hxx>
#include <gp_Vec.hxx>

#include "core/occt_vec.h"

namespace shellseg {
namespace {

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

// The face's parameter range; false when a side is unbounded (no grid to sample).
bool FiniteRange(const BRepAdaptor_Surface& surf, double* u0, double* u1, double* v0,
                 double* v1) {
  *u0 = surf.FirstUParameter();
  *u1 = surf.LastUParameter();
  *v0 = surf.FirstVParameter();
  *v1 = surf.LastVParameter();
  return !Precision::IsInfinite(*u0) && !Precision::IsInfinite(*u1) &&
         !Precision::IsInfinite(*v0) && !Precision::IsInfinite(*v1);
}

// Forms a file may use for a surface whose canonical type it does not say.
bool IsGeneralForm(SurfaceKind kind) {
  return kind == SurfaceKind::kBSpline || kind == SurfaceKind::kBezier ||
         kind == SurfaceKind::kExtrusion || kind == SurfaceKind::kOffset;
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
namespace {

// A 5 x 5 grid of points and unit normals over a face's parameter range (its nodes, the
// ends included), each evaluated on first use: B-spline D1 costs thousands of
// instructions a point, and the fits reject most free-form faces after a few, so the
// cylinder and the revolution fits share one grid.
class SurfaceGrid {
 public:
  static constexpr int kGrid = 5;
  static constexpr int kCount = kGrid * kGrid;

  explicit SurfaceGrid(const BRepAdaptor_Surface& surf)
      : surf_(surf), finite_(FiniteRange(surf, &u0_, &u1_, &v0_, &v1_)) {}

  bool finite() const { return finite_; }

  // The point and unit normal at node k (i kGrid + j); false where the surface has no
  // normal (a pole, a cone's apex).
  bool At(int k, Vec3* point, Vec3* normal) {
    if (state_[k] == kUnknown) {
      const int i = k / kGrid, j = k % kGrid;
      gp_Pnt p;
      gp_Vec du, dv;
      surf_.D1(u0_ + (u1_ - u0_) * i / (kGrid - 1), v0_ + (v1_ - v0_) * j / (kGrid - 1), p,
               du, dv);
      const gp_Vec n = du.Crossed(dv);
      if (n.Magnitude() < 1e-12) {
        state_[k] = kSingular;
      } else {
        points_[k] = ToVec(p);
        normals_[k] = ToVec(n.Normalized());
        state_[k] = kValid;
      }
    }
    if (state_[k] != kValid) return false;
    *point = points_[k];
    *normal = normals_[k];
    return true;
  }

 private:
  enum State : unsigned char { kUnknown, kValid, kSingular };
  const BRepAdaptor_Surface& surf_;
  double u0_ = 0, u1_ = 0, v0_ = 0, v1_ = 0;
  bool finite_;
  State state_[kCount] = {};
  Vec3 points_[kCount], normals_[kCount];
};

// Least squares for (x, y, r) in (p_i, q_i) = (x, y) + r (n_i, m_i): a circle's centre
// and signed radius in a plane from points and their unit normals (Cramer's rule on the
// normal equations).
class CircleFit {
 public:
  void Add(double p, double q, double n, double m) {
    const double rows[2][3] = {{1, 0, n}, {0, 1, m}};
    const double rhs[2] = {p, q};
    for (int r = 0; r < 2; ++r) {
      for (int x = 0; x < 3; ++x) {
        for (int y = 0; y < 3; ++y) a_[x][y] += rows[r][x] * rows[r][y];
        b_[x] += rows[r][x] * rhs[r];
      }
    }
  }
  // False when the normals do not fix a circle (all alike: a line).
  bool Solve(double x[3]) const {
    const double det = Det3(a_);
    if (!(std::abs(det) >= 1e-12)) return false;
    for (int k = 0; k < 3; ++k) {
      double m[3][3];
      for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) m[r][c] = c == k ? b_[r] : a_[r][c];
      }
      x[k] = Det3(m) / det;
    }
    return true;
  }

 private:
  static double Det3(const double m[3][3]) {
    return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
           m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
           m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  }
  double a_[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
  double b_[3] = {0, 0, 0};
};

bool FitCylinderOn(SurfaceGrid& grid, double tol, gp_Ax1* axis, double* radius) {
  constexpr int kGrid = SurfaceGrid::kGrid;
  if (!grid.finite()) return false;
  // The grid's points and unit normals by grid index (i kGrid + j), evaluated corners
  // and centre first: on a doubly curved patch those normals are the least alike, so the
  // early rejection below needs fewest evaluations. The fit reads them in grid order
  // afterwards, so an accepted face gets the same axis and radius as a row-by-row walk.
  constexpr int kCount = kGrid * kGrid;
  constexpr int kFirst[5] = {0, kCount - 1, kGrid - 1, kCount - kGrid, kCount / 2};
  int order[kCount];
  int filled = 0;
  for (int k : kFirst) order[filled++] = k;
  for (int k = 0; k < kCount; ++k) {
    if (std::find(kFirst, kFirst + 5, k) == kFirst + 5) order[filled++] = k;
  }
  Vec3 grid_points[kCount], grid_normals[kCount];
  bool valid[kCount] = {};
  Vec3 checked[10];
  size_t checked_count = 0;
  for (int k : order) {
    if (!grid.At(k, &grid_points[k], &grid_normals[k])) continue;
    valid[k] = true;
    // Early rejection, the same verdict without the rest of the grid (B-spline D1
    // near the patch's bounds and across its spans costs thousands of instructions a
    // point, and most general-form faces are not cylinders). Accepting needs every
    // unit normal within 1e-5 of the plane across the unit axis; then the triple
    // product of any three of them is at most 3e-5 in magnitude (each normal is its
    // component in that plane, whose triple product is 0, plus at most 1e-5 along
    // the axis, and the determinant is linear in each column). Three normals with a
    // triple product above 1e-3 (rounding is ~1e-15) therefore mean the full fit
    // would fail, whichever three they are. Checked among the first 10 normals
    // evaluated only, so that a true cylinder pays a bounded number of determinants.
    if (checked_count < 10) {
      const Vec3& nk = grid_normals[k];
      for (size_t a = 0; a + 1 < checked_count; ++a) {
        for (size_t b = a + 1; b < checked_count; ++b) {
          if (std::abs(checked[a].Cross(checked[b]).Dot(nk)) > 1e-3) return false;
        }
      }
      checked[checked_count++] = nk;
    }
  }
  std::vector<Vec3> points, normals;
  points.reserve(kCount);
  normals.reserve(kCount);
  for (int k = 0; k < kCount; ++k) {
    if (!valid[k]) continue;
    points.push_back(grid_points[k]);
    normals.push_back(grid_normals[k]);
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
  // p_i = c + r n_i in the (e1, e2) plane.
  CircleFit circle;
  for (size_t i = 0; i < points.size(); ++i) {
    circle.Add(points[i].Dot(e1), points[i].Dot(e2), normals[i].Dot(e1), normals[i].Dot(e2));
  }
  double x[3];
  if (!circle.Solve(x)) return false;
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

struct GridSample {
  Vec3 point;
  Vec3 normal;
};

// A null vector of the symmetric 6 x 6 matrix `a` by Gaussian elimination with full
// pivoting: false when its smallest pivot is above 1e-8 of its largest (full rank: no
// line meets every normal line). Where several pivots vanish (a sphere: every line
// through the centre) the last free unknown is 1 and the others 0, still a null vector.
bool NullVector6(double a[6][6], double v[6]) {
  int col[6] = {0, 1, 2, 3, 4, 5};
  int rank = 0;
  double largest = 0;
  for (int k = 0; k < 6; ++k) {
    int pr = k, pc = k;
    for (int r = k; r < 6; ++r) {
      for (int c = k; c < 6; ++c) {
        if (std::abs(a[r][c]) > std::abs(a[pr][pc])) pr = r, pc = c;
      }
    }
    const double pivot = std::abs(a[pr][pc]);
    if (k == 0) largest = pivot;
    if (!(pivot > 1e-8 * largest)) break;
    for (int c = 0; c < 6; ++c) std::swap(a[k][c], a[pr][c]);
    for (int r = 0; r < 6; ++r) std::swap(a[r][k], a[r][pc]);
    std::swap(col[k], col[pc]);
    for (int r = k + 1; r < 6; ++r) {
      const double f = a[r][k] / a[k][k];
      for (int c = k; c < 6; ++c) a[r][c] -= f * a[k][c];
    }
    ++rank;
  }
  if (rank == 6 || largest == 0) return false;
  double y[6] = {0, 0, 0, 0, 0, 0};
  y[rank] = 1;
  for (int i = rank - 1; i >= 0; --i) {
    double sum = 0;
    for (int j = i + 1; j < 6; ++j) sum += a[i][j] * y[j];
    y[i] = -sum / a[i][i];
  }
  for (int i = 0; i < 6; ++i) v[col[i]] = y[i];
  return true;
}

// The line every normal line meets (the axis of a surface of revolution) from Plücker
// coordinates: a line (d, m) meets (n_i, p_i x n_i) when d . (p_i x n_i) + m . n_i = 0,
// linear in (d, m), so the axis is the eigenvector of the smallest eigenvalue of the sum
// of w_i w_i^T, w_i = (p_i x n_i, n_i), in coordinates centred on the samples and scaled
// to unit size. False when it has no direction (a plane's parallel normals).
// The Plücker matrix sum w_i w_i^T of the samples' normal lines, in coordinates centred
// on them (*centre) and scaled to unit size (*scale); false for coincident samples.
bool PluckerMatrix(const std::vector<GridSample>& s, double a[6][6], Vec3* centre,
                   double* scale) {
  Vec3 c;
  for (const GridSample& g : s) c = c + g.point;
  c = c * (1.0 / static_cast<double>(s.size()));
  double size = 0;
  for (const GridSample& g : s) size = std::max(size, (g.point - c).Norm());
  if (!(size > 0)) return false;
  for (int r = 0; r < 6; ++r) {
    for (int k = 0; k < 6; ++k) a[r][k] = 0;
  }
  for (const GridSample& g : s) {
    const Vec3 p = (g.point - c) * (1.0 / size);
    const Vec3 m = p.Cross(g.normal);
    const double w[6] = {m.x, m.y, m.z, g.normal.x, g.normal.y, g.normal.z};
    for (int r = 0; r < 6; ++r) {
      for (int k = 0; k < 6; ++k) a[r][k] += w[r] * w[k];
    }
  }
  *centre = c;
  *scale = size;
  return true;
}

// True when some line (or line at infinity) may meet every sample's normal line: the
// Plücker matrix is singular.
bool NormalLinesMayShareATransversal(const std::vector<GridSample>& s) {
  double a[6][6], v[6], scale;
  Vec3 c;
  return PluckerMatrix(s, a, &c, &scale) && NullVector6(a, v);
}

// The line every normal line meets (the axis of a surface of revolution) from Plücker
// coordinates: a line (d, m) meets (n_i, p_i x n_i) when d . (p_i x n_i) + m . n_i = 0,
// linear in (d, m), so the axis is the null vector of the Plücker matrix. False when it
// has none or no direction (a line at infinity: normals all across one direction).
bool AxisMeetingAllNormals(const std::vector<GridSample>& s, Vec3* origin, Vec3* dir) {
  double a[6][6], scale;
  Vec3 c;
  if (!PluckerMatrix(s, a, &c, &scale)) return false;
  double v[6];
  if (!NullVector6(a, v)) return false;
  const Vec3 d{v[0], v[1], v[2]};
  const double len = d.Norm();
  if (!(len > 1e-6 * std::sqrt(d.Dot(d) + v[3] * v[3] + v[4] * v[4] + v[5] * v[5]))) {
    return false;  // a line at infinity: the normals all across one direction
  }
  const Vec3 u = d * (1.0 / len);
  const Vec3 m = Vec3{v[3], v[4], v[5]} * (1.0 / len);
  // m = o x u for a point o on the line; u x m is the foot of the origin on it.
  *origin = c + u.Cross(m) * scale;
  *dir = u;
  return true;
}

// The profile of `s` about the axis (origin o, unit dir a): a line (cone) or a circle
// (torus / sphere), every sample within `tol` of it and its normal in the meridian plane
// within 1e-5 (FitCylinder's bound).
bool ProfileAbout(const std::vector<GridSample>& s, const Vec3& o, const Vec3& a, double tol,
                  SurfaceKind* kind, Vec3* axis_origin, double* radius,
                  double* major_radius) {
  struct Meridian {
    double rho, h, n_rho, n_h;
  };
  std::vector<Meridian> pts;
  pts.reserve(s.size());
  for (const GridSample& g : s) {
    const Vec3 d = g.point - o;
    const double h = d.Dot(a);
    const Vec3 radial = d - a * h;
    const double rho = radial.Norm();
    Meridian m{rho, h, 0, g.normal.Dot(a)};
    if (rho > tol) {
      const Vec3 e = radial * (1.0 / rho);
      if (std::abs(g.normal.Dot(a.Cross(e))) > 1e-5) return false;  // not about this axis
      m.n_rho = g.normal.Dot(e);
    }
    pts.push_back(m);
  }
  // Cone: one normal direction in the meridian, the points on one line across it.
  bool constant_normal = true;
  for (const Meridian& m : pts) {
    if (std::abs(m.n_rho - pts[0].n_rho) > 1e-5 || std::abs(m.n_h - pts[0].n_h) > 1e-5) {
      constant_normal = false;
      break;
    }
  }
  if (constant_normal) {
    // Along the axis (n_h ~ 1) it is a plane, across it (n_h ~ 0) a cylinder: not ours.
    if (std::abs(pts[0].n_h) < 1e-5 || std::abs(pts[0].n_rho) < 1e-5) return false;
    const double c0 = pts[0].n_rho * pts[0].rho + pts[0].n_h * pts[0].h;
    for (const Meridian& m : pts) {
      if (std::abs(m.n_rho * m.rho + m.n_h * m.h - c0) > tol) return false;
    }
    *kind = SurfaceKind::kCone;
    *axis_origin = o + a * pts[0].h;
    *radius = pts[0].rho;
    *major_radius = 0;
    return true;
  }
  // Torus / sphere: rho_i = R + r n_rho_i, h_i = H + r n_h_i, least squares in (R, H, r).
  CircleFit circle;
  for (const Meridian& p : pts) circle.Add(p.rho, p.h, p.n_rho, p.n_h);
  double x[3];
  if (!circle.Solve(x)) return false;
  const double big_r = x[0], big_h = x[1], r = x[2];
  if (!(std::abs(r) > tol)) return false;
  for (const Meridian& p : pts) {
    if (std::abs(p.rho - big_r - r * p.n_rho) > tol || std::abs(p.h - big_h - r * p.n_h) > tol) {
      return false;
    }
  }
  *axis_origin = o + a * big_h;
  *radius = std::abs(r);
  if (std::abs(big_r) <= tol) {
    *kind = SurfaceKind::kSphere;
    *major_radius = 0;
  } else if (big_r < 0) {
    return false;  // the tube's centre behind the axis: no torus the native form writes
  } else {
    *kind = SurfaceKind::kTorus;
    *major_radius = big_r;
  }
  return true;
}

// FitRevolved on a grid: the corners, the centre and four inner nodes first (the first
// five are FitCylinder's, so a face it rejected pays one or two more evaluations before
// most free-form faces fail here), then the whole grid refitted.
bool FitRevolvedOn(SurfaceGrid& grid, double tol, SurfaceKind* kind, gp_Ax1* axis,
                   double* radius, double* major_radius) {
  constexpr int kGrid = SurfaceGrid::kGrid;
  if (!grid.finite()) return false;
  constexpr int kFirst[9] = {0,  SurfaceGrid::kCount - 1, kGrid - 1, SurfaceGrid::kCount - kGrid,
                             SurfaceGrid::kCount / 2, kGrid + 1, 3 * kGrid + 3, kGrid + 3,
                             3 * kGrid + 1};
  std::vector<GridSample> samples;
  samples.reserve(SurfaceGrid::kCount);
  const auto add = [&](int k) {
    GridSample g;
    if (grid.At(k, &g.point, &g.normal)) samples.push_back(g);
  };
  SurfaceKind k;
  Vec3 o, dir, origin;
  double r = 0, big_r = 0;
  const auto fit = [&] {
    return samples.size() >= 7 && AxisMeetingAllNormals(samples, &origin, &dir) &&
           ProfileAbout(samples, origin, dir, tol, &k, &o, &r, &big_r);
  };
  // Any set of a surface of revolution's normal lines has the axis as a common
  // transversal, so six lines that have none (a full-rank Plücker matrix) reject the face
  // soundly: checked at six usable samples, then nine (a pole or apex has none: take the
  // next nodes then), then the whole grid.
  bool used[SurfaceGrid::kCount] = {};
  const auto fill_to = [&](size_t want) {
    for (int n : kFirst) {
      if (samples.size() >= want) return;
      if (!used[n]) add(n), used[n] = true;
    }
    for (int n = 0; n < SurfaceGrid::kCount && samples.size() < want; ++n) {
      if (!used[n]) add(n), used[n] = true;
    }
  };
  fill_to(6);
  if (samples.size() >= 6 && !NormalLinesMayShareATransversal(samples)) return false;
  fill_to(9);
  if (!fit()) return false;
  samples.clear();
  for (int n = 0; n < SurfaceGrid::kCount; ++n) add(n);
  if (!fit()) return false;
  *kind = k;
  *axis = gp_Ax1(gp_Pnt(o.x, o.y, o.z), gp_Dir(dir.x, dir.y, dir.z));
  *radius = r;
  *major_radius = big_r;
  return true;
}

}  // namespace

bool FitCylinder(const BRepAdaptor_Surface& surf, double tol, gp_Ax1* axis, double* radius) {
  SurfaceGrid grid(surf);
  return FitCylinderOn(grid, tol, axis, radius);
}

bool FitRevolved(const BRepAdaptor_Surface& surf, double tol, SurfaceKind* kind, gp_Ax1* axis,
                 double* radius, double* major_radius) {
  SurfaceGrid grid(surf);
  return FitRevolvedOn(grid, tol, kind, axis, radius, major_radius);
}

SurfaceKind KindOfGeometry(const BRepAdaptor_Surface& surf, double tol, gp_Ax1* axis,
                           double* radius, double* major_radius) {
  const SurfaceKind kind = KindOf(surf.GetType());
  if (!IsGeneralForm(kind)) return kind;
  if (GeomLib_IsPlanarSurface(surf.Surface().Surface(), tol).IsPlanar()) {
    return SurfaceKind::kPlane;
  }
  SurfaceGrid grid(surf);
  if (FitCylinderOn(grid, tol, axis, radius)) {
    *major_radius = 0;
    return SurfaceKind::kCylinder;
  }
  SurfaceKind revolved;
  if (FitRevolvedOn(grid, tol, &revolved, axis, radius, major_radius)) return revolved;
  return kind;
}

bool RevolutionAsAnalytic(const BRepAdaptor_Surface& surf, double tol, SurfaceKind* kind,
                          gp_Ax1* axis, double* radius, double* major_radius) {
  if (surf.GetType() != GeomAbs_SurfaceOfRevolution) return false;
  const gp_Ax1 rev = surf.AxeOfRevolution();
  const gp_Dir& a = rev.Direction();
  const Handle(Adaptor3d_Curve) basis = surf.BasisCurve();
  if (basis.IsNull()) return false;
  // The foot of `p` on the revolution axis and its distance from it.
  const auto foot = [&](const gp_Pnt& p) {
    const gp_Vec d(rev.Location(), p);
    return rev.Location().Translated(gp_Vec(a) * d.Dot(gp_Vec(a)));
  };
  switch (basis->GetType()) {
    case GeomAbs_Circle: {
      const gp_Circ c = basis->Circle();
      // The circle's plane must hold the axis: its normal across the axis, the axis
      // point in the plane (else the surface is not a torus).
      const gp_Dir& n = c.Axis().Direction();
      if (std::abs(n.Dot(a)) > 1e-9) return false;
      if (std::abs(gp_Vec(c.Location(), rev.Location()).Dot(gp_Vec(n))) > tol) return false;
      const gp_Pnt centre = foot(c.Location());
      const double major = centre.Distance(c.Location());
      *axis = gp_Ax1(centre, a);
      *radius = c.Radius();
      if (major <= tol) {
        *kind = SurfaceKind::kSphere;
        *major_radius = 0;
      } else {
        *kind = SurfaceKind::kTorus;
        *major_radius = major;
      }
      return true;
    }
    case GeomAbs_Line: {
      const gp_Lin l = basis->Line();
      const gp_Dir& d = l.Direction();
      const gp_Pnt p = l.Location();
      const gp_Pnt f = foot(p);
      const double r = f.Distance(p);
      // Coplanar with the axis: the line's direction has no component across the plane
      // of the axis and the point (a skew line sweeps a hyperboloid).
      if (r > tol) {
        const gp_Dir radial(gp_Vec(f, p));
        const gp_Dir across = a.Crossed(radial);
        if (std::abs(d.Dot(across)) > 1e-9) return false;
      }
      if (gp_Vec(a).Crossed(gp_Vec(d)).Magnitude() < 1e-9) {
        if (r <= tol) return false;  // the axis itself
        *kind = SurfaceKind::kCylinder;
      } else if (std::abs(d.Dot(a)) < 1e-9) {
        return false;  // across the axis: a plane (annulus), read as such elsewhere
      } else {
        *kind = SurfaceKind::kCone;
      }
      *axis = gp_Ax1(f, a);
      *radius = r;
      *major_radius = 0;
      return true;
    }
    default:
      return false;
  }
}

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

}  // namespace shellseg
