#include "core/face_sampling.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

#include <BRepAdaptor_Surface.hxx>
#include <BRepLProp_SLProps.hxx>
#include <BRep_Tool.hxx>
#include <ElSLib.hxx>
#include <ShapeAnalysis_Surface.hxx>
#include <TopLoc_Location.hxx>
#include <TopoDS_Face.hxx>
#include <gp_Pnt.hxx>
#include <gp_Pnt2d.hxx>

#include "core/occt_vec.h"
#include "core/surface_fit.h"

namespace shellseg {
namespace {

double SquaredDistance(const Vec3& a, const Vec3& b) {
  const Vec3 d = a - b;
  return d.Dot(d);
}

// The points a face's sample spread chooses from (triangle centroids, or centroids of the
// pieces a large triangle is cut into), as structure of arrays so that the distance
// passes over them run several points at a time. Coordinates and areas are padded to a
// multiple of kPadLanes with points of zero area, which no pass may choose; parent,
// piece and (s, r) hold the n real points only.
constexpr size_t kPadLanes = 4;

struct SpreadSet {
  std::vector<double> x, y, z, area;
  std::vector<int> parent;   // index of the triangle's candidate
  std::vector<char> piece;   // a piece of the parent (0: the parent itself)
  std::vector<double> s, r;  // a piece's centroid: parent.a + s (b - a) + r (c - a)
  size_t n = 0;
  size_t padded = 0;

  // `count` points, their coordinates and areas padded with zeros; Set fills them. The
  // arrays only grow (kept between faces: shrinking and growing them again zero-filled
  // every element past the smaller size, each face); entries past `padded` are never read.
  void Reset(size_t count) {
    padded = (count + kPadLanes - 1) / kPadLanes * kPadLanes;
    for (std::vector<double>* v : {&x, &y, &z, &area}) {
      if (v->size() < padded) v->resize(padded);
      std::fill(v->begin() + count, v->begin() + padded, 0.0);
    }
    for (std::vector<double>* v : {&s, &r}) {
      if (v->size() < count) v->resize(count);
    }
    if (parent.size() < count) parent.resize(count);
    if (piece.size() < count) piece.resize(count);
    n = count;
  }
  void Set(size_t i, const Vec3& p, double a, int parent_index, bool is_piece, double ps,
           double pr) {
    x[i] = p.x;
    y[i] = p.y;
    z[i] = p.z;
    area[i] = a;
    parent[i] = parent_index;
    piece[i] = is_piece ? 1 : 0;
    s[i] = ps;
    r[i] = pr;
  }
  size_t Padded() const { return padded; }
  Vec3 Point(size_t i) const { return {x[i], y[i], z[i]}; }
};

// The distance passes, written once over N lanes of GCC's generic vectors: the compiler
// maps them to SSE2 or AVX registers with the same IEEE operations in the same order as
// the scalar SquaredDistance, so every distance, comparison and choice is bit for bit
// the scalar one. They are instantiated twice: two lanes for any x86-64 (one SSE2
// register) and four lanes inside functions compiled for AVX2 (one register; AVX2
// brings no fused multiply-add, which is the separate FMA target, so both round alike),
// chosen once by the CPU (SpreadKernels below).
// Vectors wider than the baseline registers only ever live inside the AVX2 functions
// and the helpers inlined into them, so GCC's note that their ABI differs without AVX
// does not concern any call.
#pragma GCC diagnostic ignored "-Wpsabi"
#define SHELLSEG_LANES_INLINE inline __attribute__((always_inline))

typedef double Double2 __attribute__((vector_size(2 * sizeof(double))));
typedef int64_t Index2 __attribute__((vector_size(2 * sizeof(int64_t))));
typedef double Double4 __attribute__((vector_size(4 * sizeof(double))));
typedef int64_t Index4 __attribute__((vector_size(4 * sizeof(int64_t))));

// D: N doubles, I: N 64-bit integers (comparison masks and point indices).
template <typename D, typename I, size_t N>
struct Lanes {
  static_assert(sizeof(D) == N * sizeof(double) && sizeof(I) == N * sizeof(int64_t),
                "lane types and count disagree");

  static SHELLSEG_LANES_INLINE D Load(const double* p) {
    D v;
    std::memcpy(&v, p, sizeof v);
    return v;
  }
  static SHELLSEG_LANES_INLINE I Load(const int64_t* p) {
    I v;
    std::memcpy(&v, p, sizeof v);
    return v;
  }
  static SHELLSEG_LANES_INLINE void Store(const D& v, double* p) { std::memcpy(p, &v, sizeof v); }
  static SHELLSEG_LANES_INLINE void Store(const I& v, int64_t* p) { std::memcpy(p, &v, sizeof v); }
  static SHELLSEG_LANES_INLINE D All(double v) {
    D out;
    for (size_t l = 0; l < N; ++l) out[l] = v;
    return out;
  }
  static SHELLSEG_LANES_INLINE I AllIndex(int64_t v) {
    I out;
    for (size_t l = 0; l < N; ++l) out[l] = v;
    return out;
  }
  static SHELLSEG_LANES_INLINE I Indices(size_t i) {
    I out;
    for (size_t l = 0; l < N; ++l) out[l] = static_cast<int64_t>(i + l);
    return out;
  }
  // mask ? a : b per lane (mask lanes all ones or all zeros, as comparisons give), with
  // bitwise operations, which GCC lowers well at any width.
  static SHELLSEG_LANES_INLINE I Select(const I& mask, const I& a, const I& b) {
    return (mask & a) | (~mask & b);
  }
  static SHELLSEG_LANES_INLINE D Select(const I& mask, const D& a, const D& b) {
    I ia, ib;
    std::memcpy(&ia, &a, sizeof ia);
    std::memcpy(&ib, &b, sizeof ib);
    const I r = Select(mask, ia, ib);
    D out;
    std::memcpy(&out, &r, sizeof out);
    return out;
  }
  // Squared distances of points i .. i + N - 1 to c: SquaredDistance(p_i, c).
  static SHELLSEG_LANES_INLINE D SquaredDistances(const SpreadSet& set, size_t i, const D& cx,
                                                  const D& cy, const D& cz) {
    const D dx = Load(&set.x[i]) - cx;
    const D dy = Load(&set.y[i]) - cy;
    const D dz = Load(&set.z[i]) - cz;
    return dx * dx + dy * dy + dz * dz;
  }
  // Among lanes holding (value, first index of it in that lane; -1 for none), the
  // smallest index of the value `better` prefers: the first such point of the whole
  // pass, since each lane kept the first of its own points.
  template <typename Better>
  static SHELLSEG_LANES_INLINE int Merge(const D& value, const I& index, Better better) {
    int best = -1;
    double best_value = 0;
    for (size_t l = 0; l < N; ++l) {
      if (index[l] < 0) continue;
      if (best < 0 || better(value[l], best_value) ||
          (value[l] == best_value && index[l] < best)) {
        best = static_cast<int>(index[l]);
        best_value = value[l];
      }
    }
    return best;
  }

  // One step of the farthest-point spread: dist[i] becomes min(dist[i], |p_i - c|^2)
  // and label[i] becomes `centre` where that is a strict decrease (`first`: every point
  // takes the distance to c and label `centre`), so that label[i] is the first of the
  // centres so far nearest to p_i. Returns the first point of positive area farthest
  // from every centre (dist > 0; -1 if none) and its squared distance in *far_d.
  static SHELLSEG_LANES_INLINE int SpreadStep(const SpreadSet& set, const Vec3& c,
                                              int64_t centre, bool first, double* dist,
                                              int64_t* label, double* far_d) {
    const D cx = All(c.x), cy = All(c.y), cz = All(c.z);
    const D zero = All(0.0);
    const I centre_lanes = AllIndex(centre);
    D far_value = zero;
    I far_index = AllIndex(-1);
    // Indices(i), kept by adding N each step.
    I indices = Indices(0);
    const I step = AllIndex(static_cast<int64_t>(N));
    for (size_t i = 0; i < set.Padded(); i += N, indices += step) {
      const D d = SquaredDistances(set, i, cx, cy, cz);
      D nearest = d;
      I nearest_label = centre_lanes;
      if (!first) {
        const D old = Load(&dist[i]);
        const I closer = d < old;
        nearest = Select(closer, d, old);
        nearest_label = Select(closer, centre_lanes, Load(&label[i]));
      }
      Store(nearest, &dist[i]);
      Store(nearest_label, &label[i]);
      const I farther = (Load(&set.area[i]) > zero) & (nearest > far_value);
      far_value = Select(farther, nearest, far_value);
      far_index = Select(farther, indices, far_index);
    }
    const int far = Merge(far_value, far_index, [](double a, double b) { return a > b; });
    *far_d = far < 0 ? 0 : dist[far];
    return far;
  }

  // label[i]: the first of the centres nearest to p_i (every point, whatever its area).
  // The centres are broadcast once and each point block loaded once (up to kHoisted
  // centres; Params caps samples_per_face at 64): the same differences, products and
  // sums per lane as SquaredDistances.
  static SHELLSEG_LANES_INLINE void NearestCentres(const SpreadSet& set, const Vec3* centres,
                                                   size_t count, int64_t* label) {
    const D none = All(std::numeric_limits<double>::max());
    constexpr size_t kHoisted = 64;
    if (count <= kHoisted) {
      D cx[kHoisted], cy[kHoisted], cz[kHoisted];
      I ks[kHoisted];
      for (size_t k = 0; k < count; ++k) {
        cx[k] = All(centres[k].x);
        cy[k] = All(centres[k].y);
        cz[k] = All(centres[k].z);
        ks[k] = AllIndex(static_cast<int64_t>(k));
      }
      for (size_t i = 0; i < set.Padded(); i += N) {
        const D x = Load(&set.x[i]), y = Load(&set.y[i]), z = Load(&set.z[i]);
        D best = none;
        I best_label = AllIndex(0);
        for (size_t k = 0; k < count; ++k) {
          const D dx = x - cx[k], dy = y - cy[k], dz = z - cz[k];
          const D d = dx * dx + dy * dy + dz * dz;
          const I closer = d < best;
          best = Select(closer, d, best);
          best_label = Select(closer, ks[k], best_label);
        }
        Store(best_label, &label[i]);
      }
      return;
    }
    for (size_t i = 0; i < set.Padded(); i += N) {
      D best = none;
      I best_label = AllIndex(0);
      for (size_t k = 0; k < count; ++k) {
        const D d =
            SquaredDistances(set, i, All(centres[k].x), All(centres[k].y), All(centres[k].z));
        const I closer = d < best;
        best = Select(closer, d, best);
        best_label = Select(closer, AllIndex(static_cast<int64_t>(k)), best_label);
      }
      Store(best_label, &label[i]);
    }
  }

  // The first point of positive area nearest to t (-1 if none is nearer than the
  // largest double).
  static SHELLSEG_LANES_INLINE int NearestPoint(const SpreadSet& set, const Vec3& t) {
    const D tx = All(t.x), ty = All(t.y), tz = All(t.z);
    const D zero = All(0.0);
    D best = All(std::numeric_limits<double>::max());
    I best_index = AllIndex(-1);
    I indices = Indices(0);
    const I step = AllIndex(static_cast<int64_t>(N));
    for (size_t i = 0; i < set.Padded(); i += N, indices += step) {
      const D d = SquaredDistances(set, i, tx, ty, tz);
      const I nearer = (Load(&set.area[i]) > zero) & (d < best);
      best = Select(nearer, d, best);
      best_index = Select(nearer, indices, best_index);
    }
    return Merge(best, best_index, [](double a, double b) { return a < b; });
  }

  // out[j] = NearestPoint(set, targets[j]) for j < M, in one pass over the points: each
  // target keeps its own lanes, comparisons and merge, so every answer is NearestPoint's.
  template <size_t M>
  static SHELLSEG_LANES_INLINE void NearestPointsOf(const SpreadSet& set, const Vec3* targets,
                                                    int* out) {
    const D zero = All(0.0);
    D tx[M], ty[M], tz[M], best[M];
    I best_index[M];
    for (size_t j = 0; j < M; ++j) {
      tx[j] = All(targets[j].x);
      ty[j] = All(targets[j].y);
      tz[j] = All(targets[j].z);
      best[j] = All(std::numeric_limits<double>::max());
      best_index[j] = AllIndex(-1);
    }
    I indices = Indices(0);
    const I step = AllIndex(static_cast<int64_t>(N));
    for (size_t i = 0; i < set.Padded(); i += N, indices += step) {
      const D x = Load(&set.x[i]), y = Load(&set.y[i]), z = Load(&set.z[i]);
      const I positive = Load(&set.area[i]) > zero;
      for (size_t j = 0; j < M; ++j) {
        const D dx = x - tx[j], dy = y - ty[j], dz = z - tz[j];
        const D d = dx * dx + dy * dy + dz * dz;
        const I nearer = positive & (d < best[j]);
        best[j] = Select(nearer, d, best[j]);
        best_index[j] = Select(nearer, indices, best_index[j]);
      }
    }
    for (size_t j = 0; j < M; ++j) {
      out[j] = Merge(best[j], best_index[j], [](double a, double b) { return a < b; });
    }
  }
  // NearestPoint of `count` targets, up to four per pass.
  static SHELLSEG_LANES_INLINE void NearestPoints(const SpreadSet& set, const Vec3* targets,
                                                  size_t count, int* out) {
    for (; count >= 4; count -= 4, targets += 4, out += 4) NearestPointsOf<4>(set, targets, out);
    switch (count) {
      case 3: NearestPointsOf<3>(set, targets, out); break;
      case 2: NearestPointsOf<2>(set, targets, out); break;
      case 1: NearestPointsOf<1>(set, targets, out); break;
      default: break;
    }
  }
};
static_assert(kPadLanes % 2 == 0 && kPadLanes % 4 == 0, "padding must fit every lane count");

// The kernels of one instruction set, as plain function pointers.
struct SpreadKernels {
  int (*spread_step)(const SpreadSet&, const Vec3&, int64_t, bool, double*, int64_t*, double*);
  void (*nearest_centres)(const SpreadSet&, const Vec3*, size_t, int64_t*);
  int (*nearest_point)(const SpreadSet&, const Vec3&);
  void (*nearest_points)(const SpreadSet&, const Vec3*, size_t, int*);
};

int SpreadStep2(const SpreadSet& set, const Vec3& c, int64_t centre, bool first, double* dist,
                int64_t* label, double* far_d) {
  return Lanes<Double2, Index2, 2>::SpreadStep(set, c, centre, first, dist, label, far_d);
}
void NearestCentres2(const SpreadSet& set, const Vec3* centres, size_t count, int64_t* label) {
  Lanes<Double2, Index2, 2>::NearestCentres(set, centres, count, label);
}
int NearestPoint2(const SpreadSet& set, const Vec3& t) { return Lanes<Double2, Index2, 2>::NearestPoint(set, t); }
void NearestPoints2(const SpreadSet& set, const Vec3* targets, size_t count, int* out) {
  Lanes<Double2, Index2, 2>::NearestPoints(set, targets, count, out);
}

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define SHELLSEG_HAVE_AVX2_KERNELS 1
__attribute__((target("avx2"))) int SpreadStep4(const SpreadSet& set, const Vec3& c,
                                                int64_t centre, bool first, double* dist,
                                                int64_t* label, double* far_d) {
  return Lanes<Double4, Index4, 4>::SpreadStep(set, c, centre, first, dist, label, far_d);
}
__attribute__((target("avx2"))) void NearestCentres4(const SpreadSet& set, const Vec3* centres,
                                                     size_t count, int64_t* label) {
  Lanes<Double4, Index4, 4>::NearestCentres(set, centres, count, label);
}
__attribute__((target("avx2"))) int NearestPoint4(const SpreadSet& set, const Vec3& t) {
  return Lanes<Double4, Index4, 4>::NearestPoint(set, t);
}
__attribute__((target("avx2"))) void NearestPoints4(const SpreadSet& set, const Vec3* targets,
                                                    size_t count, int* out) {
  Lanes<Double4, Index4, 4>::NearestPoints(set, targets, count, out);
}
#endif

const SpreadKernels& ChosenSpreadKernels() {
  static const SpreadKernels kernels = [] {
#ifdef SHELLSEG_HAVE_AVX2_KERNELS
    if (__builtin_cpu_supports("avx2")) {
      return SpreadKernels{SpreadStep4, NearestCentres4, NearestPoint4, NearestPoints4};
    }
#endif
    return SpreadKernels{SpreadStep2, NearestCentres2, NearestPoint2, NearestPoints2};
  }();
  return kernels;
}

// Whether p (in the triangle's plane, up to tol) lies inside the triangle.
bool InTriangle(const SampleCandidate& t, const Vec3& p, double tol) {
  const Vec3 n = (t.b - t.a).Cross(t.c - t.a);
  const double nn = n.Dot(n);
  if (nn <= 0) return false;
  if (std::abs((p - t.a).Dot(n)) > tol * std::sqrt(nn)) return false;
  const double w0 = (t.b - p).Cross(t.c - p).Dot(n) / nn;
  const double w1 = (t.c - p).Cross(t.a - p).Dot(n) / nn;
  return w0 >= 0 && w1 >= 0 && w0 + w1 <= 1;
}

// The candidates with every triangle larger than max_area cut into k x k similar
// pieces (their centroids; parameters are projected when a piece is chosen), into
// *out. At most 8 x 8 pieces per triangle and about 512 candidates per face.
void Refined(absl::Span<const SampleCandidate> cands, double max_area, SpreadSet* out,
                    std::vector<int>* cuts) {
  // Each triangle's cut first (1: kept whole; k: k x k pieces), so that the set is
  // sized once and filled in place.
  const bool refine = max_area > 0 && cands.size() < 512;
  cuts->assign(cands.size(), 1);
  size_t count = 0;
  for (size_t ti = 0; ti < cands.size(); ++ti) {
    int k = 1;
    if (refine && cands[ti].area > max_area) {
      k = std::min(8, static_cast<int>(std::ceil(std::sqrt(cands[ti].area / max_area))));
    }
    if (count + cands.size() > 512) k = 1;
    (*cuts)[ti] = k;
    count += static_cast<size_t>(k) * k;
  }
  out->Reset(count);
  size_t next = 0;
  for (int ti = 0; ti < static_cast<int>(cands.size()); ++ti) {
    const SampleCandidate& t = cands[ti];
    const int k = (*cuts)[ti];
    if (k == 1) {
      out->Set(next++, t.point, t.area, ti, false, 0, 0);
      continue;
    }
    const Vec3 du = (t.b - t.a) * (1.0 / k), dv = (t.c - t.a) * (1.0 / k);
    const double area = t.area / (k * k);
    auto piece = [&](const Vec3& a, const Vec3& b, const Vec3& c, double s, double r) {
      out->Set(next++, (a + b + c) * (1.0 / 3.0), area, ti, true, s, r);
    };
    for (int i = 0; i < k; ++i) {
      for (int j = 0; i + j < k; ++j) {
        const Vec3 o = t.a + du * i + dv * j;
        piece(o, o + du, o + dv, (i + 1.0 / 3) / k, (j + 1.0 / 3) / k);  // upright piece
        if (i + j + 1 < k) {
          piece(o + du, o + du + dv, o + dv, (i + 2.0 / 3) / k, (j + 2.0 / 3) / k);
        }
      }
    }
  }
}

void FillCurvature(const BRepAdaptor_Surface& surf, double u, double v, FaceInfo* info) {
  BRepLProp_SLProps props(surf, u, v, 2, 1e-9);
  if (props.IsCurvatureDefined()) {
    const double k1 = std::abs(props.MinCurvature()), k2 = std::abs(props.MaxCurvature());
    info->min_curvature = std::min(k1, k2);
    info->max_curvature = std::max(k1, k2);
  }
}

}  // namespace

FaceSample MakeSample(const gp_Pnt& p, const Vec3& n, double weight) {
  FaceSample s;
  s.point = ToVec(p);
  s.normal = n;
  s.theta_deg = AngleDeg(n, Vec3{0, 0, 1});
  s.weight = weight;
  return s;
}

// Kept between faces for its capacity.
struct FaceSampler::Scratch {
  SpreadSet spread;
  std::vector<double> spread_dist;
  std::vector<int64_t> spread_label;
  std::vector<int> spread_cuts;
  std::vector<Double4> lloyd_sums;  // per centre (sum of p a, sum of a) of a Lloyd step
  std::vector<Vec3> lloyd_targets;  // the Lloyd step's centroids, their centres, answers
  std::vector<int> lloyd_target_of, lloyd_nearest;
  // Per face (each ~7 allocations a face when local): the chosen spread indices, the
  // centres, a Lloyd step's sums, masses and moves, the area shares.
  std::vector<int> chosen, moved;
  std::vector<Vec3> centres, sum;
  std::vector<double> mass, share;
};

FaceSampler::FaceSampler(int samples_per_face, double diagonal)
    : samples_per_face_(samples_per_face), diag_(diagonal), scratch_(new Scratch) {}

FaceSampler::~FaceSampler() = default;

// Primary sample: the area centroid when it projects inside the face, else the
// triangle centroid nearest to it. Further samples: farthest-point spread over the
// triangles, each weighted by the area of the triangles nearest to it.
void FaceSampler::Choose(const TopoDS_Face& face, const BRepAdaptor_Surface& surf,
                         absl::Span<SampleCandidate> cands, FaceInfo* info) {
  Scratch& sc = *scratch_;
  const bool reversed = face.Orientation() == TopAbs_REVERSED;
  const double tol = 1e-7 * diag_ + BRep_Tool::Tolerance(face);
  Handle(ShapeAnalysis_Surface) sas;
  TopLoc_Location loc;
  // Parameters of the surface point nearest to p, for triangulations without UV nodes
  // (BRepMesh always stores them).
  auto uv_of = [&](const Vec3& p) {
    // The surface in the face's own frame (the two-argument BRep_Tool::Surface; the
    // one-argument form returns it already moved by the location), the point taken there.
    if (sas.IsNull()) sas = new ShapeAnalysis_Surface(BRep_Tool::Surface(face, loc));
    gp_Pnt q(p.x, p.y, p.z);
    if (!loc.IsIdentity()) q.Transform(loc.Transformation().Inverted());
    return sas->ValueOfUV(q, tol);
  };
  for (SampleCandidate& c : cands) {
    if (std::isnan(c.u)) {
      const gp_Pnt2d uv = uv_of(c.point);
      c.u = uv.X();
      c.v = uv.Y();
    }
  }

  // The area centroid, if it lies on the face. On a plane that is decided exactly by
  // the tessellation (planar faces are meshed without deviation); a curved face's
  // centroid lies off its surface, so its nearest on-face point is taken below.
  bool have_primary = false;
  if (surf.GetType() == GeomAbs_Plane && !cands.empty()) {
    for (const SampleCandidate& c : cands) {
      if (!InTriangle(c, info->centroid, tol)) continue;
      double u = 0, v = 0;
      ElSLib::Parameters(surf.Plane(), gp_Pnt(info->centroid.x, info->centroid.y,
                                              info->centroid.z), u, v);
      gp_Pnt p;
      Vec3 n;
      if (OutwardNormal(surf, reversed, u, v, &p, &n)) {
        info->primary = MakeSample(p, n, 1.0);
        have_primary = true;
      }
      break;
    }
  }
  if (cands.empty()) {
    if (have_primary) info->samples.push_back(info->primary);
    return;
  }
  double total_area = 0;
  for (const SampleCandidate& c : cands) total_area += c.area;
  auto sample_at = [&](double u, double v, double weight, FaceSample* s) {
    gp_Pnt p;
    Vec3 n;
    if (!OutwardNormal(surf, reversed, u, v, &p, &n)) return false;
    *s = MakeSample(p, n, weight);
    return true;
  };
  // A chosen spread point: its parent's parameters, or a piece's: the parent's corner
  // parameters interpolated at it, as a whole triangle's sample is taken at the mean
  // of its corners' parameters. The piece lies inside its triangle's parameter-space
  // triangle, so inside the meshed face; projecting its 3D centroid instead (Newton,
  // and on B-splines near C0 knots a whole-surface search) moved the point by less
  // than the mesh deflection and was a quarter of the face database on B-spline parts.
  const SpreadSet& spread = sc.spread;
  auto sample_at_spread = [&](size_t i, double weight, FaceSample* s) {
    const SampleCandidate& t = cands[spread.parent[i]];
    if (!spread.piece[i]) return sample_at(t.u, t.v, weight, s);
    if (t.has_corner_uv) {
      const double ps = spread.s[i], pr = spread.r[i];
      return sample_at(t.ua + (t.ub - t.ua) * ps + (t.uc - t.ua) * pr,
                       t.va + (t.vb - t.va) * ps + (t.vc - t.va) * pr, weight, s);
    }
    const gp_Pnt2d uv = uv_of(spread.Point(i));
    return sample_at(uv.X(), uv.Y(), weight, s);
  };
  std::vector<int>& chosen = sc.chosen;  // spread index of every centre after the first
  chosen.clear();
  Vec3 seed_point = info->centroid;
  if (!have_primary) {
    int best = -1;
    double best_d = std::numeric_limits<double>::max();
    for (int i = 0; i < static_cast<int>(cands.size()); ++i) {
      const double d = SquaredDistance(cands[i].point, info->centroid);
      if (cands[i].area > 0 && d < best_d) best_d = d, best = i;
    }
    if (best < 0) best = 0;
    if (sample_at(cands[best].u, cands[best].v, 1.0, &info->primary)) {
      FillCurvature(surf, cands[best].u, cands[best].v, info);
      have_primary = true;
      seed_point = cands[best].point;
    }
  }
  if (!have_primary) return;
  // Farthest-point spread over the triangles, the large ones cut into pieces first: a
  // plane meshed as a few big triangles would otherwise offer only their centroids,
  // the spread would pick the slivers at the corners and the centre sample would carry
  // nearly all the area (votes resting on one point).
  const int want = std::max(1, samples_per_face_);
  Refined(cands, total_area / (8.0 * want), &sc.spread, &sc.spread_cuts);
  const size_t n = spread.n;
  // Squared distances throughout: the same nearest and farthest choices as distances
  // (the square root is monotonic) without a square root per triangle and centre.
  // Each pass over the points also finds the farthest one for the next centre, and
  // keeps each point's nearest centre (the first of equally near ones) for the first
  // Lloyd step.
  std::vector<double>& dist = sc.spread_dist;
  std::vector<int64_t>& label = sc.spread_label;
  // Grown only (every entry below Padded() is written by the first pass before any read).
  if (dist.size() < spread.Padded()) dist.resize(spread.Padded());
  if (label.size() < spread.Padded()) label.resize(spread.Padded());
  double far_d = 0;
  const SpreadKernels& kernels = ChosenSpreadKernels();
  int far = kernels.spread_step(spread, seed_point, 0, /*first=*/true, dist.data(),
                                label.data(), &far_d);
  const double min_spread = 1e-6 * diag_;
  std::vector<Vec3>& centres = sc.centres;
  centres.assign(1, seed_point);
  while (static_cast<int>(centres.size()) < want) {
    if (far < 0 || far_d < min_spread * min_spread) break;
    const Vec3 centre = spread.Point(far);
    chosen.push_back(far);
    centres.push_back(centre);
    far = kernels.spread_step(spread, centre, static_cast<int64_t>(centres.size() - 1),
                              /*first=*/false, dist.data(), label.data(), &far_d);
  }
  const size_t kc = centres.size();
  // Two Lloyd steps: each centre but the primary moves to the piece nearest to the area
  // centroid of the pieces it stands for, so samples sit inside their share of the face
  // rather than at its rim (where rays graze the neighbours).
  // `settled`: no centre moved in the last step, so `label` already holds the nearest
  // centre of every point for the centres as they are (after the spread passes, which
  // keep the first of equally near centres with the same strict comparisons as
  // nearest_centres, and after an assignment pass). A step from settled centres would
  // assign, sum and move exactly as the one before, and the final assignment would
  // repeat the last one: both are skipped, with the same labels, centres and shares.
  bool settled = false;
  std::vector<Vec3>& sum = sc.sum;
  std::vector<double>& mass = sc.mass;
  sum.resize(kc);  // every entry is written before it is read
  mass.resize(kc);
  std::vector<Vec3>& targets = sc.lloyd_targets;
  std::vector<int>& target_of = sc.lloyd_target_of;
  std::vector<int>& nearest = sc.lloyd_nearest;
  for (int step = 0; step < 2 && kc > 1; ++step) {
    if (step > 0) {
      if (settled) break;
      kernels.nearest_centres(spread, centres.data(), kc, label.data());
    }
    // Per centre, sum += p a and mass += a over its pieces in index order, the four
    // as one vector (x, y, z, 1) a: the same products and sums (1 a is a exactly).
    sc.lloyd_sums.assign(kc, Double4{0, 0, 0, 0});
    Double4* acc = sc.lloyd_sums.data();
    for (size_t i = 0; i < n; ++i) {
      const Double4 p = {spread.x[i], spread.y[i], spread.z[i], 1.0};
      acc[label[i]] += p * spread.area[i];
    }
    for (size_t k = 0; k < kc; ++k) {
      sum[k] = Vec3{acc[k][0], acc[k][1], acc[k][2]};
      mass[k] = acc[k][3];
    }
    // The piece nearest to each centroid, every centroid in one pass over the pieces.
    std::vector<int>& moved = sc.moved;
    moved.assign(kc, -1);
    targets.clear();
    target_of.clear();
    for (size_t k = 1; k < kc; ++k) {
      if (mass[k] <= 0) continue;
      targets.push_back(sum[k] * (1.0 / mass[k]));
      target_of.push_back(static_cast<int>(k));
    }
    nearest.resize(targets.size());
    kernels.nearest_points(spread, targets.data(), targets.size(), nearest.data());
    for (size_t j = 0; j < targets.size(); ++j) moved[target_of[j]] = nearest[j];
    settled = true;
    for (size_t k = 1; k < kc; ++k) {
      if (moved[k] < 0) continue;
      if (moved[k] != chosen[k - 1]) settled = false;
      chosen[k - 1] = moved[k];
      centres[k] = spread.Point(moved[k]);
    }
  }
  // Area share of each centre (nearest-centre assignment of triangles).
  if (kc > 1 && !settled) kernels.nearest_centres(spread, centres.data(), kc, label.data());
  std::vector<double>& share = sc.share;
  share.assign(kc, 0.0);
  for (size_t i = 0; i < n; ++i) share[kc > 1 ? label[i] : 0] += spread.area[i];
  const double denom = total_area > 0 ? total_area : 1.0;
  info->primary.weight = share[0] / denom;
  info->samples.reserve(info->samples.size() + kc);  // one allocation, not a doubling run
  info->samples.push_back(info->primary);
  for (size_t k = 1; k < kc; ++k) {
    FaceSample s;
    if (sample_at_spread(chosen[k - 1], share[k] / denom, &s)) info->samples.push_back(s);
  }
}

}  // namespace shellseg
