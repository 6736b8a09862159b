// Family compartments (families_compartments.h): trays divided by full-height partitions,
// a compartment open at the bottom, a tube through a slotted collar, partitions mixed
// with low ribs. Built with the block kit (shell_blocks.h), every face labeled by its
// construction.
#include "tests/gen/families_compartments.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include <BRepAdaptor_Surface.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCone.hxx>
#include <Standard_Failure.hxx>
#include <gp_Ax2.hxx>
#include <gp_Pln.hxx>
#include <gp_Trsf.hxx>

#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "core/params.h"
#include "tests/gen/families.h"
#include "tests/gen/labeled_shape.h"

namespace shellseg::gen {

using shell_blocks::BlockFace;

int CompartmentsPlan::FullHeightPartitions() const {
  return static_cast<int>(std::count_if(walls.begin(), walls.end(),
                                        [](const CompartmentWall& w) { return w.full_height; }));
}
int CompartmentsPlan::Ribs() const {
  return static_cast<int>(walls.size()) - FullHeightPartitions();
}

double CompartmentsPlan::ChimneyWindowPerimeter() const {
  const double tan_p = std::tan(partition_draft_rad);
  const double wx = chimney.half_x - chimney.wall - dims.height * tan_p;
  const double wy = chimney.half_y - chimney.wall - dims.height * tan_p;
  const double r = std::max(0.0, chimney.corner_radius - chimney.wall);
  return 4 * (wx + wy) - (r > shell_blocks::kMinRadius ? (8 - 2 * M_PI) * r : 0.0);
}

namespace {

constexpr double kDeg = M_PI / 180;

// Half extents of the cavity at the floor (z = thickness), where partitions are placed.
double CavityHalfX(const shell_blocks::ShellDims& d) {
  return shell_blocks::HalfExtentAt(d.plan.half_x, d.plan, d.thickness, d.thickness);
}
double CavityHalfY(const shell_blocks::ShellDims& d) {
  return shell_blocks::HalfExtentAt(d.plan.half_y, d.plan, d.thickness, d.thickness);
}

// Offsets that split [-half, half] into `n` + 1 parts of random share, each at least
// `min_gap` wide.
std::vector<double> SplitOffsets(Rng& rng, double half, int n, double min_gap) {
  std::vector<double> out;
  if (n <= 0) return out;
  const double span = 2 * half;
  const double cell = span / (n + 1);
  for (int i = 1; i <= n; ++i) {
    const double jitter = rng.Uniform(-0.2, 0.2) * cell;
    out.push_back(-half + i * cell + (cell > 2 * min_gap ? jitter : 0.0));
  }
  return out;
}

CompartmentWall Partition(bool along_x, double offset, double width) {
  CompartmentWall w;
  w.along_x = along_x;
  w.offset = offset;
  w.width_top = width;
  w.full_height = true;
  return w;
}

}  // namespace

CompartmentsPlan PlanCompartments(int variant, uint32_t seed) {
  Rng rng("compartments", variant, seed);
  CompartmentsPlan p;
  p.kind = variant % 4;
  p.l_max = Params{}.hole_max_perimeter_mm;
  shell_blocks::ShellDims& d = p.dims;
  d = shell_blocks::RandomShellDims(rng, 1.2, 3.0);
  // Outer draft 1-4° (the partitions' own draft adds up over their height).
  d.plan.draft_rad = rng.Uniform(1.0, 4.0) * kDeg;
  d.height = rng.Uniform(18, std::min(40.0, 0.9 * d.plan.half_y));
  const double t = d.thickness;
  p.partition_draft_rad = rng.Uniform(0.5, 1.5) * kDeg;
  const double hx = CavityHalfX(d), hy = CavityHalfY(d);
  // Partitions and ribs keep clear of the cavity's corner and bottom fillets.
  const double corner_room = d.plan.corner_radius + 2;
  auto width = [&]() { return rng.Uniform(std::max(1.0, 0.6 * t), t); };
  switch (p.kind) {
    case 0: {
      // 2-6 compartments: 1-2 partitions across X (at x offsets) and 0-1 across Y.
      const int nx = rng.UniformInt(1, 2);
      const int ny = rng.Chance(0.5) ? 1 : 0;
      for (double x : SplitOffsets(rng, hx - corner_room, nx, 8)) {
        p.walls.push_back(Partition(false, x, width()));
      }
      for (double y : SplitOffsets(rng, hy - corner_room, ny, 8)) {
        p.walls.push_back(Partition(true, y, width()));
      }
      p.rim_inner_fillet = rng.Chance(0.5) ? rng.Uniform(0.3, 0.4 * t) : 0.0;
      break;
    }
    case 1: {
      p.has_chimney = true;
      Chimney& c = p.chimney;
      const double tan_p = std::tan(p.partition_draft_rad);
      c.wall = width();
      c.corner_radius = rng.Uniform(c.wall + 0.5, c.wall + 3.0);
      const double r = c.corner_radius - c.wall;
      // The window's perimeter at z = 0 is 25 % or more off l_max, above or below it, so
      // its lining has one reading (THROUGH_HOLE or TRANSITION, header).
      const bool large = rng.Chance(0.5);
      const double target = (large ? rng.Uniform(1.3, 1.7) : rng.Uniform(0.45, 0.7)) * p.l_max;
      const double max_wy = 0.42 * hy - c.wall - 2 * d.height * tan_p;
      double wy = std::min(max_wy, rng.Uniform(0.2, 0.42) * hy);
      double wx = 0.25 * (target + (8 - 2 * M_PI) * r) - wy;
      const double max_wx = 0.35 * hx;
      if (wx > max_wx) {  // a narrow tray: give the rest of the perimeter to y
        wy = std::min(max_wy, wy + wx - max_wx);
        wx = max_wx;
      }
      wx = std::max(wx, 3.0);
      auto perimeter = [&](double x, double y) {
        return 4 * (x + y) - (r > shell_blocks::kMinRadius ? (8 - 2 * M_PI) * r : 0.0);
      };
      if (perimeter(wx, wy) < 1.3 * p.l_max && perimeter(wx, wy) > 0.7 * p.l_max) {
        // The tray has no room for a large window: a small one (0.6 l_max) instead.
        const double scale = std::max(0.0, 0.6 * p.l_max + (8 - 2 * M_PI) * r) /
                             (4 * (wx + wy));
        wx = std::max(2.5, wx * scale);
        wy = std::max(2.5, wy * scale);
      }
      c.half_x = wx + c.wall + d.height * tan_p;
      c.half_y = wy + c.wall + d.height * tan_p;
      const double x_room = hx - c.half_x - 2 * d.height * tan_p - corner_room;
      c.cx = x_room > 0 ? rng.Uniform(-0.5, 0.5) * x_room : 0.0;
      c.cy = 0;
      // Tied to the ±Y walls by two partitions (it is then a compartment of the row),
      // or standing free with a partition across X beside it (where there is room).
      p.chimney_tied = rng.Chance(0.6);
      if (p.chimney_tied) {
        CompartmentWall a = Partition(false, c.cx, c.wall);
        a.run_hi = c.cy - c.half_y + 0.5 * c.wall;
        p.walls.push_back(a);
        CompartmentWall b = Partition(false, c.cx, c.wall);
        b.run_lo = c.cy + c.half_y - 0.5 * c.wall;
        p.walls.push_back(b);
      } else {
        const double lo_room = (c.cx - c.half_x - 8) - (-hx + corner_room);
        const double hi_room = (hx - corner_room) - (c.cx + c.half_x + 8);
        if (std::max(lo_room, hi_room) > 0) {
          const double x = lo_room > hi_room
                               ? rng.Uniform(-hx + corner_room, c.cx - c.half_x - 8)
                               : rng.Uniform(c.cx + c.half_x + 8, hx - corner_room);
          p.walls.push_back(Partition(false, x, width()));
        }
      }
      break;
    }
    case 2: {
      p.has_tube = true;
      SlottedTube& tb = p.tube;
      tb.thickness = t;
      // Drafted 1-2.5°, within ε (Params::draft_angle_deg): a tube widening going up
      // over a plate at its foot is an undercut for the half that forms its outside,
      // and drafted past ε its outside falls in Region II of 4.1.1, where the -Z line of
      // C5 meets the plate below it (the part is then no longer one the paper reads).
      tb.tube.draft_rad = std::min(d.plan.draft_rad, 2.5 * kDeg);
      tb.tube.half_x = rng.Uniform(8, 20);
      tb.tube.half_y = rng.Uniform(std::max(4.0, 2 * t + 1.5), std::min(10.0, tb.tube.half_x));
      // The bore keeps a corner fillet (radius above the thickness).
      tb.tube.corner_radius = rng.Uniform(t + 0.3, t + 2.0);
      tb.height = rng.Uniform(15, 40);
      tb.collar_thickness = rng.Uniform(std::max(1.5, t), 3.0);
      const double margin = rng.Uniform(2.0, 5.0);
      tb.collar = tb.tube;
      tb.collar.half_x = tb.tube.half_x + margin;
      tb.collar.half_y = tb.tube.half_y + margin;
      tb.collar.corner_radius = rng.Uniform(0.5, margin + tb.tube.corner_radius);
      tb.slit_width = rng.Uniform(1.0, std::min(2.5, tb.tube.half_y - tb.tube.corner_radius));
      break;
    }
    default: {
      // 1-2 full-height partitions across X, then 1-3 low ribs along X (crossing them).
      const int nx = rng.UniformInt(1, 2);
      for (double x : SplitOffsets(rng, hx - corner_room, nx, 8)) {
        p.walls.push_back(Partition(false, x, width()));
      }
      const int ribs = rng.UniformInt(1, 3);
      for (double y : SplitOffsets(rng, hy - corner_room, ribs, 6)) {
        CompartmentWall r;
        r.along_x = true;
        r.offset = y;
        r.width_top = rng.Uniform(std::max(0.8, 0.5 * t), t);
        r.top_z = rng.Uniform(0.35, 0.75) * d.height;
        r.full_height = false;
        // Wall to wall across every partition, or from the -X wall into the first one.
        if (rng.Chance(0.4)) r.run_hi = p.walls.front().offset;
        p.walls.push_back(r);
      }
      p.foot_fillet = rng.Chance(0.6) ? rng.Uniform(0.3, 0.8) : 0.0;
      break;
    }
  }
  if (p.kind == 0 && rng.Chance(0.5)) p.foot_fillet = rng.Uniform(0.3, 0.8);
  for (CompartmentWall& w : p.walls) {
    if (w.full_height) w.top_z = d.height;  // in the rim's plane
  }
  return p;
}

namespace {

absl::Status Named(const absl::Status& s, int variant) {
  return absl::Status(s.code(), absl::StrCat("compartments-", variant, ": ", s.message()));
}

const FaceRole& RimRole() {
  static const FaceRole* const kRole = new FaceRole(Role(
      FaceType::kTransition,
      "rim: joins the inner and outer skin at the free edge, simple transition (Fig. 2a)"));
  return *kRole;
}

absl::StatusOr<LabeledShape> Moved(const LabeledShape& s, double dx, double dy) {
  gp_Trsf move;
  move.SetTranslation(gp_Vec(dx, dy, 0));
  return Transform(s, move);
}

// The solid inside the shell's mid-surface (inset t/2, from the mid-floor up past the
// rim): partitions and ribs are clipped to it so their feet and wall ends are buried.
absl::StatusOr<LabeledShape> MidSolid(const shell_blocks::ShellDims& d, const FaceRole& role) {
  const double t = d.thickness;
  return shell_blocks::Block(d.plan, 0.5 * t, 0.5 * t, d.height + 1,
                             std::max(0.0, d.bottom_radius - 0.5 * t), [&](BlockFace f) {
                               // Distinct origins per block face: Block fillets its corner
                               // and bottom edges by the faces' origins.
                               return Role(role.accepted[0],
                                           shell_blocks::SideOrigin(role.origin, f));
                             });
}

// A partition or rib: a box drafted on its two long sides about the plane of its top
// (widening going down), clipped to the mid solid.
absl::StatusOr<LabeledShape> WallSolid(const CompartmentsPlan& p, const CompartmentWall& w,
                                       int index, const LabeledShape& mid) {
  const shell_blocks::ShellDims& d = p.dims;
  const double big = 2 * (d.plan.half_x + d.plan.half_y);
  const double lo = std::max(w.run_lo, -big), hi = std::min(w.run_hi, big);
  const double half = 0.5 * w.width_top;
  const std::string name = w.full_height
                               ? absl::StrCat(kPartitionOrigin, " ", index)
                               : absl::StrCat(kRibOrigin, " ", index);
  // No outer skin behind either side (4.3.1 (3), 4.3.4 (2)(a)): a protrusion either way.
  const FaceRole side =
      w.full_height
          ? Role(FaceType::kInnerProtrusion,
                 absl::StrCat(name, " side: inner face behind it, a rib of full height (4.3.4)"))
          : Role(FaceType::kInnerProtrusion,
                 absl::StrCat(name, " (lower than the rim: a rib, 3, 4.3.4)"));
  const FaceRole top =
      w.full_height
          ? Role(FaceType::kTransition, absl::StrCat(name, " top: one face with the rim (3)"))
          : side;
  absl::StatusOr<LabeledShape> box;
  std::vector<TopoDS_Face> long_sides;
  try {
    gp_Pnt a = w.along_x ? gp_Pnt(lo, w.offset - half, 0) : gp_Pnt(w.offset - half, lo, 0);
    gp_Pnt b = w.along_x ? gp_Pnt(hi, w.offset + half, w.top_z)
                         : gp_Pnt(w.offset + half, hi, w.top_z);
    BRepPrimAPI_MakeBox make(a, b);
    make.Build();
    const TopoDS_Face top_face = make.TopFace();
    // BRepPrimAPI_MakeBox: Back = XMin, Front = XMax, Left = YMin, Right = YMax.
    if (w.along_x) {
      long_sides = {make.LeftFace(), make.RightFace()};
    } else {
      long_sides = {make.BackFace(), make.FrontFace()};
    }
    box = LabelShape(make.Shape(), [&](const TopoDS_Face& f) -> std::optional<FaceRole> {
      if (f.IsSame(top_face)) return top;
      return side;
    });
  } catch (const Standard_Failure& e) {
    return absl::InternalError(absl::StrCat(name, ": ", OcctMessage(e)));
  }
  if (!box.ok()) return box.status();
  // A positive angle about +Z leans the sides inwards going up (Block's convention is
  // the opposite sign): the wall is width_top wide at its top and wider below.
  box = Draft(*box, long_sides, gp_Dir(0, 0, 1), p.partition_draft_rad,
              gp_Pln(gp_Pnt(0, 0, w.top_z), gp_Dir(0, 0, 1)));
  if (!box.ok()) return box.status();
  return Common(*box, mid);
}

absl::StatusOr<LabeledShape> FuseWalls(const CompartmentsPlan& p, LabeledShape part) {
  if (p.walls.empty()) return part;
  absl::StatusOr<LabeledShape> mid =
      MidSolid(p.dims,
               Role(FaceType::kInnerProtrusion, "partition end at the mid-surface (buried)"));
  if (!mid.ok()) return mid.status();
  // One boolean per wall: crossing walls may not share a compound.
  for (size_t i = 0; i < p.walls.size(); ++i) {
    absl::StatusOr<LabeledShape> w = WallSolid(p, p.walls[i], static_cast<int>(i), *mid);
    if (!w.ok()) return w.status();
    absl::StatusOr<LabeledShape> fused = Fuse(part, *w);
    if (!fused.ok()) return fused.status();
    part = *std::move(fused);
  }
  return part;
}

absl::StatusOr<LabeledShape> AddChimney(const CompartmentsPlan& p, const LabeledShape& part) {
  const shell_blocks::ShellDims& d = p.dims;
  const Chimney& c = p.chimney;
  const double t = d.thickness, h = d.height;
  const double tan_p = std::tan(p.partition_draft_rad);
  // Outside: narrows going up (negative draft), half extents c.half_* at the rim.
  shell_blocks::Plan outside;
  outside.half_x = c.half_x + h * tan_p;
  outside.half_y = c.half_y + h * tan_p;
  outside.draft_rad = -p.partition_draft_rad;
  outside.corner_radius = c.corner_radius;
  const FaceRole top =
      p.chimney_tied
          ? Role(FaceType::kTransition, "chimney top: one face with the rim (partitions tie it)")
          : Role(FaceType::kInnerProtrusion,
                 "chimney top: a ring on no parting line, a protrusion's top (4.3.4)");
  absl::StatusOr<LabeledShape> body =
      shell_blocks::Block(outside, 0, 0.5 * t, h, 0, [&](BlockFace f) {
        if (f == BlockFace::kTop) return top;
        return Role(FaceType::kInnerProtrusion,
                    shell_blocks::SideOrigin(
                        absl::StrCat(kChimneyOrigin,
                                     ": a tube on the floor, inner face behind it (4.3.4)"),
                        f));
      });
  if (!body.ok()) return body.status();
  body = Moved(*body, c.cx, c.cy);
  if (!body.ok()) return body.status();
  absl::StatusOr<LabeledShape> out = Fuse(part, *body);
  if (!out.ok()) return out.status();
  // The window: widens going up, half extents c.half_* - wall at the rim, through the
  // floor and the outer bottom in the same cut (each lining face spans the full height).
  shell_blocks::Plan window;
  window.half_x = c.half_x - c.wall - h * tan_p;
  window.half_y = c.half_y - c.wall - h * tan_p;
  window.draft_rad = p.partition_draft_rad;
  window.corner_radius = std::max(0.0, c.corner_radius - c.wall);
  const FaceRole outside_role = Role(FaceType::kOuterBottom, "window tool cap (outside the part)");
  const bool lining_large = p.ChimneyWindowIsLarge();
  absl::StatusOr<LabeledShape> tool =
      shell_blocks::Block(window, 0, -1, h + 1, 0, [&](BlockFace f) {
        if (f == BlockFace::kTop || f == BlockFace::kBottom) return outside_role;
        return lining_large
                   ? Role(FaceType::kTransition,
                          shell_blocks::SideOrigin(
                              absl::StrCat(kChimneyLiningOrigin,
                                           ": a through opening above l_max (4.1.5 (c), "
                                           "families_openings.h)"),
                              f))
                   : Role(FaceType::kThroughHole,
                          shell_blocks::SideOrigin(
                              absl::StrCat(kChimneyLiningOrigin,
                                           ": a through hole below l_max (3)"),
                              f));
      });
  if (!tool.ok()) return tool.status();
  tool = Moved(*tool, c.cx, c.cy);
  if (!tool.ok()) return tool.status();
  return Cut(*out, *tool);
}

absl::StatusOr<LabeledShape> BuildTray(const CompartmentsPlan& p) {
  const shell_blocks::ShellDims& d = p.dims;
  absl::StatusOr<LabeledShape> part = shell_blocks::OuterBody(d, d.height, RimRole());
  if (!part.ok()) return part.status();
  absl::StatusOr<LabeledShape> cavity =
      shell_blocks::Cavity(d, d.thickness, std::max(0.0, d.bottom_radius - d.thickness));
  if (!cavity.ok()) return cavity.status();
  part = Cut(*part, *cavity);
  if (!part.ok()) return part.status();
  part = FuseWalls(p, *part);
  if (!part.ok()) return part.status();
  if (p.has_chimney) {
    part = AddChimney(p, *part);
    if (!part.ok()) return part.status();
  }
  // Partition tops and the rim lie in one plane: one face, as CAD makes it.
  part = Unify(*part);
  if (!part.ok()) return part.status();
  // Fillets by chance; OCCT may fail to blend where many of them meet: then the part
  // keeps its sharp edges (deterministic for the same input).
  if (p.foot_fillet > shell_blocks::kMinRadius) {
    absl::StatusOr<LabeledShape> feet = shell_blocks::FilletSelected(
        *part,
        [](const FaceRole& a, const FaceRole& b) {
          return !a.fillet && !b.fillet &&
                 (absl::StartsWith(a.origin, kPartitionOrigin) ||
                  absl::StartsWith(a.origin, kRibOrigin)) &&
                 shell_blocks::OriginIs(b, "inner bottom");
        },
        p.foot_fillet);
    if (feet.ok()) part = *std::move(feet);
  }
  if (p.rim_inner_fillet > shell_blocks::kMinRadius) {
    absl::StatusOr<LabeledShape> rim = shell_blocks::FilletSelected(
        *part,
        [](const FaceRole& a, const FaceRole& b) {
          return !a.fillet && shell_blocks::Accepts(a, FaceType::kTransition) && !b.fillet &&
                 shell_blocks::Accepts(b, FaceType::kInnerWall);
        },
        p.rim_inner_fillet);
    if (rim.ok()) part = *std::move(rim);
  }
  return part;
}

// Variant 2 (header): a slotted rectangular tube on a foot collar, open at both ends.
absl::StatusOr<LabeledShape> BuildSlottedTube(const CompartmentsPlan& p) {
  const SlottedTube& tb = p.tube;
  const double t = tb.thickness;
  const FaceRole far_end = Role(
      FaceType::kOuterBottom,
      "collar underside and far end (-Z): the base, faces away from the opening (4.4.1)");
  // The tube starts inside the collar (its foot face is buried).
  absl::StatusOr<LabeledShape> part = shell_blocks::Block(
      tb.tube, 0, 0.5 * tb.collar_thickness, tb.height, 0, [&](BlockFace f) {
        if (f == BlockFace::kTop) return RimRole();
        if (f == BlockFace::kBottom) return far_end;
        return Role(FaceType::kOuterWall, shell_blocks::SideOrigin("tube outside", f));
      });
  if (!part.ok()) return part.status();
  absl::StatusOr<LabeledShape> collar = shell_blocks::Block(
      tb.collar, 0, 0, tb.collar_thickness, 0, [&](BlockFace f) {
        switch (f) {
          case BlockFace::kBottom: return far_end;
          case BlockFace::kTop:
            return Role(FaceType::kOuterWall,
                        "collar top: outer, Region I, sees the sky (4.4.1); no flange (4.4.3.3)");
          default: return Role(FaceType::kOuterWall, shell_blocks::SideOrigin("collar rim", f));
        }
      });
  if (!collar.ok()) return collar.status();
  part = Fuse(*part, *collar);
  if (!part.ok()) return part.status();
  // The bore through tube and collar in one cut.
  const FaceRole air = Role(FaceType::kTransition, "bore tool cap (outside the part)");
  absl::StatusOr<LabeledShape> bore =
      shell_blocks::Block(tb.tube, t, -1, tb.height + 1, 0, [&](BlockFace f) {
        if (f == BlockFace::kTop || f == BlockFace::kBottom) return air;
        return Role(FaceType::kInnerWall,
                    shell_blocks::SideOrigin("bore wall (the cavity of a sleeve)", f));
      });
  if (!bore.ok()) return bore.status();
  part = Cut(*part, *bore);
  if (!part.ok()) return part.status();
  // The slit: a box from inside the bore out past the collar's rim at +X, full height.
  const double half = 0.5 * tb.slit_width;
  const double bore_x = shell_blocks::HalfExtentAt(tb.tube.half_x, tb.tube, t, 0);
  const double out_x = tb.collar.half_x + tb.height;
  absl::StatusOr<LabeledShape> slit;
  try {
    BRepPrimAPI_MakeBox make(gp_Pnt(bore_x - 1.0, -half, -1), gp_Pnt(out_x, half, tb.height + 1));
    make.Build();
    const TopoDS_Face y_neg = make.LeftFace(), y_pos = make.RightFace();
    slit = LabelShape(make.Shape(), [&](const TopoDS_Face& f) -> std::optional<FaceRole> {
      if (f.IsSame(y_neg) || f.IsSame(y_pos)) {
        return Role(FaceType::kTransition,
                    absl::StrCat(kSlitOrigin,
                                 ": crosses the shell from the bore to the outside, full height "
                                 "(3; a notch's side, families_rim_details.cc)"));
      }
      return air;
    });
  } catch (const Standard_Failure& e) {
    return absl::InternalError(absl::StrCat("slit: ", OcctMessage(e)));
  }
  if (!slit.ok()) return slit.status();
  return Cut(*part, *slit);
}

}  // namespace

absl::StatusOr<LabeledPart> BuildCompartments(int variant, uint32_t seed) {
  const CompartmentsPlan plan = PlanCompartments(variant, seed);
  absl::StatusOr<LabeledShape> shape = plan.has_tube ? BuildSlottedTube(plan) : BuildTray(plan);
  if (!shape.ok()) return Named(shape.status(), variant);
  // A simple rim (partition tops are part of it); no sunken bottom, no outer features
  // dividing the walls: NON_CONCAVE both.
  return FinishPart("compartments", variant, seed, *shape, PartTypes{});
}

}  // namespace shellseg::gen
