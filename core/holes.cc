#include "core/holes.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <deque>
#include <cmath>
#include <numeric>

#include "core/loops.h"
#include "core/union_find.h"

namespace shellseg {
namespace {

// --- Thresholds of the geometric tests (documented where they are used). ---
// A region whose sample normals all lie within this angle of each other is flat-ish
// (one plane, or a plane with tiny blends): it cannot surround an axis.
constexpr double kFlatRegionSpreadDeg = 10.0;
// Share of the wall area (normals across the axis) that must face the axis for the
// region to enclose a void.
constexpr double kMinInwardWallShare = 0.8;
// The wall (normals across the axis) must be at least this share of the region's area:
// a region that is nearly all floor is a shallow recess in a face, not a ring.
constexpr double kMinWallAreaShare = 0.05;
// The mouth of a hole goes once around its axis: winding number at least this (a
// trough's or a notch's boundary goes forth and back, winding 0).
constexpr double kMinMouthWinding = 0.75;
// A mouth must span an area of at least this share of a circle of the same perimeter:
// a loop that folds back on itself (the two sides of a notch cut into a rim) spans
// almost none.
constexpr double kMinMouthAreaShare = 0.05;
// Samples whose normal is within ~25 degrees of the mouth normal are floor, not wall,
// when the axis is estimated from the wall normals.
constexpr double kFloorNormalCos = 0.9;
// Wall normals confined to a plane (smallest eigenvalue of sum n n^T below this share
// of the trace): the axis is that plane's normal.
constexpr double kPlanarNormalsShare = 0.1;
// A loop is coaxial with an axis when its centroid lies within this share of its
// equivalent radius from the axis and its normal is within ~72 degrees of it (mouths
// cut obliquely across a filleted edge tilt a lot).
constexpr double kCoaxialOffsetShare = 0.5;
constexpr double kCoaxialNormalCos = 0.3;
// Two adjacent hole regions are one coaxial hole when their axes are this parallel.
constexpr double kCoaxialMaxAngleDeg = 15.0;
// A "hole" whose mouth spans this share of the part's extent in both directions across
// its axis is the inside of the part itself (an open box's inner side), not a hole.
constexpr double kMaxPartExtentShare = 0.5;
// A bore making up this share of the part's area, running this share of the part's
// length along its axis, is the part's own cavity (IsThePartsOwnCavity). Holes in a
// shell are a small share of it (the largest on the labeled parts: under 2 %); a tube's
// bore, its inner skin, 20-45 %. (A washer's or a small box's hole in the corpora: 12-16 %.)
constexpr double kMaxPartAreaShare = 0.1;
constexpr double kBoreMinPartLengthShare = 0.9;

// Length of the points' projections on `dir`.
double ExtentAlong(const std::vector<Vec3>& pts, const Vec3& dir) {
  double lo = 1e300, hi = -1e300;
  for (const Vec3& p : pts) {
    lo = std::min(lo, p.Dot(dir));
    hi = std::max(hi, p.Dot(dir));
  }
  return hi - lo;
}

// The eight corners of `b`.
std::vector<Vec3> BoxCorners(const Box3& b) {
  std::vector<Vec3> corners;
  for (int i = 0; i < 8; ++i) {
    corners.push_back({(i & 1) ? b.max.x : b.min.x, (i & 2) ? b.max.y : b.min.y,
                       (i & 4) ? b.max.z : b.min.z});
  }
  return corners;
}

// Whether a fillet face rounds a convex edge.
bool IsConvexFillet(const FilletSet& fillets, int f) {
  return f >= 0 && fillets.IsFillet(f) && fillets.Of(f).convex;
}

// Whether curved face f, not a fillet, is a piece of a convex rounding that fillet
// recognition left out: tangent all round, as curved as a blend (radius at its middle
// within kBlendPieceRadiusRatio of the fillet's and at most r_max), and running on from a
// convex fillet onto a face that fillet rounds (meeting it tangentially too). The round
// ends of a narrow slot's filleted mouth are such pieces: where they meet the slot's end
// walls their two principal radii (fillet and slot half-width) are nearly equal, no
// spine shows, and no fillet is found (paper 3: the mouth's blend belongs to the hole).
constexpr double kBlendPieceRadiusRatio = 2.0;
bool ContinuesAConvexRounding(const Model& model, const FilletSet& fillets, double r_max,
                              int f) {
  const FaceInfo& fi = model.face(f);
  if (fillets.IsFillet(f) || fi.surface == SurfaceKind::kPlane || fi.max_curvature <= 0) {
    return false;
  }
  const double radius = 1 / fi.max_curvature;
  if (radius > r_max) return false;
  std::vector<int> tangent_to;
  for (int e : fi.edges) {
    const EdgeInfo& ei = model.edge(e);
    if (ei.is_seam || ei.is_degenerate) continue;
    if (!IsTangentEdge(ei)) return false;
    tangent_to.push_back(ei.Other(f));
  }
  for (int g : tangent_to) {
    if (!IsConvexFillet(fillets, g)) continue;
    const Fillet& fillet = fillets.Of(g);
    if (radius > kBlendPieceRadiusRatio * fillet.radius_mm ||
        fillet.radius_mm > kBlendPieceRadiusRatio * radius) {
      continue;
    }
    for (int h : tangent_to) {
      if (h != g && !fillets.IsFillet(h) &&
          std::binary_search(fillet.joins.begin(), fillet.joins.end(), h)) {
        return true;
      }
    }
  }
  return false;
}

// Whether an edge connects two faces of the same hole-wall region. Hole walls meet each
// other concavely (the corners of a window, a floor, a counterbore's step) or
// tangentially (two half-cylinders, a slot's planes and round ends, a concave fillet
// at the floor). A convex edge is a mouth; so is a tangent edge onto a convex blend
// (`convex_blend`: convex fillets and ContinuesAConvexRounding), which is a rounded
// convex edge (a filleted mouth). Two convex blends tangent to each other are one
// compound rounding and stay together.
bool JoinsWallRegion(const EdgeInfo& e, const std::vector<char>& convex_blend) {
  if (e.is_degenerate || e.face0 < 0 || e.face1 < 0 || e.face0 == e.face1) return false;
  if (IsTangentEdge(e)) return convex_blend[e.face0] == convex_blend[e.face1];
  return e.convexity == EdgeConvexity::kConcave;
}

double LoopRadius(const EdgeLoop& loop) { return std::sqrt(loop.vector_area.Norm() / M_PI); }

bool SpansArea(const EdgeLoop& loop) {
  return loop.measured && loop.vector_area.Norm() >=
                              kMinMouthAreaShare * loop.length_mm * loop.length_mm / (4 * M_PI);
}

double DistanceToLine(const Vec3& p, const Vec3& origin, const Vec3& dir) {
  const Vec3 d = p - origin;
  return (d - dir * d.Dot(dir)).Norm();
}

// Eigenvector of the smallest eigenvalue of a symmetric 3x3 matrix (Jacobi rotations),
// and that eigenvalue's share of the trace.
Vec3 SmallestEigenvector(std::array<std::array<double, 3>, 3> a, double* share) {
  std::array<std::array<double, 3>, 3> v{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  for (int sweep = 0; sweep < 30; ++sweep) {
    const double off = std::abs(a[0][1]) + std::abs(a[0][2]) + std::abs(a[1][2]);
    if (off < 1e-15) break;
    for (int p = 0; p < 2; ++p) {
      for (int q = p + 1; q < 3; ++q) {
        if (std::abs(a[p][q]) < 1e-300) continue;
        const double theta = (a[q][q] - a[p][p]) / (2 * a[p][q]);
        const double t = (theta >= 0 ? 1 : -1) / (std::abs(theta) + std::sqrt(theta * theta + 1));
        const double c = 1 / std::sqrt(t * t + 1), s = t * c;
        for (int k = 0; k < 3; ++k) {
          const double akp = a[k][p], akq = a[k][q];
          a[k][p] = c * akp - s * akq;
          a[k][q] = s * akp + c * akq;
        }
        for (int k = 0; k < 3; ++k) {
          const double apk = a[p][k], aqk = a[q][k];
          a[p][k] = c * apk - s * aqk;
          a[q][k] = s * apk + c * aqk;
        }
        for (int k = 0; k < 3; ++k) {
          const double vkp = v[k][p], vkq = v[k][q];
          v[k][p] = c * vkp - s * vkq;
          v[k][q] = s * vkp + c * vkq;
        }
      }
    }
  }
  int m = 0;
  for (int i = 1; i < 3; ++i) {
    if (a[i][i] < a[m][m]) m = i;
  }
  const double trace = a[0][0] + a[1][1] + a[2][2];
  *share = trace > 0 ? a[m][m] / trace : 1.0;
  return Vec3{v[0][m], v[1][m], v[2][m]}.Normalized();
}

// One region of faces joined by JoinsWallRegion, and what the tests said about it.
struct Region {
  std::vector<int> faces;
  std::vector<EdgeLoop> loops;
  int mouth = -1;           // index into loops: the longest closed loop
  bool too_big = false;     // mouth longer than l_max, or spanning the part
  bool big_depression = false;  // too big, and enclosing a void (an open box's inside)
  bool hole = false;        // passes every test of a hole (or a coaxial part of one)
  Vec3 axis, center;
  double radius = 0;        // equivalent radius of the mouth
  bool has_non_fillet = false;  // a face that is no convex blend (a wall, a floor)
};

class HoleFinder {
 public:
  HoleFinder(const Model& model, const FilletSet& fillets, const Params& params)
      : model_(model), fillets_(fillets), params_(params) {}

  HoleSet Run() {
    const int nf = model_.FaceCount();
    HoleSet result;
    result.hole_of_face.assign(nf, -1);
    BuildRegions();
    for (int f = 0; f < nf; ++f) part_area_ += model_.face(f).area;
    for (Region& r : regions_) Analyse(&r);
    DropMouthRingsOfBigRegions();
    MergeCoaxial(&result);
    return result;
  }

 private:
  void BuildRegions() {
    const int nf = model_.FaceCount();
    convex_blend_.assign(nf, 0);
    for (int f = 0; f < nf; ++f) {
      convex_blend_[f] = IsConvexFillet(fillets_, f) ||
                         ContinuesAConvexRounding(model_, fillets_, params_.fillet_max_radius_mm, f);
    }
    UnionFind uf(nf);
    for (const EdgeInfo& e : model_.edges()) {
      if (JoinsWallRegion(e, convex_blend_)) uf.Union(e.face0, e.face1);
    }
    region_of_.assign(nf, -1);
    std::vector<int> id_of_root(nf, -1);
    for (int f = 0; f < nf; ++f) {
      const int root = uf.Find(f);
      if (id_of_root[root] < 0) {
        id_of_root[root] = static_cast<int>(regions_.size());
        regions_.emplace_back();
      }
      region_of_[f] = id_of_root[root];
      regions_[region_of_[f]].faces.push_back(f);
    }
  }

  // Sample normals of a region spread over more than kFlatRegionSpreadDeg.
  bool IsCurvedOrFolded(const Region& r) const {
    const Vec3* first = nullptr;
    for (int f : r.faces) {
      for (const FaceSample& s : model_.face(f).samples) {
        if (first == nullptr) {
          first = &s.normal;
        } else if (AngleDeg(*first, s.normal) > kFlatRegionSpreadDeg) {
          return true;
        }
      }
    }
    return false;
  }

  Vec3 AreaCentroid(const std::vector<int>& faces) const {
    Vec3 sum;
    double area = 0;
    for (int f : faces) {
      sum = sum + model_.face(f).centroid * model_.face(f).area;
      area += model_.face(f).area;
    }
    return area > 0 ? sum * (1.0 / area) : sum;
  }

  // Cylinders, cones and tori (a rounded mouth) have the hole's axis as theirs.
  static bool IsRevolvedAboutAxis(const FaceInfo& fi) {
    return fi.has_axis && (fi.surface == SurfaceKind::kCylinder ||
                           fi.surface == SurfaceKind::kCone || fi.surface == SurfaceKind::kTorus);
  }

  // The axis of a region: the axis of its largest cylinder/cone/torus when it has one
  // (exact for drilled holes), else the normal of the plane its wall normals lie in
  // (windows, slots), else the normal of its mouth.
  // A ring of blends alone (a rounded mouth, merged into its hole by MergeCoaxial) goes
  // round the opening, but the blends along the mouth's straight stretches (an obround
  // slot's) are cylinders whose axes run along those stretches, across the mouth, and
  // their normals lie in a plane square to the mouth: in such a ring neither a cylinder
  // whose axis is not within ~72 degrees of the mouth's normal (as LoopIsCoaxial) nor such
  // a plane gives the axis. (Regions with real walls keep the rules above: a rib cell's
  // foot fillets are not its axis either, and its walls are what rejects it.)
  void EstimateAxis(Region* r) const {
    const EdgeLoop& mouth = r->loops[r->mouth];
    const Vec3 mouth_normal = mouth.vector_area.Normalized();
    const bool blend_ring = !r->has_non_fillet;
    auto across_mouth = [&](const Vec3& dir) {
      return blend_ring && std::abs(dir.Normalized().Dot(mouth_normal)) < kCoaxialNormalCos;
    };
    // Round faces along the mouth's normal go first: a pocket's blended floor has
    // cylinders along its floor edges, across the mouth, larger than its corner radii.
    int analytic = -1;
    for (const bool any_direction : {false, true}) {
      if (analytic >= 0 || (any_direction && blend_ring)) break;
      for (int f : r->faces) {
        const FaceInfo& fi = model_.face(f);
        if (!IsRevolvedAboutAxis(fi)) continue;
        if (!any_direction &&
            std::abs(fi.axis_dir.Normalized().Dot(mouth_normal)) < kCoaxialNormalCos) {
          continue;
        }
        if (analytic < 0 || fi.area > model_.face(analytic).area) analytic = f;
      }
    }
    Vec3 axis = mouth_normal;
    Vec3 center = mouth.centroid;
    if (analytic >= 0) {
      const FaceInfo& fa = model_.face(analytic);
      axis = fa.axis_dir.Normalized();
      // All round walls on one axis (a drilled or stepped hole): centre on that axis, when
      // the mouth winds round it. Otherwise (a slot's two ends; an annular-sector coring
      // pocket round a boss's bore, whose arcs are on the boss's axis, outside the pocket)
      // the mouth's centre is the better centre.
      bool one_axis = true;
      const double tol = 1e-3 * std::max(fa.radius, 1e-3);
      for (int f : r->faces) {
        const FaceInfo& fi = model_.face(f);
        if (f == analytic || !IsRevolvedAboutAxis(fi)) continue;
        if (std::abs(std::abs(fi.axis_dir.Normalized().Dot(axis)) - 1) > 1e-6 ||
            DistanceToLine(fi.axis_origin, fa.axis_origin, axis) > tol) {
          one_axis = false;
        }
      }
      const Vec3 d = mouth.centroid - fa.axis_origin;
      const Vec3 on_axis = fa.axis_origin + axis * d.Dot(axis);
      if (one_axis && std::abs(Winding(mouth, on_axis, axis)) >= kMinMouthWinding) {
        center = on_axis;
      }
    } else {
      std::array<std::array<double, 3>, 3> m{};
      double weight = 0;
      for (int f : r->faces) {
        const FaceInfo& fi = model_.face(f);
        for (const FaceSample& s : fi.samples) {
          if (std::abs(s.normal.Dot(mouth_normal)) > kFloorNormalCos) continue;
          const double w = s.weight * fi.area;
          for (int i = 0; i < 3; ++i) {
            for (int j = 0; j < 3; ++j) m[i][j] += w * s.normal[i] * s.normal[j];
          }
          weight += w;
        }
      }
      if (weight > 0) {
        double share = 1;
        const Vec3 v = SmallestEigenvector(m, &share);
        if (share <= kPlanarNormalsShare && !across_mouth(v)) axis = v;
      }
    }
    // Point the axis out of the part at the mouth.
    if ((mouth.centroid - AreaCentroid(r->faces)).Dot(axis) < 0) axis = -axis;
    r->axis = axis;
    r->center = center;
    r->radius = LoopRadius(mouth);
  }

  // The "void inside the ring" rule. Take r = the vector from the axis to a wall point,
  // square to the axis. A hole's wall bounds empty space around the axis, so its
  // outward (material-to-air) normal points back toward the axis: n . r < 0. A boss's
  // or a pin's wall has the material around the axis and n . r > 0. Samples are
  // weighted by the area they stand for and by how much their normal lies across the
  // axis (floor samples, with n along the axis, say nothing about it).
  // `standing`: faces left out (StandingOnTheWall), or empty for none.
  bool EnclosesVoid(const Region& r, const std::vector<char>& standing = {}) const {
    double total = 0, wall = 0, inward = 0;
    for (int f : r.faces) {
      if (!standing.empty() && standing[f]) continue;
      const FaceInfo& fi = model_.face(f);
      for (const FaceSample& s : fi.samples) {
        const double w = s.weight * fi.area;
        total += w;
        const Vec3 d = s.point - r.center;
        const Vec3 radial = d - r.axis * d.Dot(r.axis);
        const Vec3 across = s.normal - r.axis * s.normal.Dot(r.axis);
        if (radial.Norm() < 1e-9 * model_.Diagonal()) continue;
        const double ww = w * across.Norm();
        wall += ww;
        if (s.normal.Dot(radial) < 0) inward += ww;
      }
    }
    return total > 0 && wall >= kMinWallAreaShare * total && inward >= kMinInwardWallShare * wall &&
           !HasIsland(r);
  }

  // Whether f faces across the region's axis (a wall, not a floor or a step), by its
  // samples' normals.
  bool FacesAcrossAxis(const Region& r, int f) const {
    double along = 0, weight = 0;
    for (const FaceSample& s : model_.face(f).samples) {
      along += s.weight * std::abs(s.normal.Dot(r.axis));
      weight += s.weight;
    }
    return weight > 0 && along <= kFloorNormalCos * weight;
  }

  // Faces standing out of the region's own walls: features whose faces meet each other
  // at convex edges inside the region (crush ribs or keys along a bore) and that stand
  // on a wall of it (a concave or tangent join onto a wall face that is not such a
  // feature's). They are features on the hole's wall, not its wall: the void and ring
  // tests judge the wall they stand on, whose hole they are part of (paper 3, "all
  // blind and through holes"). A feature standing on the floor only (a pin in the middle
  // of a socket) is an island and still counts against the void.
  std::vector<char> StandingOnTheWall(const Region& r) const {
    std::vector<char> out(model_.FaceCount(), 0);
    const int id = RegionId(r);
    auto in_region = [&](int g) { return g >= 0 && region_of_[g] == id; };
    for (int f : r.faces) {
      for (int e : model_.face(f).edges) {
        const EdgeInfo& ei = model_.edge(e);
        if (ei.is_seam || ei.is_degenerate || ei.face0 < 0 || ei.face1 < 0) continue;
        const int g = ei.Other(f);
        if (g != f && in_region(g) && ei.convexity == EdgeConvexity::kConvex) out[f] = 1;
      }
    }
    // Keep the features (edge-connected sets of standing faces) that stand on a wall.
    std::vector<char> seen(model_.FaceCount(), 0);
    for (int f0 : r.faces) {
      if (!out[f0] || seen[f0]) continue;
      std::vector<int> feature{f0};
      seen[f0] = 1;
      bool on_wall = false;
      for (size_t k = 0; k < feature.size(); ++k) {
        for (int e : model_.face(feature[k]).edges) {
          const EdgeInfo& ei = model_.edge(e);
          if (ei.is_seam || ei.is_degenerate || ei.face0 < 0 || ei.face1 < 0) continue;
          const int g = ei.Other(feature[k]);
          if (!in_region(g) || g == feature[k]) continue;
          if (out[g]) {
            if (!seen[g]) {
              seen[g] = 1;
              feature.push_back(g);
            }
          } else if (JoinsWallRegion(ei, convex_blend_) && FacesAcrossAxis(r, g)) {
            on_wall = true;
          }
        }
      }
      if (!on_wall) {
        for (int f : feature) out[f] = 0;
      }
    }
    return out;
  }

  // Faces one to three steps outside a blind hole (over the rim's top and down its other
  // side) that lie in the plane of one of its floors. A rib cell's floor is the floor the
  // ribs stand on, divided by them: it lies in the plane of the floor beyond its ribs
  // (RejectRibCells). A coring pocket's floor is a face of its own, above or below the
  // floor round the feature it is cored into.
  // Steps are counted over faces that are no fillets: a blend is crossed for free (paper
  // section 3: fillet data "enable the evaluation of faces across any EBF or VBF"). Ribs
  // with root fillets put one more face between a cell's rib side and the next cell's
  // floor (rib top, the rib's other side, its root fillet, the floor) than ribs without:
  // counting it took the smallest cell of a filleted grid (the one under l_max, with a
  // boss and a hole in it; large-0, seed 38) for a pocket and its floor for the pocket's.
  std::vector<int> CoplanarFacesNearTheFloor(const std::vector<int>& faces, const Vec3& axis) const {
    const double tol = 1e-5 * model_.Diagonal();
    constexpr int kSteps = 3;
    std::vector<int> depth(model_.FaceCount(), -1);
    std::deque<int> queue(faces.begin(), faces.end());
    for (int f : faces) depth[f] = 0;
    std::vector<int> near;  // faces one to three steps outside the hole
    while (!queue.empty()) {
      const int f = queue.front();
      queue.pop_front();
      for (int a : model_.face(f).adjacent) {
        const bool free = fillets_.IsFillet(a);
        const int d = depth[f] + (free ? 0 : 1);
        if (d > kSteps || (depth[a] >= 0 && depth[a] <= d)) continue;
        if (depth[a] < 0) near.push_back(a);
        depth[a] = d;
        if (free) {
          queue.push_front(a);
        } else {
          queue.push_back(a);
        }
      }
    }
    std::vector<int> out;
    for (int g : near) {
      const FaceInfo& gi = model_.face(g);
      if (gi.surface != SurfaceKind::kPlane) continue;
      for (int f : faces) {
        const FaceInfo& fi = model_.face(f);
        if (fi.surface != SurfaceKind::kPlane ||
            std::abs(fi.primary.normal.Dot(axis)) < kFloorNormalCos ||
            gi.primary.normal.Dot(fi.primary.normal) < 0.9999 ||
            std::abs((gi.primary.point - fi.primary.point).Dot(fi.primary.normal)) > tol) {
          continue;
        }
        out.push_back(g);
        break;
      }
    }
    return out;
  }

  // Rib cells are no holes (paper 3, Sec. 5: l_max bounds a hole's or pocket's perimeter,
  // but a floor framed by ribs is the inner bottom, 4.3.2 (1)). A rib grid's cells share
  // their floor with the floor round the grid: a chain of cells, each in the plane of
  // the next a rib away, reaches a floor face that is no candidate hole (the open floor
  // round the grid, or a cell open onto the walls). Equal coring pockets sunk into one
  // face (a pad's, a boss's, a case bottom's feet recesses) have their floors in one
  // plane too, a web away, but that plane is theirs alone: no chain of them reaches
  // another face in it. So blind candidates whose floors lie in one plane a rim apart are
  // judged together, and all are rib cells when one of them is next to such a face.
  // Returns, per candidate, whether it is a rib cell.
  std::vector<char> RibCells(const std::vector<Hole>& candidates) const {
    const int n = static_cast<int>(candidates.size());
    std::vector<int> blind_of_face(model_.FaceCount(), -1);
    for (int i = 0; i < n; ++i) {
      if (candidates[i].through) continue;
      for (int f : candidates[i].faces) blind_of_face[f] = i;
    }
    UnionFind chains(n);
    std::vector<char> next_to_a_floor(n, 0);
    for (int i = 0; i < n; ++i) {
      if (candidates[i].through) continue;
      for (int g : CoplanarFacesNearTheFloor(candidates[i].faces, candidates[i].axis)) {
        if (blind_of_face[g] >= 0) {
          chains.Union(i, blind_of_face[g]);
        } else {
          next_to_a_floor[i] = 1;
        }
      }
    }
    std::vector<char> chain_on_a_floor(n, 0);
    for (int i = 0; i < n; ++i) {
      if (next_to_a_floor[i]) chain_on_a_floor[chains.Find(i)] = 1;
    }
    std::vector<char> rib_cell(n, 0);
    for (int i = 0; i < n; ++i) {
      rib_cell[i] = !candidates[i].through && chain_on_a_floor[chains.Find(i)];
    }
    return rib_cell;
  }

  // A round wall along the region's axis that bulges out of its own axis (a boss or a pin
  // standing in the region) makes the region a moat round it: a rib cell around a
  // screw boss on a floor, whose rib sides do face the axis. Holes have no islands.
  bool HasIsland(const Region& r) const {
    for (int f : r.faces) {
      const FaceInfo& fi = model_.face(f);
      if (!fi.has_axis || (fi.surface != SurfaceKind::kCylinder && fi.surface != SurfaceKind::kCone)) {
        continue;
      }
      const Vec3 own = fi.axis_dir.Normalized();
      if (std::abs(own.Dot(r.axis)) < std::cos(kCoaxialMaxAngleDeg * M_PI / 180)) continue;
      // Standing in the region: on (about) its axis. The inner wall of an arc-shaped
      // slot bulges towards the slot too, but round the part's centre, far off the
      // slot's own axis.
      if (DistanceToLine(fi.axis_origin, r.center, r.axis) >
          kCoaxialOffsetShare * r.radius + 1e-6 * model_.Diagonal()) {
        continue;
      }
      double out = 0, total = 0;
      for (const FaceSample& smp : fi.samples) {
        const Vec3 d = smp.point - fi.axis_origin;
        const Vec3 radial = d - own * d.Dot(own);
        if (radial.Norm() < 1e-9 * model_.Diagonal()) continue;
        total += smp.weight;
        if (smp.normal.Dot(radial) > 0) out += smp.weight;
      }
      if (total > 0 && out >= 0.8 * total) return true;
    }
    return false;
  }

  // Winding number of the loop's projection on the plane square to the axis, around
  // the axis point.
  static double Winding(const EdgeLoop& loop, const Vec3& center, const Vec3& axis) {
    const Vec3 helper = std::abs(axis.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
    const Vec3 u = axis.Cross(helper).Normalized();
    const Vec3 v = axis.Cross(u);
    double turned = 0;
    const std::vector<Vec3>& p = loop.points;
    for (size_t i = 0; i < p.size(); ++i) {
      const Vec3 a = p[i] - center, b = p[(i + 1) % p.size()] - center;
      const double ta = std::atan2(a.Dot(v), a.Dot(u)), tb = std::atan2(b.Dot(v), b.Dot(u));
      double d = tb - ta;
      while (d > M_PI) d -= 2 * M_PI;
      while (d < -M_PI) d += 2 * M_PI;
      turned += d;
    }
    return turned / (2 * M_PI);
  }

  // The walls (faces not facing along the axis: not floors or steps) must close into
  // a ring around the opening, each wall meeting walls on two sides (or closing on
  // itself across a seam). Two facing walls over a floor are a groove open at its
  // ends, three walls a notch: their wall normals cancel as a ring's do, but they do
  // not surround a void.
  bool WallsFormARing(const Region& r, const std::vector<char>& standing = {}) const {
    bool any_wall = false;
    const int id = RegionId(r);
    auto is_wall = [&](int f) {
      if (!standing.empty() && standing[f]) return false;
      const FaceInfo& fi = model_.face(f);
      double along = 0, weight = 0;
      for (const FaceSample& s : fi.samples) {
        along += s.weight * std::abs(s.normal.Dot(r.axis));
        weight += s.weight;
      }
      return weight > 0 && along <= kFloorNormalCos * weight;
    };
    for (int f : r.faces) {
      if (!is_wall(f)) continue;
      any_wall = true;
      int wall_edges = 0;
      bool closed_on_itself = false;
      for (int e : model_.face(f).edges) {
        const EdgeInfo& ei = model_.edge(e);
        if (ei.is_seam) closed_on_itself = true;
        const int g = ei.Other(f);
        if (ei.is_seam || ei.is_degenerate || g < 0 || region_of_[g] != id) continue;
        if (JoinsWallRegion(ei, convex_blend_) && is_wall(g)) ++wall_edges;
      }
      if (!closed_on_itself && wall_edges < 2) return false;
    }
    return any_wall;
  }

  // Extent of the mouth across the axis against the part's extent in the same
  // directions (the part's box corners projected: conservative for a rotated part).
  bool SpansThePart(const Region& r) const {
    const EdgeLoop& mouth = r.loops[r.mouth];
    const Vec3 a = r.axis;
    const Vec3 helper = std::abs(a.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
    const Vec3 u = a.Cross(helper).Normalized();
    const Vec3 v = a.Cross(u);
    const std::vector<Vec3> corners = BoxCorners(model_.box());
    return ExtentAlong(mouth.points, u) >= kMaxPartExtentShare * ExtentAlong(corners, u) &&
           ExtentAlong(mouth.points, v) >= kMaxPartExtentShare * ExtentAlong(corners, v);
  }

  // Paper 3 and 5: holes are features of the shell (through its bottom or walls, or
  // across several of its faces), l_max bounding their perimeter; the cavity the shell
  // itself surrounds is no hole of it, however small. The bore of a tube open at both
  // ends is that cavity, the shell's inner skin (a sleeve's bore under l_max, whose
  // collar plate keeps the mouth from spanning the part across its axis, SpansThePart):
  // it runs the part's whole length along its axis, is longer than it is wide, and is a
  // large share of the part's area. Each alone is no test: a hole through a plate or a
  // washer spans the part's length too, but is short for its width; a screw hole deep in
  // a boss is long and narrow, but a small share of the part; in a washer or a small box a
  // hole is a large share, but short for its width or not the part's length.
  bool IsThePartsOwnCavity(const Region& r) const {
    double area = 0;
    for (int f : r.faces) area += model_.face(f).area;
    if (area < kMaxPartAreaShare * part_area_) return false;
    std::vector<Vec3> ends;
    for (const EdgeLoop& loop : r.loops) {
      ends.insert(ends.end(), loop.points.begin(), loop.points.end());
    }
    const double length = ExtentAlong(ends, r.axis);
    return length >= kBoreMinPartLengthShare * ExtentAlong(BoxCorners(model_.box()), r.axis) &&
           length >= 2 * r.radius;
  }

  void Analyse(Region* r) {
    for (int f : r->faces) r->has_non_fillet |= !fillets_.IsFillet(f) && !convex_blend_[f];
    if (!IsCurvedOrFolded(*r)) return;
    r->loops = BoundaryLoops(model_, r->faces, region_of_, RegionId(*r));
    for (size_t i = 0; i < r->loops.size(); ++i) {
      if (!r->loops[i].closed) continue;
      if (r->mouth < 0 || r->loops[i].length_mm > r->loops[r->mouth].length_mm) {
        r->mouth = static_cast<int>(i);
      }
    }
    if (r->mouth < 0) return;
    // l_max (paper 5): the perimeter of the opening bounds what is a hole or pocket.
    // A region over the limit is still measured (its mouth only) to know whether it is
    // a depression, whose mouth rings must not become holes of their own.
    r->too_big = r->loops[r->mouth].length_mm > params_.hole_max_perimeter_mm;
    if (r->too_big) {
      MeasureLoop(model_, &r->loops[r->mouth]);
    } else {
      for (EdgeLoop& loop : r->loops) MeasureLoop(model_, &loop);
    }
    if (!SpansArea(r->loops[r->mouth])) return;
    EstimateAxis(r);
    const bool void_inside = EnclosesVoid(*r);
    if (!r->too_big && (SpansThePart(*r) || IsThePartsOwnCavity(*r))) r->too_big = true;
    if (r->too_big) {
      r->big_depression = void_inside;
      return;
    }
    bool walled = void_inside && WallsFormARing(*r);
    if (!walled) {
      // Judged again without the features standing on its walls (crush ribs in a bore).
      const std::vector<char> standing = StandingOnTheWall(*r);
      if (std::find(standing.begin(), standing.end(), 1) != standing.end()) {
        walled = EnclosesVoid(*r, standing) && WallsFormARing(*r, standing);
      }
    }
    r->hole = walled &&
              std::abs(Winding(r->loops[r->mouth], r->center, r->axis)) >= kMinMouthWinding;
  }

  int RegionId(const Region& r) const { return region_of_[r.faces.front()]; }

  // A ring at the mouth of a region too big to be a hole (the rounded or chamfered
  // inner rim of an open box) is part of that opening, not a hole of its own.
  void DropMouthRingsOfBigRegions() {
    std::vector<char> big_mouth_edge(model_.EdgeCount(), 0);
    for (const Region& r : regions_) {
      if (!r.big_depression) continue;
      for (int e : r.loops[r.mouth].edges) big_mouth_edge[e] = 1;
    }
    for (Region& r : regions_) {
      if (!r.hole) continue;
      for (const EdgeLoop& loop : r.loops) {
        for (int e : loop.edges) {
          if (big_mouth_edge[e]) r.hole = false;
        }
      }
    }
  }

  bool Coaxial(const Region& a, const Region& b) const {
    if (AngleDeg(a.axis, b.axis) > kCoaxialMaxAngleDeg &&
        AngleDeg(a.axis, -b.axis) > kCoaxialMaxAngleDeg) {
      return false;
    }
    const double tol = kCoaxialOffsetShare * std::min(a.radius, b.radius) + 1e-6 * model_.Diagonal();
    return DistanceToLine(b.center, a.center, a.axis) <= tol &&
           DistanceToLine(a.center, b.center, b.axis) <= tol;
  }

  bool LoopIsCoaxial(const EdgeLoop& loop, const Vec3& center, const Vec3& axis) const {
    if (!SpansArea(loop)) return false;
    if (std::abs(loop.vector_area.Normalized().Dot(axis)) < kCoaxialNormalCos) return false;
    return DistanceToLine(loop.centroid, center, axis) <=
           kCoaxialOffsetShare * LoopRadius(loop) + 1e-6 * model_.Diagonal();
  }

  void MergeCoaxial(HoleSet* result) {
    const int nr = static_cast<int>(regions_.size());
    UnionFind groups(nr);
    for (int i = 0; i < nr; ++i) {
      if (!regions_[i].hole) continue;
      for (const EdgeLoop& loop : regions_[i].loops) {
        for (int g : loop.outside_faces) {
          const int j = region_of_[g];
          if (j != i && regions_[j].hole && Coaxial(regions_[i], regions_[j])) {
            groups.Union(i, j);
          }
        }
      }
    }
    std::vector<std::vector<int>> members(nr);
    for (int i = 0; i < nr; ++i) {
      if (regions_[i].hole) members[groups.Find(i)].push_back(i);
    }
    std::vector<int> group_of(model_.FaceCount(), -1);
    std::vector<Hole> candidates;  // the groups, before RibCells
    for (int root = 0; root < nr; ++root) {
      if (members[root].empty()) continue;
      Hole hole;
      int widest = members[root].front();  // the member with the longest mouth
      int parts_with_walls = 0;
      for (int i : members[root]) {
        const Region& r = regions_[i];
        hole.faces.insert(hole.faces.end(), r.faces.begin(), r.faces.end());
        if (r.loops[r.mouth].length_mm > regions_[widest].loops[regions_[widest].mouth].length_mm) {
          widest = i;
        }
        parts_with_walls += r.has_non_fillet ? 1 : 0;
      }
      // A ring of blends alone (a rounded mouth whose hole wall did not qualify) is
      // not a hole: holes own the fillets at their mouths, not the other way round.
      if (parts_with_walls == 0) continue;
      std::sort(hole.faces.begin(), hole.faces.end());
      for (int f : hole.faces) group_of[f] = root;
      hole.coaxial_group = parts_with_walls >= 2;
      const Region& main = regions_[widest];
      hole.axis = main.axis;
      hole.center = main.center;
      std::vector<EdgeLoop> loops =
          members[root].size() == 1 ? main.loops : BoundaryLoops(model_, hole.faces, group_of, root);
      std::vector<int> mouths;  // loops coaxial with the hole's axis
      for (size_t k = 0; k < loops.size(); ++k) {
        if (!loops[k].measured && loops[k].closed) MeasureLoop(model_, &loops[k]);
        if (loops[k].closed && LoopIsCoaxial(loops[k], hole.center, hole.axis)) {
          mouths.push_back(static_cast<int>(k));
        }
        hole.perimeter_mm = std::max(hole.perimeter_mm, loops[k].closed ? loops[k].length_mm : 0);
        hole.boundary_loops.push_back(loops[k].edges);
      }
      // Through (a tube open at both ends): two coaxial loops at different heights
      // along the axis that open onto different faces (two skins of the shell).
      const double axial_tol = 1e-6 * model_.Diagonal();
      for (size_t x = 0; x < mouths.size() && !hole.through; ++x) {
        for (size_t y = x + 1; y < mouths.size() && !hole.through; ++y) {
          const EdgeLoop& lx = loops[mouths[x]];
          const EdgeLoop& ly = loops[mouths[y]];
          std::vector<int> common;
          std::set_intersection(lx.outside_faces.begin(), lx.outside_faces.end(),
                                ly.outside_faces.begin(), ly.outside_faces.end(),
                                std::back_inserter(common));
          if (common.empty() &&
              std::abs((lx.centroid - ly.centroid).Dot(hole.axis)) > axial_tol) {
            hole.through = true;
          }
        }
      }
      for (int k : mouths) hole.across_faces |= loops[k].outside_faces.size() >= 2;
      candidates.push_back(std::move(hole));
    }
    const std::vector<char> rib_cell = RibCells(candidates);
    for (size_t i = 0; i < candidates.size(); ++i) {
      if (rib_cell[i]) continue;
      const int index = static_cast<int>(result->holes.size());
      for (int f : candidates[i].faces) result->hole_of_face[f] = index;
      result->holes.push_back(std::move(candidates[i]));
    }
  }

  const Model& model_;
  const FilletSet& fillets_;
  const Params& params_;
  std::vector<Region> regions_;
  std::vector<int> region_of_;
  std::vector<char> convex_blend_;  // per face: rounds a convex edge (JoinsWallRegion)
  double part_area_ = 0;  // sum of the face areas
};

}  // namespace

HoleSet RecognizeHoles(const Model& model, const FilletSet& fillets, const Params& params) {
  const auto start = std::chrono::steady_clock::now();
  HoleSet result = HoleFinder(model, fillets, params).Run();
  result.recognize_ms = std::chrono::duration<double, std::milli>(
                            std::chrono::steady_clock::now() - start)
                            .count();
  return result;
}

}  // namespace shellseg
