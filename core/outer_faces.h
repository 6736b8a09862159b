// Stage 4.4: outer face types (outer wall, outer bottom, flange, outer protrusion),
// the outer bottom and wall types, and the step transition update (4.4.3.1).
#ifndef SHELLSEG_CORE_OUTER_FACES_H_
#define SHELLSEG_CORE_OUTER_FACES_H_

#include <optional>
#include <vector>

#include "core/face_type.h"
#include "core/separation.h"
#include "core/stage_context.h"
#include "core/transition.h"

namespace shellseg {

struct OuterResult {
  // Per face; set for outer faces (kTransition where step 3 moved the parting line).
  std::vector<std::optional<FaceType>> type;
  ConcavityType bottom_type = ConcavityType::kNonConcave;
  ConcavityType wall_type = ConcavityType::kNonConcave;
  bool step_transition = false;  // 4.4.3.1 turned outer faces into transition faces
  std::vector<std::string> warnings;
};

OuterResult RecognizeOuterFaces(const StageContext& ctx, const SeparationResult& sep,
                                const TransitionResult& transition);

}  // namespace shellseg

#endif  // SHELLSEG_CORE_OUTER_FACES_H_
