// The immutable inputs every recognition stage reads: the model layer's results
// (faces, edges, fillets, holes), the ray checks and the parameters. Built once per
// part by Recognize() and passed down by const reference.
#ifndef SHELLSEG_CORE_STAGE_CONTEXT_H_
#define SHELLSEG_CORE_STAGE_CONTEXT_H_

#include <functional>
#include <vector>

#include "core/face_rays.h"
#include "core/fillets.h"
#include "core/holes.h"
#include "core/model.h"
#include "core/face_type.h"
#include "core/params.h"

namespace shellseg {

struct StageContext {
  const Model& model;
  const FilletSet& fillets;
  const HoleSet& holes;
  const FaceRays& rays;
  const Params& params;
  // Per face: its neighbours plus the faces its neighbouring fillets blend, so rules
  // see "adjacent" across an edge blend or vertex blend (paper 3: fillet data enable
  // the evaluation of faces across any EBF or VBF). Built by NeighboursAcrossFillets.
  const std::vector<std::vector<int>>& across_fillets;
  // Per face, the faces on the same underlying surface (SameSurfaceFaces).
  const std::vector<std::vector<int>>& same_surface;
  // Polled in long loops; true stops the stage (it returns what it has and the
  // composite Recognize() reports Cancelled).
  std::function<bool()> cancelled;

  bool IsFillet(int f) const { return fillets.IsFillet(f); }
  bool IsThroughHole(int f) const { return holes.IsThroughHoleFace(f); }
  double Theta(int f) const { return model.face(f).primary.theta_deg; }
  const FaceInfo& face(int f) const { return model.face(f); }
  const EdgeInfo& edge(int e) const { return model.edge(e); }
  int FaceCount() const { return model.FaceCount(); }
  bool Cancelled() const { return cancelled && cancelled(); }
};

// Connected components of the faces for which in_set(f) is true, joined across edges
// for which crossable(edge) is true. Components are sorted lists of face indices.
std::vector<std::vector<int>> ConnectedGroups(const Model& model,
                                              const std::function<bool(int)>& in_set,
                                              const std::function<bool(int)>& crossable);

std::vector<std::vector<int>> NeighboursAcrossFillets(const Model& model,
                                                     const FilletSet& fillets);

// Typical wall thickness: area-weighted median distance from inner faces, along -n_f,
// to the outer face behind them. Falls back to 1% of the part diagonal.
double EstimateShellThickness(const StageContext& ctx, const std::vector<Side>& side);

// True when some edge shared by faces a and b has convexity c.
bool AnyEdgeBetween(const Model& model, int a, int b, EdgeConvexity c);

// Whether a curved face bulges outward (its normals diverge across the face, as on
// a convex fillet) rather than inward (a concave fillet). Planes: false.
bool BulgesOutward(const Model& model, int f);

// The paper's "connected convexly / concavely": a sharp edge of that convexity, or a
// tangent edge onto a fillet of that convexity (a filleted convex edge is still a
// convex connection of the faces it joins).
bool ConnectedConvexly(const StageContext& ctx, int a, int b);
bool ConnectedConcavely(const StageContext& ctx, int a, int b);

// Per face, the other faces that lie on the same underlying surface with the same
// outward side: coplanar planes, coaxial cylinders/cones of one radius. A protrusion
// or a cut that splits a wall leaves its pieces on one surface (paper 4.3: "a smooth
// face is often partitioned into many pieces"). Other surface kinds: none. Sorted.
std::vector<std::vector<int>> SameSurfaceFaces(const Model& model);

// Face f and the pieces of its surface (same_surface) reachable from it through
// adjacent pieces: one wall that the CAD system wrote as several faces. Sorted.
std::vector<int> AdjacentPiecesOfSurface(const StageContext& ctx, int f);

}  // namespace shellseg

#endif  // SHELLSEG_CORE_STAGE_CONTEXT_H_
