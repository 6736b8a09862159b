#include "core/protrusion_groups.h"

#include <algorithm>

#include "core/stage_context.h"

namespace shellseg {

std::vector<ProtrusionGroup> GroupProtrusions(const Model& model,
                                              const std::vector<FaceType>& types) {
  std::vector<ProtrusionGroup> out;
  for (FaceType kind : {FaceType::kInnerProtrusion, FaceType::kOuterProtrusion}) {
    auto groups = ConnectedGroups(model, [&](int f) { return types[f] == kind; },
                                  [](int) { return true; });
    for (auto& faces : groups) {
      ProtrusionGroup g;
      g.id = static_cast<int>(out.size());
      g.side = kind == FaceType::kInnerProtrusion ? Side::kInner : Side::kOuter;
      g.faces = std::move(faces);
      for (int f : g.faces) {
        g.box.Add(model.face(f).box);
        for (int e : model.face(f).edges) {
          const EdgeInfo& ei = model.edge(e);
          if (ei.face0 < 0 || ei.face1 < 0 || ei.is_seam) continue;
          const int o = ei.Other(f);
          if (types[o] != kind && types[o] != FaceType::kThroughHole) g.contour_edges.push_back(e);
        }
      }
      std::sort(g.contour_edges.begin(), g.contour_edges.end());
      g.contour_edges.erase(std::unique(g.contour_edges.begin(), g.contour_edges.end()),
                            g.contour_edges.end());
      out.push_back(std::move(g));
    }
  }
  return out;
}

}  // namespace shellseg
