#include "core/inner_faces.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <map>
#include <optional>
#include <set>

#include "core/edge_geometry.h"

namespace shellseg {
namespace {

using Types = std::vector<std::optional<FaceType>>;

struct InnerState {
  const StageContext& ctx;
  const SeparationResult& sep;
  const std::vector<bool>& opening;  // faces lining a large opening (typed TRANSITION)
  Types type;
  // The shell's thickness for 4.3.2 - 4.3.4: separation's estimate, or the walls' own
  // (4.3.1 (3a) records it, d_1) where that is thinner (see RecognizeWalls).
  double thickness;
  // Faces bulging into the cavity that 4.3.1 (3b) dropped for standing off the skin the
  // wall beside them sees (bosses merged into a wall): protrusions in 4.3.4 (2).
  std::vector<bool> stands_off;

  bool Inner(int f) const { return sep.side[f] == Side::kInner; }
  bool Undetermined(int f) const { return Inner(f) && !type[f].has_value(); }
  bool Is(int f, FaceType t) const { return type[f].has_value() && *type[f] == t; }
  bool Outer(int f) const { return f >= 0 && sep.side[f] == Side::kOuter; }
};

// Whether inner face f, with the outer skin `skin_distance` behind it, lines a solid
// core rather than the shell: a face that bulges into the cavity (a boss's side) or a
// hole's bore, with more than three shell thicknesses of material behind it (as the
// floor's depth in 4.3.2). A screw boss merged into a corner and rising to the rim hangs
// from the rim like a wall and has the corner's skin as the first face behind it
// (4.3.1 (3)), yet is the boss's protrusion (4.3.4 (2)). A thick wall's flat face does
// not bulge; a wall's inside corner is hollow towards the cavity.
bool LinesASolidCore(const InnerState& s, int f, double skin_distance) {
  const StageContext& ctx = s.ctx;
  if (!(skin_distance > 3.0 * s.thickness)) return false;
  return ctx.holes.IsHoleFace(f) || (!ctx.IsFillet(f) && BulgesOutward(ctx.model, f));
}

// 4.3.1 Wall faces.
void RecognizeWalls(InnerState& s) {
  const StageContext& ctx = s.ctx;
  const int n = ctx.FaceCount();
  std::vector<int> g_rw;
  // (1) initial walls: connected to a transition face by a convex edge, along the
  // wall's top (a wall hangs from the rim). A notch cut down through the wall meets the
  // floor's blend convexly too, but across the blend's whole height. Along the top: the
  // edge's midpoint in the wall's top quarter; or, under a rim that slopes along the
  // wall (the midpoint then sits mid-height), an edge that reaches the top quarter with
  // the face running down from it (within 60° of straight down in the face's plane;
  // a notch's side or a blend's end runs sideways from its edge) on a face taller than
  // two shell thicknesses (slivers and chamfer ends near a rim are no walls).
  auto along_top = [&](int f, int a) {
    const Box3& b = ctx.face(f).box;
    const double top_quarter = b.max.z - 0.25 * b.Size().z;
    for (int e : ctx.model.EdgesBetween(f, a)) {
      const EdgeInfo& ei = ctx.edge(e);
      if (ei.midpoint.z >= top_quarter) return true;
      auto z_of = [&](int v) { return v >= 0 ? ctx.model.vertex(v).z : ei.midpoint.z; };
      const double edge_top = std::max({ei.midpoint.z, z_of(ei.vertex0), z_of(ei.vertex1)});
      if (edge_top < top_quarter || b.Size().z < 2.0 * s.sep.shell_thickness) continue;
      const std::optional<Vec3> into = IntoFaceFromEdge(ctx.model, f, e);
      if (into && into->z <= -0.5) return true;
    }
    return false;
  };
  for (int f = 0; f < n; ++f) {
    if (!s.Undetermined(f)) continue;
    for (int a : ctx.face(f).adjacent) {
      // Only the rim's transition faces: walls hang from the rim, not from an opening.
      if (s.Is(a, FaceType::kTransition) && !s.opening[a] && ConnectedConvexly(ctx, a, f) &&
          ctx.Theta(f) > ctx.params.inclined_angle_deg && along_top(f, a)) {
        g_rw.push_back(f);
        break;
      }
    }
  }
  std::set<int> rw(g_rw.begin(), g_rw.end());
  // (2) grow across convex edges to faces steeper than θ_t, and onto the other pieces
  // of a wall's own surface (a CAD system that splits large faces cuts a wall across
  // its height; the flat edge between the pieces is no convex edge, paper 4.3: "a smooth
  // face is often partitioned into many pieces").
  std::vector<int> stack = g_rw;
  while (!stack.empty()) {
    const int f = stack.back();
    stack.pop_back();
    const std::vector<int>& same = ctx.same_surface[f];
    for (int a : ctx.face(f).adjacent) {
      if (rw.count(a) || !s.Undetermined(a)) continue;
      const bool piece = std::binary_search(same.begin(), same.end(), a);
      if ((piece || ConnectedConvexly(ctx, f, a)) &&
          ctx.Theta(a) > ctx.params.inclined_angle_deg) {
        rw.insert(a);
        stack.push_back(a);
      }
    }
  }
  // (3a) a wall has the outer shell right behind it: the ray along -n_f must meet an
  // outer face first. Near the rim the shell's outside may be a transition face: the
  // inner face of an open step's tongue has the tongue's riser behind it (Fig. 2c). A
  // large opening's lining is not the shell's outside: the face in front of it is the
  // outside of a chimney standing round the opening, a protrusion. A blind hole's faces
  // are no wall: they join the group they open into (4.3.4 (1)), a boss's bore even
  // where the boss swallows the shell's corner and the bore is all that faces its skin.
  std::map<int, std::vector<std::pair<double, int>>> by_outer;
  for (int f : rw) {
    if (ctx.holes.IsHoleFace(f)) continue;
    double d = 0;
    const int fo = ctx.rays.ClosestFace(f, RayDir::kAntiNormal, &d);
    if (s.Outer(fo) ||
        (fo >= 0 && fo != f && s.Is(fo, FaceType::kTransition) && !s.opening[fo])) {
      by_outer[fo].push_back({d, f});
    }
  }
  // (3b) several walls pointing at one outer face: the closest stays. Faces at the
  // same distance (a wall split into pieces) all stay; deeper layers (step walls)
  // do not. "Same" allows 25% of the distance. An initial wall (1) hanging from the
  // rim stays too: a deeper layer hangs from a ledge, never from the rim, and a thick
  // wall with slots sunk into it from the rim has its slot backs nearer the skin. Not
  // a face bulging into the cavity (a half-round locating boss merged into the wall,
  // up to the rim): where a wall bulges, its skin follows it a thickness behind, while
  // the boss's side stands off the skin the wall beside it sees, the paper's case.
  const std::set<int> initial(g_rw.begin(), g_rw.end());
  std::vector<std::pair<double, double>> wall_depths;  // (d_1, area) of the final walls
  for (auto& [fo, list] : by_outer) {
    double dmin = std::numeric_limits<double>::infinity();
    for (const auto& [d, f] : list) dmin = std::min(dmin, d);
    for (const auto& [d, f] : list) {
      if (LinesASolidCore(s, f, d)) continue;  // a protrusion's (4.3.4 (2))
      const bool hangs_from_rim =
          initial.count(f) > 0 && (ctx.IsFillet(f) || !BulgesOutward(ctx.model, f));
      if (hangs_from_rim || d <= dmin * 1.25 + 1e-4 * ctx.model.Diagonal()) {
        s.type[f] = FaceType::kInnerWall;
        if (!ctx.IsFillet(f)) wall_depths.push_back({d, ctx.face(f).area});
      } else if (!ctx.IsFillet(f) && BulgesOutward(ctx.model, f)) {
        s.stands_off[f] = true;
      }
    }
  }
  // The shell's thickness is its walls' d_1 (area-weighted median). Separation's
  // estimate, taken over all inner faces, reads the lower layers of a stepped wall
  // (thicker by each ledge's inset, Fig. 1b) when they outweigh the walls and the
  // floor; the bottom and step-wall tests (the skin about one thickness behind a face)
  // then take a ledge over a layer three times as deep for a floor.
  double total = 0;
  for (const auto& [d, a] : wall_depths) total += a;
  std::sort(wall_depths.begin(), wall_depths.end());
  double acc = 0;
  for (const auto& [d, a] : wall_depths) {
    acc += a;
    if (acc >= 0.5 * total) {
      if (d > 0) s.thickness = std::min(s.thickness, d);
      break;
    }
  }
}

// Whether f has the outer skin within `depth` along -n_f: at half of its samples, by
// area or by count; or at some sample with no inner face behind any (the material under
// f ends on the outside everywhere). A solid boss under a blind hole's floor deepens the
// material under all of it; an outer rib, pad or foot's tube standing under part of a
// floor only there, and the samples need not show how little: all but one of those of a
// narrow ring round a boss fell over the wall of a foot's tube (CAx-IF main body back,
// Pro/E's export). A deck with a hollow under it is no floor (4.3.4 (2)(a)).
bool ShellBehind(const InnerState& s, int f, double depth) {
  const std::vector<RayHit>& hits = s.ctx.rays.SampleHits(f, RayDir::kAntiNormal);
  const std::vector<FaceSample>& samples = s.ctx.face(f).samples;
  double yes = 0, total = 0;
  int yes_count = 0;
  bool inner_behind = false;
  for (size_t i = 0; i < hits.size(); ++i) {
    total += samples[i].weight;
    if (hits[i].hit() && hits[i].distance <= depth && s.Outer(hits[i].face)) {
      yes += samples[i].weight;
      ++yes_count;
    }
    inner_behind |= hits[i].hit() && s.Inner(hits[i].face);
  }
  return (total > 0 && yes >= 0.5 * total) ||
         (!hits.empty() && 2 * yes_count >= static_cast<int>(hits.size())) ||
         (yes_count > 0 && !inner_behind);
}

bool AdjacentToHole(const StageContext& ctx, int e) {
  const EdgeInfo& ei = ctx.edge(e);
  for (int f : {ei.face0, ei.face1}) {
    if (f >= 0 && ctx.holes.IsHoleFace(f)) return true;
  }
  return false;
}

// A face sunk into the floor f no deeper than the shell (a recess, countersink or
// chamfered pocket in it: the skin is still under it): the floor's convex edge onto it is no
// ledge's drop (a step between wall layers drops by more than a wall thickness, Fig. 1b)
// and neither makes nor breaks the bottom (4.3.2 (1)).
bool SunkInTheFloor(const StageContext& ctx, int f, int g, double thickness) {
  const Box3& floor = ctx.face(f).box;
  const Box3& sunk = ctx.face(g).box;
  const double tol = 1e-4 * ctx.model.Diagonal();
  return sunk.max.z <= floor.max.z + tol && sunk.min.z >= floor.min.z - 0.9 * thickness;
}

// 4.3.2 Bottom faces.
void RecognizeBottoms(InnerState& s) {
  const StageContext& ctx = s.ctx;
  const Model& m = ctx.model;
  const int n = ctx.FaceCount();
  std::set<int> g_rb;
  // A bottom is the shell's floor: the outer skin lies about one wall thickness under
  // it. The floor of a blind hole in a solid boss passes the edge test too, with the
  // boss's whole height of material under it.
  const double thickness = s.thickness;
  const double shell_depth = 3.0 * thickness;
  // (1) initial bottoms: not fillets, nearly horizontal (θ_f <= θ_t; the paper's
  // "θ_f > θ_t" contradicts "most bottom faces are horizontal"), and every edge of
  // the outer loop concave, except those onto hole faces.
  auto may_be_bottom = [&](int f) {
    return s.Undetermined(f) && !ctx.IsFillet(f) && !ctx.holes.IsHoleFace(f) &&
           ctx.Theta(f) <= ctx.params.inclined_angle_deg;
  };
  // The outer loop's length, the part of it onto pieces of the face's own surface, and
  // the parts that break the bottom or sink into it.
  struct Outline {
    double length = 0, pieces = 0, breaking = 0, sunk = 0;
  };
  auto outline_of = [&](int f) {
    Outline o;
    // A feature cut through the floor at a slant (a latch, a slot's end) leaves a short
    // convex edge in its outline; a rib top or a ledge drops away along much of its
    // outline. Convex edges over at most a tenth of the outline are let pass.
    for (int e : ctx.face(f).outer_loop) o.length += m.edge(e).length;
    for (int e : ctx.face(f).outer_loop) {
      const EdgeInfo& ei = m.edge(e);
      if (ei.is_seam || ei.face1 < 0 || AdjacentToHole(ctx, e)) continue;
      // A large opening's edge is an opening's edge too, like a hole's (4.1.5 (c)).
      if (s.opening[ei.Other(f)]) continue;
      // Where a slot cut through the side wall reaches the floor, the floor runs out
      // to the outer wall over the slot's width: an opening, like a hole's edge.
      if (s.Outer(ei.Other(f))) continue;
      // Pieces of the face's own surface (a floor split where a notch or a rib's end
      // meets it) continue it across the edge.
      const auto& same = ctx.same_surface[f];
      if (std::find(same.begin(), same.end(), ei.Other(f)) != same.end()) {
        o.pieces += ei.length;
        continue;
      }
      // A crease flatter than θ_t (a pocket's gently sloped side) is no wall's foot
      // and no ledge's drop: it neither makes nor breaks a bottom.
      if (ei.normal_angle_deg <= ctx.params.inclined_angle_deg) continue;
      // Nor does a drop of a tenth of the wall thickness or less (a tenth of a millimetre left
      // where a tray's floor meets its open end's edge strip): no wall, no ledge.
      if (ctx.face(ei.Other(f)).box.Size().z < 0.1 * thickness &&
          std::abs(ctx.Theta(ei.Other(f)) - 90.0) <= ctx.params.inclined_angle_deg) {
        continue;
      }
      // Where the floor runs out to the free edge of a plate (a base plate walled on few
      // sides, its edge chamfered), it meets the rim's transition faces: an edge of the
      // shell, like an opening's.
      if (s.Is(ei.Other(f), FaceType::kTransition)) continue;
      if (SunkInTheFloor(ctx, f, ei.Other(f), thickness)) {
        o.sunk += ei.length;
        continue;
      }
      if (!ConnectedConcavely(ctx, f, ei.Other(f))) o.breaking += ei.length;
    }
    return o;
  };
  // A face split into pieces (paper 4.3: "a smooth face is often partitioned into many
  // pieces") is a bottom only if the whole face is: a piece whose outline runs only
  // into its own surface's other pieces (where two crossing ribs' tops meet) says
  // nothing by itself, the drops round the whole face decide.
  std::vector<int> piece_group(n, -1);
  std::vector<Outline> group_outline;
  for (int seed = 0; seed < n; ++seed) {
    if (piece_group[seed] >= 0 || !may_be_bottom(seed)) continue;
    const int g = static_cast<int>(group_outline.size());
    group_outline.emplace_back();
    std::vector<int> stack = {seed};
    piece_group[seed] = g;
    while (!stack.empty()) {
      const int f = stack.back();
      stack.pop_back();
      const Outline o = outline_of(f);
      group_outline[g].length += o.length - o.pieces;
      group_outline[g].breaking += o.breaking;
      group_outline[g].sunk += o.sunk;
      for (int a : ctx.face(f).adjacent) {
        const auto& same = ctx.same_surface[f];
        if (piece_group[a] >= 0 || !may_be_bottom(a) ||
            !std::binary_search(same.begin(), same.end(), a)) {
          continue;
        }
        piece_group[a] = g;
        stack.push_back(a);
      }
    }
  }
  auto breaks = [](const Outline& o) {
    // A low rib's top (lower than the shell is thick) drops all round, as into a recess:
    // a floor's outline mostly meets walls and features standing on it.
    return o.breaking > 0.1 * o.length || o.breaking + o.sunk > 0.5 * o.length;
  };
  for (int f = 0; f < n; ++f) {
    if (!may_be_bottom(f)) continue;
    bool all_concave = !ctx.face(f).outer_loop.empty();
    if (breaks(outline_of(f)) || breaks(group_outline[piece_group[f]])) all_concave = false;
    // An inner loop that drops away convexly marks a ledge between wall layers (its
    // inner boundary is the top of a step wall, Fig. 1b), not a bottom; the paper
    // checks only the outer loop, which a ledge's annulus passes too. A ledge drops
    // along its whole inner boundary; a feature passing through the floor at a slant
    // (a latch) only along part of its outline.
    for (const auto& loop : ctx.face(f).inner_loops) {
      double loop_length = 0, drop = 0;
      for (int e : loop) {
        const EdgeInfo& ei = m.edge(e);
        loop_length += ei.length;
        if (ei.is_seam || ei.face1 < 0 || AdjacentToHole(ctx, e)) continue;
        const int g = ei.Other(f);
        if (s.opening[g]) continue;  // a large opening's edge, as above
        // A ledge's edge rounded by a small fillet is tangent and the fillet sunk no deeper
        // than the shell: the drop is judged on the faces the fillet leads down to.
        std::vector<int> below = {g};
        if (ctx.IsFillet(g)) {
          below.clear();
          for (int j : ctx.fillets.Of(g).joins) {
            // (a hole's bore behind its mouth's round is an opening, as above)
            if (j != f && !ctx.IsFillet(j) && !ctx.holes.IsHoleFace(j)) below.push_back(j);
          }
        } else if (ei.normal_angle_deg <= ctx.params.inclined_angle_deg) {
          continue;  // as above
        }
        // A floor-like face below (a dome or dish bulging out of the bottom, a thickness
        // of shell under it) is no step wall either: a ledge drops to a layer of the wall.
        const bool deep = std::any_of(below.begin(), below.end(), [&](int j) {
          return !SunkInTheFloor(ctx, f, j, thickness) &&
                 ctx.Theta(j) > ctx.params.inclined_angle_deg;
        });
        if (!deep) continue;
        if (ConnectedConvexly(ctx, f, g)) drop += ei.length;
      }
      if (drop > 0.5 * loop_length) all_concave = false;
    }
    if (all_concave && ShellBehind(s, f, shell_depth)) g_rb.insert(f);
  }
  // (2) fillets touching the bottoms' outer-loop vertices, and small non-fillet faces
  // joined convexly to a bottom. A fillet qualifies only when it blends a bottom face
  // (fillets between two walls touch the bottom fillets' corners too).
  bool grown = true;
  while (grown) {
    grown = false;
    for (int b : std::vector<int>(g_rb.begin(), g_rb.end())) {
      for (int f : m.VertexNeighbours(b)) {
        if (g_rb.count(f) || !s.Undetermined(f)) continue;
        bool add = false;
        if (ctx.IsFillet(f)) {
          for (int j : ctx.fillets.fillets[ctx.fillets.fillet_of_face[f]].joins) {
            add |= g_rb.count(j) > 0 && !ctx.IsFillet(j);
          }
        } else {
          // (b) is "for some tiny faces that are not considered as fillets": a rib's top
          // riding over a bottom blend meets that blend's root fillets convexly too, but
          // it is no sliver (area above (2t)^2).
          add = ConnectedConvexly(ctx, b, f) && ctx.Theta(f) <= ctx.params.inclined_angle_deg &&
                ctx.face(f).area <= 4.0 * thickness * thickness;
        }
        if (add) {
          g_rb.insert(f);
          grown = true;
        }
      }
    }
  }
  // (2') A wall-to-bottom blend too large for a fillet (radius above r_max, so no
  // priority rule reaches it): a curved face meeting a bottom and a wall tangentially.
  // It is what the fillet would be, bottom (protrusion > bottom > wall, 4.3 intro),
  // also when ribs cut it into pieces.
  auto smooth_to = [&](int f, const auto& pred) {
    for (int e : ctx.face(f).edges) {
      const EdgeInfo& ei = m.edge(e);
      if (ei.is_seam || ei.face1 < 0 || ei.convexity != EdgeConvexity::kSmooth) continue;
      if (pred(ei.Other(f))) return true;
    }
    return false;
  };
  // A wall-to-bottom blend rounds an internal corner: where the surface has an axis
  // (a cylinder), its normal points towards it. A convex cylinder there is a feature
  // standing in the corner (a screw boss merged into the walls, with root fillets).
  auto bulges = [&](int f) {
    const FaceInfo& fi = ctx.face(f);
    if (!fi.has_axis || fi.surface != SurfaceKind::kCylinder) return false;
    const Vec3 rel = fi.primary.point - fi.axis_origin;
    const Vec3 radial = rel - fi.axis_dir * rel.Dot(fi.axis_dir);
    return radial.Dot(fi.primary.normal) > 0;
  };
  // A rib standing on such a blend along its length (a grid's rib beside the wall) cuts it
  // lengthwise: each piece left meets only the wall or only the floor tangentially, yet
  // the pieces lie on one surface (a cylinder or cone, paper 4.3: "a smooth face is often
  // partitioned into many pieces") that meets both, the blend's. The corner patch between
  // two such blends, cut by a rib too, meets their pieces. Repeated until nothing is added.
  auto blend_candidate = [&](int f) {
    return s.Undetermined(f) && !ctx.IsFillet(f) && !g_rb.count(f) &&
           ctx.face(f).surface != SurfaceKind::kPlane && !bulges(f);
  };
  auto to_bottom = [&](int f) { return smooth_to(f, [&](int a) { return g_rb.count(a) > 0; }); };
  auto to_wall = [&](int f) {
    return smooth_to(f, [&](int a) { return s.Is(a, FaceType::kInnerWall); });
  };
  std::set<int> large_blends;
  for (bool added = true; added;) {
    added = false;
    for (int f = 0; f < n; ++f) {
      if (!blend_candidate(f)) continue;
      const bool bottom = to_bottom(f), wall = to_wall(f);
      bool surface_bottom = bottom, surface_wall = wall, piece = false;
      for (int g : ctx.same_surface[f]) {
        piece = piece || large_blends.count(g) > 0;
        if (!piece && blend_candidate(g)) {
          surface_bottom = surface_bottom || to_bottom(g);
          surface_wall = surface_wall || to_wall(g);
        }
      }
      int blend_neighbours = 0;
      for (int e : ctx.face(f).edges) {
        const EdgeInfo& ei = m.edge(e);
        if (!ei.is_seam && ei.face1 >= 0 && ei.convexity == EdgeConvexity::kSmooth &&
            large_blends.count(ei.Other(f))) {
          ++blend_neighbours;
        }
      }
      const bool on_blend = piece || (surface_bottom && surface_wall);
      if ((bottom && wall) || (on_blend && (bottom || wall || blend_neighbours > 0)) ||
          blend_neighbours >= 2) {
        g_rb.insert(f);
        large_blends.insert(f);
        added = true;
      }
    }
  }
  // (3) isolated bottom fillets between a wall and a rib.
  for (int f = 0; f < n; ++f) {
    if (!s.Undetermined(f) || !ctx.IsFillet(f) || g_rb.count(f)) continue;
    // A bottom fillet rounds an internal corner: a convex chamfer blend is a rib top's
    // (a 45 degree chamfer along a rib's top, its ends against the walls, sits at the
    // tilt limit below exactly).
    if (ctx.fillets.Of(f).chamfer && ctx.fillets.Of(f).convex) continue;
    bool wall = false, rib = false;
    for (int a : ctx.face(f).adjacent) {
      wall |= s.Is(a, FaceType::kInnerWall);
      rib |= s.Undetermined(a) && !ctx.IsFillet(a) && !g_rb.count(a) &&
             ctx.Theta(a) > ctx.params.inclined_angle_deg;
    }
    // The fillet must also lie on the bottom level (face up-ish), not on a rib top.
    if (wall && rib && ctx.Theta(f) <= 45.0) g_rb.insert(f);
  }
  // (4) two bottoms joined sharply and concavely: the higher one is a protrusion.
  for (int f : std::vector<int>(g_rb.begin(), g_rb.end())) {
    if (!g_rb.count(f)) continue;
    for (int a : ctx.face(f).adjacent) {
      if (!g_rb.count(a) || !AnyEdgeBetween(m, f, a, EdgeConvexity::kConcave)) continue;
      const int higher = ctx.face(f).centroid.z > ctx.face(a).centroid.z ? f : a;
      g_rb.erase(higher);
      s.type[higher] = FaceType::kInnerProtrusion;
    }
  }
  for (int f : g_rb) s.type[f] = FaceType::kInnerBottom;
}

// Whether f is the end face of a rib (or any wall thinner than `max_width`): it meets,
// convexly, two faces standing back to back, parallel and opposite, closer than that.
// Looking along -n_f it sees through the rib's length into the wall it runs from, and
// the outer skin behind: no layer of a stepped wall (4.3.3 (2)).
bool IsEndOfAThinWall(const StageContext& ctx, int f, double max_width) {
  std::vector<int> sides;
  for (int a : ctx.face(f).adjacent) {
    if (ctx.face(a).surface == SurfaceKind::kPlane && ConnectedConvexly(ctx, f, a)) {
      sides.push_back(a);
    }
  }
  for (size_t i = 0; i < sides.size(); ++i) {
    for (size_t j = i + 1; j < sides.size(); ++j) {
      const FaceSample& a = ctx.face(sides[i]).primary;
      const FaceSample& b = ctx.face(sides[j]).primary;
      if (a.normal.Dot(b.normal) > -0.98) continue;
      const double gap = std::abs((b.point - a.point).Dot(a.normal));
      if (gap > 0 && gap <= max_width) return true;
    }
  }
  return false;
}

// 4.3.3 Step-wall faces.
void RecognizeStepWalls(InnerState& s) {
  const StageContext& ctx = s.ctx;
  const int n = ctx.FaceCount();
  const double thickness = s.thickness;
  // (1) reference faces: next to a wall (across its fillet); fillets themselves are
  // settled by the priority rule.
  // A blind hole's faces are never a wall layer: they join their protrusion (4.3.4),
  // although the skin lies right behind the bore of a screw boss merged into a corner.
  // A layer is a wall of the shell: a near-vertical face with the outer skin behind
  // it (deeper layers sit further in, so no distance bound).
  auto is_layer_wall = [&](int f) {
    if (ctx.IsFillet(f) || std::abs(ctx.Theta(f) - 90.0) > ctx.params.inclined_angle_deg) {
      return false;
    }
    if (IsEndOfAThinWall(ctx, f, 3.0 * thickness)) return false;
    return s.Outer(ctx.rays.ClosestFace(f, RayDir::kAntiNormal));
  };
  std::set<int> refs;
  for (int f = 0; f < n; ++f) {
    if (!s.Undetermined(f) || ctx.IsFillet(f) || ctx.holes.IsHoleFace(f)) continue;
    for (int a : ctx.across_fillets[f]) {
      if (s.Is(a, FaceType::kInnerWall)) refs.insert(f);
    }
  }
  // A reference face is what a wall stands on (Fig. 1b: the ledge at its foot). A face
  // that is itself a layer of the thin shell (a layer wall with the skin within three
  // thicknesses, as a bottom's in 4.3.2) meets a wall side by side, in a vertical corner
  // (a bore's end wall running past a ledge): it is a layer to test, no reference.
  auto shell_layer = [&](int f) {
    double d = 0;
    ctx.rays.ClosestFace(f, RayDir::kAntiNormal, &d);
    return is_layer_wall(f) && d <= 3.0 * thickness;
  };
  for (auto it = refs.begin(); it != refs.end();) {
    it = shell_layer(*it) ? refs.erase(it) : std::next(it);
  }
  if (refs.empty()) return;
  // (2) asks every sample: an inner face right behind a face means a rib's other side.
  auto inner_behind = [&](int f) {
    for (const RayHit& h : ctx.rays.SampleHits(f, RayDir::kAntiNormal)) {
      if (h.hit() && s.Inner(h.face)) return true;
    }
    return false;
  };
  // A ledge drops convexly to the layer below it, with the skin behind; a rib grid's top
  // touching the walls is a reference face too, but drops mostly to rib sides with the
  // rib's other side behind (2). A piece of a rib side where the rib runs into the wall
  // has the wall behind it: it hangs from the rib's top, no ledge, and is no layer.
  // The rib sides it drops to may be reference faces themselves (a rib running into the
  // wall meets it across the wall-to-floor blend): what lies behind them decides.
  std::set<int> rib_tops;
  for (int r : refs) {
    double drop = 0, to_ribs = 0;
    for (int a : ctx.face(r).adjacent) {
      if (!s.Undetermined(a) || ctx.IsFillet(a)) continue;
      for (int e : ctx.model.EdgesBetween(r, a)) {
        if (ctx.edge(e).convexity != EdgeConvexity::kConvex) continue;
        drop += ctx.edge(e).length;
        if (inner_behind(a)) to_ribs += ctx.edge(e).length;
      }
    }
    if (drop > 0 && to_ribs > 0.5 * drop) rib_tops.insert(r);
  }
  // A grid's top is one plane written in pieces (paper 4.3: "a smooth face is often
  // partitioned into many pieces"): a piece cut off where a rib is buried in a wall corner
  // (a solid triangle between the rib and the corner) drops only to that rib's side, the
  // corner's skin behind it, like a ledge to its layer, yet it is the grid's top.
  for (int r : std::vector<int>(rib_tops.begin(), rib_tops.end())) {
    for (int g : ctx.same_surface[r]) {
      if (refs.count(g)) rib_tops.insert(g);
    }
  }
  double h_r = -std::numeric_limits<double>::infinity();
  for (int f : refs) h_r = std::max(h_r, ctx.face(f).centroid.z);
  // (1) the other undetermined faces, grouped across convex connections.
  std::vector<std::vector<int>> groups;
  std::vector<int> group_of(n, -1);
  for (int seed = 0; seed < n; ++seed) {
    if (!s.Undetermined(seed) || refs.count(seed) || group_of[seed] >= 0 ||
        ctx.holes.IsHoleFace(seed)) {
      continue;
    }
    const int g = static_cast<int>(groups.size());
    groups.push_back({});
    std::vector<int> stack = {seed};
    group_of[seed] = g;
    while (!stack.empty()) {
      const int f = stack.back();
      stack.pop_back();
      groups[g].push_back(f);
      for (int a : ctx.face(f).adjacent) {
        if (group_of[a] >= 0 || !s.Undetermined(a) || refs.count(a) || ctx.holes.IsHoleFace(a)) {
          continue;
        }
        if (!ConnectedConvexly(ctx, f, a)) continue;
        group_of[a] = g;
        stack.push_back(a);
      }
    }
  }
  // Groups qualify outward from the reference faces: the first layer below the wall
  // touches a reference face, the next one touches the first (across fillets), and so
  // on; a rib or boss top hanging off a rib side never joins the chain.
  std::vector<bool> tried(groups.size(), false);
  std::vector<int> step_wall_face(n, 0);
  bool grown = true;
  while (grown) {
    grown = false;
    for (size_t gi = 0; gi < groups.size(); ++gi) {
      if (tried[gi]) continue;
      const auto& g = groups[gi];
      bool linked = false;
      for (int f : g) {
        for (int a : ctx.across_fillets[f]) linked |= refs.count(a) > 0 || step_wall_face[a] != 0;
      }
      if (!linked) continue;
      tried[gi] = true;
      grown = true;
      // (2) the shell behind every face is the outer skin: any inner face right behind
      // means a protrusion (a rib's other side). Asked of every sample, not of a vote:
      // a wall layer has the skin behind each of its points, while a hook or rib that
      // merges into the wall at one end has it behind only that end.
      bool behind_inner = false, has_layer = false;
      for (int f : g) {
        behind_inner = behind_inner || inner_behind(f);
        has_layer = has_layer || is_layer_wall(f);
      }
      if (behind_inner || !has_layer) continue;
      // (3) heights: a step wall lies below the reference faces, (c) "all faces in that
      // group should be lower than the reference faces f_r", each of those it drops from
      // convexly as a layer drops from its ledge, not only below their highest (h_r).
      // A rib standing off a wall (a cap's thread) drops convexly from its top onto its
      // crest and again onto its underside, which meets the wall below: the crest is
      // higher than that reference face, "higher than the neighboring wall faces" (4.3.3).
      double h_g = -std::numeric_limits<double>::infinity();
      double h_low = std::numeric_limits<double>::infinity();
      bool from_ledge = false, from_rib_top = false;
      for (int f : g) {
        h_g = std::max(h_g, ctx.face(f).centroid.z);
        for (int a : ctx.face(f).adjacent) {
          if (refs.count(a) && ConnectedConvexly(ctx, f, a)) {
            h_low = std::min(h_low, ctx.face(a).centroid.z);
            (rib_tops.count(a) ? from_rib_top : from_ledge) = true;
          }
        }
      }
      if (h_g >= h_r || h_g >= h_low || (from_rib_top && !from_ledge)) continue;

      for (int f : g) {
        s.type[f] = FaceType::kInnerStepWall;
        step_wall_face[f] = 1;
      }
    }
  }
  // A reference face between the wall and a step wall below it is the ledge of the
  // multi-layer wall: it belongs to the lower layer (Fig. 1b).
  for (int r : refs) {
    if (!s.Undetermined(r)) continue;
    for (int a : ctx.across_fillets[r]) {
      if (s.Is(a, FaceType::kInnerStepWall) && ctx.face(a).centroid.z < ctx.face(r).centroid.z) {
        s.type[r] = FaceType::kInnerStepWall;
        break;
      }
    }
  }
}

// 4.3.4 Protrusion faces.
void RecognizeProtrusions(InnerState& s) {
  const StageContext& ctx = s.ctx;
  const Model& m = ctx.model;
  auto groups = ConnectedGroups(m, [&](int f) { return s.Undetermined(f); },
                                [](int) { return true; });
  for (const auto& g : groups) {
    std::set<int> members(g.begin(), g.end());
    // (2) the face right behind any member is inner or a hole: a protrusion.
    bool protrusion = false;
    for (int f : g) {
      double d = 0;
      const int fc = ctx.rays.ClosestFace(f, RayDir::kAntiNormal, &d);
      // A blind hole behind (a boss's bore) marks a protrusion; a through hole behind
      // a bottom blend is only an opening in the shell.
      if (fc >= 0 && (s.Inner(fc) || (ctx.holes.IsHoleFace(fc) &&
                                      !ctx.holes.IsThroughHoleFace(fc)))) {
        protrusion = true;
      }
      if (fc >= 0 && LinesASolidCore(s, f, d)) protrusion = true;
      // A boss's side merged into the wall (4.3.1 (3b) dropped it): no wall piece for
      // (k) to take back, the material behind it is the boss's.
      if (s.stands_off[f]) protrusion = true;
    }
    FaceType result = FaceType::kInnerProtrusion;
    if (!protrusion) {
      // (c)-(g) flag k.
      bool k = false;
      if (g.size() < 2) {
        k = true;
      } else {
        // (f)-(g): with several faces that see out, any of them lying next to a bottom
        // (also across a blend, as a corner blend does) sets k.
        bool any_escaping = false;
        for (int f : g) {
          if (ctx.rays.Hits(f, RayDir::kNormal)) continue;
          any_escaping = true;
          for (int a : ctx.across_fillets[f]) k |= s.Is(a, FaceType::kInnerBottom);
          for (int a : ctx.model.VertexNeighbours(f)) k |= s.Is(a, FaceType::kInnerBottom);
        }
        if (!any_escaping) k = true;
      }
      if (k) {
        bool wall_neighbour = false;
        for (int f : g) {
          for (int a : ctx.face(f).adjacent) wall_neighbour |= s.Is(a, FaceType::kInnerWall);
        }
        // (k)-(l): vertical faces next to walls are walls, the rest bottoms.
        for (int f : g) {
          const bool vertical = ctx.Theta(f) > 90.0 - ctx.params.inclined_angle_deg &&
                                ctx.Theta(f) < 90.0 + ctx.params.inclined_angle_deg;
          s.type[f] = (wall_neighbour && vertical) ? FaceType::kInnerWall
                                                    : FaceType::kInnerBottom;
        }
        continue;
      }
    }
    for (int f : g) s.type[f] = result;
  }
}

// 4.3 intro and 4.3.4: a fillet between two inner types takes protrusion, then
// bottom, then wall.
void ApplyFilletPriority(InnerState& s) {
  const StageContext& ctx = s.ctx;
  auto rank = [](FaceType t) {
    switch (t) {
      case FaceType::kInnerProtrusion: return 4;
      case FaceType::kInnerBottom: return 3;
      case FaceType::kInnerStepWall: return 2;
      case FaceType::kInnerWall: return 1;
      default: return 0;
    }
  };
  // A vertex blend may join edge blends that are settled here too: repeat until no
  // type changes (bounded: each pass only follows the joins one step further).
  for (int pass = 0; pass < 8; ++pass) {
    bool changed = false;
    for (int f = 0; f < ctx.FaceCount(); ++f) {
      if (!s.Inner(f) || !ctx.IsFillet(f) || s.Is(f, FaceType::kTransition)) continue;
      // The fillet's own provisional type (4.3.4 groups lone fillets too) yields to the
      // types of the faces it blends.
      int best = 0;
      FaceType best_type = s.type[f].value_or(FaceType::kInnerProtrusion);
      for (int j : ctx.fillets.fillets[ctx.fillets.fillet_of_face[f]].joins) {
        if (!s.Inner(j) || !s.type[j]) continue;
        const int r = rank(*s.type[j]);
        if (r > best) {
          best = r;
          best_type = *s.type[j];
        }
      }
      changed = changed || !s.Is(f, best_type);
      s.type[f] = best_type;
    }
    if (!changed) break;
  }
}

}  // namespace

InnerResult RecognizeInnerFaces(const StageContext& stage_ctx, const SeparationResult& sep,
                                const TransitionResult& transition) {
  // Chamfers read as the blends they stand for (core/fillets.h RecognizeChamferBlends;
  // 4.3 intro: a fillet takes its type from the faces it blends, protrusion > bottom >
  // wall). A part chamfered where another is rounded (the floor's edge, a rib's root up
  // the wall) is the same shell: the chamfer strip at the floor is what the floor's blend
  // would be, bottom (4.3.2 (2)); a rib's root chamfer up a wall is no wall layer but,
  // as a root fillet, the rib's (4.3.3 (1) leaves blends to the priority, and the rib's
  // side sees the wall across it). Only this stage reads them so: holes, separation and
  // the outer faces keep the fillets the model has. Holes' faces stay the holes'.
  std::vector<Fillet> chamfers =
      RecognizeChamferBlends(stage_ctx.model, stage_ctx.fillets, stage_ctx.params);
  chamfers.erase(std::remove_if(chamfers.begin(), chamfers.end(),
                                [&](const Fillet& c) {
                                  return stage_ctx.holes.IsHoleFace(c.face) ||
                                         std::any_of(c.joins.begin(), c.joins.end(),
                                                     [&](int j) {
                                                       return stage_ctx.holes.IsHoleFace(j);
                                                     });
                                }),
                 chamfers.end());
  const FilletSet blends = WithChamferBlends(stage_ctx.fillets, chamfers);
  const std::vector<std::vector<int>> across =
      chamfers.empty() ? std::vector<std::vector<int>>()
                       : NeighboursAcrossFillets(stage_ctx.model, blends);
  const StageContext ctx{stage_ctx.model,
                         chamfers.empty() ? stage_ctx.fillets : blends,
                         stage_ctx.holes,
                         stage_ctx.rays,
                         stage_ctx.params,
                         chamfers.empty() ? stage_ctx.across_fillets : across,
                         stage_ctx.same_surface,
                         stage_ctx.cancelled};
  std::vector<bool> opening = transition.is_opening;
  opening.resize(ctx.FaceCount(), false);
  InnerState s{ctx, sep, opening, Types(ctx.FaceCount()), sep.shell_thickness,
               std::vector<bool>(ctx.FaceCount(), false)};
  for (int f = 0; f < ctx.FaceCount(); ++f) {
    // (Lining faces separation left outside are typed by Recognize, not by this stage.)
    if (transition.is_transition[f] || (opening[f] && s.Inner(f))) {
      s.type[f] = FaceType::kTransition;
    }
  }
  RecognizeWalls(s);
  if (ctx.Cancelled()) return {std::move(s.type)};
  RecognizeBottoms(s);
  RecognizeStepWalls(s);
  RecognizeProtrusions(s);
  ApplyFilletPriority(s);
  return {std::move(s.type)};
}

}  // namespace shellseg
