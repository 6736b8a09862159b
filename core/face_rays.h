// Per-face ray checks with several sample points and a weighted majority vote
// (the paper takes one point per face; its Fig. 18a, b failures come from that).
// Measuring only: which faces the rays meet. The rules that turn these answers into
// face types live in the stage files.
//
// Results are memoised per (face, direction, sample) because the stages ask the same
// question (e.g. "does the ray along +Z from f escape?") several times, and rays are
// cast lazily: a rule that reads one sample's answer (SampleHit) casts that sample's
// ray only, and a face-level query casts only the samples not cast yet. Every ray is
// an independent Embree query, so when and in which batch it is cast does not change
// its answer. A FaceRays belongs to one recognition run; it is not shared between
// threads.
#ifndef SHELLSEG_CORE_FACE_RAYS_H_
#define SHELLSEG_CORE_FACE_RAYS_H_

#include <array>
#include <utility>
#include <vector>

#include "core/geom.h"
#include "core/model.h"
#include "core/ray_caster.h"

namespace shellseg {

enum class RayDir { kPosX, kNegX, kPosY, kNegY, kPosZ, kNegZ, kNormal, kAntiNormal };
inline constexpr int kRayDirCount = 8;

// The axis direction (paper's Max(n_b): one of ±X, ±Y, ±Z) closest to n.
RayDir ClosestAxis(const Vec3& n);
Vec3 AxisVector(RayDir d);

class FaceRays {
 public:
  // `lift` is Params::grazing_ray_lift_rel x the part diagonal, in mm.
  FaceRays(const Model& model, const RayCaster& rays, double lift);

  // First hit of each sample of face f along d (for kNormal/kAntiNormal: along each
  // sample's own outward normal, or against it).
  const std::vector<RayHit>& SampleHits(int f, RayDir d) const;
  // First hit of sample s of face f along d: the element s of SampleHits(f, d), casting
  // only that sample's ray if it was not cast yet.
  const RayHit& SampleHit(int f, RayDir d, size_t s) const;

  // Weighted share of f's samples whose ray along d hits some face.
  double HitShare(int f, RayDir d) const;
  // Majority verdict: does "the line from f along d" intersect the model? The same
  // answer as HitShare(f, d) > 0.5, but stops casting once the samples seen so far
  // decide it: a share above one half (the remaining samples' non-negative weights
  // cannot lower it, rounding included), or one that all the remaining weight could
  // not lift above one half (with a margin far above rounding).
  bool Hits(int f, RayDir d) const;
  // Weighted share of samples whose first hit satisfies pred(face).
  template <typename Pred>
  double ShareWhere(int f, RayDir d, Pred pred) const {
    const std::vector<RayHit>& hits = SampleHits(f, d);
    const std::vector<FaceSample>& s = model_.face(f).samples;
    double w = 0, total = 0;
    for (size_t i = 0; i < hits.size(); ++i) {
      total += s[i].weight;
      if (hits[i].hit() && pred(hits[i].face)) w += s[i].weight;
    }
    return total > 0 ? w / total : 0.0;
  }
  // The closest face along d by weighted vote over the samples (the face hit by the
  // largest share of samples; -1 when most samples escape). `distance` gets the
  // primary-most sample's distance to it. Samples are cast in order until the leader
  // is ahead by more than the weight still to come (the rest cannot change the vote).
  int ClosestFace(int f, RayDir d, double* distance = nullptr) const;

  // A ray from an arbitrary point (not cached).
  RayHit Cast(const Vec3& origin, const Vec3& dir, int from_face) const;

  // Whether, from sample s of face f, both rays tilted by `tilt_rad` either way off its
  // direction along d (kNormal: the sample's normal, kAntiNormal its reverse, an axis:
  // that axis) in one plane meet the part, for one of two planes through it: the one
  // holding the horizontal across it (first), or the one across that. The rays start at
  // the sample
  // point itself (no lift). Memoised per (face, direction, sample): the narrow-gap check
  // of 4.1.1 asks it for every face that has one face behind it; `tilt_rad` must be the
  // same on every call of one FaceRays.
  bool TiltedPairsHit(int f, RayDir d, size_t s, double tilt_rad) const;

  const Model& model() const { return model_; }
  size_t rays_cast() const { return rays_cast_; }

 private:
  // The ray of sample i of face f along d, exactly as SampleHits casts it.
  Ray SampleRay(int f, RayDir d, size_t i) const;
  // A hit already cast for face f along another direction with a ray identical bit for
  // bit to `ray` (a sample normal that is exactly an axis: kNormal and kPosZ of a flat
  // floor are the same rays), or null.
  const RayHit* CachedTwin(int f, RayDir d, size_t i, const Ray& ray) const;
  // cache_[f][d], sized to f's samples with every entry not cast yet on first use.
  std::vector<RayHit>& Slots(int f, RayDir d) const;

  const Model& model_;
  const RayCaster& rays_;
  // Per face and direction, one entry per sample; an entry whose face is kNotCast has
  // not been cast yet (an empty vector: none of them).
  static constexpr int kNotCast = -2;
  mutable std::vector<std::array<std::vector<RayHit>, kRayDirCount>> cache_;
  // Scratch of SampleHits: the rays still to cast and their sample indices.
  mutable std::vector<Ray> batch_;
  mutable std::vector<size_t> batch_samples_;
  mutable std::vector<RayHit> batch_hits_;
  // Scratch of Hits and ClosestFace: the weight of the samples from i on; the votes.
  mutable std::vector<double> remaining_;
  mutable std::vector<std::pair<int, double>> votes_;
  // True once every sample of (face, direction) has been cast.
  mutable std::vector<std::array<bool, kRayDirCount>> cached_;
  mutable size_t rays_cast_ = 0;
  // TiltedPairsHit's answers per face and direction, one per sample: -1 not asked yet,
  // else 0 / 1 (an empty vector: none asked; the outer vector is sized on first use).
  mutable std::vector<std::array<std::vector<signed char>, kRayDirCount>> tilted_;
  mutable double tilt_rad_ = 0;
  double lift_ = 0;
};

}  // namespace shellseg

#endif  // SHELLSEG_CORE_FACE_RAYS_H_
