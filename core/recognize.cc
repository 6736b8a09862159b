// The composite recognizer: runs the stages in the paper's order (Fig. 4).
#include <chrono>
#include <cmath>

#include <Standard_Failure.hxx>

#include "absl/strings/str_cat.h"
#include "core/face_rays.h"
#include "core/faceted.h"
#include "core/faceted_blends.h"
#include "core/fillets.h"
#include "core/holes.h"
#include "core/inner_faces.h"
#include "core/model.h"
#include "core/opening_direction.h"
#include "core/outer_faces.h"
#include "core/protrusion_groups.h"
#include "core/ray_caster.h"
#include "core/recognition.h"
#include "core/separation.h"
#include "core/stage_context.h"
#include "core/transition.h"

namespace shellseg {
namespace {

using Clock = std::chrono::steady_clock;

class StageClock {
 public:
  StageClock(const Progress& progress, Recognition* out) : progress_(progress), out_(out) {}
  // Starts `stage`; returns false if the caller asked to stop.
  bool Begin(const char* stage, double fraction) {
    End();
    if (progress_.cancelled && progress_.cancelled()) return false;
    if (progress_.report) progress_.report(stage, fraction);
    stage_ = stage;
    t0_ = Clock::now();
    return true;
  }
  void End() {
    if (stage_.empty()) return;
    out_->timings.push_back(
        {stage_, std::chrono::duration<double, std::milli>(Clock::now() - t0_).count()});
    stage_.clear();
  }

 private:
  const Progress& progress_;
  Recognition* out_;
  std::string stage_;
  Clock::time_point t0_;
};

absl::StatusOr<Recognition> RunStages(const Part& part, const Params& params,
                                      const Progress& progress) {
  Recognition out;
  StageClock clock(progress, &out);
  const absl::Status cancelled = absl::CancelledError("recognition cancelled");

  if (!clock.Begin("model", 0.0)) return cancelled;
  // The model with the mold opening along +Z (4.1): the caller's direction, or the one
  // core/opening_direction.h chooses from the part's shape.
  auto oriented_or = BuildOrientedModel(part.shape, params);
  if (!oriented_or.ok()) return oriented_or.status();
  const OrientedModel& oriented = *oriented_or;
  const Model& model = *oriented.model;
  clock.End();
  // Split the model build into its own timings.
  out.timings.back().stage = "topology";
  out.timings.back().ms = oriented.build.topology_ms;
  out.timings.push_back({"edges", oriented.build.edges_ms});
  out.timings.push_back({"tessellation", oriented.build.mesh_ms});
  out.timings.push_back({"face_geometry", oriented.build.face_geometry_ms});
  out.timings.push_back({"opening_direction", oriented.choice_ms + oriented.rebuild_ms});
  out.opening_direction = oriented.opening_direction;
  out.opening_direction_auto = oriented.automatic;
  out.opening_direction_confidence = oriented.automatic ? oriented.choice.confidence : 0.0;
  out.warnings = oriented.warnings;
  const FacetedReport faceted = DetectFaceted(model);
  if (auto warning = FacetedWarning(faceted)) out.warnings.push_back(*warning);

  if (!clock.Begin("fillets", 0.30)) return cancelled;
  FilletSet fillets = RecognizeFillets(model, params);
  // A faceted part's blends are strips of facets (paper 3 reads blend faces): read them
  // as fillets there only, so B-rep parts are untouched (core/faceted_blends.h).
  FacetedBlendReport faceted_blends;
  if (faceted.faceted) faceted_blends = AddFacetedBlends(model, params, &fillets);
  if (!clock.Begin("holes", 0.35)) return cancelled;
  const HoleSet holes = RecognizeHoles(model, fillets, params);
  if (!clock.Begin("bvh", 0.40)) return cancelled;
  const FaceRays rays(model, *oriented.rays, params.grazing_ray_lift_rel * model.Diagonal());
  const std::vector<std::vector<int>> across = NeighboursAcrossFillets(model, fillets);
  const std::vector<std::vector<int>> same_surface = SameSurfaceFaces(model);
  StageContext ctx{model,  fillets, holes,        rays,
                   params, across,  same_surface, progress.cancelled};

  if (!clock.Begin("separation", 0.45)) return cancelled;
  out.timings.back().ms += oriented.bvh_ms;  // "bvh" just closed; its BVH came with the model
  const SeparationResult sep = SeparateInnerOuter(ctx);
  if (!clock.Begin("transition", 0.60)) return cancelled;
  const TransitionResult transition = ClassifyTransition(ctx, sep);
  if (!clock.Begin("inner", 0.65)) return cancelled;
  const InnerResult inner = RecognizeInnerFaces(ctx, sep, transition);
  if (!clock.Begin("outer", 0.75)) return cancelled;
  const OuterResult outer = RecognizeOuterFaces(ctx, sep, transition);
  if (!clock.Begin("groups", 0.95)) return cancelled;

  const int n = model.FaceCount();
  std::vector<FaceType> types(n, FaceType::kInnerProtrusion);
  int unsettled = 0;
  for (int f = 0; f < n; ++f) {
    if (sep.side[f] == Side::kThroughHole) {
      types[f] = FaceType::kThroughHole;
    } else if (f < static_cast<int>(transition.is_opening.size()) && transition.is_opening[f]) {
      // A large opening's lining is one transition zone, also where separation left part
      // of it outside (a wall window's top faces down; 4.1.5 (c), core/transition.h).
      types[f] = FaceType::kTransition;
    } else if (sep.side[f] == Side::kInner) {
      if (inner.type[f]) {
        types[f] = *inner.type[f];
      } else {
        ++unsettled;
      }
    } else if (outer.type[f]) {
      types[f] = *outer.type[f];
    } else {
      types[f] = FaceType::kOuterProtrusion;
      ++unsettled;
    }
  }
  // A faceted blend's facets take one type, as its B-rep blend face would.
  if (faceted.faceted) UnifyFacetedRuns(model, faceted_blends, sep.parting_line, &types);
  if (unsettled > 0) {
    out.warnings.push_back(absl::StrCat(unsettled, " face(s) left untyped by the rules were "
                                                   "reported as protrusions"));
  }
  out.transition = transition.type;
  if (outer.step_transition && out.transition == TransitionType::kSimple) {
    out.transition = TransitionType::kStep;  // 4.2: the step type is settled in 4.4.3.1
  }
  out.outer_bottom = outer.bottom_type;
  out.outer_wall = outer.wall_type;
  out.parting_line = sep.parting_line;
  out.parting_line_closed = sep.parting_line_closed;
  out.protrusion_groups = GroupProtrusions(model, types);
  std::vector<int> group_of(n, -1);
  for (const ProtrusionGroup& g : out.protrusion_groups) {
    for (int f : g.faces) group_of[f] = g.id;
  }
  for (size_t h = 0; h < holes.holes.size(); ++h) {
    const Hole& hole = holes.holes[h];
    out.holes.push_back(HoleResult{static_cast<int>(h), hole.through, hole.faces,
                                   hole.perimeter_mm, hole.across_faces});
  }
  for (const Fillet& fl : fillets.fillets) {
    out.fillets.push_back(FilletResult{fl.face, fl.vertex_blend, fl.radius_mm, fl.joins});
  }
  out.faces.resize(n);
  for (int f = 0; f < n; ++f) {
    FaceResult& r = out.faces[f];
    r.index = f;
    r.type = types[f];
    r.side = SideOf(types[f]);
    r.is_fillet = fillets.IsFillet(f);
    r.hole_id = holes.hole_of_face[f];
    r.protrusion_group_id = group_of[f];
    r.centroid = model.face(f).centroid;
    r.area = model.face(f).area;
  }
  out.face_count = n;
  out.edge_count = model.EdgeCount();
  for (const std::string& w : sep.warnings) out.warnings.push_back(w);
  for (const std::string& w : outer.warnings) out.warnings.push_back(w);
  clock.End();
  if (progress.report) progress.report("done", 1.0);
  return out;
}

}  // namespace

std::vector<int> Recognition::CountsByType() const {
  std::vector<int> counts(kFaceTypeCount, 0);
  for (const FaceResult& f : faces) ++counts[static_cast<int>(f.type)];
  return counts;
}

absl::StatusOr<Recognition> Recognize(const Part& part, const Params& params,
                                      const Progress& progress) {
  if (absl::Status s = params.Validate(); !s.ok()) return s;
  if (part.shape.IsNull()) return absl::InvalidArgumentError("part has no shape");
  try {
    return RunStages(part, params, progress);
  } catch (const Standard_Failure& e) {
    return absl::InternalError(absl::StrCat("geometry kernel failure during recognition: ",
                                            e.GetMessageString()));
  } catch (const std::exception& e) {
    return absl::InternalError(absl::StrCat("recognition failed: ", e.what()));
  }
}

}  // namespace shellseg
