#include "core/faceted_blends.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <vector>

#include "core/union_find.h"

namespace shellseg {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A bend: an edge between two patches turned by a mesh's step (see the header).
bool IsBend(const EdgeInfo& e, const Params& params) {
  return e.face1 >= 0 && e.face0 != e.face1 && !e.is_seam && !e.is_degenerate &&
         e.convexity != EdgeConvexity::kSmooth && e.normal_angle_deg >= params.smooth_angle_deg &&
         e.normal_angle_deg <= kFacetBendMaxDeg;
}

struct Patch {
  std::vector<int> faces;
  double area = 0;
  double bend_length = 0, convex_length = 0, concave_length = 0;
  double bend_angle_length = 0;  // sum of angle (rad) x length over the bends
  bool strip = false;
  bool convex = false;
  double radius_mm = 0;  // width / turn of a strip
  Vec3 spine;             // direction of its longest bend: along the blend's spine
  double spine_length = 0;
};

Vec3 EdgeDirection(const Model& model, const EdgeInfo& e) {
  if (e.vertex0 < 0 || e.vertex1 < 0) return Vec3{};
  const Vec3 d = model.vertex(e.vertex1) - model.vertex(e.vertex0);
  const double n = std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
  return n > 0 ? d * (1.0 / n) : Vec3{};
}

double AbsDot(const Vec3& a, const Vec3& b) { return std::abs(a.x * b.x + a.y * b.y + a.z * b.z); }

}  // namespace

FacetedBlendReport AddFacetedBlends(const Model& model, const Params& params,
                                    FilletSet* fillets) {
  FacetedBlendReport report;
  const int nf = model.FaceCount();
  const int ne = model.EdgeCount();
  if (nf == 0) return report;

  // 1. Planar patches: coplanar facets joined edge to edge (a tangent join of planes).
  UnionFind coplanar(nf);
  for (int e = 0; e < ne; ++e) {
    const EdgeInfo& ei = model.edge(e);
    if (ei.face1 < 0 || ei.face0 == ei.face1 || ei.is_seam) continue;
    if (model.face(ei.face0).surface != SurfaceKind::kPlane ||
        model.face(ei.face1).surface != SurfaceKind::kPlane) {
      continue;
    }
    if (ei.normal_angle_deg < params.smooth_angle_deg) coplanar.Union(ei.face0, ei.face1);
  }
  std::vector<int> patch_of(nf, -1);
  std::vector<Patch> patches;
  for (int f = 0; f < nf; ++f) {
    const int root = coplanar.Find(f);
    if (patch_of[root] < 0) {
      patch_of[root] = static_cast<int>(patches.size());
      patches.emplace_back();
    }
    patch_of[f] = patch_of[root];
    patches[patch_of[f]].faces.push_back(f);
    patches[patch_of[f]].area += model.face(f).area;
  }
  report.patches = static_cast<int>(patches.size());

  // 2. Bends per patch, and the strips among the patches.
  std::vector<int> bends;
  for (int e = 0; e < ne; ++e) {
    const EdgeInfo& ei = model.edge(e);
    if (!IsBend(ei, params) || patch_of[ei.face0] == patch_of[ei.face1]) continue;
    bends.push_back(e);
    for (int f : {ei.face0, ei.face1}) {
      Patch& p = patches[patch_of[f]];
      p.bend_length += ei.length;
      p.bend_angle_length += ei.normal_angle_deg * kPi / 180.0 * ei.length;
      (ei.convexity == EdgeConvexity::kConvex ? p.convex_length : p.concave_length) +=
          ei.length;
      if (ei.length > p.spine_length) {
        p.spine_length = ei.length;
        p.spine = EdgeDirection(model, ei);
      }
    }
  }
  const double max_width = kFacetStripMaxWidthRel * model.Diagonal();
  for (Patch& p : patches) {
    if (p.bend_length <= 0) continue;
    // A blend turns one way: a strip whose bends disagree is a saddle or an S, not one
    // fillet (10 %: a strip's short end may bend onto the blend it runs into).
    const double minority = std::min(p.convex_length, p.concave_length);
    if (minority > 0.1 * p.bend_length) continue;
    // Width across the bends: a strip of length L between two bends of length L has
    // area L x width. Its turn: the mean angle of its bends; arc = radius x turn (paper 3:
    // the blend's radius of curvature, <= r_max).
    const double width = 2.0 * p.area / p.bend_length;
    const double turn = p.bend_angle_length / p.bend_length;
    if (!(turn > 0) || width > max_width) continue;
    const double radius = width / turn;
    if (radius > params.fillet_max_radius_mm) continue;
    p.strip = true;
    p.convex = p.convex_length >= p.concave_length;
    p.radius_mm = radius;
    ++report.strips;
  }

  // 3. Chains: strips joined by bends of their own convexity.
  const int np = static_cast<int>(patches.size());
  UnionFind chains(np);
  auto convexity_of = [](const Patch& p) {
    return p.convex ? EdgeConvexity::kConvex : EdgeConvexity::kConcave;
  };
  auto in_chain_bend = [&](int e) {
    const EdgeInfo& ei = model.edge(e);
    const Patch& a = patches[patch_of[ei.face0]];
    const Patch& b = patches[patch_of[ei.face1]];
    return a.strip && b.strip && a.convex == b.convex && ei.convexity == convexity_of(a);
  };
  for (int e : bends) {
    if (in_chain_bend(e)) {
      chains.Union(patch_of[model.edge(e).face0], patch_of[model.edge(e).face1]);
    }
  }
  // Runs: strips of a chain joined along their spines (a bend parallel to both strips'
  // longest bends). A box's inner rounds are one chain (edge rounds and corner balls
  // meet tangentially), but each edge round is its own run and blends the two faces
  // along its own sides, as each blend face does in a B-rep (core/fillets.h's joins).
  // Blends: runs, and strips of a chain that meet across a bend far below the mesher's
  // step (kFacetRowBendMaxDeg): pieces of one row of a blend's mesh that small facets
  // leave slightly out of plane, whose spines (longest bends) may run across the blend
  // and so keep them out of the runs. A blend is what a B-rep blend face would be, the
  // unit UnifyFacetedRuns types (the joins stay the runs').
  const double spine_cos = std::cos(25.0 * kPi / 180.0);
  UnionFind runs(np), blends(np);
  for (int e : bends) {
    if (!in_chain_bend(e)) continue;
    const EdgeInfo& ei = model.edge(e);
    const int a = patch_of[ei.face0], b = patch_of[ei.face1];
    const Vec3 d = EdgeDirection(model, ei);
    if (AbsDot(d, patches[a].spine) >= spine_cos && AbsDot(d, patches[b].spine) >= spine_cos) {
      runs.Union(a, b);
      blends.Union(a, b);
    } else if (ei.normal_angle_deg < kFacetRowBendMaxDeg) {
      blends.Union(a, b);
    }
  }

  // What lies outside a chain: another chain, or a group of other patches joined by
  // bends (a plane with the facets of a saddle blend on it is one thing, not many).
  UnionFind others(np);
  for (int e : bends) {
    const int a = patch_of[model.edge(e).face0], b = patch_of[model.edge(e).face1];
    if (!patches[a].strip && !patches[b].strip) others.Union(a, b);
  }
  auto thing_of = [&](int p) { return patches[p].strip ? chains.Find(p) : np + others.Find(p); };

  // 4. Fillet chains: reaching two or more things across their bends (core/fillets.h's
  // rule: a ring of facets round a boss or a bore only reaches itself).
  std::vector<std::set<int>> reached(np);
  std::vector<std::set<int>> joins(np), run_joins(np);
  std::set<int> chain_roots;
  for (int p = 0; p < np; ++p) {
    if (patches[p].strip) chain_roots.insert(chains.Find(p));
  }
  for (int e : bends) {
    const EdgeInfo& ei = model.edge(e);
    for (int k = 0; k < 2; ++k) {
      const int f = k == 0 ? ei.face0 : ei.face1, g = k == 0 ? ei.face1 : ei.face0;
      const int p = patch_of[f], q = patch_of[g];
      if (!patches[p].strip) continue;
      const int chain = chains.Find(p);
      if (patches[q].strip && chains.Find(q) == chain) continue;
      reached[chain].insert(thing_of(q));
      joins[chain].insert(g);
      run_joins[runs.Find(p)].insert(g);
    }
  }
  report.chains = static_cast<int>(chain_roots.size());
  for (int chain : chain_roots) {
    if (reached[chain].size() < 2) continue;
    ++report.fillet_chains;
    // The chain's radius: the median of its strips' width / turn.
    std::vector<double> radii;
    for (int p = 0; p < np; ++p) {
      if (patches[p].strip && chains.Find(p) == chain) radii.push_back(patches[p].radius_mm);
    }
    std::nth_element(radii.begin(), radii.begin() + radii.size() / 2, radii.end());
    const double radius = radii[radii.size() / 2];
    auto joins_of = [&](const std::set<int>& faces) {
      std::vector<int> out;
      for (int g : faces) {
        if (!fillets->IsFillet(g)) out.push_back(g);
      }
      return out;
    };
    const std::vector<int> chain_joins = joins_of(joins[chain]);
    std::map<int, std::vector<int>> run_faces;
    for (int p = 0; p < np; ++p) {
      if (!patches[p].strip || chains.Find(p) != chain) continue;
      std::vector<int>& run = run_faces[blends.Find(p)];
      // A run's own joins; a run that meets nothing outside (a corner ball's facet
      // between edge rounds) takes the chain's.
      std::vector<int> own = joins_of(run_joins[runs.Find(p)]);
      for (int f : patches[p].faces) {
        if (fillets->IsFillet(f)) continue;
        Fillet fl;
        fl.face = f;
        fl.vertex_blend = false;
        fl.radius_mm = radius;
        fl.joins = own.empty() ? chain_joins : own;
        fl.convex = patches[p].convex;
        fillets->fillet_of_face[f] = static_cast<int>(fillets->fillets.size());
        fillets->fillets.push_back(std::move(fl));
        ++report.fillet_faces;
        run.push_back(f);
      }
    }
    for (auto& [root, faces] : run_faces) {
      if (!faces.empty()) report.runs.push_back(std::move(faces));
    }
  }
  return report;
}

void UnifyFacetedRuns(const Model& model, const FacetedBlendReport& report,
                      const std::vector<int>& parting_line, std::vector<FaceType>* types) {
  std::vector<int> run_of(model.FaceCount(), -1);
  for (size_t r = 0; r < report.runs.size(); ++r) {
    for (int f : report.runs[r]) run_of[f] = static_cast<int>(r);
  }
  // Runs the parting line passes through: it runs along an edge between two of its facets,
  // where a B-rep part's parting line runs along the blend face's side (4.1.5).
  std::vector<bool> split(report.runs.size(), false);
  for (int e : parting_line) {
    const EdgeInfo& ei = model.edge(e);
    if (ei.face1 < 0) continue;
    const int r = run_of[ei.face0];
    if (r >= 0 && r == run_of[ei.face1]) split[r] = true;
  }
  for (size_t r = 0; r < report.runs.size(); ++r) {
    const std::vector<int>& run = report.runs[r];
    // A blend read as one face runs along its spine over many rows of the mesh; a run of
    // a handful of facets is a piece of a corner the grouping left, too little to say
    // which side the blend is on.
    if (!split[r] || run.size() < kFacetRunMinFacets) continue;
    // 4.2.4: the rim's fillets are the transition's; the round's upper strips got it.
    const bool transition = std::any_of(run.begin(), run.end(), [&](int f) {
      return (*types)[f] == FaceType::kTransition;
    });
    if (!transition) continue;
    for (int f : run) (*types)[f] = FaceType::kTransition;
  }
}

}  // namespace shellseg
