// Family grids (families_grids.h): honeycomb and diagonal rib grids on the floor, cored
// pads and bosses, speaker grilles in a flat or domed bottom region, rubber-foot recesses
// and a living-hinge V-groove in the outer bottom, on a block-kit shell (shell_blocks.h).
#include "tests/gen/families_grids.h"

#include <BRepAdaptor_Surface.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakePolygon.hxx>
#include <BRepGProp.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCone.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRepPrimAPI_MakePrism.hxx>
#include <BRepPrimAPI_MakeSphere.hxx>
#include <GProp_GProps.hxx>
#include <Standard_Failure.hxx>
#include <TopExp_Explorer.hxx>
#include <algorithm>
#include <cmath>
#include <gp_Ax1.hxx>
#include <gp_Ax2.hxx>
#include <gp_Trsf.hxx>
#include <optional>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "core/params.h"
#include "tests/gen/families.h"
#include "tests/gen/labeled_shape.h"
#include "tests/gen/rect_layout.h"

namespace shellseg::gen {

using shell_blocks::BlockFace;
using shell_blocks::ShellDims;

std::string CoredPadName(int index) { return absl::StrCat("cored pad ", index); }
std::string CoredBossName(int index) { return absl::StrCat("cored boss ", index); }
std::string FootRecessName(int index) { return absl::StrCat("foot recess ", index); }

double CoredPad::PocketHalfX() const { return (2 * half_x - (nx + 1) * web) / (2 * nx); }
double CoredPad::PocketHalfY() const { return (2 * half_y - (ny + 1) * web) / (2 * ny); }
double CoredPad::PocketPerimeter() const { return 4 * (PocketHalfX() + PocketHalfY()); }
double CoredBoss::PocketPerimeter() const { return M_PI / 2 * (r_in + r_out) + 2 * (r_out - r_in); }

std::vector<std::pair<double, double>> Grille::Holes() const {
  std::vector<std::pair<double, double>> out;
  for (int q = -rings; q <= rings; ++q) {
    for (int s = -rings; s <= rings; ++s) {
      if (std::abs(q + s) > rings) continue;
      out.emplace_back(x + pitch * (q + 0.5 * s), y + pitch * s * std::sqrt(3.0) / 2);
    }
  }
  return out;
}
double Grille::HolePerimeter() const { return hex_holes ? 6 * radius : 2 * M_PI * radius; }
double Grille::SphereRadius() const {
  return (dome_radius * dome_radius + dome_height * dome_height) / (2 * dome_height);
}
double Grille::Extent() const { return rings * pitch + radius; }

double HingeGroove::HalfWidth() const { return depth * std::tan(half_angle_rad); }

bool GridsPlan::LargeBlends() const {
  const double r_max = Params{}.fillet_max_radius_mm;
  return dims.plan.corner_radius - dims.thickness > r_max ||
         dims.bottom_radius - dims.thickness > r_max;
}
int GridsPlan::ExpectedGroups() const {
  return (grid.kind != GridKind::kNone ? 1 : 0) + static_cast<int>(pads.size() + bosses.size());
}

namespace {

constexpr double kSqrt3 = 1.7320508075688772;
constexpr double kSqrt2 = 1.4142135623730951;
// Share of the flat bottom the foot recesses may take (4.4.2: pockets, not a sunken bottom).
constexpr double kRecessAreaShare = 0.03;

// Rectangles on the floor, kept apart by a gap (60 tries a feature).
class Layout : public RectLayout {
 public:
  Layout(double x0, double x1, double y0, double y1)
      : RectLayout(x0, x1, y0, y1, /*attempts=*/60) {}
};

// Inner wall half extents at the floor (z = t).
double InnerHalf(double half, const ShellDims& d) {
  return shell_blocks::HalfExtentAt(half, d.plan, d.thickness, d.thickness);
}

// Whether some lattice point {offset + k * spacing} lies in [lo, hi].
bool LatticeIn(double lo, double hi, double offset, double spacing) {
  return std::ceil((lo - offset) / spacing) <= std::floor((hi - offset) / spacing);
}
bool Overlaps(double lo, double hi, double a, double b) { return lo < b && hi > a; }

// The inner wall's half extent over the grid's height, [at the floor, at the rib top]
// (the walls are drafted).
std::pair<double, double> WallRange(double half, const ShellDims& d, double top_z) {
  return {InnerHalf(half, d), shell_blocks::HalfExtentAt(half, d.plan, d.thickness, top_z)};
}

// A honeycomb lattice whose cells the walls cut neither into slivers nor near a tip, at
// any height of the ribs: every column's cells reach at least `delta` into the cavity past
// the wall or none, no cell tip lies within delta of the wall, and no horizontal rib runs
// within delta of a Y wall.
bool HoneycombClearOfWalls(const RibGrid& g, std::pair<double, double> wx,
                           std::pair<double, double> wy, double delta) {
  const double A = g.pitch, R = A - g.width / kSqrt3;
  for (int i = -40; i <= 40; ++i) {
    const double cx = g.x0 + 1.5 * A * i;
    for (int side : {1, -1}) {
      // Along the wall's outward normal: the cell's far end (its tip) and near end.
      const double tip = side * cx + R, near = side * cx - R;
      if (Overlaps(wx.first - near, wx.second - near, 0, delta)) return false;
      if (Overlaps(tip - wx.second, tip - wx.first, -0.5 * delta, delta)) return false;
    }
  }
  for (int side : {1, -1}) {
    const double lo = side > 0 ? wy.first : -wy.second, hi = side > 0 ? wy.second : -wy.first;
    if (LatticeIn(lo - g.width / 2 - delta, hi + g.width / 2 + delta, g.y0, kSqrt3 * A / 2)) {
      return false;
    }
  }
  return true;
}

// Diagonal ribs cross the walls away from their crossings (a crossing next to a wall
// would leave a sliver of a cell), at any height of the ribs.
bool DiagonalClearOfWalls(const RibGrid& g, std::pair<double, double> wx,
                          std::pair<double, double> wy, double delta) {
  const double spacing = g.pitch / kSqrt2, need = g.width / kSqrt2 + delta;
  const double ox = (g.v0 - g.u0) / kSqrt2, oy = (g.u0 + g.v0) / kSqrt2;
  for (int side : {1, -1}) {
    const double xlo = side > 0 ? wx.first : -wx.second, xhi = side > 0 ? wx.second : -wx.first;
    const double ylo = side > 0 ? wy.first : -wy.second, yhi = side > 0 ? wy.second : -wy.first;
    if (LatticeIn(xlo - need, xhi + need, ox, spacing)) return false;
    if (LatticeIn(ylo - need, yhi + need, oy, spacing)) return false;
  }
  return true;
}

void PlanHoneycomb(Rng& rng, const ShellDims& d, double area, double coarsen, RibGrid& g) {
  const auto wx = WallRange(d.plan.half_x, d, g.top_z), wy = WallRange(d.plan.half_y, d, g.top_z);
  // At most ~60 cells (a cell is 2.6 A^2): the part stays below 1000 faces.
  const double a_min = coarsen * std::max(6.0, std::sqrt(area / (2.6 * 60)));
  const double a = rng.Uniform(a_min, a_min + 3);
  for (int attempt = 0; attempt < 600; ++attempt) {
    g.pitch = a * rng.Uniform(0.9, 1.1);
    g.x0 = rng.Uniform(0, 1.5 * g.pitch);
    g.y0 = rng.Uniform(0, kSqrt3 * g.pitch);
    if (HoneycombClearOfWalls(g, wx, wy, 1.2)) {
      g.clear_of_walls = true;
      return;
    }
  }
}

void PlanDiagonal(Rng& rng, const ShellDims& d, double area, double coarsen, RibGrid& g) {
  const auto wx = WallRange(d.plan.half_x, d, g.top_z), wy = WallRange(d.plan.half_y, d, g.top_z);
  const double p_min = coarsen * std::max({7.0, 3.5 * g.width + 2, std::sqrt(area / 80)});
  const double p = rng.Uniform(p_min, p_min + 3);
  for (int attempt = 0; attempt < 600; ++attempt) {
    g.pitch = p * rng.Uniform(0.9, 1.1);
    g.u0 = rng.Uniform(0, g.pitch);
    g.v0 = rng.Uniform(0, g.pitch);
    if (DiagonalClearOfWalls(g, wx, wy, 1.0)) {
      g.clear_of_walls = true;
      return;
    }
  }
}

// Honeycomb cell centres (every cell the grid's slab can hold).
std::vector<std::pair<double, double>> HoneycombCells(const RibGrid& g, double hx, double hy) {
  std::vector<std::pair<double, double>> out;
  const double A = g.pitch;
  for (int i = -40; i <= 40; ++i) {
    const double cx = g.x0 + 1.5 * A * i;
    if (std::abs(cx) > hx + A) continue;
    const double off = (i % 2 != 0) ? kSqrt3 * A / 2 : 0;
    for (int j = -40; j <= 40; ++j) {
      const double cy = g.y0 + off + kSqrt3 * A * j;
      if (std::abs(cy) > hy + A) continue;
      out.emplace_back(cx, cy);
    }
  }
  return out;
}

}  // namespace

GridsPlan PlanGrids(int variant, uint32_t seed, int coarser) {
  Rng rng("grids", variant, seed);
  GridsPlan plan;
  ShellDims& d = plan.dims;
  const int kind = variant % 4;
  d = shell_blocks::RandomShellDims(rng, 1.6, 3.0);
  const double t = d.thickness;
  d.plan.half_x = rng.Uniform(50, 66);
  d.plan.half_y = rng.Uniform(35, std::min(46.0, d.plan.half_x - 6));
  d.height = std::max(d.height, 26.0);
  d.plan.corner_radius = rng.Uniform(t + 1.5, t + 5);
  if ((kind == 0 && rng.Chance(0.5)) || (kind == 3 && rng.Chance(0.3))) {
    // Blends whose inner offsets exceed r_max (6.5 mm): no fillets to the recognizer.
    d.plan.corner_radius = rng.Uniform(t + 7.0, t + 10.0);
    if (kind == 0) {
      d.height = std::max(d.height, 36.0);
      d.bottom_radius = rng.Uniform(t + 7.0, t + 8.5);
    }
  }
  const double h = d.height;
  const double edge = std::max(d.plan.corner_radius, d.bottom_radius) + 2.5;
  plan.flat_half_x = d.plan.half_x - edge;
  plan.flat_half_y = d.plan.half_y - edge;
  const double fx = plan.flat_half_x, fy = plan.flat_half_y;
  const double floor_area = 4 * InnerHalf(d.plan.half_x, d) * InnerHalf(d.plan.half_y, d);
  plan.rim_inner_fillet = rng.Chance(0.5) ? rng.Uniform(0.2, 0.4) * t : 0;
  plan.feature_foot_fillet = rng.Chance(0.5) ? rng.Uniform(0.3, 0.8) : 0;
  if (kind >= 2 && rng.Chance(0.5)) plan.opening = rng.UniformInt(1, 5);

  // The rib grid.
  RibGrid& g = plan.grid;
  if (kind == 0) g.kind = GridKind::kHoneycomb;
  if (kind == 1) g.kind = GridKind::kDiagonal;
  if (kind == 3) g.kind = rng.Chance(0.5) ? GridKind::kHoneycomb : GridKind::kDiagonal;
  if (g.kind != GridKind::kNone) {
    g.width = std::max(1.0, rng.Uniform(0.5, 0.8) * t);
    g.top_z = t + rng.Uniform(0.3, 0.5) * (h - t);
    g.foot_fillet = rng.Chance(0.4) ? rng.Uniform(0.25, 0.5) : 0;
    const double area = kind == 3 ? floor_area / 2 : floor_area;
    if (g.kind == GridKind::kHoneycomb) {
      PlanHoneycomb(rng, d, area, std::pow(1.25, coarser), g);
    } else {
      PlanDiagonal(rng, d, area, std::pow(1.25, coarser), g);
    }
  }
  // Variant 3: the grid on x < boundary_x, a column of cells (honeycomb) or the middle
  // between crossings (diagonal) under the boundary rib, so no cell is cut to a sliver.
  if (kind == 3) {
    g.has_boundary = true;
    const double want = rng.Uniform(-0.25, -0.05) * fx;
    if (g.kind == GridKind::kHoneycomb) {
      const double step = 1.5 * g.pitch;
      g.boundary_x = g.x0 + step * std::round((want - g.x0) / step);
    } else {
      const double step = g.pitch / kSqrt2;
      const double off = (g.v0 - g.u0) / kSqrt2 + step / 2;
      g.boundary_x = off + step * std::round((want - off) / step);
    }
  }
  if (g.kind == GridKind::kHoneycomb) {
    // Lower ribs round 2-4 cells well inside the grid.
    const double W = InnerHalf(d.plan.half_x, d), H = InnerHalf(d.plan.half_y, d);
    const double xmax = g.has_boundary ? g.boundary_x - 1.5 * g.pitch : W - 1.5 * g.pitch;
    std::vector<std::pair<double, double>> inside;
    for (const auto& c : HoneycombCells(g, W, H)) {
      if (c.first > -W + 1.5 * g.pitch && c.first < xmax &&
          std::abs(c.second) < H - 1.5 * g.pitch) {
        inside.push_back(c);
      }
    }
    const int n = std::min<int>(rng.UniformInt(2, 4), static_cast<int>(inside.size()));
    for (int k = 0; k < n; ++k) {
      const int pick = rng.UniformInt(0, static_cast<int>(inside.size()) - 1);
      g.low_cells.push_back(inside[pick]);
      inside.erase(inside.begin() + pick);
    }
    g.low_top_z = t + rng.Uniform(0.45, 0.7) * (g.top_z - t);
  }

  // The floor's free region: the whole flat floor, or (variant 3) beyond the boundary rib.
  const double free_x0 = kind == 3 ? g.boundary_x + g.width / 2 + 2.5 : -fx;
  Layout layout(free_x0, fx, -fy, fy);
  constexpr double kGap = 3;

  // Foot recesses at the corners of the outer bottom (0, 2; 3 by chance).
  if (kind == 0 || kind == 2 || (kind == 3 && rng.Chance(0.5))) {
    const double r =
        std::min(rng.Uniform(2.5, 4.0), std::sqrt(kRecessAreaShare * 4 * fx * fy / (4 * M_PI)));
    const double depth = rng.Uniform(0.35, 0.55) * t;
    const bool plugs = kind == 2 && rng.Chance(0.5);
    const double plug = rng.Uniform(0.8, 1.2);
    for (int sx : {-1, 1}) {
      for (int sy : {-1, 1}) {
        FootRecess f;
        f.x = sx * (fx - r - 1);
        f.y = sy * (fy - r - 1);
        f.radius = r;
        f.depth = depth;
        f.plug_radius = plugs ? plug : 0;
        plan.recesses.push_back(f);
        layout.Add({f.x - r, f.x + r, f.y - r, f.y + r});
      }
    }
  }
  // Living hinge across the bottom (2; 3 by chance), on the free side.
  if (kind == 2 || (kind == 3 && rng.Chance(0.5))) {
    HingeGroove& v = plan.hinge;
    v.along_y = kind == 3 || rng.Chance(0.5);
    v.depth = rng.Uniform(0.45, 0.6) * t;
    v.half_angle_rad = rng.Uniform(30, 45) * M_PI / 180;
    v.apex_radius = rng.Chance(0.4) ? rng.Uniform(0.15, 0.3) * v.depth : 0;
    const double hw = v.HalfWidth();
    if (v.along_y) {
      const double lo = kind == 3 ? free_x0 + 4 : -0.4 * fx, hi = 0.4 * fx;
      if (hi > lo) {
        v.position = rng.Uniform(lo, hi);
        const Rect band{v.position - hw, v.position + hw, -1e3, 1e3};
        plan.has_hinge = true;
        layout.Add(band);
      }
    } else {
      v.position = rng.Uniform(-0.3, 0.3) * fy;
      plan.has_hinge = true;
      layout.Add({-1e3, 1e3, v.position - hw, v.position + hw});
    }
  }
  // The speaker grille (1, 2, 3): before the cored features on 1, 2, after the boss on 3
  // (its rings shrink to the room left).
  auto plan_grille = [&]() {
    if (kind >= 1) {
      Grille& s = plan.grille;
      s.hex_holes = kind != 1 && rng.Chance(0.5);
      s.domed = kind == 2 || (kind == 3 && rng.Chance(0.5));
      s.radius = s.hex_holes ? rng.Uniform(1.0, 1.6) : rng.Uniform(0.9, 1.5);
      s.pitch = 2 * s.radius + rng.Uniform(1.0, 1.8);
      s.rings = s.hex_holes ? rng.UniformInt(2, 3) : rng.UniformInt(2, 4);
      double half = s.Extent() + 2;
      if (s.domed) {
        s.dome_height = rng.Uniform(1.2, 2.5);
        s.dome_radius = s.Extent() + rng.Uniform(2.5, 5);
        // The inner dome's circle (on the inner bottom) must hold the holes with 1 mm to spare.
        for (int k = 0; k < 20; ++k) {
          const double rs = s.SphereRadius() - t, zc = s.SphereRadius() - s.dome_height;
          const double r_in = std::sqrt(std::max(0.0, rs * rs - (zc - t) * (zc - t)));
          if (r_in > s.Extent() + 1) break;
          s.dome_radius += 1;
        }
        half = s.dome_radius + 2;
      }
      if (kind == 1) {
        g.ring_radius = s.Extent() + 1.5 + g.width / 2;
        half = g.ring_radius + g.width / 2 + 2;
      }
      while (s.rings > 1) {
        if (const auto at = layout.Place(rng, half, half, kGap)) {
          s.x = at->first;
          s.y = at->second;
          plan.has_grille = true;
          break;
        }
        // No room: one ring less.
        const double shrink = s.pitch;
        --s.rings;
        half -= shrink;
        if (s.domed) s.dome_radius -= shrink;
        if (kind == 1) g.ring_radius -= shrink;
      }
      if (kind == 1) {
        g.ring_x = s.x;
        g.ring_y = s.y;
        if (!plan.has_grille) g.ring_radius = 0;
      }
    }
  };
  auto plan_cored = [&]() {
    // Cored pads (2) and cored bosses (2, 3).
    const double feature_top_max = t + std::min(12.0, 0.55 * (h - t));
    if (kind == 2) {
      const int n = rng.UniformInt(1, 2);
      for (int k = 0; k < n; ++k) {
        CoredPad p;
        p.half_x = rng.Uniform(8, 13);
        p.half_y = rng.Uniform(6, 10);
        p.corner_radius = rng.Uniform(0.5, 2.5);
        p.top_z = rng.Uniform(t + 4, feature_top_max);
        p.draft_rad = rng.Uniform(0.5, 2.0) * M_PI / 180;
        p.nx = rng.UniformInt(2, 3);
        p.ny = rng.UniformInt(1, 2);
        p.web = std::max(1.0, rng.Uniform(0.8, 1.0) * t);
        p.floor_web = rng.Uniform(0.8, 1.2) * t;
        p.pocket_corner_radius = rng.Uniform(0.3, std::min(1.2, 0.5 * p.PocketHalfY()));
        p.pocket_floor_radius = rng.Chance(0.4) ? rng.Uniform(0.3, 0.6) : 0;
        if (p.PocketHalfX() < 1.5 || p.PocketHalfY() < 1.5) continue;
        const double foot = (p.top_z - t) * std::tan(p.draft_rad) + plan.feature_foot_fillet;
        if (const auto at = layout.Place(rng, p.half_x + foot, p.half_y + foot, kGap)) {
          p.x = at->first;
          p.y = at->second;
          plan.pads.push_back(p);
        }
      }
    }
    if (kind >= 2) {
      const int n = kind == 2 ? rng.UniformInt(1, 2) : 1;
      for (int k = 0; k < n; ++k) {
        CoredBoss b;
        b.radius = rng.Uniform(6, 9);
        b.draft_rad = rng.Uniform(0.5, 1.5) * M_PI / 180;
        b.top_z = rng.Uniform(t + 5, feature_top_max);
        b.bore_radius = rng.Uniform(1.2, 1.8);
        b.bore_depth = rng.Uniform(0.5, 0.8) * (b.top_z - t);
        b.web = std::min(std::max(1.0, rng.Uniform(0.8, 1.0) * t),
                         (b.radius - b.bore_radius - 1.8) / 2);
        b.r_in = b.bore_radius + b.web;
        b.r_out = b.radius - b.web;
        b.floor_web = rng.Uniform(0.8, 1.2) * t;
        b.phase = rng.Uniform(0, M_PI / 2);
        const double foot =
            b.radius + (b.top_z - t) * std::tan(b.draft_rad) + plan.feature_foot_fillet;
        if (const auto at = layout.Place(rng, foot, foot, kGap)) {
          b.x = at->first;
          b.y = at->second;
          plan.bosses.push_back(b);
        }
      }
    }
  };
  if (kind == 3) {
    plan_cored();
    plan_grille();
  } else {
    plan_grille();
    plan_cored();
  }
  return plan;
}

namespace {

FaceRole GridRole(const RibGrid& g) {
  return Role(FaceType::kInnerProtrusion,
              absl::StrCat(g.kind == GridKind::kHoneycomb ? kHoneycombName : kDiagonalName,
                           ": rib on the floor, into the walls (inner protrusion, 4.3.4 (2)(a))"));
}

// Block (shell_blocks.h) rounds the edges between faces of different origins: every face
// of a block tool gets its own origin (the role's plus the face), the type stays.
FaceRole SidedRole(const FaceRole& role, BlockFace f) {
  FaceRole r = role;
  r.origin = shell_blocks::SideOrigin(role.origin, f);
  return r;
}

TopoDS_Shape HexPrism(double cx, double cy, double r, double z0, double z1) {
  BRepBuilderAPI_MakePolygon poly;
  for (int k = 0; k < 6; ++k) {
    const double a = k * M_PI / 3;
    poly.Add(gp_Pnt(cx + r * std::cos(a), cy + r * std::sin(a), z0));
  }
  poly.Close();
  BRepBuilderAPI_MakeFace face(poly.Wire(), /*OnlyPlane=*/true);
  return BRepPrimAPI_MakePrism(face.Face(), gp_Vec(0, 0, z1 - z0)).Shape();
}

TopoDS_Shape Cylinder(double x, double y, double r, double z0, double z1) {
  return BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(x, y, z0), gp_Dir(0, 0, 1)), r, z1 - z0).Shape();
}

TopoDS_Shape Box(double x0, double y0, double z0, double x1, double y1, double z1) {
  return BRepPrimAPI_MakeBox(gp_Pnt(x0, y0, z0), gp_Pnt(x1, y1, z1)).Shape();
}

// The rib grid (before clipping to the mid-surface solid): every face `role`.
absl::StatusOr<LabeledShape> GridSolid(const GridsPlan& plan, const FaceRole& role) {
  const RibGrid& g = plan.grid;
  const ShellDims& d = plan.dims;
  const double t = d.thickness, z0 = t / 2;
  const double hx = d.plan.half_x + g.top_z * std::tan(d.plan.draft_rad) + 1;
  const double hy = d.plan.half_y + g.top_z * std::tan(d.plan.draft_rad) + 1;
  const double x_end = g.has_boundary ? g.boundary_x : hx;
  absl::StatusOr<LabeledShape> grid;
  try {
    if (g.kind == GridKind::kHoneycomb) {
      grid = LabelAll(Box(-hx, -hy, z0, x_end, hy, g.top_z), role);
      if (!grid.ok()) return grid;
      // Lower the ribs round the low cells (a hexagon a little wider than the cell and
      // its ribs, cut down from the top).
      const double r_low = g.pitch + g.width / kSqrt3 + 0.4;
      for (const auto& c : g.low_cells) {
        absl::StatusOr<LabeledShape> cut =
            LabelAll(HexPrism(c.first, c.second, r_low, g.low_top_z, g.top_z + 1), role);
        if (!cut.ok()) return cut;
        grid = Cut(*grid, *cut);
        if (!grid.ok()) return grid;
      }
      std::vector<LabeledShape> cells;
      const double r_cell = g.pitch - g.width / kSqrt3;
      for (const auto& c : HoneycombCells(g, hx, hy)) {
        if (c.first - g.pitch > x_end) continue;
        absl::StatusOr<LabeledShape> cell =
            LabelAll(HexPrism(c.first, c.second, r_cell, z0 - 1, g.top_z + 1), role);
        if (!cell.ok()) return cell;
        cells.push_back(*std::move(cell));
      }
      grid = Cut(*grid, MakeCompound(cells));
      if (!grid.ok()) return grid;
    } else {
      const double len = hx + hy + 10;
      std::vector<LabeledShape> families[2];
      for (int f = 0; f < 2; ++f) {
        const double off = f == 0 ? g.u0 : g.v0;
        gp_Trsf turn;
        turn.SetRotation(gp_Ax1(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1)), f == 0 ? M_PI / 4 : -M_PI / 4);
        const double th = f == 0 ? M_PI / 4 : -M_PI / 4;
        const double dx = std::cos(th), dy = std::sin(th), nx = -dy, ny = dx;
        for (int k = -60; k <= 60; ++k) {
          const double u = off + k * g.pitch;
          if (std::abs(u) > len) continue;
          // Only the chord of the rib's line over the slab's rectangle (crossings outside
          // the part would only cost boolean time): s with |u n + s d| inside it.
          double s0 = -1e9, s1 = 1e9;
          for (const auto& [p, q, half] :
               {std::make_tuple(u * nx, dx, hx), std::make_tuple(u * ny, dy, hy)}) {
            const double a = (-half - p) / q, b = (half - p) / q;
            s0 = std::max(s0, std::min(a, b));
            s1 = std::min(s1, std::max(a, b));
          }
          if (s1 - s0 < 2 * g.width) continue;
          absl::StatusOr<LabeledShape> rib =
              LabelAll(Box(s0 - 2 * g.width, u - g.width / 2, z0, s1 + 2 * g.width, u + g.width / 2,
                           g.top_z),
                       role);
          if (!rib.ok()) return rib;
          rib = Transform(*rib, turn);
          if (!rib.ok()) return rib;
          families[f].push_back(*std::move(rib));
        }
      }
      grid = Fuse(MakeCompound(families[0]), MakeCompound(families[1]));
      if (!grid.ok()) return grid;
      if (g.has_boundary) {
        absl::StatusOr<LabeledShape> keep =
            LabelAll(Box(-hx, -hy, z0 - 1, x_end, hy, g.top_z + 1), role);
        if (!keep.ok()) return keep;
        grid = Common(*grid, *keep);
        if (!grid.ok()) return grid;
      }
    }
    if (g.has_boundary) {
      absl::StatusOr<LabeledShape> rib = LabelAll(
          Box(g.boundary_x - g.width / 2, -hy, z0, g.boundary_x + g.width / 2, hy, g.top_z),
          Role(FaceType::kInnerProtrusion,
               absl::StrCat(kBoundaryRibName,
                            ": rib across the floor the grid ends on (inner "
                            "protrusion, 4.3.4 (2)(a))")));
      if (!rib.ok()) return rib;
      grid = Fuse(*grid, *rib);
      if (!grid.ok()) return grid;
    }
    if (g.ring_radius > 0) {
      absl::StatusOr<LabeledShape> hole =
          LabelAll(Cylinder(g.ring_x, g.ring_y, g.ring_radius, z0 - 1, g.top_z + 1), role);
      if (!hole.ok()) return hole;
      grid = Cut(*grid, *hole);
      if (!grid.ok()) return grid;
      absl::StatusOr<LabeledShape> ring =
          LabelAll(Cylinder(g.ring_x, g.ring_y, g.ring_radius + g.width / 2, z0, g.top_z),
                   Role(FaceType::kInnerProtrusion,
                        absl::StrCat(kRingRibName,
                                     ": ring rib round the grille, the grid ends on it "
                                     "(inner protrusion, 4.3.4 (2)(a))")));
      if (!ring.ok()) return ring;
      absl::StatusOr<LabeledShape> bore =
          LabelAll(Cylinder(g.ring_x, g.ring_y, g.ring_radius - g.width / 2, z0 - 1, g.top_z + 1),
                   ring->roles.begin()->second);
      if (!bore.ok()) return bore;
      ring = Cut(*ring, *bore);
      if (!ring.ok()) return ring;
      grid = Fuse(*grid, *ring);
      if (!grid.ok()) return grid;
    }
  } catch (const Standard_Failure& e) {
    return absl::InternalError(absl::StrCat("rib grid: ", OcctMessage(e)));
  }
  // One face per rib side and one top, as a CAD system leaves a grid.
  return Unify(*grid);
}

absl::StatusOr<LabeledShape> CoredPadSolid(const CoredPad& p, const std::string& name,
                                           const ShellDims& d) {
  const double t = d.thickness;
  const FaceRole pad =
      Role(FaceType::kInnerProtrusion, name + ": solid pad on the floor (inner protrusion, 4.3.4)");
  shell_blocks::Plan outline;
  outline.half_x = p.half_x + p.top_z * std::tan(p.draft_rad);  // p.half_x at the top
  outline.half_y = p.half_y + p.top_z * std::tan(p.draft_rad);
  outline.draft_rad = -p.draft_rad;  // narrower going up, releases along +Z
  outline.corner_radius = p.corner_radius;
  absl::StatusOr<LabeledShape> body = shell_blocks::Block(
      outline, 0, t / 2, p.top_z, 0, [&](BlockFace f) { return SidedRole(pad, f); });
  if (!body.ok()) return body;
  gp_Trsf move;
  move.SetTranslation(gp_Vec(p.x, p.y, 0));
  body = Transform(*body, move);
  if (!body.ok()) return body;
  // Coring pockets: drafted (wider at the top), their floors floor_web above the floor.
  const double dp = 1.0 * M_PI / 180;
  const double phx = p.PocketHalfX(), phy = p.PocketHalfY();
  std::vector<LabeledShape> pockets;
  for (int i = 0; i < p.nx; ++i) {
    for (int j = 0; j < p.ny; ++j) {
      const int k = i * p.ny + j;
      const FaceRole role = Role(
          FaceType::kInnerProtrusion,
          absl::StrCat(name, " pocket ", k,
                       ": coring pocket, a blind hole below l_max in the pad (inner "
                       "protrusion, 4.3.4 (1); no wall, it touches no transition, 4.3.1 (1))"));
      shell_blocks::Plan pp;
      pp.half_x = phx - p.top_z * std::tan(dp);
      pp.half_y = phy - p.top_z * std::tan(dp);
      pp.draft_rad = dp;
      pp.corner_radius = p.pocket_corner_radius;
      absl::StatusOr<LabeledShape> pocket =
          shell_blocks::Block(pp, 0, t + p.floor_web, p.top_z + 1, p.pocket_floor_radius,
                              [&](BlockFace f) { return SidedRole(role, f); });
      if (!pocket.ok()) return pocket;
      gp_Trsf at;
      at.SetTranslation(gp_Vec(p.x - p.half_x + p.web + phx + i * (2 * phx + p.web),
                               p.y - p.half_y + p.web + phy + j * (2 * phy + p.web), 0));
      pocket = Transform(*pocket, at);
      if (!pocket.ok()) return pocket;
      pockets.push_back(*std::move(pocket));
    }
  }
  return Cut(*body, MakeCompound(pockets));
}

absl::StatusOr<LabeledShape> CoredBossSolid(const CoredBoss& b, const std::string& name,
                                            const ShellDims& d) {
  const double t = d.thickness, z0 = t / 2;
  const double tn = std::tan(b.draft_rad);
  absl::StatusOr<LabeledShape> boss;
  std::vector<LabeledShape> cuts;
  try {
    boss = LabelAll(BRepPrimAPI_MakeCone(gp_Ax2(gp_Pnt(b.x, b.y, z0), gp_Dir(0, 0, 1)),
                                         b.radius + (b.top_z - z0) * tn, b.radius, b.top_z - z0)
                        .Shape(),
                    Role(FaceType::kInnerProtrusion,
                         name + ": thick boss on the floor (inner protrusion, 4.3.4)"));
    if (!boss.ok()) return boss;
    absl::StatusOr<LabeledShape> bore =
        LabelAll(Cylinder(b.x, b.y, b.bore_radius, b.top_z - b.bore_depth, b.top_z + 1),
                 Role(FaceType::kInnerProtrusion,
                      name + " bore: blind screw bore in the boss (inner protrusion, 4.3.4 (1))"));
    if (!bore.ok()) return bore;
    cuts.push_back(*std::move(bore));
    const double zf = t + b.floor_web;
    for (int k = 0; k < 4; ++k) {
      // Annulus r_in..r_out in the quadrant beyond the coring ribs, turned into place.
      absl::StatusOr<LabeledShape> ring = LabelAll(
          Cylinder(0, 0, b.r_out, zf, b.top_z + 1),
          Role(FaceType::kInnerProtrusion,
               absl::StrCat(
                   name, " pocket ", k,
                   ": coring pocket round the bore, a blind hole below l_max (inner "
                   "protrusion, 4.3.4 (1); no wall, it touches no transition, 4.3.1 (1))")));
      if (!ring.ok()) return ring;
      const FaceRole role = ring->roles.begin()->second;
      absl::StatusOr<LabeledShape> inner =
          LabelAll(Cylinder(0, 0, b.r_in, zf - 1, b.top_z + 2), role);
      if (!inner.ok()) return inner;
      ring = Cut(*ring, *inner);
      if (!ring.ok()) return ring;
      absl::StatusOr<LabeledShape> quadrant =
          LabelAll(Box(b.web / 2, b.web / 2, zf - 1, b.r_out + 1, b.r_out + 1, b.top_z + 2), role);
      if (!quadrant.ok()) return quadrant;
      ring = Common(*ring, *quadrant);
      if (!ring.ok()) return ring;
      gp_Trsf turn, move;
      turn.SetRotation(gp_Ax1(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1)), b.phase + k * M_PI / 2);
      move.SetTranslation(gp_Vec(b.x, b.y, 0));
      ring = Transform(*ring, move * turn);
      if (!ring.ok()) return ring;
      cuts.push_back(*std::move(ring));
    }
  } catch (const Standard_Failure& e) {
    return absl::InternalError(absl::StrCat(name, ": ", OcctMessage(e)));
  }
  return Cut(*boss, MakeCompound(cuts));
}

// A spherical cap of `radius` round (x, y, zc), the part of the ball between z0 and z1.
absl::StatusOr<LabeledShape> Cap(double x, double y, double zc, double radius, double z0, double z1,
                                 const FaceRole& role) {
  try {
    absl::StatusOr<LabeledShape> ball =
        LabelAll(BRepPrimAPI_MakeSphere(gp_Pnt(x, y, zc), radius).Shape(), role);
    if (!ball.ok()) return ball;
    absl::StatusOr<LabeledShape> slab =
        LabelAll(Box(x - radius - 1, y - radius - 1, z0, x + radius + 1, y + radius + 1, z1), role);
    if (!slab.ok()) return slab;
    return Common(*ball, *slab);
  } catch (const Standard_Failure& e) {
    return absl::InternalError(absl::StrCat(role.origin, ": ", OcctMessage(e)));
  }
}

absl::StatusOr<LabeledShape> RecessTool(const FootRecess& f, const std::string& name) {
  // With a plug hole at its centre the recess is the counterbore of a coaxial through
  // hole (paper 3: coaxial holes are one hole), as a screw hole's head in families_vents.h.
  const bool counterbore = f.plug_radius > 0;
  const std::string why =
      counterbore ? " (counterbore of the plug hole: coaxial through hole, paper 3 holes)"
                  : " (shallow recess in the outer bottom: sides by 4.4.3.4 Step 6 (1), floor "
                    "facing down; no concave bottom, 4.4.2)";
  const FaceType type = counterbore ? FaceType::kThroughHole : FaceType::kOuterBottom;
  const FaceRole floor = Role(type, name + " floor" + why);
  const FaceRole side = Role(type, name + " side" + why);
  try {
    return LabelShape(Cylinder(f.x, f.y, f.radius, -1, f.depth),
                      [&](const TopoDS_Face& face) -> std::optional<FaceRole> {
                        BRepAdaptor_Surface s(face, false);
                        if (s.GetType() != GeomAbs_Plane) return side;
                        gp_Dir n = s.Plane().Axis().Direction();
                        if (face.Orientation() == TopAbs_REVERSED) n.Reverse();
                        return n.Z() > 0.5 ? floor : side;  // the top of the tool
                      });
  } catch (const Standard_Failure& e) {
    return absl::InternalError(absl::StrCat(name, ": ", OcctMessage(e)));
  }
}

absl::StatusOr<LabeledShape> GrooveTool(const HingeGroove& v, const ShellDims& d) {
  const FaceRole role =
      Role(FaceType::kOuterBottom,
           absl::StrCat(kHingeName,
                        " flank: faces down and sideways across the bottom (outer bottom: 4.4.1 "
                        "Region II C_4 = 0; 4.4.3.4 one bottom group; 4.4.5.2 (1) meets the inner "
                        "bottom)"));
  const double hw = (v.depth + 1) * std::tan(v.half_angle_rad);
  const double len = 2 * (std::max(d.plan.half_x, d.plan.half_y) + 20);
  try {
    // The V in the plane across the groove (s across, z up), swept along the groove.
    auto at = [&](double s, double z) {
      return v.along_y ? gp_Pnt(v.position + s, -len / 2, z) : gp_Pnt(-len / 2, v.position + s, z);
    };
    BRepBuilderAPI_MakePolygon poly(at(-hw, -1), at(hw, -1), at(0, v.depth), /*Close=*/true);
    BRepBuilderAPI_MakeFace face(poly.Wire(), /*OnlyPlane=*/true);
    if (!face.IsDone()) return absl::InternalError("hinge groove: face failed");
    const gp_Vec sweep = v.along_y ? gp_Vec(0, len, 0) : gp_Vec(len, 0, 0);
    return LabelAll(BRepPrimAPI_MakePrism(face.Face(), sweep).Shape(), role);
  } catch (const Standard_Failure& e) {
    return absl::InternalError(absl::StrCat("hinge groove: ", OcctMessage(e)));
  }
}

// A fillet the plan asks for by chance: if OCCT cannot build it, the part goes on
// without it (same input, same outcome: deterministic).
LabeledShape OptionalFillet(const LabeledShape& s, const shell_blocks::EdgePredicate& between,
                            double radius) {
  absl::StatusOr<LabeledShape> out = shell_blocks::FilletSelected(s, between, radius);
  return out.ok() ? *std::move(out) : s;
}

gp_Trsf OpeningTurn(int opening) {
  gp_Trsf r;
  const gp_Ax1 x_axis(gp_Pnt(0, 0, 0), gp_Dir(1, 0, 0)), y_axis(gp_Pnt(0, 0, 0), gp_Dir(0, 1, 0));
  switch (opening) {
    case 1:
      r.SetRotation(y_axis, M_PI / 2);
      break;  // +Z -> +X
    case 2:
      r.SetRotation(y_axis, -M_PI / 2);
      break;  // +Z -> -X
    case 3:
      r.SetRotation(x_axis, -M_PI / 2);
      break;  // +Z -> +Y
    case 4:
      r.SetRotation(x_axis, M_PI / 2);
      break;  // +Z -> -Y
    case 5:
      r.SetRotation(x_axis, M_PI);
      break;  // +Z -> -Z
    default:
      break;
  }
  return r;
}

absl::StatusOr<LabeledShape> BuildShape(const GridsPlan& plan) {
  const ShellDims& d = plan.dims;
  const double t = d.thickness, h = d.height;
  absl::StatusOr<LabeledShape> part =
      shell_blocks::OuterBody(d, h, Role(FaceType::kTransition, "rim (simple transition, 4.2.4)"));
  if (!part.ok()) return part;
  absl::StatusOr<LabeledShape> cavity =
      shell_blocks::Cavity(d, t, std::max(0.0, d.bottom_radius - t));
  if (!cavity.ok()) return cavity;
  const Grille& s = plan.grille;
  if (plan.has_grille && s.domed) {
    // The dome: a spherical shell of thickness t bulging out of the bottom.
    const double rs = s.SphereRadius(), zc = rs - s.dome_height;
    absl::StatusOr<LabeledShape> outer =
        Cap(s.x, s.y, zc, rs, -s.dome_height - 1, 0.3 * t,
            Role(FaceType::kOuterBottom,
                 absl::StrCat(kDomeOuterName,
                              ": faces down with the bottom (outer bottom, 4.4.1 "
                              "Region II; 4.4.5.2 (1) meets the inner dome)")));
    if (!outer.ok()) return outer;
    part = Fuse(*part, *outer);
    if (!part.ok()) return part;
    absl::StatusOr<LabeledShape> inner =
        Cap(s.x, s.y, zc, rs - t, t - s.dome_height - 1, t + 1,
            Role(FaceType::kInnerBottom, absl::StrCat(kDomeInnerName,
                                                      ": joins the inner bottom convexly (inner "
                                                      "bottom, 4.3.2 (2)(b))")));
    if (!inner.ok()) return inner;
    cavity = Fuse(*cavity, *inner);
    if (!cavity.ok()) return cavity;
  }
  part = Cut(*part, *cavity);
  if (!part.ok()) return part;

  // Inner features: the grid (clipped to the mid-surface solid: rib ends buried in the
  // walls), cored pads and bosses.
  std::vector<LabeledShape> adds;
  if (plan.grid.kind != GridKind::kNone) {
    const FaceRole role = GridRole(plan.grid);
    absl::StatusOr<LabeledShape> grid = GridSolid(plan, role);
    if (!grid.ok()) return grid;
    absl::StatusOr<LabeledShape> mid =
        shell_blocks::Block(d.plan, t / 2, t / 2, h + 5, std::max(0.0, d.bottom_radius - t / 2),
                            [&](BlockFace f) { return SidedRole(role, f); });
    if (!mid.ok()) return mid;
    grid = Common(*grid, *mid);
    if (!grid.ok()) return grid;
    adds.push_back(*std::move(grid));
  }
  for (size_t i = 0; i < plan.pads.size(); ++i) {
    absl::StatusOr<LabeledShape> pad =
        CoredPadSolid(plan.pads[i], CoredPadName(static_cast<int>(i)), d);
    if (!pad.ok()) return pad;
    adds.push_back(*std::move(pad));
  }
  for (size_t i = 0; i < plan.bosses.size(); ++i) {
    absl::StatusOr<LabeledShape> boss =
        CoredBossSolid(plan.bosses[i], CoredBossName(static_cast<int>(i)), d);
    if (!boss.ok()) return boss;
    adds.push_back(*std::move(boss));
  }
  if (!adds.empty()) {
    part = Fuse(*part, MakeCompound(adds));
    if (!part.ok()) return part;
    // A boolean near-tangency (a cell wall grazing the mid-surface solid's rounded corner)
    // can leave a crumb of the grid outside the part as a solid of its own: keep the part.
    TopoDS_Shape largest;
    double largest_volume = 0, rest = 0;
    int solids = 0;
    for (TopExp_Explorer ex(part->shape, TopAbs_SOLID); ex.More(); ex.Next(), ++solids) {
      GProp_GProps props;
      BRepGProp::VolumeProperties(ex.Current(), props);
      if (props.Mass() > largest_volume) {
        rest += largest_volume;
        largest_volume = props.Mass();
        largest = ex.Current();
      } else {
        rest += props.Mass();
      }
    }
    if (solids > 1 && rest < 1e-3 * largest_volume) part->shape = largest;
  }
  // Foot fillets on the floor (4.3 intro: protrusion > bottom).
  auto on_floor = [](const FaceRole& b) { return shell_blocks::OriginIs(b, "inner bottom"); };
  *part = OptionalFillet(
      *part,
      [&](const FaceRole& a, const FaceRole& b) {
        return !a.fillet &&
               (absl::StartsWith(a.origin, kHoneycombName) ||
                absl::StartsWith(a.origin, kDiagonalName) ||
                absl::StartsWith(a.origin, kBoundaryRibName) ||
                absl::StartsWith(a.origin, kRingRibName)) &&
               on_floor(b);
      },
      plan.grid.foot_fillet);
  *part = OptionalFillet(
      *part,
      [&](const FaceRole& a, const FaceRole& b) {
        return !a.fillet &&
               (absl::StartsWith(a.origin, "cored pad ") ||
                absl::StartsWith(a.origin, "cored boss ")) &&
               a.origin.find(" pocket ") == std::string::npos &&
               a.origin.find(" bore") == std::string::npos && on_floor(b);
      },
      plan.feature_foot_fillet);

  // Through holes: the grille and the plug holes of the foot recesses.
  std::vector<LabeledShape> holes;
  try {
    if (plan.has_grille) {
      const double z0 = (s.domed ? -s.dome_height : 0) - 1;
      int k = 0;
      for (const auto& c : s.Holes()) {
        const FaceRole role = Role(
            FaceType::kThroughHole,
            absl::StrCat(kGrilleHoleName, " ", k++, ": ", s.hex_holes ? "hexagonal" : "round",
                         " speaker hole, perimeter ", absl::StrFormat("%.1f", s.HolePerimeter()),
                         " mm < l_max (through hole, paper 3 holes)"));
        absl::StatusOr<LabeledShape> hole =
            LabelAll(s.hex_holes ? HexPrism(c.first, c.second, s.radius, z0, t + 1)
                                 : Cylinder(c.first, c.second, s.radius, z0, t + 1),
                     role);
        if (!hole.ok()) return hole;
        holes.push_back(*std::move(hole));
      }
    }
    for (size_t i = 0; i < plan.recesses.size(); ++i) {
      const FootRecess& f = plan.recesses[i];
      if (f.plug_radius <= 0) continue;
      absl::StatusOr<LabeledShape> hole = LabelAll(
          Cylinder(f.x, f.y, f.plug_radius, -1, t + 1),
          Role(FaceType::kThroughHole,
               FootRecessName(static_cast<int>(i)) +
                   " plug hole: through hole for the rubber foot's plug (through hole, paper 3 "
                   "holes)"));
      if (!hole.ok()) return hole;
      holes.push_back(*std::move(hole));
    }
  } catch (const Standard_Failure& e) {
    return absl::InternalError(absl::StrCat("holes: ", OcctMessage(e)));
  }
  if (!holes.empty()) {
    part = Cut(*part, MakeCompound(holes));
    if (!part.ok()) return part;
  }
  // Recesses and the hinge groove in the outer bottom.
  std::vector<LabeledShape> recesses;
  for (size_t i = 0; i < plan.recesses.size(); ++i) {
    absl::StatusOr<LabeledShape> r =
        RecessTool(plan.recesses[i], FootRecessName(static_cast<int>(i)));
    if (!r.ok()) return r;
    recesses.push_back(*std::move(r));
  }
  if (!recesses.empty()) {
    part = Cut(*part, MakeCompound(recesses));
    if (!part.ok()) return part;
  }
  if (plan.has_hinge) {
    absl::StatusOr<LabeledShape> groove = GrooveTool(plan.hinge, d);
    if (!groove.ok()) return groove;
    part = Cut(*part, *groove);
    if (!part.ok()) return part;
    *part = OptionalFillet(
        *part,
        [](const FaceRole& a, const FaceRole& b) {
          return !a.fillet && !b.fillet && absl::StartsWith(a.origin, kHingeName) &&
                 absl::StartsWith(b.origin, kHingeName);
        },
        plan.hinge.apex_radius);
  }
  // Rim fillet on the cavity side (TRANSITION, 4.2.4).
  part = shell_blocks::FilletRimInside(*part, plan.rim_inner_fillet);
  if (!part.ok()) return part;
  if (plan.opening != 0) part = Transform(*part, OpeningTurn(plan.opening));
  return part;
}

}  // namespace

absl::StatusOr<LabeledPart> BuildGrids(int variant, uint32_t seed) {
  // A fine grid on a large floor can pass the generator's 1000 faces: then the same part
  // with a coarser grid (deterministic for the seed).
  for (int coarser = 0;; ++coarser) {
    const GridsPlan plan = PlanGrids(variant, seed, coarser);
    absl::StatusOr<LabeledShape> shape = BuildShape(plan);
    if (!shape.ok()) {
      return absl::Status(shape.status().code(),
                          absl::StrCat("grids-", variant, ": ", shape.status().message()));
    }
    if (coarser < 4 && plan.grid.kind != GridKind::kNone && shape->Faces().size() > 980) continue;
    // Few, separate outer features (recesses, a groove, a dome): NON_CONCAVE wall (3, Fig.
    // 3b) and bottom (4.4.2); flat rim: SIMPLE transition.
    return FinishPart("grids", variant, seed, *shape, PartTypes{});
  }
}

}  // namespace shellseg::gen
