// Faceted blends (core/faceted_blends.h): the strips of facets a mesh makes of a fillet
// are read as fillets, of the right convexity and about the right radius, while the
// facets of planes, of a boss's prism and of a bore's prism are not.
#include "core/faceted_blends.h"

#include <array>
#include <cmath>
#include <map>
#include <tuple>
#include <utility>

#include <BRepAdaptor_Surface.hxx>
#include <BRepAlgoAPI_Cut.hxx>
#include <BRepAlgoAPI_Fuse.hxx>
#include <BRepBuilderAPI_MakePolygon.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakeSolid.hxx>
#include <BRepBuilderAPI_Sewing.hxx>
#include <BRepFilletAPI_MakeFillet.hxx>
#include <BRepOffsetAPI_MakeThickSolid.hxx>
#include <TopTools_ListOfShape.hxx>
#include <Bnd_Box.hxx>
#include <BRepBndLib.hxx>
#include <BRepMesh_IncrementalMesh.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRep_Tool.hxx>
#include <Poly_Triangulation.hxx>
#include <ShapeFix_Solid.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Shell.hxx>
#include <gp_Ax2.hxx>

#include "core/faceted.h"
#include "core/fillets.h"
#include "core/recognition.h"
#include "gtest/gtest.h"
#include "tests/core/faceted_fixture.h"
#include "tests/core/model_fixture.h"

namespace shellseg {
namespace {

// What a facet was meshed from.
struct Source {
  bool blend = false;  // a curved face of the B-rep (here: a fillet or the boss/bore side)
  bool cylinder = false;
};

using Key = std::tuple<long, long, long>;
Key KeyOf(const gp_Pnt& p) {
  return {std::lround(p.X() * 1000), std::lround(p.Y() * 1000), std::lround(p.Z() * 1000)};
}

// The triangles of `shape`'s mesh (20 deg, 0.2 % of the diagonal: tests/gen/dialect.h's
// STL-like deflections) as planar faces sewn into a solid; `sources` gets, per triangle
// centroid, the kind of face it was meshed from.
TopoDS_Shape Faceted(const TopoDS_Shape& shape, double diagonal, std::map<Key, Source>* sources) {
  return faceted_test::FacetedSolid(
      shape, 0.002 * diagonal, 20.0 * M_PI / 180.0,
      [&](const TopoDS_Face& face, const gp_Pnt& pa, const gp_Pnt& pb, const gp_Pnt& pc) {
        const GeomAbs_SurfaceType type = BRepAdaptor_Surface(face).GetType();
        const gp_Pnt centroid((pa.XYZ() + pb.XYZ() + pc.XYZ()) / 3.0);
        (*sources)[KeyOf(centroid)] = Source{type != GeomAbs_Plane, type == GeomAbs_Cylinder};
      });
}

const Source* SourceOf(const Model& model, int f, const std::map<Key, Source>& sources) {
  const FaceInfo& fi = model.face(f);
  if (fi.vertices.size() != 3) return nullptr;
  gp_XYZ sum(0, 0, 0);
  for (int v : fi.vertices) {
    const Vec3& p = model.vertex(v);
    sum += gp_XYZ(p.x, p.y, p.z);
  }
  auto it = sources.find(KeyOf(gp_Pnt(sum / 3.0)));
  return it == sources.end() ? nullptr : &it->second;
}

// A 60 x 40 x 20 block with its vertical and bottom edges rounded (r 4), its top edges
// sharp: every blend is convex.
TopoDS_Shape RoundedBlock() {
  TopoDS_Shape box = BRepPrimAPI_MakeBox(gp_Pnt(-30, -20, 0), gp_Pnt(30, 20, 20)).Shape();
  BRepFilletAPI_MakeFillet fillet(box);
  for (TopExp_Explorer ex(box, TopAbs_EDGE); ex.More(); ex.Next()) {
    const TopoDS_Edge e = TopoDS::Edge(ex.Current());
    TopoDS_Vertex v0, v1;
    bool top = true;
    for (TopExp_Explorer v(e, TopAbs_VERTEX); v.More(); v.Next()) {
      top = top && BRep_Tool::Pnt(TopoDS::Vertex(v.Current())).Z() > 19.9;
    }
    if (!top) fillet.Add(4.0, e);
  }
  return fillet.Shape();
}

struct Census {
  int blend_facets = 0, blend_fillets = 0;  // facets of the B-rep's blends / read as fillets
  int plane_facets = 0, plane_fillets = 0;
  int cylinder_fillets = 0;
  int convex = 0, concave = 0;
  std::vector<double> radii;
};

Census Count(const Model& model, const FilletSet& fillets, const std::map<Key, Source>& src) {
  Census c;
  for (int f = 0; f < model.FaceCount(); ++f) {
    const Source* s = SourceOf(model, f, src);
    EXPECT_NE(s, nullptr) << "facet " << f << " not found among the mesh's triangles";
    if (s == nullptr) continue;
    const bool fillet = fillets.IsFillet(f);
    (s->blend ? c.blend_facets : c.plane_facets) += 1;
    (s->blend ? c.blend_fillets : c.plane_fillets) += fillet;
    c.cylinder_fillets += fillet && s->cylinder;
    if (fillet) {
      (fillets.Of(f).convex ? c.convex : c.concave) += 1;
      c.radii.push_back(fillets.Of(f).radius_mm);
    }
  }
  return c;
}

TEST(FacetedBlendsTest, StripsOfARoundedBlockAreConvexFilletsOfAboutTheirRadius) {
  std::map<Key, Source> sources;
  const TopoDS_Shape faceted = Faceted(RoundedBlock(), std::sqrt(60. * 60 + 40 * 40 + 20 * 20),
                                       &sources);
  ASSERT_FALSE(faceted.IsNull());
  auto model = model_test::BuildOrDie(faceted);
  ASSERT_NE(model, nullptr);
  ASSERT_TRUE(DetectFaceted(*model).faceted);
  FilletSet fillets = RecognizeFillets(*model, Params{});
  // The B-rep rules see planes only.
  EXPECT_TRUE(fillets.fillets.empty());
  const FacetedBlendReport report = AddFacetedBlends(*model, Params{}, &fillets);
  EXPECT_GE(report.fillet_chains, 1);
  const Census c = Count(*model, fillets, sources);
  ASSERT_GT(c.blend_facets, 50);
  // Nearly every facet of the rounds (556 here; the ~50 missed are facets of the corner
  // balls, which a mesh of a sphere leaves turning both ways), and no facet of the planes.
  EXPECT_GE(c.blend_fillets, 0.85 * c.blend_facets) << c.blend_fillets << " of " << c.blend_facets;
  EXPECT_EQ(c.plane_fillets, 0);
  EXPECT_EQ(c.concave, 0);
  // Width / turn of a chord strip is the radius to within the chord's shortfall.
  ASSERT_FALSE(c.radii.empty());
  for (double r : c.radii) {
    EXPECT_GT(r, 0.5 * 4.0);
    EXPECT_LE(r, Params{}.fillet_max_radius_mm);
  }
  // Each fillet joins faces outside the chain: the block's planes. The rounds meet each
  // other through the corner balls (one chain), yet a facet of a vertical round joins
  // only the two side walls along it, not the bottom, as the round's B-rep face would.
  int vertical_round_facets = 0;
  for (const Fillet& fl : fillets.fillets) {
    ASSERT_FALSE(fl.joins.empty());
    for (int j : fl.joins) EXPECT_FALSE(fillets.IsFillet(j));
    const FaceInfo& fi = model->face(fl.face);
    if (std::abs(fi.primary.normal.z) > 0.05 || fi.centroid.z < 6 || fi.centroid.z > 18) {
      continue;
    }
    ++vertical_round_facets;
    for (int j : fl.joins) EXPECT_LT(std::abs(model->face(j).primary.normal.z), 0.05) << j;
  }
  EXPECT_GT(vertical_round_facets, 8);
}

// A plate with a round boss (r 4, fillet r 1.5 at its foot, concave) and a bore (r 3):
// the boss's and the bore's prisms are no fillets; the foot's round is concave.
TEST(FacetedBlendsTest, PrismsOfABossAndABoreStayWallsTheFootRoundIsConcave) {
  TopoDS_Shape plate = BRepPrimAPI_MakeBox(gp_Pnt(-30, -20, 0), gp_Pnt(30, 20, 3)).Shape();
  const TopoDS_Shape boss =
      BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(-10, 0, 2), gp_Dir(0, 0, 1)), 4, 10).Shape();
  TopoDS_Shape fused = BRepAlgoAPI_Fuse(plate, boss).Shape();
  BRepFilletAPI_MakeFillet foot(fused);
  for (TopExp_Explorer ex(fused, TopAbs_EDGE); ex.More(); ex.Next()) {
    const TopoDS_Edge e = TopoDS::Edge(ex.Current());
    bool at_foot = true;
    for (TopExp_Explorer v(e, TopAbs_VERTEX); v.More(); v.Next()) {
      const gp_Pnt p = BRep_Tool::Pnt(TopoDS::Vertex(v.Current()));
      at_foot = at_foot && std::abs(p.Z() - 3) < 1e-6 && std::hypot(p.X() + 10, p.Y()) < 4.1;
    }
    if (at_foot) foot.Add(1.5, e);
  }
  const TopoDS_Shape rounded = foot.Shape();
  const TopoDS_Shape bore =
      BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(15, 0, -1), gp_Dir(0, 0, 1)), 3, 10).Shape();
  const TopoDS_Shape part = BRepAlgoAPI_Cut(rounded, bore).Shape();
  std::map<Key, Source> sources;
  const TopoDS_Shape faceted = Faceted(part, std::sqrt(60. * 60 + 40 * 40 + 12 * 12), &sources);
  ASSERT_FALSE(faceted.IsNull());
  auto model = model_test::BuildOrDie(faceted);
  ASSERT_NE(model, nullptr);
  FilletSet fillets = RecognizeFillets(*model, Params{});
  AddFacetedBlends(*model, Params{}, &fillets);
  const Census c = Count(*model, fillets, sources);
  EXPECT_EQ(c.cylinder_fillets, 0);
  EXPECT_EQ(c.plane_fillets, 0);
  EXPECT_EQ(c.convex, 0);
}

// An open box 60 x 40 x 25 mm, walls 2 mm, outer edges rounded (r 4) and the rim's outer
// edge rounded (r 1.2): the rim round a B-rep part has on its parting line.
TopoDS_Shape RimRoundedOpenBox() {
  TopoDS_Shape box = BRepPrimAPI_MakeBox(gp_Pnt(-30, -20, 0), gp_Pnt(30, 20, 25)).Shape();
  BRepFilletAPI_MakeFillet rounds(box);
  for (TopExp_Explorer ex(box, TopAbs_EDGE); ex.More(); ex.Next()) {
    Bnd_Box b;
    BRepBndLib::Add(ex.Current(), b);
    if (b.CornerMin().Z() < 24.9) rounds.Add(4.0, TopoDS::Edge(ex.Current()));
  }
  const TopoDS_Shape rounded = rounds.Shape();
  TopTools_ListOfShape removed;
  for (TopExp_Explorer ex(rounded, TopAbs_FACE); ex.More(); ex.Next()) {
    Bnd_Box b;
    BRepBndLib::Add(ex.Current(), b);
    if (b.CornerMin().Z() > 24.9) removed.Append(ex.Current());
  }
  BRepOffsetAPI_MakeThickSolid thick;
  thick.MakeThickSolidByJoin(rounded, removed, -2.0, 1e-4);
  const TopoDS_Shape shell = thick.Shape();
  // The rim face's outer edges: at the top, on the outer skin (outside the inner one).
  BRepFilletAPI_MakeFillet rim(shell);
  for (TopExp_Explorer ex(shell, TopAbs_EDGE); ex.More(); ex.Next()) {
    Bnd_Box b;
    BRepBndLib::Add(ex.Current(), b);
    const bool top = b.CornerMin().Z() > 24.9;
    const bool outer = b.CornerMin().X() < -29.5 || b.CornerMax().X() > 29.5 ||
                       b.CornerMin().Y() < -19.5 || b.CornerMax().Y() > 19.5;
    if (top && outer) rim.Add(1.2, TopoDS::Edge(ex.Current()));
  }
  return rim.Shape();
}

// 4.2.4 (the rim's fillets are the transition's) on a faceted part: the parting line runs
// through the rim round's strips, yet every facet of the round is TRANSITION, as the
// round's B-rep face is, not its lower strips OUTER_WALL.
TEST(FacetedBlendsTest, FacetsOfTheRimRoundAreAllTransition) {
  const TopoDS_Shape brep = RimRoundedOpenBox();
  ASSERT_FALSE(brep.IsNull());
  // The rim round's faces: curved, all within the round's radius of the top.
  std::map<Key, bool> rim_round;  // triangle centroid -> meshed from the rim round
  const TopoDS_Shape faceted = faceted_test::FacetedSolid(
      brep, 0.002 * std::sqrt(60. * 60 + 40 * 40 + 25 * 25), 20.0 * M_PI / 180.0,
      [&](const TopoDS_Face& face, const gp_Pnt& pa, const gp_Pnt& pb, const gp_Pnt& pc) {
        Bnd_Box b;
        BRepBndLib::Add(face, b);
        const bool round = BRepAdaptor_Surface(face).GetType() != GeomAbs_Plane &&
                           b.CornerMin().Z() > 25 - 1.2 - 0.1;
        rim_round[KeyOf(gp_Pnt((pa.XYZ() + pb.XYZ() + pc.XYZ()) / 3.0))] = round;
      });
  ASSERT_FALSE(faceted.IsNull());
  Part part;
  part.shape = faceted;
  auto r = Recognize(part, Params{}, Progress{});
  ASSERT_TRUE(r.ok()) << r.status();
  auto model = model_test::BuildOrDie(faceted);
  ASSERT_NE(model, nullptr);
  ASSERT_EQ(r->faces.size(), static_cast<size_t>(model->FaceCount()));
  int round_facets = 0, transition = 0;
  for (int f = 0; f < model->FaceCount(); ++f) {
    const FaceInfo& fi = model->face(f);
    if (fi.vertices.size() != 3) continue;
    gp_XYZ sum(0, 0, 0);
    for (int v : fi.vertices) {
      sum += gp_XYZ(model->vertex(v).x, model->vertex(v).y, model->vertex(v).z);
    }
    auto it = rim_round.find(KeyOf(gp_Pnt(sum / 3.0)));
    if (it == rim_round.end() || !it->second) continue;
    ++round_facets;
    transition += r->faces[f].type == FaceType::kTransition;
  }
  ASSERT_GT(round_facets, 100);
  EXPECT_GE(transition, 0.95 * round_facets) << transition << " of " << round_facets;
}

// Recognize reads faceted blends on a faceted part only: on the B-rep it was meshed from
// the fillets are RecognizeFillets' own.
TEST(FacetedBlendsTest, OnlyFacetedPartsGetFacetedBlends) {
  const TopoDS_Shape brep = RoundedBlock();
  auto brep_model = model_test::BuildOrDie(brep);
  ASSERT_NE(brep_model, nullptr);
  Part brep_part;
  brep_part.shape = brep;
  auto brep_recognition = Recognize(brep_part, Params{}, Progress{});
  ASSERT_TRUE(brep_recognition.ok()) << brep_recognition.status();
  EXPECT_EQ(brep_recognition->fillets.size(),
            RecognizeFillets(*brep_model, Params{}).fillets.size());

  std::map<Key, Source> sources;
  Part part;
  part.shape = Faceted(brep, std::sqrt(60. * 60 + 40 * 40 + 20 * 20), &sources);
  auto recognition = Recognize(part, Params{}, Progress{});
  ASSERT_TRUE(recognition.ok()) << recognition.status();
  EXPECT_GT(recognition->fillets.size(), 50u);
}

}  // namespace
}  // namespace shellseg
