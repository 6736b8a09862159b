// Shared setup of the per-stage recognizer tests (tests/recognition/*_test.cc for
// separation 4.1, transition 4.2, inner faces 4.3, outer faces 4.4, protrusion groups):
// the StageContext of one part built the way Recognize() (core/recognize.cc) and
// shellseg-debug (tests/eval/debug_main.cc) build it, every stage's own result kept, and
// for generated parts the generator's labels next to them (tests/gen/generator.h).
// Header-only: each test binary includes it once.
#ifndef SHELLSEG_TESTS_RECOGNITION_STAGE_FIXTURE_H_
#define SHELLSEG_TESTS_RECOGNITION_STAGE_FIXTURE_H_

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <ostream>
#include <set>
#include <string>
#include <vector>

#include <BRepAlgoAPI_Cut.hxx>
#include <BRepAlgoAPI_Fuse.hxx>
#include <BRepBndLib.hxx>
#include <BRepFilletAPI_MakeChamfer.hxx>
#include <BRepFilletAPI_MakeFillet.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <Bnd_Box.hxx>
#include <ShapeUpgrade_UnifySameDomain.hxx>
#include <Standard_Failure.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Shape.hxx>
#include <gp_Ax2.hxx>
#include <gp_Pnt.hxx>

#include "absl/status/statusor.h"
#include "absl/strings/str_cat.h"
#include "core/face_rays.h"
#include "core/face_type.h"
#include "core/fillets.h"
#include "core/holes.h"
#include "core/inner_faces.h"
#include "core/model.h"
#include "core/opening_direction.h"
#include "core/outer_faces.h"
#include "core/params.h"
#include "core/protrusion_groups.h"
#include "core/ray_caster.h"
#include "core/separation.h"
#include "core/stage_context.h"
#include "core/transition.h"
#include "tests/gen/generator.h"

namespace shellseg {

// gtest prints the vocabulary by name in failure messages (found by ADL).
inline void PrintTo(FaceType t, std::ostream* os) { *os << FaceTypeName(t); }
inline void PrintTo(Side s, std::ostream* os) { *os << SideName(s); }
inline void PrintTo(TransitionType t, std::ostream* os) { *os << TransitionTypeName(t); }
inline void PrintTo(ConcavityType t, std::ostream* os) { *os << ConcavityTypeName(t); }

namespace stage_test {

// One part run through every stage. The StageContext refers to the members above it,
// so a StagedPart never moves (it lives behind a unique_ptr).
struct StagedPart {
  gen::LabeledPart labeled;  // empty faces for a hand-built part
  Params params;
  std::unique_ptr<Model> model;
  std::unique_ptr<RayCaster> caster;
  FilletSet fillets;
  HoleSet holes;
  std::unique_ptr<FaceRays> rays;
  std::vector<std::vector<int>> across;
  std::vector<std::vector<int>> same_surface;
  std::unique_ptr<StageContext> ctx;
  SeparationResult sep;
  TransitionResult transition;
  InnerResult inner;
  OuterResult outer;

  StagedPart() = default;
  StagedPart(const StagedPart&) = delete;
  StagedPart& operator=(const StagedPart&) = delete;

  int FaceCount() const { return model->FaceCount(); }
  bool HasLabels() const { return !labeled.faces.empty(); }

  // Per face, the type Recognize() reports (core/recognize.cc: through-hole side first,
  // then a large opening's lining, then the inner or outer stage's type; a face no rule
  // typed is a protrusion of its side).
  std::vector<FaceType> CombinedTypes() const {
    std::vector<FaceType> types(FaceCount(), FaceType::kInnerProtrusion);
    for (int f = 0; f < FaceCount(); ++f) {
      if (sep.side[f] == Side::kThroughHole) {
        types[f] = FaceType::kThroughHole;
      } else if (f < static_cast<int>(transition.is_opening.size()) &&
                 transition.is_opening[f]) {
        types[f] = FaceType::kTransition;
      } else if (sep.side[f] == Side::kInner) {
        if (inner.type[f]) types[f] = *inner.type[f];
      } else {
        types[f] = outer.type[f] ? *outer.type[f] : FaceType::kOuterProtrusion;
      }
    }
    return types;
  }

  // The part's transition type as Recognize() reports it: the type 4.2 found, or STEP
  // when 4.4.3.1 turned outer faces into transition faces on a simple rim.
  TransitionType PartTransition() const {
    if (outer.step_transition && transition.type == TransitionType::kSimple) {
      return TransitionType::kStep;
    }
    return transition.type;
  }

  // "<part name> face <f> (<origin>)" for failure messages.
  std::string Describe(int f) const {
    std::string s = absl::StrCat(labeled.name.empty() ? "part" : labeled.name, " face ", f);
    if (f < static_cast<int>(labeled.faces.size())) {
      absl::StrAppend(&s, " (", labeled.faces[f].origin, "; accepted");
      for (FaceType t : labeled.faces[f].accepted)
        absl::StrAppend(&s, " ", std::string(FaceTypeName(t)));
      absl::StrAppend(&s, ")");
    }
    return s;
  }
};

// Runs the model layer and stages 4.1-4.4 on `shape` with `params`, as Recognize() does.
inline absl::StatusOr<std::unique_ptr<StagedPart>> RunStages(const TopoDS_Shape& shape,
                                                             const Params& params = Params{}) {
  auto staged = std::make_unique<StagedPart>();
  StagedPart& s = *staged;
  s.params = params;
  try {
    auto oriented = BuildOrientedModel(shape, s.params);
    if (!oriented.ok()) return oriented.status();
    s.model = std::move(oriented->model);
    s.caster = std::move(oriented->rays);
    const Model& m = *s.model;
    s.fillets = RecognizeFillets(m, s.params);
    s.holes = RecognizeHoles(m, s.fillets, s.params);
    s.rays = std::make_unique<FaceRays>(m, *s.caster, s.params.grazing_ray_lift_rel * m.Diagonal());
    s.across = NeighboursAcrossFillets(m, s.fillets);
    s.same_surface = SameSurfaceFaces(m);
    s.ctx = std::make_unique<StageContext>(
        StageContext{m, s.fillets, s.holes, *s.rays, s.params, s.across, s.same_surface, nullptr});
    s.sep = SeparateInnerOuter(*s.ctx);
    s.transition = ClassifyTransition(*s.ctx, s.sep);
    s.inner = RecognizeInnerFaces(*s.ctx, s.sep, s.transition);
    s.outer = RecognizeOuterFaces(*s.ctx, s.sep, s.transition);
  } catch (const Standard_Failure& e) {
    return absl::InternalError(absl::StrCat("OCCT failure: ", e.GetMessageString()));
  }
  return staged;
}

// Generates variant `variant` of `family` from `seed` and runs the stages on it. Fails
// if the generator fails or its labels do not cover the model's faces one to one.
inline absl::StatusOr<std::unique_ptr<StagedPart>> RunGenerated(const std::string& family,
                                                                int variant, uint32_t seed) {
  auto part = gen::Generate(family, variant, seed);
  if (!part.ok()) return part.status();
  auto staged = RunStages(part->part.shape);
  if (!staged.ok()) return staged.status();
  if ((*staged)->FaceCount() != static_cast<int>(part->faces.size())) {
    return absl::InternalError(absl::StrCat(part->name, ": model has ", (*staged)->FaceCount(),
                                            " faces, labels ", part->faces.size()));
  }
  (*staged)->labeled = std::move(*part);
  return staged;
}

// A generated part to run, named for test output ("rim_details_1_s7").
struct PartSpec {
  std::string family;
  int variant = 0;
  uint32_t seed = 1;
};
inline std::string SpecName(const PartSpec& p) {
  return absl::StrCat(p.family, "_", p.variant, "_s", p.seed);
}
inline std::ostream& operator<<(std::ostream& os, const PartSpec& p) { return os << SpecName(p); }

// ---- Reading labels -----------------------------------------------------------------

inline bool Accepts(const gen::FaceLabel& label, FaceType t) {
  return std::find(label.accepted.begin(), label.accepted.end(), t) != label.accepted.end();
}
inline bool OnlyAccepts(const gen::FaceLabel& label, FaceType t) {
  return label.accepted.size() == 1 && label.accepted[0] == t;
}
// The sides of a label's accepted types (one for all but a few ambiguous blends).
inline std::set<Side> SidesOf(const gen::FaceLabel& label) {
  std::set<Side> sides;
  for (FaceType t : label.accepted) sides.insert(SideOf(t));
  return sides;
}
// Faces whose origin begins with `text` ("tab edge", not "fillet between tab edge ...").
inline std::vector<int> FacesWithOriginPrefix(const gen::LabeledPart& part,
                                              const std::string& text) {
  std::vector<int> faces;
  for (size_t f = 0; f < part.faces.size(); ++f) {
    if (part.faces[f].origin.rfind(text, 0) == 0) faces.push_back(static_cast<int>(f));
  }
  return faces;
}
// Faces whose label accepts only `t`.
inline std::vector<int> FacesLabelledOnly(const gen::LabeledPart& part, FaceType t) {
  std::vector<int> faces;
  for (size_t f = 0; f < part.faces.size(); ++f) {
    if (OnlyAccepts(part.faces[f], t)) faces.push_back(static_cast<int>(f));
  }
  return faces;
}

// Every face separated to `side` got a type from its label's accepted set in `types` (one
// stage's result), every other face none from that stage. Returns, per face type, how
// many faces got it. `stage` names the stage in failure messages ("inner", "outer").
inline std::vector<int> ExpectStageTypesAccepted(const StagedPart& s, Side side,
                                                 const std::vector<std::optional<FaceType>>& types,
                                                 const std::string& stage) {
  std::vector<int> counts(kFaceTypeCount, 0);
  EXPECT_TRUE(s.HasLabels());
  EXPECT_EQ(types.size(), static_cast<size_t>(s.FaceCount()));
  for (int f = 0; f < s.FaceCount() && f < static_cast<int>(types.size()); ++f) {
    if (s.sep.side[f] != side) {
      EXPECT_FALSE(types[f].has_value()) << s.Describe(f) << " is not an " << stage << " face";
      continue;
    }
    if (!types[f].has_value()) {
      ADD_FAILURE() << s.Describe(f) << ": " << stage << " face left untyped";
      continue;
    }
    EXPECT_TRUE(Accepts(s.labeled.faces[f], *types[f]))
        << s.Describe(f) << ": got " << FaceTypeName(*types[f]);
    ++counts[static_cast<int>(*types[f])];
  }
  return counts;
}

// ---- Hand-built parts (no generator): answers known from the construction ----------

// The simplest open thin shell: a box of outer size length x width x height (x, y centred
// on the origin, z from 0), minus a box `thickness` smaller on the sides and bottom and
// open at the top. Sharp edges, vertical walls, 11 faces: 4 outer walls, the outer
// bottom, 4 inner walls, the inner bottom and the rim (the box's top face, now a ring).
struct BoxShellDims {
  double length = 100, width = 60, height = 40, thickness = 2;
};
// Its two tools: the outer box and the cavity (open through the top).
inline TopoDS_Shape BoxShellOuter(const BoxShellDims& d) {
  const double hx = d.length / 2, hy = d.width / 2;
  return BRepPrimAPI_MakeBox(gp_Pnt(-hx, -hy, 0), gp_Pnt(hx, hy, d.height)).Shape();
}
inline TopoDS_Shape BoxShellCavity(const BoxShellDims& d) {
  const double hx = d.length / 2, hy = d.width / 2, t = d.thickness;
  return BRepPrimAPI_MakeBox(gp_Pnt(-hx + t, -hy + t, t), gp_Pnt(hx - t, hy - t, d.height + 1))
      .Shape();
}
// `shape` with coplanar faces and collinear edges merged (a Boolean leaves the pieces
// of one floor apart; a modelled part has one face there).
inline TopoDS_Shape Unified(const TopoDS_Shape& shape) {
  ShapeUpgrade_UnifySameDomain unify(shape);
  unify.Build();
  return unify.Shape();
}

inline TopoDS_Shape BoxShell(const BoxShellDims& d) {
  return BRepAlgoAPI_Cut(BoxShellOuter(d), BoxShellCavity(d)).Shape();
}

// The type of a face of BoxShell(d) (or of a part built on it) from where it lies:
// horizontal faces by height and facing, vertical faces by whether they face the cavity.
// nullopt for a face that is none of the eleven (a feature added on top).
inline std::optional<FaceType> BoxShellFaceType(const Model& m, int f, const BoxShellDims& d) {
  const FaceInfo& fi = m.face(f);
  const Vec3& n = fi.primary.normal;
  const Vec3& c = fi.centroid;
  const double tol = 1e-3 * d.length;
  if (fi.surface != SurfaceKind::kPlane) return std::nullopt;
  if (std::abs(n.z) > 0.99) {
    if (n.z < 0 && std::abs(c.z) < tol) return FaceType::kOuterBottom;
    if (n.z > 0 && std::abs(c.z - d.thickness) < tol) return FaceType::kInnerBottom;
    if (n.z > 0 && std::abs(c.z - d.height) < tol) return FaceType::kTransition;
    return std::nullopt;
  }
  if (std::abs(n.z) > 1e-6) return std::nullopt;
  // A vertical wall: on the outer skin its plane is at the full half extent, on the
  // inner one a thickness in.
  const double half = std::abs(n.x) > 0.5 ? d.length / 2 : d.width / 2;
  const double at = std::abs(n.x) > 0.5 ? std::abs(c.x) : std::abs(c.y);
  if (std::abs(at - half) < tol) return FaceType::kOuterWall;
  if (std::abs(at - (half - d.thickness)) < tol) return FaceType::kInnerWall;
  return std::nullopt;
}

// A vertical cylinder of radius r on the axis (cx, cy), from z0 up h: a hole tool (cut
// through a BoxShell's bottom) or a boss (fused onto its floor).
inline TopoDS_Shape VerticalCylinder(double cx, double cy, double r, double z0, double h) {
  return BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(cx, cy, z0), gp::DZ()), r, h).Shape();
}

// `part` with a 45° chamfer of `distance` on every edge whose bounding box `pick` accepts
// (the box as Bnd_Box::Get gives it: x0, y0, z0, x1, y1, z1). Null when OCCT fails.
// `maker` (a BRepFilletAPI_MakeChamfer or _MakeFillet on `part`) given `size` on every
// edge whose bounding box `pick` accepts; its shape, or null when OCCT fails.
template <typename Maker, typename Pick>
TopoDS_Shape BlendPickedEdges(Maker& maker, const TopoDS_Shape& part, double size, Pick pick) {
  for (TopExp_Explorer ex(part, TopAbs_EDGE); ex.More(); ex.Next()) {
    Bnd_Box b;
    BRepBndLib::Add(ex.Current(), b);
    double x0, y0, z0, x1, y1, z1;
    b.Get(x0, y0, z0, x1, y1, z1);
    if (pick(x0, y0, z0, x1, y1, z1)) maker.Add(size, TopoDS::Edge(ex.Current()));
  }
  maker.Build();
  return maker.IsDone() ? maker.Shape() : TopoDS_Shape();
}
template <typename Pick>
TopoDS_Shape ChamferEdges(const TopoDS_Shape& part, double distance, Pick pick) {
  BRepFilletAPI_MakeChamfer chamfer(part);
  return BlendPickedEdges(chamfer, part, distance, pick);
}
// The same with a round of radius `r`.
template <typename Pick>
TopoDS_Shape RoundEdges(const TopoDS_Shape& part, double r, Pick pick) {
  BRepFilletAPI_MakeFillet round(part);
  return BlendPickedEdges(round, part, r, pick);
}

// The connector housing of the corpus (connectinator-housing-shapr3d.step) remodelled: a
// rectangular tube (x ±tube_hx, y ±tube_hy, z 0..height) on a foot collar plate (z 0..
// collar_top, its top edges rounded by collar_round), the tube's vertical corners rounded
// by corner_round. The bore is stepped: a pocket (y ±pocket_hy) from ledge_z to the top
// over a narrower slot (y ±slot_hy) through to the bottom, both x ±bore_hx, so below the
// ledge the side walls are thick and the tube's +X end beside the slit is the end of
// those walls. A slit (y ±slit_hy, narrower than the slot) runs down the +X end wall and
// through the collar over the whole height. From the bore's -X end wall the +X ray sees
// out through the slit only; the tube's -X outside has that wall behind it.
struct SlottedHousingDims {
  double tube_hx = 6, tube_hy = 2.3, height = 22;
  double collar_hx = 6.8, collar_hy = 3.1, collar_top = 2, collar_round = 0.25;
  double corner_round = 0.25;
  double bore_hx = 5.2, pocket_hy = 1.5, slot_hy = 0.75, ledge_z = 16;
  double slit_hy = 0.5;
};
inline TopoDS_Shape SlottedHousing(const SlottedHousingDims& d) {
  auto box = [](double x0, double y0, double z0, double x1, double y1, double z1) {
    return BRepPrimAPI_MakeBox(gp_Pnt(x0, y0, z0), gp_Pnt(x1, y1, z1)).Shape();
  };
  const double eps = 1e-6;
  // The tube's vertical edges and the collar's top edges, rounded before the fuse.
  const TopoDS_Shape tube = RoundEdges(
      box(-d.tube_hx, -d.tube_hy, 0, d.tube_hx, d.tube_hy, d.height), d.corner_round,
      [&](double x0, double, double z0, double x1, double, double z1) {
        return std::abs(x1 - x0) < eps && z1 - z0 > d.height - eps;
      });
  const TopoDS_Shape collar = RoundEdges(
      box(-d.collar_hx, -d.collar_hy, 0, d.collar_hx, d.collar_hy, d.collar_top),
      d.collar_round, [&](double, double, double z0, double, double, double z1) {
        return z0 > d.collar_top - eps && z1 > d.collar_top - eps;
      });
  if (tube.IsNull() || collar.IsNull()) return TopoDS_Shape();
  TopoDS_Shape part = BRepAlgoAPI_Fuse(tube, collar).Shape();
  part = BRepAlgoAPI_Cut(part, box(-d.bore_hx, -d.pocket_hy, d.ledge_z, d.bore_hx, d.pocket_hy,
                                   d.height + 1))
             .Shape();
  part = BRepAlgoAPI_Cut(part, box(-d.bore_hx, -d.slot_hy, -1, d.bore_hx, d.slot_hy,
                                   d.ledge_z + 0.5))
             .Shape();
  part = BRepAlgoAPI_Cut(part, box(d.bore_hx - 0.5, -d.slit_hy, -1, d.collar_hx + 1, d.slit_hy,
                                   d.height + 1))
             .Shape();
  return Unified(part);
}

// SlottedHousing(d) run through every stage; an error if the modelling failed.
inline absl::StatusOr<std::unique_ptr<StagedPart>> RunSlottedHousing(
    const SlottedHousingDims& d) {
  const TopoDS_Shape part = SlottedHousing(d);
  if (part.IsNull()) return absl::InternalError("SlottedHousing: modelling failed");
  return RunStages(part);
}

}  // namespace stage_test
}  // namespace shellseg

#endif  // SHELLSEG_TESTS_RECOGNITION_STAGE_FIXTURE_H_
