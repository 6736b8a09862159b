// Family open_box: a drafted open box shell with fillets (paper Fig. 1a, simple
// transition Fig. 2a). Every variant has one rim face plus its rim fillets as TRANSITION.
#include "absl/strings/str_cat.h"
#include "tests/gen/box_shell.h"
#include "tests/gen/families.h"
#include "tests/gen/plans.h"

namespace shellseg::gen {

BoxShellParams PlanOpenBox(int variant, uint32_t seed) {
  Rng rng("open_box", variant, seed);
  return RandomBoxShellParams(rng);
}

absl::StatusOr<LabeledPart> BuildOpenBox(int variant, uint32_t seed) {
  const BoxShellParams p = PlanOpenBox(variant, seed);
  absl::StatusOr<LabeledShape> shell = MakeBoxShell(p);
  if (!shell.ok()) {
    return absl::Status(shell.status().code(),
                        absl::StrCat("open_box-", variant, ": ", shell.status().message()));
  }
  return FinishPart("open_box", variant, seed, *shell, PartTypes{});
}

}  // namespace shellseg::gen
