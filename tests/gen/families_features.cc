// Families with features on the inside of a box shell: ribs_bosses (rib grid and bosses
// with blind holes, all INNER_PROTRUSION; paper 3 and 4.3.4) and through_holes.
#include <algorithm>
#include <cmath>

#include <BRepBuilderAPI_MakeEdge.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakeWire.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRepPrimAPI_MakePrism.hxx>
#include <GC_MakeArcOfCircle.hxx>
#include <GC_MakeSegment.hxx>
#include <Standard_Failure.hxx>
#include <gp_Ax2.hxx>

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
  plan.foot_fillet = rng.Chance(0.6) ? rng.Uniform(0.2, 0.4) * plan.box.thickness : 0;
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

// ---- through_holes -------------------------------------------------------------------

namespace {

using Kind = HoleSpec::Kind;

// Inner radii of the shell's edge loops (for placing features on the flat parts).
struct ShellRadii {
  double outer_vertical, inner_vertical, outer_bottom, inner_bottom;
};
ShellRadii RadiiOf(const BoxShellParams& p) {
  const double t = p.thickness;
  if (p.fillet_before_shell) {
    return {p.vertical_fillet, std::max(0.0, p.vertical_fillet - t), p.bottom_fillet,
            std::max(0.0, p.bottom_fillet - t)};
  }
  return {p.vertical_fillet, p.inner_vertical_fillet, p.bottom_fillet, p.inner_bottom_fillet};
}

// Distance along the 45-degree diagonal from the sharp outer corner of an edge loop to the
// middle of the wall: the outer skin is r_o (sqrt2 - 1) in, the inner skin t sqrt2 +
// r_i (sqrt2 - 1) in.
double DiagonalMid(double t, double r_outer, double r_inner) {
  const double k = std::sqrt(2.0) - 1;
  return 0.5 * (r_outer * k + t * std::sqrt(2.0) + r_inner * k);
}

// A side wall: outward normal direction (sign along X or Y) and its horizontal position
// at height z (walls lean outwards by the draft).
struct Wall {
  bool x_wall;  // true: the +-X wall
  int sign;     // +1 or -1
};

// Radius of a hole across a fillet of radius r: the hole's footprint (radius R around
// the fillet's middle) spans the fillet strip (half-width r pi/4) with margin.
constexpr double kMaxCrossingRadius = 7.0;
double CrossingRadius(double fillet_radius, Rng& rng) {
  return std::max(1.5, rng.Uniform(1.15, 1.4) * fillet_radius * M_PI / 4 + 0.8);
}

gp_Dir WallAxis(const Wall& w) {
  return w.x_wall ? gp_Dir(w.sign, 0, 0) : gp_Dir(0, w.sign, 0);
}

}  // namespace

ThroughHolesPlan PlanThroughHoles(int variant, uint32_t seed) {
  Rng rng("through_holes", variant, seed);
  ThroughHolesPlan plan;
  plan.box = RandomBoxShellParams(rng);
  BoxShellParams& p = plan.box;
  p.height = std::max(p.height, 30.0);  // room for wall openings between the fillet zones
  const double t = p.thickness;
  const double tan_draft = std::tan(p.draft_deg * M_PI / 180);
  const double cos_draft = std::cos(p.draft_deg * M_PI / 180);
  const ShellRadii r = RadiiOf(p);
  const double bottom_zone = std::max(r.outer_bottom, t + r.inner_bottom) + 2;
  const double corner_zone = std::max(r.outer_vertical, t + r.inner_vertical) + 2;
  const double rim_zone = t + 2;

  auto fits = [&](const HoleSpec& h) {
    for (const HoleSpec& o : plan.holes) {
      if (h.center.Distance(o.center) < h.clearance + o.clearance + 2) return false;
    }
    return true;
  };
  auto place = [&](auto make_candidate) {
    for (int attempt = 0; attempt < 30; ++attempt) {
      std::optional<HoleSpec> h = make_candidate();
      if (h.has_value() && fits(*h)) {
        plan.holes.push_back(*h);
        return;
      }
    }
  };
  // Bottom openings, in the flat part of the bottom.
  const double bx = p.length / 2 - bottom_zone - t, by = p.width / 2 - bottom_zone - t;
  const int bottom_round = rng.UniformInt(1, 3), bottom_slots = rng.UniformInt(0, 2);
  for (int i = 0; i < bottom_round + bottom_slots; ++i) {
    const bool slot = i >= bottom_round;
    place([&]() -> std::optional<HoleSpec> {
      HoleSpec h;
      h.kind = slot ? Kind::kBottomSlot : Kind::kBottomRound;
      h.radius = slot ? rng.Uniform(1.0, 2.5) : rng.Uniform(1.0, 4.0);
      h.length = slot ? rng.Uniform(4, 15) : 0;
      h.clearance = h.radius + h.length / 2 + 1;
      if (bx < h.clearance || by < h.clearance) return std::nullopt;
      h.center = gp_Pnt(rng.Uniform(-bx + h.clearance, bx - h.clearance),
                        rng.Uniform(-by + h.clearance, by - h.clearance), 0.5 * t);
      // Slots along X or Y: axis is the opening's direction, the slot's long side is
      // recorded in `height` as 0 (X) or 1 (Y).
      h.height = rng.Chance(0.5) ? 0 : 1;
      h.axis = gp_Dir(0, 0, -1);
      h.reach = 0.5 * t + 1.5;
      return h;
    });
  }
  // Wall openings, in the flat part of a side wall.
  const int wall_round = rng.UniformInt(0, 2), windows = rng.UniformInt(0, 1);
  for (int i = 0; i < wall_round + windows; ++i) {
    const bool window = i >= wall_round;
    place([&]() -> std::optional<HoleSpec> {
      const Wall w{rng.Chance(0.5), rng.Chance(0.5) ? 1 : -1};
      HoleSpec h;
      h.kind = window ? Kind::kWallWindow : Kind::kWallRound;
      h.radius = window ? 0 : rng.Uniform(1.0, 4.0);
      h.length = window ? rng.Uniform(5, 20) : 0;
      h.height = window ? rng.Uniform(3, 8) : 0;
      const double half_along = window ? h.length / 2 : h.radius;
      const double half_up = window ? h.height / 2 : h.radius;
      h.clearance = std::hypot(half_along, half_up) + 1;
      const double along = (w.x_wall ? p.width : p.length) / 2 - corner_zone - half_along;
      const double z_lo = bottom_zone + half_up, z_hi = p.height - rim_zone - half_up;
      if (along <= 0 || z_hi <= z_lo) return std::nullopt;
      const double u = rng.Uniform(-along, along);
      const double z = rng.Uniform(z_lo, z_hi);
      const double half_extent = (w.x_wall ? p.length : p.width) / 2;
      const double mid = half_extent + z * tan_draft - 0.5 * t / cos_draft;
      h.center = w.x_wall ? gp_Pnt(w.sign * mid, u, z) : gp_Pnt(u, w.sign * mid, z);
      h.axis = WallAxis(w);
      h.reach = t + half_up * tan_draft + 2;
      return h;
    });
  }
  // Openings across several faces: through the wall/bottom edge with its fillets, and
  // through a vertical corner with its fillets (paper 3: "holes that lie across
  // multiple faces").
  const int edge_holes = rng.UniformInt(0, 2), corner_holes = rng.UniformInt(0, 1);
  for (int i = 0; i < edge_holes; ++i) {
    place([&]() -> std::optional<HoleSpec> {
      const Wall w{rng.Chance(0.5), rng.Chance(0.5) ? 1 : -1};
      HoleSpec h;
      h.kind = Kind::kEdgeRound;
      // Wider than the fillet strips (arc length r pi/2 each), so the opening really lies
      // across wall, fillet and bottom on both skins.
      h.radius = CrossingRadius(std::max(r.outer_bottom, r.inner_bottom), rng);
      if (h.radius > kMaxCrossingRadius) return std::nullopt;
      h.clearance = h.radius * std::sqrt(2.0) + 3;
      const double along = (w.x_wall ? p.width : p.length) / 2 - corner_zone - h.clearance;
      if (along <= 0) return std::nullopt;
      const double u = rng.Uniform(-along, along);
      const double half_extent = (w.x_wall ? p.length : p.width) / 2;
      const double d = DiagonalMid(t, r.outer_bottom, r.inner_bottom) / std::sqrt(2.0);
      const double x = half_extent - d, z = d;
      h.center = w.x_wall ? gp_Pnt(w.sign * x, u, z) : gp_Pnt(u, w.sign * x, z);
      h.axis = w.x_wall ? gp_Dir(w.sign, 0, -1) : gp_Dir(0, w.sign, -1);
      h.reach = 2 * (t + r.outer_bottom) + 2 * h.radius + 3;
      return h;
    });
  }
  for (int i = 0; i < corner_holes; ++i) {
    place([&]() -> std::optional<HoleSpec> {
      const int sx = rng.Chance(0.5) ? 1 : -1, sy = rng.Chance(0.5) ? 1 : -1;
      HoleSpec h;
      h.kind = Kind::kCornerRound;
      h.radius = CrossingRadius(std::max(r.outer_vertical, r.inner_vertical), rng);
      if (h.radius > kMaxCrossingRadius) return std::nullopt;
      h.clearance = h.radius * std::sqrt(2.0) + 3;
      const double z_lo = bottom_zone + r.outer_bottom + h.clearance;
      const double z_hi = p.height - rim_zone - h.clearance;
      if (z_hi <= z_lo) return std::nullopt;
      const double z = rng.Uniform(z_lo, z_hi);
      const double d = DiagonalMid(t, r.outer_vertical, r.inner_vertical) / std::sqrt(2.0);
      h.center = gp_Pnt(sx * (p.length / 2 + z * tan_draft - d),
                        sy * (p.width / 2 + z * tan_draft - d), z);
      h.axis = gp_Dir(sx, sy, 0);
      h.reach = 2 * (t + r.outer_vertical) + 2 * h.radius + 3;
      return h;
    });
  }
  return plan;
}

namespace {

// The solid an opening is cut with; all its faces are THROUGH_HOLE.
absl::StatusOr<LabeledShape> MakeHoleTool(const HoleSpec& h) {
  static constexpr const char* kNames[] = {"round hole in the bottom",
                                           "slot in the bottom",
                                           "round hole in a side wall",
                                           "window in a side wall",
                                           "round hole across the wall/bottom edge",
                                           "round hole across a vertical corner"};
  const FaceRole role = Role(FaceType::kThroughHole, kNames[static_cast<int>(h.kind)]);
  const gp_Pnt start = h.center.Translated(gp_Vec(h.axis) * -h.reach);
  try {
    switch (h.kind) {
      case Kind::kBottomRound:
      case Kind::kWallRound:
      case Kind::kEdgeRound:
      case Kind::kCornerRound:
        return LabelAll(
            BRepPrimAPI_MakeCylinder(gp_Ax2(start, h.axis), h.radius, 2 * h.reach).Shape(), role);
      case Kind::kBottomSlot: {
        // Stadium outline (two lines, two half circles) swept through the bottom.
        const bool along_x = h.height == 0;
        const gp_Vec u = along_x ? gp_Vec(1, 0, 0) : gp_Vec(0, 1, 0);
        const gp_Vec v = along_x ? gp_Vec(0, 1, 0) : gp_Vec(-1, 0, 0);
        const gp_Pnt c(h.center.X(), h.center.Y(), h.center.Z() - h.reach);  // lower end
        const double a = h.length / 2, r = h.radius;
        auto at = [&](double su, double sv) { return c.Translated(u * su + v * sv); };
        BRepBuilderAPI_MakeWire wire;
        wire.Add(BRepBuilderAPI_MakeEdge(GC_MakeSegment(at(-a, -r), at(a, -r)).Value()));
        wire.Add(BRepBuilderAPI_MakeEdge(
            GC_MakeArcOfCircle(at(a, -r), at(a + r, 0), at(a, r)).Value()));
        wire.Add(BRepBuilderAPI_MakeEdge(GC_MakeSegment(at(a, r), at(-a, r)).Value()));
        wire.Add(BRepBuilderAPI_MakeEdge(
            GC_MakeArcOfCircle(at(-a, r), at(-a - r, 0), at(-a, -r)).Value()));
        if (!wire.IsDone()) return absl::InternalError("slot outline failed");
        BRepBuilderAPI_MakeFace face(wire.Wire(), /*OnlyPlane=*/true);
        if (!face.IsDone()) return absl::InternalError("slot face failed");
        return LabelAll(BRepPrimAPI_MakePrism(face.Face(), gp_Vec(0, 0, 2 * h.reach)).Shape(),
                        role);
      }
      case Kind::kWallWindow: {
        const bool x_wall = std::abs(h.axis.X()) > 0.5;
        const double across = 2 * h.reach;
        const double dx = x_wall ? across : h.length, dy = x_wall ? h.length : across;
        const gp_Pnt corner(h.center.X() - dx / 2, h.center.Y() - dy / 2,
                            h.center.Z() - h.height / 2);
        return LabelAll(BRepPrimAPI_MakeBox(corner, dx, dy, h.height).Shape(), role);
      }
    }
  } catch (const Standard_Failure& e) {
    return absl::InternalError(absl::StrCat("hole tool: ", e.GetMessageString()));
  }
  return absl::InternalError("hole tool: unknown kind");
}

}  // namespace

absl::StatusOr<LabeledPart> BuildThroughHoles(int variant, uint32_t seed) {
  constexpr std::string_view kFamily = "through_holes";
  const ThroughHolesPlan plan = PlanThroughHoles(variant, seed);
  absl::StatusOr<LabeledShape> part = MakeBoxShell(plan.box);
  if (!part.ok()) return Named(part.status(), kFamily, variant);
  for (const HoleSpec& h : plan.holes) {
    absl::StatusOr<LabeledShape> tool = MakeHoleTool(h);
    if (!tool.ok()) return Named(tool.status(), kFamily, variant);
    part = Cut(*part, *tool);
    if (!part.ok()) return Named(part.status(), kFamily, variant);
  }
  return FinishPart(kFamily, variant, seed, *part, PartTypes{});
}

}  // namespace shellseg::gen
