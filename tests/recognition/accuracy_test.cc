// The whole pipeline over the generator's labeled families, with an accuracy floor per
// family (face accuracy and transition type), and the invariants every result keeps.
#include <map>
#include <string>

#include "core/recognition.h"
#include "gtest/gtest.h"
#include "tests/eval/accuracy.h"
#include "tests/gen/generator.h"

namespace shellseg {
namespace {

// Face-accuracy floors, per family, over the variants below (docs/ACCURACY.md has the
// full run). A family missing here must reach the default floor.
constexpr double kDefaultFloor = 0.98;
const std::map<std::string, double>& Floors() {
  // A family that cannot reach the default is listed here with the reason and the floor
  // just under what it reaches; a family held above the default says so.
  static const auto* floors = new std::map<std::string, double>{
      // vents (seed 7, variants 0-1: 234 of 236 faces, 99.2 %): the side and floor of a
      // rubber-foot pocket whose ray along -n_f runs through the bottom slab into another
      // pocket's side are taken for an outer protrusion by 4.4.5.2 (B) (core/outer_faces.cc,
      // reported to the lead); the floor keeps a margin under that.
      {"vents", 0.985},
      // sleeves (seed 7, variants 0-1: 59 of 59 faces): held to what it reaches; the
      // test below covers every kind of the family.
      {"sleeves", 0.99},
      // contoured_rim (seed 7, variants 0-1: every face right, the sloped rim with its
      // cable dip and the stepped rim with its risers): held above the default, since
      // the rim rules for non-planar parting lines (core/transition.cc
      // SpansThicknessBehindRimFillets, core/separation.cc RimRisersAcrossTheWall) are
      // what it checks.
      {"contoured_rim", 0.995},
      // housing_details (seed 7, variants 0-1: 142 of 142 faces): held above the default,
      // since its cable gland boss (a tube out of the wall round a bore through tube and
      // wall) checks that 4.4.5.2 (1) looks through a through hole's bore
      // (core/outer_faces.cc BehindThroughBores; 139 of 142 without it).
      {"housing_details", 0.995},
      // battery_bay (seed 7, variants 0-1: 144 of 144 faces; seeds 1, 2, 3, 7 x4: 1338 of
      // 1338): held above the default, since its bay partition (a rib below the rim tied
      // to both walls, 4.3.1 (3) / 4.3.4) and its snap windows just under the rim (small
      // wall openings, 4.1.5) are what it checks.
      {"battery_bay", 0.995},
      // handheld (seed 7, variants 0-1: 269 of 269 faces; seeds 1-5, 7 x4: 2730 of 2736):
      // held above the default, since its MakeThickSolid inner skin (offset blends, some
      // vanished), tongue / groove rims (4.2.2, 4.2.3), conical bosses merged into the
      // walls, a recessed battery door (4.4.2, core/outer_faces.cc) and large openings
      // through a domed bottom are what it checks. The 6 wrong faces (seed 7 variant 2):
      // root fillets of a boss standing on the large inner bottom blend pull that blend
      // and its corner blends into the protrusion (fillet joins, reported to the lead).
      {"handheld", 0.995},
      // clips (seed 7, variants 0-1: 214 of 214 faces; seeds 1-5, 7 x4: 2715 of 2777):
      // held above the default, since its snap hooks and locating pins standing on a
      // lid's rim (no open step, 4.2.1, core/transition.cc), crush-rib bores (blind holes
      // with ribs on their wall, core/holes.cc) and hinge knuckles are what it checks.
      // Left wrong: seed 1's variant-1 lid (54 faces), whose hooks reach higher above the
      // rim than the skirt is deep, so its cavity's air is judged open and the opening
      // direction is lost (core/opening_direction.cc), reported to the lead. (The sides
      // of locating bosses merged into the wall up to the rim, 8 faces on seeds 1, 2, 5,
      // are protrusions since session 14: 4.3.1 (3b), core/inner_faces.cc.)
      {"clips", 0.995},
      // revolved (seed 7, variants 0-1: 219 of 219 faces; seed 7 x4: 280 of 280): held
      // above the default, since the screw cap's helical thread (its crest stands off the
      // skirt above the thread's underside, no step wall, 4.3.3 (c), core/inner_faces.cc)
      // and the cup's rolled bead (a surface of revolution of an arc reads as the torus it is,
      // core/surface_fit.cc RevolutionAsAnalytic, so its tangent edge to the inner wall is
      // convex and the wall is found, 4.3.1 (1)) are what it checks.
      {"revolved", 0.995},
      // grids (seed 7, variants 0-1: 857 of 858 faces since session 16; 821 before):
      // wall-to-floor blends that ribs beside the walls cut lengthwise are pieces of the
      // blend (core/fillets.cc, 4.3.2 (2'), bottom by 4.3's priority), a tall grid's top
      // touching the walls is no ledge (4.3.3 (2)). Left: a 0.01 mm^2 sliver of a corner
      // patch on variant 1; on variants 2-3 (not in this floor) coring-pocket floors read
      // INNER_BOTTOM (blind holes core/holes.cc does not take, 4.3.4 (1)).
      {"grids", 0.995},
      // sloped_floor (seed 7, variants 0-1: 138 of 138 faces; seeds 1 and 7 x4: every
      // face; new in session 18, its opening found by the walls' draw direction, not the
      // sloped bottom's normal): held above the default.
      {"sloped_floor", 0.995},
  };
  return *floors;
}

constexpr int kVariants = 2;
constexpr uint32_t kSeed = 7;

class FamilyAccuracyTest : public ::testing::TestWithParam<std::string> {};

TEST_P(FamilyAccuracyTest, MeetsFloorAndInvariants) {
  const std::string family = GetParam();
  int faces = 0, failed = 0;
  for (int v = 0; v < kVariants; ++v) {
    auto part = gen::Generate(family, v, kSeed);
    if (!part.ok()) {
      // Generator failures are the generator's tests' business (tests/gen); a variant
      // that cannot be built is not counted either way.
      ADD_FAILURE() << family << "-" << v << ": " << part.status();
      continue;
    }
    auto r = Recognize(part->part, Params{});
    ASSERT_TRUE(r.ok()) << part->name << ": " << r.status();
    // Every face gets exactly one type; the counts add up.
    ASSERT_EQ(r->faces.size(), part->faces.size()) << part->name;
    int sum = 0;
    for (int c : r->CountsByType()) sum += c;
    EXPECT_EQ(sum, r->face_count) << part->name;
    for (size_t f = 0; f < r->faces.size(); ++f) {
      EXPECT_EQ(r->faces[f].index, static_cast<int>(f));
      EXPECT_EQ(r->faces[f].side, SideOf(r->faces[f].type));
    }
    // Protrusion groups are disjoint and hold only protrusion faces of their side.
    std::vector<int> seen(r->faces.size(), 0);
    for (const ProtrusionGroup& g : r->protrusion_groups) {
      for (int f : g.faces) {
        ++seen[f];
        EXPECT_EQ(r->faces[f].side, g.side);
        EXPECT_EQ(r->faces[f].protrusion_group_id, g.id);
      }
    }
    for (int s : seen) EXPECT_LE(s, 1);
    const eval::PartScore score = eval::ScorePart(*part, *r, 0);
    faces += score.faces;
    failed += score.failed;
    for (const std::string& m : score.mismatches) std::cerr << part->name << " " << m << "\n";
    // The transition type must be right on every part.
    EXPECT_TRUE(score.transition_ok)
        << part->name << ": transition " << TransitionTypeName(score.got_transition)
        << " expected " << TransitionTypeName(score.expected_transition);
    // And the outer bottom and wall types (4.4.2, 4.4.3.5).
    EXPECT_TRUE(score.bottom_type_ok) << part->name << ": outer bottom type";
    EXPECT_TRUE(score.wall_type_ok) << part->name << ": outer wall type";
  }
  ASSERT_GT(faces, 0);
  const double accuracy = static_cast<double>(faces - failed) / faces;
  const double floor = Floors().count(family) ? Floors().at(family) : kDefaultFloor;
  std::cerr << family << ": face accuracy " << accuracy << " (floor " << floor << ")\n";
  EXPECT_GE(accuracy, floor) << family << ": " << failed << " of " << faces << " faces wrong";
}

// Every variant of `family` on seeds 7 and 1: no face wrong, the transition type right and,
// with `types_too`, the outer bottom and wall types too.
void ExpectEveryVariantRight(const std::string& family, bool types_too) {
  for (uint32_t seed : {7u, 1u}) {
    for (int v = 0; v < 4; ++v) {
      auto part = gen::Generate(family, v, seed);
      ASSERT_TRUE(part.ok()) << part.status();
      auto r = Recognize(part->part, Params{});
      ASSERT_TRUE(r.ok()) << part->name << ": " << r.status();
      const eval::PartScore score = eval::ScorePart(*part, *r, 0);
      for (const std::string& m : score.mismatches) std::cerr << part->name << " " << m << "\n";
      EXPECT_EQ(score.failed, 0) << part->name << " seed " << seed << ": " << score.failed
                                 << " of " << score.faces << " faces wrong";
      EXPECT_TRUE(score.transition_ok) << part->name << " seed " << seed;
      if (types_too) {
        EXPECT_TRUE(score.bottom_type_ok && score.wall_type_ok) << part->name << " seed " << seed;
      }
    }
  }
}

// Parts open at both ends (families_sleeves.h), every kind of the family on two seeds:
// a keyed tube with bosses, a tube on a collar at its foot, one with a collar at
// mid-height, a bezel. The paper assumes a bottom (4.1); with none the cavity is the
// bore: its walls are INNER_WALL (not a large opening's TRANSITION lining, 4.1.5 (c)),
// a foot collar's faces the outer skin and its underside the bottom (not a protrusion,
// 4.4.5.2), and under a mid-height collar the tube's outside stays OUTER_WALL (the far
// end ring is the main bottom, 4.4.3.4).
TEST(SleevesAccuracyTest, EveryKindOfPartOpenAtBothEndsIsRight) {
  ExpectEveryVariantRight("sleeves", /*types_too=*/false);
}

// Trays and housings with several cavities (families_compartments.h), every kind on two
// seeds: full-height partitions (protrusions whose tops are the rim, 4.3.1 (3) and
// 4.3.4 (2)(a)), a chimney round a window through the floor (a through hole or a large
// opening by its perimeter), a slotted tube on a foot collar (the collar top a ledge
// outside the outer skin, core/separation.cc LedgesOutsideTheOuterSkin; the bore no
// transition although the parting line runs down the slit to its foot, core/transition.cc
// MeetsPartingLineOnlyAtItsFoot; the far end the bottom, core/outer_faces.cc), and
// partitions mixed with low ribs.
TEST(CompartmentsAccuracyTest, EveryKindOfCompartmentedPartIsRight) {
  ExpectEveryVariantRight("compartments", /*types_too=*/true);
}

// A rim stepped in height (contoured_rim variant 1): the riser joining the two rim
// levels crosses the wall and is TRANSITION, whether it stands behind rim fillets (seed 7,
// 4.2.4 rim face behind the fillets) or leans bare over the lower level and sees out
// along the wall (seeds 3 and 11: put back on the inner side in 4.1.5).
TEST(ContouredRimTest, StepRisersAcrossTheWallAreTransition) {
  for (uint32_t seed : {7u, 3u, 11u}) {
    auto part = gen::Generate("contoured_rim", 1, seed);
    ASSERT_TRUE(part.ok()) << part.status();
    auto r = Recognize(part->part, Params{});
    ASSERT_TRUE(r.ok()) << part->name << ": " << r.status();
    int risers = 0;
    for (size_t f = 0; f < part->faces.size(); ++f) {
      if (part->faces[f].origin.find("rim step riser") == std::string::npos) continue;
      ++risers;
      EXPECT_EQ(r->faces[f].type, FaceType::kTransition)
          << part->name << " seed " << seed << " face " << f << " " << part->faces[f].origin;
    }
    EXPECT_GE(risers, 2) << part->name << " seed " << seed;
    const eval::PartScore score = eval::ScorePart(*part, *r, 0);
    EXPECT_EQ(score.failed, 0) << part->name << " seed " << seed;
    EXPECT_TRUE(score.transition_ok) << part->name << " seed " << seed;
  }
}

INSTANTIATE_TEST_SUITE_P(AllFamilies, FamilyAccuracyTest,
                         ::testing::ValuesIn(gen::FamilyNames()),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace shellseg
