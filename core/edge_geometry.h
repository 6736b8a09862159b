// Local geometry of a face along one of its edges, evaluated on demand from the B-rep.
// The model layer keeps per-edge summaries (midpoint, convexity, normal angle); a
// stage that needs which way a face runs away from an edge asks here, for the few
// edges its rule looks at.
#ifndef SHELLSEG_CORE_EDGE_GEOMETRY_H_
#define SHELLSEG_CORE_EDGE_GEOMETRY_H_

#include <optional>

#include <BRepAdaptor_Curve.hxx>
#include <BRepAdaptor_Surface.hxx>
#include <TopoDS_Edge.hxx>
#include <TopoDS_Face.hxx>
#include <gp_Pnt.hxx>
#include <gp_Pnt2d.hxx>

#include "core/geom.h"
#include "core/model.h"

namespace shellseg {

// The unit direction at the middle of edge `e` (by parameter) that is tangent to face
// `f`, perpendicular to the edge and points into the face: the way the face runs
// away from its boundary there (for a wall hanging from its top edge: downwards). In
// the model's frame. nullopt when `e` is not an edge of `f`, is a seam or degenerate,
// or OCCT cannot evaluate it.
std::optional<Vec3> IntoFaceFromEdge(const Model& model, int f, int e);

// Whether `surface`'s normal makes the same angle with `curve` (an edge lying on it)
// and turns with it rigidly all along it, so that two such faces meet at one angle
// along the whole edge: a line on a plane, or on a cylinder or a cone (on which a line
// is a ruling, along which the normal does not turn); a circle on a plane or a sphere,
// or on a cylinder, cone or torus about the circle's own axis (a rotation about it
// carries the edge and the surface onto themselves). False for every other pairing,
// including a torus's meridians. Axes are compared to 1e-9 (radians, and of
// `part_size`): misaligned by that, the angle moves by less than 1e-6 degree.
bool ConstantAngleAlong(const BRepAdaptor_Curve& curve, const BRepAdaptor_Surface& surface,
                        double part_size);

// The point of `face` (its surface `surface`, unrestricted) a distance of about `step`
// (mm) across `edge` from the edge's point at fraction `s` of its parameter range, on
// the face's side: a face lies on the left of its edges' pcurves traversed as the
// FORWARD face's wires use them. `on_edge` gets the surface's point on the edge. False
// when `edge` is not a (non-seam) edge of `face`, it has no pcurve there, or the pcurve
// or the surface is singular at that point. For a small `step` the point lies on the
// face (the face classifier agrees: EdgeGeometryTest); it is read from the surface and
// is not clipped to the face. `uv_on_edge` and `uv_inside`, when given, get the two
// points' parameters.
bool StepIntoFace(const TopoDS_Face& face, const TopoDS_Edge& edge,
                  const BRepAdaptor_Surface& surface, double s, double step, gp_Pnt* on_edge,
                  gp_Pnt* inside, gp_Pnt2d* uv_on_edge = nullptr,
                  gp_Pnt2d* uv_inside = nullptr);

}  // namespace shellseg

#endif  // SHELLSEG_CORE_EDGE_GEOMETRY_H_
