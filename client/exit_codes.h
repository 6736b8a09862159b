// Process exit codes of `shellseg`, one per class of failure, so that scripts can
// tell "fix your input" from "retry later" from "report a bug". The table is printed
// by `shellseg --help` and documented in docs/CLI.md; keep the three in step.
#ifndef SHELLSEG_CLIENT_EXIT_CODES_H_
#define SHELLSEG_CLIENT_EXIT_CODES_H_

#include "absl/status/status.h"
#include "absl/strings/string_view.h"

namespace shellseg::cli {

enum ExitCode : int {
  kExitOk = 0,
  // Anything not covered below: an output file that cannot be written, a bug.
  kExitOtherError = 1,
  // Bad command line: unknown flag, malformed flag value, recognizer parameter out
  // of range, missing or extra arguments, unknown subcommand.
  kExitUsage = 2,
  // The input file does not exist or cannot be read.
  kExitFileUnreadable = 3,
  // The input is not a usable STEP part: not STEP, truncated, no solid, or a
  // --solids index the file does not have (INVALID_ARGUMENT from the service).
  kExitBadInput = 4,
  // The service cannot be reached (connection refused, timed out, shutting down).
  kExitServerUnavailable = 5,
  // The recognizer failed on the input: INTERNAL (a worker died) or another
  // unexpected status from the service, a reply that breaks the protocol, or an
  // OCCT failure in embedded mode.
  kExitServerError = 6,
  // --deadline passed before the result was complete (or the server's own limit).
  kExitDeadline = 7,
  // The service refused the job: its queue is full or the file exceeds its size
  // limit (RESOURCE_EXHAUSTED). Retrying later may help for the former.
  kExitResourceExhausted = 8,
  // The job was cancelled (CANCELLED), e.g. the server was stopped mid-job.
  kExitCancelled = 9,
  // batch only: parts failed (see `shellseg batch` in --help for the rule).
  kExitBatchFailures = 10,
};

// Human-readable table of the codes above, for --help.
absl::string_view ExitCodeTable();

// Short lower-case name of the class, used in summary.csv's status column.
absl::string_view ExitCodeName(int code);

// The exit code for a failed run, from the status that describes it. NOT_FOUND and
// PERMISSION_DENIED mean the CLI could not read its input file (the remote client
// never passes those codes through from the service; see remote_runner.cc).
int ExitCodeForStatus(const absl::Status& status);

}  // namespace shellseg::cli

#endif  // SHELLSEG_CLIENT_EXIT_CODES_H_
