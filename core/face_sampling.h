// A face's ray samples (paper 4.1: the paper takes one point per face; its Fig. 18a, b
// failures come from that): the primary sample at the area centroid or the nearest
// on-face point to it, and a farthest-point spread over the face's triangles, moved by
// two Lloyd steps, each weighted by the area it stands for.
#ifndef SHELLSEG_CORE_FACE_SAMPLING_H_
#define SHELLSEG_CORE_FACE_SAMPLING_H_

#include <memory>

#include "absl/types/span.h"
#include "core/geom.h"
#include "core/model.h"

class BRepAdaptor_Surface;
class TopoDS_Face;
class gp_Pnt;

namespace shellseg {

// One triangle of a face's tessellation, as the spread chooses from it.
struct SampleCandidate {
  double u, v;   // parameters of a triangle's centroid (NaN: not known yet)
  Vec3 point;    // the triangle centroid (on the mesh)
  double area;
  Vec3 a, b, c;  // the triangle's corners
  // Parameters of the corners a, b, c (meshed triangles with UV nodes): where the
  // projection of a piece of the triangle starts.
  double ua = 0, va = 0, ub = 0, vb = 0, uc = 0, vc = 0;
  bool has_corner_uv = false;
};

// The sample at p with outward normal n.
FaceSample MakeSample(const gp_Pnt& p, const Vec3& n, double weight);

// Chooses the samples of one face after another, keeping its scratch between them.
class FaceSampler {
 public:
  // `diagonal`: the part's (tolerances and the smallest spread are relative to it).
  FaceSampler(int samples_per_face, double diagonal);
  ~FaceSampler();
  FaceSampler(const FaceSampler&) = delete;
  FaceSampler& operator=(const FaceSampler&) = delete;

  // Sets info->primary, info->samples (primary first) and, where the primary is the
  // triangle point nearest the centroid, info's curvature, from the face's triangles
  // `cands` (their u, v filled where NaN) and its centroid (info->centroid).
  void Choose(const TopoDS_Face& face, const BRepAdaptor_Surface& surf,
              absl::Span<SampleCandidate> cands, FaceInfo* info);

 private:
  struct Scratch;
  int samples_per_face_;
  double diag_;
  std::unique_ptr<Scratch> scratch_;
};

}  // namespace shellseg

#endif  // SHELLSEG_CORE_FACE_SAMPLING_H_
