// Family step_wall: a drafted box shell whose inner side wall has two or three layers
// (paper Fig. 1b, 4.3.3): wall (upper layer), ledge, step-wall (lower layers), bottom.
//
// Types (paper section 3 and 4.3.3): the upper layer is INNER_WALL, the lower layers are
// INNER_STEP_WALL. The ledge (the upward face between two layers) is INNER_STEP_WALL too:
// 4.3.3 says the faces between the wall and the bottom faces are step-wall or protrusion
// faces, and a mold-flow engineer reads the ledge as the step of the stepped wall, not
// as the part's bottom. Fillets: ledge / wall above is {INNER_WALL, INNER_STEP_WALL}
// (BlendRoles: the paper orders only protrusion > bottom > wall), lowest layer /
// bottom is INNER_BOTTOM (4.3: bottom > wall), ledge / its own layer INNER_STEP_WALL.
#include <algorithm>
#include <cmath>

#include <BRepPrimAPI_MakeBox.hxx>
#include <gp_Pln.hxx>

#include "absl/strings/str_cat.h"
#include "tests/gen/box_shell.h"
#include "tests/gen/families.h"
#include "tests/gen/inner_features.h"
#include "tests/gen/plans.h"

namespace shellseg::gen {
namespace {

absl::Status Named(const absl::Status& s, int variant) {
  return absl::Status(s.code(), absl::StrCat("step_wall-", variant, ": ",
                                             std::string(s.message())));
}

std::string LedgeName(size_t k) { return absl::StrCat("ledge ", k + 1); }
std::string LayerName(size_t k) { return absl::StrCat("step-wall layer ", k + 2); }

bool Starts(const FaceRole& r, const std::string& prefix) {
  return r.origin.rfind(prefix, 0) == 0;
}

// The cavity of the layer below ledge k: a drafted box (same draft as the shell, neutral
// plane z = 0) with rounded vertical corners, from below the bottom to above the ledge.
absl::StatusOr<LabeledShape> LayerCavity(const BoxShellParams& p, const StepLedge& ledge,
                                         const std::string& name) {
  const double tan_draft = std::tan(p.draft_deg * M_PI / 180);
  const double cos_draft = std::cos(p.draft_deg * M_PI / 180);
  // Horizontal half-extents at z = 0 of the inner wall, then inset.
  const double inset0 = p.thickness / cos_draft + ledge.inset;
  const double hx = p.length / 2 - inset0, hy = p.width / 2 - inset0;
  const double z0 = -1, z1 = ledge.z + 2;
  BRepPrimAPI_MakeBox make(gp_Pnt(-hx + z0 * tan_draft, -hy + z0 * tan_draft, z0),
                           2 * (hx - z0 * tan_draft), 2 * (hy - z0 * tan_draft), z1 - z0);
  make.Build();
  const TopoDS_Face top = make.TopFace(), bottom = make.BottomFace();
  // Caps get a provisional role only to tell them from the sides; neither survives the
  // cut (they lie below the ring and above it).
  absl::StatusOr<LabeledShape> box =
      LabelShape(make.Shape(), [&](const TopoDS_Face& f) -> std::optional<FaceRole> {
        if (f.IsSame(top) || f.IsSame(bottom)) return Role(FaceType::kTransition, "cap");
        return Role(FaceType::kInnerStepWall, name);
      });
  if (!box.ok()) return box;
  if (p.draft_deg > 0) {
    // Same neutral plane and sign as the shell's walls: leaning outwards going up.
    box = Draft(*box, box->FacesWith(FaceType::kInnerStepWall), gp_Dir(0, 0, 1),
                -p.draft_deg * M_PI / 180, gp_Pln(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1)));
    if (!box.ok()) return box;
  }
  std::vector<FilletEdge> corners;
  for (const TopoDS_Edge& e :
       EdgesBetween(*box, FaceType::kInnerStepWall, FaceType::kInnerStepWall)) {
    corners.push_back({e, ledge.corner_radius});
  }
  box = FilletEdges(*box, corners);
  if (!box.ok()) return box;
  return box;
}

}  // namespace

StepWallPlan PlanStepWall(int variant, uint32_t seed) {
  Rng rng("step_wall", variant, seed);
  StepWallPlan plan;
  plan.box = RandomBoxShellParams(rng);
  BoxShellParams& p = plan.box;
  const double t = p.thickness;
  p.height = std::max(p.height, 30.0);
  // Small inner bottom radius: the lowest ring must cover the shell's own inner
  // wall/bottom fillet (its width exceeds that radius).
  if (p.fillet_before_shell) {
    p.bottom_fillet = std::min(p.bottom_fillet, t + 1.5);
  } else if (p.inner_bottom_fillet > 0) {
    p.inner_bottom_fillet = std::min(p.inner_bottom_fillet, 1.5);
    if (p.bottom_fillet > 0) p.bottom_fillet = p.inner_bottom_fillet + t;
  }
  const double inner_vertical =
      p.fillet_before_shell ? p.vertical_fillet - t : p.inner_vertical_fillet;
  const int ledges = rng.Chance(0.35) ? 2 : 1;
  double z = rng.Uniform(0.35, 0.65) * p.height;
  double inset = 0;
  for (int k = 0; k < ledges; ++k) {
    StepLedge ledge;
    ledge.z = z;
    inset += rng.Uniform(std::max(1.5, 1.0 * t), std::max(3.0, 2.0 * t));
    ledge.inset = inset;
    ledge.corner_radius = std::max(1.0, inner_vertical - inset);
    plan.ledges.push_back(ledge);
    z = rng.Uniform(t + 4, std::max(t + 5, z - 6));
  }
  plan.concave_fillet = rng.Chance(0.6) ? rng.Uniform(0.3, 0.8) : 0;
  plan.convex_fillet = rng.Chance(0.5) ? rng.Uniform(0.2, 0.5) : 0;
  return plan;
}

absl::StatusOr<LabeledPart> BuildStepWall(int variant, uint32_t seed) {
  const StepWallPlan plan = PlanStepWall(variant, seed);
  const BoxShellParams& p = plan.box;
  absl::StatusOr<LabeledShape> part = MakeBoxShell(p);
  if (!part.ok()) return Named(part.status(), variant);
  absl::StatusOr<TopoDS_Shape> mid = MakeMidSolid(p);
  if (!mid.ok()) return Named(mid.status(), variant);
  for (size_t k = 0; k < plan.ledges.size(); ++k) {
    const StepLedge& ledge = plan.ledges[k];
    // Ring k: the lower part of the mid-surface solid (buried in walls and bottom) up to
    // the ledge, minus the cavity of the layer below. Its exposed faces: the ledge (the
    // slab's top) and the layer's sides (the cavity's sides).
    const double reach = p.length + p.width;
    absl::StatusOr<LabeledShape> slab = LabelShape(
        BRepPrimAPI_MakeBox(gp_Pnt(-reach, -reach, -1), 2 * reach, 2 * reach, ledge.z + 1)
            .Shape(),
        [&](const TopoDS_Face&) -> std::optional<FaceRole> {
          return Role(FaceType::kInnerStepWall, LedgeName(k));
        });
    absl::StatusOr<LabeledShape> buried =
        LabelAll(*mid, Role(FaceType::kInnerStepWall, LedgeName(k) + " (buried)"));
    absl::StatusOr<LabeledShape> cavity = LayerCavity(p, ledge, LayerName(k));
    if (!slab.ok() || !buried.ok() || !cavity.ok()) {
      return Named(!slab.ok() ? slab.status()
                              : (!buried.ok() ? buried.status() : cavity.status()),
                   variant);
    }
    absl::StatusOr<LabeledShape> ring = Common(*slab, *buried);
    if (ring.ok()) ring = Cut(*ring, *cavity);
    if (ring.ok()) part = Fuse(*part, *ring);
    if (!ring.ok()) return Named(ring.status(), variant);
    if (!part.ok()) return Named(part.status(), variant);
  }
  // Fillets of the step edges, selected by which construction face they separate.
  const size_t n = plan.ledges.size();
  auto is_ledge = [](const FaceRole& r, size_t k) {
    return Starts(r, LedgeName(k)) && r.origin.find("buried") == std::string::npos;
  };
  std::vector<FilletEdge> concave, convex;
  if (plan.concave_fillet > 0) {
    for (size_t k = 0; k < n; ++k) {
      // Ledge k meets the layer above: the wall (k = 0) or layer k - 1.
      const std::string above = k == 0 ? "" : LayerName(k - 1);
      for (const TopoDS_Edge& e : EdgesWhere(*part, [&](const FaceRole& a, const FaceRole& b) {
             const bool b_above = k == 0 ? (b.accepted == std::vector<FaceType>{FaceType::kInnerWall})
                                         : Starts(b, above);
             return is_ledge(a, k) && b_above;
           })) {
        concave.push_back({e, plan.concave_fillet});
      }
    }
    // The lowest layer meets the bottom.
    for (const TopoDS_Edge& e : EdgesWhere(*part, [&](const FaceRole& a, const FaceRole& b) {
           return Starts(a, LayerName(n - 1)) && !a.fillet &&
                  b.accepted == std::vector<FaceType>{FaceType::kInnerBottom};
         })) {
      concave.push_back({e, plan.concave_fillet});
    }
  }
  if (plan.convex_fillet > 0) {
    for (size_t k = 0; k < n; ++k) {
      for (const TopoDS_Edge& e : EdgesWhere(*part, [&](const FaceRole& a, const FaceRole& b) {
             return is_ledge(a, k) && Starts(b, LayerName(k));
           })) {
        convex.push_back({e, plan.convex_fillet});
      }
    }
  }
  part = FilletEdges(*part, concave);
  if (!part.ok()) return Named(part.status(), variant);
  part = FilletEdges(*part, convex);
  if (!part.ok()) return Named(part.status(), variant);
  return FinishPart("step_wall", variant, seed, *part, PartTypes{});
}

}  // namespace shellseg::gen
