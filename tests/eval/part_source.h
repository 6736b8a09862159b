// The part a developer tool looks at: one solid of a STEP file (no labels) or a part of
// the labeled generator. Shared by shellseg-debug and shellseg-render.
#ifndef SHELLSEG_TESTS_EVAL_PART_SOURCE_H_
#define SHELLSEG_TESTS_EVAL_PART_SOURCE_H_

#include <cstdint>
#include <string>

#include "absl/status/statusor.h"
#include "tests/gen/dialect.h"
#include "tests/gen/generator.h"

namespace shellseg::eval {

// With a non-empty `step_path`: solid `solid` of that file, `faces` left empty (no
// labels). Otherwise gen::GenerateInDialect(family, variant, seed, dialect) (a STEP
// file is read as it is: `dialect` must be kNative with a `step_path`). Errors name the
// problem.
absl::StatusOr<gen::LabeledPart> LoadToolPart(const std::string& step_path, int solid,
                                              const std::string& family, int variant,
                                              uint32_t seed,
                                              gen::Dialect dialect = gen::Dialect::kNative);

}  // namespace shellseg::eval

#endif  // SHELLSEG_TESTS_EVAL_PART_SOURCE_H_
