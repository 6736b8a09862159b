#include "core/transition.h"

#include <algorithm>
#include <cmath>
#include <set>

#include <BRepAdaptor_Curve.hxx>
#include <GeomAbs_CurveType.hxx>
#include <Standard_Failure.hxx>

#include "absl/strings/str_cat.h"
#include "absl/strings/str_join.h"

namespace shellseg {
namespace {

bool IsInner(const SeparationResult& sep, int f) { return sep.side[f] == Side::kInner; }

// Whether face g, tangent to the rim fillets on the parting line, spans the wall's
// thickness from them: a strip about a wall thick across (its area over the length of
// its tangent edges with those fillets within 1.5 t) that those fillets run along (they
// make up a third of its boundary at least, as they line the rim face's outer edge or a
// riser's outer side). A rim face behind an outer rim fillet is such a strip whatever
// its slope: the sloped or curved rim of a non-planar parting line (4.1.5: the parting
// line is a loop, not a plane), facing up within 2 θ_t, and the riser where the rim jumps
// in height, which stands vertical between the two rim levels yet still crosses the wall
// from the outer skin to the inner one (paper 3: a transition face connects to inner and
// outer wall faces). An inner wall or a floor behind a fillet reaches far from it; a
// face that merely touches a fillet at one end is not lined by it.
bool SpansThicknessBehindRimFillets(const StageContext& ctx, const SeparationResult& sep,
                                    int g, const std::vector<bool>& on_parting_line,
                                    const std::set<int>& rim) {
  double tangent_length = 0, perimeter = 0;
  for (int e : ctx.face(g).edges) {
    const EdgeInfo& ei = ctx.edge(e);
    perimeter += ei.length;
    const int other = ei.Other(g);
    if (other < 0 || other == g || ei.convexity != EdgeConvexity::kSmooth) continue;
    if (ctx.IsFillet(other) && on_parting_line[other]) tangent_length += ei.length;
  }
  if (tangent_length <= 0 || tangent_length < perimeter / 3) return false;
  if (ctx.face(g).area / tangent_length > 1.5 * sep.shell_thickness) return false;
  // A rim top faces up: a parting line that slopes along the part rises gently (a few
  // degrees to some 15° on handheld shells), within twice θ_t; steeper up-facing strips
  // are chamfers and ridge sides, which the chamfer and ridge rules read.
  if (ctx.Theta(g) <= 2.0 * ctx.params.inclined_angle_deg) return true;
  // A riser stands within 30° of vertical (a mould shut-off's draft at most).
  if (ctx.Theta(g) < 60.0) return false;
  // Steeper, it is a riser only where it joins two rim levels: an up-facing face of the
  // rim found so far (`rim`), or a fillet onto one, along its foot and another along its
  // top. A narrow inner face hanging from the rim (a wall's strip between fillets, a
  // notch's end standing on a floor or a boss top) has no rim level at its foot.
  if (ctx.Theta(g) > 90.0 + ctx.params.draft_angle_deg) return false;
  const Box3& box = ctx.face(g).box;
  const double reach = 0.25 * box.Size().z;
  auto is_level = [&](int j) {
    return j != g && rim.count(j) > 0 && !ctx.IsFillet(j) &&
           ctx.Theta(j) <= ctx.params.inclined_angle_deg;
  };
  bool foot = false, top = false;
  for (int e : ctx.face(g).edges) {
    const EdgeInfo& ei = ctx.edge(e);
    const int a = ei.Other(g);
    if (a < 0 || a == g || !IsInner(sep, a)) continue;
    bool level = is_level(a);
    if (ctx.IsFillet(a)) {
      for (int j : ctx.fillets.fillets[ctx.fillets.fillet_of_face[a]].joins) {
        level = level || is_level(j);
      }
    }
    if (!level) continue;
    foot = foot || ei.midpoint.z <= box.min.z + reach;
    top = top || ei.midpoint.z >= box.max.z - reach;
  }
  if (!foot || !top) return false;
  // And it crosses the wall: the wall's two skins beside it (directly or across the rim
  // fillets, normals pointing apart), its own normal square to both (it faces along the
  // wall), unlike a wall's strip or a rib's side, which face the way the skins do.
  const Vec3& n_g = ctx.face(g).primary.normal;
  std::vector<int> inner, outer;
  for (int o : ctx.across_fillets[g]) {
    if (o == g || ctx.IsFillet(o) || std::abs(ctx.Theta(o) - 90.0) > 45.0) continue;
    (IsInner(sep, o) ? inner : outer).push_back(o);
  }
  for (int i : inner) {
    for (int o : outer) {
      const Vec3& n_i = ctx.face(i).primary.normal;
      const Vec3& n_o = ctx.face(o).primary.normal;
      if (n_i.Dot(n_o) < -0.5 && std::abs(n_g.Dot(n_i)) < 0.5 && std::abs(n_g.Dot(n_o)) < 0.5) {
        return true;
      }
    }
  }
  return false;
}

// Whether every parting-line edge of the near-vertical inner face f runs along its foot
// (within a quarter of its height of its lowest point) onto an outer face that faces away
// from the opening (θ_f > 90° + θ_t: the outer bottom), so f rises from the outer bottom
// and its top lies elsewhere.
bool MeetsPartingLineOnlyAtItsFoot(const StageContext& ctx, const SeparationResult& sep, int f) {
  const Box3& b = ctx.face(f).box;
  bool any = false;
  for (int e : sep.parting_line) {
    const EdgeInfo& ei = ctx.edge(e);
    if (ei.face0 != f && ei.face1 != f) continue;
    const int g = ei.Other(f);
    if (g < 0 || ei.midpoint.z > b.min.z + 0.25 * b.Size().z) return false;
    if (ctx.Theta(g) <= 90.0 + ctx.params.inclined_angle_deg) return false;
    any = true;
  }
  return any;
}

// Whether the flat face g behind rim fillets is the top skin of a plate rather than a
// rim face: it reaches far from those fillets (its area over the length of its tangent
// edges with them above 1.5 t, as SpansThicknessBehindRimFillets measures a strip), no
// face drops from it convexly (directly or across a convex blend) deeper than 1.5 t, and
// the outer side lies right behind most of it (its rays along -n meet an outer face
// within 1.5 t). A rim face is the wall's end: the inner wall drops from its inner edge
// and the wall runs down behind it, also on a wide rim over a lip (a flange, Fig. 1c).
// A plate with no walls (a knurled disc) has its top over its underside, nothing deeper
// than a dimple sunk into it; 4.2.4's transition is the faces along the thickness
// direction (the plate's edge and its fillets).
bool PlateTopBehindRimFillets(const StageContext& ctx, const SeparationResult& sep, int g,
                              const std::vector<bool>& on_parting_line) {
  const double t = sep.shell_thickness;
  if (t <= 0) return false;
  double tangent_length = 0;
  const double too_deep = ctx.face(g).box.min.z - 1.5 * t;
  auto drops_deep = [&](int a) { return a != g && ctx.face(a).box.min.z < too_deep; };
  for (int e : ctx.face(g).edges) {
    const EdgeInfo& ei = ctx.edge(e);
    const int other = ei.Other(g);
    if (other < 0 || other == g) continue;
    const bool rim_fillet = ctx.IsFillet(other) && on_parting_line[other];
    if (rim_fillet && ei.convexity == EdgeConvexity::kSmooth) tangent_length += ei.length;
    if (rim_fillet || ctx.IsThroughHole(other)) continue;
    if (ei.convexity == EdgeConvexity::kConvex && drops_deep(other)) return false;
    if (ctx.IsFillet(other) && ctx.fillets.Of(other).convex) {
      for (int j : ctx.fillets.Of(other).joins) {
        if (drops_deep(j)) return false;
      }
    }
  }
  if (tangent_length <= 0 || ctx.face(g).area / tangent_length <= 1.5 * t) return false;
  const std::vector<FaceSample>& samples = ctx.face(g).samples;
  double over_outer = 0, total = 0;
  for (size_t k = 0; k < samples.size(); ++k) {
    total += samples[k].weight;
    const RayHit& h = ctx.rays.SampleHit(g, RayDir::kAntiNormal, k);
    if (h.hit() && h.distance <= 1.5 * t && sep.side[h.face] == Side::kOuter) {
      over_outer += samples[k].weight;
    }
  }
  return total > 0 && over_outer > 0.5 * total;
}

// Faces of a simple transition: G_dtr plus the fillets that blend them (4.2.4), and
// the across-thickness face behind a fillet that alone touches the parting line.
std::set<int> SimpleTransitionFaces(const StageContext& ctx, const SeparationResult& sep,
                                    const std::vector<int>& g_dtr,
                                    const std::vector<bool>& on_parting_line) {
  std::set<int> t(g_dtr.begin(), g_dtr.end());
  // The rim behind an outer rim fillet lies at the rim's height: a floor deep below the
  // parting line's top that a floor fillet running out at an open side touches is not it.
  double pl_top = -std::numeric_limits<double>::infinity();
  for (int e : sep.parting_line) pl_top = std::max(pl_top, ctx.edge(e).midpoint.z);
  const double deep_below = pl_top - 0.25 * ctx.model.box().Size().z;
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
                   ((ctx.Theta(g) <= ctx.params.inclined_angle_deg &&
                     !PlateTopBehindRimFillets(ctx, sep, g, on_parting_line)) ||
                    SpansThicknessBehindRimFillets(ctx, sep, g, on_parting_line, t)) &&
                   AnyEdgeBetween(ctx.model, f, g, EdgeConvexity::kSmooth)) {
          add = ctx.face(g).box.max.z > deep_below;  // rim face behind the outer rim fillet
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

bool FacingUp(const StageContext& ctx, int f) {
  return ctx.Theta(f) <= ctx.params.draft_angle_deg + 1e-9;
}

// 4.2.1 Open step: inner faces parallel to the top bounding plane and higher than
// every such face of G_dtr (G_ut); their neighbours that see the bounding box (G_out)
// must all touch G_dtr, those that see inner faces (G_in) must not.
bool DetectOpenStep(const StageContext& ctx, const SeparationResult& sep,
                    const std::vector<int>& g_dtr, std::set<int>* faces,
                    std::vector<std::string>* notes) {
  const double ztop = ctx.model.box().max.z;
  double d_min = std::numeric_limits<double>::infinity();
  for (int f : g_dtr) {
    if (FacingUp(ctx, f)) d_min = std::min(d_min, ztop - ctx.face(f).primary.point.z);
  }
  if (!std::isfinite(d_min)) {
    notes->push_back("open step: no up-facing face on the parting line");
    return false;
  }
  const double tol = 1e-4 * ctx.model.Diagonal();
  std::set<int> dtr(g_dtr.begin(), g_dtr.end());
  std::vector<int> g_ut;
  for (int f = 0; f < ctx.FaceCount(); ++f) {
    if (!IsInner(sep, f) || dtr.count(f) || !FacingUp(ctx, f)) continue;
    if (ztop - ctx.face(f).primary.point.z < d_min - tol) g_ut.push_back(f);
  }
  if (g_ut.empty()) {
    notes->push_back("open step: G_ut empty");
    return false;  // (a)
  }
  std::set<int> ut(g_ut.begin(), g_ut.end()), g_out, g_in;
  // Which way a neighbour faces: towards the cavity (G_in) or away from it (G_out).
  // The paper asks whether its normal line reaches the bounding box; a tongue's inner
  // face standing above the lowered rim opposite sees out over it, so the test here is
  // whether the normal points at the cavity's centre (the up-facing inner faces).
  Vec3 centre;
  double weight = 0;
  for (int f = 0; f < ctx.FaceCount(); ++f) {
    if (IsInner(sep, f) && FacingUp(ctx, f)) {
      centre = centre + ctx.face(f).centroid * ctx.face(f).area;
      weight += ctx.face(f).area;
    }
  }
  if (weight > 0) centre = centre * (1.0 / weight);
  // f's neighbours, and the faces an edge blend next to f joins f to: a tongue's riser
  // usually meets its top through a small blend. (Not every face a vertex blend at the
  // tongue's end touches: the inner wall below is no neighbour of the tongue's top.)
  auto blended_neighbours = [&](int f) {
    std::set<int> out(ctx.face(f).adjacent.begin(), ctx.face(f).adjacent.end());
    for (int a : ctx.face(f).adjacent) {
      if (!ctx.IsFillet(a) || ctx.fillets.Of(a).vertex_blend) continue;
      const std::vector<int>& joins = ctx.fillets.Of(a).joins;
      if (std::find(joins.begin(), joins.end(), f) == joins.end()) continue;
      for (int j : joins) {
        if (j != f) out.insert(j);
      }
    }
    return out;
  };
  for (int f : g_ut) {
    for (int n : blended_neighbours(f)) {
      // Fillets are judged by the faces they blend, not on their own: the inner
      // corner fillets under a tongue that ends inside them touch G_dtr too.
      if (ut.count(n) || ctx.IsThroughHole(n) || ctx.IsFillet(n) || FacingUp(ctx, n)) continue;
      const FaceSample& p = ctx.face(n).primary;
      Vec3 to_centre = centre - p.point;
      to_centre.z = 0;
      Vec3 horizontal = p.normal;
      horizontal.z = 0;
      if (horizontal.Dot(to_centre) > 0) {
        g_in.insert(n);
      } else {
        g_out.insert(n);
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
  if (g_out.empty()) {
    notes->push_back("open step: G_ut has no neighbour seeing the bounding box");
    return false;
  }
  for (int f : g_out) {
    if (!touches_dtr(f)) {
      notes->push_back(absl::StrCat("open step: G_out face ", f, " does not touch G_dtr"));
      return false;
    }
  }
  // G_ut are upper transition faces, the rim's own (3, Fig. 2c): a step's upper face
  // meets the inner wall, which runs down below the parting line's faces (a tongue's
  // inner face split from it at the rim's height is a piece of its surface). When no
  // G_in face does, G_ut holds only the tops of features standing on the rim (a lid's
  // snap hooks and locating pins, seen past their ramps and chamfers).
  double dtr_top = -std::numeric_limits<double>::infinity();
  for (int f : g_dtr) {
    if (FacingUp(ctx, f)) dtr_top = std::max(dtr_top, ctx.face(f).box.max.z);
  }
  auto reaches_below = [&](int f) { return ctx.face(f).box.min.z < dtr_top - tol; };
  bool on_the_wall = false;
  for (int f : g_in) {
    on_the_wall = on_the_wall || reaches_below(f) ||
                  std::any_of(ctx.same_surface[f].begin(), ctx.same_surface[f].end(),
                              reaches_below);
  }
  if (!on_the_wall) {
    notes->push_back("open step: G_in stands wholly above the rim (features on it)");
    return false;
  }
  // A face of the inner wall itself (it runs down into the cavity, far below the rim)
  // meets G_dtr where the tongue ends and the rim drops to a simple transition beyond:
  // that is the open step's "sudden jump" (Fig. 2c), whether the tongue ends on a flat
  // wall or inside a vertical corner round. A ridge's or a step's inner face stands on
  // the rim, not below it, and is still held to (b).
  double dtr_bottom = std::numeric_limits<double>::infinity();
  for (int f : g_dtr) dtr_bottom = std::min(dtr_bottom, ctx.face(f).box.min.z);
  const double wall_depth = 3.0 * sep.shell_thickness;
  auto inner_wall = [&](int f) { return ctx.face(f).box.min.z < dtr_bottom - wall_depth; };
  for (int f : g_in) {
    if (inner_wall(f)) continue;
    if (touches_dtr(f) && !dtr.count(f)) {
      notes->push_back(absl::StrCat("open step: G_in face ", f, " touches G_dtr"));
      return false;
    }
  }
  // "A sudden jump to become a simple transition in some regions" (3, Fig. 2c): some
  // up-facing face of G_dtr meets the inner wall directly. A step running all round
  // (every lower face meets a riser) is the step type, settled later.
  // The simple region is the step's lower level running on past the tongue's end: an
  // up-facing face of G_dtr that a G_out face stands on, or one joined to it through
  // up-facing faces of G_dtr (or pieces of its surface). A notch cut down through a
  // stepped rim has a floor of G_dtr meeting the inner wall too, but it lies below the
  // level, beyond the notch's sides: a detail of the step, which runs all round.
  std::set<int> level;
  std::vector<int> stack;
  for (int f : g_dtr) {
    if (!FacingUp(ctx, f)) continue;
    for (int a : ctx.across_fillets[f]) {
      if (g_out.count(a) && level.insert(f).second) stack.push_back(f);
    }
  }
  while (!stack.empty()) {
    const int f = stack.back();
    stack.pop_back();
    for (const std::vector<int>* next : {&ctx.across_fillets[f], &ctx.same_surface[f]}) {
      for (int a : *next) {
        if (dtr.count(a) && FacingUp(ctx, a) && level.insert(a).second) stack.push_back(a);
      }
    }
  }
  bool simple_somewhere = false;
  for (int f : g_dtr) {
    if (!FacingUp(ctx, f) || !level.count(f)) continue;
    for (int a : ctx.across_fillets[f]) {
      if (!IsInner(sep, a) || ctx.IsFillet(a) || dtr.count(a) || ut.count(a) || g_out.count(a)) {
        continue;
      }
      if (ctx.Theta(a) > 90.0 - ctx.params.inclined_angle_deg) simple_somewhere = true;
    }
  }
  if (!simple_somewhere) {
    notes->push_back("open step: the step runs all round (no simple region)");
    return false;
  }
  faces->insert(g_dtr.begin(), g_dtr.end());
  faces->insert(g_out.begin(), g_out.end());
  faces->insert(g_ut.begin(), g_ut.end());
  // The blends among them are transition faces too (4.2.4), vertex blends included.
  for (bool grown = true; grown;) {
    grown = false;
    for (int f = 0; f < ctx.FaceCount(); ++f) {
      if (faces->count(f) || !IsInner(sep, f) || !ctx.IsFillet(f)) continue;
      const std::vector<int>& joins = ctx.fillets.Of(f).joins;
      bool all_in = !joins.empty();
      for (int j : joins) all_in = all_in && faces->count(j) > 0;
      if (all_in) {
        faces->insert(f);
        grown = true;
      }
    }
  }
  return true;
}

// The rim zone: the inner faces reachable from G_dtr through up-facing faces, short
// near-vertical faces (risers, ridge and groove sides: lower than d_w) and fillets, all
// within d_w of the parting line's height. The inner walls (tall) bound it. The ridge
// and step types are read off the cross-section this zone describes (4.2.2, 4.2.3).
std::set<int> RimZone(const StageContext& ctx, const SeparationResult& sep,
                      const std::vector<int>& g_dtr, const std::vector<bool>& exposed_floor) {
  // d_w bounds the rim's features in millimetres; on a shallow part (a knob, a lid)
  // that reaches down to the floor, so the zone is also held to a quarter of the part's
  // height, never less than one and a half wall thicknesses (a rim riser or ridge is
  // about a wall thick).
  // The thickness estimate can exceed that on a shallow tray with a wide rim; the zone
  // then still stops at 40 % of the height, short of the floor.
  const double height = ctx.model.box().Size().z;
  const double d_w =
      std::min({ctx.params.ridge_max_width_mm, 0.4 * height,
                std::max(0.25 * height, 1.5 * sep.shell_thickness)});
  // The rim's height band: from the top of the parting line down to where most of its
  // length runs (the length-weighted 10 % quantile), so that the few edges that run down
  // a slot cut through the wall to the floor do not pull the whole floor into the zone.
  double z_hi = -std::numeric_limits<double>::infinity(), total = 0;
  std::vector<std::pair<double, double>> z_len;  // (midpoint z, length)
  for (int e : sep.parting_line) {
    z_hi = std::max(z_hi, ctx.edge(e).midpoint.z);
    z_len.push_back({ctx.edge(e).midpoint.z, ctx.edge(e).length});
    total += ctx.edge(e).length;
  }
  std::sort(z_len.begin(), z_len.end());
  double z_lo = z_len.empty() ? z_hi : z_len.front().first, run = 0;
  for (const auto& [z, len] : z_len) {
    run += len;
    z_lo = z;
    if (run >= 0.1 * total) break;
  }
  // Rim features also lie within a ridge width of the parting line across: the tops of
  // ribs and bosses at rim height further in (a shallow tray) are no part of the rim.
  // The parting line as a polyline in plan: vertex, midpoint, vertex per straight or
  // short edge; a long curved edge sampled every half ridge width (a flange's round rim,
  // one arc most of the way round: its two chords run a third of the radius inside it).
  std::vector<std::pair<Vec3, Vec3>> segments;
  for (int e : sep.parting_line) {
    const EdgeInfo& ei = ctx.edge(e);
    const Vec3 mid = ei.midpoint;
    const Vec3 a = ei.vertex0 >= 0 ? ctx.model.vertex(ei.vertex0) : mid;
    const Vec3 b = ei.vertex1 >= 0 ? ctx.model.vertex(ei.vertex1) : mid;
    const int pieces = static_cast<int>(
        std::min(64.0, std::ceil(ei.length / (0.5 * ctx.params.ridge_max_width_mm))));
    if (pieces > 2) {
      try {
        BRepAdaptor_Curve curve(ctx.model.occ_edge(e));
        if (curve.GetType() != GeomAbs_Line) {
          const double t0 = curve.FirstParameter(), t1 = curve.LastParameter();
          Vec3 prev;
          for (int i = 0; i <= pieces; ++i) {
            const gp_Pnt p = curve.Value(t0 + (t1 - t0) * i / pieces);
            const Vec3 q{p.X(), p.Y(), p.Z()};
            if (i > 0) segments.push_back({prev, q});
            prev = q;
          }
          continue;
        }
      } catch (const Standard_Failure&) {
        // fall back to the chords below
      }
    }
    segments.push_back({a, mid});
    segments.push_back({mid, b});
  }
  // The plan distance from p to the parting line, as far as the rule below reads it:
  // within `across` (0), within 3 `across` (1) or farther (2). The distance is the
  // smallest over the segments, so the scan stops at the first segment within `across`.
  const double across = ctx.params.ridge_max_width_mm;
  auto plan_band = [&](const Vec3& p) {
    bool within_three = false;
    for (const auto& [a, b] : segments) {
      const double ux = b.x - a.x, uy = b.y - a.y;
      const double len2 = ux * ux + uy * uy;
      double t = len2 > 0 ? ((p.x - a.x) * ux + (p.y - a.y) * uy) / len2 : 0.0;
      t = std::clamp(t, 0.0, 1.0);
      const double dx = p.x - (a.x + t * ux), dy = p.y - (a.y + t * uy);
      const double d = std::sqrt(dx * dx + dy * dy);
      if (d <= across) return 0;
      within_three = within_three || d <= 3 * across;
    }
    return within_three ? 1 : 2;
  };
  // Memoised: a face is met from each zone face next to it.
  std::vector<signed char> near(ctx.FaceCount(), -1);
  // A rim feature lies along the parting line as a whole: most of its samples within a
  // ridge width of it, none far off. A tray's floor reaches the parting line only at its
  // edges.
  auto near_parting_line = [&](int f) {
    if (near[f] < 0) {
      int close = 0;
      bool far_off = false;
      const std::vector<FaceSample>& samples = ctx.face(f).samples;
      for (const FaceSample& smp : samples) {
        const int band = plan_band(smp.point);
        close += band == 0 ? 1 : 0;
        // One sample beyond 3 `across` settles it.
        if (band == 2) {
          far_off = true;
          break;
        }
      }
      near[f] = (!far_off && 2 * close >= static_cast<int>(samples.size()) && close > 0) ? 1 : 0;
    }
    return near[f] == 1;
  };
  std::set<int> zone(g_dtr.begin(), g_dtr.end());
  std::vector<int> stack(g_dtr.begin(), g_dtr.end());
  while (!stack.empty()) {
    const int f = stack.back();
    stack.pop_back();
    for (int n : ctx.face(f).adjacent) {
      if (zone.count(n) || !IsInner(sep, n) || ctx.IsThroughHole(n) || exposed_floor[n]) continue;
      const Box3& b = ctx.face(n).box;
      if (b.min.z < z_lo - d_w || b.max.z > z_hi + d_w) continue;
      if (!near_parting_line(n)) continue;
      const bool up = ctx.Theta(n) <= ctx.params.inclined_angle_deg;
      const bool short_side = b.Size().z < d_w;
      if (!(up || short_side || ctx.IsFillet(n))) continue;
      if (!up && !short_side) continue;  // tall fillets run down the inner corners
      zone.insert(n);
      stack.push_back(n);
    }
  }
  return zone;
}

// Mean horizontal length of a near-vertical face: its area over its height (its plan
// box would count the lean of a tall drafted face as length).
double HorizontalRun(const FaceInfo& f) {
  return f.area / std::max(f.box.Size().z, 1e-9);
}

struct RimSides {
  std::vector<std::pair<int, int>> back_to_back;  // ridge sides (material between)
  std::vector<std::pair<int, int>> face_to_face;  // groove sides (air between)
  bool too_wide = false;                          // a pair at or beyond d_w
};

// Pairs of parallel, opposite, near-vertical faces of the zone (4.2.2 (a), 4.2.3 (a)).
// Ridge and groove sides run along the rim; the two sides of a notch cut down through
// the wall face each other across it too, but each is only about a wall thickness long
// in plan: sides shorter than `min_run` are left out.
RimSides PairSides(const StageContext& ctx, const std::set<int>& zone, double min_run) {
  std::vector<int> sides;
  for (int f : zone) {
    if (!ctx.IsFillet(f) && std::abs(ctx.Theta(f) - 90.0) <= ctx.params.inclined_angle_deg &&
        HorizontalRun(ctx.face(f)) >= min_run) {
      sides.push_back(f);
    }
  }
  RimSides r;
  // Each side pairs with its nearest opposite side across the rim (the other side of
  // the same cross-section); the paper's distance check is over those pairs.
  std::set<std::pair<int, int>> seen;
  for (int a_face : sides) {
    const FaceInfo& a = ctx.face(a_face);
    int best = -1;
    double best_d = std::numeric_limits<double>::infinity();
    for (int b_face : sides) {
      if (b_face == a_face) continue;
      const FaceInfo& b = ctx.face(b_face);
      if (a.primary.normal.Dot(b.primary.normal) > -0.9) continue;
      const Vec3 ab = b.primary.point - a.primary.point;
      const Vec3 lateral = ab - a.primary.normal * ab.Dot(a.primary.normal);
      if (lateral.Norm() > 0.5 * std::max(a.box.Diagonal(), b.box.Diagonal())) continue;
      const double d = SeparationAlong(a, b);
      if (d < best_d) best_d = d, best = b_face;
    }
    if (best < 0) continue;
    if (best_d >= ctx.params.ridge_max_width_mm) {
      r.too_wide = true;
      continue;
    }
    const auto key = std::minmax(a_face, best);
    if (!seen.insert(key).second) continue;
    const Vec3 ab = ctx.face(best).primary.point - a.primary.point;
    if (ab.Dot(a.primary.normal) < 0) {
      r.back_to_back.push_back(key);
    } else {
      r.face_to_face.push_back(key);
    }
  }
  return r;
}

// A side that stands on an up-facing face (concave at its foot), e.g. a ridge side on
// its ledge; a groove side whose top meets an up-facing land convexly.
bool HasUpFacingNeighbour(const StageContext& ctx, const std::set<int>& zone, int side,
                          bool below, bool concave) {
  const Model& m = ctx.model;
  for (int n : ctx.across_fillets[side]) {
    if (!zone.count(n) || ctx.IsFillet(n) || !FacingUp(ctx, n)) continue;
    // Where the ledge meets the side (their edge, or the side's edge onto a fillet
    // joining them): a local height, unlike the ledge's own centroid, which may lie
    // across the part, where a tilt of a degree (an opening direction found on a turned
    // part) lifts it by more than a low tongue's height. It is compared with the side's
    // other edges, mid-edge heights too: on a parting line curved along the rim (4.1.5:
    // a loop, not a plane) the side's centroid sags below the middle of its edges by
    // more than a tongue is high.
    double nz = 0, along = 0, oz = 0, other = 0;
    for (int e : m.face(side).edges) {
      const EdgeInfo& ei = m.edge(e);
      if (ei.is_seam || ei.face1 < 0) continue;
      const int o = ei.Other(side);
      bool meets = o == n;
      if (!meets && ctx.IsFillet(o)) {
        const std::vector<int>& joins = ctx.fillets.Of(o).joins;
        meets = std::find(joins.begin(), joins.end(), n) != joins.end();
      }
      (meets ? nz : oz) += ei.midpoint.z * ei.length;
      (meets ? along : other) += ei.length;
    }
    nz = along > 0 ? nz / along : ctx.face(n).primary.point.z;
    const double sz = other > 0 ? oz / other : ctx.face(side).centroid.z;
    if (below != (nz < sz)) continue;
    const bool c = concave ? !ConnectedConvexly(ctx, side, n) : !ConnectedConcavely(ctx, side, n);
    if (c) return true;
  }
  return false;
}

// 4.2.2 Extruded ridge: a narrow convex ridge standing on the rim (back-to-back sides
// closer than d_w, each standing on a ledge).
bool DetectExtrudedRidge(const StageContext& ctx, const std::set<int>& zone,
                         const RimSides& sides) {
  if (sides.back_to_back.empty()) return false;
  for (const auto& [a, b] : sides.back_to_back) {
    if (!HasUpFacingNeighbour(ctx, zone, a, /*below=*/true, /*concave=*/true) ||
        !HasUpFacingNeighbour(ctx, zone, b, true, true)) {
      return false;
    }
  }
  return true;
}

// 4.2.3 Depressed ridge: a groove in the rim (face-to-face sides closer than d_w whose
// tops meet the lands).
bool DetectDepressedRidge(const StageContext& ctx, const std::set<int>& zone,
                          const RimSides& sides) {
  if (sides.face_to_face.empty()) return false;
  for (const auto& [a, b] : sides.face_to_face) {
    if (!HasUpFacingNeighbour(ctx, zone, a, /*below=*/false, /*concave=*/false) ||
        !HasUpFacingNeighbour(ctx, zone, b, false, false)) {
      return false;
    }
  }
  return true;
}

// Step (Fig. 2b) with the lower face on the inside (a rebate): a short riser facing the
// cavity between an upper rim face (convex at its top) and a lower one (concave at its
// foot). The outward step, whose riser is an outer face, is settled in 4.4.3.1.
// Whether face f runs on smoothly into a face reaching more than `t` below f's foot. A
// step's riser stands on its ledge all along (Fig. 2b): the faces it runs on into (the
// next riser, the riser's corner round) end at the ledge too. The strip of an inner
// corner's round left above a screw boss merged into the corner runs on into the inner
// walls, which go on down past the boss top to the floor: that top is no step's ledge.
bool RunsOnPastItsFoot(const StageContext& ctx, int f, double t) {
  const double foot = ctx.face(f).box.min.z;
  for (int e : ctx.face(f).edges) {
    const EdgeInfo& ei = ctx.edge(e);
    if (ei.is_seam || ei.face1 < 0 || ei.convexity != EdgeConvexity::kSmooth) continue;
    if (ctx.face(ei.Other(f)).box.min.z < foot - t) return true;
  }
  return false;
}

bool DetectInwardStep(const StageContext& ctx, const SeparationResult& sep,
                      const std::set<int>& zone) {
  // A step's riser runs along the rim. The side of a notch cut down through the wall
  // (a cable slot) has the same up-facing faces above and below it but crosses the
  // wall: it is about a wall thickness long in plan, a riser many times that.
  // Nor is a riser a tenth of the wall thickness or less a step (a tenth of a millimetre
  // left between a tray's floor and its open end's edge strip): a step's two rim faces
  // differ by about a wall thickness.
  const double t = sep.shell_thickness;
  const double min_run = 3.0 * t;
  // And the step runs along the rim (Fig. 2b): its risers together follow a tenth of
  // the parting line at least. Ledges in the corners a few millimetres below the rim
  // (the tops of screw bosses merged into the walls, under the fillet strip left above
  // them) are protrusions' tops, not a step.
  double pl_length = 0;
  for (int e : sep.parting_line) pl_length += ctx.edge(e).length;
  double riser_run = 0;
  for (int f : zone) {
    if (ctx.IsFillet(f) || std::abs(ctx.Theta(f) - 90.0) > ctx.params.inclined_angle_deg) {
      continue;
    }
    if (HorizontalRun(ctx.face(f)) < min_run || ctx.face(f).box.Size().z < 0.1 * t) continue;
    if (RunsOnPastItsFoot(ctx, f, t)) continue;
    if (HasUpFacingNeighbour(ctx, zone, f, /*below=*/false, /*concave=*/false) &&
        HasUpFacingNeighbour(ctx, zone, f, /*below=*/true, /*concave=*/true)) {
      riser_run += HorizontalRun(ctx.face(f));
    }
  }
  return riser_run > 0 && riser_run >= 0.1 * pl_length;
}


// The least and greatest depth of face f's samples, and of its edges' midpoints when
// `with_edges` (a narrow face's samples may all sit along its middle).
struct DepthRange {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  double Extent() const { return hi >= lo ? hi - lo : 0.0; }
};
template <typename Depth>
DepthRange DepthRangeOf(const StageContext& ctx, int f, const Depth& depth, bool with_edges) {
  DepthRange r;
  auto take = [&](const Vec3& p) {
    r.lo = std::min(r.lo, depth(p));
    r.hi = std::max(r.hi, depth(p));
  };
  for (const FaceSample& q : ctx.face(f).samples) take(q.point);
  if (with_edges) {
    for (int e : ctx.face(f).edges) take(ctx.edge(e).midpoint);
  }
  return r;
}

// The sample of f nearest p (its normal stands for the face's normal there).
const FaceSample& NearestSample(const FaceInfo& f, const Vec3& p) {
  const FaceSample* best = &f.primary;
  double best_d = (f.primary.point - p).Norm();
  for (const FaceSample& s : f.samples) {
    const double d = (s.point - p).Norm();
    if (d < best_d) {
      best_d = d;
      best = &s;
    }
  }
  return *best;
}

// The direction least along the normals of the faces on `loop` that stand within 30° of
// square to `guess` all over: the smallest eigenvector of their normals' second moment, found by
// power iteration on (trace - M) from `guess` (so a lining of one flat side keeps the
// guess's part across it). Returns `guess` when no face qualifies.
Vec3 AxisAcross(const StageContext& ctx, const std::vector<int>& loop, const Vec3& guess) {
  std::set<int> sides;
  for (int e : loop) {
    for (int f : {ctx.edge(e).face0, ctx.edge(e).face1}) {
      // Not a blend: a round of the edge leans into the skin, unevenly sampled round a ring.
      if (f < 0 || ctx.IsFillet(f)) continue;
      // The whole face stands across.
      bool across = true;
      for (const FaceSample& q : ctx.face(f).samples) across &= std::abs(q.normal.Dot(guess)) <= 0.5;
      if (across) sides.insert(f);
    }
  }
  // Twice: the samples standing straight across the first estimate (within about 15°;
  // drafted sides pass, a round's samples lean towards the skin, unevenly round a ring),
  // then within about 6° of the second.
  Vec3 v = guess;
  for (double across : {0.25, 0.1}) {
    double m[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
    double trace = 0;
    for (int f : sides) {
      for (const FaceSample& q : ctx.face(f).samples) {
        if (std::abs(q.normal.Dot(v)) > across) continue;
        const double w = q.weight * ctx.face(f).area;
        for (int i = 0; i < 3; ++i) {
          for (int j = 0; j < 3; ++j) m[i][j] += w * q.normal[i] * q.normal[j];
        }
        trace += w;
      }
    }
    if (trace <= 0) break;
    Vec3 u = v;
    for (int it = 0; it < 30; ++it) {
      const Vec3 next{trace * u.x - (m[0][0] * u.x + m[0][1] * u.y + m[0][2] * u.z),
                      trace * u.y - (m[1][0] * u.x + m[1][1] * u.y + m[1][2] * u.z),
                      trace * u.z - (m[2][0] * u.x + m[2][1] * u.y + m[2][2] * u.z)};
      if (next.Norm() < 1e-12) break;
      u = next.Normalized();
    }
    v = u.Dot(guess) >= 0 ? u : -u;
  }
  return v;
}

}  // namespace

std::vector<bool> LargeOpeningFaces(const StageContext& ctx, const SeparationResult& sep,
                                    std::vector<std::string>* notes) {
  const int n = ctx.FaceCount();
  std::vector<bool> opening(n, false);
  if (sep.loops.size() < 2) return opening;
  const double shell_t = sep.shell_thickness;
  const double tol = 1e-4 * ctx.model.Diagonal();
  const double parallel_cos = std::cos(ctx.params.inclined_angle_deg * M_PI / 180.0);
  // A face's mean normal: one loop edge may be a whole circle (a ball hole's lining in
  // one face), whose one midpoint sees one side of a chamfer ring.
  auto mean_normal = [&](int f) {
    Vec3 mean{0, 0, 0};
    for (const FaceSample& q : ctx.face(f).samples) mean = mean + q.normal * q.weight;
    return mean;
  };
  auto rejected = [&](size_t li, const char* why) {
    if (notes != nullptr) notes->push_back(absl::StrCat("loop ", li, " is no opening: ", why));
  };
  for (size_t li = 0; li < sep.loops.size(); ++li) {
    if (static_cast<int>(li) == sep.parting_loop) continue;
    if (!sep.loop_closed[li]) {
      rejected(li, "not closed");
      continue;
    }
    const std::vector<int>& loop = sep.loops[li];
    // The outer skin at the opening: its normal along the loop, and a point on the loop;
    // depth is measured from that skin into the material. Separation may leave part of
    // the lining outside (a wall window's top faces down): the skin outweighs it by area,
    // and outer faces far from the first estimate's direction (beyond 53°: not the skin,
    // nor a 45° chamfer ring round it) are left out of the second.
    std::set<int> loop_outer;
    Vec3 origin{0, 0, 0};
    double length = 0;
    for (int e : loop) {
      const EdgeInfo& ei = ctx.edge(e);
      for (int f : {ei.face0, ei.face1}) {
        if (f >= 0 && sep.side[f] == Side::kOuter) loop_outer.insert(f);
      }
      origin = origin + ei.midpoint * ei.length;
      length += ei.length;
    }
    if (length <= 0) continue;
    origin = origin * (1.0 / length);
    Vec3 normal{0, 0, 0};
    // An outer face on the loop that is the skin (or a 45° chamfer ring round the opening)
    // by the current estimate of the skin's direction, not a lining face left outside.
    auto skin_face = [&](int f) { return mean_normal(f).Normalized().Dot(normal) >= 0.6; };
    for (int pass = 0; pass < 2; ++pass) {
      Vec3 sum{0, 0, 0};
      for (int e : loop) {
        const EdgeInfo& ei = ctx.edge(e);
        for (int f : {ei.face0, ei.face1}) {
          if (f < 0 || sep.side[f] != Side::kOuter) continue;
          if (pass == 1 && !skin_face(f)) continue;
          sum = sum + mean_normal(f) * (ei.length * ctx.face(f).area);
        }
      }
      if (sum.Norm() < 1e-9) break;
      normal = sum.Normalized();
    }
    if (normal.Norm() < 0.5) {
      rejected(li, "no outer skin on it");
      continue;
    }
    // The skin's own faces give that direction only roughly (a chamfer ring's few
    // samples do not quite cancel). The opening's sides are square to it: take the
    // direction least along their normals (the axis of a bore or slot) near the first.
    normal = AxisAcross(ctx, loop, normal);
    // Depth counts from the outer skin: the loop's edges on it (a wall window's loop
    // also runs round the inner edge where separation left the window's top outside).
    {
      Vec3 on_skin{0, 0, 0};
      double skin_length = 0;
      for (int e : loop) {
        const EdgeInfo& ei = ctx.edge(e);
        for (int f : {ei.face0, ei.face1}) {
          if (f >= 0 && sep.side[f] == Side::kOuter && skin_face(f)) {
            on_skin = on_skin + ei.midpoint * ei.length;
            skin_length += ei.length;
            break;
          }
        }
      }
      if (skin_length > 0) origin = on_skin * (1.0 / skin_length);
    }
    // The shell's thickness at this opening: how far the outer skin on the loop sees the
    // inner side straight behind it (the part-wide estimate mixes in ribs and bosses,
    // which only ever add to it: the least distance).
    double t = shell_t;
    for (int f : loop_outer) {
      if (!skin_face(f)) continue;
      for (const RayHit& h : ctx.rays.SampleHits(f, RayDir::kAntiNormal)) {
        if (h.hit() && h.distance > tol && IsInner(sep, h.face)) t = std::min(t, h.distance);
      }
    }
    auto depth = [&](const Vec3& p) { return (origin - p).Dot(normal); };
    // A through opening is a closed loop lying in its skin: across it the loop's depth
    // varies by a shell thickness at most, or by the sag of a curved skin over the loop's
    // width. A loop round a notch that runs from the bottom up a wall, or round tabs
    // along a lip, climbs far more.
    Box3 span;
    double shallowest = std::numeric_limits<double>::infinity(), deepest = -shallowest;
    for (int e : loop) {
      const Vec3& m = ctx.edge(e).midpoint;
      span.Add(m);
      shallowest = std::min(shallowest, depth(m));
      deepest = std::max(deepest, depth(m));
    }
    if (deepest - shallowest > std::max(t, 0.15 * span.Diagonal())) {
      rejected(li, "not flat in the skin");
      continue;
    }
    // The lining: the faces on the loop standing across the skin (within 30° of square to
    // it where they meet the loop), on whichever side separation put them. It must run
    // along nearly all of the loop: a loop round the corner of a bottom and a wall
    // averages their normals, and the floor it passes meets that average at 45°.
    std::set<int> lining;
    double lined = 0;
    for (int e : loop) {
      const EdgeInfo& ei = ctx.edge(e);
      bool square = false;
      for (int f : {ei.face0, ei.face1}) {
        if (f < 0 || ctx.IsThroughHole(f)) continue;
        // A round of the opening's edge meets the skin tangentially, a chamfer at 45°:
        // square to it only at their other side. A chamfer is a strip no deeper than the
        // shell (the floor a loop round a bottom-and-wall corner meets at 45° is wide).
        const double slope = std::abs(NearestSample(ctx.face(f), ei.midpoint).normal.Dot(normal));
        const bool edge_round = ei.convexity == EdgeConvexity::kSmooth && ctx.IsFillet(f);
        const bool edge_chamfer = slope <= 0.8 && DepthRangeOf(ctx, f, depth, false).Extent() <= t + tol;
        if (edge_round || edge_chamfer || slope <= 0.5) {
          lining.insert(f);
          square = true;
        }
      }
      if (square) lined += ei.length;
    }
    if (lined < 0.9 * length) {
      rejected(li, "no lining square to the skin along it");
      continue;
    }
    // 4.1 assumes a shell with a bottom, so a second loop is a hole through it. A part
    // open at both ends (a sleeve, a tube on a collar) has none: the cavity is the bore,
    // and the loop round its far end is lined by the bore's walls, which run on up to the
    // rim (on the parting line, or joined to a rim face on it). A window's lining spans
    // the shell's thickness and ends at the floor; a lining face reaching far deeper and
    // up to the rim is the shell's inner wall (3), not an opening's lining.
    std::set<int> on_parting_line;
    for (int e : sep.parting_line) {
      const EdgeInfo& ei = ctx.edge(e);
      for (int f : {ei.face0, ei.face1}) {
        if (f >= 0) on_parting_line.insert(f);
      }
    }
    // The rim's depth where a face meets it: the parting-line edges of the face itself
    // or of an inner face next to it (the rim face); the lining face must run that deep.
    const std::set<int> parting_edges(sep.parting_line.begin(), sep.parting_line.end());
    auto pl_edge_depth = [&](int face, double* deepest_pl) {
      for (int e : ctx.face(face).edges) {
        if (parting_edges.count(e)) {
          *deepest_pl = std::max(*deepest_pl, depth(ctx.edge(e).midpoint));
        }
      }
    };
    // ...and the part is a tube along the axis, not a plate: the lining runs over half
    // the part's extent along it. Most of the loop is lined so (keys standing in a bore
    // break it only for their width).
    const Vec3 size = ctx.model.box().Size();
    const double extent = std::abs(normal.x) * size.x + std::abs(normal.y) * size.y +
                          std::abs(normal.z) * size.z;
    std::set<int> runs_to_rim;
    for (int f : lining) {
      // A CAD system may split the bore's wall into pieces along its length (Creo and
      // others split large faces): the wall is the chain of adjacent pieces of its surface.
      const std::vector<int> wall = AdjacentPiecesOfSurface(ctx, f);
      double lining_deepest = -std::numeric_limits<double>::infinity();
      for (int p : wall) lining_deepest = std::max(lining_deepest, DepthRangeOf(ctx, p, depth, true).hi);
      if (lining_deepest <= std::max(1.5 * t + tol, 0.5 * extent)) continue;
      double rim_depth = -std::numeric_limits<double>::infinity();
      for (int p : wall) {
        if (on_parting_line.count(p)) pl_edge_depth(p, &rim_depth);
        for (int g : ctx.face(p).adjacent) {
          if (IsInner(sep, g) && on_parting_line.count(g)) pl_edge_depth(g, &rim_depth);
        }
      }
      // The shell's own wall: its outer skin right behind it. A tube standing inside a
      // shell round an opening (a ball cage up to the rim) has its own outer side there.
      double behind_distance = 0;
      const int behind = ctx.rays.ClosestFace(f, RayDir::kAntiNormal, &behind_distance);
      const bool skin_behind = behind >= 0 && sep.side[behind] == Side::kOuter &&
                               behind_distance <= 2 * t + tol;
      if (skin_behind && lining_deepest >= rim_depth - 1.5 * t - tol) runs_to_rim.insert(f);
    }
    double lined_to_rim = 0;
    for (int e : loop) {
      const EdgeInfo& ei = ctx.edge(e);
      if (runs_to_rim.count(ei.face0) || runs_to_rim.count(ei.face1)) lined_to_rim += ei.length;
    }
    if (lined_to_rim >= 0.5 * length) {
      rejected(li, "its lining runs up to the parting line (open at both ends: the bore)");
      continue;
    }
    // And it runs from the skin into the material, not out of it: a loop round tabs or
    // bosses standing out of the skin has them on the other side. Measured from the skin
    // next to each point (the loop's nearest edge on it), not from the loop's mean: a
    // skin that slopes or sags across the opening (an opening in a domed bottom's recess,
    // within the flatness allowed above) lowers the lining's far end with it.
    std::vector<Vec3> skin_points;
    for (int e : loop) {
      const EdgeInfo& ei = ctx.edge(e);
      for (int f : {ei.face0, ei.face1}) {
        if (f >= 0 && sep.side[f] == Side::kOuter && skin_face(f)) {
          skin_points.push_back(ei.midpoint);
          break;
        }
      }
    }
    auto skin_depth_near = [&](const Vec3& p) {
      double best = std::numeric_limits<double>::infinity(), d = 0;
      for (const Vec3& q : skin_points) {
        if ((q - p).Norm() < best) {
          best = (q - p).Norm();
          d = depth(q);
        }
      }
      return d;
    };
    bool outside = false;
    for (int f : lining) {
      for (const FaceSample& q : ctx.face(f).samples) {
        // Only a skin lower there than the mean lowers the reference: a lining face
        // leaning into the skin (a sloped window side) sits deeper, not higher.
        outside |= depth(q.point) - std::min(skin_depth_near(q.point), 0.0) < -0.5 * t - tol;
      }
    }
    if (outside) {
      rejected(li, "its lining stands out of the skin");
      continue;
    }
    // Within the shell's thickness from the outer skin: every sample and edge midpoint.
    auto in_band = [&](int f) {
      const DepthRange r = DepthRangeOf(ctx, f, depth, true);
      return r.lo >= -0.5 * t - tol && r.hi <= 1.5 * t + tol;
    };
    // The inner skin runs parallel to the outer one: a face facing away from it (the floor
    // round the opening) is where the opening ends.
    auto skin_parallel = [&](int f) {
      return ctx.face(f).primary.normal.Dot(normal) <= -parallel_cos;
    };
    std::set<int> zone = lining;
    std::vector<int> stack(zone.begin(), zone.end());
    while (!stack.empty()) {
      const int f = stack.back();
      stack.pop_back();
      for (int g : ctx.face(f).adjacent) {
        if (zone.count(g) || ctx.IsThroughHole(g) || skin_parallel(g)) continue;
        // The lining may lie on either side of the separation (4.1.5 (c): the loop runs
        // round whichever of its faces 4.1.4 left inside); beyond the loop's own faces an
        // outer face joins only as a piece of lining (below): a wall window's down-facing
        // top behind the rounds of its inner edge, both left outside, never the skin round
        // the opening.
        const bool inner = IsInner(sep, g);
        // The opening's edge goes on through the chamfers and rounds between its sides and
        // the floor: joined smoothly or convexly to both, within the shell's thickness.
        // Nothing joined concavely (a rib standing at the edge), nothing off the floor.
        auto joined = [&](int a, int b) {
          return AnyEdgeBetween(ctx.model, a, b, EdgeConvexity::kConvex) ||
                 AnyEdgeBetween(ctx.model, a, b, EdgeConvexity::kSmooth);
        };
        if (!joined(f, g) || !in_band(g)) continue;
        // Or a piece of lining between the opening's outer and inner edge finishes
        // (square to the skin, joined to two faces of the opening).
        bool meets_floor = false;
        int zone_neighbours = 0;
        for (int a : ctx.face(g).adjacent) {
          meets_floor |= inner && IsInner(sep, a) && skin_parallel(a) && joined(g, a);
          zone_neighbours += zone.count(a) && joined(g, a) ? 1 : 0;
        }
        const bool lining_piece = zone_neighbours >= 2 &&
                                  std::abs(ctx.face(g).primary.normal.Dot(normal)) <= 0.5;
        if (!meets_floor && !lining_piece) continue;
        zone.insert(g);
        stack.push_back(g);
      }
    }
    for (int f : zone) opening[f] = true;
    if (notes != nullptr) {
      std::vector<int> outer(loop_outer.begin(), loop_outer.end());
      notes->push_back(absl::StrCat("opening loop ", li, ": ", loop.size(),
                                    " edges, skin normal (", absl::SixDigits(normal.x), " ",
                                    absl::SixDigits(normal.y), " ", absl::SixDigits(normal.z),
                                    "), t ", absl::SixDigits(t), ", outer faces ",
                                    absl::StrJoin(outer, " "), ", faces ",
                                    absl::StrJoin(zone, " ")));
    }
  }
  return opening;
}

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
  // A cut through the side wall down to the floor (a connector slot) lets the inner
  // floor meet the outer wall over the slot's width: by 4.2's adjacency the floor would
  // be a transition face. A face deep below the rim that touches the parting line over a
  // small part of its boundary, or that reaches far from it, is the floor (or wall) the
  // opening exposes, not the rim.
  std::vector<bool> exposed_floor(n, false);
  {
    double pl_top = -std::numeric_limits<double>::infinity();
    std::vector<double> pl_length(n, 0.0);
    for (int e : sep.parting_line) {
      const EdgeInfo& ei = ctx.edge(e);
      pl_top = std::max(pl_top, ctx.edge(e).midpoint.z);
      for (int f : {ei.face0, ei.face1}) {
        if (f >= 0) pl_length[f] += ei.length;
      }
    }
    // The same for the floor's strip inside the slot when the CAD system left it a
    // face of its own: a piece of a larger face's surface that is off the parting line.
    const double deep = 0.25 * ctx.model.box().Size().z;
    const std::vector<bool> was_on_pl = on_pl;
    for (int f = 0; f < n; ++f) {
      if (!on_pl[f]) continue;
      double perimeter = 0;
      for (int e : ctx.face(f).edges) perimeter += ctx.edge(e).length;
      const bool reaches_far =
          pl_length[f] > 0 && ctx.face(f).area / pl_length[f] > ctx.params.ridge_max_width_mm;
      // The same holds for an inner wall at an open side: it meets the parting line only
      // along its end (the end face of the wall is the transition), and reaches far.
      if (ctx.face(f).box.max.z > pl_top - deep) {
        const bool wall_like = std::abs(ctx.Theta(f) - 90.0) <= ctx.params.inclined_angle_deg;
        if (reaches_far && pl_length[f] < 0.1 * perimeter && wall_like) {
          on_pl[f] = false;
        } else if (reaches_far && wall_like && MeetsPartingLineOnlyAtItsFoot(ctx, sep, f)) {
          // The bore of a part open at both ends whose parting line runs down a slit to
          // the far end: the bore meets the far end's ring (the outer bottom) along its
          // foot, yet connects to no outer wall there (paper 3: a transition face
          // connects to the inner and the outer wall); its transition is the rim at the
          // open end (families_compartments.h).
          on_pl[f] = false;
        }
        continue;
      }
      bool floor_piece = false;
      for (int g : ctx.same_surface[f]) {
        const auto& adj = ctx.face(f).adjacent;
        floor_piece = floor_piece || (!was_on_pl[g] && ctx.face(g).area > ctx.face(f).area &&
                                      std::binary_search(adj.begin(), adj.end(), g));
      }
      // Where a side of the part has no wall at all (a base plate walled on three
      // sides, a card tray), the floor meets the outer skin along that whole side: the
      // floor reaches far from its parting-line edges (area over their length, a wall
      // thickness for a notch's floor, the floor's depth here).
      if (pl_length[f] < 0.1 * perimeter || floor_piece || reaches_far) {
        on_pl[f] = false;
        exposed_floor[f] = true;  // nor part of the rim zone (a tray's floor at its open side)
      }
    }
  }
  for (int f = 0; f < n; ++f) {
    if (on_pl[f]) r.g_dtr.push_back(f);
  }
  r.is_opening = LargeOpeningFaces(ctx, sep, &r.notes);
  if (r.g_dtr.empty()) return r;

  std::set<int> faces;
  // G_dtr as the paper uses it: the faces on the parting line with their fillets, so
  // that a rim whose outer fillet alone touches the parting line still shows its rim face.
  const std::set<int> simple = SimpleTransitionFaces(ctx, sep, r.g_dtr, on_pl);
  const std::vector<int> dtr(simple.begin(), simple.end());
  const std::set<int> zone = RimZone(ctx, sep, dtr, exposed_floor);
  r.notes.push_back(absl::StrCat("rim zone: ", zone.size(), " faces from ", dtr.size(),
                                 " on the parting line"));
  const RimSides sides = PairSides(ctx, zone, 3.0 * sep.shell_thickness);
  if (DetectOpenStep(ctx, sep, dtr, &faces, &r.notes)) {
    r.type = TransitionType::kOpenStep;
  } else if (!sides.too_wide && DetectExtrudedRidge(ctx, zone, sides)) {
    r.type = TransitionType::kExtrudedRidge;
    faces = zone;
  } else if (!sides.too_wide && DetectDepressedRidge(ctx, zone, sides)) {
    r.type = TransitionType::kDepressedRidge;
    faces = zone;
  } else if (DetectInwardStep(ctx, sep, zone)) {
    r.type = TransitionType::kStep;
    faces = zone;
  } else {
    faces.clear();
    r.type = TransitionType::kSimple;
    // A rim finished with chamfers instead of fillets: the outer chamfer is on the
    // parting line, the rim top and the inner chamfer are not, yet they are the rim as
    // much as rim fillets are (4.2.4). Faces of the rim zone that face up or lean like a
    // chamfer (no steeper than 45° + θ_t), joined convexly to the rim, join it.
    const double cap_deg = 45.0 + ctx.params.inclined_angle_deg;
    std::vector<int> stack(simple.begin(), simple.end());
    std::set<int> rim(simple.begin(), simple.end());
    while (!stack.empty()) {
      const int f = stack.back();
      stack.pop_back();
      for (int a : ctx.face(f).adjacent) {
        if (rim.count(a) || !zone.count(a) || ctx.Theta(a) > cap_deg) continue;
        if (!AnyEdgeBetween(ctx.model, f, a, EdgeConvexity::kConvex)) continue;
        rim.insert(a);
        faces.insert(a);
        stack.push_back(a);
      }
    }
  }
  // Every type keeps the simple transition's faces (G_dtr and their fillets).
  for (int f : simple) faces.insert(f);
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
  // A piece of a transition face's own surface, cut off by the edges of features that
  // meet the rim (a mounting tab's top continuing the rim plane leaves a strip of rim
  // over the wall), is that rim face to the designer although no outer face touches it
  // (4.2's definition goes by adjacency). Only pieces ringed by transition faces: a rib
  // top flush with the rim meets the rib's sides and stays a protrusion. So is a face
  // ringed by them that runs on tangentially from one (4.2.4: the fillets are the
  // transition's): the sliver of a tongue riser's corner round that the tongue's end
  // cuts off, too thin to be read as a fillet.
  for (bool grew = true; grew;) {
    grew = false;
    for (int f = 0; f < n; ++f) {
      if (faces.count(f) || !IsInner(sep, f) || ctx.IsThroughHole(f)) continue;
      const auto& adj = ctx.face(f).adjacent;
      if (adj.empty()) continue;
      bool ringed = true, shares_surface = false, runs_on = false;
      for (int a : adj) {
        ringed = ringed && faces.count(a) > 0;
        const auto& same = ctx.same_surface[f];
        shares_surface = shares_surface || std::find(same.begin(), same.end(), a) != same.end();
        runs_on = runs_on || AnyEdgeBetween(ctx.model, f, a, EdgeConvexity::kSmooth);
      }
      if (ringed && (shares_surface || runs_on)) {
        faces.insert(f);
        grew = true;
      }
    }
  }
  for (int f : faces) {
    if (IsInner(sep, f)) r.is_transition[f] = true;
  }
  // A face both on the rim and on an opening (an opening cut up to the rim) is the rim's.
  for (int f = 0; f < n; ++f) {
    if (r.is_transition[f]) r.is_opening[f] = false;
  }
  return r;
}

}  // namespace shellseg
