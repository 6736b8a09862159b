// Stage 4.1: separation of inner and outer faces and the parting line.
#ifndef SHELLSEG_CORE_SEPARATION_H_
#define SHELLSEG_CORE_SEPARATION_H_

#include <string>
#include <vector>

#include "core/face_type.h"
#include "core/stage_context.h"

namespace shellseg {

// Step 1-2 candidates (4.1.1, 4.1.2).
enum class Candidate { kInner, kWall, kOuter, kThroughHole };

struct SeparationResult {
  std::vector<Side> side;            // per face: inner, outer or through hole
  std::vector<Candidate> candidate;  // per face, after step 2
  std::vector<bool> marked;          // 4.1.1 Region I condition (3)
  std::vector<int> transition_edges; // edges between an inner and an outer face
  std::vector<std::vector<int>> loops;  // transition edges grouped into loops (4.1.5)
  std::vector<bool> loop_closed;
  int parting_loop = -1;             // index into loops, -1 if none
  std::vector<int> parting_line;     // edges of loops[parting_loop]
  bool parting_line_closed = false;
  // The shell's thickness as the inner faces see the outer skin behind them
  // (EstimateShellThickness on `side`), measured once for every later stage.
  double shell_thickness = 0;
  // Groups of candidate inner faces that ended on the outer side (G_cif, 4.4.3.5).
  std::vector<std::vector<int>> outer_candidate_inner_groups;
  std::vector<std::string> warnings;
};

// Steps 1-5 of 4.1.
SeparationResult SeparateInnerOuter(const StageContext& ctx);

// Pieces exposed for tests.
std::vector<Candidate> ClassifyCandidates(const StageContext& ctx, std::vector<bool>* marked);
// 4.1.1 extension: the outer skin recognized by what it sees (see the .cc).
bool IsOuterSkinByVisibility(const StageContext& ctx, int f);
// Loops of the given edges (connected through shared vertices), longest first.
std::vector<std::vector<int>> EdgeLoops(const Model& model, const std::vector<int>& edges,
                                        std::vector<bool>* closed);

}  // namespace shellseg

#endif  // SHELLSEG_CORE_SEPARATION_H_
