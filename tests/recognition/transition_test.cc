// Stage 4.2 on its own (core/transition.h): the transition type and the transition
// faces, against the generator's labels (one part of each transition type, and the
// cable notches of rim_details) and on a hand-built box shell.
#include "core/transition.h"

#include <BRepAdaptor_Curve.hxx>
#include <BRepAlgoAPI_Cut.hxx>
#include <BRepAlgoAPI_Fuse.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakePolygon.hxx>
#include <BRepFilletAPI_MakeFillet.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRepPrimAPI_MakeRevol.hxx>
#include <BRepPrimAPI_MakeSphere.hxx>
#include <ShapeUpgrade_UnifySameDomain.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <gp_Ax1.hxx>

#include <cmath>
#include <string>
#include <vector>

#include "gtest/gtest.h"
#include "tests/recognition/stage_fixture.h"

namespace shellseg {
namespace {

using stage_test::PartSpec;
using stage_test::StagedPart;

// Whether the stages made f a transition face: 4.2 itself (the rim, or a large opening's
// lining), or 4.4.3.1 (the step type is settled in the outer stage, which turns outer
// faces of a step into transition faces).
bool FlaggedTransition(const StagedPart& s, int f) {
  if (s.sep.side[f] == Side::kInner && s.transition.is_transition[f]) return true;
  if (s.transition.is_opening[f]) return true;  // a large opening's lining, either side
  return s.outer.type[f] == FaceType::kTransition;
}

// Every face labelled TRANSITION only is a transition face; no face whose label
// excludes TRANSITION is one. Returns the number of TRANSITION-only faces.
int ExpectTransitionFacesMatchLabels(const StagedPart& s) {
  EXPECT_TRUE(s.HasLabels());
  EXPECT_EQ(s.transition.is_transition.size(), static_cast<size_t>(s.FaceCount()));
  int transition_only = 0;
  for (int f = 0; f < s.FaceCount(); ++f) {
    const gen::FaceLabel& label = s.labeled.faces[f];
    if (stage_test::OnlyAccepts(label, FaceType::kTransition)) {
      ++transition_only;
      EXPECT_TRUE(FlaggedTransition(s, f)) << s.Describe(f) << " is not a transition face";
    } else if (!stage_test::Accepts(label, FaceType::kTransition)) {
      EXPECT_FALSE(FlaggedTransition(s, f)) << s.Describe(f) << " was made a transition face";
    }
  }
  return transition_only;
}

struct TransitionCase {
  PartSpec part;
  TransitionType expected;  // what the generator built (checked against its label too)
};
void PrintTo(const TransitionCase& c, std::ostream* os) { *os << SpecName(c.part); }

class TransitionOnGeneratedPart : public ::testing::TestWithParam<TransitionCase> {};

TEST_P(TransitionOnGeneratedPart, TypeAndFacesMatchLabels) {
  const PartSpec& spec = GetParam().part;
  auto staged = stage_test::RunGenerated(spec.family, spec.variant, spec.seed);
  ASSERT_TRUE(staged.ok()) << staged.status();
  const StagedPart& s = **staged;
  // The case list names the type each family is for; the label must agree, so a
  // generator change cannot silently turn this into a test of another type.
  ASSERT_EQ(s.labeled.transition, GetParam().expected) << s.labeled.name;
  EXPECT_EQ(s.PartTransition(), s.labeled.transition)
      << s.labeled.name << ": got " << TransitionTypeName(s.PartTransition()) << ", labelled "
      << TransitionTypeName(s.labeled.transition);
  // The ridge and open-step types come from 4.2 itself, never from 4.4.3.1.
  if (GetParam().expected != TransitionType::kStep) {
    EXPECT_EQ(s.transition.type, GetParam().expected) << s.labeled.name;
  }
  EXPECT_GT(ExpectTransitionFacesMatchLabels(s), 0) << s.labeled.name;
}

INSTANTIATE_TEST_SUITE_P(
    Parts, TransitionOnGeneratedPart,
    ::testing::Values(TransitionCase{{"open_box", 0, 1}, TransitionType::kSimple},
                      TransitionCase{{"rim_step", 0, 1}, TransitionType::kStep},
                      TransitionCase{{"rim_open_step", 0, 1}, TransitionType::kOpenStep},
                      // The tongues end on the flat inner walls, not in the corner rounds:
                      // those walls meet the lowered rim beyond the tongues' ends (4.2.1 (b)).
                      TransitionCase{{"rim_open_step", 0, 41}, TransitionType::kOpenStep},
                      TransitionCase{{"rim_open_step", 1, 41}, TransitionType::kOpenStep},
                      // The tongues' ends cut their risers' corner rounds down to slivers
                      // too thin to be read as fillets, ringed by the riser, the tongue's
                      // end and the lower rim: the transition's as the rounds are (4.2.4).
                      TransitionCase{{"rim_open_step", 0, 19}, TransitionType::kOpenStep},
                      TransitionCase{{"rim_extruded_ridge", 2, 7}, TransitionType::kExtrudedRidge},
                      TransitionCase{{"rim_depressed_ridge", 3, 1},
                                     TransitionType::kDepressedRidge},
                      // Linings of openings above l_max (4.1.5 (c)): a ball hole with a
                      // collar and U-slot buttons; windows in the bottom and side walls.
                      TransitionCase{{"large_openings", 1, 7}, TransitionType::kSimple},
                      TransitionCase{{"large_openings", 3, 1}, TransitionType::kSimple},
                      TransitionCase{{"large_openings", 0, 21}, TransitionType::kSimple},
                      // Screw bosses merged into the inner corners, their tops a wall
                      // thickness below the rim: the corner rounds' strips above them
                      // face the cavity between the rim and a ledge, as a step's riser,
                      // and run a tenth of the rim, but they run on into the inner walls
                      // that go down to the floor; no step (Fig. 2b), the rim is SIMPLE.
                      TransitionCase{{"wall_features", 0, 17}, TransitionType::kSimple}),
    [](const ::testing::TestParamInfo<TransitionCase>& info) { return SpecName(info.param.part); });

// rim_details: cable notches cut down through a wall from the rim. A notch is neither a
// step (its sides are a wall thickness long, not a riser along the rim) nor a groove:
// the rim stays SIMPLE, and the notch's sides and floor cross the wall from the inner
// skin to the outer one, so they are transition faces (4.2). Variant 0: the notches end
// above the floor (their floors are transition faces); variant 1: one notch runs down
// to the floor, whose floor is the inner bottom and no transition face; variant 2:
// notches on a chamfered rim (outer chamfer, rim top and inner chamfer are all the rim,
// TRANSITION, as rim fillets are, 4.2.4).
struct NotchCase {
  PartSpec part;
  bool notch_to_floor;  // one notch runs down to the floor (odd variants)
  bool chamfered_rim;   // chamfers instead of rim fillets (variants 2, 3 mod 4)
};
void PrintTo(const NotchCase& c, std::ostream* os) { *os << SpecName(c.part); }

class TransitionOnNotchedRim : public ::testing::TestWithParam<NotchCase> {};

TEST_P(TransitionOnNotchedRim, SimpleWithNotchFacesAsTransition) {
  const PartSpec& spec = GetParam().part;
  auto staged = stage_test::RunGenerated(spec.family, spec.variant, spec.seed);
  ASSERT_TRUE(staged.ok()) << staged.status();
  const StagedPart& s = **staged;
  ASSERT_EQ(s.labeled.transition, TransitionType::kSimple);
  EXPECT_EQ(s.transition.type, TransitionType::kSimple) << s.labeled.name;
  EXPECT_FALSE(s.outer.step_transition) << s.labeled.name << ": a notch was read as a step";
  EXPECT_EQ(s.PartTransition(), TransitionType::kSimple);
  ExpectTransitionFacesMatchLabels(s);
  const std::vector<int> sides = stage_test::FacesWithOriginPrefix(s.labeled, "notch side");
  ASSERT_FALSE(sides.empty()) << s.labeled.name << " has no notch";
  for (int f : sides) EXPECT_TRUE(s.transition.is_transition[f]) << s.Describe(f);
  const std::vector<int> floors = stage_test::FacesWithOriginPrefix(s.labeled, "notch floor");
  const std::vector<int> to_floor =
      stage_test::FacesWithOriginPrefix(s.labeled, "inner bottom (through the notch)");
  // Even variants have only notches ending above the floor; odd ones one to the floor.
  if (GetParam().notch_to_floor) {
    EXPECT_FALSE(to_floor.empty()) << s.labeled.name;
  } else {
    EXPECT_FALSE(floors.empty()) << s.labeled.name;
    EXPECT_TRUE(to_floor.empty()) << s.labeled.name;
  }
  for (int f : floors) EXPECT_TRUE(s.transition.is_transition[f]) << s.Describe(f);
  const std::vector<int> chamfers = stage_test::FacesWithOriginPrefix(s.labeled, "rim chamfer");
  EXPECT_EQ(!chamfers.empty(), GetParam().chamfered_rim) << s.labeled.name;
  for (int f : chamfers) EXPECT_TRUE(s.transition.is_transition[f]) << s.Describe(f);
  for (int f : to_floor) EXPECT_FALSE(s.transition.is_transition[f]) << s.Describe(f);
}

INSTANTIATE_TEST_SUITE_P(Parts, TransitionOnNotchedRim,
                         ::testing::Values(NotchCase{{"rim_details", 0, 7}, false, false},
                                           NotchCase{{"rim_details", 1, 7}, true, false},
                                           NotchCase{{"rim_details", 2, 7}, false, true}),
                         [](const ::testing::TestParamInfo<NotchCase>& info) {
                           return SpecName(info.param.part);
                         });

// The hand-built box shell: a flat rim is a simple transition (4.2.4) and the rim is
// its only transition face.
TEST(TransitionOnBoxShell, FlatRimIsSimpleAndTheOnlyTransitionFace) {
  const stage_test::BoxShellDims dims;
  auto staged = stage_test::RunStages(stage_test::BoxShell(dims));
  ASSERT_TRUE(staged.ok()) << staged.status();
  const StagedPart& s = **staged;
  EXPECT_EQ(s.transition.type, TransitionType::kSimple);
  EXPECT_FALSE(s.outer.step_transition);
  int transition_faces = 0;
  for (int f = 0; f < s.FaceCount(); ++f) {
    const std::optional<FaceType> type = stage_test::BoxShellFaceType(*s.model, f, dims);
    ASSERT_TRUE(type.has_value()) << "face " << f;
    EXPECT_EQ(s.transition.is_transition[f], *type == FaceType::kTransition)
        << "face " << f << " (" << FaceTypeName(*type) << ")";
    transition_faces += s.transition.is_transition[f] ? 1 : 0;
  }
  EXPECT_EQ(transition_faces, 1);
}

// A shallow tray with no wall on its -X side (the corpus' trackpad base): there the floor
// runs out to the outer skin, so by 4.2's adjacency it would be a transition face and the
// rim zone would sweep it in. It is the floor: INNER_BOTTOM, and the inner walls it
// meets stay INNER_WALL; the rim tops of the three walls are the transition.
TEST(TransitionOnBoxShell, TrayOpenOnOneSideKeepsItsFloor) {
  stage_test::BoxShellDims dims;
  dims.height = 12;
  const TopoDS_Shape open_side =
      BRepPrimAPI_MakeBox(gp_Pnt(-dims.length, -dims.width, dims.thickness),
                          gp_Pnt(-dims.length / 2 + dims.thickness + 1, dims.width,
                                 dims.height + 1))
          .Shape();
  // As a CAD system leaves it: the floor one face out to the open edge.
  ShapeUpgrade_UnifySameDomain unify(
      BRepAlgoAPI_Cut(stage_test::BoxShell(dims), open_side).Shape(), true, true, true);
  unify.Build();
  const TopoDS_Shape part = unify.Shape();
  // Read along +Z (this test is about 4.2, not about choosing the direction).
  Params params;
  params.auto_opening_direction = false;
  auto staged = stage_test::RunStages(part, params);
  ASSERT_TRUE(staged.ok()) << staged.status();
  const StagedPart& s = **staged;
  const std::vector<FaceType> types = s.CombinedTypes();
  int floors = 0, rims = 0;
  for (int f = 0; f < s.FaceCount(); ++f) {
    const FaceInfo& fi = s.model->face(f);
    if (fi.surface != SurfaceKind::kPlane || fi.primary.normal.z < 0.99) continue;
    if (std::abs(fi.centroid.z - dims.thickness) < 1e-3) {
      ++floors;
      EXPECT_EQ(types[f], FaceType::kInnerBottom) << "floor face " << f;
      EXPECT_FALSE(s.transition.is_transition[f]) << "floor face " << f;
    } else if (std::abs(fi.centroid.z - dims.height) < 1e-3) {
      ++rims;
      EXPECT_EQ(types[f], FaceType::kTransition) << "rim face " << f;
    }
  }
  EXPECT_EQ(floors, 1);
  EXPECT_GE(rims, 1);
  for (int f = 0; f < s.FaceCount(); ++f) {
    const FaceInfo& fi = s.model->face(f);
    const bool inner_wall = fi.surface == SurfaceKind::kPlane && std::abs(fi.primary.normal.z) < 1e-6 &&
                            fi.box.Size().z > dims.height - dims.thickness - 1e-3 &&
                            std::abs(std::abs(fi.centroid.y) - (dims.width / 2 - dims.thickness)) < 1e-3;
    if (inner_wall) {
      EXPECT_EQ(types[f], FaceType::kInnerWall) << "inner wall " << f;
    }
  }
}

// A box shell whose rim is raised on the inner half of the wall all round: the rim has
// two levels joined by a riser, the paper's step transition (Fig. 2b; the generator's
// rim_step is built the same way). The lower level, the riser and the upper level are
// all transition faces; the outer walls stay outer walls.
TEST(TransitionOnBoxShell, RaisedInnerHalfOfTheRimIsAStep) {
  stage_test::BoxShellDims dims;
  dims.thickness = 4;
  const double hx = dims.length / 2, hy = dims.width / 2, t = dims.thickness;
  const double step = 2;
  const TopoDS_Shape ring =
      BRepAlgoAPI_Cut(BRepPrimAPI_MakeBox(gp_Pnt(-hx + t / 2, -hy + t / 2, dims.height),
                                          gp_Pnt(hx - t / 2, hy - t / 2, dims.height + step))
                          .Shape(),
                      BRepPrimAPI_MakeBox(gp_Pnt(-hx + t, -hy + t, dims.height - 1),
                                          gp_Pnt(hx - t, hy - t, dims.height + step + 1))
                          .Shape())
          .Shape();
  // One face per plane: the ring's inner faces continue the inner walls.
  auto staged = stage_test::RunStages(
      stage_test::Unified(BRepAlgoAPI_Fuse(stage_test::BoxShell(dims), ring).Shape()));
  ASSERT_TRUE(staged.ok()) << staged.status();
  const StagedPart& s = **staged;
  EXPECT_EQ(s.PartTransition(), TransitionType::kStep)
      << "got " << TransitionTypeName(s.PartTransition());
  int levels = 0, risers = 0;
  for (int f = 0; f < s.FaceCount(); ++f) {
    const FaceInfo& fi = s.model->face(f);
    const Vec3& n = fi.primary.normal;
    if (n.z > 0.99 && fi.centroid.z > dims.height - 1e-6) {
      ++levels;
      EXPECT_TRUE(FlaggedTransition(s, f)) << "rim level face " << f << " z " << fi.centroid.z;
    } else if (std::abs(n.z) < 1e-6 && fi.box.min.z > dims.height - 1e-6) {
      // A vertical face wholly above the lower level: a riser (it faces away from the
      // cavity, across the lower level).
      ++risers;
      EXPECT_TRUE(FlaggedTransition(s, f)) << "riser face " << f;
    } else if (std::abs(n.z) < 1e-6 &&
               stage_test::BoxShellFaceType(*s.model, f, dims) == FaceType::kOuterWall) {
      EXPECT_FALSE(FlaggedTransition(s, f)) << "outer wall face " << f;
    }
  }
  EXPECT_EQ(levels, 2);
  EXPECT_EQ(risers, 4);
}


// Large through openings (perimeter above l_max, so no hole; 4.1.5 (c) keeps their loop
// of transition edges): the faces lining them join the inner skin to the outer one at a
// free edge of the shell, as the rim does, and are TRANSITION; the floor round them is
// still the inner bottom and the outer skin the outer bottom.
namespace opening_test {

TopoDS_Shape Box(double x0, double y0, double z0, double x1, double y1, double z1) {
  return BRepPrimAPI_MakeBox(gp_Pnt(x0, y0, z0), gp_Pnt(x1, y1, z1)).Shape();
}

// Faces of the part lying inside the plan rectangle [x0,x1]x[y0,y1] through the bottom
// (z below `z_top`) and standing up (the opening's sides and chamfers).
std::vector<int> SidesWithin(const Model& m, double x0, double y0, double x1, double y1,
                             double z_top) {
  std::vector<int> out;
  for (int f = 0; f < m.FaceCount(); ++f) {
    const Box3& b = m.face(f).box;
    if (b.min.x >= x0 - 1e-6 && b.max.x <= x1 + 1e-6 && b.min.y >= y0 - 1e-6 &&
        b.max.y <= y1 + 1e-6 && b.max.z <= z_top + 1e-6 &&
        m.face(f).primary.theta_deg > 10.0) {
      out.push_back(f);
    }
  }
  return out;
}

void ExpectFloorAndSkin(const StagedPart& s, const stage_test::BoxShellDims& d) {
  int floors = 0, skins = 0;
  for (int f = 0; f < s.FaceCount(); ++f) {
    const FaceInfo& fi = s.model->face(f);
    if (fi.primary.normal.z > 0.99 && std::abs(fi.centroid.z - d.thickness) < 1e-6) {
      ++floors;
      EXPECT_EQ(s.CombinedTypes()[f], FaceType::kInnerBottom) << "floor " << f;
    }
    if (fi.primary.normal.z < -0.99 && std::abs(fi.box.max.z) < 1e-6) {
      ++skins;
      EXPECT_EQ(s.CombinedTypes()[f], FaceType::kOuterBottom) << "outer bottom " << f;
    }
  }
  EXPECT_GE(floors, 1);
  EXPECT_GE(skins, 1);
}

}  // namespace opening_test

TEST(TransitionOnBoxShell, LargeWindowInTheBottomIsLinedWithTransitionFaces) {
  const stage_test::BoxShellDims dims;  // 100 x 60 x 40, 2 mm
  // 40 x 30 mm: perimeter 140 mm, above l_max.
  const TopoDS_Shape part =
      BRepAlgoAPI_Cut(stage_test::BoxShell(dims), opening_test::Box(-20, -15, -1, 20, 15, 5))
          .Shape();
  auto staged = stage_test::RunStages(part);
  ASSERT_TRUE(staged.ok()) << staged.status();
  const StagedPart& s = **staged;
  EXPECT_TRUE(s.holes.holes.empty());
  const std::vector<int> sides =
      opening_test::SidesWithin(*s.model, -20, -15, 20, 15, dims.thickness);
  ASSERT_EQ(sides.size(), 4u);
  for (int f : sides) {
    EXPECT_TRUE(s.transition.is_opening[f]) << "window side " << f;
    EXPECT_FALSE(s.transition.is_transition[f]) << "window side " << f << " is no rim face";
    EXPECT_EQ(s.CombinedTypes()[f], FaceType::kTransition) << "window side " << f;
  }
  opening_test::ExpectFloorAndSkin(s, dims);
  EXPECT_EQ(s.transition.type, TransitionType::kSimple);
  // Only the window's sides: the rim and the walls are not on that loop.
  int openings = 0;
  for (int f = 0; f < s.FaceCount(); ++f) openings += s.transition.is_opening[f] ? 1 : 0;
  EXPECT_EQ(openings, 4);
}

// A cantilever button: a U-shaped slot (1.5 mm wide) round a tongue of the floor. Both
// sides of the slot and its ends line the opening; the tongue is floor.
TEST(TransitionOnBoxShell, USlotRoundAButtonTongueIsLinedWithTransitionFaces) {
  const stage_test::BoxShellDims dims;
  const TopoDS_Shape u = BRepAlgoAPI_Cut(opening_test::Box(-16.5, -11.5, -1, 15, 11.5, 5),
                                         opening_test::Box(-15, -10, -2, 15, 10, 6))
                             .Shape();
  const TopoDS_Shape part = BRepAlgoAPI_Cut(stage_test::BoxShell(dims), u).Shape();
  auto staged = stage_test::RunStages(part);
  ASSERT_TRUE(staged.ok()) << staged.status();
  const StagedPart& s = **staged;
  const std::vector<int> sides =
      opening_test::SidesWithin(*s.model, -16.5, -11.5, 15, 11.5, dims.thickness);
  ASSERT_EQ(sides.size(), 8u);  // 3 outside, 3 on the tongue, 2 ends
  for (int f : sides) {
    EXPECT_EQ(s.CombinedTypes()[f], FaceType::kTransition) << "slot side " << f;
  }
  opening_test::ExpectFloorAndSkin(s, dims);
}

// The same window with its inner edge chamfered (45°, 1 mm): the chamfers belong to the
// opening (they span the thickness between its sides and the floor).
TEST(TransitionOnBoxShell, ChamferedInnerEdgeOfALargeWindowIsPartOfIt) {
  stage_test::BoxShellDims dims;
  dims.thickness = 3;
  TopoDS_Shape part =
      BRepAlgoAPI_Cut(stage_test::BoxShell(dims), opening_test::Box(-20, -15, -1, 20, 15, 5))
          .Shape();
  // The window's top edges: on the floor, inside the window's plan.
  const TopoDS_Shape chamfered = stage_test::ChamferEdges(
      part, 1.0, [&](double x0, double y0, double z0, double x1, double y1, double z1) {
        return std::abs(z0 - dims.thickness) < 1e-3 && std::abs(z1 - dims.thickness) < 1e-3 &&
               x0 > -21 && x1 < 21 && y0 > -16 && y1 < 16;
      });
  ASSERT_FALSE(chamfered.IsNull());
  auto staged = stage_test::RunStages(chamfered);
  ASSERT_TRUE(staged.ok()) << staged.status();
  const StagedPart& s = **staged;
  int chamfers = 0;
  for (int f = 0; f < s.FaceCount(); ++f) {
    const double theta = s.model->face(f).primary.theta_deg;
    if (std::abs(theta - 45.0) < 1.0) {
      ++chamfers;
      EXPECT_TRUE(s.transition.is_opening[f]) << "chamfer " << f;
      EXPECT_EQ(s.CombinedTypes()[f], FaceType::kTransition) << "chamfer " << f;
    }
  }
  EXPECT_EQ(chamfers, 4);
  // The chamfers reach 1 mm beyond the window's plan.
  const std::vector<int> sides =
      opening_test::SidesWithin(*s.model, -21, -16, 21, 16, dims.thickness);
  EXPECT_EQ(sides.size(), 8u);  // 4 sides + 4 chamfers
  for (int f : sides) EXPECT_EQ(s.CombinedTypes()[f], FaceType::kTransition) << f;
  opening_test::ExpectFloorAndSkin(s, dims);
}

// A ball hole (40 mm across) with a collar tube standing round it: the bore runs from the
// outer skin up through the collar and lines the opening; the collar's outside and top
// are a protrusion on the floor. A small screw hole beside it stays a hole.
TEST(TransitionOnBoxShell, BallHoleWithACollarAndASmallHoleBesideIt) {
  const stage_test::BoxShellDims dims;
  TopoDS_Shape part = BRepAlgoAPI_Fuse(stage_test::BoxShell(dims),
                                       stage_test::VerticalCylinder(-10, 0, 22, 1, 8))
                          .Shape();
  part = BRepAlgoAPI_Cut(part, stage_test::VerticalCylinder(-10, 0, 20, -1, 12)).Shape();
  part = BRepAlgoAPI_Cut(part, stage_test::VerticalCylinder(30, 0, 1.5, -1, 5)).Shape();
  auto staged = stage_test::RunStages(part);
  ASSERT_TRUE(staged.ok()) << staged.status();
  const StagedPart& s = **staged;
  const std::vector<FaceType> types = s.CombinedTypes();
  int bores = 0, collars = 0, screw = 0;
  for (int f = 0; f < s.FaceCount(); ++f) {
    const FaceInfo& fi = s.model->face(f);
    if (fi.surface != SurfaceKind::kCylinder) continue;
    if (std::abs(fi.radius - 20) < 1e-6) {
      ++bores;
      EXPECT_EQ(types[f], FaceType::kTransition) << "bore " << f;
    } else if (std::abs(fi.radius - 22) < 1e-6) {
      ++collars;
      EXPECT_EQ(types[f], FaceType::kInnerProtrusion) << "collar " << f;
    } else if (std::abs(fi.radius - 1.5) < 1e-6) {
      ++screw;
      EXPECT_EQ(types[f], FaceType::kThroughHole) << "screw hole " << f;
    }
  }
  EXPECT_GE(bores, 1);
  EXPECT_GE(collars, 1);
  EXPECT_GE(screw, 1);
  opening_test::ExpectFloorAndSkin(s, dims);
}

// A window 45 x 12 mm (perimeter 114 mm) through a side wall: all four faces of its lining
// are TRANSITION, also its top, which faces down and which separation leaves outside.
TEST(TransitionOnBoxShell, LargeWindowInASideWallIsLinedWithTransitionFaces) {
  const stage_test::BoxShellDims dims;  // 100 x 60 x 40, 2 mm
  const double hy = dims.width / 2;
  const TopoDS_Shape part =
      BRepAlgoAPI_Cut(stage_test::BoxShell(dims),
                      opening_test::Box(-22.5, hy - 5, 14, 22.5, hy + 1, 26))
          .Shape();
  auto staged = stage_test::RunStages(part);
  ASSERT_TRUE(staged.ok()) << staged.status();
  const StagedPart& s = **staged;
  const std::vector<FaceType> types = s.CombinedTypes();
  int lining = 0;
  for (int f = 0; f < s.FaceCount(); ++f) {
    const Box3& b = s.model->face(f).box;
    // The lining lies within the wall's thickness, inside the window's outline.
    if (b.min.y >= hy - dims.thickness - 1e-6 && b.min.x >= -22.5 - 1e-6 &&
        b.max.x <= 22.5 + 1e-6 && b.min.z >= 14 - 1e-6 && b.max.z <= 26 + 1e-6) {
      ++lining;
      EXPECT_EQ(types[f], FaceType::kTransition) << "window lining " << f;
    }
  }
  EXPECT_EQ(lining, 4);
  EXPECT_EQ(s.PartTransition(), TransitionType::kSimple);
}

// A plate with no walls (the corpus' trackball sensor cup: a knurled disc 2.2 mm thick
// with a boss and two dimples on top, its top edge rounded), opening along +Z. The
// parting line runs round the top edge's round: that round joins the inner side to the
// outer and is the transition (4.2.4: the faces along the thickness direction and their
// fillets). The plate's top is no rim behind the round: it reaches far from it, over the
// plate's underside one thickness below. It is the floor the boss stands on:
// INNER_BOTTOM (it was TRANSITION); the underside OUTER_BOTTOM.
TEST(TransitionOnAPlate, TopOfAPlateWithNoWallsIsTheFloorNotTheRim) {
  const double radius = 12, thickness = 2.2, round = 0.35;
  TopoDS_Shape disc =
      BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1)), radius, thickness)
          .Shape();
  {
    BRepFilletAPI_MakeFillet fillet(disc);
    for (TopExp_Explorer ex(disc, TopAbs_EDGE); ex.More(); ex.Next()) {
      const TopoDS_Edge& e = TopoDS::Edge(ex.Current());
      BRepAdaptor_Curve c(e);
      if (c.GetType() == GeomAbs_Circle && c.Value(c.FirstParameter()).Z() > thickness - 1e-6) {
        fillet.Add(round, e);
      }
    }
    disc = fillet.Shape();
  }
  const TopoDS_Shape boss =
      BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(0, 0, thickness - 0.5), gp_Dir(0, 0, 1)), 1.6, 4)
          .Shape();
  TopoDS_Shape part = BRepAlgoAPI_Fuse(disc, boss).Shape();
  // Two hemispherical dimples in the top (the cup's locating dimples): their insides
  // look at themselves across the dimple (4.1.2 (2)), so the top side is a cavity side.
  for (const gp_Pnt& c : {gp_Pnt(5, 3, thickness), gp_Pnt(-4, -5, thickness)}) {
    part = BRepAlgoAPI_Cut(part, BRepPrimAPI_MakeSphere(c, 1.0).Shape()).Shape();
  }
  Params params;
  params.auto_opening_direction = false;  // +Z: the boss side
  auto staged = stage_test::RunStages(part, params);
  ASSERT_TRUE(staged.ok()) << staged.status();
  const StagedPart& s = **staged;
  const std::vector<FaceType> types = s.CombinedTypes();
  int top = -1, under = -1, rounds = 0;
  for (int f = 0; f < s.FaceCount(); ++f) {
    const FaceInfo& fi = s.model->face(f);
    if (fi.surface == SurfaceKind::kPlane && fi.primary.theta_deg < 1 && fi.area > 100) top = f;
    if (fi.surface == SurfaceKind::kPlane && fi.primary.theta_deg > 179 && fi.area > 100) {
      under = f;
    }
    if (s.ctx->IsFillet(f) && fi.box.min.z > thickness - round - 1e-3) {
      ++rounds;
      EXPECT_TRUE(s.transition.is_transition[f]) << "top edge round " << f;
    }
  }
  ASSERT_GE(top, 0);
  ASSERT_GE(under, 0);
  EXPECT_GE(rounds, 1);
  EXPECT_EQ(s.sep.side[top], Side::kInner);
  EXPECT_FALSE(s.transition.is_transition[top]);
  EXPECT_EQ(types[top], FaceType::kInnerBottom);
  EXPECT_EQ(types[under], FaceType::kOuterBottom);
}

// A round cup with a wide flat flange round its mouth (the corpus' trackball carrying
// case bowl: a 7.7 mm flange top with a short vertical edge band, its underside sloping
// in under it to the bowl). The band faces no outer face (its neighbour below slopes,
// Region II), so 4.1 keeps it inner and the parting line runs round the band's foot: the
// band is the transition there, and the flange top is the rim top behind it (4.2.4, a
// simple transition "a line or a line and arcs": the face joining the inner wall to the
// outer side). The rim zone measures how far a face lies from the parting line in plan;
// a circle read as its vertex and midpoint is a diameter, and the flange top, all of it
// within a ridge width of the circle, lay "far" from it: it read INNER_PROTRUSION and,
// with no rim to hang from, the cup's inner wall too.
TEST(TransitionOnAFlangedCup, FlangeTopIsTheRimAndTheCupHangsFromIt) {
  const double r_in = 18, r_out = 20, r_flange = 28, height = 20, floor = 2;
  const double band = 1.5, under_r = r_out, under_z = 12;
  BRepBuilderAPI_MakePolygon profile;
  for (const auto& [r, z] : std::vector<std::pair<double, double>>{
           {0, 0}, {r_out, 0}, {under_r, under_z}, {r_flange, height - band},
           {r_flange, height}, {r_in, height}, {r_in, floor}, {0, floor}}) {
    profile.Add(gp_Pnt(r, 0, z));
  }
  profile.Close();
  BRepBuilderAPI_MakeFace section(profile.Wire(), /*OnlyPlane=*/true);
  ASSERT_TRUE(section.IsDone());
  TopoDS_Shape cup = BRepPrimAPI_MakeRevol(section.Face(), gp_Ax1(gp_Pnt(0, 0, 0), gp::DZ()))
                         .Shape();
  Params params;
  params.auto_opening_direction = false;  // +Z: the cup's mouth
  auto staged = stage_test::RunStages(cup, params);
  ASSERT_TRUE(staged.ok()) << staged.status();
  const StagedPart& s = **staged;
  const std::vector<FaceType> types = s.CombinedTypes();
  int tops = 0, walls = 0;
  for (int f = 0; f < s.FaceCount(); ++f) {
    const FaceInfo& fi = s.model->face(f);
    if (fi.surface == SurfaceKind::kPlane && fi.primary.theta_deg < 1 &&
        fi.box.min.z > height - 1e-3) {
      ++tops;  // the flange top
      EXPECT_EQ(types[f], FaceType::kTransition) << "flange top " << f;
    }
    if (fi.surface == SurfaceKind::kCylinder && fi.box.Size().z > height - floor - 1e-3) {
      ++walls;  // the cup's inner wall, from the flange top down to the floor
      EXPECT_EQ(types[f], FaceType::kInnerWall) << "inner wall " << f;
    }
    if (fi.surface == SurfaceKind::kPlane && fi.primary.theta_deg < 1 &&
        std::abs(fi.centroid.z - floor) < 1e-3) {
      EXPECT_EQ(types[f], FaceType::kInnerBottom) << "floor " << f;
    }
  }
  EXPECT_GE(tops, 1);
  EXPECT_GE(walls, 1);
  EXPECT_EQ(s.transition.type, TransitionType::kSimple);
}

}  // namespace
}  // namespace shellseg
