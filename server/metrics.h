// Prometheus metrics of the server, exposed over HTTP by prometheus-cpp's pull
// exposer (civetweb inside).
#ifndef SHELLSEG_SERVER_METRICS_H_
#define SHELLSEG_SERVER_METRICS_H_

#include <memory>
#include <string>
#include <string_view>

#include <prometheus/counter.h>
#include <prometheus/exposer.h>
#include <prometheus/family.h>
#include <prometheus/gauge.h>
#include <prometheus/histogram.h>
#include <prometheus/registry.h>

#include "absl/status/statusor.h"

namespace shellseg {

class ServerMetrics {
 public:
  ServerMetrics();

  const std::shared_ptr<prometheus::Registry>& registry() const { return registry_; }

  // A finished Recognize call: its gRPC status code name and wall time.
  void CountRequest(std::string_view code, double seconds, double step_bytes);
  // Jobs uploaded and waiting for a free worker.
  void SetQueueDepth(int jobs) { queue_depth_.Set(jobs); }
  // Calls holding one of the N + Q places (uploading, waiting or running).
  void SetAdmitted(int calls) { admitted_.Set(calls); }
  void SetBusyWorkers(int workers) { busy_workers_.Set(workers); }
  void SetWorkers(int workers) { workers_.Set(workers); }
  // A worker process ended: "crash", "time_limit", "cancel", "recycle", "start_failed".
  void CountWorkerExit(std::string_view reason);

 private:
  std::shared_ptr<prometheus::Registry> registry_;
  prometheus::Family<prometheus::Counter>& requests_;
  prometheus::Histogram& latency_;
  prometheus::Histogram& step_bytes_;
  prometheus::Gauge& queue_depth_;
  prometheus::Gauge& admitted_;
  prometheus::Gauge& busy_workers_;
  prometheus::Gauge& workers_;
  prometheus::Family<prometheus::Counter>& worker_exits_;
};

// Serves `metrics` on `address` ("host:port"; port 0 picks a free port).
// Errors: Unavailable if the address cannot be bound.
struct MetricsEndpoint {
  std::unique_ptr<prometheus::Exposer> exposer;
  int port = 0;
};
absl::StatusOr<MetricsEndpoint> StartMetricsEndpoint(const std::string& address,
                                                     const ServerMetrics& metrics);

}  // namespace shellseg

#endif  // SHELLSEG_SERVER_METRICS_H_
