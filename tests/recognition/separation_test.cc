// Stage 4.1 on its own (core/separation.h): the side each face gets and the parting
// line, against the generator's labels and on a hand-built box shell. Later stages can
// move faces (4.4.3.1 turns outer faces into transition faces), so these are the
// separation's own answers, read before any later stage runs.
#include "core/separation.h"

#include <BRepBndLib.hxx>
#include <BRepAlgoAPI_Cut.hxx>
#include <BRepAlgoAPI_Fuse.hxx>
#include <BRepBuilderAPI_Transform.hxx>
#include <BRepFilletAPI_MakeFillet.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <Bnd_Box.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>

#include <cmath>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "gtest/gtest.h"
#include "tests/gen/families_outlines.h"
#include "tests/recognition/stage_fixture.h"

namespace shellseg {
namespace {

using stage_test::PartSpec;
using stage_test::StagedPart;

// Every edge of the parting line separates a face separated to the inner side from one
// separated to the outer side (4.1.5: the parting line is a loop of transition edges).
void ExpectPartingLineJoinsInnerAndOuter(const StagedPart& s) {
  for (int e : s.sep.parting_line) {
    const EdgeInfo& ei = s.model->edge(e);
    ASSERT_GE(ei.face1, 0) << "parting-line edge " << e << " is a free edge";
    const std::set<Side> sides = {s.sep.side[ei.face0], s.sep.side[ei.face1]};
    EXPECT_EQ(sides, (std::set<Side>{Side::kInner, Side::kOuter}))
        << "parting-line edge " << e << " between faces " << ei.face0 << " and " << ei.face1;
  }
  // The parting line is one of the loops, and its edges are transition edges.
  ASSERT_GE(s.sep.parting_loop, 0);
  ASSERT_LT(s.sep.parting_loop, static_cast<int>(s.sep.loops.size()));
  EXPECT_EQ(s.sep.parting_line, s.sep.loops[s.sep.parting_loop]);
  const std::set<int> transition_edges(s.sep.transition_edges.begin(),
                                       s.sep.transition_edges.end());
  for (int e : s.sep.parting_line) EXPECT_TRUE(transition_edges.count(e)) << "edge " << e;
}

// Against the labels: a face labelled THROUGH_HOLE is a through-hole face (side and
// candidate, 4.1.2); every other face is on the side of its label's types. Returns the
// number of faces labelled THROUGH_HOLE.
int ExpectSidesMatchLabels(const StagedPart& s) {
  int through = 0;
  EXPECT_TRUE(s.HasLabels());
  for (int f = 0; f < s.FaceCount(); ++f) {
    const gen::FaceLabel& label = s.labeled.faces[f];
    if (stage_test::Accepts(label, FaceType::kThroughHole)) {
      ++through;
      EXPECT_EQ(s.sep.side[f], Side::kThroughHole) << s.Describe(f);
      EXPECT_EQ(s.sep.candidate[f], Candidate::kThroughHole) << s.Describe(f);
      continue;
    }
    const std::set<Side> sides = stage_test::SidesOf(label);
    EXPECT_TRUE(sides.count(s.sep.side[f]))
        << s.Describe(f) << ": separated to " << SideName(s.sep.side[f]);
    // No face outside a hole is taken for one.
    EXPECT_NE(s.sep.candidate[f], Candidate::kThroughHole) << s.Describe(f);
  }
  return through;
}

struct SeparationCase {
  PartSpec part;
  bool has_through_holes = false;  // the generator cut holes through this part
};
void PrintTo(const SeparationCase& c, std::ostream* os) { *os << SpecName(c.part); }

class SeparationOnGeneratedPart : public ::testing::TestWithParam<SeparationCase> {};

TEST_P(SeparationOnGeneratedPart, SidesMatchLabelsAndPartingLineIsClosed) {
  const PartSpec& spec = GetParam().part;
  auto staged = stage_test::RunGenerated(spec.family, spec.variant, spec.seed);
  ASSERT_TRUE(staged.ok()) << staged.status();
  const StagedPart& s = **staged;
  const int through = ExpectSidesMatchLabels(s);
  if (GetParam().has_through_holes) {
    EXPECT_GT(through, 0) << s.labeled.name << ": the part was meant to have through holes";
  }
  // Each of these parts has one rim all round its opening: one closed parting line.
  EXPECT_FALSE(s.sep.parting_line.empty()) << s.labeled.name;
  EXPECT_TRUE(s.sep.parting_line_closed) << s.labeled.name;
  ExpectPartingLineJoinsInnerAndOuter(s);
}

// A plain drafted, filleted open box; screw holes through flange tabs (THROUGH_HOLE);
// round holes through the bottom; a stepped rim (the step's faces are inner: TRANSITION);
// cable notches through a wall, one down to the floor (the parting line dips along it);
// a sunken bottom crossed by a rib; a shell with curved walls.
INSTANTIATE_TEST_SUITE_P(
    Parts, SeparationOnGeneratedPart,
    ::testing::Values(SeparationCase{{"open_box", 0, 1}}, SeparationCase{{"flange", 1, 7}, true},
                      SeparationCase{{"through_holes", 1, 1}, true},
                      SeparationCase{{"rim_step", 0, 1}}, SeparationCase{{"rim_details", 1, 7}},
                      SeparationCase{{"concave_bottom", 0, 7}}, SeparationCase{{"curved", 1, 1}}),
    [](const ::testing::TestParamInfo<SeparationCase>& info) { return SpecName(info.param.part); });

// U (C) footprints drafted at most ε: the notch between the arms is cut through the
// whole height, and its walls, leaning down within the draft allowance (Region I),
// see each other across it (C2 true, 4.1.1 (3)). They see nothing below them: the
// outer skin, on the outer side, with the parting line along the rim all round.
TEST(SeparationOnUOutline, NotchWallsDraftedWithinEpsilonAreOuter) {
  const Params defaults;
  int parts = 0;
  for (uint32_t seed = 1; seed <= 60 && parts < 3; ++seed) {
    const gen::OutlinesPlan plan = gen::PlanOutlines(/*variant=*/1, seed);
    ASSERT_EQ(plan.kind, gen::OutlineKind::kU);
    if (plan.draft_deg > defaults.draft_angle_deg) continue;
    ++parts;
    auto staged = stage_test::RunGenerated("outlines", 1, seed);
    ASSERT_TRUE(staged.ok()) << staged.status();
    const StagedPart& s = **staged;
    ExpectSidesMatchLabels(s);
    EXPECT_TRUE(s.sep.parting_line_closed) << s.labeled.name;
    ExpectPartingLineJoinsInnerAndOuter(s);
  }
  EXPECT_EQ(parts, 3) << "fewer U outlines drafted within ε than expected in 60 seeds";
}

// A rectangular tube open at both ends on a foot collar plate, slit down one end wall
// through tube and plate (compartments variant 2, the corpus' Shapr3D connector housing).
// The slit's sides join the collar top to the bore's candidate inner group, which passes
// 4.1.4; the collar top is a ledge outside the outer skin (the tube's outside stands on
// it, its free edges drop onto the plate's rim) and goes to the outer side
// (core/separation.cc LedgesOutsideTheOuterSkin). The parting line then runs round the
// rim, down the slit and round the bore's foot: one closed loop whose edges all join the
// two sides; the bore walls are on it only at their foot and are no transition faces
// (core/transition.cc MeetsPartingLineOnlyAtItsFoot), the slit's sides are. Seed 18 rounds
// the tube's corners with blends larger than the tube's flat sides are long: the collar top
// meets those convex blends along concave edges (the foot of the wall's rounded corners,
// not rounded free edges of its own), and read as free edges they left too little of its
// boundary for the wall to stand on; the tube's end beside the slit then passed for a rim
// riser between the collar top and the rim.
TEST(SeparationOnSlottedTube, CollarTopIsALedgeOutsideTheOuterSkin) {
  for (uint32_t seed : {1u, 3u, 7u, 18u}) {
    auto staged = stage_test::RunGenerated("compartments", 2, seed);
    ASSERT_TRUE(staged.ok()) << staged.status();
    const StagedPart& s = **staged;
    ExpectSidesMatchLabels(s);
    const std::vector<int> collar_top = stage_test::FacesWithOriginPrefix(s.labeled, "collar top");
    ASSERT_EQ(collar_top.size(), 1u) << s.labeled.name;
    EXPECT_EQ(s.sep.side[collar_top[0]], Side::kOuter) << s.Describe(collar_top[0]);
    EXPECT_TRUE(s.sep.parting_line_closed) << s.labeled.name;
    ExpectPartingLineJoinsInnerAndOuter(s);
    const std::vector<int> bore = stage_test::FacesWithOriginPrefix(s.labeled, "bore wall");
    ASSERT_GE(bore.size(), 4u);
    for (int f : bore) EXPECT_FALSE(s.transition.is_transition[f]) << s.Describe(f);
    const std::vector<int> slit = stage_test::FacesWithOriginPrefix(s.labeled, "slit side");
    ASSERT_EQ(slit.size(), 2u);
    for (int f : slit) EXPECT_TRUE(s.transition.is_transition[f]) << s.Describe(f);
  }
}

// The same situation where the generator's slit lies on the samples' line: seeds whose
// bore end wall facing the slit has every sample on the slit's line (seeds 9-11, 14). Its
// Max(n_b) line escapes through the slit, and before 4.1.1 read that as a view out only
// through a gap (core/separation.cc C2Hits) the wall was a candidate outer wall, the
// tube's outside behind it inner, and the part read inside out.
TEST(SeparationOnSlottedTube, BoreWallFacingTheSlitIsNoOuterWall) {
  for (uint32_t seed : {9u, 10u, 11u, 14u}) {
    auto staged = stage_test::RunGenerated("compartments", 2, seed);
    ASSERT_TRUE(staged.ok()) << staged.status();
    const StagedPart& s = **staged;
    ExpectSidesMatchLabels(s);
    for (int f : stage_test::FacesWithOriginPrefix(s.labeled, "bore wall")) {
      EXPECT_NE(s.sep.candidate[f], Candidate::kWall) << s.Describe(f);
    }
    EXPECT_TRUE(s.sep.parting_line_closed) << s.labeled.name;
    ExpectPartingLineJoinsInnerAndOuter(s);
  }
}

// The corpus' Shapr3D connector housing remodelled (stage_fixture.h SlottedHousing): a
// stepped bore (a pocket over a narrower slot), a slit narrower than the slot down the
// +X end, rounded tube corners and collar top edges. The bore's -X end wall sees out
// through the slit only (4.1.1: no candidate wall), so the tube's -X outside, with that
// wall behind it, is the outer skin by what it sees; the +X end beside the slit (the end
// of the thick side walls below the pocket, solid behind it) is outer skin as the side
// it is rounded onto; the collar top is a ledge outside the skin though its free edges
// are rounded. Every plane's side follows from where it lies, every blend is outer.
TEST(SeparationOnSlottedHousing, TubeOutsideIsOuterAndThePartingLineRunsDownTheSlit) {
  const stage_test::SlottedHousingDims d;
  auto staged = stage_test::RunSlottedHousing(d);
  ASSERT_TRUE(staged.ok()) << staged.status();
  const StagedPart& s = **staged;
  const double tol = 1e-3;
  int outer_checked = 0, inner_checked = 0, bore_end = -1, tube_end = -1;
  for (int f = 0; f < s.FaceCount(); ++f) {
    const FaceInfo& fi = s.model->face(f);
    const Vec3& n = fi.primary.normal;
    const Vec3& p = fi.primary.point;
    std::optional<Side> want;
    if (s.fillets.IsFillet(f)) {
      want = Side::kOuter;  // tube corner rounds and collar top rounds
    } else if (std::abs(n.z) > 0.99) {
      if (std::abs(p.z - d.height) < tol || std::abs(p.z - d.ledge_z) < tol) want = Side::kInner;
      if (std::abs(p.z - d.collar_top) < tol || std::abs(p.z) < tol) want = Side::kOuter;
    } else if (std::abs(n.x) > 0.99) {
      if (std::abs(p.x) > d.tube_hx - tol) want = Side::kOuter;
      if (std::abs(std::abs(p.x) - d.bore_hx) < tol) want = Side::kInner;
      if (std::abs(p.x + d.bore_hx) < tol) bore_end = f;
      if (std::abs(p.x + d.tube_hx) < tol) tube_end = f;
    } else if (std::abs(n.y) > 0.99) {
      if (std::abs(p.y) > d.tube_hy - tol) want = Side::kOuter;
      if (std::abs(p.y) < d.pocket_hy + tol) want = Side::kInner;
    }
    ASSERT_TRUE(want.has_value()) << "face " << f << " is none of the housing's faces";
    EXPECT_EQ(s.sep.side[f], *want) << "face " << f << " at (" << p.x << ", " << p.y << ", "
                                    << p.z << ") normal (" << n.x << ", " << n.y << ", " << n.z
                                    << ")";
    (*want == Side::kOuter ? outer_checked : inner_checked)++;
  }
  EXPECT_GE(outer_checked, 15);
  EXPECT_GE(inner_checked, 10);
  ASSERT_GE(bore_end, 0);
  ASSERT_GE(tube_end, 0);
  EXPECT_NE(s.sep.candidate[bore_end], Candidate::kWall) << "bore's -X end wall, face " << bore_end;
  EXPECT_EQ(s.sep.candidate[tube_end], Candidate::kWall) << "tube's -X outside, face " << tube_end;
  EXPECT_TRUE(s.sep.parting_line_closed);
  ExpectPartingLineJoinsInnerAndOuter(s);
}

// The hand-built box shell: every face's side known from where it lies; the parting
// line is the rim's outer edge loop, 4 edges, closed.
TEST(SeparationOnBoxShell, SidesAndPartingLine) {
  const stage_test::BoxShellDims dims;
  auto staged = stage_test::RunStages(stage_test::BoxShell(dims));
  ASSERT_TRUE(staged.ok()) << staged.status();
  const StagedPart& s = **staged;
  ASSERT_EQ(s.FaceCount(), 11);
  int rim = -1;
  for (int f = 0; f < s.FaceCount(); ++f) {
    const std::optional<FaceType> type = stage_test::BoxShellFaceType(*s.model, f, dims);
    ASSERT_TRUE(type.has_value()) << "face " << f << " is none of the box shell's faces";
    EXPECT_EQ(s.sep.side[f], SideOf(*type)) << "face " << f << " (" << FaceTypeName(*type) << ")";
    if (*type == FaceType::kTransition) rim = f;
  }
  ASSERT_GE(rim, 0);
  ASSERT_EQ(s.sep.parting_line.size(), 4u);
  EXPECT_TRUE(s.sep.parting_line_closed);
  // The rim's outer edges: each joins the rim to an outer wall.
  for (int e : s.sep.parting_line) {
    const EdgeInfo& ei = s.model->edge(e);
    ASSERT_TRUE(ei.face0 == rim || ei.face1 == rim) << "edge " << e << " is not on the rim";
    EXPECT_EQ(stage_test::BoxShellFaceType(*s.model, ei.Other(rim), dims), FaceType::kOuterWall)
        << "edge " << e;
  }
  ExpectPartingLineJoinsInnerAndOuter(s);
}

// The box shell with its rim's outer edges rounded by a blend larger than r_max (here
// r_max is set below the blend's radius, so no fillet is recognized): the rim meets the
// round tangentially, and that join without a fillet must still bound the inner side
// (4.1.3 (3)); otherwise the outer skin and the inner side make one group.
TEST(SeparationOnBoxShell, RimRoundAboveRmaxStillSplitsInnerFromOuter) {
  stage_test::BoxShellDims dims;
  dims.thickness = 4;
  const TopoDS_Shape box = stage_test::BoxShell(dims);
  BRepFilletAPI_MakeFillet round(box);
  for (TopExp_Explorer ex(box, TopAbs_EDGE); ex.More(); ex.Next()) {
    // The rim's outer loop: edges at the top, on the outer skin's planes.
    const TopoDS_Edge& e = TopoDS::Edge(ex.Current());
    Bnd_Box b;
    BRepBndLib::Add(e, b);
    double x0, y0, z0, x1, y1, z1;
    b.Get(x0, y0, z0, x1, y1, z1);
    const bool top = z0 > dims.height - 1e-6;
    const bool outer = (std::max({std::abs(x0), std::abs(x1)}) > dims.length / 2 - 1e-6 &&
                        std::abs(x1 - x0) < 1e-6) ||
                       (std::max({std::abs(y0), std::abs(y1)}) > dims.width / 2 - 1e-6 &&
                        std::abs(y1 - y0) < 1e-6);
    if (top && outer) round.Add(1.5, e);
  }
  const TopoDS_Shape part = round.Shape();
  Params params;
  params.fillet_max_radius_mm = 1.0;
  auto staged = stage_test::RunStages(part, params);
  ASSERT_TRUE(staged.ok()) << staged.status();
  const StagedPart& s = **staged;
  int rounds = 0;
  for (int f = 0; f < s.FaceCount(); ++f) {
    const std::optional<FaceType> type = stage_test::BoxShellFaceType(*s.model, f, dims);
    if (!type.has_value()) {
      ++rounds;  // the rim round's pieces (cylinders and corner patches): either side
      EXPECT_FALSE(s.fillets.IsFillet(f)) << "face " << f << " is no fillet under r_max = 1";
      continue;
    }
    EXPECT_EQ(s.sep.side[f], SideOf(*type)) << "face " << f << " (" << FaceTypeName(*type) << ")";
  }
  EXPECT_GE(rounds, 4);
  EXPECT_FALSE(s.sep.parting_line.empty());
  EXPECT_TRUE(s.sep.parting_line_closed);
}

// The box shell with a round hole through its bottom: the hole's cylinder is a
// through-hole face (4.1.2), the bottoms keep their sides around it.
TEST(SeparationOnBoxShell, HoleThroughTheBottom) {
  const stage_test::BoxShellDims dims;
  const TopoDS_Shape part =
      BRepAlgoAPI_Cut(stage_test::BoxShell(dims),
                      stage_test::VerticalCylinder(10, 5, 4, -1, dims.thickness + 2))
          .Shape();
  auto staged = stage_test::RunStages(part);
  ASSERT_TRUE(staged.ok()) << staged.status();
  const StagedPart& s = **staged;
  int holes = 0;
  for (int f = 0; f < s.FaceCount(); ++f) {
    if (s.model->face(f).surface == SurfaceKind::kCylinder) {
      ++holes;
      EXPECT_EQ(s.sep.side[f], Side::kThroughHole) << "hole face " << f;
      EXPECT_EQ(s.sep.candidate[f], Candidate::kThroughHole) << "hole face " << f;
      continue;
    }
    const std::optional<FaceType> type = stage_test::BoxShellFaceType(*s.model, f, dims);
    ASSERT_TRUE(type.has_value()) << "face " << f;
    EXPECT_EQ(s.sep.side[f], SideOf(*type)) << "face " << f << " (" << FaceTypeName(*type) << ")";
  }
  EXPECT_GE(holes, 1);
  EXPECT_TRUE(s.sep.parting_line_closed);
}

// EdgeLoops on the box shell's rim: the rim's outer and inner edge loops are two
// closed loops of 4 edges each (they share no vertex).
TEST(SeparationOnBoxShell, EdgeLoopsOfTheRim) {
  const stage_test::BoxShellDims dims;
  auto staged = stage_test::RunStages(stage_test::BoxShell(dims));
  ASSERT_TRUE(staged.ok()) << staged.status();
  const StagedPart& s = **staged;
  int rim = -1;
  for (int f = 0; f < s.FaceCount(); ++f) {
    if (stage_test::BoxShellFaceType(*s.model, f, dims) == FaceType::kTransition) rim = f;
  }
  ASSERT_GE(rim, 0);
  std::vector<bool> closed;
  const std::vector<std::vector<int>> loops =
      EdgeLoops(*s.model, s.model->face(rim).edges, &closed);
  ASSERT_EQ(loops.size(), 2u);
  ASSERT_EQ(closed.size(), 2u);
  for (size_t i = 0; i < loops.size(); ++i) {
    EXPECT_EQ(loops[i].size(), 4u);
    EXPECT_TRUE(closed[i]);
  }
}

// A solid with no cavity (a bolt: head on a shank, as assemblies carry them) has no
// inner side, wherever it stands. No candidate transition edge splits it, so it is one
// group; its up-facing area open to the sky equals its candidate outer area below, and
// before 4.1.4 (2) refused to make a whole part's one group inner, the tie went either
// way with the tessellation: the same bolt read inner at one place and outer at another
// (CAx-IF as1, "tu" export, solids 3 and 5).
TEST(SeparationOnASolidWithNoCavity, EveryFaceIsOuterWhereverItStands) {
  const TopoDS_Shape shank = BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(0, 0, -4), gp_Dir(0, 0, 1)), 5, 34).Shape();
  const TopoDS_Shape head = BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(0, 0, 30), gp_Dir(0, 0, 1)), 7.5, 3).Shape();
  const TopoDS_Shape bolt = BRepAlgoAPI_Fuse(shank, head).Shape();
  int runs = 0;
  for (const gp_Vec& at : {gp_Vec(0, 0, 0), gp_Vec(25, 75, 0), gp_Vec(47.5, 62, 0), gp_Vec(-13.3, 7.1, 2.9),
                           gp_Vec(101.7, -58.2, 0)}) {
    gp_Trsf move;
    move.SetTranslation(at);
    const TopoDS_Shape placed = BRepBuilderAPI_Transform(bolt, move, /*copy=*/true).Shape();
    for (bool auto_opening : {false, true}) {
      Params params;
      params.auto_opening_direction = auto_opening;
      auto staged = stage_test::RunStages(placed, params);
      ASSERT_TRUE(staged.ok()) << staged.status();
      const StagedPart& s = **staged;
      ++runs;
      for (int f = 0; f < s.FaceCount(); ++f) {
        EXPECT_EQ(s.sep.side[f], Side::kOuter)
            << "face " << f << " at (" << at.X() << ", " << at.Y() << ", " << at.Z()
            << "), automatic opening " << auto_opening;
      }
      EXPECT_TRUE(s.sep.parting_line.empty());
    }
  }
  EXPECT_EQ(runs, 10);
}

// A lid that is a plate with a lip along one edge (the fw16 enclosure lid, FreeCAD) has
// no cavity by 4.1.2 (1): neither the plate's top nor the lip's inside looks at itself.
// Two blind pockets in the lip's inside are cut off from the rest by transition edges,
// so the part is no longer one group, and the rest, plate and underside together, then
// passed 4.1.4 as inner (its open top outweighs its underside by the lip's top): the
// whole lid read INNER_PROTRUSION. The group holding the part's underside, seen from
// below (4.1.1), is its outside.
TEST(SeparationOnALippedPlate, TheGroupHoldingTheUndersideIsNotInner) {
  const double t = 0.8;
  TopoDS_Shape lid = BRepAlgoAPI_Fuse(BRepPrimAPI_MakeBox(gp_Pnt(0, 0, 0), 85, 34, t).Shape(),
                                      BRepPrimAPI_MakeBox(gp_Pnt(0, 31, 0), 85, 3, 6.7).Shape())
                         .Shape();
  {
    // A 45° chamfer, 0.5 mm, along the plate's free bottom edge (y = 0): the underside is
    // then smaller than the plate's top and the lip's top together, as on the fw16 lid.
    const double half = 0.5 / std::sqrt(2.0);
    gp_Trsf turn;
    turn.SetRotation(gp_Ax1(gp_Pnt(0, 0, 0), gp_Dir(1, 0, 0)), M_PI / 4);
    const TopoDS_Shape wedge = BRepBuilderAPI_Transform(
        BRepPrimAPI_MakeBox(gp_Pnt(-1, -half, -half), 87, 2 * half, 2 * half).Shape(), turn,
        /*copy=*/true).Shape();
    lid = BRepAlgoAPI_Cut(lid, wedge).Shape();
  }
  for (double x : {30.0, 64.0}) {
    // Blind round pockets, 1.75 deep, in the lip's inside face (y = 31).
    const TopoDS_Shape pocket =
        BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(x, 31 - 1e-3, 3.35), gp_Dir(0, 1, 0)), 1.75, 1.75)
            .Shape();
    lid = BRepAlgoAPI_Cut(lid, pocket).Shape();
  }
  Params params;
  params.auto_opening_direction = false;  // the lip rises along +Z, the default opening
  auto staged = stage_test::RunStages(lid, params);
  ASSERT_TRUE(staged.ok()) << staged.status();
  const StagedPart& s = **staged;
  int down = 0, inner = 0;
  for (int f = 0; f < s.FaceCount(); ++f) {
    if (s.sep.side[f] == Side::kInner) ++inner;
    if (s.model->face(f).primary.theta_deg < 179.0) continue;
    ++down;
    EXPECT_NE(s.sep.side[f], Side::kInner) << "underside face " << f;
  }
  EXPECT_GE(down, 1);
  EXPECT_LT(inner, s.FaceCount() / 2);
}

}  // namespace
}  // namespace shellseg
