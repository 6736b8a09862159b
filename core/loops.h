// Boundary loops of a region of faces: the closed chains of edges where the region
// meets the rest of the part. These are the paper's virtual loops (section 3, after
// Lai et al. 2016, ref. [39]): a loop may run over the edges of several faces, unlike
// a wire, which belongs to one face. Hole recognition measures them.
#ifndef SHELLSEG_CORE_LOOPS_H_
#define SHELLSEG_CORE_LOOPS_H_

#include <vector>

#include "core/geom.h"
#include "core/model.h"

namespace shellseg {

struct EdgeLoop {
  std::vector<int> edges;  // in walking order
  bool closed = true;      // false: the chain broke off (a free edge or bad topology)
  double length_mm = 0;
  // Geometry, filled by MeasureLoop: the length-weighted centroid of the edge
  // polylines and the vector area 1/2 * sum p_i x p_(i+1) of the closed polyline (its
  // direction is the loop's normal, its norm the area it spans; the sign follows the
  // walking direction, which is arbitrary).
  bool measured = false;
  Vec3 centroid;
  Vec3 vector_area;
  std::vector<Vec3> points;  // the polyline, in walking order
  // Faces on each side of the loop, sorted, no repeats.
  std::vector<int> inside_faces;
  std::vector<int> outside_faces;
};

// Loops of the region {f : region_of[f] == region}, whose faces are `faces`. Edges on
// the boundary: a region face against a non-region face (or no face). Seams and
// degenerate edges are inside a face and never on a boundary. Topology only: cost is
// linear in the region's edges; call MeasureLoop for geometry.
std::vector<EdgeLoop> BoundaryLoops(const Model& model, const std::vector<int>& faces,
                                    const std::vector<int>& region_of, int region);

// Samples the loop's edges (OCCT curves) into a polyline and fills centroid,
// vector_area and points. False (and measured = false) if OCCT fails on an edge or
// the loop is open.
bool MeasureLoop(const Model& model, EdgeLoop* loop);

}  // namespace shellseg

#endif  // SHELLSEG_CORE_LOOPS_H_
