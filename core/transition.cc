#include "core/transition.h"

#include <algorithm>
#include <cmath>
#include <set>

namespace shellseg {
namespace {

bool IsInner(const SeparationResult& sep, int f) { return sep.side[f] == Side::kInner; }

// Faces of a simple transition: G_dtr plus the fillets that blend them (4.2.4), and
// the across-thickness face behind a fillet that alone touches the parting line.
std::set<int> SimpleTransitionFaces(const StageContext& ctx, const SeparationResult& sep,
                                    const std::vector<int>& g_dtr,
                                    const std::vector<bool>& on_parting_line) {
  std::set<int> t(g_dtr.begin(), g_dtr.end());
  bool grown = true;
  while (grown) {
    grown = false;
    for (int f : std::vector<int>(t.begin(), t.end())) {
      for (int g : ctx.face(f).adjacent) {
        if (t.count(g) || !IsInner(sep, g) || ctx.IsThroughHole(g)) continue;
        bool add = false;
        if (ctx.IsFillet(g)) {
          // A fillet belongs to the transition when it blends a transition face that
          // is not itself a fillet (not merely when it touches one: the fillet
          // network of the inner corners must not leak in).
          for (int j : ctx.fillets.fillets[ctx.fillets.fillet_of_face[g]].joins) {
            if (t.count(j) && !ctx.IsFillet(j)) add = true;
          }
        } else if (ctx.IsFillet(f) && on_parting_line[f] &&
                   ctx.Theta(g) <= ctx.params.inclined_angle_deg &&
                   AnyEdgeBetween(ctx.model, f, g, EdgeConvexity::kSmooth)) {
          add = true;  // rim face behind the outer rim fillet
        }
        if (add) {
          t.insert(g);
          grown = true;
        }
      }
    }
  }
  return t;
}

// Distance between two roughly parallel planar-ish faces along n_a.
double SeparationAlong(const FaceInfo& a, const FaceInfo& b) {
  return std::abs((b.primary.point - a.primary.point).Dot(a.primary.normal));
}

bool NearlyVertical(const StageContext& ctx, int f) {
  return std::abs(ctx.Theta(f) - 90.0) <= ctx.params.draft_angle_deg + 1e-9;
}
bool FacingUp(const StageContext& ctx, int f) {
  return ctx.Theta(f) <= ctx.params.draft_angle_deg + 1e-9;
}

// 4.2.1 Open step: inner faces parallel to the top bounding plane and higher than
// every such face of G_dtr (G_ut); their neighbours that see the bounding box (G_out)
// must all touch G_dtr, those that see inner faces (G_in) must not.
bool DetectOpenStep(const StageContext& ctx, const SeparationResult& sep,
                    const std::vector<int>& g_dtr, std::set<int>* faces) {
  const double ztop = ctx.model.box().max.z;
  double d_min = std::numeric_limits<double>::infinity();
  for (int f : g_dtr) {
    if (FacingUp(ctx, f)) d_min = std::min(d_min, ztop - ctx.face(f).primary.point.z);
  }
  if (!std::isfinite(d_min)) return false;
  const double tol = 1e-4 * ctx.model.Diagonal();
  std::set<int> dtr(g_dtr.begin(), g_dtr.end());
  std::vector<int> g_ut;
  for (int f = 0; f < ctx.FaceCount(); ++f) {
    if (!IsInner(sep, f) || dtr.count(f) || !FacingUp(ctx, f)) continue;
    if (ztop - ctx.face(f).primary.point.z < d_min - tol) g_ut.push_back(f);
  }
  if (g_ut.empty()) return false;  // (a)
  std::set<int> ut(g_ut.begin(), g_ut.end()), g_out, g_in;
  for (int f : g_ut) {
    for (int n : ctx.face(f).adjacent) {
      if (ut.count(n) || ctx.IsThroughHole(n)) continue;
      const int hit = ctx.rays.ClosestFace(n, RayDir::kNormal);
      if (hit < 0) {
        g_out.insert(n);
      } else if (IsInner(sep, hit)) {
        g_in.insert(n);
      }
    }
  }
  auto touches_dtr = [&](int f) {
    for (int a : ctx.face(f).adjacent) {
      if (dtr.count(a)) return true;
    }
    return dtr.count(f) > 0;
  };
  // (b) G_out must exist: upper faces of inner protrusions (boss tops above the rim)
  // have no neighbour that sees the bounding box, and are not an open step.
  if (g_out.empty()) return false;
  for (int f : g_out) {
    if (!touches_dtr(f)) return false;
  }
  for (int f : g_in) {
    if (touches_dtr(f) && !dtr.count(f)) return false;
  }
  faces->insert(g_dtr.begin(), g_dtr.end());
  faces->insert(g_out.begin(), g_out.end());
  faces->insert(g_ut.begin(), g_ut.end());
  return true;
}

// 4.2.2 Extruded ridge: grow G_dtr across convex connections to faces with
// 0 < θ <= 90° (+ε for drafted sides); a ridge is a pair of back-to-back near-vertical
// faces in that set (material between them) closer than d_w, standing on a rim face
// that faces up on each side. The shell's own wall pair (inner and outer wall) is not
// a ridge: its lower neighbours face down or are walls, not up-facing rim faces.
bool DetectExtrudedRidge(const StageContext& ctx, const SeparationResult& sep,
                         const std::vector<int>& g_dtr, std::set<int>* faces) {
  std::set<int> frs(g_dtr.begin(), g_dtr.end());
  std::vector<int> stack(g_dtr.begin(), g_dtr.end());
  while (!stack.empty()) {
    const int f = stack.back();
    stack.pop_back();
    for (int n : ctx.face(f).adjacent) {
      if (frs.count(n) || !IsInner(sep, n)) continue;
      const double th = ctx.Theta(n);
      if ((ConnectedConvexly(ctx, f, n) || ctx.IsFillet(n)) && th > 0 &&
          th <= 90.0 + ctx.params.draft_angle_deg) {
        frs.insert(n);
        stack.push_back(n);
      }
    }
  }
  // A ridge side stands on an up-facing face joined concavely (directly or via a
  // concave fillet).
  auto stands_on_flat = [&](int side) {
    for (int n : ctx.face(side).adjacent) {
      if (FacingUp(ctx, n) && ConnectedConcavely(ctx, side, n) && IsInner(sep, n)) return true;
      if (ctx.IsFillet(n) && ConnectedConcavely(ctx, side, n)) {
        for (int m : ctx.face(n).adjacent) {
          if (m != side && FacingUp(ctx, m) && IsInner(sep, m)) return true;
        }
      }
    }
    return false;
  };
  std::vector<int> sides;
  for (int f : frs) {
    if (NearlyVertical(ctx, f) && !ctx.IsFillet(f) && stands_on_flat(f)) sides.push_back(f);
  }
  int pairs = 0;
  std::set<int> ridge;
  for (size_t i = 0; i < sides.size(); ++i) {
    for (size_t j = i + 1; j < sides.size(); ++j) {
      const FaceInfo& a = ctx.face(sides[i]);
      const FaceInfo& b = ctx.face(sides[j]);
      if (a.primary.normal.Dot(b.primary.normal) > -0.95) continue;  // not parallel
      // Back to back: each lies behind the other's outward normal.
      if ((b.primary.point - a.primary.point).Dot(a.primary.normal) >= 0) continue;
      const double d = SeparationAlong(a, b);
      if (d >= ctx.params.ridge_max_width_mm) return false;  // (a): all must be < d_w
      ++pairs;
      ridge.insert(sides[i]);
      ridge.insert(sides[j]);
    }
  }
  if (pairs == 0) return false;
  // Transition faces: the ridge set with its fillets, and the flats on both sides.
  for (int f : frs) faces->insert(f);
  for (int s : ridge) {
    for (int n : ctx.face(s).adjacent) {
      if (!IsInner(sep, n)) continue;
      if (ctx.IsFillet(n) || FacingUp(ctx, n)) faces->insert(n);
      if (ctx.IsFillet(n)) {
        for (int m : ctx.face(n).adjacent) {
          if (IsInner(sep, m) && FacingUp(ctx, m)) faces->insert(m);
        }
      }
    }
  }
  // Inner walls reached by the convex growth are not transition faces: keep only
  // faces within the ridge's height band above the lowest flat.
  double flat_z = std::numeric_limits<double>::infinity();
  for (int f : *faces) {
    if (FacingUp(ctx, f)) flat_z = std::min(flat_z, ctx.face(f).box.min.z);
  }
  for (auto it = faces->begin(); it != faces->end();) {
    if (ctx.face(*it).box.min.z < flat_z - 1e-3 * ctx.model.Diagonal()) {
      it = faces->erase(it);
    } else {
      ++it;
    }
  }
  return true;
}

// 4.2.3 Depressed ridge: from G_dtr, faces joined convexly (F_rs); a near-vertical
// face f_rs in F_rs whose normal ray meets a facing face f_re closer than d_w (the
// groove's two sides), both above a groove bottom.
bool DetectDepressedRidge(const StageContext& ctx, const SeparationResult& sep,
                          const std::vector<int>& g_dtr, std::set<int>* faces) {
  std::set<int> frs(g_dtr.begin(), g_dtr.end());
  for (int f : g_dtr) {
    for (int n : ctx.face(f).adjacent) {
      if (IsInner(sep, n) && (ConnectedConvexly(ctx, f, n) || ctx.IsFillet(n))) frs.insert(n);
    }
  }
  // Grow once more through convex fillets to reach a groove side behind a fillet.
  for (int f : std::vector<int>(frs.begin(), frs.end())) {
    if (!ctx.IsFillet(f)) continue;
    for (int n : ctx.face(f).adjacent) {
      if (IsInner(sep, n) && ConnectedConvexly(ctx, f, n)) frs.insert(n);
    }
  }
  int pairs = 0;
  std::set<int> groove;
  for (int rs : frs) {
    if (!NearlyVertical(ctx, rs) || ctx.IsFillet(rs)) continue;
    double d = 0;
    const int re = ctx.rays.ClosestFace(rs, RayDir::kNormal, &d);
    if (re < 0 || !IsInner(sep, re) || !NearlyVertical(ctx, re)) continue;
    if (ctx.face(rs).primary.normal.Dot(ctx.face(re).primary.normal) > -0.95) continue;
    // The far side must be the groove's other wall (its top also meets an up-facing
    // rim face convexly), not the opposite inner wall of the part.
    bool re_top_on_rim = false;
    for (int n : ctx.face(re).adjacent) {
      if (IsInner(sep, n) && (FacingUp(ctx, n) || ctx.IsFillet(n)) &&
          ConnectedConvexly(ctx, re, n)) {
        re_top_on_rim = true;
      }
    }
    if (!re_top_on_rim) continue;
    // Shared groove floor: an up-facing face joined concavely to both (directly or
    // through fillets) lower than both.
    bool floor = false;
    for (int n : ctx.face(rs).adjacent) {
      if (!IsInner(sep, n)) continue;
      std::vector<int> cands = {n};
      if (ctx.IsFillet(n)) {
        for (int m : ctx.face(n).adjacent) cands.push_back(m);
      }
      for (int c : cands) {
        if (c == rs || c == re || !FacingUp(ctx, c)) continue;
        for (int m : ctx.face(re).adjacent) {
          if (m == c || (ctx.IsFillet(m) && std::count(ctx.face(m).adjacent.begin(),
                                                       ctx.face(m).adjacent.end(), c))) {
            floor = true;
            groove.insert(c);
            if (ctx.IsFillet(n)) groove.insert(n);
            if (ctx.IsFillet(m)) groove.insert(m);
          }
        }
      }
    }
    if (!floor) continue;
    if (d >= ctx.params.ridge_max_width_mm) return false;
    ++pairs;
    groove.insert(rs);
    groove.insert(re);
  }
  if (pairs == 0) return false;
  faces->insert(g_dtr.begin(), g_dtr.end());
  faces->insert(groove.begin(), groove.end());
  // The flats outside and inside the groove, with their fillets.
  for (int g : std::vector<int>(groove.begin(), groove.end())) {
    for (int n : ctx.face(g).adjacent) {
      if (IsInner(sep, n) && !groove.count(n) && (FacingUp(ctx, n) || ctx.IsFillet(n)) &&
          ctx.face(n).box.min.z >= ctx.face(g).box.min.z - 1e-6) {
        faces->insert(n);
      }
    }
  }
  return true;
}

}  // namespace

TransitionResult ClassifyTransition(const StageContext& ctx, const SeparationResult& sep) {
  const int n = ctx.FaceCount();
  TransitionResult r;
  r.is_transition.assign(n, false);
  std::vector<bool> on_pl(n, false);
  for (int e : sep.parting_line) {
    const EdgeInfo& ei = ctx.edge(e);
    for (int f : {ei.face0, ei.face1}) {
      if (f >= 0 && IsInner(sep, f)) on_pl[f] = true;
    }
  }
  for (int f = 0; f < n; ++f) {
    if (on_pl[f]) r.g_dtr.push_back(f);
  }
  if (r.g_dtr.empty()) return r;

  std::set<int> faces;
  if (DetectOpenStep(ctx, sep, r.g_dtr, &faces)) {
    r.type = TransitionType::kOpenStep;
  } else if (faces.clear(), DetectExtrudedRidge(ctx, sep, r.g_dtr, &faces)) {
    r.type = TransitionType::kExtrudedRidge;
  } else if (faces.clear(), DetectDepressedRidge(ctx, sep, r.g_dtr, &faces)) {
    r.type = TransitionType::kDepressedRidge;
  } else {
    faces.clear();
    r.type = TransitionType::kSimple;
  }
  // Every type keeps the simple transition's faces (G_dtr and their fillets).
  for (int f : SimpleTransitionFaces(ctx, sep, r.g_dtr, on_pl)) faces.insert(f);
  if (r.type != TransitionType::kSimple) {
    // Fillets blending two transition faces belong to the transition too.
    for (int f = 0; f < n; ++f) {
      if (!ctx.IsFillet(f) || !IsInner(sep, f) || faces.count(f)) continue;
      int joined = 0;
      for (int j : ctx.fillets.fillets[ctx.fillets.fillet_of_face[f]].joins) {
        joined += faces.count(j) ? 1 : 0;
      }
      if (joined >= 2) faces.insert(f);
    }
  }
  for (int f : faces) {
    if (IsInner(sep, f)) r.is_transition[f] = true;
  }
  return r;
}

}  // namespace shellseg
