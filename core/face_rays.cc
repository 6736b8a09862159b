#include "core/face_rays.h"

#include <cmath>
#include <map>

namespace shellseg {

Vec3 AxisVector(RayDir d) {
  switch (d) {
    case RayDir::kPosX: return {1, 0, 0};
    case RayDir::kNegX: return {-1, 0, 0};
    case RayDir::kPosY: return {0, 1, 0};
    case RayDir::kNegY: return {0, -1, 0};
    case RayDir::kPosZ: return {0, 0, 1};
    case RayDir::kNegZ: return {0, 0, -1};
    default: return {0, 0, 0};
  }
}

RayDir ClosestAxis(const Vec3& n) {
  const double ax = std::abs(n.x), ay = std::abs(n.y), az = std::abs(n.z);
  if (az >= ax && az >= ay) return n.z >= 0 ? RayDir::kPosZ : RayDir::kNegZ;
  if (ax >= ay) return n.x >= 0 ? RayDir::kPosX : RayDir::kNegX;
  return n.y >= 0 ? RayDir::kPosY : RayDir::kNegY;
}

FaceRays::FaceRays(const Model& model, const RayCaster& rays, double lift)
    : model_(model),
      rays_(rays),
      cache_(model.FaceCount()),
      cached_(model.FaceCount()),
      lift_(lift) {
  for (auto& c : cached_) c.fill(false);
}

const std::vector<RayHit>& FaceRays::SampleHits(int f, RayDir d) const {
  const int di = static_cast<int>(d);
  std::vector<RayHit>& out = cache_[f][di];
  if (cached_[f][di]) return out;
  const std::vector<FaceSample>& samples = model_.face(f).samples;
  std::vector<Ray> batch(samples.size());
  for (size_t i = 0; i < samples.size(); ++i) {
    batch[i].origin = samples[i].point;
    batch[i].from_face = f;
    if (d == RayDir::kNormal) {
      batch[i].direction = samples[i].normal;
    } else if (d == RayDir::kAntiNormal) {
      batch[i].direction = -samples[i].normal;
    } else {
      batch[i].direction = AxisVector(d);
      // Grazing rays start lifted off the face (see Params::grazing_ray_lift_rel).
      if (std::abs(batch[i].direction.Dot(samples[i].normal)) < 0.2) {
        batch[i].origin = samples[i].point + samples[i].normal * lift_;
      }
    }
  }
  out.resize(samples.size());
  rays_.FirstHits(batch, absl::MakeSpan(out));
  rays_cast_ += samples.size();
  cached_[f][di] = true;
  return out;
}

double FaceRays::HitShare(int f, RayDir d) const {
  return ShareWhere(f, d, [](int) { return true; });
}

int FaceRays::ClosestFace(int f, RayDir d, double* distance) const {
  const std::vector<RayHit>& hits = SampleHits(f, d);
  const std::vector<FaceSample>& s = model_.face(f).samples;
  std::map<int, double> votes;  // face (-1 = escapes) -> weight
  for (size_t i = 0; i < hits.size(); ++i) votes[hits[i].face] += s[i].weight;
  int best = -1;
  double best_w = -1;
  // Ties go to the primary sample's answer (samples[0]).
  const int primary = hits.empty() ? -1 : hits[0].face;
  for (const auto& [face, w] : votes) {
    if (w > best_w + 1e-12 || (std::abs(w - best_w) <= 1e-12 && face == primary)) {
      best = face;
      best_w = w;
    }
  }
  if (distance) {
    *distance = std::numeric_limits<double>::infinity();
    for (const RayHit& h : hits) {
      if (h.face == best && best >= 0) {
        *distance = h.distance;
        break;
      }
    }
  }
  return best;
}

RayHit FaceRays::Cast(const Vec3& origin, const Vec3& dir, int from_face) const {
  ++rays_cast_;
  return rays_.FirstHit(Ray{origin, dir, from_face});
}

}  // namespace shellseg
