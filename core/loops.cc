#include "core/loops.h"

#include <algorithm>
#include <unordered_map>

#include <BRepAdaptor_Curve.hxx>
#include <Standard_Failure.hxx>

namespace shellseg {
namespace {

// Polyline points per open edge and per closed edge (a full circle as one edge):
// enough for the loop's area to within a few percent, which is all the hole rules use.
constexpr int kPointsPerEdge = 8;
constexpr int kPointsPerClosedEdge = 24;

void SortUnique(std::vector<int>* v) {
  std::sort(v->begin(), v->end());
  v->erase(std::unique(v->begin(), v->end()), v->end());
}

bool OnBoundary(const EdgeInfo& e, const std::vector<int>& region_of, int region) {
  if (e.is_degenerate || e.is_seam) return false;
  const bool in0 = e.face0 >= 0 && region_of[e.face0] == region;
  const bool in1 = e.face1 >= 0 && region_of[e.face1] == region;
  return in0 != in1;
}

}  // namespace

std::vector<EdgeLoop> BoundaryLoops(const Model& model, const std::vector<int>& faces,
                                    const std::vector<int>& region_of, int region) {
  std::vector<int> boundary;
  for (int f : faces) {
    for (int e : model.face(f).edges) {
      if (OnBoundary(model.edge(e), region_of, region)) boundary.push_back(e);
    }
  }
  SortUnique(&boundary);
  std::unordered_map<int, std::vector<int>> at_vertex;  // vertex -> boundary edges
  for (int e : boundary) {
    const EdgeInfo& ei = model.edge(e);
    at_vertex[ei.vertex0].push_back(e);
    if (ei.vertex1 != ei.vertex0) at_vertex[ei.vertex1].push_back(e);
  }
  std::unordered_map<int, bool> used;
  for (int e : boundary) used[e] = false;

  auto inside_face = [&](int e) {
    const EdgeInfo& ei = model.edge(e);
    return (ei.face0 >= 0 && region_of[ei.face0] == region) ? ei.face0 : ei.face1;
  };

  std::vector<EdgeLoop> loops;
  for (int e0 : boundary) {
    if (used[e0]) continue;
    used[e0] = true;
    EdgeLoop loop;
    loop.edges.push_back(e0);
    const EdgeInfo& first = model.edge(e0);
    const int start = first.vertex0;
    int current = first.vertex1;
    int previous = e0;
    while (current != start && current >= 0) {
      // Next unused boundary edge at this vertex; where loops touch at a vertex,
      // prefer the edge on the same region face as the one we came along.
      int next = -1;
      for (int e : at_vertex[current]) {
        if (used[e]) continue;
        if (next < 0 || inside_face(e) == inside_face(previous)) next = e;
        if (inside_face(e) == inside_face(previous)) break;
      }
      if (next < 0) {
        loop.closed = false;
        break;
      }
      used[next] = true;
      loop.edges.push_back(next);
      const EdgeInfo& ne = model.edge(next);
      current = ne.vertex0 == current ? ne.vertex1 : ne.vertex0;
      previous = next;
    }
    if (current < 0) loop.closed = false;
    for (int e : loop.edges) {
      const EdgeInfo& ei = model.edge(e);
      loop.length_mm += ei.length;
      const int in = inside_face(e);
      loop.inside_faces.push_back(in);
      const int out = ei.Other(in);
      if (out >= 0) loop.outside_faces.push_back(out);
    }
    SortUnique(&loop.inside_faces);
    SortUnique(&loop.outside_faces);
    loops.push_back(std::move(loop));
  }
  return loops;
}

bool MeasureLoop(const Model& model, EdgeLoop* loop) {
  loop->measured = false;
  loop->points.clear();
  if (!loop->closed || loop->edges.empty()) return false;
  int entering = model.edge(loop->edges.front()).vertex0;
  for (int e : loop->edges) {
    const EdgeInfo& ei = model.edge(e);
    std::vector<Vec3> pts;
    try {
      BRepAdaptor_Curve curve(model.occ_edge(e));
      const bool closed_edge = ei.vertex0 == ei.vertex1;
      const int n = closed_edge ? kPointsPerClosedEdge : kPointsPerEdge;
      const double t0 = curve.FirstParameter(), t1 = curve.LastParameter();
      for (int i = 0; i < n; ++i) {
        const gp_Pnt p = curve.Value(t0 + (t1 - t0) * i / (n - 1));
        pts.push_back({p.X(), p.Y(), p.Z()});
      }
    } catch (const Standard_Failure&) {
      return false;
    }
    // Orient the samples to run away from the vertex the walk enters the edge at.
    const Vec3& from = model.vertex(entering);
    if ((pts.back() - from).Norm() < (pts.front() - from).Norm()) {
      std::reverse(pts.begin(), pts.end());
    }
    pts.pop_back();  // the next edge starts there
    loop->points.insert(loop->points.end(), pts.begin(), pts.end());
    entering = ei.vertex0 == entering ? ei.vertex1 : ei.vertex0;
  }
  const std::vector<Vec3>& p = loop->points;
  if (p.size() < 3) return false;
  Vec3 area, centroid;
  double length = 0;
  const Vec3 origin = p.front();
  for (size_t i = 0; i < p.size(); ++i) {
    const Vec3& a = p[i];
    const Vec3& b = p[(i + 1) % p.size()];
    area = area + (a - origin).Cross(b - origin) * 0.5;
    const double seg = (b - a).Norm();
    centroid = centroid + (a + b) * (0.5 * seg);
    length += seg;
  }
  if (length <= 0) return false;
  loop->vector_area = area;
  loop->centroid = centroid * (1.0 / length);
  loop->measured = true;
  return true;
}

}  // namespace shellseg
