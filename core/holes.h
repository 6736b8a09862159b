// Hole recognition (paper section 3, "preliminary functions"): blind and through
// holes, coaxial holes (counterbores, countersinks, mouth chamfers and fillets), and
// holes that lie across several faces, found through virtual loops (a closed ring of
// faces joined G1) and multi-virtual loops (a ring with G0 junctions, e.g. the four
// sides of a rectangular window), limited by l_max = Params::hole_max_perimeter_mm.
//
// Method. A hole's wall faces are joined to each other by concave or tangent edges and
// are cut off from the rest of the part by convex edges at its mouths (a drilled or
// cut void always meets the faces it passes through convexly). So the faces are split
// into regions across every "convex connection" (a sharp convex edge, or a tangent edge
// onto a convex fillet, which is a rounded convex edge). A region is a hole when
//   - its longest boundary loop (the mouth) is at most l_max long,
//   - its wall normals point toward the axis of the mouth (void inside the ring, not
//     material: a boss's outer cylinder points away and is rejected), and
//   - it is a cup (one mouth loop closed by a floor: blind) or a tube (two loops
//     coaxial with the axis on two different shell skins, no floor: through), and
//   - it is not the part's own cavity: its mouth does not span the part across its
//     axis, and its faces are not a large share of the part's area (a tube's bore).
// Adjacent coaxial regions (a counterbore above a hole, a chamfer or fillet ring at
// a mouth) are merged into one hole.
#ifndef SHELLSEG_CORE_HOLES_H_
#define SHELLSEG_CORE_HOLES_H_

#include <vector>

#include "core/fillets.h"
#include "core/geom.h"
#include "core/model.h"
#include "core/params.h"

namespace shellseg {

struct Hole {
  bool through = false;
  std::vector<int> faces;  // sorted
  // Edge ids where the hole meets the rest of the part, one list per closed loop, in
  // walking order. Through holes have at least two (the mouths on each skin).
  std::vector<std::vector<int>> boundary_loops;
  // Length of the opening: the longest boundary loop (the mouth), mm.
  double perimeter_mm = 0;
  // True when a mouth of the hole runs over two or more faces of the part, i.e. the
  // opening is not an inner loop of a single face (a hole drilled across a filleted
  // edge or a box corner): the paper's holes "across multiple faces".
  bool across_faces = false;
  // True when the hole is made of two or more coaxial holes (counterbore, countersink,
  // stepped hole).
  bool coaxial_group = false;
  Vec3 axis;    // unit, pointing out of the part at the longest mouth
  Vec3 center;  // a point on the axis (centre of the longest mouth)
};

struct HoleSet {
  std::vector<Hole> holes;
  std::vector<int> hole_of_face;  // per face: index into holes, -1
  bool IsThroughHoleFace(int f) const {
    return hole_of_face[f] >= 0 && holes[hole_of_face[f]].through;
  }
  bool IsHoleFace(int f) const { return hole_of_face[f] >= 0; }
  double recognize_ms = 0;
};

// Recognizes holes; `fillets` tells convex blends (rounded mouths) apart. Never
// fails: OCCT failures while sampling an edge leave that loop without geometry and
// the region is not reported as a hole.
HoleSet RecognizeHoles(const Model& model, const FilletSet& fillets, const Params& params);

}  // namespace shellseg

#endif  // SHELLSEG_CORE_HOLES_H_
