#include "core/face_wires.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <BRepTools.hxx>
#include <BRep_CurveRepresentation.hxx>
#include <BRep_ListIteratorOfListOfCurveRepresentation.hxx>
#include <BRep_TEdge.hxx>
#include <BRep_Tool.hxx>
#include <ElSLib.hxx>
#include <GeomAdaptor_Curve.hxx>
#include <Geom_BSplineCurve.hxx>
#include <Geom_BezierCurve.hxx>
#include <Geom_Curve.hxx>
#include <Geom_Plane.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Iterator.hxx>
#include <gp_Circ.hxx>
#include <gp_Elips.hxx>
#include <gp_Pln.hxx>

namespace shellseg {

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
  // The wires TopExp_Explorer(face, TopAbs_WIRE) finds: the face's children that are
  // wires, in order, with composed locations and orientations (nothing else a face
  // holds, an edge or a vertex, holds a wire), without the explorer's stack per face.
  std::vector<TopoDS_Wire> wires;
  for (TopoDS_Iterator it(face); it.More(); it.Next()) {
    if (it.Value().ShapeType() == TopAbs_WIRE) wires.push_back(TopoDS::Wire(it.Value()));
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

}  // namespace shellseg
