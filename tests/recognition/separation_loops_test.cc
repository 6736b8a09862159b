// Stage 4.1 on generated parts whose loops of transition edges other seeds exposed: which
// loop is the parting line (4.1.5 (c)), a kept loop's opening through a sloping skin, and
// a loop at all when a window's top is seen from below (4.1.3). The parts come from the
// generator (no smaller hand-built part reproduces them: the keys' feet, the dome's slope
// and the draft under a tall window are what make them fail).
#include <set>
#include <string>

#include "gtest/gtest.h"
#include "tests/recognition/stage_fixture.h"

namespace shellseg {
namespace {

using stage_test::StagedPart;

// A round tube open at both ends with a collar at mid-height and keys standing in the bore
// from the far (-Z) end (families_sleeves.h variant 2). The loop round the far end winds
// round the keys' feet and is longer than the loop round the +Z end, but its outer side is
// the bottom (the far end ring, a candidate outer face) all along: an opening through the
// bottom, not the parting line. The parting line is the +Z end's loop, so the end face
// there is the rim (TRANSITION) and the bore wall INNER_WALL.
TEST(SeparationLoops, FarEndOfAKeyedTubeIsNoPartingLine) {
  auto staged = stage_test::RunGenerated("sleeves", 2, 14);
  ASSERT_TRUE(staged.ok()) << staged.status();
  const StagedPart& s = **staged;
  ASSERT_TRUE(s.HasLabels());
  ASSERT_GE(s.sep.loops.size(), 2u) << "both ends make a loop";
  ASSERT_FALSE(s.sep.parting_line.empty());
  const double top = s.model->box().max.z, height = s.model->box().Size().z;
  for (int e : s.sep.parting_line) {
    const EdgeInfo& ei = s.model->edge(e);
    EXPECT_GT(ei.midpoint.z, top - 0.1 * height) << "parting-line edge " << e << " at the far end";
    for (int f : {ei.face0, ei.face1}) {
      EXPECT_NE(s.sep.candidate[f], Candidate::kOuter) << "parting line on the bottom: " << s.Describe(f);
    }
  }
  const std::vector<FaceType> types = s.CombinedTypes();
  int wrong = 0;
  for (int f = 0; f < s.FaceCount(); ++f) {
    if (!stage_test::Accepts(s.labeled.faces[f], types[f])) {
      ++wrong;
      ADD_FAILURE() << s.Describe(f) << ": got " << FaceTypeName(types[f]);
    }
  }
  EXPECT_EQ(wrong, 0);
}

// A handheld shell with a pillowed (spherical) bottom and a battery-door opening through a
// recess in it near one end (families_handheld.h variant 1). The recess's ledge follows
// the dome, so it slopes across the opening by more than half a wall; the lining's low
// end stands below the ledge's mean height yet runs from the ledge into the material
// (measured from the ledge next to it). 4.1.5 (c) keeps the loop as a large through hole
// and every face of the lining is TRANSITION, including the one separation left outside.
TEST(SeparationLoops, OpeningThroughASlopingRecessKeepsItsLining) {
  auto staged = stage_test::RunGenerated("handheld", 1, 12);
  ASSERT_TRUE(staged.ok()) << staged.status();
  const StagedPart& s = **staged;
  ASSERT_TRUE(s.HasLabels());
  ASSERT_GE(s.sep.loops.size(), 2u) << "the opening makes a loop of its own";
  const std::vector<FaceType> types = s.CombinedTypes();
  int lining = 0;
  for (int f = 0; f < s.FaceCount(); ++f) {
    if (s.labeled.faces[f].origin.find("battery door opening") == std::string::npos) continue;
    ++lining;
    EXPECT_EQ(types[f], FaceType::kTransition) << s.Describe(f);
  }
  EXPECT_GT(lining, 0) << "the part was meant to have a battery door";
  for (int f = 0; f < s.FaceCount(); ++f) {
    EXPECT_TRUE(stage_test::Accepts(s.labeled.faces[f], types[f]))
        << s.Describe(f) << ": got " << FaceTypeName(types[f]);
  }
}

// A drafted box with chamfered windows through the bottom and a tall window through a
// wall (families_large_openings.h variant 3). The wall leans out going up, so the outer
// part of the window's top face overhangs the skin below: seen from below, a candidate
// outer face (4.1.1). The fillet rounding the window's inner edge runs into it
// tangentially; without a candidate transition edge there the cavity and the outside were
// one group, which 4.1.4 cannot split (every face outer, no parting line).
TEST(SeparationLoops, WindowTopSeenFromBelowStillSplitsInnerFromOuter) {
  auto staged = stage_test::RunGenerated("large_openings", 3, 20);
  ASSERT_TRUE(staged.ok()) << staged.status();
  const StagedPart& s = **staged;
  ASSERT_TRUE(s.HasLabels());
  EXPECT_FALSE(s.sep.parting_line.empty());
  EXPECT_TRUE(s.sep.parting_line_closed);
  const std::vector<FaceType> types = s.CombinedTypes();
  for (int f = 0; f < s.FaceCount(); ++f) {
    EXPECT_TRUE(stage_test::Accepts(s.labeled.faces[f], types[f]))
        << s.Describe(f) << ": got " << FaceTypeName(types[f]);
  }
}

// The same family (variant 3, seed 21): a wall window whose inner edge is rounded, the
// rounds along its top leaning down past the draft. Separation leaves those rounds and the
// window's top outside (candidate walls seen from below), so the loop of transition edges
// runs round the rounds, and the top, beyond them, is on no loop edge. It is still a piece
// of the lining between the window's outer and inner edge finishes (4.1.5 (c): the kept
// loop is a large through hole, its lining TRANSITION): the zone grown from the loop's
// lining takes it although it is an outer face.
TEST(SeparationLoops, WindowTopBehindRoundsLeftOutsideIsLining) {
  auto staged = stage_test::RunGenerated("large_openings", 3, 21);
  ASSERT_TRUE(staged.ok()) << staged.status();
  const StagedPart& s = **staged;
  ASSERT_TRUE(s.HasLabels());
  const std::vector<FaceType> types = s.CombinedTypes();
  int outer_lining = 0;
  for (int f = 0; f < s.FaceCount(); ++f) {
    const std::string& origin = s.labeled.faces[f].origin;
    const bool lining = origin.find("wall window") != std::string::npos &&
                        origin.find("lining") != std::string::npos;
    if (lining && s.sep.side[f] == Side::kOuter) {
      ++outer_lining;
      EXPECT_EQ(types[f], FaceType::kTransition) << s.Describe(f);
    }
    EXPECT_TRUE(stage_test::Accepts(s.labeled.faces[f], types[f]))
        << s.Describe(f) << ": got " << FaceTypeName(types[f]);
  }
  EXPECT_GT(outer_lining, 0) << "separation was meant to leave part of a lining outside";
}

}  // namespace
}  // namespace shellseg
