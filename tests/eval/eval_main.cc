// shellseg-eval: runs the recognizer over generated labeled parts (and the real
// corpus) and writes the accuracy report, docs/ACCURACY.md.
#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>

#include "absl/flags/flag.h"
#include "absl/flags/parse.h"
#include "absl/flags/usage.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "absl/strings/str_join.h"
#include "absl/strings/str_split.h"
#include "core/recognition.h"
#include "core/step_loader.h"
#include "tests/eval/accuracy.h"
#include "tests/eval/part_source.h"
#include "tests/gen/dialect.h"
#include "tests/gen/generator.h"

ABSL_FLAG(std::string, families, "all", "comma-separated generator families, or 'all'");
ABSL_FLAG(int, variants, 4, "variants per family");
ABSL_FLAG(uint32_t, seed, 1, "generator seed");
ABSL_FLAG(std::string, corpus, "", "directory with MANIFEST.tsv of real STEP parts to run");
ABSL_FLAG(std::string, out, "", "write the markdown report here (default: stdout)");
ABSL_FLAG(std::string, dialect, "native",
          "CAD-exporter dialect the generated parts are re-expressed in before their STEP "
          "round trip (tests/gen/dialect.h): native, nurbs, split_closed, split_large");
ABSL_FLAG(double, scale, 1.0,
          "scale every generated part by this factor (STEP round trip after) and the "
          "length thresholds r_max, l_max, d_w with it: a size-invariance check");
ABSL_FLAG(bool, verbose, false, "print every mismatching face");

namespace shellseg {
namespace {

double Ms(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
      .count();
}

std::string CorpusSection(const std::string& dir, int* errors) {
  std::string md =
      "\n## Real parts (../shared/corpus/real)\n\nNo labels: the mold opening direction "
      "the part was read along (chosen automatically, in the file's coordinates) and its "
      "confidence (`kept`: not chosen, the default +Z kept because the part showed no "
      "clear cavity), face counts per type, transition and outer types, time (STEP read "
      "excluded, recognition including tessellation and the direction choice). `sum ok` "
      "checks that the counts add up to the face count.\n\n"
      "| File | Solid | Faces | opening dir | confidence | TRANS | IW | ISW | IB | IP | OW | "
      "OB | FL | OP | TH | Transition | Bottom | Wall | Groups | Holes | Fillets | sum ok | "
      "ms |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"
      "---|---|\n";
  std::ifstream manifest(dir + "/MANIFEST.tsv");
  std::string line;
  std::getline(manifest, line);
  while (std::getline(manifest, line)) {
    const std::string file = line.substr(0, line.find('\t'));
    std::ifstream in(dir + "/" + file, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    auto loaded = LoadStep(ss.str());
    if (!loaded.ok()) {
      ++*errors;
      absl::StrAppend(&md, "| ", file, " | - | load error: ", loaded.status().ToString(),
                      " |\n");
      continue;
    }
    for (const Part& part : loaded->parts) {
      const auto t0 = std::chrono::steady_clock::now();
      auto r = Recognize(part, Params{});
      const double ms = Ms(t0);
      if (!r.ok()) {
        ++*errors;
        absl::StrAppend(&md, "| ", file, " | ", part.solid_index, " | ", part.face_count,
                        " | error: ", r.status().ToString(), " |\n");
        continue;
      }
      const std::vector<int> c = r->CountsByType();
      int sum = 0;
      for (int v : c) sum += v;
      absl::StrAppend(&md, "| ", file, " | ", part.solid_index, " | ", r->face_count, " | ",
                      eval::OpeningDirectionCell(*r), " | ", eval::OpeningConfidenceCell(*r),
                      " | ", absl::StrJoin(c, " | "), " | ", std::string(TransitionTypeName(r->transition)), " | ",
                      std::string(ConcavityTypeName(r->outer_bottom)), " | ",
                      std::string(ConcavityTypeName(r->outer_wall)), " | ", r->protrusion_groups.size(),
                      " | ", r->holes.size(), " | ", r->fillets.size(), " | ",
                      sum == r->face_count ? "yes" : "**NO**", " | ",
                      absl::StrFormat("%.1f", ms), " |\n");
      if (sum != r->face_count) ++*errors;
      std::cerr << file << " solid " << part.solid_index << ": " << r->face_count
                << " faces, opening " << eval::OpeningDirectionCell(*r) << " ("
                << eval::OpeningConfidenceCell(*r) << "), " << ms << " ms\n";
    }
  }
  return md;
}

int Main() {
  gen::Dialect dialect = gen::Dialect::kNative;
  if (!gen::ParseDialect(absl::GetFlag(FLAGS_dialect), &dialect)) {
    std::cerr << "unknown --dialect " << absl::GetFlag(FLAGS_dialect) << "\n";
    return 2;
  }
  const double scale = absl::GetFlag(FLAGS_scale);
  if (!(scale > 0) || !std::isfinite(scale)) {
    std::cerr << "--scale must be a positive number\n";
    return 2;
  }
  std::vector<std::string> families;
  if (absl::GetFlag(FLAGS_families) == "all") {
    families = gen::FamilyNames();
  } else {
    families = absl::StrSplit(absl::GetFlag(FLAGS_families), ',', absl::SkipEmpty());
  }
  std::vector<eval::PartScore> scores;
  int errors = 0;
  for (const std::string& family : families) {
    for (int v = 0; v < absl::GetFlag(FLAGS_variants); ++v) {
      auto part = gen::GenerateInDialect(family, v, absl::GetFlag(FLAGS_seed), dialect);
      if (part.ok() && scale != 1) part = eval::ScaledPart(*part, scale);
      if (!part.ok()) {
        std::cerr << family << "-" << v << ": generator failed: " << part.status() << "\n";
        ++errors;
        continue;
      }
      const auto t0 = std::chrono::steady_clock::now();
      auto r = Recognize(part->part, eval::ScaledParams(Params{}, scale));
      const double ms = Ms(t0);
      if (!r.ok()) {
        std::cerr << part->name << ": recognizer failed: " << r.status() << "\n";
        ++errors;
        continue;
      }
      eval::PartScore s = eval::ScorePart(*part, *r, ms);
      std::cerr << absl::StrFormat("%-28s %5d faces %6.2f%% %s %7.1f ms\n", s.name, s.faces,
                                   s.SuccessRate(), s.transition_ok ? "" : "TRANSITION",
                                   s.ms);
      if (absl::GetFlag(FLAGS_verbose)) {
        for (const std::string& m : s.mismatches) std::cerr << "    " << m << "\n";
        if (!s.transition_ok) {
          std::cerr << "    transition: got " << TransitionTypeName(s.got_transition)
                    << " expected " << TransitionTypeName(s.expected_transition) << "\n";
        }
      }
      scores.push_back(std::move(s));
    }
  }
  std::string md = absl::StrCat(
      "# Recognition accuracy\n\nGenerated by `shellseg-eval` (tests/eval) over the labeled "
      "parts of the test generator (tests/gen), seed ",
      absl::GetFlag(FLAGS_seed), ", ", absl::GetFlag(FLAGS_variants),
      " variants per family",
      dialect == gen::Dialect::kNative
          ? std::string()
          : absl::StrCat(", re-expressed in the `", std::string(gen::DialectName(dialect)),
                         "` exporter dialect (tests/gen/dialect.h)"),
      scale == 1 ? std::string()
                 : absl::StrCat(", scaled by ", scale, " (r_max, l_max, d_w with it)"),
      ", default Params. Columns as in the paper's Table 1: "
      "`total/failed` per label type; a face is right when its recognized type is in its "
      "label's accepted set.\n\n",
      eval::AccuracyMarkdown(scores));
  if (!absl::GetFlag(FLAGS_corpus).empty()) {
    md += CorpusSection(absl::GetFlag(FLAGS_corpus), &errors);
  }
  if (absl::GetFlag(FLAGS_out).empty()) {
    std::cout << md;
  } else {
    std::ofstream(absl::GetFlag(FLAGS_out)) << md;
  }
  return errors == 0 ? 0 : 1;
}

}  // namespace
}  // namespace shellseg

int main(int argc, char** argv) {
  absl::SetProgramUsageMessage("shellseg-eval [--families a,b] [--variants N] [--corpus DIR] "
                               "[--dialect D] [--out FILE]");
  absl::ParseCommandLine(argc, argv);
  return shellseg::Main();
}
