// Every real part of ../shared/corpus/real runs through the recognizer without error,
// every face gets one type and the counts add up; sane structure (a parting line on
// shells, groups that are connected protrusion sets).
#include <fstream>
#include <sstream>

#include "core/recognition.h"
#include "core/step_loader.h"
#include "gtest/gtest.h"

namespace shellseg {
namespace {

std::vector<std::string> CorpusFiles() {
  std::vector<std::string> files;
  std::ifstream manifest(std::string(SHELLSEG_SOURCE_DIR) + "/../shared/corpus/real/MANIFEST.tsv");
  std::string line;
  std::getline(manifest, line);
  while (std::getline(manifest, line)) files.push_back(line.substr(0, line.find('\t')));
  return files;
}

// The bytes of a corpus file; empty when it cannot be read (LoadStep then says so).
std::string ReadCorpusFile(const std::string& name) {
  std::ifstream in(std::string(SHELLSEG_SOURCE_DIR) + "/../shared/corpus/real/" + name,
                   std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

class CorpusTest : public ::testing::TestWithParam<std::string> {};

TEST_P(CorpusTest, RecognizesEverySolid) {
  const std::string bytes = ReadCorpusFile(GetParam());
  ASSERT_FALSE(bytes.empty()) << GetParam();
  auto loaded = LoadStep(bytes);
  ASSERT_TRUE(loaded.ok()) << loaded.status();
  for (const Part& part : loaded->parts) {
    auto r = Recognize(part, Params{});
    ASSERT_TRUE(r.ok()) << "solid " << part.solid_index << ": " << r.status();
    EXPECT_EQ(r->face_count, part.face_count);
    int sum = 0;
    for (int c : r->CountsByType()) sum += c;
    EXPECT_EQ(sum, part.face_count);
    for (const ProtrusionGroup& g : r->protrusion_groups) {
      EXPECT_FALSE(g.faces.empty());
      for (int f : g.faces) EXPECT_EQ(r->faces[f].protrusion_group_id, g.id);
    }
    for (int e : r->parting_line) {
      EXPECT_GE(e, 0);
      EXPECT_LT(e, r->edge_count);
    }
  }
}

// FreeCAD's 9 V battery cover: a plain box outside (side walls cut by split lines into
// coplanar strips along its thick bottom, a finger-grip ramp sunk into the bottom), the
// slide rails on the rim. Nothing stands out of its outer skin: no outer protrusion, and
// the strips are outer walls (tests/recognition/outer_faces_test.cc builds the case).
TEST(CorpusBatteryCover, OuterSkinHasNoProtrusion) {
  const std::string bytes = ReadCorpusFile("battery-9v-cover-freecad.step");
  ASSERT_FALSE(bytes.empty());
  auto loaded = LoadStep(bytes);
  ASSERT_TRUE(loaded.ok()) << loaded.status();
  ASSERT_EQ(loaded->parts.size(), 1u);
  auto r = Recognize(loaded->parts[0], Params{});
  ASSERT_TRUE(r.ok()) << r.status();
  const std::vector<int> counts = r->CountsByType();
  EXPECT_EQ(counts[static_cast<int>(FaceType::kOuterProtrusion)], 0);
  // Four sides, each in at least two pieces (the strip along the bottom, the wall).
  EXPECT_GE(counts[static_cast<int>(FaceType::kOuterWall)], 8);
  EXPECT_GE(counts[static_cast<int>(FaceType::kOuterBottom)], 1);
  for (const ProtrusionGroup& g : r->protrusion_groups) EXPECT_NE(g.side, Side::kOuter);
}

INSTANTIATE_TEST_SUITE_P(RealParts, CorpusTest, ::testing::ValuesIn(CorpusFiles()),
                         [](const auto& info) {
                           std::string n = info.param;
                           for (char& c : n) {
                             if (!isalnum(static_cast<unsigned char>(c))) c = '_';
                           }
                           return n;
                         });

}  // namespace
}  // namespace shellseg
