// Family large: benchmark-sized parts (500-1000 faces) combining the other families'
// features: a big box shell, a dense wall-to-wall rib grid, bosses with blind holes and
// round through holes in the grid's cells. Labels as in ribs_bosses and through_holes.
#include <algorithm>
#include <cmath>

#include <BRepPrimAPI_MakeCylinder.hxx>
#include <gp_Ax2.hxx>

#include "absl/strings/str_cat.h"
#include "tests/gen/box_shell.h"
#include "tests/gen/families.h"
#include "tests/gen/inner_features.h"
#include "tests/gen/plans.h"

namespace shellseg::gen {
namespace {

absl::Status Named(const absl::Status& s, int variant) {
  return absl::Status(s.code(), absl::StrCat("large-", variant, ": ", std::string(s.message())));
}

// Appends up to `count` round through holes in the bottom, clear of the ribs, the bosses,
// `plan.holes` and `*holes`.
void AddBottomHoles(const LargePlan& plan, int count, Rng& rng, std::vector<HoleSpec>* holes) {
  const BoxShellParams& p = plan.box;
  const double t = p.thickness;
  const double inner_bottom_fillet =
      p.fillet_before_shell ? std::max(0.0, p.bottom_fillet - t) : p.inner_bottom_fillet;
  const double hx = p.length / 2 - t - inner_bottom_fillet - 3;
  const double hy = p.width / 2 - t - inner_bottom_fillet - 3;
  for (int i = 0; i < count; ++i) {
    for (int attempt = 0; attempt < 30; ++attempt) {
      HoleSpec h;
      h.kind = HoleSpec::Kind::kBottomRound;
      h.radius = rng.Uniform(1.0, 3.0);
      h.clearance = h.radius + 1;
      h.center = gp_Pnt(rng.Uniform(-hx + h.radius, hx - h.radius),
                        rng.Uniform(-hy + h.radius, hy - h.radius), 0.5 * t);
      h.axis = gp_Dir(0, 0, -1);
      h.reach = 0.5 * t + 1.5;
      const double keep = h.radius + plan.foot_fillet + 2;
      bool clear = true;
      for (const RibSpec& r : plan.layout.ribs) {
        const double d = std::abs((r.along_x ? h.center.Y() : h.center.X()) - r.offset);
        clear = clear && d > keep + r.width / 2;
      }
      for (const BossSpec& b : plan.layout.bosses) {
        clear = clear && std::hypot(h.center.X() - b.x, h.center.Y() - b.y) > keep + b.radius;
      }
      for (const std::vector<HoleSpec>* list : {&plan.holes, static_cast<const std::vector<HoleSpec>*>(holes)}) {
        for (const HoleSpec& o : *list) {
          clear = clear && h.center.Distance(o.center) > h.radius + o.radius + 3;
        }
      }
      if (!clear) continue;
      holes->push_back(h);
      break;
    }
  }
}

absl::StatusOr<LabeledShape> CutHoles(const LabeledShape& part, const std::vector<HoleSpec>& specs) {
  if (specs.empty()) return part;
  // Holes are clear of each other: one boolean for all (every boolean on a big part is
  // slow).
  std::vector<LabeledShape> tools;
  for (const HoleSpec& h : specs) {
    const gp_Pnt start = h.center.Translated(gp_Vec(h.axis) * -h.reach);
    absl::StatusOr<LabeledShape> tool = LabelAll(
        BRepPrimAPI_MakeCylinder(gp_Ax2(start, h.axis), h.radius, 2 * h.reach).Shape(),
        Role(FaceType::kThroughHole, "round hole in the bottom"));
    if (!tool.ok()) return tool.status();
    tools.push_back(*std::move(tool));
  }
  return Cut(part, MakeCompound(tools));
}

constexpr int kMinFaces = 500;

}  // namespace

LargePlan PlanLarge(int variant, uint32_t seed) {
  Rng rng("large", variant, seed);
  LargePlan plan;
  BoxShellParams& p = plan.box;
  p = RandomBoxShellParams(rng);
  p.length = rng.Uniform(220, 320);
  p.width = rng.Uniform(150, 220);
  p.height = rng.Uniform(35, 60);
  const int ribs_x = rng.UniformInt(5, 6);
  const int ribs_y = rng.UniformInt(7, 9);
  const int bosses = rng.UniformInt(24, 34);
  plan.layout = RandomInnerLayout(p, ribs_x, ribs_y, bosses, rng);
  plan.foot_fillet = rng.Chance(0.5) ? rng.Uniform(0.2, 0.4) * p.thickness : 0;
  AddBottomHoles(plan, rng.UniformInt(50, 80), rng, &plan.holes);
  return plan;
}

absl::StatusOr<LabeledPart> BuildLarge(int variant, uint32_t seed) {
  const LargePlan plan = PlanLarge(variant, seed);
  const BoxShellParams& p = plan.box;
  absl::StatusOr<LabeledShape> shell = MakeBoxShell(p);
  if (!shell.ok()) return Named(shell.status(), variant);
  absl::StatusOr<TopoDS_Shape> mid = MakeMidSolid(p);
  if (!mid.ok()) return Named(mid.status(), variant);
  std::vector<LabeledShape> features;
  for (const RibSpec& r : plan.layout.ribs) {
    absl::StatusOr<LabeledShape> rib = MakeRib(p, *mid, r);
    if (!rib.ok()) return Named(rib.status(), variant);
    features.push_back(*std::move(rib));
  }
  // Bosses stand clear of ribs and of each other: one boolean for all.
  std::vector<LabeledShape> bosses;
  for (const BossSpec& b : plan.layout.bosses) {
    absl::StatusOr<LabeledShape> boss = MakeBoss(p, *mid, b);
    if (!boss.ok()) return Named(boss.status(), variant);
    bosses.push_back(*std::move(boss));
  }
  absl::StatusOr<LabeledShape> part =
      AddInnerFeatures(*shell, features, plan.foot_fillet, nullptr, bosses);
  if (!part.ok()) return Named(part.status(), variant);
  part = CutHoles(*part, plan.holes);
  if (!part.ok()) return Named(part.status(), variant);
  // Whether OCCT managed the foot fillets changes the count by a few hundred faces; a
  // part that stays below kMinFaces gets a second, deterministic batch of holes.
  const int faces = static_cast<int>(part->Faces().size());
  if (faces < kMinFaces) {
    Rng extra_rng("large/extra holes", variant, seed);
    std::vector<HoleSpec> extra;
    AddBottomHoles(plan, kMinFaces - faces + 10, extra_rng, &extra);
    part = CutHoles(*part, extra);
    if (!part.ok()) return Named(part.status(), variant);
  }
  return FinishPart("large", variant, seed, *part, PartTypes{});
}

}  // namespace shellseg::gen
