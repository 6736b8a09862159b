// Embree ray queries on a Model's tessellation (paper 4.1-4.4: every "project a line
// from f_i towards d and check what it intersects"). The scene is built and committed
// once per part and never changed while rays fly; queries are const and thread-safe.
#ifndef SHELLSEG_CORE_RAY_CASTER_H_
#define SHELLSEG_CORE_RAY_CASTER_H_

#include <limits>
#include <memory>
#include <vector>

#include "absl/status/statusor.h"
#include "absl/types/span.h"
#include "core/geom.h"

namespace shellseg {

class Model;
struct Mesh;

struct Ray {
  Vec3 origin;
  Vec3 direction;      // unit
  int from_face = -1;  // face the ray leaves; its own nearby triangles are ignored
};

struct RayHit {
  int face = -1;  // -1: no hit (the ray reaches the bounding box)
  double distance = std::numeric_limits<double>::infinity();
  bool hit() const { return face >= 0; }
};

class RayCaster {
 public:
  // Builds the Embree scene from model.mesh(), every triangle mapped to its face.
  // The tessellation tolerance (the mesh's largest deviation from the exact surface)
  // is Params' default linear deflection x the diagonal, raised to the largest
  // deflection BRepMesh recorded on a face if the mesh is coarser.
  // Errors: InvalidArgument for a mesh with no triangles or inconsistent arrays,
  // Internal/ResourceExhausted when Embree fails.
  static absl::StatusOr<std::unique_ptr<RayCaster>> Build(const Model& model);
  // Same from a bare mesh (benchmarks, tests); `tessellation_tolerance` in mm, > 0.
  static absl::StatusOr<std::unique_ptr<RayCaster>> Build(const Mesh& mesh,
                                                          double tessellation_tolerance);
  ~RayCaster();
  RayCaster(const RayCaster&) = delete;
  RayCaster& operator=(const RayCaster&) = delete;

  // First face along the ray. A ray leaving `from_face` starts just off it, so it
  // never hits itself there (it may still hit the same face farther on): hits on
  // from_face closer than self_skip() are ignored, and so are those within self_skip
  // of the start along the triangle normal (up to 20 x self_skip along the ray) that
  // cross the mesh in the same sense as the nearest own-face crossing (the mesh's
  // deviation from the exact surface; a real re-hit crosses in the other sense).
  RayHit FirstHit(const Ray& ray) const;
  // Does the ray hit anything? (false: it reaches the bounding-box plane.)
  bool AnyHit(const Ray& ray) const;
  bool ReachesBoundingBox(const Ray& ray) const { return !AnyHit(ray); }
  // Every surface crossing along the ray, nearest first; crossings closer together
  // than the tessellation tolerance (a ray through a shared triangle edge) count once.
  std::vector<RayHit> AllHits(const Ray& ray) const;
  int HitCount(const Ray& ray) const { return static_cast<int>(AllHits(ray).size()); }

  // Batch forms; `out` must have rays.size() elements.
  void FirstHits(absl::Span<const Ray> rays, absl::Span<RayHit> out) const;
  void AnyHits(absl::Span<const Ray> rays, absl::Span<bool> out) const;

  // Distance a ray starts off its face, and the self-hit window, in mm.
  double start_offset() const { return start_offset_; }
  double self_skip() const { return self_skip_; }
  // Largest deviation of the mesh from the exact surface, mm; AllHits merges
  // crossings closer together than this.
  double tessellation_tolerance() const { return tessellation_tolerance_; }
  size_t ray_count() const;  // rays traced so far (for benchmarks)

 private:
  RayCaster() = default;
  struct Impl;
  std::unique_ptr<Impl> impl_;
  double start_offset_ = 0, self_skip_ = 0, tessellation_tolerance_ = 0;
};

}  // namespace shellseg

#endif  // SHELLSEG_CORE_RAY_CASTER_H_
