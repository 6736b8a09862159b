// The server's answers on real parts: chunking does not change them, they equal
// the in-process recognizer's, several solids give one result set each, and each
// call leaves one structured log line.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <set>

#include "core/recognition.h"
#include "core/step_loader.h"
#include "proto/convert.h"
#include "server_test_util.h"

namespace shellseg::testing {
namespace {

using ::testing::HasSubstr;

class ServerRecognizeTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { server_ = new TestServer({"--workers=2", "--queue_length=4"}); }
  static void TearDownTestSuite() {
    delete server_;
    server_ = nullptr;
  }
  void SetUp() override { ASSERT_TRUE(server_->ok()); }

  static TestServer* server_;
};
TestServer* ServerRecognizeTest::server_ = nullptr;

// Timings differ from run to run; everything else must not.
v1::SolidSummary WithoutTimings(v1::SolidSummary summary) {
  summary.clear_timings();
  return summary;
}

// Checks the stream's shape for one call: per solid, progress, then face
// batches covering every face once, then the summary; solids in ascending order.
void ExpectWellFormedStream(const CallResult& result, const std::vector<int>& solids) {
  std::vector<int> summary_order;
  std::map<int, std::set<int>> faces_seen;
  int current_solid = -1;
  for (const v1::RecognizeResponse& r : result.responses) {
    if (r.has_progress()) {
      EXPECT_GE(r.progress().fraction(), 0.0);
      EXPECT_LE(r.progress().fraction(), 1.0);
      EXPECT_FALSE(r.progress().stage().empty());
      if (r.progress().solid_index() >= 0) current_solid = r.progress().solid_index();
    } else if (r.has_faces()) {
      const int solid = r.faces().solid_index();
      EXPECT_EQ(solid, current_solid) << "faces of a solid come after its progress";
      for (const v1::FaceResult& f : r.faces().faces()) {
        EXPECT_TRUE(faces_seen[solid].insert(f.index()).second) << "face " << f.index() << " twice";
        EXPECT_NE(f.type(), v1::FACE_TYPE_UNSPECIFIED);
        EXPECT_NE(f.side(), v1::SIDE_UNSPECIFIED);
        EXPECT_GT(f.area_mm2(), 0.0);
      }
    } else if (r.has_summary()) {
      const v1::SolidSummary& s = r.summary();
      summary_order.push_back(s.solid_index());
      EXPECT_EQ(static_cast<int>(faces_seen[s.solid_index()].size()), s.face_count())
          << "every face of solid " << s.solid_index() << " before its summary";
      if (!faces_seen[s.solid_index()].empty()) {
        EXPECT_EQ(*faces_seen[s.solid_index()].begin(), 0);
        EXPECT_EQ(*faces_seen[s.solid_index()].rbegin(), s.face_count() - 1);
      }
      EXPECT_NE(s.transition_type(), v1::TRANSITION_TYPE_UNSPECIFIED);
      EXPECT_NE(s.outer_bottom_type(), v1::CONCAVITY_TYPE_UNSPECIFIED);
      EXPECT_NE(s.outer_wall_type(), v1::CONCAVITY_TYPE_UNSPECIFIED);
      EXPECT_EQ(s.server_version(), SHELLSEG_VERSION);
      int counted = 0;
      for (const v1::FaceTypeCount& c : s.face_type_counts()) counted += c.count();
      EXPECT_EQ(counted, s.face_count());
    }
  }
  EXPECT_EQ(summary_order, solids);
}

TEST_F(ServerRecognizeTest, ChunkSizeDoesNotChangeTheAnswer) {
  const std::string step = ReadSourceFile(kOneSolidPart);
  auto stub = server_->NewStub();
  std::vector<CallResult> results;
  for (size_t chunk_size : {size_t{1}, size_t{64} << 10, step.size()}) {
    CallSpec spec;
    spec.step = step;
    spec.chunk_size = chunk_size;
    spec.options.set_step_size_bytes(step.size());
    results.push_back(Recognize(*stub, spec));
    const CallResult& r = results.back();
    ASSERT_TRUE(r.status.ok()) << "chunk " << chunk_size << ": " << r.status.error_message();
    ExpectWellFormedStream(r, {0});
  }
  for (size_t i = 1; i < results.size(); ++i) {
    const auto expected_faces = results[0].FacesBySolid();
    const auto actual_faces = results[i].FacesBySolid();
    ASSERT_EQ(expected_faces.size(), actual_faces.size());
    for (const auto& [solid, faces] : expected_faces) {
      ASSERT_EQ(faces.size(), actual_faces.at(solid).size());
      for (size_t f = 0; f < faces.size(); ++f) {
        EXPECT_EQ(faces[f].SerializeAsString(), actual_faces.at(solid)[f].SerializeAsString())
            << "call " << i << " face " << f;
      }
    }
    EXPECT_EQ(WithoutTimings(results[0].Summaries().at(0)).SerializeAsString(),
              WithoutTimings(results[i].Summaries().at(0)).SerializeAsString());
  }
}

TEST_F(ServerRecognizeTest, AnswerEqualsInProcessRecognition) {
  const std::string step = ReadSourceFile(kTwoSolidPart);
  auto stub = server_->NewStub();
  CallSpec spec;
  spec.step = step;
  const CallResult remote = Recognize(*stub, spec);
  ASSERT_TRUE(remote.status.ok()) << remote.status.error_message();

  absl::StatusOr<LoadedStep> loaded = LoadStep(step);
  ASSERT_TRUE(loaded.ok()) << loaded.status();
  const std::vector<v1::SolidSummary> summaries = remote.Summaries();
  const auto remote_faces = remote.FacesBySolid();
  ASSERT_EQ(summaries.size(), loaded->parts.size());
  for (const Part& part : loaded->parts) {
    absl::StatusOr<Recognition> local = Recognize(part, Params{});
    ASSERT_TRUE(local.ok()) << local.status();
    std::vector<v1::FaceResult> local_faces;
    for (const v1::FaceResults& batch : FaceResultsToProto(part.solid_index, *local)) {
      local_faces.insert(local_faces.end(), batch.faces().begin(), batch.faces().end());
    }
    const std::vector<v1::FaceResult>& server_faces = remote_faces.at(part.solid_index);
    ASSERT_EQ(local_faces.size(), server_faces.size());
    for (size_t f = 0; f < local_faces.size(); ++f) {
      EXPECT_EQ(local_faces[f].SerializeAsString(), server_faces[f].SerializeAsString())
          << "solid " << part.solid_index << " face " << f;
    }
    v1::SolidSummary expected = SummaryToProto(part, *local, *loaded, SHELLSEG_VERSION);
    EXPECT_EQ(WithoutTimings(expected).SerializeAsString(),
              WithoutTimings(summaries[static_cast<size_t>(part.solid_index)]).SerializeAsString())
        << "solid " << part.solid_index;
  }
}

TEST_F(ServerRecognizeTest, SeveralSolidsGetOneResultSetEach) {
  const std::string step = ReadSourceFile(kTwoSolidPart);
  absl::StatusOr<LoadedStep> loaded = LoadStep(step);
  ASSERT_TRUE(loaded.ok()) << loaded.status();
  ASSERT_EQ(loaded->parts.size(), 2u);
  auto stub = server_->NewStub();
  CallSpec spec;
  spec.step = step;
  const CallResult r = Recognize(*stub, spec);
  ASSERT_TRUE(r.status.ok()) << r.status.error_message();
  ExpectWellFormedStream(r, {0, 1});
  const std::vector<v1::SolidSummary> summaries = r.Summaries();
  for (const v1::SolidSummary& s : summaries) {
    const Part& part = loaded->parts[static_cast<size_t>(s.solid_index())];
    EXPECT_EQ(s.solid_name(), part.name);
    EXPECT_EQ(s.solid_count(), 2);
    EXPECT_EQ(s.face_count(), part.face_count);
    EXPECT_EQ(s.face_offset(), part.face_offset);
  }
  // The file's face map is the concatenation of the solids' maps.
  EXPECT_EQ(summaries[1].face_offset(), summaries[0].face_count());
}

TEST_F(ServerRecognizeTest, SelectedSolidsOnly) {
  const std::string step = ReadSourceFile(kTwoSolidPart);
  auto stub = server_->NewStub();
  CallSpec spec;
  spec.step = step;
  spec.options.add_solids(1);
  spec.options.add_solids(1);  // duplicates are ignored
  const CallResult r = Recognize(*stub, spec);
  ASSERT_TRUE(r.status.ok()) << r.status.error_message();
  ExpectWellFormedStream(r, {1});

  spec.options.clear_solids();
  spec.options.add_solids(7);
  const CallResult missing = Recognize(*stub, spec);
  EXPECT_EQ(missing.status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_THAT(missing.status.error_message(), HasSubstr("no solid 7"));
}

TEST_F(ServerRecognizeTest, ExplicitDefaultsEqualUnsetParameters) {
  const std::string step = ReadSourceFile(kOneSolidPart);
  auto stub = server_->NewStub();
  CallSpec unset;
  unset.step = step;
  CallSpec explicit_defaults = unset;
  SetParamsInOptions(Params{}, &explicit_defaults.options);
  const CallResult a = Recognize(*stub, unset);
  const CallResult b = Recognize(*stub, explicit_defaults);
  ASSERT_TRUE(a.status.ok()) << a.status.error_message();
  ASSERT_TRUE(b.status.ok()) << b.status.error_message();
  EXPECT_EQ(WithoutTimings(a.Summaries().at(0)).SerializeAsString(),
            WithoutTimings(b.Summaries().at(0)).SerializeAsString());
}

// Within the paper's draft angle (4.1.1) a direction reads the part the same.
constexpr double kOpeningToleranceDeg = 3.0;

Vec3 FromProto(const v1::Vec3& v) { return {v.x(), v.y(), v.z()}; }

// The part as designed, turned a quarter turn about +X: +Z goes to -Y (and -Z to +Y).
Vec3 QuarterTurnAboutX(const Vec3& v) { return {v.x, -v.z, v.y}; }

std::map<v1::FaceType, int> TypeCounts(const v1::SolidSummary& s) {
  std::map<v1::FaceType, int> counts;
  for (const v1::FaceTypeCount& c : s.face_type_counts()) counts[c.type()] = c.count();
  return counts;
}

// A real part that does not open along +Z: the service finds its opening (reported in
// the file's own coordinates) and reads it as it reads the upright part.
TEST_F(ServerRecognizeTest, TurnedPartGetsItsOpeningDirectionChosen) {
  auto stub = server_->NewStub();
  CallSpec upright;
  upright.step = ReadSourceFile(kTwoSolidPart);
  CallSpec turned;
  turned.step = TurnedStep(kTwoSolidPart, {1, 0, 0}, 90);
  const CallResult a = Recognize(*stub, upright);
  const CallResult b = Recognize(*stub, turned);
  ASSERT_TRUE(a.status.ok()) << a.status.error_message();
  ASSERT_TRUE(b.status.ok()) << b.status.error_message();
  ExpectWellFormedStream(b, {0, 1});
  const std::vector<v1::SolidSummary> as = a.Summaries(), bs = b.Summaries();
  ASSERT_EQ(as.size(), 2u);
  ASSERT_EQ(bs.size(), 2u);
  // Solid 0 (the enclosure) opens along +Z as designed; solid 1 (its lid) along -Z.
  EXPECT_LT(AngleDeg(FromProto(as[0].opening_direction()), {0, 0, 1}), kOpeningToleranceDeg);
  EXPECT_LT(AngleDeg(FromProto(bs[0].opening_direction()), {0, -1, 0}), kOpeningToleranceDeg)
      << bs[0].opening_direction().ShortDebugString();
  for (size_t i = 0; i < 2; ++i) {
    SCOPED_TRACE("solid " + std::to_string(i));
    EXPECT_TRUE(as[i].opening_direction_auto());
    EXPECT_TRUE(bs[i].opening_direction_auto());
    EXPECT_NEAR(FromProto(bs[i].opening_direction()).Norm(), 1.0, 1e-9);
    EXPECT_LT(AngleDeg(FromProto(bs[i].opening_direction()),
                       QuarterTurnAboutX(FromProto(as[i].opening_direction()))),
              kOpeningToleranceDeg);
    EXPECT_GT(bs[i].opening_direction_confidence(), 0.0);
    EXPECT_LE(bs[i].opening_direction_confidence(), 1.0);
    EXPECT_EQ(bs[i].face_count(), as[i].face_count());
    EXPECT_EQ(TypeCounts(bs[i]), TypeCounts(as[i]));
    EXPECT_EQ(bs[i].transition_type(), as[i].transition_type());
  }
}

// auto_opening_direction off: the client's direction is used as given, right or wrong;
// a direction without auto_opening_direction means the same (clients that predate it).
TEST_F(ServerRecognizeTest, ExplicitDirectionIsRespectedWithAutoOff) {
  auto stub = server_->NewStub();
  const std::string turned = TurnedStep(kTwoSolidPart, {1, 0, 0}, 90);
  CallSpec automatic;
  automatic.step = turned;
  automatic.options.add_solids(0);
  const CallResult chosen = Recognize(*stub, automatic);
  ASSERT_TRUE(chosen.status.ok()) << chosen.status.error_message();

  // The right direction, given: the same answer as the automatic choice.
  CallSpec right = automatic;
  right.options.set_auto_opening_direction(false);
  right.options.mutable_opening_direction()->set_y(-1);
  const CallResult r = Recognize(*stub, right);
  ASSERT_TRUE(r.status.ok()) << r.status.error_message();
  const v1::SolidSummary rs = r.Summaries().at(0);
  EXPECT_FALSE(rs.opening_direction_auto());
  EXPECT_EQ(rs.opening_direction_confidence(), 0.0);
  EXPECT_LT(AngleDeg(FromProto(rs.opening_direction()), {0, -1, 0}), 1e-9);
  EXPECT_EQ(TypeCounts(rs), TypeCounts(chosen.Summaries().at(0)));

  // +Z with auto off on a part that opens along -Y: wrong, but what was asked.
  for (const bool say_auto_off : {true, false}) {
    SCOPED_TRACE(say_auto_off ? "auto_opening_direction = false" : "auto unset");
    CallSpec wrong = automatic;
    if (say_auto_off) wrong.options.set_auto_opening_direction(false);
    wrong.options.mutable_opening_direction()->set_z(1);
    const CallResult w = Recognize(*stub, wrong);
    ASSERT_TRUE(w.status.ok()) << w.status.error_message();
    const v1::SolidSummary ws = w.Summaries().at(0);
    EXPECT_FALSE(ws.opening_direction_auto());
    EXPECT_LT(AngleDeg(FromProto(ws.opening_direction()), {0, 0, 1}), 1e-9);
    EXPECT_NE(TypeCounts(ws), TypeCounts(chosen.Summaries().at(0)))
        << "reading the part along +Z should change its face types";
  }

  // Auto on with a direction: the direction is only the default; the part's own
  // opening wins.
  CallSpec hint = automatic;
  hint.options.set_auto_opening_direction(true);
  hint.options.mutable_opening_direction()->set_z(1);
  const CallResult h = Recognize(*stub, hint);
  ASSERT_TRUE(h.status.ok()) << h.status.error_message();
  EXPECT_TRUE(h.Summaries().at(0).opening_direction_auto());
  EXPECT_LT(AngleDeg(FromProto(h.Summaries().at(0).opening_direction()), {0, -1, 0}),
            kOpeningToleranceDeg);
}

TEST_F(ServerRecognizeTest, ProgressStartsWithReadingAndRisesPerSolid) {
  auto stub = server_->NewStub();
  CallSpec spec;
  spec.step = ReadSourceFile(kTwoSolidPart);
  const CallResult r = Recognize(*stub, spec);
  ASSERT_TRUE(r.status.ok()) << r.status.error_message();
  ASSERT_FALSE(r.responses.empty());
  ASSERT_TRUE(r.responses.front().has_progress());
  EXPECT_EQ(r.responses.front().progress().solid_index(), -1);
  EXPECT_EQ(r.responses.front().progress().stage(), "read_step");
  std::map<int, double> last_fraction;
  for (const v1::RecognizeResponse& response : r.responses) {
    if (!response.has_progress() || response.progress().solid_index() < 0) continue;
    const v1::Progress& p = response.progress();
    auto [it, inserted] = last_fraction.try_emplace(p.solid_index(), p.fraction());
    if (!inserted) {
      EXPECT_GE(p.fraction(), it->second) << "solid " << p.solid_index() << " " << p.stage();
      it->second = p.fraction();
    }
  }
  EXPECT_EQ(last_fraction.size(), 2u);
}

TEST_F(ServerRecognizeTest, OneStructuredLogLinePerCall) {
  const std::string step = ReadSourceFile(kTwoSolidPart);
  auto stub = server_->NewStub();
  CallSpec spec;
  spec.step = step;
  spec.options.set_request_id("log-line-test-42");
  const CallResult r = Recognize(*stub, spec);
  ASSERT_TRUE(r.status.ok()) << r.status.error_message();
  int faces = 0;
  for (const v1::SolidSummary& s : r.Summaries()) faces += s.face_count();

  ASSERT_TRUE(server_->WaitForEvent(
      "recognize", [](const nlohmann::json& e) { return e.value("request_id", "") == "log-line-test-42"; },
      absl::Seconds(5)));
  int lines = 0;
  for (const nlohmann::json& e : server_->Events("recognize")) {
    if (e.value("request_id", "") != "log-line-test-42") continue;
    ++lines;
    EXPECT_EQ(e.value("status", ""), "OK");
    EXPECT_EQ(e.value("bytes", 0u), step.size());
    EXPECT_EQ(e.value("solids", 0), 2);
    EXPECT_EQ(e.value("faces", 0), faces);
    ASSERT_TRUE(e.contains("stage_ms"));
    EXPECT_TRUE(e["stage_ms"].contains("read_step"));
    EXPECT_TRUE(e["stage_ms"].contains("transfer_step"));
    EXPECT_GT(e["stage_ms"].size(), 2u) << "recognizer stages are timed too";
    EXPECT_GT(e.value("total_ms", 0.0), 0.0);
    EXPECT_TRUE(e.contains("ts"));
  }
  EXPECT_EQ(lines, 1);
  EXPECT_GE(server_->Metric("shellseg_requests_total{code=\"OK\"}").value_or(0), 1);
}

}  // namespace
}  // namespace shellseg::testing
