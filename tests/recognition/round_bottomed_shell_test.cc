// Round-bottomed shells: a hemispherical bowl, a shallow spherical dish and a bowl on a
// foot ring, each as OCCT writes it, split at its seams (as Creo / Parasolid write
// periodic faces) and as B-splines. They have no face with θ_f > 170° at every sample:
// the outer sphere faces down only at its centroid (4.1.1 (1) takes θ_f there), and the
// inner sphere's normal rays all leave through the opening past the centre of curvature
// (4.1.2 (1)-(2) would call it no cavity unless its sideways rays meet its far side).
// Before these rules every face of such a bowl read INNER_PROTRUSION with no parting
// line (the CAx-IF s1 "head back" shell from two exporters read the same way).
#include <cmath>
#include <string>

#include <BRepAlgoAPI_Common.hxx>
#include <BRepAlgoAPI_Cut.hxx>
#include <BRepAlgoAPI_Fuse.hxx>
#include <BRepBuilderAPI_NurbsConvert.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRepPrimAPI_MakeSphere.hxx>
#include <ShapeUpgrade_ShapeDivideClosed.hxx>
#include <gp_Ax2.hxx>

#include "gtest/gtest.h"
#include "tests/recognition/stage_fixture.h"

namespace shellseg {
namespace {

constexpr double kRadius = 60.0;
constexpr double kThickness = 1.5;

enum class Form { kNative, kSplitClosed, kNurbs };

// A spherical shell (outer radius kRadius) cut below z = rim_z, opening +Z; with a foot
// ring (a short tube r 17..18 under the pole) when `foot`.
TopoDS_Shape Bowl(double rim_z, bool foot, Form form) {
  TopoDS_Shape shell = BRepAlgoAPI_Cut(BRepPrimAPI_MakeSphere(kRadius).Shape(),
                                       BRepPrimAPI_MakeSphere(kRadius - kThickness).Shape())
                           .Shape();
  const double below = rim_z + 100.0;
  TopoDS_Shape bowl =
      BRepAlgoAPI_Common(shell, BRepPrimAPI_MakeBox(gp_Pnt(-100, -100, -100), 200, 200, below)
                                    .Shape())
          .Shape();
  if (foot) {
    TopoDS_Shape ring =
        BRepAlgoAPI_Cut(
            BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(0, 0, -kRadius - 6), gp_Dir(0, 0, 1)), 18, 20)
                .Shape(),
            BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(0, 0, -kRadius - 7), gp_Dir(0, 0, 1)), 17, 22)
                .Shape())
            .Shape();
    ring = BRepAlgoAPI_Cut(ring, BRepPrimAPI_MakeSphere(kRadius - 0.5).Shape()).Shape();
    bowl = BRepAlgoAPI_Fuse(bowl, ring).Shape();
  }
  if (form == Form::kSplitClosed) {
    ShapeUpgrade_ShapeDivideClosed divide(bowl);
    divide.Perform();
    bowl = divide.Result();
  } else if (form == Form::kNurbs) {
    bowl = BRepBuilderAPI_NurbsConvert(bowl).Shape();
  }
  return bowl;
}

struct Case {
  std::string name;
  double rim_z;
  bool foot;
  Form form;
};

class RoundBottomedShellTest : public ::testing::TestWithParam<Case> {};

TEST_P(RoundBottomedShellTest, InsideIsInnerOutsideOuterAndTheRimCarriesTheParting) {
  const Case& c = GetParam();
  auto staged = stage_test::RunStages(Bowl(c.rim_z, c.foot, c.form));
  ASSERT_TRUE(staged.ok()) << staged.status();
  const stage_test::StagedPart& s = **staged;
  EXPECT_FALSE(s.sep.parting_line.empty());
  EXPECT_TRUE(s.sep.parting_line_closed);
  const std::vector<FaceType> types = s.CombinedTypes();
  int inner = 0, outer = 0, rim = 0;
  for (int f = 0; f < s.FaceCount(); ++f) {
    const FaceSample& p = s.model->face(f).primary;
    const double r = p.point.Norm();
    SCOPED_TRACE(absl::StrCat(c.name, " face ", f, " r ", r, " theta ", p.theta_deg));
    if (std::abs(r - (kRadius - kThickness)) < 0.05) {  // the inner sphere
      ++inner;
      EXPECT_EQ(s.sep.side[f], Side::kInner);
      EXPECT_TRUE(types[f] == FaceType::kInnerBottom || types[f] == FaceType::kInnerWall)
          << FaceTypeName(types[f]);
    } else if (std::abs(r - kRadius) < 0.05 && s.model->face(f).area > 2000) {  // not the cap in the ring
      ++outer;  // the outer sphere
      EXPECT_EQ(s.sep.side[f], Side::kOuter);
      // Its underside, not a lip sticking out of the rim (4.4.3.3 (C) reads θ_f where
      // the rim's line lands, 10-60° off vertical there).
      EXPECT_TRUE(types[f] == FaceType::kOuterWall || types[f] == FaceType::kOuterBottom)
          << FaceTypeName(types[f]);
    } else if (std::abs(p.point.z - c.rim_z) < 1e-3 && p.theta_deg < 1.0) {  // the rim
      ++rim;
      EXPECT_EQ(types[f], FaceType::kTransition);
    } else if (c.foot) {  // the foot ring and the cap inside it
      EXPECT_EQ(s.sep.side[f], Side::kOuter);
    }
  }
  EXPECT_GE(inner, 1);
  EXPECT_GE(outer, 1);
  EXPECT_GE(rim, 1);
}

INSTANTIATE_TEST_SUITE_P(
    Bowls, RoundBottomedShellTest,
    ::testing::Values(Case{"hemisphere", 0.0, false, Form::kNative},
                      Case{"hemisphere_split", 0.0, false, Form::kSplitClosed},
                      Case{"hemisphere_nurbs", 0.0, false, Form::kNurbs},
                      Case{"dish", -30.0, false, Form::kNative},
                      Case{"dish_split", -30.0, false, Form::kSplitClosed},
                      Case{"footed_bowl", 0.0, true, Form::kNative},
                      Case{"footed_bowl_split", 0.0, true, Form::kSplitClosed}),
    [](const ::testing::TestParamInfo<Case>& info) { return info.param.name; });

}  // namespace
}  // namespace shellseg
