// The request a run sends (or, embedded, applies): RecognizeOptions built from the
// command-line flags. Only parameters given on the command line are set, so that
// unset ones mean the paper's default on whichever side runs the recognizer.
#ifndef SHELLSEG_CLIENT_OPTIONS_H_
#define SHELLSEG_CLIENT_OPTIONS_H_

#include "absl/status/statusor.h"
#include "shellseg/v1/shellseg.pb.h"

namespace shellseg::cli {

// Errors (InvalidArgument, exit code 2): a --solids entry that is not a
// non-negative integer, an --opening_direction that is not three numbers, or a
// parameter that ParamsFromOptions (proto/convert.h, the server's own check)
// rejects.
absl::StatusOr<v1::RecognizeOptions> OptionsFromFlags();

// A request id unique enough to find one run in the server's log:
// "shellseg-cli-<host>-<pid>-<unix ms>".
std::string DefaultRequestId();

}  // namespace shellseg::cli

#endif  // SHELLSEG_CLIENT_OPTIONS_H_
