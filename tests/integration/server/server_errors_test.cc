// Every error the service promises (proto/shellseg/v1/shellseg.proto, top): the
// gRPC code, a message naming the problem, and a server that keeps serving.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "absl/time/clock.h"
#include "server_test_util.h"

namespace shellseg::testing {
namespace {

using ::testing::HasSubstr;

class ServerErrorsTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    server_ = new TestServer({"--workers=1", "--queue_length=2", "--max_step_bytes=80000"});
  }
  static void TearDownTestSuite() {
    delete server_;
    server_ = nullptr;
  }
  void SetUp() override { ASSERT_TRUE(server_->ok()); }
  void TearDown() override {
    // Whatever the error, the server is still up and answers a good request.
    ASSERT_TRUE(server_->running());
    auto stub = server_->NewStub();
    CallSpec good;
    good.step = ReadSourceFile(kOneSolidPart);
    const CallResult r = Recognize(*stub, good);
    EXPECT_TRUE(r.status.ok()) << r.status.error_message();
  }

  static CallResult Call(CallSpec spec) {
    auto stub = server_->NewStub();
    return Recognize(*stub, spec);
  }

  static TestServer* server_;
};
TestServer* ServerErrorsTest::server_ = nullptr;

TEST_F(ServerErrorsTest, NotStep) {
  const std::vector<pid_t> workers_before = server_->WorkerPids();
  CallSpec spec;
  spec.step = "solid cube\n  facet normal 0 0 1\nendsolid cube\n";  // an STL, not STEP
  const CallResult r = Call(spec);
  EXPECT_EQ(r.status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_THAT(r.status.error_message(), HasSubstr("not a STEP file"));
  // Rejected input does not cost a worker restart.
  EXPECT_EQ(server_->WorkerPids(), workers_before);
}

TEST_F(ServerErrorsTest, EmptyFile) {
  CallSpec spec;  // options, then no chunk at all
  const CallResult r = Call(spec);
  EXPECT_EQ(r.status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_THAT(r.status.error_message(), HasSubstr("empty"));
}

TEST_F(ServerErrorsTest, TruncatedFile) {
  const std::string step = ReadSourceFile(kOneSolidPart);
  CallSpec spec;
  spec.step = step.substr(0, step.size() / 2);
  const CallResult r = Call(spec);
  EXPECT_EQ(r.status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_THAT(r.status.error_message(), HasSubstr("truncated"));
}

TEST_F(ServerErrorsTest, TruncatedUploadAgainstAnnouncedSize) {
  const std::string step = ReadSourceFile(kOneSolidPart);
  CallSpec spec;
  spec.step = step;
  spec.options.set_step_size_bytes(step.size() + 10);
  const CallResult r = Call(spec);
  EXPECT_EQ(r.status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_THAT(r.status.error_message(), HasSubstr("truncated upload"));
  EXPECT_THAT(r.status.error_message(), HasSubstr(std::to_string(step.size())));

  spec.options.set_step_size_bytes(step.size() - 10);
  const CallResult longer = Call(spec);
  EXPECT_EQ(longer.status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_THAT(longer.status.error_message(), HasSubstr("step_size_bytes"));
}

TEST_F(ServerErrorsTest, NoSolid) {
  CallSpec spec;
  spec.step = FaceOnlyStep();
  const CallResult r = Call(spec);
  EXPECT_EQ(r.status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_THAT(r.status.error_message(), HasSubstr("no solid"));
}

TEST_F(ServerErrorsTest, BadParameterNamesTheField) {
  struct Case {
    const char* field;
    std::function<void(v1::RecognizeOptions*)> set;
  };
  const Case cases[] = {
      {"draft_angle_deg", [](v1::RecognizeOptions* o) { o->set_draft_angle_deg(-1); }},
      {"facing_down_angle_deg", [](v1::RecognizeOptions* o) { o->set_facing_down_angle_deg(200); }},
      {"samples_per_face", [](v1::RecognizeOptions* o) { o->set_samples_per_face(0); }},
      {"gap_tilt_deg", [](v1::RecognizeOptions* o) { o->set_gap_tilt_deg(90); }},
      {"linear_deflection_rel",
       [](v1::RecognizeOptions* o) { o->set_linear_deflection_rel(std::nan("")); }},
      {"opening_direction", [](v1::RecognizeOptions* o) { o->mutable_opening_direction(); }},
      {"request_id", [](v1::RecognizeOptions* o) { o->set_request_id(std::string(200, 'x')); }},
  };
  for (const Case& c : cases) {
    CallSpec spec;
    spec.step = ReadSourceFile(kOneSolidPart);
    c.set(&spec.options);
    const CallResult r = Call(spec);
    EXPECT_EQ(r.status.error_code(), grpc::StatusCode::INVALID_ARGUMENT) << c.field;
    EXPECT_THAT(r.status.error_message(), HasSubstr(c.field));
  }
}

TEST_F(ServerErrorsTest, ChunkBeforeOptions) {
  CallSpec spec;
  spec.send_options = false;
  spec.step = ReadSourceFile(kOneSolidPart);
  const CallResult r = Call(spec);
  EXPECT_EQ(r.status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_THAT(r.status.error_message(), HasSubstr("before RecognizeOptions"));
}

TEST_F(ServerErrorsTest, StreamWithoutOptions) {
  CallSpec spec;
  spec.send_options = false;  // and no chunk: the client half-closes at once
  const CallResult r = Call(spec);
  EXPECT_EQ(r.status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_THAT(r.status.error_message(), HasSubstr("before RecognizeOptions"));
}

TEST_F(ServerErrorsTest, OptionsTwice) {
  auto stub = server_->NewStub();
  grpc::ClientContext context;
  context.set_deadline(absl::ToChronoTime(absl::Now() + absl::Seconds(30)));
  auto stream = stub->Recognize(&context);
  v1::RecognizeRequest options;
  options.mutable_options();
  stream->Write(options);
  stream->Write(options);
  stream->WritesDone();
  v1::RecognizeResponse response;
  while (stream->Read(&response)) {
  }
  const grpc::Status status = stream->Finish();
  EXPECT_EQ(status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_THAT(status.error_message(), HasSubstr("twice"));
}

TEST_F(ServerErrorsTest, TooLarge) {
  CallSpec spec;
  spec.step = ReadSourceFile(kTwoSolidPart);  // 105788 bytes > --max_step_bytes=80000
  const CallResult r = Call(spec);
  EXPECT_EQ(r.status.error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED);
  EXPECT_THAT(r.status.error_message(), HasSubstr("80000"));
}

TEST_F(ServerErrorsTest, TooLargeAnnouncedIsRefusedBeforeTheUpload) {
  auto stub = server_->NewStub();
  grpc::ClientContext context;
  context.set_deadline(absl::ToChronoTime(absl::Now() + absl::Seconds(30)));
  auto stream = stub->Recognize(&context);
  v1::RecognizeRequest options;
  options.mutable_options()->set_step_size_bytes(uint64_t{1} << 33);
  stream->Write(options);
  // No byte of the file is sent: the answer comes from the options alone.
  v1::RecognizeResponse response;
  EXPECT_FALSE(stream->Read(&response));
  const grpc::Status status = stream->Finish();
  EXPECT_EQ(status.error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED);
  EXPECT_THAT(status.error_message(), HasSubstr("exceeds the server's limit"));
}

TEST_F(ServerErrorsTest, ErrorsAreCountedByCode) {
  CallSpec spec;
  spec.step = "not a step file";
  const double before =
      server_->Metric("shellseg_requests_total{code=\"INVALID_ARGUMENT\"}").value_or(0);
  Call(spec);
  EXPECT_TRUE(server_->WaitForMetric("shellseg_requests_total{code=\"INVALID_ARGUMENT\"}",
                                     before + 1, absl::Seconds(5)));
}

// --workers=1 --queue_length=1 gives 2 places. Calls that sent only their options
// hold one each (a place is taken when the options arrive), which fills the
// server deterministically without depending on how long a job runs.
TEST(ServerQueueTest, QueueFullIsRefusedAtOnceAndPlacesComeBack) {
  TestServer server({"--workers=1", "--queue_length=1"});
  ASSERT_TRUE(server.ok());
  auto stub = server.NewStub();
  v1::RecognizeOptions options;
  auto first = std::make_unique<OpenCall>(*stub, options);
  auto second = std::make_unique<OpenCall>(*stub, options);
  ASSERT_TRUE(server.WaitForMetric("shellseg_admitted_calls", 2, absl::Seconds(10)));

  CallSpec third;
  third.step = ReadSourceFile(kOneSolidPart);
  const CallResult refused = Recognize(*stub, third);
  EXPECT_EQ(refused.status.error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED);
  EXPECT_THAT(refused.status.error_message(), HasSubstr("busy"));
  EXPECT_LT(refused.elapsed, absl::Seconds(2)) << "refused at once, not after a wait";

  // Cancelling one open call frees its place for a new call.
  first.reset();
  ASSERT_TRUE(server.WaitForMetric("shellseg_admitted_calls", 1, absl::Seconds(10)));
  const CallResult admitted = Recognize(*stub, third);
  EXPECT_TRUE(admitted.status.ok()) << admitted.status.error_message();
  // The call that waited all along completes too.
  const CallResult completed = second->Complete(ReadSourceFile(kOneSolidPart));
  EXPECT_TRUE(completed.status.ok()) << completed.status.error_message();
  EXPECT_EQ(completed.Summaries().size(), 1u);
  EXPECT_TRUE(server.WaitForMetric("shellseg_admitted_calls", 0, absl::Seconds(10)));
  EXPECT_EQ(server.Metric("shellseg_requests_total{code=\"RESOURCE_EXHAUSTED\"}"), 1);
}

}  // namespace
}  // namespace shellseg::testing
