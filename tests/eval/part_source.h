// The part a developer tool looks at: one solid of a STEP file (no labels) or a part of
// the labeled generator. Shared by shellseg-debug and shellseg-render.
#ifndef SHELLSEG_TESTS_EVAL_PART_SOURCE_H_
#define SHELLSEG_TESTS_EVAL_PART_SOURCE_H_

#include <cstdint>
#include <string>

#include "absl/status/statusor.h"
#include "core/params.h"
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

// `part` scaled by `factor` about the origin, written to STEP and read back (as an
// exporter would write the same design at another size); labels kept, since the round
// trip keeps the face order (checked: each face keeps its surface type, and the mean of
// its vertices scales with the part).
// InvalidArgument for a factor that is not finite and positive.
absl::StatusOr<gen::LabeledPart> ScaledPart(const gen::LabeledPart& part, double factor);

// `params` with its lengths in millimetres (r_max, l_max, d_w) scaled by `factor`: the
// paper's defaults are for parts of ordinary size, so a part drawn `factor` times larger
// is read with thresholds `factor` times larger; with them a scaled part must read as the
// original (every other tolerance is relative to the part's size).
Params ScaledParams(const Params& params, double factor);

}  // namespace shellseg::eval

#endif  // SHELLSEG_TESTS_EVAL_PART_SOURCE_H_
