#include "client/exit_codes.h"

namespace shellseg::cli {

absl::string_view ExitCodeTable() {
  return R"(Exit codes:
   0  ok: every requested solid was recognized
   1  other error (e.g. the output file cannot be written)
   2  usage: unknown flag, bad flag value, parameter out of range, missing argument
   3  input file missing or unreadable
   4  bad input: not STEP, truncated, no solid, or a --solids index the file lacks
   5  server unavailable (cannot connect, or it is shutting down)
   6  recognizer/server error (worker died, protocol violation, OCCT failure)
   7  deadline exceeded (--deadline, or the server's per-job limit)
   8  server refused the job: queue full or file over its size limit
   9  cancelled
  10  batch: --strict and a part failed, or every part failed for different reasons
      (when every part failed for the same reason, batch exits with that code))";
}

absl::string_view ExitCodeName(int code) {
  switch (code) {
    case kExitOk:
      return "ok";
    case kExitOtherError:
      return "error";
    case kExitUsage:
      return "usage";
    case kExitFileUnreadable:
      return "file_unreadable";
    case kExitBadInput:
      return "bad_input";
    case kExitServerUnavailable:
      return "server_unavailable";
    case kExitServerError:
      return "server_error";
    case kExitDeadline:
      return "deadline_exceeded";
    case kExitResourceExhausted:
      return "resource_exhausted";
    case kExitCancelled:
      return "cancelled";
    case kExitBatchFailures:
      return "batch_failures";
    default:
      return "error";
  }
}

int ExitCodeForStatus(const absl::Status& status) {
  switch (status.code()) {
    case absl::StatusCode::kOk:
      return kExitOk;
    case absl::StatusCode::kNotFound:
    case absl::StatusCode::kPermissionDenied:
      return kExitFileUnreadable;
    case absl::StatusCode::kInvalidArgument:
    case absl::StatusCode::kOutOfRange:
      return kExitBadInput;
    case absl::StatusCode::kUnavailable:
      return kExitServerUnavailable;
    case absl::StatusCode::kDeadlineExceeded:
      return kExitDeadline;
    case absl::StatusCode::kResourceExhausted:
      return kExitResourceExhausted;
    case absl::StatusCode::kCancelled:
      return kExitCancelled;
    default:
      return kExitServerError;
  }
}

}  // namespace shellseg::cli
