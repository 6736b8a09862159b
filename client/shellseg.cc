// shellseg: the command-line client. `recognize` runs one part (embedded or through
// shellseg-server), `batch` runs many. See `shellseg --help` and docs/CLI.md.
#include <cstdio>
#include <string>

#include "absl/flags/flag.h"
#include "absl/strings/str_format.h"
#include "absl/time/clock.h"
#include "client/batch.h"
#include "client/exit_codes.h"
#include "client/file_io.h"
#include "client/flags.h"
#include "client/options.h"
#include "client/progress_bar.h"
#include "client/render.h"
#include "client/runner.h"

namespace shellseg::cli {
namespace {

constexpr int64_t kMaxChunkSize = 4'000'000;  // under gRPC's 4 MiB message limit

int Fail(int code, absl::string_view message) {
  absl::FPrintF(stderr, "shellseg: error: %s\n", message);
  return code;
}

int RunRecognize(const CommandLine& command_line) {
  if (command_line.positional.size() != 1) {
    return Fail(kExitUsage, "recognize takes exactly one PART.step (see shellseg --help)");
  }
  const std::string& path = command_line.positional[0];
  absl::StatusOr<v1::RecognizeOptions> options = OptionsFromFlags();
  if (!options.ok()) return Fail(kExitUsage, options.status().message());
  const int64_t chunk_size = absl::GetFlag(FLAGS_chunk_size);
  if (chunk_size < 1 || chunk_size > kMaxChunkSize) {
    return Fail(kExitUsage, absl::StrFormat("--chunk_size %d is out of range [1, %d]", chunk_size,
                                            kMaxChunkSize));
  }
  const absl::Duration deadline_flag = absl::GetFlag(FLAGS_deadline);
  if (deadline_flag <= absl::ZeroDuration()) {
    return Fail(kExitUsage, "--deadline must be positive");
  }
  const absl::Time deadline = deadline_flag == absl::InfiniteDuration()
                                  ? absl::InfiniteFuture()
                                  : absl::Now() + deadline_flag;

  ProgressBar bar(absl::GetFlag(FLAGS_progress));
  ProgressFn progress;
  if (bar.enabled()) {
    progress = [&bar](int solid, absl::string_view stage, double fraction) {
      bar.Update(solid, stage, fraction);
    };
  }

  absl::StatusOr<PartResult> result;
  const std::string server = absl::GetFlag(FLAGS_server);
  if (server.empty()) {
    result = RecognizeEmbedded(path, *options, deadline, progress);
  } else {
    RemoteConfig config;
    config.address = server;
    config.connect_timeout = absl::GetFlag(FLAGS_connect_timeout);
    if (const std::string ca = absl::GetFlag(FLAGS_tls_ca_cert); !ca.empty()) {
      absl::StatusOr<std::string> pem = ReadWholeFile(ca);
      if (!pem.ok())
        return Fail(kExitUsage, absl::StrCat("--tls_ca_cert: ", pem.status().message()));
      config.ca_cert_pem = *pem;
    }
    // Check the input before connecting: a missing file is the user's to fix first.
    if (absl::StatusOr<InputFile> file = InputFile::Open(path); !file.ok()) {
      return Fail(ExitCodeForStatus(file.status()), file.status().message());
    }
    absl::StatusOr<std::shared_ptr<grpc::Channel>> channel = ConnectToServer(config);
    if (!channel.ok()) return Fail(kExitServerUnavailable, channel.status().message());
    result = RecognizeRemote(*channel, path, *options, static_cast<size_t>(chunk_size), deadline,
                             progress);
  }
  bar.Clear();
  if (!result.ok()) {
    return Fail(ExitCodeForStatus(result.status()),
                absl::StrCat(path, ": ", result.status().message()));
  }

  const std::string text = absl::GetFlag(FLAGS_json) ? RenderJson(*result) : RenderTable(*result);
  if (const std::string out = absl::GetFlag(FLAGS_out); !out.empty()) {
    if (absl::Status s = WriteFileAtomically(out, text); !s.ok()) {
      return Fail(kExitOtherError, s.message());
    }
  } else if (std::fwrite(text.data(), 1, text.size(), stdout) != text.size() ||
             std::fflush(stdout) != 0) {
    return Fail(kExitOtherError, "cannot write the result to stdout");
  }
  return kExitOk;
}

int Main(int argc, char** argv) {
  absl::StatusOr<CommandLine> command_line = ParseCommandLine(argc, argv);
  if (!command_line.ok()) return Fail(kExitUsage, command_line.status().message());
  if (command_line->help) {
    std::fputs(HelpText("shellseg").c_str(), stdout);
    return kExitOk;
  }
  if (command_line->version) {
    absl::PrintF("shellseg %s\n", SHELLSEG_VERSION);
    return kExitOk;
  }
  if (command_line->subcommand == "recognize") return RunRecognize(*command_line);
  if (command_line->subcommand == "batch") return RunBatch(*command_line);
  if (command_line->subcommand.empty()) {
    std::fputs(HelpText("shellseg").c_str(), stderr);
    return kExitUsage;
  }
  return Fail(kExitUsage, absl::StrCat("unknown command '", command_line->subcommand,
                                       "' (expected recognize or batch; see shellseg --help)"));
}

}  // namespace
}  // namespace shellseg::cli

int main(int argc, char** argv) { return shellseg::cli::Main(argc, argv); }
