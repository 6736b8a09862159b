// Stage 4.4.2 (core/outer_faces.cc DetectConcaveBottom): a recess from the outside round
// a large opening through the bottom (the ledge a battery door rests on, in
// families_handheld.h) leaves the bottom NON_CONCAVE. The recess's ledge faces down
// above the bottom and its sides rise from it, as a concave bottom's sunken region would
// (Fig. 3c), and the ledge's area can exceed the 5 % of the bottom that tells a sunken
// bottom from a small pocket; but the ledge is a strip about a wall thickness wide round
// the opening, a seat in the bottom, not a bottom region. Without that check the bottom
// is called CONCAVE and the recess sides become its concave walls (OUTER_WALL instead of
// OUTER_BOTTOM, 4.4.3.4 Step 6 (1)) on three of these six parts.
#include <string>

#include "gtest/gtest.h"
#include "tests/gen/families_handheld.h"
#include "tests/recognition/stage_fixture.h"

namespace shellseg {
namespace {

TEST(RecessedBottomTest, BatteryDoorRecessLeavesTheBottomNonConcave) {
  int recess_faces = 0;
  for (uint32_t seed : {7u, 1u, 2u}) {
    for (int variant : {1, 2}) {  // the variants with a battery door
      ASSERT_TRUE(gen::PlanHandheld(variant, seed).has_door);
      auto staged = stage_test::RunGenerated("handheld", variant, seed);
      ASSERT_TRUE(staged.ok()) << staged.status();
      const stage_test::StagedPart& s = **staged;
      SCOPED_TRACE(s.labeled.name + " seed " + std::to_string(seed));
      EXPECT_EQ(s.outer.bottom_type, ConcavityType::kNonConcave);
      for (size_t f = 0; f < s.labeled.faces.size(); ++f) {
        const gen::FaceLabel& l = s.labeled.faces[f];
        if (l.origin.find(gen::kDoorRecessName) == std::string::npos) continue;
        ++recess_faces;
        ASSERT_TRUE(s.outer.type[f].has_value()) << "face " << f << " " << l.origin;
        EXPECT_EQ(*s.outer.type[f], FaceType::kOuterBottom) << "face " << f << " " << l.origin;
      }
    }
  }
  EXPECT_GE(recess_faces, 6 * 5);  // four sides and the ledge of six recesses at least
}

}  // namespace
}  // namespace shellseg
