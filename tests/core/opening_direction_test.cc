#include "core/opening_direction.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>
#include <utility>

#include <BRepAlgoAPI_Common.hxx>
#include <BRepAlgoAPI_Cut.hxx>
#include <BRepAdaptor_Curve.hxx>
#include <BRepAlgoAPI_Fuse.hxx>
#include <BRepFilletAPI_MakeFillet.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCone.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRepPrimAPI_MakeSphere.hxx>
#include <BRepPrimAPI_MakeWedge.hxx>
#include <TopExp_Explorer.hxx>
#include <TopLoc_Location.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Edge.hxx>
#include <gp_Ax1.hxx>
#include <gp_Ax2.hxx>
#include <gp_Vec.hxx>

#include "absl/strings/str_format.h"
#include "core/step_loader.h"
#include "gtest/gtest.h"
#include "tests/core/corpus.h"

namespace shellseg {
namespace {

// A rotation of a test part, named for the direction its opening then faces.
struct NamedTurn {
  const char* name;
  gp_Trsf turn;
};

gp_Trsf Rotation(const gp_Dir& axis, double degrees) {
  gp_Trsf t;
  t.SetRotation(gp_Ax1(gp_Pnt(0, 0, 0), axis), degrees * M_PI / 180.0);
  return t;
}

// Angle between two lines (a and -a are one line), degrees.
double LineAngle(const Vec3& a, const Vec3& b) {
  const double angle = AngleDeg(a, b);
  return std::min(angle, 180.0 - angle);
}

Vec3 Apply(const gp_Trsf& t, const Vec3& v) {
  gp_Vec g(v.x, v.y, v.z);
  g.Transform(t);
  return {g.X(), g.Y(), g.Z()};
}

// A 100 x 60 x 30 box shell, 2 mm walls, open towards +Z.
TopoDS_Shape OpenBox() {
  const TopoDS_Shape outer = BRepPrimAPI_MakeBox(100, 60, 30).Shape();
  const TopoDS_Shape cavity = BRepPrimAPI_MakeBox(gp_Pnt(2, 2, 2), gp_Pnt(98, 58, 31)).Shape();
  return BRepAlgoAPI_Cut(outer, cavity).Shape();
}

// A round cup (radius 30, height 40, 2 mm wall) open towards +Z: no planar wall, so a
// tilted cup's axis has to come from its bottom plane.
TopoDS_Shape Cup() {
  const TopoDS_Shape outer = BRepPrimAPI_MakeCylinder(30, 40).Shape();
  const TopoDS_Shape cavity =
      BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(0, 0, 2), gp_Dir(0, 0, 1)), 28, 40).Shape();
  return BRepAlgoAPI_Cut(outer, cavity).Shape();
}

// A hemispherical bowl (radius 40, 2 mm wall) below z = 0, open towards +Z.
TopoDS_Shape Bowl() {
  const TopoDS_Shape shell = BRepAlgoAPI_Cut(BRepPrimAPI_MakeSphere(40).Shape(),
                                             BRepPrimAPI_MakeSphere(38).Shape())
                                 .Shape();
  const TopoDS_Shape below = BRepPrimAPI_MakeBox(gp_Pnt(-50, -50, -50), gp_Pnt(50, 50, 0)).Shape();
  return BRepAlgoAPI_Common(shell, below).Shape();
}

// Tubes open at both ends (the generator's sleeves family), drafted so that they release
// towards +Z (outside and bore widen going up, 2 mm wall), with keys standing in the bore
// from the lower end to below the upper one: the bore is the cavity and opens towards +Z.
constexpr double kTubeDraftDeg = 3.0;

// A round tube: outer radius 20 at z = 0, 40 long, both ends rounded over (no planar
// end ring to give the axis), two keys in the bore on one side (so the surface's
// principal axes lean off the bore).
TopoDS_Shape KeyedRoundTube() {
  const double t = std::tan(kTubeDraftDeg * M_PI / 180);
  const double h = 40, r = 20;
  const TopoDS_Shape outer = BRepPrimAPI_MakeCone(r, r + h * t, h).Shape();
  // The bore runs 1 mm past both ends so that the cut leaves no skin.
  const gp_Ax2 below(gp_Pnt(0, 0, -1), gp_Dir(0, 0, 1));
  const TopoDS_Shape bore =
      BRepPrimAPI_MakeCone(below, r - 2 - t, r - 2 + (h + 1) * t, h + 2).Shape();
  const TopoDS_Shape tube = BRepAlgoAPI_Cut(outer, bore).Shape();
  // Round over both edges of both ends (0.9 of the 2 mm wall each).
  BRepFilletAPI_MakeFillet rounds(tube);
  for (TopExp_Explorer e(tube, TopAbs_EDGE); e.More(); e.Next()) {
    const TopoDS_Edge& edge = TopoDS::Edge(e.Current());
    if (BRepAdaptor_Curve(edge).GetType() == GeomAbs_Circle) rounds.Add(0.9, edge);
  }
  TopoDS_Shape keyed = rounds.Shape();
  // Keys 3 mm wide reaching 2.5 mm into the bore at z = 2, their backs inside the wall
  // over their whole height (the bore's radius grows to r - 0.53 at z = 28), clear of
  // the rounded ends.
  const TopoDS_Shape key_x =
      BRepPrimAPI_MakeBox(gp_Pnt(r - 4.5, -1.5, 2), gp_Pnt(r - 0.2, 1.5, 28)).Shape();
  const TopoDS_Shape key_y =
      BRepPrimAPI_MakeBox(gp_Pnt(-1.5, r - 4.5, 2), gp_Pnt(1.5, r - 0.2, 22)).Shape();
  keyed = BRepAlgoAPI_Fuse(keyed, key_x).Shape();
  return BRepAlgoAPI_Fuse(keyed, key_y).Shape();
}

// A drafted rectangular frustum along +Z over the base [x0, x1] x [y0, y1] at z = z0, h
// high, each side leaning out by tan(draft) per mm of height.
TopoDS_Shape DraftedBlock(double x0, double y0, double x1, double y1, double z0, double h,
                          double draft_deg = kTubeDraftDeg) {
  const double grow = h * std::tan(draft_deg * M_PI / 180);
  // MakeWedge builds along its local Y; the frame's Y is the world +Z (X stays X, local Z
  // is world -Y, so the local base spans y1 down to y0).
  const gp_Ax2 frame(gp_Pnt(x0, y1, z0), gp_Dir(0, -1, 0), gp_Dir(1, 0, 0));
  const double dx = x1 - x0, dy = y1 - y0;
  return BRepPrimAPI_MakeWedge(frame, dx, h, dy, -grow, -grow, dx + grow, dy + grow).Shape();
}

// A rectangular tube, 50 x 30 outside at z = 0 and 40 long, with a key in the bore on its
// -Y side: no planar face lies across the bore but its end rings, smaller than the walls.
TopoDS_Shape KeyedRectangularTube() {
  const double t = std::tan(kTubeDraftDeg * M_PI / 180);
  const TopoDS_Shape outer = DraftedBlock(0, 0, 50, 30, 0, 40);
  const TopoDS_Shape bore = DraftedBlock(2 + t, 2 + t, 48 - t, 28 - t, -1, 42);
  const TopoDS_Shape tube = BRepAlgoAPI_Cut(outer, bore).Shape();
  // Its back inside the wall over its height (the bore's -Y side reaches y = 0.64 at z = 26).
  const TopoDS_Shape key = BRepPrimAPI_MakeBox(gp_Pnt(20, 0.3, 0), gp_Pnt(23, 4.5, 26)).Shape();
  return BRepAlgoAPI_Fuse(tube, key).Shape();
}

// A shallow lid (the generator's clips lids): 100 x 70 outside, 10 deep, 2.5 mm walls
// drafted 5 deg, open towards +Z, with two snap hooks 6 x 1.2 mm standing 9 mm on the
// ±X rims and two locating pins 3 mm on the ±Y rims. The thin protrusions stand nearly
// as high above the rim as the lid is deep, so the top half of the air over the cavity
// is open air among them.
TopoDS_Shape ShallowLidWithRimHooks() {
  constexpr double kDraft = 5.0, t = 2.5, h = 10;
  const double lean = std::tan(kDraft * M_PI / 180);
  const TopoDS_Shape outer = DraftedBlock(0, 0, 100, 70, 0, h, kDraft);
  // The cavity from the floor to 1 mm above the rim, its sides t inside the outer ones.
  const double in = t - t * lean;
  const TopoDS_Shape cavity = DraftedBlock(in, in, 100 - in, 70 - in, t, h + 1 - t, kDraft);
  TopoDS_Shape lid = BRepAlgoAPI_Cut(outer, cavity).Shape();
  const double rim_out = h * lean;  // the rim's outer edge lies this far out of the base
  // Hooks on the middle of the rim, their roots 0.5 mm into it.
  for (const double x : {-rim_out + 0.6, 100 + rim_out - 1.8}) {
    lid = BRepAlgoAPI_Fuse(
              lid, BRepPrimAPI_MakeBox(gp_Pnt(x, 32, h - 0.5), gp_Pnt(x + 1.2, 38, h + 9)).Shape())
              .Shape();
  }
  for (const double y : {-rim_out + 1.2, 70 + rim_out - 1.2}) {
    lid = BRepAlgoAPI_Fuse(lid, BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(30, y, h - 0.5),
                                                                gp_Dir(0, 0, 1)),
                                                         0.8, 3.5)
                                    .Shape())
              .Shape();
  }
  return lid;
}

struct Chosen {
  std::unique_ptr<Model> model;
  std::unique_ptr<RayCaster> rays;
  OpeningChoice choice;
};

Chosen Choose(const TopoDS_Shape& shape, const Params& params = {}) {
  Chosen out;
  auto model = Model::Build(shape, params);
  EXPECT_TRUE(model.ok()) << model.status();
  if (!model.ok()) return out;
  out.model = std::move(*model);
  auto rays = RayCaster::Build(*out.model);
  EXPECT_TRUE(rays.ok()) << rays.status();
  if (!rays.ok()) return out;
  out.rays = std::move(*rays);
  out.choice = ChooseOpeningDirection(*out.model, *out.rays, params);
  return out;
}

TEST(RotationToPlusZTest, TakesEachAxisDirectionToPlusZAndKeepsAxesOnAxes) {
  for (const Vec3& d : {Vec3{1, 0, 0}, Vec3{-1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, -1, 0},
                        Vec3{0, 0, 1}, Vec3{0, 0, -1}}) {
    const gp_Trsf t = RotationToPlusZ(d);
    EXPECT_LT(AngleDeg(Apply(t, d), {0, 0, 1}), 1e-9);
    for (const Vec3& axis : {Vec3{1, 0, 0}, Vec3{0, 1, 0}}) {
      const Vec3 image = Apply(t, axis);
      const double largest = std::max({std::abs(image.x), std::abs(image.y), std::abs(image.z)});
      EXPECT_NEAR(largest, 1.0, 1e-12);
    }
  }
  EXPECT_EQ(RotationToPlusZ({0, 0, 1}).Form(), gp_Identity);
  EXPECT_LT(AngleDeg(Apply(RotationToPlusZ({1, 2, -3}), Vec3{1, 2, -3}.Normalized()), {0, 0, 1}),
            1e-9);
}

TEST(RotationOfTest, TakesDirectionToPlusZAndXAxisToPlusX) {
  OpeningChoice choice;
  choice.direction = Vec3{1, 1, 1}.Normalized();
  choice.x_axis = Vec3{1, -1, 0}.Normalized();
  const gp_Trsf t = RotationOf(choice);
  EXPECT_LT(AngleDeg(Apply(t, choice.direction), {0, 0, 1}), 1e-9);
  EXPECT_LT(AngleDeg(Apply(t, choice.x_axis), {1, 0, 0}), 1e-9);
  EXPECT_EQ(RotationOf(OpeningChoice{}).Form(), gp_Identity);
}

TEST(ChooseOpeningDirectionTest, OpenBoxOpeningFoundInEveryAxisDirection) {
  const NamedTurn cases[] = {
      {"+Z", gp_Trsf()},
      {"-Z", Rotation(gp_Dir(1, 0, 0), 180)},
      {"+X", Rotation(gp_Dir(0, 1, 0), 90)},
      {"-X", Rotation(gp_Dir(0, 1, 0), -90)},
      {"+Y", Rotation(gp_Dir(1, 0, 0), -90)},
      {"-Y", Rotation(gp_Dir(1, 0, 0), 90)},
  };
  for (const NamedTurn& c : cases) {
    SCOPED_TRACE(c.name);
    const Chosen r = Choose(OpenBox().Moved(TopLoc_Location(c.turn)));
    ASSERT_NE(r.model, nullptr);
    const Vec3 expected = Apply(c.turn, {0, 0, 1});
    EXPECT_TRUE(r.choice.chosen) << r.choice.reason;
    // Axis directions stay exact axes (no tilt from a face normal's round-off).
    EXPECT_LT(AngleDeg(r.choice.direction, expected), 1e-9) << r.choice.reason;
    EXPECT_GT(r.choice.confidence, 0.5) << r.choice.reason;
    EXPECT_TRUE(r.choice.warnings.empty());
    // A deep cavity on one side of the opening axis, nothing across it.
    ASSERT_FALSE(r.choice.candidates.empty());
    const OpeningCandidate& best = r.choice.candidates[0];
    EXPECT_LT(LineAngle(best.axis, expected), 1e-9);
    EXPECT_GT(std::abs(best.score), 0.6);
    for (size_t i = 1; i < r.choice.candidates.size(); ++i) {
      EXPECT_LT(std::abs(r.choice.candidates[i].score), 0.1)
          << r.choice.candidates[i].source << " candidate " << i;
    }
    // The chosen frame takes the opening to +Z.
    EXPECT_LT(AngleDeg(Apply(RotationOf(r.choice), r.choice.direction), {0, 0, 1}), 1e-9);
  }
}

TEST(ChooseOpeningDirectionTest, TiltedCupAndBowlFoundOffTheAxes) {
  const gp_Trsf tilt = Rotation(gp_Dir(1, 2, 3), 37);
  const Vec3 expected = Apply(tilt, {0, 0, 1});
  for (const auto& [name, shape] : {std::pair{"cup", Cup()}, std::pair{"bowl", Bowl()}}) {
    SCOPED_TRACE(name);
    const Chosen r = Choose(shape.Moved(TopLoc_Location(tilt)));
    ASSERT_NE(r.model, nullptr);
    EXPECT_TRUE(r.choice.chosen) << r.choice.reason;
    EXPECT_LT(AngleDeg(r.choice.direction, expected), 1.0) << r.choice.reason;
    // The horizontal axis is square to the opening.
    EXPECT_NEAR(r.choice.x_axis.Dot(r.choice.direction), 0.0, 1e-9);
  }
}

// The turns the tube tests ask: none, and two off every model axis.
std::vector<std::pair<const char*, gp_Trsf>> TubeTurns() {
  return {{"upright", gp_Trsf()},
          {"30 deg", Rotation(gp_Dir(1, 2, 3), 30)},
          {"40 deg", Rotation(gp_Dir(-2, 1, 0.5), 40)}};
}

// A tube open at both ends turned off the model axes: its end rings are too small for
// the plane candidates and the keys lean its principal axis, so the bore's axis comes
// from the tube's own cones, where the bore and the outside share one axis.
TEST(ChooseOpeningDirectionTest, TurnedRoundTubeOpensAlongItsConesAxis) {
  for (const auto& [name, turn] : TubeTurns()) {
    SCOPED_TRACE(name);
    const Chosen r = Choose(KeyedRoundTube().Moved(TopLoc_Location(turn)));
    ASSERT_NE(r.model, nullptr);
    const Vec3 expected = Apply(turn, {0, 0, 1});
    EXPECT_TRUE(r.choice.chosen) << r.choice.reason;
    // Exactly the cones' axis, not an estimate near it.
    EXPECT_LT(AngleDeg(r.choice.direction, expected), 1e-6) << r.choice.reason;
    bool from_cones = false;
    for (const OpeningCandidate& c : r.choice.candidates) {
      from_cones |= std::string(c.source) == "revolution" && LineAngle(c.axis, expected) < 1e-6;
      // A leaning estimate of the same line is no candidate of its own.
      if (std::string(c.source) == "principal" || std::string(c.source) == "walls") {
        EXPECT_GT(LineAngle(c.axis, expected), 6.0) << c.source;
      }
    }
    // Upright, the model's +Z is the bore (an axis candidate, first).
    EXPECT_EQ(from_cones, turn.Form() != gp_Identity) << r.choice.reason;
    EXPECT_NEAR(r.choice.x_axis.Dot(r.choice.direction), 0.0, 1e-9);
  }
}

// A rectangular bore turned off the axes: no cone, and its end rings are not among the
// largest planes (the walls are); the direction square to its walls' normals is the bore.
TEST(ChooseOpeningDirectionTest, TurnedRectangularTubeOpensAlongItsWalls) {
  for (const auto& [name, turn] : TubeTurns()) {
    SCOPED_TRACE(name);
    const Chosen r = Choose(KeyedRectangularTube().Moved(TopLoc_Location(turn)));
    ASSERT_NE(r.model, nullptr);
    const Vec3 expected = Apply(turn, {0, 0, 1});
    EXPECT_TRUE(r.choice.chosen) << r.choice.reason;
    // Within a tenth of the draft angle (the key leans the walls' direction a little).
    EXPECT_LT(AngleDeg(r.choice.direction, expected), 0.3) << r.choice.reason;
    if (turn.Form() != gp_Identity) {
      ASSERT_FALSE(r.choice.candidates.empty());
      EXPECT_STREQ(r.choice.candidates[0].source, "walls") << r.choice.reason;
    }
  }
}

// Air among thin protrusions above the rim is open; the cavity below it is enclosed. The
// lid's opening wins along its axis both ways up and turned on its side, and not the
// drafted side wall's normal (which looks across the cavity through the slanted mouth).
TEST(ChooseOpeningDirectionTest, ShallowLidWithTallRimHooksOpensAlongItsAxis) {
  const NamedTurn cases[] = {
      {"+Z", gp_Trsf()},
      {"-Z", Rotation(gp_Dir(1, 0, 0), 180)},
      {"+Y", Rotation(gp_Dir(1, 0, 0), -90)},
  };
  for (const NamedTurn& c : cases) {
    SCOPED_TRACE(c.name);
    const Chosen r = Choose(ShallowLidWithRimHooks().Moved(TopLoc_Location(c.turn)));
    ASSERT_NE(r.model, nullptr);
    const Vec3 expected = Apply(c.turn, {0, 0, 1});
    EXPECT_TRUE(r.choice.chosen) << r.choice.reason;
    EXPECT_LT(AngleDeg(r.choice.direction, expected), 1e-9) << r.choice.reason;
    EXPECT_GE(r.choice.confidence, 0.3) << r.choice.reason;
    EXPECT_TRUE(r.choice.warnings.empty()) << r.choice.reason;
  }
}

// A wedge housing (a desk stand's case): 120 x 80 mm, walls drafted 2 deg, 2.5 mm thick,
// its flat rim at z = 40 and its floor, inside and out, falling `slope_deg` along -X
// (paper 4.3.1 allows an inner bottom inclined below θ_t = 10°). The sloped outer
// bottom is the largest face; its normal looks into the cavity as deep as the opening.
TopoDS_Shape SlopedFloorHousing(double slope_deg) {
  constexpr double kDraft = 2.0, t = 2.5, h = 40, hx = 60, hy = 40;
  const double s = slope_deg * M_PI / 180;
  // Everything below the plane z = z0 + x tan(s): a large box turned about Y.
  const auto below = [&](double z0) {
    gp_Trsf turn = Rotation(gp_Dir(0, 1, 0), -slope_deg);
    gp_Trsf lift;
    lift.SetTranslation(gp_Vec(0, 0, z0));
    lift.Multiply(turn);
    return BRepPrimAPI_MakeBox(gp_Pnt(-500, -500, -500), gp_Pnt(500, 500, 0))
        .Shape()
        .Moved(TopLoc_Location(lift));
  };
  const double z0 = hx * std::tan(s);  // the outer bottom's low end at z = 0
  const TopoDS_Shape outer =
      BRepAlgoAPI_Cut(DraftedBlock(-hx, -hy, hx, hy, 0, h, kDraft), below(z0)).Shape();
  const TopoDS_Shape cavity =
      BRepAlgoAPI_Cut(DraftedBlock(-hx + t, -hy + t, hx - t, hy - t, 0, h + 1, kDraft),
                      below(z0 + t / std::cos(s)))
          .Shape();
  return BRepAlgoAPI_Cut(outer, cavity).Shape();
}

// The walls' draw direction, not the sloped bottom's normal, is the opening: upright the
// default +Z exactly (not the floor's normal 6 deg off it), and turned off the axes
// within a fraction of the draft (no model axis is the opening then; the rim's normal is).
TEST(ChooseOpeningDirectionTest, SlopedFloorHousingOpensAlongItsWallsNotItsFloor) {
  for (const double slope : {4.0, 6.0, 8.0}) {
    for (const auto& [name, turn] :
         {std::pair{"upright", gp_Trsf()}, std::pair{"turned", Rotation(gp_Dir(1, 2, 3), 37)},
          std::pair{"on its side", Rotation(gp_Dir(0, 1, 0), 90)}}) {
      SCOPED_TRACE(absl::StrFormat("slope %.0f deg, %s", slope, name));
      const Chosen r = Choose(SlopedFloorHousing(slope).Moved(TopLoc_Location(turn)));
      ASSERT_NE(r.model, nullptr);
      const Vec3 expected = Apply(turn, {0, 0, 1});
      EXPECT_TRUE(r.choice.chosen) << r.choice.reason;
      EXPECT_LT(AngleDeg(r.choice.direction, expected), turn.Form() == gp_Identity ? 1e-9 : 0.5)
          << r.choice.reason;
      EXPECT_NEAR(r.choice.x_axis.Dot(r.choice.direction), 0.0, 1e-9);
    }
  }
}

TEST(ChooseOpeningDirectionTest, FlatPlateKeepsDefaultWithWarning) {
  const Chosen r = Choose(BRepPrimAPI_MakeBox(100, 80, 2).Shape());
  ASSERT_NE(r.model, nullptr);
  EXPECT_FALSE(r.choice.chosen);
  EXPECT_LT(AngleDeg(r.choice.direction, {0, 0, 1}), 1e-12);
  ASSERT_EQ(r.choice.warnings.size(), 1u);
  EXPECT_NE(r.choice.warnings[0].find("no cavity"), std::string::npos) << r.choice.warnings[0];
  EXPECT_EQ(RotationOf(r.choice).Form(), gp_Identity);
}

TEST(ChooseOpeningDirectionTest, TrayOpenOnOneSideOpensAlongItsPlateNormal) {
  // A card tray (the corpus' Framework expansion card shell): a 30 x 32 mm plate, 1 mm
  // thick, facing +Y, with 6.8 mm walls on three sides, open at the top (+Z) as well as
  // towards +Y. Along Z the channel between the side walls looks as deep as the tray
  // does along Y; the tray's bottom, its footprint along Y, settles it.
  TopoDS_Shape tray = BRepPrimAPI_MakeBox(gp_Pnt(0, 0, 0), gp_Pnt(30, 6.8, 32)).Shape();
  tray = BRepAlgoAPI_Cut(tray, BRepPrimAPI_MakeBox(gp_Pnt(1, 1, 1), gp_Pnt(29, 8, 33)).Shape())
             .Shape();
  const Chosen r = Choose(tray);
  ASSERT_NE(r.model, nullptr);
  EXPECT_TRUE(r.choice.chosen) << r.choice.reason;
  EXPECT_LT(AngleDeg(r.choice.direction, {0, 1, 0}), 1e-9) << r.choice.reason;
  EXPECT_GE(r.choice.confidence, 0.3) << r.choice.reason;
  // The two scores are within the tie margin (the default +Z would be kept on them).
  EXPECT_NE(r.choice.reason.find("footprint"), std::string::npos) << r.choice.reason;
}

// The corpus' Framework 13 top cover (Creo): a perforated plate 16 mm thick overall (its
// lip, bosses and a rib) with a lip on three sides, 135 x 79 mm. Along its 135 mm length
// the air over the plate, seen through the open side, is a long channel and scores as
// much as the shallow tray does across the plate (more, when the enclosure was sampled
// at the air's middle only); both see about the same air volume, and the plate's
// footprint, several times the channel's mouth, makes its normal the opening.
TEST(ChooseOpeningDirectionTest, LippedPlateOpensAlongItsNormalNotAlongItsLength) {
  const std::filesystem::path file = corpus::CorpusDir() / "framework-fl13-top-cover-creo.step";
  ASSERT_TRUE(std::filesystem::exists(file)) << file;
  auto loaded = LoadStep(corpus::ReadBytes(file));
  ASSERT_TRUE(loaded.ok()) << loaded.status();
  ASSERT_FALSE(loaded->parts.empty());
  const Chosen r = Choose(loaded->parts[0].shape);
  ASSERT_NE(r.model, nullptr);
  EXPECT_TRUE(r.choice.chosen) << r.choice.reason;
  // The plate lies square to the file's Y axis (the box is 16 mm along Y only).
  EXPECT_LT(LineAngle(r.choice.direction, {0, 1, 0}), 1e-6) << r.choice.reason;
  EXPECT_NE(r.choice.reason.find("footprint"), std::string::npos) << r.choice.reason;
  // A channel candidate ties with the plate's normal, by score or by air volume: it is
  // the footprint that decided.
  const Params params;
  const OpeningCandidate* plate = nullptr;
  for (const OpeningCandidate& c : r.choice.candidates) {
    if (LineAngle(c.axis, {0, 1, 0}) < 1e-6) plate = &c;
  }
  ASSERT_NE(plate, nullptr);
  bool tied_other = false;
  for (const OpeningCandidate& c : r.choice.candidates) {
    if (LineAngle(c.axis, {0, 1, 0}) <= 30) continue;
    tied_other |= std::abs(c.score) >= r.choice.score - params.opening_tie_margin ||
                  std::abs(c.air_volume) >= 0.5 * std::abs(plate->air_volume);
  }
  EXPECT_TRUE(tied_other) << r.choice.reason;
}

// Two-pass scoring (Params::opening_coarse_stride): every candidate is scored on a
// quarter of its grid lines first, and the lines left are traced for the candidates the
// choice can turn on. On near ties the choice must be the one-pass choice bit for bit:
// the card tray (+Y and +Z within the tie margin, settled by the footprint) and the
// corpus' DB25 cover (a box open on one side, -Y 0.405 against -Z 0.382, which a
// 16 x 16 grid alone turns to -Z). The rival's first-pass estimate differs from its full
// score, so without the second pass the tie would be decided on other numbers.
TEST(ChooseOpeningDirectionTest, TwoPassScoringKeepsTheOnePassChoiceOnNearTies) {
  TopoDS_Shape tray = BRepPrimAPI_MakeBox(gp_Pnt(0, 0, 0), gp_Pnt(30, 6.8, 32)).Shape();
  tray = BRepAlgoAPI_Cut(tray, BRepPrimAPI_MakeBox(gp_Pnt(1, 1, 1), gp_Pnt(29, 8, 33)).Shape())
             .Shape();
  const std::filesystem::path file = corpus::CorpusDir() / "db25-cover-shapr3d.step";
  ASSERT_TRUE(std::filesystem::exists(file)) << file;
  auto loaded = LoadStep(corpus::ReadBytes(file));
  ASSERT_TRUE(loaded.ok()) << loaded.status();
  ASSERT_FALSE(loaded->parts.empty());
  const std::pair<const char*, TopoDS_Shape> parts[] = {{"tray", tray},
                                                        {"db25", loaded->parts[0].shape}};
  Params one_pass;
  one_pass.opening_coarse_stride = 1;
  for (const auto& [name, shape] : parts) {
    SCOPED_TRACE(name);
    const Chosen two = Choose(shape);
    const Chosen one = Choose(shape, one_pass);
    ASSERT_NE(two.model, nullptr);
    ASSERT_NE(one.model, nullptr);
    EXPECT_EQ(two.choice.direction.x, one.choice.direction.x);
    EXPECT_EQ(two.choice.direction.y, one.choice.direction.y);
    EXPECT_EQ(two.choice.direction.z, one.choice.direction.z);
    EXPECT_EQ(two.choice.x_axis.x, one.choice.x_axis.x);
    EXPECT_EQ(two.choice.x_axis.y, one.choice.x_axis.y);
    EXPECT_EQ(two.choice.score, one.choice.score);
    EXPECT_EQ(two.choice.confidence, one.choice.confidence);
    EXPECT_EQ(two.choice.reason, one.choice.reason);
    EXPECT_EQ(two.choice.warnings, one.choice.warnings);
    ASSERT_EQ(two.choice.candidates.size(), one.choice.candidates.size());
    ASSERT_GE(two.choice.candidates.size(), 2u);
    // The best two are scored in full, as one pass scores them (lines, air, score).
    for (size_t k = 0; k < 2; ++k) {
      EXPECT_FALSE(two.choice.candidates[k].coarse) << k;
      EXPECT_EQ(two.choice.candidates[k].axis.x, one.choice.candidates[k].axis.x) << k;
      EXPECT_EQ(two.choice.candidates[k].axis.y, one.choice.candidates[k].axis.y) << k;
      EXPECT_EQ(two.choice.candidates[k].axis.z, one.choice.candidates[k].axis.z) << k;
      EXPECT_EQ(two.choice.candidates[k].score, one.choice.candidates[k].score) << k;
      EXPECT_EQ(two.choice.candidates[k].air_volume, one.choice.candidates[k].air_volume) << k;
      EXPECT_EQ(two.choice.candidates[k].lines_hit, one.choice.candidates[k].lines_hit) << k;
    }
    // ... though the first pass saw them otherwise: it alone would not decide the tie
    // on the same numbers.
    bool estimate_differs = false;
    for (size_t k = 0; k < 2; ++k) {
      EXPECT_NE(two.choice.candidates[k].coarse_score, 0.0) << k;  // the first pass ran
      estimate_differs |= two.choice.candidates[k].coarse_score != two.choice.candidates[k].score;
    }
    EXPECT_TRUE(estimate_differs);
    // Every candidate scored in full in both runs agrees; the others kept an estimate.
    for (const OpeningCandidate& c : two.choice.candidates) {
      if (c.coarse) continue;
      bool found = false;
      for (const OpeningCandidate& o : one.choice.candidates) {
        if (o.axis.x == c.axis.x && o.axis.y == c.axis.y && o.axis.z == c.axis.z) {
          found = true;
          EXPECT_EQ(c.score, o.score);
          EXPECT_EQ(c.lines_hit, o.lines_hit);
        }
      }
      EXPECT_TRUE(found);
    }
  }
}

TEST(ChooseOpeningDirectionTest, SymmetricShellKeepsDefault) {
  // An H section (equal cavities above and below a middle web) has no one opening: both
  // ways up, the default +Z is kept and the caller is warned.
  const TopoDS_Shape block = BRepPrimAPI_MakeBox(100, 60, 40).Shape();
  const TopoDS_Shape top = BRepPrimAPI_MakeBox(gp_Pnt(2, 2, 21), gp_Pnt(98, 58, 41)).Shape();
  const TopoDS_Shape bottom = BRepPrimAPI_MakeBox(gp_Pnt(2, 2, -1), gp_Pnt(98, 58, 19)).Shape();
  const TopoDS_Shape h = BRepAlgoAPI_Cut(BRepAlgoAPI_Cut(block, top).Shape(), bottom).Shape();
  for (const gp_Trsf& turn : {gp_Trsf(), Rotation(gp_Dir(1, 0, 0), 180)}) {
    const Chosen r = Choose(h.Moved(TopLoc_Location(turn)));
    ASSERT_NE(r.model, nullptr);
    EXPECT_FALSE(r.choice.chosen) << r.choice.reason;
    EXPECT_LT(AngleDeg(r.choice.direction, {0, 0, 1}), 1e-12) << r.choice.reason;
    EXPECT_FALSE(r.choice.warnings.empty());
  }
}

TEST(BuildOrientedModelTest, TurnsThePartOnlyWhenTheOpeningIsNotTheDefault) {
  // Opening towards +Y: the model is rebuilt with the opening along +Z.
  const TopoDS_Shape turned = OpenBox().Moved(TopLoc_Location(Rotation(gp_Dir(1, 0, 0), -90)));
  auto oriented = BuildOrientedModel(turned, Params{});
  ASSERT_TRUE(oriented.ok()) << oriented.status();
  EXPECT_TRUE(oriented->automatic);
  EXPECT_LT(AngleDeg(oriented->opening_direction, {0, 1, 0}), 1e-9);
  EXPECT_NEAR(oriented->model->box().Size().z, 30.0, 1e-6);
  EXPECT_GT(oriented->rebuild_ms, 0.0);
  ASSERT_NE(oriented->rays, nullptr);
  // A ray down the cavity's middle meets the inner bottom, 2 mm above the outer one.
  const Box3& box = oriented->model->box();
  const Vec3 middle = (box.min + box.max) * 0.5;
  const RayHit hit = oriented->rays->FirstHit(Ray{{middle.x, middle.y, box.max.z + 1}, {0, 0, -1}});
  ASSERT_TRUE(hit.hit());
  EXPECT_NEAR(hit.distance, 1 + 28, 0.1);

  // Upright: no second build.
  auto upright = BuildOrientedModel(OpenBox(), Params{});
  ASSERT_TRUE(upright.ok()) << upright.status();
  EXPECT_TRUE(upright->automatic);
  EXPECT_EQ(upright->rebuild_ms, 0.0);
}

TEST(BuildOrientedModelTest, ExplicitDirectionIsUsedWhenAutoIsOff) {
  const TopoDS_Shape turned = OpenBox().Moved(TopLoc_Location(Rotation(gp_Dir(0, 1, 0), 90)));
  Params params;
  params.auto_opening_direction = false;
  params.opening_direction = {2, 0, 0};  // need not be unit
  auto oriented = BuildOrientedModel(turned, params);
  ASSERT_TRUE(oriented.ok()) << oriented.status();
  EXPECT_FALSE(oriented->automatic);
  EXPECT_TRUE(oriented->choice.candidates.empty());
  EXPECT_LT(AngleDeg(oriented->opening_direction, {1, 0, 0}), 1e-12);
  EXPECT_NEAR(oriented->model->box().Size().z, 30.0, 1e-6);

  // Off and wrong: still used as given.
  params.opening_direction = {0, 0, 1};
  auto wrong = BuildOrientedModel(turned, params);
  ASSERT_TRUE(wrong.ok()) << wrong.status();
  EXPECT_FALSE(wrong->automatic);
  EXPECT_NEAR(wrong->model->box().Size().z, 100.0, 1e-6);
}

TEST(ParamsTest, OpeningParametersAreValidated) {
  Params p;
  EXPECT_TRUE(p.Validate().ok());
  p.opening_grid_lines = 3;
  EXPECT_FALSE(p.Validate().ok());
  p = Params{};
  p.opening_coarse_stride = 0;
  EXPECT_FALSE(p.Validate().ok());
  p = Params{};
  p.opening_rescore_air_share = 1.5;
  EXPECT_FALSE(p.Validate().ok());
  p = Params{};
  p.opening_min_score = -0.1;
  EXPECT_FALSE(p.Validate().ok());
  p = Params{};
  p.opening_merge_angle_deg = std::nan("");
  EXPECT_FALSE(p.Validate().ok());
}

}  // namespace
}  // namespace shellseg
