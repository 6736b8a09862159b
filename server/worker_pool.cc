#include "server/worker_pool.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/eventfd.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "absl/strings/str_cat.h"
#include "absl/time/clock.h"
#include "server/frame_io.h"
#include "server/logging.h"
#include "server/metrics.h"
#include "server/worker.h"
#include "server/worker_ipc.pb.h"

extern char** environ;

namespace shellseg {

class WorkerPool::Job {
 public:
  Job(std::unique_ptr<Ticket> ticket, v1::RecognizeOptions options, std::string step,
      JobSink* sink)
      : ticket(std::move(ticket)), options(std::move(options)), step(std::move(step)),
        sink(sink) {}

  enum class State { kQueued, kRunning, kDone };

  std::unique_ptr<Ticket> ticket;
  const v1::RecognizeOptions options;
  std::string step;
  JobSink* const sink;

  // Guarded by the pool's mu_.
  State state = State::kQueued;
  Slot* slot = nullptr;
  bool cancel_requested = false;
  absl::Status cancel_status;
};

namespace {

std::string DescribeWaitStatus(int wait_status) {
  if (WIFSIGNALED(wait_status)) {
    const int sig = WTERMSIG(wait_status);
    const char* name = sigabbrev_np(sig);
    return absl::StrCat("killed by signal ", sig, " (SIG", name ? name : "?", ", ",
                        strsignal(sig), ")");
  }
  if (WIFEXITED(wait_status)) return absl::StrCat("exited with status ", WEXITSTATUS(wait_status));
  return absl::StrCat("ended with wait status ", wait_status);
}

int MillisUntil(absl::Time deadline) {
  const absl::Duration left = deadline - absl::Now();
  if (left <= absl::ZeroDuration()) return 0;
  return static_cast<int>(std::min<int64_t>(absl::ToInt64Milliseconds(left) + 1, 1 << 30));
}

void DrainEventFd(int fd) {
  uint64_t value;
  while (read(fd, &value, sizeof(value)) > 0) {
  }
}

}  // namespace

// One worker process and the thread that supervises it.
class WorkerPool::Slot {
 public:
  Slot(WorkerPool* pool, int id) : pool_(pool), id_(id) {
    wake_fd_ = eventfd(0, EFD_CLOEXEC | EFD_NONBLOCK);
  }
  ~Slot() {
    if (thread_.joinable()) thread_.join();
    if (wake_fd_ >= 0) close(wake_fd_);
  }

  void Start() { thread_ = std::thread([this] { Run(); }); }
  void Join() {
    if (thread_.joinable()) thread_.join();
  }
  // Interrupts whatever the supervisor waits for (a cancel or a stop).
  void Wake() {
    const uint64_t one = 1;
    if (write(wake_fd_, &one, sizeof(one)) < 0) {
      // The counter cannot overflow in practice; a failed wake only delays the
      // supervisor until its next poll timeout.
    }
  }
  pid_t pid() const { return pid_.load(); }

 private:
  enum class Outcome { kDone, kWorkerDied, kCancelled, kTimedOut };

  void Run();
  absl::Status Spawn();
  void KillWorker(std::string_view reason);
  void RetireWorker();
  // Waits for the worker to become readable/writable (`events`) or for a wake.
  // Returns the poll revents of the worker socket (0 if woken or timed out) and
  // sets `woken`.
  short WaitWorker(short events, absl::Time deadline, bool* woken);
  bool StopRequested();
  // After a wake: true if `job` was cancelled or the pool is stopping.
  bool AbortRequested(const Job& job);
  void RunJob(const std::shared_ptr<Job>& job);
  absl::Status SendJob(const Job& job, absl::Time deadline, Outcome* outcome);

  WorkerPool* const pool_;
  const int id_;
  int wake_fd_ = -1;
  std::thread thread_;
  std::atomic<pid_t> pid_{-1};
  int socket_ = -1;
  int jobs_served_ = 0;
  FrameDecoder decoder_;
};

bool WorkerPool::Slot::AbortRequested(const Job& job) {
  // A wake can be stale (a cancel that raced with the previous job's end), so
  // the job's own flag decides.
  DrainEventFd(wake_fd_);
  std::lock_guard<std::mutex> lock(pool_->mu_);
  return job.cancel_requested || pool_->stopping_;
}

bool WorkerPool::Slot::StopRequested() {
  std::lock_guard<std::mutex> lock(pool_->mu_);
  return pool_->stopping_;
}

void WorkerPool::Slot::Run() {
  absl::Duration backoff = absl::Milliseconds(100);
  while (true) {
    if (pid_ < 0) {
      if (StopRequested()) break;
      absl::Status spawned = Spawn();
      if (!spawned.ok()) {
        LogEvent(spdlog::level::err, "worker_start_failed",
                 {{"slot", id_}, {"error", std::string(spawned.message())}});
        if (pool_->metrics_) pool_->metrics_->CountWorkerExit("start_failed");
        // Back off so a worker that cannot start does not spin a core.
        bool woken = false;
        WaitWorker(0, absl::Now() + backoff, &woken);
        DrainEventFd(wake_fd_);
        backoff = std::min(backoff * 2, absl::Seconds(5));
        continue;
      }
      backoff = absl::Milliseconds(100);
    }
    std::shared_ptr<Job> job = pool_->NextJob(this);
    if (!job) break;
    RunJob(job);
  }
  if (pid_ >= 0) KillWorker("stop");
}

absl::Status WorkerPool::Slot::Spawn() {
  const absl::Time spawn_started = absl::Now();
  int fds[2];
  if (socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, fds) != 0) {
    return absl::InternalError(absl::StrCat("socketpair: ", std::strerror(errno)));
  }
  // dup2(fd, fd) would keep FD_CLOEXEC set, so the child's end must not already
  // be the descriptor it is moved to.
  if (fds[1] == kWorkerSocketFd) {
    const int moved = fcntl(fds[1], F_DUPFD_CLOEXEC, kWorkerSocketFd + 1);
    close(fds[1]);
    fds[1] = moved;
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[1], kWorkerSocketFd);
  // OCCT prints diagnostics on stdout; keep them out of the server's streams.
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addclosefrom_np(&actions, kWorkerSocketFd + 1);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  // The server blocks SIGTERM/SIGINT for its signal thread and ignores SIGPIPE;
  // the worker gets defaults, and its own process group so a terminal's Ctrl-C
  // reaches only the server, which then drains.
  sigset_t empty, defaults;
  sigemptyset(&empty);
  sigemptyset(&defaults);
  sigaddset(&defaults, SIGTERM);
  sigaddset(&defaults, SIGINT);
  sigaddset(&defaults, SIGPIPE);
  posix_spawnattr_setsigmask(&attr, &empty);
  posix_spawnattr_setsigdefault(&attr, &defaults);
  posix_spawnattr_setpgroup(&attr, 0);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF |
                                      POSIX_SPAWN_SETPGROUP);
  const std::string parent = std::to_string(getpid());
  const std::string& binary = pool_->config_.worker_binary;
  std::string argv0 = pool_->config_.worker_argv0;
  std::string mode(kWorkerModeArg);
  char* argv[] = {argv0.data(), mode.data(), const_cast<char*>(parent.c_str()), nullptr};
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, binary.c_str(), &actions, &attr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attr);
  close(fds[1]);
  if (rc != 0) {
    close(fds[0]);
    return absl::InternalError(
        absl::StrCat("cannot start worker ", binary, ": ", std::strerror(rc)));
  }
  fcntl(fds[0], F_SETFL, fcntl(fds[0], F_GETFL) | O_NONBLOCK);
  socket_ = fds[0];
  pid_ = pid;
  decoder_ = FrameDecoder();
  jobs_served_ = 0;

  // Wait for the ready frame, so a job is never handed to a worker that cannot
  // start.
  const absl::Time deadline = absl::Now() + pool_->config_.worker_start_timeout;
  while (true) {
    std::string payload;
    absl::StatusOr<bool> frame = decoder_.Next(&payload);
    if (frame.ok() && *frame) {
      worker::v1::WorkerEvent event;
      if (event.ParseFromString(payload) && event.has_ready()) break;
      KillWorker("start_failed");
      return absl::InternalError("worker sent something else than ready");
    }
    bool woken = false;
    const short revents = WaitWorker(POLLIN, deadline, &woken);
    if (woken) {
      DrainEventFd(wake_fd_);
      if (StopRequested()) {
        KillWorker("stop");
        return absl::UnavailableError("pool stopping");
      }
      continue;
    }
    if (revents == 0) {
      KillWorker("start_failed");
      return absl::DeadlineExceededError("worker did not report ready in time");
    }
    char buffer[4096];
    const ssize_t n = read(socket_, buffer, sizeof(buffer));
    if (n > 0) {
      decoder_.Append(buffer, static_cast<size_t>(n));
    } else if (n == 0 || (errno != EAGAIN && errno != EINTR)) {
      int wait_status = 0;
      waitpid(pid_, &wait_status, 0);
      pid_ = -1;
      close(socket_);
      socket_ = -1;
      return absl::InternalError(
          absl::StrCat("worker ended during start-up: ", DescribeWaitStatus(wait_status)));
    }
  }
  LogEvent(spdlog::level::debug, "worker_started",
           {{"slot", id_},
            {"pid", pid},
            {"start_ms", absl::ToDoubleMilliseconds(absl::Now() - spawn_started)}});
  return absl::OkStatus();
}

void WorkerPool::Slot::KillWorker(std::string_view reason) {
  if (pid_ < 0) return;
  kill(pid_, SIGKILL);
  int wait_status = 0;
  while (waitpid(pid_, &wait_status, 0) < 0 && errno == EINTR) {
  }
  if (reason != "stop" && pool_->metrics_) pool_->metrics_->CountWorkerExit(reason);
  pid_ = -1;
  close(socket_);
  socket_ = -1;
}

void WorkerPool::Slot::RetireWorker() {
  if (pid_ < 0) return;
  // Closing the socket tells the worker to exit; give it a moment, then kill.
  close(socket_);
  socket_ = -1;
  int wait_status = 0;
  const absl::Time deadline = absl::Now() + absl::Seconds(2);
  while (waitpid(pid_, &wait_status, WNOHANG) == 0 && absl::Now() < deadline) {
    absl::SleepFor(absl::Milliseconds(5));
  }
  if (waitpid(pid_, &wait_status, WNOHANG) == 0) {
    kill(pid_, SIGKILL);
    waitpid(pid_, &wait_status, 0);
  }
  if (pool_->metrics_) pool_->metrics_->CountWorkerExit("recycle");
  pid_ = -1;
}

short WorkerPool::Slot::WaitWorker(short events, absl::Time deadline, bool* woken) {
  pollfd fds[2] = {{wake_fd_, POLLIN, 0}, {socket_, events, 0}};
  const int count = (events != 0 && socket_ >= 0) ? 2 : 1;
  *woken = false;
  while (true) {
    const int rc = poll(fds, count, MillisUntil(deadline));
    if (rc < 0 && errno == EINTR) continue;
    if (rc <= 0) return 0;
    if (fds[0].revents & POLLIN) {
      *woken = true;
      return 0;
    }
    return count == 2 ? fds[1].revents : 0;
  }
}

absl::Status WorkerPool::Slot::SendJob(const Job& job, absl::Time deadline, Outcome* outcome) {
  worker::v1::WorkerJob header;
  *header.mutable_options() = job.options;
  header.set_step_size(job.step.size());
  const std::string frame = EncodeFrame(header);
  const std::string_view parts[2] = {frame, job.step};
  for (std::string_view data : parts) {
    while (!data.empty()) {
      const ssize_t n = send(socket_, data.data(), data.size(), MSG_NOSIGNAL);
      if (n > 0) {
        data.remove_prefix(static_cast<size_t>(n));
        continue;
      }
      if (n < 0 && errno == EINTR) continue;
      if (n < 0 && errno != EAGAIN) {
        *outcome = Outcome::kWorkerDied;
        return absl::UnavailableError(std::strerror(errno));
      }
      bool woken = false;
      const short revents = WaitWorker(POLLOUT, deadline, &woken);
      if (woken) {
        if (AbortRequested(job)) {
          *outcome = Outcome::kCancelled;
          return absl::CancelledError();
        }
        continue;
      }
      if (revents == 0) {
        *outcome = Outcome::kTimedOut;
        return absl::DeadlineExceededError("");
      }
      if (revents & (POLLERR | POLLHUP)) {
        *outcome = Outcome::kWorkerDied;
        return absl::UnavailableError("worker socket closed");
      }
    }
  }
  return absl::OkStatus();
}

void WorkerPool::Slot::RunJob(const std::shared_ptr<Job>& job) {
  const absl::Time started = absl::Now();
  const absl::Time deadline = started + pool_->config_.job_time_limit;
  JobStats stats;
  stats.worker_pid = pid_;
  Outcome outcome = Outcome::kDone;
  absl::Status status;
  bool replace_worker = false;

  // A worker that died while idle is replaced before it is trusted with the
  // job: the job must only fail for what it did itself.
  int wait_status = 0;
  if (waitpid(pid_, &wait_status, WNOHANG) == pid_) {
    pid_ = -1;
    close(socket_);
    socket_ = -1;
    if (pool_->metrics_) pool_->metrics_->CountWorkerExit("crash");
    LogEvent(spdlog::level::warn, "worker_died_idle",
             {{"slot", id_}, {"reason", DescribeWaitStatus(wait_status)}});
    if (absl::Status spawned = Spawn(); !spawned.ok()) {
      pool_->Complete(job, absl::UnavailableError(absl::StrCat("no worker available: ",
                                                               spawned.message())),
                      stats);
      return;
    }
    stats.worker_pid = pid_;
  }

  if (absl::Status sent = SendJob(*job, deadline, &outcome); sent.ok()) {
    outcome = Outcome::kDone;
    bool finished = false;
    while (!finished) {
      std::string payload;
      absl::StatusOr<bool> frame = decoder_.Next(&payload);
      if (!frame.ok()) {
        // A corrupt stream means the worker is not trustworthy any more.
        outcome = Outcome::kWorkerDied;
        status = frame.status();
        break;
      }
      if (*frame) {
        worker::v1::WorkerEvent event;
        if (!event.ParseFromString(payload)) {
          outcome = Outcome::kWorkerDied;
          status = absl::InternalError("malformed frame from worker");
          break;
        }
        if (event.has_response()) {
          job->sink->OnJobResponse(std::move(*event.mutable_response()));
        } else if (event.has_done()) {
          const worker::v1::JobDone& done = event.done();
          status = absl::Status(static_cast<absl::StatusCode>(done.code()), done.message());
          replace_worker = done.replace_worker();
          stats.solids = done.solids();
          stats.faces = done.faces();
          for (const worker::v1::StageMs& s : done.stage_ms()) {
            stats.stage_ms.emplace_back(s.stage(), s.ms());
          }
          finished = true;
        }
        continue;
      }
      bool woken = false;
      const short revents = WaitWorker(POLLIN, deadline, &woken);
      if (woken) {
        if (AbortRequested(*job)) {
          outcome = Outcome::kCancelled;
          break;
        }
        continue;
      }
      if (revents == 0) {
        outcome = Outcome::kTimedOut;
        break;
      }
      char buffer[1 << 16];
      const ssize_t n = read(socket_, buffer, sizeof(buffer));
      if (n > 0) {
        decoder_.Append(buffer, static_cast<size_t>(n));
      } else if (n == 0 || (errno != EAGAIN && errno != EINTR)) {
        outcome = Outcome::kWorkerDied;
        break;
      }
    }
  }

  switch (outcome) {
    case Outcome::kDone:
      break;
    case Outcome::kCancelled: {
      KillWorker("cancel");
      std::lock_guard<std::mutex> lock(pool_->mu_);
      status = job->cancel_requested ? job->cancel_status
                                     : absl::UnavailableError("the server is shutting down");
      break;
    }
    case Outcome::kTimedOut:
      KillWorker("time_limit");
      status = absl::DeadlineExceededError(
          absl::StrCat("the job exceeded the server's per-job time limit of ",
                       absl::FormatDuration(pool_->config_.job_time_limit)));
      break;
    case Outcome::kWorkerDied: {
      // The socket closed: the worker is exiting, or already gone. Reap it
      // (bounded) to learn why.
      int died_status = 0;
      pid_t reaped = 0;
      const absl::Time reap_deadline = absl::Now() + absl::Seconds(2);
      while ((reaped = waitpid(pid_, &died_status, WNOHANG)) == 0 &&
             absl::Now() < reap_deadline) {
        absl::SleepFor(absl::Milliseconds(2));
      }
      std::string reason;
      if (reaped == pid_) {
        reason = DescribeWaitStatus(died_status);
      } else {
        kill(pid_, SIGKILL);
        waitpid(pid_, &died_status, 0);
        reason = status.ok() ? "stopped responding" : std::string(status.message());
      }
      LogEvent(spdlog::level::warn, "worker_died",
               {{"slot", id_}, {"pid", stats.worker_pid}, {"reason", reason}});
      if (pool_->metrics_) pool_->metrics_->CountWorkerExit("crash");
      pid_ = -1;
      close(socket_);
      socket_ = -1;
      status = absl::InternalError(absl::StrCat("the worker process running the job died: ",
                                                reason));
      break;
    }
  }
  ++jobs_served_;
  // The client hears the answer first; replacing the worker is the slot's own
  // business and does not delay it.
  pool_->Complete(job, status, stats);
  // An exception inside OCCT or the recognizer (the worker says so) or any
  // unexpected failure may have left process-wide state inconsistent: replace
  // the worker (~0.3 s) rather than risk a wrong answer for the next client.
  // Input rejected by checks (not STEP, bad parameter...) does not: the reader's
  // state lives in per-call objects and Interface_Static is only written at
  // start-up. Crashed, hung and cancelled workers are already gone.
  const bool suspect =
      replace_worker || (!status.ok() && !absl::IsInvalidArgument(status));
  if (pid_ >= 0 && (suspect || jobs_served_ >= pool_->config_.worker_max_jobs)) {
    RetireWorker();
  }
}

WorkerPool::Ticket::~Ticket() { pool_->Release(); }

WorkerPool::WorkerPool(PoolConfig config, ServerMetrics* metrics)
    : config_(std::move(config)), metrics_(metrics) {
  for (int i = 0; i < config_.workers; ++i) slots_.push_back(std::make_unique<Slot>(this, i));
  if (metrics_) metrics_->SetWorkers(config_.workers);
}

WorkerPool::~WorkerPool() { Stop(); }

void WorkerPool::Start() {
  for (auto& slot : slots_) slot->Start();
}

absl::StatusOr<std::unique_ptr<WorkerPool::Ticket>> WorkerPool::Admit() {
  std::lock_guard<std::mutex> lock(mu_);
  if (draining_ || stopping_) {
    return absl::UnavailableError("the server is draining; retry on another instance");
  }
  const int capacity = config_.workers + config_.queue_length;
  if (admitted_ >= capacity) {
    return absl::ResourceExhaustedError(absl::StrCat(
        "the server is busy: all ", config_.workers, " worker(s) and ", config_.queue_length,
        " queue place(s) are taken; retry later"));
  }
  ++admitted_;
  UpdateGauges();
  return std::unique_ptr<Ticket>(new Ticket(this));
}

void WorkerPool::Release() {
  std::lock_guard<std::mutex> lock(mu_);
  --admitted_;
  UpdateGauges();
}

std::shared_ptr<WorkerPool::Job> WorkerPool::Submit(std::unique_ptr<Ticket> ticket,
                                                    v1::RecognizeOptions options,
                                                    std::string step, JobSink* sink) {
  auto job = std::make_shared<Job>(std::move(ticket), std::move(options), std::move(step), sink);
  bool rejected = false;
  {
    std::lock_guard<std::mutex> lock(mu_);
    if (stopping_) {
      rejected = true;
      job->state = Job::State::kDone;
    } else {
      queue_.push_back(job);
      UpdateGauges();
    }
  }
  if (rejected) {
    job->ticket.reset();
    sink->OnJobDone(absl::UnavailableError("the server is shutting down"), JobStats{});
    return job;
  }
  queue_cv_.notify_one();
  return job;
}

std::shared_ptr<WorkerPool::Job> WorkerPool::NextJob(Slot* slot) {
  std::unique_lock<std::mutex> lock(mu_);
  queue_cv_.wait(lock, [this] { return stopping_ || !queue_.empty(); });
  if (stopping_) return nullptr;
  std::shared_ptr<Job> job = std::move(queue_.front());
  queue_.pop_front();
  job->state = Job::State::kRunning;
  job->slot = slot;
  ++busy_;
  UpdateGauges();
  return job;
}

void WorkerPool::Complete(const std::shared_ptr<Job>& job, const absl::Status& status,
                          const JobStats& stats) {
  {
    std::lock_guard<std::mutex> lock(mu_);
    job->state = Job::State::kDone;
    job->slot = nullptr;
    --busy_;
    UpdateGauges();
  }
  // The place is free before the client hears the answer, so a client that
  // retries at once finds it.
  job->ticket.reset();
  std::string().swap(job->step);
  job->sink->OnJobDone(status, stats);
}

void WorkerPool::Cancel(const std::shared_ptr<Job>& job, const absl::Status& status) {
  if (!job) return;
  bool dequeued = false;
  {
    std::lock_guard<std::mutex> lock(mu_);
    switch (job->state) {
      case Job::State::kDone:
        return;
      case Job::State::kQueued:
        queue_.erase(std::remove(queue_.begin(), queue_.end(), job), queue_.end());
        job->state = Job::State::kDone;
        dequeued = true;
        UpdateGauges();
        break;
      case Job::State::kRunning:
        if (job->cancel_requested) return;
        job->cancel_requested = true;
        job->cancel_status = status;
        job->slot->Wake();
        break;
    }
  }
  if (dequeued) {
    job->ticket.reset();
    job->sink->OnJobDone(status, JobStats{});
  }
}

void WorkerPool::StartDraining() {
  std::lock_guard<std::mutex> lock(mu_);
  draining_ = true;
}

int WorkerPool::admitted() const {
  std::lock_guard<std::mutex> lock(mu_);
  return admitted_;
}

std::vector<pid_t> WorkerPool::WorkerPids() const {
  std::vector<pid_t> pids;
  for (const auto& slot : slots_) {
    if (slot->pid() > 0) pids.push_back(slot->pid());
  }
  return pids;
}

void WorkerPool::Stop() {
  std::deque<std::shared_ptr<Job>> abandoned;
  {
    std::lock_guard<std::mutex> lock(mu_);
    if (stopping_ && slots_.empty()) return;
    stopping_ = true;
    abandoned.swap(queue_);
    for (auto& job : abandoned) job->state = Job::State::kDone;
    UpdateGauges();
  }
  queue_cv_.notify_all();
  for (auto& job : abandoned) {
    job->ticket.reset();
    job->sink->OnJobDone(absl::UnavailableError("the server is shutting down"), JobStats{});
  }
  for (auto& slot : slots_) slot->Wake();
  for (auto& slot : slots_) slot->Join();
  slots_.clear();
}

void WorkerPool::UpdateGauges() {
  if (!metrics_) return;
  metrics_->SetQueueDepth(static_cast<int>(queue_.size()));
  metrics_->SetAdmitted(admitted_);
  metrics_->SetBusyWorkers(busy_);
}

}  // namespace shellseg
