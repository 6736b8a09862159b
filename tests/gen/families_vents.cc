// Family vents (families_vents.h): vent slot arrays, louvers, countersunk and
// counterbored screw holes (some through bosses), and shallow recesses and raised
// features on the outer bottom, on a block-kit shell (shell_blocks.h).
#include "tests/gen/families_vents.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <BRepAdaptor_Surface.hxx>
#include <BRepBuilderAPI_MakeEdge.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakePolygon.hxx>
#include <BRepBuilderAPI_MakeWire.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCone.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRepPrimAPI_MakePrism.hxx>
#include <GC_MakeArcOfCircle.hxx>
#include <GC_MakeSegment.hxx>
#include <Standard_Failure.hxx>
#include <gp_Ax2.hxx>
#include <gp_Pln.hxx>
#include <gp_Trsf.hxx>

#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_format.h"
#include "tests/gen/families.h"
#include "tests/gen/labeled_shape.h"
#include "tests/gen/rect_layout.h"

namespace shellseg::gen {

using shell_blocks::Accepts;
using shell_blocks::BlockFace;
using shell_blocks::ShellDims;

const char* VentSurfaceName(VentSurface s) {
  switch (s) {
    case VentSurface::kBottom: return "bottom";
    case VentSurface::kWallXPos: return "+X wall";
    case VentSurface::kWallXNeg: return "-X wall";
    case VentSurface::kWallYPos: return "+Y wall";
    case VentSurface::kWallYNeg: return "-Y wall";
  }
  return "?";
}

double VentSlot::Perimeter() const {
  return shape == SlotShape::kObround ? 2 * (length - width) + M_PI * width
                                      : 2 * (length + width);
}

double ScrewHole::Footprint() const {
  return head == Head::kCountersunk ? radius + head_depth : head_radius;
}

double BottomRecess::FloorArea() const {
  switch (kind) {
    case Kind::kFootPocket: return M_PI * half_x * half_x;
    case Kind::kGripRamp: return 4 * half_x * half_y;  // the slope is a few degrees
    case Kind::kLogo: break;
  }
  return 4 * half_x * half_y;
}

std::string BottomRecess::Name() const {
  static constexpr const char* kNames[] = {"logo recess", "foot pocket", "grip ramp"};
  return kNames[static_cast<int>(kind)];
}

std::string BottomRelief::Name() const {
  static constexpr const char* kNames[] = {"label pad", "raised bar", "foot"};
  return kNames[static_cast<int>(kind)];
}

int VentsPlan::BottomSlots() const {
  return static_cast<int>(std::count_if(slots.begin(), slots.end(), [](const VentSlot& s) {
    return s.surface == VentSurface::kBottom;
  }));
}
int VentsPlan::WallSlots() const { return static_cast<int>(slots.size()) - BottomSlots(); }
int VentsPlan::Bosses() const {
  return static_cast<int>(
      std::count_if(screws.begin(), screws.end(), [](const ScrewHole& h) { return h.boss; }));
}
double VentsPlan::RecessFloorArea() const {
  double a = 0;
  for (const BottomRecess& r : recesses) a += r.FloorArea();
  return a;
}
int VentsPlan::ExpectedGroups() const {
  return Bosses() + static_cast<int>(reliefs.size() + louvers.size());
}

std::string SlotName(const VentSlot& s, int index) {
  return absl::StrCat(s.surface == VentSurface::kBottom ? "bottom" : "wall", " vent slot ",
                      index, " (", s.shape == SlotShape::kObround ? "obround" : "rectangular",
                      ")");
}
std::string LouverName(int index) { return absl::StrCat("louver ", index); }
std::string ScrewName(const ScrewHole& h, int index) {
  return absl::StrCat(h.head == ScrewHole::Head::kCountersunk ? "countersunk" : "counterbored",
                      h.boss ? " boss" : "", " screw hole ", index);
}
std::string BossName(int index) { return absl::StrCat("screw boss ", index); }

namespace {

// ---- Geometry shared by the plan and the modelling --------------------------------

// A side wall's frame: outward normal and tangent in XY, the wall's distance from the Z
// axis at z = 0 and its half length along the tangent.
struct WallFrame {
  gp_Dir normal, tangent;
  double half_offset, half_length;
};
WallFrame FrameOf(VentSurface s, const ShellDims& d) {
  switch (s) {
    case VentSurface::kWallXPos: return {gp_Dir(1, 0, 0), gp_Dir(0, 1, 0), d.plan.half_x, d.plan.half_y};
    case VentSurface::kWallXNeg: return {gp_Dir(-1, 0, 0), gp_Dir(0, -1, 0), d.plan.half_x, d.plan.half_y};
    case VentSurface::kWallYPos: return {gp_Dir(0, 1, 0), gp_Dir(-1, 0, 0), d.plan.half_y, d.plan.half_x};
    default: return {gp_Dir(0, -1, 0), gp_Dir(1, 0, 0), d.plan.half_y, d.plan.half_x};
  }
}
gp_Pnt OnWall(const WallFrame& w, double along_normal, double u, double z) {
  return gp_Pnt(w.normal.X() * along_normal + w.tangent.X() * u,
                w.normal.Y() * along_normal + w.tangent.Y() * u, z);
}

// Free spots on the outer bottom: every feature's rectangle stays inside the flat part
// and `gap` away from every other's (40 tries a feature).
class BottomLayout : public RectLayout {
 public:
  BottomLayout(double half_x, double half_y)
      : RectLayout(-half_x, half_x, -half_y, half_y, /*attempts=*/40) {}
};

constexpr double kGap = 2.5;            // between features on the bottom (mm)
constexpr double kMaxSlotPerimeter = 70;  // well below l_max = 100 mm
constexpr double kRecessAreaShare = 0.03;  // recess floors vs the flat bottom

// z range of a side wall's flat part (above the bottom fillet band, below the rim).
struct WallBand {
  double z_lo, z_hi, u_half;
};
WallBand BandOf(VentSurface s, const ShellDims& d) {
  const WallFrame w = FrameOf(s, d);
  return {d.bottom_radius + 3, d.height - d.thickness - 3,
          w.half_length - d.plan.corner_radius - 3};
}

VentSurface RandomWall(Rng& rng) { return static_cast<VentSurface>(rng.UniformInt(1, 4)); }

// A slot array through the bottom: `count` parallel slots side by side.
void PlanBottomSlots(Rng& rng, SlotShape shape, VentsPlan& plan, BottomLayout& layout) {
  for (int attempt = 0; attempt < 6; ++attempt) {
    const int count = rng.UniformInt(3, 7);
    const double width = rng.Uniform(1.6, 3.2);
    const double web = rng.Uniform(1.8, 3.5);  // material between two slots
    double length = rng.Uniform(8, 24);
    VentSlot s;
    s.surface = VentSurface::kBottom;
    s.shape = shape;
    s.width = width;
    s.length = length;
    while (s.Perimeter() > kMaxSlotPerimeter) s.length -= 1;
    s.long_along_u = rng.Chance(0.5);
    const double across = count * width + (count - 1) * web;
    const double hx = s.long_along_u ? s.length / 2 : across / 2;
    const double hy = s.long_along_u ? across / 2 : s.length / 2;
    const auto at = layout.Place(rng, hx, hy, kGap);
    if (!at.has_value()) continue;
    for (int k = 0; k < count; ++k) {
      const double off = -across / 2 + width / 2 + k * (width + web);
      VentSlot slot = s;
      slot.u = at->first + (s.long_along_u ? 0 : off);
      slot.v = at->second + (s.long_along_u ? off : 0);
      plan.slots.push_back(slot);
    }
    return;
  }
}

// A slot array through a side wall: vertical slots side by side or horizontal slots
// stacked, in the wall's flat band.
void PlanWallSlots(Rng& rng, SlotShape shape, VentSurface wall, VentsPlan& plan) {
  const WallBand band = BandOf(wall, plan.dims);
  const double z_room = band.z_hi - band.z_lo;
  if (z_room < 6 || band.u_half < 6) return;
  VentSlot s;
  s.surface = wall;
  s.shape = shape;
  s.width = rng.Uniform(1.6, 3.0);
  const double web = rng.Uniform(2.0, 3.5);
  s.long_along_u = rng.Chance(0.5) || z_room < 10;
  if (s.long_along_u) {
    s.length = std::min(rng.Uniform(8, 24), 2 * band.u_half);
    const int count = std::min(rng.UniformInt(2, 5),
                               static_cast<int>((z_room + web) / (s.width + web)));
    if (count < 2) return;
    while (s.Perimeter() > kMaxSlotPerimeter) s.length -= 1;
    const double across = count * s.width + (count - 1) * web;
    const double u = rng.Uniform(-band.u_half + s.length / 2, band.u_half - s.length / 2);
    const double z = rng.Uniform(band.z_lo + across / 2, band.z_hi - across / 2);
    for (int k = 0; k < count; ++k) {
      VentSlot slot = s;
      slot.u = u;
      slot.v = z - across / 2 + s.width / 2 + k * (s.width + web);
      plan.slots.push_back(slot);
    }
  } else {
    s.length = std::min(rng.Uniform(6, 20), z_room);
    while (s.Perimeter() > kMaxSlotPerimeter) s.length -= 1;
    const int count = std::min(rng.UniformInt(3, 8),
                               static_cast<int>((2 * band.u_half + web) / (s.width + web)));
    if (count < 2) return;
    const double across = count * s.width + (count - 1) * web;
    const double u = rng.Uniform(-band.u_half + across / 2, band.u_half - across / 2);
    const double z = rng.Uniform(band.z_lo + s.length / 2, band.z_hi - s.length / 2);
    for (int k = 0; k < count; ++k) {
      VentSlot slot = s;
      slot.u = u - across / 2 + s.width / 2 + k * (s.width + web);
      slot.v = z;
      plan.slots.push_back(slot);
    }
  }
}

// A row of louvers side by side along a wall, at one height.
void PlanLouvers(Rng& rng, VentSurface wall, VentsPlan& plan) {
  const ShellDims& d = plan.dims;
  const WallBand band = BandOf(wall, d);
  const double t = d.thickness;
  Louver l;
  l.slot.surface = wall;
  l.slot.shape = SlotShape::kRectangular;
  l.slot.long_along_u = true;
  l.slot.width = rng.Uniform(1.6, 3.0);
  l.slot.length = rng.Uniform(10, 22);
  l.hood_thickness = rng.Uniform(1.2, 2.0);
  l.angle_rad = rng.Uniform(25, 40) * M_PI / 180;
  l.reach = rng.Uniform(2.5, 4.0);
  l.overhang = rng.Uniform(0.8, 1.5);
  const double gap = rng.Uniform(1.0, 1.5);  // outer wall between slot top and hood
  // The hood's underside leaves the wall's mid-surface t/2 inside the skin; it meets the
  // skin (t/2) tan(angle) below root_z: keep that `gap` above the slot.
  const double rise = gap + t * std::tan(l.angle_rad);
  const double drop = (t / 2 + l.reach + 0.5) * std::tan(l.angle_rad);  // tip below root
  // The slot in the wall's flat band, the hood's top below it, the hood's tip above the
  // bottom fillet band.
  const double z_lo = std::max(band.z_lo + l.slot.width / 2,
                               d.bottom_radius + 1.5 - l.slot.width / 2 - rise + drop);
  const double z_hi = band.z_hi - l.slot.width / 2 - rise - l.hood_thickness;
  if (z_hi <= z_lo) return;
  const double zc = rng.Uniform(z_lo, z_hi);
  l.slot.v = zc;
  l.root_z = zc + l.slot.width / 2 + rise;
  const double hood_len = l.slot.length + 2 * l.overhang;
  const double spacing = rng.Uniform(3, 6);
  const int count = std::min(rng.UniformInt(2, 3), static_cast<int>((2 * band.u_half + spacing) /
                                                                     (hood_len + spacing)));
  if (count < 1) return;
  const double row = count * hood_len + (count - 1) * spacing;
  const double u0 = rng.Uniform(-band.u_half + row / 2, band.u_half - row / 2) - row / 2;
  for (int k = 0; k < count; ++k) {
    Louver louver = l;
    louver.slot.u = u0 + hood_len / 2 + k * (hood_len + spacing);
    plan.louvers.push_back(louver);
  }
}

// Screw holes placed on the bottom; `boss_share` of them rise through a boss.
void PlanScrews(Rng& rng, ScrewHole::Head head, bool mixed_heads, double boss_share,
                VentsPlan& plan, BottomLayout& layout, const BottomLayout& inner_room) {
  const ShellDims& d = plan.dims;
  const double t = d.thickness;
  const double tan_d = std::tan(d.plan.draft_rad);
  const int count = rng.UniformInt(2, 4);
  for (int i = 0; i < count; ++i) {
    ScrewHole h;
    h.head = mixed_heads ? (rng.Chance(0.5) ? ScrewHole::Head::kCountersunk
                                            : ScrewHole::Head::kCounterbored)
                         : head;
    h.radius = rng.Uniform(1.2, 2.0);
    h.boss = rng.Chance(boss_share);
    if (h.boss) {
      h.boss_top_z = t + rng.Uniform(4, std::max(4.5, std::min(12.0, d.height - t - 8)));
      if (h.head == ScrewHole::Head::kCountersunk) {
        h.head_depth = rng.Uniform(0.8, 1.2) * t;
      } else {
        h.head_radius = h.radius + rng.Uniform(1.0, 2.0);
        h.head_depth = t + rng.Uniform(0.3, 0.6) * (h.boss_top_z - t);
      }
      h.boss_radius = std::max(h.radius + 2.0, h.Footprint() + 1.2) + rng.Uniform(0, 1.0);
    } else if (h.head == ScrewHole::Head::kCountersunk) {
      h.head_depth = rng.Uniform(0.45, 0.6) * t;
    } else {
      h.head_radius = h.radius + rng.Uniform(1.0, 2.0);
      h.head_depth = rng.Uniform(0.4, 0.55) * t;
    }
    const double boss_root =
        h.boss ? h.boss_radius + (h.boss_top_z - t / 2) * tan_d + plan.boss_foot_fillet + 1.5 : 0;
    const double r = std::max(h.Footprint(), boss_root);
    for (int attempt = 0; attempt < 40; ++attempt) {
      const auto at = layout.Place(rng, r, r, kGap);
      if (!at.has_value()) break;
      // A boss also needs the flat inner bottom around it (clear of the inner fillets).
      if (h.boss && !inner_room.Fits(RectAround(at->first, at->second, boss_root, boss_root), 0)) {
        continue;  // the spot stays taken; it is rare and only costs room
      }
      h.x = at->first;
      h.y = at->second;
      plan.screws.push_back(h);
      break;
    }
  }
}

// Four round features (feet or pockets for rubber feet) near the corners of the bottom.
template <typename Make>
bool PlanCornerFour(double radius, BottomLayout& layout, const VentsPlan& plan, Make make) {
  const double fx = plan.flat_half_x - radius - 0.5, fy = plan.flat_half_y - radius - 0.5;
  if (fx <= radius + kGap || fy <= radius + kGap) return false;
  for (int sx : {-1, 1}) {
    for (int sy : {-1, 1}) {
      if (!layout.Fits(RectAround(sx * fx, sy * fy, radius, radius), kGap)) return false;
    }
  }
  for (int sx : {-1, 1}) {
    for (int sy : {-1, 1}) {
      layout.Add(RectAround(sx * fx, sy * fy, radius, radius));
      make(sx * fx, sy * fy);
    }
  }
  return true;
}

}  // namespace

VentsPlan PlanVents(int variant, uint32_t seed) {
  Rng rng("vents", variant, seed);
  VentsPlan plan;
  ShellDims& d = plan.dims;
  d = shell_blocks::RandomShellDims(rng, 1.6, 3.0);
  // Room on the bottom and the walls for the arrays.
  d.plan.half_x = std::max(d.plan.half_x, 45.0);
  d.plan.half_y = std::max(d.plan.half_y, 32.0);
  d.height = std::max(d.height, 26.0);
  const double t = d.thickness;
  const int kind = variant % 4;
  const double edge = std::max(d.plan.corner_radius, d.bottom_radius) + 2;
  plan.flat_half_x = d.plan.half_x - edge;
  plan.flat_half_y = d.plan.half_y - edge;
  BottomLayout layout(plan.flat_half_x, plan.flat_half_y);
  // The flat inner bottom (at z = t), for the bosses.
  const double inner_edge = std::max(d.plan.corner_radius, d.bottom_radius) - t + 1;
  const BottomLayout inner_room(
      shell_blocks::HalfExtentAt(d.plan.half_x, d.plan, t, t) - inner_edge,
      shell_blocks::HalfExtentAt(d.plan.half_y, d.plan, t, t) - inner_edge);
  double recess_budget =
      kRecessAreaShare * (2 * plan.flat_half_x) * (2 * plan.flat_half_y);
  plan.relief_root_fillet = rng.Chance(0.5) ? rng.Uniform(0.25, 0.4) : 0;
  plan.boss_foot_fillet = rng.Chance(0.6) ? rng.Uniform(0.4, 1.0) : 0;
  plan.rim_inner_fillet = rng.Chance(0.5) ? rng.Uniform(0.2, 0.4) * t : 0;
  plan.foot_edge_fillet = rng.Chance(0.5) ? rng.Uniform(0.3, 0.6) : 0;
  plan.hood_root_fillet = rng.Chance(0.5) ? rng.Uniform(0.3, 0.6) : 0;
  plan.slot_mouth_fillet = rng.Chance(0.5) ? rng.Uniform(0.2, 0.3) * t : 0;

  // Corner features first (their spots are fixed): feet (0, 3 without pockets) or
  // rubber-foot pockets (1, 3 by chance).
  const bool pockets = kind == 1 || (kind == 3 && rng.Chance(0.5));
  const bool feet = kind == 0 || (kind == 3 && !pockets);
  if (pockets) {
    // Four pockets within the recess budget.
    const double r = std::min(rng.Uniform(2.5, 4.0), std::sqrt(0.5 * recess_budget / (4 * M_PI)));
    const double depth = rng.Uniform(0.35, 0.55) * t;
    if (r >= 2.0) {
      PlanCornerFour(r, layout, plan, [&](double x, double y) {
        BottomRecess p;
        p.kind = BottomRecess::Kind::kFootPocket;
        p.x = x;
        p.y = y;
        p.half_x = p.half_y = r;
        p.depth = depth;
        plan.recesses.push_back(p);
      });
      recess_budget -= plan.RecessFloorArea();
    }
  }
  if (feet) {
    const double r = rng.Uniform(2.5, 5.0);
    const double h = rng.Uniform(1.0, 3.0);
    PlanCornerFour(r, layout, plan, [&](double x, double y) {
      BottomRelief f;
      f.kind = BottomRelief::Kind::kFoot;
      f.x = x;
      f.y = y;
      f.half_x = f.half_y = r;
      f.height = h;
      plan.reliefs.push_back(f);
    });
  }

  // Slot arrays.
  const VentSurface slot_wall = RandomWall(rng);
  if (kind == 0) PlanBottomSlots(rng, SlotShape::kObround, plan, layout);
  if (kind == 1) PlanWallSlots(rng, SlotShape::kRectangular, slot_wall, plan);
  if (kind == 2) {
    PlanBottomSlots(rng, SlotShape::kRectangular, plan, layout);
    PlanWallSlots(rng, SlotShape::kObround, slot_wall, plan);
  }
  if (kind == 3) {
    PlanBottomSlots(rng, rng.Chance(0.5) ? SlotShape::kObround : SlotShape::kRectangular, plan,
                    layout);
    PlanWallSlots(rng, rng.Chance(0.5) ? SlotShape::kObround : SlotShape::kRectangular,
                  slot_wall, plan);
  }
  // Louvers on another wall (the opposite one: it is never the slot wall).
  if (kind == 1 || kind == 3) {
    const int opposite[] = {0, 2, 1, 4, 3};
    PlanLouvers(rng, static_cast<VentSurface>(opposite[static_cast<int>(slot_wall)]), plan);
  }

  // Recesses in the middle of the bottom: a logo (0, 3), a grip ramp (2, 3 without pockets).
  if (kind == 0 || kind == 3) {
    BottomRecess logo;
    logo.kind = BottomRecess::Kind::kLogo;
    logo.half_x = rng.Uniform(5, 12);
    logo.half_y = rng.Uniform(3, 7);
    const double scale = std::sqrt(std::min(1.0, 0.9 * recess_budget / logo.FloorArea()));
    logo.half_x *= scale;
    logo.half_y *= scale;
    logo.corner_radius = rng.Uniform(0.8, std::min(2.5, 0.6 * logo.half_y));
    logo.depth = rng.Uniform(0.3, 0.5) * t;
    logo.floor_fillet = rng.Chance(0.4) ? rng.Uniform(0.3, 0.5) * logo.depth : 0;
    logo.mouth_fillet = rng.Chance(0.4) ? rng.Uniform(0.25, 0.4) * logo.depth : 0;
    if (logo.half_y >= 2.0) {
      if (const auto at = layout.Place(rng, logo.half_x, logo.half_y, kGap)) {
        logo.x = at->first;
        logo.y = at->second;
        plan.recesses.push_back(logo);
        recess_budget -= logo.FloorArea();
      }
    }
  }
  if (kind == 2 || (kind == 3 && !pockets)) {
    BottomRecess ramp;
    ramp.kind = BottomRecess::Kind::kGripRamp;
    ramp.ramp_along_x = rng.Chance(0.5);
    ramp.ramp_deep_side = rng.Chance(0.5) ? 1 : -1;
    double along = rng.Uniform(6, 10), across = rng.Uniform(4, 6);  // half extents
    const double scale = std::sqrt(std::min(1.0, 0.9 * recess_budget / (4 * along * across)));
    along *= scale;
    across *= scale;
    ramp.half_x = ramp.ramp_along_x ? along : across;
    ramp.half_y = ramp.ramp_along_x ? across : along;
    // A gentle slope (at most 8°): the ramp's floor faces down like the bottom round it.
    ramp.depth = std::min(rng.Uniform(0.4, 0.55) * t, std::tan(8 * M_PI / 180) * 2 * along);
    if (across >= 3.0) {
      if (const auto at = layout.Place(rng, ramp.half_x, ramp.half_y, kGap)) {
        ramp.x = at->first;
        ramp.y = at->second;
        plan.recesses.push_back(ramp);
      }
    }
  }

  // Raised features: bars (1, 3 by chance), a label pad (2, 3 otherwise).
  const bool bars = kind == 1 || (kind == 3 && rng.Chance(0.5));
  if (bars) {
    const int count = rng.UniformInt(2, 5);
    const double w = rng.Uniform(1.0, 1.8), len = rng.Uniform(6, 14);
    const double pitch = w + rng.Uniform(1.2, 2.5);
    const double height = rng.Uniform(0.4, 1.0);
    const bool along_x = rng.Chance(0.5);
    const double across = (count - 1) * pitch + w;
    const double hx = along_x ? len / 2 : across / 2, hy = along_x ? across / 2 : len / 2;
    if (const auto at = layout.Place(rng, hx, hy, kGap)) {
      for (int k = 0; k < count; ++k) {
        const double off = -across / 2 + w / 2 + k * pitch;
        BottomRelief b;
        b.kind = BottomRelief::Kind::kBar;
        b.x = at->first + (along_x ? 0 : off);
        b.y = at->second + (along_x ? off : 0);
        b.half_x = along_x ? len / 2 : w / 2;
        b.half_y = along_x ? w / 2 : len / 2;
        b.height = height;
        plan.reliefs.push_back(b);
      }
    }
  } else if (kind == 2 || kind == 3) {
    BottomRelief pad;
    pad.kind = BottomRelief::Kind::kPad;
    pad.half_x = rng.Uniform(4, 10);
    pad.half_y = rng.Uniform(3, 6);
    pad.height = rng.Uniform(0.6, 1.5);
    if (const auto at = layout.Place(rng, pad.half_x, pad.half_y, kGap)) {
      pad.x = at->first;
      pad.y = at->second;
      plan.reliefs.push_back(pad);
    }
  }

  // Screw holes last (they are small and fit between the rest).
  switch (kind) {
    case 0: PlanScrews(rng, ScrewHole::Head::kCountersunk, false, 0.0, plan, layout, inner_room); break;
    case 1: PlanScrews(rng, ScrewHole::Head::kCounterbored, false, 1.0, plan, layout, inner_room); break;
    default: PlanScrews(rng, ScrewHole::Head::kCountersunk, true, 0.5, plan, layout, inner_room); break;
  }
  return plan;
}

namespace {

// ---- Tool solids -------------------------------------------------------------------

// A slot's outline in the plane through `centre` spanned by `long_dir` and `short_dir`,
// swept `extrude` along `axis` (all faces get `role`).
absl::StatusOr<LabeledShape> SlotPrism(SlotShape shape, const gp_Pnt& centre, const gp_Vec& long_dir,
                                       const gp_Vec& short_dir, double length, double width,
                                       const gp_Vec& sweep, const FaceRole& role) {
  try {
    const double a = (shape == SlotShape::kObround ? length - width : length) / 2;
    const double r = width / 2;
    auto at = [&](double su, double sv) { return centre.Translated(long_dir * su + short_dir * sv); };
    BRepBuilderAPI_MakeWire wire;
    if (shape == SlotShape::kObround) {
      wire.Add(BRepBuilderAPI_MakeEdge(GC_MakeSegment(at(-a, -r), at(a, -r)).Value()));
      wire.Add(BRepBuilderAPI_MakeEdge(GC_MakeArcOfCircle(at(a, -r), at(a + r, 0), at(a, r)).Value()));
      wire.Add(BRepBuilderAPI_MakeEdge(GC_MakeSegment(at(a, r), at(-a, r)).Value()));
      wire.Add(BRepBuilderAPI_MakeEdge(GC_MakeArcOfCircle(at(-a, r), at(-a - r, 0), at(-a, -r)).Value()));
    } else {
      BRepBuilderAPI_MakePolygon poly(at(-a, -r), at(a, -r), at(a, r), at(-a, r), /*Close=*/true);
      wire.Add(poly.Wire());
    }
    if (!wire.IsDone()) return absl::InternalError(absl::StrCat(role.origin, ": outline failed"));
    BRepBuilderAPI_MakeFace face(wire.Wire(), /*OnlyPlane=*/true);
    if (!face.IsDone()) return absl::InternalError(absl::StrCat(role.origin, ": face failed"));
    return LabelAll(BRepPrimAPI_MakePrism(face.Face(), sweep).Shape(), role);
  } catch (const Standard_Failure& e) {
    return absl::InternalError(absl::StrCat(role.origin, ": ", e.GetMessageString()));
  }
}

// The tool of a bottom or wall slot: the outline swept from inside the cavity to outside
// the outer skin, so the slot passes through the whole wall.
absl::StatusOr<LabeledShape> SlotTool(const VentSlot& s, const ShellDims& d, const FaceRole& role) {
  const double t = d.thickness;
  if (s.surface == VentSurface::kBottom) {
    const gp_Vec x(1, 0, 0), y(0, 1, 0);
    return SlotPrism(s.shape, gp_Pnt(s.u, s.v, -1), s.long_along_u ? x : y,
                     s.long_along_u ? y : x * -1, s.length, s.width, gp_Vec(0, 0, t + 2), role);
  }
  const WallFrame w = FrameOf(s.surface, d);
  const double half_z = (s.long_along_u ? s.width : s.length) / 2;
  const double tan_d = std::tan(d.plan.draft_rad);
  // Inside the inner skin at the slot's lowest point, out of the outer skin at its highest.
  const double start = w.half_offset + (s.v - half_z) * tan_d - t / std::cos(d.plan.draft_rad) - 1;
  const double end = w.half_offset + (s.v + half_z) * tan_d + 0.5;
  const gp_Vec along(w.tangent), up(0, 0, 1);
  return SlotPrism(s.shape, OnWall(w, start, s.u, s.v), s.long_along_u ? along : up,
                   s.long_along_u ? up : along * -1, s.length, s.width,
                   gp_Vec(w.normal) * (end - start), role);
}

// A louver's hood: the plate's profile in the wall's (normal, z) plane swept along the
// wall, rooted at the wall's mid-surface.
absl::StatusOr<LabeledShape> HoodTool(const Louver& l, const ShellDims& d, const FaceRole& role) {
  const WallFrame w = FrameOf(l.slot.surface, d);
  const double t = d.thickness;
  const double tan_d = std::tan(d.plan.draft_rad), tan_a = std::tan(l.angle_rad);
  const double a_in = w.half_offset + l.root_z * tan_d - 0.5 * t / std::cos(d.plan.draft_rad);
  const double a_out = w.half_offset + l.root_z * tan_d + l.reach;
  const double z_bot = l.root_z, z_top = l.root_z + l.hood_thickness;
  const double drop = (a_out - a_in) * tan_a;
  const double len = l.slot.length + 2 * l.overhang;
  const double u0 = l.slot.u - len / 2;
  try {
    BRepBuilderAPI_MakePolygon poly(OnWall(w, a_in, u0, z_top), OnWall(w, a_in, u0, z_bot),
                                    OnWall(w, a_out, u0, z_bot - drop),
                                    OnWall(w, a_out, u0, z_top - drop), /*Close=*/true);
    BRepBuilderAPI_MakeFace face(poly.Wire(), /*OnlyPlane=*/true);
    if (!face.IsDone()) return absl::InternalError(absl::StrCat(role.origin, ": face failed"));
    return LabelAll(BRepPrimAPI_MakePrism(face.Face(), gp_Vec(w.tangent) * len).Shape(), role);
  } catch (const Standard_Failure& e) {
    return absl::InternalError(absl::StrCat(role.origin, ": ", e.GetMessageString()));
  }
}

// Labels the faces of a recess tool standing on z = -1: the face at the top (the floor,
// up in the bottom), the cap at z = -1 (outside the part, it never survives), the rest
// sides. Uses the construction's known layout of the tool, not the part's geometry.
absl::StatusOr<LabeledShape> RecessTool(const TopoDS_Shape& solid, const FaceRole& floor,
                                        const FaceRole& side, const FaceRole& end_wall,
                                        const gp_Dir& end_normal) {
  return LabelShape(solid, [&](const TopoDS_Face& f) -> std::optional<FaceRole> {
    BRepAdaptor_Surface s(f, false);
    if (s.GetType() != GeomAbs_Plane) return side;
    gp_Dir n = s.Plane().Axis().Direction();
    if (f.Orientation() == TopAbs_REVERSED) n.Reverse();
    if (n.Z() < -0.99) return side;  // the cap below the part
    if (n.Z() > 0.5) return floor;    // the floor faces up in the tool (down in the part)
    if (n.IsParallel(end_normal, 1e-6) && n.Dot(end_normal) > 0) return end_wall;
    return side;
  });
}

absl::StatusOr<LabeledShape> RecessSolid(const BottomRecess& r, int index) {
  const std::string name = absl::StrCat(r.Name(), " ", index);
  // 4.4.3.4 Step 6 (1): the recess's sides are a wall group touching neither flange nor
  // transition, so outer bottom; the floor faces down like the bottom it is sunk in.
  const std::string why = " (shallow recess in the outer bottom: sides by 4.4.3.4 Step 6 (1), "
                          "floor facing down; not a concave bottom, 4.4.2)";
  const FaceRole floor = Role(FaceType::kOuterBottom, absl::StrCat(name, " floor", why));
  const FaceRole side = Role(FaceType::kOuterBottom, absl::StrCat(name, " side", why));
  try {
    switch (r.kind) {
      case BottomRecess::Kind::kFootPocket:
        return RecessTool(BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(r.x, r.y, -1), gp_Dir(0, 0, 1)),
                                                   r.half_x, r.depth + 1).Shape(),
                          floor, side, side, gp_Dir(0, 0, 1));
      case BottomRecess::Kind::kGripRamp: {
        // Triangle in the slope's (s, z) plane: the deep end wall at s = deep, the ramp
        // floor from (deep, depth) down through z = 0 at the shallow end.
        const double half_along = r.ramp_along_x ? r.half_x : r.half_y;
        const double half_across = r.ramp_along_x ? r.half_y : r.half_x;
        const gp_Vec s_dir = r.ramp_along_x ? gp_Vec(r.ramp_deep_side, 0, 0)
                                            : gp_Vec(0, r.ramp_deep_side, 0);
        const gp_Vec c_dir = r.ramp_along_x ? gp_Vec(0, 1, 0) : gp_Vec(1, 0, 0);
        const double run = 2 * half_along * (r.depth + 1) / r.depth;  // to z = -1
        const gp_Pnt c(r.x, r.y, 0);
        auto at = [&](double s, double z, double w) {
          return c.Translated(s_dir * s + c_dir * w + gp_Vec(0, 0, z));
        };
        BRepBuilderAPI_MakePolygon poly(at(half_along, -1, -half_across),
                                        at(half_along, r.depth, -half_across),
                                        at(half_along - run, -1, -half_across), /*Close=*/true);
        BRepBuilderAPI_MakeFace face(poly.Wire(), /*OnlyPlane=*/true);
        if (!face.IsDone()) return absl::InternalError(absl::StrCat(name, ": face failed"));
        const TopoDS_Shape prism = BRepPrimAPI_MakePrism(face.Face(), c_dir * (2 * half_across)).Shape();
        const FaceRole end_wall = Role(FaceType::kOuterBottom, absl::StrCat(name, " deep end", why));
        return RecessTool(prism, floor, side, end_wall, gp_Dir(s_dir));
      }
      case BottomRecess::Kind::kLogo: break;
    }
  } catch (const Standard_Failure& e) {
    return absl::InternalError(absl::StrCat(name, ": ", e.GetMessageString()));
  }
  // Logo: a rounded rectangle block, drafted to release along -Z (narrower at the floor).
  shell_blocks::Plan p;
  p.half_x = r.half_x;
  p.half_y = r.half_y;
  p.corner_radius = r.corner_radius;
  p.draft_rad = -2.0 * M_PI / 180;
  absl::StatusOr<LabeledShape> block =
      shell_blocks::Block(p, 0, -1, r.depth, 0, [&](BlockFace f) {
        switch (f) {
          case BlockFace::kTop: return floor;
          case BlockFace::kBottom: return Role(FaceType::kOuterBottom, absl::StrCat(name, " cap"));
          default: return Role(FaceType::kOuterBottom, shell_blocks::SideOrigin(side.origin, f));
        }
      });
  if (!block.ok()) return block.status();
  gp_Trsf move;
  move.SetTranslation(gp_Vec(r.x, r.y, 0));
  return Transform(*block, move);
}

absl::StatusOr<LabeledShape> ReliefSolid(const BottomRelief& r, int index, double t) {
  const FaceRole role =
      Role(FaceType::kOuterProtrusion,
           absl::StrCat(r.Name(), " ", index,
                        ": raised on the outer bottom (outer protrusion, 4.4.5.2)"));
  const double root_z = 0.4 * t;  // rooted inside the bottom, below the cavity (z = t)
  try {
    if (r.kind == BottomRelief::Kind::kFoot) {
      return LabelAll(BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(r.x, r.y, -r.height), gp_Dir(0, 0, 1)),
                                               r.half_x, r.height + root_z).Shape(),
                      role);
    }
    return LabelAll(BRepPrimAPI_MakeBox(gp_Pnt(r.x - r.half_x, r.y - r.half_y, -r.height),
                                        gp_Pnt(r.x + r.half_x, r.y + r.half_y, root_z)).Shape(),
                    role);
  } catch (const Standard_Failure& e) {
    return absl::InternalError(absl::StrCat(role.origin, ": ", e.GetMessageString()));
  }
}

absl::StatusOr<LabeledShape> BossSolid(const ScrewHole& h, int index, const ShellDims& d) {
  const double t = d.thickness;
  const double z0 = t / 2;  // buried half-way in the bottom
  const double r_root = h.boss_radius + (h.boss_top_z - z0) * std::tan(d.plan.draft_rad);
  const FaceRole role = Role(
      FaceType::kInnerProtrusion,
      absl::StrCat(BossName(index), ": stands on the inner bottom (inner protrusion, 4.3.4)"));
  try {
    return LabelAll(BRepPrimAPI_MakeCone(gp_Ax2(gp_Pnt(h.x, h.y, z0), gp_Dir(0, 0, 1)), r_root,
                                         h.boss_radius, h.boss_top_z - z0).Shape(),
                    role);
  } catch (const Standard_Failure& e) {
    return absl::InternalError(absl::StrCat(role.origin, ": ", e.GetMessageString()));
  }
}

// The screw hole's two tools: the through cylinder and the head (cone or counterbore).
absl::StatusOr<std::pair<LabeledShape, LabeledShape>> ScrewTools(const ScrewHole& h, int index,
                                                                  const ShellDims& d) {
  const std::string name = ScrewName(h, index);
  const std::string why = absl::StrCat(
      ": coaxial through hole (", h.head == ScrewHole::Head::kCountersunk ? "countersink" : "counterbore",
      "), opening ", absl::StrFormat("%.0f", 2 * M_PI * h.Footprint()), " mm < l_max (paper 3, holes)");
  const FaceRole bore = Role(FaceType::kThroughHole, absl::StrCat(name, " bore", why));
  const FaceRole head = Role(FaceType::kThroughHole, absl::StrCat(name, " head", why));
  const double top = (h.boss ? h.boss_top_z : d.thickness) + 1;
  try {
    absl::StatusOr<LabeledShape> b = LabelAll(
        BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(h.x, h.y, -1), gp_Dir(0, 0, 1)), h.radius, top + 1)
            .Shape(),
        bore);
    if (!b.ok()) return b.status();
    TopoDS_Shape head_solid;
    if (h.head == ScrewHole::Head::kCountersunk) {
      // 90° included angle: radius radius + head_depth at z = 0, radius at z = head_depth.
      head_solid = BRepPrimAPI_MakeCone(gp_Ax2(gp_Pnt(h.x, h.y, -1), gp_Dir(0, 0, 1)),
                                        h.radius + h.head_depth + 1, h.radius, h.head_depth + 1)
                       .Shape();
    } else {
      head_solid = BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(h.x, h.y, -1), gp_Dir(0, 0, 1)),
                                            h.head_radius, h.head_depth + 1)
                       .Shape();
    }
    absl::StatusOr<LabeledShape> hd = LabelAll(head_solid, head);
    if (!hd.ok()) return hd.status();
    return std::make_pair(*std::move(b), *std::move(hd));
  } catch (const Standard_Failure& e) {
    return absl::InternalError(absl::StrCat(name, ": ", e.GetMessageString()));
  }
}

// A fillet the plan asks for by chance: if OCCT cannot build it, the part goes on
// without it (same input, same outcome: deterministic).
LabeledShape OptionalFillet(const LabeledShape& s, const shell_blocks::EdgePredicate& between,
                            double radius) {
  absl::StatusOr<LabeledShape> out = shell_blocks::FilletSelected(s, between, radius);
  return out.ok() ? *std::move(out) : s;
}

bool OriginStarts(const FaceRole& r, const std::string& prefix) {
  return !r.fillet && absl::StartsWith(r.origin, prefix);
}

absl::Status Named(const absl::Status& s, int variant) {
  return absl::Status(s.code(), absl::StrCat("vents-", variant, ": ", s.message()));
}

absl::StatusOr<LabeledShape> BuildVentsShape(const VentsPlan& plan) {
  const ShellDims& d = plan.dims;
  const double t = d.thickness;
  absl::StatusOr<LabeledShape> part = shell_blocks::OuterBody(
      d, d.height, Role(FaceType::kTransition, "rim (simple transition, 4.2.4)"));
  if (!part.ok()) return part.status();

  // Outer protrusions: raised features on the bottom and louver hoods (pairwise
  // disjoint: one fuse).
  std::vector<LabeledShape> outer_tools;
  for (size_t i = 0; i < plan.reliefs.size(); ++i) {
    absl::StatusOr<LabeledShape> r = ReliefSolid(plan.reliefs[i], static_cast<int>(i), t);
    if (!r.ok()) return r.status();
    outer_tools.push_back(*std::move(r));
  }
  for (size_t i = 0; i < plan.louvers.size(); ++i) {
    absl::StatusOr<LabeledShape> hood = HoodTool(
        plan.louvers[i], d,
        Role(FaceType::kOuterProtrusion,
             absl::StrCat(LouverName(static_cast<int>(i)),
                          " hood: stands out of the outer wall (outer protrusion, 4.4.5.2)")));
    if (!hood.ok()) return hood.status();
    outer_tools.push_back(*std::move(hood));
  }
  if (!outer_tools.empty()) {
    part = Fuse(*part, MakeCompound(outer_tools));
    if (!part.ok()) return part.status();
  }
  // Root fillets of the raised bottom features (protrusion, 4.4.5 (5)).
  if (plan.relief_root_fillet > 0 && !plan.reliefs.empty()) {
    double min_height = 1e9;
    for (const BottomRelief& r : plan.reliefs) min_height = std::min(min_height, r.height);
    part = shell_blocks::FilletSelected(
        *part,
        [](const FaceRole& a, const FaceRole& b) {
          return !a.fillet && Accepts(a, FaceType::kOuterProtrusion) &&
                 absl::StrContains(a.origin, "raised on the outer bottom") &&
                 shell_blocks::OriginIs(b, "outer bottom");
        },
        std::min(plan.relief_root_fillet, 0.5 * min_height));
    if (!part.ok()) return part.status();
  }

  // Rounded underside edge of the feet (both faces the foot's: OUTER_PROTRUSION).
  if (plan.foot_edge_fillet > 0) {
    double min_height = 1e9;
    for (const BottomRelief& r : plan.reliefs) {
      if (r.kind == BottomRelief::Kind::kFoot) min_height = std::min(min_height, r.height);
    }
    *part = OptionalFillet(
        *part,
        [](const FaceRole& a, const FaceRole& b) {
          return !a.fillet && !b.fillet && a.origin == b.origin &&
                 absl::StartsWith(a.origin, "foot ");
        },
        std::min(plan.foot_edge_fillet, 0.4 * min_height));
  }
  // Hood roots on the wall (OUTER_PROTRUSION, 4.4.5 (5)).
  *part = OptionalFillet(
      *part,
      [](const FaceRole& a, const FaceRole& b) {
        return !a.fillet && absl::StartsWith(a.origin, "louver ") &&
               absl::StrContains(a.origin, " hood") && !b.fillet &&
               absl::StartsWith(b.origin, "outer wall");
      },
      plan.hood_root_fillet);

  // Recesses in the outer bottom.
  std::vector<LabeledShape> recess_tools;
  for (size_t i = 0; i < plan.recesses.size(); ++i) {
    absl::StatusOr<LabeledShape> r = RecessSolid(plan.recesses[i], static_cast<int>(i));
    if (!r.ok()) return r.status();
    recess_tools.push_back(*std::move(r));
  }
  if (!recess_tools.empty()) {
    part = Cut(*part, MakeCompound(recess_tools));
    if (!part.ok()) return part.status();
  }
  for (size_t i = 0; i < plan.recesses.size(); ++i) {
    const BottomRecess& r = plan.recesses[i];
    if (r.kind != BottomRecess::Kind::kLogo) continue;
    const std::string name = absl::StrCat(r.Name(), " ", i);
    *part = OptionalFillet(
        *part,
        [&](const FaceRole& a, const FaceRole& b) {
          return OriginStarts(a, name + " floor") && absl::StrContains(b.origin, name + " side");
        },
        r.floor_fillet);
    *part = OptionalFillet(
        *part,
        [&](const FaceRole& a, const FaceRole& b) {
          return absl::StrContains(a.origin, name + " side") && shell_blocks::OriginIs(b, "outer bottom");
        },
        r.mouth_fillet);
  }

  // The cavity (inner bottom fillet the offset of the outer one).
  absl::StatusOr<LabeledShape> cavity =
      shell_blocks::Cavity(d, t, std::max(0.0, d.bottom_radius - t));
  if (!cavity.ok()) return cavity.status();
  part = Cut(*part, *cavity);
  if (!part.ok()) return part.status();

  // Screw bosses on the inner bottom, their feet filleted (INNER_PROTRUSION, 4.3).
  std::vector<LabeledShape> bosses;
  for (size_t i = 0; i < plan.screws.size(); ++i) {
    if (!plan.screws[i].boss) continue;
    absl::StatusOr<LabeledShape> b = BossSolid(plan.screws[i], static_cast<int>(i), d);
    if (!b.ok()) return b.status();
    bosses.push_back(*std::move(b));
  }
  if (!bosses.empty()) {
    part = Fuse(*part, MakeCompound(bosses));
    if (!part.ok()) return part.status();
    part = shell_blocks::FilletSelected(
        *part,
        [](const FaceRole& a, const FaceRole& b) {
          return !a.fillet && absl::StartsWith(a.origin, "screw boss") &&
                 shell_blocks::OriginIs(b, "inner bottom");
        },
        plan.boss_foot_fillet);
    if (!part.ok()) return part.status();
  }

  // Openings: slot arrays, louver slots, screw holes (bores first, then the heads).
  std::vector<LabeledShape> openings;
  auto slot_role = [](const VentSlot& s, const std::string& name) {
    return Role(FaceType::kThroughHole,
                absl::StrCat(name, ": through opening, perimeter ",
                             absl::StrFormat("%.0f", s.Perimeter()), " mm < l_max (paper 3, holes)"));
  };
  for (size_t i = 0; i < plan.slots.size(); ++i) {
    const VentSlot& s = plan.slots[i];
    absl::StatusOr<LabeledShape> tool = SlotTool(s, d, slot_role(s, SlotName(s, static_cast<int>(i))));
    if (!tool.ok()) return tool.status();
    openings.push_back(*std::move(tool));
  }
  for (size_t i = 0; i < plan.louvers.size(); ++i) {
    const VentSlot& s = plan.louvers[i].slot;
    absl::StatusOr<LabeledShape> tool =
        SlotTool(s, d, slot_role(s, LouverName(static_cast<int>(i)) + " slot"));
    if (!tool.ok()) return tool.status();
    openings.push_back(*std::move(tool));
  }
  std::vector<LabeledShape> heads;
  for (size_t i = 0; i < plan.screws.size(); ++i) {
    auto tools = ScrewTools(plan.screws[i], static_cast<int>(i), d);
    if (!tools.ok()) return tools.status();
    openings.push_back(tools->first);
    heads.push_back(tools->second);
  }
  if (!openings.empty()) {
    part = Cut(*part, MakeCompound(openings));
    if (!part.ok()) return part.status();
  }
  if (!heads.empty()) {
    part = Cut(*part, MakeCompound(heads));
    if (!part.ok()) return part.status();
  }

  // Rounded outer mouths of the obround slots (THROUGH_HOLE, BlendRoles).
  *part = OptionalFillet(
      *part,
      [](const FaceRole& a, const FaceRole& b) {
        return !a.fillet && absl::StrContains(a.origin, "vent slot") &&
               absl::StrContains(a.origin, "(obround)") && !b.fillet &&
               (shell_blocks::OriginIs(b, "outer bottom") || absl::StartsWith(b.origin, "outer wall"));
      },
      plan.slot_mouth_fillet);

  // Rim fillet on the cavity side (TRANSITION, 4.2.4).
  part = shell_blocks::FilletSelected(
      *part,
      [](const FaceRole& a, const FaceRole& b) {
        return !a.fillet && Accepts(a, FaceType::kTransition) && Accepts(b, FaceType::kInnerWall);
      },
      plan.rim_inner_fillet);
  return part;
}

}  // namespace

absl::StatusOr<LabeledPart> BuildVents(int variant, uint32_t seed) {
  const VentsPlan plan = PlanVents(variant, seed);
  absl::StatusOr<LabeledShape> shape = BuildVentsShape(plan);
  if (!shape.ok()) return Named(shape.status(), variant);
  // Few, separate hoods and bottom features: NON_CONCAVE wall (3, Fig. 3b); the recesses
  // are small pockets in the bottom, not a sunken bottom: NON_CONCAVE bottom (4.4.2).
  return FinishPart("vents", variant, seed, *shape, PartTypes{});
}

}  // namespace shellseg::gen
