// Fillet recognition (paper section 3, "preliminary functions"): edge-blend faces
// (EBF) and vertex-blend faces (VBF), limited by r_max = Params::fillet_max_radius_mm.
//
// An EBF is a curved face whose smallest radius of curvature is at most r_max and
// that meets other faces tangentially (G1) along its long sides, the sides that run
// along the blend's spine (across the direction of strongest curvature). Tangent
// neighbours met along a side that are themselves blends of the same cross-section
// (a compound blend P1-F1-F2-P2) form one chain; a chain is a fillet only if it
// reaches at least two faces outside the chain. That rule is what keeps a hole's or
// a pin's cylinder out: a closed cylinder (seam), or two/four pieces of one, only
// ever reach each other tangentially. A chain that reaches one outside face but
// continues, end to end, the one blend chain it meets that way (a sliver of a blend a
// crossing rib cuts off along the floor) is a piece of that blend and joins what it
// joins. A VBF is a curved face with radius <= r_max that meets three or more EBFs at
// their ends (a corner patch).
//
// Works for analytic blends (cylinder, cone, torus, sphere) and for blends exported as
// B-spline/offset/swept surfaces, by sampling principal curvatures with OCCT.
#ifndef SHELLSEG_CORE_FILLETS_H_
#define SHELLSEG_CORE_FILLETS_H_

#include <vector>

#include "core/model.h"
#include "core/params.h"

namespace shellseg {

struct Fillet {
  int face = -1;
  bool vertex_blend = false;  // VBF; otherwise EBF
  // Median radius of curvature across the blend over sampled points, mm (<= r_max).
  double radius_mm = 0;
  // The non-fillet faces the fillet blends, found through chains of fillets: the
  // faces a chain meets along its sides, with fillets among them replaced by the
  // faces they blend in turn. Sorted, no repeats. For a VBF: the faces its EBFs join.
  std::vector<int> joins;
  // True when the blend rounds a convex edge (material on the centre-of-curvature
  // side, outward normals diverge), false for a concave (internal corner) blend.
  bool convex = false;
  // A chamfer blend (RecognizeChamferBlends): a narrow plane standing where the blend
  // would, its sides sharp edges. radius_mm is then its width.
  bool chamfer = false;
};

struct FilletSet {
  std::vector<Fillet> fillets;
  std::vector<int> fillet_of_face;  // per face: index into fillets, -1 if not a fillet
  bool IsFillet(int f) const { return fillet_of_face[f] >= 0; }
  // The fillet of face f; precondition IsFillet(f).
  const Fillet& Of(int f) const { return fillets[fillet_of_face[f]]; }
  double recognize_ms = 0;
};

// Whether an edge joins two different faces tangentially (G1 or better): measured
// smooth by the model, or marked G1/G2. Seam, free and degenerate edges are not.
bool IsTangentEdge(const EdgeInfo& edge);

// Recognizes every EBF and VBF of the model. Never fails: a face whose geometry OCCT
// cannot evaluate (Standard_Failure) is treated as not a fillet.
FilletSet RecognizeFillets(const Model& model, const Params& params);

// Chamfer blends (paper 3's EBF read for chamfers; 4.3 intro: "when fillets exist, they
// must be regarded as either wall, bottom or protrusion faces in accordance with the
// adjacency relationship"). A chamfer is a plane cut across an edge of two planes A and
// B where a round would blend them: it meets A and B along two straight, sharp edges of
// the same convexity, parallel to each other and to the edge A and B would meet in; its
// normal lies between theirs at (nearly) equal angles to both (an equal-distance chamfer,
// asymmetric ones up to 15 degrees apart); it is the strip between those two edges (it
// reaches no further across them); and it is narrow, their distance at most r_max
// (Params::fillet_max_radius_mm, the paper's bound on a blend). Such a face is returned as an EBF joining A and B (chamfer = true, radius
// the width, convex as its edges), so the inner-face rules (4.3) can read a chamfered
// part as the filleted part it stands for. Faces that are fillets already are skipped, and
// so are strips between faces less than 1.5 times their area (a blend is smaller than
// what it blends; a faceted surface's strips lie between like strips).
std::vector<Fillet> RecognizeChamferBlends(const Model& model, const FilletSet& fillets,
                                           const Params& params);

// `fillets` with the chamfer blends `chamfers` added (faces already fillets skipped).
FilletSet WithChamferBlends(const FilletSet& fillets, const std::vector<Fillet>& chamfers);

}  // namespace shellseg

#endif  // SHELLSEG_CORE_FILLETS_H_
