// GEN-B rim families: the transition cross sections of paper Fig. 2b-e.
//   rim_step            a step: two rim faces of different heights and the riser joining
//                       them (3 (2); 4.2 intro: the step may involve outer faces)
//   rim_open_step       a tongue (step) on some sides that ends, jumping to a simple
//                       transition elsewhere (3 (3), 4.2.1, Fig. 8a)
//   rim_extruded_ridge  a convex ridge on the rim between two horizontal ledges
//                       (3 (4), 4.2.2, Fig. 8b), ridge width < d_w
//   rim_depressed_ridge a groove in the rim between two lands (3 (5), 4.2.3, Fig. 8c)
// Each starts from a constant-thickness box shell (shell_blocks.h) and cuts the rim with
// tools made of blocks inset from the outer skin, so every rim face is a face of a tool
// (or the original rim face) and is TRANSITION by construction; fillets on them are
// TRANSITION too (BlendRoles, 4.2.4).
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <BRepPrimAPI_MakeBox.hxx>
#include <Standard_Failure.hxx>

#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "tests/gen/families.h"
#include "tests/gen/labeled_shape.h"
#include "tests/gen/shell_blocks.h"

namespace shellseg::gen {
namespace {

using shell_blocks::Accepts;
using shell_blocks::BlockFace;
using shell_blocks::OriginIs;
using shell_blocks::ShellDims;

constexpr FaceType kTransition = FaceType::kTransition;

// The rim cross sections need room inside the wall: 2-3 mm walls (real housings with a
// tongue-and-groove rim are at the thick end of the 1-3 mm range).
ShellDims RimShellDims(Rng& rng) { return shell_blocks::RandomShellDims(rng, 2.0, 3.0); }

// The open box shell with a plain rim face at z = height ("rim top").
absl::StatusOr<LabeledShape> RimShell(const ShellDims& d) {
  absl::StatusOr<LabeledShape> body =
      shell_blocks::OuterBody(d, d.height, Role(kTransition, "rim top"));
  if (!body.ok()) return body.status();
  absl::StatusOr<LabeledShape> cavity = shell_blocks::Cavity(
      d, d.thickness, std::max(0.0, d.bottom_radius - d.thickness));
  if (!cavity.ok()) return cavity.status();
  return Cut(*body, *cavity);
}

// Every face of a rim tool block is a transition face; `name` says which one it makes.
shell_blocks::BlockRoleFn RimToolRoles(const std::string& side_name,
                                       const std::string& bottom_name) {
  return [=](BlockFace f) {
    switch (f) {
      case BlockFace::kBottom: return Role(kTransition, bottom_name);
      case BlockFace::kTop: return Role(kTransition, "rim tool cap (outside the part)");
      default: return Role(kTransition, shell_blocks::SideOrigin(side_name, f));
    }
  };
}

// A slab tool whose bottom face becomes a rim face called `bottom_name`.
absl::StatusOr<LabeledShape> RimSlab(const ShellDims& d, double z0,
                                     const std::string& bottom_name) {
  return shell_blocks::SlabTool(d, z0, d.height + 1, Role(kTransition, bottom_name),
                                Role(kTransition, "rim slab side (outside the part)"));
}

bool StartsWithOrigin(const FaceRole& r, std::string_view prefix) {
  return !r.fillet && absl::StartsWith(r.origin, std::string(prefix));
}

// Fillets every edge between a face whose origin starts with `a` and one whose origin
// starts with `b` (radius 0: none).
absl::StatusOr<LabeledShape> FilletBetween(const LabeledShape& s, std::string_view a,
                                           std::string_view b, double radius) {
  const std::string pa(a), pb(b);
  absl::StatusOr<LabeledShape> out = shell_blocks::FilletSelected(
      s,
      [&](const FaceRole& x, const FaceRole& y) {
        return StartsWithOrigin(x, pa) && StartsWithOrigin(y, pb);
      },
      radius);
  if (!out.ok()) {
    return absl::Status(out.status().code(),
                        absl::StrCat("fillet between '", pa, "' and '", pb, "' (r ", radius,
                                     "): ", out.status().message()));
  }
  return out;
}

// A radius in [lo, hi] * limit with probability p, else 0 (no fillet).
double MaybeRadius(Rng& rng, double p, double limit, double lo = 0.2, double hi = 0.35) {
  return rng.Chance(p) ? rng.Uniform(lo, hi) * limit : 0;
}

}  // namespace

// ---- rim_step -----------------------------------------------------------------------
// Fig. 2b: "the transition faces include two faces of different heights and a face that
// connects to them". Either the outer part of the rim is lowered (a tongue on the inside:
// the riser faces outwards, so the step "involves outer faces", 4.2 intro) or the inner
// part (a rebate on the inside). All three faces run round the whole rim.
absl::StatusOr<LabeledPart> BuildRimStep(int variant, uint32_t seed) {
  Rng rng("rim_step", variant, seed);
  const ShellDims d = RimShellDims(rng);
  const double t = d.thickness;
  const double lowered = rng.Uniform(0.35, 0.65) * t;  // width of the lower face
  const double rise = rng.Uniform(1, 3);                // height of the riser
  const bool outer_low = rng.Chance(0.6);
  absl::StatusOr<LabeledShape> part = RimShell(d);
  if (!part.ok()) return part.status();
  // The inset block separating the lowered part from the part kept at full height.
  const double inset = outer_low ? lowered : t - lowered;
  absl::StatusOr<LabeledShape> tool;
  if (outer_low) {
    absl::StatusOr<LabeledShape> slab = RimSlab(d, d.height - rise, "step lower face");
    if (!slab.ok()) return slab.status();
    absl::StatusOr<LabeledShape> keep = shell_blocks::Block(
        d.plan, inset, d.height - rise - 1, d.height + 2, 0, RimToolRoles("step riser", "-"));
    if (!keep.ok()) return keep.status();
    tool = Cut(*slab, *keep);
  } else {
    tool = shell_blocks::Block(d.plan, inset, d.height - rise, d.height + 2, 0,
                               RimToolRoles("step riser", "step lower face"));
  }
  if (!tool.ok()) return tool.status();
  part = Cut(*part, *tool);
  if (!part.ok()) return part.status();
  const double narrow = std::min(lowered, t - lowered);
  part = FilletBetween(*part, "step lower face", "step riser",
                       MaybeRadius(rng, 0.5, std::min(narrow, rise)));
  if (!part.ok()) return part.status();
  part = FilletBetween(*part, "rim top", "step riser",
                       MaybeRadius(rng, 0.5, std::min(narrow, rise)));
  if (!part.ok()) return part.status();
  part = FilletBetween(*part, outer_low ? "step lower face" : "rim top", "outer wall",
                       MaybeRadius(rng, 0.4, narrow));
  if (!part.ok()) return part.status();
  part = FilletBetween(*part, outer_low ? "rim top" : "step lower face", "inner wall",
                       MaybeRadius(rng, 0.4, narrow));
  if (!part.ok()) return part.status();
  PartTypes types;
  types.transition = TransitionType::kStep;
  return FinishPart("rim_step", variant, seed, *part, types);
}

// ---- rim_open_step ------------------------------------------------------------------
// Fig. 2c / 8a: "like a step, but with a sudden jump to become a simple transition in
// some regions". The rim is lowered to a simple transition all round except along one to
// three sides, where a tongue on the inner part of the wall stands at full height. The
// tongue ends inside the corner fillets, so at every corner the step jumps to the simple
// transition. Transition faces (4.2.1): the lower rim (G_dtr), the tongue tops (G_ut)
// and the tongue faces facing away from the cavity: its riser and its ends (G_out). The
// tongue's inner face (G_in) is inner wall. Two constructions, as CAD systems make them:
//  - cut: the rim is cut down around the tongues, so the inner wall face itself rises to
//    the tongue top;
//  - lip feature: the rim is cut down everywhere and the tongues are added as separate
//    solids, so each tongue has its own inner face, coplanar with the inner wall below it
//    (then no G_in face touches G_dtr, the situation 4.2.1 (b) tests for).
absl::StatusOr<LabeledPart> BuildRimOpenStep(int variant, uint32_t seed) {
  Rng rng("rim_open_step", variant, seed);
  const ShellDims d = RimShellDims(rng);
  const double t = d.thickness;
  const double ledge = rng.Uniform(0.35, 0.6) * t;  // outer ledge beside the tongue
  const double rise = rng.Uniform(1, 3);
  const bool lip_feature = rng.Chance(0.5);
  absl::StatusOr<LabeledShape> part = RimShell(d);
  if (!part.ok()) return part.status();

  // Sides with a tongue: a non-empty, non-full subset of {+X, -X, +Y, -Y}.
  int mask = 0;
  while (mask == 0 || mask == 15) mask = rng.UniformInt(1, 14);
  // The tongue ends halfway into the corner fillet of the cavity.
  const double inner_corner = d.plan.corner_radius - t;
  const double end_x = d.plan.half_x - d.plan.corner_radius + 0.5 * inner_corner;
  const double end_y = d.plan.half_y - d.plan.corner_radius + 0.5 * inner_corner;
  const double big = 2 * (d.plan.half_x + d.height + 20);
  const double top = d.height, bottom = d.height - rise;
  // The tongue ring before it is cut to the sides: between the ledge inset and (for a lip
  // feature) the inner wall; for the cut construction the inner limit is the cavity.
  absl::StatusOr<LabeledShape> ring;
  if (lip_feature) {
    absl::StatusOr<LabeledShape> outer = shell_blocks::Block(
        d.plan, ledge, bottom, top, 0, [](BlockFace f) {
          switch (f) {
            case BlockFace::kTop: return Role(kTransition, "tongue top");
            case BlockFace::kBottom: return Role(kTransition, "tongue base (on the lower rim)");
            default: return Role(kTransition, shell_blocks::SideOrigin("tongue riser", f));
          }
        });
    if (!outer.ok()) return outer.status();
    absl::StatusOr<LabeledShape> inner = shell_blocks::Block(
        d.plan, t, bottom - 1, top + 1, 0, [](BlockFace f) {
          return Role(FaceType::kInnerWall, shell_blocks::SideOrigin("tongue inner face", f));
        });
    if (!inner.ok()) return inner.status();
    ring = Cut(*outer, *inner);
  } else {
    ring = shell_blocks::Block(d.plan, ledge, bottom - 1, top + 2, 0,
                               RimToolRoles("tongue riser", "-"));
  }
  if (!ring.ok()) return ring.status();
  absl::StatusOr<LabeledShape> tongues;
  for (int side = 0; side < 4; ++side) {
    if (!(mask & (1 << side))) continue;
    // Span box of the side: the half space beyond the centre, limited along the side.
    const double z0 = bottom - 2, z1 = top + 3;
    gp_Pnt lo, hi;
    switch (side) {
      case 0: lo = gp_Pnt(0, -end_y, z0); hi = gp_Pnt(big, end_y, z1); break;
      case 1: lo = gp_Pnt(-big, -end_y, z0); hi = gp_Pnt(0, end_y, z1); break;
      case 2: lo = gp_Pnt(-end_x, 0, z0); hi = gp_Pnt(end_x, big, z1); break;
      default: lo = gp_Pnt(-end_x, -big, z0); hi = gp_Pnt(end_x, 0, z1); break;
    }
    absl::StatusOr<LabeledShape> span;
    try {
      span = LabelAll(BRepPrimAPI_MakeBox(lo, hi).Shape(),
                      Role(kTransition, absl::StrCat("tongue end ", side)));
    } catch (const Standard_Failure& e) {
      return absl::InternalError(absl::StrCat("tongue span: ", e.GetMessageString()));
    }
    if (!span.ok()) return span.status();
    absl::StatusOr<LabeledShape> tongue = Common(*ring, *span);
    if (!tongue.ok()) return tongue.status();
    tongues = tongues.ok() ? Fuse(*tongues, *tongue) : tongue;
    if (!tongues.ok()) return tongues.status();
  }
  absl::StatusOr<LabeledShape> slab = RimSlab(d, bottom, "lower rim (simple transition)");
  if (!slab.ok()) return slab.status();
  if (lip_feature) {
    part = Cut(*part, *slab);
    if (!part.ok()) return part.status();
    part = Fuse(*part, *tongues);
  } else {
    absl::StatusOr<LabeledShape> tool = Cut(*slab, *tongues);
    if (!tool.ok()) return tool.status();
    part = Cut(*part, *tool);
  }
  if (!part.ok()) return part.status();
  // In the cut construction the tongue tops are what is left of the original rim face.
  const double narrow = std::min(ledge, t - ledge);
  part = FilletBetween(*part, lip_feature ? "tongue top" : "rim top", "tongue riser",
                       MaybeRadius(rng, 0.5, std::min(narrow, rise)));
  if (!part.ok()) return part.status();
  part = FilletBetween(*part, "lower rim", "outer wall", MaybeRadius(rng, 0.4, narrow));
  if (!part.ok()) return part.status();
  PartTypes types;
  types.transition = TransitionType::kOpenStep;
  return FinishPart("rim_open_step", variant, seed, *part, types);
}

// ---- rim_extruded_ridge -------------------------------------------------------------
// Fig. 2d / 8b: a convex ridge on the rim. Transition faces (4.2.2): the ridge faces
// (F_rs: its two sides f_rs, f_re and its top) with their fillets, the horizontal face
// outside with its fillet and the horizontal face inside with its fillet. The ridge is
// narrower than the wall, so always narrower than d_w (10 mm, Params::ridge_max_width_mm).
absl::StatusOr<LabeledPart> BuildRimExtrudedRidge(int variant, uint32_t seed) {
  Rng rng("rim_extruded_ridge", variant, seed);
  const ShellDims d = RimShellDims(rng);
  const double t = d.thickness;
  const double ridge = rng.Uniform(0.3, 0.45) * t;                 // ridge width
  const double outside = rng.Uniform(0.25, 0.75) * (t - ridge);    // outer ledge width
  const double inside = t - ridge - outside;
  const double height = rng.Uniform(0.8, 2.5);                      // ridge height
  absl::StatusOr<LabeledShape> part = RimShell(d);
  if (!part.ok()) return part.status();
  absl::StatusOr<LabeledShape> ridge_outer = shell_blocks::Block(
      d.plan, outside, d.height - height - 1, d.height + 2, 0,
      RimToolRoles("ridge outer face", "-"));
  if (!ridge_outer.ok()) return ridge_outer.status();
  absl::StatusOr<LabeledShape> ridge_inner = shell_blocks::Block(
      d.plan, outside + ridge, d.height - height - 2, d.height + 3, 0,
      RimToolRoles("ridge inner face", "-"));
  if (!ridge_inner.ok()) return ridge_inner.status();
  absl::StatusOr<LabeledShape> band = Cut(*ridge_outer, *ridge_inner);
  if (!band.ok()) return band.status();
  // One slab face becomes both ledges: split by the ridge, both are Modified from it.
  absl::StatusOr<LabeledShape> slab = RimSlab(d, d.height - height, "ledge");
  if (!slab.ok()) return slab.status();
  absl::StatusOr<LabeledShape> tool = Cut(*slab, *band);
  if (!tool.ok()) return tool.status();
  part = Cut(*part, *tool);
  if (!part.ok()) return part.status();
  const double ledge = std::min(outside, inside);
  const double crest = MaybeRadius(rng, 0.6, std::min(ridge, height), 0.15, 0.3);
  part = FilletBetween(*part, "rim top", "ridge", crest);
  if (!part.ok()) return part.status();
  part = FilletBetween(*part, "ledge", "ridge", MaybeRadius(rng, 0.5, std::min(ledge, height)));
  if (!part.ok()) return part.status();
  part = FilletBetween(*part, "ledge", "outer wall", MaybeRadius(rng, 0.4, ledge));
  if (!part.ok()) return part.status();
  part = FilletBetween(*part, "ledge", "inner wall", MaybeRadius(rng, 0.4, ledge));
  if (!part.ok()) return part.status();
  PartTypes types;
  types.transition = TransitionType::kExtrudedRidge;
  return FinishPart("rim_extruded_ridge", variant, seed, *part, types);
}

// ---- rim_depressed_ridge ------------------------------------------------------------
// Fig. 2e / 8c: a concave ridge (a groove) in the rim. Transition faces (4.2.3): the
// groove faces between f_rs and f_re (its two sides and its bottom) with their fillets,
// and the horizontal lands outside and inside with their fillets. The groove is narrower
// than the wall, so always narrower than d_w.
absl::StatusOr<LabeledPart> BuildRimDepressedRidge(int variant, uint32_t seed) {
  Rng rng("rim_depressed_ridge", variant, seed);
  const ShellDims d = RimShellDims(rng);
  const double t = d.thickness;
  const double groove = rng.Uniform(0.3, 0.45) * t;
  const double outside = rng.Uniform(0.3, 0.7) * (t - groove);  // outer land width
  const double inside = t - groove - outside;
  const double depth = rng.Uniform(0.8, std::min(3.0, d.height / 4));
  absl::StatusOr<LabeledShape> part = RimShell(d);
  if (!part.ok()) return part.status();
  absl::StatusOr<LabeledShape> groove_outer = shell_blocks::Block(
      d.plan, outside, d.height - depth, d.height + 2, 0,
      RimToolRoles("groove outer side", "groove bottom"));
  if (!groove_outer.ok()) return groove_outer.status();
  absl::StatusOr<LabeledShape> groove_inner = shell_blocks::Block(
      d.plan, outside + groove, d.height - depth - 1, d.height + 3, 0,
      RimToolRoles("groove inner side", "-"));
  if (!groove_inner.ok()) return groove_inner.status();
  absl::StatusOr<LabeledShape> tool = Cut(*groove_outer, *groove_inner);
  if (!tool.ok()) return tool.status();
  // The rim top splits into the outer and the inner land, both Modified from it.
  part = Cut(*part, *tool);
  if (!part.ok()) return part.status();
  const double land = std::min(outside, inside);
  part = FilletBetween(*part, "rim top", "groove", MaybeRadius(rng, 0.5, std::min(land, groove)));
  if (!part.ok()) return part.status();
  part = FilletBetween(*part, "groove bottom", "groove",
                       MaybeRadius(rng, 0.5, std::min(groove, depth), 0.15, 0.3));
  if (!part.ok()) return part.status();
  part = FilletBetween(*part, "rim top", "outer wall", MaybeRadius(rng, 0.4, land));
  if (!part.ok()) return part.status();
  part = FilletBetween(*part, "rim top", "inner wall", MaybeRadius(rng, 0.4, land));
  if (!part.ok()) return part.status();
  PartTypes types;
  types.transition = TransitionType::kDepressedRidge;
  return FinishPart("rim_depressed_ridge", variant, seed, *part, types);
}

}  // namespace shellseg::gen
