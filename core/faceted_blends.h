// Faceted blends: the fillets of a faceted part (core/faceted.h), read from its facets.
// A mesh turns a blend face (paper 3: an EBF of radius <= r_max) into a strip of narrow
// planes, each turned against the next by a small angle; the recognizer's fillet rules
// (core/fillets.h) see only planes and sharp edges there. This unit reads such strips
// back as virtual fillets:
//
//  - coplanar facets joined edge to edge (normals within Params::smooth_angle_deg) are
//    one planar patch: a plane split into triangles, or one strip of a blend;
//  - a "bend" is an edge between two patches whose normals differ by more than the
//    smooth angle but at most kFacetBendMaxDeg, far below any sharp edge of a molded
//    part (walls meet bottoms at ~90 deg, chamfers at 45 deg): a mesh's step over a
//    curved surface;
//  - a patch is a strip when all its bends turn the same way and it is narrow for them:
//    its width across its bends (2 area / bend length), divided by the angle it turns
//    (the mean of its bends), is a radius of curvature <= r_max, and the width is small
//    against the part;
//  - strips joined by bends of their own convexity form a chain. As for B-rep blends
//    (core/fillets.h), a chain is a fillet only if it reaches at least two things
//    outside it across its bends (planar patches, or other chains): a boss's or a
//    bore's ring of facets reaches nothing but its own facets (and the one blend at its
//    foot), so it stays a prism, as a cylinder stays a cylinder.
//
// Every facet of a fillet chain is reported as a Fillet (an EBF): radius the median of
// its strips' width over turn, convexity of its bends, joins = the faces met across the
// outer bends of its run (the strips joined along their spines: one edge round, where the
// chain may hold all the rounds of a box meeting at its corner balls), or of the chain
// when the run meets nothing outside. Only faceted parts are read this way (the caller checks DetectFaceted),
// so nothing changes on B-rep parts.
#ifndef SHELLSEG_CORE_FACETED_BLENDS_H_
#define SHELLSEG_CORE_FACETED_BLENDS_H_

#include <vector>

#include "core/face_type.h"
#include "core/fillets.h"
#include "core/model.h"
#include "core/params.h"

namespace shellseg {

// Largest angle between two facets' normals read as a mesh's step over a curved surface,
// degrees. Meshers step a curved surface by their angular deflection (15-20 deg for STL
// exports, tests/gen/dialect.h); 30 leaves room for the linear deflection's uneven steps.
inline constexpr double kFacetBendMaxDeg = 30.0;
// Strips of one chain meeting across a bend below this angle, degrees, are pieces of one
// row of the blend's mesh (small facets leave a row a few degrees out of plane), far below
// the mesher's step between rows (15-20 deg).
inline constexpr double kFacetRowBendMaxDeg = 6.0;
// UnifyFacetedRuns moves runs of at least this many facets only.
inline constexpr size_t kFacetRunMinFacets = 10;
// A strip is at most this share of the part's bounding-box diagonal wide.
inline constexpr double kFacetStripMaxWidthRel = 0.05;

struct FacetedBlendReport {
  int patches = 0;  // planar patches (coplanar facets)
  int strips = 0;   // patches that are narrow strips of a curved surface
  int chains = 0;   // chains of strips
  int fillet_chains = 0;
  int fillet_faces = 0;  // faces added to the fillet set
  // The facets of each run of a fillet chain (one edge round, or one patch of a corner
  // ball), the facets a B-rep blend face would be (UnifyFacetedRuns).
  std::vector<std::vector<int>> runs;
};

// Adds the virtual fillets of a faceted model to `fillets` (faces already fillets are
// left as they are). Never fails.
FacetedBlendReport AddFacetedBlends(const Model& model, const Params& params,
                                    FilletSet* fillets);

// The stages type a faceted blend facet by facet, where a B-rep blend is one face and takes
// one type (paper 3). The rim round a B-rep part has on its parting line is one inner
// face, TRANSITION with the rim (4.2.4: the rim's fillets are the transition's); meshed,
// the parting line runs between its strips and its lower strips read OUTER_WALL. Every
// facet of a run the parting line runs through (along an edge between two of its facets)
// becomes TRANSITION when some of them are. `parting_line`: its edges (4.1.5).
void UnifyFacetedRuns(const Model& model, const FacetedBlendReport& report,
                      const std::vector<int>& parting_line, std::vector<FaceType>* types);

}  // namespace shellseg

#endif  // SHELLSEG_CORE_FACETED_BLENDS_H_
