#include "tests/eval/part_source.h"

#include <cmath>
#include <fstream>
#include <iterator>

#include <BRepAdaptor_Surface.hxx>
#include <BRepBndLib.hxx>
#include <BRepBuilderAPI_Transform.hxx>
#include <BRep_Tool.hxx>
#include <Bnd_Box.hxx>
#include <Standard_Failure.hxx>
#include <TopExp.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>
#include <gp_Pnt.hxx>
#include <gp_Trsf.hxx>
#include <gp_XYZ.hxx>

#include "absl/strings/str_cat.h"
#include "core/step_loader.h"

namespace shellseg::eval {

absl::StatusOr<gen::LabeledPart> LoadToolPart(const std::string& step_path, int solid,
                                              const std::string& family, int variant,
                                              uint32_t seed, gen::Dialect dialect) {
  if (step_path.empty()) return gen::GenerateInDialect(family, variant, seed, dialect);
  if (dialect != gen::Dialect::kNative) {
    return absl::InvalidArgumentError(
        "a dialect applies to generated parts only, not to a STEP file");
  }
  std::ifstream in(step_path, std::ios::binary);
  if (!in) return absl::NotFoundError(absl::StrCat("cannot open ", step_path));
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  absl::StatusOr<LoadedStep> parts = LoadStep(bytes);
  if (!parts.ok()) return parts.status();
  if (solid < 0 || solid >= static_cast<int>(parts->parts.size())) {
    return absl::InvalidArgumentError(absl::StrCat(step_path, " has ", parts->parts.size(),
                                                   " solid(s); no solid ", solid));
  }
  gen::LabeledPart labeled;
  labeled.part = parts->parts[solid];
  return labeled;
}

namespace {

// What identifies a face across the round trip: its surface type and the mean of its
// vertices (areas are no good: OCCT integrates trimmed tori and B-splines numerically,
// off by tens of percent on small pieces).
struct FaceKey {
  GeomAbs_SurfaceType type = GeomAbs_OtherSurface;
  gp_XYZ vertex_mean{0, 0, 0};
};

std::vector<FaceKey> FaceKeys(const TopoDS_Shape& shape) {
  TopTools_IndexedMapOfShape faces;
  TopExp::MapShapes(shape, TopAbs_FACE, faces);
  std::vector<FaceKey> keys(faces.Extent());
  for (int i = 1; i <= faces.Extent(); ++i) {
    const TopoDS_Face& face = TopoDS::Face(faces(i));
    keys[i - 1].type = BRepAdaptor_Surface(face, false).GetType();
    TopTools_IndexedMapOfShape vertices;
    TopExp::MapShapes(face, TopAbs_VERTEX, vertices);
    for (int v = 1; v <= vertices.Extent(); ++v) {
      keys[i - 1].vertex_mean += BRep_Tool::Pnt(TopoDS::Vertex(vertices(v))).XYZ();
    }
    if (vertices.Extent() > 0) keys[i - 1].vertex_mean /= vertices.Extent();
  }
  return keys;
}

}  // namespace

absl::StatusOr<gen::LabeledPart> ScaledPart(const gen::LabeledPart& part, double factor) {
  if (!std::isfinite(factor) || factor <= 0) {
    return absl::InvalidArgumentError(absl::StrCat("scale factor ", factor, " is not positive"));
  }
  gen::LabeledPart out = part;
  if (factor == 1) return out;
  try {
    gp_Trsf scale;
    scale.SetScale(gp_Pnt(0, 0, 0), factor);
    // copy = true: the geometry itself is scaled (a scaling location is not allowed).
    const TopoDS_Shape scaled = BRepBuilderAPI_Transform(part.part.shape, scale, true).Shape();
    absl::StatusOr<std::string> step = WriteStep(scaled);
    if (!step.ok()) return step.status();
    absl::StatusOr<LoadedStep> loaded = LoadStep(*step);
    if (!loaded.ok()) return loaded.status();
    if (loaded->parts.size() != 1) {
      return absl::InternalError(absl::StrCat(part.name, " scaled: ", loaded->parts.size(),
                                              " solids read back"));
    }
    const std::vector<FaceKey> before = FaceKeys(part.part.shape);
    const std::vector<FaceKey> after = FaceKeys(loaded->parts[0].shape);
    if (before.size() != after.size()) {
      return absl::InternalError(absl::StrCat(part.name, " scaled: face count ", before.size(),
                                              " -> ", after.size()));
    }
    Bnd_Box box;
    BRepBndLib::Add(loaded->parts[0].shape, box);
    const double tol = 1e-5 * std::sqrt(box.SquareExtent());
    for (size_t i = 0; i < before.size(); ++i) {
      if (before[i].type != after[i].type ||
          (before[i].vertex_mean * factor - after[i].vertex_mean).Modulus() > tol) {
        return absl::InternalError(absl::StrCat(part.name, " scaled: face ", i,
                                                " is not the same face after the round trip"));
      }
    }
    out.step = *std::move(step);
    out.part = std::move(loaded->parts[0]);
  } catch (const Standard_Failure& e) {
    return absl::InternalError(absl::StrCat(part.name, " scaled: OCCT: ", e.GetMessageString()));
  }
  return out;
}

Params ScaledParams(const Params& params, double factor) {
  Params out = params;
  out.fillet_max_radius_mm *= factor;
  out.hole_max_perimeter_mm *= factor;
  out.ridge_max_width_mm *= factor;
  return out;
}

}  // namespace shellseg::eval
