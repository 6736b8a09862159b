#include "core/face_bounds.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include <BRepAdaptor_Surface.hxx>
#include <BRep_Tool.hxx>
#include <Bnd_Box.hxx>
#include <Bnd_Box2d.hxx>
#include <BndLib_Add2dCurve.hxx>
#include <BndLib_AddSurface.hxx>
#include <Geom2d_Curve.hxx>
#include <Geom2d_Line.hxx>
#include <gp_Pnt2d.hxx>
#include <gp_Vec2d.hxx>
#include <Geom_BSplineSurface.hxx>
#include <Geom_RectangularTrimmedSurface.hxx>
#include <Geom_Surface.hxx>
#include <Precision.hxx>
#include <TColStd_Array1OfReal.hxx>
#include <TColgp_Array2OfPnt.hxx>
#include <TopLoc_Location.hxx>
#include <gp_Cone.hxx>
#include <gp_Cylinder.hxx>
#include <gp_Pnt.hxx>
#include <gp_Trsf.hxx>

#include "core/face_wires.h"

namespace shellseg {
namespace {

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

}  // namespace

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
    double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    if (pcurve->DynamicType() == STANDARD_TYPE(Geom2d_Line) && t1 < t2) {
      // What BndLib_Add2dCurve::Add(pcurve, t1, t2, 0) gives a line (its
      // BndLib_Box2dCurve evaluates D1 at both ends, adds nothing else and no gap),
      // without setting that up: most pcurves are lines.
      gp_Pnt2d p1, p2;
      gp_Vec2d unused;
      pcurve->D1(t1, p1, unused);
      pcurve->D1(t2, p2, unused);
      x0 = std::min(p1.X(), p2.X());
      x1 = std::max(p1.X(), p2.X());
      y0 = std::min(p1.Y(), p2.Y());
      y1 = std::max(p1.Y(), p2.Y());
    } else {
      Bnd_Box2d curve_box;
      BndLib_Add2dCurve::Add(pcurve, t1, t2, 0., curve_box);
      if (!curve_box.IsVoid()) curve_box.Get(x0, y0, x1, y1);
    }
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

// BndLib_AddSurface::Add(surface, tol, *box) (see face_bounds.h). Where the face's UV bounds run past a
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

// AnalyticWithinBox (see face_bounds.h). BndLib bounds a cylinder or cone face by the
// arcs of its two bounding circles (at the V bounds; the radius is linear in V, so no
// circle between them is wider), each by points on the arc. A circle of radius r about
// axis a spans r sqrt(1 - a_k^2) either side of its centre along coordinate k, whatever
// arc of it is taken, so the box around both whole circles holds every point BndLib adds,
// up to the evaluation's rounding, which the margin covers (1e-10 of the coordinates, as
// in BSplineHullWithinBox).
bool AnalyticWithinBox(const BRepAdaptor_Surface& surface, double tol, const Bnd_Box& box) {
  if (box.IsVoid() || box.IsOpen() || tol > box.GetGap()) return false;
  const GeomAbs_SurfaceType type = surface.GetType();
  if (type != GeomAbs_Cylinder && type != GeomAbs_Cone) return false;
  const double v0 = surface.FirstVParameter(), v1 = surface.LastVParameter();
  if (Precision::IsInfinite(v0) || Precision::IsInfinite(v1) ||
      Precision::IsInfinite(surface.FirstUParameter()) ||
      Precision::IsInfinite(surface.LastUParameter())) {
    return false;
  }
  // Centres and radii of the circles at v0 and v1.
  gp_XYZ centre[2], axis;
  double radius[2];
  if (type == GeomAbs_Cylinder) {
    const gp_Cylinder c = surface.Cylinder();
    axis = c.Axis().Direction().XYZ();
    for (int i = 0; i < 2; ++i) {
      centre[i] = c.Location().XYZ() + axis * (i == 0 ? v0 : v1);
      radius[i] = std::abs(c.Radius());
    }
  } else {
    const gp_Cone c = surface.Cone();
    axis = c.Axis().Direction().XYZ();
    const double sine = std::sin(c.SemiAngle()), cosine = std::cos(c.SemiAngle());
    for (int i = 0; i < 2; ++i) {
      const double v = i == 0 ? v0 : v1;
      centre[i] = c.Location().XYZ() + axis * (v * cosine);
      radius[i] = std::abs(c.RefRadius() + v * sine);
    }
  }
  Bnd_Box extent = box;
  extent.SetGap(0.0);
  double lo[3], hi[3];
  extent.Get(lo[0], lo[1], lo[2], hi[0], hi[1], hi[2]);
  double reach = 0;
  for (int k = 0; k < 3; ++k) {
    reach = std::max({reach, std::abs(lo[k]), std::abs(hi[k]), hi[k] - lo[k]});
  }
  for (int i = 0; i < 2; ++i) {
    for (int k = 0; k < 3; ++k) {
      const double a = axis.Coord(k + 1);
      const double spread = radius[i] * std::sqrt(std::max(0.0, 1.0 - a * a));
      const double c = centre[i].Coord(k + 1);
      reach = std::max({reach, std::abs(c) + spread});
    }
  }
  const double margin = 1e-10 * reach;
  for (int i = 0; i < 2; ++i) {
    for (int k = 0; k < 3; ++k) {
      const double a = axis.Coord(k + 1);
      const double spread = radius[i] * std::sqrt(std::max(0.0, 1.0 - a * a));
      const double c = centre[i].Coord(k + 1);
      if (!(lo[k] + margin <= c - spread && c + spread <= hi[k] - margin)) {
        return false;
      }
    }
  }
  return true;
}

}  // namespace shellseg
