#include "core/faceted.h"

#include "absl/strings/str_cat.h"

namespace shellseg {

FacetedReport DetectFaceted(const Model& model) {
  FacetedReport r;
  r.faces = model.FaceCount();
  for (int f = 0; f < r.faces; ++f) {
    const FaceInfo& info = model.face(f);
    if (info.surface == SurfaceKind::kPlane && info.inner_loops.empty() &&
        info.outer_loop.size() == 3) {
      ++r.planar_triangles;
    }
  }
  r.faceted = r.planar_triangles >= 100 && 2 * r.planar_triangles >= r.faces;
  return r;
}

std::optional<std::string> FacetedWarning(const FacetedReport& report) {
  if (!report.faceted) return std::nullopt;
  return absl::StrCat(
      "the part looks faceted (", report.planar_triangles, " of ", report.faces,
      " faces are planar triangles, a mesh converted to a B-rep): the method reads B-rep "
      "faces, so fillets are read back from strips of facets (less surely than blend "
      "faces) and inner walls, bottoms and fillets may read as protrusions; send the CAD "
      "system's own B-rep export");
}

}  // namespace shellseg
