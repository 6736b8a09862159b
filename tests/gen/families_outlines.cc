// Family outlines (plan and labels in families_outlines.h).
#include "tests/gen/families_outlines.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <utility>

#include <BRepBuilderAPI_MakeEdge.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakeVertex.hxx>
#include <BRepBuilderAPI_MakeWire.hxx>
#include <BRepGProp.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRepPrimAPI_MakePrism.hxx>
#include <GProp_GProps.hxx>
#include <Standard_Failure.hxx>
#include <TopTools_ListOfShape.hxx>
#include <gp_Ax2.hxx>
#include <gp_Pln.hxx>
#include <gp_Pnt.hxx>
#include <gp_Vec.hxx>

#include "absl/strings/str_cat.h"
#include "tests/gen/box_shell.h"
#include "tests/gen/families.h"
#include "tests/gen/inner_features.h"
#include "tests/gen/labeled_shape.h"

namespace shellseg::gen {
namespace {

constexpr std::string_view kFamily = "outlines";
constexpr int kKinds = 6;
// Clearance between the footprints of two features: more than two foot fillets
// (<= 0.4 t each) need, so features never touch and each stays its own group.
constexpr double kApart = 3.0;
// Random spots tried per feature before it is left out (plans are cheap).
constexpr int kAttempts = 200;

absl::Status Named(const absl::Status& s, int variant) {
  return absl::Status(s.code(), absl::StrCat(std::string(kFamily), "-", variant, ": ",
                                             std::string(s.message())));
}

std::string Mm(double v) { return absl::StrCat(std::round(v * 10) / 10); }

// ---- The footprint on the floor plan ----------------------------------------------

struct Vec2 {
  double x = 0, y = 0;
};

// The outer skin's outline at z = 0 (counter-clockwise polygon) with plan-view queries.
class Footprint {
 public:
  explicit Footprint(const std::vector<OutlineVertex>& v) : v_(v) {}
  int Size() const { return static_cast<int>(v_.size()); }
  const OutlineVertex& Vertex(int i) const { return v_[(i % Size() + Size()) % Size()]; }
  // Edge i runs from vertex i to vertex i + 1: start, unit direction, length, outward
  // normal (the right-hand side of a counter-clockwise outline).
  Vec2 Start(int i) const { return {Vertex(i).x, Vertex(i).y}; }
  double Length(int i) const {
    return std::hypot(Vertex(i + 1).x - Vertex(i).x, Vertex(i + 1).y - Vertex(i).y);
  }
  Vec2 Direction(int i) const {
    const double l = Length(i);
    return {(Vertex(i + 1).x - Vertex(i).x) / l, (Vertex(i + 1).y - Vertex(i).y) / l};
  }
  Vec2 Normal(int i) const {
    const Vec2 d = Direction(i);
    return {d.y, -d.x};
  }
  bool Inside(double x, double y) const {
    bool in = false;
    for (int i = 0, j = Size() - 1; i < Size(); j = i++) {
      const OutlineVertex &a = v_[i], &b = v_[j];
      if ((a.y > y) != (b.y > y) && x < (b.x - a.x) * (y - a.y) / (b.y - a.y) + a.x) in = !in;
    }
    return in;
  }
  double DistanceToEdge(int i, double x, double y) const {
    const Vec2 s = Start(i), d = Direction(i);
    const double along = std::clamp((x - s.x) * d.x + (y - s.y) * d.y, 0.0, Length(i));
    return std::hypot(x - s.x - along * d.x, y - s.y - along * d.y);
  }
  // Distance to the outline, leaving out edge `skip` (-1: none).
  double DistanceToOutline(double x, double y, int skip = -1) const {
    double d = std::numeric_limits<double>::max();
    for (int i = 0; i < Size(); ++i) {
      if (i != skip) d = std::min(d, DistanceToEdge(i, x, y));
    }
    return d;
  }
  // The exterior (turning) angle at vertex i, radians: > 0 convex, < 0 concave.
  double ExteriorAngle(int i) const {
    const Vec2 a = Direction(i - 1), b = Direction(i);
    return std::atan2(a.x * b.y - a.y * b.x, a.x * b.x + a.y * b.y);
  }

 private:
  std::vector<OutlineVertex> v_;
};

// Where the floor is flat: inside the outline, `wall_zone` + r from the outer skin's
// edges (the wall, its bottom fillet and a margin) and clear of the corners, whose
// fillets reach further in than the straight walls.
bool FloorHasRoom(const Footprint& fp, double wall_zone, double x, double y, double r,
                  int skip_edge = -1) {
  if (!fp.Inside(x, y)) return false;
  if (fp.DistanceToOutline(x, y, skip_edge) < wall_zone + r) return false;
  // A concave corner is a convex edge inside: the distance to the edges covers it.
  for (int i = 0; i < fp.Size(); ++i) {
    const OutlineVertex& v = fp.Vertex(i);
    if (!v.concave && std::hypot(x - v.x, y - v.y) < 1.5 * v.radius + wall_zone + r) return false;
  }
  return true;
}

// A disc of the floor plan a feature occupies (features are kept kApart apart).
struct Disc {
  double x = 0, y = 0, r = 0;
};

// ---- Footprints ---------------------------------------------------------------------

std::vector<OutlineVertex> Polygon(const std::vector<Vec2>& points) {
  std::vector<OutlineVertex> v;
  for (const Vec2& p : points) v.push_back({p.x, p.y, false, 0});
  return v;
}

std::vector<OutlineVertex> RandomOutline(OutlineKind kind, Rng& rng) {
  const double a = rng.Uniform(130, 190);  // X extent
  const double b = rng.Uniform(100, std::min(150.0, a));  // Y extent
  const double hx = a / 2, hy = b / 2;
  switch (kind) {
    case OutlineKind::kL: {
      // Arms at least 55 mm wide: room for the features on both.
      const double arm_x = rng.Uniform(0.45, 0.6) * a, arm_y = rng.Uniform(0.45, 0.6) * b;
      return Polygon({{-hx, -hy}, {hx, -hy}, {hx, -hy + arm_y}, {-hx + arm_x, -hy + arm_y},
                      {-hx + arm_x, hy}, {-hx, hy}});
    }
    case OutlineKind::kU: {
      // The slot opens towards +Y between two arms.
      const double slot = rng.Uniform(0.25, 0.35) * a, depth = rng.Uniform(0.35, 0.5) * b;
      return Polygon({{-hx, -hy}, {hx, -hy}, {hx, hy}, {slot / 2, hy}, {slot / 2, hy - depth},
                      {-slot / 2, hy - depth}, {-slot / 2, hy}, {-hx, hy}});
    }
    case OutlineKind::kT: {
      const double stem = rng.Uniform(0.4, 0.55) * a, bar = rng.Uniform(0.4, 0.55) * b;
      return Polygon({{-stem / 2, -hy}, {stem / 2, -hy}, {stem / 2, hy - bar}, {hx, hy - bar},
                      {hx, hy}, {-hx, hy}, {-hx, hy - bar}, {-stem / 2, hy - bar}});
    }
    case OutlineKind::kHexagon: {
      // Elongated: points at ±X, the slanted walls at about 60° to the X axis.
      const double k = hy * std::tan(M_PI / 6) * rng.Uniform(0.9, 1.2);
      return Polygon({{-hx, 0}, {-hx + k, -hy}, {hx - k, -hy}, {hx, 0}, {hx - k, hy}, {-hx + k, hy}});
    }
    case OutlineKind::kOctagon: {
      const double cx = rng.Uniform(0.15, 0.25) * a;
      const double cy = std::min(rng.Uniform(0.8, 1.2) * cx, 0.3 * b);
      return Polygon({{-hx + cx, -hy}, {hx - cx, -hy}, {hx, -hy + cy}, {hx, hy - cy}, {hx - cx, hy},
                      {-hx + cx, hy}, {-hx, hy - cy}, {-hx, -hy + cy}});
    }
    case OutlineKind::kNotched: {
      // A rounded rectangle with a rectangular notch in one corner (here +X+Y; the
      // corner is random through a rotation of the points).
      const double nx = rng.Uniform(0.15, 0.25) * a, ny = rng.Uniform(0.2, 0.3) * b;
      std::vector<Vec2> p = {{-hx, -hy}, {hx, -hy}, {hx, hy - ny}, {hx - nx, hy - ny},
                             {hx - nx, hy}, {-hx, hy}};
      if (rng.Chance(0.5)) {  // mirror to the -X+Y corner, keeping the order counter-clockwise
        for (Vec2& q : p) q.x = -q.x;
        std::reverse(p.begin(), p.end());
      }
      return Polygon(p);
    }
  }
  return {};
}

// Outer corner radii: convex corners from just over the thickness to ~10 mm over it
// (inner radii r - t on both sides of r_max), concave ones 0.8-6 mm (inner r + t). No
// fillet takes more than 35 % of either edge it runs onto.
void RandomCornerRadii(std::vector<OutlineVertex>& v, double t, Rng& rng) {
  Footprint fp(v);
  for (int i = 0; i < fp.Size(); ++i) {
    const double turn = fp.ExteriorAngle(i);
    v[i].concave = turn < 0;
    v[i].radius = v[i].concave ? rng.Uniform(0.8, 6) : rng.Uniform(t + 1, t + 11);
    const double tangent = std::tan(std::abs(turn) / 2);
    const double room =
        0.35 * std::min(fp.Length(i), fp.Length(i - 1)) / std::max(tangent, 1e-6);
    v[i].radius = std::min(v[i].radius, room);
    // A convex corner keeps an inner fillet of at least 0.5 mm (its offset).
    if (!v[i].concave) v[i].radius = std::max(v[i].radius, t + 0.5);
  }
}

// ---- Plan ---------------------------------------------------------------------------

// The inner skin of a wall at height z, as the signed distance from the outer skin's
// line at z = 0 along the wall's outward normal (the walls lean outwards going up, the
// inner skin lies t / cos(draft) inside the outer one, measured horizontally).
double InnerSkinAt(const OutlinesPlan& plan, double z) {
  const double draft = plan.draft_deg * M_PI / 180;
  return z * std::tan(draft) - plan.thickness / std::cos(draft);
}

struct Placement {
  const Footprint& fp;
  const OutlinesPlan& plan;
  double wall_zone;  // from the outer skin: the wall, its bottom fillet and a margin
  double InnerAt(double z) const { return InnerSkinAt(plan, z); }
  Vec2 At(int edge, double along, double s) const {
    const Vec2 o = fp.Start(edge), d = fp.Direction(edge), n = fp.Normal(edge);
    return {o.x + d.x * along + n.x * s, o.y + d.y * along + n.y * s};
  }
};

// Distance of (x, y) to the centre line of a grid rib (a T rib counts as a full line:
// conservative).
double DistanceToRib(const GridRib& r, double x, double y) {
  return std::abs((r.along_x ? y : x) - r.offset);
}

}  // namespace

const char* OutlineKindName(OutlineKind kind) {
  switch (kind) {
    case OutlineKind::kL: return "L";
    case OutlineKind::kU: return "U";
    case OutlineKind::kT: return "T";
    case OutlineKind::kHexagon: return "hexagon";
    case OutlineKind::kOctagon: return "octagon";
    case OutlineKind::kNotched: return "notched";
  }
  return "?";
}

std::string GridRib::Name() const {
  return absl::StrCat("grid rib along ", along_x ? "X at y=" : "Y at x=", Mm(offset),
                      t_joint ? " (T joint)" : "");
}
std::string GussetedBoss::Name() const {
  return absl::StrCat("screw boss at (", std::round(x), ",", std::round(y), ")");
}
std::string GussetedBoss::GussetName(int i) const { return absl::StrCat(Name(), " gusset ", i); }
std::string WallBoss::Name() const { return absl::StrCat("wall boss on edge ", edge); }
std::string WallBoss::RibName() const { return Name() + " rib"; }
std::string SnapHook::Name() const { return absl::StrCat("snap hook on edge ", edge); }
std::string FloorHole::Name() const {
  return absl::StrCat("floor hole at (", std::round(x), ",", std::round(y), ")");
}

int OutlinesPlan::ConcaveCorners() const {
  return static_cast<int>(std::count_if(vertices.begin(), vertices.end(),
                                        [](const OutlineVertex& v) { return v.concave; }));
}

OutlinesPlan PlanOutlines(int variant, uint32_t seed) {
  Rng rng(kFamily, variant, seed);
  OutlinesPlan plan;
  plan.kind = static_cast<OutlineKind>(variant % kKinds);
  plan.thickness = rng.Uniform(1.5, 3);
  plan.draft_deg = rng.Uniform(1, 4);
  plan.height = rng.Uniform(28, 45);
  const double t = plan.thickness, h = plan.height;
  plan.bottom_fillet = rng.Uniform(t + 1, t + 4);
  plan.rim_outer_fillet = rng.Chance(0.4) ? rng.Uniform(0.2, 0.45) * t : 0;
  plan.rim_inner_fillet = rng.Chance(0.4) ? rng.Uniform(0.2, 0.45) * t : 0;
  plan.vertices = RandomOutline(plan.kind, rng);
  RandomCornerRadii(plan.vertices, t, rng);
  const Footprint fp(plan.vertices);
  const double r_ib = plan.InnerBottomRadius();
  const Placement place{fp, plan, t + r_ib + 2};
  // Feature tops stay this far below the rim and its inner fillet.
  const double below_rim = h - plan.rim_inner_fillet - 2;
  double x_lo = 1e9, x_hi = -1e9, y_lo = 1e9, y_hi = -1e9;
  for (const OutlineVertex& v : plan.vertices) {
    x_lo = std::min(x_lo, v.x), x_hi = std::max(x_hi, v.x);
    y_lo = std::min(y_lo, v.y), y_hi = std::max(y_hi, v.y);
  }
  // A rib meets the walls away from every vertical corner and its fillets.
  auto clear_of_corners = [&](bool along_x, double offset, double width) {
    for (const OutlineVertex& v : plan.vertices) {
      if (std::abs((along_x ? v.y : v.x) - offset) < v.radius + t + 4 + width) return false;
    }
    return true;
  };
  std::vector<Disc> taken;
  auto free = [&](const Disc& d) {
    for (const Disc& o : taken) {
      if (std::hypot(d.x - o.x, d.y - o.y) < d.r + o.r + kApart) return false;
    }
    for (const GridRib& r : plan.ribs) {
      if (DistanceToRib(r, d.x, d.y) < d.r + r.width / 2 + kApart) return false;
    }
    return true;
  };

  // Rib grid: 1-2 ribs along X, 1-2 along Y crossing them (+ joints), one of these
  // ending on an X rib (T joint) by chance.
  const double rib_width = std::max(0.8, rng.Uniform(0.5, 0.8) * t);
  const double rib_top = rng.Uniform(0.3, 0.6) * h;
  const int ribs_x = rng.UniformInt(1, 2), ribs_y = rng.UniformInt(1, 2);
  for (int i = 0; i < ribs_x; ++i) {
    for (int attempt = 0; attempt < kAttempts; ++attempt) {
      GridRib r{true, rng.Uniform(y_lo, y_hi), rib_width, rib_top};
      if (!clear_of_corners(true, r.offset, r.width)) continue;
      bool apart = true;
      for (const GridRib& o : plan.ribs) apart = apart && std::abs(o.offset - r.offset) > 15;
      // It must cross flat floor somewhere, with room for a crossing rib's joint.
      bool crosses = false;
      for (double x = x_lo; x <= x_hi && !crosses; x += 2) {
        crosses = FloorHasRoom(fp, place.wall_zone, x, r.offset, 10);
      }
      if (!apart || !crosses) continue;
      plan.ribs.push_back(r);
      break;
    }
  }
  const std::vector<GridRib> x_ribs = plan.ribs;
  for (int i = 0; i < ribs_y && !x_ribs.empty(); ++i) {
    for (int attempt = 0; attempt < kAttempts; ++attempt) {
      GridRib r{false, rng.Uniform(x_lo, x_hi), rib_width, rib_top};
      if (!clear_of_corners(false, r.offset, r.width)) continue;
      bool apart = true;
      for (const GridRib& o : plan.ribs) {
        apart = apart && (o.along_x || std::abs(o.offset - r.offset) > 15);
      }
      // Every crossing with an X rib on flat floor, away from the walls, or well outside
      // the part (where the footprint is concave).
      const GridRib& end_on = x_ribs[rng.UniformInt(0, static_cast<int>(x_ribs.size()) - 1)];
      bool crossings = FloorHasRoom(fp, place.wall_zone, r.offset, end_on.offset, 8);
      for (const GridRib& o : x_ribs) {
        const bool outside = !fp.Inside(r.offset, o.offset) &&
                             fp.DistanceToOutline(r.offset, o.offset) > place.wall_zone + 5;
        crossings = crossings && (outside || FloorHasRoom(fp, place.wall_zone, r.offset, o.offset, 5));
      }
      if (!apart || !crossings) continue;
      if (i == ribs_y - 1 && rng.Chance(0.5)) {
        r.t_joint = true;
        r.t_end = end_on.offset;
        r.t_side = rng.Chance(0.5) ? 1 : -1;
      }
      plan.ribs.push_back(r);
      break;
    }
  }

  // Edges long enough to carry a wall feature clear of both corners.
  auto random_edge_spot = [&](double half_width, double* along, int* edge) {
    const int e = rng.UniformInt(0, fp.Size() - 1);
    const double lo = 1.5 * fp.Vertex(e).radius + t + 4 + half_width;
    const double hi = fp.Length(e) - 1.5 * fp.Vertex(e + 1).radius - t - 4 - half_width;
    if (hi <= lo) return false;
    *edge = e;
    *along = rng.Uniform(lo, hi);
    return true;
  };

  // A boss in front of a wall, joined to it by a rib.
  for (int attempt = 0; attempt < kAttempts; ++attempt) {
    WallBoss b;
    b.radius = rng.Uniform(2.8, 4.5);
    if (!random_edge_spot(b.radius, &b.along, &b.edge)) continue;
    b.distance = r_ib + rng.Uniform(3, 8);
    b.top_z = rng.Uniform(0.5, 0.8) * below_rim;
    b.hole_radius = rng.Uniform(0.3, 0.45) * b.radius;
    b.hole_depth = rng.Uniform(0.4, 0.8) * (b.top_z - t - 1);
    b.rib_width = std::max(0.8, rng.Uniform(0.5, 0.8) * t);
    b.rib_top_z = rng.Uniform(0.4, 0.8) * b.top_z;
    const double s_centre = place.InnerAt(t) - b.distance - b.radius;
    const Vec2 c = place.At(b.edge, b.along, s_centre);
    // The boss on flat floor, clear of the other walls; the rib (sampled) clear of the
    // grid.
    if (!FloorHasRoom(fp, place.wall_zone, c.x, c.y, b.radius, b.edge) ||
        fp.DistanceToOutline(c.x, c.y, b.edge) < 2 * place.wall_zone + b.radius) {
      continue;
    }
    bool ok = free({c.x, c.y, b.radius});
    for (double s = s_centre; s < 0 && ok; s += 1) {
      const Vec2 q = place.At(b.edge, b.along, s);
      ok = free({q.x, q.y, b.rib_width / 2});
    }
    if (!ok) continue;
    taken.push_back({c.x, c.y, b.radius});
    for (double s = s_centre; s < 0; s += 1) {
      const Vec2 q = place.At(b.edge, b.along, s);
      taken.push_back({q.x, q.y, b.rib_width / 2});
    }
    plan.wall_bosses.push_back(b);
    break;
  }

  // Snap hooks on the floor in front of a wall, the barb facing the wall.
  const int hooks = rng.UniformInt(1, 2);
  for (int i = 0; i < hooks; ++i) {
    for (int attempt = 0; attempt < kAttempts; ++attempt) {
      SnapHook k;
      k.width = rng.Uniform(5, 9);
      if (!random_edge_spot(k.width / 2, &k.along, &k.edge)) continue;
      k.tongue_thickness = std::max(1.0, rng.Uniform(0.8, 1.2) * t);
      k.barb_depth = rng.Uniform(0.8, 1.5);
      k.barb_height = rng.Uniform(2.0, 3.5);
      // The barb clears the wall's bottom fillet by 0.8-2 mm.
      k.gap = k.barb_depth + rng.Uniform(0.8, 2.0);
      k.tip_z = rng.Uniform(std::max(t + k.barb_height + 6, 0.45 * h), below_rim - 1);
      const double back = place.InnerAt(t) - r_ib - k.gap;
      const double front = back - k.tongue_thickness;
      const Vec2 c = place.At(k.edge, k.along, (back + k.barb_depth + front) / 2);
      const double r = std::hypot(k.width / 2, (back + k.barb_depth - front) / 2);
      if (!fp.Inside(c.x, c.y) ||
          fp.DistanceToOutline(c.x, c.y, k.edge) < 2 * place.wall_zone + r) {
        continue;
      }
      if (!free({c.x, c.y, r})) continue;
      taken.push_back({c.x, c.y, r});
      plan.hooks.push_back(k);
      break;
    }
  }

  // Screw bosses with gussets on the free floor.
  const int bosses = rng.UniformInt(1, 2);
  for (int i = 0; i < bosses; ++i) {
    for (int attempt = 0; attempt < kAttempts; ++attempt) {
      GussetedBoss b;
      b.radius = rng.Uniform(2.8, 4.5);
      b.top_z = rng.Uniform(0.5, 0.85) * below_rim;
      b.hole_radius = rng.Uniform(0.3, 0.45) * b.radius;
      b.hole_depth = rng.Uniform(0.4, 0.8) * (b.top_z - t - 1);
      b.gusset_thickness = std::max(0.8, rng.Uniform(0.5, 0.8) * t);
      b.gusset_z = rng.Uniform(std::max(t + 3, 0.3 * b.top_z), 0.7 * b.top_z);
      b.gusset_leg = rng.Uniform(3, 7);
      b.gusset_land = rng.Uniform(0.4, 1.0);
      const int count = rng.UniformInt(2, 4);
      const double first = rng.Uniform(0, 90);
      for (int g = 0; g < count; ++g) b.gusset_angles_deg.push_back(first + 360.0 * g / count);
      b.x = rng.Uniform(x_lo, x_hi);
      b.y = rng.Uniform(y_lo, y_hi);
      if (!FloorHasRoom(fp, place.wall_zone, b.x, b.y, b.Reach())) continue;
      if (!free({b.x, b.y, b.Reach()})) continue;
      taken.push_back({b.x, b.y, b.Reach()});
      plan.bosses.push_back(b);
      break;
    }
  }

  // Small round through holes in the free floor.
  const int holes = rng.Chance(0.7) ? rng.UniformInt(1, 3) : 0;
  for (int i = 0; i < holes; ++i) {
    for (int attempt = 0; attempt < kAttempts; ++attempt) {
      FloorHole hole{rng.Uniform(x_lo, x_hi), rng.Uniform(y_lo, y_hi), rng.Uniform(1.0, 2.2)};
      if (!FloorHasRoom(fp, place.wall_zone, hole.x, hole.y, hole.radius)) continue;
      if (!free({hole.x, hole.y, hole.radius})) continue;
      taken.push_back({hole.x, hole.y, hole.radius});
      plan.holes.push_back(hole);
      break;
    }
  }
  plan.foot_fillet = rng.Chance(0.4) ? rng.Uniform(0.25, 0.4) * t : 0;
  return plan;
}

namespace {

// ---- Solids -------------------------------------------------------------------------

// A closed polygon swept by `extrusion`, every face labeled: the side face swept from
// segment i gets side_roles[i], the two caps cap_role. Returns a solid of positive volume.
absl::StatusOr<LabeledShape> LabeledPrism(const std::vector<gp_Pnt>& points,
                                          const gp_Vec& extrusion,
                                          const std::vector<FaceRole>& side_roles,
                                          const FaceRole& first_cap, const FaceRole& last_cap) {
  try {
    // Shared vertices, so the wire keeps these very edges (MakeWire would copy edges to
    // merge separate vertices) and Generated() finds each segment's side face.
    std::vector<TopoDS_Vertex> vertices;
    for (const gp_Pnt& p : points) vertices.push_back(BRepBuilderAPI_MakeVertex(p).Vertex());
    BRepBuilderAPI_MakeWire wire;
    std::vector<TopoDS_Edge> edges;
    for (size_t i = 0; i < points.size(); ++i) {
      edges.push_back(
          BRepBuilderAPI_MakeEdge(vertices[i], vertices[(i + 1) % points.size()]).Edge());
      wire.Add(edges.back());
    }
    if (!wire.IsDone()) return absl::InternalError("prism: wire failed");
    BRepBuilderAPI_MakeFace face(wire.Wire(), /*OnlyPlane=*/true);
    if (!face.IsDone()) return absl::InternalError("prism: face failed");
    BRepPrimAPI_MakePrism prism(face.Face(), extrusion);
    if (!prism.IsDone()) return absl::InternalError("prism: sweep failed");
    TopoDS_Shape solid = prism.Shape();
    const TopoDS_Shape first = prism.FirstShape(), last = prism.LastShape();
    FaceRoleMap roles;
    std::vector<std::pair<TopoDS_Shape, FaceRole>> sides;
    for (size_t i = 0; i < edges.size(); ++i) {
      for (const TopoDS_Shape& f : prism.Generated(edges[i])) {
        if (f.ShapeType() == TopAbs_FACE) sides.emplace_back(f, side_roles[i]);
      }
    }
    GProp_GProps props;
    BRepGProp::VolumeProperties(solid, props);
    if (props.Mass() < 0) solid.Reverse();
    return LabelShape(solid, [&](const TopoDS_Face& f) -> std::optional<FaceRole> {
      if (f.IsSame(first)) return first_cap;
      if (f.IsSame(last)) return last_cap;
      for (const auto& [s, role] : sides) {
        if (f.IsSame(s)) return role;
      }
      return std::nullopt;
    });
  } catch (const Standard_Failure& e) {
    return absl::InternalError(absl::StrCat("prism: ", e.GetMessageString()));
  }
}

// The solid blank: the footprint swept to the rim height, sides OUTER_WALL, bottom
// OUTER_BOTTOM, the top the opening cap (TRANSITION, the rim once shelled), the sides
// drafted outwards about z = 0 and the vertical and bottom edges filleted.
absl::StatusOr<LabeledShape> MakeOutlineBlank(const OutlinesPlan& plan) {
  std::vector<gp_Pnt> points;
  std::vector<FaceRole> sides;
  for (size_t i = 0; i < plan.vertices.size(); ++i) {
    points.emplace_back(plan.vertices[i].x, plan.vertices[i].y, 0);
    sides.push_back(Role(FaceType::kOuterWall, absl::StrCat("outer wall edge ", i)));
  }
  absl::StatusOr<LabeledShape> blank =
      LabeledPrism(points, gp_Vec(0, 0, plan.height), sides, Role(FaceType::kOuterBottom, "outer bottom"),
                   Role(FaceType::kTransition, "opening cap"));
  if (!blank.ok()) return blank.status();
  blank = Draft(*blank, blank->FacesWith(FaceType::kOuterWall), gp_Dir(0, 0, 1),
                -plan.draft_deg * M_PI / 180, gp_Pln(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1)));
  if (!blank.ok()) return blank.status();
  // Vertical edges: the edge between the sides of edges i - 1 and i is vertex i's.
  std::vector<FilletEdge> vertical, bottom;
  const int n = static_cast<int>(plan.vertices.size());
  for (int i = 0; i < n; ++i) {
    const std::string before = absl::StrCat("outer wall edge ", (i + n - 1) % n);
    const std::string after = absl::StrCat("outer wall edge ", i);
    for (const TopoDS_Edge& e : EdgesWhere(*blank, [&](const FaceRole& a, const FaceRole& b) {
           return !a.fillet && !b.fillet && a.origin == before && b.origin == after;
         })) {
      vertical.push_back({e, plan.vertices[i].radius});
    }
  }
  for (const TopoDS_Edge& e : EdgesBetween(*blank, FaceType::kOuterWall, FaceType::kOuterBottom)) {
    bottom.push_back({e, plan.bottom_fillet});
  }
  // One blend of both loops where OCCT manages it (the corners get vertex blends), else the
  // vertical corners first (deterministic for the same plan).
  std::vector<FilletEdge> all = vertical;
  all.insert(all.end(), bottom.begin(), bottom.end());
  absl::StatusOr<LabeledShape> together = FilletEdges(*blank, all);
  if (together.ok()) return together;
  absl::StatusOr<LabeledShape> corners = FilletEdges(*blank, vertical);
  if (!corners.ok()) return corners.status();
  std::vector<FilletEdge> bottom_after;
  for (const TopoDS_Edge& e : EdgesBetween(*corners, FaceType::kOuterWall, FaceType::kOuterBottom)) {
    bottom_after.push_back({e, plan.bottom_fillet});
  }
  return FilletEdges(*corners, bottom_after);
}

struct FeatureFrame {
  const Footprint& fp;
  int edge;
  gp_Pnt At(double along, double s, double z) const {
    const Vec2 o = fp.Start(edge), d = fp.Direction(edge), n = fp.Normal(edge);
    return gp_Pnt(o.x + d.x * along + n.x * s, o.y + d.y * along + n.y * s, z);
  }
  gp_Vec Along() const { return gp_Vec(fp.Direction(edge).x, fp.Direction(edge).y, 0); }
};

// A feature solid clipped to the mid-surface solid, so its root is buried half-way in
// the floor and walls (inner_features.h).
absl::StatusOr<LabeledShape> Clipped(const LabeledShape& body, const TopoDS_Shape& mid_solid,
                                     const std::string& name) {
  absl::StatusOr<LabeledShape> mid =
      LabelAll(mid_solid, Role(FaceType::kInnerProtrusion, name + " (buried in the wall)"));
  if (!mid.ok()) return mid.status();
  return Common(body, *mid);
}

absl::StatusOr<LabeledShape> MakeGridRib(const TopoDS_Shape& mid_solid, const GridRib& r) {
  const double reach = 400;  // longer than any part: the mid solid trims the ends
  double lo = -reach, hi = reach;
  if (r.t_joint) {
    lo = r.t_side > 0 ? r.t_end : -reach;
    hi = r.t_side > 0 ? reach : r.t_end;
  }
  auto p = [&](double along, double across) {
    return r.along_x ? gp_Pnt(along, r.offset + across, 0) : gp_Pnt(r.offset + across, along, 0);
  };
  const double w = r.width / 2;
  std::vector<gp_Pnt> pts = {p(lo, -w), p(hi, -w), p(hi, w), p(lo, w)};
  if (!r.along_x) std::reverse(pts.begin(), pts.end());
  const FaceRole role = Role(FaceType::kInnerProtrusion, r.Name());
  absl::StatusOr<LabeledShape> bar =
      LabeledPrism(pts, gp_Vec(0, 0, r.top_z), {role, role, role, role}, role, role);
  if (!bar.ok()) return bar.status();
  return Clipped(*bar, mid_solid, r.Name());
}

// A cylindrical boss from the floor to top_z with a blind hole (4.3.4 (1): the hole's
// faces belong to the boss), clipped to the mid solid; `extra` solids (gussets, a rib)
// are fused to it before the hole is cut.
absl::StatusOr<LabeledShape> MakeBossWith(const TopoDS_Shape& mid_solid, const std::string& name,
                                          double x, double y, double radius, double top_z,
                                          double hole_radius, double hole_depth,
                                          const std::vector<LabeledShape>& extra) {
  absl::StatusOr<LabeledShape> body;
  try {
    body = LabelAll(
        BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(x, y, 0), gp_Dir(0, 0, 1)), radius, top_z).Shape(),
        Role(FaceType::kInnerProtrusion, name));
  } catch (const Standard_Failure& e) {
    return absl::InternalError(absl::StrCat(name, ": ", e.GetMessageString()));
  }
  if (!body.ok()) return body.status();
  for (const LabeledShape& e : extra) {
    body = Fuse(*body, e);
    if (!body.ok()) return body.status();
  }
  body = Clipped(*body, mid_solid, name);
  if (!body.ok()) return body.status();
  absl::StatusOr<LabeledShape> hole;
  try {
    hole = LabelAll(BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(x, y, top_z - hole_depth), gp_Dir(0, 0, 1)),
                                             hole_radius, hole_depth + 1.0)
                        .Shape(),
                    Role(FaceType::kInnerProtrusion, name + ", blind hole"));
  } catch (const Standard_Failure& e) {
    return absl::InternalError(absl::StrCat(name, " hole: ", e.GetMessageString()));
  }
  if (!hole.ok()) return hole.status();
  return Cut(*body, *hole);
}

absl::StatusOr<LabeledShape> MakeGussetedBoss(const OutlinesPlan& plan,
                                              const TopoDS_Shape& mid_solid,
                                              const GussetedBoss& b) {
  const double t = plan.thickness;
  std::vector<LabeledShape> gussets;
  for (size_t g = 0; g < b.gusset_angles_deg.size(); ++g) {
    const double a = b.gusset_angles_deg[g] * M_PI / 180;
    const gp_Vec radial(std::cos(a), std::sin(a), 0), across(-std::sin(a), std::cos(a), 0);
    // Profile in the vertical plane through the axis: from inside the boss wall (clear of
    // the hole) out to the land at gusset_z, the hypotenuse down to the floor `leg` out
    // and on into the floor (the mid solid clips it at t / 2).
    const double s_in = 0.75 * b.radius, s_top = b.radius + b.gusset_land;
    const double s_floor = b.radius + b.gusset_leg;
    const double s_zero = s_floor + (s_floor - s_top) * t / (b.gusset_z - t);
    const double w = b.gusset_thickness / 2;
    auto at = [&](double s, double z) {
      return gp_Pnt(b.x, b.y, z).Translated(radial * s - across * w);
    };
    const FaceRole role = Role(FaceType::kInnerProtrusion, b.GussetName(static_cast<int>(g)));
    absl::StatusOr<LabeledShape> gusset =
        LabeledPrism({at(s_in, 0), at(s_zero, 0), at(s_top, b.gusset_z), at(s_in, b.gusset_z)},
                     across * (2 * w), {role, role, role, role}, role, role);
    if (!gusset.ok()) return gusset.status();
    gussets.push_back(*std::move(gusset));
  }
  return MakeBossWith(mid_solid, b.Name(), b.x, b.y, b.radius, b.top_z, b.hole_radius,
                      b.hole_depth, gussets);
}

absl::StatusOr<LabeledShape> MakeWallBoss(const OutlinesPlan& plan, const Footprint& fp,
                                          const TopoDS_Shape& mid_solid, const WallBoss& b) {
  const double tan_draft = std::tan(plan.draft_deg * M_PI / 180);
  const double s_centre = InnerSkinAt(plan, plan.thickness) - b.distance - b.radius;
  const FeatureFrame f{fp, b.edge};
  // From inside the boss wall (clear of the hole) to beyond the outer skin: the mid solid
  // buries the end half-way in the wall.
  const double s0 = s_centre + 0.7 * b.radius, s1 = b.rib_top_z * tan_draft + 1;
  const double w = b.rib_width / 2;
  const FaceRole role = Role(FaceType::kInnerProtrusion, b.RibName());
  absl::StatusOr<LabeledShape> rib = LabeledPrism(
      {f.At(b.along - w, s0, 0), f.At(b.along - w, s1, 0), f.At(b.along + w, s1, 0),
       f.At(b.along + w, s0, 0)},
      gp_Vec(0, 0, b.rib_top_z), {role, role, role, role}, role, role);
  if (!rib.ok()) return rib.status();
  const gp_Pnt c = f.At(b.along, s_centre, 0);
  return MakeBossWith(mid_solid, b.Name(), c.X(), c.Y(), b.radius, b.top_z, b.hole_radius,
                      b.hole_depth, {*rib});
}

absl::StatusOr<LabeledShape> MakeHook(const OutlinesPlan& plan, const Footprint& fp,
                                      const TopoDS_Shape& mid_solid, const SnapHook& k) {
  const double back = InnerSkinAt(plan, plan.thickness) - plan.InnerBottomRadius() - k.gap;
  const double front = back - k.tongue_thickness;
  const double bd = k.barb_depth, catch_z = k.tip_z - k.barb_height;
  const double land = 0.4;  // the barb's outer face: no knife edge
  const FeatureFrame f{fp, k.edge};
  // Profile in the wall's (s, z) plane (s grows towards the wall), one named face per
  // segment; swept along the wall by the hook's width.
  const double a0 = k.along - k.width / 2;
  const std::vector<std::pair<std::pair<double, double>, std::string>> profile = {
      {{front, 0}, "tongue root"},
      {{back, 0}, "tongue back"},
      {{back, catch_z}, "barb catch face"},
      {{back + bd, catch_z}, "barb land"},
      {{back + bd, catch_z + land}, "barb ramp"},
      {{back, k.tip_z}, "tip"},
      {{front, k.tip_z}, "tongue front"},
  };
  std::vector<gp_Pnt> pts;
  std::vector<FaceRole> roles;
  for (const auto& [sz, what] : profile) {
    pts.push_back(f.At(a0, sz.first, sz.second));
    roles.push_back(Role(FaceType::kInnerProtrusion, k.FaceName(what)));
  }
  const FaceRole side = Role(FaceType::kInnerProtrusion, k.FaceName("side"));
  absl::StatusOr<LabeledShape> hook = LabeledPrism(pts, f.Along() * k.width, roles, side, side);
  if (!hook.ok()) return hook.status();
  return Clipped(*hook, mid_solid, k.Name());
}

}  // namespace

absl::StatusOr<LabeledPart> BuildOutlines(int variant, uint32_t seed) {
  const OutlinesPlan plan = PlanOutlines(variant, seed);
  const Footprint fp(plan.vertices);
  absl::StatusOr<LabeledShape> blank = MakeOutlineBlank(plan);
  if (!blank.ok()) return Named(blank.status(), variant);
  absl::StatusOr<LabeledShape> part = ShellThroughCap(*blank, plan.thickness);
  if (!part.ok()) return Named(part.status(), variant);
  absl::StatusOr<TopoDS_Shape> mid = OffsetSolid(blank->shape, -0.5 * plan.thickness);
  if (!mid.ok()) return Named(mid.status(), variant);

  // The rib grid as one solid (its ribs cross), then every feature in one boolean (the
  // plan keeps them kApart apart).
  std::vector<LabeledShape> features;
  std::optional<LabeledShape> grid;
  for (const GridRib& r : plan.ribs) {
    absl::StatusOr<LabeledShape> rib = MakeGridRib(*mid, r);
    if (!rib.ok()) return Named(rib.status(), variant);
    if (!grid.has_value()) {
      grid = *std::move(rib);
    } else {
      absl::StatusOr<LabeledShape> fused = Fuse(*grid, *rib);
      if (!fused.ok()) return Named(fused.status(), variant);
      grid = *std::move(fused);
    }
  }
  for (const GussetedBoss& b : plan.bosses) {
    absl::StatusOr<LabeledShape> boss = MakeGussetedBoss(plan, *mid, b);
    if (!boss.ok()) return Named(boss.status(), variant);
    features.push_back(*std::move(boss));
  }
  for (const WallBoss& b : plan.wall_bosses) {
    absl::StatusOr<LabeledShape> boss = MakeWallBoss(plan, fp, *mid, b);
    if (!boss.ok()) return Named(boss.status(), variant);
    features.push_back(*std::move(boss));
  }
  for (const SnapHook& k : plan.hooks) {
    absl::StatusOr<LabeledShape> hook = MakeHook(plan, fp, *mid, k);
    if (!hook.ok()) return Named(hook.status(), variant);
    features.push_back(*std::move(hook));
  }
  if (grid.has_value()) {
    part = Fuse(*part, *grid);
    if (!part.ok()) return Named(part.status(), variant);
  }
  if (!features.empty()) {
    part = Fuse(*part, MakeCompound(features));
    if (!part.ok()) return Named(part.status(), variant);
  }
  // Foot fillets (protrusion > bottom > wall, via BlendRoles); AddInnerFeatures falls back
  // to the boss feet only, then none, where OCCT cannot blend them all.
  if (plan.foot_fillet > 0) {
    part = AddInnerFeatures(*part, {}, plan.foot_fillet);
    if (!part.ok()) return Named(part.status(), variant);
  }
  part = FilletRim(*part, plan.rim_outer_fillet, plan.rim_inner_fillet);
  if (!part.ok()) return Named(part.status(), variant);
  if (!plan.holes.empty()) {
    std::vector<LabeledShape> tools;
    for (const FloorHole& h : plan.holes) {
      absl::StatusOr<LabeledShape> tool;
      try {
        tool = LabelAll(BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(h.x, h.y, -1), gp_Dir(0, 0, 1)),
                                                 h.radius, plan.thickness + 2)
                            .Shape(),
                        Role(FaceType::kThroughHole, h.Name()));
      } catch (const Standard_Failure& e) {
        return Named(absl::InternalError(absl::StrCat("floor hole: ", e.GetMessageString())),
                     variant);
      }
      if (!tool.ok()) return Named(tool.status(), variant);
      tools.push_back(*std::move(tool));
    }
    part = Cut(*part, MakeCompound(tools));
    if (!part.ok()) return Named(part.status(), variant);
  }
  return FinishPart(kFamily, variant, seed, *part, PartTypes{});
}

}  // namespace shellseg::gen
