// shellseg-server: parses flags, starts the worker pool, the metrics endpoint and
// the gRPC server (ShellSegService, health, reflection), then waits for SIGTERM
// or SIGINT and drains. Started as `shellseg-server --worker <pid>` it is one of
// the server's worker processes instead (server/worker.h).
#include <signal.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>

#include <grpcpp/ext/proto_server_reflection_plugin.h>
#include <grpcpp/grpcpp.h>
#include <grpcpp/health_check_service_interface.h>

#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/time/clock.h"
#include "absl/time/time.h"
#include "server/flags.h"
#include "server/logging.h"
#include "server/metrics.h"
#include "server/service.h"
#include "server/worker.h"
#include "server/worker_pool.h"

namespace shellseg {
namespace {

// gRPC's default 4 MiB limit, raised: requests carry one chunk (clients are told
// to keep chunks well under 4 MiB, this leaves room), responses batch faces but a
// summary of a huge part (parting line, groups) can exceed 4 MiB.
constexpr int kMaxRequestMessageBytes = 16 << 20;
constexpr int kMaxResponseMessageBytes = 256 << 20;

constexpr char kServiceName[] = "shellseg.v1.ShellSegService";

absl::StatusOr<std::string> ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return absl::NotFoundError(absl::StrCat("cannot open ", path));
  std::ostringstream contents;
  contents << in.rdbuf();
  return contents.str();
}

absl::StatusOr<std::shared_ptr<grpc::ServerCredentials>> MakeCredentials(
    const ServerConfig& config) {
  if (config.tls_cert_file.empty()) return grpc::InsecureServerCredentials();
  absl::StatusOr<std::string> cert = ReadFile(config.tls_cert_file);
  if (!cert.ok()) return cert.status();
  absl::StatusOr<std::string> key = ReadFile(config.tls_key_file);
  if (!key.ok()) return key.status();
  grpc::SslServerCredentialsOptions options;
  options.pem_key_cert_pairs.push_back({*key, *cert});
  return grpc::SslServerCredentials(options);
}

int Fail(std::string_view what, const absl::Status& status) {
  LogEvent(spdlog::level::critical, what, {{"error", std::string(status.message())}});
  return 1;
}

int RunServer(int argc, char** argv) {
  // Block the shutdown signals before any thread starts so every thread inherits
  // the mask and only sigwait below sees them.
  sigset_t shutdown_signals;
  sigemptyset(&shutdown_signals);
  sigaddset(&shutdown_signals, SIGTERM);
  sigaddset(&shutdown_signals, SIGINT);
  pthread_sigmask(SIG_BLOCK, &shutdown_signals, nullptr);
  // A client or worker that goes away is an error on its socket, not a signal.
  signal(SIGPIPE, SIG_IGN);

  absl::StatusOr<ServerConfig> config = LoadServerConfig(argc, argv);
  if (!config.ok()) {
    std::cerr << "shellseg-server: " << config.status().message() << "\n";
    return 2;
  }
  if (!InitLogging(config->log_level)) {
    std::cerr << "shellseg-server: unknown --log_level " << config->log_level << "\n";
    return 2;
  }
  absl::StatusOr<std::shared_ptr<grpc::ServerCredentials>> credentials =
      MakeCredentials(*config);
  if (!credentials.ok()) return Fail("tls_setup_failed", credentials.status());

  ServerMetrics metrics;
  std::optional<MetricsEndpoint> metrics_endpoint;
  if (!config->metrics_listen.empty()) {
    absl::StatusOr<MetricsEndpoint> endpoint =
        StartMetricsEndpoint(config->metrics_listen, metrics);
    if (!endpoint.ok()) return Fail("metrics_setup_failed", endpoint.status());
    metrics_endpoint = std::move(*endpoint);
  }

  PoolConfig pool_config;
  pool_config.workers = config->workers;
  pool_config.queue_length = config->queue_length;
  pool_config.job_time_limit = config->job_time_limit;
  pool_config.worker_max_jobs = config->worker_max_jobs;
  pool_config.worker_argv0 = argv[0];
  WorkerPool pool(pool_config, &metrics);
  pool.Start();

  ServiceConfig service_config;
  service_config.max_step_bytes = config->max_step_bytes;
  ShellSegServiceImpl service(service_config, &pool, &metrics);

  grpc::EnableDefaultHealthCheckService(true);
  grpc::reflection::InitProtoReflectionServerBuilderPlugin();
  grpc::ServerBuilder builder;
  int port = 0;
  builder.AddListeningPort(config->listen, *credentials, &port);
  builder.RegisterService(&service);
  builder.SetMaxReceiveMessageSize(kMaxRequestMessageBytes);
  builder.SetMaxSendMessageSize(kMaxResponseMessageBytes);
  std::unique_ptr<grpc::Server> server = builder.BuildAndStart();
  if (!server || port == 0) {
    pool.Stop();
    return Fail("startup_failed",
                absl::UnavailableError(absl::StrCat("cannot listen on ", config->listen)));
  }
  // NOT_SERVING until the workers are up, so no probe sends work to a server
  // whose workers cannot start (a broken image fails its readiness probe and,
  // after the timeout, exits).
  grpc::HealthCheckServiceInterface* health = server->GetHealthCheckService();
  health->SetServingStatus(false);
  const absl::Time workers_deadline = absl::Now() + pool_config.worker_start_timeout;
  while (static_cast<int>(pool.WorkerPids().size()) < config->workers &&
         absl::Now() < workers_deadline) {
    absl::SleepFor(absl::Milliseconds(10));
  }
  if (pool.WorkerPids().empty()) {
    server->Shutdown(std::chrono::system_clock::now());
    pool.Stop();
    return Fail("startup_failed", absl::UnavailableError("no worker process could be started"));
  }
  health->SetServingStatus(true);
  health->SetServingStatus(kServiceName, true);
  LogEvent(spdlog::level::info, "serving",
           {{"listen", config->listen},
            {"grpc_port", port},
            {"metrics_port", metrics_endpoint ? metrics_endpoint->port : 0},
            {"tls", !config->tls_cert_file.empty()},
            {"workers", config->workers},
            {"queue_length", config->queue_length},
            {"max_step_bytes", config->max_step_bytes},
            {"job_time_limit_s", absl::ToDoubleSeconds(config->job_time_limit)},
            {"drain_grace_s", absl::ToDoubleSeconds(config->drain_grace)},
            {"version", SHELLSEG_VERSION},
            {"pid", getpid()}});

  int signal_number = 0;
  sigwait(&shutdown_signals, &signal_number);

  // Drain: report NOT_SERVING (load balancers and readiness probes stop sending
  // work), refuse new calls with UNAVAILABLE, and let admitted calls finish
  // within the grace period. A second signal cuts the wait short.
  const absl::Time drain_started = absl::Now();
  LogEvent(spdlog::level::info, "draining",
           {{"signal", strsignal(signal_number)}, {"in_flight", pool.admitted()}});
  health->SetServingStatus(false);
  pool.StartDraining();
  const absl::Time grace_end = drain_started + config->drain_grace;
  bool interrupted = false;
  while (pool.admitted() > 0 && absl::Now() < grace_end && !interrupted) {
    const timespec tick = {0, 20 * 1000 * 1000};
    interrupted = sigtimedwait(&shutdown_signals, nullptr, &tick) > 0;
  }
  const int abandoned = pool.admitted();
  // Calls still running now are cancelled by Shutdown (their workers killed).
  server->Shutdown(std::chrono::system_clock::now());
  server->Wait();
  pool.Stop();
  LogEvent(spdlog::level::info, "stopped",
           {{"drain_ms", absl::ToDoubleMilliseconds(absl::Now() - drain_started)},
            {"cancelled_in_flight", abandoned}});
  return 0;
}

}  // namespace
}  // namespace shellseg

int main(int argc, char** argv) {
  if (argc == 3 && argv[1] == shellseg::kWorkerModeArg) {
    int server_pid = 0;
    if (!absl::SimpleAtoi(argv[2], &server_pid) || server_pid <= 0) return 2;
    return shellseg::RunWorker(shellseg::kWorkerSocketFd, server_pid);
  }
  return shellseg::RunServer(argc, argv);
}
