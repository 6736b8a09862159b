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
  // Faces lining a large through opening (a loop of transition edges kept besides the
  // parting line, 4.1.5 (c)), on whichever side separation put them: TRANSITION faces of
  // that opening, not of the rim, so the rim rules (walls hanging from it, flanges
  // parallel to it) never start from them.
  std::vector<bool> is_opening;     // per face
  std::vector<std::string> notes;   // why each type was rejected (for debugging)
};

// Open step (4.2.1), extruded ridge (4.2.2), depressed ridge (4.2.3) in that order,
// otherwise simple (4.2.4). The step type is settled in the outer stage (4.4.3.1).
TransitionResult ClassifyTransition(const StageContext& ctx, const SeparationResult& sep);

// 4.1.5 (c) extension: the faces lining each large opening (larger than l_max, so no
// hole): those on its loop standing square to the skin (or rounding / chamfering its edge),
// with the chamfers and rounds between them and the floor, all within the shell's
// thickness. A loop counts when it is closed, flat in its skin, lined along nearly all of
// it, and its lining runs into the material. Part of ClassifyTransition. Notes one line
// per loop (opening or why not) when `notes` is given.
std::vector<bool> LargeOpeningFaces(const StageContext& ctx, const SeparationResult& sep,
                                    std::vector<std::string>* notes = nullptr);

}  // namespace shellseg

#endif  // SHELLSEG_CORE_TRANSITION_H_
