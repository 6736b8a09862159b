#include "client/flags.h"

#include <string_view>

#include "absl/flags/commandlineflag.h"
#include "absl/flags/flag.h"
#include "absl/flags/reflection.h"
#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_replace.h"
#include "absl/strings/str_split.h"
#include "client/exit_codes.h"
#include "core/params.h"

ABSL_FLAG(std::string, server, "",
          "HOST:PORT of a shellseg-server. Empty: run the recognizer in this process.");
ABSL_FLAG(std::string, tls_ca_cert, "",
          "PEM file with the CA certificate(s) that signed the server's TLS certificate; "
          "when set, --server is reached over TLS.");
ABSL_FLAG(absl::Duration, connect_timeout, absl::Seconds(10),
          "How long to wait for the connection to --server before giving up (exit 5).");
ABSL_FLAG(absl::Duration, deadline, absl::InfiniteDuration(),
          "Time limit for one part, e.g. 30s or 2m (exit 7 when it passes). "
          "Default: no limit.");
ABSL_FLAG(int64_t, chunk_size, 256 * 1024,
          "Bytes of STEP per request message sent to --server, 1 .. 4000000.");
ABSL_FLAG(std::string, request_id, "",
          "Id sent to the server to find this request in its log. Default: generated.");
ABSL_FLAG(std::vector<std::string>, solids, {},
          "Comma-separated solid indices to recognize, e.g. 0,2. Default: every solid.");
ABSL_FLAG(bool, json, false,
          "Print the result as JSON (summary and every face, proto3 JSON field names) "
          "instead of a table.");
ABSL_FLAG(std::string, out, "",
          "recognize: write the result to this file instead of stdout. "
          "batch: the output directory (required).");
ABSL_FLAG(bool, progress, true, "Show a progress bar on stderr when stderr is a terminal.");
ABSL_FLAG(int, concurrency, 0,
          "batch: parts processed at once. Default 0: the number of CPU cores.");
ABSL_FLAG(bool, strict, false,
          "batch: exit 10 if any part fails (default: only if every part fails).");

ABSL_FLAG(std::optional<double>, draft_angle_deg, std::nullopt,
          "epsilon, degrees [0, 30]: draft angle; splits Region I from Region II "
          "(paper 4.1.1).");
ABSL_FLAG(std::optional<double>, inclined_angle_deg, std::nullopt,
          "theta_t, degrees [0, 45]: inclination allowed for inner wall and bottom faces "
          "(paper 4.3.1).");
ABSL_FLAG(std::optional<double>, facing_down_angle_deg, std::nullopt,
          "degrees [90, 180]: theta_f above which a face counts as facing down "
          "(paper 4.1.1, 4.4).");
ABSL_FLAG(std::optional<double>, fillet_max_radius_mm, std::nullopt,
          "r_max, mm: largest fillet radius recognized as a blend (paper 5).");
ABSL_FLAG(std::optional<double>, hole_max_perimeter_mm, std::nullopt,
          "l_max, mm: largest perimeter recognized as a hole (paper 5).");
ABSL_FLAG(std::optional<double>, ridge_max_width_mm, std::nullopt,
          "d_w, mm: largest ridge width of the ridge transitions (paper 4.2.2).");
ABSL_FLAG(std::optional<std::string>, opening_direction, std::nullopt,
          "X,Y,Z: mold opening direction in part coordinates, non-zero (paper 4.1). "
          "Giving it turns --auto_opening_direction off unless that is given too.");
ABSL_FLAG(std::optional<double>, linear_deflection_rel, std::nullopt,
          "tessellation linear deflection as a fraction of the bounding-box diagonal "
          "[1e-5, 0.1].");
ABSL_FLAG(std::optional<double>, angular_deflection_deg, std::nullopt,
          "tessellation angular deflection, degrees [1, 90].");
ABSL_FLAG(std::optional<int>, samples_per_face, std::nullopt,
          "sample points per face for ray checks, majority vote [1, 64].");
ABSL_FLAG(std::optional<double>, smooth_angle_deg, std::nullopt,
          "degrees [0.01, 20]: normals closer than this along an edge meet smoothly (G1).");
ABSL_FLAG(std::optional<int>, edge_samples, std::nullopt,
          "points measured along each edge for convexity [1, 64].");
ABSL_FLAG(std::optional<bool>, auto_opening_direction, std::nullopt,
          "choose the mold opening direction from the part's shape (the axis its cavity "
          "opens towards). Unset: on, unless --opening_direction is given. With "
          "--opening_direction too, that direction is only the default of the choice; "
          "--noauto_opening_direction alone reads the part along +Z as given.");
ABSL_FLAG(std::optional<int>, opening_grid_lines, std::nullopt,
          "automatic opening direction: grid lines per candidate axis [16, 65536].");
ABSL_FLAG(std::optional<double>, opening_merge_angle_deg, std::nullopt,
          "automatic opening direction: candidate axes closer than this, degrees, are one "
          "[0, 30].");
ABSL_FLAG(std::optional<double>, opening_min_score, std::nullopt,
          "automatic opening direction: smallest cavity score that counts as a cavity; "
          "below it the default is kept with a warning [0, 1].");
ABSL_FLAG(std::optional<double>, opening_tie_margin, std::nullopt,
          "automatic opening direction: the default wins when its score is within this of "
          "the best [0, 1].");
ABSL_FLAG(std::optional<double>, opening_min_confidence, std::nullopt,
          "automatic opening direction: a choice below this confidence carries a warning "
          "[0, 1].");
ABSL_FLAG(std::optional<double>, gap_tilt_deg, std::nullopt,
          "degrees [0.1, 45]: a line that escapes sees out only through a gap in the part "
          "when, tilted this far either way, it meets the part both times (4.1.1, C2).");

namespace shellseg::cli {
namespace {

// Display order and grouping of --help; every flag defined above appears once.
struct FlagGroup {
  const char* title;
  std::vector<const char*> names;
};

const std::vector<FlagGroup>& FlagGroups() {
  static const auto* groups = new std::vector<FlagGroup>{
      {"Service", {"server", "tls_ca_cert", "connect_timeout", "chunk_size", "request_id"}},
      {"Job", {"solids", "deadline"}},
      {"Output", {"json", "out", "progress"}},
      {"batch", {"concurrency", "strict"}},
      {"Recognizer parameters (unset: the paper's default, core/params.h)",
       {"draft_angle_deg", "inclined_angle_deg", "facing_down_angle_deg", "fillet_max_radius_mm",
        "hole_max_perimeter_mm", "ridge_max_width_mm", "opening_direction", "linear_deflection_rel",
        "angular_deflection_deg", "samples_per_face", "smooth_angle_deg", "edge_samples",
        "auto_opening_direction", "opening_grid_lines", "opening_merge_angle_deg",
        "opening_min_score", "opening_tie_margin", "opening_min_confidence", "gap_tilt_deg"}},
  };
  return *groups;
}

bool IsOurFlag(const absl::CommandLineFlag& flag) {
  return absl::EndsWith(flag.Filename(), "client/flags.cc");
}

// Plain and tri-state (unset / true / false) booleans: both take --name alone for
// true and --noname for false.
bool IsBooleanFlag(const absl::CommandLineFlag& flag) {
  return flag.IsOfType<bool>() || flag.IsOfType<std::optional<bool>>();
}

// The default a recognizer-parameter flag stands for, taken from core/params.h so
// that --help never disagrees with the code.
std::string ParamDefault(absl::string_view name) {
  const Params p;
  if (name == "draft_angle_deg") return absl::StrCat(p.draft_angle_deg);
  if (name == "inclined_angle_deg") return absl::StrCat(p.inclined_angle_deg);
  if (name == "facing_down_angle_deg") return absl::StrCat(p.facing_down_angle_deg);
  if (name == "fillet_max_radius_mm") return absl::StrCat(p.fillet_max_radius_mm);
  if (name == "hole_max_perimeter_mm") return absl::StrCat(p.hole_max_perimeter_mm);
  if (name == "ridge_max_width_mm") return absl::StrCat(p.ridge_max_width_mm);
  if (name == "opening_direction") {
    const Vec3& d = p.opening_direction;
    return absl::StrCat(d.x, ",", d.y, ",", d.z);
  }
  if (name == "linear_deflection_rel") return absl::StrCat(p.linear_deflection_rel);
  if (name == "angular_deflection_deg") return absl::StrCat(p.angular_deflection_deg);
  if (name == "samples_per_face") return absl::StrCat(p.samples_per_face);
  if (name == "smooth_angle_deg") return absl::StrCat(p.smooth_angle_deg);
  if (name == "edge_samples") return absl::StrCat(p.edge_samples);
  // Not p.auto_opening_direction: over the wire, unset depends on --opening_direction.
  if (name == "auto_opening_direction") return "on unless --opening_direction is given";
  if (name == "opening_grid_lines") return absl::StrCat(p.opening_grid_lines);
  if (name == "opening_merge_angle_deg") return absl::StrCat(p.opening_merge_angle_deg);
  if (name == "opening_min_score") return absl::StrCat(p.opening_min_score);
  if (name == "opening_tie_margin") return absl::StrCat(p.opening_tie_margin);
  if (name == "opening_min_confidence") return absl::StrCat(p.opening_min_confidence);
  if (name == "gap_tilt_deg") return absl::StrCat(p.gap_tilt_deg);
  return "";
}

std::string DisplayDefault(const absl::CommandLineFlag& flag) {
  if (std::string d = ParamDefault(flag.Name()); !d.empty()) return d;
  std::string d = flag.DefaultValue();
  if (d == "inf") return "none";
  return d.empty() ? "\"\"" : d;
}

// Word-wraps `text` to `width` columns, each line indented by `indent`.
std::string Wrap(absl::string_view text, int indent, int width) {
  std::string out, line;
  for (absl::string_view word : absl::StrSplit(text, ' ', absl::SkipEmpty())) {
    if (!line.empty() && static_cast<int>(indent + line.size() + 1 + word.size()) > width) {
      absl::StrAppend(&out, std::string(indent, ' '), line, "\n");
      line.clear();
    }
    absl::StrAppend(&line, line.empty() ? "" : " ", word);
  }
  if (!line.empty()) absl::StrAppend(&out, std::string(indent, ' '), line, "\n");
  return out;
}

}  // namespace

bool IsBatchOnlyFlag(absl::string_view name) {
  return name == "out" || name == "concurrency" || name == "strict" || name == "json" ||
         name == "progress";
}

absl::StatusOr<CommandLine> ParseCommandLine(int argc, const char* const* argv) {
  CommandLine cl;
  cl.program = argc > 0 ? argv[0] : "shellseg";
  bool only_positional = false;
  for (int i = 1; i < argc; ++i) {
    const absl::string_view arg = argv[i];
    if (only_positional || arg.size() < 2 || arg[0] != '-') {
      if (cl.subcommand.empty() && !only_positional) {
        cl.subcommand = std::string(arg);
      } else {
        cl.positional.emplace_back(arg);
      }
      continue;
    }
    if (arg == "--") {
      only_positional = true;
      continue;
    }
    if (arg == "-h") {
      cl.help = true;
      continue;
    }
    // Accept both --name and -name, like abseil.
    absl::string_view body = arg.substr(arg[1] == '-' ? 2 : 1);
    absl::string_view name_part = body;
    std::optional<absl::string_view> value;
    if (const size_t eq = body.find('='); eq != absl::string_view::npos) {
      name_part = body.substr(0, eq);
      value = body.substr(eq + 1);
    }
    std::string name = absl::StrReplaceAll(name_part, {{"-", "_"}});
    if (name == "help" || name == "helpfull" || name == "helpshort") {
      cl.help = true;
      continue;
    }
    if (name == "version") {
      cl.version = true;
      continue;
    }
    absl::CommandLineFlag* flag = absl::FindCommandLineFlag(name);
    bool negated = false;
    if ((flag == nullptr || !IsOurFlag(*flag)) && absl::StartsWith(name, "no")) {
      absl::CommandLineFlag* positive = absl::FindCommandLineFlag(name.substr(2));
      if (positive != nullptr && IsOurFlag(*positive) && IsBooleanFlag(*positive)) {
        flag = positive;
        negated = true;
        name = name.substr(2);
      }
    }
    if (flag == nullptr || !IsOurFlag(*flag)) {
      return absl::InvalidArgumentError(
          absl::StrCat("unknown flag ", arg, " (see ", cl.program, " --help)"));
    }
    std::string text;
    if (negated) {
      if (value.has_value()) {
        return absl::InvalidArgumentError(
            absl::StrCat("flag --no", name, " takes no value: ", arg));
      }
      text = "false";
    } else if (value.has_value()) {
      text = std::string(*value);
    } else if (IsBooleanFlag(*flag)) {
      text = "true";
    } else if (i + 1 < argc) {
      text = argv[++i];
    } else {
      return absl::InvalidArgumentError(absl::StrCat("flag --", name, " needs a value"));
    }
    std::string error;
    if (!flag->ParseFrom(text, &error)) {
      return absl::InvalidArgumentError(
          absl::StrCat("bad value for --", name, ": '", text, "': ", error));
    }
    cl.given_flags.emplace_back(name, text);
  }
  return cl;
}

std::string HelpText(absl::string_view program) {
  std::string out = absl::StrCat(
      "shellseg: recognize the inner and outer faces of injection-molded thin-shell parts\n"
      "(Lai et al., sections 3 and 4).\n\n"
      "Usage:\n"
      "  ",
      program,
      " recognize PART.step [flags]\n"
      "      Recognize every face of the part's solids; print a table, or JSON with --json.\n"
      "      In this process by default; with --server HOST:PORT through shellseg-server.\n"
      "  ",
      program,
      " batch DIR|FILES... --out DIR [flags]\n"
      "      Recognize many parts (*.step, *.stp in DIR), --concurrency at a time, each in\n"
      "      its own process: DIR/<part>.json per part plus DIR/summary.csv. A failed part\n"
      "      is listed in summary.csv and on stderr and does not stop the batch.\n\n"
      "Flags ('-' and '_' are interchangeable in names; --noFLAG turns a boolean off):\n");
  for (const FlagGroup& group : FlagGroups()) {
    absl::StrAppend(&out, "\n  ", group.title, ":\n");
    for (const char* name : group.names) {
      const absl::CommandLineFlag* flag = absl::FindCommandLineFlag(name);
      if (flag == nullptr) continue;
      absl::StrAppendFormat(&out, "    --%s (default %s)\n%s", name, DisplayDefault(*flag),
                            Wrap(flag->Help(), 8, 88));
    }
  }
  absl::StrAppend(&out, "\n", ExitCodeTable(), "\n");
  return out;
}

}  // namespace shellseg::cli
