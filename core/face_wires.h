// A face's wires and edges as OCCT's explorers and BRepTools give them, without their
// cost where the answer is known from the edges themselves.
#ifndef SHELLSEG_CORE_FACE_WIRES_H_
#define SHELLSEG_CORE_FACE_WIRES_H_

#include <vector>

#include <TopoDS_Edge.hxx>
#include <TopoDS_Face.hxx>
#include <TopoDS_Wire.hxx>

namespace shellseg {

// The face's outer wire, the one BRepTools::OuterWire returns (the last wire, in the
// face's order, whose UV box contains the boxes of those before it). On a plane whose
// wires are lines and circles without stored pcurves, a wire whose UV box provably
// contains every other wire's strictly is that wire, found from the edges' 3D curves;
// anything else asks BRepTools::OuterWire, which projects every edge onto the plane.
// `from_edges` (optional) tells whether a multi-wire face was settled the first way.
TopoDS_Wire OuterWireOf(const TopoDS_Face& face, bool* from_edges = nullptr);

// The edges TopExp_Explorer(face, TopAbs_EDGE) visits, in its order and with its
// composed locations and orientations, into *out (cleared first): a walk of the face's
// wires with TopoDS_Iterator when the face holds wires of edges only, the explorer
// otherwise.
void FaceEdges(const TopoDS_Face& face, std::vector<TopoDS_Edge>* out);

}  // namespace shellseg

#endif  // SHELLSEG_CORE_FACE_WIRES_H_
