// Family wall_features (plan and labels in families_wall_features.h).
#include "tests/gen/families_wall_features.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include <BRepBuilderAPI_MakeEdge.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakeWire.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRepBuilderAPI_MakePolygon.hxx>
#include <BRepPrimAPI_MakePrism.hxx>
#include <Standard_Failure.hxx>
#include <TopExp.hxx>
#include <TopTools_IndexedDataMapOfShapeListOfShape.hxx>
#include <gp_Ax2.hxx>
#include <gp_Circ.hxx>
#include <gp_Pnt.hxx>
#include <gp_Vec.hxx>

#include "absl/strings/str_cat.h"
#include "tests/gen/families.h"

namespace shellseg::gen {
namespace {

constexpr std::string_view kFamily = "wall_features";

absl::Status Named(const absl::Status& s, int variant) {
  return absl::Status(s.code(), absl::StrCat(std::string(kFamily), "-", variant, ": ",
                                             std::string(s.message())));
}

// Geometry of one side wall in its own frame: s = coordinate along the wall's outward
// normal axis (from the part's centre), u = along the wall, z up.
struct WallFrame {
  WallSide side;
  const BoxShellParams* p;

  double Half() const { return (side.x_wall ? p->length : p->width) / 2; }
  double HalfAlong() const { return (side.x_wall ? p->width : p->length) / 2; }
  double TanDraft() const { return std::tan(p->draft_deg * M_PI / 180); }
  // The inner skin of the drafted wall at height z (the outer skin leans outwards by the
  // draft; the inner one is t / cos(draft) inside it, measured horizontally).
  double InnerAt(double z) const {
    return Half() + z * TanDraft() - p->thickness / std::cos(p->draft_deg * M_PI / 180);
  }
  gp_Pnt Point(double s, double u, double z) const {
    return side.x_wall ? gp_Pnt(side.sign * s, u, z) : gp_Pnt(u, side.sign * s, z);
  }
  gp_Vec Along() const { return side.x_wall ? gp_Vec(0, 1, 0) : gp_Vec(1, 0, 0); }
};

// A closed polygon in the wall's (s, z) plane at u = along - width/2, swept along the
// wall by `width`: the solid of a gusset or a hook.
absl::StatusOr<TopoDS_Shape> ProfilePrism(const WallFrame& w,
                                          const std::vector<std::pair<double, double>>& sz,
                                          double along, double width) {
  try {
    BRepBuilderAPI_MakePolygon polygon;
    for (const auto& [s, z] : sz) polygon.Add(w.Point(s, along - width / 2, z));
    polygon.Close();
    if (!polygon.IsDone()) return absl::InternalError("profile polygon failed");
    BRepBuilderAPI_MakeFace face(polygon.Wire(), /*OnlyPlane=*/true);
    if (!face.IsDone()) return absl::InternalError("profile face failed");
    BRepPrimAPI_MakePrism prism(face.Face(), w.Along() * width);
    if (!prism.IsDone()) return absl::InternalError("profile prism failed");
    return prism.Shape();
  } catch (const Standard_Failure& e) {
    return absl::InternalError(absl::StrCat("profile prism: ", e.GetMessageString()));
  }
}

// A feature solid labeled INNER_PROTRUSION, clipped to the shell's mid-surface solid so
// its root is buried half-way in the wall and floor (inner_features.h).
absl::StatusOr<LabeledShape> ClippedFeature(const TopoDS_Shape& solid, const std::string& name,
                                            const TopoDS_Shape& mid_solid) {
  absl::StatusOr<LabeledShape> body = LabelAll(solid, Role(FaceType::kInnerProtrusion, name));
  if (!body.ok()) return body.status();
  absl::StatusOr<LabeledShape> mid =
      LabelAll(mid_solid, Role(FaceType::kInnerProtrusion, name + " (buried in the wall)"));
  if (!mid.ok()) return mid.status();
  return Common(*body, *mid);
}

absl::StatusOr<LabeledShape> MakeGusset(const BoxShellParams& p, const TopoDS_Shape& mid_solid,
                                        const GussetSpec& g) {
  const WallFrame w{g.wall, &p};
  const double t = p.thickness;
  const double top_s = w.InnerAt(g.top_z) - g.land;  // front end of the flat top
  const double foot_s = w.InnerAt(t) - g.leg;        // where the hypotenuse meets the floor
  // The hypotenuse continued down into the floor (the mid solid clips it at t/2).
  const double s_at_0 = foot_s - t * (top_s - foot_s) / (g.top_z - t);
  const double deep = w.InnerAt(g.top_z) + t;  // behind the wall's mid-surface
  absl::StatusOr<TopoDS_Shape> prism = ProfilePrism(
      w, {{deep, 0}, {deep, g.top_z}, {top_s, g.top_z}, {s_at_0, 0}}, g.along, g.thickness);
  if (!prism.ok()) return prism.status();
  return ClippedFeature(*prism, GussetName(g), mid_solid);
}

// A corner boss flush with the rim: a cylinder from the floor to the rim plane, clipped
// to `tall_mid_solid` (the mid-surface solid of a blank taller than the part, so the clip
// leaves the top at the rim plane). Its top lies in the rim plane and joins the rim face
// (Unify after the fuse), so it is TRANSITION by 4.2.4's rim; its side and blind hole are
// INNER_PROTRUSION (4.3.1 (3) takes the side out of the walls: the face behind it is the
// hole, an inner face; 4.3.4 (1)). The hole opens in the rim, not in a boss top, so it
// is a protrusion group of its own.
absl::StatusOr<LabeledShape> MakeFlushCornerBoss(const BoxShellParams& p,
                                                 const TopoDS_Shape& tall_mid_solid,
                                                 const BossSpec& b) {
  const std::string name = CornerBossName(b);
  TopoDS_Shape prism_shape;
  TopoDS_Shape top;
  try {
    const gp_Circ circle(gp_Ax2(gp_Pnt(b.x, b.y, 0), gp_Dir(0, 0, 1)), b.radius);
    BRepBuilderAPI_MakeWire wire(BRepBuilderAPI_MakeEdge(circle).Edge());
    BRepBuilderAPI_MakeFace disk(wire.Wire(), /*OnlyPlane=*/true);
    BRepPrimAPI_MakePrism prism(disk.Face(), gp_Vec(0, 0, p.height));
    if (!prism.IsDone()) return absl::InternalError("flush boss: prism failed");
    prism_shape = prism.Shape();
    top = prism.LastShape();
  } catch (const Standard_Failure& e) {
    return absl::InternalError(absl::StrCat("flush boss: ", e.GetMessageString()));
  }
  absl::StatusOr<LabeledShape> body =
      LabelShape(prism_shape, [&](const TopoDS_Face& f) -> std::optional<FaceRole> {
        if (f.IsSame(top)) return Role(FaceType::kTransition, name + " top, flush with the rim");
        return Role(FaceType::kInnerProtrusion, name);
      });
  if (!body.ok()) return body.status();
  absl::StatusOr<LabeledShape> mid = LabelAll(
      tall_mid_solid, Role(FaceType::kInnerProtrusion, name + " (buried in the wall)"));
  if (!mid.ok()) return mid.status();
  body = Common(*body, *mid);
  if (!body.ok()) return body.status();
  const double floor_z = p.height - b.hole_depth;
  absl::StatusOr<LabeledShape> hole;
  try {
    hole = LabelAll(BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(b.x, b.y, floor_z), gp_Dir(0, 0, 1)),
                                             b.hole_radius, b.hole_depth + 1.0)
                        .Shape(),
                    Role(FaceType::kInnerProtrusion, name + ", blind hole"));
  } catch (const Standard_Failure& e) {
    return absl::InternalError(absl::StrCat("flush boss hole: ", e.GetMessageString()));
  }
  if (!hole.ok()) return hole.status();
  return Cut(*body, *hole);
}

absl::StatusOr<LabeledShape> MakeSnapHook(const BoxShellParams& p, const TopoDS_Shape& mid_solid,
                                          const SnapHookSpec& h) {
  const WallFrame w{h.wall, &p};
  const double t = p.thickness;
  const double bd = h.barb_depth, bh = h.barb_height;
  const double land = 0.3;  // the barb's outer face: no knife edge
  std::vector<std::pair<double, double>> sz;
  if (!h.hanging) {
    // Back at `gap` in front of the wall/floor fillet, so the tongue stands on the flat
    // floor; the catch face (facing down) is bh below the tip, the ramp runs up to the
    // tip's front edge.
    const double back = w.InnerAt(t) - InnerBottomRadius(p) - h.gap;
    const double front = back - h.tongue_thickness;
    sz = {{back, 0},
          {back, h.tip_z},
          {front, h.tip_z},
          {front - bd, h.tip_z - bh + land},
          {front - bd, h.tip_z - bh},
          {front, h.tip_z - bh},
          {front, 0}};
  } else {
    // The wall is closest to the tongue at its lower tip (the wall leans outwards going
    // up); the pad reaches from the tongue's front into the wall.
    const double back = w.InnerAt(h.tip_z) - h.gap;
    const double front = back - h.tongue_thickness;
    const double deep = w.InnerAt(h.pad_z1) + t;
    sz = {{front, h.pad_z1},
          {front, h.tip_z + bh},
          {front - bd, h.tip_z + bh},
          {front - bd, h.tip_z + bh - land},
          {front, h.tip_z},
          {back, h.tip_z},
          {back, h.pad_z0},
          {deep, h.pad_z0},
          {deep, h.pad_z1}};
  }
  absl::StatusOr<TopoDS_Shape> prism = ProfilePrism(w, sz, h.along, h.width);
  if (!prism.ok()) return prism.status();
  return ClippedFeature(*prism, h.Name(), mid_solid);
}

// Axis-aligned footprint of a feature on the floor plan, for keeping features apart.
struct Footprint {
  double x0, x1, y0, y1;
  bool Overlaps(const Footprint& o, double margin) const {
    return x0 < o.x1 + margin && o.x0 < x1 + margin && y0 < o.y1 + margin && o.y0 < y1 + margin;
  }
};
// The footprint of something at s in [s0, s1] (wall frame) and along in [a0, a1].
Footprint FootprintOf(const WallFrame& w, double s0, double s1, double a0, double a1) {
  const double lo = std::min(w.side.sign * s0, w.side.sign * s1);
  const double hi = std::max(w.side.sign * s0, w.side.sign * s1);
  return w.side.x_wall ? Footprint{lo, hi, a0, a1} : Footprint{a0, a1, lo, hi};
}

// Clearance between the footprints of two features: more than two foot fillets
// (<= 0.45 t each) need, so features never touch and each stays its own group.
constexpr double kApart = 3.0;

WallSide RandomWall(Rng& rng) { return WallSide{rng.Chance(0.5), rng.Chance(0.5) ? 1 : -1}; }

}  // namespace

std::string WallSide::Name() const {
  return absl::StrCat(sign > 0 ? "+" : "-", x_wall ? "X" : "Y");
}

std::string SnapHookSpec::Name() const {
  return absl::StrCat(hanging ? "snap hook hanging on wall " : "snap hook in front of wall ",
                      wall.Name(), " at ", std::round(along));
}

std::string GussetName(const GussetSpec& g) {
  return absl::StrCat("gusset on wall ", g.wall.Name(), " at ", std::round(g.along));
}

std::string CornerBossName(const BossSpec& b) {
  return absl::StrCat("boss at (", std::round(b.x), ",", std::round(b.y), ")");
}

std::string WallRibName(const RibSpec& r) {
  return absl::StrCat("rib along ", r.along_x ? "X at y=" : "Y at x=",
                      std::round(r.offset * 10) / 10);
}

WallFeaturesPlan PlanWallFeatures(int variant, uint32_t seed) {
  Rng rng(kFamily, variant, seed);
  WallFeaturesPlan plan;
  plan.box = RandomBoxShellParams(rng);
  BoxShellParams& p = plan.box;
  // Hooks and gussets need headroom: at least 25 mm deep boxes.
  p.height = std::max(p.height, 25.0);
  const double t = p.thickness;
  const double r_iv = InnerVerticalRadius(p), r_ib = InnerBottomRadius(p);
  const double tan_draft = std::tan(p.draft_deg * M_PI / 180);
  const int kind = variant % 4;
  // Variant 2 (mod 4): the corner bosses rise to the rim (a lid screwed onto flush
  // corners), with no inner rim fillet (it would have to run around the boss tops).
  plan.flush_bosses = kind == 2;
  if (plan.flush_bosses) p.rim_inner_fillet = 0;
  // Every other feature top stays this far below the rim and its inner fillet.
  const double below_rim = p.height - p.rim_inner_fillet - 1.0;
  const bool bosses = kind != 1, gussets = kind != 1, hooks = kind != 0, rib = kind != 0;

  std::vector<Footprint> taken;
  auto clear = [&](const Footprint& f) {
    for (const Footprint& o : taken) {
      if (f.Overlaps(o, kApart)) return false;
    }
    return true;
  };

  if (bosses) {
    // Screw bosses: pilot holes for M2-M3 self-tapping screws, centre d0 in front of
    // both walls (at floor height), radius large enough to swallow the corner fillet at
    // every height and to cut into both walls, so the boss merges into the corner.
    const int count = rng.UniformInt(2, 4);
    const int first = rng.UniformInt(0, 3);
    const double top = plan.flush_bosses
                           ? p.height
                           : rng.Uniform(std::max(t + 8, 0.55 * p.height), below_rim);
    for (int i = 0; i < count; ++i) {
      const int corner = (first + i) % 4;
      const int sx = corner & 1 ? 1 : -1, sy = corner & 2 ? 1 : -1;
      BossSpec b;
      b.hole_radius = rng.Uniform(0.9, 1.5);
      const double r = 1.02 * r_iv + 0.1;  // horizontal section of the drafted corner fillet
      // In the corner's frame (distances from the two wall planes) the boss centre is at
      // (d, d) and the fillet arc runs from (0, r) to (r, 0) about (r, r). The hole lies in
      // the cavity, 0.8 mm clear of both walls and of the arc.
      const double clear_walls = b.hole_radius + 0.8;
      const double clear_arc = r - (r - b.hole_radius - 0.8) / std::sqrt(2.0);
      const double d0 = std::max(clear_walls, clear_arc) + rng.Uniform(0.3, 1.5);
      b.top_z = top;
      // The boss reaches into both walls and over the whole arc (its farthest point from
      // the centre: an end of the arc, or its middle once d > r) at the floor and at the
      // top, where the drafted walls have moved out by (top - t) tan(draft).
      double need = b.hole_radius + 1.5;
      for (double d : {d0, d0 + (b.top_z - t) * tan_draft}) {
        const double farthest_arc_point =
            d < r ? std::hypot(r - d, d) : std::sqrt(2.0) * (d - r) + r;
        need = std::max({need, d + 0.6, farthest_arc_point + 0.5});
      }
      b.radius = need * rng.Uniform(1.0, 1.15);
      const WallFrame wx{{true, sx}, &p}, wy{{false, sy}, &p};
      b.x = sx * (wx.InnerAt(t) - d0);
      b.y = sy * (wy.InnerAt(t) - d0);
      b.hole_depth = rng.Uniform(0.5, 0.85) * (b.top_z - t - 1);
      plan.corner_bosses.push_back(b);
      taken.push_back({b.x - b.radius, b.x + b.radius, b.y - b.radius, b.y + b.radius});
    }
  }
  // Corners are kept free for bosses even where none is: wall features stay clear of
  // the vertical corner fillets.
  const double corner_zone = r_iv + t + 3;

  if (rib) {
    RibSpec r;
    r.along_x = false;
    r.width = std::max(0.8, rng.Uniform(0.6, 1.0) * t);
    plan.full_height_rib = rng.Chance(0.5);
    r.top_z = plan.full_height_rib ? below_rim - rng.Uniform(0, 1.0)
                                   : rng.Uniform(0.35, 0.7) * p.height;
    for (int attempt = 0; attempt < 30 && !plan.wall_rib.has_value(); ++attempt) {
      r.offset = rng.Uniform(-0.3, 0.3) * (p.length / 2 - t);
      const Footprint f{r.offset - r.width / 2, r.offset + r.width / 2, -p.width, p.width};
      if (!clear(f)) continue;
      plan.wall_rib = r;
      taken.push_back(f);
    }
  }

  if (hooks) {
    const int count = rng.UniformInt(1, 3);
    for (int i = 0; i < count; ++i) {
      for (int attempt = 0; attempt < 30; ++attempt) {
        SnapHookSpec h;
        h.wall = RandomWall(rng);
        // The first hook stands on the floor, the second hangs on a wall, then either.
        h.hanging = i == 0 ? false : i == 1 ? true : rng.Chance(0.5);
        h.width = rng.Uniform(5, 10);
        h.tongue_thickness = std::max(1.0, rng.Uniform(0.8, 1.2) * t);
        h.gap = rng.Uniform(1.0, 2.5);
        h.barb_depth = rng.Uniform(0.8, 1.5);
        h.barb_height = rng.Uniform(2.0, 3.5);
        const WallFrame w{h.wall, &p};
        const double room = w.HalfAlong() - t - corner_zone - h.width / 2;
        if (room <= 0) continue;
        h.along = rng.Uniform(-room, room);
        double s_front, s_back;
        if (!h.hanging) {
          h.tip_z = rng.Uniform(std::max(t + h.barb_height + 6, 0.5 * p.height), below_rim - 1.0);
          s_back = w.InnerAt(t) - r_ib - h.gap;
        } else {
          h.pad_z1 = below_rim - rng.Uniform(1.0, 3.0);
          h.pad_z0 = h.pad_z1 - rng.Uniform(2.5, 4.0);
          const double lowest = t + r_ib + 3;  // clear of the wall/floor fillet
          const double length = std::min(rng.Uniform(8, 15), h.pad_z0 - lowest);
          if (length < h.barb_height + 3) continue;
          h.tip_z = h.pad_z0 - length;
          s_back = w.InnerAt(h.tip_z) - h.gap;
        }
        s_front = s_back - h.tongue_thickness - h.barb_depth;
        const Footprint f = FootprintOf(w, s_front, w.Half(), h.along - h.width / 2,
                                        h.along + h.width / 2);
        if (!clear(f)) continue;
        taken.push_back(f);
        plan.hooks.push_back(h);
        break;
      }
    }
  }

  if (gussets) {
    const int walls = rng.UniformInt(1, 2);
    const WallSide first = RandomWall(rng);
    for (int k = 0; k < walls; ++k) {
      // The second wall is the opposite one (gussets usually stiffen a pair of walls).
      const WallSide side{first.x_wall, k == 0 ? first.sign : -first.sign};
      const WallFrame w{side, &p};
      const int count = rng.UniformInt(2, 4);
      const double thickness = std::max(0.8, rng.Uniform(0.6, 1.0) * t);
      const double top_z = rng.Uniform(std::max(t + r_ib + 4, 0.3 * p.height),
                                       std::min(0.75 * p.height, below_rim - 1.0));
      // On the floor past the fillet, at most a third of the way to the centre.
      const double inner_half = w.Half() - t;
      const double leg = rng.Uniform(r_ib + 3, std::max(r_ib + 3.5, 0.35 * inner_half));
      const double room = w.HalfAlong() - t - corner_zone - thickness / 2;
      if (room <= 0) continue;
      for (int i = 0; i < count; ++i) {
        GussetSpec g{side, 0, thickness, top_z, leg, rng.Uniform(0.6, 1.5)};
        const double slot = 2 * room / count;
        g.along = -room + slot * (i + 0.5) + rng.Uniform(-0.15, 0.15) * slot;
        const Footprint f = FootprintOf(w, w.InnerAt(t) - leg, w.Half(), g.along - thickness / 2,
                                        g.along + thickness / 2);
        if (!clear(f)) continue;
        taken.push_back(f);
        plan.gussets.push_back(g);
      }
    }
  }

  if (kind == 3) {
    plan.foot_fillet = rng.Uniform(0.25, 0.45) * t;
  } else if (kind == 0 && rng.Chance(0.5)) {
    plan.foot_fillet = rng.Uniform(0.25, 0.45) * t;
    plan.fillet_boss_feet_only = true;
  }
  return plan;
}

absl::StatusOr<LabeledPart> BuildWallFeatures(int variant, uint32_t seed) {
  const WallFeaturesPlan plan = PlanWallFeatures(variant, seed);
  const BoxShellParams& p = plan.box;
  absl::StatusOr<LabeledShape> part = MakeBoxShell(p);
  if (!part.ok()) return Named(part.status(), variant);
  absl::StatusOr<TopoDS_Shape> mid = MakeMidSolid(p);
  if (!mid.ok()) return Named(mid.status(), variant);

  absl::StatusOr<TopoDS_Shape> tall_mid;
  if (plan.flush_bosses) {
    // The blank's sides are drafted about z = 0, so a taller blank has the same sides
    // up to the rim: its mid solid clips a flush boss at the mid-surface only.
    BoxShellParams tall = p;
    tall.height = p.height + 2 * p.thickness;
    tall_mid = MakeMidSolid(tall);
    if (!tall_mid.ok()) return Named(tall_mid.status(), variant);
  }
  std::vector<LabeledShape> features;
  for (const BossSpec& b : plan.corner_bosses) {
    absl::StatusOr<LabeledShape> boss =
        plan.flush_bosses ? MakeFlushCornerBoss(p, *tall_mid, b) : MakeBoss(p, *mid, b);
    if (!boss.ok()) return Named(boss.status(), variant);
    features.push_back(*std::move(boss));
  }
  for (const GussetSpec& g : plan.gussets) {
    absl::StatusOr<LabeledShape> gusset = MakeGusset(p, *mid, g);
    if (!gusset.ok()) return Named(gusset.status(), variant);
    features.push_back(*std::move(gusset));
  }
  for (const SnapHookSpec& h : plan.hooks) {
    absl::StatusOr<LabeledShape> hook = MakeSnapHook(p, *mid, h);
    if (!hook.ok()) return Named(hook.status(), variant);
    features.push_back(*std::move(hook));
  }
  if (plan.wall_rib.has_value()) {
    absl::StatusOr<LabeledShape> rib = MakeRib(p, *mid, *plan.wall_rib);
    if (!rib.ok()) return Named(rib.status(), variant);
    features.push_back(*std::move(rib));
  }
  // The plan keeps the features kApart apart: one boolean fuses them all.
  part = Fuse(*part, MakeCompound(features));
  if (!part.ok()) return Named(part.status(), variant);
  if (plan.flush_bosses) {
    // The flush boss tops and the rim are one planar face, as a CAD system leaves them.
    part = Unify(*part);
    if (!part.ok()) return Named(part.status(), variant);
  }

  if (plan.foot_fillet > 0) {
    // Feet on the floor: edges between a feature face and an INNER_BOTTOM face (the floor
    // or its fillet strip along the walls). If OCCT cannot blend them all, the feet on
    // the flat floor only; if that fails too, none (deterministic for the same input).
    auto feet = [&](bool flat_floor_only) {
      return EdgesWhere(*part, [&](const FaceRole& a, const FaceRole& b) {
        const bool feature = a.accepted == std::vector<FaceType>{FaceType::kInnerProtrusion} &&
                             !a.fillet &&
                             (!plan.fillet_boss_feet_only || a.origin.rfind("boss", 0) == 0);
        const bool floor = b.accepted == std::vector<FaceType>{FaceType::kInnerBottom} &&
                           (!flat_floor_only || !b.fillet);
        return feature && floor;
      });
    };
    for (bool flat_floor_only : {false, true}) {
      std::vector<FilletEdge> edges;
      for (const TopoDS_Edge& e : feet(flat_floor_only)) edges.push_back({e, plan.foot_fillet});
      if (edges.empty()) continue;
      absl::StatusOr<LabeledShape> filleted = FilletEdges(*part, edges);
      if (filleted.ok()) {
        part = std::move(filleted);
        break;
      }
    }
  }
  return FinishPart(kFamily, variant, seed, *part, PartTypes{});
}

}  // namespace shellseg::gen
