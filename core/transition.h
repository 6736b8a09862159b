// Stage 4.2: transition faces and the transition type.
#ifndef SHELLSEG_CORE_TRANSITION_H_
#define SHELLSEG_CORE_TRANSITION_H_

#include <string>
#include <vector>

#include "core/face_type.h"
#include "core/separation.h"
#include "core/stage_context.h"

namespace shellseg {

struct TransitionResult {
  TransitionType type = TransitionType::kSimple;
  std::vector<bool> is_transition;  // per face
  std::vector<int> g_dtr;           // inner faces on the parting line (G_dtr)
  std::vector<std::string> notes;   // why each type was rejected (for debugging)
};

// Open step (4.2.1), extruded ridge (4.2.2), depressed ridge (4.2.3) in that order,
// otherwise simple (4.2.4). The step type is settled in the outer stage (4.4.3.1).
TransitionResult ClassifyTransition(const StageContext& ctx, const SeparationResult& sep);

}  // namespace shellseg

#endif  // SHELLSEG_CORE_TRANSITION_H_
