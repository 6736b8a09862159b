#include "core/opening_direction.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <utility>

#include <TopLoc_Location.hxx>
#include <gp_Ax1.hxx>
#include <gp_Ax3.hxx>
#include <gp_Dir.hxx>
#include <gp_Vec.hxx>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"

namespace shellseg {
namespace {

double MsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
      .count();
}

// Angle between two lines (a and -a are the same line), degrees in [0, 90].
double LineAngleDeg(const Vec3& a, const Vec3& b) {
  const double angle = AngleDeg(a, b);
  return std::min(angle, 180.0 - angle);
}

// Any unit vector perpendicular to unit d.
Vec3 Perpendicular(const Vec3& d) {
  const Vec3 helper = std::abs(d.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
  return d.Cross(helper).Normalized();
}

Vec3 Transformed(const gp_Trsf& trsf, const Vec3& v) {
  gp_Vec g(v.x, v.y, v.z);
  g.Transform(trsf);
  return {g.X(), g.Y(), g.Z()};
}

std::string Format(const Vec3& v) { return absl::StrFormat("(%.3f, %.3f, %.3f)", v.x, v.y, v.z); }

// Eigenvectors of a symmetric 3x3 matrix by cyclic Jacobi rotations (columns of `vec`).
void SymmetricEigenvectors(double a[3][3], double vec[3][3]) {
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) vec[i][j] = i == j ? 1.0 : 0.0;
  }
  for (int sweep = 0; sweep < 50; ++sweep) {
    const double off = a[0][1] * a[0][1] + a[0][2] * a[0][2] + a[1][2] * a[1][2];
    const double diag = a[0][0] * a[0][0] + a[1][1] * a[1][1] + a[2][2] * a[2][2];
    if (off <= 1e-24 * std::max(diag, 1e-300)) return;
    for (int p = 0; p < 2; ++p) {
      for (int q = p + 1; q < 3; ++q) {
        if (std::abs(a[p][q]) < 1e-300) continue;
        const double theta = (a[q][q] - a[p][p]) / (2 * a[p][q]);
        const double t = (theta >= 0 ? 1.0 : -1.0) /
                         (std::abs(theta) + std::sqrt(theta * theta + 1));
        const double c = 1 / std::sqrt(t * t + 1), s = t * c;
        for (int k = 0; k < 3; ++k) {  // A <- A J
          const double akp = a[k][p], akq = a[k][q];
          a[k][p] = c * akp - s * akq;
          a[k][q] = s * akp + c * akq;
        }
        for (int k = 0; k < 3; ++k) {  // A <- J^T A
          const double apk = a[p][k], aqk = a[q][k];
          a[p][k] = c * apk - s * aqk;
          a[q][k] = s * apk + c * aqk;
        }
        for (int k = 0; k < 3; ++k) {  // V <- V J
          const double vkp = vec[k][p], vkq = vec[k][q];
          vec[k][p] = c * vkp - s * vkq;
          vec[k][q] = s * vkp + c * vkq;
        }
      }
    }
  }
}

// What the part's surface says about its axes, from one pass over the triangles.
struct SurfaceAxes {
  // Eigenvectors of the area-weighted covariance of the triangle centroids. A shell is
  // thinnest along its opening, and a curved shell has no large plane to take the axis
  // from.
  std::vector<Vec3> principal;
  // The least eigenvector of the area-weighted scatter of the triangle normals
  // (sum of area * n n^T): the direction most nearly square to the surface, and its
  // eigenvalue over the trace (the area-weighted mean of (n . axis)^2, 1/3 for a sphere
  // or a cube). A part open at both ends (a tube, a rectangular bore) is nearly all
  // wall: its normals all lie across its draw axis, so this share is small (its end
  // rings and the draft's sine squared) and the axis is the bore's, which no planar
  // face normal gives (the end rings are small) and which the principal axes miss when
  // a key in the bore leans them.
  Vec3 least_normal_axis;
  double least_normal_share = 1;
  // Planar faces, largest first: (face, area) (PlanarFacesByArea, sorted once).
  std::vector<std::pair<int, double>> planes;
};

SurfaceAxes AxesOfSurface(const Mesh& mesh) {
  const auto vertex = [&](std::uint32_t i) {
    return Vec3{mesh.positions[3 * i], mesh.positions[3 * i + 1], mesh.positions[3 * i + 2]};
  };
  double total = 0;
  Vec3 mean;
  // The normals' scatter, upper triangle (kept in scalars: this loop runs over every
  // triangle of the part).
  double sxx = 0, sxy = 0, sxz = 0, syy = 0, syz = 0, szz = 0;
  // Centroids and areas of the triangles with area, in plain arrays sized once (the
  // second pass reads them back) and left uninitialised: only the `kept` entries written
  // below are read (zero-filling them was ~1.5e6 instructions on a 100k-triangle part).
  const size_t triangles = mesh.indices.size() / 3;
  const std::unique_ptr<double[]> cx(new double[triangles]), cy(new double[triangles]),
      cz(new double[triangles]), ca(new double[triangles]);
  size_t kept = 0;
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const Vec3 a = vertex(mesh.indices[t]), b = vertex(mesh.indices[t + 1]),
               c = vertex(mesh.indices[t + 2]);
    const Vec3 doubled_normal = (b - a).Cross(c - a);
    const double doubled_area = doubled_normal.Norm();
    if (!(doubled_area > 0)) continue;
    const double area = 0.5 * doubled_area;
    const Vec3 centroid = (a + b + c) * (1.0 / 3.0);
    cx[kept] = centroid.x;
    cy[kept] = centroid.y;
    cz[kept] = centroid.z;
    ca[kept] = area;
    ++kept;
    mean = mean + centroid * area;
    total += area;
    // area * n n^T with n = N / |N|, |N| = 2 * area: N N^T / (2 |N|).
    const double w = 0.5 / doubled_area;
    const Vec3 wn = doubled_normal * w;
    sxx += wn.x * doubled_normal.x;
    sxy += wn.x * doubled_normal.y;
    sxz += wn.x * doubled_normal.z;
    syy += wn.y * doubled_normal.y;
    syz += wn.y * doubled_normal.z;
    szz += wn.z * doubled_normal.z;
  }
  SurfaceAxes out;
  if (total <= 0) return out;
  mean = mean * (1.0 / total);
  // cov[i][j] += (w d_i) d_j over the triangles in order, all nine entries (the two
  // halves round apart, and the rotations read both).
  double c00 = 0, c01 = 0, c02 = 0, c10 = 0, c11 = 0, c12 = 0, c20 = 0, c21 = 0, c22 = 0;
  for (size_t k = 0; k < kept; ++k) {
    const double w = ca[k];
    const double dx = cx[k] - mean.x, dy = cy[k] - mean.y, dz = cz[k] - mean.z;
    const double wx = w * dx, wy = w * dy, wz = w * dz;
    c00 += wx * dx;
    c01 += wx * dy;
    c02 += wx * dz;
    c10 += wy * dx;
    c11 += wy * dy;
    c12 += wy * dz;
    c20 += wz * dx;
    c21 += wz * dy;
    c22 += wz * dz;
  }
  double cov[3][3] = {{c00, c01, c02}, {c10, c11, c12}, {c20, c21, c22}};
  double vec[3][3];
  SymmetricEigenvectors(cov, vec);
  for (int k = 0; k < 3; ++k) {
    out.principal.push_back(Vec3{vec[0][k], vec[1][k], vec[2][k]}.Normalized());
  }
  double scatter[3][3] = {{sxx, sxy, sxz}, {sxy, syy, syz}, {sxz, syz, szz}};
  SymmetricEigenvectors(scatter, vec);
  int order[3] = {0, 1, 2};
  std::sort(order, order + 3, [&](int a, int b) { return scatter[a][a] < scatter[b][b]; });
  const int least = order[0];
  out.least_normal_axis = Vec3{vec[0][least], vec[1][least], vec[2][least]}.Normalized();
  const double trace = scatter[0][0] + scatter[1][1] + scatter[2][2];
  out.least_normal_share = trace > 0 ? std::max(0.0, scatter[least][least]) / trace : 1.0;
  return out;
}

// Axes of the cylindrical and conical faces with the area standing on each (faces on
// one line, within merge_deg, pooled: a tube's bore and outside share an axis), the
// largest first; each line's axis is its largest face's (exact, not an average).
std::vector<std::pair<Vec3, double>> RevolutionAxes(const Model& model, double merge_deg) {
  std::vector<std::pair<int, double>> faces;
  for (int f = 0; f < model.FaceCount(); ++f) {
    const FaceInfo& fi = model.face(f);
    if ((fi.surface == SurfaceKind::kCylinder || fi.surface == SurfaceKind::kCone) &&
        fi.has_axis && fi.area > 0 && fi.axis_dir.Norm() > 0) {
      faces.push_back({f, fi.area});
    }
  }
  std::sort(faces.begin(), faces.end(), [](const auto& a, const auto& b) {
    return a.second != b.second ? a.second > b.second : a.first < b.first;
  });
  std::vector<std::pair<Vec3, double>> lines;
  for (const auto& [f, area] : faces) {
    const Vec3 axis = model.face(f).axis_dir.Normalized();
    bool pooled = false;
    for (auto& [line, line_area] : lines) {
      if (LineAngleDeg(line, axis) < merge_deg) {
        line_area += area;
        pooled = true;
        break;
      }
    }
    if (!pooled) lines.push_back({axis, area});
  }
  std::stable_sort(lines.begin(), lines.end(),
                   [](const auto& a, const auto& b) { return a.second > b.second; });
  return lines;
}

// Planar faces, largest first: (face, area).
std::vector<std::pair<int, double>> PlanarFacesByArea(const Model& model) {
  std::vector<std::pair<int, double>> planes;
  for (int f = 0; f < model.FaceCount(); ++f) {
    const FaceInfo& fi = model.face(f);
    if (fi.surface == SurfaceKind::kPlane && fi.area > 0) planes.push_back({f, fi.area});
  }
  std::sort(planes.begin(), planes.end(), [](const auto& a, const auto& b) {
    return a.second != b.second ? a.second > b.second : a.first < b.first;
  });
  return planes;
}

// A candidate seeing at least this share of the best one's air volume sees the same
// cavity through another mouth (see the tie rule).
constexpr double kSameAirShare = 0.5;
// Candidate axes closer than this see the cavity through the same mouth.
constexpr double kSameMouthDeg = 30.0;

// A line of cylindrical and conical faces is a candidate when it carries at least this
// share of the part's area (a tube's bore and outside carry nearly all of it; fillets
// and screw bosses a little), two lines at most.
constexpr double kMinRevolutionAreaShare = 0.25;
constexpr int kMaxRevolutionCandidates = 2;
// The least normal-scatter eigenvector is a candidate when the area-weighted mean of
// (n . axis)^2 along it is at most this: a part that is nearly all wall round one axis
// (a tube or a rectangular bore, 0.04-0.07 with its end rings and draft; a wide flat
// one's narrow sides do not raise it). A box shell's faces face all three ways (an
// open box 100 x 60 x 30: 0.23), and its axes come from its planes.
constexpr double kMaxWallNormalShare = 0.1;

// The wall-normal and principal axes are estimates from the whole surface, which any
// asymmetric feature leans (keys on one side of a bore lean a tube's principal axis
// ~3°): one this close to an exact candidate (a model axis, a plane's normal, a
// revolution axis) is that candidate leant, and is dropped, so it cannot outscore the
// exact direction it leans off (a leaning axis looks along the bore's far wall).
constexpr double kEstimateLeanDeg = 6.0;

// Candidate axes in order of preference: the model frame's Z (the caller's default),
// X, Y; normals of planar faces with at least a tenth of the largest one's area (six
// at most); the axes of large cylindrical and conical faces; the direction square to a
// part that is nearly all wall; the principal axes. Each one closer than merge_deg
// (an estimate: kEstimateLeanDeg, if larger) to an earlier one is dropped.
std::vector<OpeningCandidate> CandidateAxes(const Model& model, const SurfaceAxes& surface,
                                            double merge_deg) {
  std::vector<OpeningCandidate> out;
  const auto add = [&](const Vec3& axis, const char* source, bool estimate = false) {
    const Vec3 a = axis.Normalized();
    if (a.Norm() == 0) return;
    const double merge = estimate ? std::max(merge_deg, kEstimateLeanDeg) : merge_deg;
    for (const OpeningCandidate& c : out) {
      if (LineAngleDeg(c.axis, a) < merge) return;
    }
    out.push_back(OpeningCandidate{a, source});
  };
  add({0, 0, 1}, "axis");
  add({1, 0, 0}, "axis");
  add({0, 1, 0}, "axis");
  const std::vector<std::pair<int, double>>& planes = surface.planes;
  constexpr int kMaxPlaneCandidates = 6;
  constexpr double kMinPlaneAreaShare = 0.1;
  for (size_t i = 0; i < planes.size() && i < kMaxPlaneCandidates; ++i) {
    if (planes[i].second < kMinPlaneAreaShare * planes[0].second) break;
    add(model.face(planes[i].first).primary.normal, "plane");
  }
  double total_area = 0;
  for (int f = 0; f < model.FaceCount(); ++f) total_area += model.face(f).area;
  const std::vector<std::pair<Vec3, double>> lines = RevolutionAxes(model, merge_deg);
  for (size_t i = 0; i < lines.size() && i < kMaxRevolutionCandidates; ++i) {
    if (lines[i].second < kMinRevolutionAreaShare * total_area) break;
    add(lines[i].first, "revolution");
  }
  const bool nearly_all_wall = surface.least_normal_share <= kMaxWallNormalShare;
  if (nearly_all_wall) add(surface.least_normal_axis, "walls", true);
  for (const Vec3& axis : surface.principal) {
    // A part that is nearly all wall round one axis has no thinnest direction for its
    // principal axes to find; one near that axis only looks down its bore at a lean
    // (a key makes two of its variances nearly equal, and tips their axes by many
    // degrees), and sees a deep "cavity" where the bore's far wall meets its lines.
    if (nearly_all_wall && LineAngleDeg(axis, surface.least_normal_axis) < kSameMouthDeg) continue;
    add(axis, "principal", true);
  }
  return out;
}

// The aligned frame's +X for an opening `direction` off the model axes (and the frame a
// candidate off them is scored in): the largest planar face standing upright (a wall)
// projected square to the direction, else the principal axis most nearly square to it,
// so the paper's ±X, ±Y rays (4.1.1) run along the part's walls.
Vec3 HorizontalAxis(const Model& model, const SurfaceAxes& surface, const Vec3& direction,
                    double merge_deg) {
  for (const auto& [f, area] : surface.planes) {
    const Vec3& n = model.face(f).primary.normal;
    if (std::abs(90.0 - AngleDeg(n, direction)) < merge_deg) {
      return (n - direction * n.Dot(direction)).Normalized();
    }
  }
  Vec3 best = Perpendicular(direction);
  double best_dot = 1;
  for (const Vec3& axis : surface.principal) {
    const double dot = std::abs(axis.Dot(direction));
    if (dot < best_dot) {
      best_dot = dot;
      best = (axis - direction * axis.Dot(direction)).Normalized();
    }
  }
  return best;
}

// Whether w is a signed coordinate vector (one component +-1, the others +-0): then
// *coordinate is that component's index and *sign its value.
bool CoordinateOf(const Vec3& w, int* coordinate, double* sign) {
  const double c[3] = {w.x, w.y, w.z};
  int k = -1;
  for (int i = 0; i < 3; ++i) {
    if (c[i] == 0) continue;
    if (k >= 0 || std::abs(c[i]) != 1) return false;
    k = i;
  }
  if (k < 0) return false;
  *coordinate = k;
  *sign = c[k];
  return true;
}

// The frame (u, v, d) a candidate axis d is scored in.
struct CandidateFrame {
  Vec3 u, v, d;
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
};

// Every candidate's frame and the mesh's extent along its axes: one pass over the
// vertices for the frames off the model axes (each vertex converted once, not once per
// candidate), one for those on them. A candidate on a model axis is scored in the
// model's own axes; one off the axes in the part's horizontal axes
// for it (HorizontalAxis), so that a part turned off the axes lays the same grid and
// casts the same sideways rays as it would upright. (Rays cast across the walls of a
// tube open at both ends, along the diagonals of a frame turned against them, see twice
// the enclosure outside it and halve its small cavity score.)
std::vector<CandidateFrame> CandidateFrames(const Model& model, const SurfaceAxes& surface,
                                            const std::vector<OpeningCandidate>& candidates,
                                            double merge_deg) {
  std::vector<CandidateFrame> frames(candidates.size());
  for (size_t c = 0; c < candidates.size(); ++c) {
    const Vec3 d = candidates[c].axis;
    bool on_axis = false;
    for (const Vec3& axis : {Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 1}}) {
      on_axis = on_axis || LineAngleDeg(axis, d) < 1e-9;
    }
    frames[c].d = d;
    frames[c].u = on_axis ? Perpendicular(d) : HorizontalAxis(model, surface, d, merge_deg);
    frames[c].v = d.Cross(frames[c].u).Normalized();
  }
  // A frame whose three axes are signed coordinate vectors (a candidate on a model axis,
  // scored in the model's own axes) reads each vertex's coordinates as they are: p . w is
  // +-p_k exactly (the other two products are zeros), so its extents come from the
  // mesh's box, one pass for every such frame; only the other frames project every
  // vertex. (The same bounds up to the sign of a bound that is zero, which no use of
  // them can see: each is added to a non-zero length or taken from the other bound.)
  std::vector<CandidateFrame*> projected;
  std::vector<CandidateFrame*> boxed;
  for (CandidateFrame& f : frames) {
    int k = 0;
    double sign = 1;
    const bool picks = CoordinateOf(f.u, &k, &sign) && CoordinateOf(f.v, &k, &sign) &&
                       CoordinateOf(f.d, &k, &sign);
    (picks ? boxed : projected).push_back(&f);
  }
  const std::vector<float>& pos = model.mesh().positions;
  if (!boxed.empty()) {
    double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
    for (size_t i = 0; i + 2 < pos.size(); i += 3) {
      for (int k = 0; k < 3; ++k) {
        const double c = pos[i + k];
        lo[k] = std::min(lo[k], c);
        hi[k] = std::max(hi[k], c);
      }
    }
    for (CandidateFrame* f : boxed) {
      const Vec3* axes[3] = {&f->u, &f->v, &f->d};
      for (int a = 0; a < 3; ++a) {
        int k = 0;
        double sign = 1;
        CoordinateOf(*axes[a], &k, &sign);
        // The least -p_k is -(the largest p_k): negation is exact and reverses the order.
        f->lo[a] = sign > 0 ? lo[k] : -hi[k];
        f->hi[a] = sign > 0 ? hi[k] : -lo[k];
      }
    }
  }
  if (projected.empty()) return frames;
  for (size_t i = 0; i + 2 < pos.size(); i += 3) {
    const Vec3 p{pos[i], pos[i + 1], pos[i + 2]};
    for (CandidateFrame* f : projected) {
      const double c[3] = {p.Dot(f->u), p.Dot(f->v), p.Dot(f->d)};
      for (int k = 0; k < 3; ++k) {
        f->lo[k] = std::min(f->lo[k], c[k]);
        f->hi[k] = std::max(f->hi[k], c[k]);
      }
    }
  }
  return frames;
}

// One candidate's grid of lines and what each traced line saw. The lines can be traced
// in any order and in several passes (each line's rays depend only on the line), and
// the score sums the lines' air in line order whichever lines were traced first, so a
// candidate traced in two passes scores bit for bit as one traced in one.
struct CandidateGrid {
  bool valid = false;  // false: no extent to score (the candidate keeps score 0)
  Vec3 u, v, d;
  double lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
  double lu = 0, lv = 0, extent = 0, margin = 0;
  int nu = 0, nv = 0;
  // Per line (index i * nv + j): traced yet, met the part, and the signed enclosed air
  // seen from above (+) and from below (-), where that segment was deep enough to count.
  std::vector<char> traced, hit, has_above, has_below;
  std::vector<double> air_above, air_below;
  size_t traced_count = 0;

  size_t Lines() const { return static_cast<size_t>(nu) * nv; }
};

CandidateGrid GridOf(const Model& model, const Params& params, const CandidateFrame& frame) {
  CandidateGrid grid;
  grid.u = frame.u;
  grid.v = frame.v;
  grid.d = frame.d;
  for (int k = 0; k < 3; ++k) {
    grid.lo[k] = frame.lo[k];
    grid.hi[k] = frame.hi[k];
  }
  const double diag = std::max(model.Diagonal(), 1e-9);
  grid.lu = grid.hi[0] - grid.lo[0];
  grid.lv = grid.hi[1] - grid.lo[1];
  grid.extent = grid.hi[2] - grid.lo[2];
  if (!(grid.extent > 1e-6 * diag) || !(grid.lu > 0) || !(grid.lv > 0)) return grid;
  // Square cells over the footprint, about opening_grid_lines of them.
  const double g = params.opening_grid_lines;
  grid.nu = std::clamp(static_cast<int>(std::lround(std::sqrt(g * grid.lu / grid.lv))), 1,
                       params.opening_grid_lines);
  grid.nv = std::max(1, static_cast<int>(std::lround(g / grid.nu)));
  grid.margin = 0.01 * diag;
  const size_t lines = grid.Lines();
  for (std::vector<char>* flags : {&grid.traced, &grid.hit, &grid.has_above, &grid.has_below}) {
    flags->assign(lines, 0);
  }
  grid.air_above.assign(lines, 0.0);
  grid.air_below.assign(lines, 0.0);
  grid.valid = true;
  return grid;
}

// Traces the grid's lines `lines` (indices, none traced before): the two rays along each
// line and the enclosure rays of its deep air segments.
void TraceLines(const RayCaster& rays, const std::vector<size_t>& lines, CandidateGrid* grid) {
  if (!grid->valid || lines.empty()) return;
  const Vec3 d = grid->d, u = grid->u, v = grid->v;
  const double* lo = grid->lo;
  const double* hi = grid->hi;
  const double lu = grid->lu, lv = grid->lv, extent = grid->extent, margin = grid->margin;
  const int nu = grid->nu, nv = grid->nv;
  // Lines sit just off the cell centres so that none runs exactly along a wall or
  // through the edges of a part modelled on a regular grid.
  constexpr double kLineOffset = 0.0731;
  std::vector<Ray> down, up;
  down.reserve(lines.size());
  up.reserve(lines.size());
  for (const size_t l : lines) {
    const int i = static_cast<int>(l / nv), j = static_cast<int>(l % nv);
    const Vec3 foot = u * (lo[0] + (i + 0.5 + kLineOffset) * lu / nu) +
                      v * (lo[1] + (j + 0.5 + kLineOffset) * lv / nv);
    down.push_back(Ray{foot + d * (hi[2] + margin), -d});
    up.push_back(Ray{foot + d * (lo[2] - margin), d});
  }
  std::vector<RayHit> down_hits(down.size()), up_hits(up.size());
  rays.FirstHits(down, absl::MakeSpan(down_hits));
  rays.FirstHits(up, absl::MakeSpan(up_hits));

  // Air segments deep enough to matter get the enclosure rays (most lines on the
  // shallow side and on axes across the shell do not).
  const double min_depth = 0.02 * extent;
  struct Segment {
    size_t line;
    bool from_above;
    double depth;
  };
  std::vector<Segment> segments;
  std::vector<Ray> across;
  // At most two segments a line, four rays each: sized once, not grown by doubling.
  segments.reserve(2 * down.size());
  across.reserve(8 * down.size());
  const Vec3 sideways[4] = {u, -u, v, -v};
  for (size_t r = 0; r < lines.size(); ++r) {
    const size_t l = lines[r];
    grid->traced[l] = 1;
    ++grid->traced_count;
    // A line that misses from one side misses from the other: it never met the part.
    if (!down_hits[r].hit() || !up_hits[r].hit()) continue;
    grid->hit[l] = 1;
    const double depth_above = std::clamp(down_hits[r].distance - margin, 0.0, extent);
    const double depth_below = std::clamp(up_hits[r].distance - margin, 0.0, extent);
    const auto add_segment = [&](const Ray& ray, double depth, bool from_above) {
      if (depth < min_depth) return;
      segments.push_back(Segment{l, from_above, depth});
      // One ray across at the middle of each quarter of the segment, in a different
      // order on each line, so that over neighbouring lines every direction samples
      // every height.
      for (int k = 0; k < 4; ++k) {
        const double at = (static_cast<double>((k + l) % 4) + 0.5) / 4.0;
        across.push_back(Ray{ray.origin + ray.direction * (margin + at * depth), sideways[k]});
      }
    };
    add_segment(down[r], depth_above, true);
    add_segment(up[r], depth_below, false);
  }
  if (across.empty()) return;
  std::unique_ptr<bool[]> across_hits(new bool[across.size()]);
  rays.AnyHits(across, absl::MakeSpan(across_hits.get(), across.size()));
  for (size_t s = 0; s < segments.size(); ++s) {
    int enclosed = 0;
    for (int k = 0; k < 4; ++k) enclosed += across_hits[4 * s + k] ? 1 : 0;
    const double air = segments[s].depth * enclosed / 4.0;
    const size_t l = segments[s].line;
    if (segments[s].from_above) {
      grid->has_above[l] = 1;
      grid->air_above[l] = air;
    } else {
      grid->has_below[l] = 1;
      grid->air_below[l] = -air;
    }
  }
}

// The candidate's score and air volume from its traced lines, summed in line order (the
// order of a single pass over every line). With every line traced this is the full
// grid's score; with only some it is an estimate over them, its air volume scaled up
// by the share of the lines traced (`coarse`).
void ScoreFromLines(const CandidateGrid& grid, OpeningCandidate* candidate) {
  if (!grid.valid) return;
  double sum = 0;
  int lines_hit = 0;
  for (size_t l = 0; l < grid.Lines(); ++l) {
    if (!grid.traced[l] || !grid.hit[l]) continue;
    ++lines_hit;
    if (grid.has_above[l]) sum += grid.air_above[l];
    if (grid.has_below[l]) sum += grid.air_below[l];
  }
  candidate->lines_hit = lines_hit;
  candidate->score = lines_hit > 0 ? sum / (lines_hit * grid.extent) : 0.0;
  candidate->coarse = grid.traced_count < grid.Lines();
  candidate->air_volume = sum * (grid.lu / grid.nu) * (grid.lv / grid.nv);
  if (candidate->coarse) {
    candidate->air_volume *= static_cast<double>(grid.Lines()) / std::max<size_t>(1, grid.traced_count);
  }
}

// The cavity score of +axis (see the header): along each grid line, the air depth seen
// from above (+axis side) minus that seen from below, each weighted by how enclosed the
// air is, over the extent along the axis. Enclosure: of four rays cast across the line
// (±u, ±v), one from each quarter of the air segment's depth, the share that hit the
// part: the share of the segment's air that is walled in. The cavity of a shell is
// walled in all round up to its rim; the air under a flange or outer rib and under a
// dome's outer skin is open to the outside, and so is the air above the rim among thin
// protrusions standing on it (a shallow lid's snap hooks and pins, as tall above the
// rim as the lid is deep, put the segment's middle there: a lone sample at the middle
// found its cavity open).
//
// The first-pass estimate of one candidate's score alone (every
// Params::opening_coarse_stride-th line each way, as ScoreCandidates' first pass).
double CoarseScore(const Model& model, const RayCaster& rays, const Params& params,
                   const CandidateFrame& frame) {
  CandidateGrid grid = GridOf(model, params, frame);
  const int stride = std::max(1, params.opening_coarse_stride);
  std::vector<size_t> lines;
  for (int i = 0; i < grid.nu; i += stride) {
    for (int j = 0; j < grid.nv; j += stride) lines.push_back(static_cast<size_t>(i) * grid.nv + j);
  }
  TraceLines(rays, lines, &grid);
  OpeningCandidate candidate{frame.d, "coarse"};
  ScoreFromLines(grid, &candidate);
  return candidate.score;
}

// Two passes (Params::opening_coarse_stride > 1): every candidate is first scored on
// every stride-th line of its grid each way (a quarter of the lines at stride 2); then
// the lines left are traced only for the candidates whose full score the choice can
// turn on: the default (+Z, candidate 0: it keeps ties), the best two by the coarse
// score (the chosen axis and the runner-up the confidence is measured against), and
// every candidate that could tie with the best once scored in full (its coarse score
// within Params::opening_rescore_margin of the best coarse score, or its coarse air
// volume at least Params::opening_rescore_air_share of the best one's; wider than the
// tie rule's opening_tie_margin and kSameAirShare, and than the first pass's error on
// the real corpus: median 0.006, below 0.07 but on one leading axis, 0.10), and every
// candidate whose
// coarse score comes within opening_rescore_margin of the runner-up's full score (the
// confidence reads it), until none does. Those candidates score exactly as with one
// pass; the others keep their coarse estimate (`coarse`), which lies too far below the
// best to enter the tie rule and below the runner-up for the confidence. (Issue 5:
// the grid rays are linear in lines x candidates; a part seen along three axes skips
// three quarters of one axis's lines.)
void ScoreCandidates(const Model& model, const RayCaster& rays, const Params& params,
                     const std::vector<CandidateFrame>& frames,
                     std::vector<OpeningCandidate>* candidates) {
  std::vector<CandidateGrid> grids;
  grids.reserve(frames.size());
  for (const CandidateFrame& frame : frames) grids.push_back(GridOf(model, params, frame));
  const int stride = std::max(1, params.opening_coarse_stride);
  // The lines of `grid` to trace, in line order: every one, the first pass's (every
  // stride-th each way), or those not traced yet.
  enum class Pick { kAll, kCoarse, kUntraced };
  std::vector<size_t> lines;
  const auto pick_lines = [&](const CandidateGrid& grid, Pick pick) {
    lines.clear();
    for (int i = 0; i < grid.nu; ++i) {
      for (int j = 0; j < grid.nv; ++j) {
        const size_t l = static_cast<size_t>(i) * grid.nv + j;
        const bool take = pick == Pick::kAll      ? true
                          : pick == Pick::kCoarse ? i % stride == 0 && j % stride == 0
                                                  : !grid.traced[l];
        if (take) lines.push_back(l);
      }
    }
  };
  if (stride == 1 || grids.size() <= 2) {
    // Every candidate is scored in full (two candidates: both are the best two).
    for (size_t c = 0; c < grids.size(); ++c) {
      pick_lines(grids[c], Pick::kAll);
      TraceLines(rays, lines, &grids[c]);
      ScoreFromLines(grids[c], &(*candidates)[c]);
    }
    return;
  }
  for (size_t c = 0; c < grids.size(); ++c) {
    pick_lines(grids[c], Pick::kCoarse);
    TraceLines(rays, lines, &grids[c]);
    ScoreFromLines(grids[c], &(*candidates)[c]);
    (*candidates)[c].coarse_score = (*candidates)[c].score;
  }
  const auto complete = [&](size_t c) {
    pick_lines(grids[c], Pick::kUntraced);
    TraceLines(rays, lines, &grids[c]);
    ScoreFromLines(grids[c], &(*candidates)[c]);
  };
  // The best two by |score| as the choice's stable sort orders them (the first of equals).
  const auto best_two = [&](size_t* best, size_t* second) {
    *best = 0;
    *second = grids.size();
    for (size_t c = 1; c < grids.size(); ++c) {
      if (std::abs((*candidates)[c].score) > std::abs((*candidates)[*best].score)) *best = c;
    }
    for (size_t c = 0; c < grids.size(); ++c) {
      if (c == *best) continue;
      if (*second == grids.size() ||
          std::abs((*candidates)[c].score) > std::abs((*candidates)[*second].score)) {
        *second = c;
      }
    }
  };
  size_t best = 0, second = 0;
  best_two(&best, &second);
  const double top = std::abs((*candidates)[best].score);
  const double top_air = std::abs((*candidates)[best].air_volume);
  for (size_t c = 0; c < grids.size(); ++c) {
    const OpeningCandidate& candidate = (*candidates)[c];
    const bool could_tie = std::abs(candidate.score) >= top - params.opening_rescore_margin ||
                           std::abs(candidate.air_volume) >= params.opening_rescore_air_share * top_air;
    if (c == 0 || c == best || c == second || could_tie) complete(c);
  }
  // The confidence reads the runner-up's score: it must be the full score of the
  // candidate that is second in full. A coarse estimate can lie below its full score
  // (the runner-up of a part seen clearly along one axis is often a near-zero axis
  // across it, among others as low), so every candidate whose coarse score comes within
  // opening_rescore_margin of the runner-up's full score is completed too, and again
  // until the best two are full scores and no coarse one comes that close.
  for (;;) {
    best_two(&best, &second);
    const double floor = second < grids.size()
                             ? std::abs((*candidates)[second].score) - params.opening_rescore_margin
                             : -1.0;
    bool completed = false;
    for (size_t c = 0; c < grids.size(); ++c) {
      if (!(*candidates)[c].coarse) continue;
      if (c == best || c == second || std::abs((*candidates)[c].score) >= floor) {
        complete(c);
        completed = true;
      }
    }
    if (!completed) break;
  }
}

// Area of the part's shadow on a plane across each of `axes` (half the projected area of
// the closed surface), into *out. A shell's footprint along its opening is its bottom;
// across, only its walls' edges. One pass over the triangles for every axis: each sum
// adds the same terms in the same order as a pass of its own.
void Footprints(const Model& model, const std::vector<Vec3>& axes, std::vector<double>* out) {
  const Mesh& mesh = model.mesh();
  std::vector<double>& sums = *out;
  sums.assign(axes.size(), 0.0);
  for (size_t t = 0; t < mesh.TriangleCount(); ++t) {
    auto p = [&](int k) {
      const uint32_t i = mesh.indices[3 * t + k];
      return Vec3{mesh.positions[3 * i], mesh.positions[3 * i + 1], mesh.positions[3 * i + 2]};
    };
    const Vec3 n = (p(1) - p(0)).Cross(p(2) - p(0));  // twice the triangle's area
    for (size_t k = 0; k < axes.size(); ++k) sums[k] += std::abs(n.Dot(axes[k]));
  }
  for (double& sum : sums) sum = 0.25 * sum;
}

// The draw direction the walls are drafted about. Paper 4.1 reads the part with its
// walls along the opening, drafted by ε (3°); 4.3.1 lets inner bottoms (and so the
// outer bottom under them) incline by up to θ_t = 10°. A wedge housing whose floor
// falls a few degrees towards one end (a desk stand, a keyboard case) has its largest
// face, the sloped bottom, inclined to the opening, and that plane's normal looks into
// the cavity about as deep as the opening does (it often scores a little more: the
// floor is level seen along it). The walls settle it: they are square to, or drafted a
// few degrees from, the draw direction all round, while about the floor's normal the
// walls across the slope lean by the slope angle, one side each way.
//
// A candidate this close to the walls' draw direction looks into the cavity through the
// same mouth (the bottom's normal tilted by up to θ_t, with margin).
constexpr double kSameDrawDeg = 30.0;
// Walls seen from a candidate: the faces (triangles) whose normals lie within this of
// square to it: walls drafted a few degrees seen from a candidate up to θ_t off their
// draw direction (4 + 10 deg), not the bottom, the tops of ribs and bosses, nor most of
// a bottom blend (whose normals turn towards the bottom's and would only add spread).
constexpr double kWallBandDeg = 15.0;
// The walls' direction is adopted when it looks into the cavity at least this share as
// deep as the best candidate: the same cavity through the same mouth. Seen along the
// draw direction the air under a sloped bottom is walled in where the bottom falls away
// (the sideways rays meet it) and counts against the cavity, while along the bottom's
// normal none is: a 4-8 deg slope costs the draw direction 5-10 % of the score.
constexpr double kDrawScoreShare = 0.85;
// ... and when the walls are clearly squarer to it: their area-weighted mean (n . d)^2
// (the draft's sine squared, 0 for vertical walls) at most this share of that about the
// best candidate: the lean explains most of the walls' spread about the best candidate
// (the generated wedges: 0.2-0.65). A part whose walls are drafted evenly about the best
// candidate has no lean; curved or styled walls that lean the estimate leave most of
// their spread about it too (the corpus' domed trackball tops: 0.95 and more), and keep
// the best candidate.
constexpr double kDrawFitShare = 0.75;

// Area-weighted scatter of the normals of the triangles within kWallBandDeg of square
// to `d` (sum of area * n n^T), its area, and its least eigenvector: the direction
// most nearly square to those walls.
struct WallScatter {
  double s[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
  double area = 0;
  // Area-weighted mean of (n . a)^2 over the same triangles.
  double MeanSquaredSine(const Vec3& a) const {
    if (!(area > 0)) return 0;
    const double c[3] = {a.x, a.y, a.z};
    double sum = 0;
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) sum += c[i] * s[i][j] * c[j];
    }
    return sum / area;
  }
  Vec3 LeastAxis() const {
    double a[3][3], vec[3][3];
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) a[i][j] = s[i][j];
    }
    SymmetricEigenvectors(a, vec);
    int least = 0;
    for (int k = 1; k < 3; ++k) {
      if (a[k][k] < a[least][least]) least = k;
    }
    return Vec3{vec[0][least], vec[1][least], vec[2][least]}.Normalized();
  }
};

// Every triangle's unit normal and area, once for the three band passes below (the
// same arithmetic as one pass computing them itself; issue 5).
struct TriangleNormals {
  std::vector<Vec3> normal;
  std::vector<double> area;
};

TriangleNormals NormalsOf(const Mesh& mesh) {
  TriangleNormals out;
  out.normal.reserve(mesh.TriangleCount());
  out.area.reserve(mesh.TriangleCount());
  for (size_t t = 0; t < mesh.TriangleCount(); ++t) {
    auto p = [&](int k) {
      const uint32_t i = mesh.indices[3 * t + k];
      return Vec3{mesh.positions[3 * i], mesh.positions[3 * i + 1], mesh.positions[3 * i + 2]};
    };
    const Vec3 doubled_normal = (p(1) - p(0)).Cross(p(2) - p(0));
    const double doubled_area = doubled_normal.Norm();
    if (!(doubled_area > 0)) continue;
    out.normal.push_back(doubled_normal * (1.0 / doubled_area));
    out.area.push_back(0.5 * doubled_area);
  }
  return out;
}

WallScatter WallsAround(const TriangleNormals& triangles, const Vec3& d) {
  WallScatter out;
  const double band = std::sin(kWallBandDeg * M_PI / 180.0);
  for (size_t t = 0; t < triangles.normal.size(); ++t) {
    const Vec3& n = triangles.normal[t];
    if (std::abs(n.Dot(d)) >= band) continue;
    const double area = triangles.area[t];
    const double c[3] = {n.x, n.y, n.z};
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) out.s[i][j] += area * c[i] * c[j];
    }
    out.area += area;
  }
  return out;
}

// The walls' draw direction near `d`: the direction most nearly square to the walls
// seen from d, the band re-centred on it twice (a wall leaning by the slope about d
// sits in the band of both). Signed like d. *walls gets the walls seen from d.
Vec3 WallsDrawAxis(const Mesh& mesh, const Vec3& d, WallScatter* walls) {
  const TriangleNormals triangles = NormalsOf(mesh);
  *walls = WallsAround(triangles, d);
  if (!(walls->area > 0)) return d;
  Vec3 axis = walls->LeastAxis();
  for (int pass = 0; pass < 2; ++pass) {
    const WallScatter around = WallsAround(triangles, axis);
    if (!(around.area > 0)) break;
    axis = around.LeastAxis();
  }
  return axis.Dot(d) < 0 ? -axis : axis;
}

// An exact direction for the walls' estimated one: the nearest model axis or planar face
// normal (a flat rim, the level tops of ribs and bosses) within merge_deg of it; the
// estimate itself if none is (uneven walls lean it a little: a wedge's walls are taller
// at its low end). Signed like `estimate`.
Vec3 ExactDrawAxis(const Model& model, const Vec3& estimate, double merge_deg) {
  Vec3 best = estimate;
  double best_angle = merge_deg;
  const auto consider = [&](const Vec3& axis) {
    if (!(axis.Norm() > 0)) return;
    const double angle = LineAngleDeg(axis, estimate);
    if (angle < best_angle) {
      best_angle = angle;
      best = axis.Dot(estimate) < 0 ? -axis.Normalized() : axis.Normalized();
    }
  };
  for (const Vec3& axis : {Vec3{0, 0, 1}, Vec3{1, 0, 0}, Vec3{0, 1, 0}}) consider(axis);
  for (int f = 0; f < model.FaceCount(); ++f) {
    const FaceInfo& fi = model.face(f);
    if (fi.surface == SurfaceKind::kPlane && fi.area > 0) consider(fi.primary.normal);
  }
  return best;
}

}  // namespace

gp_Trsf RotationToPlusZ(const Vec3& direction) {
  const Vec3 d = direction.Normalized();
  gp_Trsf trsf;
  if (AngleDeg(d, {0, 0, 1}) < 1e-9) return trsf;
  if (AngleDeg(d, {0, 0, -1}) < 1e-9) {
    trsf.SetRotation(gp_Ax1(gp_Pnt(0, 0, 0), gp_Dir(1, 0, 0)), M_PI);
  } else {
    const Vec3 axis = d.Cross({0, 0, 1}).Normalized();
    trsf.SetRotation(gp_Ax1(gp_Pnt(0, 0, 0), gp_Dir(axis.x, axis.y, axis.z)),
                     AngleDeg(d, {0, 0, 1}) * M_PI / 180.0);
  }
  return trsf;
}

gp_Trsf RotationOf(const OpeningChoice& choice) {
  const Vec3 d = choice.direction.Normalized();
  const Vec3 x = (choice.x_axis - d * choice.x_axis.Dot(d)).Normalized();
  gp_Trsf trsf;
  if (AngleDeg(d, {0, 0, 1}) < 1e-9 && AngleDeg(x, {1, 0, 0}) < 1e-9) return trsf;
  // SetTransformation(ax3) maps a point to its coordinates in ax3, whose Z is d and
  // whose X is x: d becomes +Z, x becomes +X.
  trsf.SetTransformation(gp_Ax3(gp_Pnt(0, 0, 0), gp_Dir(d.x, d.y, d.z), gp_Dir(x.x, x.y, x.z)));
  return trsf;
}

OpeningChoice ChooseOpeningDirection(const Model& model, const RayCaster& rays,
                                     const Params& params) {
  OpeningChoice choice;
  if (model.mesh().TriangleCount() == 0) {
    choice.reason = "no tessellation: kept the default +Z";
    choice.warnings.push_back("opening direction: the part has no triangles to look at; "
                              "kept the default");
    return choice;
  }
  // The principal axes are both candidates and, off the axes, the source of the
  // aligned frame's +X: computed once (a pass over every triangle, with the normals'
  // scatter).
  SurfaceAxes surface = AxesOfSurface(model.mesh());
  surface.planes = PlanarFacesByArea(model);
  choice.candidates = CandidateAxes(model, surface, params.opening_merge_angle_deg);
  const std::vector<CandidateFrame> frames = CandidateFrames(model, surface, choice.candidates,
                                                             params.opening_merge_angle_deg);
  ScoreCandidates(model, rays, params, frames, &choice.candidates);
  // The default is candidate 0 (+Z of the model frame); remember its score before sorting.
  const double default_score = choice.candidates[0].score;
  std::stable_sort(choice.candidates.begin(), choice.candidates.end(),
                   [](const OpeningCandidate& a, const OpeningCandidate& b) {
                     return std::abs(a.score) > std::abs(b.score);
                   });
  // Near ties: a tray open on one side as well as on top (a U-shaped card shell) shows
  // as deep a "cavity" along the channel as along its true opening. The shell's
  // footprint settles it: its bottom faces the opening; across, only wall edges show.
  // The score is air depth over the part's extent along the axis, so a long channel also
  // outscores a shallow tray: a plate with a lip on three sides (a cover) shows the same
  // air through its face and through its open end. A candidate that sees at least half
  // the top one's air volume is tied with it too. A candidate within kSameMouthDeg of a
  // better-scoring tied one (a principal axis a few degrees off a plane's normal) looks
  // through the same mouth and is no rival. The first candidate is then the tied one with
  // the clearly largest footprint.
  double footprint_ratio = 0;  // chosen footprint / the best other tied one
  const double top = std::abs(choice.candidates[0].score);
  if (top >= params.opening_min_score) {
    const double top_air = std::abs(choice.candidates[0].air_volume);
    std::vector<size_t> tied = {0};
    for (size_t i = 1; i < choice.candidates.size(); ++i) {
      const OpeningCandidate& c = choice.candidates[i];
      const bool near = std::abs(c.score) >= top - params.opening_tie_margin;
      // (A cavity of its own, not just above the noise floor of a flat plate.)
      const bool same_air = std::abs(c.score) >= 2.0 * params.opening_min_score &&
                            std::abs(c.air_volume) >= kSameAirShare * top_air;
      if (!near && !same_air) continue;
      bool same_mouth = false;
      for (size_t j : tied) {
        same_mouth |= LineAngleDeg(c.axis, choice.candidates[j].axis) < kSameMouthDeg;
      }
      if (!same_mouth) tied.push_back(i);
    }
    if (tied.size() > 1) {
      std::vector<Vec3> tied_axes;
      for (size_t k : tied) tied_axes.push_back(choice.candidates[k].axis);
      std::vector<double> fp;
      Footprints(model, tied_axes, &fp);
      size_t widest = 0;
      for (size_t k = 1; k < tied.size(); ++k) {
        if (fp[k] > fp[widest]) widest = k;
      }
      double second = 0;
      for (size_t k = 0; k < tied.size(); ++k) {
        if (k != widest) second = std::max(second, fp[k]);
      }
      constexpr double kClearFootprint = 1.5;  // a bottom against wall edges: several times
      if (second > 0 && fp[widest] >= kClearFootprint * second) {
        footprint_ratio = fp[widest] / second;
        const size_t w = tied[widest];
        std::rotate(choice.candidates.begin(), choice.candidates.begin() + w,
                    choice.candidates.begin() + w + 1);
      }
    }
  }
  // The walls' draw direction (see kSameDrawDeg; paper 4.1, 4.3.1): when the best
  // candidate is not the direction its walls are drafted about (that direction leans
  // from it by at least the merge angle), but that direction lies within kSameDrawDeg of
  // it, looks into the cavity nearly as deep and makes the walls clearly squarer, it is
  // the opening (a wedge housing's sloped bottom outscores its draw direction by up to
  // a tenth). Candidates within kSameDrawDeg of the chosen one then look through the
  // same mouth and are no rivals for the confidence.
  bool walls_draw = false;
  if (std::abs(choice.candidates[0].score) >= params.opening_min_score) {
    const OpeningCandidate& top_candidate = choice.candidates[0];
    const Vec3 top_direction = top_candidate.score >= 0 ? top_candidate.axis : -top_candidate.axis;
    WallScatter walls;
    const Vec3 estimate = WallsDrawAxis(model.mesh(), top_direction, &walls);
    const double lean = LineAngleDeg(estimate, top_direction);
    if (walls.area > 0 && lean >= params.opening_merge_angle_deg && lean < kSameDrawDeg) {
      const Vec3 draw = ExactDrawAxis(model, estimate, params.opening_merge_angle_deg);
      const bool squarer =
          walls.MeanSquaredSine(draw) <= kDrawFitShare * walls.MeanSquaredSine(top_direction);
      // The walls' direction as a candidate: an earlier one on its line, else scored now
      // (and listed only if it is taken, so the others' order stays).
      size_t index = choice.candidates.size();
      for (size_t i = 0; i < choice.candidates.size(); ++i) {
        if (LineAngleDeg(choice.candidates[i].axis, draw) < 1e-9) index = i;
      }
      // An earlier candidate left with its first-pass estimate (two passes, see
      // ScoreCandidates) is scored in full before it is compared. A new one is first
      // estimated on the first pass's lines: one that cannot come within kDrawScoreShare
      // (less opening_rescore_margin, the first pass's error bound) is not scored in full
      // (issue 5: a domed part's walls lean off its opening; a full score costs ~7 % of
      // a 1000-face recognition).
      OpeningCandidate drawn{draw, "draw"};
      const bool listed = index < choice.candidates.size();
      bool reachable = squarer;
      std::vector<OpeningCandidate> one{drawn};
      const std::vector<CandidateFrame> drawn_frame =
          squarer ? CandidateFrames(model, surface, one, params.opening_merge_angle_deg)
                  : std::vector<CandidateFrame>{};
      if (squarer && !listed && params.opening_coarse_stride > 1) {
        const double coarse = CoarseScore(model, rays, params, drawn_frame[0]);
        const double signed_coarse = draw.Dot(top_direction) >= 0 ? coarse : -coarse;
        reachable = signed_coarse >= kDrawScoreShare * std::abs(top_candidate.score) -
                                         params.opening_rescore_margin;
      }
      if (reachable && (!listed || choice.candidates[index].coarse)) {
        ScoreCandidates(model, rays, params, drawn_frame, &one);
        if (listed) {
          const char* source = choice.candidates[index].source;
          choice.candidates[index] = one[0];
          choice.candidates[index].source = source;
        } else {
          drawn = one[0];
        }
      }
      const OpeningCandidate& c =
          index < choice.candidates.size() ? choice.candidates[index] : drawn;
      // Its cavity on the same side as the top candidate's.
      const double signed_score = c.axis.Dot(top_direction) >= 0 ? c.score : -c.score;
      const bool as_deep =
          reachable && signed_score >= kDrawScoreShare * std::abs(top_candidate.score);
      if (squarer && as_deep) {
        walls_draw = true;
        if (index < choice.candidates.size()) {
          std::rotate(choice.candidates.begin(), choice.candidates.begin() + index,
                      choice.candidates.begin() + index + 1);
        } else {
          choice.candidates.insert(choice.candidates.begin(), drawn);
        }
      }
    }
  }
  const OpeningCandidate& best = choice.candidates[0];
  const double best_score = std::abs(best.score);
  const double runner_up = choice.candidates.size() > 1 ? std::abs(choice.candidates[1].score) : 0;

  if (best_score < params.opening_min_score) {
    choice.reason = absl::StrFormat(
        "no cavity along any candidate axis (best %s score %.3f < %.3f): kept the default +Z",
        Format(best.axis), best_score, params.opening_min_score);
    choice.warnings.push_back(absl::StrCat(
        "opening direction: the part shows no cavity (a flat plate?); kept the default. "
        "Pass opening_direction with auto_opening_direction off if it is wrong (",
        choice.reason, ")"));
    return choice;
  }
  const Vec3 best_direction = best.score >= 0 ? best.axis : -best.axis;
  // 4.1 reads the part in the caller's frame when that frame already does: the default
  // keeps ties, so parts modelled with the opening along +Z are never turned.
  const bool default_is_best = LineAngleDeg(best.axis, Vec3{0, 0, 1}) < 1e-9;
  if (default_score >= params.opening_min_score &&
      default_score >= best_score - params.opening_tie_margin &&
      (footprint_ratio == 0 || default_is_best)) {
    choice.direction = {0, 0, 1};
    choice.x_axis = {1, 0, 0};
    choice.score = default_score;
  } else {
    choice.direction = best_direction;
    choice.score = best_score;
    bool on_axis = false;
    for (const Vec3& axis : {Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 1}}) {
      on_axis = on_axis || LineAngleDeg(axis, best_direction) < 1e-9;
    }
    // On an axis: the smallest turn keeps the other axes on axes (the part's walls stay
    // square to ±X, ±Y). Off the axes: take the horizontal axes from the part.
    choice.x_axis = on_axis ? Transformed(RotationToPlusZ(best_direction).Inverted(), {1, 0, 0})
                            : HorizontalAxis(model, surface, best_direction,
                                             params.opening_merge_angle_deg);
  }
  choice.chosen = true;
  // Confidence: the margin over the best other axis, and how deep the cavity is (a
  // score of 0.2, a cavity a fifth of the part's depth over its footprint, is clear).
  double other = LineAngleDeg(choice.direction, best.axis) < 1e-9 ? runner_up : best_score;
  if (walls_draw) {
    // The rivals here are not the best two the two-pass scoring completed: the ones
    // still at their first-pass estimate are scored in full (rare: sloped parts only).
    Params full = params;
    full.opening_coarse_stride = 1;
    other = 0;
    for (OpeningCandidate& c : choice.candidates) {
      if (LineAngleDeg(c.axis, choice.direction) < kSameDrawDeg) continue;
      if (c.coarse) {
        std::vector<OpeningCandidate> one{c};
        ScoreCandidates(model, rays, full,
                        CandidateFrames(model, surface, one, params.opening_merge_angle_deg), &one);
        one[0].coarse_score = c.score;
        c = one[0];
      }
      other = std::max(other, std::abs(c.score));
    }
  }
  const double margin = choice.score > 0 ? std::clamp((choice.score - other) / choice.score, 0.0, 1.0) : 0.0;
  constexpr double kClearScore = 0.2;
  // When the footprint broke a tie, its clarity stands for the margin.
  const double footprint_margin = footprint_ratio > 0 ? 1.0 - 1.0 / footprint_ratio : 0.0;
  choice.confidence = std::max(margin, footprint_margin) * std::min(1.0, choice.score / kClearScore);
  choice.reason = absl::StrFormat("cavity opens towards %s: score %.3f, next axis %.3f, confidence %.2f",
                                  Format(choice.direction), choice.score, other, choice.confidence);
  if (walls_draw) {
    absl::StrAppend(&choice.reason, " (the walls' draw direction)");
  }
  if (footprint_ratio > 0) {
    absl::StrAppend(&choice.reason,
                    absl::StrFormat(" (near tie settled by the footprint, %.1fx the other's)",
                                    footprint_ratio));
  }
  if (choice.confidence < params.opening_min_confidence) {
    choice.warnings.push_back(absl::StrCat(
        "opening direction chosen with low confidence (", choice.reason,
        "); pass opening_direction with auto_opening_direction off if it is wrong"));
  }
  return choice;
}

absl::StatusOr<OrientedModel> BuildOrientedModel(const TopoDS_Shape& shape,
                                                 const Params& params) {
  OrientedModel out;
  const gp_Trsf to_default = RotationToPlusZ(params.opening_direction);
  const bool turned = to_default.Form() != gp_Identity;
  // Moved() keeps the same TShapes, so the face index contract is unchanged.
  const TopoDS_Shape base = turned ? shape.Moved(TopLoc_Location(to_default)) : shape;
  auto model_or = Model::Build(base, params);
  if (!model_or.ok()) return model_or.status();
  out.model = std::move(*model_or);
  out.build = {out.model->topology_ms, out.model->edges_ms, out.model->mesh_ms,
               out.model->face_geometry_ms};
  auto t0 = std::chrono::steady_clock::now();
  auto rays_or = RayCaster::Build(*out.model);
  if (!rays_or.ok()) return rays_or.status();
  out.rays = std::move(*rays_or);
  out.bvh_ms = MsSince(t0);
  out.opening_direction = params.opening_direction.Normalized();
  if (!params.auto_opening_direction) return out;

  t0 = std::chrono::steady_clock::now();
  out.choice = ChooseOpeningDirection(*out.model, *out.rays, params);
  out.choice_ms = MsSince(t0);
  out.automatic = out.choice.chosen;
  out.warnings = out.choice.warnings;
  const gp_Trsf to_choice = RotationOf(out.choice);
  if (to_choice.Form() == gp_Identity) return out;

  // The chosen direction is not the default: the model is turned as built (the same
  // topology, edge and face data rotated rigidly, Model::Rotated), and the BVH rebuilt.
  t0 = std::chrono::steady_clock::now();
  out.opening_direction = Transformed(to_default.Inverted(), out.choice.direction).Normalized();
  out.model = out.model->Rotated(to_choice);
  const double first_bvh_ms = out.bvh_ms;
  const auto t_bvh = std::chrono::steady_clock::now();
  rays_or = RayCaster::Build(*out.model);
  if (!rays_or.ok()) return rays_or.status();
  out.rays = std::move(*rays_or);
  out.bvh_ms = MsSince(t_bvh);
  out.rebuild_ms = MsSince(t0) - out.bvh_ms + first_bvh_ms;
  return out;
}

}  // namespace shellseg
