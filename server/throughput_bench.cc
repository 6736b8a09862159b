// Throughput of the two ways to run recognition jobs concurrently:
//   process: the server's design, WorkerPool with one supervised worker process
//            per concurrent job (jobs cross a socket as in production);
//   thread:  the in-process alternative, threads calling the same RunJob, where
//            LoadStep serializes OCCT's non-re-entrant STEP reader with a mutex.
// Both serialize every response as the server would put it on the wire. All jobs
// are queued at once; the figures are completed jobs per second (median round),
// CPU milliseconds per job (user + system of the process and its workers in
// steady state: much less sensitive than wall time to how busy the machine is) and the milliseconds per job spent in
// the STEP reader (read + transfer), which the thread mode must serialize. The
// figures are in docs/SERVICE.md.
//
//   shellseg-throughput-bench [--concurrency=N] [--jobs=M] [--rounds=R]
//                             [--modes=process,thread] FILE.step...
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <climits>
#include <condition_variable>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "absl/flags/flag.h"
#include "absl/flags/parse.h"
#include "absl/strings/str_split.h"
#include "absl/time/clock.h"
#include "absl/time/time.h"
#include "server/logging.h"
#include "server/worker.h"
#include "server/worker_pool.h"

ABSL_FLAG(int, concurrency, 2, "Jobs run at once (workers or threads)");
ABSL_FLAG(int, jobs, 20, "Jobs per file and mode");
ABSL_FLAG(std::string, modes, "process,thread", "Comma-separated: process, thread");
ABSL_FLAG(int, rounds, 3,
          "Rounds per file; the modes alternate within a round and the median round is "
          "reported, so load from other processes affects both modes alike");

namespace shellseg {
namespace {

struct RunResult {
  double seconds = 0;
  std::vector<double> latencies_ms;
  int failures = 0;
  std::string first_error;
  size_t response_bytes = 0;  // serialized output, the same in both modes
  double cpu_ms = 0;          // user + system, workers included
  double step_reader_ms = 0;  // summed read_step + transfer_step
};

// User + system CPU of this process, ms.
double SelfCpuMs() {
  rusage self{};
  getrusage(RUSAGE_SELF, &self);
  auto ms = [](const timeval& t) { return t.tv_sec * 1e3 + t.tv_usec / 1e3; };
  return ms(self.ru_utime) + ms(self.ru_stime);
}

// User + system CPU of live processes, ms, from /proc/<pid>/stat (fields 14, 15).
double ProcessesCpuMs(const std::vector<pid_t>& pids) {
  double ticks = 0;
  for (pid_t pid : pids) {
    std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
    std::string line;
    std::getline(stat, line);
    const size_t paren = line.rfind(')');
    if (paren == std::string::npos) continue;
    std::istringstream fields(line.substr(paren + 2));
    std::string field;
    // After "pid (comm) ", field 3 (state) is the first; utime is field 14.
    for (int i = 3; i <= 13 && fields >> field; ++i) {
    }
    double utime = 0, stime = 0;
    fields >> utime >> stime;
    ticks += utime + stime;
  }
  return ticks * 1000.0 / static_cast<double>(sysconf(_SC_CLK_TCK));
}

double StepReaderMs(const worker::v1::JobDone& done) {
  double ms = 0;
  for (const worker::v1::StageMs& s : done.stage_ms()) {
    if (s.stage() == "read_step" || s.stage() == "transfer_step") ms += s.ms();
  }
  return ms;
}

double Median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  return values.empty() ? 0 : values[values.size() / 2];
}

// Counts a job's output and wakes the producer when it is done.
class CountingSink : public JobSink {
 public:
  CountingSink(std::mutex* mu, std::condition_variable* cv, int* outstanding, RunResult* result)
      : mu_(mu), cv_(cv), outstanding_(outstanding), result_(result), started_(absl::Now()) {}
  void OnJobResponse(v1::RecognizeResponse response) override {
    bytes_ += response.SerializeAsString().size();
  }
  void OnJobDone(const absl::Status& status, const JobStats& stats) override {
    std::lock_guard<std::mutex> lock(*mu_);
    for (const auto& [stage, ms] : stats.stage_ms) {
      if (stage == "read_step" || stage == "transfer_step") result_->step_reader_ms += ms;
    }
    result_->latencies_ms.push_back(absl::ToDoubleMilliseconds(absl::Now() - started_));
    result_->response_bytes += bytes_;
    if (!status.ok()) {
      if (result_->failures++ == 0) result_->first_error = std::string(status.message());
    }
    --*outstanding_;
    cv_->notify_all();
  }

 private:
  std::mutex* mu_;
  std::condition_variable* cv_;
  int* outstanding_;
  RunResult* result_;
  absl::Time started_;
  size_t bytes_ = 0;
};

RunResult RunProcessMode(const std::string& step, int concurrency, int jobs,
                         const std::string& self) {
  PoolConfig config;
  config.workers = concurrency;
  config.queue_length = jobs;
  config.worker_argv0 = self;
  WorkerPool pool(config, nullptr);
  pool.Start();
  // Let the workers start and warm up (OCCT's STEP schema, the Embree device are
  // built on first use) before the clock runs, as in a server that has been up:
  // a worker serves up to --worker_max_jobs jobs.
  while (static_cast<int>(pool.WorkerPids().size()) < concurrency) {
    absl::SleepFor(absl::Milliseconds(5));
  }
  std::mutex mu;
  std::condition_variable cv;
  int outstanding = 0;
  std::vector<std::unique_ptr<CountingSink>> sinks;
  RunResult warm_up;
  for (int i = 0; i < concurrency; ++i) {
    absl::StatusOr<std::unique_ptr<WorkerPool::Ticket>> ticket = pool.Admit();
    if (!ticket.ok()) break;
    {
      std::lock_guard<std::mutex> lock(mu);
      ++outstanding;
    }
    sinks.push_back(std::make_unique<CountingSink>(&mu, &cv, &outstanding, &warm_up));
    pool.Submit(std::move(*ticket), v1::RecognizeOptions(), step, sinks.back().get());
  }
  {
    std::unique_lock<std::mutex> lock(mu);
    cv.wait(lock, [&] { return outstanding == 0; });
  }

  RunResult result;
  // Steady state: the workers' start-up CPU is not counted.
  const std::vector<pid_t> workers = pool.WorkerPids();
  const double cpu_before = SelfCpuMs() + ProcessesCpuMs(workers);
  const absl::Time start = absl::Now();
  for (int i = 0; i < jobs; ++i) {
    absl::StatusOr<std::unique_ptr<WorkerPool::Ticket>> ticket = pool.Admit();
    if (!ticket.ok()) {
      std::cerr << "admit failed: " << ticket.status() << "\n";
      break;
    }
    {
      std::lock_guard<std::mutex> lock(mu);
      ++outstanding;
    }
    sinks.push_back(std::make_unique<CountingSink>(&mu, &cv, &outstanding, &result));
    pool.Submit(std::move(*ticket), v1::RecognizeOptions(), step, sinks.back().get());
  }
  std::unique_lock<std::mutex> lock(mu);
  cv.wait(lock, [&] { return outstanding == 0; });
  result.seconds = absl::ToDoubleSeconds(absl::Now() - start);
  result.cpu_ms = SelfCpuMs() + ProcessesCpuMs(workers) - cpu_before;
  lock.unlock();
  pool.Stop();
  return result;
}

struct ThreadEmitContext {
  size_t bytes = 0;
  bool ok = false;
  std::string error;
  double step_reader_ms = 0;
};

bool EmitSerialized(void* context, const worker::v1::WorkerEvent& event) {
  auto* c = static_cast<ThreadEmitContext*>(context);
  c->bytes += event.SerializeAsString().size();
  if (event.has_done()) {
    c->ok = event.done().code() == 0;
    c->error = event.done().message();
    c->step_reader_ms = StepReaderMs(event.done());
  }
  return true;
}

RunResult RunThreadMode(const std::string& step, int concurrency, int jobs) {
  {
    // Warm-up, as for the workers: one-time initialisation is not measured.
    ThreadEmitContext context;
    RunJob(v1::RecognizeOptions(), step, &EmitSerialized, &context);
  }
  RunResult result;
  std::mutex mu;
  std::atomic<int> next{0};
  const double cpu_before = SelfCpuMs();
  const absl::Time start = absl::Now();
  std::vector<std::thread> threads;
  for (int t = 0; t < concurrency; ++t) {
    threads.emplace_back([&] {
      while (next.fetch_add(1) < jobs) {
        const absl::Time job_start = absl::Now();
        ThreadEmitContext context;
        RunJob(v1::RecognizeOptions(), step, &EmitSerialized, &context);
        std::lock_guard<std::mutex> lock(mu);
        result.latencies_ms.push_back(absl::ToDoubleMilliseconds(absl::Now() - job_start));
        result.response_bytes += context.bytes;
        result.step_reader_ms += context.step_reader_ms;
        if (!context.ok && result.failures++ == 0) result.first_error = context.error;
      }
    });
  }
  for (std::thread& t : threads) t.join();
  result.seconds = absl::ToDoubleSeconds(absl::Now() - start);
  result.cpu_ms = SelfCpuMs() - cpu_before;
  return result;
}

std::string SelfExecutable() {
  char path[PATH_MAX];
  const ssize_t n = readlink("/proc/self/exe", path, sizeof(path) - 1);
  return n > 0 ? std::string(path, static_cast<size_t>(n)) : std::string();
}

int Main(int argc, char** argv) {
  std::vector<char*> files = absl::ParseCommandLine(argc, argv);
  files.erase(files.begin());
  if (files.empty()) {
    std::cerr << "usage: shellseg-throughput-bench [--concurrency=N] [--jobs=M] FILE.step...\n";
    return 2;
  }
  InitLogging("warn");
  const int concurrency = absl::GetFlag(FLAGS_concurrency);
  const int jobs = absl::GetFlag(FLAGS_jobs);
  const std::vector<std::string> modes = absl::StrSplit(absl::GetFlag(FLAGS_modes), ',');
  const int rounds = std::max(1, absl::GetFlag(FLAGS_rounds));
  std::printf("%-40s %-8s %4s %5s %6s %9s %11s %13s %5s\n", "file", "mode", "conc", "jobs",
              "rounds", "jobs/s", "cpu_ms/job", "reader_ms/job", "fail");
  for (const char* file : files) {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream contents;
    contents << in.rdbuf();
    const std::string step = contents.str();
    std::string name = file;
    name = name.substr(name.find_last_of('/') + 1);
    std::vector<std::vector<double>> throughput(modes.size());
    std::vector<std::vector<double>> cpu_per_job(modes.size());
    std::vector<std::vector<double>> reader_per_job(modes.size());
    std::vector<int> failures(modes.size(), 0);
    std::vector<std::string> errors(modes.size());
    for (int round = 0; round < rounds; ++round) {
      for (size_t m = 0; m < modes.size(); ++m) {
        RunResult r = modes[m] == "process"
                          ? RunProcessMode(step, concurrency, jobs, SelfExecutable())
                          : RunThreadMode(step, concurrency, jobs);
        const double done = static_cast<double>(r.latencies_ms.size());
        throughput[m].push_back(done / r.seconds);
        cpu_per_job[m].push_back(r.cpu_ms / done);
        reader_per_job[m].push_back(r.step_reader_ms / done);
        failures[m] += r.failures;
        if (r.failures > 0) errors[m] = r.first_error;
      }
    }
    for (size_t m = 0; m < modes.size(); ++m) {
      const double jobs_per_s = Median(throughput[m]);
      std::printf("%-40s %-8s %4d %5d %6d %9.2f %11.1f %13.1f %5d\n", name.c_str(),
                  modes[m].c_str(), concurrency, jobs, rounds, jobs_per_s, Median(cpu_per_job[m]),
                  Median(reader_per_job[m]), failures[m]);
      if (failures[m] > 0) std::printf("  first error: %s\n", errors[m].c_str());
    }
    std::fflush(stdout);
  }
  return 0;
}

}  // namespace
}  // namespace shellseg

int main(int argc, char** argv) {
  // The pool starts this same binary as its workers.
  if (argc == 3 && argv[1] == shellseg::kWorkerModeArg) {
    return shellseg::RunWorker(shellseg::kWorkerSocketFd, std::atoi(argv[2]));
  }
  return shellseg::Main(argc, argv);
}
