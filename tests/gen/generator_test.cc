// Invariants of every family in the table (GEN-A's and GEN-B's), a few variants each:
// valid closed single solid, every face labeled, labels survive the STEP and JSON round
// trips, groups well formed, deterministic for a seed. Per-family sanity checks live in
// families_test.cc (GEN-A) and families_outer_test.cc (GEN-B).
#include "tests/gen/generator.h"

#include <filesystem>
#include <fstream>

#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/gen/part_checks.h"

namespace shellseg::gen {
namespace {

using testing::ExpectJsonRoundTrip;
using testing::ExpectWellFormed;
using testing::StepData;

constexpr uint32_t kSeed = 1;
constexpr int kVariants = 2;

class EveryFamilyTest : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryFamilyTest, VariantsAreWellFormedAndRoundTrip) {
  // "large" parts take seconds each; one variant keeps the run short.
  const int variants = GetParam() == "large" ? 1 : kVariants;
  for (int v = 0; v < variants; ++v) {
    const LabeledPart* part = testing::CachedPart(GetParam(), v, kSeed);
    ASSERT_NE(part, nullptr);
    EXPECT_EQ(part->name, GetParam() + "-" + std::to_string(v));
    EXPECT_EQ(part->family, GetParam());
    EXPECT_EQ(part->seed, kSeed);
    ExpectWellFormed(*part);
    ExpectJsonRoundTrip(*part);
  }
}

TEST_P(EveryFamilyTest, DeterministicForASeed) {
  const LabeledPart* a = testing::CachedPart(GetParam(), 0, kSeed);
  absl::StatusOr<LabeledPart> b = Generate(GetParam(), 0, kSeed);
  ASSERT_NE(a, nullptr);
  ASSERT_TRUE(b.ok()) << b.status();
  EXPECT_EQ(LabelsToJson(*a), LabelsToJson(*b));
  // EXPECT_TRUE: a failure message of two STEP files would be unreadable.
  EXPECT_TRUE(StepData(a->step) == StepData(b->step)) << "STEP data differ";
}

INSTANTIATE_TEST_SUITE_P(Families, EveryFamilyTest, ::testing::ValuesIn(FamilyNames()),
                         [](const auto& info) { return info.param; });

TEST(GenerateTest, UnknownFamilyIsNotFound) {
  absl::StatusOr<LabeledPart> part = Generate("no_such_family", 0, 1);
  ASSERT_FALSE(part.ok());
  EXPECT_EQ(part.status().code(), absl::StatusCode::kNotFound);
}

TEST(GenerateTest, NegativeVariantIsInvalid) {
  absl::StatusOr<LabeledPart> part = Generate("open_box", -1, 1);
  ASSERT_FALSE(part.ok());
  EXPECT_EQ(part.status().code(), absl::StatusCode::kInvalidArgument);
}

TEST(GenerateTest, SeedsGiveDifferentParts) {
  absl::StatusOr<LabeledPart> a = Generate("open_box", 0, 1);
  absl::StatusOr<LabeledPart> b = Generate("open_box", 0, 2);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_TRUE(StepData(a->step) != StepData(b->step));
}

class LoadLabeledPartTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("shellseg_gen_load_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
    absl::StatusOr<LabeledPart> part = Generate("open_box", 0, 1);
    ASSERT_TRUE(part.ok()) << part.status();
    part_ = *std::move(part);
    step_ = (dir_ / "p.step").string();
    std::ofstream(step_, std::ios::binary) << part_.step;
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string WriteLabels(const std::string& text) {
    const std::string path = (dir_ / "p.labels.json").string();
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }
  std::filesystem::path dir_;
  LabeledPart part_;
  std::string step_;
};

TEST_F(LoadLabeledPartTest, MissingFileIsNotFound) {
  absl::StatusOr<LabeledPart> p = LoadLabeledPart(step_, (dir_ / "none.json").string());
  ASSERT_FALSE(p.ok());
  EXPECT_EQ(p.status().code(), absl::StatusCode::kNotFound);
}

TEST_F(LoadLabeledPartTest, MalformedJsonIsInvalid) {
  absl::StatusOr<LabeledPart> p = LoadLabeledPart(step_, WriteLabels("{\"name\": [1,"));
  ASSERT_FALSE(p.ok());
  EXPECT_EQ(p.status().code(), absl::StatusCode::kInvalidArgument);
}

TEST_F(LoadLabeledPartTest, UnknownFaceTypeIsInvalid) {
  std::string json = LabelsToJson(part_);
  const size_t at = json.find("\"OUTER_BOTTOM\"");
  ASSERT_NE(at, std::string::npos);
  json.replace(at, 14, "\"OUTER_BOTTOMX\"");
  absl::StatusOr<LabeledPart> p = LoadLabeledPart(step_, WriteLabels(json));
  ASSERT_FALSE(p.ok());
  EXPECT_THAT(std::string(p.status().message()), ::testing::HasSubstr("OUTER_BOTTOMX"));
}

TEST_F(LoadLabeledPartTest, FaceCountMismatchIsInvalid) {
  LabeledPart fewer = part_;
  fewer.faces.pop_back();
  absl::StatusOr<LabeledPart> p = LoadLabeledPart(step_, WriteLabels(LabelsToJson(fewer)));
  ASSERT_FALSE(p.ok());
  EXPECT_EQ(p.status().code(), absl::StatusCode::kInvalidArgument);
}

TEST_F(LoadLabeledPartTest, NotStepIsInvalid) {
  const std::string bad = (dir_ / "bad.step").string();
  std::ofstream(bad) << "hello";
  absl::StatusOr<LabeledPart> p = LoadLabeledPart(bad, WriteLabels(LabelsToJson(part_)));
  ASSERT_FALSE(p.ok());
  EXPECT_EQ(p.status().code(), absl::StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace shellseg::gen
