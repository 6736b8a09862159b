#include "client/batch.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <thread>

#include "absl/flags/flag.h"
#include "absl/strings/ascii.h"
#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_split.h"
#include "absl/strings/strip.h"
#include "absl/time/clock.h"
#include "client/exit_codes.h"
#include "client/file_io.h"
#include "client/options.h"
#include "client/runner.h"

extern char** environ;

namespace shellseg::cli {
namespace {

namespace fs = std::filesystem;

// Face type names in proto enum order, for the CSV header.
constexpr const char* kFaceTypeColumns[] = {
    "TRANSITION", "INNER_WALL",   "INNER_STEP_WALL", "INNER_BOTTOM",     "INNER_PROTRUSION",
    "OUTER_WALL", "OUTER_BOTTOM", "FLANGE",          "OUTER_PROTRUSION", "THROUGH_HOLE"};

// A child past --deadline should have stopped itself; this much later it is killed
// (embedded OCCT can hang where the recognizer cannot poll the clock).
constexpr absl::Duration kKillGrace = absl::Seconds(10);
// Keep the tail of a child's stderr: its last line is the error to report.
constexpr size_t kMaxStderrBytes = 64 * 1024;

bool IsStepFileName(const fs::path& path) {
  const std::string ext = absl::AsciiStrToLower(path.extension().string());
  return ext == ".step" || ext == ".stp";
}

std::string CsvField(absl::string_view value) {
  if (value.find_first_of(",\"\n\r") == absl::string_view::npos) return std::string(value);
  std::string out = "\"";
  for (char c : value) {
    if (c == '"') out += '"';
    out += c;
  }
  out += '"';
  return out;
}

std::string LastLine(absl::string_view text) {
  std::vector<absl::string_view> lines =
      absl::StrSplit(text, absl::ByAnyChar("\r\n"), absl::SkipWhitespace());
  if (lines.empty()) return "";
  absl::string_view line = absl::StripAsciiWhitespace(lines.back());
  // Drop a leftover progress bar escape if a child ever drew one.
  absl::ConsumePrefix(&line, "\033[K");
  return std::string(line);
}

// Output names: <stem>.json, made unique within the batch (two dirs may both hold
// a part.step).
std::vector<std::string> JsonPaths(const std::vector<std::string>& inputs,
                                   const std::string& out_dir) {
  std::set<std::string> used;
  std::vector<std::string> paths;
  for (const std::string& input : inputs) {
    const std::string stem = fs::path(input).stem().string();
    std::string name = stem + ".json";
    for (int n = 2; used.count(name) > 0 || name == "summary.json"; ++n) {
      name = absl::StrCat(stem, "-", n, ".json");
    }
    used.insert(name);
    paths.push_back((fs::path(out_dir) / name).string());
  }
  return paths;
}

struct Child {
  size_t item = 0;
  pid_t pid = -1;
  int stderr_fd = -1;
  std::string stderr_text;
  absl::Time start;
  bool killed_for_deadline = false;
};

// Starts `shellseg recognize INPUT --json --out JSON ...` with its stderr on a pipe.
absl::StatusOr<Child> SpawnChild(const std::string& self, const BatchItem& item,
                                 const std::vector<std::string>& forwarded_flags) {
  std::vector<std::string> args = {self, "recognize", "--json",
                                   absl::StrCat("--out=", item.json_path), "--noprogress"};
  args.insert(args.end(), forwarded_flags.begin(), forwarded_flags.end());
  if (!item.request_id.empty()) args.push_back(absl::StrCat("--request_id=", item.request_id));
  args.push_back("--");
  args.push_back(item.input);
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0) {
    return absl::InternalError(absl::StrCat("pipe: ", std::strerror(errno)));
  }
  // Only our end is non-blocking: the child's writes to stderr must never fail.
  fcntl(fds[0], F_SETFL, fcntl(fds[0], F_GETFL) | O_NONBLOCK);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, fds[1], STDERR_FILENO);
  pid_t pid = -1;
  const int error = posix_spawn(&pid, self.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(fds[1]);
  if (error != 0) {
    close(fds[0]);
    return absl::InternalError(absl::StrCat("cannot start ", self, ": ", std::strerror(error)));
  }
  Child child;
  child.pid = pid;
  child.stderr_fd = fds[0];
  child.start = absl::Now();
  return child;
}

void FinishChild(Child& child, int wait_status, BatchItem& item) {
  item.wall_ms = absl::ToDoubleMilliseconds(absl::Now() - child.start);
  if (child.killed_for_deadline) {
    item.exit_code = kExitDeadline;
    item.error = "still running past --deadline; killed";
  } else if (WIFEXITED(wait_status)) {
    item.exit_code = WEXITSTATUS(wait_status);
    if (item.exit_code != kExitOk) {
      // "shellseg: error: <input>: <message>" -> "<message>": the row names the file.
      std::string line = LastLine(child.stderr_text);
      absl::string_view message = line;
      absl::ConsumePrefix(&message, "shellseg: error: ");
      absl::ConsumePrefix(&message, absl::StrCat(item.input, ": "));
      item.error = std::string(message);
    }
  } else if (WIFSIGNALED(wait_status)) {
    item.exit_code = kExitServerError;
    item.error = absl::StrCat("recognizer process died: signal ", WTERMSIG(wait_status), " (",
                              strsignal(WTERMSIG(wait_status)), ")");
  } else {
    item.exit_code = kExitOtherError;
    item.error = "recognizer process ended in an unknown way";
  }
}

// Runs every item, at most `concurrency` children at a time.
void RunChildren(const std::string& self, const std::vector<std::string>& forwarded_flags,
                 int concurrency, absl::Duration deadline, bool show_progress,
                 std::vector<BatchItem>& items) {
  std::vector<Child> running;
  size_t next = 0, done = 0, failed = 0;
  auto report = [&](const BatchItem& item) {
    ++done;
    if (show_progress) std::fputs("\r\033[K", stderr);
    if (item.exit_code != kExitOk) {
      ++failed;
      absl::FPrintF(stderr, "shellseg batch: FAILED %s: %s (exit %d, %s)\n", item.input, item.error,
                    item.exit_code, ExitCodeName(item.exit_code));
    }
    if (show_progress) {
      absl::FPrintF(stderr, "[%d/%d] done, %d failed", done, items.size(), failed);
      std::fflush(stderr);
    }
  };
  while (next < items.size() || !running.empty()) {
    while (static_cast<int>(running.size()) < concurrency && next < items.size()) {
      BatchItem& item = items[next];
      absl::StatusOr<Child> child = SpawnChild(self, item, forwarded_flags);
      if (child.ok()) {
        child->item = next;
        running.push_back(std::move(*child));
      } else {
        item.exit_code = kExitOtherError;
        item.error = std::string(child.status().message());
        report(item);
      }
      ++next;
    }
    std::vector<pollfd> fds;
    for (const Child& c : running) {
      if (c.stderr_fd >= 0) fds.push_back({c.stderr_fd, POLLIN, 0});
    }
    if (!fds.empty()) poll(fds.data(), fds.size(), 200);
    for (Child& c : running) {
      if (c.stderr_fd < 0) continue;
      char buffer[4096];
      const ssize_t got = read(c.stderr_fd, buffer, sizeof(buffer));
      if (got > 0) {
        c.stderr_text.append(buffer, got);
        if (c.stderr_text.size() > kMaxStderrBytes) {
          c.stderr_text.erase(0, c.stderr_text.size() - kMaxStderrBytes);
        }
      } else if (got == 0 || (errno != EAGAIN && errno != EINTR)) {
        close(c.stderr_fd);
        c.stderr_fd = -1;
      }
    }
    const absl::Time now = absl::Now();
    for (auto it = running.begin(); it != running.end();) {
      if (deadline != absl::InfiniteDuration() && !it->killed_for_deadline &&
          now - it->start > deadline + kKillGrace) {
        kill(it->pid, SIGKILL);
        it->killed_for_deadline = true;
      }
      int wait_status = 0;
      const pid_t reaped = it->stderr_fd < 0 ? waitpid(it->pid, &wait_status, 0)
                                             : waitpid(it->pid, &wait_status, WNOHANG);
      if (reaped == it->pid) {
        if (it->stderr_fd >= 0) {
          // The child is gone; whatever is left in the pipe is all there is.
          char buffer[4096];
          ssize_t got;
          while ((got = read(it->stderr_fd, buffer, sizeof(buffer))) > 0) {
            it->stderr_text.append(buffer, got);
          }
          close(it->stderr_fd);
        }
        FinishChild(*it, wait_status, items[it->item]);
        report(items[it->item]);
        it = running.erase(it);
      } else {
        ++it;
      }
    }
  }
  if (show_progress) std::fputs("\r\033[K", stderr);
}

struct CsvRow {
  int solid = -1;
  std::string solid_name;
  int faces = 0;
  std::vector<int> counts = std::vector<int>(std::size(kFaceTypeColumns), 0);
  std::string transition_type;
  double recognize_ms = 0;
};

// The rows of one part's JSON (see RenderJson). Errors if it does not parse.
absl::StatusOr<std::vector<CsvRow>> RowsFromJson(const std::string& json_path) {
  absl::StatusOr<std::string> text = ReadWholeFile(json_path);
  if (!text.ok()) return text.status();
  const nlohmann::json document = nlohmann::json::parse(*text, nullptr, /*allow_exceptions=*/false);
  if (document.is_discarded() || !document.contains("solids")) {
    return absl::DataLossError(absl::StrCat(json_path, " is not a shellseg result"));
  }
  std::vector<CsvRow> rows;
  for (const nlohmann::json& solid : document["solids"]) {
    const nlohmann::json& s = solid.value("summary", nlohmann::json::object());
    CsvRow row;
    row.solid = s.value("solid_index", -1);
    row.solid_name = s.value("solid_name", "");
    row.faces = s.value("face_count", 0);
    for (const nlohmann::json& c : s.value("face_type_counts", nlohmann::json::array())) {
      const std::string type = c.value("type", "");
      for (size_t i = 0; i < std::size(kFaceTypeColumns); ++i) {
        if (type == absl::StrCat("FACE_TYPE_", kFaceTypeColumns[i]))
          row.counts[i] += c.value("count", 0);
      }
    }
    const std::string transition_name = s.value("transition_type", "");
    absl::string_view transition = transition_name;
    absl::ConsumePrefix(&transition, "TRANSITION_TYPE_");
    row.transition_type = std::string(transition);
    for (const nlohmann::json& t : s.value("timings", nlohmann::json::array())) {
      row.recognize_ms += t.value("ms", 0.0);
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

std::string SummaryCsv(std::vector<BatchItem>& items) {
  std::string csv = "file,solid,solid_name,faces";
  for (const char* column : kFaceTypeColumns) absl::StrAppend(&csv, ",", column);
  absl::StrAppend(&csv, ",transition_type,recognize_ms,wall_ms,status,exit_code,error\n");
  for (BatchItem& item : items) {
    std::vector<CsvRow> rows;
    if (item.exit_code == kExitOk) {
      absl::StatusOr<std::vector<CsvRow>> parsed = RowsFromJson(item.json_path);
      if (parsed.ok()) {
        rows = std::move(*parsed);
      } else {
        item.exit_code = kExitOtherError;
        item.error = std::string(parsed.status().message());
      }
    }
    for (const CsvRow& row : rows) {
      absl::StrAppend(&csv, CsvField(item.input), ",", row.solid, ",", CsvField(row.solid_name),
                      ",", row.faces);
      for (int count : row.counts) absl::StrAppend(&csv, ",", count);
      absl::StrAppendFormat(&csv, ",%s,%.1f,%.1f,ok,0,\n", row.transition_type, row.recognize_ms,
                            item.wall_ms);
    }
    if (item.exit_code != kExitOk) {
      absl::StrAppend(&csv, CsvField(item.input), ",,,");
      for (size_t i = 0; i < std::size(kFaceTypeColumns); ++i) csv += ",";
      absl::StrAppendFormat(&csv, ",,,%.1f,%s,%d,%s\n", item.wall_ms, ExitCodeName(item.exit_code),
                            item.exit_code, CsvField(item.error));
    }
  }
  return csv;
}

absl::StatusOr<std::string> SelfExecutable() {
  std::error_code error;
  const fs::path self = fs::read_symlink("/proc/self/exe", error);
  if (error)
    return absl::InternalError(absl::StrCat("cannot find own executable: ", error.message()));
  return self.string();
}

}  // namespace

absl::StatusOr<std::vector<std::string>> ExpandBatchInputs(
    const std::vector<std::string>& arguments) {
  std::vector<std::string> inputs;
  for (const std::string& argument : arguments) {
    std::error_code error;
    if (!fs::is_directory(argument, error)) {
      inputs.push_back(argument);  // a missing file is reported as that part's failure
      continue;
    }
    std::vector<std::string> found;
    for (fs::directory_iterator it(argument, error), end; !error && it != end;
         it.increment(error)) {
      if (it->is_regular_file() && IsStepFileName(it->path())) found.push_back(it->path().string());
    }
    if (error) {
      return absl::InvalidArgumentError(
          absl::StrCat("cannot list directory ", argument, ": ", error.message()));
    }
    std::sort(found.begin(), found.end());
    inputs.insert(inputs.end(), found.begin(), found.end());
  }
  if (inputs.empty()) {
    return absl::InvalidArgumentError("batch: no input (name files, or directories with *.step)");
  }
  return inputs;
}

int BatchExitCode(const std::vector<BatchItem>& items, bool strict) {
  std::set<int> failure_codes;
  size_t ok = 0;
  for (const BatchItem& item : items) {
    if (item.exit_code == kExitOk) {
      ++ok;
    } else {
      failure_codes.insert(item.exit_code);
    }
  }
  if (ok == items.size()) return kExitOk;
  if (ok == 0) return failure_codes.size() == 1 ? *failure_codes.begin() : kExitBatchFailures;
  return strict ? kExitBatchFailures : kExitOk;
}

int RunBatch(const CommandLine& command_line) {
  const std::string out_dir = absl::GetFlag(FLAGS_out);
  if (out_dir.empty()) {
    absl::FPrintF(stderr, "shellseg: error: batch needs --out DIR\n");
    return kExitUsage;
  }
  absl::StatusOr<std::vector<std::string>> inputs = ExpandBatchInputs(command_line.positional);
  if (!inputs.ok()) {
    absl::FPrintF(stderr, "shellseg: error: %s\n", inputs.status().message());
    return kExitUsage;
  }
  // Checked once here so a bad parameter fails the batch at once, not per part.
  if (absl::StatusOr<v1::RecognizeOptions> options = OptionsFromFlags(); !options.ok()) {
    absl::FPrintF(stderr, "shellseg: error: %s\n", options.status().message());
    return kExitUsage;
  }
  std::error_code error;
  fs::create_directories(out_dir, error);
  if (error) {
    absl::FPrintF(stderr, "shellseg: error: cannot create %s: %s\n", out_dir, error.message());
    return kExitOtherError;
  }
  const std::string server = absl::GetFlag(FLAGS_server);
  if (!server.empty()) {
    // An unreachable server would fail every part the same way; say so once.
    RemoteConfig config;
    config.address = server;
    config.connect_timeout = absl::GetFlag(FLAGS_connect_timeout);
    if (const std::string ca = absl::GetFlag(FLAGS_tls_ca_cert); !ca.empty()) {
      absl::StatusOr<std::string> pem = ReadWholeFile(ca);
      if (!pem.ok()) {
        absl::FPrintF(stderr, "shellseg: error: --tls_ca_cert: %s\n", pem.status().message());
        return kExitUsage;
      }
      config.ca_cert_pem = *pem;
    }
    if (absl::StatusOr<std::shared_ptr<grpc::Channel>> channel = ConnectToServer(config);
        !channel.ok()) {
      absl::FPrintF(stderr, "shellseg: error: %s\n", channel.status().message());
      return kExitServerUnavailable;
    }
  }
  absl::StatusOr<std::string> self = SelfExecutable();
  if (!self.ok()) {
    absl::FPrintF(stderr, "shellseg: error: %s\n", self.status().message());
    return kExitOtherError;
  }

  std::vector<BatchItem> items;
  const std::vector<std::string> json_paths = JsonPaths(*inputs, out_dir);
  for (size_t i = 0; i < inputs->size(); ++i) {
    BatchItem item;
    item.input = (*inputs)[i];
    item.json_path = json_paths[i];
    items.push_back(std::move(item));
  }
  // Per-part ids derived from the user's, so each part is findable on its own;
  // without one, each child makes its own.
  if (const std::string id = absl::GetFlag(FLAGS_request_id); !id.empty()) {
    for (size_t i = 0; i < items.size(); ++i) items[i].request_id = absl::StrCat(id, "-", i);
  }
  std::vector<std::string> forwarded;
  for (const auto& [name, value] : command_line.given_flags) {
    if (IsBatchOnlyFlag(name) || name == "request_id") continue;
    forwarded.push_back(absl::StrCat("--", name, "=", value));
  }
  int concurrency = absl::GetFlag(FLAGS_concurrency);
  if (concurrency <= 0) concurrency = std::max(1u, std::thread::hardware_concurrency());
  const bool show_progress = absl::GetFlag(FLAGS_progress) && isatty(STDERR_FILENO) == 1;
  RunChildren(*self, forwarded, concurrency, absl::GetFlag(FLAGS_deadline), show_progress, items);

  const std::string csv_path = (fs::path(out_dir) / "summary.csv").string();
  const std::string csv = SummaryCsv(items);
  if (absl::Status s = WriteFileAtomically(csv_path, csv); !s.ok()) {
    absl::FPrintF(stderr, "shellseg: error: %s\n", s.message());
    return kExitOtherError;
  }
  size_t failed = 0;
  for (const BatchItem& item : items) failed += item.exit_code == kExitOk ? 0 : 1;
  absl::FPrintF(stderr, "shellseg batch: %d of %d parts ok, %d failed; results in %s\n",
                items.size() - failed, items.size(), failed, csv_path);
  return BatchExitCode(items, absl::GetFlag(FLAGS_strict));
}

}  // namespace shellseg::cli
