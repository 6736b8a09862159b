#include "core/face_rays.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstring>
#include <limits>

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

Ray FaceRays::SampleRay(int f, RayDir d, size_t i) const {
  const FaceSample& sample = model_.face(f).samples[i];
  Ray ray;
  ray.origin = sample.point;
  ray.from_face = f;
  if (d == RayDir::kNormal) {
    ray.direction = sample.normal;
  } else if (d == RayDir::kAntiNormal) {
    ray.direction = -sample.normal;
  } else {
    ray.direction = AxisVector(d);
    // Grazing rays start lifted off the face (see Params::grazing_ray_lift_rel).
    if (std::abs(ray.direction.Dot(sample.normal)) < 0.2) {
      ray.origin = sample.point + sample.normal * lift_;
    }
  }
  return ray;
}

namespace {

bool SameBits(const Vec3& a, const Vec3& b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// The axis direction whose AxisVector is bit for bit v (+0.0 components), if any.
bool ExactAxis(const Vec3& v, RayDir* axis) {
  for (RayDir d : {RayDir::kPosX, RayDir::kNegX, RayDir::kPosY, RayDir::kNegY, RayDir::kPosZ,
                   RayDir::kNegZ}) {
    if (SameBits(v, AxisVector(d))) {
      *axis = d;
      return true;
    }
  }
  return false;
}

}  // namespace

const RayHit* FaceRays::CachedTwin(int f, RayDir d, size_t i, const Ray& ray) const {
  // Only a sample's own normal (or its reverse) can coincide with an axis ray: two axis
  // directions never agree, nor do a normal and its reverse.
  RayDir twin[2];
  int twins = 0;
  if (d == RayDir::kNormal || d == RayDir::kAntiNormal) {
    if (ExactAxis(ray.direction, &twin[0])) twins = 1;
  } else {
    twin[twins++] = RayDir::kNormal;
    twin[twins++] = RayDir::kAntiNormal;
  }
  for (int k = 0; k < twins; ++k) {
    const std::vector<RayHit>& other_hits = cache_[f][static_cast<int>(twin[k])];
    if (other_hits.empty() || other_hits[i].face == kNotCast) continue;
    const Ray other = SampleRay(f, twin[k], i);
    // The same origin, direction and face give the same Embree query, so its answer.
    if (SameBits(other.origin, ray.origin) && SameBits(other.direction, ray.direction)) {
      return &other_hits[i];
    }
  }
  return nullptr;
}

std::vector<RayHit>& FaceRays::Slots(int f, RayDir d) const {
  std::vector<RayHit>& slots = cache_[f][static_cast<int>(d)];
  if (slots.empty()) {
    slots.assign(model_.face(f).samples.size(),
                 RayHit{kNotCast, std::numeric_limits<double>::infinity()});
  }
  return slots;
}

const std::vector<RayHit>& FaceRays::SampleHits(int f, RayDir d) const {
  const int di = static_cast<int>(d);
  if (cached_[f][di]) return cache_[f][di];
  std::vector<RayHit>& out = Slots(f, d);
  batch_.clear();
  batch_samples_.clear();
  for (size_t i = 0; i < out.size(); ++i) {
    if (out[i].face != kNotCast) continue;
    const Ray ray = SampleRay(f, d, i);
    if (const RayHit* twin = CachedTwin(f, d, i, ray)) {
      out[i] = *twin;
    } else {
      batch_.push_back(ray);
      batch_samples_.push_back(i);
    }
  }
  batch_hits_.resize(batch_.size());
  rays_.FirstHits(batch_, absl::MakeSpan(batch_hits_));
  for (size_t k = 0; k < batch_.size(); ++k) out[batch_samples_[k]] = batch_hits_[k];
  rays_cast_ += batch_.size();
  cached_[f][di] = true;
  return out;
}

const RayHit& FaceRays::SampleHit(int f, RayDir d, size_t s) const {
  const int di = static_cast<int>(d);
  if (cached_[f][di]) return cache_[f][di][s];
  RayHit& hit = Slots(f, d)[s];
  if (hit.face != kNotCast) return hit;
  const Ray ray = SampleRay(f, d, s);
  if (const RayHit* twin = CachedTwin(f, d, s, ray)) {
    hit = *twin;
  } else {
    hit = rays_.FirstHit(ray);
    ++rays_cast_;
  }
  return hit;
}

bool FaceRays::Hits(int f, RayDir d) const {
  const std::vector<FaceSample>& s = model_.face(f).samples;
  const size_t n = s.size();
  double total = 0;
  bool non_negative = true;
  for (const FaceSample& sample : s) {
    total += sample.weight;
    non_negative = non_negative && sample.weight >= 0;
  }
  if (!non_negative) return HitShare(f, d) > 0.5;
  if (!(total > 0)) return false;
  // remaining_[i]: the weight of samples i.. (what they can still add to the share).
  remaining_.resize(n + 1);
  remaining_[n] = 0;
  for (size_t i = n; i-- > 0;) remaining_[i] = remaining_[i + 1] + s[i].weight;
  // The same sums in the same order as ShareWhere. w only grows, so once w / total is
  // above one half the full share is too. It can grow by at most the weight still to
  // come: below one half by more than rounding could make up, the answer is no.
  constexpr double kUndecided = 1e-9;
  double w = 0;
  for (size_t i = 0; i < n; ++i) {
    if (SampleHit(f, d, i).hit()) {
      w += s[i].weight;
      if (w / total > 0.5) return true;
    } else if ((w + remaining_[i + 1]) / total < 0.5 - kUndecided) {
      return false;
    }
  }
  return false;
}

double FaceRays::HitShare(int f, RayDir d) const {
  return ShareWhere(f, d, [](int) { return true; });
}

int FaceRays::ClosestFace(int f, RayDir d, double* distance) const {
  const std::vector<FaceSample>& s = model_.face(f).samples;
  const size_t n = s.size();
  // remaining_[i]: the weight of samples i.. (a bound on what they can still add to
  // any face's vote). Negative or NaN weights give no bound: every sample is cast.
  remaining_.resize(n + 1);
  remaining_[n] = 0;
  bool bounded = true;
  for (size_t i = n; i-- > 0;) {
    remaining_[i] = remaining_[i + 1] + s[i].weight;
    bounded = bounded && s[i].weight >= 0;
  }
  // A leader ahead of every other face by more than the samples still to come (and
  // the ties' 1e-12 below, with room for rounding) wins the full vote whatever they
  // hit: its sum only grows, the others' cannot pass it.
  const double decided_margin = 1e-9 * remaining_[0] + 1e-11;
  votes_.clear();  // (face, weight) in order of first hit; face -1 = escapes
  int best = -1;
  bool decided = false;
  size_t cast = 0;
  while (cast < n) {
    const RayHit& h = SampleHit(f, d, cast);
    const double w = s[cast].weight;
    ++cast;
    auto it = std::find_if(votes_.begin(), votes_.end(),
                           [&](const std::pair<int, double>& v) { return v.first == h.face; });
    if (it == votes_.end()) {
      votes_.push_back({h.face, w});
    } else {
      it->second += w;  // the same sums in the same order as a full vote
    }
    if (!bounded) continue;
    int leader = -1;
    double first = -1, second = 0;
    for (const auto& [face, vote] : votes_) {
      if (vote > first) {
        second = std::max(second, first);
        first = vote;
        leader = face;
      } else {
        second = std::max(second, vote);
      }
    }
    if (first > second + remaining_[cast] + decided_margin) {
      best = leader;
      decided = true;
      break;
    }
  }
  if (!decided) {
    // Every sample cast: the weighted vote, faces in ascending order; ties go to the
    // primary sample's answer (samples[0]).
    std::sort(votes_.begin(), votes_.end());
    double best_w = -1;
    const int primary = n == 0 ? -1 : SampleHit(f, d, 0).face;
    for (const auto& [face, w] : votes_) {
      if (w > best_w + 1e-12 || (std::abs(w - best_w) <= 1e-12 && face == primary)) {
        best = face;
        best_w = w;
      }
    }
  }
  if (distance) {
    // The first sample that hit it: among those cast, as the winner has hit some.
    *distance = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < cast && best >= 0; ++i) {
      const RayHit& h = SampleHit(f, d, i);
      if (h.face == best) {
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

bool FaceRays::TiltedPairsHit(int f, RayDir d, size_t s, double tilt_rad) const {
  if (tilted_.empty()) {
    tilted_.resize(model_.FaceCount());
    tilt_rad_ = tilt_rad;
  }
  assert(tilt_rad == tilt_rad_);
  std::vector<signed char>& known = tilted_[f][static_cast<int>(d)];
  if (known.empty()) known.assign(model_.face(f).samples.size(), -1);
  if (known[s] >= 0) return known[s] == 1;
  const FaceSample& fs = model_.face(f).samples[s];
  const Vec3 dir = d == RayDir::kNormal       ? fs.normal
                   : d == RayDir::kAntiNormal ? -fs.normal
                                              : AxisVector(d);
  const Vec3 up{0, 0, 1};
  Vec3 across = dir.Cross(up);
  if (across.Norm() < 1e-6) across = dir.Cross(Vec3{1, 0, 0});
  across = across.Normalized();
  const Vec3 along = across.Cross(dir).Normalized();
  const double c = std::cos(tilt_rad), sn = std::sin(tilt_rad);
  bool both = false;
  for (const Vec3& axis : {across, along}) {
    if (Cast(fs.point, dir * c + axis * sn, f).hit() &&
        Cast(fs.point, dir * c - axis * sn, f).hit()) {
      both = true;
      break;
    }
  }
  known[s] = both ? 1 : 0;
  return both;
}

}  // namespace shellseg
