// Exact bounds of faces as OCCT computes them, faster: a face's UV bounds
// (BRepTools::UVBounds), a surface's contribution to a box (BndLib_AddSurface), and the
// test that a B-spline face adds nothing to a box, from its poles. Each gives OCCT's
// answer bit for bit (model_test ExactBoxAndUVBoundsMatchOcctOnTheCorpus).
#ifndef SHELLSEG_CORE_FACE_BOUNDS_H_
#define SHELLSEG_CORE_FACE_BOUNDS_H_

#include <vector>

#include <TopoDS_Edge.hxx>
#include <TopoDS_Face.hxx>

class BRepAdaptor_Surface;
class Bnd_Box;

namespace shellseg {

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
// `edges` is scratch: it gets the face's edges (FaceEdges).
bool FaceUVBounds(const TopoDS_Face& face, double* u_min, double* u_max, double* v_min,
                  double* v_max, std::vector<TopoDS_Edge>* edges);

// BndLib_AddSurface::Add(surface, tolerance, *box), the same box, faster on B-spline
// faces whose UV bounds run past the surface's (the part box's costliest case).
void AddSurfaceToBox(const BRepAdaptor_Surface& surface, double tolerance, Bnd_Box* box);

// Whether AddSurfaceToBox(surface, tolerance, box) would leave `box` unchanged, known from
// the surface's poles (and, for UV bounds past the surface's, the few grid points outside
// them): true only for a B-spline face whose every pole lies within the box's extent,
// with the tolerance within its gap.
bool BSplineHullWithinBox(const BRepAdaptor_Surface& surface, double tolerance,
                          const Bnd_Box& box);

// Whether AddSurfaceToBox(surface, tolerance, box) would leave `box` unchanged, known from
// a box around the whole of the cylinder or cone between the face's V bounds (the two
// circles that bound it, whatever its U range): true only for a cylinder or cone face
// inside the box's extent by a margin above rounding, with the tolerance within its gap.
bool AnalyticWithinBox(const BRepAdaptor_Surface& surface, double tolerance, const Bnd_Box& box);

}  // namespace shellseg

#endif  // SHELLSEG_CORE_FACE_BOUNDS_H_
