// Shared pieces of the server integration tests: a real shellseg-server process
// on a loopback port chosen by the kernel, a C++ client generated from the .proto,
// health/reflection/metrics probes and test parts.
//
// Everything is bounded in time: servers are killed when the TestServer goes out
// of scope (and get SIGKILL if the test process dies, via PR_SET_PDEATHSIG), and
// every call has a deadline.
#ifndef SHELLSEG_TESTS_INTEGRATION_SERVER_SERVER_TEST_UTIL_H_
#define SHELLSEG_TESTS_INTEGRATION_SERVER_SERVER_TEST_UTIL_H_

#include <sys/types.h>

#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include <grpcpp/grpcpp.h>
#include <nlohmann/json.hpp>

#include "absl/time/time.h"
#include "core/geom.h"
#include "grpc/health/v1/health.grpc.pb.h"
#include "shellseg/v1/shellseg.grpc.pb.h"

namespace shellseg::testing {

// Contents of a file under the source tree, e.g. "tests/data/x.step".
std::string ReadSourceFile(std::string_view relative_path);
inline constexpr char kTwoSolidPart[] = "tests/data/ut61e-adaptor-enclosure-fusion.step";
inline constexpr char kOneSolidPart[] = "tests/data/gp-bench-display-enclosure-fusion.step";

// A STEP file with `copies` translated deep copies of the two-solid part
// (2 * copies solids), written by OCCT: a real part that keeps a worker busy long enough to
// cancel, time out or kill mid-job. Cached per `copies` within the process.
const std::string& ManySolidsStep(int copies);
// A valid STEP file whose only shape is a planar face: no solid.
std::string FaceOnlyStep();
// The solids of the STEP file at `relative_path`, turned by `degrees` about `axis`
// through the origin (geometry transformed, not only located) and written by OCCT:
// a real part in an orientation other than the one it was designed in.
std::string TurnedStep(std::string_view relative_path, const Vec3& axis, double degrees);

class TestServer {
 public:
  // Starts `shellseg-server --listen=127.0.0.1:0 --metrics_listen=127.0.0.1:0
  // <extra_args>` with `extra_env` ("NAME=value") added to the environment, and
  // waits for its "serving" log line. Check ok() after. With `tls_root_pem` the
  // channels are TLS, trusting that certificate.
  explicit TestServer(std::vector<std::string> extra_args = {},
                      std::vector<std::string> extra_env = {}, std::string tls_root_pem = {});
  ~TestServer();
  TestServer(const TestServer&) = delete;
  TestServer& operator=(const TestServer&) = delete;

  bool ok() const { return grpc_port_ > 0; }
  pid_t pid() const { return pid_; }
  int grpc_port() const { return grpc_port_; }
  int metrics_port() const { return metrics_port_; }
  std::string address() const { return "127.0.0.1:" + std::to_string(grpc_port_); }

  std::shared_ptr<grpc::Channel> NewChannel() const;
  std::unique_ptr<v1::ShellSegService::Stub> NewStub() const;

  void Signal(int signal_number) const;
  // The wait status once the server exited, or nullopt if it is still running
  // after `timeout`.
  std::optional<int> WaitForExit(absl::Duration timeout);
  bool running();

  // Every log line so far, and those that are JSON events named `event`.
  std::vector<std::string> LogLines() const;
  std::vector<nlohmann::json> Events(std::string_view event) const;
  // Waits until an event named `event` satisfying `match` was logged.
  bool WaitForEvent(std::string_view event, const std::function<bool(const nlohmann::json&)>& match,
                    absl::Duration timeout) const;

  // The server's worker processes (its children), from /proc.
  std::vector<pid_t> WorkerPids() const;
  // Waits until the server has exactly `count` workers, none of them in
  // `exclude` (e.g. after a kill, the respawned set).
  bool WaitForWorkers(size_t count, const std::vector<pid_t>& exclude,
                      absl::Duration timeout) const;

  // GET /metrics from the Prometheus endpoint; empty on failure.
  std::string ScrapeMetrics() const;
  // The value of one sample, e.g. Metric("shellseg_requests_total{code=\"OK\"}");
  // nullopt if absent.
  std::optional<double> Metric(std::string_view sample) const;
  bool WaitForMetric(std::string_view sample, double value, absl::Duration timeout) const;

 private:
  void ReadLog(int fd);

  pid_t pid_ = -1;
  std::string tls_root_pem_;
  std::optional<int> exit_status_;
  int grpc_port_ = 0;
  int metrics_port_ = 0;
  std::thread log_reader_;
  mutable std::mutex mu_;
  std::vector<std::string> log_lines_;
};

// One Recognize call driven by the generated synchronous client.
struct CallSpec {
  v1::RecognizeOptions options;
  bool send_options = true;
  std::string step;
  size_t chunk_size = 64 << 10;  // the file is sent in chunks of this size
  absl::Duration deadline = absl::Seconds(120);
  // Called for every response; returning false cancels the call (TryCancel).
  std::function<bool(const v1::RecognizeResponse&)> on_response;
};

struct CallResult {
  grpc::Status status;
  std::vector<v1::RecognizeResponse> responses;
  absl::Duration elapsed;
  // Time from TryCancel (on_response returned false) to the final status.
  std::optional<absl::Duration> cancel_to_status;

  std::vector<v1::SolidSummary> Summaries() const;
  // Every FaceResult of a solid, in the order received.
  std::map<int, std::vector<v1::FaceResult>> FacesBySolid() const;
  int ProgressCount() const;
};

CallResult Recognize(v1::ShellSegService::Stub& stub, const CallSpec& spec);

// A call that sent only its options and holds its place in the server until it
// is cancelled (destructor) — for filling the queue deterministically.
class OpenCall {
 public:
  OpenCall(v1::ShellSegService::Stub& stub, const v1::RecognizeOptions& options);
  ~OpenCall();
  // Sends the rest of the file and half-closes, then reads to the end.
  CallResult Complete(const std::string& step);

 private:
  grpc::ClientContext context_;
  std::unique_ptr<grpc::ClientReaderWriter<v1::RecognizeRequest, v1::RecognizeResponse>> stream_;
  bool finished_ = false;
};

// grpc.health.v1 Check; nullopt if the call failed.
std::optional<grpc::health::v1::HealthCheckResponse::ServingStatus> CheckHealth(
    const std::shared_ptr<grpc::Channel>& channel, const std::string& service);

// Service names listed by server reflection.
std::vector<std::string> ListServicesByReflection(const std::shared_ptr<grpc::Channel>& channel);

}  // namespace shellseg::testing

#endif  // SHELLSEG_TESTS_INTEGRATION_SERVER_SERVER_TEST_UTIL_H_
