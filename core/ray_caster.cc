#include "core/ray_caster.h"

#include <algorithm>
#include <atomic>
#include <cfloat>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <string>
#include <vector>

#include <embree3/rtcore.h>

#include <BRep_Tool.hxx>
#include <Poly_Triangulation.hxx>
#include <Standard_Failure.hxx>
#include <TopLoc_Location.hxx>

#include "absl/strings/str_cat.h"
#include "core/embree_device.h"
#include "core/model.h"
#include "core/params.h"

namespace shellseg {
namespace {

// Self-hits. A ray leaving a face starts on the face's exact surface, but the mesh
// lies up to the tessellation tolerance off it along the normal, so the ray may cross
// its own face's triangles near the start: a false self-hit.
//  - Hits on the own face closer than self_skip (this many tolerances, along the ray)
//    are always ignored; 4x leaves room for the start offset and rounding.
constexpr double kSelfSkipTolerances = 4.0;
//  - Farther out, a normal offset of self_skip stretches along the ray by 1/|cos| of
//    the angle between the ray and the triangle normal: a ray leaving a curved face
//    nearly tangentially (a +Z ray from a wall with a few degrees of draft, paper
//    4.1) crosses its own chords far from the start. Within that window (|cos|
//    floored at this value, 87 degrees, to keep it bounded) an own-face crossing is
//    ignored only if it crosses the mesh in the same sense (into or out of the
//    material) as the nearest own-face crossing: a false self-hit always crosses in
//    the sense the ray left in, a real re-hit of the same face (across a concave face,
//    out through a convex one) in the opposite sense.
constexpr float kSelfSkipMinCosine = 0.05f;
// Own-face crossings kept per query for that decision; more than a handful inside
// the window means the ray runs along the face, and the extra ones are ignored.
constexpr int kMaxWindowCrossings = 16;
// A ray leaving a face starts this fraction of the part's diagonal off it, so a hit
// on a neighbour at the start point (a concave edge) is not reported at distance 0.
constexpr double kStartOffsetRel = 1e-6;
// ... plus this many float ulps of the largest coordinate: origins and vertices are
// single precision in Embree, so a smaller offset would be lost in rounding.
constexpr double kStartOffsetUlps = 16.0;

// BVH quality. A part is traced with only ~20 rays per face, so the build dominates:
// on one build thread (embree_device.cc), 1000-face parts (40k-49k triangles, 17k-19k
// rays), thread CPU ms build + trace: MEDIUM (binned SAH) 11.0 + 5.9 and 17.1 + 8.4,
// LOW (Morton) 2.5 + 8.2 and 3.3 + 9.7, so LOW. A first try of LOW (48bef08) was
// reverted when a benchmark run saw OCCT's BRepMesh throw "initParameters : invalid
// parameter value" afterwards, suspected to be floating-point state left by Embree; it
// is not: the Morton build and the queries leave MXCSR's control bits and the x87
// control word as they were, BRepMesh meshes a fresh shape the same after them
// (ray_caster_test: BuildAndQueriesLeaveFloatingPointStateAndMeshingIntact), and the
// EndToEnd benchmarks (OCCT's read + mesh after ours on the same thread) all pass.
// A few rays in a thousand answer differently at ties (grazing, shared edges); the
// recognition results were identical to MEDIUM's on every face of the labelled
// families and the real corpus when this was chosen. HIGH (spatial
// splits) built 1.5-5x slower than MEDIUM for no consistent query gain. 8-wide packets
// were no faster than single rays for these incoherent rays, so the batch forms loop
// rtcIntersect1.
constexpr RTCBuildQuality kBuildQuality = RTC_BUILD_QUALITY_LOW;

// An own-face crossing inside the self-skip window.
struct WindowCrossing {
  float distance;
  bool entering;  // direction . triangle normal < 0 (the sense is all that matters:
                  // one face's triangles are wound consistently)
};

// The per-query state handed to the filter. Embree passes the context pointer
// through unchanged, so it is extended by putting RTCIntersectContext first.
struct QueryContext {
  RTCIntersectContext embree;
  const int* triangle_face = nullptr;
  int from_face = -1;
  float self_skip = 0;
  std::vector<RayHit>* collected = nullptr;  // AllHits: every accepted crossing
  WindowCrossing window[kMaxWindowCrossings];
  int window_count = 0;

  // The real re-hits of the own face among the window crossings, nearest first:
  // beyond self_skip and crossing in the other sense than the nearest one.
  template <typename Visit>
  void ForEachRealWindowHit(Visit visit) {
    std::sort(window, window + window_count,
              [](const WindowCrossing& a, const WindowCrossing& b) {
                return a.distance < b.distance;
              });
    for (int i = 1; i < window_count; ++i) {
      if (window[i].distance >= self_skip && window[i].entering != window[0].entering) {
        if (!visit(window[i].distance)) return;
      }
    }
  }
};
static_assert(offsetof(QueryContext, embree) == 0,
              "Embree hands back the RTCIntersectContext pointer");

// Runs inside Embree's traversal for every candidate hit (the ray's tfar holds the
// candidate's distance). Own-face hits inside the self-skip window are recorded and
// rejected (resolved after traversal); in AllHits mode every other hit is recorded
// and rejected so that traversal goes on. Must not throw: an exception must never
// unwind through Embree's C frames.
void FilterHits(const RTCFilterFunctionNArguments* args) noexcept {
  auto* ctx = reinterpret_cast<QueryContext*>(args->context);
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] != -1) continue;
    const unsigned prim = RTCHitN_primID(args->hit, args->N, i);
    const float t = RTCRayN_tfar(args->ray, args->N, i);
    const int face = ctx->triangle_face[prim];
    if (face == ctx->from_face && t < ctx->self_skip / kSelfSkipMinCosine) {
      // Geometric normal of the triangle (not normalized) against the unit direction.
      const float nx = RTCHitN_Ng_x(args->hit, args->N, i);
      const float ny = RTCHitN_Ng_y(args->hit, args->N, i);
      const float nz = RTCHitN_Ng_z(args->hit, args->N, i);
      const float n = std::sqrt(nx * nx + ny * ny + nz * nz);
      const float along = nx * RTCRayN_dir_x(args->ray, args->N, i) +
                          ny * RTCRayN_dir_y(args->ray, args->N, i) +
                          nz * RTCRayN_dir_z(args->ray, args->N, i);
      const float cosine = n > 0 ? std::abs(along) / n : 0.0f;
      if (t * std::max(cosine, kSelfSkipMinCosine) < ctx->self_skip) {
        if (ctx->window_count < kMaxWindowCrossings) {
          ctx->window[ctx->window_count++] = WindowCrossing{t, along < 0};
        }
        args->valid[i] = 0;
        continue;
      }
    }
    if (ctx->collected != nullptr) {
      // A hit lost to out-of-memory is dropped: nothing may unwind through Embree.
      try {
        ctx->collected->push_back(RayHit{face, t});
      } catch (...) {
      }
      args->valid[i] = 0;
    }
  }
}

}  // namespace

struct RayCaster::Impl {
  RTCScene scene = nullptr;
  std::vector<int> triangle_face;
  float start_offset = 0;
  float self_skip = 0;
  double merge_distance = 0;
  mutable std::atomic<size_t> rays{0};

  ~Impl() {
    if (scene != nullptr) rtcReleaseScene(scene);
  }

  // Fills the Embree ray; false if the ray has no usable direction or origin.
  // The direction is normalized so distances are always in mm.
  bool SetUp(const Ray& ray, RTCRay* out) const {
    const double norm = ray.direction.Norm();
    if (!(norm > 0) || !std::isfinite(norm) || !std::isfinite(ray.origin.x) ||
        !std::isfinite(ray.origin.y) || !std::isfinite(ray.origin.z)) {
      return false;
    }
    out->org_x = static_cast<float>(ray.origin.x);
    out->org_y = static_cast<float>(ray.origin.y);
    out->org_z = static_cast<float>(ray.origin.z);
    out->dir_x = static_cast<float>(ray.direction.x / norm);
    out->dir_y = static_cast<float>(ray.direction.y / norm);
    out->dir_z = static_cast<float>(ray.direction.z / norm);
    out->tnear = ray.from_face >= 0 ? start_offset : 0.0f;
    out->tfar = std::numeric_limits<float>::infinity();
    out->time = 0;
    out->mask = 0xFFFFFFFFu;
    out->id = 0;
    out->flags = 0;
    return true;
  }

  // A filter is only installed when there is something to filter, so plain rays
  // (from_face = -1) traverse at full speed.
  void InitContext(const Ray& ray, std::vector<RayHit>* collected, QueryContext* ctx) const {
    rtcInitIntersectContext(&ctx->embree);
    ctx->triangle_face = triangle_face.data();
    ctx->from_face = ray.from_face;
    ctx->self_skip = self_skip;
    ctx->collected = collected;
    if (ray.from_face >= 0 || collected != nullptr) ctx->embree.filter = FilterHits;
  }

  RayHit First(const Ray& ray) const {
    RTCRayHit ray_hit;
    if (!SetUp(ray, &ray_hit.ray)) return RayHit{};
    ray_hit.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    ray_hit.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    QueryContext ctx;
    InitContext(ray, nullptr, &ctx);
    rtcIntersect1(scene, &ctx.embree, &ray_hit);
    rays.fetch_add(1, std::memory_order_relaxed);
    RayHit best;
    if (ray_hit.hit.geomID != RTC_INVALID_GEOMETRY_ID) {
      best = RayHit{triangle_face[ray_hit.hit.primID], ray_hit.ray.tfar};
    }
    // Every window crossing nearer than `best` was seen: Embree only culls beyond the
    // current nearest hit.
    ctx.ForEachRealWindowHit([&](float distance) {
      if (distance < best.distance) best = RayHit{ray.from_face, distance};
      return false;
    });
    return best;
  }

  bool Any(const Ray& ray) const {
    RTCRay embree_ray;
    if (!SetUp(ray, &embree_ray)) return false;
    QueryContext ctx;
    InitContext(ray, nullptr, &ctx);
    rtcOccluded1(scene, &ctx.embree, &embree_ray);
    rays.fetch_add(1, std::memory_order_relaxed);
    // Embree marks an occluded ray by setting tfar to -inf.
    if (embree_ray.tfar < 0) return true;
    bool real_window_hit = false;
    ctx.ForEachRealWindowHit([&](float) {
      real_window_hit = true;
      return false;
    });
    return real_window_hit;
  }
};

absl::StatusOr<std::unique_ptr<RayCaster>> RayCaster::Build(const Model& model) {
  // The tolerance is the default linear deflection (Params, relative to the part's
  // diagonal), raised to the largest deflection BRepMesh recorded on a face when the
  // mesh is coarser than that. The recorded value alone is no floor: BRepMesh stores
  // the deflection it actually met, ~1e-14 on planar faces, which would leave no
  // margin for single-precision rounding.
  double tolerance = Params{}.linear_deflection_rel * model.Diagonal();
  try {
    for (int f = 0; f < model.FaceCount(); ++f) {
      TopLoc_Location location;
      const Handle(Poly_Triangulation) triangulation =
          BRep_Tool::Triangulation(model.occ_face(f), location);
      if (!triangulation.IsNull() && std::isfinite(triangulation->Deflection())) {
        tolerance = std::max(tolerance, triangulation->Deflection());
      }
    }
  } catch (const Standard_Failure& e) {
    return absl::InternalError(
        absl::StrCat("reading the face triangulations failed: ", e.GetMessageString()));
  }
  return Build(model.mesh(), tolerance);
}

absl::StatusOr<std::unique_ptr<RayCaster>> RayCaster::Build(const Mesh& mesh,
                                                             double tessellation_tolerance) {
  // Exception firewall: nothing thrown below (allocation, our own code) escapes.
  try {
    const size_t triangle_count = mesh.TriangleCount();
    if (triangle_count == 0) {
      return absl::InvalidArgumentError("cannot build a ray caster: the mesh has no triangles");
    }
    if (mesh.indices.size() != 3 * triangle_count) {
      return absl::InvalidArgumentError(absl::StrCat(
          "mesh has ", mesh.indices.size(), " indices for ", triangle_count, " triangles"));
    }
    if (mesh.positions.size() % 3 != 0 || mesh.positions.empty()) {
      return absl::InvalidArgumentError(absl::StrCat(
          "mesh positions hold ", mesh.positions.size(), " floats, not xyz triples"));
    }
    if (!(tessellation_tolerance > 0) || !std::isfinite(tessellation_tolerance)) {
      return absl::InvalidArgumentError(
          absl::StrCat("tessellation tolerance must be > 0, got ", tessellation_tolerance));
    }
    const size_t vertex_count = mesh.positions.size() / 3;
    if (vertex_count > std::numeric_limits<std::uint32_t>::max() ||
        triangle_count > std::numeric_limits<std::uint32_t>::max()) {
      return absl::InvalidArgumentError("mesh is too large for 32-bit indices");
    }
    // The checks first reduce over the whole array without a branch per element (the
    // compiler vectorizes these), and only a failed one looks for the first culprit.
    std::uint32_t largest_index = 0;
    for (const std::uint32_t i : mesh.indices) largest_index = std::max(largest_index, i);
    if (largest_index >= vertex_count) {
      for (size_t i = 0; i < mesh.indices.size(); ++i) {
        if (mesh.indices[i] >= vertex_count) {
          return absl::InvalidArgumentError(absl::StrCat(
              "triangle ", i / 3, " refers to vertex ", mesh.indices[i], " of ", vertex_count));
        }
      }
    }
    int smallest_face = 0;
    for (const int f : mesh.triangle_face) smallest_face = std::min(smallest_face, f);
    if (smallest_face < 0) {
      for (size_t t = 0; t < triangle_count; ++t) {
        if (mesh.triangle_face[t] < 0) {
          return absl::InvalidArgumentError(
              absl::StrCat("triangle ", t, " has face index ", mesh.triangle_face[t]));
        }
      }
    }
    // Finite: x - x is 0 for every finite float and NaN for infinities and NaNs, so one
    // sum of them is NaN exactly when some coordinate is not finite.
    float non_finite = 0;
    for (const float c : mesh.positions) non_finite += c - c;
    if (non_finite != 0) {
      for (size_t v = 0; v < vertex_count; ++v) {
        for (int k = 0; k < 3; ++k) {
          if (!std::isfinite(mesh.positions[3 * v + k])) {
            return absl::InvalidArgumentError(absl::StrCat("mesh vertex ", v, " is not finite"));
          }
        }
      }
    }
    // The box and the largest coordinate (a min/max, the same in any order) over floats:
    // each converts to double exactly.
    float lo[3] = {std::numeric_limits<float>::max(), std::numeric_limits<float>::max(),
                   std::numeric_limits<float>::max()};
    float hi[3] = {std::numeric_limits<float>::lowest(), std::numeric_limits<float>::lowest(),
                   std::numeric_limits<float>::lowest()};
    for (size_t v = 0; v < vertex_count; ++v) {
      for (int k = 0; k < 3; ++k) {
        const float c = mesh.positions[3 * v + k];
        lo[k] = std::min(lo[k], c);
        hi[k] = std::max(hi[k], c);
      }
    }
    Box3 box;
    box.Add(Vec3{lo[0], lo[1], lo[2]});
    box.Add(Vec3{hi[0], hi[1], hi[2]});
    double largest_coordinate = 0;
    for (int k = 0; k < 3; ++k) {
      largest_coordinate =
          std::max({largest_coordinate, std::abs(static_cast<double>(lo[k])),
                    std::abs(static_cast<double>(hi[k]))});
    }
    const double diagonal = box.Diagonal();
    if (!(diagonal > 0)) {
      return absl::InvalidArgumentError("mesh is degenerate: its bounding box has no extent");
    }

    absl::StatusOr<RTCDevice> device = SharedEmbreeDevice();
    if (!device.ok()) return device.status();
    // Drop any error left on this thread by an earlier, unrelated call.
    (void)TakeEmbreeError(*device, "");

    auto impl = std::make_unique<Impl>();
    impl->triangle_face = mesh.triangle_face;
    impl->scene = rtcNewScene(*device);
    if (absl::Status s = TakeEmbreeError(*device, "rtcNewScene"); !s.ok()) return s;
    // ROBUST: watertight traversal, so a ray through a shared triangle edge is never
    // lost between the two triangles (AllHits counts crossings for parity checks).
    rtcSetSceneFlags(impl->scene, RTC_SCENE_FLAG_ROBUST | RTC_SCENE_FLAG_CONTEXT_FILTER_FUNCTION);
    rtcSetSceneBuildQuality(impl->scene, kBuildQuality);

    RTCGeometry geometry = rtcNewGeometry(*device, RTC_GEOMETRY_TYPE_TRIANGLE);
    if (absl::Status s = TakeEmbreeError(*device, "rtcNewGeometry"); !s.ok()) return s;
    // Embree-allocated buffers are aligned and padded as its SIMD loads require.
    auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(
        geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), vertex_count));
    auto* indices = static_cast<std::uint32_t*>(
        rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                3 * sizeof(std::uint32_t), triangle_count));
    if (absl::Status s = TakeEmbreeError(*device, "rtcSetNewGeometryBuffer");
        !s.ok() || vertices == nullptr || indices == nullptr) {
      rtcReleaseGeometry(geometry);
      return s.ok() ? absl::ResourceExhaustedError("Embree returned no geometry buffer") : s;
    }
    std::copy(mesh.positions.begin(), mesh.positions.end(), vertices);
    std::copy(mesh.indices.begin(), mesh.indices.end(), indices);
    rtcSetGeometryBuildQuality(geometry, kBuildQuality);
    rtcCommitGeometry(geometry);
    rtcAttachGeometry(impl->scene, geometry);
    rtcReleaseGeometry(geometry);  // the scene holds it now
    if (absl::Status s = TakeEmbreeError(*device, "committing the triangle geometry"); !s.ok()) {
      return s;
    }
    // Committed once; the scene is never modified afterwards, which is what makes the
    // const queries safe to run from many threads.
    rtcCommitScene(impl->scene);
    if (absl::Status s = TakeEmbreeError(*device, "rtcCommitScene"); !s.ok()) return s;

    impl->start_offset = static_cast<float>(kStartOffsetRel * diagonal +
                                            kStartOffsetUlps * FLT_EPSILON * largest_coordinate);
    impl->self_skip = static_cast<float>(kSelfSkipTolerances * tessellation_tolerance);
    impl->merge_distance = tessellation_tolerance;

    std::unique_ptr<RayCaster> caster(new RayCaster());
    caster->start_offset_ = impl->start_offset;
    caster->self_skip_ = impl->self_skip;
    caster->tessellation_tolerance_ = tessellation_tolerance;
    caster->impl_ = std::move(impl);
    return caster;
  } catch (const std::bad_alloc&) {
    return absl::ResourceExhaustedError("out of memory building the ray caster");
  } catch (const std::exception& e) {
    return absl::InternalError(absl::StrCat("building the ray caster failed: ", e.what()));
  } catch (...) {
    return absl::InternalError("building the ray caster failed with an unknown exception");
  }
}

RayCaster::~RayCaster() = default;

RayHit RayCaster::FirstHit(const Ray& ray) const { return impl_->First(ray); }

bool RayCaster::AnyHit(const Ray& ray) const { return impl_->Any(ray); }

std::vector<RayHit> RayCaster::AllHits(const Ray& ray) const {
  std::vector<RayHit> hits;
  RTCRayHit ray_hit;
  if (!impl_->SetUp(ray, &ray_hit.ray)) return hits;
  ray_hit.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  ray_hit.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  hits.reserve(16);
  QueryContext ctx;
  impl_->InitContext(ray, &hits, &ctx);
  // The filter records and rejects every hit, so one traversal visits them all.
  rtcIntersect1(impl_->scene, &ctx.embree, &ray_hit);
  impl_->rays.fetch_add(1, std::memory_order_relaxed);
  ctx.ForEachRealWindowHit([&](float distance) {
    hits.push_back(RayHit{ray.from_face, distance});
    return true;
  });

  std::sort(hits.begin(), hits.end(), [](const RayHit& a, const RayHit& b) {
    return a.distance < b.distance || (a.distance == b.distance && a.face < b.face);
  });
  // One crossing per cluster: the nearest hit stands for every hit within the
  // tolerance after it (the two triangles of a shared edge, or the same triangle
  // reported twice by a spatial-split BVH). Measured from the cluster's first hit so
  // that a run of close hits never chains into one.
  size_t kept = 0;
  for (size_t i = 0; i < hits.size(); ++i) {
    if (kept > 0 && hits[i].distance - hits[kept - 1].distance < impl_->merge_distance) continue;
    hits[kept++] = hits[i];
  }
  hits.resize(kept);
  return hits;
}

void RayCaster::FirstHits(absl::Span<const Ray> rays, absl::Span<RayHit> out) const {
  const size_t n = std::min(rays.size(), out.size());
  for (size_t i = 0; i < n; ++i) out[i] = impl_->First(rays[i]);
}

void RayCaster::AnyHits(absl::Span<const Ray> rays, absl::Span<bool> out) const {
  const size_t n = std::min(rays.size(), out.size());
  for (size_t i = 0; i < n; ++i) out[i] = impl_->Any(rays[i]);
}

size_t RayCaster::ray_count() const { return impl_->rays.load(std::memory_order_relaxed); }

}  // namespace shellseg
