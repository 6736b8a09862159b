// CAD-exporter dialects: every face keeps its label through NURBS conversion and
// seam / area splits, the pieces are what such exporters write (a split cylinder is two
// faces, a converted surface is a B-spline), and the result stays a valid solid that
// survives the STEP round trip.
#include "tests/gen/dialect.h"

#include <map>

#include <BRepAdaptor_Surface.hxx>
#include <BRepCheck_Analyzer.hxx>
#include <BRepGProp.hxx>
#include <GProp_GProps.hxx>
#include <TopTools_IndexedDataMapOfShapeListOfShape.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRep_Tool.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>
#include <gp_Ax2.hxx>

#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace shellseg::gen {
namespace {

using T = FaceType;

// A 40 x 30 x 4 plate (INNER_BOTTOM) with a radius-3 through hole (THROUGH_HOLE): the
// hole is one periodic cylinder face with a seam in OCCT's native B-rep.
LabeledShape PlateWithHole() {
  absl::StatusOr<LabeledShape> plate = LabelAll(
      BRepPrimAPI_MakeBox(gp_Pnt(-20, -15, 0), 40, 30, 4).Shape(), Role(T::kInnerBottom, "plate"));
  EXPECT_TRUE(plate.ok()) << plate.status();
  absl::StatusOr<LabeledShape> pin = LabelAll(
      BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(5, 0, -1), gp_Dir(0, 0, 1)), 3, 6).Shape(),
      Role(T::kThroughHole, "hole"));
  EXPECT_TRUE(pin.ok()) << pin.status();
  absl::StatusOr<LabeledShape> cut = Cut(*plate, *pin);
  EXPECT_TRUE(cut.ok()) << cut.status();
  return *cut;
}

// Faces of `s` per (surface type, label).
std::map<std::pair<GeomAbs_SurfaceType, T>, int> Census(const LabeledShape& s) {
  std::map<std::pair<GeomAbs_SurfaceType, T>, int> out;
  for (const TopoDS_Face& f : s.Faces()) {
    const FaceRole* r = s.RoleOf(f);
    EXPECT_NE(r, nullptr);
    if (r == nullptr) continue;
    EXPECT_EQ(r->accepted.size(), 1u);
    ++out[{BRepAdaptor_Surface(f).GetType(), r->accepted[0]}];
  }
  return out;
}

TEST(DialectTest, NamesRoundTrip) {
  for (Dialect d : AllDialects()) {
    Dialect parsed = Dialect::kNative;
    ASSERT_TRUE(ParseDialect(DialectName(d), &parsed)) << DialectName(d);
    EXPECT_EQ(parsed, d);
  }
  Dialect parsed = Dialect::kNurbs;
  EXPECT_FALSE(ParseDialect("iges", &parsed));
  EXPECT_EQ(parsed, Dialect::kNurbs);
}

TEST(DialectTest, NativeIsUnchanged) {
  const LabeledShape plate = PlateWithHole();
  absl::StatusOr<LabeledShape> native = ApplyDialect(plate, Dialect::kNative);
  ASSERT_TRUE(native.ok()) << native.status();
  EXPECT_TRUE(native->shape.IsSame(plate.shape));
}

TEST(DialectTest, SplitClosedCutsTheHoleCylinderInTwoHalvesThatKeepTheLabel) {
  const LabeledShape plate = PlateWithHole();
  using Key = std::pair<GeomAbs_SurfaceType, T>;
  const std::map<Key, int> native = Census(plate);
  EXPECT_EQ(native.at(Key{GeomAbs_Cylinder, T::kThroughHole}), 1);
  absl::StatusOr<LabeledShape> split = ApplyDialect(plate, Dialect::kSplitClosed);
  ASSERT_TRUE(split.ok()) << split.status();
  EXPECT_TRUE(BRepCheck_Analyzer(split->shape).IsValid());
  const std::map<Key, int> census = Census(*split);
  EXPECT_EQ(census.at(Key{GeomAbs_Cylinder, T::kThroughHole}), 2);
  EXPECT_EQ(census.at(Key{GeomAbs_Plane, T::kInnerBottom}), 6);
  EXPECT_EQ(split->Faces().size(), plate.Faces().size() + 1);
  // No half has a seam edge any more (an edge used twice by one face).
  for (const TopoDS_Face& f : split->Faces()) {
    for (TopExp_Explorer ex(f, TopAbs_EDGE); ex.More(); ex.Next()) {
      EXPECT_FALSE(BRep_Tool::IsClosed(TopoDS::Edge(ex.Current()), f));
    }
  }
}

TEST(DialectTest, SplitClosedLeavesSeamlessCurvedFacesWhole) {
  // A fillet on one edge of a box is a quarter cylinder: curved, but not closed, so an
  // exporter writes it as it is.
  absl::StatusOr<LabeledShape> box = LabelAll(
      BRepPrimAPI_MakeBox(gp_Pnt(0, 0, 0), 20, 10, 5).Shape(), Role(T::kOuterWall, "box"));
  ASSERT_TRUE(box.ok()) << box.status();
  const std::vector<TopoDS_Edge> edges = EdgesWhere(
      *box, [](const FaceRole&, const FaceRole&) { return true; });
  ASSERT_FALSE(edges.empty());
  absl::StatusOr<LabeledShape> filleted = FilletEdges(*box, {{edges[0], 2.0}});
  ASSERT_TRUE(filleted.ok()) << filleted.status();
  absl::StatusOr<LabeledShape> split = ApplyDialect(*filleted, Dialect::kSplitClosed);
  ASSERT_TRUE(split.ok()) << split.status();
  EXPECT_EQ(split->Faces().size(), filleted->Faces().size());
}

TEST(DialectTest, NurbsMakesEverySurfaceABSplineAndKeepsLabels) {
  const LabeledShape plate = PlateWithHole();
  absl::StatusOr<LabeledShape> nurbs = ApplyDialect(plate, Dialect::kNurbs);
  ASSERT_TRUE(nurbs.ok()) << nurbs.status();
  EXPECT_TRUE(BRepCheck_Analyzer(nurbs->shape).IsValid());
  ASSERT_EQ(nurbs->Faces().size(), plate.Faces().size());
  int hole_faces = 0;
  for (const TopoDS_Face& f : nurbs->Faces()) {
    EXPECT_EQ(BRepAdaptor_Surface(f).GetType(), GeomAbs_BSplineSurface);
    const FaceRole* r = nurbs->RoleOf(f);
    ASSERT_NE(r, nullptr);
    if (r->accepted == std::vector<T>{T::kThroughHole}) ++hole_faces;
  }
  EXPECT_EQ(hole_faces, 1);
}

TEST(DialectTest, SplitLargeCutsTheBigPlateFacesAndEveryPieceKeepsItsLabel) {
  const LabeledShape plate = PlateWithHole();
  absl::StatusOr<LabeledShape> split = ApplyDialect(plate, Dialect::kSplitLarge);
  ASSERT_TRUE(split.ok()) << split.status();
  EXPECT_TRUE(BRepCheck_Analyzer(split->shape).IsValid());
  // The 40 x 30 top and bottom (each ~40 % of the area) are above the size cap; the
  // 4 mm high sides and the hole are below it.
  EXPECT_GE(split->Faces().size(), plate.Faces().size() + 4);
  int hole_faces = 0;
  for (const TopoDS_Face& f : split->Faces()) {
    const FaceRole* r = split->RoleOf(f);
    ASSERT_NE(r, nullptr);
    if (r->accepted == std::vector<T>{T::kThroughHole}) ++hole_faces;
  }
  EXPECT_EQ(hole_faces, 1);
}

// The area of `s`'s faces whose role is exactly `type`.
double AreaOf(const LabeledShape& s, T type) {
  double area = 0;
  for (const TopoDS_Face& f : s.Faces()) {
    const FaceRole* r = s.RoleOf(f);
    if (r == nullptr || r->accepted != std::vector<T>{type}) continue;
    GProp_GProps props;
    BRepGProp::SurfaceProperties(f, props);
    area += props.Mass();
  }
  return area;
}

TEST(DialectTest, FacetedMakesEveryFaceALabeledTriangleOfAClosedSolid) {
  const LabeledShape plate = PlateWithHole();
  const double hole_area = AreaOf(plate, T::kThroughHole);
  absl::StatusOr<LabeledShape> faceted = ApplyDialect(plate, Dialect::kFaceted);
  ASSERT_TRUE(faceted.ok()) << faceted.status();
  EXPECT_TRUE(BRepCheck_Analyzer(faceted->shape).IsValid());
  TopTools_IndexedMapOfShape solids;
  TopExp::MapShapes(faceted->shape, TopAbs_SOLID, solids);
  EXPECT_EQ(solids.Extent(), 1);
  // Closed: every edge is shared by exactly two triangles.
  TopTools_IndexedDataMapOfShapeListOfShape edge_faces;
  TopExp::MapShapesAndAncestors(faceted->shape, TopAbs_EDGE, TopAbs_FACE, edge_faces);
  for (int i = 1; i <= edge_faces.Extent(); ++i) EXPECT_EQ(edge_faces(i).Extent(), 2);
  int hole_triangles = 0;
  for (const TopoDS_Face& f : faceted->Faces()) {
    EXPECT_EQ(BRepAdaptor_Surface(f).GetType(), GeomAbs_Plane);
    int sides = 0;
    for (TopExp_Explorer ex(f, TopAbs_EDGE); ex.More(); ex.Next()) ++sides;
    EXPECT_EQ(sides, 3);
    const FaceRole* r = faceted->RoleOf(f);
    ASSERT_NE(r, nullptr);
    hole_triangles += r->accepted == std::vector<T>{T::kThroughHole};
  }
  // The r 3 hole at 20 degrees of angular deflection: a prism of 18 or more sides, two
  // triangles each; its facets cover (nearly) the cylinder's area, so no triangle of the
  // plate was given the hole's label or the other way round.
  EXPECT_GE(hole_triangles, 36);
  EXPECT_NEAR(AreaOf(*faceted, T::kThroughHole), hole_area, 0.03 * hole_area);
  GProp_GProps volume;
  BRepGProp::VolumeProperties(faceted->shape, volume);
  EXPECT_GT(volume.Mass(), 0);  // outward triangles: the solid is not inside out
}

TEST(DialectTest, FacetedMergedMakesPlanesWholeAndLeavesTheHoleAPrism) {
  const LabeledShape plate = PlateWithHole();
  absl::StatusOr<LabeledShape> merged = ApplyDialect(plate, Dialect::kFacetedMerged);
  ASSERT_TRUE(merged.ok()) << merged.status();
  EXPECT_TRUE(BRepCheck_Analyzer(merged->shape).IsValid());
  using Key = std::pair<GeomAbs_SurfaceType, T>;
  const std::map<Key, int> census = Census(*merged);
  // Top and bottom (each with a polygonal hole loop) and the four sides.
  EXPECT_EQ(census.at(Key{GeomAbs_Plane, T::kInnerBottom}), 6);
  // One quad per side of the prism: no two sides are coplanar.
  EXPECT_GE(census.at(Key{GeomAbs_Plane, T::kThroughHole}), 18);
  EXPECT_EQ(census.size(), 2u);
}

// A generated part in each dialect survives FinishPart's STEP round trip with a label
// for every read-back face, and the read-back B-rep is in the dialect.
TEST(DialectTest, GeneratedPartsRoundTripInEveryDialect) {
  absl::StatusOr<LabeledPart> native = GenerateInDialect("through_holes", 0, 7, Dialect::kNative);
  ASSERT_TRUE(native.ok()) << native.status();
  for (Dialect d : {Dialect::kNurbs, Dialect::kSplitClosed, Dialect::kSplitLarge,
                    Dialect::kFaceted, Dialect::kFacetedMerged}) {
    SCOPED_TRACE(DialectName(d));
    absl::StatusOr<LabeledPart> part = ReexpressPart(*native, 0, d);
    ASSERT_TRUE(part.ok()) << part.status();
    EXPECT_EQ(part->name, native->name);
    EXPECT_EQ(static_cast<int>(part->faces.size()), part->part.face_count);
    for (const FaceLabel& f : part->faces) EXPECT_FALSE(f.accepted.empty());
    TopTools_IndexedMapOfShape faces;
    TopExp::MapShapes(part->part.shape, TopAbs_FACE, faces);
    int bspline = 0;
    for (int i = 1; i <= faces.Extent(); ++i) {
      bspline += BRepAdaptor_Surface(TopoDS::Face(faces(i))).GetType() == GeomAbs_BSplineSurface;
    }
    int planes = 0;
    for (int i = 1; i <= faces.Extent(); ++i) {
      planes += BRepAdaptor_Surface(TopoDS::Face(faces(i))).GetType() == GeomAbs_Plane;
    }
    if (d == Dialect::kNurbs) {
      EXPECT_EQ(part->faces.size(), native->faces.size());
      EXPECT_EQ(bspline, faces.Extent());
    } else if (d == Dialect::kFaceted || d == Dialect::kFacetedMerged) {
      // Facets only, many more of them than B-rep faces, yet few enough for an eval.
      EXPECT_EQ(planes, faces.Extent());
      EXPECT_GT(part->faces.size(), 2 * native->faces.size());
      EXPECT_LT(part->faces.size(), 5000u);
    } else {
      // The holes' cylinders (split_closed) / the big bottom and walls (split_large).
      EXPECT_GT(part->faces.size(), native->faces.size());
    }
    // Through-hole faces are split, never relabeled: at least as many as natively.
    auto count = [](const LabeledPart& p, T type) {
      int n = 0;
      for (const FaceLabel& f : p.faces) n += f.accepted == std::vector<T>{type};
      return n;
    };
    EXPECT_GE(count(*part, T::kThroughHole), count(*native, T::kThroughHole));
  }
}

}  // namespace
}  // namespace shellseg::gen
