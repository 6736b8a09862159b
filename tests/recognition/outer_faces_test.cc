// Stage 4.4 on its own (core/outer_faces.h): outer face types (outer wall, outer
// bottom, flange, outer protrusion) and the outer bottom and wall concavity types,
// against the generator's labels and on a hand-built box shell.
#include "core/outer_faces.h"

#include <algorithm>
#include <string>
#include <vector>

#include <BRepAlgoAPI_Common.hxx>
#include <BRepAlgoAPI_Cut.hxx>
#include <BRepAlgoAPI_Fuse.hxx>
#include <BRepBuilderAPI_MakePolygon.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBndLib.hxx>
#include <BRepFilletAPI_MakeFillet.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRepPrimAPI_MakePrism.hxx>
#include <BRepPrimAPI_MakeSphere.hxx>
#include <Bnd_Box.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <gp_Vec.hxx>

#include "gtest/gtest.h"
#include "tests/gen/dialect.h"
#include "tests/recognition/stage_fixture.h"

namespace shellseg {
namespace {

using stage_test::PartSpec;
using stage_test::StagedPart;

// Every face separated to the outer side gets a type from its label's accepted set (an
// outer type, or TRANSITION where 4.4.3.1 moves the parting line); faces separated to
// the inner side or into a hole get none from this stage. The part's bottom and wall
// types equal the labels. Returns, per face type, how many faces got it.
std::vector<int> ExpectOuterTypesAccepted(const StagedPart& s) {
  const std::vector<int> counts =
      stage_test::ExpectStageTypesAccepted(s, Side::kOuter, s.outer.type, "outer");
  EXPECT_EQ(s.outer.bottom_type, s.labeled.outer_bottom)
      << s.labeled.name << ": outer bottom " << ConcavityTypeName(s.outer.bottom_type)
      << ", labelled " << ConcavityTypeName(s.labeled.outer_bottom);
  EXPECT_EQ(s.outer.wall_type, s.labeled.outer_wall)
      << s.labeled.name << ": outer wall " << ConcavityTypeName(s.outer.wall_type) << ", labelled "
      << ConcavityTypeName(s.labeled.outer_wall);
  return counts;
}

struct OuterCase {
  PartSpec part;
  FaceType feature;      // the outer type this part is for: some face must get it
  ConcavityType bottom;  // expected bottom and wall types (the labels must agree)
  ConcavityType wall;
};
void PrintTo(const OuterCase& c, std::ostream* os) { *os << SpecName(c.part); }

class OuterFacesOnGeneratedPart : public ::testing::TestWithParam<OuterCase> {};

TEST_P(OuterFacesOnGeneratedPart, TypesInAcceptedSetsAndConcavityTypes) {
  const OuterCase& c = GetParam();
  auto staged = stage_test::RunGenerated(c.part.family, c.part.variant, c.part.seed);
  ASSERT_TRUE(staged.ok()) << staged.status();
  const StagedPart& s = **staged;
  ASSERT_EQ(s.labeled.outer_bottom, c.bottom) << s.labeled.name;
  ASSERT_EQ(s.labeled.outer_wall, c.wall) << s.labeled.name;
  const std::vector<int> counts = ExpectOuterTypesAccepted(s);
  EXPECT_GT(counts[static_cast<int>(c.feature)], 0)
      << s.labeled.name << ": no face got " << FaceTypeName(c.feature);
  EXPECT_GT(counts[static_cast<int>(FaceType::kOuterWall)], 0) << s.labeled.name;
  EXPECT_GT(counts[static_cast<int>(FaceType::kOuterBottom)], 0) << s.labeled.name;
}

constexpr ConcavityType kNon = ConcavityType::kNonConcave;
constexpr ConcavityType kConcave = ConcavityType::kConcave;

// A lip all round the rim (FLANGE, Fig. 1c); ribs on the outer walls (OUTER_PROTRUSION,
// a CONCAVE wall, 4.4.3.5); sparse outer features (feet, bosses). outer_ribs 3 of seed
// 21 and 2 of seed 22 have vertical ribs wrapping under the bottom, which cut it into
// pieces each smaller than the girdle rib's underside: Max(GB) must still be the bottom.
INSTANTIATE_TEST_SUITE_P(
    Parts, OuterFacesOnGeneratedPart,
    ::testing::Values(OuterCase{{"flange", 0, 1}, FaceType::kFlange, kNon, kNon},
                      OuterCase{{"outer_ribs", 0, 1}, FaceType::kOuterProtrusion, kNon, kConcave},
                      OuterCase{{"outer_ribs", 3, 21}, FaceType::kOuterProtrusion, kNon, kConcave},
                      OuterCase{{"outer_ribs", 2, 22}, FaceType::kOuterProtrusion, kNon, kConcave},
                      // A domed outer bottom meeting the walls tangentially all round is
                      // the bottom, not a large blend of the walls (4.4.1).
                      OuterCase{{"freeform", 0, 21}, FaceType::kOuterBottom, kNon, kNon},
                      OuterCase{{"outer_sparse", 0, 1}, FaceType::kOuterProtrusion, kNon, kNon},
                      // Two girdles and one vertical rib per wall: the bands between them
                      // run round the part, no concave region (4.4.3.5); 9-2 types it.
                      OuterCase{{"outer_ribs", 1, 1}, FaceType::kOuterProtrusion, kNon, kNon},
                      // Draft 3.5° (above ε) and vertical corner rounds above r_max (no
                      // fillets) under a wide flange: C4 sees no inner face from the rounds'
                      // side rays (they run inside the walls), yet they are walls, read from
                      // the walls along their straight sides (4.4.1), so the flange's
                      // underside does not join the bottom's group.
                      OuterCase{{"flange", 0, 35}, FaceType::kFlange, kNon, kNon},
                      // Rounded vertical corners under the lip: the rounds' ends touch the
                      // lip's underside, so the walls they join are its convex neighbours
                      // as well as the walls it stands on; it is no recess's roof.
                      OuterCase{{"flange", 2, 1}, FaceType::kFlange, kNon, kNon},
                      OuterCase{{"outer_ribs", 1, 35}, FaceType::kOuterProtrusion, kNon, kConcave},
                      // Two vertical ribs side by side on a wall, each region between them
                      // its own candidate inner group (4.4.3.5). 1 of seed 3 and 1 of seed
                      // 22: one girdle, the regions open at the top; only the ribs' sides
                      // see each other (n_cif = 2 each), but the ribs' sides on opposite
                      // walls are pieces of one plane, so the groups count as one. 2 of
                      // seed 21: the ribs wrap under the bottom, one region, closed by an
                      // upper girdle whose underside (a candidate wall) the lower girdle's
                      // top meets first, its own top right behind.
                      OuterCase{{"outer_ribs", 1, 3}, FaceType::kOuterProtrusion, kNon, kConcave},
                      OuterCase{{"outer_ribs", 1, 22}, FaceType::kOuterProtrusion, kNon, kConcave},
                      OuterCase{{"outer_ribs", 2, 21}, FaceType::kOuterProtrusion, kNon, kConcave},
                      // Two girdles with vertical ribs between them: where a rib stands
                      // on the lower girdle, a piece of the girdle's underside sees the
                      // inner side (the rim) up through the rib and the wall's whole
                      // height. That is no wall one thickness behind: the underside is
                      // no shell wall surface, and the girdle is a protrusion (9-2).
                      OuterCase{{"outer_ribs", 0, 17}, FaceType::kOuterProtrusion, kNon, kNon},
                      // A round tube drafted 3.4° (Region II, 4.4.1) with a collar plate
                      // at mid-height. Each point of the tube's outside below the collar
                      // sees the inner side along one of ±X, ±Y (C4 = 1: wall), though
                      // each direction from under half the points; the collar is the
                      // girdle protrusion, the far end ring the bottom (4.4.5).
                      OuterCase{{"sleeves", 2, 20}, FaceType::kOuterProtrusion, kNon, kNon}),
    [](const ::testing::TestParamInfo<OuterCase>& info) { return SpecName(info.param.part); });

// flange variant 1, mounting tabs: lips along part of the rim only. The tabs' edges and
// undersides are FLANGE; the outer wall they stand out of still runs from the rim down
// to the bottom and stays OUTER_WALL, even where it meets a tab's edge and the rim at
// once (4.4.3.4 (4) must not spread the flange along it).
TEST(OuterFacesOnFlangeTabs, TabsAreFlangeAndTheWallBehindStaysOuterWall) {
  auto staged = stage_test::RunGenerated("flange", 1, 7);
  ASSERT_TRUE(staged.ok()) << staged.status();
  const StagedPart& s = **staged;
  ExpectOuterTypesAccepted(s);
  for (const char* origin : {"tab edge", "tab underside"}) {
    const std::vector<int> faces = stage_test::FacesWithOriginPrefix(s.labeled, origin);
    ASSERT_FALSE(faces.empty()) << s.labeled.name << " has no " << origin;
    for (int f : faces) {
      ASSERT_TRUE(s.outer.type[f].has_value()) << s.Describe(f);
      EXPECT_EQ(*s.outer.type[f], FaceType::kFlange) << s.Describe(f);
    }
  }
  int walls = 0;
  for (int f : stage_test::FacesLabelledOnly(s.labeled, FaceType::kOuterWall)) {
    if (s.labeled.faces[f].fillet) continue;
    ++walls;
    ASSERT_TRUE(s.outer.type[f].has_value()) << s.Describe(f);
    EXPECT_EQ(*s.outer.type[f], FaceType::kOuterWall) << s.Describe(f);
  }
  EXPECT_GE(walls, 4) << s.labeled.name;
}

// concave_bottom seed 7 variant 0: a shallow sunken outer bottom crossed by a rib. The
// sunken bottom makes the outer bottom type CONCAVE (Fig. 3, 4.4.2), the rib across it
// is an outer protrusion, and the sunken bottom itself is outer bottom.
TEST(OuterFacesOnConcaveBottom, ShallowSunkenBottomCrossedByARib) {
  auto staged = stage_test::RunGenerated("concave_bottom", 0, 7);
  ASSERT_TRUE(staged.ok()) << staged.status();
  const StagedPart& s = **staged;
  ASSERT_EQ(s.labeled.outer_bottom, ConcavityType::kConcave);
  ExpectOuterTypesAccepted(s);
  EXPECT_EQ(s.outer.bottom_type, ConcavityType::kConcave);
  const std::vector<int> rib = stage_test::FacesWithOriginPrefix(s.labeled, "recess rib");
  ASSERT_FALSE(rib.empty()) << s.labeled.name << ": no rib across the recess";
  for (int f : rib) {
    ASSERT_TRUE(s.outer.type[f].has_value()) << s.Describe(f);
    EXPECT_EQ(*s.outer.type[f], FaceType::kOuterProtrusion) << s.Describe(f);
  }
  int sunken = 0;
  for (int f : stage_test::FacesLabelledOnly(s.labeled, FaceType::kOuterBottom)) {
    if (s.labeled.faces[f].origin.find("sunken") == std::string::npos) continue;
    ++sunken;
    ASSERT_TRUE(s.outer.type[f].has_value()) << s.Describe(f);
    EXPECT_EQ(*s.outer.type[f], FaceType::kOuterBottom) << s.Describe(f);
  }
  EXPECT_GT(sunken, 0) << s.labeled.name;
}

// The hand-built box shell: four outer walls and the outer bottom, exactly; a flat
// bottom and straight walls are NON_CONCAVE; no step.
TEST(OuterFacesOnBoxShell, WallsAndBottom) {
  const stage_test::BoxShellDims dims;
  auto staged = stage_test::RunStages(stage_test::BoxShell(dims));
  ASSERT_TRUE(staged.ok()) << staged.status();
  const StagedPart& s = **staged;
  std::vector<int> counts(kFaceTypeCount, 0);
  for (int f = 0; f < s.FaceCount(); ++f) {
    const std::optional<FaceType> type = stage_test::BoxShellFaceType(*s.model, f, dims);
    ASSERT_TRUE(type.has_value()) << "face " << f;
    if (SideOf(*type) != Side::kOuter) {
      EXPECT_FALSE(s.outer.type[f].has_value()) << "inner face " << f;
      continue;
    }
    ASSERT_TRUE(s.outer.type[f].has_value()) << "face " << f;
    EXPECT_EQ(*s.outer.type[f], *type) << "face " << f;
    ++counts[static_cast<int>(*s.outer.type[f])];
  }
  EXPECT_EQ(counts[static_cast<int>(FaceType::kOuterWall)], 4);
  EXPECT_EQ(counts[static_cast<int>(FaceType::kOuterBottom)], 1);
  EXPECT_EQ(s.outer.bottom_type, ConcavityType::kNonConcave);
  EXPECT_EQ(s.outer.wall_type, ConcavityType::kNonConcave);
  EXPECT_FALSE(s.outer.step_transition);
}

// The box shell with one end thickened into a solid block up to half its height, flush
// with the bottom and the side walls (the corpus' 9 V battery case, whose end block rises
// clear of the rim). Fused, the block's outer faces are pieces of the bottom's and the
// side walls' planes, below the rim, and their rays run through the block's length to
// the opposite piece, as a rib's sides see each other (4.4.5.2 (B)): they are the skin
// all the same, walls and bottom, and nothing is a protrusion.
TEST(OuterFacesOnBoxShell, ThickEndWallFlushWithTheSkinIsNoProtrusion) {
  const stage_test::BoxShellDims dims;
  const double hx = dims.length / 2, hy = dims.width / 2;
  const double block = 5 * dims.thickness;
  const TopoDS_Shape end_block =
      BRepPrimAPI_MakeBox(gp_Pnt(hx - block, -hy, 0), gp_Pnt(hx, hy, dims.height / 2)).Shape();
  auto staged =
      stage_test::RunStages(BRepAlgoAPI_Fuse(stage_test::BoxShell(dims), end_block).Shape());
  ASSERT_TRUE(staged.ok()) << staged.status();
  const StagedPart& s = **staged;
  int bottoms = 0, walls = 0;
  for (int f = 0; f < s.FaceCount(); ++f) {
    const std::optional<FaceType> type = stage_test::BoxShellFaceType(*s.model, f, dims);
    if (s.outer.type[f].has_value()) {
      EXPECT_NE(*s.outer.type[f], FaceType::kOuterProtrusion) << "face " << f;
    }
    if (!type.has_value() || SideOf(*type) != Side::kOuter) continue;
    ASSERT_TRUE(s.outer.type[f].has_value()) << "face " << f;
    EXPECT_EQ(*s.outer.type[f], *type) << "face " << f;
    (*type == FaceType::kOuterBottom ? bottoms : walls) += 1;
  }
  // The block splits the bottom, both side walls and the end wall it backs.
  EXPECT_EQ(bottoms, 2);
  EXPECT_EQ(walls, 7);
}

// The box shell standing on a base plate wider than it (a thick foot all round). The
// plate's edge faces see each other across the whole part through the plate, as a rib's
// sides see each other through the rib: the shell seen edge-on, no witness of a
// protrusion (4.4.5). The plate's underside is the outer bottom; nothing is a protrusion.
TEST(OuterFacesOnBoxShell, BasePlateEdgesAreNoProtrusion) {
  const stage_test::BoxShellDims dims;
  const double hx = dims.length / 2 + 5, hy = dims.width / 2 + 5, t = dims.thickness;
  const TopoDS_Shape plate =
      BRepPrimAPI_MakeBox(gp_Pnt(-hx, -hy, -2 * t), gp_Pnt(hx, hy, 0.5 * t)).Shape();
  auto staged = stage_test::RunStages(BRepAlgoAPI_Fuse(stage_test::BoxShell(dims), plate).Shape());
  ASSERT_TRUE(staged.ok()) << staged.status();
  const StagedPart& s = **staged;
  int edges = 0, bottoms = 0;
  for (int f = 0; f < s.FaceCount(); ++f) {
    if (!s.outer.type[f].has_value()) continue;
    EXPECT_NE(*s.outer.type[f], FaceType::kOuterProtrusion) << "face " << f;
    const FaceInfo& fi = s.model->face(f);
    if (std::abs(fi.primary.normal.z) < 1e-6 && fi.box.max.z < t) ++edges;
    if (fi.primary.normal.z < -0.99) {
      ++bottoms;
      EXPECT_EQ(*s.outer.type[f], FaceType::kOuterBottom) << "face " << f;
    }
  }
  EXPECT_EQ(edges, 4);
  EXPECT_EQ(bottoms, 1);
}

// The box shell with a solid post in one corner and a slot cut into the post from the
// outside, full height (the corpus' Framework 13 case: a notch in the outline). The
// slot's faces see each other across it, read as inner faces, and so meet the outer
// bottom on the parting line over the slot's width only: the bottom stays the outer
// bottom (not a wall by 4.4.1 (1), and then no flange), the walls stay walls.
TEST(OuterFacesOnBoxShell, SlotInTheOutlineLeavesTheBottomABottom) {
  const stage_test::BoxShellDims dims;
  const double hx = dims.length / 2, hy = dims.width / 2;
  // Built as outer box minus (cavity minus post), so that the bottom and the walls stay
  // one face each as a CAD system leaves them.
  const TopoDS_Shape outer = stage_test::BoxShellOuter(dims);
  const TopoDS_Shape cavity = stage_test::BoxShellCavity(dims);
  const TopoDS_Shape post =
      BRepPrimAPI_MakeBox(gp_Pnt(hx - 12, -hy, 0), gp_Pnt(hx, -hy + 12, dims.height + 2)).Shape();
  const TopoDS_Shape slot =
      BRepPrimAPI_MakeBox(gp_Pnt(hx - 8, -hy - 1, -1), gp_Pnt(hx - 4, -hy + 8, dims.height + 1))
          .Shape();
  const TopoDS_Shape part =
      BRepAlgoAPI_Cut(BRepAlgoAPI_Cut(outer, BRepAlgoAPI_Cut(cavity, post).Shape()).Shape(), slot)
          .Shape();
  auto staged = stage_test::RunStages(part);
  ASSERT_TRUE(staged.ok()) << staged.status();
  const StagedPart& s = **staged;
  int bottoms = 0, walls = 0;
  for (int f = 0; f < s.FaceCount(); ++f) {
    const std::optional<FaceType> type = stage_test::BoxShellFaceType(*s.model, f, dims);
    if (!type.has_value() || SideOf(*type) != Side::kOuter) continue;
    ASSERT_TRUE(s.outer.type[f].has_value()) << "face " << f;
    EXPECT_EQ(*s.outer.type[f], *type) << "face " << f;
    (*type == FaceType::kOuterBottom ? bottoms : walls) += 1;
  }
  EXPECT_EQ(bottoms, 1);
  EXPECT_GE(walls, 4);
}

// The box shell with a rectangular pocket sunk into its outer bottom (not through):
// the pocket's floor faces down and lies above the bottom plane, the outer bottom type
// is CONCAVE (Fig. 3b); the pocket's floor is outer bottom.
TEST(OuterFacesOnBoxShell, PocketInTheBottomIsConcave) {
  stage_test::BoxShellDims dims;
  dims.thickness = 4;
  const double depth = 2;  // half the bottom's thickness
  const TopoDS_Shape pocket =
      BRepPrimAPI_MakeBox(gp_Pnt(-25, -15, -1), gp_Pnt(25, 15, depth)).Shape();
  auto staged = stage_test::RunStages(BRepAlgoAPI_Cut(stage_test::BoxShell(dims), pocket).Shape());
  ASSERT_TRUE(staged.ok()) << staged.status();
  const StagedPart& s = **staged;
  EXPECT_EQ(s.outer.bottom_type, ConcavityType::kConcave);
  int floors = 0;
  for (int f = 0; f < s.FaceCount(); ++f) {
    const FaceInfo& fi = s.model->face(f);
    if (fi.primary.normal.z < -0.99 && std::abs(fi.centroid.z - depth) < 1e-6) {
      ++floors;
      ASSERT_TRUE(s.outer.type[f].has_value()) << "pocket floor " << f;
      EXPECT_EQ(*s.outer.type[f], FaceType::kOuterBottom) << "pocket floor " << f;
    }
  }
  EXPECT_EQ(floors, 1);
}

// The corpus' 9 V battery cover: a box shell whose bottom is twice the walls' thickness,
// modelled as a base slab and the walls on it, so every outer wall is two coplanar
// pieces split at the inner bottom's height, and a finger-grip ramp sunk into the
// bottom. The lower pieces, seen edge-on, look along the slab and meet only outer
// faces behind them (the ramp's walls, the opposite strip), as a rib's sides see each
// other (4.4.5.2 (B)); the upper pieces of the same planes meet the inner walls: one
// wall surface each, the shell, and nothing on the part is a protrusion.
TEST(OuterFacesOnBoxShell, WallsSplitAlongAThickBottomAreNoProtrusion) {
  const stage_test::BoxShellDims dims;
  const double hx = dims.length / 2, hy = dims.width / 2, t = dims.thickness;
  const double slab_top = t;  // the inner bottom
  const TopoDS_Shape slab =
      BRepPrimAPI_MakeBox(gp_Pnt(-hx, -hy, -t), gp_Pnt(hx, hy, slab_top)).Shape();
  const TopoDS_Shape upper =
      BRepPrimAPI_MakeBox(gp_Pnt(-hx, -hy, slab_top), gp_Pnt(hx, hy, dims.height)).Shape();
  // Fused without unifying: the side faces stay split at the slab's top, as written.
  const TopoDS_Shape outer = BRepAlgoAPI_Fuse(slab, upper).Shape();
  // The ramp: a wedge along X, its floor rising from the bottom plane to half the slab
  // and a steep end wall.
  const double y0 = 0.2 * hy, y1 = 0.6 * hy;
  BRepBuilderAPI_MakePolygon profile(gp_Pnt(-0.4 * hx, y0, -2 * t), gp_Pnt(-0.4 * hx, y1, -2 * t),
                                     gp_Pnt(-0.4 * hx, y1, 0), /*Close=*/true);
  const TopoDS_Shape ramp =
      BRepPrimAPI_MakePrism(BRepBuilderAPI_MakeFace(profile.Wire()).Face(), gp_Vec(0.8 * hx, 0, 0))
          .Shape();
  const TopoDS_Shape part =
      BRepAlgoAPI_Cut(BRepAlgoAPI_Cut(outer, stage_test::BoxShellCavity(dims)).Shape(), ramp)
          .Shape();
  auto staged = stage_test::RunStages(part);
  ASSERT_TRUE(staged.ok()) << staged.status();
  const StagedPart& s = **staged;
  int lower_pieces = 0, upper_pieces = 0, bottoms = 0;
  for (int f = 0; f < s.FaceCount(); ++f) {
    if (s.outer.type[f].has_value()) {
      EXPECT_NE(*s.outer.type[f], FaceType::kOuterProtrusion) << "face " << f;
    }
    const FaceInfo& fi = s.model->face(f);
    const Vec3& n = fi.primary.normal;
    if (n.z < -0.99 && std::abs(fi.centroid.z + t) < 1e-6) {
      ++bottoms;
      ASSERT_TRUE(s.outer.type[f].has_value()) << "bottom " << f;
      EXPECT_EQ(*s.outer.type[f], FaceType::kOuterBottom) << "bottom " << f;
    }
    if (std::abs(n.z) > 1e-6) continue;
    const double at = std::abs(n.x) > 0.5 ? std::abs(fi.centroid.x) : std::abs(fi.centroid.y);
    const double half = std::abs(n.x) > 0.5 ? hx : hy;
    if (std::abs(at - half) > 1e-6) continue;  // not on the outer skin
    ASSERT_TRUE(s.outer.type[f].has_value()) << "wall piece " << f;
    EXPECT_EQ(*s.outer.type[f], FaceType::kOuterWall) << "wall piece " << f;
    (fi.box.max.z <= slab_top + 1e-6 ? lower_pieces : upper_pieces) += 1;
  }
  EXPECT_EQ(lower_pieces, 4);
  EXPECT_EQ(upper_pieces, 4);
  EXPECT_EQ(bottoms, 1);
}

// Rubber-foot pockets and an engraved ring (a letter "O") sunk into the outer bottom of
// a box shell, shallower than the bottom is thick. Their sides see each other through
// the floor between them, as a rib's sides see each other through the rib (4.4.5.2
// (B)), but what lies between them is the bottom slab: no protrusion. They are walls
// meeting only the bottom, so bottom by 4.4.3.4 Step 6 (1), and so is the ring's island,
// flush with the bottom.
TEST(OuterFacesOnBoxShell, PocketsSunkIntoTheBottomAreNoProtrusion) {
  stage_test::BoxShellDims dims;
  dims.thickness = 3;
  const double hx = dims.length / 2, hy = dims.width / 2, depth = 1.2;
  TopoDS_Shape part = stage_test::BoxShell(dims);
  for (double sx : {-1.0, 1.0}) {
    for (double sy : {-1.0, 1.0}) {
      part = BRepAlgoAPI_Cut(part, stage_test::VerticalCylinder(sx * (hx - 10), sy * (hy - 10), 3,
                                                                -1, 1 + depth))
                 .Shape();
    }
  }
  const TopoDS_Shape ring = BRepAlgoAPI_Cut(stage_test::VerticalCylinder(0, 0, 6, -1, 1 + depth),
                                            stage_test::VerticalCylinder(0, 0, 3.5, -2, 3 + depth))
                                .Shape();
  part = BRepAlgoAPI_Cut(part, ring).Shape();
  auto staged = stage_test::RunStages(part);
  ASSERT_TRUE(staged.ok()) << staged.status();
  const StagedPart& s = **staged;
  EXPECT_EQ(s.outer.bottom_type, ConcavityType::kNonConcave);
  int sunk = 0;
  for (int f = 0; f < s.FaceCount(); ++f) {
    if (s.outer.type[f].has_value()) {
      EXPECT_NE(*s.outer.type[f], FaceType::kOuterProtrusion) << "face " << f;
    }
    const FaceInfo& fi = s.model->face(f);
    if (fi.box.max.z > depth + 1e-6) continue;  // above the pockets: the shell's own faces
    if (fi.surface != SurfaceKind::kCylinder && fi.primary.normal.z > -0.99) continue;
    ++sunk;
    ASSERT_TRUE(s.outer.type[f].has_value()) << "face " << f;
    EXPECT_EQ(*s.outer.type[f], FaceType::kOuterBottom) << "face " << f;
  }
  // The bottom (with the island), 4 pocket floors and sides, the ring's floor, its two
  // sides (each maybe in two halves).
  EXPECT_GE(sunk, 1 + 4 * 2 + 3);
}

// The box shell with two small U-shaped grooves engraved side by side into one side
// wall, half a wall deep (a pocket with a tongue rising from its lower side: a detail
// like the lettering of the corpus' trackball carrying case). Each groove is a candidate
// inner group on the outer side with four sides looking at each other next to its
// facing-up faces, as 4.4.3.5 asks, but it is a detail a few wall thicknesses across,
// no region divided out by substantial protrusions: the wall type is NON_CONCAVE. In
// 9-2 the grooves' sides see each other through the wall between them, with the skin
// in between: no protrusion, and the growth across convex edges (C) never spreads over
// the walls.
TEST(OuterFacesOnBoxShell, SmallGroovesEngravedInAWallAreNoConcaveWall) {
  const stage_test::BoxShellDims dims;
  const double t = dims.thickness, hy = dims.width / 2, z0 = 0.5 * dims.height - t;
  TopoDS_Shape part = stage_test::BoxShell(dims);
  for (double x : {-10.0, 0.0}) {
    const TopoDS_Shape pocket =
        BRepPrimAPI_MakeBox(gp_Pnt(x, -hy - 1, z0), gp_Pnt(x + 4 * t, -hy + 0.5 * t, z0 + 2 * t))
            .Shape();
    const TopoDS_Shape tongue =
        BRepPrimAPI_MakeBox(gp_Pnt(x + 1.5 * t, -hy - 2, z0 - 1),
                            gp_Pnt(x + 2.5 * t, -hy + t, z0 + 1.5 * t))
            .Shape();
    part = BRepAlgoAPI_Cut(part, BRepAlgoAPI_Cut(pocket, tongue).Shape()).Shape();
  }
  auto staged = stage_test::RunStages(part);
  ASSERT_TRUE(staged.ok()) << staged.status();
  const StagedPart& s = **staged;
  EXPECT_EQ(s.outer.wall_type, ConcavityType::kNonConcave);
  EXPECT_FALSE(s.sep.outer_candidate_inner_groups.empty())
      << "the pockets should be candidate inner groups left outside (4.4.3.5)";
  int walls = 0;
  for (int f = 0; f < s.FaceCount(); ++f) {
    if (s.outer.type[f].has_value()) {
      EXPECT_NE(*s.outer.type[f], FaceType::kOuterProtrusion) << "face " << f;
    }
    const std::optional<FaceType> type = stage_test::BoxShellFaceType(*s.model, f, dims);
    if (!type.has_value() || SideOf(*type) != Side::kOuter) continue;
    ASSERT_TRUE(s.outer.type[f].has_value()) << "face " << f;
    EXPECT_EQ(*s.outer.type[f], *type) << "face " << f;
    walls += *type == FaceType::kOuterWall ? 1 : 0;
  }
  EXPECT_EQ(walls, 4);
}

// The box shell with two low pads raised on one side wall, less than half a wall high
// (the letters of a raised logo, the short wall pads of the outer_sparse family). The
// pads' tops have the inner side within 1.5 wall thicknesses behind them, as the skin
// has, but their sides cut them off from the skin running on from the parting line:
// they are protrusions (4.4.5.2 (B), (C)), and the walls stay outer wall.
TEST(OuterFacesOnBoxShell, LowPadsRaisedOnAWallAreProtrusions) {
  const stage_test::BoxShellDims dims;
  const double t = dims.thickness, hy = dims.width / 2, z0 = 0.5 * dims.height - t;
  TopoDS_Shape part = stage_test::BoxShell(dims);
  for (double x : {-15.0, 5.0}) {
    const TopoDS_Shape pad = BRepPrimAPI_MakeBox(gp_Pnt(x, -hy - 0.45 * t, z0),
                                                 gp_Pnt(x + 3 * t, -hy + 0.5 * t, z0 + 4 * t))
                                 .Shape();
    part = BRepAlgoAPI_Fuse(part, pad).Shape();
  }
  auto staged = stage_test::RunStages(part);
  ASSERT_TRUE(staged.ok()) << staged.status();
  const StagedPart& s = **staged;
  EXPECT_EQ(s.outer.wall_type, ConcavityType::kNonConcave);
  int walls = 0, pad_faces = 0;
  for (int f = 0; f < s.FaceCount(); ++f) {
    const std::optional<FaceType> type = stage_test::BoxShellFaceType(*s.model, f, dims);
    if (!s.outer.type[f].has_value()) continue;
    if (!type.has_value()) {
      // A pad's face: its top or one of its four sides.
      EXPECT_EQ(*s.outer.type[f], FaceType::kOuterProtrusion) << "pad face " << f;
      ++pad_faces;
      continue;
    }
    if (SideOf(*type) != Side::kOuter) continue;
    EXPECT_EQ(*s.outer.type[f], *type) << "face " << f;
    walls += *type == FaceType::kOuterWall ? 1 : 0;
  }
  EXPECT_EQ(walls, 4);
  EXPECT_EQ(pad_faces, 2 * 5);
}

// The box shell with a rail groove sunk along the outside of one side wall, just under
// the rim (the corpus' Framework expansion card shell: the card slides into its bay on
// such rails). The groove runs as deep as most of the wall, so the rim's -Z lines (4.4.3.3
// (A)) meet its roof a wall thickness down, as they meet a lip's underside. But a flange
// lies between the outer wall and the transition (section 3): a lip stands out of the
// wall, while the groove is cut into it, the wall running on above and below it. Its
// faces are the wall's: no face of the part is FLANGE, and the roof is OUTER_WALL.
TEST(OuterFacesOnBoxShell, RailGrooveSunkInAWallUnderTheRimIsNoFlange) {
  const stage_test::BoxShellDims dims;
  const double t = dims.thickness, hx = dims.length / 2, hy = dims.width / 2;
  const double roof = dims.height - 1.25 * t, floor = roof - 0.4 * t;
  const TopoDS_Shape groove = BRepPrimAPI_MakeBox(gp_Pnt(-0.4 * hx, -hy - 1, floor),
                                                  gp_Pnt(0.4 * hx, -hy + 0.75 * t, roof))
                                  .Shape();
  auto staged =
      stage_test::RunStages(BRepAlgoAPI_Cut(stage_test::BoxShell(dims), groove).Shape());
  ASSERT_TRUE(staged.ok()) << staged.status();
  const StagedPart& s = **staged;
  int roofs = 0, walls = 0;
  for (int f = 0; f < s.FaceCount(); ++f) {
    if (s.outer.type[f].has_value()) {
      EXPECT_NE(*s.outer.type[f], FaceType::kFlange) << "face " << f;
    }
    const FaceInfo& fi = s.model->face(f);
    if (fi.primary.normal.z < -0.99 && std::abs(fi.centroid.z - roof) < 1e-6) {
      ++roofs;
      ASSERT_TRUE(s.outer.type[f].has_value()) << "groove roof " << f;
      EXPECT_EQ(*s.outer.type[f], FaceType::kOuterWall) << "groove roof " << f;
    }
    const std::optional<FaceType> type = stage_test::BoxShellFaceType(*s.model, f, dims);
    if (!type.has_value() || SideOf(*type) != Side::kOuter) continue;
    ASSERT_TRUE(s.outer.type[f].has_value()) << "face " << f;
    EXPECT_EQ(*s.outer.type[f], *type) << "face " << f;
    walls += *type == FaceType::kOuterWall ? 1 : 0;
  }
  EXPECT_EQ(roofs, 1);
  EXPECT_EQ(walls, 4);
}

// The box shell with a mounting tab along the whole rim of one long wall, its ends
// flush with the two end walls and merged into them, as a CAD system writes it (the
// corpus' gp-bench display box). The tab's underside meets those end walls across a
// convex edge, as a groove's roof meets the wall it is cut into, and they run on down
// to the bottom; but under the tab is open space, no groove floor: it is a lip, FLANGE
// (Fig. 1c), and the end walls stay OUTER_WALL.
TEST(OuterFacesOnBoxShell, TabFlushWithTheEndWallsIsFlange) {
  const stage_test::BoxShellDims dims;
  const double t = dims.thickness, hx = dims.length / 2, hy = dims.width / 2;
  const double underside = dims.height - 1.5 * t;
  const TopoDS_Shape tab =
      BRepPrimAPI_MakeBox(gp_Pnt(-hx, -hy - 5 * t, underside), gp_Pnt(hx, -hy, dims.height))
          .Shape();
  auto staged = stage_test::RunStages(
      stage_test::Unified(BRepAlgoAPI_Fuse(stage_test::BoxShell(dims), tab).Shape()));
  ASSERT_TRUE(staged.ok()) << staged.status();
  const StagedPart& s = **staged;
  int undersides = 0, end_walls = 0;
  for (int f = 0; f < s.FaceCount(); ++f) {
    const FaceInfo& fi = s.model->face(f);
    const Vec3& n = fi.primary.normal;
    if (n.z < -0.99 && std::abs(fi.centroid.z - underside) < 1e-6) {
      ++undersides;
      ASSERT_TRUE(s.outer.type[f].has_value()) << "tab underside " << f;
      EXPECT_EQ(*s.outer.type[f], FaceType::kFlange) << "tab underside " << f;
    }
    if (std::abs(n.x) > 0.99 && std::abs(std::abs(fi.centroid.x) - hx) < 1e-6) {
      ++end_walls;
      ASSERT_TRUE(s.outer.type[f].has_value()) << "end wall " << f;
      EXPECT_EQ(*s.outer.type[f], FaceType::kOuterWall) << "end wall " << f;
      EXPECT_LT(fi.centroid.y, 0) << "end wall " << f << " should reach along the tab";
    }
  }
  EXPECT_EQ(undersides, 1);
  EXPECT_EQ(end_walls, 2);
}

// contoured_rim variant 1 of seed 7: a rim stepped in height, its risers crossing the
// wall rounded onto the outer side walls. The blends are the transition's (4.2: a face
// and its neighbouring fillets), never outer wall, also when the exporter writes them as
// B-splines (the nurbs dialect): there their samples lean below the draft angle in
// another share than on the analytic blend (4.1.1 Region II), which must not decide it.
TEST(OuterFacesOnContouredRim, RiserBlendsOntoTheOuterWallStayTransitionInEveryDialect) {
  for (gen::Dialect dialect : {gen::Dialect::kNative, gen::Dialect::kNurbs}) {
    auto part = gen::GenerateInDialect("contoured_rim", 1, 7, dialect);
    ASSERT_TRUE(part.ok()) << part.status();
    auto staged = stage_test::RunStages(part->part.shape);
    ASSERT_TRUE(staged.ok()) << staged.status();
    const StagedPart& s = **staged;
    ASSERT_EQ(s.FaceCount(), static_cast<int>(part->faces.size())) << part->name;
    const std::vector<int> blends =
        stage_test::FacesWithOriginPrefix(*part, "fillet between rim step riser and outer");
    EXPECT_GE(blends.size(), 2u) << part->name;
    for (int f : blends) {
      const std::string what = absl::StrCat(part->name, " ", std::string(gen::DialectName(dialect)),
                                            " face ", f, " ", part->faces[f].origin);
      EXPECT_EQ(s.sep.side[f], Side::kInner) << what;
      EXPECT_TRUE(s.transition.is_transition[f]) << what;
      EXPECT_FALSE(s.outer.type[f].has_value()) << what;
    }
  }
}

// A cup on a round bottom (a cylinder wall on a hemisphere, the CAx-IF s1 main body
// front) with its faces cut along vertical planes, as exporters write it: CATIA V5 cuts
// the dome in four, the "tu" export in two. 4.4.3.1's θ_f and C4 of one piece depend on
// where the cuts run: each quarter's inward ±X/±Y lines meet the inner side and its
// centroid leans 45° off down, so the quarters read OUTER_WALL where the halves read
// OUTER_BOTTOM. The dome is one bottom however it is cut.
TEST(OuterFacesOnRoundBottomedCup, DomeIsTheBottomHoweverTheExporterCutsIt) {
  constexpr double kR = 40.0, kT = 1.5, kH = 40.0;
  auto solid_cup = [&](double r, double top) {
    return BRepAlgoAPI_Fuse(
               BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1)), r, top).Shape(),
               BRepAlgoAPI_Common(BRepPrimAPI_MakeSphere(r).Shape(),
                                  BRepPrimAPI_MakeBox(gp_Pnt(-100, -100, -100), 200, 200, 100)
                                      .Shape())
                   .Shape())
        .Shape();
  };
  const TopoDS_Shape cup = BRepAlgoAPI_Cut(solid_cup(kR, kH), solid_cup(kR - kT, kH + 1)).Shape();
  for (int pieces : {2, 4}) {
    SCOPED_TRACE(absl::StrCat(pieces, " pieces"));
    // Cut along x = 0 (and y = 0 for four), then fused again: the faces stay cut.
    std::vector<TopoDS_Shape> parts;
    for (int q = 0; q < pieces; ++q) {
      const double x0 = q % 2 == 0 ? -100 : 0;
      const double y0 = pieces == 2 ? -100 : (q / 2 == 0 ? -100 : 0);
      const double dy = pieces == 2 ? 200 : 100;
      parts.push_back(
          BRepAlgoAPI_Common(cup, BRepPrimAPI_MakeBox(gp_Pnt(x0, y0, -100), 100, dy, 200).Shape())
              .Shape());
    }
    TopoDS_Shape cut_cup = parts[0];
    for (size_t i = 1; i < parts.size(); ++i) cut_cup = BRepAlgoAPI_Fuse(cut_cup, parts[i]).Shape();
    Params params;
    params.auto_opening_direction = false;  // opening +Z
    auto staged = stage_test::RunStages(cut_cup, params);
    ASSERT_TRUE(staged.ok()) << staged.status();
    const StagedPart& s = **staged;
    const std::vector<FaceType> types = s.CombinedTypes();
    int dome = 0;
    for (int f = 0; f < s.FaceCount(); ++f) {
      const FaceInfo& fi = s.model->face(f);
      // The outer dome's pieces: on the sphere of radius kR, below the equator.
      if (fi.surface != SurfaceKind::kSphere || std::abs(fi.primary.point.Norm() - kR) > 0.05) {
        continue;
      }
      ++dome;
      EXPECT_EQ(types[f], FaceType::kOuterBottom)
          << "dome piece " << f << " theta " << fi.primary.theta_deg << ": "
          << FaceTypeName(types[f]);
    }
    EXPECT_GE(dome, pieces);
  }
}

// A box shell on a large shallow dome (the contoured_rim bottom of seed 27 variant 3: one
// sphere face, r = 395 mm under a 176 x 154 mm box). Per sample (4.4.1 Region II), the
// dome's flanks face down beyond 170°, but their ±X/±Y lines lie within 10° of the face:
// those dipping towards the dome's lowest point run inside the bottom slab and meet the
// inner bottom 15-35 mm on, while those leaning away pass under the walls' foot and
// escape (C5 < 5), so C4 = 2 read wall on most of the face. The whole bottom is one
// face: it is OUTER_BOTTOM, the side walls OUTER_WALL.
TEST(OuterFacesOnBoxShell, OneShallowDomeUnderTheBoxIsTheBottom) {
  constexpr double kR = 395.0, kT = 1.4, kHx = 88.0, kHy = 77.0, kH = 68.0;
  auto solid = [&](double inset, double top) {
    return BRepAlgoAPI_Common(
               BRepPrimAPI_MakeBox(gp_Pnt(-kHx + inset, -kHy + inset, -1),
                                   gp_Pnt(kHx - inset, kHy - inset, top))
                   .Shape(),
               BRepPrimAPI_MakeSphere(gp_Pnt(0, 0, kR + inset), kR).Shape())
        .Shape();
  };
  const TopoDS_Shape part = BRepAlgoAPI_Cut(solid(0, kH), solid(kT, kH + 1)).Shape();
  Params params;
  params.auto_opening_direction = false;  // opening +Z
  auto staged = stage_test::RunStages(part, params);
  ASSERT_TRUE(staged.ok()) << staged.status();
  const StagedPart& s = **staged;
  int domes = 0, walls = 0;
  for (int f = 0; f < s.FaceCount(); ++f) {
    const FaceInfo& fi = s.model->face(f);
    if (s.sep.side[f] != Side::kOuter) continue;
    ASSERT_TRUE(s.outer.type[f].has_value()) << "face " << f;
    if (fi.surface == SurfaceKind::kSphere) {
      ++domes;
      EXPECT_EQ(*s.outer.type[f], FaceType::kOuterBottom)
          << "dome " << f << " theta " << fi.primary.theta_deg << ": "
          << FaceTypeName(*s.outer.type[f]);
    } else if (std::abs(fi.primary.normal.z) < 0.01) {
      ++walls;
      EXPECT_EQ(*s.outer.type[f], FaceType::kOuterWall) << "wall " << f;
    }
  }
  EXPECT_EQ(domes, 1);
  EXPECT_EQ(walls, 4);
}

// The box shell under a lip all round its rim (a flange, Fig. 1c), sharp-cornered, the
// lip's root rounded onto the outer walls (concave edge blends, r 1) and the walls'
// vertical corners rounded below the lip (convex, r 3): at each corner under the lip a
// vertex blend joins the two root blends and the corner round (the corpus' trackball
// carrying case, at its tabs' root corners). The root blends lie between the wall and the
// lip's underside, under the transition, as the underside does (4.4.3.3 (A)), and the
// corner patch continues them round the corner: all are the flange's, FLANGE, however
// few of the rim's -Z lines reach them; the corner rounds and the walls stay OUTER_WALL.
TEST(OuterFacesOnBoxShell, RootBlendsAndTheirCornerPatchesUnderALipAreFlange) {
  const stage_test::BoxShellDims dims;
  constexpr double kRootR = 1.0, kCornerR = 3.0;
  const double t = dims.thickness, hx = dims.length / 2, hy = dims.width / 2;
  const double w = 4 * t, lip_bottom = dims.height - 1.5 * t, tol = 1e-3;
  const TopoDS_Shape lip = BRepPrimAPI_MakeBox(gp_Pnt(-hx - w, -hy - w, lip_bottom),
                                               gp_Pnt(hx + w, hy + w, dims.height))
                               .Shape();
  const TopoDS_Shape body =
      stage_test::Unified(BRepAlgoAPI_Fuse(stage_test::BoxShellOuter(dims), lip).Shape());
  BRepFilletAPI_MakeFillet round(body);
  for (TopExp_Explorer ex(body, TopAbs_EDGE); ex.More(); ex.Next()) {
    Bnd_Box b;
    BRepBndLib::Add(ex.Current(), b);
    double x0, y0, z0, x1, y1, z1;
    b.Get(x0, y0, z0, x1, y1, z1);
    const bool corner = x1 - x0 < tol && y1 - y0 < tol && std::abs(std::abs(x0) - hx) < tol &&
                        z1 < lip_bottom + tol;
    const bool root = z1 - z0 < tol && std::abs(z0 - lip_bottom) < tol &&
                      std::max(std::abs(x0), std::abs(x1)) < hx + tol &&
                      std::max(std::abs(y0), std::abs(y1)) < hy + tol;
    if (corner) round.Add(kCornerR, TopoDS::Edge(ex.Current()));
    if (root) round.Add(kRootR, TopoDS::Edge(ex.Current()));
  }
  round.Build();
  ASSERT_TRUE(round.IsDone());
  auto staged = stage_test::RunStages(
      BRepAlgoAPI_Cut(round.Shape(), stage_test::BoxShellCavity(dims)).Shape());
  ASSERT_TRUE(staged.ok()) << staged.status();
  const StagedPart& s = **staged;
  auto is_underside = [&](int f) {
    const FaceInfo& fi = s.model->face(f);
    return fi.primary.normal.z < -0.99 && std::abs(fi.centroid.z - lip_bottom) < tol;
  };
  int patches = 0, roots = 0, corners = 0;
  for (int f = 0; f < s.FaceCount(); ++f) {
    if (!s.fillets.IsFillet(f) || s.sep.side[f] != Side::kOuter) continue;
    ASSERT_TRUE(s.outer.type[f].has_value()) << "blend " << f;
    const Fillet& fl = s.fillets.Of(f);
    const bool under_lip = std::any_of(fl.joins.begin(), fl.joins.end(), is_underside);
    const std::string what = absl::StrCat(fl.vertex_blend ? "corner patch " : "blend ", f, ": ",
                                          std::string(FaceTypeName(*s.outer.type[f])));
    if (fl.vertex_blend) {
      ++patches;
      EXPECT_EQ(*s.outer.type[f], FaceType::kFlange) << what;
    } else if (under_lip) {
      ++roots;
      EXPECT_EQ(*s.outer.type[f], FaceType::kFlange) << what;
    } else {
      ++corners;
      EXPECT_EQ(*s.outer.type[f], FaceType::kOuterWall) << what;
    }
  }
  EXPECT_EQ(patches, 4);
  EXPECT_EQ(roots, 4);
  EXPECT_EQ(corners, 4);
  for (int f = 0; f < s.FaceCount(); ++f) {
    const std::optional<FaceType> type = stage_test::BoxShellFaceType(*s.model, f, dims);
    if (type == FaceType::kOuterWall || type == FaceType::kOuterBottom) {
      ASSERT_TRUE(s.outer.type[f].has_value()) << "face " << f;
      EXPECT_EQ(*s.outer.type[f], *type) << "face " << f;
    }
    if (is_underside(f)) {
      EXPECT_EQ(s.outer.type[f], FaceType::kFlange) << "underside " << f;
    }
  }
}

}  // namespace
}  // namespace shellseg
