// The same design drawn at another size reads the same: a labeled part scaled by 1/4 (a
// small connector or clip) and by 4 (a crate or a bumper), written to STEP and read back,
// with the paper's three lengths (r_max, l_max, d_w) scaled with it, gets every face's
// type, the transition type and the outer types of the part at its own size. Every other
// tolerance of the recognizer is relative to the part's size, so a rule that hides an
// absolute millimetre figure fails here.
#include <algorithm>
#include <string>
#include <vector>

#include "absl/strings/str_format.h"
#include "core/recognition.h"
#include "gtest/gtest.h"
#include "tests/eval/part_source.h"
#include "tests/gen/generator.h"

namespace shellseg {
namespace {

constexpr uint32_t kSeed = 7;

struct ScaleCase {
  std::string family;
  double factor;
};

// Families chosen for the thresholds they lean on: fillets near r_max and holes near
// l_max (through_holes, ribs_bosses), a ridge width against d_w (rim_extruded_ridge),
// curved walls and dome fillets (curved), a step rim with short step walls (rim_step),
// a dense grid of thin ribs (grids: the smallest features against the part's size).
std::vector<ScaleCase> Cases() {
  std::vector<ScaleCase> cases;
  for (const char* family :
       {"through_holes", "ribs_bosses", "rim_extruded_ridge", "curved", "rim_step", "grids"}) {
    for (double factor : {0.25, 4.0}) cases.push_back({family, factor});
  }
  return cases;
}

class ScaleInvarianceTest : public ::testing::TestWithParam<ScaleCase> {};

TEST_P(ScaleInvarianceTest, ScaledPartReadsAsTheOriginal) {
  const ScaleCase& c = GetParam();
  auto part = gen::Generate(c.family, /*variant=*/0, kSeed);
  ASSERT_TRUE(part.ok()) << part.status();
  auto scaled = eval::ScaledPart(*part, c.factor);
  ASSERT_TRUE(scaled.ok()) << scaled.status();

  auto base = Recognize(part->part, Params{});
  ASSERT_TRUE(base.ok()) << base.status();
  auto other = Recognize(scaled->part, eval::ScaledParams(Params{}, c.factor));
  ASSERT_TRUE(other.ok()) << other.status();

  ASSERT_EQ(base->faces.size(), other->faces.size());
  ASSERT_EQ(part->faces.size(), base->faces.size());
  int differ = 0;
  for (size_t i = 0; i < base->faces.size(); ++i) {
    if (base->faces[i].type == other->faces[i].type) continue;
    // Where the paper leaves a face open (a fillet between outer wall and outer bottom
    // takes either), the choice may flip with the last bits of a tie; it must stay one
    // the label accepts.
    const std::vector<FaceType>& accepted = part->faces[i].accepted;
    if (accepted.size() > 1 &&
        std::find(accepted.begin(), accepted.end(), base->faces[i].type) != accepted.end() &&
        std::find(accepted.begin(), accepted.end(), other->faces[i].type) != accepted.end()) {
      continue;
    }
    ++differ;
    ADD_FAILURE() << absl::StrFormat("%s-0 x%g face %zu: %s at its own size, %s scaled",
                                     c.family, c.factor, i, FaceTypeName(base->faces[i].type),
                                     FaceTypeName(other->faces[i].type));
  }
  EXPECT_EQ(differ, 0);
  EXPECT_EQ(base->transition, other->transition);
  EXPECT_EQ(base->outer_bottom, other->outer_bottom);
  EXPECT_EQ(base->outer_wall, other->outer_wall);
  EXPECT_EQ(base->parting_line, other->parting_line);
  EXPECT_EQ(base->holes.size(), other->holes.size());
  // Scaled up, every fillet stays one. Scaled down, the STEP reader's absolute precision
  // (not the part's) mends the pole of curved-0's 0.12 mm spindle-torus boss-foot pieces:
  // their edge to the floor then reads as a 90 deg corner and the 4 pieces are no longer
  // fillets (their types stay right); left as a known limit, docs/ACCURACY.md.
  if (c.factor >= 1) {
    EXPECT_EQ(base->fillets.size(), other->fillets.size());
  }
  EXPECT_EQ(base->protrusion_groups.size(), other->protrusion_groups.size());
}

// The scaling helper itself: a factor that is not a positive number is refused, and a
// scaled part keeps its face count and its labels.
TEST(ScaledPartTest, RefusesNonPositiveFactors) {
  auto part = gen::Generate("open_box", 0, kSeed);
  ASSERT_TRUE(part.ok()) << part.status();
  EXPECT_EQ(eval::ScaledPart(*part, 0).status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_EQ(eval::ScaledPart(*part, -2).status().code(), absl::StatusCode::kInvalidArgument);
  auto half = eval::ScaledPart(*part, 0.5);
  ASSERT_TRUE(half.ok()) << half.status();
  EXPECT_EQ(half->faces.size(), part->faces.size());
  EXPECT_EQ(half->part.face_count, part->part.face_count);
}

INSTANTIATE_TEST_SUITE_P(SeedSeven, ScaleInvarianceTest, ::testing::ValuesIn(Cases()),
                         [](const ::testing::TestParamInfo<ScaleCase>& info) {
                           return info.param.family +
                                  (info.param.factor < 1 ? "_quarter" : "_times4");
                         });

}  // namespace
}  // namespace shellseg
