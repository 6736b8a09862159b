// Command-line flags of `shellseg` (abseil flags) and the parser that applies them.
//
// The parser is ours rather than absl::ParseCommandLine so that a bad flag exits
// with the documented usage code (abseil exits 1) and so that `--chunk-size` and
// `--chunk_size` both work (abseil names cannot hold '-'). It sets flags through
// abseil's public reflection API (absl::CommandLineFlag::ParseFrom).
#ifndef SHELLSEG_CLIENT_FLAGS_H_
#define SHELLSEG_CLIENT_FLAGS_H_

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "absl/flags/declare.h"
#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"
#include "absl/time/time.h"

// Transport and output.
ABSL_DECLARE_FLAG(std::string, server);
ABSL_DECLARE_FLAG(std::string, tls_ca_cert);
ABSL_DECLARE_FLAG(absl::Duration, connect_timeout);
ABSL_DECLARE_FLAG(absl::Duration, deadline);
ABSL_DECLARE_FLAG(int64_t, chunk_size);
ABSL_DECLARE_FLAG(std::string, request_id);
ABSL_DECLARE_FLAG(std::vector<std::string>, solids);
ABSL_DECLARE_FLAG(bool, json);
ABSL_DECLARE_FLAG(std::string, out);
ABSL_DECLARE_FLAG(bool, progress);
// batch.
ABSL_DECLARE_FLAG(int, concurrency);
ABSL_DECLARE_FLAG(bool, strict);
// Recognizer parameters (core/params.h); unset means the paper's default.
ABSL_DECLARE_FLAG(std::optional<double>, draft_angle_deg);
ABSL_DECLARE_FLAG(std::optional<double>, inclined_angle_deg);
ABSL_DECLARE_FLAG(std::optional<double>, facing_down_angle_deg);
ABSL_DECLARE_FLAG(std::optional<double>, fillet_max_radius_mm);
ABSL_DECLARE_FLAG(std::optional<double>, hole_max_perimeter_mm);
ABSL_DECLARE_FLAG(std::optional<double>, ridge_max_width_mm);
ABSL_DECLARE_FLAG(std::optional<std::string>, opening_direction);
ABSL_DECLARE_FLAG(std::optional<double>, linear_deflection_rel);
ABSL_DECLARE_FLAG(std::optional<double>, angular_deflection_deg);
ABSL_DECLARE_FLAG(std::optional<int>, samples_per_face);
ABSL_DECLARE_FLAG(std::optional<double>, smooth_angle_deg);
ABSL_DECLARE_FLAG(std::optional<int>, edge_samples);
// Automatic mold opening direction (core/opening_direction.h). Tri-state: unset means
// on unless --opening_direction is given (the rule of RecognizeOptions).
ABSL_DECLARE_FLAG(std::optional<bool>, auto_opening_direction);
ABSL_DECLARE_FLAG(std::optional<int>, opening_grid_lines);
ABSL_DECLARE_FLAG(std::optional<double>, opening_merge_angle_deg);
ABSL_DECLARE_FLAG(std::optional<double>, opening_min_score);
ABSL_DECLARE_FLAG(std::optional<double>, opening_tie_margin);
ABSL_DECLARE_FLAG(std::optional<double>, opening_min_confidence);
ABSL_DECLARE_FLAG(std::optional<double>, gap_tilt_deg);

namespace shellseg::cli {

struct CommandLine {
  std::string program;                  // argv[0]
  std::string subcommand;               // "recognize", "batch", or empty
  std::vector<std::string> positional;  // arguments after the subcommand
  // Flags as given, in order, with normalized names ('-' -> '_') and the text
  // value that was applied; batch forwards these to its per-part runs.
  std::vector<std::pair<std::string, std::string>> given_flags;
  bool help = false;
  bool version = false;
};

// Parses argv and sets the flags. InvalidArgument names the offending argument
// (unknown flag, missing value, value that does not parse).
absl::StatusOr<CommandLine> ParseCommandLine(int argc, const char* const* argv);

// The text printed by --help: usage, subcommands, every flag with its default,
// and the exit codes.
std::string HelpText(absl::string_view program);

// True for flags that only batch reads; batch does not forward them to the
// per-part runs.
bool IsBatchOnlyFlag(absl::string_view name);

}  // namespace shellseg::cli

#endif  // SHELLSEG_CLIENT_FLAGS_H_
