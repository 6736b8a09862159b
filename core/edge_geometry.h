// Local geometry of a face along one of its edges, evaluated on demand from the B-rep.
// The model layer keeps per-edge summaries (midpoint, convexity, normal angle); a
// stage that needs which way a face runs away from an edge asks here, for the few
// edges its rule looks at.
#ifndef SHELLSEG_CORE_EDGE_GEOMETRY_H_
#define SHELLSEG_CORE_EDGE_GEOMETRY_H_

#include <optional>

#include <BRepAdaptor_Curve.hxx>
#include <BRepAdaptor_Surface.hxx>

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

}  // namespace shellseg

#endif  // SHELLSEG_CORE_EDGE_GEOMETRY_H_
