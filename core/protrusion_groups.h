// Protrusion groups: every connected protrusion feature (rib, boss, tube...), inner
// and outer, with its faces, bounding box and contour on the thin shell (paper 4.3.4,
// 4.4.5; the contour is what volume decomposition cuts along).
#ifndef SHELLSEG_CORE_PROTRUSION_GROUPS_H_
#define SHELLSEG_CORE_PROTRUSION_GROUPS_H_

#include <vector>

#include "core/face_type.h"
#include "core/model.h"
#include "core/recognition.h"

namespace shellseg {

// Groups faces of type kInnerProtrusion / kOuterProtrusion by adjacency (a group
// never mixes sides). Contour edges: edges between a group face and a face that is
// neither in the group nor a through-hole face.
std::vector<ProtrusionGroup> GroupProtrusions(const Model& model,
                                              const std::vector<FaceType>& types);

}  // namespace shellseg

#endif  // SHELLSEG_CORE_PROTRUSION_GROUPS_H_
