// The random plan of each GEN-A family: what a variant is made of, drawn from the
// family's Rng. Builders turn a plan into a part; tests read the same plan to know what
// to expect (e.g. how many TRANSITION faces, how many protrusion groups).
#ifndef SHELLSEG_TESTS_GEN_PLANS_H_
#define SHELLSEG_TESTS_GEN_PLANS_H_

#include <cstdint>

#include "tests/gen/box_shell.h"
#include "tests/gen/inner_features.h"

namespace shellseg::gen {

BoxShellParams PlanOpenBox(int variant, uint32_t seed);

struct RibsBossesPlan {
  BoxShellParams box;
  InnerLayout layout;
  double foot_fillet = 0;  // fillet radius at the feet of ribs and bosses (0 = none)
};
RibsBossesPlan PlanRibsBosses(int variant, uint32_t seed);

}  // namespace shellseg::gen

#endif  // SHELLSEG_TESTS_GEN_PLANS_H_
