// Stage 4.4.5.2 (core/outer_faces.cc BehindThroughBores): a tube standing out of the outer
// wall round a bore that runs through tube and wall (a cable gland boss of
// families_housing_details.h) is an outer protrusion. Its side's ray along -n_f crosses
// the bore (a through hole, on neither side) and meets the tube's own far side; its end's
// ray runs through the wall to the inner skin. Without looking through the bore, no face
// of the tube gets into G1 and the whole tube stays outer wall.
#include <string>

#include "gtest/gtest.h"
#include "tests/recognition/stage_fixture.h"

namespace shellseg {
namespace {

bool StartsWith(const std::string& s, const std::string& prefix) {
  return s.rfind(prefix, 0) == 0;
}

TEST(ThroughBoreProtrusionTest, CableGlandBossIsOuterProtrusionAndItsBoreAThroughHole) {
  int boss_faces = 0;
  for (uint32_t seed : {7u, 1u}) {
    for (int variant : {0, 2, 3}) {  // the variants with a gland boss
      auto staged = stage_test::RunGenerated("housing_details", variant, seed);
      ASSERT_TRUE(staged.ok()) << staged.status();
      const stage_test::StagedPart& s = **staged;
      SCOPED_TRACE(s.labeled.name + " seed " + std::to_string(seed));
      int bores = 0;
      for (size_t f = 0; f < s.labeled.faces.size(); ++f) {
        const gen::FaceLabel& l = s.labeled.faces[f];
        // The boss's side, end and root fillet ("fillet between outer wall ... and cable
        // gland 0 boss").
        const bool boss = l.origin.find("cable gland") != std::string::npos &&
                          l.origin.find(" bore:") == std::string::npos;
        if (boss) {
          ++boss_faces;
          ASSERT_TRUE(s.outer.type[f].has_value()) << "face " << f << " " << l.origin;
          EXPECT_EQ(*s.outer.type[f], FaceType::kOuterProtrusion) << "face " << f << " " << l.origin;
        }
        if (StartsWith(l.origin, "cable gland") && l.origin.find(" bore:") != std::string::npos) {
          ++bores;
          EXPECT_EQ(s.sep.side[f], Side::kThroughHole) << "face " << f;
        }
      }
      EXPECT_GE(bores, 1);
    }
  }
  EXPECT_GE(boss_faces, 12);  // side and end of six bosses at least
}

}  // namespace
}  // namespace shellseg
