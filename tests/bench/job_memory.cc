// shellseg-bench-job FILE.step: one recognition job (LoadStep + Recognize of every
// solid) in a fresh process, as a server worker runs it, and its memory: VmRSS before
// the job (the loaded libraries), VmHWM after it (the process's peak resident set,
// the figure a container limit sees) and getrusage's ru_maxrss. Prints one JSON line.
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "core/params.h"
#include "core/recognition.h"
#include "core/step_loader.h"

namespace {

// A "VmXXX:   1234 kB" line of /proc/self/status, in kB (-1 if missing).
long StatusKb(const std::string& key) {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind(key + ":", 0) == 0) return std::stol(line.substr(key.size() + 1));
  }
  return -1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: shellseg-bench-job FILE.step\n";
    return 2;
  }
  std::ifstream in(argv[1], std::ios::binary);
  if (!in.is_open()) {
    std::cerr << "shellseg-bench-job: cannot open " << argv[1] << "\n";
    return 1;
  }
  std::ostringstream contents;
  contents << in.rdbuf();
  const std::string step = contents.str();
  shellseg::InitStepReaderOnce();
  const long rss_before_kb = StatusKb("VmRSS");

  const auto t0 = std::chrono::steady_clock::now();
  absl::StatusOr<shellseg::LoadedStep> loaded = shellseg::LoadStep(step);
  if (!loaded.ok()) {
    std::cerr << "shellseg-bench-job: " << loaded.status() << "\n";
    return 1;
  }
  int faces = 0;
  for (const shellseg::Part& part : loaded->parts) {
    absl::StatusOr<shellseg::Recognition> result =
        shellseg::Recognize(part, shellseg::Params{});
    if (!result.ok()) {
      std::cerr << "shellseg-bench-job: solid " << part.solid_index << ": " << result.status()
                << "\n";
      return 1;
    }
    faces += result->face_count;
  }
  const double wall_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  std::printf(
      "{\"file\": \"%s\", \"solids\": %zu, \"faces\": %d, \"step_bytes\": %zu, "
      "\"wall_ms\": %.1f, \"rss_before_kb\": %ld, \"vmhwm_kb\": %ld, \"maxrss_kb\": %ld}\n",
      argv[1], loaded->parts.size(), faces, step.size(), wall_ms, rss_before_kb,
      StatusKb("VmHWM"), usage.ru_maxrss);
  return 0;
}
