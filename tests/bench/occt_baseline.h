// What the benchmarks compare shellseg against, in OCCT alone:
//   OcctFirstHit:  RayCaster::FirstHit's query answered on the exact B-rep by
//                  IntCurvesFace_ShapeIntersector (the same helper as
//                  tests/core/ray_caster_test.cc, which checks the two agree);
//   OcctReadAndMesh: OCCT's own STEP read + transfer + BRepMesh of every solid with
//                  the deflections Model::Build uses, the floor any STEP-to-mesh
//                  service pays before it recognizes anything.
#ifndef SHELLSEG_TESTS_BENCH_OCCT_BASELINE_H_
#define SHELLSEG_TESTS_BENCH_OCCT_BASELINE_H_

#include <memory>
#include <string_view>

#include <IntCurvesFace_ShapeIntersector.hxx>
#include <TopTools_IndexedMapOfShape.hxx>

#include "absl/status/statusor.h"
#include "core/model.h"
#include "core/params.h"
#include "core/ray_caster.h"

namespace shellseg::bench {

class OcctFirstHit {
 public:
  // Same rules as `caster`: a ray leaving from_face starts start_offset() off it and
  // ignores that face closer than self_skip(). Internal error if OCCT cannot load the
  // shape (a face without a surface, for instance).
  static absl::StatusOr<std::unique_ptr<OcctFirstHit>> Create(const Model& model,
                                                              const RayCaster& caster);
  // A ray on which OCCT throws (it does on some real B-spline faces) is answered as a
  // miss and counted in failed_rays().
  RayHit operator()(const Ray& ray);
  int failed_rays() const { return failed_rays_; }

 private:
  OcctFirstHit(const Model& model, const RayCaster& caster);
  IntCurvesFace_ShapeIntersector intersector_;
  TopTools_IndexedMapOfShape faces_;
  double start_offset_, self_skip_, far_;
  int failed_rays_ = 0;
};

struct OcctReadAndMeshTimes {
  double read_ms = 0;  // ReadStream + TransferRoots
  double mesh_ms = 0;  // BRepMesh_IncrementalMesh of each solid
  int solids = 0;
  int faces = 0;
  double total_ms() const { return read_ms + mesh_ms; }
};

// Reads `step` with STEPControl_Reader (after InitStepReaderOnce, so the unit settings
// are the ones LoadStep uses) and meshes each solid with linear deflection
// params.linear_deflection_rel x that solid's bounding-box diagonal and
// params.angular_deflection_deg, sequentially, as Model::Build does.
absl::StatusOr<OcctReadAndMeshTimes> OcctReadAndMesh(std::string_view step, const Params& params);

}  // namespace shellseg::bench

#endif  // SHELLSEG_TESTS_BENCH_OCCT_BASELINE_H_
