#include "core/outer_faces.h"

#include <limits>
#include <algorithm>
#include <functional>
#include <cmath>
#include <map>
#include <set>

#include "core/union_find.h"

namespace shellseg {
namespace {

// |cos| between a sample's normal and ±Z below which a ±Z ray from it grazes its face.
constexpr double kMinFacingCosine = 0.2;

constexpr RayDir kSideDirs[] = {RayDir::kPosX, RayDir::kNegX, RayDir::kPosY, RayDir::kNegY};

struct OuterState {
  const StageContext& ctx;
  const SeparationResult& sep;
  const TransitionResult& transition;
  std::vector<std::optional<FaceType>> type;
  std::vector<bool> on_parting_line;  // outer faces with a parting-line edge
  // Concave bottom type: the skirt around the sunken bottom (foot ring, its walls, the
  // outer walls). Its faces see each other through one wall thickness, as a rib's do,
  // but they are the shell (4.4.4), so a pair of them never makes a protrusion.
  std::set<int> skirt;
  bool SkirtPair(int f, int g) const { return skirt.count(f) && skirt.count(g); }

  bool Outer(int f) const { return sep.side[f] == Side::kOuter; }
  bool Is(int f, FaceType t) const { return type[f].has_value() && *type[f] == t; }
  bool IsTransition(int f) const {
    return (sep.side[f] == Side::kInner && transition.is_transition[f]) ||
           Is(f, FaceType::kTransition);
  }
  bool IsInnerFace(int f) const { return f >= 0 && sep.side[f] == Side::kInner; }
};

std::vector<std::vector<int>> GroupsOf(const OuterState& s, FaceType t) {
  return ConnectedGroups(s.ctx.model, [&](int f) { return s.Outer(f) && s.Is(f, t); },
                         [](int) { return true; });
}

bool AdjacentToType(const OuterState& s, int f, FaceType t) {
  for (int a : s.ctx.face(f).adjacent) {
    if (t == FaceType::kTransition ? s.IsTransition(a) : s.Is(a, t)) return true;
  }
  return false;
}

// C5 over ±X, ±Y, -Z (any face) for one face: 5 means enclosed.
int C5(const StageContext& ctx, int f) {
  int c = 0;
  for (RayDir d : {RayDir::kPosX, RayDir::kNegX, RayDir::kPosY, RayDir::kNegY, RayDir::kNegZ}) {
    c += ctx.rays.Hits(f, d) ? 1 : 0;
  }
  return c;
}

// 4.4.1 Initial outer wall / bottom split.
void InitialWallBottom(OuterState& s) {
  const StageContext& ctx = s.ctx;
  const double eps = ctx.params.draft_angle_deg;
  for (int f = 0; f < ctx.FaceCount(); ++f) {
    if (!s.Outer(f)) continue;
    if (s.on_parting_line[f]) {
      s.type[f] = FaceType::kOuterWall;  // (1)
      continue;
    }
    const double th = ctx.Theta(f);
    if (th <= 90.0 + eps) {
      s.type[f] = C5(ctx, f) == 5 ? FaceType::kOuterBottom : FaceType::kOuterWall;
      continue;
    }
    // Region II (4.4.1): C4 counts the ±X, ±Y lines from one point whose first hit is an
    // inner face, so it is counted per sample point and the verdict voted over the
    // samples. Voting each direction first undercounts a face wrapping round the part (a
    // drafted round tube's outside): every point sees the inner side one way, but each
    // way from under half of them, so C4 fell to 0 and the wall became bottom.
    // On a face that faces down (θ_f above rule (3)'s 170°), a line that dips behind the
    // face within those 10° of its tangent plane runs along inside the face's own slab to
    // its inner side (a shallow dome's flank sees the inner bottom through the bottom,
    // 15-35 mm on) and says nothing of what lies beside the face, as the paper's centroid
    // line on the flat of a bottom does not: it is not counted in C4.
    const bool faces_down = th > ctx.params.facing_down_angle_deg;
    const double grazing_sine = std::sin((180.0 - ctx.params.facing_down_angle_deg) * M_PI / 180.0);
    const std::vector<FaceSample>& samples = ctx.face(f).samples;
    double bottom_weight = 0, total = 0;
    for (size_t k = 0; k < samples.size(); ++k) {
      int c4 = 0;
      for (RayDir d : kSideDirs) {
        const double dn = AxisVector(d).Dot(samples[k].normal);
        if (faces_down && dn < 0 && dn > -grazing_sine) continue;
        const RayHit& h = ctx.rays.SampleHit(f, d, k);
        c4 += h.hit() && s.IsInnerFace(h.face) ? 1 : 0;
      }
      bool bottom;
      if (c4 == 0) {
        bottom = true;
      } else if (c4 == 1) {
        bottom = th > ctx.params.facing_down_angle_deg;
      } else {
        int c5 = 0;
        for (RayDir d : {RayDir::kPosX, RayDir::kNegX, RayDir::kPosY, RayDir::kNegY,
                         RayDir::kNegZ}) {
          c5 += ctx.rays.SampleHit(f, d, k).hit() ? 1 : 0;
        }
        bottom = c5 == 5;
      }
      total += samples[k].weight;
      if (bottom) bottom_weight += samples[k].weight;
    }
    s.type[f] = total <= 0 || bottom_weight > 0.5 * total ? FaceType::kOuterBottom
                                                            : FaceType::kOuterWall;
  }
  // A round bottom an exporter split into pieces (the CAx-IF s1 main body front: CATIA V5
  // cuts its dome in four, the "tu" export in two) is judged as a whole, as 4.1.1 does
  // it in the separation: θ_f and C4 of one piece depend on where the cuts run (a
  // quarter's inward ±X/±Y rays meet the inner side, a half's mostly escape). The
  // patch's area-weighted mean normal must face down (θ above the 170° angle) and be a
  // bottom's, not what is left of a loop of drafted walls (the same 0.35 as 4.1.1). A
  // patch beside a larger flat bottom is that bottom's blends, not a bottom of its own.
  constexpr double kBottomMeanCosine = 0.35;
  auto down_piece = [&](int f) {
    return s.Outer(f) && !s.on_parting_line[f] && !ctx.IsFillet(f) &&
           ctx.face(f).surface != SurfaceKind::kPlane && ctx.Theta(f) > 90.0 + eps;
  };
  auto tangent = [&](int e) { return ctx.model.edge(e).convexity == EdgeConvexity::kSmooth; };
  for (const std::vector<int>& patch : ConnectedGroups(ctx.model, down_piece, tangent)) {
    if (patch.size() < 2) continue;
    double patch_area = 0, flat_bottom_beside = 0;
    std::set<int> beside;
    for (int f : patch) {
      patch_area += ctx.face(f).area;
      for (int g : ctx.face(f).adjacent) {
        if (s.Outer(g) && ctx.face(g).surface == SurfaceKind::kPlane &&
            ctx.Theta(g) > ctx.params.facing_down_angle_deg && beside.insert(g).second) {
          flat_bottom_beside += ctx.face(g).area;
        }
      }
    }
    if (flat_bottom_beside >= patch_area) continue;
    Vec3 mean{0, 0, 0};
    double total = 0;
    for (int f : patch) {
      for (const FaceSample& fs : ctx.face(f).samples) {
        const double w = fs.weight * ctx.face(f).area;
        mean = mean + fs.normal * w;
        total += w;
      }
    }
    if (total <= 0 || mean.Norm() < kBottomMeanCosine * total) continue;
    const double theta = std::acos(std::clamp(mean.z / mean.Norm(), -1.0, 1.0)) * 180.0 / M_PI;
    if (theta <= ctx.params.facing_down_angle_deg) continue;
    for (int f : patch) s.type[f] = FaceType::kOuterBottom;
  }
  // A blend whose faces all got one type is that type (fillet priority, 4.3 and
  // 4.4.5 (5)): a rounded vertical corner of two outer walls is wall, although its
  // ±X/±Y lines run inside the walls and meet no inner face (C4 = 0).
  // A blend above r_max (no fillet, so it gets no joins) is read the same way from the
  // faces it meets tangentially: a large rounded corner of two outer walls is wall. A
  // face that faces down is no such corner: a domed bottom meets the walls
  // tangentially all round and is the bottom.
  std::vector<std::pair<int, FaceType>> settled;
  for (int f = 0; f < ctx.FaceCount(); ++f) {
    if (!s.Outer(f) || ctx.IsFillet(f) || s.on_parting_line[f] ||
        ctx.face(f).surface == SurfaceKind::kPlane ||
        ctx.Theta(f) >= ctx.params.facing_down_angle_deg) {
      continue;
    }
    // A cylinder or cone blend runs along its rails, the straight edges along its
    // axis: the faces there are the ones it joins. The faces at its ends (a corner
    // blend down at the bottom) do not say what it is, so where it has two rails only
    // they are asked.
    const FaceInfo& fi = ctx.face(f);
    auto is_rail = [&](const EdgeInfo& ei) {
      if (!fi.has_axis || (fi.surface != SurfaceKind::kCylinder &&
                           fi.surface != SurfaceKind::kCone)) {
        return false;
      }
      const Vec3 chord = ctx.model.vertex(ei.vertex1) - ctx.model.vertex(ei.vertex0);
      const double len = chord.Norm();
      return len > 0.999 * ei.length && std::abs(chord.Dot(fi.axis_dir)) >= 0.9 * len;
    };
    int rails = 0;
    for (int e : fi.edges) {
      const EdgeInfo& ei = ctx.edge(e);
      if (!ei.is_seam && ei.face1 >= 0 && ei.convexity == EdgeConvexity::kSmooth &&
          !ctx.IsFillet(ei.Other(f)) && is_rail(ei)) {
        ++rails;
      }
    }
    std::optional<FaceType> common;
    bool agree = true;
    int tangent = 0;
    for (int e : fi.edges) {
      const EdgeInfo& ei = ctx.edge(e);
      if (ei.is_seam || ei.face1 < 0 || ei.convexity != EdgeConvexity::kSmooth) continue;
      const int g = ei.Other(f);
      if (ctx.IsFillet(g) || (rails >= 2 && !is_rail(ei))) continue;
      if (!s.Outer(g) || !s.type[g] || (common && *common != *s.type[g])) {
        agree = false;
        break;
      }
      common = s.type[g];
      ++tangent;
    }
    if (agree && common && tangent >= 2) settled.push_back({f, *common});
  }
  for (const auto& [f, t] : settled) s.type[f] = t;
  settled.clear();
  for (int f = 0; f < ctx.FaceCount(); ++f) {
    if (!s.Outer(f) || !ctx.IsFillet(f) || s.on_parting_line[f]) continue;
    const std::vector<int>& joins = ctx.fillets.Of(f).joins;
    if (joins.size() < 2) continue;
    std::optional<FaceType> common;
    bool agree = true;
    for (int j : joins) {
      if (!s.Outer(j) || !s.type[j] || ctx.IsFillet(j) || (common && *common != *s.type[j])) {
        agree = false;
        break;
      }
      common = s.type[j];
    }
    if (agree && common) settled.push_back({f, *common});
  }
  for (const auto& [f, t] : settled) s.type[f] = t;
}

// Boundary loops of a face set: connected chains of edges with one side in the set.
int BoundaryLoopCount(const StageContext& ctx, const std::vector<int>& faces) {
  std::set<int> in(faces.begin(), faces.end());
  std::vector<int> boundary;
  for (int f : faces) {
    for (int e : ctx.face(f).edges) {
      const EdgeInfo& ei = ctx.edge(e);
      if (ei.is_seam || ei.face1 < 0) continue;
      if (!in.count(ei.Other(f))) boundary.push_back(e);
    }
  }
  std::sort(boundary.begin(), boundary.end());
  boundary.erase(std::unique(boundary.begin(), boundary.end()), boundary.end());
  std::vector<bool> closed;
  return static_cast<int>(EdgeLoops(ctx.model, boundary, &closed).size());
}

// 4.4.2 Concave or non-concave bottom; returns the concave-wall faces G_cw.
std::vector<int> DetectConcaveBottom(OuterState& s, std::set<int>* g_cb_out) {
  const StageContext& ctx = s.ctx;
  // (1) G_ow: outer walls connected to those on the parting line.
  std::set<int> g_ow;
  std::vector<int> stack;
  for (int f = 0; f < ctx.FaceCount(); ++f) {
    if (s.Outer(f) && s.on_parting_line[f] && s.Is(f, FaceType::kOuterWall)) {
      g_ow.insert(f);
      stack.push_back(f);
    }
  }
  while (!stack.empty()) {
    const int f = stack.back();
    stack.pop_back();
    for (int a : ctx.across_fillets[f]) {
      if (s.Outer(a) && s.Is(a, FaceType::kOuterWall) && !g_ow.count(a)) {
        g_ow.insert(a);
        stack.push_back(a);
      }
    }
  }
  // (2) G_cb: facing-down bottoms touching G_ow; the rest is G_ncb.
  std::vector<int> g_cb;
  std::set<int> g_ncb;
  for (int f = 0; f < ctx.FaceCount(); ++f) {
    if (!s.Outer(f) || !s.Is(f, FaceType::kOuterBottom)) continue;
    // Connected across the blends between the outer walls and the bottom.
    bool touches = false;
    for (int a : ctx.across_fillets[f]) touches |= g_ow.count(a) > 0;
    if (touches && ctx.Theta(f) > ctx.params.facing_down_angle_deg) {
      g_cb.push_back(f);
    } else {
      g_ncb.insert(f);
    }
  }
  g_cb_out->insert(g_cb.begin(), g_cb.end());
  if (g_cb.empty() || BoundaryLoopCount(ctx, g_cb) <= 1) return {};  // (3)
  // The ring of a concave bottom is the part's foot: it lies in the lowest quarter of
  // the part (a ring-shaped flange underside near the rim has two loops too).
  Box3 ring_box;
  for (int f : g_cb) ring_box.Add(ctx.face(f).box);
  const Box3& part = ctx.model.box();
  if (ring_box.min.z > part.min.z + 0.25 * part.Size().z) return {};
  // The foot is one band round the part: its lowest faces hang together (across the
  // blends at its corners). The undersides of outer ribs that run down the walls and
  // under the bottom are the lowest faces too, and they touch the outer walls, but
  // each rib's apart from the next (4.4.5 takes them as protrusions).
  {
    const double foot_tol =
        std::max(s.sep.shell_thickness, 1e-3 * ctx.model.Diagonal());
    std::set<int> foot;
    for (int f : g_cb) {
      if (ctx.face(f).box.min.z <= ring_box.min.z + foot_tol) foot.insert(f);
    }
    std::set<int> reached;
    std::vector<int> stack{*foot.begin()};
    reached.insert(*foot.begin());
    while (!stack.empty()) {
      const int f = stack.back();
      stack.pop_back();
      for (int a : ctx.across_fillets[f]) {
        if (foot.count(a) && reached.insert(a).second) stack.push_back(a);
      }
    }
    if (reached.size() != foot.size()) return {};
  }
  // (5) Faces inside the ring that rise into the part: starting next to G_cb, faces
  // whose ray along -n_f meets the outer walls of G_ow (they are the sunken region's
  // walls, parallel to the outer walls) are concave-wall faces G_cw. Besides G_ncb,
  // the outer walls outside G_ow next to G_cb qualify: they bound the sunken region.
  std::set<int> cb(g_cb.begin(), g_cb.end()), g_cw;
  std::vector<int> seeds;
  for (int f : g_cb) {
    for (int a : ctx.face(f).adjacent) {
      if (s.Outer(a) && !cb.count(a) && !g_ow.count(a) &&
          !s.Is(a, FaceType::kFlange)) {
        seeds.push_back(a);
      }
    }
  }
  // Above the ring's lowest point: the sunken region's own blends start right there
  // (on a shallow recess their centroids sit a fraction of a millimetre above it). The
  // ring's outer blends, which join the outer walls, rise as much but are the skin.
  const double ring_z = ring_box.min.z + 1e-4 * ctx.model.Diagonal();
  // A corner's vertex blend joins the edge blends that do (one level down).
  auto blends_outer_wall = [&](int f) {
    if (!ctx.IsFillet(f)) return false;
    for (int j : ctx.fillets.Of(f).joins) {
      if (g_ow.count(j)) return true;
      if (!ctx.IsFillet(j)) continue;
      for (int k : ctx.fillets.Of(j).joins) {
        if (g_ow.count(k)) return true;
      }
    }
    return false;
  };
  std::set<int> seen;
  while (!seeds.empty()) {
    const int f = seeds.back();
    seeds.pop_back();
    if (!seen.insert(f).second) continue;
    // A sunken-region face lies above the ring and within it.
    const Vec3& c = ctx.face(f).centroid;
    if (ctx.holes.IsHoleFace(f) || blends_outer_wall(f) || c.z <= ring_z || c.x < ring_box.min.x || c.x > ring_box.max.x || c.y < ring_box.min.y ||
        c.y > ring_box.max.y) {
      continue;
    }
    g_cw.insert(f);
    for (int a : ctx.face(f).adjacent) {
      if (s.Outer(a) && !cb.count(a) && !g_ow.count(a)) seeds.push_back(a);
    }
  }
  // The sunken region has a bottom of its own: a facing-down face above the ring.
  // It must be a real bottom, not a small pocket: at least 5% of the ring's area.
  // A bottom is a region, not a strip: a facing-down strip about a wall thickness wide
  // (the ledge a battery door rests on, round its opening) is a seat in the bottom, not
  // the sunken bottom of Fig. 3c (its mean width, twice its area over its perimeter,
  // stays under two wall thicknesses).
  double sunken_area = 0, ring_area = 0;
  for (int f : g_cw) {
    if (ctx.Theta(f) <= ctx.params.facing_down_angle_deg) continue;
    double perimeter = 0;
    for (int e : ctx.face(f).edges) perimeter += ctx.edge(e).length;
    if (perimeter > 0 && 2 * ctx.face(f).area / perimeter < 2 * s.sep.shell_thickness) continue;
    sunken_area += ctx.face(f).area;
  }
  for (int f : g_cb) ring_area += ctx.face(f).area;
  if (sunken_area < 0.05 * ring_area) return {};
  return std::vector<int>(g_cw.begin(), g_cw.end());
}

// 4.4.3.1 (A) Step 3: when the layer next to the first layer of outer walls is close
// to horizontal (the lower face of a "step" rim, Fig. 2b), the parting line moves
// outward and both layers become transition faces. Adjacency is taken across fillets
// (the step's faces meet through small blends); the layer must lie within d_w below
// the parting line, so an outer rib's top far down the wall never qualifies.
bool UpdateTransition(OuterState& s) {
  const StageContext& ctx = s.ctx;
  std::vector<int> g_f;
  double pl_zmin = std::numeric_limits<double>::infinity();
  for (int e : s.sep.parting_line) pl_zmin = std::min(pl_zmin, ctx.edge(e).midpoint.z);
  for (int f = 0; f < ctx.FaceCount(); ++f) {
    if (s.Outer(f) && s.on_parting_line[f]) g_f.push_back(f);
  }
  if (g_f.empty()) return false;
  for (int f : g_f) {
    if (!s.Is(f, FaceType::kOuterWall)) return false;  // (3)
    // The first layer is a step's riser, lower than d_w; a full-height outer wall
    // above an outer rib is not (its rib top would otherwise look like a step face).
    if (!ctx.IsFillet(f) && ctx.face(f).box.Size().z >= ctx.params.ridge_max_width_mm) {
      return false;
    }
  }
  std::set<int> gf(g_f.begin(), g_f.end());
  std::set<int> next;
  for (int f : g_f) {
    for (int a : ctx.across_fillets[f]) {
      if (!s.Outer(a) || gf.count(a) || ctx.IsFillet(a) || !s.Is(a, FaceType::kOuterWall)) {
        continue;
      }
      if (ctx.Theta(a) > ctx.params.inclined_angle_deg) continue;
      if (ctx.face(a).box.max.z < pl_zmin - ctx.params.ridge_max_width_mm) continue;
      // A step's lower face sits on the wall: below it the material runs down the
      // wall. An outer rib's top has only the rib's thickness under it.
      double below = 0;
      const int under = ctx.rays.ClosestFace(a, RayDir::kNegZ, &below);
      if (under >= 0 && below < 0.5 * ctx.params.ridge_max_width_mm) continue;
      bool adjacent_to_all = true;  // (4)
      for (int g : g_f) {
        if (ctx.IsFillet(g)) continue;
        const auto& adj = ctx.across_fillets[g];
        adjacent_to_all &= std::binary_search(adj.begin(), adj.end(), a);
      }
      if (adjacent_to_all) next.insert(a);
    }
  }
  if (next.empty()) return false;
  for (int f : g_f) s.type[f] = FaceType::kTransition;
  for (int f : next) s.type[f] = FaceType::kTransition;
  // Fillets between the moved faces and the transition follow them.
  for (int f = 0; f < ctx.FaceCount(); ++f) {
    if (!s.Outer(f) || !ctx.IsFillet(f) || s.Is(f, FaceType::kTransition)) continue;
    // A fillet blending a moved face belongs to the transition, as the fillets of a
    // simple transition do (4.2.4).
    bool blends_moved = false;
    for (int j : ctx.fillets.Of(f).joins) blends_moved |= next.count(j) > 0 || gf.count(j) > 0;
    if (blends_moved) s.type[f] = FaceType::kTransition;
  }
  return true;
}

// Exit plane of an escaping ray from p along d: true if it leaves the bounding box
// through the -Z plane.
bool ExitsThroughBottom(const Box3& box, const Vec3& p, const Vec3& d) {
  if (d.z >= -1e-9) return false;
  const double tz = (box.min.z - p.z) / d.z;
  for (int axis = 0; axis < 2; ++axis) {
    const double di = d[axis];
    if (std::abs(di) < 1e-12) continue;
    const double bound = di > 0 ? (axis == 0 ? box.max.x : box.max.y)
                                : (axis == 0 ? box.min.x : box.min.y);
    const double t = (bound - p[axis]) / di;
    if (t < tz) return false;
  }
  return true;
}

// Max(GB) of 4.4.3.2 (1): the bottom group of largest area. Outer ribs wrapping under
// the bottom cut it into pieces of one plane, each a group of its own; those pieces are
// one bottom to the designer, so groups holding pieces of one surface are counted
// together (else a girdle rib's underside, one face round the part, outweighs them).
std::vector<int> MaxBottomGroupByArea(const OuterState& s) {
  const std::vector<std::vector<int>> groups = GroupsOf(s, FaceType::kOuterBottom);
  std::vector<int> group_of(s.ctx.FaceCount(), -1);
  for (size_t g = 0; g < groups.size(); ++g) {
    for (int f : groups[g]) group_of[f] = static_cast<int>(g);
  }
  const int n = static_cast<int>(groups.size());
  UnionFind sharing(n);  // groups holding pieces of one surface
  for (int g = 0; g < n; ++g) {
    for (int f : groups[g]) {
      if (s.ctx.IsFillet(f)) continue;
      for (int o : s.ctx.same_surface[f]) {
        if (group_of[o] >= 0 && !s.ctx.IsFillet(o)) sharing.Union(group_of[o], g);
      }
    }
  }
  // The bottom of a thin shell has the inner skin right behind it (3): what its rays
  // along -n meet first is an inner face. A down-facing face with outer faces behind it
  // is the underside of something standing out of the outer skin (a collar at
  // mid-height round a tube open at both ends, whose far end ring is the bottom): when
  // the largest group by area has outer faces behind nearly all of it, the group with
  // the most area backed by the inner side is the bottom (none: a plate whose bottom
  // has only its own top behind keeps it).
  auto behind_share = [&](int f, bool inner) {
    const std::vector<FaceSample>& samples = s.ctx.face(f).samples;
    double share = 0, total = 0;
    for (size_t i = 0; i < samples.size(); ++i) {
      total += samples[i].weight;
      const RayHit& h = s.ctx.rays.SampleHit(f, RayDir::kAntiNormal, i);
      if (h.hit() && (inner ? s.IsInnerFace(h.face) : s.Outer(h.face))) share += samples[i].weight;
    }
    return total > 0 ? share / total : 0.0;
  };
  std::vector<double> area(n, 0.0), backed_area(n, 0.0), outer_backed_area(n, 0.0);
  for (int g = 0; g < n; ++g) {
    for (int f : groups[g]) {
      area[sharing.Find(g)] += s.ctx.face(f).area;
      backed_area[sharing.Find(g)] += s.ctx.face(f).area * behind_share(f, true);
      outer_backed_area[sharing.Find(g)] += s.ctx.face(f).area * behind_share(f, false);
    }
  }
  int best = -1;
  for (int g = 0; g < n; ++g) {
    if (best < 0 || area[g] > area[best]) best = g;
  }
  if (best >= 0 && outer_backed_area[best] >= 0.9 * area[best]) {
    // ...and only a group mostly backed so, lying below it (the far end of the part,
    // under the collar).
    auto lowest = [&](int root) {
      double z = std::numeric_limits<double>::infinity();
      for (int g = 0; g < n; ++g) {
        if (sharing.Find(g) != root) continue;
        for (int f : groups[g]) z = std::min(z, s.ctx.face(f).box.min.z);
      }
      return z;
    };
    const double best_low = lowest(best);
    int backed_best = -1;
    for (int g = 0; g < n; ++g) {
      if (backed_area[g] >= 0.5 * area[g] && area[g] > 0 &&
          lowest(g) < best_low - s.sep.shell_thickness &&
          (backed_best < 0 || backed_area[g] > backed_area[backed_best])) {
        backed_best = g;
      }
    }
    if (backed_best >= 0) best = backed_best;
  }
  std::vector<int> faces;
  for (int g = 0; g < n; ++g) {
    if (sharing.Find(g) == best) faces.insert(faces.end(), groups[g].begin(), groups[g].end());
  }
  return faces;
}

// 4.4.3.2 (B) Step 4: correct bottoms by neighbourhood, walls that look at -Z.
void ModifyBottomAndWall(OuterState& s, std::set<int>* max_gb) {
  const StageContext& ctx = s.ctx;
  std::vector<int> max_group = MaxBottomGroupByArea(s);
  for (int f : max_group) {
    if (ctx.Theta(f) > ctx.params.facing_down_angle_deg) continue;  // (3)
    const auto& adj = ctx.face(f).adjacent;
    if (adj.empty()) continue;
    int bottoms = 0;
    for (int a : adj) bottoms += s.Is(a, FaceType::kOuterBottom) ? 1 : 0;
    const double r = static_cast<double>(bottoms) / adj.size();
    if (r > 0.5) continue;  // (5)
    bool to_wall = r < 0.5;  // (6)
    if (!to_wall) {
      // (7) tie: by the share of edge length shared with outer walls.
      double wall_len = 0, all_len = 0;
      for (int e : ctx.face(f).edges) {
        const EdgeInfo& ei = ctx.edge(e);
        if (ei.is_seam || ei.face1 < 0) continue;
        all_len += ei.length;
        if (s.Is(ei.Other(f), FaceType::kOuterWall)) wall_len += ei.length;
      }
      to_wall = all_len > 0 && wall_len / all_len >= 0.5;
    }
    if (to_wall) s.type[f] = FaceType::kOuterWall;
  }
  max_gb->clear();
  for (int f : max_group) {
    if (s.Is(f, FaceType::kOuterBottom)) max_gb->insert(f);
  }
  // (9)-(12) walls next to the main bottom whose normal ray leaves through -Z.
  std::vector<int> stack(max_gb->begin(), max_gb->end());
  while (!stack.empty()) {
    const int b = stack.back();
    stack.pop_back();
    for (int f : ctx.face(b).adjacent) {
      if (!s.Outer(f) || !s.Is(f, FaceType::kOuterWall) || ctx.IsFillet(f) ||
          s.on_parting_line[f]) {
        continue;
      }
      const FaceSample& p = ctx.face(f).primary;
      if (ctx.rays.Hits(f, RayDir::kNormal) ||
          !ExitsThroughBottom(ctx.model.box(), p.point, p.normal)) {
        continue;
      }
      s.type[f] = FaceType::kOuterBottom;
      max_gb->insert(f);
      stack.push_back(f);
    }
  }
}

// θ_f of face f near point q: the angle of the sample closest to q (a plane's samples
// all share the face's angle; a curved face's differ).
double ThetaNear(const StageContext& ctx, int f, const Vec3& q) {
  const std::vector<FaceSample>& samples = ctx.face(f).samples;
  double best = std::numeric_limits<double>::infinity(), theta = ctx.Theta(f);
  for (const FaceSample& fs : samples) {
    const Vec3 d = fs.point - q;
    const double d2 = d.Dot(d);
    if (d2 < best) {
      best = d2;
      theta = fs.theta_deg;
    }
  }
  return theta;
}

// The faces f meets across a convex edge, directly or across a convex blend (not blends).
std::set<int> ConvexNeighbours(const StageContext& ctx, int f) {
  std::set<int> out;
  for (int a : ctx.face(f).adjacent) {
    if (ctx.IsFillet(a)) {
      if (!ctx.fillets.Of(a).convex) continue;
      for (int j : ctx.fillets.Of(a).joins) {
        if (j != f && !ctx.IsFillet(j)) out.insert(j);
      }
    } else if (ConnectedConvexly(ctx, f, a)) {
      out.insert(a);
    }
  }
  return out;
}

// Whether a face that looks down is the roof of a recess sunk into an outer wall, too
// tall for its floor to lie in reach (a label recess under the rim): the wall runs on in
// front of the roof and below it. Across the roof's convex edge (the recess's mouth) lies
// an outer wall facing the way the recess's back does across its concave edge, and
// reaching below the roof. A lip's front spans the lip only; under a lip is open space.
bool RoofOfARecessInTheWall(const OuterState& s, int f) {
  const StageContext& ctx = s.ctx;
  const double roof_z = ctx.face(f).box.min.z;
  const double below = 0.5 * s.sep.shell_thickness;
  auto sideways = [&](int g) { return std::abs(ctx.Theta(g) - 90.0) < 45.0; };
  std::vector<int> backs;
  for (int a : ctx.across_fillets[f]) {
    if (a != f && !ctx.IsFillet(a) && s.Outer(a) && sideways(a) && ConnectedConcavely(ctx, f, a)) {
      backs.push_back(a);
    }
  }
  for (int w : ConvexNeighbours(ctx, f)) {
    // (A wall the roof meets concavely is behind it, also where a corner blend at its end
    // makes it a convex neighbour too: a lip's underside and the wall under the lip.)
    if (std::find(backs.begin(), backs.end(), w) != backs.end()) continue;
    if (!s.Outer(w) || !s.Is(w, FaceType::kOuterWall) || !sideways(w) ||
        ctx.face(w).box.min.z > roof_z - below) {
      continue;
    }
    for (int b : backs) {
      if (ctx.face(w).primary.normal.Dot(ctx.face(b).primary.normal) > 0.9) return true;
    }
  }
  return false;
}

// Whether a face that looks down is the roof of a groove sunk into an outer wall rather
// than a lip's underside. Flange faces lie between the outer wall and the transition
// (section 3): a lip stands out of the wall, with open space under it. A groove is cut
// into the wall: right under its roof lies its floor, facing up, and the wall runs on
// past both, meeting each across a convex edge (the groove's mouth). A tab's underside
// may meet a side wall convexly too, where the tab's end is flush with it, but under the
// tab is open space.
bool RoofOfAGrooveInTheWall(const OuterState& s, int f, double reach) {
  const StageContext& ctx = s.ctx;
  if (RoofOfARecessInTheWall(s, f)) return true;
  double distance = 0;
  const int floor = ctx.rays.ClosestFace(f, RayDir::kNormal, &distance);
  if (floor < 0 || floor == f || !s.Outer(floor) || distance >= reach ||
      ctx.Theta(floor) >= 90.0 - ctx.params.draft_angle_deg) {
    return false;
  }
  const std::set<int> under = ConvexNeighbours(ctx, floor);
  for (int w : ConvexNeighbours(ctx, f)) {
    // The wall the groove is cut into: outer wall, facing sideways, on both sides.
    if (s.Outer(w) && s.Is(w, FaceType::kOuterWall) && std::abs(ctx.Theta(w) - 90.0) < 45.0 &&
        under.count(w)) {
      return true;
    }
  }
  return false;
}

// 4.4.3.3 (C) Step 5: flange faces seen from transition faces (-Z rays) and from
// outer bottoms (+Z rays towards transition faces).
void RecognizeFlanges(OuterState& s, const std::set<int>& max_gb) {
  const StageContext& ctx = s.ctx;
  // d_z (half the part height) is the paper's bound. A flange lies right under the
  // transition: the -Z ray crosses one lip of material. A ray that travels down inside
  // a wall and leaves through an outer pad's underside is no flange, so the distance is
  // also bounded by a few shell thicknesses.
  const double d_z = std::min(0.5 * ctx.model.box().Size().z,
                              4.0 * s.sep.shell_thickness);
  std::set<int> flange, candidate;
  // The paper casts one line from faces of at most 4 edges and two from others; every
  // sample is cast here (a rim ring's first point may sit over the wall, not the lip).
  auto points_of = [&](int f) { return ctx.face(f).samples.size(); };
  for (int t = 0; t < ctx.FaceCount(); ++t) {
    if (!s.IsTransition(t)) continue;
    const auto& hits = ctx.rays.SampleHits(t, RayDir::kNegZ);
    for (size_t i = 0; i < points_of(t) && i < hits.size(); ++i) {
      // Only samples that face up look down onto a lip: a -Z ray from the steep side
      // of the rim's outer blend runs down along the outer wall and meets whatever
      // sticks out of it (a boss near the rim), which is no flange.
      if (ctx.face(t).samples[i].normal.z < kMinFacingCosine) continue;
      const int fc = hits[i].face;
      if (fc < 0 || !s.Outer(fc) || s.Is(fc, FaceType::kTransition)) continue;
      // Nor is the main outer bottom (step 4's Max(GB)), which (B) excludes too: a notch
      // cut down into the rim of a shallow box puts a transition face a few thicknesses
      // above it.
      if (max_gb.count(fc)) continue;
      if (hits[i].distance >= d_z) continue;
      // θ_f of f_c where the line meets it: a dish's spherical underside faces down at
      // its centre but leans up to the rim where the rim's line lands (no flange there).
      const Vec3& p = ctx.face(t).samples[i].point;
      const double th = ThetaNear(ctx, fc, Vec3{p.x, p.y, p.z - hits[i].distance});
      if (th >= ctx.params.facing_down_angle_deg) {
        flange.insert(fc);
      } else if (th > 100.0) {
        candidate.insert(fc);
      }
    }
  }
  for (int b = 0; b < ctx.FaceCount(); ++b) {
    if (!s.Outer(b) || !s.Is(b, FaceType::kOuterBottom) || max_gb.count(b)) continue;
    const auto& hits = ctx.rays.SampleHits(b, RayDir::kPosZ);
    for (size_t i = 0; i < points_of(b) && i < hits.size(); ++i) {
      if (ctx.face(b).samples[i].normal.z > -kMinFacingCosine) continue;  // as above
      const int fc = hits[i].face;
      if (fc < 0 || !s.IsTransition(fc) || hits[i].distance >= d_z) continue;
      const double th = ctx.Theta(b);
      if (th >= ctx.params.facing_down_angle_deg) {
        flange.insert(b);
      } else if (th > 100.0) {
        candidate.insert(b);
      }
    }
  }
  // (A) seen from below: the transition's lines leave from a few points of each face, and
  // a small blend under the lip (a root blend onto the wall, the corner patch where two
  // root blends meet) may lie between all of them. Its own +Z line meeting a transition
  // face within d_z puts it right under the transition as (A)'s f_c; inclined, it is a
  // candidate, a flange by (e) only where it touches one.
  for (int f = 0; f < ctx.FaceCount(); ++f) {
    if (!s.Outer(f) || !ctx.IsFillet(f) || max_gb.count(f) || ctx.Theta(f) <= 100.0 ||
        !(s.Is(f, FaceType::kOuterWall) || s.Is(f, FaceType::kOuterBottom))) {
      continue;
    }
    const auto& hits = ctx.rays.SampleHits(f, RayDir::kPosZ);
    for (size_t i = 0; i < points_of(f) && i < hits.size(); ++i) {
      if (ctx.face(f).samples[i].normal.z > -kMinFacingCosine) continue;  // as above
      if (hits[i].face >= 0 && s.IsTransition(hits[i].face) && hits[i].distance < d_z) {
        candidate.insert(f);
        break;
      }
    }
  }
  // Grooves sunk into an outer wall are the wall's (section 3), whichever line found them.
  for (std::set<int>* found : {&flange, &candidate}) {
    for (auto it = found->begin(); it != found->end();) {
      it = RoofOfAGrooveInTheWall(s, *it, d_z) ? found->erase(it) : std::next(it);
    }
  }
  for (int f : flange) s.type[f] = FaceType::kFlange;
  // (d)-(e) candidate groups touching a flange become flanges.
  auto groups = ConnectedGroups(
      ctx.model, [&](int f) { return candidate.count(f) > 0 && !flange.count(f); },
      [](int) { return true; });
  for (const auto& g : groups) {
    bool touches = false;
    for (int f : g) touches |= AdjacentToType(s, f, FaceType::kFlange);
    if (touches) {
      for (int f : g) s.type[f] = FaceType::kFlange;
    }
  }
}

// 4.4.3.4 (D) Step 6: final outer wall / bottom.
void FinalWallBottom(OuterState& s, const std::set<int>& max_gb) {
  // (1) wall groups touching neither flange nor transition are bottom. The groups are
  // joined across bottoms outside the main bottom: an outer rib's underside (initially
  // bottom, 4.4.1) cuts the wall below it from the parting line, yet that wall still
  // reaches it through the rib (concave wall type, Fig. 3a).
  const StageContext& ctx = s.ctx;
  auto wallish = [&](int f) {
    return s.Outer(f) && (s.Is(f, FaceType::kOuterWall) ||
                          (s.Is(f, FaceType::kOuterBottom) && !max_gb.count(f)));
  };
  for (const auto& g : ConnectedGroups(ctx.model, wallish, [](int) { return true; })) {
    bool touches = false;
    for (int f : g) {
      touches |= AdjacentToType(s, f, FaceType::kFlange) ||
                 AdjacentToType(s, f, FaceType::kTransition) || s.on_parting_line[f];
    }
    if (!touches) {
      for (int f : g) {
        if (s.Is(f, FaceType::kOuterWall)) s.type[f] = FaceType::kOuterBottom;
      }
    }
  }
  // (2) only one bottom group stays bottom: the paper keeps the one with the most faces;
  // here the one holding the main bottom of step 4, else the largest by area (an outer
  // rib's underside ring, split at every corner, has more faces than a plain bottom).
  // An outer rib across the bottom cuts it into pieces of one plane: every group holding
  // such a piece is that bottom.
  const std::vector<std::vector<int>>& same = ctx.same_surface;
  auto bottoms = GroupsOf(s, FaceType::kOuterBottom);
  std::vector<bool> keep(bottoms.size(), false);
  bool any_main = false;
  size_t largest = 0;
  double largest_area = -1;
  for (size_t i = 0; i < bottoms.size(); ++i) {
    double area = 0;
    for (int f : bottoms[i]) {
      area += ctx.face(f).area;
      bool main = max_gb.count(f) > 0;
      for (int o : same[f]) main = main || max_gb.count(o) > 0;
      keep[i] = keep[i] || main;
    }
    any_main = any_main || keep[i];
    if (area > largest_area) largest_area = area, largest = i;
  }
  if (!any_main && !bottoms.empty()) keep[largest] = true;
  for (size_t i = 0; i < bottoms.size(); ++i) {
    if (keep[i]) continue;
    for (int f : bottoms[i]) s.type[f] = FaceType::kOuterWall;
  }
  // (3)-(5) wall groups between flange and transition are flange; isolated wall groups
  // are bottom.
  const double band = s.sep.shell_thickness;
  for (const auto& g : GroupsOf(s, FaceType::kOuterWall)) {
    bool flange = false, transition = false, bottom = false;
    for (int f : g) {
      flange |= AdjacentToType(s, f, FaceType::kFlange);
      transition |= AdjacentToType(s, f, FaceType::kTransition) || s.on_parting_line[f];
      bottom |= AdjacentToType(s, f, FaceType::kOuterBottom);
    }
    if (flange && transition && !bottom) {
      for (int f : g) s.type[f] = FaceType::kFlange;
    } else if (flange && transition) {
      // (4) "a face adjacent to both flange and transition": the edge of a lip between
      // the rim top and the lip's underside. When the group also runs down to the
      // bottom it is the outer wall itself, with lips (mounting tabs) along part of the
      // rim only: then only the faces that stay within the height of the lip they touch
      // (reaching below its underside by no more than a wall thickness or the lip's own
      // height, as where a root fillet runs under the lip) are the lip's edges.
      for (int f : g) {
        if (!AdjacentToType(s, f, FaceType::kTransition) && !s.on_parting_line[f]) continue;
        double lip_bottom = std::numeric_limits<double>::infinity();
        for (int n : ctx.model.face(f).adjacent) {
          if (s.Is(n, FaceType::kFlange)) lip_bottom = std::min(lip_bottom, ctx.face(n).box.min.z);
        }
        const Box3& fb = ctx.face(f).box;
        const double reach = std::max(band, fb.max.z - lip_bottom);
        if (fb.min.z >= lip_bottom - reach) s.type[f] = FaceType::kFlange;
      }
    } else if (!flange && !transition && !bottom) {
      for (int f : g) s.type[f] = FaceType::kOuterBottom;
    }
  }
}

// Smallest area of a concave region of the concave wall type, in shell thicknesses
// squared (4.4.3.5: "substantial protrusions ... divide wall faces into many regions"):
// a region five wall thicknesses square. A latch pocket sunk into the wall's foot or an
// engraved letter also has faces looking at each other round a facing-up one, but it is
// a detail a few thicknesses across, not a region between protrusions.
constexpr double kMinConcaveRegionAreaT2 = 25.0;
// A gap between faces of a concave region lies outside the skin: farther from the inner
// side than the wall is thick, by a tenth of it (the thickness is one median for the
// whole skin).
constexpr double kOutsideSkinDepthT = 1.1;

// How far the point p, in the air outside the part, lies from the inner side: along each
// of the six axis directions, through whatever outer faces are on the way (the skin, a
// rib), to the first inner face; the least over the directions (infinity if none).
double DepthToInnerSide(const OuterState& s, const Vec3& p) {
  constexpr int kMaxCrossings = 8;
  const Vec3 axes[] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  double best = std::numeric_limits<double>::infinity();
  for (const Vec3& d : axes) {
    Vec3 origin = p;
    int from = -1;
    double run = 0;
    for (int crossing = 0; crossing < kMaxCrossings && run < best; ++crossing) {
      const RayHit h = s.ctx.rays.Cast(origin, d, from);
      if (!h.hit()) break;
      run += h.distance;
      if (s.IsInnerFace(h.face)) {
        best = std::min(best, run);
        break;
      }
      origin = origin + d * h.distance;
      from = h.face;
    }
  }
  return best;
}

// The outer wall's thickness where it meets the parting line (4.4.1 (1): the faces there
// are the outer wall): the area-weighted median, over their samples, of the distance to
// the inner face behind them; the shell thickness if none is found. Outer ribs that face
// the inner walls across it can lift the part-wide estimate well above the wall's own.
double SkinThickness(const OuterState& s) {
  const StageContext& ctx = s.ctx;
  std::vector<std::pair<double, double>> depths;  // (distance, weight)
  double total = 0;
  for (int f = 0; f < ctx.FaceCount(); ++f) {
    if (!s.Outer(f) || !s.on_parting_line[f] || ctx.IsFillet(f)) continue;
    const std::vector<FaceSample>& samples = ctx.face(f).samples;
    for (size_t k = 0; k < samples.size(); ++k) {
      const RayHit& h = ctx.rays.SampleHit(f, RayDir::kAntiNormal, k);
      if (!h.hit() || !s.IsInnerFace(h.face)) continue;
      const double w = ctx.face(f).area / static_cast<double>(samples.size());
      depths.push_back({h.distance, w});
      total += w;
    }
  }
  if (depths.empty()) return s.sep.shell_thickness;
  std::sort(depths.begin(), depths.end());
  double run = 0;
  for (const auto& [d, w] : depths) {
    run += w;
    if (run >= 0.5 * total) return d;
  }
  return depths.back().first;
}

// 4.4.3.5 (1)-(2): whether the line from sample k of f along its normal "intersects
// with any face in G_cif" -- any face along the line, not only the closest (the paper
// says "closest" where it means it, e.g. 4.4.5.1 (1)): a girdle rib's top sees the
// underside of the rib above first (a candidate wall, 4.1.1 Region II) and that rib's
// own top, the same pocket system's face, right behind it. And the gap the line first
// crosses lies outside the skin, more than a wall thickness from the inner side: the
// concave regions of the concave wall type lie between protrusions standing out of the
// wall ("substantial protrusions ... divide wall faces into many regions"); the sides
// of a recess or groove sunk into the wall look at each other within its thickness.
bool SampleLineMeetsGroupOutsideSkin(const OuterState& s, int f, size_t k,
                                     const std::set<int>& members, double skin_thickness) {
  constexpr int kMaxCrossings = 16;
  const StageContext& ctx = s.ctx;
  const FaceSample& p = ctx.face(f).samples[k];
  Vec3 origin = p.point;
  int from = f;
  double first_gap = -1;
  for (int crossing = 0; crossing < kMaxCrossings; ++crossing) {
    const RayHit h = ctx.rays.Cast(origin, p.normal, from);
    if (!h.hit()) return false;
    if (first_gap < 0) first_gap = h.distance;
    if (h.face != f && members.count(h.face)) {
      const Vec3 gap = p.point + p.normal * (0.5 * first_gap);
      return DepthToInnerSide(s, gap) > kOutsideSkinDepthT * skin_thickness;
    }
    origin = origin + p.normal * h.distance;
    from = h.face;
  }
  return false;
}

// 4.4.3.5 (E) Step 7: concave wall type from the candidate inner groups left outside.
ConcavityType WallType(const OuterState& s) {
  const StageContext& ctx = s.ctx;
  const double min_area =
      kMinConcaveRegionAreaT2 * s.sep.shell_thickness * s.sep.shell_thickness;
  const double skin_t = SkinThickness(s);
  // Groups holding pieces of one surface are checked as one (4.3: "a smooth face is
  // often partitioned into many pieces"): a vertical rib crossing the part is cut by it
  // into a rib on each of two opposite walls whose sides are pieces of one plane; the
  // regions between two such ribs, one on each wall, are one group of the same ribs.
  const std::vector<std::vector<int>>& cif = s.sep.outer_candidate_inner_groups;
  const int n = static_cast<int>(cif.size());
  std::map<int, int> group_of;
  for (int g = 0; g < n; ++g) {
    for (int f : cif[g]) group_of[f] = g;
  }
  UnionFind sharing(n);
  for (int g = 0; g < n; ++g) {
    for (int f : cif[g]) {
      if (ctx.IsFillet(f)) continue;
      for (int o : ctx.same_surface[f]) {
        const auto it = group_of.find(o);
        if (it != group_of.end() && !ctx.IsFillet(o)) sharing.Union(it->second, g);
      }
    }
  }
  std::map<int, std::vector<int>> merged;
  for (int g = 0; g < n; ++g) {
    std::vector<int>& m = merged[sharing.Find(g)];
    m.insert(m.end(), cif[g].begin(), cif[g].end());
  }
  for (const auto& [root, g] : merged) {
    std::set<int> members(g.begin(), g.end());
    bool facing_up = false;
    int n_cif = 0;
    double area = 0;
    // n_cif counts lines, one per sample as 4.1.2's m_ci does (with one sample per
    // face, the paper's face count): two ribs side by side on one wall, standing on a
    // girdle, make a concave region whose two sides alone look at each other, as the
    // ribs of a slab crossing the part do on each wall.
    for (int f : g) {
      area += ctx.face(f).area;
      facing_up |= ctx.Theta(f) <= ctx.params.draft_angle_deg;
      for (size_t k = 0; k < ctx.face(f).samples.size() && n_cif <= 2; ++k) {
        n_cif += SampleLineMeetsGroupOutsideSkin(s, f, k, members, skin_t) ? 1 : 0;
      }
    }
    if (facing_up && n_cif > 2 && area >= min_area) return ConcavityType::kConcave;
  }
  return ConcavityType::kNonConcave;
}

bool IsShellOuterType(const OuterState& s, int f) {
  return s.Outer(f) && (s.Is(f, FaceType::kOuterWall) || s.Is(f, FaceType::kOuterBottom) ||
                        s.Is(f, FaceType::kFlange));
}

// 4.4.5.1 (5): "when a fillet exists between a protrusion and other types of faces, it
// is regarded as a protrusion face". Where the fillet data say which faces it blends,
// that is the test: a blend of a protrusion with anything is the protrusion's (a rib's
// root fillet, also where it runs round the wall's corner). The paper's counts c_p / c_w,
// then l_p / l_w, over the adjacent faces settle blends without that data. To a fixed
// point: a vertex blend learns its side from the edge blends it joins.
void ReassignOuterFillets(OuterState& s) {
  const StageContext& ctx = s.ctx;
  for (bool changed = true; changed;) {
    changed = false;
    for (int f = 0; f < ctx.FaceCount(); ++f) {
      if (!s.Outer(f) || !ctx.IsFillet(f) || !IsShellOuterType(s, f)) continue;
      bool to_protrusion = false;
      const std::vector<int>& joins = ctx.fillets.Of(f).joins;
      if (!joins.empty()) {
        for (int j : joins) to_protrusion |= s.Is(j, FaceType::kOuterProtrusion);
      } else {
        int c_p = 0, c_w = 0;
        double l_p = 0, l_w = 0;
        for (int a : ctx.face(f).adjacent) {
          double len = 0;
          for (int e : ctx.model.EdgesBetween(f, a)) len += ctx.edge(e).length;
          if (s.Is(a, FaceType::kOuterProtrusion)) {
            ++c_p;
            l_p += len;
          } else if (s.Is(a, FaceType::kOuterWall)) {
            ++c_w;
            l_w += len;
          }
        }
        to_protrusion = c_p > 0 && (c_p > c_w || (c_p == c_w && l_p >= l_w));
      }
      if (to_protrusion) {
        s.type[f] = FaceType::kOuterProtrusion;
        changed = true;
      }
    }
  }
}

// Pieces of one surface split by an edge that is no feature (coplanar faces meeting
// flat, e.g. a rib's end flush with the rib it crosses) are one face to the designer:
// a piece touching a protrusion piece that way is protrusion too.
void SpreadProtrusionAcrossFlatEdges(OuterState& s) {
  const StageContext& ctx = s.ctx;
  const std::vector<std::vector<int>>& same = ctx.same_surface;
  std::vector<int> stack;
  for (int f = 0; f < ctx.FaceCount(); ++f) {
    if (s.Outer(f) && s.Is(f, FaceType::kOuterProtrusion) && !ctx.IsFillet(f)) stack.push_back(f);
  }
  while (!stack.empty()) {
    const int p = stack.back();
    stack.pop_back();
    for (int g : same[p]) {
      if (!s.Outer(g) || ctx.IsFillet(g) || !IsShellOuterType(s, g)) continue;
      if (ctx.model.EdgesBetween(p, g).empty()) continue;
      s.type[g] = FaceType::kOuterProtrusion;
      stack.push_back(g);
    }
  }
}

// A ray from face f that meets the part's far side `distance` away, across the part's
// whole extent along f's normal (an end face of a wall seeing the wall's other end along
// its length, a thick bottom slab's edge strips seeing each other), passes through the
// shell itself seen edge-on, not through something standing out of it: no witness of a
// protrusion in 4.4.5 (a protrusion is thinner than the part it stands on).
bool AcrossWholePart(const StageContext& ctx, int f, double distance) {
  const Vec3& nrm = ctx.face(f).primary.normal;
  const Vec3 size = ctx.model.box().Size();
  const double extent =
      std::abs(nrm.x) * size.x + std::abs(nrm.y) * size.y + std::abs(nrm.z) * size.z;
  return distance >= 0.9 * extent;
}

// 4.4.5.1 Step 9-1 (concave wall type).
void ProtrusionsConcaveWall(OuterState& s) {
  const StageContext& ctx = s.ctx;
  // (1) the face behind is another outer face: a protrusion.
  for (int f = 0; f < ctx.FaceCount(); ++f) {
    if (!IsShellOuterType(s, f)) continue;
    double distance = 0;
    const int fc = ctx.rays.ClosestFace(f, RayDir::kAntiNormal, &distance);
    if (fc >= 0 && s.Outer(fc) && !s.SkirtPair(f, fc) && !AcrossWholePart(ctx, f, distance)) {
      s.type[f] = FaceType::kOuterProtrusion;
    }
  }
  // (2) an outer wall on top of a protrusion: more convex than concave edges to it.
  // Fillets are settled by (5) from the faces they blend (a wall's rounded corner
  // meets a rib's blends tangentially, which reads as both convex and concave).
  // A wall on the parting line (or next to a transition face) is the shell's own skin,
  // never the top of a protrusion, as in 9-2 (a): a latch pocket sunk into the wall's
  // foot meets it convexly, as a rib's top meets the rib's side.
  std::vector<int> to_protrusion;
  for (int f = 0; f < ctx.FaceCount(); ++f) {
    if (!s.Outer(f) || !s.Is(f, FaceType::kOuterWall) || ctx.IsFillet(f)) continue;
    if (AdjacentToType(s, f, FaceType::kTransition) || s.on_parting_line[f]) continue;
    int c_v = 0, c_c = 0;
    for (int a : ctx.face(f).adjacent) {
      if (!s.Is(a, FaceType::kOuterProtrusion)) continue;
      c_v += ConnectedConvexly(ctx, f, a) ? 1 : 0;
      c_c += ConnectedConcavely(ctx, f, a) ? 1 : 0;
    }
    if (c_v + c_c > 0 && c_v >= c_c) to_protrusion.push_back(f);
  }
  for (int f : to_protrusion) s.type[f] = FaceType::kOuterProtrusion;
  SpreadProtrusionAcrossFlatEdges(s);
  ReassignOuterFillets(s);
  // (11)-(13) a protrusion group none of whose faces sees a face of the same group
  // behind it is no protrusion: it is outer bottom.
  for (const auto& g : GroupsOf(s, FaceType::kOuterProtrusion)) {
    std::set<int> members(g.begin(), g.end());
    bool c = false;
    for (int f : g) {
      const int fc = ctx.rays.ClosestFace(f, RayDir::kAntiNormal);
      c |= fc >= 0 && members.count(fc) > 0;
    }
    if (!c) {
      for (int f : g) s.type[f] = FaceType::kOuterBottom;
    }
  }
}

// Outer shell faces on one surface with a piece whose ray along -n_f meets the inner
// skin one wall behind. A modeller's split lines cut a wall into strips (the band of a
// side wall along a thick bottom, an end wall around a slot); a strip seen edge-on
// along the bottom slab meets only outer faces behind it, yet the surface is the wall
// (paper 4.3: "a smooth face is often partitioned into many pieces"), no protrusion.
std::vector<bool> ShellWallSurfaces(const OuterState& s) {
  const StageContext& ctx = s.ctx;
  const int n = ctx.FaceCount();
  std::vector<bool> shell(n, false);
  std::vector<bool> seen(n, false);
  const double reach = 1.5 * s.sep.shell_thickness;
  for (int f = 0; f < n; ++f) {
    if (seen[f] || !IsShellOuterType(s, f) || ctx.same_surface[f].empty()) continue;
    // The pieces of f's surface joined to it by edges.
    std::vector<int> piece{f}, stack{f};
    seen[f] = true;
    while (!stack.empty()) {
      const int p = stack.back();
      stack.pop_back();
      for (int g : ctx.same_surface[p]) {
        if (seen[g] || !IsShellOuterType(s, g) || ctx.model.EdgesBetween(p, g).empty()) continue;
        seen[g] = true;
        piece.push_back(g);
        stack.push_back(g);
      }
    }
    // One wall behind (4.4.5.2): within 1.5 wall thicknesses, as IsSkin reads the skin.
    // A piece of a girdle rib's underside where a vertical rib stands on it sees the inner
    // side too, but up through the rib and the wall's whole height (the rim): no wall.
    bool wall = false;
    for (int p : piece) {
      double distance = 0;
      const int behind = ctx.rays.ClosestFace(p, RayDir::kAntiNormal, &distance);
      wall = wall || (s.IsInnerFace(behind) && distance <= reach);
    }
    if (!wall) continue;
    for (int p : piece) shell[p] = true;
  }
  return shell;
}

// The main outer bottom: the large faces of Max(GB) (a modeller may leave it in pieces)
// and faces on their surface (the island of an engraved "O"), not the small faces that
// joined its group (a rib's tip stands out of the bottom's plane).
std::vector<bool> MainBottomFaces(const StageContext& ctx, const std::set<int>& max_gb) {
  double largest = 0;
  for (int b : max_gb) largest = std::max(largest, ctx.face(b).area);
  std::vector<bool> large(ctx.FaceCount(), false), main(ctx.FaceCount(), false);
  for (int b : max_gb) large[b] = ctx.face(b).area >= 0.5 * largest;
  for (int b : max_gb) {
    main[b] = large[b];
    for (int o : ctx.same_surface[b]) main[b] = main[b] || large[o];
  }
  return main;
}

// Whether most of f's rays along -n_f run through the bottom slab itself: halfway along,
// the main outer bottom lies right below (within 1.5 wall thicknesses) and an inner
// face right above. Pockets sunk into the outer bottom (rubber-foot pockets, a logo, a
// grip ramp) see each other's sides through the floor between them, as a rib's sides
// see each other through the rib (4.4.5.2 (B)); but what lies between them is the shell,
// not something standing out of it. Halfway through a rib on the bottom, the face below
// is the rib's own tip, never the main bottom.
// Whether over half of f's samples (by weight) pass `probe` at the point halfway along
// their ray behind f (-n_f): where that ray runs through material.
bool MostHalfwayPointsPass(const StageContext& ctx, int f,
                           const std::function<bool(const Vec3& halfway)>& probe) {
  const FaceInfo& fi = ctx.face(f);
  double passed = 0, total = 0;
  for (size_t i = 0; i < fi.samples.size(); ++i) {
    const FaceSample& fs = fi.samples[i];
    total += fs.weight;
    const RayHit& behind = ctx.rays.SampleHit(f, RayDir::kAntiNormal, i);
    if (!behind.hit()) continue;
    if (probe(fs.point - fs.normal * (0.5 * behind.distance))) passed += fs.weight;
  }
  return total > 0 && passed > 0.5 * total;
}

bool RaysRunThroughTheBottomSlab(const OuterState& s, int f,
                                 const std::vector<bool>& main_bottom) {
  const StageContext& ctx = s.ctx;
  const double reach = 1.5 * s.sep.shell_thickness;
  return MostHalfwayPointsPass(ctx, f, [&](const Vec3& halfway) {
    const RayHit below = ctx.rays.Cast(halfway, Vec3{0, 0, -1}, -1);
    if (!below.hit() || below.distance > reach || !main_bottom[below.face]) return false;
    const RayHit above = ctx.rays.Cast(halfway, Vec3{0, 0, 1}, -1);
    return above.hit() && above.distance <= reach && s.IsInnerFace(above.face);
  });
}

// The face behind f along -n_f (4.4.5.2 (1)) seen through the bores of through holes:
// a bore is air, not material behind f. A tube standing out of the wall round a bore
// through tube and wall (a cable gland) has its side's ray cross the bore and meet the
// tube's own far side; the bore (on neither side: it opens inside and outside) would
// otherwise stop the ray and the tube would have no member in G1. `fc` is f's closest
// face; only when it is such a bore is the primary ray followed on past it.
int BehindThroughBores(const OuterState& s, int f, int fc, double* distance) {
  const StageContext& ctx = s.ctx;
  auto bore = [&](int g) { return g >= 0 && s.sep.side[g] == Side::kThroughHole; };
  if (!bore(fc)) return fc;
  const FaceSample& p = ctx.face(f).primary;
  const Vec3 dir = p.normal * -1.0;
  Vec3 origin = p.point;
  int from = f;
  double travelled = 0;
  for (int crossing = 0; crossing < 8; ++crossing) {
    const RayHit h = ctx.rays.Cast(origin, dir, from);
    if (!h.hit()) return -1;
    travelled += h.distance;
    if (!bore(h.face)) {
      if (distance != nullptr) *distance = travelled;
      return h.face;
    }
    origin = origin + dir * h.distance;
    from = h.face;
  }
  return fc;
}

// Whether f is the shell's outer skin: some of it has the inner skin right behind it
// along -n_f, about one wall thickness away (section 3: the outer face of a thin shell
// has an inner face one thickness behind; where something is moulded onto the inside
// the wall is thicker, so not all of it need). A protrusion stands wholly outside the
// skin: behind its top (a boss's end, a rib's crest) lies its own height of material too.
bool IsSkin(const OuterState& s, int f) {
  const StageContext& ctx = s.ctx;
  const double reach = 1.5 * s.sep.shell_thickness;
  for (size_t i = 0; i < ctx.face(f).samples.size(); ++i) {
    const RayHit& h = ctx.rays.SampleHit(f, RayDir::kAntiNormal, i);
    if (h.hit() && h.distance <= reach && s.IsInnerFace(h.face)) return true;
  }
  return false;
}

// Whether most of f's rays along -n_f run inside the shell's own wall: halfway along,
// a shell face next to f (across fillets) lies right outside along its normal, and the
// inner side right inside. The sides of an engraving in a wall see each other through
// the wall's material, as RaysRunThroughTheBottomSlab finds for the bottom; halfway
// through a rib on the wall, the face outside is the rib's crest, no shell face.
bool RaysRunInsideTheWall(const OuterState& s, int f, const std::vector<bool>& shell) {
  const StageContext& ctx = s.ctx;
  const double reach = 1.5 * s.sep.shell_thickness;
  const FaceInfo& fi = ctx.face(f);
  std::vector<Vec3> outward;
  for (int a : ctx.across_fillets[f]) {
    // The skin the ray runs along: its normal across f's.
    const Vec3& n = ctx.face(a).primary.normal;
    if (shell[a] && !ctx.IsFillet(a) && std::abs(n.Dot(fi.primary.normal)) < 0.5) {
      outward.push_back(n);
    }
  }
  if (outward.empty()) return false;
  return MostHalfwayPointsPass(ctx, f, [&](const Vec3& halfway) {
    for (const Vec3& u : outward) {
      const RayHit out = ctx.rays.Cast(halfway, u, -1);
      if (!out.hit() || out.distance > reach || !shell[out.face]) continue;
      const RayHit in = ctx.rays.Cast(halfway, -u, -1);
      if (in.hit() && in.distance <= reach && s.IsInnerFace(in.face)) return true;
    }
    return false;
  });
}

// 4.4.5.2 Step 9-2 (non-concave wall type).
void ProtrusionsNonConcaveWall(OuterState& s, const std::set<int>& max_gb) {
  const StageContext& ctx = s.ctx;
  const std::vector<bool> shell_surface = ShellWallSurfaces(s);
  const std::vector<bool> main_bottom = MainBottomFaces(ctx, max_gb);
  // The shell's own faces: the skin, the main bottom, the faces on the parting line.
  // The skin runs on from the parting line or the main bottom through faces with the
  // inner side one wall behind them. A low raised feature (a logo's letter, a pad on
  // the wall) has less than half a wall of material above the skin, so its top passes
  // the thickness test, but its own sides cut it off from the skin (section 3). The skin
  // never runs on across a concave edge: that is the foot of something standing on it
  // (a gusset under a mounting ear, whose slope passes the test near the wall). Convex
  // fillets pass it on without the test: a large round on the skin's edge has its inner
  // corner more than 1.5 t behind it (the carrying case's back, rounded all round).
  const int n = ctx.FaceCount();
  std::vector<bool> shell(n, false), thin(n, false), skin(n, false);
  std::vector<int> reach;
  for (int f = 0; f < n; ++f) {
    thin[f] = s.Outer(f) && IsSkin(s, f);
    if (s.Outer(f) && (main_bottom[f] || s.on_parting_line[f])) {
      skin[f] = thin[f];
      reach.push_back(f);
    }
  }
  std::vector<bool> reached(n, false);
  for (int f : reach) reached[f] = true;
  while (!reach.empty()) {
    const int f = reach.back();
    reach.pop_back();
    for (int a : ctx.face(f).adjacent) {
      if (reached[a] || !s.Outer(a) || ConnectedConcavely(ctx, f, a)) continue;
      const bool fillet = ctx.IsFillet(a);
      if (fillet ? !ctx.fillets.Of(a).convex : !thin[a]) continue;
      reached[a] = true;
      skin[a] = thin[a];
      reach.push_back(a);
    }
  }
  for (int f = 0; f < n; ++f) {
    // A piece of a skin face's surface is the skin too (4.3: "a smooth face is often
    // partitioned into many pieces"), as the island inside an engraved letter.
    bool on_skin = skin[f];
    for (int o : ctx.same_surface[f]) on_skin = on_skin || skin[o];
    shell[f] = s.Outer(f) && (main_bottom[f] || s.on_parting_line[f] || on_skin);
  }
  std::set<int> g1, g2;
  for (int f = 0; f < ctx.FaceCount(); ++f) {
    const bool outer_hole = s.Outer(f) && ctx.holes.IsHoleFace(f);
    if (!IsShellOuterType(s, f) && !outer_hole) continue;
    if (shell_surface[f]) continue;
    int fc = ctx.rays.ClosestFace(f, RayDir::kAntiNormal);
    if (outer_hole) {
      if (fc >= 0 && s.Outer(fc) && !s.SkirtPair(f, fc)) g2.insert(f);  // (d)
      continue;
    }
    if (AdjacentToType(s, f, FaceType::kTransition) || s.on_parting_line[f]) continue;  // (a)
    // The main outer bottom is the shell (Max(GB_i), 4.4.3.4 (D)), never a protrusion's
    // face, nor is an up-facing face right above it with nothing but material between
    // (the top of the plate the bottom belongs to). A base plate round the foot of a
    // tube open at both ends (a collar) has its top right above its bottom; the rim's
    // rays then meet the top, no member. Only where separation found the inner side:
    // without one there is no shell to read.
    const bool plate_top = fc >= 0 && main_bottom[fc] &&
                           ctx.Theta(f) <= ctx.params.draft_angle_deg;
    if (!s.sep.parting_line.empty() && (main_bottom[f] || plate_top)) continue;
    fc = BehindThroughBores(s, f, fc, nullptr);
    if (fc >= 0 && (s.Outer(fc) || fc == f) && !s.SkirtPair(f, fc) &&
        !RaysRunThroughTheBottomSlab(s, f, main_bottom) && !RaysRunInsideTheWall(s, f, shell)) {
      g1.insert(f);  // (b), (c)
    }
  }
  // (B) members whose ray meets another member are protrusion faces.
  // A boss with a blind hole: its outer side sees the hole (G2) behind it and the hole
  // sees the side (G1), so each stack is checked against both.
  // The member met must stand out of the skin together with f, as 9-1 (11) asks the
  // line to meet a face of the same protrusion group: both in one connected set of outer
  // faces that are not the shell's own. Pockets and engraved letters sunk into a wall or
  // the bottom see each other's sides through the shell's material, with skin between.
  std::vector<int> standing(ctx.FaceCount(), -1);
  {
    const auto sets = ConnectedGroups(
        ctx.model, [&](int f) { return s.Outer(f) && !shell[f]; }, [](int) { return true; });
    for (size_t i = 0; i < sets.size(); ++i) {
      for (int f : sets[i]) standing[f] = static_cast<int>(i);
    }
  }
  std::set<int> protrusion;
  for (const std::set<int>* stack : {&g1, &g2}) {
    for (int f : *stack) {
      double distance = 0;
      int fc = ctx.rays.ClosestFace(f, RayDir::kAntiNormal, &distance);
      if (stack == &g1) fc = BehindThroughBores(s, f, fc, &distance);
      if (fc >= 0 && (g1.count(fc) || g2.count(fc)) && !AcrossWholePart(ctx, f, distance) &&
          standing[f] >= 0 && standing[f] == standing[fc]) {
        protrusion.insert(f);
      }
    }
  }
  for (int f : protrusion) s.type[f] = FaceType::kOuterProtrusion;
  // (C) grow across convex connections (a boss's top from its side). The shell's own
  // faces never grow in: the outer walls of a box meet each other convexly, so from one
  // wrong protrusion face the growth would run over the whole skin.
  std::vector<int> stack(protrusion.begin(), protrusion.end());
  while (!stack.empty()) {
    const int f = stack.back();
    stack.pop_back();
    for (int a : ctx.face(f).adjacent) {
      if (!IsShellOuterType(s, a) || max_gb.count(a) || shell[a]) continue;
      if (!ConnectedConvexly(ctx, f, a)) continue;
      s.type[a] = FaceType::kOuterProtrusion;
      stack.push_back(a);
    }
  }
  SpreadProtrusionAcrossFlatEdges(s);
  // A bottom face ringed by protrusion faces only is the end of one (a boss on the
  // bottom whose drafted side was first taken for bottom, the floor of its blind
  // hole): protrusion.
  for (bool changed = true; changed;) {
    changed = false;
    for (int f = 0; f < ctx.FaceCount(); ++f) {
      if (!s.Outer(f) || !s.Is(f, FaceType::kOuterBottom)) continue;
      bool ringed = !ctx.face(f).adjacent.empty();
      for (int a : ctx.face(f).adjacent) ringed = ringed && s.Is(a, FaceType::kOuterProtrusion);
      if (ringed) {
        s.type[f] = FaceType::kOuterProtrusion;
        changed = true;
      }
    }
  }
  ReassignOuterFillets(s);
}

}  // namespace

OuterResult RecognizeOuterFaces(const StageContext& ctx, const SeparationResult& sep,
                                const TransitionResult& transition) {
  const int n = ctx.FaceCount();
  OuterState s{ctx, sep, transition, std::vector<std::optional<FaceType>>(n),
               std::vector<bool>(n, false), {}};
  std::vector<double> pl_length(n, 0.0), pl_length_onto_transition(n, 0.0);
  for (int e : sep.parting_line) {
    const EdgeInfo& ei = ctx.edge(e);
    for (int f : {ei.face0, ei.face1}) {
      if (f < 0 || !s.Outer(f)) continue;
      pl_length[f] += ei.length;
      const int g = ei.Other(f);
      if (g >= 0 && g < n && transition.is_transition[g]) {
        pl_length_onto_transition[f] += ei.length;
      }
    }
  }
  // A face that faces down (the bottom) and meets the parting line over a small share
  // of its boundary only (where an inner face runs down to it through a notch in the
  // outline, as the inner floor reaches the outer wall through a slot in 4.2) is not on
  // it: it keeps its Region II type instead of becoming a wall by step 1 (4.4.1 (1)).
  // Only its edges onto transition faces count: 4.4.1 (1) makes walls of the faces that
  // hang from the transition, and the far end of a part open at both ends meets the
  // parting line also where the bore (an inner wall, no transition: core/transition.cc
  // MeetsPartingLineOnlyAtItsFoot) stands on it, when a slit runs the parting line down
  // to it (families_compartments.h).
  for (int f = 0; f < n; ++f) {
    if (pl_length[f] <= 0) continue;
    double perimeter = 0;
    for (int e : ctx.face(f).edges) perimeter += ctx.edge(e).length;
    const bool faces_down = ctx.Theta(f) >= ctx.params.facing_down_angle_deg;
    s.on_parting_line[f] = !faces_down || pl_length_onto_transition[f] >= 0.1 * perimeter;
  }
  OuterResult r;
  InitialWallBottom(s);
  std::set<int> g_cb;
  const std::vector<int> g_cw = DetectConcaveBottom(s, &g_cb);
  std::set<int> max_gb;
  if (g_cw.empty()) {
    r.bottom_type = ConcavityType::kNonConcave;
    r.step_transition = UpdateTransition(s);
    if (r.step_transition) {
      // The parting line moved outward: the next layer is on it now.
      for (int f = 0; f < n; ++f) {
        if (!s.Outer(f) || s.Is(f, FaceType::kTransition)) continue;
        for (int a : ctx.face(f).adjacent) {
          if (s.Is(a, FaceType::kTransition) && s.Outer(a)) s.on_parting_line[f] = true;
        }
      }
    }
    ModifyBottomAndWall(s, &max_gb);
    RecognizeFlanges(s, max_gb);
    FinalWallBottom(s, max_gb);
  } else {
    // 4.4.4 Concave bottom: the ring G_cb is the first bottom region; the sunken
    // region (G_cw and beyond) is split again into wall / bottom by facing (as in
    // steps 1, 4, 5), then flanges as for the non-concave type.
    r.bottom_type = ConcavityType::kConcave;
    // The skirt: foot ring, the sunken region's walls next to it, the outer walls, and
    // the fillets blending them.
    for (int f : g_cb) s.skirt.insert(f);
    for (int f = 0; f < n; ++f) {
      if (s.Outer(f) && s.Is(f, FaceType::kOuterWall) && s.on_parting_line[f]) s.skirt.insert(f);
    }
    for (int f : g_cw) {
      for (int a : ctx.across_fillets[f]) {
        if (g_cb.count(a)) s.skirt.insert(f);
      }
    }
    std::set<int> outer_walls;
    for (int f = 0; f < n; ++f) {
      if (s.Outer(f) && s.Is(f, FaceType::kOuterWall) && !ctx.IsFillet(f)) {
        // Outer walls connected to the parting line's walls.
        for (int a : ctx.across_fillets[f]) {
          // A face meeting the skirt concavely stands on it (a handle lug on a cup's
          // wall): a protrusion's face, not the skirt's (4.4.5).
          if (ConnectedConcavely(ctx, f, a)) continue;
          if (s.skirt.count(a) && !g_cw.empty() &&
              std::find(g_cw.begin(), g_cw.end(), f) == g_cw.end()) {
            outer_walls.insert(f);
          }
        }
      }
    }
    s.skirt.insert(outer_walls.begin(), outer_walls.end());
    for (int f = 0; f < n; ++f) {
      if (!s.Outer(f) || !ctx.IsFillet(f)) continue;
      bool all_in = true;
      for (int j : ctx.fillets.Of(f).joins) all_in &= s.skirt.count(j) > 0;
      if (all_in) s.skirt.insert(f);
    }
    // Blends on the skirt's inner side (between its walls and the sunken bottom, and
    // their corner blends) are the skirt too: the foot's corner blend looks diagonally
    // through the skirt onto them. One pass over a snapshot, so it does not run on along
    // chains of blends to a rib in the recess.
    {
      const std::set<int> snapshot = s.skirt;
      for (int f = 0; f < n; ++f) {
        if (!s.Outer(f) || !ctx.IsFillet(f) || snapshot.count(f)) continue;
        for (int j : ctx.fillets.Of(f).joins) {
          if (snapshot.count(j)) {
            s.skirt.insert(f);
            break;
          }
        }
      }
    }
    for (int f : g_cw) {
      s.type[f] = ctx.Theta(f) > ctx.params.facing_down_angle_deg ? FaceType::kOuterBottom
                                                                   : FaceType::kOuterWall;
    }
    // The main bottom: the ring and the sunken region's own bottom (its largest
    // facing-down group by area), not every facing-down face in it: the end faces of
    // bosses standing in the recess are protrusions (4.4.5).
    max_gb = g_cb;
    {
      const std::set<int> cw(g_cw.begin(), g_cw.end());
      std::vector<int> best;
      double best_area = -1;
      for (const auto& g : ConnectedGroups(
               ctx.model,
               [&](int f) { return cw.count(f) > 0 && s.Is(f, FaceType::kOuterBottom); },
               [](int) { return true; })) {
        double a = 0;
        for (int f : g) a += ctx.face(f).area;
        if (a > best_area) best_area = a, best = g;
      }
      max_gb.insert(best.begin(), best.end());
    }
    RecognizeFlanges(s, max_gb);
  }
  r.wall_type = WallType(s);
  if (r.wall_type == ConcavityType::kConcave) {
    ProtrusionsConcaveWall(s);
  } else {
    ProtrusionsNonConcaveWall(s, max_gb);
  }
  r.type = std::move(s.type);
  return r;
}

}  // namespace shellseg
