// Stage 4.3: inner face types (wall, bottom, step-wall, protrusion).
#ifndef SHELLSEG_CORE_INNER_FACES_H_
#define SHELLSEG_CORE_INNER_FACES_H_

#include <optional>
#include <vector>

#include "core/face_type.h"
#include "core/separation.h"
#include "core/stage_context.h"
#include "core/transition.h"

namespace shellseg {

struct InnerResult {
  // Per face; set for inner faces only (transition faces are kTransition).
  std::vector<std::optional<FaceType>> type;
};

// 4.3.1 - 4.3.4 in sequence, then the fillet priority rule (protrusion > bottom > wall).
InnerResult RecognizeInnerFaces(const StageContext& ctx, const SeparationResult& sep,
                                const TransitionResult& transition);

}  // namespace shellseg

#endif  // SHELLSEG_CORE_INNER_FACES_H_
