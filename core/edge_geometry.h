// Local geometry of a face along one of its edges, evaluated on demand from the B-rep.
// The model layer keeps per-edge summaries (midpoint, convexity, normal angle); a
// stage that needs which way a face runs away from an edge asks here, for the few
// edges its rule looks at.
#ifndef SHELLSEG_CORE_EDGE_GEOMETRY_H_
#define SHELLSEG_CORE_EDGE_GEOMETRY_H_

#include <optional>

#include "core/geom.h"
#include "core/model.h"

namespace shellseg {

// The unit direction at the middle of edge `e` (by parameter) that is tangent to face
// `f`, perpendicular to the edge and points into the face: the way the face runs
// away from its boundary there (for a wall hanging from its top edge: downwards). In
// the model's frame. nullopt when `e` is not an edge of `f`, is a seam or degenerate,
// or OCCT cannot evaluate it.
std::optional<Vec3> IntoFaceFromEdge(const Model& model, int f, int e);

}  // namespace shellseg

#endif  // SHELLSEG_CORE_EDGE_GEOMETRY_H_
