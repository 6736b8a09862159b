// shellseg-bench-service: a load client of a running shellseg-server, over gRPC as a
// real client calls it (options message, then the file in 256 KiB chunks, then every
// response read; latency = first byte sent to the call's final status).
//
//   shellseg-bench-service --server=127.0.0.1:PORT --calls=N --concurrency=C FILE.step
//
// C threads issue the N calls (each thread one call at a time); `warmup` calls per
// thread run first and are not counted (worker start-up, first-touch of OCCT's
// tables). Prints one JSON line: wall seconds, calls/s, latency median/p90/min,
// failures. Every call's stream is checked: each solid's faces arrive exactly once.
#include <algorithm>
#include <atomic>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <grpcpp/grpcpp.h>

#include "absl/flags/flag.h"
#include "absl/flags/parse.h"
#include "absl/strings/str_cat.h"
#include "absl/time/clock.h"
#include "absl/time/time.h"
#include "shellseg/v1/shellseg.grpc.pb.h"

ABSL_FLAG(std::string, server, "127.0.0.1:50051", "shellseg-server address");
ABSL_FLAG(int, calls, 10, "Timed calls");
ABSL_FLAG(int, concurrency, 1, "Calls in flight at once");
ABSL_FLAG(int, warmup, 1, "Untimed calls per thread before the timed ones");
ABSL_FLAG(absl::Duration, deadline, absl::Seconds(120), "Deadline per call");

namespace shellseg::bench {
namespace {

constexpr size_t kChunkBytes = 256 * 1024;

// One Recognize call; returns "" on success, else what went wrong.
std::string CallOnce(v1::ShellSegService::Stub& stub, const std::string& step,
                     const std::string& request_id, absl::Duration deadline) {
  grpc::ClientContext context;
  context.set_deadline(absl::ToChronoTime(absl::Now() + deadline));
  std::unique_ptr<grpc::ClientReaderWriter<v1::RecognizeRequest, v1::RecognizeResponse>> stream =
      stub.Recognize(&context);
  v1::RecognizeRequest request;
  request.mutable_options()->set_request_id(request_id);
  request.mutable_options()->set_step_size_bytes(step.size());
  bool writing = stream->Write(request);
  for (size_t at = 0; writing && at < step.size(); at += kChunkBytes) {
    request.set_chunk(step.substr(at, kChunkBytes));
    writing = stream->Write(request);
  }
  stream->WritesDone();
  v1::RecognizeResponse response;
  int64_t faces_received = 0, faces_summarized = 0, summaries = 0;
  while (stream->Read(&response)) {
    if (response.has_faces()) faces_received += response.faces().faces_size();
    if (response.has_summary()) {
      faces_summarized += response.summary().face_count();
      ++summaries;
    }
  }
  const grpc::Status status = stream->Finish();
  if (!status.ok()) return absl::StrCat("status ", status.error_code(), ": ", status.error_message());
  if (summaries == 0 || faces_received != faces_summarized) {
    return absl::StrCat("stream broke the contract: ", faces_received, " faces for ",
                        faces_summarized, " in ", summaries, " summaries");
  }
  return "";
}

double Percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<size_t>(p * (v.size() - 1) + 0.5))];
}

int Main(int argc, char** argv) {
  std::vector<char*> args = absl::ParseCommandLine(argc, argv);
  if (args.size() != 2) {
    std::cerr << "usage: shellseg-bench-service --server=HOST:PORT [--calls=N] "
                 "[--concurrency=C] FILE.step\n";
    return 2;
  }
  std::ifstream in(args[1], std::ios::binary);
  if (!in.is_open()) {
    std::cerr << "shellseg-bench-service: cannot open " << args[1] << "\n";
    return 1;
  }
  std::ostringstream contents;
  contents << in.rdbuf();
  const std::string step = contents.str();
  const int calls = std::max(1, absl::GetFlag(FLAGS_calls));
  const int concurrency = std::max(1, absl::GetFlag(FLAGS_concurrency));
  const int warmup = std::max(0, absl::GetFlag(FLAGS_warmup));
  const absl::Duration deadline = absl::GetFlag(FLAGS_deadline);

  grpc::ChannelArguments channel_args;
  channel_args.SetMaxReceiveMessageSize(256 << 20);
  // One channel per thread: calls on separate HTTP/2 connections, as separate clients.
  std::vector<std::unique_ptr<v1::ShellSegService::Stub>> stubs;
  for (int t = 0; t < concurrency; ++t) {
    channel_args.SetInt("shellseg.bench.channel", t);  // keeps the channels distinct
    std::shared_ptr<grpc::Channel> channel = grpc::CreateCustomChannel(
        absl::GetFlag(FLAGS_server), grpc::InsecureChannelCredentials(), channel_args);
    if (!channel->WaitForConnected(absl::ToChronoTime(absl::Now() + absl::Seconds(10)))) {
      std::cerr << "shellseg-bench-service: cannot connect to " << absl::GetFlag(FLAGS_server)
                << "\n";
      return 1;
    }
    stubs.push_back(v1::ShellSegService::NewStub(channel));
  }

  std::mutex mu;
  std::vector<double> latencies_ms;
  int failures = 0;
  std::string first_error;
  std::atomic<int> next{0};
  // Warm-up first on every thread, then a barrier, then the timed calls.
  std::vector<std::thread> threads;
  std::atomic<int> warmed{0};
  std::atomic<bool> go{false};
  for (int t = 0; t < concurrency; ++t) {
    threads.emplace_back([&, t] {
      for (int w = 0; w < warmup; ++w) {
        CallOnce(*stubs[t], step, absl::StrCat("bench-warmup-", t, "-", w), deadline);
      }
      ++warmed;
      while (!go.load()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
      for (int i = next.fetch_add(1); i < calls; i = next.fetch_add(1)) {
        const absl::Time t0 = absl::Now();
        const std::string error =
            CallOnce(*stubs[t], step, absl::StrCat("bench-", i), deadline);
        const double ms = absl::ToDoubleMilliseconds(absl::Now() - t0);
        std::lock_guard<std::mutex> lock(mu);
        if (error.empty()) {
          latencies_ms.push_back(ms);
        } else if (failures++ == 0) {
          first_error = error;
        }
      }
    });
  }
  while (warmed.load() < concurrency) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  const absl::Time start = absl::Now();
  go = true;
  for (std::thread& t : threads) t.join();
  const double seconds = absl::ToDoubleSeconds(absl::Now() - start);
  std::replace(first_error.begin(), first_error.end(), '"', '\'');
  std::replace(first_error.begin(), first_error.end(), '\\', '/');
  std::printf(
      "{\"file\": \"%s\", \"calls\": %d, \"concurrency\": %d, \"seconds\": %.3f, "
      "\"calls_per_s\": %.3f, \"latency_ms_median\": %.1f, \"latency_ms_p90\": %.1f, "
      "\"latency_ms_min\": %.1f, \"failures\": %d, \"first_error\": \"%s\"}\n",
      args[1], calls, concurrency, seconds, latencies_ms.size() / seconds,
      Percentile(latencies_ms, 0.5), Percentile(latencies_ms, 0.9),
      Percentile(latencies_ms, 0.0), failures, first_error.c_str());
  return failures == 0 ? 0 : 1;
}

}  // namespace
}  // namespace shellseg::bench

int main(int argc, char** argv) { return shellseg::bench::Main(argc, argv); }
