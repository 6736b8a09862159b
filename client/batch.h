// `shellseg batch`: many parts, each recognized by a child `shellseg recognize`
// process, at most --concurrency at a time.
//
// Why processes rather than threads: OCCT 7.6's STEP reader is not re-entrant
// (core/step_loader.h serializes it), so threads could not read parts in parallel
// in embedded mode, and a malformed file that crashes or hangs OCCT would take
// the whole batch down. A child per part runs in parallel, fails alone, and is
// reported with its exit code (or the signal that killed it). The same path
// serves --server runs, where the child is a thin gRPC client.
#ifndef SHELLSEG_CLIENT_BATCH_H_
#define SHELLSEG_CLIENT_BATCH_H_

#include <string>
#include <vector>

#include "client/flags.h"

namespace shellseg::cli {

// One input of the batch and what became of it.
struct BatchItem {
  std::string input;       // path as found
  std::string json_path;   // OUT/<stem>.json
  std::string request_id;  // sent to the server; empty: the child makes one
  int exit_code = -1;      // the child's exit code (kExitServerError if it crashed)
  std::string error;       // the child's last error line, or how it died
  double wall_ms = 0;      // the child's wall-clock time
};

// Files named on the command line, and the *.step / *.stp files (any case) of
// directories named there, in order, directories' files sorted by name.
// Errors: InvalidArgument if a directory cannot be listed or nothing is left.
absl::StatusOr<std::vector<std::string>> ExpandBatchInputs(
    const std::vector<std::string>& arguments);

// The batch's exit code from its items (see ExitCodeTable()).
int BatchExitCode(const std::vector<BatchItem>& items, bool strict);

// Runs the batch described by `command_line` and returns the process exit code.
int RunBatch(const CommandLine& command_line);

}  // namespace shellseg::cli

#endif  // SHELLSEG_CLIENT_BATCH_H_
