#include "tests/eval/part_source.h"

#include <fstream>
#include <iterator>

#include "absl/strings/str_cat.h"
#include "core/step_loader.h"

namespace shellseg::eval {

absl::StatusOr<gen::LabeledPart> LoadToolPart(const std::string& step_path, int solid,
                                              const std::string& family, int variant,
                                              uint32_t seed, gen::Dialect dialect) {
  if (step_path.empty()) return gen::GenerateInDialect(family, variant, seed, dialect);
  if (dialect != gen::Dialect::kNative) {
    return absl::InvalidArgumentError(
        "a dialect applies to generated parts only, not to a STEP file");
  }
  std::ifstream in(step_path, std::ios::binary);
  if (!in) return absl::NotFoundError(absl::StrCat("cannot open ", step_path));
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  absl::StatusOr<LoadedStep> parts = LoadStep(bytes);
  if (!parts.ok()) return parts.status();
  if (solid < 0 || solid >= static_cast<int>(parts->parts.size())) {
    return absl::InvalidArgumentError(absl::StrCat(step_path, " has ", parts->parts.size(),
                                                   " solid(s); no solid ", solid));
  }
  gen::LabeledPart labeled;
  labeled.part = parts->parts[solid];
  return labeled;
}

}  // namespace shellseg::eval
