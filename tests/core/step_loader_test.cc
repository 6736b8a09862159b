#include "core/step_loader.h"

#include <fstream>
#include <sstream>

#include <BRepAlgoAPI_Fuse.hxx>
#include <BRepBndLib.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepGProp.hxx>
#include <BRep_Builder.hxx>
#include <GProp_GProps.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS_Shell.hxx>
#include <Bnd_Box.hxx>
#include <TopExp.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS_Compound.hxx>

#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace shellseg {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

std::string BoxStep(double x, double y, double z) {
  auto step = WriteStep(BRepPrimAPI_MakeBox(x, y, z).Shape());
  EXPECT_TRUE(step.ok()) << step.status();
  return *step;
}

TEST(StepLoaderTest, ReadsABoxFromMemory) {
  const std::string step = BoxStep(10, 20, 30);
  auto loaded = LoadStep(step);
  ASSERT_TRUE(loaded.ok()) << loaded.status();
  ASSERT_EQ(loaded->parts.size(), 1u);
  EXPECT_EQ(loaded->parts[0].face_count, 6);
  EXPECT_EQ(loaded->parts[0].face_offset, 0);
  Bnd_Box bb;
  BRepBndLib::Add(loaded->parts[0].shape, bb);
  double x0, y0, z0, x1, y1, z1;
  bb.Get(x0, y0, z0, x1, y1, z1);
  EXPECT_NEAR(z1 - z0, 30.0, 1e-3);
}

TEST(StepLoaderTest, EmptyInputIsInvalidArgument) {
  auto loaded = LoadStep("");
  ASSERT_EQ(loaded.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(loaded.status().message(), HasSubstr("empty"));
}

TEST(StepLoaderTest, NonStepBytesAreInvalidArgument) {
  auto loaded = LoadStep("solid cube\n facet normal 0 0 1\nendsolid\n");
  ASSERT_EQ(loaded.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(loaded.status().message(), HasSubstr("not a STEP file"));
}

TEST(StepLoaderTest, TruncatedFileIsInvalidArgument) {
  const std::string step = BoxStep(10, 10, 10);
  auto loaded = LoadStep(std::string_view(step).substr(0, step.size() / 2));
  ASSERT_EQ(loaded.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(loaded.status().message(), HasSubstr("truncated"));
}

TEST(StepLoaderTest, FileWithoutSolidIsInvalidArgument) {
  const std::string step =
      "ISO-10303-21;\nHEADER;\nFILE_DESCRIPTION((''),'2;1');\n"
      "FILE_NAME('x','2026-01-01T00:00:00',(''),(''),'','','');\n"
      "FILE_SCHEMA(('AUTOMOTIVE_DESIGN { 1 0 10303 214 1 1 1 1 }'));\nENDSEC;\n"
      "DATA;\n#1=CARTESIAN_POINT('',(0.,0.,0.));\nENDSEC;\nEND-ISO-10303-21;\n";
  auto loaded = LoadStep(step);
  ASSERT_EQ(loaded.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(loaded.status().message(), HasSubstr("no"));
}

// CATIA V5 and Creo export an assembly as one file of references plus one file per
// part; the reference file alone has no geometry, and the error says which files to send.
TEST(StepLoaderTest, AssemblyOfExternalReferencesNamesThePartFiles) {
  const std::string step = R"(ISO-10303-21;
HEADER;
FILE_DESCRIPTION((''),'2;1');
FILE_NAME('asm.stp','2026-12-14T00:00:00',(''),(''),'','','');
FILE_SCHEMA(('AUTOMOTIVE_DESIGN { 1 0 10303 214 1 1 1 1 }'));
ENDSEC;
DATA;
#1=DOCUMENT_TYPE('');
#2=DOCUMENT_FILE('lid_part.stp','','',#1,'',$);
#3=DOCUMENT_FILE('base_part.stp','','',#1,'',$);
#4=DOCUMENT_FILE('lid_part.stp','','',#1,'',$);
ENDSEC;
END-ISO-10303-21;
)";
  auto loaded = LoadStep(step);
  ASSERT_FALSE(loaded.ok());
  EXPECT_EQ(loaded.status().code(), absl::StatusCode::kInvalidArgument);
  const std::string message(loaded.status().message());
  EXPECT_THAT(message, HasSubstr("refers to 2 external part files"));
  EXPECT_THAT(message, HasSubstr("lid_part.stp"));
  EXPECT_THAT(message, HasSubstr("base_part.stp"));
}

TEST(StepLoaderTest, GarbageAfterHeaderIsInvalidArgumentNotACrash) {
  std::string step = BoxStep(10, 10, 10);
  const size_t data = step.find("DATA;");
  ASSERT_NE(data, std::string::npos);
  std::string broken = step.substr(0, data + 5) + "\n#1=((((((garbage;\n#2=FOO(#1,#3);\n" +
                       "ENDSEC;\nEND-ISO-10303-21;\n";
  auto loaded = LoadStep(broken);
  EXPECT_EQ(loaded.status().code(), absl::StatusCode::kInvalidArgument);
}

// A surface-model export: the part's closed shell with no solid entity around it (as
// SHELL_BASED_SURFACE_MODEL). It bounds a solid, so it loads as one part with the file's
// faces, oriented outward (positive volume); an open shell still bounds nothing.
TEST(StepLoaderTest, ClosedShellWithoutSolidLoadsAsAPart) {
  const TopoDS_Shell shell = BRepPrimAPI_MakeBox(gp_Pnt(0, 0, 0), 20, 10, 5).Shell();
  auto step = WriteStep(shell);
  ASSERT_TRUE(step.ok()) << step.status();
  EXPECT_THAT(*step, Not(HasSubstr("MANIFOLD_SOLID_BREP")));
  auto loaded = LoadStep(*step);
  ASSERT_TRUE(loaded.ok()) << loaded.status();
  ASSERT_EQ(loaded->parts.size(), 1u);
  const Part& part = loaded->parts[0];
  EXPECT_EQ(part.shape.ShapeType(), TopAbs_SOLID);
  EXPECT_EQ(part.face_count, 6);
  EXPECT_EQ(part.face_offset, 0);
  EXPECT_EQ(part.name, "closed-shell-0");
  GProp_GProps props;
  BRepGProp::VolumeProperties(part.shape, props);
  EXPECT_NEAR(props.Mass(), 20.0 * 10.0 * 5.0, 1e-6);

  // The same box with its top face left out: an open shell, no part.
  BRep_Builder b;
  TopoDS_Shell open;
  b.MakeShell(open);
  int kept = 0;
  for (TopExp_Explorer ex(shell, TopAbs_FACE); ex.More(); ex.Next()) {
    if (kept++ < 5) b.Add(open, ex.Current());
  }
  auto open_step = WriteStep(open);
  ASSERT_TRUE(open_step.ok()) << open_step.status();
  auto open_loaded = LoadStep(*open_step);
  ASSERT_EQ(open_loaded.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(open_loaded.status().message(), HasSubstr("no closed shell"));
}

TEST(StepLoaderTest, SeveralSolidsYieldEachWithFaceOffsets) {
  BRep_Builder b;
  TopoDS_Compound c;
  b.MakeCompound(c);
  b.Add(c, BRepPrimAPI_MakeBox(10, 10, 10).Shape());
  b.Add(c, BRepPrimAPI_MakeBox(gp_Pnt(20, 0, 0), 5, 5, 5).Shape());
  auto step = WriteStep(c);
  ASSERT_TRUE(step.ok());
  auto loaded = LoadStep(*step);
  ASSERT_TRUE(loaded.ok()) << loaded.status();
  ASSERT_EQ(loaded->parts.size(), 2u);
  EXPECT_EQ(loaded->parts[0].face_offset, 0);
  EXPECT_EQ(loaded->parts[1].face_offset, 6);
  EXPECT_EQ(loaded->parts[1].solid_index, 1);
}

TEST(StepLoaderTest, ConvertsMetresToMillimetres) {
  std::string step = BoxStep(2, 2, 2);
  // Declare the file's length unit as metres instead of millimetres.
  const size_t pos = step.find("SI_UNIT(.MILLI.,.METRE.)");
  ASSERT_NE(pos, std::string::npos);
  step.replace(pos, std::string("SI_UNIT(.MILLI.,.METRE.)").size(), "SI_UNIT($,.METRE.)");
  auto loaded = LoadStep(step);
  ASSERT_TRUE(loaded.ok()) << loaded.status();
  Bnd_Box bb;
  BRepBndLib::Add(loaded->parts[0].shape, bb);
  double x0, y0, z0, x1, y1, z1;
  bb.Get(x0, y0, z0, x1, y1, z1);
  EXPECT_NEAR(x1 - x0, 2000.0, 1.0);
}

TEST(StepLoaderTest, ReadsEveryRealCorpusPart) {
  const std::string dir = std::string(SHELLSEG_SOURCE_DIR) + "/../shared/corpus/real/";
  std::ifstream manifest(dir + "MANIFEST.tsv");
  ASSERT_TRUE(manifest.good()) << "corpus manifest missing at " << dir;
  std::string line;
  std::getline(manifest, line);  // header
  int files = 0;
  while (std::getline(manifest, line)) {
    const std::string file = line.substr(0, line.find('\t'));
    std::ifstream in(dir + file, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    auto loaded = LoadStep(ss.str());
    ASSERT_TRUE(loaded.ok()) << file << ": " << loaded.status();
    EXPECT_FALSE(loaded->parts.empty()) << file;
    ++files;
  }
  EXPECT_GE(files, 20);
}

}  // namespace
}  // namespace shellseg
