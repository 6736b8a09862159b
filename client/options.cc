#include "client/options.h"

#include <unistd.h>

#include <string>
#include <vector>

#include "absl/flags/flag.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"
#include "absl/strings/strip.h"
#include "absl/time/clock.h"
#include "client/flags.h"
#include "proto/convert.h"

namespace shellseg::cli {

std::string DefaultRequestId() {
  char host[64] = {0};
  if (gethostname(host, sizeof(host) - 1) != 0) host[0] = '\0';
  return absl::StrCat("shellseg-cli-", host, "-", getpid(), "-", absl::ToUnixMillis(absl::Now()));
}

absl::StatusOr<v1::RecognizeOptions> OptionsFromFlags() {
  v1::RecognizeOptions options;
  const std::string request_id = absl::GetFlag(FLAGS_request_id);
  options.set_request_id(request_id.empty() ? DefaultRequestId() : request_id);

  for (const std::string& entry : absl::GetFlag(FLAGS_solids)) {
    int index = -1;
    if (!absl::SimpleAtoi(absl::StripAsciiWhitespace(entry), &index) || index < 0) {
      return absl::InvalidArgumentError(
          absl::StrCat("--solids: '", entry, "' is not a solid index (0, 1, ...)"));
    }
    options.add_solids(index);
  }

  if (const auto direction = absl::GetFlag(FLAGS_opening_direction); direction.has_value()) {
    const std::vector<std::string> parts = absl::StrSplit(*direction, ',');
    double xyz[3];
    bool ok = parts.size() == 3;
    for (size_t i = 0; ok && i < 3; ++i) {
      ok = absl::SimpleAtod(absl::StripAsciiWhitespace(parts[i]), &xyz[i]);
    }
    if (!ok) {
      return absl::InvalidArgumentError(
          absl::StrCat("--opening_direction: '", *direction, "' is not three numbers X,Y,Z"));
    }
    options.mutable_opening_direction()->set_x(xyz[0]);
    options.mutable_opening_direction()->set_y(xyz[1]);
    options.mutable_opening_direction()->set_z(xyz[2]);
  }

#define SHELLSEG_SET_IF_GIVEN(field)                                      \
  if (const auto value = absl::GetFlag(FLAGS_##field); value.has_value()) \
  options.set_##field(*value)
  SHELLSEG_SET_IF_GIVEN(draft_angle_deg);
  SHELLSEG_SET_IF_GIVEN(inclined_angle_deg);
  SHELLSEG_SET_IF_GIVEN(facing_down_angle_deg);
  SHELLSEG_SET_IF_GIVEN(fillet_max_radius_mm);
  SHELLSEG_SET_IF_GIVEN(hole_max_perimeter_mm);
  SHELLSEG_SET_IF_GIVEN(ridge_max_width_mm);
  SHELLSEG_SET_IF_GIVEN(linear_deflection_rel);
  SHELLSEG_SET_IF_GIVEN(angular_deflection_deg);
  SHELLSEG_SET_IF_GIVEN(samples_per_face);
  SHELLSEG_SET_IF_GIVEN(smooth_angle_deg);
  SHELLSEG_SET_IF_GIVEN(edge_samples);
  // Left unset when not given: the server then applies the rule of the .proto (on
  // unless opening_direction is set), the same rule the embedded run applies.
  SHELLSEG_SET_IF_GIVEN(auto_opening_direction);
  SHELLSEG_SET_IF_GIVEN(opening_grid_lines);
  SHELLSEG_SET_IF_GIVEN(opening_merge_angle_deg);
  SHELLSEG_SET_IF_GIVEN(opening_min_score);
  SHELLSEG_SET_IF_GIVEN(opening_tie_margin);
  SHELLSEG_SET_IF_GIVEN(opening_min_confidence);
  SHELLSEG_SET_IF_GIVEN(gap_tilt_deg);
#undef SHELLSEG_SET_IF_GIVEN

  // The server's own validation, run here too so that a bad parameter is a usage
  // error before any byte is sent.
  if (absl::StatusOr<Params> params = ParamsFromOptions(options); !params.ok()) {
    return params.status();
  }
  return options;
}

}  // namespace shellseg::cli
