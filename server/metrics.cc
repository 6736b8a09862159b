#include "server/metrics.h"

#include <exception>
#include <vector>

#include "absl/strings/str_cat.h"

namespace shellseg {
namespace {

prometheus::Histogram::BucketBoundaries LatencyBuckets() {
  return {0.01, 0.025, 0.05, 0.1, 0.25, 0.5, 1, 2.5, 5, 10, 25, 60, 120, 300};
}

prometheus::Histogram::BucketBoundaries SizeBuckets() {
  return {1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9};
}

}  // namespace

ServerMetrics::ServerMetrics()
    : registry_(std::make_shared<prometheus::Registry>()),
      requests_(prometheus::BuildCounter()
                    .Name("shellseg_requests_total")
                    .Help("Recognize calls finished, by gRPC status code")
                    .Register(*registry_)),
      latency_(prometheus::BuildHistogram()
                   .Name("shellseg_request_duration_seconds")
                   .Help("Wall time of Recognize calls, upload included")
                   .Register(*registry_)
                   .Add({}, LatencyBuckets())),
      step_bytes_(prometheus::BuildHistogram()
                      .Name("shellseg_request_step_bytes")
                      .Help("Size of the STEP files received")
                      .Register(*registry_)
                      .Add({}, SizeBuckets())),
      queue_depth_(prometheus::BuildGauge()
                       .Name("shellseg_queue_depth")
                       .Help("Uploaded jobs waiting for a free worker")
                       .Register(*registry_)
                       .Add({})),
      admitted_(prometheus::BuildGauge()
                    .Name("shellseg_admitted_calls")
                    .Help("Calls holding a place (uploading, queued or running); at most "
                          "workers + queue_length")
                    .Register(*registry_)
                    .Add({})),
      busy_workers_(prometheus::BuildGauge()
                        .Name("shellseg_busy_workers")
                        .Help("Worker processes running a job")
                        .Register(*registry_)
                        .Add({})),
      workers_(prometheus::BuildGauge()
                   .Name("shellseg_workers")
                   .Help("Configured worker processes")
                   .Register(*registry_)
                   .Add({})),
      worker_exits_(prometheus::BuildCounter()
                        .Name("shellseg_worker_exits_total")
                        .Help("Worker processes that ended, by reason")
                        .Register(*registry_)) {}

void ServerMetrics::CountRequest(std::string_view code, double seconds, double step_bytes) {
  requests_.Add({{"code", std::string(code)}}).Increment();
  latency_.Observe(seconds);
  step_bytes_.Observe(step_bytes);
}

void ServerMetrics::CountWorkerExit(std::string_view reason) {
  worker_exits_.Add({{"reason", std::string(reason)}}).Increment();
}

absl::StatusOr<MetricsEndpoint> StartMetricsEndpoint(const std::string& address,
                                                     const ServerMetrics& metrics) {
  MetricsEndpoint endpoint;
  try {
    endpoint.exposer = std::make_unique<prometheus::Exposer>(address, /*num_threads=*/1);
  } catch (const std::exception& e) {
    return absl::UnavailableError(
        absl::StrCat("metrics endpoint cannot listen on ", address, ": ", e.what()));
  }
  endpoint.exposer->RegisterCollectable(metrics.registry());
  const std::vector<int> ports = endpoint.exposer->GetListeningPorts();
  endpoint.port = ports.empty() ? 0 : ports.front();
  return endpoint;
}

}  // namespace shellseg
