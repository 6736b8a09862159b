#include "core/model.h"

#include <algorithm>

#include <BRepAlgoAPI_Cut.hxx>
#include <BRepFilletAPI_MakeFillet.hxx>
#include <BRepOffsetAPI_MakeThickSolid.hxx>
#include <BRepBndLib.hxx>
#include <BRepCheck_Analyzer.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <Bnd_Box.hxx>
#include <BndLib_AddSurface.hxx>
#include <BRepAdaptor_Surface.hxx>
#include <Geom_BSplineSurface.hxx>
#include <GeomAbs_SurfaceType.hxx>
#include <Precision.hxx>
#include <BRepPrimAPI_MakeCone.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRepPrimAPI_MakePrism.hxx>
#include <BRepBuilderAPI_MakeEdge.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakeWire.hxx>
#include <BRepTools.hxx>
#include <BRep_Builder.hxx>
#include <BRep_Tool.hxx>
#include <ElSLib.hxx>
#include <Geom_BSplineCurve.hxx>
#include <GeomAPI_PointsToBSpline.hxx>
#include <TColgp_Array1OfPnt.hxx>
#include <gp_Circ.hxx>
#include <gp_Elips.hxx>
#include <gp_Pln.hxx>
#include <TopExp.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS_Vertex.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_ListOfShape.hxx>
#include <TopoDS.hxx>
#include <gp_Ax1.hxx>
#include <gp_Ax2.hxx>
#include <gp_Dir.hxx>
#include <gp_Trsf.hxx>

#include "core/face_bounds.h"
#include "core/face_wires.h"
#include "core/step_loader.h"
#include "gtest/gtest.h"
#include "tests/core/model_fixture.h"
#include "tests/core/corpus.h"

namespace shellseg {
namespace {

using model_test::BuildOrDie;
using model_test::ForEachCorpusModel;

int CountConvexity(const Model& m, EdgeConvexity c) {
  int n = 0;
  for (const EdgeInfo& e : m.edges()) n += (e.convexity == c && !e.is_seam) ? 1 : 0;
  return n;
}

int FaceWithNormal(const Model& m, Vec3 n) {
  for (int f = 0; f < m.FaceCount(); ++f) {
    if (AngleDeg(m.face(f).primary.normal, n) < 1e-3) return f;
  }
  return -1;
}

TEST(ModelTest, BoxHasTwelveConvexEdgesAndOutwardNormals) {
  auto m = BuildOrDie(BRepPrimAPI_MakeBox(10, 20, 30).Shape());
  ASSERT_NE(m, nullptr);
  EXPECT_EQ(m->FaceCount(), 6);
  EXPECT_EQ(m->EdgeCount(), 12);
  EXPECT_EQ(CountConvexity(*m, EdgeConvexity::kConvex), 12);
  for (const EdgeInfo& e : m->edges()) {
    EXPECT_EQ(e.continuity, Continuity::kG0);
    EXPECT_NEAR(e.normal_angle_deg, 90.0, 1e-6);
  }
  const int top = FaceWithNormal(*m, {0, 0, 1});
  const int bottom = FaceWithNormal(*m, {0, 0, -1});
  ASSERT_GE(top, 0);
  ASSERT_GE(bottom, 0);
  EXPECT_NEAR(m->face(top).primary.point.z, 30.0, 1e-9);
  EXPECT_NEAR(m->face(top).primary.theta_deg, 0.0, 1e-9);
  EXPECT_NEAR(m->face(bottom).primary.theta_deg, 180.0, 1e-9);
  EXPECT_NEAR(m->face(top).area, 200.0, 1e-6);
  EXPECT_EQ(m->face(top).adjacent.size(), 4u);
  EXPECT_EQ(m->face(top).outer_loop.size(), 4u);
  EXPECT_TRUE(m->face(top).inner_loops.empty());
  EXPECT_GT(m->mesh().TriangleCount(), 11u);
  EXPECT_NEAR(m->Diagonal(), std::sqrt(100.0 + 400 + 900), 1e-3);
}

TEST(ModelTest, PocketFloorEdgesAreConcave) {
  TopoDS_Shape block = BRepPrimAPI_MakeBox(40, 40, 20).Shape();
  TopoDS_Shape pocket = BRepPrimAPI_MakeBox(gp_Pnt(10, 10, 10), 20, 20, 20).Shape();
  auto m = BuildOrDie(BRepAlgoAPI_Cut(block, pocket).Shape());
  ASSERT_NE(m, nullptr);
  // 12 outer box edges + 4 pocket mouth edges are convex; 4 floor + 4 pocket corner
  // edges are concave.
  EXPECT_EQ(CountConvexity(*m, EdgeConvexity::kConvex), 16);
  EXPECT_EQ(CountConvexity(*m, EdgeConvexity::kConcave), 8);
  EXPECT_EQ(CountConvexity(*m, EdgeConvexity::kConvex), 16);
  int floor = -1;
  for (int f = 0; f < m->FaceCount(); ++f) {
    if (std::abs(m->face(f).primary.point.z - 10.0) < 1e-9 &&
        AngleDeg(m->face(f).primary.normal, {0, 0, 1}) < 1e-6) {
      floor = f;
    }
  }
  ASSERT_GE(floor, 0);
  for (int e : m->face(floor).edges) {
    EXPECT_EQ(m->edge(e).convexity, EdgeConvexity::kConcave);
  }
  // The top face has the pocket mouth as an inner loop.
  const int top = FaceWithNormal(*m, {0, 0, 1});
  ASSERT_GE(top, 0);
  EXPECT_NEAR(m->face(top).primary.point.z, 20.0, 1e-9);
  EXPECT_EQ(m->face(top).inner_loops.size(), 1u);
}

TEST(ModelTest, FilletedBoxEdgesAreTangent) {
  TopoDS_Shape box = BRepPrimAPI_MakeBox(20, 20, 20).Shape();
  BRepFilletAPI_MakeFillet fillet(box);
  for (TopExp_Explorer ex(box, TopAbs_EDGE); ex.More(); ex.Next()) {
    fillet.Add(2.0, TopoDS::Edge(ex.Current()));
  }
  auto m = BuildOrDie(fillet.Shape());
  ASSERT_NE(m, nullptr);
  EXPECT_EQ(m->FaceCount(), 26);  // 6 flats + 12 edge blends + 8 corner blends
  int smooth = 0, sharp = 0;
  for (const EdgeInfo& e : m->edges()) {
    if (e.is_seam || e.is_degenerate) continue;
    if (e.convexity == EdgeConvexity::kSmooth) {
      ++smooth;
      EXPECT_NE(e.continuity, Continuity::kG0);
    } else {
      ++sharp;
    }
  }
  EXPECT_EQ(sharp, 0);
  EXPECT_GE(smooth, 48);
  int cylinders = 0;
  for (const FaceInfo& f : m->faces()) {
    if (f.surface == SurfaceKind::kCylinder) {
      ++cylinders;
      EXPECT_NEAR(f.radius, 2.0, 1e-9);
      EXPECT_TRUE(f.has_axis);
    }
  }
  EXPECT_EQ(cylinders, 12);
}

// The profile of a cusp: the x axis from P = (0, 0) to (10, 0), up to the circle of
// radius 20 about (0, 20), and along it back to P, where it meets the x axis
// tangentially: the region between them closes to a zero angle at P. `reversed` gives
// the wire for an inner loop.
TopoDS_Wire CuspProfile(bool reversed) {
  const gp_Pnt p(0, 0, 0), a(10, 0, 0), b(10, 20 - std::sqrt(300.0), 0);
  const gp_Circ circle(gp_Ax2(gp_Pnt(0, 20, 0), gp_Dir(0, 0, 1)), 20);
  BRepBuilderAPI_MakeWire wire(BRepBuilderAPI_MakeEdge(p, a), BRepBuilderAPI_MakeEdge(a, b),
                               BRepBuilderAPI_MakeEdge(circle, p, b));
  EXPECT_TRUE(wire.IsDone());
  return reversed ? TopoDS::Wire(wire.Wire().Reversed()) : wire.Wire();
}

// The edge through P = (0, 0) along z (its midpoint at half the height 5), or -1.
int KnifeEdge(const Model& m) {
  for (int e = 0; e < m.EdgeCount(); ++e) {
    if ((m.edge(e).midpoint - Vec3{0, 0, 2.5}).Norm() < 1e-6) return e;
  }
  return -1;
}

TEST(ModelTest, KnifeEdgesAreSharpNotSmooth) {
  // A prism of the cusp: along the line through P its plane and its cylinder meet with
  // opposite normals, a zero-thickness fin, the sharpest convex edge.
  const TopoDS_Shape fin =
      BRepPrimAPI_MakePrism(BRepBuilderAPI_MakeFace(CuspProfile(false), true).Face(),
                            gp_Vec(0, 0, 5))
          .Shape();
  ASSERT_TRUE(BRepCheck_Analyzer(fin).IsValid());
  auto m = BuildOrDie(fin);
  ASSERT_NE(m, nullptr);
  const int knife = KnifeEdge(*m);
  ASSERT_GE(knife, 0);
  EXPECT_EQ(m->edge(knife).convexity, EdgeConvexity::kConvex);
  EXPECT_EQ(m->edge(knife).continuity, Continuity::kG0);
  EXPECT_GT(m->edge(knife).normal_angle_deg, 179.0);
  EXPECT_EQ(CountConvexity(*m, EdgeConvexity::kConvex), m->EdgeCount());

  // The cusp cut out of a plate: a slit closing to zero width at P, the sharpest
  // concave edge; the plate's outline stays convex.
  BRepBuilderAPI_MakeWire outline;
  const gp_Pnt c[4] = {gp_Pnt(-10, -10, 0), gp_Pnt(20, -10, 0), gp_Pnt(20, 10, 0),
                       gp_Pnt(-10, 10, 0)};
  for (int i = 0; i < 4; ++i) outline.Add(BRepBuilderAPI_MakeEdge(c[i], c[(i + 1) % 4]));
  BRepBuilderAPI_MakeFace plate(outline.Wire(), true);
  plate.Add(CuspProfile(true));
  const TopoDS_Shape slit = BRepPrimAPI_MakePrism(plate.Face(), gp_Vec(0, 0, 5)).Shape();
  ASSERT_TRUE(BRepCheck_Analyzer(slit).IsValid());
  auto ms = BuildOrDie(slit);
  ASSERT_NE(ms, nullptr);
  const int slit_knife = KnifeEdge(*ms);
  ASSERT_GE(slit_knife, 0);
  EXPECT_EQ(ms->edge(slit_knife).convexity, EdgeConvexity::kConcave);
  EXPECT_GT(ms->edge(slit_knife).normal_angle_deg, 179.0);
  // The slit's other two vertical edges are concave too; the outline's 12 edges and
  // the slit's 6 mouth edges are convex.
  EXPECT_EQ(CountConvexity(*ms, EdgeConvexity::kConcave), 3);
  EXPECT_EQ(CountConvexity(*ms, EdgeConvexity::kConvex), 18);
}

TEST(ModelTest, CylinderWithCoaxialHole) {
  TopoDS_Shape outer = BRepPrimAPI_MakeCylinder(10, 30).Shape();
  TopoDS_Shape hole = BRepPrimAPI_MakeCylinder(4, 30).Shape();
  auto m = BuildOrDie(BRepAlgoAPI_Cut(outer, hole).Shape());
  ASSERT_NE(m, nullptr);
  EXPECT_EQ(m->FaceCount(), 4);
  int seams = 0;
  for (const EdgeInfo& e : m->edges()) seams += e.is_seam ? 1 : 0;
  EXPECT_EQ(seams, 2);
  for (int f = 0; f < m->FaceCount(); ++f) {
    const FaceInfo& fi = m->face(f);
    if (fi.surface != SurfaceKind::kCylinder) continue;
    // The sample lies on the face and its outward normal points away from the
    // material: outward on the outer cylinder, towards the axis in the hole.
    const Vec3 radial = Vec3{fi.primary.point.x, fi.primary.point.y, 0}.Normalized();
    if (fi.radius > 5) {
      EXPECT_NEAR(fi.primary.normal.Dot(radial), 1.0, 1e-6);
    } else {
      EXPECT_NEAR(fi.primary.normal.Dot(radial), -1.0, 1e-6);
    }
    EXPECT_NEAR(fi.primary.theta_deg, 90.0, 1e-6);
    for (const FaceSample& s : fi.samples) {
      EXPECT_NEAR(std::hypot(s.point.x, s.point.y), fi.radius, 1e-6);
    }
  }
  // The hole mouth edges (annulus to hole cylinder) are convex; annulus-outer too.
  EXPECT_EQ(CountConvexity(*m, EdgeConvexity::kConvex), 4);
}

TEST(ModelTest, NonConvexFaceGetsAnOnFaceSample) {
  // An L-shaped top face: its area centroid lies outside the face.
  TopoDS_Shape block = BRepPrimAPI_MakeBox(40, 40, 10).Shape();
  TopoDS_Shape notch = BRepPrimAPI_MakeBox(gp_Pnt(5, 5, -1), 40, 40, 12).Shape();
  auto m = BuildOrDie(BRepAlgoAPI_Cut(block, notch).Shape());
  ASSERT_NE(m, nullptr);
  const int top = FaceWithNormal(*m, {0, 0, 1});
  ASSERT_GE(top, 0);
  const FaceInfo& f = m->face(top);
  const Vec3 p = f.primary.point;
  const bool on_l = (p.x >= 0 && p.x <= 5 && p.y >= 0 && p.y <= 40) ||
                    (p.y >= 0 && p.y <= 5 && p.x >= 0 && p.x <= 40);
  EXPECT_TRUE(on_l) << p.x << "," << p.y;
}

TEST(ModelTest, ShelledBoxReadBackFromStep) {
  TopoDS_Shape box = BRepPrimAPI_MakeBox(60, 40, 20).Shape();
  TopoDS_Face top;
  double zmax = -1;
  for (TopExp_Explorer ex(box, TopAbs_FACE); ex.More(); ex.Next()) {
    Bnd_Box b;
    BRepBndLib::Add(ex.Current(), b);
    double x0, y0, z0, x1, y1, z1;
    b.Get(x0, y0, z0, x1, y1, z1);
    if (z0 > zmax) zmax = z0, top = TopoDS::Face(ex.Current());
  }
  TopTools_ListOfShape removed;
  removed.Append(top);
  BRepOffsetAPI_MakeThickSolid thick;
  thick.MakeThickSolidByJoin(box, removed, -2.0, 1e-3);
  ASSERT_TRUE(thick.IsDone());
  auto step = WriteStep(thick.Shape());
  ASSERT_TRUE(step.ok());
  auto loaded = LoadStep(*step);
  ASSERT_TRUE(loaded.ok()) << loaded.status();
  auto m = BuildOrDie(loaded->parts[0].shape);
  ASSERT_NE(m, nullptr);
  EXPECT_EQ(m->FaceCount(), 11);  // 5 outer + 5 inner + the planar rim
  // Rim edges (outer wall to rim, inner wall to rim) and the outer box edges are
  // convex; the inner corner edges (inner wall to inner wall and to the floor) concave.
  EXPECT_EQ(CountConvexity(*m, EdgeConvexity::kConcave), 8);
  EXPECT_EQ(CountConvexity(*m, EdgeConvexity::kConvex), 16);
}


// Model::Rotated stands for Model::Build on the turned shape: same topology and edge data,
// every point, normal and box where the rebuilt model has them.
TEST(ModelTest, RotatedMatchesABuildOfTheTurnedShape) {
  TopoDS_Shape block = BRepPrimAPI_MakeBox(40, 30, 20).Shape();
  TopoDS_Shape pocket = BRepPrimAPI_MakeBox(gp_Pnt(5, 5, 5), 30, 20, 20).Shape();
  BRepAlgoAPI_Cut cut(block, pocket);
  ASSERT_TRUE(cut.IsDone());
  TopoDS_Shape shape = cut.Shape();
  BRepFilletAPI_MakeFillet fillet(shape);
  for (TopExp_Explorer ex(shape, TopAbs_EDGE); ex.More(); ex.Next()) {
    fillet.Add(1.0, TopoDS::Edge(ex.Current()));
  }
  fillet.Build();
  if (fillet.IsDone()) shape = fillet.Shape();
  gp_Trsf turn;
  turn.SetRotation(gp_Ax1(gp_Pnt(0, 0, 0), gp_Dir(1, 1, 0)), 1.1);  // oblique on purpose
  auto base = BuildOrDie(shape);
  ASSERT_NE(base, nullptr);
  const std::unique_ptr<Model> rotated = base->Rotated(turn);
  auto rebuilt = BuildOrDie(shape.Moved(TopLoc_Location(turn)));
  ASSERT_NE(rebuilt, nullptr);
  ASSERT_EQ(rotated->FaceCount(), rebuilt->FaceCount());
  ASSERT_EQ(rotated->EdgeCount(), rebuilt->EdgeCount());
  const double tol = 1e-3 * rebuilt->Diagonal();
  for (int e = 0; e < rotated->EdgeCount(); ++e) {
    EXPECT_EQ(rotated->edge(e).convexity, rebuilt->edge(e).convexity) << "edge " << e;
    EXPECT_LT((rotated->edge(e).midpoint - rebuilt->edge(e).midpoint).Norm(), tol);
  }
  for (int f = 0; f < rotated->FaceCount(); ++f) {
    const FaceInfo& a = rotated->face(f);
    const FaceInfo& b = rebuilt->face(f);
    EXPECT_LT((a.centroid - b.centroid).Norm(), tol) << "face " << f;
    // A plane's normal is one vector; a curved face's primary point may sit on another
    // triangle of a re-meshed face, so only its normal's consistency is checked.
    if (a.surface == SurfaceKind::kPlane) {
      EXPECT_NEAR(a.primary.theta_deg, b.primary.theta_deg, 1e-6) << "face " << f;
    }
    EXPECT_NEAR(a.primary.theta_deg, AngleDeg(a.primary.normal, Vec3{0, 0, 1}), 1e-9);
    EXPECT_LT((a.box.min - b.box.min).Norm(), 2 * tol) << "face " << f;
    EXPECT_LT((a.box.max - b.box.max).Norm(), 2 * tol) << "face " << f;
    // The OCCT face handed to later stages is the turned one.
    // (TopLoc_Location compares its datum handles, so the check is on the transformation.)
    const TopoDS_Face& fa = rotated->occ_face(f);
    const TopoDS_Face& fb = rebuilt->occ_face(f);
    EXPECT_TRUE(fa.IsPartner(fb)) << "face " << f;
    EXPECT_EQ(fa.Orientation(), fb.Orientation()) << "face " << f;
    const gp_Trsf ta = fa.Location().Transformation(), tb = fb.Location().Transformation();
    for (int i = 1; i <= 3; ++i) {
      for (int j = 1; j <= 4; ++j) EXPECT_NEAR(ta.Value(i, j), tb.Value(i, j), 1e-9);
    }
  }
  EXPECT_LT((rotated->box().min - rebuilt->box().min).Norm(), 2 * tol);
  EXPECT_LT((rotated->box().max - rebuilt->box().max).Norm(), 2 * tol);
  EXPECT_EQ(rotated->mesh().TriangleCount(), base->mesh().TriangleCount());
}

// Faces with several wires: OuterWireOf answers what BRepTools::OuterWire does.
int CheckOuterWires(const TopoDS_Shape& shape, const std::string& name, int* from_edges) {
  int checked = 0;
  for (TopExp_Explorer ex(shape, TopAbs_FACE); ex.More(); ex.Next()) {
    const TopoDS_Face& face = TopoDS::Face(ex.Current());
    int wires = 0;
    for (TopExp_Explorer w(face, TopAbs_WIRE); w.More(); w.Next()) ++wires;
    if (wires < 2) continue;
    bool shortcut = false;
    EXPECT_TRUE(OuterWireOf(face, &shortcut).IsSame(BRepTools::OuterWire(face)))
        << name << ": face " << checked << " (" << wires << " wires)";
    *from_edges += shortcut ? 1 : 0;
    ++checked;
  }
  return checked;
}

// A plate in a tilted plane (not through the origin) whose holes are a circle, an
// ellipse in two arcs, a B-spline loop, a square and, if `grazing`, a circle reaching
// past the outer edge's extent; extruded and read back from STEP, which leaves planar
// faces without stored pcurves.
TopoDS_Shape TiltedPlateWithHoles(bool grazing) {
  const gp_Ax3 frame(gp_Pnt(12, -7, 30), gp_Dir(0.3, -0.2, 0.93), gp_Dir(0.95, 0, -0.3065));
  const gp_Pln plane(frame);
  auto at = [&](double u, double v) { return ElSLib::Value(u, v, plane); };
  BRepBuilderAPI_MakeWire outer;
  const gp_Pnt corners[4] = {at(0, 0), at(100, 0), at(100, 60), at(0, 60)};
  for (int i = 0; i < 4; ++i) outer.Add(BRepBuilderAPI_MakeEdge(corners[i], corners[(i + 1) % 4]));
  BRepBuilderAPI_MakeFace plate(plane, outer.Wire());
  gp_Ax2 circle_axes(at(20, 20), frame.Direction(), frame.XDirection());
  plate.Add(TopoDS::Wire(BRepBuilderAPI_MakeWire(
      BRepBuilderAPI_MakeEdge(gp_Circ(circle_axes, 6))).Wire().Reversed()));
  gp_Ax2 ellipse_axes(at(50, 40), frame.Direction(), frame.XDirection());
  const gp_Elips ellipse(ellipse_axes, 9, 4);
  BRepBuilderAPI_MakeWire ellipse_wire(BRepBuilderAPI_MakeEdge(ellipse, 0, M_PI),
                                       BRepBuilderAPI_MakeEdge(ellipse, M_PI, 2 * M_PI));
  plate.Add(TopoDS::Wire(ellipse_wire.Wire().Reversed()));
  TColgp_Array1OfPnt through(1, 5);
  through(1) = at(72, 26);
  through(2) = at(80, 27);
  through(3) = at(79, 34);
  through(4) = at(71, 33);
  through(5) = at(72, 26);
  const Handle(Geom_BSplineCurve) spline = GeomAPI_PointsToBSpline(through).Curve();
  plate.Add(TopoDS::Wire(
      BRepBuilderAPI_MakeWire(BRepBuilderAPI_MakeEdge(spline)).Wire().Reversed()));
  BRepBuilderAPI_MakeWire square;
  const gp_Pnt s[4] = {at(30, 45), at(36, 45), at(36, 51), at(30, 51)};
  for (int i = 3; i >= 0; --i) square.Add(BRepBuilderAPI_MakeEdge(s[i], s[(i + 3) % 4]));
  plate.Add(square.Wire());
  if (grazing) {
    // Inside the plate, but its box is within a hair of the outer boundary's.
    gp_Ax2 grazing_axes(at(94, 40), frame.Direction(), frame.XDirection());
    plate.Add(TopoDS::Wire(BRepBuilderAPI_MakeWire(
        BRepBuilderAPI_MakeEdge(gp_Circ(grazing_axes, 6 - 1e-9))).Wire().Reversed()));
  }
  EXPECT_TRUE(plate.IsDone());
  const gp_Vec thickness = gp_Vec(frame.Direction()) * 3.0;
  auto step = WriteStep(BRepPrimAPI_MakePrism(plate.Face(), thickness).Shape());
  EXPECT_TRUE(step.ok());
  if (!step.ok()) return TopoDS_Shape();
  auto loaded = LoadStep(*step);
  EXPECT_TRUE(loaded.ok()) << loaded.status();
  if (!loaded.ok() || loaded->parts.empty()) return TopoDS_Shape();
  return loaded->parts[0].shape;
}

TEST(ModelTest, OuterWireOfAPlateWithHolesMatchesOcct) {
  // Top and bottom of the plate have six wires each.
  const TopoDS_Shape plate = TiltedPlateWithHoles(/*grazing=*/false);
  ASSERT_FALSE(plate.IsNull());
  int from_edges = 0;
  EXPECT_EQ(CheckOuterWires(plate, "plate", &from_edges), 2);
  EXPECT_EQ(from_edges, 2);
  // The grazing circle leaves no wire holding all the others with room to spare:
  // OCCT decides, and the answer is the same.
  const TopoDS_Shape grazed = TiltedPlateWithHoles(/*grazing=*/true);
  ASSERT_FALSE(grazed.IsNull());
  from_edges = 0;
  EXPECT_EQ(CheckOuterWires(grazed, "plate with a grazing hole", &from_edges), 2);
  EXPECT_EQ(from_edges, 0);
}

// Every face with several wires of the real corpus; most are planar and settled from
// their edges.
TEST(ModelTest, OuterWireMatchesOcctOnTheCorpus) {
  const std::vector<std::filesystem::path> files = corpus::CorpusFiles();
  ASSERT_FALSE(files.empty()) << "no corpus at " << corpus::CorpusDir();
  int checked = 0, from_edges = 0;
  for (const auto& file : files) {
    auto loaded = LoadStep(corpus::ReadBytes(file));
    ASSERT_TRUE(loaded.ok()) << file << ": " << loaded.status();
    for (const Part& part : loaded->parts) {
      checked += CheckOuterWires(part.shape, file.filename().string(), &from_edges);
    }
  }
  EXPECT_GT(checked, 300);
  EXPECT_GT(from_edges, checked / 2);
}

// The part box is BRepBndLib::Add's, bit for bit, and the UV bounds kept per face are
// BRepTools::UVBounds (fillet recognition restricts its surfaces to them), on every
// solid of the real corpus and on a part that is turned after building.
void ExpectOcctBoxAndUVBounds(const Model& model, const TopoDS_Shape& shape,
                              const std::string& name) {
  Bnd_Box occt;
  BRepBndLib::Add(shape, occt, /*useTriangulation=*/false);
  double x0, y0, z0, x1, y1, z1;
  occt.Get(x0, y0, z0, x1, y1, z1);
  EXPECT_EQ(model.box().min.x, x0) << name;
  EXPECT_EQ(model.box().min.y, y0) << name;
  EXPECT_EQ(model.box().min.z, z0) << name;
  EXPECT_EQ(model.box().max.x, x1) << name;
  EXPECT_EQ(model.box().max.y, y1) << name;
  EXPECT_EQ(model.box().max.z, z1) << name;
  for (int f = 0; f < model.FaceCount(); ++f) {
    const FaceInfo& fi = model.face(f);
    if (fi.surface != SurfaceKind::kPlane) {
      EXPECT_TRUE(fi.has_uv_bounds) << name << " face " << f;
    }
    if (!fi.has_uv_bounds) continue;
    double u0, u1, v0, v1;
    BRepTools::UVBounds(model.occ_face(f), u0, u1, v0, v1);
    EXPECT_EQ(fi.u_min, u0) << name << " face " << f;
    EXPECT_EQ(fi.u_max, u1) << name << " face " << f;
    EXPECT_EQ(fi.v_min, v0) << name << " face " << f;
    EXPECT_EQ(fi.v_max, v1) << name << " face " << f;
  }
}

// Every curved face of `shape` bounded by AddSurfaceToBox and by BndLib: the same box,
// gap included, bit for bit (the B-spline faces with pcurves past the surface's bounds
// take the span-by-span grid, the others BndLib itself). Adds to the face counts.
// A face BSplineHullWithinBox says adds nothing to the part's box (the model bounds such
// faces last and skips them) must leave a copy of that box exactly as it was when BndLib
// bounds it; counts them in *hull_skips.
// Whether adding `surface` with BndLib leaves `box` as it is (extent and gap).
bool BndLibLeavesBox(const BRepAdaptor_Surface& surface, double tol, const Bnd_Box& box) {
  Bnd_Box grown = box;
  BndLib_AddSurface::Add(surface, tol, grown);
  Bnd_Box extent = box, grown_extent = grown;
  extent.SetGap(0.0);
  grown_extent.SetGap(0.0);
  double a[6], b[6];
  extent.Get(a[0], a[1], a[2], a[3], a[4], a[5]);
  grown_extent.Get(b[0], b[1], b[2], b[3], b[4], b[5]);
  for (int k = 0; k < 6; ++k) {
    if (a[k] != b[k]) return false;
  }
  return box.GetGap() == grown.GetGap();
}

void ExpectBndLibFaceBoxes(const TopoDS_Shape& shape, const std::string& name, int* faces,
                           int* grid_faces, int* hull_skips, int* analytic_skips) {
  Bnd_Box part_box;
  BRepBndLib::Add(shape, part_box, /*useTriangulation=*/false);
  for (TopExp_Explorer ex(shape, TopAbs_FACE); ex.More(); ex.Next()) {
    const TopoDS_Face& face = TopoDS::Face(ex.Current());
    const BRepAdaptor_Surface surface(face);
    if (surface.GetType() == GeomAbs_Plane) continue;
    const double tol = BRep_Tool::Tolerance(face);
    if (BSplineHullWithinBox(surface, tol, part_box)) {
      EXPECT_TRUE(BndLibLeavesBox(surface, tol, part_box)) << name << " (hull skip)";
      ++*hull_skips;
    }
    if (AnalyticWithinBox(surface, tol, part_box)) {
      EXPECT_TRUE(BndLibLeavesBox(surface, tol, part_box)) << name;
      ++*analytic_skips;
    }
    Bnd_Box ours, occt;
    AddSurfaceToBox(surface, tol, &ours);
    BndLib_AddSurface::Add(surface, tol, occt);
    ASSERT_EQ(ours.IsVoid(), occt.IsVoid()) << name;
    if (occt.IsVoid()) continue;
    double a[6], b[6];
    ours.Get(a[0], a[1], a[2], a[3], a[4], a[5]);
    occt.Get(b[0], b[1], b[2], b[3], b[4], b[5]);
    for (int k = 0; k < 6; ++k) EXPECT_EQ(a[k], b[k]) << name << " coordinate " << k;
    EXPECT_EQ(ours.GetGap(), occt.GetGap()) << name;
    ++*faces;
    if (surface.GetType() != GeomAbs_BSplineSurface) continue;
    double u0, u1, v0, v1;
    surface.Surface().BSpline()->Bounds(u0, u1, v0, v1);
    const double ptol = Precision::Parametric(Precision::Confusion());
    *grid_faces += (surface.FirstUParameter() - u0 < -ptol ||
                    surface.FirstVParameter() - v0 < -ptol ||
                    surface.LastUParameter() - u1 > ptol || surface.LastVParameter() - v1 > ptol)
                       ? 1
                       : 0;
  }
}

TEST(ModelTest, ExactBoxAndUVBoundsMatchOcctOnTheCorpus) {
  const std::vector<std::filesystem::path> files = corpus::CorpusFiles();
  ASSERT_FALSE(files.empty()) << "no corpus at " << corpus::CorpusDir();
  int curved = 0, faces = 0, grid_faces = 0, hull_skips = 0, analytic_skips = 0;
  for (const auto& file : files) {
    auto loaded = LoadStep(corpus::ReadBytes(file));
    ASSERT_TRUE(loaded.ok()) << file << ": " << loaded.status();
    for (const Part& part : loaded->parts) {
      ExpectBndLibFaceBoxes(part.shape, file.filename().string(), &faces, &grid_faces,
                            &hull_skips, &analytic_skips);
      const std::unique_ptr<Model> model = BuildOrDie(part.shape);
      ASSERT_NE(model, nullptr) << file;
      ExpectOcctBoxAndUVBounds(*model, part.shape, file.filename().string());
      for (const FaceInfo& fi : model->faces()) curved += fi.has_uv_bounds ? 1 : 0;
    }
  }
  EXPECT_GT(curved, 1000);
  EXPECT_EQ(faces, curved);
  EXPECT_GT(grid_faces, 100);
  EXPECT_GT(hull_skips, 100);
  EXPECT_GT(analytic_skips, 1000);
}

// AnalyticWithinBox says "unchanged" only where BndLib leaves the box unchanged: the
// lateral faces of whole and partial cylinders and cones (one with its apex inside the
// V range) against boxes around them grown and shrunk by steps, and moved ones.
TEST(ModelTest, AnalyticWithinBoxOnlyWhereBndLibAddsNothing) {
  const gp_Ax2 tilted(gp_Pnt(3, -2, 5), gp_Dir(0.3, 0.5, 0.8));
  const std::vector<TopoDS_Shape> solids = {
      BRepPrimAPI_MakeCylinder(gp_Ax2(), 10, 20).Shape(),
      BRepPrimAPI_MakeCylinder(tilted, 4, 30, M_PI / 3).Shape(),
      BRepPrimAPI_MakeCone(gp_Ax2(), 10, 3, 12).Shape(),
      BRepPrimAPI_MakeCone(tilted, 8, 0, 9, 1.5 * M_PI).Shape(),
  };
  int said_within = 0, said_not = 0;
  for (const TopoDS_Shape& solid : solids) {
    for (TopExp_Explorer ex(solid, TopAbs_FACE); ex.More(); ex.Next()) {
      const TopoDS_Face& face = TopoDS::Face(ex.Current());
      const BRepAdaptor_Surface surface(face);
      if (surface.GetType() != GeomAbs_Cylinder && surface.GetType() != GeomAbs_Cone) continue;
      const double tol = BRep_Tool::Tolerance(face);
      Bnd_Box own;
      BndLib_AddSurface::Add(surface, 0.0, own);
      double x0, y0, z0, x1, y1, z1;
      own.Get(x0, y0, z0, x1, y1, z1);
      const double size = std::max({x1 - x0, y1 - y0, z1 - z0});
      for (double grow : {-0.2, -0.01, 0.0, 1e-12, 0.01, 0.3, 2.0}) {
        for (double shift : {0.0, 0.05, -0.5}) {
          Bnd_Box box;
          const double g = grow * size, d = shift * size;
          box.Update(x0 - g + d, y0 - g, z0 - g, x1 + g + d, y1 + g, z1 + g);
          box.SetGap(2 * tol);
          const bool within = AnalyticWithinBox(surface, tol, box);
          if (within) {
            EXPECT_TRUE(BndLibLeavesBox(surface, tol, box)) << grow << " " << shift;
            ++said_within;
          } else {
            ++said_not;
          }
        }
      }
      // A gap below the tolerance: BndLib would widen it.
      Bnd_Box tight;
      tight.Update(x0 - size, y0 - size, z0 - size, x1 + size, y1 + size, z1 + size);
      tight.SetGap(0.5 * tol);
      EXPECT_FALSE(AnalyticWithinBox(surface, tol, tight));
    }
  }
  EXPECT_GT(said_within, 10);
  EXPECT_GT(said_not, 10);
}

// FaceInfo::vertices is filled from the face's wire walk (each edge's vertices looked up
// once); it must list what TopExp_Explorer(face, TopAbs_VERTEX) finds, in its order, once
// each, and every vertex's face list must hold the face.
void ExpectExplorerVertexOrder(const Model& model, const std::string& what) {
  for (int f = 0; f < model.FaceCount(); ++f) {
    std::vector<gp_Pnt> explored;
    std::vector<TopoDS_Shape> seen_vertices;
    for (TopExp_Explorer ex(model.occ_face(f), TopAbs_VERTEX); ex.More(); ex.Next()) {
      bool seen = false;
      for (const TopoDS_Shape& v : seen_vertices) seen = seen || v.IsSame(ex.Current());
      if (seen) continue;
      seen_vertices.push_back(ex.Current());
      explored.push_back(BRep_Tool::Pnt(TopoDS::Vertex(ex.Current())));
    }
    const std::vector<int>& vertices = model.face(f).vertices;
    ASSERT_EQ(vertices.size(), explored.size()) << what << " face " << f;
    for (size_t k = 0; k < vertices.size(); ++k) {
      const Vec3& v = model.vertex(vertices[k]);
      EXPECT_EQ(v.x, explored[k].X()) << what << " face " << f << " vertex " << k;
      EXPECT_EQ(v.y, explored[k].Y()) << what << " face " << f << " vertex " << k;
      EXPECT_EQ(v.z, explored[k].Z()) << what << " face " << f << " vertex " << k;
      const std::vector<int>& faces = model.VertexFaces(vertices[k]);
      EXPECT_NE(std::find(faces.begin(), faces.end(), f), faces.end()) << what << " face " << f;
    }
  }
}

// A 40 x 30 x 20 box with every edge rounded (r 3): edge and vertex blends, seams.
TopoDS_Shape RoundedBox() {
  TopoDS_Shape box = BRepPrimAPI_MakeBox(40, 30, 20).Shape();
  BRepFilletAPI_MakeFillet fillet(box);
  for (TopExp_Explorer ex(box, TopAbs_EDGE); ex.More(); ex.Next()) {
    fillet.Add(3.0, TopoDS::Edge(ex.Current()));
  }
  return fillet.Shape();
}

TEST(ModelTest, FaceVerticesFollowTheExplorerOrder) {
  const TopoDS_Shape rounded_box = RoundedBox();
  const std::unique_ptr<Model> rounded = BuildOrDie(rounded_box);
  ASSERT_NE(rounded, nullptr);
  ExpectExplorerVertexOrder(*rounded, "rounded box");
  // Three real parts of different exporters: seams, degenerated edges, holes.
  ForEachCorpusModel(
      [](const Model& model, const Part&, const std::string& name) {
        ExpectExplorerVertexOrder(model, name);
      },
      3);
}

// Each edge's vertex0 / vertex1 are TopExp::Vertices' first and last vertex of the
// mapped edge, looked up in TopExp::MapShapes' vertex map (the topology walk reads them
// from the edges' uses, whose orientations it undoes).
void ExpectTopExpEdgeEnds(const Model& model, const std::string& what) {
  TopTools_IndexedMapOfShape vertices;
  TopExp::MapShapes(model.shape(), TopAbs_VERTEX, vertices);
  int reversed_uses = 0;
  for (int e = 0; e < model.EdgeCount(); ++e) {
    TopoDS_Vertex v0, v1;
    TopExp::Vertices(model.occ_edge(e), v0, v1);
    EXPECT_EQ(model.edge(e).vertex0, v0.IsNull() ? -1 : vertices.FindIndex(v0) - 1)
        << what << " edge " << e;
    EXPECT_EQ(model.edge(e).vertex1, v1.IsNull() ? -1 : vertices.FindIndex(v1) - 1)
        << what << " edge " << e;
  }
  for (TopExp_Explorer ex(model.shape(), TopAbs_EDGE); ex.More(); ex.Next()) {
    reversed_uses += ex.Current().Orientation() == TopAbs_REVERSED ? 1 : 0;
  }
  EXPECT_GT(reversed_uses, 0) << what;  // the orientation undone was not always FORWARD
}

TEST(ModelTest, EdgeEndsAreTopExpVertices) {
  const TopoDS_Shape rounded_box = RoundedBox();
  const std::unique_ptr<Model> rounded = BuildOrDie(rounded_box);
  ASSERT_NE(rounded, nullptr);
  ExpectTopExpEdgeEnds(*rounded, "rounded box");
  // The same solid reversed: every use's orientation flips.
  const std::unique_ptr<Model> flipped = BuildOrDie(rounded_box.Reversed());
  ASSERT_NE(flipped, nullptr);
  ExpectTopExpEdgeEnds(*flipped, "reversed rounded box");
  ForEachCorpusModel([](const Model& model, const Part&, const std::string& name) {
    ExpectTopExpEdgeEnds(model, name);
  });
}

// FaceEdges lists TopExp_Explorer(face, TopAbs_EDGE)'s edges: the same shapes (TShape,
// composed location and orientation) in the same order, on every face of the corpus and
// of a moved, reversed face, and on a face holding a shape other than a wire of edges
// (where it falls back to the explorer).
void ExpectExplorerEdges(const TopoDS_Face& face, const std::string& what) {
  std::vector<TopoDS_Edge> want;
  for (TopExp_Explorer ex(face, TopAbs_EDGE); ex.More(); ex.Next()) {
    want.push_back(TopoDS::Edge(ex.Current()));
  }
  std::vector<TopoDS_Edge> got = {TopoDS_Edge()};  // not empty: FaceEdges clears it
  FaceEdges(face, &got);
  ASSERT_EQ(got.size(), want.size()) << what;
  for (size_t i = 0; i < want.size(); ++i) {
    EXPECT_TRUE(got[i].IsEqual(want[i])) << what << " edge " << i;
  }
}

TEST(ModelTest, FaceEdgesFollowTheExplorer) {
  const std::vector<std::filesystem::path> files = corpus::CorpusFiles();
  ASSERT_FALSE(files.empty()) << "no corpus at " << corpus::CorpusDir();
  int faces = 0;
  for (const std::filesystem::path& file : files) {
    auto loaded = LoadStep(corpus::ReadBytes(file));
    ASSERT_TRUE(loaded.ok()) << file << ": " << loaded.status();
    for (const Part& part : loaded->parts) {
      for (TopExp_Explorer ex(part.shape, TopAbs_FACE); ex.More(); ex.Next(), ++faces) {
        ExpectExplorerEdges(TopoDS::Face(ex.Current()), file.filename().string());
      }
    }
  }
  EXPECT_GT(faces, 1000);
  // A moved and reversed face: the iterators compose both as the explorer does.
  TopoDS_Shape box = BRepPrimAPI_MakeBox(40, 30, 20).Shape();
  gp_Trsf turn;
  turn.SetRotation(gp_Ax1(gp_Pnt(1, 2, 3), gp_Dir(1, 1, 0)), 0.7);
  TopoDS_Face face = TopoDS::Face(TopExp_Explorer(box, TopAbs_FACE).Current());
  ExpectExplorerEdges(TopoDS::Face(face.Moved(TopLoc_Location(turn)).Reversed()), "moved face");
  // A vertex directly under the face beside its wire (an internal vertex): the walk
  // gives way to the explorer.
  TopoDS_Face odd = TopoDS::Face(face.EmptyCopied());
  BRep_Builder builder;
  builder.Add(odd, TopExp_Explorer(face, TopAbs_WIRE).Current());
  builder.Add(odd, TopExp_Explorer(box, TopAbs_VERTEX).Current().Oriented(TopAbs_INTERNAL));
  std::vector<TopoDS_Edge> got;
  FaceEdges(odd, &got);
  EXPECT_EQ(got.size(), 4u);
  ExpectExplorerEdges(odd, "face with an internal vertex");
}

TEST(ModelTest, UVBoundsSurviveTurningTheModel) {
  const TopoDS_Shape rounded = RoundedBox();
  const std::unique_ptr<Model> model = BuildOrDie(rounded);
  ASSERT_NE(model, nullptr);
  ExpectOcctBoxAndUVBounds(*model, rounded, "rounded box");
  gp_Trsf turn;
  turn.SetRotation(gp_Ax1(gp_Pnt(0, 0, 0), gp_Dir(1, 1, 0)), 0.7);
  const std::unique_ptr<Model> turned = model->Rotated(turn);
  int checked = 0;
  for (int f = 0; f < turned->FaceCount(); ++f) {
    const FaceInfo& fi = turned->face(f);
    if (!fi.has_uv_bounds) continue;
    double u0, u1, v0, v1;
    BRepTools::UVBounds(turned->occ_face(f), u0, u1, v0, v1);
    EXPECT_EQ(fi.u_min, u0);
    EXPECT_EQ(fi.u_max, u1);
    EXPECT_EQ(fi.v_min, v0);
    EXPECT_EQ(fi.v_max, v1);
    ++checked;
  }
  EXPECT_GT(checked, 12);  // 12 edge blends and 8 corner patches
}

}  // namespace
}  // namespace shellseg
