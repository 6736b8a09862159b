// Family handheld (families_handheld.h): a pillowed, fully rounded blank hollowed with
// MakeThickSolid, a lip-and-groove rim, drafted ribs with rounded tops, conical screw
// bosses merged into the walls, a recessed battery door, chamfered button holes and a
// display window.
#include "tests/gen/families_handheld.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <BRepCheck_Analyzer.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCone.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRepPrimAPI_MakeSphere.hxx>
#include <Standard_Failure.hxx>
#include <gp_Ax2.hxx>
#include <gp_Pln.hxx>
#include <gp_Trsf.hxx>

#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "tests/gen/families.h"
#include "tests/gen/labeled_shape.h"

namespace shellseg::gen {

using shell_blocks::Accepts;
using shell_blocks::BlockFace;
using shell_blocks::ShellDims;

std::string HandheldRibName(int index) { return absl::StrCat("handheld rib ", index); }
std::string ScrewBossName(int index) { return absl::StrCat("screw boss ", index); }
std::string ButtonHoleName(int index) { return absl::StrCat("button hole ", index); }

TransitionType HandheldPlan::Transition() const {
  switch (joint.kind) {
    case RimJoint::kTongue: return TransitionType::kExtrudedRidge;
    case RimJoint::kGroove: return TransitionType::kDepressedRidge;
    case RimJoint::kStep: return TransitionType::kStep;
  }
  return TransitionType::kSimple;
}

namespace {

// The largest rounded rectangle of the band's share (fx of the band's length, fy of its
// half height), centred in the band.
PlanRoundRect InBand(double x0, double x1, double half_y, double fx, double fy,
                     double corner) {
  PlanRoundRect r;
  r.cx = (x0 + x1) / 2;
  r.cy = 0;
  r.hx = fx * (x1 - x0) / 2;
  r.hy = fy * half_y;
  r.corner = std::min(corner, 0.5 * std::min(r.hx, r.hy));
  return r;
}

}  // namespace

double InnerSkinZ(const HandheldPlan& plan, double rho) {
  const double t = plan.dims.thickness;
  if (plan.dome_radius <= 0) return t;
  const double r = plan.dome_radius - t;  // the inner dome: same centre, radius less t
  return plan.dome_radius - std::sqrt(std::max(0.0, r * r - rho * rho));
}

HandheldPlan PlanHandheld(int variant, uint32_t seed) {
  Rng rng("handheld", variant, seed);
  HandheldPlan plan;
  ShellDims& d = plan.dims;
  // 2-3 mm walls: the tongue or groove needs room in the rim (families_rim.cc).
  d = shell_blocks::RandomShellDims(rng, 2.0, 3.0);
  const double t = d.thickness;
  const int kind = variant % 4;
  const bool door = kind == 1 || kind == 2;
  d.plan.half_x = door ? rng.Uniform(72, 88) : rng.Uniform(64, 84);
  d.plan.half_y = door ? rng.Uniform(37, 44) : rng.Uniform(34, 42);
  d.height = rng.Uniform(16, 24);
  plan.large_blends = kind == 2 || (kind == 3 && rng.Chance(0.5));
  if (plan.large_blends) {
    // Outer radii above r_max; the inner offsets r - t on both sides of it.
    d.plan.corner_radius = rng.Uniform(8, 11.5);
    d.bottom_radius = rng.Uniform(7, 9);
  } else {
    d.plan.corner_radius = rng.Uniform(t + 1.5, 6.3);
    // Below t the inner blend vanishes (a sharp inner edge).
    d.bottom_radius = rng.Uniform(0.5 * t, std::min(6.3, t + 3));
  }
  // The dome: sag 1.5 mm - 0.2 height at the footprint's corner.
  const bool dome = kind != 2 || rng.Chance(0.5);
  if (dome) {
    const double sag = rng.Uniform(1.5, 0.2 * d.height);
    const double r2 = d.plan.half_x * d.plan.half_x + d.plan.half_y * d.plan.half_y;
    plan.dome_radius = r2 / (2 * sag);
  }

  RimJointPlan& j = plan.joint;
  j.kind = kind == 0   ? RimJoint::kTongue
           : kind == 1 ? RimJoint::kGroove
           : kind == 2 ? RimJoint::kStep
                       : (rng.Chance(0.5) ? RimJoint::kTongue : RimJoint::kGroove);
  switch (j.kind) {
    case RimJoint::kTongue:
      j.width = rng.Uniform(0.3, 0.45) * t;
      j.outside = rng.Uniform(0.25, 0.75) * (t - j.width);
      j.height = rng.Uniform(0.8, 2.0);
      break;
    case RimJoint::kGroove:
      j.width = rng.Uniform(0.3, 0.45) * t;
      j.outside = rng.Uniform(0.3, 0.7) * (t - j.width);
      j.height = rng.Uniform(0.8, 2.5);
      break;
    case RimJoint::kStep: {
      const double lowered = rng.Uniform(0.35, 0.65) * t;
      j.outer_low = rng.Chance(0.6);
      j.outside = j.outer_low ? lowered : t - lowered;
      j.width = 0;
      j.height = rng.Uniform(1, 2.5);
      break;
    }
  }
  const double below_joint = d.height - j.height;

  const double ihx = shell_blocks::HalfExtentAt(d.plan.half_x, d.plan, t, t);
  const double ihy = shell_blocks::HalfExtentAt(d.plan.half_y, d.plan, t, t);
  // Ribs across the cavity at 0.18-0.22 of the inner half length (clear of the bosses
  // and of the opening bands).
  const int n_ribs = kind == 0 || kind == 3 ? 2 : kind == 1 ? 1 : 0;
  const int rib_side = rng.Chance(0.5) ? 1 : -1;
  for (int i = 0; i < n_ribs; ++i) {
    HandheldRib r;
    r.x = (i == 0 ? rib_side : -rib_side) * rng.Uniform(0.18, 0.22) * ihx;
    r.thickness = rng.Uniform(1.0, 1.6);
    r.top_z = below_joint - rng.Uniform(2, 4);
    r.draft_rad = rng.Uniform(0.5, 1.5) * M_PI / 180;
    r.top_round = rng.Uniform(0.3, 0.42) * r.thickness;
    plan.ribs.push_back(r);
  }
  // A boss pair merged into the ±Y walls near x = 0.
  {
    ScrewBoss b;
    b.x = rng.Uniform(-0.02, 0.02) * ihx;
    b.top_radius = rng.Uniform(2.5, 3.5);
    b.top_z = below_joint - rng.Uniform(2, 4);
    b.draft_rad = rng.Uniform(1, 2) * M_PI / 180;
    b.hole_radius = rng.Uniform(0.28, 0.34) * b.top_radius;
    b.hole_depth = rng.Uniform(2.5, std::min(5.0, b.top_z - t - 3));
    const double wall = shell_blocks::HalfExtentAt(d.plan.half_y, d.plan, t, b.top_z);
    for (int side : {1, -1}) {
      ScrewBoss bi = b;
      bi.side = side;
      bi.y = side * (wall - 0.55 * b.top_radius);
      plan.bosses.push_back(bi);
    }
  }
  plan.root_fillet = rng.Chance(0.5) ? rng.Uniform(0.3, 0.6) : 0;

  // Opening bands: |x| in [0.3 ihx, ihx - e], |y| < ihy - e, e clear of the bottom blend
  // and of the corner blends.
  const double e = std::max(d.bottom_radius + 4, d.plan.corner_radius + 1);
  const int s = rng.Chance(0.5) ? 1 : -1;
  const double band0 = 0.3 * ihx, band1 = ihx - e, half_y = ihy - e;
  auto band_rect = [&](int sign, double fx, double fy, double corner) {
    const double a = sign * band0, b = sign * band1;
    return InBand(std::min(a, b), std::max(a, b), half_y, fx, fy, corner);
  };
  auto buttons_in = [&](int sign) {
    const double x = sign * (band0 + band1) / 2;
    const int n = rng.UniformInt(2, 4);
    const double radius = rng.Uniform(2, 4);
    const double chamfer = std::min(rng.Uniform(0.4, 0.8), 0.35 * t);
    const double pitch = std::min(2 * radius + rng.Uniform(4, 8),
                                  2 * (half_y - radius) / std::max(1, n - 1));
    for (int k = 0; k < n; ++k) {
      ButtonHole h;
      h.x = x;
      h.y = (k - (n - 1) / 2.0) * pitch;
      h.radius = radius;
      h.chamfer = chamfer;
      // The drill ends 1 mm above the inner skin over its disk. The inner dome rises
      // towards the corners: a drill ending at a fixed height (half the part's) stopped
      // in or just below it on some seeds, leaving a sealed floor or a sliver of its end
      // face, a blind hole labeled through (handheld-1 seed 17, handheld-0 seed 19).
      h.top_z = std::max(d.height / 2 - 5, InnerSkinZ(plan, std::hypot(h.x, h.y) + radius) + 1);
      plan.buttons.push_back(h);
    }
  };
  const bool window = kind != 1;
  if (window) {
    plan.has_window = true;
    plan.window = band_rect(kind == 2 ? -s : s, rng.Uniform(0.9, 0.96),
                            rng.Uniform(0.85, 0.95), rng.Uniform(2, 5));
  }
  if (door) {
    plan.has_door = true;
    plan.ledge = rng.Uniform(1.5, 2.5);
    plan.recess_depth = rng.Uniform(0.35, 0.5) * t;
    const PlanRoundRect recess = band_rect(s, rng.Uniform(0.92, 0.98), rng.Uniform(0.9, 0.97),
                                           rng.Uniform(3, 6));
    plan.door = recess;
    plan.door.hx -= plan.ledge;
    plan.door.hy -= plan.ledge;
    plan.door.corner = std::max(0.5, recess.corner - plan.ledge);
  }
  if (kind != 2) buttons_in(-s);
  return plan;
}

namespace {

constexpr char kRimTop[] = "rim top";

// A solid of the blank's shape inset by `inset` from the outer skin, up to z1: drafted
// sides, corners rounded with corner_radius - inset, the dome (sphere of dome_radius -
// inset about the same centre) or the flat bottom at z = inset, bottom edges rounded with
// bottom_radius - inset (left out if `blend` is false). Radii below kMinRadius vanish.
absl::StatusOr<LabeledShape> PillowBlock(const HandheldPlan& p, double inset, double z1,
                                         bool blend, FaceType wall, FaceType bottom,
                                         const std::string& what, const FaceRole& top) {
  const ShellDims& d = p.dims;
  shell_blocks::Plan sharp = d.plan;
  sharp.corner_radius = inset;  // corners blended below, together with the bottom
  const bool dome = p.dome_radius > 0;
  const std::string bottom_name = absl::StrCat(what, " bottom", dome ? " (pillowed dome)" : "");
  absl::StatusOr<LabeledShape> block = shell_blocks::Block(
      sharp, inset, dome ? inset - 1 : inset, z1, 0, [&](BlockFace f) {
        switch (f) {
          case BlockFace::kBottom: return Role(bottom, bottom_name);
          case BlockFace::kTop: return top;
          default: return Role(wall, shell_blocks::SideOrigin(what + " wall", f));
        }
      });
  if (!block.ok()) return block.status();
  if (dome) {
    TopoDS_Shape sphere;
    try {
      // Axis along X, so neither pole nor seam lies on the bottom.
      sphere = BRepPrimAPI_MakeSphere(gp_Ax2(gp_Pnt(0, 0, p.dome_radius), gp_Dir(1, 0, 0),
                                             gp_Dir(0, 0, 1)),
                                      p.dome_radius - inset)
                   .Shape();
    } catch (const Standard_Failure& e) {
      return absl::InternalError(absl::StrCat("dome sphere: ", OcctMessage(e)));
    }
    absl::StatusOr<LabeledShape> ball = LabelAll(sphere, Role(bottom, bottom_name));
    if (!ball.ok()) return ball.status();
    block = Common(*block, *ball);
    if (!block.ok()) return block.status();
  }
  // Corners and bottom edges in one fillet (shell_blocks::Block: faces that survive the
  // STEP round trip).
  std::vector<FilletEdge> fillets;
  const double corner = d.plan.corner_radius - inset, under = d.bottom_radius - inset;
  for (const TopoDS_Edge& e :
       shell_blocks::SelectEdges(*block, [&](const FaceRole& a, const FaceRole& b) {
         return a.origin != b.origin && shell_blocks::IsBlockSide(a) &&
                shell_blocks::IsBlockSide(b);
       })) {
    if (corner > shell_blocks::kMinRadius) fillets.push_back({e, corner});
  }
  if (blend && under > shell_blocks::kMinRadius) {
    for (const TopoDS_Edge& e :
         shell_blocks::SelectEdges(*block, [&](const FaceRole& a, const FaceRole& b) {
           return a.origin == bottom_name && shell_blocks::IsBlockSide(b);
         })) {
      fillets.push_back({e, under});
    }
  }
  if (fillets.empty()) return block;
  return FilletEdges(*block, fillets);
}

// Every face of a rim tool is a transition face (families_rim.cc).
shell_blocks::BlockRoleFn RimToolRoles(const std::string& side_name,
                                       const std::string& bottom_name) {
  return [=](BlockFace f) {
    switch (f) {
      case BlockFace::kBottom: return Role(FaceType::kTransition, bottom_name);
      case BlockFace::kTop:
        return Role(FaceType::kTransition, "rim tool cap (outside the part)");
      default:
        return Role(FaceType::kTransition, shell_blocks::SideOrigin(side_name, f));
    }
  };
}

// The cutting tool of the rim joint (its faces become the joint's faces): as
// families_rim.cc's rim_extruded_ridge, rim_depressed_ridge and rim_step, with tools of
// blocks inset from the outer skin (drafted like it).
absl::StatusOr<LabeledShape> JointTool(const HandheldPlan& p) {
  const ShellDims& d = p.dims;
  const RimJointPlan& j = p.joint;
  const std::string n = kRimJointName;
  auto slab = [&](double z0, const std::string& bottom) {
    return shell_blocks::SlabTool(d, z0, d.height + 1, Role(FaceType::kTransition, bottom),
                                  Role(FaceType::kTransition, "rim slab (outside the part)"));
  };
  switch (j.kind) {
    case RimJoint::kTongue: {
      absl::StatusOr<LabeledShape> outer = shell_blocks::Block(
          d.plan, j.outside, d.height - j.height - 1, d.height + 2, 0,
          RimToolRoles(n + " tongue outer side (extruded ridge, 4.2.2)", "-"));
      if (!outer.ok()) return outer.status();
      absl::StatusOr<LabeledShape> inner = shell_blocks::Block(
          d.plan, j.outside + j.width, d.height - j.height - 2, d.height + 3, 0,
          RimToolRoles(n + " tongue inner side (extruded ridge, 4.2.2)", "-"));
      if (!inner.ok()) return inner.status();
      absl::StatusOr<LabeledShape> band = Cut(*outer, *inner);
      if (!band.ok()) return band.status();
      absl::StatusOr<LabeledShape> ledges =
          slab(d.height - j.height, n + " ledge beside the tongue (4.2.2)");
      if (!ledges.ok()) return ledges.status();
      return Cut(*ledges, *band);
    }
    case RimJoint::kGroove: {
      absl::StatusOr<LabeledShape> outer = shell_blocks::Block(
          d.plan, j.outside, d.height - j.height, d.height + 2, 0,
          RimToolRoles(n + " groove outer side (depressed ridge, 4.2.3)",
                       n + " groove bottom (depressed ridge, 4.2.3)"));
      if (!outer.ok()) return outer.status();
      absl::StatusOr<LabeledShape> inner = shell_blocks::Block(
          d.plan, j.outside + j.width, d.height - j.height - 1, d.height + 3, 0,
          RimToolRoles(n + " groove inner side (depressed ridge, 4.2.3)", "-"));
      if (!inner.ok()) return inner.status();
      return Cut(*outer, *inner);
    }
    case RimJoint::kStep: {
      if (j.outer_low) {
        absl::StatusOr<LabeledShape> low = slab(d.height - j.height, n + " step lower face (3 (2))");
        if (!low.ok()) return low.status();
        absl::StatusOr<LabeledShape> keep =
            shell_blocks::Block(d.plan, j.outside, d.height - j.height - 1, d.height + 2, 0,
                                RimToolRoles(n + " step riser (3 (2))", "-"));
        if (!keep.ok()) return keep.status();
        return Cut(*low, *keep);
      }
      return shell_blocks::Block(d.plan, j.outside, d.height - j.height, d.height + 2, 0,
                                 RimToolRoles(n + " step riser (3 (2))",
                                              n + " step lower face (3 (2))"));
    }
  }
  return absl::InternalError("rim joint: unknown kind");
}

// A rib box across the cavity, its X-normal sides drafted about the top plane (thinner
// at the top), both top edges rounded; clipped to `mid`.
absl::StatusOr<LabeledShape> Rib(const HandheldRib& r, int index, double far,
                                 const LabeledShape& mid) {
  const std::string name = HandheldRibName(index);
  absl::StatusOr<LabeledShape> box;
  std::vector<TopoDS_Face> sides;
  const std::string top_origin = name + " top (inner protrusion, 4.3.4)";
  const std::string side_origin = name + " side (drafted; inner protrusion, 4.3.1 (3), 4.3.4)";
  try {
    BRepPrimAPI_MakeBox make(gp_Pnt(r.x - r.thickness / 2, -far, 0),
                             gp_Pnt(r.x + r.thickness / 2, far, r.top_z));
    make.Build();
    sides = {make.BackFace(), make.FrontFace()};
    const TopoDS_Face top = make.TopFace();
    box = LabelShape(make.Shape(), [&](const TopoDS_Face& f) -> std::optional<FaceRole> {
      if (f.IsSame(top)) return Role(FaceType::kInnerProtrusion, top_origin);
      if (f.IsSame(sides[0]) || f.IsSame(sides[1])) {
        return Role(FaceType::kInnerProtrusion, side_origin);
      }
      return Role(FaceType::kInnerProtrusion, name + " end (buried in the wall)");
    });
  } catch (const Standard_Failure& e) {
    return absl::InternalError(absl::StrCat(name, ": ", OcctMessage(e)));
  }
  if (!box.ok()) return box.status();
  box = Draft(*box, sides, gp_Dir(0, 0, 1), r.draft_rad,
              gp_Pln(gp_Pnt(0, 0, r.top_z), gp_Dir(0, 0, 1)));
  if (!box.ok()) return box.status();
  box = shell_blocks::FilletSelected(
      *box,
      [&](const FaceRole& a, const FaceRole& b) {
        return a.origin == top_origin && b.origin == side_origin;
      },
      r.top_round);
  if (!box.ok()) return box.status();
  return Common(*box, mid);
}

// A rounded-rectangle prism from z0 to z1, every face `role`.
absl::StatusOr<LabeledShape> RoundRectPrism(const PlanRoundRect& r, double z0, double z1,
                                            const FaceRole& role) {
  shell_blocks::Plan plan;
  plan.half_x = r.hx;
  plan.half_y = r.hy;
  plan.draft_rad = 0;
  plan.corner_radius = r.corner;
  absl::StatusOr<LabeledShape> prism =
      shell_blocks::Block(plan, 0, z0, z1, 0, [&](BlockFace f) {
        FaceRole out = role;
        if (f != BlockFace::kBottom && f != BlockFace::kTop) {
          out.origin = shell_blocks::SideOrigin(role.origin, f);
        }
        return out;
      });
  if (!prism.ok()) return prism.status();
  gp_Trsf move;
  move.SetTranslation(gp_Vec(r.cx, r.cy, 0));
  return Transform(*prism, move);
}

bool HasPrefix(const FaceRole& r, const char* prefix) {
  return absl::StartsWith(r.origin, prefix);
}

absl::StatusOr<LabeledShape> BuildShape(const HandheldPlan& plan) {
  const ShellDims& d = plan.dims;
  const double t = d.thickness;
  const FaceRole rim = Role(FaceType::kTransition, kRimTop);
  // The blank; a bottom blend OCCT cannot build on the dome is left out on every skin.
  bool blend = true;
  absl::StatusOr<LabeledShape> blank = PillowBlock(
      plan, 0, d.height, blend, FaceType::kOuterWall, FaceType::kOuterBottom, "outer", rim);
  if (!blank.ok()) {
    blend = false;
    blank = PillowBlock(plan, 0, d.height, blend, FaceType::kOuterWall,
                        FaceType::kOuterBottom, "outer", rim);
  }
  if (!blank.ok()) return blank.status();
  // Hollow it as CAD users do (MakeThickSolid through the top); where OCCT cannot, cut
  // out the same inner skin built directly.
  absl::StatusOr<LabeledShape> part =
      ThickSolid(*blank, blank->FacesWith(FaceType::kTransition), -t, InnerTwinRole,
                 SimpleRimRole);
  if (!part.ok() || !part->Validate("handheld shell").ok() ||
      !BRepCheck_Analyzer(part->shape).IsValid()) {
    absl::StatusOr<LabeledShape> cavity =
        PillowBlock(plan, t, d.height + 5, blend, FaceType::kInnerWall,
                    FaceType::kInnerBottom, "inner",
                    Role(FaceType::kTransition, "cavity cap (outside the part)"));
    if (!cavity.ok()) return cavity.status();
    part = Cut(*blank, *cavity);
    if (!part.ok()) return part.status();
  }

  // Rim joint.
  {
    absl::StatusOr<LabeledShape> tool = JointTool(plan);
    if (!tool.ok()) return tool.status();
    part = Cut(*part, *tool);
    if (!part.ok()) return part.status();
  }

  // Mid-surface solid: ribs and bosses clipped to it have their roots buried in the shell.
  absl::StatusOr<LabeledShape> mid =
      PillowBlock(plan, t / 2, d.height + 5, blend, FaceType::kInnerProtrusion,
                  FaceType::kInnerProtrusion, "root (buried in the shell):",
                  Role(FaceType::kInnerProtrusion, "root cap (outside the part)"));
  if (!mid.ok()) return mid.status();
  const double far = d.plan.half_x + d.plan.half_y + 10;
  std::vector<LabeledShape> inside;
  for (size_t i = 0; i < plan.ribs.size(); ++i) {
    absl::StatusOr<LabeledShape> rib = Rib(plan.ribs[i], static_cast<int>(i), far, *mid);
    if (!rib.ok()) return rib.status();
    inside.push_back(*std::move(rib));
  }
  try {
    for (size_t i = 0; i < plan.bosses.size(); ++i) {
      const ScrewBoss& b = plan.bosses[i];
      const double foot = b.top_radius + b.top_z * std::tan(b.draft_rad);
      absl::StatusOr<LabeledShape> boss = LabelAll(
          BRepPrimAPI_MakeCone(gp_Ax2(gp_Pnt(b.x, b.y, 0), gp_Dir(0, 0, 1)), foot,
                               b.top_radius, b.top_z)
              .Shape(),
          Role(FaceType::kInnerProtrusion,
               absl::StrCat(ScrewBossName(static_cast<int>(i)),
                            ": conical boss merged into the wall (inner protrusion, 4.3.4)")));
      if (!boss.ok()) return boss.status();
      boss = Common(*boss, *mid);
      if (!boss.ok()) return boss.status();
      inside.push_back(*std::move(boss));
    }
  } catch (const Standard_Failure& e) {
    return absl::InternalError(absl::StrCat("bosses: ", OcctMessage(e)));
  }
  if (!inside.empty()) {
    part = Fuse(*part, MakeCompound(inside));
    if (!part.ok()) return part.status();
  }
  // Root fillets (4.3 intro: protrusion > bottom > wall); left out if OCCT cannot.
  {
    absl::StatusOr<LabeledShape> filleted = shell_blocks::FilletSelected(
        *part,
        [](const FaceRole& a, const FaceRole& b) {
          return !a.fillet && (HasPrefix(a, "handheld rib") || HasPrefix(a, "screw boss")) &&
                 (Accepts(b, FaceType::kInnerBottom) || Accepts(b, FaceType::kInnerWall));
        },
        plan.root_fillet);
    if (filleted.ok()) part = *std::move(filleted);
  }

  // Blind screw holes in the boss tops.
  std::vector<LabeledShape> cuts;
  try {
    for (size_t i = 0; i < plan.bosses.size(); ++i) {
      const ScrewBoss& b = plan.bosses[i];
      absl::StatusOr<LabeledShape> hole = LabelAll(
          BRepPrimAPI_MakeCylinder(
              gp_Ax2(gp_Pnt(b.x, b.y, b.top_z - b.hole_depth), gp_Dir(0, 0, 1)),
              b.hole_radius, b.hole_depth + 1)
              .Shape(),
          Role(FaceType::kInnerProtrusion,
               absl::StrCat(ScrewBossName(static_cast<int>(i)),
                            " screw hole: blind hole in the boss top (inner protrusion, "
                            "4.3.4 (1))")));
      if (!hole.ok()) return hole.status();
      cuts.push_back(*std::move(hole));
    }
  } catch (const Standard_Failure& e) {
    return absl::InternalError(absl::StrCat("boss holes: ", OcctMessage(e)));
  }

  // The battery door's recess from the outside, concentric with the dome.
  if (plan.has_door) {
    PlanRoundRect recess = plan.door;
    recess.hx += plan.ledge;
    recess.hy += plan.ledge;
    recess.corner += plan.ledge;
    const FaceRole side = Role(FaceType::kOuterBottom,
                               absl::StrCat(kDoorRecessName,
                                            " side (outer bottom, 4.4.3.4 Step 6 (1))"));
    const FaceRole floor = Role(
        FaceType::kOuterBottom,
        absl::StrCat(kDoorRecessName, " ledge (faces down with the bottom: outer bottom)"));
    absl::StatusOr<LabeledShape> tool;
    if (plan.dome_radius > 0) {
      tool = RoundRectPrism(recess, -5, d.height, side);
      if (!tool.ok()) return tool.status();
      TopoDS_Shape sphere;
      try {
        sphere = BRepPrimAPI_MakeSphere(gp_Ax2(gp_Pnt(0, 0, plan.dome_radius),
                                               gp_Dir(1, 0, 0), gp_Dir(0, 0, 1)),
                                        plan.dome_radius - plan.recess_depth)
                     .Shape();
      } catch (const Standard_Failure& e) {
        return absl::InternalError(absl::StrCat("recess sphere: ", OcctMessage(e)));
      }
      absl::StatusOr<LabeledShape> ball = LabelAll(sphere, floor);
      if (!ball.ok()) return ball.status();
      tool = Cut(*tool, *ball);
    } else {
      tool = RoundRectPrism(recess, -5, plan.recess_depth, side);
      if (!tool.ok()) return tool.status();
      // The prism's top is the ledge.
      for (auto& [face, role] : tool->roles) {
        if (role.origin == side.origin) role = floor;
      }
    }
    if (!tool.ok()) return tool.status();
    part = Cut(*part, *tool);
    if (!part.ok()) return part.status();
  }
  // Openings through the bottom: door and window (TRANSITION lining), buttons.
  if (plan.has_door) {
    absl::StatusOr<LabeledShape> opening = RoundRectPrism(
        plan.door, -5, d.height + 1,
        Role(FaceType::kTransition,
             absl::StrCat(kBatteryDoorName, " lining (above l_max: 4.1.5 (c), transition)")));
    if (!opening.ok()) return opening.status();
    cuts.push_back(*std::move(opening));
  }
  if (plan.has_window) {
    absl::StatusOr<LabeledShape> opening = RoundRectPrism(
        plan.window, -5, d.height + 1,
        Role(FaceType::kTransition,
             absl::StrCat(kDisplayWindowName, " lining (above l_max: 4.1.5 (c), transition)")));
    if (!opening.ok()) return opening.status();
    cuts.push_back(*std::move(opening));
  }
  try {
    for (size_t i = 0; i < plan.buttons.size(); ++i) {
      const ButtonHole& h = plan.buttons[i];
      absl::StatusOr<LabeledShape> hole = LabelAll(
          BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(h.x, h.y, -5), gp_Dir(0, 0, 1)), h.radius,
                                   h.top_z + 5)
              .Shape(),
          Role(FaceType::kThroughHole,
               absl::StrCat(ButtonHoleName(static_cast<int>(i)),
                            ": round hole through the bottom below l_max (paper 3, holes)")));
      if (!hole.ok()) return hole.status();
      cuts.push_back(*std::move(hole));
    }
  } catch (const Standard_Failure& e) {
    return absl::InternalError(absl::StrCat("buttons: ", OcctMessage(e)));
  }
  if (!cuts.empty()) {
    part = Cut(*part, MakeCompound(cuts));
    if (!part.ok()) return part.status();
  }
  // Outer-edge chamfers of the button holes (part of the opening: THROUGH_HOLE); left out
  // if OCCT cannot build them on the dome.
  if (!plan.buttons.empty()) {
    std::vector<FilletEdge> edges;
    for (const TopoDS_Edge& e :
         shell_blocks::SelectEdges(*part, [](const FaceRole& a, const FaceRole& b) {
           return HasPrefix(a, "button hole") && Accepts(b, FaceType::kOuterBottom);
         })) {
      edges.push_back({e, plan.buttons[0].chamfer});
    }
    absl::StatusOr<LabeledShape> chamfered = ChamferEdges(
        *part, edges,
        Role(FaceType::kThroughHole, "button hole chamfer (part of the opening, paper 3)"));
    if (chamfered.ok()) part = *std::move(chamfered);
  }
  return part;
}

}  // namespace

absl::StatusOr<LabeledPart> BuildHandheld(int variant, uint32_t seed) {
  const HandheldPlan plan = PlanHandheld(variant, seed);
  absl::StatusOr<LabeledShape> shape = BuildShape(plan);
  if (!shape.ok()) {
    return absl::Status(shape.status().code(),
                        absl::StrCat("handheld-", variant, ": ", shape.status().message()));
  }
  PartTypes types;
  types.transition = plan.Transition();
  // Few, separate features: NON_CONCAVE wall (3, Fig. 3b) and bottom (4.4.2).
  return FinishPart("handheld", variant, seed, *shape, types);
}

}  // namespace shellseg::gen
