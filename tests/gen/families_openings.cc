// Family large_openings (plan and label convention in families_openings.h).
#include "tests/gen/families_openings.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <utility>

#include <BRepBuilderAPI_MakeEdge.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakeWire.hxx>
#include <BRepGProp.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRepPrimAPI_MakePrism.hxx>
#include <GC_MakeArcOfCircle.hxx>
#include <GC_MakeSegment.hxx>
#include <GProp_GProps.hxx>
#include <Standard_Failure.hxx>
#include <gp_Ax2.hxx>
#include <gp_Pnt.hxx>
#include <gp_Vec.hxx>

#include "absl/strings/str_cat.h"
#include "tests/gen/families.h"
#include "tests/gen/inner_features.h"

namespace shellseg::gen {
namespace {

constexpr std::string_view kFamily = "large_openings";
using Kind = LargeOpeningSpec::Kind;
using FinishKind = EdgeFinish::Kind;

absl::Status Named(const absl::Status& s, int variant) {
  return absl::Status(s.code(), absl::StrCat(std::string(kFamily), "-", variant, ": ",
                                             std::string(s.message())));
}

// The part of the floor plan where both skins of the bottom are flat, shrunk by `margin`:
// |x| <= hx, |y| <= hy with corners rounded by `corner` (the vertical corner fillets).
struct FloorRegion {
  double hx = 0, hy = 0, corner = 0;
  bool Contains(const PlanRect& r) const {
    if (r.x0 < -hx || r.x1 > hx || r.y0 < -hy || r.y1 > hy) return false;
    for (double x : {r.x0, r.x1}) {
      for (double y : {r.y0, r.y1}) {
        const double dx = std::abs(x) - (hx - corner), dy = std::abs(y) - (hy - corner);
        if (dx > 0 && dy > 0 && std::hypot(dx, dy) > corner) return false;
      }
    }
    return true;
  }
};

// Chamfer or fillet, 0.5-1.5 mm, at most `max_fraction` of the thickness (so an inner and
// an outer finish of one opening never meet across the wall).
EdgeFinish RandomFinish(Rng& rng, double thickness, double max_fraction) {
  EdgeFinish f;
  f.kind = rng.Chance(0.5) ? FinishKind::kChamfer : FinishKind::kFillet;
  f.size = std::min(rng.Uniform(0.5, 1.5), max_fraction * thickness);
  return f;
}

// Inner and outer finish of an opening: the inner one with probability `p_inner`, the
// outer one with `p_outer`; both present: each stays below 0.35 t.
void RandomFinishes(Rng& rng, double t, double p_inner, double p_outer, LargeOpeningSpec* o) {
  const bool inner = rng.Chance(p_inner), outer = rng.Chance(p_outer);
  const double fraction = inner && outer ? 0.35 : 0.45;
  if (inner) o->inner_edge = RandomFinish(rng, t, fraction);
  if (outer) o->outer_edge = RandomFinish(rng, t, fraction);
}

// The tongue direction of a U slot and its left-hand normal on the floor plan.
std::pair<gp_Vec, gp_Vec> SlotAxes(int direction) {
  static const double kDirs[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
  const gp_Vec d(kDirs[direction][0], kDirs[direction][1], 0);
  return {d, gp_Vec(-d.Y(), d.X(), 0)};
}

// A closed outline of lines and arcs, built edge by edge.
class Outline {
 public:
  void Line(const gp_Pnt& a, const gp_Pnt& b) {
    wire_.Add(BRepBuilderAPI_MakeEdge(GC_MakeSegment(a, b).Value()).Edge());
  }
  void Arc(const gp_Pnt& a, const gp_Pnt& mid, const gp_Pnt& b) {
    wire_.Add(BRepBuilderAPI_MakeEdge(GC_MakeArcOfCircle(a, mid, b).Value()).Edge());
  }
  // The outline's planar face swept by `extrusion`, as a solid of positive volume.
  absl::StatusOr<TopoDS_Shape> Prism(const gp_Vec& extrusion) {
    if (!wire_.IsDone()) return absl::InternalError("outline wire failed");
    BRepBuilderAPI_MakeFace face(wire_.Wire(), /*OnlyPlane=*/true);
    if (!face.IsDone()) return absl::InternalError("outline face failed");
    BRepPrimAPI_MakePrism prism(face.Face(), extrusion);
    if (!prism.IsDone()) return absl::InternalError("outline prism failed");
    TopoDS_Shape solid = prism.Shape();
    GProp_GProps props;
    BRepGProp::VolumeProperties(solid, props);
    if (props.Mass() < 0) solid.Reverse();
    return solid;
  }

 private:
  BRepBuilderAPI_MakeWire wire_;
};

// Rounded rectangle of half extents a (along u) and b (along v), corner radius rc < a, b,
// centred at `c`.
void RoundedRectangle(Outline& out, const gp_Pnt& c, const gp_Vec& u, const gp_Vec& v, double a,
                      double b, double rc) {
  auto at = [&](double su, double sv) { return c.Translated(u * su + v * sv); };
  const double k = rc * (1 - 1 / std::sqrt(2.0));  // corner arc's middle, in from the corner
  out.Line(at(-a + rc, -b), at(a - rc, -b));
  out.Arc(at(a - rc, -b), at(a - k, -b + k), at(a, -b + rc));
  out.Line(at(a, -b + rc), at(a, b - rc));
  out.Arc(at(a, b - rc), at(a - k, b - k), at(a - rc, b));
  out.Line(at(a - rc, b), at(-a + rc, b));
  out.Arc(at(-a + rc, b), at(-a + k, b - k), at(-a, b - rc));
  out.Line(at(-a, b - rc), at(-a, -b + rc));
  out.Arc(at(-a, -b + rc), at(-a + k, -b + k), at(-a + rc, -b));
}

// The U-shaped slot round a tongue of length lt and width w (half width h), slot width s:
// the tongue's two sides and tip, the round end of one leg, the slot's outer sides, the
// round end of the other leg. Root line of the tongue at u = 0, centred at `c`.
void USlot(Outline& out, const gp_Pnt& c, const gp_Vec& u, const gp_Vec& v, double lt, double w,
           double s) {
  auto at = [&](double su, double sv) { return c.Translated(u * su + v * sv); };
  const double h = w / 2;
  out.Line(at(0, h), at(lt, h));
  out.Line(at(lt, h), at(lt, -h));
  out.Line(at(lt, -h), at(0, -h));
  out.Arc(at(0, -h), at(-s / 2, -h - s / 2), at(0, -h - s));
  out.Line(at(0, -h - s), at(lt + s, -h - s));
  out.Line(at(lt + s, -h - s), at(lt + s, h + s));
  out.Line(at(lt + s, h + s), at(0, h + s));
  out.Arc(at(0, h + s), at(-s / 2, h + s / 2), at(0, h));
}

// The solid cut out of the shell for an opening; its faces in the part line the opening
// (TRANSITION, label convention in the header).
absl::StatusOr<LabeledShape> OpeningTool(const BoxShellParams& p, const LargeOpeningSpec& o) {
  const double t = p.thickness;
  const FaceRole lining = Role(FaceType::kTransition, o.LiningOrigin());
  try {
    switch (o.kind) {
      case Kind::kBallHole: {
        // From below the outer skin to above the floor or the collar top: one bore face.
        const double top = t + o.collar_height + 1;
        return LabelAll(BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(o.x, o.y, -1), gp_Dir(0, 0, 1)),
                                                 o.radius, top + 1)
                            .Shape(),
                        lining);
      }
      case Kind::kUSlot: {
        const auto [u, v] = SlotAxes(o.direction);
        Outline outline;
        USlot(outline, gp_Pnt(o.x, o.y, -1), u, v, o.length, o.width, o.slot_width);
        absl::StatusOr<TopoDS_Shape> solid = outline.Prism(gp_Vec(0, 0, t + 2));
        if (!solid.ok()) return solid.status();
        return LabelAll(*solid, lining);
      }
      case Kind::kBottomWindow: {
        Outline outline;
        RoundedRectangle(outline, gp_Pnt(o.x, o.y, -1), gp_Vec(1, 0, 0), gp_Vec(0, 1, 0),
                         o.length / 2, o.width / 2, o.corner_radius);
        absl::StatusOr<TopoDS_Shape> solid = outline.Prism(gp_Vec(0, 0, t + 2));
        if (!solid.ok()) return solid.status();
        return LabelAll(*solid, lining);
      }
      case Kind::kWallWindow: {
        // From inside the cavity (2 mm in front of the wall) to outside the outer skin.
        const double tan_draft = std::tan(p.draft_deg * M_PI / 180);
        const double y_in = p.width / 2 - t - 2, y_out = p.width / 2 + p.height * tan_draft + 2;
        Outline outline;
        RoundedRectangle(outline, gp_Pnt(o.x, o.wall_sign * y_in, o.z), gp_Vec(1, 0, 0),
                         gp_Vec(0, 0, 1), o.length / 2, o.width / 2, o.corner_radius);
        absl::StatusOr<TopoDS_Shape> solid =
            outline.Prism(gp_Vec(0, o.wall_sign * (y_out - y_in), 0));
        if (!solid.ok()) return solid.status();
        return LabelAll(*solid, lining);
      }
    }
  } catch (const Standard_Failure& e) {
    return absl::InternalError(absl::StrCat(o.Name(), " tool: ", e.GetMessageString()));
  }
  return absl::InternalError("opening tool: unknown kind");
}

// The collar tube of a ball hole as a solid cylinder (the bore is cut with the hole),
// clipped to the mid solid so its foot is buried in the floor.
absl::StatusOr<LabeledShape> MakeCollar(const BoxShellParams& p, const TopoDS_Shape& mid_solid,
                                        const LargeOpeningSpec& o) {
  absl::StatusOr<LabeledShape> body;
  try {
    body = LabelAll(BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(o.x, o.y, 0), gp_Dir(0, 0, 1)),
                                             o.radius + o.collar_wall,
                                             p.thickness + o.collar_height)
                        .Shape(),
                    Role(FaceType::kInnerProtrusion, o.CollarOrigin()));
  } catch (const Standard_Failure& e) {
    return absl::InternalError(absl::StrCat("collar: ", e.GetMessageString()));
  }
  if (!body.ok()) return body.status();
  absl::StatusOr<LabeledShape> mid =
      LabelAll(mid_solid, Role(FaceType::kInnerProtrusion, o.CollarOrigin() + " (foot)"));
  if (!mid.ok()) return mid.status();
  return Common(*body, *mid);
}

absl::StatusOr<LabeledShape> MakeFloorRib(const TopoDS_Shape& mid_solid, const FloorRibSpec& r) {
  absl::StatusOr<LabeledShape> bar;
  try {
    const double x0 = std::min(r.x_wall, r.x_end), x1 = std::max(r.x_wall, r.x_end);
    bar = LabelAll(BRepPrimAPI_MakeBox(gp_Pnt(x0, r.y - r.width / 2, 0),
                                       gp_Pnt(x1, r.y + r.width / 2, r.top_z))
                       .Shape(),
                   Role(FaceType::kInnerProtrusion, r.Name()));
  } catch (const Standard_Failure& e) {
    return absl::InternalError(absl::StrCat("floor rib: ", e.GetMessageString()));
  }
  if (!bar.ok()) return bar.status();
  absl::StatusOr<LabeledShape> mid =
      LabelAll(mid_solid, Role(FaceType::kInnerProtrusion, r.Name() + " (buried in the wall)"));
  if (!mid.ok()) return mid.status();
  return Common(*bar, *mid);
}

// Chamfers or fillets the edges between the opening's lining and the skin face(s) of
// type `skin`; every new face gets `types`.
absl::StatusOr<LabeledShape> FinishEdges(const LabeledShape& part, const LargeOpeningSpec& o,
                                         const EdgeFinish& finish, FaceType skin,
                                         const std::vector<FaceType>& types,
                                         const std::string& origin) {
  const std::string lining = o.LiningOrigin();
  std::vector<FilletEdge> edges;
  for (const TopoDS_Edge& e : EdgesWhere(part, [&](const FaceRole& a, const FaceRole& b) {
         return a.origin == lining && !b.fillet && b.accepted == std::vector<FaceType>{skin};
       })) {
    edges.push_back({e, finish.size});
  }
  if (edges.empty()) {
    return absl::InternalError(absl::StrCat(o.Name(), ": no edge between its lining and ",
                                            std::string(FaceTypeName(skin))));
  }
  const bool fillet = finish.kind == FinishKind::kFillet;
  const FaceRole role = RoleSet(types, origin, fillet);
  if (!fillet) return ChamferEdges(part, edges, role);
  return FilletEdges(part, edges, [&](const FaceRole&, const FaceRole&) {
    return absl::StatusOr<FaceRole>(role);
  });
}

}  // namespace

std::string LargeOpeningSpec::Name() const {
  static constexpr const char* kNames[] = {"ball hole", "U slot", "bottom window",
                                           "wall window"};
  std::string name = absl::StrCat(kNames[static_cast<int>(kind)], " ", index);
  if (kind == Kind::kWallWindow) absl::StrAppend(&name, " in wall ", wall_sign > 0 ? "+Y" : "-Y");
  return name;
}

std::string LargeOpeningSpec::InnerFinishOrigin() const {
  return absl::StrCat(Name(), " inner edge ",
                      inner_edge.kind == FinishKind::kFillet ? "fillet" : "chamfer");
}

std::string LargeOpeningSpec::OuterFinishOrigin() const {
  return absl::StrCat(Name(), " outer edge ",
                      outer_edge.kind == FinishKind::kFillet ? "fillet" : "chamfer");
}

double LargeOpeningSpec::Perimeter() const {
  switch (kind) {
    case Kind::kBallHole:
      return 2 * M_PI * radius;
    case Kind::kUSlot:
      // Tongue sides and tip, the slot's outer sides, two half-circle slot ends.
      return 4 * length + 2 * width + 4 * slot_width + M_PI * slot_width;
    case Kind::kBottomWindow:
    case Kind::kWallWindow:
      return 2 * (length + width) - 8 * corner_radius + 2 * M_PI * corner_radius;
  }
  return 0;
}

PlanRect LargeOpeningSpec::Footprint() const {
  const double finish = std::max(inner_edge.size, outer_edge.size);
  switch (kind) {
    case Kind::kBallHole: {
      const double r = radius + std::max(finish, collar_wall + collar_root_fillet);
      return {x - r, x + r, y - r, y + r};
    }
    case Kind::kUSlot: {
      const auto [d, n] = SlotAxes(direction);
      // u from the round slot ends (-s/2) to the slot's far side (lt + s), v across.
      const double u0 = -slot_width / 2, u1 = length + slot_width;
      const double v = width / 2 + slot_width;
      PlanRect r{1e9, -1e9, 1e9, -1e9};
      for (double su : {u0, u1}) {
        for (double sv : {-v, v}) {
          const double px = x + su * d.X() + sv * n.X(), py = y + su * d.Y() + sv * n.Y();
          r = {std::min(r.x0, px), std::max(r.x1, px), std::min(r.y0, py), std::max(r.y1, py)};
        }
      }
      return r;
    }
    case Kind::kBottomWindow:
      return {x - length / 2 - finish, x + length / 2 + finish, y - width / 2 - finish,
              y + width / 2 + finish};
    case Kind::kWallWindow:
      return {x - length / 2 - finish, x + length / 2 + finish, 0, 0};
  }
  return {};
}

std::string ScrewHoleSpec::Name() const {
  return absl::StrCat("screw hole at (", std::round(x), ",", std::round(y), ")");
}

std::string FloorRibSpec::Name() const {
  return absl::StrCat("floor rib at y=", std::round(y * 10) / 10);
}

int LargeOpeningsPlan::CountOf(Kind kind) const {
  return static_cast<int>(std::count_if(openings.begin(), openings.end(),
                                        [&](const LargeOpeningSpec& o) { return o.kind == kind; }));
}

LargeOpeningsPlan PlanLargeOpenings(int variant, uint32_t seed) {
  Rng rng(kFamily, variant, seed);
  LargeOpeningsPlan plan;
  // Walls of at least 1.8 mm leave room for an inner and an outer edge finish of 0.5 mm
  // or more; redrawing keeps RandomBoxShellParams' fillet radii consistent with t.
  do {
    plan.box = RandomBoxShellParams(rng);
  } while (plan.box.thickness < 1.8);
  BoxShellParams& p = plan.box;
  // A trackball-sized floor: a 60 mm ball hole with its collar, or a ball hole next to a
  // U-slot button, fits with the margins below. Larger extents only shrink the fillets
  // relative to the box, so the drawn radii stay valid.
  p.width = rng.Uniform(95, 150);
  p.length = rng.Uniform(std::max(140.0, p.width), 220);
  p.height = std::max(p.height, rng.Uniform(28, 50));
  const double t = p.thickness;
  const double r_iv = InnerVerticalRadius(p), r_ib = InnerBottomRadius(p);
  const int kind = variant % 4;

  // Openings keep `apart` from each other and from the walls' fillet zones.
  const double apart = std::max(3 * t, 5.0);
  const double bottom_zone = std::max(p.bottom_fillet, t + r_ib);
  const double corner_zone = std::max(p.vertical_fillet, t + r_iv);
  const FloorRegion floor{p.length / 2 - bottom_zone - apart, p.width / 2 - bottom_zone - apart,
                          corner_zone};

  std::vector<PlanRect> taken;
  auto clear = [&](const PlanRect& r, double margin) {
    for (const PlanRect& o : taken) {
      if (r.Overlaps(o, margin)) return false;
    }
    return true;
  };
  // Places a bottom opening made by `make` (which draws its size) at a random spot of the
  // floor; after 20 failed spots the size is drawn again, up to 5 times.
  int counts[4] = {0, 0, 0, 0};
  auto place_bottom = [&](const std::function<LargeOpeningSpec()>& make) {
    for (int size_try = 0; size_try < 5; ++size_try) {
      LargeOpeningSpec o = make();
      const PlanRect f0 = o.Footprint();  // at the origin: its half extents
      const double ax = (f0.x1 - f0.x0) / 2, ay = (f0.y1 - f0.y0) / 2;
      const double cx = (f0.x1 + f0.x0) / 2 - o.x, cy = (f0.y1 + f0.y0) / 2 - o.y;
      if (floor.hx <= ax || floor.hy <= ay) continue;
      for (int spot = 0; spot < 20; ++spot) {
        // Draw the footprint's centre, then place the opening's reference point.
        const double fx = rng.Uniform(-floor.hx + ax, floor.hx - ax);
        const double fy = rng.Uniform(-floor.hy + ay, floor.hy - ay);
        o.x = fx - cx;
        o.y = fy - cy;
        const PlanRect f = o.Footprint();
        if (!floor.Contains(f) || !clear(f, apart)) continue;
        o.index = ++counts[static_cast<int>(o.kind)];
        taken.push_back(f);
        plan.openings.push_back(o);
        return true;
      }
    }
    return false;
  };

  auto ball_hole = [&](bool collar) {
    return [&, collar]() {
      LargeOpeningSpec o;
      o.kind = Kind::kBallHole;
      // 35-60 mm balls; perimeter 110-190 mm, well over l_max.
      // The footprint adds the collar (wall <= 1.2 t, root fillet <= 0.45 t) or a finish.
      const double room = std::min(floor.hx, floor.hy) - (collar ? 1.65 : 0.45) * t;
      o.radius = rng.Uniform(17.5, std::max(17.6, std::min(30.0, room)));
      if (collar) {
        o.collar_wall = std::max(1.2, rng.Uniform(0.8, 1.2) * t);
        o.collar_height = rng.Uniform(3, std::min(10.0, p.height - t - 5));
        o.collar_root_fillet = rng.Chance(0.6) ? rng.Uniform(0.3, 0.45) * t : 0;
        // The bore continues up the collar: no inner edge at the floor to finish.
        RandomFinishes(rng, t, 0, 0.5, &o);
      } else {
        RandomFinishes(rng, t, 1, 0.5, &o);
      }
      return o;
    };
  };
  auto u_slot = [&]() {
    LargeOpeningSpec o;
    o.kind = Kind::kUSlot;
    o.slot_width = rng.Uniform(1, 2);
    o.width = rng.Uniform(12, 20);
    o.length = rng.Uniform(20, 30);
    o.direction = rng.UniformInt(0, 3);
    return o;
  };
  auto bottom_window = [&](double p_inner, double p_outer) {
    return [&, p_inner, p_outer]() {
      LargeOpeningSpec o;
      o.kind = Kind::kBottomWindow;
      o.length = rng.Uniform(32, 50);
      o.width = rng.Uniform(20, 32);
      o.corner_radius = rng.Uniform(2, 5);
      // At least 110 mm round, well over l_max.
      const double short_by = 110 - o.Perimeter();
      if (short_by > 0) o.length += short_by / 2 + 1;
      RandomFinishes(rng, t, p_inner, p_outer, &o);
      return o;
    };
  };

  switch (kind) {
    case 0:
      place_bottom(ball_hole(false));
      break;
    case 1: {
      place_bottom(ball_hole(true));
      const int slots = rng.UniformInt(1, 2);
      for (int i = 0; i < slots; ++i) place_bottom(u_slot);
      break;
    }
    case 2: {
      const int slots = rng.UniformInt(1, 3);
      place_bottom(bottom_window(1, 0.4));
      for (int i = 0; i < slots; ++i) place_bottom(u_slot);
      break;
    }
    default: {
      // One or two windows in the long walls (one per wall), then a bottom window.
      const int windows = rng.Chance(0.3) ? 2 : 1;
      const int first_sign = rng.Chance(0.5) ? 1 : -1;
      const double rim_zone = t + std::max(p.rim_inner_fillet, p.rim_outer_fillet);
      const double margin_z = std::max(2 * t, 3.0);
      for (int i = 0; i < windows; ++i) {
        LargeOpeningSpec o;
        o.kind = Kind::kWallWindow;
        o.index = ++counts[static_cast<int>(Kind::kWallWindow)];
        o.wall_sign = i == 0 ? first_sign : -first_sign;
        o.length = rng.Uniform(45, 58);
        o.width = rng.Uniform(10, 14);
        o.corner_radius = rng.Uniform(1, std::min(3.0, o.width / 2 - 1));
        const double short_by = 110 - o.Perimeter();
        if (short_by > 0) o.length += short_by / 2 + 1;
        RandomFinishes(rng, t, 0.5, 0.3, &o);
        // Up the wall clear of the bottom fillets and the rim; the box is made deep
        // enough (the drafted wall's skins stay parallel, so height only adds room).
        const double finish = std::max(o.inner_edge.size, o.outer_edge.size);
        const double z_lo = bottom_zone + margin_z + o.width / 2 + finish;
        p.height = std::max(p.height, z_lo + o.width / 2 + finish + margin_z + rim_zone + 2);
        const double z_hi = p.height - rim_zone - margin_z - o.width / 2 - finish;
        o.z = rng.Uniform(z_lo, z_hi);
        const double along = p.length / 2 - corner_zone - apart - o.length / 2 - finish;
        o.x = along > 0 ? rng.Uniform(-along, along) : 0;
        plan.openings.push_back(o);
      }
      place_bottom(bottom_window(0.6, 0.3));
      break;
    }
  }

  // Floor ribs from the nearer X wall towards a bottom opening, stopping short of it.
  const bool ribs = kind != 1 && rng.Chance(0.7);
  if (ribs) {
    const int count = rng.UniformInt(1, 2);
    const double rib_width = std::max(0.8, rng.Uniform(0.6, 1.0) * t);
    const double tan_draft = std::tan(p.draft_deg * M_PI / 180);
    for (int i = 0; i < count; ++i) {
      for (int attempt = 0; attempt < 20; ++attempt) {
        std::vector<const LargeOpeningSpec*> targets;
        for (const LargeOpeningSpec& o : plan.openings) {
          if (o.InBottom()) targets.push_back(&o);
        }
        if (targets.empty()) break;
        const LargeOpeningSpec& target =
            *targets[rng.UniformInt(0, static_cast<int>(targets.size()) - 1)];
        const PlanRect f = target.Footprint();
        FloorRibSpec r;
        r.width = rib_width;
        // Above the inner bottom fillet, so the rib meets the wall itself.
        r.top_z = t + rng.Uniform(r_ib + 2, std::max(r_ib + 2.5, std::min(r_ib + 10, p.height - t - 4)));
        // Aimed at the opening's middle third across.
        const double third = (f.y1 - f.y0) / 3;
        r.y = rng.Uniform(f.y0 + third, f.y1 - third);
        const int sx = (f.x0 + f.x1) / 2 > 0 ? 1 : -1;  // the nearer X wall
        const double gap = rng.Uniform(3.5, 6);
        r.x_end = sx > 0 ? f.x1 + gap : f.x0 - gap;
        // Into the wall beyond its mid-surface at every height of the rib.
        r.x_wall = sx * (p.length / 2 + r.top_z * tan_draft + 1);
        // The free end on the flat floor, past the wall's bottom fillet.
        if (std::abs(r.x_end) > p.length / 2 - bottom_zone - 3) continue;
        const PlanRect rib{std::min(r.x_wall, r.x_end), std::max(r.x_wall, r.x_end),
                           r.y - r.width / 2, r.y + r.width / 2};
        if (!clear(rib, 3.0)) continue;
        taken.push_back(rib);
        plan.ribs.push_back(r);
        break;
      }
    }
  }

  // Screw holes: a few in variants 0 and 3, at most two in 2, at most one in 1.
  const int max_holes[4] = {4, 1, 2, 3};
  const int min_holes[4] = {2, 0, 0, 2};
  const int holes = rng.UniformInt(min_holes[kind], max_holes[kind]);
  for (int i = 0; i < holes; ++i) {
    for (int attempt = 0; attempt < 30; ++attempt) {
      ScrewHoleSpec h;
      h.radius = rng.Uniform(1.2, 2.5);  // perimeter under 16 mm, far below l_max
      h.x = rng.Uniform(-floor.hx + h.radius, floor.hx - h.radius);
      h.y = rng.Uniform(-floor.hy + h.radius, floor.hy - h.radius);
      const PlanRect r{h.x - h.radius, h.x + h.radius, h.y - h.radius, h.y + h.radius};
      if (!floor.Contains(r) || !clear(r, apart)) continue;
      taken.push_back(r);
      plan.screw_holes.push_back(h);
      break;
    }
  }
  return plan;
}

absl::StatusOr<LabeledPart> BuildLargeOpenings(int variant, uint32_t seed) {
  const LargeOpeningsPlan plan = PlanLargeOpenings(variant, seed);
  const BoxShellParams& p = plan.box;
  absl::StatusOr<LabeledShape> part = MakeBoxShell(p);
  if (!part.ok()) return Named(part.status(), variant);

  // Collars and ribs first (the bore is cut through the collar with the hole).
  std::vector<LabeledShape> features;
  const bool any_collar =
      std::any_of(plan.openings.begin(), plan.openings.end(),
                  [](const LargeOpeningSpec& o) { return o.collar_height > 0; });
  if (any_collar || !plan.ribs.empty()) {
    absl::StatusOr<TopoDS_Shape> mid = MakeMidSolid(p);
    if (!mid.ok()) return Named(mid.status(), variant);
    for (const LargeOpeningSpec& o : plan.openings) {
      if (o.collar_height <= 0) continue;
      absl::StatusOr<LabeledShape> collar = MakeCollar(p, *mid, o);
      if (!collar.ok()) return Named(collar.status(), variant);
      features.push_back(*std::move(collar));
    }
    for (const FloorRibSpec& r : plan.ribs) {
      absl::StatusOr<LabeledShape> rib = MakeFloorRib(*mid, r);
      if (!rib.ok()) return Named(rib.status(), variant);
      features.push_back(*std::move(rib));
    }
    // The plan keeps them apart: one boolean fuses them all.
    part = Fuse(*part, MakeCompound(features));
    if (!part.ok()) return Named(part.status(), variant);
  }
  for (const LargeOpeningSpec& o : plan.openings) {
    if (o.collar_height <= 0 || o.collar_root_fillet <= 0) continue;
    // Root fillet round the collar on the floor: INNER_PROTRUSION by BlendRoles (4.3
    // intro: protrusion > bottom).
    const std::string collar = o.CollarOrigin();
    std::vector<FilletEdge> edges;
    for (const TopoDS_Edge& e : EdgesWhere(*part, [&](const FaceRole& a, const FaceRole& b) {
           return a.origin == collar && b.accepted == std::vector<FaceType>{FaceType::kInnerBottom};
         })) {
      edges.push_back({e, o.collar_root_fillet});
    }
    part = FilletEdges(*part, edges);
    if (!part.ok()) return Named(part.status(), variant);
  }

  // Every opening and screw hole in one cut (the plan keeps them pairwise apart).
  std::vector<LabeledShape> tools;
  for (const LargeOpeningSpec& o : plan.openings) {
    absl::StatusOr<LabeledShape> tool = OpeningTool(p, o);
    if (!tool.ok()) return Named(tool.status(), variant);
    tools.push_back(*std::move(tool));
  }
  for (const ScrewHoleSpec& h : plan.screw_holes) {
    absl::StatusOr<LabeledShape> tool;
    try {
      tool = LabelAll(BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(h.x, h.y, -1), gp_Dir(0, 0, 1)),
                                               h.radius, p.thickness + 2)
                          .Shape(),
                      Role(FaceType::kThroughHole, h.Name()));
    } catch (const Standard_Failure& e) {
      return Named(absl::InternalError(absl::StrCat("screw hole: ", e.GetMessageString())),
                   variant);
    }
    if (!tool.ok()) return Named(tool.status(), variant);
    tools.push_back(*std::move(tool));
  }
  part = Cut(*part, MakeCompound(tools));
  if (!part.ok()) return Named(part.status(), variant);

  // Edge finishes (label convention in the header).
  for (const LargeOpeningSpec& o : plan.openings) {
    const bool wall = o.kind == Kind::kWallWindow;
    const FaceType inner_skin = wall ? FaceType::kInnerWall : FaceType::kInnerBottom;
    const FaceType outer_skin = wall ? FaceType::kOuterWall : FaceType::kOuterBottom;
    if (o.inner_edge.present()) {
      part = FinishEdges(*part, o, o.inner_edge, inner_skin, {FaceType::kTransition},
                         o.InnerFinishOrigin());
      if (!part.ok()) return Named(part.status(), variant);
    }
    if (o.outer_edge.present()) {
      part = FinishEdges(*part, o, o.outer_edge, outer_skin, {FaceType::kTransition, outer_skin},
                         o.OuterFinishOrigin());
      if (!part.ok()) return Named(part.status(), variant);
    }
  }
  return FinishPart(kFamily, variant, seed, *part, PartTypes{});
}

}  // namespace shellseg::gen
