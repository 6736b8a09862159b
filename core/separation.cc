#include "core/separation.h"

#include <algorithm>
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
         !ctx.rays.SampleHits(f, RayDir::kNormal)[s].hit();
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

}  // namespace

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
    }
  }
  for (int f = 0; f < n; ++f) {
    if (cand[f] != Candidate::kInner) continue;
    bool adjacent_to_outer = false;
    for (int g : ctx.across_fillets[f]) adjacent_to_outer |= cand[g] == Candidate::kOuter;
    // Each sample decides with its own normal (a long curved face may cross regions,
    // Fig. 18a); the face takes the weighted majority.
    double wall = 0, marked_vote = 0, total = 0;
    const std::vector<FaceSample>& samples = ctx.face(f).samples;
    for (size_t s = 0; s < samples.size(); ++s) {
      const FaceSample& fs = samples[s];
      total += fs.weight;
      if (fs.theta_deg <= 90.0 + p.draft_angle_deg) {
        // Region I: C2 is the ray towards Max(n_b).
        if (!adjacent_to_outer) continue;  // (1) candidate inner
        const RayDir axis = ClosestAxis(fs.normal);
        const bool c2 = ctx.rays.SampleHits(f, axis)[s].hit();
        if (axis != RayDir::kPosZ && !c2) {
          wall += fs.weight;  // (2)
        } else {
          marked_vote += fs.weight;  // (3) inner, marked
        }
      } else {
        // Region II: C5 counts hits along ±X, ±Y and -Z; 5 means enclosed (inner).
        int c5 = 0;
        for (RayDir d : {RayDir::kPosX, RayDir::kNegX, RayDir::kPosY, RayDir::kNegY,
                         RayDir::kNegZ}) {
          c5 += ctx.rays.SampleHits(f, d)[s].hit() ? 1 : 0;
        }
        if (c5 < 5) wall += fs.weight;
      }
    }
    if (total > 0 && wall / total > 0.5) {
      cand[f] = Candidate::kWall;
    } else if (total > 0 && marked_vote > 0) {
      (*marked)[f] = marked_vote >= wall;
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
  for (size_t g = 0; g < inner_groups.size(); ++g) {
    int m_ci = 0;
    for (int f : inner_groups[g]) {
      for (const RayHit& h : ctx.rays.SampleHits(f, RayDir::kNormal)) {
        m_ci += (h.hit() && group_of[h.face] == static_cast<int>(g)) ? 1 : 0;
      }
    }
    if (m_ci < 4) {
      for (int f : inner_groups[g]) (*cand)[f] = Candidate::kWall;
    }
  }
  // (3)-(4) A group of candidate walls touching no candidate outer face is inner.
  auto wall_groups =
      ConnectedGroups(m, [&](int f) { return (*cand)[f] == Candidate::kWall; }, any_edge);
  for (const auto& g : wall_groups) {
    bool touches_outer = false;
    for (int f : g) {
      for (int a : ctx.across_fillets[f]) touches_outer |= (*cand)[a] == Candidate::kOuter;
    }
    if (!touches_outer) {
      for (int f : g) (*cand)[f] = Candidate::kInner;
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
      } else if (cand[g] == Candidate::kWall) {
        if (convex) {
          te[e] = true;  // (2)
        } else if (ctx.IsFillet(f) || ctx.IsFillet(g)) {
          te[e] = true;  // (3)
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
// inner when one of its faces faces up (θ_f <= ε) and sees nothing above it.
std::vector<Side> SplitInnerOuter(const StageContext& ctx, const std::vector<bool>& te,
                                  std::vector<std::vector<int>>* groups) {
  const Model& m = ctx.model;
  std::vector<Side> side(m.FaceCount(), Side::kOuter);
  for (int f = 0; f < m.FaceCount(); ++f) {
    if (ctx.IsThroughHole(f)) side[f] = Side::kThroughHole;
  }
  *groups = ConnectedGroups(
      m, [&](int f) { return !ctx.IsThroughHole(f); }, [&](int e) { return !te[e]; });
  for (const auto& g : *groups) {
    bool inner = false;
    for (int f : g) {
      // (a) and (b) are asked of the same face: an up-facing face open to +Z.
      if (ctx.Theta(f) <= ctx.params.draft_angle_deg && !ctx.rays.Hits(f, RayDir::kPosZ)) {
        inner = true;
        break;
      }
    }
    if (inner) {
      for (int f : g) side[f] = Side::kInner;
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

SeparationResult SeparateInnerOuter(const StageContext& ctx) {
  const Model& m = ctx.model;
  SeparationResult r;
  r.candidate = ClassifyCandidates(ctx, &r.marked);
  ModifyCandidates(ctx, &r.candidate);

  std::vector<std::vector<int>> groups;
  for (bool relaxed : {false, true}) {
    const std::vector<bool> te = CandidateTransitionEdges(ctx, r.candidate, r.marked, relaxed);
    r.side = SplitInnerOuter(ctx, te, &groups);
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
  if (r.loops.empty()) r.loops = EdgeLoops(m, r.transition_edges, &r.loop_closed);

  if (!r.loops.empty()) {
    r.parting_loop = 0;  // the longest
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
