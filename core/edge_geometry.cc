#include "core/edge_geometry.h"

#include <BRepAdaptor_Curve.hxx>
#include <BRepAdaptor_Surface.hxx>
#include <BRep_Tool.hxx>
#include <Geom2d_Curve.hxx>
#include <Standard_Failure.hxx>
#include <TopAbs_Orientation.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <gp_Ax1.hxx>
#include <gp_Circ.hxx>
#include <gp_Cone.hxx>
#include <gp_Cylinder.hxx>
#include <gp_Lin.hxx>
#include <gp_Pnt.hxx>
#include <gp_Torus.hxx>
#include <gp_Pnt2d.hxx>
#include <gp_Vec.hxx>
#include <gp_Vec2d.hxx>

namespace shellseg {

std::optional<Vec3> IntoFaceFromEdge(const Model& model, int f, int e) {
  if (f < 0 || f >= model.FaceCount() || e < 0 || e >= model.EdgeCount()) return std::nullopt;
  const EdgeInfo& info = model.edge(e);
  if (info.is_seam || info.is_degenerate || (info.face0 != f && info.face1 != f)) {
    return std::nullopt;
  }
  try {
    const TopoDS_Face& face = model.occ_face(f);
    // The edge as the face's wire holds it: its orientation there says which side of
    // the edge the face lies on (on the left of the oriented edge, seen from the face's
    // outward normal; explored from the face, both carry the face's orientation).
    TopoDS_Edge edge;
    for (TopExp_Explorer it(face, TopAbs_EDGE); it.More(); it.Next()) {
      if (it.Current().IsSame(model.occ_edge(e))) {
        edge = TopoDS::Edge(it.Current());
        break;
      }
    }
    if (edge.IsNull()) return std::nullopt;
    double first = 0, last = 0;
    const Handle(Geom2d_Curve) pcurve = BRep_Tool::CurveOnSurface(edge, face, first, last);
    if (pcurve.IsNull()) return std::nullopt;
    const double mid = 0.5 * (first + last);
    BRepAdaptor_Curve curve(edge);
    gp_Pnt p;
    gp_Vec tangent;
    curve.D1(mid, p, tangent);
    if (edge.Orientation() == TopAbs_REVERSED) tangent.Reverse();
    const gp_Pnt2d uv = pcurve->Value(mid);
    BRepAdaptor_Surface surface(face, false);
    gp_Pnt q;
    gp_Vec du, dv;
    surface.D1(uv.X(), uv.Y(), q, du, dv);
    gp_Vec normal = du.Crossed(dv);
    if (face.Orientation() == TopAbs_REVERSED) normal.Reverse();
    gp_Vec into = normal.Crossed(tangent);
    if (into.Magnitude() < 1e-12) return std::nullopt;
    into.Normalize();
    return Vec3{into.X(), into.Y(), into.Z()};
  } catch (const Standard_Failure&) {
    return std::nullopt;
  }
}

bool ConstantAngleAlong(const BRepAdaptor_Curve& curve, const BRepAdaptor_Surface& surface,
                        double part_size) {
  const GeomAbs_SurfaceType s = surface.GetType();
  if (curve.GetType() == GeomAbs_Line) {
    return s == GeomAbs_Plane || s == GeomAbs_Cylinder || s == GeomAbs_Cone;
  }
  if (curve.GetType() != GeomAbs_Circle) return false;
  if (s == GeomAbs_Plane || s == GeomAbs_Sphere) return true;
  gp_Ax1 axis;
  if (s == GeomAbs_Cylinder) {
    axis = surface.Cylinder().Axis();
  } else if (s == GeomAbs_Cone) {
    axis = surface.Cone().Axis();
  } else if (s == GeomAbs_Torus) {
    axis = surface.Torus().Axis();
  } else {
    return false;
  }
  const gp_Ax1 circle_axis = curve.Circle().Axis();
  if (!axis.Direction().IsParallel(circle_axis.Direction(), 1e-9)) return false;
  return gp_Lin(axis).Distance(circle_axis.Location()) <= 1e-9 * part_size;
}

bool StepIntoFace(const TopoDS_Face& face, const TopoDS_Edge& edge,
                  const BRepAdaptor_Surface& surface, double s, double step, gp_Pnt* on_edge,
                  gp_Pnt* inside, gp_Pnt2d* uv_on_edge, gp_Pnt2d* uv_inside) {
  try {
    TopoDS_Face forward = face;
    forward.Orientation(TopAbs_FORWARD);
    TopAbs_Orientation use = TopAbs_INTERNAL;
    int uses = 0;
    for (TopExp_Explorer it(forward, TopAbs_EDGE); it.More(); it.Next()) {
      if (it.Current().IsSame(edge)) {
        use = it.Current().Orientation();
        ++uses;
      }
    }
    // A seam (two uses) has the face on both sides.
    if (uses != 1 || (use != TopAbs_FORWARD && use != TopAbs_REVERSED)) return false;
    double first = 0, last = 0;
    const Handle(Geom2d_Curve) pcurve = BRep_Tool::CurveOnSurface(edge, forward, first, last);
    if (pcurve.IsNull()) return false;
    gp_Pnt2d uv;
    gp_Vec2d duv;
    pcurve->D1(first + (last - first) * s, uv, duv);
    if (use == TopAbs_REVERSED) duv.Reverse();
    if (duv.Magnitude() < 1e-12) return false;
    const gp_Vec2d left(-duv.Y(), duv.X());
    gp_Vec du, dv;
    surface.D1(uv.X(), uv.Y(), *on_edge, du, dv);
    const double speed = (du * left.X() + dv * left.Y()).Magnitude();
    if (speed < 1e-12) return false;
    const double k = step / speed;
    const gp_Pnt2d into(uv.X() + k * left.X(), uv.Y() + k * left.Y());
    *inside = surface.Value(into.X(), into.Y());
    if (uv_on_edge != nullptr) *uv_on_edge = uv;
    if (uv_inside != nullptr) *uv_inside = into;
    return true;
  } catch (const Standard_Failure&) {
    return false;
  }
}

}  // namespace shellseg
