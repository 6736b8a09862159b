// Jobs that end before their time (client cancel, client deadline, the server's
// time limit, a worker killed by a signal), SIGTERM drain, health status and
// reflection.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <atomic>
#include <csignal>
#include <future>

#include "absl/time/clock.h"
#include "server_test_util.h"

namespace shellseg::testing {
namespace {

using ::testing::AnyOf;
using ::testing::Contains;
using ::testing::HasSubstr;
using ServingStatus = grpc::health::v1::HealthCheckResponse;

// Copies of the two-solid part in the long job (each ~0.2 s of recognition on a
// 2020s core): long enough that it is still running when the tests act.
constexpr int kLongJobCopies = 30;

bool IsSolidProgress(const v1::RecognizeResponse& r) {
  return r.has_progress() && r.progress().solid_index() >= 0;
}

// After a job was stopped: the server is up, and a new job on the freed worker
// succeeds.
void ExpectServesAgain(TestServer& server) {
  ASSERT_TRUE(server.running());
  auto stub = server.NewStub();
  CallSpec spec;
  spec.step = ReadSourceFile(kOneSolidPart);
  const CallResult r = Recognize(*stub, spec);
  EXPECT_TRUE(r.status.ok()) << r.status.error_message();
  EXPECT_EQ(r.Summaries().size(), 1u);
}

TEST(ServerLifecycleTest, HealthAndReflection) {
  TestServer server({"--workers=1"});
  ASSERT_TRUE(server.ok());
  auto channel = server.NewChannel();
  EXPECT_EQ(CheckHealth(channel, ""), ServingStatus::SERVING);
  EXPECT_EQ(CheckHealth(channel, "shellseg.v1.ShellSegService"), ServingStatus::SERVING);
  const std::vector<std::string> services = ListServicesByReflection(channel);
  EXPECT_THAT(services, Contains("shellseg.v1.ShellSegService"));
  EXPECT_THAT(services, Contains("grpc.health.v1.Health"));
}

TEST(ServerLifecycleTest, ClientCancelMidJobStopsTheWorkerAtOnce) {
  TestServer server({"--workers=1"});
  ASSERT_TRUE(server.ok());
  const std::vector<pid_t> workers_before = server.WorkerPids();
  ASSERT_EQ(workers_before.size(), 1u);
  auto stub = server.NewStub();
  CallSpec spec;
  spec.step = ManySolidsStep(kLongJobCopies);
  std::optional<double> busy_during_job;
  spec.on_response = [&](const v1::RecognizeResponse& r) {
    if (!IsSolidProgress(r)) return true;
    busy_during_job = server.Metric("shellseg_busy_workers");
    return false;  // cancel once recognition has started
  };
  const CallResult r = Recognize(*stub, spec);
  EXPECT_EQ(r.status.error_code(), grpc::StatusCode::CANCELLED);
  ASSERT_TRUE(r.cancel_to_status.has_value());
  EXPECT_LT(*r.cancel_to_status, absl::Milliseconds(500));
  EXPECT_EQ(busy_during_job, 1);
  EXPECT_LT(r.Summaries().size(), 2u * kLongJobCopies) << "the job was cut short";

  // The worker running the job was killed and replaced; the slot is free.
  EXPECT_TRUE(server.WaitForWorkers(1, workers_before, absl::Seconds(10)));
  EXPECT_TRUE(server.WaitForMetric("shellseg_busy_workers", 0, absl::Seconds(5)));
  EXPECT_TRUE(server.WaitForMetric("shellseg_worker_exits_total{reason=\"cancel\"}", 1,
                                   absl::Seconds(5)));
  EXPECT_TRUE(server.WaitForEvent(
      "recognize", [](const nlohmann::json& e) { return e.value("status", "") == "CANCELLED"; },
      absl::Seconds(5)));
  ExpectServesAgain(server);
}

TEST(ServerLifecycleTest, ClientDeadlineStopsTheJob) {
  TestServer server({"--workers=1"});
  ASSERT_TRUE(server.ok());
  const std::vector<pid_t> workers_before = server.WorkerPids();
  auto stub = server.NewStub();
  CallSpec spec;
  spec.step = ManySolidsStep(kLongJobCopies);
  spec.deadline = absl::Milliseconds(1500);
  const CallResult r = Recognize(*stub, spec);
  EXPECT_EQ(r.status.error_code(), grpc::StatusCode::DEADLINE_EXCEEDED);
  // The job alone runs for many seconds; the call ends at its deadline (slack
  // for a loaded test machine).
  EXPECT_LT(r.elapsed, spec.deadline + absl::Milliseconds(1500));
  EXPECT_TRUE(server.WaitForWorkers(1, workers_before, absl::Seconds(10)))
      << "the worker running past the deadline was killed";
  EXPECT_TRUE(server.WaitForEvent(
      "recognize",
      [](const nlohmann::json& e) { return e.value("status", "") == "DEADLINE_EXCEEDED"; },
      absl::Seconds(5)));
  ExpectServesAgain(server);
}

TEST(ServerLifecycleTest, ServerTimeLimitKillsTheJob) {
  TestServer server({"--workers=1", "--job_time_limit=1s"});
  ASSERT_TRUE(server.ok());
  auto stub = server.NewStub();
  CallSpec spec;
  spec.step = ManySolidsStep(kLongJobCopies);
  const CallResult r = Recognize(*stub, spec);
  EXPECT_EQ(r.status.error_code(), grpc::StatusCode::DEADLINE_EXCEEDED);
  EXPECT_THAT(r.status.error_message(), HasSubstr("per-job time limit of 1s"));
  EXPECT_LT(r.elapsed, absl::Seconds(5));
  EXPECT_TRUE(server.WaitForMetric("shellseg_worker_exits_total{reason=\"time_limit\"}", 1,
                                   absl::Seconds(5)));
  ExpectServesAgain(server);
}

TEST(ServerLifecycleTest, WorkerKilledBySignalIsInternalAndServerStaysUp) {
  TestServer server({"--workers=1"});
  ASSERT_TRUE(server.ok());
  const std::vector<pid_t> workers_before = server.WorkerPids();
  ASSERT_EQ(workers_before.size(), 1u);
  auto stub = server.NewStub();
  CallSpec spec;
  spec.step = ManySolidsStep(kLongJobCopies);
  bool killed = false;
  spec.on_response = [&](const v1::RecognizeResponse& r) {
    if (IsSolidProgress(r) && !killed) {
      // What a crash in OCCT looks like from outside: the worker dies of SIGSEGV.
      kill(workers_before[0], SIGSEGV);
      killed = true;
    }
    return true;
  };
  const CallResult r = Recognize(*stub, spec);
  ASSERT_TRUE(killed);
  EXPECT_EQ(r.status.error_code(), grpc::StatusCode::INTERNAL);
  EXPECT_THAT(r.status.error_message(), HasSubstr("worker process"));
  EXPECT_THAT(r.status.error_message(), HasSubstr("signal 11"));
  EXPECT_THAT(r.status.error_message(), HasSubstr("SIGSEGV"));
  EXPECT_TRUE(server.WaitForEvent(
      "worker_died", [&](const nlohmann::json& e) { return e.value("pid", 0) == workers_before[0]; },
      absl::Seconds(5)));
  EXPECT_TRUE(server.WaitForWorkers(1, workers_before, absl::Seconds(10))) << "respawned";
  EXPECT_TRUE(server.WaitForMetric("shellseg_worker_exits_total{reason=\"crash\"}", 1,
                                   absl::Seconds(5)));
  ExpectServesAgain(server);
}

TEST(ServerLifecycleTest, SigtermDrainsInFlightJobsThenExitsZero) {
  TestServer server({"--workers=1", "--queue_length=2", "--drain_grace=60s"});
  ASSERT_TRUE(server.ok());
  auto channel = server.NewChannel();
  ASSERT_EQ(CheckHealth(channel, ""), ServingStatus::SERVING);
  auto stub = server.NewStub();

  // Two admitted calls when SIGTERM comes: one still uploading (it holds the
  // drain open until the test completes it, so nothing below races the exit)
  // and one whose job is running.
  auto uploading = std::make_unique<OpenCall>(*stub, v1::RecognizeOptions());
  ASSERT_TRUE(server.WaitForMetric("shellseg_admitted_calls", 1, absl::Seconds(10)));
  CallSpec spec;
  spec.step = ManySolidsStep(3);
  std::promise<void> recognizing;
  std::atomic<bool> signalled{false};
  spec.on_response = [&](const v1::RecognizeResponse& r) {
    if (IsSolidProgress(r) && !signalled.exchange(true)) recognizing.set_value();
    return true;
  };
  std::future<CallResult> running =
      std::async(std::launch::async, [&] { return Recognize(*stub, spec); });
  ASSERT_EQ(recognizing.get_future().wait_for(std::chrono::seconds(60)),
            std::future_status::ready);
  server.Signal(SIGTERM);
  ASSERT_TRUE(server.WaitForEvent("draining", [](const nlohmann::json&) { return true; },
                                  absl::Seconds(5)));

  // Draining: NOT_SERVING, and new calls are refused.
  EXPECT_EQ(CheckHealth(channel, ""), ServingStatus::NOT_SERVING);
  EXPECT_EQ(CheckHealth(channel, "shellseg.v1.ShellSegService"), ServingStatus::NOT_SERVING);
  CallSpec late;
  late.step = ReadSourceFile(kOneSolidPart);
  const CallResult refused = Recognize(*stub, late);
  EXPECT_EQ(refused.status.error_code(), grpc::StatusCode::UNAVAILABLE);
  EXPECT_THAT(refused.status.error_message(), HasSubstr("draining"));

  // Both admitted calls run to their end.
  const CallResult finished = running.get();
  EXPECT_TRUE(finished.status.ok()) << finished.status.error_message();
  EXPECT_EQ(finished.Summaries().size(), 6u) << "the running job was not cut short";
  EXPECT_TRUE(server.running()) << "still draining: one call is still uploading";
  const CallResult completed = uploading->Complete(ReadSourceFile(kOneSolidPart));
  EXPECT_TRUE(completed.status.ok()) << completed.status.error_message();
  EXPECT_EQ(completed.Summaries().size(), 1u);

  const std::optional<int> exit_status = server.WaitForExit(absl::Seconds(20));
  ASSERT_TRUE(exit_status.has_value()) << "the server exits after draining";
  EXPECT_TRUE(WIFEXITED(*exit_status));
  EXPECT_EQ(WEXITSTATUS(*exit_status), 0);
  EXPECT_TRUE(server.WaitForEvent(
      "stopped", [](const nlohmann::json& e) { return e.value("cancelled_in_flight", -1) == 0; },
      absl::Seconds(1)));
}

TEST(ServerLifecycleTest, SigtermPastTheGracePeriodCancelsAndExitsZero) {
  TestServer server({"--workers=1", "--drain_grace=500ms"});
  ASSERT_TRUE(server.ok());
  auto stub = server.NewStub();
  CallSpec spec;
  spec.step = ManySolidsStep(kLongJobCopies);
  absl::Time signalled_at;
  spec.on_response = [&](const v1::RecognizeResponse& r) {
    if (IsSolidProgress(r) && signalled_at == absl::Time()) {
      signalled_at = absl::Now();
      server.Signal(SIGTERM);
    }
    return true;
  };
  const CallResult r = Recognize(*stub, spec);
  EXPECT_THAT(r.status.error_code(),
              AnyOf(grpc::StatusCode::CANCELLED, grpc::StatusCode::UNAVAILABLE));
  EXPECT_LT(r.Summaries().size(), 2u * kLongJobCopies);
  const std::optional<int> exit_status = server.WaitForExit(absl::Seconds(20));
  ASSERT_TRUE(exit_status.has_value());
  EXPECT_TRUE(WIFEXITED(*exit_status));
  EXPECT_EQ(WEXITSTATUS(*exit_status), 0);
  EXPECT_LT(absl::Now() - signalled_at, absl::Seconds(10)) << "grace 0.5 s, then prompt exit";
  EXPECT_TRUE(server.WaitForEvent(
      "stopped", [](const nlohmann::json& e) { return e.value("cancelled_in_flight", 0) == 1; },
      absl::Seconds(1)));
}

}  // namespace
}  // namespace shellseg::testing
