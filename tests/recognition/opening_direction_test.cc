// Automatic mold opening direction over the labeled families: every family's part,
// turned so its opening (+Z by the generator's convention) points along each of the six
// axis directions and along two arbitrary directions, gets its opening back and the same
// face types as the part as generated; so do tubes open at both ends from other seeds.
#include <cmath>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

#include <TopLoc_Location.hxx>
#include <gp_Ax1.hxx>
#include <gp_Trsf.hxx>
#include <gp_Vec.hxx>

#include "absl/strings/str_format.h"
#include "core/recognition.h"
#include "gtest/gtest.h"
#include "tests/gen/generator.h"

namespace shellseg {
namespace {

constexpr uint32_t kSeed = 1;  // the seed of docs/ACCURACY.md
// The paper's draft angle: within it the part reads the same (4.1.1).
constexpr double kDirectionToleranceDeg = 3.0;
// Over all turns of a family at least 99 % of the faces keep their type; one turn may
// lose a little more, because a turned part is the same part only up to round-off and
// a few faces sit on a rule's edge (open_box-0 face 34, a corner vertex blend at
// θ = 46°, flips between inner wall and inner bottom with the last bits of its
// coordinates).
constexpr double kSameTypeShare = 0.99;
constexpr double kSameTypeShareOneTurn = 0.95;

struct Turn {
  std::string name;
  gp_Trsf trsf;
};

gp_Trsf Rotation(const gp_Dir& axis, double degrees) {
  gp_Trsf t;
  t.SetRotation(gp_Ax1(gp_Pnt(0, 0, 0), axis), degrees * M_PI / 180.0);
  return t;
}

// Turns that take the part's opening (+Z) to each axis direction, plus two arbitrary
// ones (no axis of the part stays on an axis).
std::vector<Turn> Turns() {
  std::vector<Turn> turns;
  turns.push_back({"+Z", gp_Trsf()});
  turns.push_back({"-Z", Rotation(gp_Dir(1, 0, 0), 180)});
  turns.push_back({"+X", Rotation(gp_Dir(0, 1, 0), 90)});
  turns.push_back({"-X", Rotation(gp_Dir(0, 1, 0), -90)});
  turns.push_back({"+Y", Rotation(gp_Dir(1, 0, 0), -90)});
  // -Y with a quarter turn about the opening first, so X and Y swap as well.
  gp_Trsf minus_y = Rotation(gp_Dir(1, 0, 0), 90);
  minus_y.Multiply(Rotation(gp_Dir(0, 0, 1), 90));
  turns.push_back({"-Y", minus_y});
  turns.push_back({"arbitrary-1", Rotation(gp_Dir(1, 2, 3), 37)});
  turns.push_back({"arbitrary-2", Rotation(gp_Dir(-2, 1, 0.5), 121)});
  return turns;
}

Vec3 Apply(const gp_Trsf& t, const Vec3& v) {
  gp_Vec g(v.x, v.y, v.z);
  g.Transform(t);
  return {g.X(), g.Y(), g.Z()};
}

Part Turned(const Part& part, const gp_Trsf& trsf) {
  Part turned = part;
  // Moved() keeps the TShapes: the face index contract holds on the turned part.
  turned.shape = part.shape.Moved(TopLoc_Location(trsf));
  return turned;
}

// Faces whose type differs, for the failure message.
std::string Differences(const Recognition& a, const Recognition& b) {
  std::string out;
  for (size_t f = 0; f < a.faces.size() && f < b.faces.size(); ++f) {
    if (a.faces[f].type == b.faces[f].type) continue;
    absl::StrAppendFormat(&out, " face %d: %s -> %s;", f, FaceTypeName(a.faces[f].type),
                          FaceTypeName(b.faces[f].type));
  }
  return out;
}

double SameTypeShare(const Recognition& a, const Recognition& b) {
  if (a.faces.size() != b.faces.size() || a.faces.empty()) return 0;
  int same = 0;
  for (size_t f = 0; f < a.faces.size(); ++f) same += a.faces[f].type == b.faces[f].type;
  return static_cast<double>(same) / a.faces.size();
}

// Recognizes `part` upright and turned every way of Turns(): the opening comes back and
// the face types stay.
void ExpectTurnsKeepOpeningAndTypes(const gen::LabeledPart& part) {
  auto upright = Recognize(part.part, Params{});
  ASSERT_TRUE(upright.ok()) << upright.status();
  // Generated parts open along +Z: the default is confirmed, not merely kept.
  EXPECT_TRUE(upright->opening_direction_auto) << part.name;
  EXPECT_LT(AngleDeg(upright->opening_direction, {0, 0, 1}), 1e-9) << part.name;
  int faces = 0, same = 0;
  for (const Turn& turn : Turns()) {
    SCOPED_TRACE(part.name + " turned to " + turn.name);
    auto r = Recognize(Turned(part.part, turn.trsf), Params{});
    ASSERT_TRUE(r.ok()) << r.status();
    const Vec3 expected = Apply(turn.trsf, {0, 0, 1});
    EXPECT_LT(AngleDeg(r->opening_direction, expected), kDirectionToleranceDeg)
        << "got " << absl::StrFormat("(%.3f, %.3f, %.3f)", r->opening_direction.x,
                                     r->opening_direction.y, r->opening_direction.z);
    EXPECT_TRUE(r->opening_direction_auto);
    const double share = SameTypeShare(*upright, *r);
    EXPECT_GE(share, kSameTypeShareOneTurn) << Differences(*upright, *r);
    if (share < 1) {
      std::cerr << part.name << " turned to " << turn.name << ":" << Differences(*upright, *r)
                << "\n";
    }
    faces += static_cast<int>(r->faces.size());
    same += static_cast<int>(std::lround(share * r->faces.size()));
    EXPECT_EQ(r->transition, upright->transition);
    EXPECT_EQ(r->parting_line_closed, upright->parting_line_closed);
  }
  ASSERT_GT(faces, 0);
  EXPECT_GE(static_cast<double>(same) / faces, kSameTypeShare);
}

class TurnedFamilyTest : public ::testing::TestWithParam<std::string> {};

TEST_P(TurnedFamilyTest, OpeningFoundAndFaceTypesKept) {
  auto part = gen::Generate(GetParam(), 0, kSeed);
  ASSERT_TRUE(part.ok()) << part.status();
  ExpectTurnsKeepOpeningAndTypes(*part);
}

INSTANTIATE_TEST_SUITE_P(AllFamilies, TurnedFamilyTest,
                         ::testing::ValuesIn(gen::FamilyNames()),
                         [](const auto& info) { return info.param; });

// Parts open at both ends on other seeds: a round tube with keys in its bore on one side
// (seed 3: the keys lean its principal axis ~3°, off the bore, and the leaning axis
// outscored the bore upright), a rectangular tube on a collar plate and a bezel (seed
// 7). Their bore has no large plane across it; its axis comes from the cones or from the
// walls (core/opening_direction.h).
TEST(TurnedSleevesTest, TubesOpenAtBothEndsFoundTurnedOffTheAxes) {
  const std::pair<int, uint32_t> parts[] = {{0, 3}, {0, 7}, {1, 7}, {3, 7}};
  for (const auto& [variant, seed] : parts) {
    auto part = gen::Generate("sleeves", variant, seed);
    ASSERT_TRUE(part.ok()) << part.status();
    ExpectTurnsKeepOpeningAndTypes(*part);
  }
}

// Shallow lids with snap hooks and locating pins standing on the rim (clips variants 1
// and 3, seed 1): on variant 1 the hooks stand above the rim nearly as far as the lid is
// deep, so the top half of the air over the cavity is open air among them, and the
// drafted side wall's normal, looking across the cavity through the slanted mouth, had
// won (core/opening_direction.cc, ScoreCandidate).
TEST(TurnedLidsTest, ShallowLidsWithRimHooksFoundTurned) {
  for (const int variant : {1, 3}) {
    auto part = gen::Generate("clips", variant, kSeed);
    ASSERT_TRUE(part.ok()) << part.status();
    ExpectTurnsKeepOpeningAndTypes(*part);
  }
}

// With the automatic choice off, the caller's direction is used as given, right or wrong.
TEST(ExplicitOpeningTest, CallersDirectionIsRespectedWhenAutoIsOff) {
  auto part = gen::Generate("open_box", 0, kSeed);
  ASSERT_TRUE(part.ok()) << part.status();
  auto upright = Recognize(part->part, Params{});
  ASSERT_TRUE(upright.ok()) << upright.status();
  const Part turned = Turned(part->part, Rotation(gp_Dir(0, 1, 0), 90));  // opening +X

  Params right;
  right.auto_opening_direction = false;
  right.opening_direction = {1, 0, 0};
  auto r = Recognize(turned, right);
  ASSERT_TRUE(r.ok()) << r.status();
  EXPECT_FALSE(r->opening_direction_auto);
  EXPECT_LT(AngleDeg(r->opening_direction, {1, 0, 0}), 1e-9);
  EXPECT_GE(SameTypeShare(*upright, *r), kSameTypeShare);

  // The default +Z on a part that opens along +X is wrong, but it is what was asked.
  Params wrong;
  wrong.auto_opening_direction = false;
  auto w = Recognize(turned, wrong);
  ASSERT_TRUE(w.ok()) << w.status();
  EXPECT_FALSE(w->opening_direction_auto);
  EXPECT_LT(AngleDeg(w->opening_direction, {0, 0, 1}), 1e-9);
  EXPECT_LT(SameTypeShare(*upright, *w), 0.9);

  // With auto on, a non-default opening_direction is only the default: the part's own
  // opening wins.
  Params hint;
  hint.opening_direction = {0, -1, 0};
  auto h = Recognize(turned, hint);
  ASSERT_TRUE(h.ok()) << h.status();
  EXPECT_TRUE(h->opening_direction_auto);
  EXPECT_LT(AngleDeg(h->opening_direction, {1, 0, 0}), kDirectionToleranceDeg);
  EXPECT_GE(SameTypeShare(*upright, *h), kSameTypeShare);
}

}  // namespace
}  // namespace shellseg
