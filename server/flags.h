// The server's configuration: abseil flags, each also settable from an
// environment variable SHELLSEG_<FLAG NAME IN UPPER CASE> (for containers). A
// flag given on the command line wins over the environment.
#ifndef SHELLSEG_SERVER_FLAGS_H_
#define SHELLSEG_SERVER_FLAGS_H_

#include <cstdint>
#include <string>

#include "absl/status/statusor.h"
#include "absl/time/time.h"

namespace shellseg {

struct ServerConfig {
  std::string listen;          // gRPC address, e.g. "0.0.0.0:50051"; port 0 = any free port
  int workers = 1;             // worker processes = jobs run at once
  int queue_length = 0;        // calls that may wait for a worker
  uint64_t max_step_bytes = 0;
  absl::Duration job_time_limit;
  std::string tls_cert_file;   // PEM certificate chain; TLS when both are set
  std::string tls_key_file;    // PEM private key
  std::string metrics_listen;  // Prometheus HTTP address; empty = no metrics endpoint
  absl::Duration drain_grace;
  int worker_max_jobs = 100;
  std::string log_level;
};

// Applies the environment, then parses argv (exits on --help or bad syntax), then
// validates. Errors: InvalidArgument naming the flag or variable.
absl::StatusOr<ServerConfig> LoadServerConfig(int argc, char** argv);

}  // namespace shellseg

#endif  // SHELLSEG_SERVER_FLAGS_H_
