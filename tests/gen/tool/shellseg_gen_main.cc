// shellseg-gen: writes labeled thin-shell parts for the recognizer's tests and `shellseg eval`.
//   shellseg-gen --out DIR [--family NAME]... [--variants N] [--seed S]
// For every family x variant writes DIR/<name>.step and DIR/<name>.labels.json, prints
// one line per part (name, faces, ms) and exits non-zero if any part failed.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "absl/strings/numbers.h"
#include "tests/gen/generator.h"

namespace {

void Usage() {
  std::fprintf(stderr,
               "usage: shellseg-gen --out DIR [--family NAME]... [--variants N] [--seed S]\n"
               "families:");
  for (const std::string& f : shellseg::gen::FamilyNames()) std::fprintf(stderr, " %s", f.c_str());
  std::fprintf(stderr, "\n");
}

bool WriteFile(const std::filesystem::path& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return static_cast<bool>(out);
}

}  // namespace

int main(int argc, char** argv) {
  std::string out_dir;
  std::vector<std::string> families;
  int variants = 3;
  uint32_t seed = 1;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const bool has_value = i + 1 < argc;
    if (arg == "--out" && has_value) {
      out_dir = argv[++i];
    } else if (arg == "--family" && has_value) {
      families.push_back(argv[++i]);
    } else if (arg == "--variants" && has_value) {
      if (!absl::SimpleAtoi(argv[++i], &variants) || variants < 1) {
        std::fprintf(stderr, "--variants needs a positive integer\n");
        return 2;
      }
    } else if (arg == "--seed" && has_value) {
      if (!absl::SimpleAtoi(argv[++i], &seed)) {
        std::fprintf(stderr, "--seed needs a non-negative integer\n");
        return 2;
      }
    } else if (arg == "--help" || arg == "-h") {
      Usage();
      return 0;
    } else {
      std::fprintf(stderr, "unknown or incomplete argument: %s\n", arg.c_str());
      Usage();
      return 2;
    }
  }
  if (out_dir.empty()) {
    Usage();
    return 2;
  }
  if (families.empty()) families = shellseg::gen::FamilyNames();
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) {
    std::fprintf(stderr, "cannot create %s: %s\n", out_dir.c_str(), ec.message().c_str());
    return 1;
  }
  int failed = 0;
  for (const std::string& family : families) {
    for (int v = 0; v < variants; ++v) {
      const auto t0 = std::chrono::steady_clock::now();
      absl::StatusOr<shellseg::gen::LabeledPart> part = shellseg::gen::Generate(family, v, seed);
      const double ms =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
              .count();
      if (!part.ok()) {
        std::printf("FAIL %s-%d: %s\n", family.c_str(), v, part.status().ToString().c_str());
        ++failed;
        continue;
      }
      const std::filesystem::path base = std::filesystem::path(out_dir) / part->name;
      if (!WriteFile(base.string() + ".step", part->step) ||
          !WriteFile(base.string() + ".labels.json", shellseg::gen::LabelsToJson(*part))) {
        std::printf("FAIL %s: cannot write %s.*\n", part->name.c_str(), base.c_str());
        ++failed;
        continue;
      }
      std::printf("%-28s faces=%-5zu %8.1f ms\n", part->name.c_str(), part->faces.size(), ms);
    }
  }
  std::fflush(stdout);
  return failed == 0 ? 0 : 1;
}
