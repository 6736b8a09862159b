#include "server/flags.h"

#include <cstdlib>
#include <thread>

#include "absl/flags/flag.h"
#include "absl/flags/parse.h"
#include "absl/flags/reflection.h"
#include "absl/flags/usage.h"
#include "absl/strings/ascii.h"
#include "absl/strings/str_cat.h"

ABSL_FLAG(std::string, listen, "0.0.0.0:50051",
          "gRPC listen address host:port (port 0 picks a free port). Env SHELLSEG_LISTEN.");
ABSL_FLAG(int, workers, 0,
          "Worker processes, i.e. jobs run at once; 0 = the machine's cores. Env "
          "SHELLSEG_WORKERS.");
ABSL_FLAG(int, queue_length, 16,
          "Calls that may wait (uploading or queued) beyond the running ones; more get "
          "RESOURCE_EXHAUSTED. Env SHELLSEG_QUEUE_LENGTH.");
ABSL_FLAG(uint64_t, max_step_bytes, uint64_t{512} << 20,
          "Largest STEP file accepted, bytes. Env SHELLSEG_MAX_STEP_BYTES.");
ABSL_FLAG(absl::Duration, job_time_limit, absl::Seconds(300),
          "Longest a job may run in its worker before it is killed (DEADLINE_EXCEEDED). Env "
          "SHELLSEG_JOB_TIME_LIMIT.");
ABSL_FLAG(std::string, tls_cert, "",
          "PEM certificate chain file; with --tls_key enables TLS. Env SHELLSEG_TLS_CERT.");
ABSL_FLAG(std::string, tls_key, "", "PEM private key file. Env SHELLSEG_TLS_KEY.");
ABSL_FLAG(std::string, metrics_listen, "0.0.0.0:9464",
          "Prometheus /metrics HTTP address host:port; empty disables it. Env "
          "SHELLSEG_METRICS_LISTEN.");
ABSL_FLAG(absl::Duration, drain_grace, absl::Seconds(30),
          "On SIGTERM, how long in-flight calls may take to finish before they are cancelled. "
          "Env SHELLSEG_DRAIN_GRACE.");
ABSL_FLAG(int, worker_max_jobs, 100,
          "A worker process is replaced after this many jobs. Env SHELLSEG_WORKER_MAX_JOBS.");
ABSL_FLAG(std::string, log_level, "info",
          "trace, debug, info, warn, err, critical or off. Env SHELLSEG_LOG_LEVEL.");

namespace shellseg {
namespace {

constexpr const char* kFlagNames[] = {
    "listen",         "workers",        "queue_length",    "max_step_bytes",
    "job_time_limit", "tls_cert",       "tls_key",         "metrics_listen",
    "drain_grace",    "worker_max_jobs", "log_level"};

absl::Status ApplyEnvironment() {
  for (const char* name : kFlagNames) {
    const std::string variable = absl::StrCat("SHELLSEG_", absl::AsciiStrToUpper(name));
    const char* value = std::getenv(variable.c_str());
    if (value == nullptr) continue;
    absl::CommandLineFlag* flag = absl::FindCommandLineFlag(name);
    std::string error;
    if (flag == nullptr || !flag->ParseFrom(value, &error)) {
      return absl::InvalidArgumentError(
          absl::StrCat("environment variable ", variable, "=\"", value, "\": ", error));
    }
  }
  return absl::OkStatus();
}

}  // namespace

absl::StatusOr<ServerConfig> LoadServerConfig(int argc, char** argv) {
  absl::SetProgramUsageMessage(
      "shellseg-server: gRPC service recognizing the inner and outer faces of thin-shell "
      "plastic parts (STEP in, face types out). Every flag can also be set from the "
      "environment as SHELLSEG_<FLAG>.");
  if (absl::Status env = ApplyEnvironment(); !env.ok()) return env;
  absl::ParseCommandLine(argc, argv);

  ServerConfig config;
  config.listen = absl::GetFlag(FLAGS_listen);
  config.workers = absl::GetFlag(FLAGS_workers);
  if (config.workers == 0) {
    config.workers = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  }
  config.queue_length = absl::GetFlag(FLAGS_queue_length);
  config.max_step_bytes = absl::GetFlag(FLAGS_max_step_bytes);
  config.job_time_limit = absl::GetFlag(FLAGS_job_time_limit);
  config.tls_cert_file = absl::GetFlag(FLAGS_tls_cert);
  config.tls_key_file = absl::GetFlag(FLAGS_tls_key);
  config.metrics_listen = absl::GetFlag(FLAGS_metrics_listen);
  config.drain_grace = absl::GetFlag(FLAGS_drain_grace);
  config.worker_max_jobs = absl::GetFlag(FLAGS_worker_max_jobs);
  config.log_level = absl::GetFlag(FLAGS_log_level);

  if (config.listen.empty()) return absl::InvalidArgumentError("--listen must not be empty");
  if (config.workers < 1 || config.workers > 1024) {
    return absl::InvalidArgumentError(
        absl::StrCat("--workers = ", config.workers, " is out of range [0, 1024]"));
  }
  if (config.queue_length < 0 || config.queue_length > 100000) {
    return absl::InvalidArgumentError(
        absl::StrCat("--queue_length = ", config.queue_length, " is out of range [0, 100000]"));
  }
  if (config.max_step_bytes == 0) {
    return absl::InvalidArgumentError("--max_step_bytes must be positive");
  }
  if (config.job_time_limit <= absl::ZeroDuration()) {
    return absl::InvalidArgumentError("--job_time_limit must be positive");
  }
  if (config.drain_grace < absl::ZeroDuration()) {
    return absl::InvalidArgumentError("--drain_grace must not be negative");
  }
  if (config.worker_max_jobs < 1) {
    return absl::InvalidArgumentError("--worker_max_jobs must be at least 1");
  }
  if (config.tls_cert_file.empty() != config.tls_key_file.empty()) {
    return absl::InvalidArgumentError("--tls_cert and --tls_key must be given together");
  }
  return config;
}

}  // namespace shellseg
