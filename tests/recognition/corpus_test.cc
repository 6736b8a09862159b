// Every real part of ../shared/corpus/real runs through the recognizer without error,
// every face gets one type and the counts add up; sane structure (a parting line on
// shells, groups that are connected protrusion sets).
#include <cmath>
#include <fstream>
#include <string>
#include <vector>
#include <sstream>

#include <BRepAdaptor_Surface.hxx>
#include <BRepBndLib.hxx>
#include <BRepGProp.hxx>
#include <Bnd_Box.hxx>
#include <TopoDS.hxx>
#include <GProp_GProps.hxx>
#include <TopAbs_ShapeEnum.hxx>
#include <TopExp.hxx>
#include <TopTools_IndexedMapOfShape.hxx>

#include "absl/status/statusor.h"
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

// Solid `solid` of corpus file `name`, recognized with the default Params.
struct RecognizedSolid {
  Part part;
  Recognition recognition;
};
absl::StatusOr<RecognizedSolid> RecognizeCorpusSolid(const std::string& name, size_t solid) {
  const std::string bytes = ReadCorpusFile(name);
  if (bytes.empty()) return absl::NotFoundError("cannot read corpus file " + name);
  auto loaded = LoadStep(bytes);
  if (!loaded.ok()) return loaded.status();
  if (loaded->parts.size() <= solid) {
    return absl::NotFoundError(name + " has " + std::to_string(loaded->parts.size()) +
                               " solids");
  }
  RecognizedSolid out{loaded->parts[solid], {}};
  auto r = Recognize(out.part, Params{});
  if (!r.ok()) return r.status();
  out.recognition = *std::move(r);
  return out;
}

// Each face's area (mm²), in face index order.
std::vector<double> FaceAreas(const Part& part) {
  TopTools_IndexedMapOfShape faces;
  TopExp::MapShapes(part.shape, TopAbs_FACE, faces);
  std::vector<double> areas;
  for (int i = 1; i <= faces.Extent(); ++i) {
    GProp_GProps props;
    BRepGProp::SurfaceProperties(faces(i), props);
    areas.push_back(props.Mass());
  }
  return areas;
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

// Ploopy's Adept base (SolidWorks, solid 5): a tray whose walls carry a 15° draft, tilted
// 10° in the assembly, with two latch pockets sunk into the foot of its front wall. Its
// drafted walls run up to the parting line: every large outer face is outer skin (wall or
// bottom), never the top of a protrusion (4.4.5.1 (2), as 9-2 (a)).
TEST(CorpusPloopyBase, DraftedWallsOnThePartingLineStayOuterWall) {
  auto solid = RecognizeCorpusSolid("ploopy-adept-trackball-rev3-solidworks.step", 5);
  ASSERT_TRUE(solid.ok()) << solid.status();
  const Recognition& r = solid->recognition;
  const std::vector<double> areas = FaceAreas(solid->part);
  ASSERT_EQ(areas.size(), r.faces.size());
  int large_walls = 0;
  for (size_t f = 0; f < areas.size(); ++f) {
    const FaceResult& fr = r.faces[f];
    if (fr.side != Side::kOuter || areas[f] < 200) continue;  // mm²
    EXPECT_TRUE(fr.type == FaceType::kOuterWall || fr.type == FaceType::kOuterBottom)
        << "face " << f << " (" << areas[f] << " mm²): " << FaceTypeName(fr.type);
    large_walls += fr.type == FaceType::kOuterWall ? 1 : 0;
  }
  EXPECT_GE(large_walls, 4);
}

// The Endgame trackball carrying case body (Onshape, solid 2): a box opening along +Y,
// the word ENDGAME engraved into its back, two clip tabs and a large round window on its
// front. The letters are a detail, no concave region between substantial protrusions
// (4.4.3.5): the wall type is NON_CONCAVE; their sides see each other through the wall,
// which is no protrusion (4.4.5.2 (B)), so the large front and back faces stay outer
// wall (tests/recognition/outer_faces_test.cc builds engraved grooves in a box shell).
TEST(CorpusCarryingCase, EngravedLettersLeaveTheWallsOuterWall) {
  auto solid = RecognizeCorpusSolid("endgame-trackball-carrying-case-onshape.step", 2);
  ASSERT_TRUE(solid.ok()) << solid.status();
  const Recognition& r = solid->recognition;
  EXPECT_EQ(r.outer_wall, ConcavityType::kNonConcave);
  const std::vector<double> areas = FaceAreas(solid->part);
  ASSERT_EQ(areas.size(), r.faces.size());
  int large = 0;
  for (size_t f = 0; f < areas.size(); ++f) {
    const FaceResult& fr = r.faces[f];
    if (fr.side != Side::kOuter || areas[f] < 1000) continue;  // mm²
    ++large;
    EXPECT_TRUE(fr.type == FaceType::kOuterWall || fr.type == FaceType::kOuterBottom)
        << "face " << f << " (" << areas[f] << " mm²): " << FaceTypeName(fr.type);
  }
  EXPECT_GE(large, 2);  // the front and the back
}

// The Endgame trackball carrying case bowl (Onshape, solid 0): a round bowl whose mouth
// carries a flat flange top 7.7 mm wide with three nut traps, a short vertical edge band
// round it and a large round under it. The parting line runs round the band's foot
// (mostly two long arcs); the flange top is the rim behind it (4.2.4) and the bowl hangs
// from it: no large inner face is a protrusion. Both read INNER_PROTRUSION while the rim
// zone measured the plan distance to the arcs by their chords
// (tests/recognition/transition_test.cc builds a flanged cup).
TEST(CorpusCarryingCase, FlangeTopOfTheBowlIsTheRim) {
  auto solid = RecognizeCorpusSolid("endgame-trackball-carrying-case-onshape.step", 0);
  ASSERT_TRUE(solid.ok()) << solid.status();
  const Recognition& r = solid->recognition;
  const std::vector<double> areas = FaceAreas(solid->part);
  ASSERT_EQ(areas.size(), r.faces.size());
  int large = 0, rim = 0;
  for (size_t f = 0; f < areas.size(); ++f) {
    const FaceResult& fr = r.faces[f];
    if (fr.side != Side::kInner || areas[f] < 1000) continue;  // mm²: flange top, bowl
    ++large;
    EXPECT_NE(fr.type, FaceType::kInnerProtrusion) << "face " << f << " (" << areas[f] << " mm²)";
    rim += fr.type == FaceType::kTransition ? 1 : 0;
  }
  EXPECT_GE(large, 2);
  EXPECT_EQ(rim, 1);  // the flange top
}

// The Endgame trackball bottom (Onshape, solid 0): a mounting tab stands on the floor
// against a wall, its vertical edge rounded (convex, r 1 mm) and run into the wall by a
// concave root fillet (r 2 mm), the round standing on a foot patch. At the top a sliver
// of the tab's face (0.9 mm²) meets the round over 0.16 mm where the root fillet ends: on
// the root fillet's side of the round, not at the far end of its turn, so the round does
// not join it (fillets, step 5); joining it (session 17's reverted rule), the round and
// its foot patch read TRANSITION. The tab's round stays its protrusion's (4.3.4).
TEST(CorpusTrackballBottom, TabRoundStaysProtrusion) {
  auto solid = RecognizeCorpusSolid("endgame-trackball-bottom-onshape.step", 0);
  ASSERT_TRUE(solid.ok()) << solid.status();
  const Recognition& r = solid->recognition;
  TopTools_IndexedMapOfShape faces;
  TopExp::MapShapes(solid->part.shape, TopAbs_FACE, faces);
  ASSERT_EQ(static_cast<size_t>(faces.Extent()), r.faces.size());
  int rounds = 0;
  for (int i = 1; i <= faces.Extent(); ++i) {
    BRepAdaptor_Surface surface(TopoDS::Face(faces(i)));
    if (surface.GetType() != GeomAbs_Cylinder) continue;
    const gp_Cylinder cylinder = surface.Cylinder();
    if (std::abs(cylinder.Radius() - 1.0) > 1e-6 ||
        cylinder.Axis().Direction().IsParallel(gp_Dir(0, 0, 1), 1e-6) == false) {
      continue;
    }
    Bnd_Box box;
    BRepBndLib::Add(faces(i), box);
    double x0, y0, z0, x1, y1, z1;
    box.Get(x0, y0, z0, x1, y1, z1);
    // The round standing on its foot patch (2 mm above the floor) up to the tab's top.
    const FaceResult& fr = r.faces[i - 1];
    if (fr.side != Side::kInner || z0 < 1.0 || z0 > 2.5 || z1 < 12.5) continue;
    ++rounds;
    EXPECT_EQ(fr.type, FaceType::kInnerProtrusion) << "face " << i - 1;
  }
  EXPECT_EQ(rounds, 1);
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
