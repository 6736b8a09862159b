// The ShellSegService implementation on gRPC's callback API. Each Recognize call
// is a reactor that only moves bytes and messages: it validates the options,
// takes a pool place, gathers the chunks and hands the job to the worker pool,
// then streams the worker's responses back with one write in flight.
#ifndef SHELLSEG_SERVER_SERVICE_H_
#define SHELLSEG_SERVER_SERVICE_H_

#include <atomic>
#include <cstdint>

#include <grpcpp/grpcpp.h>

#include "server/metrics.h"
#include "server/worker_pool.h"
#include "shellseg/v1/shellseg.grpc.pb.h"

namespace shellseg {

struct ServiceConfig {
  // Largest STEP file accepted (RESOURCE_EXHAUSTED beyond).
  uint64_t max_step_bytes = 256u << 20;
};

class ShellSegServiceImpl final : public v1::ShellSegService::CallbackService {
 public:
  // `pool` and `metrics` (nullable) must outlive the service.
  ShellSegServiceImpl(ServiceConfig config, WorkerPool* pool, ServerMetrics* metrics)
      : config_(config), pool_(pool), metrics_(metrics) {}

  grpc::ServerBidiReactor<v1::RecognizeRequest, v1::RecognizeResponse>* Recognize(
      grpc::CallbackServerContext* context) override;

  const ServiceConfig& config() const { return config_; }
  WorkerPool* pool() const { return pool_; }
  ServerMetrics* metrics() const { return metrics_; }
  uint64_t NextCallNumber() { return ++calls_; }

 private:
  const ServiceConfig config_;
  WorkerPool* const pool_;
  ServerMetrics* const metrics_;
  std::atomic<uint64_t> calls_{0};
};

}  // namespace shellseg

#endif  // SHELLSEG_SERVER_SERVICE_H_
