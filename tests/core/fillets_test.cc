// Fillet recognition on parts modelled with OCCT whose blends are known by
// construction, and over every real part of the corpus (invariants).
#include "core/fillets.h"

#include <BRepAdaptor_Surface.hxx>
#include <BRepAlgoAPI_Cut.hxx>
#include <BRepAlgoAPI_Fuse.hxx>
#include <BRepBuilderAPI_MakeEdge.hxx>
#include <BRepFeat_SplitShape.hxx>
#include <BRepLib.hxx>
#include <GCE2d_MakeSegment.hxx>
#include <GeomAPI_ProjectPointOnSurf.hxx>
#include <Geom_Surface.hxx>
#include <BRepBuilderAPI_NurbsConvert.hxx>
#include <BRepBuilderAPI_Transform.hxx>
#include <gp_Trsf.hxx>
#include <BRepFilletAPI_MakeChamfer.hxx>
#include <BRepFilletAPI_MakeFillet.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>
#include <BRep_Tool.hxx>
#include <gp_Ax2.hxx>

#include <algorithm>
#include <cmath>
#include <chrono>
#include <functional>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/stage_context.h"
#include "core/step_loader.h"
#include "gtest/gtest.h"
#include "tests/core/model_fixture.h"
#include "tests/core/corpus.h"

namespace shellseg {
namespace {

using model_test::BuildOrDie;

// Faces of the model whose primary normal is (nearly) n and that are planes.
int PlaneWithNormal(const Model& m, Vec3 n) {
  for (int f = 0; f < m.FaceCount(); ++f) {
    if (m.face(f).surface == SurfaceKind::kPlane && AngleDeg(m.face(f).primary.normal, n) < 1e-3) {
      return f;
    }
  }
  return -1;
}

// Rounds (BRepFilletAPI_MakeFillet) or chamfers (BRepFilletAPI_MakeChamfer) of `size` on
// the edges of `shape` whose midpoint `keep` accepts.
template <typename BlendMaker>
TopoDS_Shape BlendEdgesWhere(const TopoDS_Shape& shape, double size,
                             const std::function<bool(const gp_Pnt&)>& keep) {
  BlendMaker mk(shape);
  TopTools_IndexedMapOfShape edges;
  TopExp::MapShapes(shape, TopAbs_EDGE, edges);
  for (int i = 1; i <= edges.Extent(); ++i) {
    const TopoDS_Edge& e = TopoDS::Edge(edges(i));
    TopoDS_Vertex a, b;
    TopExp::Vertices(e, a, b);
    const gp_Pnt pa = BRep_Tool::Pnt(a), pb = BRep_Tool::Pnt(b);
    if (keep(gp_Pnt((pa.XYZ() + pb.XYZ()) * 0.5))) mk.Add(size, e);
  }
  mk.Build();
  EXPECT_TRUE(mk.IsDone());
  return mk.Shape();
}

TopoDS_Shape FilletEdges(const TopoDS_Shape& shape, double radius,
                         const std::function<bool(const gp_Pnt&)>& keep) {
  return BlendEdgesWhere<BRepFilletAPI_MakeFillet>(shape, radius, keep);
}

bool VerticalEdge(const gp_Pnt& mid, double height) {
  return std::abs(mid.Z() - height / 2) < 1e-6;
}

std::vector<int> Sorted(std::vector<int> v) {
  std::sort(v.begin(), v.end());
  return v;
}

TEST(FilletsTest, BoxWithFourFilletedVerticalEdges) {
  const TopoDS_Shape shape = FilletEdges(BRepPrimAPI_MakeBox(40, 30, 20).Shape(), 3.0,
                                         [](const gp_Pnt& p) { return VerticalEdge(p, 20); });
  auto m = BuildOrDie(shape);
  ASSERT_NE(m, nullptr);
  ASSERT_EQ(m->FaceCount(), 10);
  const FilletSet fs = RecognizeFillets(*m, Params{});
  ASSERT_EQ(fs.fillets.size(), 4u);
  const int xm = PlaneWithNormal(*m, {-1, 0, 0}), xp = PlaneWithNormal(*m, {1, 0, 0});
  const int ym = PlaneWithNormal(*m, {0, -1, 0}), yp = PlaneWithNormal(*m, {0, 1, 0});
  ASSERT_TRUE(xm >= 0 && xp >= 0 && ym >= 0 && yp >= 0);
  std::vector<std::vector<int>> joins;
  for (const Fillet& f : fs.fillets) {
    EXPECT_FALSE(f.vertex_blend);
    EXPECT_TRUE(f.convex);
    EXPECT_NEAR(f.radius_mm, 3.0, 1e-6);
    EXPECT_EQ(m->face(f.face).surface, SurfaceKind::kCylinder);
    EXPECT_TRUE(fs.IsFillet(f.face));
    joins.push_back(f.joins);
  }
  std::sort(joins.begin(), joins.end());
  std::vector<std::vector<int>> expected = {Sorted({xm, ym}), Sorted({xm, yp}),
                                            Sorted({xp, ym}), Sorted({xp, yp})};
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(joins, expected);
  // Top and bottom are not fillets.
  EXPECT_FALSE(fs.IsFillet(PlaneWithNormal(*m, {0, 0, 1})));
  EXPECT_FALSE(fs.IsFillet(PlaneWithNormal(*m, {0, 0, -1})));
}

TEST(FilletsTest, BoxWithAllEdgesFilletedHasTwelveEdgeAndEightVertexBlends) {
  const TopoDS_Shape shape = FilletEdges(BRepPrimAPI_MakeBox(40, 30, 20).Shape(), 2.0,
                                         [](const gp_Pnt&) { return true; });
  auto m = BuildOrDie(shape);
  ASSERT_NE(m, nullptr);
  ASSERT_EQ(m->FaceCount(), 26);
  const FilletSet fs = RecognizeFillets(*m, Params{});
  int ebf = 0, vbf = 0;
  for (const Fillet& f : fs.fillets) {
    EXPECT_NEAR(f.radius_mm, 2.0, 1e-6);
    EXPECT_TRUE(f.convex);
    if (f.vertex_blend) {
      ++vbf;
      EXPECT_EQ(m->face(f.face).surface, SurfaceKind::kSphere);
      EXPECT_EQ(f.joins.size(), 3u);  // the three box faces at the corner
    } else {
      ++ebf;
      EXPECT_EQ(f.joins.size(), 2u);
    }
    for (int j : f.joins) {
      EXPECT_EQ(m->face(j).surface, SurfaceKind::kPlane);
      EXPECT_FALSE(fs.IsFillet(j));
    }
  }
  EXPECT_EQ(ebf, 12);
  EXPECT_EQ(vbf, 8);
}

// L-block: 40 x 20 x 30 with the upper front quarter removed, the inner corner edge
// (running along X at y = 10, z = 15: notch floor z = 15, notch wall y = 10) filleted
// with `radius`.
TopoDS_Shape FilletedLBlock(double radius) {
  const TopoDS_Shape block = BRepPrimAPI_MakeBox(40, 20, 30).Shape();
  const TopoDS_Shape notch = BRepPrimAPI_MakeBox(gp_Pnt(-1, -1, 15), 42, 11, 16).Shape();
  const TopoDS_Shape l_block = BRepAlgoAPI_Cut(block, notch).Shape();
  return FilletEdges(l_block, radius, [](const gp_Pnt& p) {
    return std::abs(p.Y() - 10) < 1e-6 && std::abs(p.Z() - 15) < 1e-6;
  });
}

TEST(FilletsTest, ConcaveFilletInAnLBlock) {
  const TopoDS_Shape shape = FilletedLBlock(4.0);
  auto m = BuildOrDie(shape);
  ASSERT_NE(m, nullptr);
  const FilletSet fs = RecognizeFillets(*m, Params{});
  ASSERT_EQ(fs.fillets.size(), 1u);
  const Fillet& f = fs.fillets[0];
  EXPECT_FALSE(f.convex);
  EXPECT_FALSE(f.vertex_blend);
  EXPECT_NEAR(f.radius_mm, 4.0, 1e-6);
  // It joins the notch floor (z = 15, facing up) and the notch wall (y = 10, facing -Y).
  ASSERT_EQ(f.joins.size(), 2u);
  for (int j : f.joins) {
    const FaceInfo& fi = m->face(j);
    ASSERT_EQ(fi.surface, SurfaceKind::kPlane);
    const bool floor = AngleDeg(fi.primary.normal, {0, 0, 1}) < 1e-3 &&
                       std::abs(fi.primary.point.z - 15) < 1e-6;
    const bool wall = AngleDeg(fi.primary.normal, {0, -1, 0}) < 1e-3 &&
                      std::abs(fi.primary.point.y - 10) < 1e-6;
    EXPECT_TRUE(floor || wall) << "joined face " << j;
  }
}

// A rib crossing the wall-to-floor blend of the L-block, its top lower than the blend's
// top, the concave edge between its top and the blend rounded with a small fillet. That
// fillet runs along the blend's side over the rib's width only: the blend still joins
// the floor and the wall, not the rib's top, and the small fillet is a blend of its own
// (chain step 3, joins step 5): a rib's top is no face the wall-to-floor blend rounds.
TEST(FilletsTest, RibTopFilletAlongALargeBlendIsNoPartOfIt) {
  // Blend r = 6: centre line y = 4, z = 21; it meets the rib's top z = 18 at y = 4 + sqrt(27).
  const TopoDS_Shape blended = FilletedLBlock(6.0);
  const TopoDS_Shape rib = BRepPrimAPI_MakeBox(gp_Pnt(19.25, 2, 14), 1.5, 8, 4).Shape();
  BRepAlgoAPI_Fuse fuse(blended, rib);
  ASSERT_TRUE(fuse.IsDone());
  const double y_meet = 4 + std::sqrt(27.0);
  const TopoDS_Shape shape = FilletEdges(fuse.Shape(), 0.8, [&](const gp_Pnt& p) {
    return std::abs(p.Z() - 18) < 1e-3 && std::abs(p.Y() - y_meet) < 1e-2;
  });
  auto m = BuildOrDie(shape);
  ASSERT_NE(m, nullptr);
  const FilletSet fs = RecognizeFillets(*m, Params{});
  int rib_top = -1;
  for (int f = 0; f < m->FaceCount(); ++f) {
    const FaceInfo& fi = m->face(f);
    if (fi.surface == SurfaceKind::kPlane && AngleDeg(fi.primary.normal, {0, 0, 1}) < 1e-3 &&
        std::abs(fi.primary.point.z - 18) < 1e-6) {
      rib_top = f;
    }
  }
  ASSERT_GE(rib_top, 0);
  int large = 0, small = 0;
  for (const Fillet& fillet : fs.fillets) {
    const bool joins_rib_top = std::find(fillet.joins.begin(), fillet.joins.end(), rib_top) !=
                               fillet.joins.end();
    if (std::abs(fillet.radius_mm - 6.0) < 1e-3) {
      ++large;
      EXPECT_FALSE(joins_rib_top) << "the wall-to-floor blend (face " << fillet.face
                                  << ") joins the rib's top";
      bool floor = false, wall = false;
      for (int j : fillet.joins) {
        const FaceInfo& fi = m->face(j);
        floor |= AngleDeg(fi.primary.normal, {0, 0, 1}) < 1e-3 && std::abs(fi.primary.point.z - 15) < 1e-6;
        wall |= AngleDeg(fi.primary.normal, {0, -1, 0}) < 1e-3 && std::abs(fi.primary.point.y - 10) < 1e-6;
      }
      EXPECT_TRUE(floor && wall) << "blend face " << fillet.face;
    } else if (std::abs(fillet.radius_mm - 0.8) < 1e-3) {
      ++small;
      EXPECT_TRUE(joins_rib_top) << "the rib top's fillet (face " << fillet.face
                                 << ") does not join the rib's top";
    }
  }
  EXPECT_EQ(large, 1);  // one face: the rib stands in its lower part only
  EXPECT_EQ(small, 1);
}

// True when `fillet` joins the L-block's floor (z = 15) and its wall (y = 10, facing -Y).
bool JoinsLBlockFloorAndWall(const Model& m, const Fillet& fillet) {
  bool floor = false, wall = false;
  for (int j : fillet.joins) {
    const FaceInfo& fj = m.face(j);
    floor |= AngleDeg(fj.primary.normal, {0, 0, 1}) < 1e-3 &&
             std::abs(fj.primary.point.z - 15) < 1e-6;
    wall |= AngleDeg(fj.primary.normal, {0, -1, 0}) < 1e-3 &&
            std::abs(fj.primary.point.y - 10) < 1e-6;
  }
  return floor && wall;
}

// The L-block's blend split by a seam running across it at a slant, from the wall's
// tangent line at the block's end (x = 0) to the floor's at x = 2: the small piece cut
// off runs along the floor only (its other sides are the seam and the block's end), yet
// it is a piece of the same blend (section 3's EBF: a blend split by a third face still
// joins the same two faces), continued end to end across the seam. A rib crossing a
// freeform wall-to-floor blend leaves such slivers; read as no fillet, 4.3's priority
// never saw them as the floor's and they became protrusions.
TEST(FilletsTest, BlendPieceCutOffAlongTheFloorOnlyJoinsTheFloorAndTheWall) {
  constexpr double kRadius = 4.0;
  const TopoDS_Shape blended = FilletedLBlock(kRadius);
  TopoDS_Face blend;
  for (TopExp_Explorer ex(blended, TopAbs_FACE); ex.More(); ex.Next()) {
    if (BRepAdaptor_Surface(TopoDS::Face(ex.Current())).GetType() == GeomAbs_Cylinder) {
      blend = TopoDS::Face(ex.Current());
    }
  }
  ASSERT_FALSE(blend.IsNull());
  // The seam: a segment in the blend's parameter plane between the two tangent points.
  const Handle(Geom_Surface) surface = BRep_Tool::Surface(blend);
  auto uv_of = [&](const gp_Pnt& p) {
    GeomAPI_ProjectPointOnSurf projection(p, surface);
    double u = 0, v = 0;
    projection.LowerDistanceParameters(u, v);
    return gp_Pnt2d(u, v);
  };
  const gp_Pnt2d wall_end = uv_of(gp_Pnt(0, 10, 15 + kRadius));
  const gp_Pnt2d floor_point = uv_of(gp_Pnt(2, 10 - kRadius, 15));
  const Handle(Geom2d_TrimmedCurve) segment = GCE2d_MakeSegment(wall_end, floor_point).Value();
  BRepBuilderAPI_MakeEdge make_seam(segment, surface, 0, wall_end.Distance(floor_point));
  ASSERT_TRUE(make_seam.IsDone());
  TopoDS_Edge seam = make_seam.Edge();
  BRepLib::BuildCurves3d(seam);
  BRepFeat_SplitShape split(blended);
  split.Add(seam, blend);
  split.Build();
  ASSERT_TRUE(split.IsDone());
  auto m = BuildOrDie(split.Shape());
  ASSERT_NE(m, nullptr);
  int pieces = 0;
  const FilletSet fs = RecognizeFillets(*m, Params{});
  for (int f = 0; f < m->FaceCount(); ++f) {
    const FaceInfo& fi = m->face(f);
    if (fi.surface != SurfaceKind::kCylinder) continue;
    ++pieces;
    ASSERT_TRUE(fs.IsFillet(f)) << "blend piece " << f << " (area " << fi.area << ")";
    const Fillet& fillet = fs.Of(f);
    EXPECT_FALSE(fillet.vertex_blend);
    EXPECT_TRUE(JoinsLBlockFloorAndWall(*m, fillet)) << "blend piece " << f << " (area " << fi.area << ")";
    EXPECT_EQ(fillet.joins.size(), 2u) << "blend piece " << f;
  }
  EXPECT_EQ(pieces, 2);
}

// Two ribs of a diagonal grid crossing in an X just in front of the L-block's wall, their
// inner sides meeting 0.2 mm short of the blend's floor tangent line: between them the
// blend runs along the wall over 8.4 mm and along the floor over 0.4 mm only, the floor's
// corner there a sliver. That short side is at the far end of the blend's turn from the
// wall, the one long face it runs along, and the ribs' sides cut it across (ends, no
// sides): the piece joins the floor and the wall (section 3's EBF), as the pieces beside
// it do (4.3's fillet priority then makes it the floor's; joining the wall alone it read
// INNER_WALL).
TEST(FilletsTest, BlendPieceMeetingTheFloorAlongAShortSideStillJoinsTheFloor) {
  constexpr double kRadius = 4.0, kWidth = 1.4, kShort = 0.2;
  const TopoDS_Shape blended = FilletedLBlock(kRadius);
  // Inner sides' apex at y = 10 - r - kShort; the ribs' centre lines cross w/2 sqrt2 lower.
  const double y_cross = 10 - kRadius - kShort - 0.5 * kWidth * std::sqrt(2.0);
  TopoDS_Shape shape = blended;
  for (const double angle : {M_PI / 4, -M_PI / 4}) {
    const TopoDS_Shape bar =
        BRepPrimAPI_MakeBox(gp_Pnt(-12, -0.5 * kWidth, 14), gp_Pnt(12, 0.5 * kWidth, 24)).Shape();
    gp_Trsf turn, move;
    turn.SetRotation(gp_Ax1(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1)), angle);
    move.SetTranslation(gp_Vec(20, y_cross, 0));
    const TopoDS_Shape rib = BRepBuilderAPI_Transform(bar, move * turn, true).Shape();
    BRepAlgoAPI_Fuse fuse(shape, rib);
    ASSERT_TRUE(fuse.IsDone());
    shape = fuse.Shape();
  }
  auto m = BuildOrDie(shape);
  ASSERT_NE(m, nullptr);
  const FilletSet fs = RecognizeFillets(*m, Params{});
  int pieces = 0, short_pieces = 0;
  for (int f = 0; f < m->FaceCount(); ++f) {
    const FaceInfo& fi = m->face(f);
    if (fi.surface != SurfaceKind::kCylinder || fi.area < 1e-3) continue;
    ++pieces;
    ASSERT_TRUE(fs.IsFillet(f)) << "blend piece " << f << " (area " << fi.area << ")";
    // The piece between the ribs on the wall's side: its floor side is the short one.
    if (fi.box.min.x > 20 - 5 && fi.box.max.x < 20 + 5 && fi.box.min.y > y_cross) ++short_pieces;
    EXPECT_TRUE(JoinsLBlockFloorAndWall(*m, fs.Of(f))) << "blend piece " << f << " (area " << fi.area << ")";
  }
  EXPECT_EQ(short_pieces, 1);
  EXPECT_EQ(pieces, 3);  // either side of the ribs, and between them
}

TEST(FilletsTest, RoundLargerThanRmaxIsNotAFillet) {
  const TopoDS_Shape shape = FilletEdges(BRepPrimAPI_MakeBox(60, 50, 20).Shape(), 10.0,
                                         [](const gp_Pnt& p) { return VerticalEdge(p, 20); });
  auto m = BuildOrDie(shape);
  ASSERT_NE(m, nullptr);
  EXPECT_TRUE(RecognizeFillets(*m, Params{}).fillets.empty());
  // With r_max raised above the radius, the same faces are fillets.
  Params wide;
  wide.fillet_max_radius_mm = 12;
  EXPECT_EQ(RecognizeFillets(*m, wide).fillets.size(), 4u);
}

// Chamfers every edge of `shape` whose middle keep() accepts (distance d, 45 degrees).
TopoDS_Shape ChamferEdgesWhere(const TopoDS_Shape& shape, double d,
                               const std::function<bool(const gp_Pnt&)>& keep) {
  return BlendEdgesWhere<BRepFilletAPI_MakeChamfer>(shape, d, keep);
}

// A box's four vertical edges chamfered: four convex chamfer blends, each joining the two
// walls it cuts across, width d sqrt 2; no other face is one, and none is a fillet.
TEST(FilletsTest, ChamferBlendsOfABoxsVerticalEdges) {
  const double d = 2.0;
  const TopoDS_Shape shape = ChamferEdgesWhere(BRepPrimAPI_MakeBox(40, 30, 20).Shape(), d,
                                               [](const gp_Pnt& p) { return VerticalEdge(p, 20); });
  auto m = BuildOrDie(shape);
  ASSERT_NE(m, nullptr);
  ASSERT_EQ(m->FaceCount(), 10);
  const FilletSet fs = RecognizeFillets(*m, Params{});
  EXPECT_TRUE(fs.fillets.empty());
  const std::vector<Fillet> chamfers = RecognizeChamferBlends(*m, fs, Params{});
  ASSERT_EQ(chamfers.size(), 4u);
  const int xm = PlaneWithNormal(*m, {-1, 0, 0}), xp = PlaneWithNormal(*m, {1, 0, 0});
  const int ym = PlaneWithNormal(*m, {0, -1, 0}), yp = PlaneWithNormal(*m, {0, 1, 0});
  ASSERT_TRUE(xm >= 0 && xp >= 0 && ym >= 0 && yp >= 0);
  std::vector<std::vector<int>> joins;
  for (const Fillet& c : chamfers) {
    EXPECT_TRUE(c.chamfer);
    EXPECT_TRUE(c.convex);
    EXPECT_FALSE(c.vertex_blend);
    EXPECT_NEAR(c.radius_mm, d * std::sqrt(2.0), 1e-6);
    joins.push_back(c.joins);
  }
  std::sort(joins.begin(), joins.end());
  std::vector<std::vector<int>> expected = {Sorted({xm, ym}), Sorted({xm, yp}),
                                            Sorted({xp, ym}), Sorted({xp, yp})};
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(joins, expected);
  // Read as blends: the set with them has them as fillets, and the walls across them are
  // neighbours of each other.
  const FilletSet with = WithChamferBlends(fs, chamfers);
  for (const Fillet& c : chamfers) EXPECT_TRUE(with.IsFillet(c.face));
  const std::vector<std::vector<int>> across = NeighboursAcrossFillets(*m, with);
  EXPECT_TRUE(std::binary_search(across[xm].begin(), across[xm].end(), ym));
  // Wider than r_max (the paper's bound on a blend): no chamfer blend.
  Params narrow;
  narrow.fillet_max_radius_mm = 2.5;
  EXPECT_TRUE(RecognizeChamferBlends(*m, fs, narrow).empty());
}

// A wall (40 x 4, 20 high) with a rib standing out of it (2 thick, 10 long, 10 high), the
// rib's two vertical root edges chamfered (d = 1): two concave chamfer blends, each joining
// the wall and one rib side. The wall meets both chamfers along parallel edges 4 mm apart
// at 45 degrees, yet reaches far beyond them: it is no chamfer between them; nor is the
// rib's end (its sides are parallel).
TEST(FilletsTest, RibRootChamfersAreBlendsTheWallBetweenThemIsNot) {
  const TopoDS_Shape wall = BRepPrimAPI_MakeBox(gp_Pnt(0, 0, 0), gp_Pnt(40, 4, 20)).Shape();
  const TopoDS_Shape rib = BRepPrimAPI_MakeBox(gp_Pnt(19, 3, 0), gp_Pnt(21, 14, 10)).Shape();
  const TopoDS_Shape part = BRepAlgoAPI_Fuse(wall, rib).Shape();
  const TopoDS_Shape shape = ChamferEdgesWhere(part, 1.0, [](const gp_Pnt& p) {
    return std::abs(p.Y() - 4) < 1e-6 && std::abs(p.Z() - 5) < 1e-6 &&
           (std::abs(p.X() - 19) < 1e-6 || std::abs(p.X() - 21) < 1e-6);
  });
  auto m = BuildOrDie(shape);
  ASSERT_NE(m, nullptr);
  const FilletSet fs = RecognizeFillets(*m, Params{});
  const std::vector<Fillet> chamfers = RecognizeChamferBlends(*m, fs, Params{});
  const int wall_face = PlaneWithNormal(*m, {0, 1, 0});
  ASSERT_GE(wall_face, 0);
  ASSERT_LT(m->face(wall_face).centroid.y, 4 + 1e-6);
  ASSERT_EQ(chamfers.size(), 2u);
  for (const Fillet& c : chamfers) {
    EXPECT_FALSE(c.convex);
    EXPECT_NEAR(c.radius_mm, std::sqrt(2.0), 1e-6);
    ASSERT_EQ(c.joins.size(), 2u);
    EXPECT_TRUE(std::count(c.joins.begin(), c.joins.end(), wall_face) == 1) << c.face;
    const int side = c.joins[0] == wall_face ? c.joins[1] : c.joins[0];
    EXPECT_NEAR(std::abs(m->face(side).primary.normal.x), 1.0, 1e-6) << side;
    EXPECT_NE(c.face, wall_face);
  }
}

TEST(FilletsTest, HoleCylindersAreNotFillets) {
  // A plate with a one-face hole (seam) and a hole whose wall is two half-cylinders
  // tangent to each other: both have radius < r_max and tangent edges, neither blends
  // two faces.
  TopoDS_Shape plate = BRepPrimAPI_MakeBox(60, 40, 5).Shape();
  plate = BRepAlgoAPI_Cut(plate, BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(15, 20, -1), gp::DZ()),
                                                         3, 7).Shape())
              .Shape();
  const TopoDS_Shape half_a =
      BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(45, 20, -1), gp::DZ(), gp::DX()), 3, 7, M_PI).Shape();
  const TopoDS_Shape half_b =
      BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(45, 20, -1), gp::DZ(), -gp::DX()), 3, 7, M_PI)
          .Shape();
  BRepAlgoAPI_Fuse tool(half_a, half_b);
  plate = BRepAlgoAPI_Cut(plate, tool.Shape()).Shape();
  auto m = BuildOrDie(plate);
  ASSERT_NE(m, nullptr);
  int cylinders = 0;
  for (const FaceInfo& fi : m->faces()) cylinders += fi.surface == SurfaceKind::kCylinder;
  ASSERT_GE(cylinders, 3);  // one for the first hole, two (or more) for the second
  EXPECT_TRUE(RecognizeFillets(*m, Params{}).fillets.empty());
}

TEST(FilletsTest, BSplineFilletsAreRecognized) {
  // The filleted box converted to NURBS: every face (planes too) is a B-spline, as
  // some CAD systems export them.
  const TopoDS_Shape filleted = FilletEdges(BRepPrimAPI_MakeBox(40, 30, 20).Shape(), 3.0,
                                            [](const gp_Pnt& p) { return VerticalEdge(p, 20); });
  BRepBuilderAPI_NurbsConvert convert(filleted, /*Copy=*/true);
  int bsplines = 0;
  for (TopExp_Explorer ex(convert.Shape(), TopAbs_FACE); ex.More(); ex.Next()) {
    bsplines += BRepAdaptor_Surface(TopoDS::Face(ex.Current())).GetType() ==
                GeomAbs_BSplineSurface;
  }
  ASSERT_EQ(bsplines, 10);
  auto m = BuildOrDie(convert.Shape());
  ASSERT_NE(m, nullptr);
  // The model sees through the B-spline form (core/model.cc KindOfGeometry): the six
  // sides are planes and the four fillets cylinders of the fillet radius.
  int planes = 0, cylinders = 0;
  for (const FaceInfo& fi : m->faces()) {
    planes += fi.surface == SurfaceKind::kPlane;
    if (fi.surface == SurfaceKind::kCylinder) {
      ++cylinders;
      EXPECT_NEAR(fi.radius, 3.0, 1e-4);
    }
  }
  EXPECT_EQ(planes, 6);
  EXPECT_EQ(cylinders, 4);
  const FilletSet fs = RecognizeFillets(*m, Params{});
  ASSERT_EQ(fs.fillets.size(), 4u);
  for (const Fillet& f : fs.fillets) {
    EXPECT_NEAR(f.radius_mm, 3.0, 0.05);
    EXPECT_TRUE(f.convex);
    EXPECT_EQ(f.joins.size(), 2u);
  }
}

// Every real part: no crash, invariants hold, counts printed.
TEST(FilletsTest, CorpusInvariants) {
  const std::vector<std::filesystem::path> files = corpus::CorpusFiles();
  ASSERT_FALSE(files.empty()) << "no corpus at " << corpus::CorpusDir();
  const Params params;
  int total_fillets = 0;
  for (const auto& file : files) {
    auto loaded = LoadStep(corpus::ReadBytes(file));
    ASSERT_TRUE(loaded.ok()) << file << ": " << loaded.status();
    for (const Part& part : loaded->parts) {
      auto m = Model::Build(part.shape, params);
      ASSERT_TRUE(m.ok()) << file << ": " << m.status();
      const Model& model = **m;
      const FilletSet fs = RecognizeFillets(model, params);
      ASSERT_EQ(static_cast<int>(fs.fillet_of_face.size()), model.FaceCount());
      int ebf = 0, vbf = 0, bspline = 0;
      for (size_t i = 0; i < fs.fillets.size(); ++i) {
        const Fillet& f = fs.fillets[i];
        EXPECT_EQ(fs.fillet_of_face[f.face], static_cast<int>(i));
        EXPECT_LE(f.radius_mm, params.fillet_max_radius_mm);
        EXPECT_GT(f.radius_mm, 0);
        EXPECT_NE(model.face(f.face).surface, SurfaceKind::kPlane);
        for (int j : f.joins) {
          EXPECT_FALSE(fs.IsFillet(j)) << file << " fillet " << f.face << " joins " << j;
        }
        (f.vertex_blend ? vbf : ebf)++;
        bspline += model.face(f.face).surface == SurfaceKind::kBSpline;
      }
      int mapped = 0;
      for (int k : fs.fillet_of_face) mapped += k >= 0;
      EXPECT_EQ(mapped, static_cast<int>(fs.fillets.size()));
      total_fillets += static_cast<int>(fs.fillets.size());
      std::printf("%-55s solid %d: %4d faces, %3d EBF, %3d VBF (%3d B-spline), %.2f ms\n",
                  file.filename().c_str(), part.solid_index, model.FaceCount(), ebf, vbf,
                  bspline, fs.recognize_ms);
    }
  }
  EXPECT_GT(total_fillets, 0);
}

}  // namespace
}  // namespace shellseg
