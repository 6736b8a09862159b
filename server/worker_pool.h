// A bounded pool of supervised worker processes (server/worker.h).
//
// Admission: a call takes one of `workers + queue_length` places when its options
// arrive and keeps it while it uploads, waits and runs; with every place taken the
// call is refused at once (RESOURCE_EXHAUSTED), so nothing queues without bound.
// At most `workers` jobs run, one per worker process.
//
// Supervision: each worker has a supervisor thread that hands it jobs, relays its
// events, and kills it (SIGKILL) when the job is cancelled or passes the time
// limit. A worker that dies fails its job with INTERNAL naming the cause, and is
// respawned; nothing it did can reach another job or the server.
#ifndef SHELLSEG_SERVER_WORKER_POOL_H_
#define SHELLSEG_SERVER_WORKER_POOL_H_

#include <sys/types.h>

#include <atomic>
#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "absl/time/time.h"
#include "shellseg/v1/shellseg.pb.h"

namespace shellseg {

class ServerMetrics;

struct PoolConfig {
  int workers = 1;
  int queue_length = 0;
  // Longest a job may run in its worker before it is killed (DEADLINE_EXCEEDED).
  absl::Duration job_time_limit = absl::Seconds(120);
  // A worker is replaced after this many jobs, bounding what OCCT's allocator
  // may accumulate over time. Jobs failing other than INVALID_ARGUMENT replace
  // their worker at once.
  int worker_max_jobs = 100;
  // The executable started as `<worker_argv0> --worker <server pid>`. The
  // default re-executes the running binary through /proc/self/exe, which stays
  // valid when the file on disk is replaced (an upgrade in place) or deleted.
  std::string worker_binary = "/proc/self/exe";
  std::string worker_argv0 = "shellseg-server";
  // Longest a new worker may take to report ready.
  absl::Duration worker_start_timeout = absl::Seconds(30);
};

// What the log line and metrics need to know about a finished job.
struct JobStats {
  int solids = 0;
  int faces = 0;
  std::vector<std::pair<std::string, double>> stage_ms;
  pid_t worker_pid = 0;
};

// Receives a job's output. Called from a supervisor thread (or, for a job
// cancelled while queued, from the cancelling thread), in order, never after
// OnJobDone; OnJobDone is called exactly once per submitted job.
class JobSink {
 public:
  virtual ~JobSink() = default;
  virtual void OnJobResponse(v1::RecognizeResponse response) = 0;
  virtual void OnJobDone(const absl::Status& status, const JobStats& stats) = 0;
};

class WorkerPool {
 public:
  class Job;

  // One of the pool's places; returned to the pool when destroyed.
  class Ticket {
   public:
    ~Ticket();
    Ticket(const Ticket&) = delete;
    Ticket& operator=(const Ticket&) = delete;

   private:
    friend class WorkerPool;
    explicit Ticket(WorkerPool* pool) : pool_(pool) {}
    WorkerPool* pool_;
  };

  WorkerPool(PoolConfig config, ServerMetrics* metrics);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  // Starts the supervisor threads; each spawns its worker.
  void Start();

  // Takes a place. Errors: ResourceExhausted when all are taken, Unavailable
  // while draining.
  absl::StatusOr<std::unique_ptr<Ticket>> Admit();

  // Queues a job; `sink` must outlive the job's OnJobDone.
  std::shared_ptr<Job> Submit(std::unique_ptr<Ticket> ticket, v1::RecognizeOptions options,
                              std::string step, JobSink* sink);

  // Stops a job: dequeues it or kills its worker. The sink then gets OnJobDone
  // with `status` (possibly before Cancel returns). No-op for a finished job.
  void Cancel(const std::shared_ptr<Job>& job, const absl::Status& status);

  // From now on Admit() answers Unavailable.
  void StartDraining();
  // Calls holding a place.
  int admitted() const;
  // Worker processes that reported ready and are alive, for tests and logs.
  std::vector<pid_t> WorkerPids() const;
  // Fails queued jobs with Unavailable, kills every worker, joins the threads.
  void Stop();

 private:
  class Slot;
  friend class Slot;

  void Release();
  // Blocks until a job is queued (returns it marked running on `slot`) or the
  // pool stops (returns nullptr).
  std::shared_ptr<Job> NextJob(Slot* slot);
  void Complete(const std::shared_ptr<Job>& job, const absl::Status& status,
                const JobStats& stats);
  void UpdateGauges();  // requires mu_

  const PoolConfig config_;
  ServerMetrics* const metrics_;

  mutable std::mutex mu_;
  std::condition_variable queue_cv_;
  std::deque<std::shared_ptr<Job>> queue_;
  int admitted_ = 0;
  int busy_ = 0;
  bool draining_ = false;
  bool stopping_ = false;
  std::vector<std::unique_ptr<Slot>> slots_;
};

}  // namespace shellseg

#endif  // SHELLSEG_SERVER_WORKER_POOL_H_
