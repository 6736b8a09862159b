// The recognizer's result and its one entry point (paper section 4, Fig. 4).
#ifndef SHELLSEG_CORE_RECOGNITION_H_
#define SHELLSEG_CORE_RECOGNITION_H_

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "absl/status/statusor.h"
#include "core/face_type.h"
#include "core/geom.h"
#include "core/params.h"
#include "core/step_loader.h"

namespace shellseg {

struct FaceResult {
  int index = 0;  // face index contract (core/step_loader.h)
  FaceType type = FaceType::kInnerProtrusion;
  Side side = Side::kInner;
  bool is_fillet = false;
  int hole_id = -1;              // index into Recognition::holes, -1 if none
  int protrusion_group_id = -1;  // index into Recognition::protrusion_groups
  Vec3 centroid;
  double area = 0;
};

struct ProtrusionGroup {
  int id = 0;
  Side side = Side::kInner;
  std::vector<int> faces;
  Box3 box;
  std::vector<int> contour_edges;  // edges where the group meets the thin shell
};

struct HoleResult {
  int id = 0;
  bool through = false;
  std::vector<int> faces;
  double perimeter_mm = 0;
  bool across_faces = false;  // found via a (multi-)virtual loop over several faces
};

struct FilletResult {
  int face = 0;
  bool vertex_blend = false;  // VBF; otherwise EBF
  double radius_mm = 0;
  std::vector<int> joins;  // faces the fillet blends
};

struct StageTiming {
  std::string stage;
  double ms = 0;
};

struct Recognition {
  std::vector<FaceResult> faces;  // one per face, by index
  TransitionType transition = TransitionType::kSimple;
  ConcavityType outer_bottom = ConcavityType::kNonConcave;
  ConcavityType outer_wall = ConcavityType::kNonConcave;
  std::vector<int> parting_line;  // edge indices (TopExp::MapShapes(shape, EDGE) order)
  bool parting_line_closed = false;
  std::vector<ProtrusionGroup> protrusion_groups;
  std::vector<HoleResult> holes;
  std::vector<FilletResult> fillets;
  // Mold opening direction the part was read along (unit, the part's own coordinates):
  // Params::opening_direction, or the automatic choice (core/opening_direction.h).
  // opening_direction_auto: chosen from the part's shape (false: the caller's value or,
  // when the part showed no clear cavity, the default kept with a warning).
  // Confidence of an automatic choice in [0, 1] (0 when not automatic).
  Vec3 opening_direction{0, 0, 1};
  bool opening_direction_auto = false;
  double opening_direction_confidence = 0;
  std::vector<std::string> warnings;
  std::vector<StageTiming> timings;
  int face_count = 0;
  int edge_count = 0;

  // Faces per FaceType, indexed by static_cast<int>(FaceType).
  std::vector<int> CountsByType() const;
};

// Progress hook: `report` is told each stage as it starts (fraction of the whole run
// in [0,1]); `cancelled` is polled at stage boundaries and in long loops, and a true
// answer stops the run with absl::CancelledError.
struct Progress {
  std::function<void(std::string_view stage, double fraction)> report;
  std::function<bool()> cancelled;
};

// Runs the whole method on one solid: model layer, fillets, holes, ray caster,
// separation (4.1), transition (4.2), inner (4.3), outer (4.4), protrusion groups.
// Errors: InvalidArgument for bad params, Cancelled, Internal for OCCT failures.
absl::StatusOr<Recognition> Recognize(const Part& part, const Params& params,
                                      const Progress& progress = {});

}  // namespace shellseg

#endif  // SHELLSEG_CORE_RECOGNITION_H_
