// Family sleeves (families_sleeves.h): tubes open at both ends, tubes on a collar plate,
// display bezels; keys in the bore and bosses outside. Built with the block kit
// (shell_blocks.h) and drafted cones, every face labeled by its construction.
#include "tests/gen/families_sleeves.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include <BRepAdaptor_Surface.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCone.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <Standard_Failure.hxx>
#include <gp_Ax1.hxx>
#include <gp_Ax2.hxx>
#include <gp_Trsf.hxx>

#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "tests/gen/families.h"
#include "tests/gen/labeled_shape.h"

namespace shellseg::gen {

using shell_blocks::BlockFace;

double SleevesPlan::OuterHalfX(double z) const {
  return tube.half_x + z * std::tan(tube.draft_rad);
}
double SleevesPlan::OuterHalfY(double z) const {
  return (shape == SleeveShape::kRound ? tube.half_x : tube.half_y) +
         z * std::tan(tube.draft_rad);
}

std::string KeyName(int index) { return absl::StrCat("bore key ", index); }
std::string SleeveBossName(int index) { return absl::StrCat("outside boss ", index); }

namespace {

constexpr double kDeg = M_PI / 180;

// Half extent of the outer skin at height z along polar angle `angle` (round: the radius;
// rectangular: the side the angle points at, angles being multiples of π/2 there).
double OuterReach(const SleevesPlan& p, double angle, double z) {
  if (p.shape == SleeveShape::kRound) return p.OuterHalfX(z);
  return std::fabs(std::cos(angle)) > 0.5 ? p.OuterHalfX(z) : p.OuterHalfY(z);
}

// Keys on a rectangular tube sit on the middle of distinct sides; bosses on the other
// sides, clear of the corner fillets.
void PlanKeysAndBosses(Rng& rng, int keys, int bosses, SleevesPlan& p) {
  const double t = p.thickness, h = p.height;
  std::vector<double> key_angles, boss_angles;
  if (p.shape == SleeveShape::kRound) {
    const double phase = rng.Uniform(0, 2 * M_PI);
    for (int k = 0; k < keys; ++k) key_angles.push_back(phase + 2 * M_PI * k / keys);
    // Bosses half-way between keys (or anywhere without keys).
    const double step = keys > 0 ? 2 * M_PI / keys : 2 * M_PI / std::max(1, bosses);
    for (int b = 0; b < bosses; ++b) boss_angles.push_back(phase + step * (b + 0.5));
  } else {
    std::vector<int> sides = {0, 1, 2, 3};
    const int first = rng.UniformInt(0, 3);
    std::rotate(sides.begin(), sides.begin() + first, sides.end());
    for (int k = 0; k < keys && k < 4; ++k) key_angles.push_back(sides[k] * M_PI / 2);
    // A boss on a side opposite a key or a free one: it is outside, the key inside.
    for (int b = 0; b < bosses && b < 4; ++b) boss_angles.push_back(sides[3 - b] * M_PI / 2);
  }
  const double bore_r = std::min(p.OuterHalfX(0), p.OuterHalfY(0)) - t;
  for (double a : key_angles) {
    SleeveKey k;
    k.angle_rad = a;
    k.width = rng.Uniform(1.5, 3.0);
    k.depth = rng.Uniform(1.0, std::min(3.0, 0.2 * bore_r));
    k.top_z = rng.Uniform(0.5, 0.85) * h;
    p.keys.push_back(k);
  }
  // Flat room on a rectangular side (clear of the corner fillets), arc room on a round one.
  double room = p.shape == SleeveShape::kRound
                    ? 0.5 * (p.OuterHalfX(0) - 0.5 * t) * (2 * M_PI / std::max(1, keys)) - 2.0
                    : std::min(p.tube.half_x, p.tube.half_y) - p.tube.corner_radius - 1.0;
  for (double a : boss_angles) {
    SleeveBoss b;
    b.angle_rad = a;
    b.radius = std::min(rng.Uniform(2.0, 4.0), room);
    if (b.radius < 1.2) continue;
    b.reach = rng.Uniform(2.0, 5.0);
    // Clear of the ends and of a collar by 3 mm.
    double lo = b.radius + 3, hi = h - b.radius - 3;
    if (p.collar == CollarPlace::kMidHeight) {
      // Below or above the collar, whichever has room.
      const double below_hi = p.collar_z0 - b.radius - 3;
      const double above_lo = p.collar_z0 + p.collar_thickness + b.radius + 3;
      if (hi - above_lo > below_hi - lo) lo = above_lo; else hi = below_hi;
    } else if (p.collar == CollarPlace::kFoot) {
      lo = p.collar_thickness + b.radius + 3;
    }
    if (hi <= lo) continue;
    b.z = rng.Uniform(lo, hi);
    p.bosses.push_back(b);
  }
}

void PlanCollar(Rng& rng, CollarPlace place, SleevesPlan& p) {
  p.collar = place;
  p.collar_thickness = rng.Uniform(std::max(2.0, p.thickness), 5.0);
  // A collar at mid-height sits in the lower part (0.2-0.4 of the length): a part near
  // symmetric about its middle shows no mould opening its shape can tell (the cavity
  // scores of core/opening_direction.h cancel), and its labels would have no direction.
  p.collar_z0 = place == CollarPlace::kFoot ? 0.0 : rng.Uniform(0.2, 0.4) * p.height;
  const double top = p.collar_z0 + p.collar_thickness;
  const double margin = rng.Uniform(4.0, 12.0);
  p.collar_plan.draft_rad = p.tube.draft_rad;
  // Half extents `margin` beyond the tube's outside at the collar's top, drafted like it.
  const double tan_d = std::tan(p.tube.draft_rad);
  p.collar_plan.half_x = p.OuterHalfX(top) + margin - top * tan_d;
  p.collar_plan.half_y = p.OuterHalfY(top) + margin - top * tan_d;
  p.collar_plan.corner_radius = rng.Uniform(1.0, std::min(8.0, margin + 2.0));
  p.collar_root_fillet = rng.Chance(0.5) ? rng.Uniform(0.5, std::min(2.0, 0.5 * margin)) : 0.0;
}

void PlanTube(Rng& rng, SleeveShape shape, SleevesPlan& p) {
  p.shape = shape;
  p.thickness = rng.Uniform(1.2, 3.0);
  const double t = p.thickness;
  p.tube.draft_rad = rng.Uniform(1.0, 4.0) * kDeg;
  if (shape == SleeveShape::kRound) {
    p.tube.half_x = rng.Uniform(10, 28);
    p.tube.half_y = p.tube.half_x;
    p.tube.corner_radius = 0;
  } else {
    p.tube.half_x = rng.Uniform(12, 35);
    p.tube.half_y = rng.Uniform(8, std::min(25.0, p.tube.half_x));
    p.tube.corner_radius = rng.Uniform(t + 0.5, t + std::min(6.0, p.tube.half_y / 3));
  }
  p.height = rng.Uniform(25, 60);
}

}  // namespace

SleevesPlan PlanSleeves(int variant, uint32_t seed) {
  Rng rng("sleeves", variant, seed);
  SleevesPlan p;
  switch (variant % 4) {
    case 0: {
      const bool round = rng.Chance(0.5);
      PlanTube(rng, round ? SleeveShape::kRound : SleeveShape::kRectangular, p);
      // A round tube has 4 faces of its own: 4-6 keys (a splined sleeve) and a boss give
      // it the generator's 20 faces at least.
      if (round) {
        PlanKeysAndBosses(rng, rng.UniformInt(4, 6), rng.UniformInt(1, 2), p);
      } else {
        PlanKeysAndBosses(rng, rng.UniformInt(2, 4), rng.UniformInt(0, 2), p);
      }
      break;
    }
    case 1:
      PlanTube(rng, SleeveShape::kRectangular, p);
      PlanCollar(rng, CollarPlace::kFoot, p);
      break;
    case 2: {
      const bool round = rng.Chance(0.5);
      PlanTube(rng, round ? SleeveShape::kRound : SleeveShape::kRectangular, p);
      PlanCollar(rng, CollarPlace::kMidHeight, p);
      const int keys = round ? rng.UniformInt(2, 4) : (rng.Chance(0.5) ? rng.UniformInt(1, 2) : 0);
      PlanKeysAndBosses(rng, keys, rng.Chance(0.6) ? 1 : 0, p);
      break;
    }
    default: {
      p.bezel = true;
      p.shape = SleeveShape::kRectangular;
      p.thickness = rng.Uniform(1.2, 2.5);
      const double t = p.thickness;
      p.tube.half_x = rng.Uniform(35, 70);
      p.tube.half_y = rng.Uniform(22, std::min(45.0, p.tube.half_x));
      p.tube.draft_rad = rng.Uniform(1.0, 4.0) * kDeg;
      p.tube.corner_radius = rng.Uniform(t + 1.5, t + 8.0);
      p.height = rng.Uniform(8, 16);
      p.front_radius = rng.Chance(0.5) ? rng.Uniform(t + 0.5, t + 2.0) : 0.0;
      // The lip reaches past the cavity's bottom fillet (front_radius - t) by 1.5 mm+.
      p.lip_width = rng.Uniform(std::max(3.0, p.front_radius - t + 1.5), 8.0);
      p.rim_inner_fillet = rng.Chance(0.5) ? rng.Uniform(0.3, 0.4 * t) : 0.0;
      break;
    }
  }
  return p;
}

namespace {

// The tube's skin inset by `inset` between z0 and z1: a drafted cone (round) or a drafted,
// corner-filleted block (rectangular). Sides `side_type` with origin `side_what`.
absl::StatusOr<LabeledShape> TubeSolid(const SleevesPlan& p, double inset, double z0, double z1,
                                       const FaceRole& bottom, const FaceRole& top,
                                       FaceType side_type, const std::string& side_what) {
  if (p.shape == SleeveShape::kRectangular) {
    return shell_blocks::Block(p.tube, inset, z0, z1, 0, [&](BlockFace f) {
      switch (f) {
        case BlockFace::kBottom: return bottom;
        case BlockFace::kTop: return top;
        default: return Role(side_type, shell_blocks::SideOrigin(side_what, f));
      }
    });
  }
  const double r0 = p.OuterHalfX(z0) - inset / std::cos(p.tube.draft_rad);
  const double r1 = p.OuterHalfX(z1) - inset / std::cos(p.tube.draft_rad);
  if (!(r0 > 0 && r1 > 0 && z1 > z0)) {
    return absl::InvalidArgumentError(absl::StrCat("tube inset ", inset, " is empty"));
  }
  try {
    BRepPrimAPI_MakeCone cone(gp_Ax2(gp_Pnt(0, 0, z0), gp_Dir(0, 0, 1)), r0, r1, z1 - z0);
    cone.Build();
    const FaceRole side = Role(side_type, absl::StrCat(side_what, " (round)"));
    return LabelShape(cone.Shape(), [&](const TopoDS_Face& f) -> std::optional<FaceRole> {
      BRepAdaptor_Surface s(f, false);
      if (s.GetType() != GeomAbs_Plane) return side;
      gp_Dir n = s.Plane().Axis().Direction();
      if (f.Orientation() == TopAbs_REVERSED) n.Reverse();
      return n.Z() > 0 ? top : bottom;
    });
  } catch (const Standard_Failure& e) {
    return absl::InternalError(absl::StrCat("tube cone: ", OcctMessage(e)));
  }
}

// The solid inside the wall's mid-surface, over the whole height and beyond: keys are
// clipped to it and bosses cut by it, so their roots end buried in the wall.
absl::StatusOr<LabeledShape> MidSolid(const SleevesPlan& p, const FaceRole& role) {
  return TubeSolid(p, 0.5 * p.thickness, -1, p.height + 1, role, role, role.accepted[0],
                   role.origin);
}

absl::StatusOr<LabeledShape> Rotated(const LabeledShape& s, double angle) {
  gp_Trsf rot;
  rot.SetRotation(gp_Ax1(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1)), angle);
  return Transform(s, rot);
}

absl::StatusOr<LabeledShape> KeySolid(const SleevesPlan& p, const SleeveKey& k, int index,
                                      const LabeledShape& mid) {
  const std::string name = KeyName(index);
  const double bore = OuterReach(p, k.angle_rad, 0) - p.thickness / std::cos(p.tube.draft_rad);
  const double out = OuterReach(p, k.angle_rad, p.height) + 1;
  absl::StatusOr<LabeledShape> key;
  try {
    BRepPrimAPI_MakeBox box(gp_Pnt(bore - k.depth, -0.5 * k.width, 0),
                            gp_Pnt(out, 0.5 * k.width, k.top_z));
    box.Build();
    const TopoDS_Face end = box.BottomFace();
    key = LabelShape(box.Shape(), [&](const TopoDS_Face& f) -> std::optional<FaceRole> {
      if (f.IsSame(end)) {
        return Role(FaceType::kOuterBottom,
                    absl::StrCat(name, " end in the -Z end face (one mould face with it)"));
      }
      return Role(FaceType::kInnerProtrusion, absl::StrCat(name, " (stands in the bore, 3)"));
    });
  } catch (const Standard_Failure& e) {
    return absl::InternalError(absl::StrCat(name, ": ", OcctMessage(e)));
  }
  if (!key.ok()) return key.status();
  key = Rotated(*key, k.angle_rad);
  if (!key.ok()) return key.status();
  return Common(*key, mid);
}

absl::StatusOr<LabeledShape> BossSolid(const SleevesPlan& p, const SleeveBoss& b, int index,
                                       const LabeledShape& mid) {
  const std::string name = SleeveBossName(index);
  absl::StatusOr<LabeledShape> boss;
  try {
    BRepPrimAPI_MakeCylinder cyl(gp_Ax2(gp_Pnt(0, 0, b.z), gp_Dir(1, 0, 0)), b.radius,
                                 OuterReach(p, b.angle_rad, b.z) + b.reach);
    boss = LabelAll(cyl.Shape(),
                    Role(FaceType::kOuterProtrusion,
                         absl::StrCat(name, " (stands out of the outer wall, 4.4.5)")));
  } catch (const Standard_Failure& e) {
    return absl::InternalError(absl::StrCat(name, ": ", OcctMessage(e)));
  }
  if (!boss.ok()) return boss.status();
  boss = Rotated(*boss, b.angle_rad);
  if (!boss.ok()) return boss.status();
  return Cut(*boss, mid);
}

absl::Status Named(const absl::Status& s, int variant) {
  return absl::Status(s.code(), absl::StrCat("sleeves-", variant, ": ", s.message()));
}

const FaceRole& RimRole() {
  static const FaceRole* const kRole = new FaceRole(
      Role(FaceType::kTransition,
           "opening-side end (+Z): rim joining bore and outside, simple transition (Fig. 2a)"));
  return *kRole;
}

absl::StatusOr<LabeledShape> BuildBezel(const SleevesPlan& p) {
  shell_blocks::ShellDims d;
  d.plan = p.tube;
  d.height = p.height;
  d.thickness = p.thickness;
  d.bottom_radius = p.front_radius;
  absl::StatusOr<LabeledShape> part = shell_blocks::OuterBody(d, p.height, RimRole());
  if (!part.ok()) return part.status();
  absl::StatusOr<LabeledShape> cavity =
      shell_blocks::Cavity(d, p.thickness, std::max(0.0, p.front_radius - p.thickness));
  if (!cavity.ok()) return cavity.status();
  part = Cut(*part, *cavity);
  if (!part.ok()) return part.status();
  const FaceRole lining = Role(
      FaceType::kTransition,
      "display window lining: a through opening far above l_max (4.1.5 (c), families_openings.h)");
  absl::StatusOr<LabeledShape> window =
      shell_blocks::Block(p.tube, p.thickness + p.lip_width, -1, p.thickness + 1, 0,
                          [&](BlockFace) { return lining; });
  if (!window.ok()) return window.status();
  part = Cut(*part, *window);
  if (!part.ok()) return part.status();
  return shell_blocks::FilletSelected(
      *part,
      [](const FaceRole& a, const FaceRole& b) {
        return shell_blocks::OriginIs(a, RimRole().origin) &&
               shell_blocks::Accepts(b, FaceType::kInnerWall);
      },
      p.rim_inner_fillet);
}

absl::StatusOr<LabeledShape> BuildTube(const SleevesPlan& p) {
  const double t = p.thickness, h = p.height;
  const FaceRole far_end = Role(
      FaceType::kOuterBottom,
      "far end (-Z): the outer skin seen from below, the bottom shrunk to a ring (4.4.1)");
  // On a collar at the foot the tube starts inside the plate (its foot face is buried).
  const double body_z0 = p.collar == CollarPlace::kFoot ? 0.5 * p.collar_thickness : 0.0;
  absl::StatusOr<LabeledShape> part =
      TubeSolid(p, 0, body_z0, h, far_end, RimRole(), FaceType::kOuterWall, "outer wall");
  if (!part.ok()) return part.status();

  if (p.collar != CollarPlace::kNone) {
    // At the foot the plate is the part's base: its underside is the bottom, its rim
    // and top the outer skin (4.4.1). At mid-height it is a girdle standing out of the
    // outer wall, as the girdle ribs of outer_ribs: a protrusion (4.4.5), root fillets
    // too (4.4.5 (5), BlendRoles).
    const bool foot = p.collar == CollarPlace::kFoot;
    const FaceRole girdle = Role(
        FaceType::kOuterProtrusion,
        "collar at mid-height: a girdle standing out of the outer wall (4.4.5, as outer_ribs)");
    absl::StatusOr<LabeledShape> collar = shell_blocks::Block(
        p.collar_plan, 0, p.collar_z0, p.collar_z0 + p.collar_thickness, 0, [&](BlockFace f) {
          if (!foot) {
            return Role(FaceType::kOuterProtrusion,
                        shell_blocks::SideOrigin(girdle.origin, f));
          }
          switch (f) {
            case BlockFace::kBottom:
              return Role(FaceType::kOuterBottom,
                          "collar underside: the base, faces away from the opening (4.4.1 "
                          "Region II), one face with the tube's far end");
            case BlockFace::kTop:
              return Role(FaceType::kOuterWall,
                          "collar top: outer, Region I, sees the sky (4.4.1 C5 < 5); no flange "
                          "(no transition above or below it, 4.4.3.3)");
            default:
              return Role(FaceType::kOuterWall, shell_blocks::SideOrigin("collar rim", f));
          }
        });
    if (!collar.ok()) return collar.status();
    part = Fuse(*part, *collar);
    if (!part.ok()) return part.status();
    part = shell_blocks::FilletSelected(
        *part,
        [](const FaceRole& a, const FaceRole& b) {
          return !a.fillet && absl::StartsWith(a.origin, "outer wall") && !b.fillet &&
                 (absl::StartsWith(b.origin, "collar top") ||
                  (absl::StartsWith(b.origin, "collar at mid-height") &&
                   absl::EndsWith(b.origin, "(top)")));
        },
        p.collar_root_fillet);
    if (!part.ok()) return part.status();
  }

  if (!p.bosses.empty()) {
    absl::StatusOr<LabeledShape> mid = MidSolid(
        p, Role(FaceType::kOuterProtrusion, "boss root at the mid-surface (buried in the wall)"));
    if (!mid.ok()) return mid.status();
    std::vector<LabeledShape> bosses;
    for (size_t i = 0; i < p.bosses.size(); ++i) {
      absl::StatusOr<LabeledShape> b = BossSolid(p, p.bosses[i], static_cast<int>(i), *mid);
      if (!b.ok()) return b.status();
      bosses.push_back(*std::move(b));
    }
    part = Fuse(*part, MakeCompound(bosses));
    if (!part.ok()) return part.status();
  }

  // The bore, through the whole part (and the collar) in one cut.
  absl::StatusOr<LabeledShape> bore =
      TubeSolid(p, t, -1, h + 1, RimRole(), RimRole(), FaceType::kInnerWall,
                "bore wall (the cavity of a shell without a bottom)");
  if (!bore.ok()) return bore.status();
  part = Cut(*part, *bore);
  if (!part.ok()) return part.status();

  if (!p.keys.empty()) {
    absl::StatusOr<LabeledShape> mid = MidSolid(
        p, Role(FaceType::kInnerProtrusion, "key root at the mid-surface (buried in the wall)"));
    if (!mid.ok()) return mid.status();
    std::vector<LabeledShape> keys;
    for (size_t i = 0; i < p.keys.size(); ++i) {
      absl::StatusOr<LabeledShape> k = KeySolid(p, p.keys[i], static_cast<int>(i), *mid);
      if (!k.ok()) return k.status();
      keys.push_back(*std::move(k));
    }
    part = Fuse(*part, MakeCompound(keys));
    if (!part.ok()) return part.status();
    // The keys' ends and the far end ring lie in one plane: one face, as CAD makes it.
    part = Unify(*part);
    if (!part.ok()) return part.status();
  }
  return part;
}

}  // namespace

absl::StatusOr<LabeledPart> BuildSleeves(int variant, uint32_t seed) {
  const SleevesPlan plan = PlanSleeves(variant, seed);
  absl::StatusOr<LabeledShape> shape = plan.bezel ? BuildBezel(plan) : BuildTube(plan);
  if (!shape.ok()) return Named(shape.status(), variant);
  // A simple rim; no sunken bottom and few, apart outer features: NON_CONCAVE both.
  return FinishPart("sleeves", variant, seed, *shape, PartTypes{});
}

}  // namespace shellseg::gen
