// Stage 4.3 on its own (core/inner_faces.h): the type of every inner face (wall, step
// wall, bottom, protrusion, transition), against the generator's labels and on
// hand-built box shells.
#include "core/inner_faces.h"

#include <cmath>
#include <string>
#include <vector>

#include <BRepAlgoAPI_Cut.hxx>
#include <BRepAlgoAPI_Fuse.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakePolygon.hxx>
#include <BRepPrimAPI_MakeCone.hxx>
#include <BRepPrimAPI_MakePrism.hxx>
#include <BRepPrimAPI_MakeSphere.hxx>
#include <BRepAlgoAPI_Common.hxx>
#include <BRep_Builder.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Shell.hxx>
#include <TopoDS_Solid.hxx>

#include "gtest/gtest.h"
#include "tests/recognition/stage_fixture.h"

namespace shellseg {
namespace {

using stage_test::PartSpec;
using stage_test::StagedPart;

// Every face separated to the inner side gets an inner type from its label's accepted
// set; faces on the other sides get none from this stage. Returns, per face type, how
// many faces got it.
std::vector<int> ExpectInnerTypesAccepted(const StagedPart& s) {
  const std::vector<int> counts =
      stage_test::ExpectStageTypesAccepted(s, Side::kInner, s.inner.type, "inner");
  for (int f = 0; f < s.FaceCount(); ++f) {
    if (s.sep.side[f] == Side::kInner && s.inner.type[f].has_value()) {
      EXPECT_EQ(SideOf(*s.inner.type[f]), Side::kInner) << s.Describe(f);
    }
  }
  return counts;
}

struct InnerCase {
  PartSpec part;
  FaceType feature;  // the inner type this part is for: at least one face must get it
};
void PrintTo(const InnerCase& c, std::ostream* os) { *os << SpecName(c.part); }

class InnerFacesOnGeneratedPart : public ::testing::TestWithParam<InnerCase> {};

TEST_P(InnerFacesOnGeneratedPart, TypesInAcceptedSets) {
  const PartSpec& spec = GetParam().part;
  auto staged = stage_test::RunGenerated(spec.family, spec.variant, spec.seed);
  ASSERT_TRUE(staged.ok()) << staged.status();
  const StagedPart& s = **staged;
  const std::vector<int> counts = ExpectInnerTypesAccepted(s);
  EXPECT_GT(counts[static_cast<int>(GetParam().feature)], 0)
      << s.labeled.name << ": no face got " << FaceTypeName(GetParam().feature);
  // Every shell has walls and a bottom.
  EXPECT_GT(counts[static_cast<int>(FaceType::kInnerWall)], 0) << s.labeled.name;
  EXPECT_GT(counts[static_cast<int>(FaceType::kInnerBottom)], 0) << s.labeled.name;
}

// Ribs and bosses on the floor (4.3.4; their root fillets: protrusion > bottom > wall,
// 4.3), a multi-layer inner wall (4.3.3), and B-spline walls over a domed bottom.
// Screw bosses merged into the inner corners (wall_features): 0/s7, the bore behind the
// boss top has the skin right behind it yet is no wall layer (4.3.3); 0/s1, the boss
// cylinder with root fillets to both walls is no blend of the walls (fillets); 3/s7,
// the boss tops a few millimetres below the rim are no rim step (4.2) and a convex
// cylinder is no wall-to-bottom blend (4.3.2 (2')).
INSTANTIATE_TEST_SUITE_P(
    Parts, InnerFacesOnGeneratedPart,
    ::testing::Values(InnerCase{{"ribs_bosses", 0, 1}, FaceType::kInnerProtrusion},
                      InnerCase{{"ribs_bosses", 3, 7}, FaceType::kInnerProtrusion},
                      InnerCase{{"wall_features", 0, 7}, FaceType::kInnerProtrusion},
                      InnerCase{{"wall_features", 0, 1}, FaceType::kInnerProtrusion},
                      InnerCase{{"wall_features", 3, 7}, FaceType::kInnerProtrusion},
                      // A boss near the corner whose blind hole's bore hangs from the rim
                      // with the skin behind most of it: no wall kept for hanging from
                      // the rim (4.3.1 (3b)), it joins its boss.
                      InnerCase{{"wall_features", 2, 1}, FaceType::kInnerProtrusion},
                      // A small rib cell with vents through its floor is floor, not a
                      // blind hole (holes: its floor lies in the plane of the next cell's).
                      InnerCase{{"large", 2, 21}, FaceType::kInnerBottom},
                      InnerCase{{"step_wall", 2, 1}, FaceType::kInnerStepWall},
                      InnerCase{{"freeform", 1, 7}, FaceType::kInnerBottom},
                      // The floor round a ball hole and round U-slot buttons (its edges
                      // onto the openings' linings are an opening's edge, 4.3.2 (1)).
                      InnerCase{{"large_openings", 0, 21}, FaceType::kInnerBottom},
                      InnerCase{{"large_openings", 2, 7}, FaceType::kInnerBottom},
                      // Low ribs riding over the wall-to-floor blend, their tops' edges
                      // rounded: the tops are protrusion, not bottoms grown from the ribs'
                      // root fillets (4.3.2 (2) (b) is for tiny faces), and the blend
                      // stays bottom (its joins are the wall and the floor only).
                      InnerCase{{"ribs_bosses", 0, 32}, FaceType::kInnerProtrusion},
                      // Chamfers where other parts have rounds (core/fillets.h chamfer
                      // blends): 0/s7, two ribs cut the floor's chamfer strip (bottom,
                      // 4.3.2 (2)) and the ribs' top chamfers run into the walls (no
                      // bottom fillets between wall and rib, 4.3.2 (3): the rib's top is
                      // its group's). Root chamfers: RibRootChamfersUpTheWallsAreTheRibs.
                      InnerCase{{"chamfered", 0, 7}, FaceType::kInnerProtrusion},
                      InnerCase{{"large", 1, 33}, FaceType::kInnerProtrusion},
                      // A rim sloping along the long wall: the wall's top edge runs across
                      // most of its height, yet the wall hangs from it (4.3.1 (1)).
                      InnerCase{{"contoured_rim", 0, 8}, FaceType::kInnerWall},
                      // Corner bosses rising to the rim, merged into both walls: solid
                      // cores, protrusions, not walls (4.3.1 (3b), 4.3.4 (2)).
                      InnerCase{{"wall_features", 2, 4}, FaceType::kInnerProtrusion},
                      // A free-standing chimney round a large window cut through the
                      // floor: its outside has the window's lining behind it, which is
                      // no shell outside (4.3.1 (3a)); a protrusion.
                      InnerCase{{"compartments", 1, 8}, FaceType::kInnerProtrusion},
                      // A screw cap's helical thread on the inner skirt: its crest stands
                      // off the skirt, above the thread's underside, no wall layer
                      // (4.3.3 (c)); the thread is a protrusion.
                      InnerCase{{"revolved", 0, 7}, FaceType::kInnerProtrusion},
                      // A stepped wall whose two lower layers outweigh the walls and the
                      // floor: separation's thickness reads a layer's (wall plus inset),
                      // the walls' own d_1 (4.3.1 (3)) is the shell's; the lowest ledge
                      // is no floor (4.3.2), it and its layer are step walls.
                      InnerCase{{"step_wall", 2, 15}, FaceType::kInnerStepWall},
                      InnerCase{{"step_wall", 1, 22}, FaceType::kInnerStepWall},
                      // Half-round locating bosses merged into the walls, up to the rim:
                      // protrusions (4.3.1 (3b)), on a base and on a lid.
                      InnerCase{{"clips", 0, 15}, FaceType::kInnerProtrusion},
                      InnerCase{{"clips", 1, 16}, FaceType::kInnerProtrusion},
                      // Slivers of the freeform wall-to-floor blend that a crossing rib cuts
                      // off run along the floor only: still blends of the floor and the
                      // wall (fillets, section 3), bottom by the priority rule, no
                      // protrusion groups of their own (4.3.4 (1)).
                      InnerCase{{"freeform", 2, 18}, FaceType::kInnerBottom},
                      // A boss swallowing the corner up to the rim: its blind hole's bore
                      // is all that faces the corner's skin, yet no wall (4.3.1 (3)), it
                      // joins the boss (4.3.4 (1)).
                      InnerCase{{"wall_features", 2, 18}, FaceType::kInnerProtrusion},
                      // Where two rib tops cross, the square between them meets only the
                      // tops' other pieces: the tops drop to the ribs' sides all round, no
                      // floor (4.3.2 (1)), the crossing square is the ribs' protrusion.
                      InnerCase{{"ribs_bosses", 3, 21}, FaceType::kInnerProtrusion},
                      // A honeycomb grid whose ribs run beside the walls within the
                      // wall-to-floor blend's width: the blend's pieces between rib and
                      // wall meet only the wall tangentially, still the blend (section 3),
                      // bottom by the priority rule (4.3); corner patches a rib cuts too.
                      InnerCase{{"grids", 0, 7}, FaceType::kInnerBottom},
                      // Ledge 2's drop to layer 3 is rounded by a small fillet: the ledge
                      // still drops along its whole inner boundary (4.3.2 (1), Fig. 1b).
                      InnerCase{{"step_wall", 2, 26}, FaceType::kInnerStepWall},
                      // Honeycomb rib stubs running into the wall across its floor blend:
                      // their sides touch the wall across the blend, reference faces of
                      // 4.3.3 themselves, yet rib sides, so the stubs' tops are rib tops,
                      // no ledges (4.3.3 (2)).
                      InnerCase{{"grids", 0, 32}, FaceType::kInnerProtrusion},
                      // Diagonal ribs crossing just in front of the wall: the floor blend
                      // between them meets the floor along a short side only, at the far
                      // end of its turn from the wall, still the floor's (fillets, section
                      // 3; 4.3); a rib buried in a corner is the grid's, no step wall
                      // (4.3.3).
                      InnerCase{{"grids", 1, 31}, FaceType::kInnerBottom},
                      // The same between a honeycomb grid's ribs running into the wall.
                      InnerCase{{"grids", 0, 31}, FaceType::kInnerBottom},
                      // The smallest cell of a rib grid with root fillets, a boss and a
                      // through hole in it, is under l_max: no pocket (holes.cc, rib cells)
                      // but floor, though its neighbours' floors lie four faces away across
                      // the ribs' fillets (4.3.2 (1); fillets are crossed, section 3).
                      InnerCase{{"large", 0, 38}, FaceType::kInnerBottom}),
    [](const ::testing::TestParamInfo<InnerCase>& info) { return SpecName(info.param.part); });

// rim_details variant 1: one notch cut down to the floor. The floor then runs out
// through the wall to the outer skin, but it is still the inner bottom (4.3.2), and the
// notch's sides stay transition faces.
TEST(InnerFacesOnNotchedRim, FloorThroughTheNotchStaysInnerBottom) {
  auto staged = stage_test::RunGenerated("rim_details", 1, 7);
  ASSERT_TRUE(staged.ok()) << staged.status();
  const StagedPart& s = **staged;
  ExpectInnerTypesAccepted(s);
  const std::vector<int> floor =
      stage_test::FacesWithOriginPrefix(s.labeled, "inner bottom (through the notch)");
  ASSERT_FALSE(floor.empty()) << s.labeled.name << ": no notch down to the floor";
  for (int f : floor) {
    ASSERT_TRUE(s.inner.type[f].has_value()) << s.Describe(f);
    EXPECT_EQ(*s.inner.type[f], FaceType::kInnerBottom) << s.Describe(f);
  }
  const std::vector<int> sides = stage_test::FacesWithOriginPrefix(s.labeled, "notch side");
  ASSERT_FALSE(sides.empty());
  for (int f : sides) {
    ASSERT_TRUE(s.inner.type[f].has_value()) << s.Describe(f);
    EXPECT_EQ(*s.inner.type[f], FaceType::kTransition) << s.Describe(f);
  }
}

// The hand-built box shell: four inner walls, the inner bottom and the rim, exactly.
TEST(InnerFacesOnBoxShell, WallsBottomAndRim) {
  const stage_test::BoxShellDims dims;
  auto staged = stage_test::RunStages(stage_test::BoxShell(dims));
  ASSERT_TRUE(staged.ok()) << staged.status();
  const StagedPart& s = **staged;
  std::vector<int> counts(kFaceTypeCount, 0);
  for (int f = 0; f < s.FaceCount(); ++f) {
    const std::optional<FaceType> type = stage_test::BoxShellFaceType(*s.model, f, dims);
    ASSERT_TRUE(type.has_value()) << "face " << f;
    if (SideOf(*type) != Side::kInner) {
      EXPECT_FALSE(s.inner.type[f].has_value()) << "outer face " << f;
      continue;
    }
    ASSERT_TRUE(s.inner.type[f].has_value()) << "face " << f;
    EXPECT_EQ(*s.inner.type[f], *type) << "face " << f;
    ++counts[static_cast<int>(*s.inner.type[f])];
  }
  EXPECT_EQ(counts[static_cast<int>(FaceType::kInnerWall)], 4);
  EXPECT_EQ(counts[static_cast<int>(FaceType::kInnerBottom)], 1);
  EXPECT_EQ(counts[static_cast<int>(FaceType::kTransition)], 1);
}

// The box shell with a rib standing on its floor (not touching the walls): the rib's
// top and four sides are inner protrusions (4.3.4); the floor around it is still the
// inner bottom and the walls still inner walls.
TEST(InnerFacesOnBoxShell, RibOnTheFloorIsAProtrusion) {
  const stage_test::BoxShellDims dims;
  const double rib_half_length = 20, rib_half_width = 1, rib_height = 10;
  const TopoDS_Shape rib =
      BRepPrimAPI_MakeBox(gp_Pnt(-rib_half_length, -rib_half_width, dims.thickness - 0.5),
                          gp_Pnt(rib_half_length, rib_half_width, dims.thickness + rib_height))
          .Shape();
  auto staged = stage_test::RunStages(BRepAlgoAPI_Fuse(stage_test::BoxShell(dims), rib).Shape());
  ASSERT_TRUE(staged.ok()) << staged.status();
  const StagedPart& s = **staged;
  int rib_faces = 0;
  for (int f = 0; f < s.FaceCount(); ++f) {
    const FaceInfo& fi = s.model->face(f);
    const bool on_rib =
        fi.box.min.z > dims.thickness - 1e-6 && fi.box.max.x < rib_half_length + 1e-6 &&
        fi.box.min.x > -rib_half_length - 1e-6 && fi.box.max.y < rib_half_width + 1e-6 &&
        fi.box.min.y > -rib_half_width - 1e-6;
    if (on_rib) {
      ++rib_faces;
      ASSERT_TRUE(s.inner.type[f].has_value()) << "rib face " << f;
      EXPECT_EQ(*s.inner.type[f], FaceType::kInnerProtrusion) << "rib face " << f;
      continue;
    }
    const std::optional<FaceType> type = stage_test::BoxShellFaceType(*s.model, f, dims);
    ASSERT_TRUE(type.has_value()) << "face " << f;
    if (SideOf(*type) == Side::kInner) {
      ASSERT_TRUE(s.inner.type[f].has_value()) << "face " << f;
      EXPECT_EQ(*s.inner.type[f], *type) << "face " << f;
    }
  }
  EXPECT_EQ(rib_faces, 5);
}

// A tray open at one end (the corpus' 9 V battery cover slides on over it): the end
// wall is cut away down to the floor, and the floor's last millimetre at the open end is
// left a twentieth of the wall thickness lower (0.1 mm), as CAD models often keep such a
// clearance. That drop is no step of the rim (4.2) and no ledge ending a bottom (4.3.2):
// the rim stays SIMPLE and the floor is the inner bottom.
TEST(InnerFacesOnBoxShell, FloorOfATrayOpenAtOneEndWithAHairlineDrop) {
  stage_test::BoxShellDims dims;  // the cover's proportions: a narrow slide-on tray
  dims.length = 60;
  dims.width = 34;
  dims.height = 20;
  const double hx = dims.length / 2, hy = dims.width / 2, t = dims.thickness;
  const double drop = 0.05 * t;
  const TopoDS_Shape open_end =
      BRepPrimAPI_MakeBox(gp_Pnt(hx - t - 1, -hy + t, t - drop), gp_Pnt(hx + 1, hy - t, dims.height + 1))
          .Shape();
  // The rules under test, not the choice of direction (open at the top and one end, the
  // part opens both ways): the mold opens along +Z.
  Params params;
  params.auto_opening_direction = false;
  auto staged =
      stage_test::RunStages(BRepAlgoAPI_Cut(stage_test::BoxShell(dims), open_end).Shape(), params);
  ASSERT_TRUE(staged.ok()) << staged.status();
  const StagedPart& s = **staged;
  EXPECT_EQ(s.transition.type, TransitionType::kSimple);
  int floors = 0;
  for (int f = 0; f < s.FaceCount(); ++f) {
    const FaceInfo& fi = s.model->face(f);
    if (fi.primary.normal.z > 0.99 && std::abs(fi.centroid.z - t) < 1e-6) {
      ++floors;
      ASSERT_TRUE(s.inner.type[f].has_value()) << "floor " << f;
      EXPECT_EQ(*s.inner.type[f], FaceType::kInnerBottom) << "floor " << f;
    }
  }
  EXPECT_EQ(floors, 1);
}

// The floor's type, by the plane it lies in: every face facing up at height z.
std::vector<FaceType> FloorTypesAt(const StagedPart& s, double z) {
  std::vector<FaceType> out;
  for (int f = 0; f < s.FaceCount(); ++f) {
    const FaceInfo& fi = s.model->face(f);
    if (fi.primary.normal.z > 0.99 && std::abs(fi.box.max.z - z) < 1e-6 &&
        std::abs(fi.box.min.z - z) < 1e-6) {
      out.push_back(s.inner.type[f].value_or(FaceType::kOuterProtrusion));
    }
  }
  return out;
}

// Recesses sunk into the floor less deep than the shell (a label pocket in the middle, a
// pocket run up to a wall; the corpus' trackball base has chamfered ones): the floor
// drops convexly into them, yet the skin is still under them, so no ledge between wall
// layers ends there (4.3.2 (1); a step drops by more than a wall thickness, Fig. 1b).
TEST(InnerFacesOnBoxShell, FloorWithRecessesSunkIntoItIsInnerBottom) {
  stage_test::BoxShellDims dims;
  dims.thickness = 3;
  const double t = dims.thickness, depth = 1.2;
  TopoDS_Shape part = stage_test::BoxShell(dims);
  // In the middle (the floor's inner loop) and against the -Y wall (its outer loop).
  part = BRepAlgoAPI_Cut(part, BRepPrimAPI_MakeBox(gp_Pnt(-30, -5, t - depth), gp_Pnt(-10, 5, t + 1))
                                   .Shape())
             .Shape();
  part = BRepAlgoAPI_Cut(part, BRepPrimAPI_MakeBox(gp_Pnt(10, -dims.width / 2 + t, t - depth),
                                                   gp_Pnt(30, -10, t + 1))
                                   .Shape())
             .Shape();
  auto staged = stage_test::RunStages(part);
  ASSERT_TRUE(staged.ok()) << staged.status();
  const StagedPart& s = **staged;
  const std::vector<FaceType> floor = FloorTypesAt(s, t);
  ASSERT_EQ(floor.size(), 1u);
  EXPECT_EQ(floor[0], FaceType::kInnerBottom);
  for (FaceType type : FloorTypesAt(s, t - depth)) EXPECT_EQ(type, FaceType::kInnerBottom);
}

// A rib lower than the shell is thick (a stiffening bead): its sides drop from its top no
// deeper than the shell, as a recess's do, but all round it, where a floor's outline mostly
// meets walls and features standing on it. The top is the protrusion, the floor the bottom.
TEST(InnerFacesOnBoxShell, LowRibTopIsNoFloor) {
  stage_test::BoxShellDims dims;
  dims.thickness = 3;
  const double t = dims.thickness;
  const TopoDS_Shape part =
      BRepAlgoAPI_Fuse(stage_test::BoxShell(dims),
                       BRepPrimAPI_MakeBox(gp_Pnt(-20, -1, t), gp_Pnt(20, 1, t + 0.5 * t)).Shape())
          .Shape();
  auto staged = stage_test::RunStages(stage_test::Unified(part));
  ASSERT_TRUE(staged.ok()) << staged.status();
  const StagedPart& s = **staged;
  const std::vector<FaceType> top = FloorTypesAt(s, 1.5 * t);
  ASSERT_EQ(top.size(), 1u);
  EXPECT_EQ(top[0], FaceType::kInnerProtrusion);
  const std::vector<FaceType> floor = FloorTypesAt(s, t);
  ASSERT_EQ(floor.size(), 1u);
  EXPECT_EQ(floor[0], FaceType::kInnerBottom);
}

// A step down of more than a wall thickness still ends a bottom: the upper level is a
// ledge between wall layers (4.3.3), not a floor.
TEST(InnerFacesOnBoxShell, DeepStepDownStillMakesALedge) {
  stage_test::BoxShellDims dims;
  dims.thickness = 2;
  const double t = dims.thickness, hx = dims.length / 2, hy = dims.width / 2;
  // A solid block filling the cavity's -X half up to z = 10, with a sunk floor beside it.
  TopoDS_Shape part = BRepAlgoAPI_Fuse(stage_test::BoxShell(dims),
                                       BRepPrimAPI_MakeBox(gp_Pnt(-hx + t, -hy + t, t),
                                                           gp_Pnt(0, hy - t, 10))
                                           .Shape())
                          .Shape();
  auto staged = stage_test::RunStages(stage_test::Unified(part));
  ASSERT_TRUE(staged.ok()) << staged.status();
  const StagedPart& s = **staged;
  const std::vector<FaceType> ledge = FloorTypesAt(s, 10);
  ASSERT_EQ(ledge.size(), 1u);
  EXPECT_NE(ledge[0], FaceType::kInnerBottom);
  const std::vector<FaceType> floor = FloorTypesAt(s, t);
  ASSERT_EQ(floor.size(), 1u);
  EXPECT_EQ(floor[0], FaceType::kInnerBottom);
}

// A tray open at one end, the floor's free edge there chamfered (the corpus' trackball
// base runs out to its chamfered plate edge along much of its outline): the floor meets
// the rim's transition faces there; that is an edge of the shell, not a drop ending the
// floor (4.3.2 (1)).
TEST(InnerFacesOnBoxShell, FloorRunningOutToAChamferedPlateEdgeIsInnerBottom) {
  stage_test::BoxShellDims dims;
  dims.height = 15;
  const double t = dims.thickness, hx = dims.length / 2, hy = dims.width / 2;
  // Take the +X wall off down to the floor.
  TopoDS_Shape part = BRepAlgoAPI_Cut(stage_test::BoxShell(dims),
                                      BRepPrimAPI_MakeBox(gp_Pnt(-hx + t, -hy + t, t),
                                                          gp_Pnt(hx + 1, hy - t, dims.height + 1))
                                          .Shape())
                          .Shape();
  // A rib standing on the floor: the floor cannot fall back to a bottom as a lone group
  // (4.3.4 (l)); it has to pass 4.3.2 itself.
  part = BRepAlgoAPI_Fuse(part, BRepPrimAPI_MakeBox(gp_Pnt(-20, -1, t), gp_Pnt(20, 1, t + 6)).Shape())
             .Shape();
  part = stage_test::Unified(part);
  // The floor's free edge along x = hx.
  const TopoDS_Shape chamfered = stage_test::ChamferEdges(
      part, 0.6, [&](double x0, double, double z0, double x1, double, double z1) {
        return std::abs(z0 - t) < 1e-3 && std::abs(z1 - t) < 1e-3 && std::abs(x0 - hx) < 1e-3 &&
               std::abs(x1 - hx) < 1e-3;
      });
  ASSERT_FALSE(chamfered.IsNull());
  Params params;
  params.auto_opening_direction = false;  // the rules under test, not the direction
  auto staged = stage_test::RunStages(chamfered, params);
  ASSERT_TRUE(staged.ok()) << staged.status();
  const StagedPart& s = **staged;
  const std::vector<FaceType> floor = FloorTypesAt(s, t);
  ASSERT_EQ(floor.size(), 1u);
  EXPECT_EQ(floor[0], FaceType::kInnerBottom);
  const std::vector<FaceType> rib_top = FloorTypesAt(s, t + 6);
  ASSERT_EQ(rib_top.size(), 1u);
  EXPECT_EQ(rib_top[0], FaceType::kInnerProtrusion);
}

// A box shell chamfered where others are rounded (families_chamfered): the cavity's floor
// edges chamfered all round (a 45 degree strip where the wall-to-floor blend would be)
// and a rib from wall to wall across the floor, cutting the strip. The strip's pieces
// are chamfer blends of the floor and the walls (core/fillets.h RecognizeChamferBlends),
// bottom as the blend they stand for (4.3.2 (2), 4.3 intro's priority), not faces of the
// rib's group (4.3.4 (1) grouped them with the rib they touch: a protrusion).
TEST(InnerFacesOnBoxShell, FloorChamferCutByARibIsBottom) {
  const stage_test::BoxShellDims dims;
  const double t = dims.thickness, hx = dims.length / 2, hy = dims.width / 2;
  const TopoDS_Shape cavity = stage_test::ChamferEdges(
      stage_test::BoxShellCavity(dims), 3.0,
      [&](double, double, double z0, double, double, double z1) {
        return std::abs(z0 - t) < 1e-6 && std::abs(z1 - t) < 1e-6;
      });
  ASSERT_FALSE(cavity.IsNull());
  TopoDS_Shape part = BRepAlgoAPI_Cut(stage_test::BoxShellOuter(dims), cavity).Shape();
  const TopoDS_Shape rib =
      BRepPrimAPI_MakeBox(gp_Pnt(-1, -hy + t / 2, t / 2), gp_Pnt(1, hy - t / 2, 20)).Shape();
  part = stage_test::Unified(BRepAlgoAPI_Fuse(part, rib).Shape());
  Params params;
  params.auto_opening_direction = false;  // the rules under test, not the direction
  auto staged = stage_test::RunStages(part, params);
  ASSERT_TRUE(staged.ok()) << staged.status();
  const StagedPart& s = **staged;
  int strips = 0, rib_faces = 0;
  for (int f = 0; f < s.FaceCount(); ++f) {
    const FaceInfo& fi = s.model->face(f);
    if (s.sep.side[f] != Side::kInner || fi.surface != SurfaceKind::kPlane) continue;
    ASSERT_TRUE(s.inner.type[f].has_value()) << "face " << f;
    const double tilt = AngleDeg(fi.primary.normal, {0, 0, 1});
    if (tilt > 30 && tilt < 60 && fi.centroid.z < t + 3) {
      ++strips;
      EXPECT_EQ(*s.inner.type[f], FaceType::kInnerBottom) << "floor chamfer " << f;
    } else if (fi.box.max.x < 1 + 1e-6 && fi.box.min.x > -1 - 1e-6) {
      ++rib_faces;
      EXPECT_EQ(*s.inner.type[f], FaceType::kInnerProtrusion) << "rib face " << f;
    } else if (std::abs(tilt - 90) < 1) {
      EXPECT_EQ(*s.inner.type[f], FaceType::kInnerWall) << "wall " << f;
    } else if (tilt < 1 && std::abs(fi.centroid.z - t) < 1e-6) {
      EXPECT_EQ(*s.inner.type[f], FaceType::kInnerBottom) << "floor " << f;
    }
  }
  EXPECT_GE(strips, 6);  // four sides, two of them cut by the rib
  EXPECT_GE(rib_faces, 3);
  (void)hx;
}

// The rib of the box shell above (no floor chamfer), its top edges chamfered, with its
// root edges up the walls chamfered, a 45 degree "weld" where a root fillet would be.
// The root chamfers stand upright in front of the walls with the skin behind them and
// end under the small pieces where they meet the rib's top chamfers, which touch the
// wall as a ledge would: yet they are no wall layer (4.3.3). As the root fillets they
// stand for, they are the rib's (4.3 intro: protrusion first), and the walls stay walls.
TEST(InnerFacesOnBoxShell, RibRootChamfersUpTheWallsAreTheRibs) {
  const stage_test::BoxShellDims dims;
  const double t = dims.thickness, hy = dims.width / 2;
  const TopoDS_Shape rib = stage_test::ChamferEdges(
      BRepPrimAPI_MakeBox(gp_Pnt(-1, -hy + t / 2, t / 2), gp_Pnt(1, hy - t / 2, 20)).Shape(),
      0.5, [](double x0, double, double z0, double x1, double, double z1) {
        return std::abs(z0 - 20) < 1e-6 && std::abs(z1 - 20) < 1e-6 && std::abs(x0 - x1) < 1e-6;
      });
  ASSERT_FALSE(rib.IsNull());
  const TopoDS_Shape part =
      stage_test::Unified(BRepAlgoAPI_Fuse(stage_test::BoxShell(dims), rib).Shape());
  const TopoDS_Shape chamfered = stage_test::ChamferEdges(
      part, 1.0, [&](double x0, double y0, double z0, double x1, double y1, double z1) {
        return std::abs(x0 - x1) < 1e-6 && std::abs(std::abs(x0) - 1) < 1e-6 &&
               std::abs(y0 - y1) < 1e-6 && std::abs(std::abs(y0) - (hy - t)) < 1e-6 &&
               z1 - z0 > 10;
      });
  ASSERT_FALSE(chamfered.IsNull());
  Params params;
  params.auto_opening_direction = false;
  auto staged = stage_test::RunStages(chamfered, params);
  ASSERT_TRUE(staged.ok()) << staged.status();
  const StagedPart& s = **staged;
  int roots = 0, walls = 0, rib_faces = 0;
  for (int f = 0; f < s.FaceCount(); ++f) {
    const FaceInfo& fi = s.model->face(f);
    if (s.sep.side[f] != Side::kInner || fi.surface != SurfaceKind::kPlane) continue;
    ASSERT_TRUE(s.inner.type[f].has_value()) << "face " << f;
    const Vec3& n = fi.primary.normal;
    if (std::abs(n.x) > 0.3 && std::abs(n.y) > 0.3) {
      roots += std::abs(n.z) < 1e-6 ? 1 : 0;
      EXPECT_EQ(*s.inner.type[f], FaceType::kInnerProtrusion) << "root chamfer " << f;
    } else if (std::abs(n.z) < 1e-6 && std::abs(n.y) > 0.99) {
      ++walls;
      EXPECT_EQ(*s.inner.type[f], FaceType::kInnerWall) << "wall " << f;
    } else if (std::abs(fi.centroid.x) < 1 + 1e-3 && fi.centroid.z > t + 1 &&
               fi.centroid.z < 20 + 1e-3) {
      // The rib's sides, top and top chamfers: its group, a protrusion (4.3.4); its top
      // chamfers are no bottom fillets between the walls and the rib (4.3.2 (3)).
      ++rib_faces;
      EXPECT_EQ(*s.inner.type[f], FaceType::kInnerProtrusion) << "rib face " << f;
    }
  }
  EXPECT_EQ(roots, 4);
  EXPECT_GE(walls, 2);
  EXPECT_GE(rib_faces, 5);
}

// Through holes in the floor with their top edge chamfered (countersunk screw holes,
// the corpus' trackball base): the chamfer is part of the hole, an opening's edge, and
// the floor round it is still the inner bottom (4.3.2 (1) skips edges onto holes).
TEST(InnerFacesOnBoxShell, FloorWithCountersunkHolesIsInnerBottom) {
  stage_test::BoxShellDims dims;
  dims.thickness = 3;
  TopoDS_Shape part = stage_test::BoxShell(dims);
  const double r = 1.6, sink = 1.0;  // hole radius, chamfer depth (45 degrees)
  for (double x : {-30.0, 0.0, 30.0}) {
    const TopoDS_Shape bore = stage_test::VerticalCylinder(x, 0, r, -1, dims.thickness + 2);
    const TopoDS_Shape cone =
        BRepPrimAPI_MakeCone(gp_Ax2(gp_Pnt(x, 0, dims.thickness - sink), gp::DZ()), r, r + sink + 0.5,
                             sink + 0.5)
            .Shape();
    part = BRepAlgoAPI_Cut(BRepAlgoAPI_Cut(part, bore).Shape(), cone).Shape();
  }
  auto staged = stage_test::RunStages(part);
  ASSERT_TRUE(staged.ok()) << staged.status();
  const StagedPart& s = **staged;
  int floors = 0, chamfers = 0;
  for (int f = 0; f < s.FaceCount(); ++f) {
    const FaceInfo& fi = s.model->face(f);
    if (fi.surface == SurfaceKind::kCone) {
      ++chamfers;
      EXPECT_TRUE(s.holes.IsHoleFace(f)) << "chamfer " << f;
    }
    if (fi.primary.normal.z > 0.99 && std::abs(fi.centroid.z - dims.thickness) < 1e-6) {
      ++floors;
      ASSERT_TRUE(s.inner.type[f].has_value()) << "floor " << f;
      EXPECT_EQ(*s.inner.type[f], FaceType::kInnerBottom) << "floor " << f;
    }
  }
  EXPECT_EQ(chamfers, 3);
  EXPECT_EQ(floors, 1);
}

// A snap hook hanging from the wall -Y: a bridge block joins the wall for the upper two
// thirds, the arm hangs free below it (a gap to the wall) and ends in a barb pointing into
// the cavity. The arm's front face has the outer skin behind its upper part (through the
// bridge) but the arm's own back face behind its lower part: it is no layer of a stepped
// wall (4.3.3 (2), asked of every sample), and every hook face is a protrusion.
TEST(InnerFacesOnBoxShell, SnapHookMergedIntoTheWallIsAProtrusion) {
  const stage_test::BoxShellDims dims;
  const double wall_y = -dims.width / 2 + dims.thickness;  // the inner wall -Y
  const double half_x = 5, arm_front = wall_y + 4, arm_back = wall_y + 2;
  const double arm_bottom = 18, barb_top = 21, bridge_bottom = 26, hook_top = 36;
  TopoDS_Shape part = stage_test::BoxShell(dims);
  for (const TopoDS_Shape& block :
       {BRepPrimAPI_MakeBox(gp_Pnt(-half_x, wall_y - 0.5, bridge_bottom),
                            gp_Pnt(half_x, arm_front, hook_top))
            .Shape(),
        BRepPrimAPI_MakeBox(gp_Pnt(-half_x, arm_back, arm_bottom),
                            gp_Pnt(half_x, arm_front, hook_top))
            .Shape(),
        BRepPrimAPI_MakeBox(gp_Pnt(-half_x, arm_back, arm_bottom),
                            gp_Pnt(half_x, arm_front + 2, barb_top))
            .Shape()}) {
    part = BRepAlgoAPI_Fuse(part, block).Shape();
  }
  auto staged = stage_test::RunStages(stage_test::Unified(part));
  ASSERT_TRUE(staged.ok()) << staged.status();
  const StagedPart& s = **staged;
  int hook_faces = 0;
  for (int f = 0; f < s.FaceCount(); ++f) {
    const FaceInfo& fi = s.model->face(f);
    const bool on_hook = fi.box.min.x > -half_x - 1e-6 && fi.box.max.x < half_x + 1e-6 &&
                         fi.box.min.z > arm_bottom - 1e-6 && fi.box.max.z < hook_top + 1e-6 &&
                         fi.box.min.y > wall_y - 1e-6;
    if (!on_hook) {
      const std::optional<FaceType> type = stage_test::BoxShellFaceType(*s.model, f, dims);
      ASSERT_TRUE(type.has_value()) << s.Describe(f);
      if (SideOf(*type) == Side::kInner) {
        ASSERT_TRUE(s.inner.type[f].has_value()) << s.Describe(f);
        EXPECT_EQ(*s.inner.type[f], *type) << s.Describe(f);
      }
      continue;
    }
    ++hook_faces;
    ASSERT_TRUE(s.inner.type[f].has_value()) << s.Describe(f);
    EXPECT_EQ(*s.inner.type[f], FaceType::kInnerProtrusion) << s.Describe(f);
  }
  // Top, bridge underside, arm front and back, barb top, front and bottom, two L-shaped
  // sides.
  EXPECT_EQ(hook_faces, 9);
}

// A box whose wall -Y is four times as thick (bosses and card guides live in it), with a
// slot sunk into it from the rim down to mid-height: the slot's back is nearer the outer
// skin than the wall's face. Both hang from the rim, so both are first-layer walls; the
// 4.3.1 (3b) "closest face to one outer face stays" is for deeper layers, which hang from
// a ledge.
TEST(InnerFacesOnBoxShell, ThickWallWithASlotFromTheRimIsInnerWall) {
  const stage_test::BoxShellDims dims;
  const double t = dims.thickness, hx = dims.length / 2, hy = dims.width / 2;
  const double wall_face_y = -hy + 4 * t, slot_back_y = -hy + 2 * t;
  const double slot_half_x = 5, slot_bottom = dims.height / 2;
  TopoDS_Shape part = BRepAlgoAPI_Fuse(
      stage_test::BoxShell(dims),
      BRepPrimAPI_MakeBox(gp_Pnt(-hx + t, -hy + t, t), gp_Pnt(hx - t, wall_face_y, dims.height))
          .Shape())
                          .Shape();
  part = BRepAlgoAPI_Cut(part, BRepPrimAPI_MakeBox(gp_Pnt(-slot_half_x, slot_back_y, slot_bottom),
                                                   gp_Pnt(slot_half_x, wall_face_y + 1,
                                                          dims.height + 1))
                                   .Shape())
             .Shape();
  auto staged = stage_test::RunStages(stage_test::Unified(part));
  ASSERT_TRUE(staged.ok()) << staged.status();
  const StagedPart& s = **staged;
  int wall_faces = 0, slot_backs = 0;
  for (int f = 0; f < s.FaceCount(); ++f) {
    const FaceInfo& fi = s.model->face(f);
    if (fi.primary.normal.y < 0.99) continue;  // faces looking along +Y only
    const double y = fi.box.min.y;
    if (std::abs(y - wall_face_y) < 1e-6) {
      ++wall_faces;
    } else if (std::abs(y - slot_back_y) < 1e-6) {
      ++slot_backs;
    } else {
      continue;
    }
    ASSERT_TRUE(s.inner.type[f].has_value()) << s.Describe(f);
    EXPECT_EQ(*s.inner.type[f], FaceType::kInnerWall) << s.Describe(f);
  }
  EXPECT_EQ(wall_faces, 1);
  EXPECT_EQ(slot_backs, 1);
}

// The corpus' connector housing remodelled (stage_fixture.h SlottedHousing): a sleeve
// open at both ends whose bore steps in at a ledge (a pocket over a narrower slot). The
// slot's side walls are a lower layer of the bore's lining (section 3, Fig. 1b): the
// outer skin right behind them, the ledge above. Their ends meet the bore's end walls,
// which run the full height, side by side in a vertical corner; that makes them no
// reference face (4.3.3 (1): the ledge under a wall is) and no protrusion (4.3.4).
TEST(InnerFacesOnSlottedHousing, SlotWallsBelowTheLedgeAreStepWalls) {
  const stage_test::SlottedHousingDims d;
  auto staged = stage_test::RunSlottedHousing(d);
  ASSERT_TRUE(staged.ok()) << staged.status();
  const StagedPart& s = **staged;
  const double tol = 1e-3;
  int slot_walls = 0, ledges = 0, pocket_walls = 0;
  for (int f = 0; f < s.FaceCount(); ++f) {
    const FaceInfo& fi = s.model->face(f);
    if (fi.surface != SurfaceKind::kPlane || s.sep.side[f] != Side::kInner) continue;
    const Vec3& n = fi.primary.normal;
    const Vec3& p = fi.primary.point;
    std::optional<FaceType> want;
    if (std::abs(n.y) > 0.99 && std::abs(std::abs(p.y) - d.slot_hy) < tol &&
        fi.box.max.z < d.ledge_z + tol) {
      want = FaceType::kInnerStepWall;  // the slot's sides, below the ledge
      ++slot_walls;
    } else if (n.z > 0.99 && std::abs(p.z - d.ledge_z) < tol) {
      want = FaceType::kInnerStepWall;  // the ledges: the lower layer's (Fig. 1b)
      ++ledges;
    } else if (std::abs(n.y) > 0.99 && std::abs(std::abs(p.y) - d.pocket_hy) < tol) {
      want = FaceType::kInnerWall;  // the pocket's sides, hanging from the rim
      ++pocket_walls;
    }
    if (!want) continue;
    ASSERT_TRUE(s.inner.type[f].has_value()) << s.Describe(f);
    EXPECT_EQ(*s.inner.type[f], *want) << s.Describe(f);
  }
  EXPECT_EQ(slot_walls, 2);
  EXPECT_EQ(ledges, 2);
  EXPECT_EQ(pocket_walls, 2);
}

// A deck: a plate spanning the cavity at mid-height, joined to all four walls, an opening
// through it (the corpus' Ploopy tops have one round the ball socket). Its top meets the
// walls concavely all round, like a floor, but the outer skin is not behind it: its own
// underside is, over a hollow. It is no bottom of the thin shell (4.3.2, the skin about
// one thickness under a bottom) and no wall layer (4.3.3); the inner face right behind
// makes it a protrusion (4.3.4 (2)(a)). The walls above it and the floor stay.
TEST(InnerFacesOnBoxShell, DeckOverAHollowIsAProtrusion) {
  const stage_test::BoxShellDims dims;
  const double t = dims.thickness, hx = dims.length / 2, hy = dims.width / 2;
  const double deck_z = dims.height / 2;
  TopoDS_Shape part = BRepAlgoAPI_Fuse(stage_test::BoxShell(dims),
                                       BRepPrimAPI_MakeBox(gp_Pnt(-hx + t, -hy + t, deck_z),
                                                           gp_Pnt(hx - t, hy - t, deck_z + t))
                                           .Shape())
                          .Shape();
  // The opening is wider than a hole (perimeter above l_max), as the ball socket's is.
  part = BRepAlgoAPI_Cut(part, BRepPrimAPI_MakeBox(gp_Pnt(-20, -15, deck_z - 1),
                                                   gp_Pnt(20, 15, deck_z + t + 1))
                                   .Shape())
             .Shape();
  auto staged = stage_test::RunStages(stage_test::Unified(part));
  ASSERT_TRUE(staged.ok()) << staged.status();
  const StagedPart& s = **staged;
  int deck_tops = 0, upper_walls = 0, floors = 0;
  for (int f = 0; f < s.FaceCount(); ++f) {
    const FaceInfo& fi = s.model->face(f);
    if (fi.surface != SurfaceKind::kPlane || s.sep.side[f] != Side::kInner) continue;
    const Vec3& n = fi.primary.normal;
    std::optional<FaceType> want;
    if (n.z > 0.99 && std::abs(fi.centroid.z - (deck_z + t)) < 1e-6) {
      want = FaceType::kInnerProtrusion;
      ++deck_tops;
    } else if (n.z > 0.99 && std::abs(fi.centroid.z - t) < 1e-6) {
      want = FaceType::kInnerBottom;
      ++floors;
    } else if (std::abs(n.z) < 1e-6 && fi.box.min.z > deck_z + t - 1e-6) {
      want = FaceType::kInnerWall;
      ++upper_walls;
    }
    if (!want) continue;
    ASSERT_TRUE(s.inner.type[f].has_value()) << s.Describe(f);
    EXPECT_EQ(*s.inner.type[f], *want) << s.Describe(f);
  }
  EXPECT_EQ(deck_tops, 1);
  EXPECT_EQ(floors, 1);
  EXPECT_EQ(upper_walls, 4);
}

// A solid block in a corner, merged into both walls and lower than the rim (a bearing
// seat): its faces towards the cavity meet the walls side by side and see the corner's
// skin behind them, but through the block, many shell thicknesses deep. They line a solid
// core, not a layer of the shell (4.3.3; the skin about one thickness behind a shell face,
// as under a bottom in 4.3.2): they and the block's top are its protrusion (4.3.4).
TEST(InnerFacesOnBoxShell, CornerBlockBelowTheRimIsAProtrusion) {
  const stage_test::BoxShellDims dims;
  const double t = dims.thickness, hx = dims.length / 2, hy = dims.width / 2;
  const double block = 12, top = dims.height / 2;
  TopoDS_Shape part = BRepAlgoAPI_Fuse(stage_test::BoxShell(dims),
                                       BRepPrimAPI_MakeBox(gp_Pnt(hx - t - block, hy - t - block, t / 2),
                                                           gp_Pnt(hx - t / 2, hy - t / 2, top))
                                           .Shape())
                          .Shape();
  auto staged = stage_test::RunStages(stage_test::Unified(part));
  ASSERT_TRUE(staged.ok()) << staged.status();
  const StagedPart& s = **staged;
  int block_faces = 0;
  for (int f = 0; f < s.FaceCount(); ++f) {
    const FaceInfo& fi = s.model->face(f);
    const Vec3& n = fi.primary.normal;
    const bool front = (n.x < -0.99 && std::abs(fi.centroid.x - (hx - t - block)) < 1e-6) ||
                       (n.y < -0.99 && std::abs(fi.centroid.y - (hy - t - block)) < 1e-6);
    const bool block_top = n.z > 0.99 && std::abs(fi.centroid.z - top) < 1e-6;
    if (!front && !block_top) continue;
    ++block_faces;
    ASSERT_TRUE(s.inner.type[f].has_value()) << s.Describe(f);
    EXPECT_EQ(*s.inner.type[f], FaceType::kInnerProtrusion) << s.Describe(f);
  }
  EXPECT_EQ(block_faces, 3);
}


// A screw boss in a corner, merged into both walls and rising to the rim, with a blind
// hole from its top: a solid core, not the thin shell. Its round side hangs from the rim
// like a wall and the corner's outer skin is the first face behind it, but that skin lies
// several shell thicknesses away; the bore's too. Both are the boss's (4.3.4), the walls
// beside it stay walls.
TEST(InnerFacesOnBoxShell, CornerBossUpToTheRimIsAProtrusion) {
  const stage_test::BoxShellDims dims;
  const double t = dims.thickness, hx = dims.length / 2, hy = dims.width / 2;
  const double cx = hx - t - 3, cy = hy - t - 3, r = 4.5, hole_r = 1.2;
  TopoDS_Shape part =
      BRepAlgoAPI_Fuse(stage_test::BoxShell(dims),
                       stage_test::VerticalCylinder(cx, cy, r, t / 2, dims.height - t / 2))
          .Shape();
  part = BRepAlgoAPI_Cut(part, stage_test::VerticalCylinder(cx, cy, hole_r, dims.height - 12, 13))
             .Shape();
  auto staged = stage_test::RunStages(stage_test::Unified(part));
  ASSERT_TRUE(staged.ok()) << staged.status();
  const StagedPart& s = **staged;
  int boss_faces = 0, walls = 0;
  for (int f = 0; f < s.FaceCount(); ++f) {
    const FaceInfo& fi = s.model->face(f);
    if (fi.surface == SurfaceKind::kCylinder && fi.has_axis &&
        std::abs(fi.axis_origin.x - cx) < 1e-6 && std::abs(fi.axis_origin.y - cy) < 1e-6) {
      ++boss_faces;  // the boss's side, the bore
      ASSERT_TRUE(s.inner.type[f].has_value()) << s.Describe(f);
      EXPECT_EQ(*s.inner.type[f], FaceType::kInnerProtrusion) << s.Describe(f);
    } else if (s.sep.side[f] == Side::kInner && fi.surface == SurfaceKind::kPlane &&
               std::abs(fi.primary.normal.z) < 1e-6) {
      ++walls;  // the four inner walls, two of them with the boss merged into
      ASSERT_TRUE(s.inner.type[f].has_value()) << s.Describe(f);
      EXPECT_EQ(*s.inner.type[f], FaceType::kInnerWall) << s.Describe(f);
    }
  }
  EXPECT_EQ(boss_faces, 2);
  EXPECT_EQ(walls, 4);
}

// A thread-like rib standing off the wall -Y at mid-height and running along part of
// it, its profile a trapezoid (root 4 high, buried in the wall; crest 1 high, 1.5 in
// front of it; flanks at 45°): upper flank, crest, lower flank, two ends. The crest is
// vertical with the outer skin behind it through the rib and the wall, and no face
// parallel to it across the rib (no rib's end, 4.3.3 (2)); it lies below the upper
// flank, a reference face (next to the wall), as a lower wall layer lies under its
// ledge. But it is higher than the lower flank, the other reference face it drops to
// convexly: no layer of a stepped wall, "all faces in that group should be lower than
// the reference faces f_r" (4.3.3 (c)). The rib is a protrusion (4.3.4), the wall round
// it a wall.
TEST(InnerFacesOnBoxShell, ThreadRibAlongTheWallIsAProtrusion) {
  const stage_test::BoxShellDims dims;
  const double wall_y = -dims.width / 2 + dims.thickness;
  const double half_x = 20, root_y = wall_y - 0.5, crest_y = wall_y + 1.5;
  const double z0 = 17.5, z1 = 22.5, zc0 = 19.5, zc1 = 20.5;
  BRepBuilderAPI_MakePolygon profile(gp_Pnt(-half_x, root_y, z0), gp_Pnt(-half_x, crest_y, zc0),
                                     gp_Pnt(-half_x, crest_y, zc1), gp_Pnt(-half_x, root_y, z1),
                                     /*Close=*/true);
  const TopoDS_Shape rib =
      BRepPrimAPI_MakePrism(BRepBuilderAPI_MakeFace(profile.Wire()).Face(), gp_Vec(2 * half_x, 0, 0))
          .Shape();
  const TopoDS_Shape part = BRepAlgoAPI_Fuse(stage_test::BoxShell(dims), rib).Shape();
  auto staged = stage_test::RunStages(stage_test::Unified(part));
  ASSERT_TRUE(staged.ok()) << staged.status();
  const StagedPart& s = **staged;
  int rib_faces = 0;
  for (int f = 0; f < s.FaceCount(); ++f) {
    const FaceInfo& fi = s.model->face(f);
    const bool on_rib = fi.box.min.z > z0 - 1e-6 && fi.box.max.z < z1 + 1e-6 &&
                        fi.box.min.y > wall_y - 1e-6 && fi.box.max.x < half_x + 1e-6 &&
                        fi.box.min.x > -half_x - 1e-6;
    if (on_rib) {
      ++rib_faces;
      ASSERT_TRUE(s.inner.type[f].has_value()) << s.Describe(f);
      EXPECT_EQ(*s.inner.type[f], FaceType::kInnerProtrusion) << s.Describe(f);
      continue;
    }
    const std::optional<FaceType> type = stage_test::BoxShellFaceType(*s.model, f, dims);
    ASSERT_TRUE(type.has_value()) << s.Describe(f);
    if (SideOf(*type) == Side::kInner) {
      ASSERT_TRUE(s.inner.type[f].has_value()) << s.Describe(f);
      EXPECT_EQ(*s.inner.type[f], *type) << s.Describe(f);
    }
  }
  EXPECT_EQ(rib_faces, 5);
}

// `solid` rebuilt with its faces in the reverse order (the same faces and edges): the
// model numbers faces in exploration order, and no rule may depend on that numbering.
TopoDS_Shape WithFacesReversed(const TopoDS_Shape& solid) {
  std::vector<TopoDS_Face> faces;
  for (TopExp_Explorer ex(solid, TopAbs_FACE); ex.More(); ex.Next()) {
    faces.push_back(TopoDS::Face(ex.Current()));
  }
  BRep_Builder builder;
  TopoDS_Shell shell;
  builder.MakeShell(shell);
  for (auto it = faces.rbegin(); it != faces.rend(); ++it) builder.Add(shell, *it);
  TopoDS_Solid out;
  builder.MakeSolid(out);
  builder.Add(out, shell);
  return out;
}

// A box shell whose floor outline and inner vertical corners are rounded (r blend_r): the
// wall-to-floor blends and the corner patches where they meet.
TopoDS_Shape ShellWithRoundedFloor(const stage_test::BoxShellDims& dims, double blend_r) {
  const double t = dims.thickness, hx = dims.length / 2;
  const double eps = 1e-6;
  return stage_test::RoundEdges(
      stage_test::BoxShell(dims), blend_r,
      [&](double x0, double y0, double z0, double x1, double y1, double z1) {
        const bool floor_outline = std::abs(z0 - t) < eps && std::abs(z1 - t) < eps;
        const bool inner_corner = std::abs(x1 - x0) < eps && std::abs(y1 - y0) < eps &&
                                  std::abs(x0) < hx - t / 2 && z0 < t + eps;
        return floor_outline || inner_corner;
      });
}

// A box shell whose floor and inner corners are rounded (r 6: wall-to-floor blends,
// corner patches at the floor's corners) and a boss standing in the +Y wall's blend with
// a strip of the blend running on below it (a conical screw boss merged into the wall,
// or a block standing just off it), its root rounded (r 0.5) onto the blend. The boss's root fillet runs along the
// large blend, side by side with it, but it rounds the boss's edge, not one the blend
// rounds: the blend joins the wall and the floor only (section 3's EBF), so by 4.3's
// fillet priority it and the corner patches at its ends are the inner bottom, as the
// other blends are; the boss and its root fillets are a protrusion (4.3.4). Whether the
// blend took on the boss depended on which of the two fillets was numbered first, so the
// part is also run with its faces in the reverse order.
TopoDS_Shape ShellWithABossInTheFloorBlend(bool conical, double blend_r, double root_r) {
  stage_test::BoxShellDims dims;
  dims.length = 60;
  dims.width = 40;
  dims.height = 25;
  const double t = dims.thickness, hy = dims.width / 2;
  const double eps = 1e-6;
  const TopoDS_Shape shell = ShellWithRoundedFloor(dims, blend_r);
  if (shell.IsNull()) return shell;
  // A cone of radius 2.8 at its foot (its axis 1.5 in from the wall), or a block 10 wide
  // and 2 deep standing 1.2 off the wall, its front and back running along the blend.
  const double wall_y = hy - t, top = 15;
  const TopoDS_Shape boss =
      conical ? BRepPrimAPI_MakeCone(gp_Ax2(gp_Pnt(0, wall_y - 1.5, t / 2), gp::DZ()), 2.8, 2.3,
                                     top - t / 2)
                    .Shape()
              : BRepPrimAPI_MakeBox(gp_Pnt(-5, wall_y - 3.2, t / 2), gp_Pnt(5, wall_y - 1.2, top))
                    .Shape();
  const TopoDS_Shape fused = BRepAlgoAPI_Fuse(shell, boss).Shape();
  // Its root: the edges between the boss and the shell, below its top.
  return stage_test::RoundEdges(
      fused, root_r, [&](double x0, double y0, double, double x1, double y1, double z1) {
        return x0 > -5.5 && x1 < 5.5 && y0 > wall_y - 4.5 && y1 < wall_y + eps && z1 < top - 1;
      });
}

TEST(InnerFacesOnBoxShell, FloorBlendUnderABossRootFilletIsInnerBottom) {
  const double t = stage_test::BoxShellDims{}.thickness, blend_r = 6, root_r = 0.5;
  for (const bool conical : {true, false}) {
    const TopoDS_Shape part = ShellWithABossInTheFloorBlend(conical, blend_r, root_r);
    ASSERT_FALSE(part.IsNull()) << "OCCT could not model the shell";
    for (const bool reversed : {false, true}) {
      SCOPED_TRACE(std::string(conical ? "conical boss" : "block boss") +
                   (reversed ? ", faces in reverse order" : ""));
      auto staged = stage_test::RunStages(reversed ? WithFacesReversed(part) : part);
      ASSERT_TRUE(staged.ok()) << staged.status();
      const StagedPart& s = **staged;
      int blend_faces = 0, root_fillets = 0;
      for (int f = 0; f < s.FaceCount(); ++f) {
        if (s.sep.side[f] != Side::kInner) continue;
        const FaceInfo& fi = s.model->face(f);
        ASSERT_TRUE(s.inner.type[f].has_value()) << s.Describe(f);
        if (s.fillets.IsFillet(f) && s.fillets.Of(f).radius_mm < 2 * root_r) {
          ++root_fillets;
          EXPECT_EQ(*s.inner.type[f], FaceType::kInnerProtrusion) << s.Describe(f);
        } else if (fi.surface != SurfaceKind::kPlane && fi.surface != SurfaceKind::kCone &&
                   fi.box.max.z <= t + blend_r + 1e-3) {
          ++blend_faces;  // the four wall-to-floor blends and their corner patches
          EXPECT_EQ(*s.inner.type[f], FaceType::kInnerBottom) << s.Describe(f);
        }
      }
      EXPECT_EQ(blend_faces, 8);
      EXPECT_GE(root_fillets, 3);
    }
  }
}

// A rib grid taller than a third of the shell (grids-0 seed 1: honeycomb, top at half
// the height) touches the walls at every rib end: its top is a reference face of 4.3.3,
// but it drops to rib sides with the rib's other side behind them (4.3.3 (2)), no ledge;
// the short pieces of rib side where a rib runs into the wall, the wall behind them, hang
// from that top and are no layer. Every face of the grid is a protrusion (4.3.4).
TEST(InnerFacesOnRibGrid, TallGridTouchingTheWallsIsAProtrusion) {
  auto staged = stage_test::RunGenerated("grids", 0, 1);
  ASSERT_TRUE(staged.ok()) << staged.status();
  const StagedPart& s = **staged;
  const std::vector<int> grid = stage_test::FacesWithOriginPrefix(s.labeled, "honeycomb rib grid");
  ASSERT_GT(grid.size(), 50u) << s.labeled.name;
  for (int f : grid) {
    ASSERT_TRUE(s.inner.type[f].has_value()) << s.Describe(f);
    EXPECT_EQ(*s.inner.type[f], FaceType::kInnerProtrusion) << s.Describe(f);
  }
}

// The box shell with its floor outline and inner corners rounded (r 4) and a rib standing
// on the +Y wall's blend along its length, 1.2 to 2.6 off the wall, crossed by a rib
// across the floor. The rib cuts the blend lengthwise: the strip between it and the wall
// meets only the wall tangentially, the strip in front of it only the floor, yet both lie
// on the blend's cylinder: pieces of the wall-to-floor blend (section 3, paper 4.3: "a
// smooth face is often partitioned into many pieces"), the inner bottom by the fillet
// priority (4.3). With r 8, above r_max, they are no fillets: 4.3.2 (2') takes the
// pieces on the surface of a blend that meets a wall and a bottom.
TopoDS_Shape ShellWithARibAlongTheFloorBlend(double blend_r) {
  stage_test::BoxShellDims dims;
  dims.length = 80;
  dims.width = 50;
  dims.height = 30;
  const double t = dims.thickness, hy = dims.width / 2;
  const TopoDS_Shape shell = ShellWithRoundedFloor(dims, blend_r);
  if (shell.IsNull()) return shell;
  const double wall_y = hy - t, rib_top = 12;
  const TopoDS_Shape along =
      BRepPrimAPI_MakeBox(gp_Pnt(-20, wall_y - 0.32 * blend_r - 1.4, t / 2),
                          gp_Pnt(20, wall_y - 0.32 * blend_r, rib_top))
          .Shape();
  TopoDS_Shape part = BRepAlgoAPI_Fuse(shell, along).Shape();
  // Ribs across the floor into the +Y wall: at the rib's two ends (so the strips beside
  // it meet the rest of the blend nowhere) and at its middle.
  for (const double x : {-20.0, 0.0, 20.0}) {
    const TopoDS_Shape across = BRepPrimAPI_MakeBox(gp_Pnt(x - 0.7, -hy + t + blend_r + 2, t / 2),
                                                    gp_Pnt(x + 0.7, wall_y, rib_top))
                                    .Shape();
    part = BRepAlgoAPI_Fuse(part, across).Shape();
  }
  return part;
}

TEST(InnerFacesOnBoxShell, FloorBlendCutLengthwiseByARibIsInnerBottom) {
  const double t = stage_test::BoxShellDims{}.thickness;
  for (const double blend_r : {4.0, 8.0}) {
    SCOPED_TRACE("blend radius " + std::to_string(blend_r));
    const TopoDS_Shape part = ShellWithARibAlongTheFloorBlend(blend_r);
    ASSERT_FALSE(part.IsNull()) << "OCCT could not model the shell";
    auto staged = stage_test::RunStages(part);
    ASSERT_TRUE(staged.ok()) << staged.status();
    const StagedPart& s = **staged;
    const double wall_y = 25 - t;
    int pieces = 0;
    for (int f = 0; f < s.FaceCount(); ++f) {
      const FaceInfo& fi = s.model->face(f);
      if (s.sep.side[f] != Side::kInner || fi.surface != SurfaceKind::kCylinder) continue;
      // The +Y wall's blend between the two ends of the rib along it.
      if (fi.box.max.z > t + blend_r + 1e-3 || fi.box.min.y < wall_y - blend_r - 1e-3 ||
          fi.box.min.x < -19.3 - 1e-3 || fi.box.max.x > 19.3 + 1e-3) {
        continue;
      }
      ++pieces;
      // Below r_max a piece of the blend is an EBF joining what the blend joins.
      if (blend_r <= s.params.fillet_max_radius_mm) {
        EXPECT_TRUE(s.fillets.IsFillet(f)) << f;
      }
      ASSERT_TRUE(s.inner.type[f].has_value()) << s.Describe(f);
      EXPECT_EQ(*s.inner.type[f], FaceType::kInnerBottom) << s.Describe(f);
    }
    // Between the wall and the rib, and in front of it, on either side of the cross rib.
    EXPECT_GE(pieces, 4);
  }
}

// A floor round a shallow dome bulging out of the bottom (a speaker grille's): a spherical
// shell of the wall thickness, 2.5 deep below the outer bottom, more than the shell is
// thick. The floor drops convexly onto it along its inner loop, but onto a floor-like face
// with the skin a thickness under it, no step wall: no ledge, the floor is the inner
// bottom (4.3.2 (1); a ledge drops to a layer of the wall, Fig. 1b).
TEST(InnerFacesOnBoxShell, FloorRoundADomeBulgingOutOfTheBottomIsInnerBottom) {
  stage_test::BoxShellDims dims;
  const double t = dims.thickness, R = 30, rim = 12;
  const double depth = R - std::sqrt(R * R - rim * rim);  // 2.5
  const gp_Pnt centre(0, 0, R - depth);
  const TopoDS_Shape slab = BRepPrimAPI_MakeBox(gp_Pnt(-20, -20, -5), gp_Pnt(20, 20, t)).Shape();
  const TopoDS_Shape outer_cap =
      BRepAlgoAPI_Common(BRepPrimAPI_MakeSphere(centre, R).Shape(), slab).Shape();
  const TopoDS_Shape inner_cap =
      BRepAlgoAPI_Common(BRepPrimAPI_MakeSphere(centre, R - t).Shape(), slab).Shape();
  const TopoDS_Shape part = stage_test::Unified(BRepAlgoAPI_Cut(
      BRepAlgoAPI_Fuse(stage_test::BoxShell(dims), outer_cap).Shape(), inner_cap).Shape());
  auto staged = stage_test::RunStages(part);
  ASSERT_TRUE(staged.ok()) << staged.status();
  const StagedPart& s = **staged;
  const std::vector<FaceType> floor = FloorTypesAt(s, t);
  ASSERT_EQ(floor.size(), 1u);
  EXPECT_EQ(floor[0], FaceType::kInnerBottom);
}

// A square rib grid on the box shell's floor, its ribs (top z 12) running into the walls,
// and in the -X -Y corner a diagonal rib buried in the corner: a solid triangle between it
// and the walls, its top a separate piece of the grid's top plane, joined to the grid by a
// lower rib (top z 8). The triangle's top meets both walls concavely and drops convexly to
// the diagonal side only, the corner's skin behind that: a ledge over a wall layer by
// those faces alone, yet it is a piece of the grid's top (paper 4.3: "a smooth face is
// often partitioned into many pieces"), which drops to rib sides with the ribs' other
// sides behind (4.3.3 (2)). No step wall (4.3.3): the grid, triangle and all, is a
// protrusion (4.3.4).
TEST(InnerFacesOnRibGrid, RibBuriedInAWallCornerIsNoStepWall) {
  const stage_test::BoxShellDims dims;  // 100 x 60 x 40, t 2: inner walls at x +-48, y +-28
  const double t = dims.thickness, w = 1.4, top = 12, low_top = 8, leg = 7;
  TopoDS_Shape grid;
  auto add = [](TopoDS_Shape* shape, const TopoDS_Shape& piece) {
    *shape = shape->IsNull() ? piece : BRepAlgoAPI_Fuse(*shape, piece).Shape();
  };
  // Ribs x = -36, -24, ..., 36 and y = -16, -4, 8, 20, into the walls (to the outer skin's
  // mid-plane), from inside the floor up to the top.
  for (double x = -36; x <= 36; x += 12) {
    add(&grid, BRepPrimAPI_MakeBox(gp_Pnt(x - w / 2, -29, t / 2), gp_Pnt(x + w / 2, 29, top)).Shape());
  }
  for (double y = -16; y <= 20; y += 12) {
    add(&grid, BRepPrimAPI_MakeBox(gp_Pnt(-49, y - w / 2, t / 2), gp_Pnt(49, y + w / 2, top)).Shape());
  }
  TopoDS_Shape part = stage_test::Unified(BRepAlgoAPI_Fuse(stage_test::BoxShell(dims), grid).Shape());
  // The corner triangle: legs `leg` along the inner walls from the inner corner (-48, -28),
  // buried a millimetre into the walls.
  BRepBuilderAPI_MakePolygon triangle(gp_Pnt(-49, -29, t / 2), gp_Pnt(-47 + leg, -29, t / 2),
                                      gp_Pnt(-49, -27 + leg, t / 2), true);
  const TopoDS_Shape block =
      BRepPrimAPI_MakePrism(BRepBuilderAPI_MakeFace(triangle.Wire()).Face(),
                            gp_Vec(0, 0, top - t / 2))
          .Shape();
  part = BRepAlgoAPI_Fuse(part, block).Shape();
  // The lower rib from the triangle's diagonal side to the grid's rib x = -36.
  part = BRepAlgoAPI_Fuse(part, BRepPrimAPI_MakeBox(gp_Pnt(-46, -25 - w / 2, t / 2),
                                                    gp_Pnt(-36, -25 + w / 2, low_top))
                                    .Shape())
             .Shape();
  ASSERT_FALSE(part.IsNull()) << "OCCT could not model the shell";
  auto staged = stage_test::RunStages(part);
  ASSERT_TRUE(staged.ok()) << staged.status();
  const StagedPart& s = **staged;
  int triangle_faces = 0, grid_tops = 0;
  for (int f = 0; f < s.FaceCount(); ++f) {
    const FaceInfo& fi = s.model->face(f);
    if (s.sep.side[f] != Side::kInner || fi.box.max.z < t + 1e-3) continue;  // not the floor
    ASSERT_TRUE(s.inner.type[f].has_value()) << s.Describe(f);
    // No face of the grid is a step wall.
    EXPECT_NE(*s.inner.type[f], FaceType::kInnerStepWall) << s.Describe(f);
    const bool in_corner = fi.box.max.x < -48 + leg + 1e-3 && fi.box.max.y < -28 + leg + 1e-3;
    if (std::abs(fi.box.max.z - top) < 1e-3 && fi.primary.normal.z > 0.99) ++grid_tops;
    if (!in_corner) continue;
    ++triangle_faces;  // its top and its diagonal side
    EXPECT_EQ(*s.inner.type[f], FaceType::kInnerProtrusion) << s.Describe(f);
  }
  EXPECT_EQ(triangle_faces, 2);
  EXPECT_GE(grid_tops, 2);  // the grid's top and the triangle's, apart
}

}  // namespace
}  // namespace shellseg
