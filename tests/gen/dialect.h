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
//  - kFaceted: every face replaced by the planar triangles of its mesh, sewn into a
//    closed solid, as STL-to-STEP converters and mesh modellers write a part (a fillet
//    becomes a strip of narrow planes, a boss a polygonal prism).
//  - kFacetedMerged: kFaceted with coplanar triangles of one face merged back into
//    polygons (ShapeUpgrade_UnifySameDomain), as some mesh converters do: planes are
//    whole again, curved faces stay strips of facets.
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

enum class Dialect { kNative, kNurbs, kSplitClosed, kSplitLarge, kFaceted, kFacetedMerged };

// "native", "nurbs", "split_closed", "split_large", "faceted", "faceted_merged".
std::string_view DialectName(Dialect d);
// Inverse of DialectName; false for an unknown name.
bool ParseDialect(std::string_view name, Dialect* out);
// Every dialect, kNative first.
std::vector<Dialect> AllDialects();

// kSplitLarge splits every face whose area exceeds this fraction of the part's total
// face area (the bottoms and long walls of a box shell, not its features).
inline constexpr double kSplitLargeAreaFraction = 0.08;

// kFaceted's mesh: linear deflection as a fraction of the part's bounding-box diagonal
// and angular deflection, degrees. The coarse end of what STL exports use (a 90-degree
// fillet in ~5 strips, a boss in ~18 sides), and the recognizer's own tessellation
// (Params::linear_deflection_rel / angular_deflection_deg), so a part stays a few
// thousand triangles.
inline constexpr double kFacetedLinearDeflectionRel = 0.002;
inline constexpr double kFacetedAngularDeflectionDeg = 20.0;
// Smallest triangle side, as a fraction of the diagonal (STL exporters' minimum facet
// size): keeps a part below ~5k triangles.
inline constexpr double kFacetedMinSizeRel = 0.002;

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
