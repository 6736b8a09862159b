#include "core/separation.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <set>

#include "absl/strings/str_cat.h"

namespace shellseg {
namespace {

bool IsTwoFaceEdge(const EdgeInfo& e) { return e.face0 >= 0 && e.face1 >= 0 && !e.is_seam; }

// 4.1.1, for one sample of face f: candidate outer test (1)-(2).
bool SampleIsCandidateOuter(const StageContext& ctx, int f, size_t s) {
  const FaceSample& fs = ctx.face(f).samples[s];
  return fs.theta_deg > ctx.params.facing_down_angle_deg &&
         !ctx.rays.SampleHit(f, RayDir::kNormal, s).hit();
}

// Weighted vote over f's samples of a per-sample predicate.
template <typename Pred>
double SampleVote(const StageContext& ctx, int f, Pred pred) {
  const std::vector<FaceSample>& samples = ctx.face(f).samples;
  double yes = 0, total = 0;
  for (size_t s = 0; s < samples.size(); ++s) {
    total += samples[s].weight;
    if (pred(s)) yes += samples[s].weight;
  }
  return total > 0 ? yes / total : 0.0;
}

// A ray from sample s of face f along `dir` (an axis, or kNormal: the sample's normal)
// that escapes may still see out only through a gap in the part's own wall: a slit or
// window in the far wall of a cavity, seen from the cavity's end wall (a bore wall facing
// a slit cut down the tube, the Shapr3D connector housing). Tilted by
// Params::gap_tilt_deg either way in one plane (about the vertical, or about the
// horizontal across `dir`), both rays then meet the part; a face on the outer skin sees
// out past at least one side (a rib's side past its free edge). Memoised by FaceRays:
// every face with this one behind it asks again (4.1.1, IsOuterSkinByVisibility).
bool SeesOutOnlyThroughAGap(const StageContext& ctx, int f, size_t s, RayDir dir) {
  return ctx.rays.TiltedPairsHit(f, dir, s, ctx.params.gap_tilt_deg * M_PI / 180.0);
}

// Whether the face right behind sample s of f, across the shell (the first face along
// -n within a tenth of the part's diagonal), looks out along its own Max(n_b): both
// skins of the wall then see out. An outer wall has the inner skin behind it, which
// looks into the cavity (4.1 definition: inner faces are invisible from outside).
bool SkinBehindSeesOut(const StageContext& ctx, int f, size_t s) {
  const RayHit& back = ctx.rays.SampleHit(f, RayDir::kAntiNormal, s);
  if (!back.hit() || back.face == f || back.distance > 0.1 * ctx.model.Diagonal()) return false;
  const int g = back.face;
  return !ctx.rays.Hits(g, ClosestAxis(ctx.face(g).primary.normal));
}

// 4.1.1 Region I, C2 for sample s of f along its Max(n_b) `axis`: a line that escapes
// counts as meeting the part when the wall behind f sees out as well and f itself sees
// out only through a gap (a cavity's end wall facing a slit in the opposite wall: it is
// invisible from outside but for the slit).
bool C2Hits(const StageContext& ctx, int f, size_t s, RayDir axis) {
  if (ctx.rays.SampleHit(f, axis, s).hit()) return true;
  return SkinBehindSeesOut(ctx, f, s) && SeesOutOnlyThroughAGap(ctx, f, s, axis);
}

}  // namespace

bool IsOuterSkinByVisibility(const StageContext& ctx, int f) {
  // A face whose view towards Max(n_b) is open to the outside, with a thin shell
  // behind it whose other side looks into a cavity, is the outer skin even when no
  // candidate outer face touches it (an outer wall cut off from the bottom by an outer
  // rib, Fig. 3a). Tall inner protrusions that see over the rim fail the second test
  // (their far side sees out as well), inner walls seeing out through a window fail
  // the first (most samples hit the opposite wall) or the second.
  if (ctx.IsFillet(f)) return false;
  const FaceInfo& fi = ctx.face(f);
  // Only shell-sized faces: short risers and ridge sides on the rim are transition
  // features (4.2), settled by the transition stage.
  const double part_height = ctx.model.box().Size().z;
  if (fi.box.Size().z < std::min(ctx.params.ridge_max_width_mm, 0.2 * part_height)) {
    return false;
  }
  // The samples that look sideways (not along ±Z, not facing down past the draft), and
  // after each of them the weight of those still to come: once even all of it could
  // not bring the open share to 0.7 (by more than rounding), the rest are not cast.
  const size_t n = fi.samples.size();
  std::vector<char> sideways(n, 0);
  std::vector<double> sideways_after(n + 1, 0.0);
  double total = 0;
  bool non_negative = true;
  for (size_t s = 0; s < n; ++s) {
    const FaceSample& fs = fi.samples[s];
    total += fs.weight;
    non_negative = non_negative && fs.weight >= 0;
    const RayDir axis = ClosestAxis(fs.normal);
    sideways[s] = fs.theta_deg <= 90.0 + ctx.params.draft_angle_deg &&
                  axis != RayDir::kPosZ && axis != RayDir::kNegZ;
  }
  for (size_t s = n; s-- > 0;) {
    sideways_after[s] = sideways_after[s + 1] + (sideways[s] ? fi.samples[s].weight : 0.0);
  }
  if (total <= 0) return false;
  constexpr double kUndecided = 1e-9;
  double open = 0;
  for (size_t s = 0; s < n; ++s) {
    if (!sideways[s]) continue;
    const FaceSample& fs = fi.samples[s];
    if (!ctx.rays.SampleHit(f, ClosestAxis(fs.normal), s).hit()) {
      open += fs.weight;
    } else if (non_negative && (open + sideways_after[s + 1]) / total < 0.7 - kUndecided) {
      return false;
    }
  }
  if (open / total < 0.7) return false;
  double d = 0;
  const int behind = ctx.rays.ClosestFace(f, RayDir::kAntiNormal, &d);
  if (behind < 0 || behind == f || d > 0.1 * ctx.model.Diagonal()) return false;
  const int across = ctx.rays.ClosestFace(behind, RayDir::kNormal);
  if (across >= 0) return across != f;
  // The far side sees out, but only through a gap in the wall opposite it (a slit down
  // a tube seen from the bore's end wall): it still looks into a cavity.
  return SampleVote(ctx, behind, [&](size_t s) {
           return ctx.rays.SampleHit(behind, RayDir::kNormal, s).hit() ||
                  SeesOutOnlyThroughAGap(ctx, behind, s, RayDir::kNormal);
         }) > 0.5;
}

std::vector<Candidate> ClassifyCandidates(const StageContext& ctx, std::vector<bool>* marked) {
  const int n = ctx.FaceCount();
  const Params& p = ctx.params;
  std::vector<Candidate> cand(n, Candidate::kInner);
  marked->assign(n, false);
  // 4.1.1 (1)-(3): candidate outer faces face down and see nothing below them.
  for (int f = 0; f < n; ++f) {
    if (ctx.IsThroughHole(f)) {
      cand[f] = Candidate::kThroughHole;
    } else if (SampleVote(ctx, f, [&](size_t s) { return SampleIsCandidateOuter(ctx, f, s); }) >
               0.5) {
      cand[f] = Candidate::kOuter;
    } else if (ctx.Theta(f) > p.facing_down_angle_deg &&
               SampleVote(ctx, f, [&](size_t s) {
                 return !ctx.rays.SampleHit(f, RayDir::kNormal, s).hit();
               }) > 0.5) {
      // (1) is the paper's θ_f, the normal at the face's centroid: a domed or spherical
      // bottom faces down there though most of its samples lean further than 10° (a
      // round-bottomed bowl has no other face that faces down). (2) stays a vote.
      cand[f] = Candidate::kOuter;
    }
  }
  // The same for a round bottom an exporter split into pieces (a hemisphere in two
  // halves at its seam, each facing 45° off down at its own centroid): θ_f of the whole,
  // the area-weighted mean normal of the facing-down curved pieces joined by tangent
  // edges (no blends: a fillet is no piece of a bottom), and (2) voted over all their
  // samples. The mean must be a bottom's, not what is left of a loop of drafted walls
  // whose sideways parts cancel: at least kBottomMeanCosine of the pieces' area
  // (a hemisphere's mean is 1/2, a loop of walls drafted 10° gives 0.17).
  constexpr double kBottomMeanCosine = 0.35;
  auto down_piece = [&](int f) {
    return cand[f] == Candidate::kInner && !ctx.IsFillet(f) &&
           ctx.face(f).surface != SurfaceKind::kPlane && ctx.Theta(f) > 90.0 + p.draft_angle_deg;
  };
  auto tangent = [&](int e) { return ctx.model.edge(e).convexity == EdgeConvexity::kSmooth; };
  for (const std::vector<int>& patch : ConnectedGroups(ctx.model, down_piece, tangent)) {
    if (patch.size() < 2) continue;
    // Next to a face that faces down by itself, the pieces are the blends or walls of
    // that bottom (a box's large bottom blends and drafted corners), not the bottom.
    bool beside_a_bottom = false;
    for (int f : patch) {
      for (int g : ctx.face(f).adjacent) beside_a_bottom |= cand[g] == Candidate::kOuter;
    }
    if (beside_a_bottom) continue;
    Vec3 mean{0, 0, 0};
    double escaping = 0, total = 0;
    for (int f : patch) {
      const std::vector<FaceSample>& samples = ctx.face(f).samples;
      for (size_t i = 0; i < samples.size(); ++i) {
        const double w = samples[i].weight * ctx.face(f).area;
        mean = mean + samples[i].normal * w;
        total += w;
        if (!ctx.rays.SampleHit(f, RayDir::kNormal, i).hit()) escaping += w;
      }
    }
    if (total <= 0 || mean.Norm() < kBottomMeanCosine * total) continue;
    const double theta = std::acos(std::clamp(mean.z / mean.Norm(), -1.0, 1.0)) * 180.0 / M_PI;
    if (theta > p.facing_down_angle_deg && escaping / total > 0.5) {
      for (int f : patch) cand[f] = Candidate::kOuter;
    }
  }
  // Region II first (C5 needs no neighbours), then Region I, which asks whether the
  // face touches the outer shell. The paper asks for a candidate outer neighbour; a
  // real outer wall often reaches the bottom only through a large blend (radius above
  // r_max, so no fillet) that is itself a candidate wall, so touching a candidate wall
  // through a non-concave edge counts too, evaluated to a fixed point. Fillets do not
  // pass it on (the rim's outer fillet must stay on the inner side, 4.1.3 (3)).
  std::vector<double> wall_share(n, 0.0), marked_share(n, 0.0);
  // Short near-vertical faces (rim risers, ridge sides drafted more than ε) split the
  // regions at θ_t rather than ε, so a drafted ridge side is judged like the rim it
  // belongs to, not like a face below the part.
  const double part_height = ctx.model.box().Size().z;
  auto region_limit = [&](int f) {
    bool short_face = ctx.face(f).box.Size().z <
                      std::min(p.ridge_max_width_mm, 0.2 * part_height);
    // ...unless a candidate outer face hangs right under it: then it is the side of a
    // lip or outer rib (its underside is seen from below), not of a rim feature.
    for (size_t i = 0; i < ctx.across_fillets[f].size() && short_face; ++i) {
      short_face = cand[ctx.across_fillets[f][i]] != Candidate::kOuter;
    }
    return 90.0 + (short_face ? std::max(p.draft_angle_deg, p.inclined_angle_deg)
                              : p.draft_angle_deg);
  };
  const std::vector<std::vector<int>>& same_surface = ctx.same_surface;
  auto decide = [&](int f, bool region_one) {
    // Each scan below stops at its first yes (the answer is an or of them all).
    bool touches_outer = false;
    for (int g : ctx.across_fillets[f]) {
      if (cand[g] == Candidate::kOuter) {
        touches_outer = true;
        break;
      }
    }
    // A piece of a candidate wall's own surface, cut off from it by an outer rib
    // (Fig. 3a) or a slot, is that wall: it touches the outer shell through it.
    if (!ctx.IsFillet(f)) {
      for (size_t i = 0; i < same_surface[f].size() && !touches_outer; ++i) {
        touches_outer = cand[same_surface[f][i]] == Candidate::kWall;
      }
    } else if (!touches_outer) {
      // A blend between candidate walls only (a rounded vertical corner of the outer
      // skin) is wall itself (4.4.5 (5) priority: it joins nothing else).
      const std::vector<int>& joins = ctx.fillets.Of(f).joins;
      bool all_walls = joins.size() >= 2;
      for (int g : joins) all_walls = all_walls && cand[g] == Candidate::kWall;
      touches_outer |= all_walls;
    }
    // Short faces (rim risers, ridge sides) do not inherit it: the transition stage
    // reads them (4.2).
    const double part_height = ctx.model.box().Size().z;
    const bool shell_sized = ctx.face(f).box.Size().z >=
                             std::min(ctx.params.ridge_max_width_mm, 0.2 * part_height);
    if (!touches_outer && !ctx.IsFillet(f) && shell_sized) {
      const RayDir f_axis = ClosestAxis(ctx.face(f).primary.normal);
      const bool sideways = f_axis != RayDir::kPosZ && f_axis != RayDir::kNegZ;
      for (int g : ctx.face(f).adjacent) {
        if (touches_outer) break;
        if (AnyEdgeBetween(ctx.model, f, g, EdgeConvexity::kConcave)) continue;
        if (cand[g] == Candidate::kWall) touches_outer = true;
        // Round a convex corner of the outline (a blend between two sideways-facing
        // skin faces, no concave join, of about one height), the outer skin runs on: the
        // end of a tube wall beside a slit, rounded onto the tube's side, is outer skin
        // as the side is. A rim step's riser, rounded onto the outer wall below the rim,
        // is a fraction of its height (a transition feature, 4.2).
        if (sideways && ctx.IsFillet(g) && ctx.fillets.Of(g).convex) {
          for (int j : ctx.fillets.Of(g).joins) {
            if (j == f || cand[j] != Candidate::kWall || ctx.IsFillet(j)) continue;
            if (ctx.face(f).box.Size().z < 0.5 * ctx.face(j).box.Size().z) continue;
            const RayDir j_axis = ClosestAxis(ctx.face(j).primary.normal);
            if (j_axis != RayDir::kPosZ && j_axis != RayDir::kNegZ &&
                !AnyEdgeBetween(ctx.model, g, j, EdgeConvexity::kConcave)) {
              touches_outer = true;
            }
          }
        }
      }
      if (!touches_outer && region_one) touches_outer = IsOuterSkinByVisibility(ctx, f);
    }
    // Each sample decides with its own normal (a long curved face may cross regions,
    // Fig. 18a); the face takes the weighted majority.
    double wall = 0, marked_vote = 0, total = 0;
    // Drafted, not vertical: half a degree is no rounding error of a vertical face.
    const bool leans_down = ctx.Theta(f) >= 90.5 && ctx.Theta(f) <= 90.0 + p.draft_angle_deg;
    const std::vector<FaceSample>& samples = ctx.face(f).samples;
    const double limit = region_limit(f);  // the same for every sample (cand is fixed here)
    for (size_t s = 0; s < samples.size(); ++s) {
      const FaceSample& fs = samples[s];
      total += fs.weight;
      const bool sample_region_one = fs.theta_deg <= limit;
      if (sample_region_one != region_one) continue;
      if (sample_region_one) {
        // Region I: C2 is the ray towards Max(n_b).
        if (!touches_outer) continue;  // (1) candidate inner
        const RayDir axis = ClosestAxis(fs.normal);
        const bool c2 = C2Hits(ctx, f, s, axis);
        // A face that leans down within the draft allowance (90° < θ_f <= 90° + ε) and
        // sees nothing below it is on the outer skin even where C2 meets a face across
        // a gap (the walls of a notch cut into the outline, drafted at most ε, see each
        // other): Region II's -Z ray of C5 settles it, as for a draft above ε.
        const bool open_below = leans_down && fs.theta_deg > 90.0 &&
                                !ctx.rays.SampleHit(f, RayDir::kNegZ, s).hit();
        if (axis != RayDir::kPosZ && (!c2 || open_below)) {
          wall += fs.weight;  // (2)
        } else {
          marked_vote += fs.weight;  // (3) inner, marked
        }
      } else {
        // Region II: C5 counts hits along ±X, ±Y and -Z; 5 means enclosed (inner), so
        // the first ray that escapes settles it (the rest are not cast).
        bool enclosed = true;
        for (RayDir d : {RayDir::kPosX, RayDir::kNegX, RayDir::kPosY, RayDir::kNegY,
                         RayDir::kNegZ}) {
          if (!ctx.rays.SampleHit(f, d, s).hit()) {
            enclosed = false;
            break;
          }
        }
        if (!enclosed) wall += fs.weight;  // C5 < 5
      }
    }
    wall_share[f] = total > 0 ? wall / total : 0;
    marked_share[f] = total > 0 ? marked_vote / total : 0;
  };
  std::vector<bool> settled(n, false);
  for (bool region_one : {false, true}) {
    bool changed = true;
    while (changed) {
      changed = false;
      for (int f = 0; f < n; ++f) {
        if (cand[f] == Candidate::kOuter || cand[f] == Candidate::kThroughHole) continue;
        const bool face_region_one = ctx.Theta(f) <= region_limit(f);
        // The Region I pass revisits every face still open: a face with samples on
        // both sides of 90°+ε (a freeform wall drafted near ε, Fig. 18a) gets its
        // Region I samples counted once its neighbours have settled.
        if ((!region_one && face_region_one) || settled[f]) continue;
        // Mixed-region faces: both passes add their samples' votes.
        wall_share[f] = marked_share[f] = 0;
        decide(f, true);
        const double w1 = wall_share[f], m1 = marked_share[f];
        decide(f, false);
        wall_share[f] += w1;
        marked_share[f] += m1;
        const bool wall = wall_share[f] > 0.5;
        if (wall) {
          cand[f] = Candidate::kWall;
          settled[f] = true;
          changed = true;
        } else {
          cand[f] = Candidate::kInner;
          (*marked)[f] = marked_share[f] > 0 && marked_share[f] >= wall_share[f];
        }
      }
      if (!region_one) break;  // Region II needs no fixed point
    }
  }
  return cand;
}

namespace {

// 4.1.2: modify candidate inner and wall groups.
void ModifyCandidates(const StageContext& ctx, std::vector<Candidate>* cand) {
  const Model& m = ctx.model;
  auto any_edge = [](int) { return true; };
  // (1)-(2) A group of candidate inner faces that does not look at itself (fewer than
  // 4 rays along n_f meet the group) is no cavity: its faces become candidate walls.
  // Counted per sample ray; with samples_per_face = 1 it is the paper's face count.
  auto inner_groups =
      ConnectedGroups(m, [&](int f) { return (*cand)[f] == Candidate::kInner; }, any_edge);
  std::vector<int> group_of(m.FaceCount(), -1);
  for (size_t g = 0; g < inner_groups.size(); ++g) {
    for (int f : inner_groups[g]) group_of[f] = static_cast<int>(g);
  }
  // Counting stops at 4: only m_ci < 4 is asked, so the rest need not be cast.
  constexpr int kSelfViewRays = 4;
  for (size_t g = 0; g < inner_groups.size(); ++g) {
    int m_ci = 0;
    for (size_t k = 0; k < inner_groups[g].size() && m_ci < kSelfViewRays; ++k) {
      const int f = inner_groups[g][k];
      const size_t samples = ctx.face(f).samples.size();
      for (size_t s = 0; s < samples && m_ci < kSelfViewRays; ++s) {
        const RayHit& h = ctx.rays.SampleHit(f, RayDir::kNormal, s);
        m_ci += (h.hit() && group_of[h.face] == static_cast<int>(g)) ? 1 : 0;
      }
    }
    // A concave face that slopes up towards the opening (a bowl's or dish's spherical
    // inside) looks along its normal past the centre of curvature and out of the
    // opening; sideways, along its normal's horizontal part, it meets its own far side.
    // Counted only for samples that slope between θ_t and 90° - θ_t (a vertical face's
    // normal ray is already horizontal, a floor's horizontal part is noise).
    const double slope_lo = ctx.params.inclined_angle_deg;
    const double slope_hi = 90.0 - ctx.params.inclined_angle_deg;
    for (size_t k = 0; k < inner_groups[g].size() && m_ci < kSelfViewRays; ++k) {
      const int f = inner_groups[g][k];
      const std::vector<FaceSample>& samples = ctx.face(f).samples;
      for (size_t s = 0; s < samples.size() && m_ci < kSelfViewRays; ++s) {
        const FaceSample& fs = samples[s];
        if (fs.theta_deg < slope_lo || fs.theta_deg > slope_hi) continue;
        const Vec3 sideways = Vec3{fs.normal.x, fs.normal.y, 0}.Normalized();
        const RayHit h = ctx.rays.Cast(fs.point, sideways, f);
        m_ci += (h.hit() && group_of[h.face] == static_cast<int>(g)) ? 1 : 0;
      }
    }
    if (m_ci < kSelfViewRays) {
      for (int f : inner_groups[g]) (*cand)[f] = Candidate::kWall;
    }
  }
  // (3)-(4) A group of candidate walls touching no candidate outer face is inner.
  // Groups holding pieces of one surface (a wall split by an outer rib) share the
  // verdict: the piece cut off from the bottom is still the outer skin.
  auto wall_groups =
      ConnectedGroups(m, [&](int f) { return (*cand)[f] == Candidate::kWall; }, any_edge);
  std::vector<int> wall_group_of(m.FaceCount(), -1);
  for (size_t g = 0; g < wall_groups.size(); ++g) {
    for (int f : wall_groups[g]) wall_group_of[f] = static_cast<int>(g);
  }
  std::vector<bool> touches_outer(wall_groups.size(), false);
  for (size_t g = 0; g < wall_groups.size(); ++g) {
    for (int f : wall_groups[g]) {
      for (int a : ctx.across_fillets[f]) touches_outer[g] = touches_outer[g] || (*cand)[a] == Candidate::kOuter;
      touches_outer[g] = touches_outer[g] || IsOuterSkinByVisibility(ctx, f);
    }
  }
  const std::vector<std::vector<int>>& same_surface = ctx.same_surface;
  for (bool changed = true; changed;) {
    changed = false;
    for (size_t g = 0; g < wall_groups.size(); ++g) {
      if (touches_outer[g]) continue;
      for (int f : wall_groups[g]) {
        if (ctx.IsFillet(f)) continue;
        for (int o : same_surface[f]) {
          const int og = wall_group_of[o];
          if (og >= 0 && touches_outer[og] && !ctx.IsFillet(o)) touches_outer[g] = true;
        }
      }
      changed = changed || touches_outer[g];
    }
  }
  for (size_t g = 0; g < wall_groups.size(); ++g) {
    if (!touches_outer[g]) {
      for (int f : wall_groups[g]) (*cand)[f] = Candidate::kInner;
    }
  }
}

// 4.1.3: candidate transition edges. `relaxed` is the m_te = 0 retry (4.1.5 (a)):
// condition (1) then drops the "marked" requirement.
std::vector<bool> CandidateTransitionEdges(const StageContext& ctx,
                                           const std::vector<Candidate>& cand,
                                           const std::vector<bool>& marked, bool relaxed) {
  const Model& m = ctx.model;
  std::vector<bool> te(m.EdgeCount(), false);
  for (int f = 0; f < m.FaceCount(); ++f) {
    if (cand[f] != Candidate::kInner) continue;
    for (int e : m.face(f).edges) {
      const EdgeInfo& ei = m.edge(e);
      if (!IsTwoFaceEdge(ei)) continue;
      const int g = ei.Other(f);
      const bool convex = ei.convexity == EdgeConvexity::kConvex;
      if (cand[g] == Candidate::kOuter && convex && (marked[f] || relaxed)) {
        te[e] = true;  // (1) / (1')
      } else if (cand[g] == Candidate::kOuter && ei.convexity == EdgeConvexity::kSmooth &&
                 (ctx.IsFillet(f) || ctx.IsFillet(g))) {
        // (3) for a candidate outer face: a blend running tangentially into a face
        // seen from below (the top of a window through a drafted wall, whose outer part
        // overhangs the skin below) is where inner meets outer, as a blend into a
        // candidate wall is; (1) asks for a convex edge and never sees a tangent one.
        te[e] = true;
      } else if (cand[g] == Candidate::kWall) {
        if (convex) {
          te[e] = true;  // (2)
        } else if (ctx.IsFillet(f) || ctx.IsFillet(g) ||
                   ei.convexity == EdgeConvexity::kSmooth) {
          // (3) fillets, and tangent joins without one: a blend too large for a
          // fillet (r > r_max), or a face running on into the wall tangentially.
          te[e] = true;
        } else if (ei.convexity == EdgeConvexity::kConcave) {
          // (4) Flood the candidate walls behind g up to convex edges; the boundary
          // of that region is where inner meets outer.
          std::vector<int> stack = {g};
          std::set<int> region = {g};
          while (!stack.empty()) {
            const int w = stack.back();
            stack.pop_back();
            for (int we : m.face(w).edges) {
              const EdgeInfo& wi = m.edge(we);
              if (!IsTwoFaceEdge(wi)) continue;
              const int o = wi.Other(w);
              if (cand[o] == Candidate::kWall && wi.convexity != EdgeConvexity::kConvex &&
                  !region.count(o)) {
                region.insert(o);
                stack.push_back(o);
              }
            }
          }
          for (int w : region) {
            for (int we : m.face(w).edges) {
              const EdgeInfo& wi = m.edge(we);
              if (IsTwoFaceEdge(wi) && !region.count(wi.Other(w))) te[we] = true;
            }
          }
        }
      }
    }
  }
  return te;
}

// 4.1.4: groups bounded by candidate transition edges and through holes; a group is
// inner when one of its faces faces up (θ_f <= ε) and sees nothing above it. Real
// parts add a case the paper's rule misses: up-facing tops of outer protrusions (a
// pad on the outer wall) satisfy it too, so a group is inner only if such faces
// outweigh (by area) the candidate outer faces in it: faces seen from below are
// outer by definition (4.1.1), and the cavity side has none.
std::vector<Side> SplitInnerOuter(const StageContext& ctx, const std::vector<bool>& te,
                                  const std::vector<Candidate>& cand,
                                  std::vector<std::vector<int>>* groups) {
  const Model& m = ctx.model;
  std::vector<Side> side(m.FaceCount(), Side::kOuter);
  for (int f = 0; f < m.FaceCount(); ++f) {
    if (ctx.IsThroughHole(f)) side[f] = Side::kThroughHole;
  }
  *groups = ConnectedGroups(
      m, [&](int f) { return !ctx.IsThroughHole(f); }, [&](int e) { return !te[e]; });
  // Pockets between outer ribs face up and see the sky too (they are the paper's G_cif,
  // 4.4.3.5); the cavity's floor is also walled in on every side. When some group has
  // such an enclosed floor, only groups with one are inner.
  struct GroupScore {
    bool qualifies = false;
    double enclosed_area = 0;
    double outer_area = 0;
    bool cavity_face = false;  // a candidate inner face 4.1.2 kept: it looks at its group
  };
  std::vector<GroupScore> score(groups->size());
  bool any_enclosed = false;
  double part_outer_area = 0;
  for (size_t gi = 0; gi < groups->size(); ++gi) {
    double open_up_area = 0, outer_area = 0;
    for (int f : (*groups)[gi]) {
      // (a) and (b) are asked of the same face: an up-facing face open to +Z.
      if (ctx.Theta(f) <= ctx.params.draft_angle_deg && !ctx.rays.Hits(f, RayDir::kPosZ)) {
        open_up_area += ctx.face(f).area;
        bool walled = true;
        for (RayDir d : {RayDir::kPosX, RayDir::kNegX, RayDir::kPosY, RayDir::kNegY}) {
          walled = walled && ctx.rays.Hits(f, d);
        }
        if (walled) score[gi].enclosed_area += ctx.face(f).area;
      }
      if (cand[f] == Candidate::kOuter) outer_area += ctx.face(f).area;
      score[gi].cavity_face = score[gi].cavity_face || cand[f] == Candidate::kInner;
    }
    score[gi].qualifies = open_up_area > 0 && open_up_area > outer_area;
    score[gi].outer_area = outer_area;
    part_outer_area += outer_area;
    any_enclosed = any_enclosed || (score[gi].qualifies && score[gi].enclosed_area > 0);
  }
  // 4.1.4 (2) makes a group inner when it faces up into the open; a group holding every
  // face of the part (no candidate transition edge anywhere) leaves nothing to be its
  // outside: a solid with no cavity. For such a part the up-facing area open to the sky
  // equals the candidate outer area below (one projection), so the test above is a tie
  // that tessellation noise decides: one bolt read inner here and outer there.
  // The same holds for a group with most of the part's candidate outer area in it and no
  // face that looks at its group (4.1.2 (1)-(2) found no cavity there: the plate of a lid
  // or bracket, with only a pocket or a counterbore cut off from it by transition edges):
  // it is the part's outside, seen from below (4.1.1). A tube open at both ends keeps its
  // bore, whose group holds the down-facing ends too.
  const bool one_group = groups->size() == 1;
  for (size_t gi = 0; gi < groups->size(); ++gi) {
    const bool holds_outside =
        !score[gi].cavity_face && score[gi].outer_area > 0.5 * part_outer_area;
    const bool inner = !one_group && !holds_outside && score[gi].qualifies &&
                       (!any_enclosed || score[gi].enclosed_area > 0);
    if (inner) {
      for (int f : (*groups)[gi]) side[f] = Side::kInner;
    }
  }
  return side;
}

std::vector<int> InnerOuterEdges(const Model& m, const std::vector<Side>& side) {
  std::vector<int> out;
  for (int e = 0; e < m.EdgeCount(); ++e) {
    const EdgeInfo& ei = m.edge(e);
    if (!IsTwoFaceEdge(ei)) continue;
    const Side a = side[ei.face0], b = side[ei.face1];
    if ((a == Side::kInner && b == Side::kOuter) || (a == Side::kOuter && b == Side::kInner)) {
      out.push_back(e);
    }
  }
  return out;
}

double LoopLength(const Model& m, const std::vector<int>& loop) {
  double l = 0;
  for (int e : loop) l += m.edge(e).length;
  return l;
}

}  // namespace

std::vector<std::vector<int>> EdgeLoops(const Model& model, const std::vector<int>& edges,
                                        std::vector<bool>* closed) {
  // Union-find over vertices of the given edges.
  std::map<int, int> parent;
  std::function<int(int)> find = [&](int v) {
    int r = v;
    while (parent[r] != r) r = parent[r];
    while (parent[v] != r) {
      const int next = parent[v];
      parent[v] = r;
      v = next;
    }
    return r;
  };
  auto key = [&](int e, int end) {
    const EdgeInfo& ei = model.edge(e);
    const int v = end == 0 ? ei.vertex0 : ei.vertex1;
    return v >= 0 ? v : -2 - e;  // an edge without vertices stands alone
  };
  for (int e : edges) {
    for (int end = 0; end < 2; ++end) {
      const int v = key(e, end);
      if (!parent.count(v)) parent[v] = v;
    }
    const int a = find(key(e, 0)), b = find(key(e, 1));
    if (a != b) parent[a] = b;
  }
  std::map<int, std::vector<int>> by_root;
  for (int e : edges) by_root[find(key(e, 0))].push_back(e);
  std::vector<std::vector<int>> loops;
  for (auto& [root, loop] : by_root) loops.push_back(std::move(loop));
  std::sort(loops.begin(), loops.end(), [&](const auto& a, const auto& b) {
    return LoopLength(model, a) > LoopLength(model, b);
  });
  closed->clear();
  for (const auto& loop : loops) {
    // Closed when every vertex is met an even number of times (a closed edge, e.g. a
    // full circle, meets its single vertex twice).
    std::map<int, int> degree;
    for (int e : loop) {
      ++degree[key(e, 0)];
      ++degree[key(e, 1)];
    }
    bool ok = !loop.empty();
    for (const auto& [v, d] : degree) ok &= d % 2 == 0;
    closed->push_back(ok);
  }
  return loops;
}

namespace {

// 4.1.5 extension for a parting line that jumps in height: where the rim steps up along
// the part, the riser joining the two rim levels crosses the wall from the outer skin to
// the inner one, a face that "directly connects to inner and outer wall faces" (paper 3),
// i.e. a transition face. A riser that leans over the lower level (a mould shut-off's
// draft) or stands taller than a rim feature sees out along the wall and joins the outer
// walls' candidate group (4.1.1 (2)), so steps 3-4 run the parting line round it. Such a
// face is put back on the inner side when it: faces up or sideways (Region I), is on the
// parting loop, meets (directly or across a rim fillet) an outer and an inner wall-like
// face whose normals point apart (the wall's two skins, one each side of it) while its
// own normal stands square to theirs (it faces along the wall, across it), and is a
// strip about a wall thick from the outer skin (its area over its edges with the outer
// side within 1.5 t, those edges a third of its boundary at least), and it joins two rim
// levels, the lower along its foot and the higher along its top, both of which run on
// along the top of the outer skin face beside it.
// The lining of a window through the wall has the same cross-section but lies on a loop
// of its own (4.1.5 (c)), not on the parting line; an outer rib's top meets no inner face.
std::vector<int> RimRisersAcrossTheWall(const StageContext& ctx, const SeparationResult& r,
                                        double shell_thickness) {
  const Model& m = ctx.model;
  std::vector<int> out;
  if (r.loops.empty()) return out;
  std::set<int> on_parting_loop;
  for (int e : r.loops[0]) {
    const EdgeInfo& ei = m.edge(e);
    for (int f : {ei.face0, ei.face1}) {
      if (f >= 0 && r.side[f] == Side::kOuter) on_parting_loop.insert(f);
    }
  }
  constexpr double kSkinsApartCos = -0.5;  // skins' normals more than 120° apart
  constexpr double kAcrossCos = 0.5;       // the riser's normal within 30° of square to them
  for (int g : on_parting_loop) {
    if (ctx.IsFillet(g) || r.candidate[g] != Candidate::kWall ||
        ctx.Theta(g) > 90.0 + ctx.params.draft_angle_deg) {
      continue;
    }
    // A riser lies at the rim, between its levels and the two skins: it never reaches
    // the outer bottom (a candidate outer face), as the end face of a wall standing on
    // the bottom does.
    double outer_edge_length = 0, perimeter = 0;
    bool on_bottom = false;
    for (int e : m.face(g).edges) {
      const EdgeInfo& ei = m.edge(e);
      perimeter += ei.length;
      if (!IsTwoFaceEdge(ei)) continue;
      const int o = ei.Other(g);
      if (r.side[o] == Side::kOuter) outer_edge_length += ei.length;
      on_bottom = on_bottom || r.candidate[o] == Candidate::kOuter;
    }
    if (on_bottom) continue;
    if (outer_edge_length <= 0 || outer_edge_length < perimeter / 3 ||
        m.face(g).area / outer_edge_length > 1.5 * shell_thickness) {
      continue;
    }
    // The skins beside it, directly or across the rim fillets that round its edges:
    // wall-like faces (within 45° of vertical) on either side of the parting line.
    std::vector<int> inner, outer;
    for (int o : ctx.across_fillets[g]) {
      if (o == g || ctx.IsFillet(o) || std::abs(ctx.Theta(o) - 90.0) > 45.0) continue;
      (r.side[o] == Side::kInner ? inner : outer).push_back(o);
    }
    // It joins two rim levels: an up-facing inner face (or a fillet onto one) along its
    // foot, the lower level it stands on, and another along its top, the higher level it
    // drops from. An outer wall meets the rim along its top only.
    const Box3& box = m.face(g).box;
    const double reach = 0.25 * box.Size().z;
    std::set<int> foot, top;
    for (int e : m.face(g).edges) {
      const EdgeInfo& ei = m.edge(e);
      if (!IsTwoFaceEdge(ei)) continue;
      const int a = ei.Other(g);
      if (r.side[a] != Side::kInner) continue;
      std::vector<int> levels;
      auto is_level = [&](int j) {
        return j != g && r.side[j] == Side::kInner && !ctx.IsFillet(j) &&
               ctx.Theta(j) <= ctx.params.inclined_angle_deg;
      };
      if (ctx.IsFillet(a)) {
        for (int j : ctx.fillets.Of(a).joins) {
          if (is_level(j)) levels.push_back(j);
        }
      } else if (is_level(a)) {
        levels.push_back(a);
      }
      for (int j : levels) {
        if (ei.midpoint.z <= box.min.z + reach) foot.insert(j);
        if (ei.midpoint.z >= box.max.z - reach) top.insert(j);
      }
    }
    if (foot.empty() || top.empty()) continue;
    // The riser crosses the wall: it faces along the wall (across both skins' normals,
    // which point apart), not out of it like the skins themselves or a ridge's sides;
    // and the rim runs on along the top of that same wall on both sides of the jump: the
    // outer skin face beside it meets both levels too.
    auto meets = [&](int o, const std::set<int>& levels) {
      for (int a : ctx.across_fillets[o]) {
        if (levels.count(a)) return true;
      }
      return false;
    };
    const Vec3& n_g = m.face(g).primary.normal;
    bool crosses = false;
    for (int i : inner) {
      for (int o : outer) {
        const Vec3& n_i = m.face(i).primary.normal;
        const Vec3& n_o = m.face(o).primary.normal;
        crosses = crosses ||
                  (n_i.Dot(n_o) < kSkinsApartCos && std::abs(n_g.Dot(n_i)) < kAcrossCos &&
                   std::abs(n_g.Dot(n_o)) < kAcrossCos && meets(o, foot) && meets(o, top));
      }
    }
    if (crosses) out.push_back(g);
  }
  return out;
}

}  // namespace

// 4.1.4 extension for a base standing out at the foot of the outer skin (a collar plate
// round a tube open at both ends, families_sleeves.h / families_compartments.h): its top
// faces up (and sees the sky unless the drafted wall overhangs it), so 4.1.1 makes it a
// candidate inner face, and 4.1.2 (1) turns it into a candidate wall only while it does
// not look at its own group. A slit cut down through the tube and the plate joins it to
// the bore's group across the slit's sides, and the whole group then passes 4.1.4 as
// inner. Such a face is a ledge on the outside of the outer skin: the outer wall stands
// on it (its concave joins are a quarter of its boundary at least, and 90 % of them, by
// length, are onto shell-sized near-vertical faces the split put on the outer side, or
// onto their root fillets) and its free edges drop convexly onto the outer skin again
// (most of its convex length onto outer faces, or onto convex blends rounding it onto
// them: the plate's rim). A floor meets the inner walls concavely, a rim the outer walls
// convexly only, a ledge of a stepped wall the wall above it (inner), the lower face of a
// stepped free edge a short riser (a transition feature, 4.2); none of them is one.
namespace {

std::vector<int> LedgesOutsideTheOuterSkin(const StageContext& ctx,
                                           const std::vector<Side>& side) {
  const Model& m = ctx.model;
  const double part_height = m.box().Size().z;
  const double shell_sized = std::min(ctx.params.ridge_max_width_mm, 0.2 * part_height);
  // An outer wall of the shell: outer, no fillet, near-vertical, shell-sized (a short
  // riser of a stepped edge is a transition feature, 4.2, and stands on no ledge here).
  auto outer_wall_like = [&](int g) {
    return side[g] == Side::kOuter && !ctx.IsFillet(g) &&
           ctx.Theta(g) > 90.0 - ctx.params.inclined_angle_deg &&
           ctx.face(g).box.Size().z >= shell_sized;
  };
  std::vector<int> out;
  for (int f = 0; f < m.FaceCount(); ++f) {
    if (side[f] != Side::kInner || ctx.IsFillet(f)) continue;
    if (ctx.Theta(f) > ctx.params.draft_angle_deg) continue;
    double concave = 0, concave_on_walls = 0, convex = 0, convex_outer = 0;
    for (int e : m.face(f).edges) {
      const EdgeInfo& ei = m.edge(e);
      if (!IsTwoFaceEdge(ei)) continue;
      const int g = ei.Other(f);
      // A free edge rounded by a convex blend drops onto the skin as a sharp one does:
      // it lands where the blend's other faces are. A concave edge onto a convex blend is
      // no free edge: it is the foot of a rounded corner of the wall standing on f.
      const bool rounded_free_edge = ctx.IsFillet(g) && ctx.fillets.Of(g).convex &&
                                     ei.convexity != EdgeConvexity::kConcave;
      if (ei.convexity == EdgeConvexity::kConvex || rounded_free_edge) {
        convex += ei.length;
        bool lands_outer = side[g] == Side::kOuter;
        if (rounded_free_edge) {
          lands_outer = false;
          for (int j : ctx.fillets.Of(g).joins) {
            lands_outer = lands_outer || (j != f && side[j] == Side::kOuter);
          }
        }
        if (lands_outer) convex_outer += ei.length;
        continue;
      }
      concave += ei.length;
      // The wall itself, or its root fillet (or a corner blend of the wall) onto f.
      bool wall = outer_wall_like(g);
      if (!wall && ctx.IsFillet(g) && side[g] == Side::kOuter) {
        for (int w : ctx.fillets.Of(g).joins) wall = wall || (w != f && outer_wall_like(w));
      }
      if (wall) concave_on_walls += ei.length;
    }
    // The wall stands along a good share of it (its whole inner edge, for a plate round
    // a tube): a face that only touches a wall at one end is no ledge at its foot.
    if (concave < 0.25 * (concave + convex) || convex <= 0) continue;
    if (concave_on_walls >= 0.9 * concave && convex_outer >= 0.5 * convex) out.push_back(f);
  }
  return out;
}

}  // namespace

namespace {

// 4.1.5 (c) takes the longest loop for the parting line, in a shell with a bottom. A loop
// whose outer side is the bottom all along (candidate outer faces, 4.1.1: facing down and
// seen from below) is where the inner side meets the bottom, an opening through it (the
// "large through hole" of 4.1.5 (c)), never the free edge the mould parts at: the far
// end of a tube open at both ends, whose keys' feet make it the longer loop, or a
// bezel's window. Such loops yield the parting line to the longest other loop, when there
// is one; the parting loop is moved to the front (index 0) and the rest keep their order.
void PartingLoopFirst(const Model& m, const std::vector<Candidate>& candidate,
                      const std::vector<Side>& side, std::vector<std::vector<int>>* loops,
                      std::vector<bool>* closed) {
  if (loops->size() < 2) return;
  auto through_the_bottom = [&](const std::vector<int>& loop) {
    double on_bottom = 0, length = 0;
    for (int e : loop) {
      const EdgeInfo& ei = m.edge(e);
      length += ei.length;
      for (int f : {ei.face0, ei.face1}) {
        if (f >= 0 && side[f] == Side::kOuter && candidate[f] == Candidate::kOuter) {
          on_bottom += ei.length;
          break;
        }
      }
    }
    return length > 0 && on_bottom >= 0.9 * length;
  };
  if (!through_the_bottom((*loops)[0])) return;
  for (size_t li = 1; li < loops->size(); ++li) {
    if (through_the_bottom((*loops)[li])) continue;
    std::rotate(loops->begin(), loops->begin() + li, loops->begin() + li + 1);
    const bool c = (*closed)[li];
    closed->erase(closed->begin() + li);
    closed->insert(closed->begin(), c);
    return;
  }
}

}  // namespace

SeparationResult SeparateInnerOuter(const StageContext& ctx) {
  const Model& m = ctx.model;
  SeparationResult r;
  r.candidate = ClassifyCandidates(ctx, &r.marked);
  ModifyCandidates(ctx, &r.candidate);

  std::vector<std::vector<int>> groups;
  for (bool relaxed : {false, true}) {
    const std::vector<bool> te = CandidateTransitionEdges(ctx, r.candidate, r.marked, relaxed);
    r.side = SplitInnerOuter(ctx, te, r.candidate, &groups);
    for (int f : LedgesOutsideTheOuterSkin(ctx, r.side)) {
      r.side[f] = Side::kOuter;
      // The blends rounding its free edges onto the outer skin go with it, the corner
      // (vertex) blends between them too: every convex blend reached from it through
      // blends whose faces are all outer now.
      std::vector<int> stack = {f};
      while (!stack.empty()) {
        const int a = stack.back();
        stack.pop_back();
        for (int b : m.face(a).adjacent) {
          if (!ctx.IsFillet(b) || !ctx.fillets.Of(b).convex || r.side[b] != Side::kInner) {
            continue;
          }
          bool all_outer = true;
          for (int j : ctx.fillets.Of(b).joins) {
            all_outer = all_outer && r.side[j] == Side::kOuter;
          }
          if (!all_outer) continue;
          r.side[b] = Side::kOuter;
          stack.push_back(b);
        }
      }
    }
    r.transition_edges = InnerOuterEdges(m, r.side);
    // 4.1.5 (a): no loop at all means ambiguous transition edges; retry step 3
    // with condition (1').
    if (!r.transition_edges.empty() || relaxed) break;
  }

  // 4.1.5 (c): extra loops. A loop whose outer side holds no candidate outer face
  // encloses faces that are really inner (e.g. under a rib top); otherwise it is a
  // large opening or pocket and stays.
  for (int round = 0; round < 4; ++round) {
    r.loops = EdgeLoops(m, r.transition_edges, &r.loop_closed);
    PartingLoopFirst(m, r.candidate, r.side, &r.loops, &r.loop_closed);
    if (r.loops.size() <= 1) break;
    std::vector<bool> is_te(m.EdgeCount(), false);
    for (int e : r.transition_edges) is_te[e] = true;
    bool changed = false;
    for (size_t li = 1; li < r.loops.size(); ++li) {
      std::vector<int> seeds;
      for (int e : r.loops[li]) {
        const EdgeInfo& ei = m.edge(e);
        for (int f : {ei.face0, ei.face1}) {
          if (r.side[f] == Side::kOuter) seeds.push_back(f);
        }
      }
      std::set<int> fg(seeds.begin(), seeds.end());
      std::vector<int> stack(seeds.begin(), seeds.end());
      while (!stack.empty()) {
        const int f = stack.back();
        stack.pop_back();
        for (int e : m.face(f).edges) {
          const EdgeInfo& ei = m.edge(e);
          if (!IsTwoFaceEdge(ei) || is_te[e]) continue;
          const int o = ei.Other(f);
          if (r.side[o] == Side::kOuter && !fg.count(o)) {
            fg.insert(o);
            stack.push_back(o);
          }
        }
      }
      bool has_candidate_outer = false;
      for (int f : fg) has_candidate_outer |= r.candidate[f] == Candidate::kOuter;
      if (!has_candidate_outer && !fg.empty()) {
        for (int f : fg) r.side[f] = Side::kInner;
        changed = true;
      }
    }
    if (!changed) break;
    r.transition_edges = InnerOuterEdges(m, r.side);
  }
  if (r.loops.empty()) {
    r.loops = EdgeLoops(m, r.transition_edges, &r.loop_closed);
    PartingLoopFirst(m, r.candidate, r.side, &r.loops, &r.loop_closed);
  }
  r.shell_thickness = EstimateShellThickness(ctx, r.side);
  if (const std::vector<int> risers = RimRisersAcrossTheWall(ctx, r, r.shell_thickness);
      !risers.empty()) {
    for (int f : risers) r.side[f] = Side::kInner;
    // The blends rounding a riser onto the outer skin go with it: a transition holds its
    // face and the fillets next to it (4.2, simple transition), and a fillet takes the
    // type of the faces it joins (4.3.4). Its own samples cannot say it: whether most of
    // them lean below the draft angle (Region II, 4.1.1) turns on where they fall, which
    // differs between an analytic blend and a B-spline copy of it.
    const std::set<int> moved(risers.begin(), risers.end());
    for (int f = 0; f < m.FaceCount(); ++f) {
      if (r.side[f] != Side::kOuter || !ctx.IsFillet(f)) continue;
      bool joins_riser = false, onto_outer = true;
      for (int j : ctx.fillets.Of(f).joins) {
        joins_riser = joins_riser || moved.count(j) > 0;
        onto_outer = onto_outer && (moved.count(j) > 0 || r.side[j] == Side::kOuter);
      }
      if (joins_riser && onto_outer) r.side[f] = Side::kInner;
    }
    r.transition_edges = InnerOuterEdges(m, r.side);
    r.loops = EdgeLoops(m, r.transition_edges, &r.loop_closed);
    PartingLoopFirst(m, r.candidate, r.side, &r.loops, &r.loop_closed);
    r.shell_thickness = EstimateShellThickness(ctx, r.side);
  }

  if (!r.loops.empty()) {
    r.parting_loop = 0;  // the longest, unless through the bottom (PartingLoopFirst)
    r.parting_line = r.loops[0];
    r.parting_line_closed = r.loop_closed[0];
    if (!r.parting_line_closed) {
      r.warnings.push_back("parting line is not a closed loop");
    }
  } else {
    r.warnings.push_back("no transition edges found: no inner side recognized");
  }
  // G_cif: candidate inner groups that ended on the outer side.
  auto cand_inner = ConnectedGroups(
      m, [&](int f) { return r.candidate[f] == Candidate::kInner; }, [](int) { return true; });
  for (auto& g : cand_inner) {
    bool all_outer = true;
    for (int f : g) all_outer &= r.side[f] == Side::kOuter;
    if (all_outer) r.outer_candidate_inner_groups.push_back(std::move(g));
  }
  return r;
}

}  // namespace shellseg
