#include "core/stage_context.h"

#include <algorithm>
#include <cmath>

namespace shellseg {

std::vector<std::vector<int>> ConnectedGroups(const Model& model,
                                              const std::function<bool(int)>& in_set,
                                              const std::function<bool(int)>& crossable) {
  const int n = model.FaceCount();
  std::vector<int> group(n, -1);
  std::vector<std::vector<int>> out;
  std::vector<int> stack;
  for (int s = 0; s < n; ++s) {
    if (group[s] >= 0 || !in_set(s)) continue;
    const int g = static_cast<int>(out.size());
    out.emplace_back();
    group[s] = g;
    stack.push_back(s);
    while (!stack.empty()) {
      const int f = stack.back();
      stack.pop_back();
      out[g].push_back(f);
      for (int e : model.face(f).edges) {
        const EdgeInfo& ei = model.edge(e);
        if (ei.face0 < 0 || ei.face1 < 0 || ei.is_seam) continue;
        const int o = ei.Other(f);
        if (group[o] >= 0 || !in_set(o) || !crossable(e)) continue;
        group[o] = g;
        stack.push_back(o);
      }
    }
    std::sort(out[g].begin(), out[g].end());
  }
  return out;
}

std::vector<std::vector<int>> NeighboursAcrossFillets(const Model& model,
                                                     const FilletSet& fillets) {
  std::vector<std::vector<int>> out(model.FaceCount());
  for (int f = 0; f < model.FaceCount(); ++f) {
    std::vector<int>& n = out[f];
    for (int a : model.face(f).adjacent) {
      n.push_back(a);
      if (fillets.IsFillet(a)) {
        for (int j : fillets.Of(a).joins) n.push_back(j);
      }
    }
    std::sort(n.begin(), n.end());
    n.erase(std::unique(n.begin(), n.end()), n.end());
    n.erase(std::remove(n.begin(), n.end(), f), n.end());
  }
  return out;
}

double EstimateShellThickness(const StageContext& ctx, const std::vector<Side>& side) {
  std::vector<std::pair<double, double>> samples;  // (distance, area)
  double total = 0;
  for (int f = 0; f < ctx.FaceCount(); ++f) {
    if (side[f] != Side::kInner || ctx.IsFillet(f)) continue;
    double d = 0;
    const int hit = ctx.rays.ClosestFace(f, RayDir::kAntiNormal, &d);
    if (hit < 0 || side[hit] != Side::kOuter || !std::isfinite(d)) continue;
    samples.push_back({d, ctx.face(f).area});
    total += ctx.face(f).area;
  }
  if (samples.empty()) return 0.01 * ctx.model.Diagonal();
  std::sort(samples.begin(), samples.end());
  double acc = 0;
  for (const auto& [d, a] : samples) {
    acc += a;
    if (acc >= 0.5 * total) return d;
  }
  return samples.back().first;
}

bool AnyEdgeBetween(const Model& model, int a, int b, EdgeConvexity c) {
  // Model::EdgesBetween's scan without its vector (the separation asks per neighbour).
  for (int e : model.face(a).edges) {
    const EdgeInfo& ei = model.edge(e);
    if (((ei.face0 == a && ei.face1 == b) || (ei.face0 == b && ei.face1 == a)) &&
        ei.convexity == c) {
      return true;
    }
  }
  return false;
}

bool BulgesOutward(const Model& model, int f) {
  const FaceInfo& fi = model.face(f);
  if (fi.surface == SurfaceKind::kPlane) return false;
  if (fi.has_axis && fi.surface != SurfaceKind::kSphere) {
    // Cylinder/cone/torus: outward normal pointing away from the axis bulges out.
    const Vec3 d = fi.primary.point - fi.axis_origin;
    const Vec3 radial = d - fi.axis_dir * d.Dot(fi.axis_dir);
    if (fi.surface == SurfaceKind::kTorus) {
      // For a torus the blend radius is about the tube's centre circle.
      const Vec3 rdir = radial.Normalized();
      const Vec3 tube_centre = fi.axis_origin + rdir * fi.major_radius;
      return fi.primary.normal.Dot(fi.primary.point - tube_centre) > 0;
    }
    return fi.primary.normal.Dot(radial) > 0;
  }
  if (fi.has_axis) return fi.primary.normal.Dot(fi.primary.point - fi.axis_origin) > 0;
  // Free-form: normals diverge between samples on a bulging face.
  double score = 0;
  for (size_t i = 0; i < fi.samples.size(); ++i) {
    for (size_t j = i + 1; j < fi.samples.size(); ++j) {
      score += (fi.samples[j].normal - fi.samples[i].normal)
                   .Dot(fi.samples[j].point - fi.samples[i].point);
    }
  }
  return score > 0;
}

namespace {

bool ConnectedWith(const StageContext& ctx, int a, int b, EdgeConvexity want) {
  for (int e : ctx.model.EdgesBetween(a, b)) {
    const EdgeInfo& ei = ctx.model.edge(e);
    if (ei.convexity == want) return true;
    if (ei.convexity != EdgeConvexity::kSmooth) continue;
    // A tangent edge onto a blend counts as the convexity of the blend: a recognized
    // fillet says so itself; a blend above r_max (no fillet) by how its normals spread.
    for (int f : {a, b}) {
      if (ctx.face(f).surface == SurfaceKind::kPlane) continue;
      // Only along the sides it blends: where a fillet's end runs into another blend
      // (a rib's root fillet meeting the wall's rounded corner) the tangent edge joins
      // two blends of opposite sense and says nothing of either face's connection.
      if (ctx.IsFillet(f)) {
        const std::vector<int>& joins = ctx.fillets.Of(f).joins;
        const int other = f == a ? b : a;
        if (!joins.empty() && std::find(joins.begin(), joins.end(), other) == joins.end()) {
          continue;
        }
      }
      const bool convex =
          ctx.IsFillet(f) ? ctx.fillets.Of(f).convex : BulgesOutward(ctx.model, f);
      if (convex == (want == EdgeConvexity::kConvex)) return true;
    }
  }
  return false;
}

}  // namespace

std::vector<std::vector<int>> SameSurfaceFaces(const Model& model) {
  const int n = model.FaceCount();
  std::vector<std::vector<int>> out(n);
  // Offsets within this distance count as one surface: far below any wall thickness,
  // far above STEP's coordinate noise.
  const double tol = std::max(1e-4 * model.Diagonal(), 1e-3);
  const double cos_tol = std::cos(0.5 * M_PI / 180.0);
  // Sort by a scalar that equal surfaces share (plane offset along its normal's
  // dominant axis sign-fixed, cylinder radius) and compare only within the window.
  struct Key {
    double k;
    int f;
  };
  std::vector<Key> planes, axial;
  for (int f = 0; f < n; ++f) {
    const FaceInfo& fi = model.face(f);
    if (fi.surface == SurfaceKind::kPlane) {
      planes.push_back({fi.primary.normal.Dot(fi.primary.point), f});
    } else if (fi.has_axis && (fi.surface == SurfaceKind::kCylinder ||
                               fi.surface == SurfaceKind::kCone)) {
      axial.push_back({fi.radius, f});
    }
  }
  auto by_key = [](const Key& a, const Key& b) { return a.k < b.k; };
  std::sort(planes.begin(), planes.end(), by_key);
  std::sort(axial.begin(), axial.end(), by_key);
  auto same_plane = [&](int a, int b) {
    const FaceSample& pa = model.face(a).primary;
    const FaceSample& pb = model.face(b).primary;
    return pa.normal.Dot(pb.normal) >= cos_tol &&
           std::abs((pb.point - pa.point).Dot(pa.normal)) <= tol;
  };
  auto same_axial = [&](int a, int b) {
    const FaceInfo& fa = model.face(a);
    const FaceInfo& fb = model.face(b);
    if (fa.surface != fb.surface) return false;
    if (std::abs(fa.axis_dir.Dot(fb.axis_dir)) < cos_tol) return false;
    const Vec3 d = fb.axis_origin - fa.axis_origin;
    const Vec3 off = d - fa.axis_dir * d.Dot(fa.axis_dir);
    if (off.Norm() > tol) return false;
    if (fa.surface == SurfaceKind::kCone) {
      // Same half-angle: the normals make the same angle with the axis.
      if (std::abs(std::abs(fa.primary.normal.Dot(fa.axis_dir)) -
                   std::abs(fb.primary.normal.Dot(fb.axis_dir))) > 1e-3) {
        return false;
      }
    }
    return BulgesOutward(model, a) == BulgesOutward(model, b);
  };
  auto pair_up = [&](const std::vector<Key>& keys, const auto& same) {
    for (size_t i = 0; i < keys.size(); ++i) {
      for (size_t j = i + 1; j < keys.size() && keys[j].k - keys[i].k <= tol; ++j) {
        if (same(keys[i].f, keys[j].f)) {
          out[keys[i].f].push_back(keys[j].f);
          out[keys[j].f].push_back(keys[i].f);
        }
      }
    }
  };
  pair_up(planes, same_plane);
  pair_up(axial, same_axial);
  for (auto& v : out) std::sort(v.begin(), v.end());
  return out;
}

bool ConnectedConvexly(const StageContext& ctx, int a, int b) {
  return ConnectedWith(ctx, a, b, EdgeConvexity::kConvex);
}
bool ConnectedConcavely(const StageContext& ctx, int a, int b) {
  return ConnectedWith(ctx, a, b, EdgeConvexity::kConcave);
}

std::vector<int> AdjacentPiecesOfSurface(const StageContext& ctx, int f) {
  std::vector<int> pieces{f};
  const std::vector<int>& same = ctx.same_surface[f];
  for (size_t i = 0; i < pieces.size(); ++i) {
    for (int g : ctx.face(pieces[i]).adjacent) {
      if (std::binary_search(same.begin(), same.end(), g) &&
          std::find(pieces.begin(), pieces.end(), g) == pieces.end()) {
        pieces.push_back(g);
      }
    }
  }
  std::sort(pieces.begin(), pieces.end());
  return pieces;
}

}  // namespace shellseg
