// The pipeline on labeled parts re-expressed the way other CAD exporters write them
// (tests/gen/dialect.h): all-B-spline surfaces, cylinders split at their seams, large
// faces split into patches. A floor per (dialect, family) at seed 7, set just under what
// the recognizer reached when the floor was set (docs/DIALECTS.md has the full runs),
// so a rule that starts to depend on one exporter's B-rep conventions fails here.
#include <string>
#include <vector>

#include "core/recognition.h"
#include "gtest/gtest.h"
#include "tests/eval/accuracy.h"
#include "tests/gen/dialect.h"

namespace shellseg {
namespace {

struct DialectCase {
  gen::Dialect dialect;
  std::string family;
  double floor;  // face accuracy over the variants below
};

// Variant 0 of each family: it is the one where each dialect first broke a rule (outer
// ribs in nurbs, the boss fillets of curved in split_closed), and one variant keeps a
// case well under a minute on two cores (`shellseg-eval --dialect D` runs them all).
constexpr int kVariants = 1;
constexpr uint32_t kSeed = 7;

// Families chosen for what each dialect changes: holes and bosses (closed cylinders),
// walls split by outer ribs (one surface in several faces, B-spline planes), revolved
// and conical walls with boss fillets (split tori and cones), a part open at both ends
// (its bore walls split into pieces); faceted parts (a mesh's triangles).
std::vector<DialectCase> Cases() {
  using gen::Dialect;
  return {
      {Dialect::kNurbs, "through_holes", 0.99},
      {Dialect::kNurbs, "outer_ribs", 0.99},
      {Dialect::kNurbs, "curved", 0.99},
      {Dialect::kSplitClosed, "through_holes", 0.99},
      {Dialect::kSplitClosed, "outer_ribs", 0.99},
      {Dialect::kSplitClosed, "curved", 0.99},
      {Dialect::kSplitLarge, "through_holes", 0.99},
      {Dialect::kSplitLarge, "outer_ribs", 0.99},
      {Dialect::kSplitLarge, "curved", 0.99},
      // A bore split across its height: the pieces below the rim are still the bore's
      // walls (4.3.1 (2)), and the loop round the far end is no opening (4.1.5).
      {Dialect::kSplitLarge, "sleeves", 0.99},
      // A hollowed, fully rounded blank: its pillowed dome and the offset blends of the
      // inner skin as B-splines, its conical bosses and button holes split in two.
      {Dialect::kNurbs, "handheld", 0.99},
      {Dialect::kSplitClosed, "handheld", 0.99},
      // Crush ribs in a bore, sockets and hinge pin holes: closed cylinders split at their
      // seams and as B-splines (the hole region's wall rules, core/holes.cc). 147 of 149
      // and 153 of 155: the locating bosses' sides (nurbs) and the socket halves facing
      // the outer wall (split_closed) stay walls hanging from the rim (4.3.1 (3b) keeps
      // initial walls and walls within 25 % of the closest, core/inner_faces.cc).
      {Dialect::kNurbs, "clips", 0.985},
      {Dialect::kSplitClosed, "clips", 0.985},
      // A screw cap of revolution: full-turn cones and surfaces of revolution, a helical
      // thread and 24-40 knurl ribs on the skirt, as B-splines and split at their seams.
      // 191 of 197 and 202 of 205: the thread's faces stay step walls (4.3.3 (2): its
      // flanks' rays run into the skirt, no inner face met), and as B-splines the inner
      // skirt is taken for bottom (reported to the lead).
      {Dialect::kNurbs, "revolved", 0.965},
      {Dialect::kSplitClosed, "revolved", 0.98},
      // A mesh turned into a B-rep of triangles (STL to STEP): every face a fan or strip
      // of facets, fillets read back from their strips (core/faceted_blends.h). Floors at
      // what it reaches, far below B-rep parts (docs/DIALECTS.md, "faceted"): open_box
      // 1141 of 1594 (797 with the rim round's strips typed one by one, its lower strips
      // OUTER_WALL; 546 without the faceted blends), through_holes 1431 of 1600 (bores of
      // facets are still holes).
      {Dialect::kFaceted, "open_box", 0.71},
      {Dialect::kFaceted, "through_holes", 0.885},
  };
}

class DialectAccuracyTest : public ::testing::TestWithParam<DialectCase> {};

TEST_P(DialectAccuracyTest, MeetsFloor) {
  const DialectCase& c = GetParam();
  int faces = 0, failed = 0;
  for (int v = 0; v < kVariants; ++v) {
    auto part = gen::GenerateInDialect(c.family, v, kSeed, c.dialect);
    // A dialect that cannot express a part is a bug of the dialect (tests/gen).
    ASSERT_TRUE(part.ok()) << c.family << "-" << v << ": " << part.status();
    auto r = Recognize(part->part, Params{});
    ASSERT_TRUE(r.ok()) << part->name << ": " << r.status();
    ASSERT_EQ(r->faces.size(), part->faces.size()) << part->name;
    const eval::PartScore score = eval::ScorePart(*part, *r, 0);
    faces += score.faces;
    failed += score.failed;
    for (const std::string& m : score.mismatches) std::cerr << part->name << " " << m << "\n";
    EXPECT_TRUE(score.transition_ok)
        << part->name << ": transition " << TransitionTypeName(score.got_transition)
        << " expected " << TransitionTypeName(score.expected_transition);
  }
  ASSERT_GT(faces, 0);
  const double accuracy = static_cast<double>(faces - failed) / faces;
  std::cerr << gen::DialectName(c.dialect) << " " << c.family << ": face accuracy " << accuracy
            << " (floor " << c.floor << ")\n";
  EXPECT_GE(accuracy, c.floor) << failed << " of " << faces << " faces wrong";
}

INSTANTIATE_TEST_SUITE_P(SeedSeven, DialectAccuracyTest, ::testing::ValuesIn(Cases()),
                         [](const ::testing::TestParamInfo<DialectCase>& info) {
                           return std::string(gen::DialectName(info.param.dialect)) + "_" +
                                  info.param.family;
                         });

}  // namespace
}  // namespace shellseg
