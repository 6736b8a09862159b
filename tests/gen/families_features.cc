// Families with features on the inside of a box shell: ribs_bosses (rib grid and bosses
// with blind holes, all INNER_PROTRUSION; paper 3 and 4.3.4) and through_holes.
#include "absl/strings/str_cat.h"
#include "tests/gen/box_shell.h"
#include "tests/gen/families.h"
#include "tests/gen/inner_features.h"
#include "tests/gen/plans.h"

namespace shellseg::gen {
namespace {

absl::Status Named(const absl::Status& s, std::string_view family, int variant) {
  return absl::Status(s.code(), absl::StrCat(std::string(family), "-", variant, ": ",
                                             std::string(s.message())));
}

}  // namespace

RibsBossesPlan PlanRibsBosses(int variant, uint32_t seed) {
  Rng rng("ribs_bosses", variant, seed);
  RibsBossesPlan plan;
  plan.box = RandomBoxShellParams(rng);
  // Ribs need headroom above the bottom: at least 25 mm deep boxes.
  plan.box.height = std::max(plan.box.height, 25.0);
  const int ribs_x = rng.UniformInt(0, 2);
  const int ribs_y = rng.UniformInt(ribs_x == 0 ? 1 : 0, 3);
  const int bosses = rng.UniformInt(1, 4);
  plan.layout = RandomInnerLayout(plan.box, ribs_x, ribs_y, bosses, rng);
  plan.foot_fillet = rng.Chance(0.6) ? rng.Uniform(0.3, 0.6) * plan.box.thickness : 0;
  return plan;
}

absl::StatusOr<LabeledPart> BuildRibsBosses(int variant, uint32_t seed) {
  constexpr std::string_view kFamily = "ribs_bosses";
  const RibsBossesPlan plan = PlanRibsBosses(variant, seed);
  const BoxShellParams& p = plan.box;
  const InnerLayout& layout = plan.layout;
  const double foot_fillet = plan.foot_fillet;

  absl::StatusOr<LabeledShape> shell = MakeBoxShell(p);
  if (!shell.ok()) return Named(shell.status(), kFamily, variant);
  absl::StatusOr<TopoDS_Shape> mid = MakeMidSolid(p);
  if (!mid.ok()) return Named(mid.status(), kFamily, variant);
  std::vector<LabeledShape> features;
  for (const RibSpec& r : layout.ribs) {
    absl::StatusOr<LabeledShape> rib = MakeRib(p, *mid, r);
    if (!rib.ok()) return Named(rib.status(), kFamily, variant);
    features.push_back(*std::move(rib));
  }
  for (const BossSpec& b : layout.bosses) {
    absl::StatusOr<LabeledShape> boss = MakeBoss(p, *mid, b);
    if (!boss.ok()) return Named(boss.status(), kFamily, variant);
    features.push_back(*std::move(boss));
  }
  absl::StatusOr<LabeledShape> part = AddInnerFeatures(*shell, features, foot_fillet);
  if (!part.ok()) return Named(part.status(), kFamily, variant);
  return FinishPart(kFamily, variant, seed, *part, PartTypes{});
}

}  // namespace shellseg::gen
