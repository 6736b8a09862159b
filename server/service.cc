#include "server/service.h"

#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <utility>

#include "absl/strings/str_cat.h"
#include "absl/time/clock.h"
#include "absl/time/time.h"
#include "proto/convert.h"
#include "server/logging.h"

namespace shellseg {
namespace {

std::string_view CodeName(absl::StatusCode code) {
  switch (code) {
    case absl::StatusCode::kOk: return "OK";
    case absl::StatusCode::kCancelled: return "CANCELLED";
    case absl::StatusCode::kUnknown: return "UNKNOWN";
    case absl::StatusCode::kInvalidArgument: return "INVALID_ARGUMENT";
    case absl::StatusCode::kDeadlineExceeded: return "DEADLINE_EXCEEDED";
    case absl::StatusCode::kNotFound: return "NOT_FOUND";
    case absl::StatusCode::kAlreadyExists: return "ALREADY_EXISTS";
    case absl::StatusCode::kPermissionDenied: return "PERMISSION_DENIED";
    case absl::StatusCode::kResourceExhausted: return "RESOURCE_EXHAUSTED";
    case absl::StatusCode::kFailedPrecondition: return "FAILED_PRECONDITION";
    case absl::StatusCode::kAborted: return "ABORTED";
    case absl::StatusCode::kOutOfRange: return "OUT_OF_RANGE";
    case absl::StatusCode::kUnimplemented: return "UNIMPLEMENTED";
    case absl::StatusCode::kInternal: return "INTERNAL";
    case absl::StatusCode::kUnavailable: return "UNAVAILABLE";
    case absl::StatusCode::kDataLoss: return "DATA_LOSS";
    case absl::StatusCode::kUnauthenticated: return "UNAUTHENTICATED";
    default: return "UNKNOWN";
  }
}

class RecognizeReactor final
    : public grpc::ServerBidiReactor<v1::RecognizeRequest, v1::RecognizeResponse>,
      public JobSink {
 public:
  RecognizeReactor(grpc::CallbackServerContext* context, ShellSegServiceImpl* service)
      : context_(context), service_(service), call_(service->NextCallNumber()),
        started_(absl::Now()), peer_(context->peer()) {
    StartRead(&request_);
  }

  void OnReadDone(bool ok) override {
    std::unique_lock<std::mutex> lock(mu_);
    if (ok) {
      if (absl::Status status = HandleRequestLocked(); !status.ok()) {
        FinishLocked(status);
        return;
      }
      lock.unlock();
      StartRead(&request_);
      return;
    }
    // The client half-closed (or the call broke): the upload is complete.
    if (!CheckUploadLocked()) return;
    bytes_ = step_.size();
    state_ = State::kRunning;
    std::unique_ptr<WorkerPool::Ticket> ticket = std::move(ticket_);
    std::string step = std::move(step_);
    // Submit may call OnJobDone at once (pool stopping), which takes mu_.
    lock.unlock();
    std::shared_ptr<WorkerPool::Job> job =
        service_->pool()->Submit(std::move(ticket), options_, std::move(step), this);
    lock.lock();
    job_ = job;
    // A cancel that came while the lock was released found no job to stop.
    const bool cancel = cancelled_ && !job_done_;
    lock.unlock();
    if (cancel) service_->pool()->Cancel(job, cancel_reason_);
  }

  void OnWriteDone(bool ok) override {
    std::shared_ptr<WorkerPool::Job> job_to_cancel;
    {
      std::lock_guard<std::mutex> lock(mu_);
      pending_.pop_front();
      if (!ok) {
        // The client is gone (cancelled or disconnected): stop the work.
        client_gone_ = true;
        pending_.clear();
        job_to_cancel = job_;
      }
      if (!pending_.empty()) {
        StartWrite(&pending_.front());
        return;
      }
      writing_ = false;
      if (job_done_) FinishLocked(job_status_);
    }
    if (job_to_cancel) {
      service_->pool()->Cancel(job_to_cancel, absl::CancelledError("the client went away"));
    }
  }

  void OnCancel() override {
    std::shared_ptr<WorkerPool::Job> job;
    absl::Status reason = CancelReason();
    {
      std::lock_guard<std::mutex> lock(mu_);
      cancelled_ = true;
      cancel_reason_ = reason;
      job = job_;
    }
    // Outside the lock: cancelling a queued job calls OnJobDone right away.
    if (job) service_->pool()->Cancel(job, reason);
  }

  void OnDone() override {
    LogAndCount();
    delete this;
  }

  // JobSink, called from a pool thread.
  void OnJobResponse(v1::RecognizeResponse response) override {
    std::lock_guard<std::mutex> lock(mu_);
    if (client_gone_ || finished_) return;
    pending_.push_back(std::move(response));
    if (!writing_) {
      writing_ = true;
      StartWrite(&pending_.front());
    }
  }

  void OnJobDone(const absl::Status& status, const JobStats& stats) override {
    std::lock_guard<std::mutex> lock(mu_);
    job_done_ = true;
    job_status_ = status;
    stats_ = stats;
    if (!writing_) FinishLocked(status);
  }

 private:
  enum class State { kAwaitOptions, kUploading, kRunning, kFinished };

  absl::Status HandleRequestLocked() {
    const ServiceConfig& config = service_->config();
    switch (request_.payload_case()) {
      case v1::RecognizeRequest::kOptions: {
        if (state_ != State::kAwaitOptions) {
          return absl::InvalidArgumentError(
              "RecognizeOptions sent twice; only the first request carries options");
        }
        const v1::RecognizeOptions& options = request_.options();
        request_id_ = options.request_id().substr(0, kMaxRequestIdLength);
        if (absl::StatusOr<Params> params = ParamsFromOptions(options); !params.ok()) {
          return params.status();
        }
        if (options.has_step_size_bytes() && options.step_size_bytes() > config.max_step_bytes) {
          return TooLarge(options.step_size_bytes());
        }
        absl::StatusOr<std::unique_ptr<WorkerPool::Ticket>> ticket = service_->pool()->Admit();
        if (!ticket.ok()) return ticket.status();
        ticket_ = std::move(*ticket);
        options_ = options;
        if (options.has_step_size_bytes()) step_.reserve(options.step_size_bytes());
        state_ = State::kUploading;
        return absl::OkStatus();
      }
      case v1::RecognizeRequest::kChunk: {
        if (state_ == State::kAwaitOptions) {
          return absl::InvalidArgumentError(
              "a STEP chunk arrived before RecognizeOptions; the first request must carry "
              "options");
        }
        const std::string& chunk = request_.chunk();
        const uint64_t total = step_.size() + chunk.size();
        if (total > config.max_step_bytes) return TooLarge(total);
        if (options_.has_step_size_bytes() && total > options_.step_size_bytes()) {
          return absl::InvalidArgumentError(
              absl::StrCat("received more STEP bytes (", total, ") than step_size_bytes = ",
                           options_.step_size_bytes()));
        }
        step_.append(chunk);
        return absl::OkStatus();
      }
      case v1::RecognizeRequest::PAYLOAD_NOT_SET:
        break;
    }
    return absl::InvalidArgumentError("a request carried neither options nor a chunk");
  }

  absl::Status TooLarge(uint64_t bytes) const {
    return absl::ResourceExhaustedError(
        absl::StrCat("the STEP file (", bytes, " bytes or more) exceeds the server's limit of ",
                     service_->config().max_step_bytes, " bytes"));
  }

  // After the client's last message: finishes the call and returns false if the
  // upload is not a job to run.
  bool CheckUploadLocked() {
    if (cancelled_ || context_->IsCancelled()) {
      FinishLocked(cancelled_ ? cancel_reason_ : CancelReason());
      return false;
    }
    if (state_ == State::kAwaitOptions) {
      FinishLocked(absl::InvalidArgumentError(
          "the stream ended before RecognizeOptions; send options, then the STEP bytes"));
      return false;
    }
    if (state_ != State::kUploading) return false;
    if (options_.has_step_size_bytes() && step_.size() != options_.step_size_bytes()) {
      FinishLocked(absl::InvalidArgumentError(
          absl::StrCat("truncated upload: received ", step_.size(), " of ",
                       options_.step_size_bytes(), " STEP bytes announced in step_size_bytes")));
      return false;
    }
    return true;
  }

  absl::Status CancelReason() const {
    // The client's deadline reaches the server as a cancellation that can arrive a
    // little before the server's own reading of the deadline (propagation rounds it,
    // clocks differ): a cancel within 200 ms of the deadline is the deadline.
    if (absl::Now() + absl::Milliseconds(200) >= absl::FromChrono(context_->deadline())) {
      return absl::DeadlineExceededError("the client's deadline passed");
    }
    return absl::CancelledError("the client cancelled the call");
  }

  void FinishLocked(const absl::Status& status) {
    if (finished_) return;
    finished_ = true;
    state_ = State::kFinished;
    final_status_ = status;
    ticket_.reset();
    std::string().swap(step_);
    Finish(ToGrpcStatus(status));
  }

  void LogAndCount() {
    absl::Status status;
    {
      std::lock_guard<std::mutex> lock(mu_);
      // A cancelled call's status is what the client saw, not what we sent.
      status = cancelled_ ? cancel_reason_ : final_status_;
    }
    const double seconds = absl::ToDoubleSeconds(absl::Now() - started_);
    nlohmann::json stages = nlohmann::json::object();
    for (const auto& [stage, ms] : stats_.stage_ms) stages[stage] = ms;
    nlohmann::json fields = {{"call", call_},
                             {"request_id", request_id_},
                             {"peer", peer_},
                             {"bytes", bytes_},
                             {"solids", stats_.solids},
                             {"faces", stats_.faces},
                             {"stage_ms", stages},
                             {"total_ms", seconds * 1000.0},
                             {"status", CodeName(status.code())}};
    if (!status.ok()) fields["error"] = std::string(status.message());
    if (stats_.worker_pid > 0) fields["worker_pid"] = stats_.worker_pid;
    LogEvent(status.ok() ? spdlog::level::info : spdlog::level::warn, "recognize", fields);
    if (service_->metrics()) {
      service_->metrics()->CountRequest(CodeName(status.code()), seconds,
                                        static_cast<double>(bytes_));
    }
  }

  grpc::CallbackServerContext* const context_;
  ShellSegServiceImpl* const service_;
  const uint64_t call_;
  const absl::Time started_;
  const std::string peer_;

  std::mutex mu_;
  State state_ = State::kAwaitOptions;
  v1::RecognizeRequest request_;  // the read in flight (one at a time)
  v1::RecognizeOptions options_;
  std::string request_id_;
  std::unique_ptr<WorkerPool::Ticket> ticket_;
  std::string step_;
  uint64_t bytes_ = 0;
  std::shared_ptr<WorkerPool::Job> job_;
  // Responses waiting to be written; the front one is in flight while writing_.
  std::deque<v1::RecognizeResponse> pending_;
  bool writing_ = false;
  bool job_done_ = false;
  absl::Status job_status_;
  JobStats stats_;
  bool cancelled_ = false;
  absl::Status cancel_reason_;
  bool client_gone_ = false;
  bool finished_ = false;
  absl::Status final_status_;
};

}  // namespace

grpc::ServerBidiReactor<v1::RecognizeRequest, v1::RecognizeResponse>*
ShellSegServiceImpl::Recognize(grpc::CallbackServerContext* context) {
  return new RecognizeReactor(context, this);
}

}  // namespace shellseg
