// Configuration: environment variables (how containers configure the server),
// command-line precedence, flag validation, and TLS.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include "server_test_util.h"

namespace shellseg::testing {
namespace {

using ::testing::HasSubstr;

nlohmann::json ServingEvent(const TestServer& server) {
  const std::vector<nlohmann::json> events = server.Events("serving");
  return events.empty() ? nlohmann::json() : events.front();
}

TEST(ServerConfigTest, EnvironmentSetsFlags) {
  TestServer server({}, {"SHELLSEG_WORKERS=3", "SHELLSEG_QUEUE_LENGTH=5",
                         "SHELLSEG_JOB_TIME_LIMIT=42s", "SHELLSEG_MAX_STEP_BYTES=123456"});
  ASSERT_TRUE(server.ok());
  const nlohmann::json serving = ServingEvent(server);
  EXPECT_EQ(serving.value("workers", 0), 3);
  EXPECT_EQ(serving.value("queue_length", 0), 5);
  EXPECT_EQ(serving.value("job_time_limit_s", 0.0), 42.0);
  EXPECT_EQ(serving.value("max_step_bytes", 0), 123456);
  EXPECT_TRUE(server.WaitForWorkers(3, {}, absl::Seconds(30)));
  EXPECT_EQ(server.Metric("shellseg_workers"), 3);
}

TEST(ServerConfigTest, CommandLineWinsOverEnvironment) {
  TestServer server({"--workers=1", "--queue_length=2"}, {"SHELLSEG_WORKERS=3"});
  ASSERT_TRUE(server.ok());
  EXPECT_EQ(ServingEvent(server).value("workers", 0), 1);
  EXPECT_TRUE(server.WaitForWorkers(1, {}, absl::Seconds(30)));
}

TEST(ServerConfigTest, InvalidSettingsAreRefusedAtStartup) {
  // Bad values exit with status 2 and a message naming the setting, before
  // anything listens.
  const std::vector<std::pair<std::vector<std::string>, std::vector<std::string>>> cases = {
      {{"--workers=-1"}, {}},
      {{"--job_time_limit=0s"}, {}},
      {{"--tls_cert=/nonexistent.crt"}, {}},
      {{}, {"SHELLSEG_QUEUE_LENGTH=many"}},
  };
  for (const auto& [args, env] : cases) {
    TestServer server(args, env);
    EXPECT_FALSE(server.ok());
    const std::optional<int> status = server.WaitForExit(absl::Seconds(10));
    ASSERT_TRUE(status.has_value());
    EXPECT_TRUE(WIFEXITED(*status));
    EXPECT_EQ(WEXITSTATUS(*status), 2);
  }
  TestServer bad_env({}, {"SHELLSEG_QUEUE_LENGTH=many"});
  bad_env.WaitForExit(absl::Seconds(10));
  bool named = false;
  for (const std::string& line : bad_env.LogLines()) {
    named = named || line.find("SHELLSEG_QUEUE_LENGTH") != std::string::npos;
  }
  EXPECT_TRUE(named) << "the message names the variable";
}

TEST(ServerConfigTest, TlsServesRecognizeAndRefusesPlaintext) {
  const std::string cert = ReadSourceFile("tests/data/tls/localhost.crt");
  TestServer server({"--workers=1",
                     std::string("--tls_cert=") + SHELLSEG_SOURCE_DIR + "/tests/data/tls/localhost.crt",
                     std::string("--tls_key=") + SHELLSEG_SOURCE_DIR + "/tests/data/tls/localhost.key"},
                    {}, cert);
  ASSERT_TRUE(server.ok());
  EXPECT_TRUE(ServingEvent(server).value("tls", false));
  auto stub = server.NewStub();
  CallSpec spec;
  spec.step = ReadSourceFile(kOneSolidPart);
  const CallResult r = Recognize(*stub, spec);
  EXPECT_TRUE(r.status.ok()) << r.status.error_message();
  EXPECT_EQ(r.Summaries().size(), 1u);

  // A plaintext client cannot talk to it.
  auto plaintext = v1::ShellSegService::NewStub(
      grpc::CreateChannel(server.address(), grpc::InsecureChannelCredentials()));
  spec.deadline = absl::Seconds(5);
  const CallResult refused = Recognize(*plaintext, spec);
  EXPECT_EQ(refused.status.error_code(), grpc::StatusCode::UNAVAILABLE);
}

}  // namespace
}  // namespace shellseg::testing
