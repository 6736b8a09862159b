// CAD-exporter "dialects": re-expresses a labeled part the way other CAD systems write
// their B-reps, carrying every face's label through the modelling history, so the
// recognizer can be measured on what such a STEP file would contain (the generator
// itself builds with OCCT, whose B-reps are one particular dialect).
//
//  - kNative: the part as the generator built it (OCCT's conventions: a full cylinder
//    is one periodic face with a seam edge, planes are planes).
//  - kNurbs: every surface and curve converted to B-spline (BRepBuilderAPI_NurbsConvert),
//    as some exporters and IGES round trips write them; the recognizer no longer sees a
//    plane or a cylinder type, only the geometry.
//  - kSplitClosed: periodic / closed faces (cylinders, cones, tori, revolved faces) split
//    into two halves at their seams (ShapeUpgrade_ShapeDivideClosed), as Creo,
//    SolidWorks and Parasolid write cylinders.
//  - kSplitLarge: faces larger than a fraction of the part's area split along parameter
//    lines into a few pieces (ShapeUpgrade_ShapeDivideArea), as exporters that cap a
//    face's size (or re-patch a large B-spline) do.
// Every piece of a split or converted face takes that face's label; a face left without
// a label is an error, never a silent gap.
#ifndef SHELLSEG_TESTS_GEN_DIALECT_H_
#define SHELLSEG_TESTS_GEN_DIALECT_H_

#include <cstdint>
#include <string_view>
#include <vector>

#include "absl/status/statusor.h"
#include "tests/gen/generator.h"
#include "tests/gen/labeled_shape.h"

namespace shellseg::gen {

enum class Dialect { kNative, kNurbs, kSplitClosed, kSplitLarge };

// "native", "nurbs", "split_closed", "split_large".
std::string_view DialectName(Dialect d);
// Inverse of DialectName; false for an unknown name.
bool ParseDialect(std::string_view name, Dialect* out);
// Every dialect, kNative first.
std::vector<Dialect> AllDialects();

// kSplitLarge splits every face whose area exceeds this fraction of the part's total
// face area (the bottoms and long walls of a box shell, not its features).
inline constexpr double kSplitLargeAreaFraction = 0.08;

// `s` re-expressed in dialect `d` (kNative returns `s` unchanged). The result is a valid
// closed solid (BRepCheck_Analyzer) whose every face carries the role of the face it
// came from. Internal error if OCCT fails or a face would be left unlabeled.
absl::StatusOr<LabeledShape> ApplyDialect(const LabeledShape& s, Dialect d);

// The labeled shape of a finished part: its read-back solid with each face's label
// (FaceLabel -> FaceRole) by the face index contract.
absl::StatusOr<LabeledShape> ToLabeledShape(const LabeledPart& part);

// A finished part (`variant` of its family) re-expressed in `dialect`, then written to
// STEP and read back (FinishPart); `native` itself for kNative.
absl::StatusOr<LabeledPart> ReexpressPart(const LabeledPart& native, int variant,
                                          Dialect dialect);

// gen::Generate(family, variant, seed), re-expressed in `dialect` and then written to
// STEP and read back again (FinishPart), so `part` and `step` hold what an exporter of
// that dialect would have written and labels follow the read-back face order.
absl::StatusOr<LabeledPart> GenerateInDialect(std::string_view family, int variant,
                                              uint32_t seed, Dialect dialect);

}  // namespace shellseg::gen

#endif  // SHELLSEG_TESTS_GEN_DIALECT_H_
