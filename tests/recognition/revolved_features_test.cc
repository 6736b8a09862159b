// A stage rule the revolved family (tests/gen/families_revolved.h) checks:
//  - 4.4.4 / 4.4.5 (core/outer_faces.cc): on a part with a concave bottom (a cup on a foot
//    ring, 3 Fig. 3c) the skirt takes the outer walls that run on from the parting line's
//    walls; a handle lug standing on the wall cone meets it concavely at its foot and is
//    no part of the skirt. Taken into the skirt, its faces see each other as a skirt
//    pair, and the lugs stayed OUTER_WALL / OUTER_BOTTOM (all ten faces on seeds 1, 5
//    and 7); the same lugs on a cup without the foot ring were protrusions.
#include <string>

#include "gtest/gtest.h"
#include "tests/gen/families_revolved.h"
#include "tests/recognition/stage_fixture.h"

namespace shellseg {
namespace {

bool StartsWith(const std::string& s, const std::string& prefix) {
  return s.rfind(prefix, 0) == 0;
}

TEST(RevolvedFeaturesTest, HandleLugsOnACupWithAFootRingAreOuterProtrusions) {
  int lug_faces = 0;
  for (uint32_t seed : {1u, 5u}) {
    const int variant = 1;  // a cup
    const gen::RevolvedPlan plan = gen::PlanRevolved(variant, seed);
    ASSERT_GT(plan.foot_height, 0) << "a foot ring: concave bottom";
    auto staged = stage_test::RunGenerated("revolved", variant, seed);
    ASSERT_TRUE(staged.ok()) << staged.status();
    const stage_test::StagedPart& s = **staged;
    SCOPED_TRACE(s.labeled.name + " seed " + std::to_string(seed));
    const std::vector<FaceType> types = s.CombinedTypes();
    for (int f = 0; f < s.FaceCount(); ++f) {
      const gen::FaceLabel& l = s.labeled.faces[f];
      if (!StartsWith(l.origin, gen::kLugName) || l.origin.find(" hole (") != std::string::npos) {
        continue;
      }
      ++lug_faces;
      EXPECT_EQ(types[f], FaceType::kOuterProtrusion) << s.Describe(f);
    }
  }
  // Bottom, top, two sides and the end of two lugs on two parts.
  EXPECT_EQ(lug_faces, 2 * 2 * 5);
}

}  // namespace
}  // namespace shellseg
