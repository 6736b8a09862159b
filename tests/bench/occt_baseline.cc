#include "tests/bench/occt_baseline.h"

#include <chrono>
#include <cmath>
#include <istream>
#include <streambuf>

#include <BRepBndLib.hxx>
#include <BRepMesh_IncrementalMesh.hxx>
#include <Bnd_Box.hxx>
#include <STEPControl_Reader.hxx>
#include <Standard_Failure.hxx>
#include <TopExp.hxx>
#include <TopoDS.hxx>
#include <gp_Lin.hxx>

#include "absl/strings/str_cat.h"
#include "core/step_loader.h"

namespace shellseg::bench {
namespace {

double MsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
      .count();
}

// Reads the bytes in place, as LoadStep does, so neither side pays for a copy.
struct ViewBuf : std::streambuf {
  explicit ViewBuf(std::string_view v) {
    char* p = const_cast<char*>(v.data());
    setg(p, p, p + v.size());
  }
};

}  // namespace

OcctFirstHit::OcctFirstHit(const Model& model, const RayCaster& caster)
    : start_offset_(caster.start_offset()),
      self_skip_(caster.self_skip()),
      far_(10 * model.Diagonal()) {
  intersector_.Load(model.shape(), 1e-7 * model.Diagonal());
  TopExp::MapShapes(model.shape(), TopAbs_FACE, faces_);
}

absl::StatusOr<std::unique_ptr<OcctFirstHit>> OcctFirstHit::Create(const Model& model,
                                                                    const RayCaster& caster) {
  try {
    return std::unique_ptr<OcctFirstHit>(new OcctFirstHit(model, caster));
  } catch (const Standard_Failure& e) {
    return absl::InternalError(
        absl::StrCat("IntCurvesFace_ShapeIntersector::Load failed: ", e.GetMessageString()));
  }
}

RayHit OcctFirstHit::operator()(const Ray& ray) {
  RayHit best;
  try {
    const gp_Lin line(gp_Pnt(ray.origin.x, ray.origin.y, ray.origin.z),
                      gp_Dir(ray.direction.x, ray.direction.y, ray.direction.z));
    intersector_.Perform(line, ray.from_face >= 0 ? start_offset_ : 0.0, far_);
    if (!intersector_.IsDone()) return best;
    for (int i = 1; i <= intersector_.NbPnt(); ++i) {
      const double w = intersector_.WParameter(i);
      const int face = faces_.FindIndex(intersector_.Face(i)) - 1;  // 0-based contract
      if (face == ray.from_face && w < self_skip_) continue;
      if (w < best.distance) best = RayHit{face, w};
    }
  } catch (const Standard_Failure&) {
    ++failed_rays_;
    return RayHit{};
  }
  return best;
}

absl::StatusOr<OcctReadAndMeshTimes> OcctReadAndMesh(std::string_view step,
                                                     const Params& params) {
  InitStepReaderOnce();
  OcctReadAndMeshTimes times;
  try {
    auto t0 = std::chrono::steady_clock::now();
    STEPControl_Reader reader;
    ViewBuf buf(step);
    std::istream in(&buf);
    if (reader.ReadStream("input.step", in) != IFSelect_RetDone) {
      return absl::InvalidArgumentError("OCCT could not parse the STEP bytes");
    }
    reader.TransferRoots();
    const TopoDS_Shape all = reader.OneShape();
    times.read_ms = MsSince(t0);
    if (all.IsNull()) return absl::InvalidArgumentError("STEP file contains no shape");

    t0 = std::chrono::steady_clock::now();
    TopTools_IndexedMapOfShape solids;
    TopExp::MapShapes(all, TopAbs_SOLID, solids);
    for (int i = 1; i <= solids.Extent(); ++i) {
      Bnd_Box box;
      BRepBndLib::Add(solids(i), box, /*useTriangulation=*/false);
      if (box.IsVoid()) continue;
      const double diagonal = std::sqrt(box.SquareExtent());
      BRepMesh_IncrementalMesh mesher(solids(i), params.linear_deflection_rel * diagonal,
                                      /*isRelative=*/false,
                                      params.angular_deflection_deg * M_PI / 180.0,
                                      /*isInParallel=*/false);
      TopTools_IndexedMapOfShape faces;
      TopExp::MapShapes(solids(i), TopAbs_FACE, faces);
      times.faces += faces.Extent();
    }
    times.mesh_ms = MsSince(t0);
    times.solids = solids.Extent();
  } catch (const Standard_Failure& e) {
    return absl::InternalError(absl::StrCat("OCCT read+mesh failed: ", e.GetMessageString()));
  }
  return times;
}

}  // namespace shellseg::bench
