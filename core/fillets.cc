#include "core/fillets.h"

#include <algorithm>
#include <map>
#include <array>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <tuple>
#include <numeric>
#include <set>

#include <BRepAdaptor_Surface.hxx>
#include <BRepLProp_SLProps.hxx>
#include <BRepTools.hxx>
#include <BRep_Tool.hxx>
#include <Geom2d_Curve.hxx>
#include <Geom_Surface.hxx>
#include <TopLoc_Location.hxx>
#include <Standard_Failure.hxx>
#include <TopoDS.hxx>
#include <gp_Pnt2d.hxx>
#include <gp_Vec2d.hxx>

#include "core/stage_context.h"
#include "core/union_find.h"

namespace shellseg {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Where a face's curvature is sampled, as fractions of its UV bounds: a plus through
// the middle, away from the trimmed border where exported B-spline blends may run over
// their boundary curves. Whichever parameter runs along a blend's spine, three of the
// five points lie on the middle line of its cross-section, so the median is the
// radius there.
constexpr double kSamplePlus[][2] = {{0.5, 0.2}, {0.5, 0.8}, {0.2, 0.5}, {0.8, 0.5}};
// An edge runs along a blend's spine ("long side") when its tangent makes more than
// 60 degrees with the direction of strongest curvature (|cos| < 0.5); an edge along
// that direction is an end of the blend (an arc of its cross-section).
constexpr double kSideEdgeMaxCos = 0.5;
// Principal curvatures within 20% of each other: the point is (nearly) umbilic, as on
// a spherical corner patch, and has no spine direction.
constexpr double kUmbilicRatio = 0.8;
// A concave blend whose cross-section turns through (nearly) 180 degrees joins two
// parallel faces that face each other: there was no edge to blend; it is the round
// end of a slot or groove, left to hole recognition.
constexpr double kSlotEndSpanDeg = 175.0;
// A VBF meets at least this many edge blends (paper section 3: three fillets meeting
// at a vertex).
constexpr int kVertexBlendMinFillets = 3;
// A chain's terminal joins it only along at least this share of the longest terminal's
// run along its sides (step 5), unless it is the face at the far end of the turn of a
// blend that runs along one long face only.
constexpr double kJoinMinSideShare = 0.1;
// A terminal lies at the far end of a blend's turn from another when the chain's normals
// where it meets the two make more than this (0 on one side of the blend; a wall-to-floor
// blend turns through nearly 90 degrees).
constexpr double kFarEndMinTurnDeg = 45.0;
// Faces of one blend chain have radii within this factor of each other (step 3).
constexpr double kChainMaxRadiusRatio = 3.0;
// Faces whose curvature at their primary point is below this share of 1/r_max (radius
// above twice r_max there) are not probed further.
constexpr double kPrefilterCurvatureShare = 0.5;

Vec3 ToVec(const gp_Vec& v) { return {v.X(), v.Y(), v.Z()}; }

// What sampling a curved face says about it as a blend.
struct BlendProbe {
  bool valid = false;
  double radius_mm = kInf;  // median over samples of 1/|strongest curvature|
  bool convex = false;      // majority of samples bulge outward
};

// Strongest principal curvature at (u, v): signed value and its direction.
struct PrincipalCurvature {
  bool defined = false;
  bool umbilic = false;
  double value = 0;  // signed, w.r.t. the surface's own normal D1u x D1v
  gp_Dir direction;
  gp_Dir surface_normal;
};

PrincipalCurvature StrongestCurvature(const BRepAdaptor_Surface& surface, double u,
                                      double v) {
  PrincipalCurvature pc;
  BRepLProp_SLProps props(surface, u, v, 2, Precision::Confusion());
  if (!props.IsNormalDefined() || !props.IsCurvatureDefined()) return pc;
  const double kmax = props.MaxCurvature(), kmin = props.MinCurvature();
  gp_Dir dmax, dmin;
  if (props.IsUmbilic()) {
    pc.umbilic = true;
  } else {
    props.CurvatureDirections(dmax, dmin);
  }
  const bool max_is_strongest = std::abs(kmax) >= std::abs(kmin);
  pc.value = max_is_strongest ? kmax : kmin;
  const double weaker = max_is_strongest ? std::abs(kmin) : std::abs(kmax);
  if (weaker >= kUmbilicRatio * std::abs(pc.value)) pc.umbilic = true;
  if (!pc.umbilic) pc.direction = max_is_strongest ? dmax : dmin;
  pc.surface_normal = props.Normal();
  pc.defined = true;
  return pc;
}

// Convex w.r.t. the outward normal: OCCT's normal curvature is D2 . n / |D1|^2, so a
// surface bending away from n (centre of curvature on the -n side) has k < 0.
bool BulgesOutward(const PrincipalCurvature& pc, double orientation_sign) {
  return pc.value * orientation_sign < 0;
}

// `surface` is the face's restricted adaptor: its parameter range is the face's UV
// bounds (BRepAdaptor_Surface(face, true) loads BRepTools::UVBounds).
BlendProbe ProbeFace(const BRepAdaptor_Surface& surface, double orientation_sign,
                     double r_max) {
  BlendProbe probe;
  try {
    const double u0 = surface.FirstUParameter(), u1 = surface.LastUParameter();
    const double v0 = surface.FirstVParameter(), v1 = surface.LastVParameter();
    // The centre first: a blend is most curved across its middle (G2 blends flatten
    // toward their edges), so a centre flatter than r_max settles it in one evaluation.
    // Most curved faces of a part are walls and leave here.
    const PrincipalCurvature centre =
        StrongestCurvature(surface, 0.5 * (u0 + u1), 0.5 * (v0 + v1));
    if (centre.defined && std::abs(centre.value) * r_max < 1) {
      probe.valid = true;
      probe.radius_mm = std::abs(centre.value) > 1e-12 ? 1.0 / std::abs(centre.value) : kInf;
      return probe;
    }
    std::vector<double> radii;
    int convex_votes = 0, votes = 0;
    auto add = [&](const PrincipalCurvature& pc) {
      if (!pc.defined) return;
      radii.push_back(std::abs(pc.value) > 1e-12 ? 1.0 / std::abs(pc.value) : kInf);
      if (std::abs(pc.value) > 1e-12) {
        ++votes;
        convex_votes += BulgesOutward(pc, orientation_sign) ? 1 : 0;
      }
    };
    add(centre);
    for (const auto& uv : kSamplePlus) {
      add(StrongestCurvature(surface, u0 + uv[0] * (u1 - u0), v0 + uv[1] * (v1 - v0)));
    }
    if (radii.empty()) return probe;
    std::nth_element(radii.begin(), radii.begin() + radii.size() / 2, radii.end());
    probe.radius_mm = radii[radii.size() / 2];
    probe.convex = 2 * convex_votes > votes;
    probe.valid = true;
  } catch (const Standard_Failure&) {
    probe.valid = false;
  }
  return probe;
}

// Cylinders, spheres and tori: the blend radius is the model's (tube radius for a
// torus), and the face bulges outward when its outward normal points away from the
// centre of curvature (the axis, the centre, the tube's centre circle).
BlendProbe ProbeAnalytic(const FaceInfo& fi) {
  BlendProbe probe;
  if (!fi.has_axis || fi.radius <= 0) return probe;
  const Vec3& p = fi.primary.point;
  const Vec3& n = fi.primary.normal;
  const Vec3 a = fi.axis_dir.Normalized();
  const Vec3& o = fi.axis_origin;
  Vec3 centre;
  switch (fi.surface) {
    case SurfaceKind::kCylinder:
      centre = o + a * (p - o).Dot(a);
      break;
    case SurfaceKind::kSphere:
      centre = o;
      break;
    case SurfaceKind::kTorus: {
      const Vec3 in_plane = (p - a * (p - o).Dot(a)) - o;
      if (in_plane.Norm() < 1e-12) return probe;
      centre = o + in_plane.Normalized() * fi.major_radius;
      break;
    }
    default:
      return probe;
  }
  probe.radius_mm = fi.radius;
  probe.convex = n.Dot(p - centre) > 0;
  probe.valid = true;
  return probe;
}

// How a tangent edge sits on a candidate blend face.
struct EdgeOnBlend {
  bool valid = false;
  bool side = false;  // runs along the spine (a long side)
  Vec3 normal;        // outward face normal at the edge's middle
};

EdgeOnBlend ClassifyEdge(const TopoDS_Edge& edge, const TopoDS_Face& face,
                         const BRepAdaptor_Surface& surface, double orientation_sign) {
  EdgeOnBlend out;
  try {
    double first, last;
    Handle(Geom2d_Curve) pcurve = BRep_Tool::CurveOnSurface(edge, face, first, last);
    if (pcurve.IsNull()) return out;
    gp_Pnt2d uv;
    gp_Vec2d duv;
    pcurve->D1(0.5 * (first + last), uv, duv);
    gp_Pnt p;
    gp_Vec su, sv;
    surface.D1(uv.X(), uv.Y(), p, su, sv);
    const gp_Vec tangent = su * duv.X() + sv * duv.Y();
    if (tangent.Magnitude() < 1e-12) return out;
    const PrincipalCurvature pc = StrongestCurvature(surface, uv.X(), uv.Y());
    if (!pc.defined) return out;
    out.side = !pc.umbilic &&
               std::abs(gp_Vec(pc.direction).Dot(tangent.Normalized())) < kSideEdgeMaxCos;
    out.normal = ToVec(gp_Vec(pc.surface_normal) * orientation_sign);
    out.valid = true;
  } catch (const Standard_Failure&) {
    out.valid = false;
  }
  return out;
}

// BRepAdaptor_Surface(face, true): the face's surface loaded with its UV bounds, those
// the model kept where it has them (the same BRepTools::UVBounds).
std::unique_ptr<BRepAdaptor_Surface> RestrictedSurface(const Model& model, int f) {
  const FaceInfo& fi = model.face(f);
  const TopoDS_Face& face = model.occ_face(f);
  if (!fi.has_uv_bounds) return std::make_unique<BRepAdaptor_Surface>(face, /*R=*/true);
  auto surface = std::make_unique<BRepAdaptor_Surface>(face, /*R=*/false);
  TopLoc_Location location;
  const Handle(Geom_Surface)& geometry = BRep_Tool::Surface(face, location);
  if (geometry.IsNull()) return surface;
  surface->ChangeSurface().Load(geometry, fi.u_min, fi.u_max, fi.v_min, fi.v_max);
  return surface;
}

void SortUnique(std::vector<int>* v) {
  std::sort(v->begin(), v->end());
  v->erase(std::unique(v->begin(), v->end()), v->end());
}

// Whether two of the normals make more than `limit_deg` with each other. The normals
// of a long chain repeat (one per side edge, many on the same planar terminal), so
// exact repeats are dropped first and the pair scan stops at the first pair over the
// limit: a chain along a rib grid has hundreds of terminal normals, and the plain scan
// of every pair was quadratic in them.
bool SpansMoreThan(std::vector<Vec3>* normals, double limit_deg) {
  std::vector<Vec3>& n = *normals;
  auto less = [](const Vec3& a, const Vec3& b) {
    return std::tie(a.x, a.y, a.z) < std::tie(b.x, b.y, b.z);
  };
  auto same = [](const Vec3& a, const Vec3& b) {
    return a.x == b.x && a.y == b.y && a.z == b.z;
  };
  std::sort(n.begin(), n.end(), less);
  n.erase(std::unique(n.begin(), n.end(), same), n.end());
  for (size_t i = 0; i < n.size(); ++i) {
    for (size_t j = i + 1; j < n.size(); ++j) {
      if (AngleDeg(n[i], n[j]) > limit_deg) return true;
    }
  }
  return false;
}

}  // namespace

bool IsTangentEdge(const EdgeInfo& e) {
  // length 0: the model could not measure the edge (it leaves such edges "smooth").
  if (e.is_degenerate || e.is_seam || e.face0 < 0 || e.face1 < 0 || e.face0 == e.face1 ||
      e.length <= 0) {
    return false;
  }
  return e.convexity == EdgeConvexity::kSmooth || e.continuity != Continuity::kG0;
}

FilletSet RecognizeFillets(const Model& model, const Params& params) {
  const auto start = std::chrono::steady_clock::now();
  const int nf = model.FaceCount();
  const int ne = model.EdgeCount();
  // Sizes of the per-face and per-edge tables (never negative).
  const size_t face_slots = static_cast<size_t>(std::max(nf, 0));
  const size_t edge_slots = static_cast<size_t>(std::max(ne, 0));
  const double r_max = params.fillet_max_radius_mm;
  FilletSet result;
  result.fillet_of_face.assign(face_slots, -1);

  // One restricted surface adaptor per curved face, made when first needed and shared
  // by the probe (1) and the edge classification (2). Its UV bounds come from the model
  // (the exact part box computed them): BRepAdaptor_Surface(face, true) would walk every
  // pcurve of the face for them again, which was nearly all of this stage.
  std::vector<std::unique_ptr<BRepAdaptor_Surface>> adaptors(face_slots);
  auto surface_of = [&](int f) -> const BRepAdaptor_Surface& {
    if (!adaptors[f]) adaptors[f] = RestrictedSurface(model, f);
    return *adaptors[f];
  };

  // 1. Probe every curved face that has a tangent edge (a blend has at least one).
  std::vector<BlendProbe> probe(face_slots);
  std::vector<double> orientation(face_slots, 1.0);
  std::vector<char> probed(face_slots, 0);
  for (int f = 0; f < nf; ++f) {
    const FaceInfo& fi = model.face(f);
    if (fi.surface == SurfaceKind::kPlane) continue;
    const bool has_tangent = std::any_of(fi.edges.begin(), fi.edges.end(), [&](int e) {
      return IsTangentEdge(model.edge(e));
    });
    if (!has_tangent) continue;
    orientation[f] = model.occ_face(f).Orientation() == TopAbs_REVERSED ? -1.0 : 1.0;
    // The model's curvature at the face's primary point (on the face, near its middle)
    // rejects most walls without an OCCT call; 0 may mean "undefined", so it decides
    // nothing.
    if (fi.max_curvature > 0 && fi.max_curvature * r_max < kPrefilterCurvatureShare) continue;
    probe[f] = ProbeAnalytic(fi);
    if (!probe[f].valid) {
      try {
        probe[f] = ProbeFace(surface_of(f), orientation[f], r_max);
      } catch (const Standard_Failure&) {
        probe[f] = BlendProbe{};
      }
    }
    probed[f] = probe[f].valid && probe[f].radius_mm <= r_max;
  }

  // 2. Classify the tangent edges of the probed faces as sides or ends. side_on[e][k]
  // is for edge e seen from face0 (k = 0) or face1 (k = 1): -1 not classified.
  std::vector<std::array<signed char, 2>> side_on(edge_slots, {-1, -1});
  // Outward normal of the probed face at the middle of each of its side edges.
  std::vector<std::array<Vec3, 2>> side_normal(edge_slots);
  std::vector<char> candidate(face_slots, 0);
  for (int f = 0; f < nf; ++f) {
    if (!probed[f]) continue;
    const TopoDS_Face& face = model.occ_face(f);
    bool has_side = false;
    try {
      const BRepAdaptor_Surface& surface = surface_of(f);
      for (int e : model.face(f).edges) {
        const EdgeInfo& ei = model.edge(e);
        if (!IsTangentEdge(ei)) continue;
        const EdgeOnBlend c = ClassifyEdge(model.occ_edge(e), face, surface, orientation[f]);
        if (!c.valid) continue;
        const int k = ei.face0 == f ? 0 : 1;
        side_on[e][k] = c.side ? 1 : 0;
        side_normal[e][k] = c.normal;
        has_side |= c.side;
      }
    } catch (const Standard_Failure&) {
      continue;
    }
    candidate[f] = has_side;
  }
  auto is_side = [&](int e, int f) {
    return side_on[e][model.edge(e).face0 == f ? 0 : 1] == 1;
  };

  // 3. Chains across the blend: candidates sharing an edge that is a side for both.
  UnionFind chains(nf);
  for (int e = 0; e < ne; ++e) {
    const EdgeInfo& ei = model.edge(e);
    if (!IsTangentEdge(ei) || !candidate[ei.face0] || !candidate[ei.face1]) continue;
    // One blend rounds one edge, all convex or all concave: a convex surface running on
    // tangentially into concave blends (a corner boss's cylinder and its root fillets
    // to the walls, an S-shaped cross-section) is no single blend.
    if (probe[ei.face0].convex != probe[ei.face1].convex) continue;
    // Nor does a small fillet running along a large blend's side (where a rib's top
    // meets a wall-to-bottom blend it crosses): it rounds the rib's edge, not the
    // blend's, and their radii differ many times over.
    const double r0 = probe[ei.face0].radius_mm, r1 = probe[ei.face1].radius_mm;
    if (std::max(r0, r1) > kChainMaxRadiusRatio * std::min(r0, r1)) continue;
    if (is_side(e, ei.face0) && is_side(e, ei.face1)) chains.Union(ei.face0, ei.face1);
  }
  // Terminals of a chain: faces met along members' sides that are not members.
  std::vector<std::vector<int>> terminals(face_slots);  // indexed by chain root
  std::vector<std::vector<Vec3>> terminal_normals(face_slots);
  std::vector<int> concave_members(face_slots, 0), members(face_slots, 0);
  // Length of the chain's sides each terminal runs along (for the joins, step 5).
  std::vector<std::map<int, double>> terminal_length(face_slots);
  // The chain's outward normal where it meets each terminal (the first side edge seen).
  std::vector<std::map<int, Vec3>> terminal_normal(face_slots);
  // Blend terminals whose joins the chain takes on (step 5): those at most
  // kChainMaxRadiusRatio times smaller than the member they meet.
  std::vector<std::set<int>> continuing_blends(face_slots);
  auto collect_terminals = [&]() {
    for (int f = 0; f < nf; ++f) {
      terminals[f].clear();
      terminal_normals[f].clear();
      terminal_length[f].clear();
      terminal_normal[f].clear();
      continuing_blends[f].clear();
      concave_members[f] = members[f] = 0;
    }
    for (int f = 0; f < nf; ++f) {
      if (!candidate[f]) continue;
      const int root = chains.Find(f);
      ++members[root];
      concave_members[root] += probe[f].convex ? 0 : 1;
      for (int e : model.face(f).edges) {
        const EdgeInfo& ei = model.edge(e);
        if (!IsTangentEdge(ei) || !is_side(e, f)) continue;
        const int g = ei.Other(f);
        if (!candidate[g] || chains.Find(g) != root) {
          terminals[root].push_back(g);
          terminal_normals[root].push_back(side_normal[e][ei.face0 == f ? 0 : 1]);
          terminal_length[root][g] += ei.length;
          terminal_normal[root].emplace(g, side_normal[e][ei.face0 == f ? 0 : 1]);
          // A blend many times smaller met along the side rounds the edge of a feature
          // standing on this one (a boss's or a rib top's root fillet): the feature is no
          // face this chain rounds. A larger blend met there is one (an outer bottom's
          // edge round running on to the end of a large wall-to-wall blend).
          if (candidate[g] && kChainMaxRadiusRatio * probe[g].radius_mm >= probe[f].radius_mm) {
            continuing_blends[root].insert(g);
          }
        }
      }
    }
    for (int root = 0; root < nf; ++root) SortUnique(&terminals[root]);
  };
  auto chain_is_blend = [&](int root) {
    // A chain that reaches fewer than two outside faces closes on itself (a hole or
    // pin cylinder in pieces) or hangs free: not a blend between faces.
    if (terminals[root].size() < 2) return false;
    if (2 * concave_members[root] > members[root] &&
        SpansMoreThan(&terminal_normals[root], kSlotEndSpanDeg)) {
      return false;
    }
    // A convex chain met along its sides by concave blends only rounds no edge of two
    // faces: it is a feature's own surface (the boss's cylinder above) standing between
    // its root fillets.
    const bool all_terminals_concave_blends =
        concave_members[root] == 0 &&
        std::all_of(terminals[root].begin(), terminals[root].end(),
                    [&](int g) { return candidate[g] && !probe[g].convex; });
    return !all_terminals_concave_blends;
  };
  collect_terminals();
  // A piece of a blend that a third face cuts off (a rib crossing a wall-to-floor blend
  // leaves a sliver of it that runs along the floor only) is still a blend of the same
  // two faces (section 3's EBF): a chain that reaches one outside face, met end to end
  // (an edge across both cross-sections) by a blend chain of the same sense and radius
  // that reaches that face too, continues that chain. Only where that is the one chain
  // met end to end: a corner patch meets the ends of several (a vertex blend, step 4).
  std::vector<std::set<int>> met_end_to_end(face_slots);  // by chain root
  std::vector<std::set<int>> continued(face_slots);       // those it may continue
  for (int f = 0; f < nf; ++f) {
    if (!candidate[f]) continue;
    const int root = chains.Find(f);
    if (terminals[root].size() != 1) continue;
    for (int e : model.face(f).edges) {
      const EdgeInfo& ei = model.edge(e);
      if (!IsTangentEdge(ei)) continue;
      const int g = ei.Other(f);
      const int k = ei.face0 == f ? 0 : 1;
      if (!candidate[g] || chains.Find(g) == root || side_on[e][k] == 1 ||
          side_on[e][1 - k] == 1) {
        continue;
      }
      const int other = chains.Find(g);
      met_end_to_end[root].insert(other);
      const double r0 = probe[f].radius_mm, r1 = probe[g].radius_mm;
      const std::vector<int>& t = terminals[other];
      if (side_on[e][k] == 0 && side_on[e][1 - k] == 0 && probe[g].convex == probe[f].convex &&
          std::max(r0, r1) <= kChainMaxRadiusRatio * std::min(r0, r1) && chain_is_blend(other) &&
          std::binary_search(t.begin(), t.end(), terminals[root].front())) {
        continued[root].insert(other);
      }
    }
  }
  std::vector<std::pair<int, int>> pieces;
  for (int root = 0; root < nf; ++root) {
    if (met_end_to_end[root].size() == 1 && continued[root].size() == 1) {
      pieces.push_back({root, *continued[root].begin()});
    }
  }
  if (!pieces.empty()) {
    for (const auto& [a, b] : pieces) chains.Union(a, b);
    collect_terminals();
  }
  std::vector<char> edge_blend(face_slots, 0);
  std::vector<char> chain_ok(face_slots, 0);
  for (int root = 0; root < nf; ++root) {
    if (members[root] > 0 && chain_is_blend(root)) chain_ok[root] = 1;
  }
  // A rib standing on a blend along its length (a grid's rib running beside the wall,
  // within the wall-to-floor blend's width) cuts it lengthwise: the piece left beside it
  // meets one of the two faces tangentially, the rib's side sharply. It lies on the
  // surface of the blend's other pieces (one cylinder or cone, same sense): still that
  // blend (section 3's EBF, paper 4.3: "a smooth face is often partitioned into many
  // pieces"), and it joins what they join.
  std::vector<std::set<int>> surface_chains(face_slots);  // by chain root
  {
    const std::vector<std::vector<int>> same_surface = SameSurfaceFaces(model);
    for (int f = 0; f < nf; ++f) {
      if (!candidate[f]) continue;
      const int root = chains.Find(f);
      if (chain_ok[root] || terminals[root].size() != 1) continue;
      for (int g : same_surface[f]) {
        if (candidate[g] && chain_ok[chains.Find(g)] && probe[g].convex == probe[f].convex) {
          surface_chains[root].insert(chains.Find(g));
        }
      }
    }
    for (int root = 0; root < nf; ++root) {
      if (!surface_chains[root].empty()) chain_ok[root] = 1;
    }
  }
  for (int f = 0; f < nf; ++f) edge_blend[f] = candidate[f] && chain_ok[chains.Find(f)];

  // 4. Vertex blends: curved faces with radius <= r_max meeting >= 3 EBFs at the
  // EBFs' ends. An EBF whose chain reaches only fillets (>= 3) is a corner patch too.
  std::vector<char> vertex_blend(face_slots, 0);
  for (int f = 0; f < nf; ++f) {
    if (!probed[f] || edge_blend[f]) continue;
    std::vector<int> met;
    for (int e : model.face(f).edges) {
      const EdgeInfo& ei = model.edge(e);
      if (!IsTangentEdge(ei)) continue;
      const int g = ei.Other(f);
      if (edge_blend[g] && !is_side(e, g)) met.push_back(g);
    }
    SortUnique(&met);
    vertex_blend[f] = static_cast<int>(met.size()) >= kVertexBlendMinFillets;
    // A rib standing across the corner cuts the patch: it meets the ends of two of the
    // corner's blends, the rib's sides sharply where the third was (still the corner's
    // VBF, section 3). Two ends of one chain are a piece of that blend, no corner.
    if (met.size() == 2 && chains.Find(met[0]) != chains.Find(met[1]) &&
        probe[met[0]].convex == probe[f].convex && probe[met[1]].convex == probe[f].convex) {
      const bool cut = std::any_of(model.face(f).edges.begin(), model.face(f).edges.end(),
                                   [&](int e) {
                                     const EdgeInfo& ei = model.edge(e);
                                     return !ei.is_seam && ei.face1 >= 0 && !IsTangentEdge(ei);
                                   });
      vertex_blend[f] = vertex_blend[f] || cut;
    }
  }
  std::vector<char> is_fillet(face_slots, 0);
  for (int f = 0; f < nf; ++f) is_fillet[f] = edge_blend[f] || vertex_blend[f];
  for (int f = 0; f < nf; ++f) {
    if (!edge_blend[f]) continue;
    const std::vector<int>& t = terminals[chains.Find(f)];
    const bool all_fillets =
        std::all_of(t.begin(), t.end(), [&](int g) { return is_fillet[g]; });
    if (all_fillets && static_cast<int>(t.size()) >= kVertexBlendMinFillets) {
      vertex_blend[f] = 1;
    }
  }
  // A compact patch that continues one blend's chain into a corner where it also meets
  // the ends of two other chains (OCCT's corner of a wall-wall fillet over the wall-
  // bottom fillets) is that corner's vertex blend, not a piece of the long blend: it
  // joins what all three join (the fillet priority of 4.3 then sees the bottom).
  for (int f = 0; f < nf; ++f) {
    if (!edge_blend[f] || vertex_blend[f]) continue;
    std::vector<int> met_chains;
    for (int e : model.face(f).edges) {
      const EdgeInfo& ei = model.edge(e);
      if (!IsTangentEdge(ei)) continue;
      const int g = ei.Other(f);
      if (edge_blend[g] && !is_side(e, g) && chains.Find(g) != chains.Find(f)) {
        met_chains.push_back(chains.Find(g));
      }
    }
    SortUnique(&met_chains);
    const Vec3 size = model.face(f).box.Size();
    const double extent = std::max({size.x, size.y, size.z});
    if (met_chains.size() >= 2 && extent <= 4.0 * probe[f].radius_mm) vertex_blend[f] = 1;
  }
  for (int f = 0; f < nf; ++f) {
    if (vertex_blend[f]) edge_blend[f] = 0;
  }

  // Members of each chain, by root (for the sharp side edges of step 5).
  std::vector<std::vector<int>> members_of(face_slots);
  for (int f = 0; f < nf; ++f) {
    if (edge_blend[f]) members_of[chains.Find(f)].push_back(f);
  }
  // Whether a face other than `long_face` and `short_face` runs along the chain's sides
  // over at least `min_run` across sharp edges (a side edge that is not tangent: the
  // blend runs out there into another face). Edges across a cross-section (a rib's side
  // cutting the blend) are ends, no sides. Only asked of the few chains step 5's far-end
  // rule looks at, so their sharp edges are classified here, not in step 2.
  auto sharp_side_run = [&](int root, int long_face, int short_face, double min_run) {
    std::map<int, double> run;
    for (int f : members_of[root]) {
      const TopoDS_Face& face = model.occ_face(f);
      for (int e : model.face(f).edges) {
        const EdgeInfo& ei = model.edge(e);
        if (IsTangentEdge(ei) || ei.is_seam || ei.is_degenerate || ei.face0 < 0 ||
            ei.face1 < 0 || ei.length <= 0) {
          continue;
        }
        const int g = ei.Other(f);
        if (g == long_face || g == short_face || chains.Find(g) == root) continue;
        try {
          const EdgeOnBlend c =
              ClassifyEdge(model.occ_edge(e), face, surface_of(f), orientation[f]);
          if (c.valid && c.side && (run[g] += ei.length) >= min_run) return true;
        } catch (const Standard_Failure&) {
          continue;
        }
      }
    }
    return false;
  };

  // 5. Joins. An EBF chain joins the faces along its long sides (section 3's EBF), with
  // blend terminals replaced by what they join in turn (a blend running into the side
  // of another blend), except the much smaller ones: a boss's root fillet running along
  // a wall-to-floor blend joins the blend, the blend not the boss, which is no face it
  // rounds (4.3's fillet priority made the floor's blend the boss's protrusion, or not,
  // by which of the two was numbered first: the memo below cuts the cycle).
  std::vector<std::vector<int>> chain_joins(face_slots);  // by chain root, memoised
  std::vector<char> chain_state(face_slots, 0);           // 0 new, 1 in progress, 2 done
  std::function<const std::vector<int>&(int)> joins_of_chain =
      [&](int root) -> const std::vector<int>& {
    if (chain_state[root] != 0) return chain_joins[root];  // done, or a cycle: partial
    chain_state[root] = 1;
    std::vector<int> joins;
    // A face running along a sliver of the blend's sides (a rib crossing a wall-to-bottom
    // blend, with its top's own small fillet tangent to it over the rib's width) is a
    // feature crossing the blend, not a face it joins: the blend's faces run along it.
    double longest = 0;
    for (const auto& [g, len] : terminal_length[root]) longest = std::max(longest, len);
    std::vector<int> long_terminals;
    for (const auto& [g, len] : terminal_length[root]) {
      if (len >= kJoinMinSideShare * longest) long_terminals.push_back(g);
    }
    // Except where the blend runs along one long face only, the short face lies at the far
    // end of its turn, and nothing else runs along its sides: the blend between a wall and
    // the floor's corner left between two diagonal ribs crossing just in front of the wall
    // (their sides cut the blend across, ends of it) runs along the wall over a long side
    // and along the floor over a short one. It still rounds the edge of the wall and the
    // floor (section 3's EBF joins the two faces it blends; 4.3's fillet priority then
    // makes it the floor's, as the blend's pieces beside it). A short face on the long
    // one's side of the blend (a sliver of a tab's face where the root fillet the tab's
    // round runs along ends) makes no turn with it; where the blend's far side runs along
    // another face across a sharp edge (a rim round running out into the inner wall, rib
    // tops tangent to it beside), the short face is a feature's, not the face it rounds.
    auto far_end_of_the_turn = [&](int g) {
      if (long_terminals.size() != 1 || is_fillet[g]) return false;
      const int h = long_terminals.front();
      if (AngleDeg(terminal_normal[root][g], terminal_normal[root][h]) <= kFarEndMinTurnDeg) {
        return false;
      }
      return !sharp_side_run(root, h, g, kJoinMinSideShare * longest);
    };
    for (int g : terminals[root]) {
      if (terminal_length[root][g] < kJoinMinSideShare * longest && !far_end_of_the_turn(g)) {
        continue;
      }
      if (!is_fillet[g]) {
        joins.push_back(g);
      } else if (edge_blend[g] && continuing_blends[root].count(g)) {
        const std::vector<int>& sub = joins_of_chain(chains.Find(g));
        joins.insert(joins.end(), sub.begin(), sub.end());
      }
    }
    for (int other : surface_chains[root]) {
      const std::vector<int>& sub = joins_of_chain(other);
      joins.insert(joins.end(), sub.begin(), sub.end());
    }
    SortUnique(&joins);
    chain_joins[root] = std::move(joins);
    chain_state[root] = 2;
    return chain_joins[root];
  };

  for (int f = 0; f < nf; ++f) {
    if (!is_fillet[f]) continue;
    Fillet fillet;
    fillet.face = f;
    fillet.vertex_blend = vertex_blend[f];
    fillet.radius_mm = probe[f].radius_mm;
    fillet.convex = probe[f].convex;
    if (edge_blend[f]) {
      fillet.joins = joins_of_chain(chains.Find(f));
    } else {
      // A VBF joins what its neighbouring blends join, and any non-fillet it touches
      // tangentially.
      for (int e : model.face(f).edges) {
        const EdgeInfo& ei = model.edge(e);
        if (!IsTangentEdge(ei)) continue;
        const int g = ei.Other(f);
        if (!is_fillet[g]) {
          fillet.joins.push_back(g);
        } else if (edge_blend[g]) {
          const std::vector<int>& sub = joins_of_chain(chains.Find(g));
          fillet.joins.insert(fillet.joins.end(), sub.begin(), sub.end());
        }
      }
      SortUnique(&fillet.joins);
    }
    result.fillet_of_face[f] = static_cast<int>(result.fillets.size());
    result.fillets.push_back(std::move(fillet));
  }
  result.recognize_ms = std::chrono::duration<double, std::milli>(
                            std::chrono::steady_clock::now() - start)
                            .count();
  return result;
}

namespace {

// Chamfer blends (RecognizeChamferBlends). The two sides run along the edge the chamfer
// replaces: parallel within 5 degrees (straight edges, chords within 1% of their length).
constexpr double kChamferParallelCos = 0.9962;  // cos 5 deg
constexpr double kChamferStraightShare = 0.99;
// The chamfer's normal makes nearly equal angles with the two faces' (a 1 x 1.5 chamfer
// of a right angle is 11 degrees off equal), and lies between them (the two angles add
// up to the angle between the faces' normals).
constexpr double kChamferMaxAngleDiffDeg = 15.0;
constexpr double kChamferBetweenTolDeg = 2.0;
// The faces it joins meet at an edge (not parallel: a rib's top between its sides is
// no chamfer) and it cuts across that edge at less than a right angle to each.
constexpr double kChamferMinEdgeAngleDeg = 20.0;
constexpr double kChamferMaxSideAngleDeg = 80.0;
// Each face a chamfer joins has at least this many times its area.
constexpr double kChamferMinJoinedAreaRatio = 1.5;

}  // namespace

std::vector<Fillet> RecognizeChamferBlends(const Model& model, const FilletSet& fillets,
                                           const Params& params) {
  std::vector<Fillet> out;
  const double r_max = params.fillet_max_radius_mm;
  struct Side {
    int face;
    EdgeConvexity convexity;
    Vec3 dir, mid;
    double length;
  };
  for (int f = 0; f < model.FaceCount(); ++f) {
    const FaceInfo& fi = model.face(f);
    if (fi.surface != SurfaceKind::kPlane || fillets.IsFillet(f)) continue;
    // The straight sharp edges of f onto other planes that are not fillets.
    std::vector<Side> sides;
    for (int e : fi.edges) {
      const EdgeInfo& ei = model.edge(e);
      if (ei.is_seam || ei.is_degenerate || ei.face0 < 0 || ei.face1 < 0 ||
          ei.face0 == ei.face1 || ei.vertex0 < 0 || ei.vertex1 < 0 || ei.length <= 0 ||
          IsTangentEdge(ei) || ei.convexity == EdgeConvexity::kSmooth) {
        continue;
      }
      const int g = ei.Other(f);
      if (model.face(g).surface != SurfaceKind::kPlane || fillets.IsFillet(g)) continue;
      // A blend is smaller than the faces it blends: a strip of a faceted (polygonal)
      // surface between two like strips is none.
      if (model.face(g).area < kChamferMinJoinedAreaRatio * fi.area) continue;
      const Vec3 chord = model.vertex(ei.vertex1) - model.vertex(ei.vertex0);
      if (chord.Norm() < kChamferStraightShare * ei.length) continue;
      sides.push_back({g, ei.convexity, chord.Normalized(), ei.midpoint, ei.length});
    }
    if (sides.size() < 2) continue;
    // Where the face reaches: its edges' ends and middles.
    std::vector<Vec3> points;
    for (int e : fi.edges) {
      const EdgeInfo& ei = model.edge(e);
      points.push_back(ei.midpoint);
      for (int v : {ei.vertex0, ei.vertex1}) {
        if (v >= 0) points.push_back(model.vertex(v));
      }
    }
    const Vec3& n = fi.primary.normal;
    int best_a = -1, best_b = -1;
    double best_len = 0, best_width = 0;
    EdgeConvexity best_convexity = EdgeConvexity::kSmooth;
    for (size_t i = 0; i < sides.size(); ++i) {
      for (size_t j = i + 1; j < sides.size(); ++j) {
        const Side& a = sides[i];
        const Side& b = sides[j];
        if (a.face == b.face || a.convexity != b.convexity) continue;
        if (std::abs(a.dir.Dot(b.dir)) < kChamferParallelCos) continue;
        const Vec3& na = model.face(a.face).primary.normal;
        const Vec3& nb = model.face(b.face).primary.normal;
        const double edge_angle = AngleDeg(na, nb);
        if (edge_angle < kChamferMinEdgeAngleDeg ||
            edge_angle > 180.0 - kChamferMinEdgeAngleDeg) {
          continue;
        }
        const Vec3 edge_dir = na.Cross(nb).Normalized();
        if (std::abs(edge_dir.Dot(a.dir)) < kChamferParallelCos) continue;
        const double alpha_a = AngleDeg(n, na), alpha_b = AngleDeg(n, nb);
        if (std::abs(alpha_a - alpha_b) > kChamferMaxAngleDiffDeg ||
            std::abs(alpha_a + alpha_b - edge_angle) > kChamferBetweenTolDeg ||
            std::max(alpha_a, alpha_b) > kChamferMaxSideAngleDeg) {
          continue;
        }
        const Vec3 d = b.mid - a.mid;
        const double width = (d - a.dir * d.Dot(a.dir)).Norm();
        if (width > r_max) continue;
        // The face is the strip between the two sides: across them it reaches no
        // further (a wall between the root chamfers of a rib running into it meets them
        // along two parallel edges too, but spans the whole wall).
        const Vec3 across = n.Cross(a.dir).Normalized();
        const double tol = 0.05 * width + 1e-4 * model.Diagonal();
        const double lo = std::min(a.mid.Dot(across), b.mid.Dot(across)) - tol;
        const double hi = std::max(a.mid.Dot(across), b.mid.Dot(across)) + tol;
        const bool strip = std::all_of(points.begin(), points.end(), [&](const Vec3& p) {
          const double u = p.Dot(across);
          return u >= lo && u <= hi;
        });
        if (!strip) continue;
        const double len = std::min(a.length, b.length);
        if (len > best_len) {
          best_len = len;
          best_a = a.face;
          best_b = b.face;
          best_width = width;
          best_convexity = a.convexity;
        }
      }
    }
    if (best_a < 0) continue;
    Fillet chamfer;
    chamfer.face = f;
    chamfer.chamfer = true;
    chamfer.radius_mm = best_width;
    chamfer.convex = best_convexity == EdgeConvexity::kConvex;
    chamfer.joins = {std::min(best_a, best_b), std::max(best_a, best_b)};
    out.push_back(std::move(chamfer));
  }
  return out;
}

FilletSet WithChamferBlends(const FilletSet& fillets, const std::vector<Fillet>& chamfers) {
  FilletSet out = fillets;
  for (const Fillet& c : chamfers) {
    if (c.face < 0 || c.face >= static_cast<int>(out.fillet_of_face.size()) ||
        out.IsFillet(c.face)) {
      continue;
    }
    out.fillet_of_face[c.face] = static_cast<int>(out.fillets.size());
    out.fillets.push_back(c);
  }
  return out;
}

}  // namespace shellseg
