// Family battery_bay (families_battery_bay.h): a battery bay walled off by a low
// partition with spring-contact slots, hex-pocket standoffs and snap-fit windows on a
// block-kit shell (shell_blocks.h).
#include "tests/gen/families_battery_bay.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakePolygon.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRepPrimAPI_MakePrism.hxx>
#include <Standard_Failure.hxx>
#include <gp_Ax2.hxx>
#include <gp_Pln.hxx>

#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "tests/gen/families.h"
#include "tests/gen/labeled_shape.h"

namespace shellseg::gen {

using shell_blocks::BlockFace;
using shell_blocks::ShellDims;

std::string SpringSlotName(int index) { return absl::StrCat("spring slot ", index); }
std::string StandoffName(int index) { return absl::StrCat("hex standoff ", index); }
std::string WindowName(int index) { return absl::StrCat("snap window ", index); }

namespace {

// Inner skin half extents at height z.
double InnerHalf(double half, const ShellDims& d, double z) {
  return shell_blocks::HalfExtentAt(half, d.plan, d.thickness, z);
}

}  // namespace

BatteryBayPlan PlanBatteryBay(int variant, uint32_t seed) {
  Rng rng("battery_bay", variant, seed);
  BatteryBayPlan plan;
  ShellDims& d = plan.dims;
  d = shell_blocks::RandomShellDims(rng, 1.6, 3.0);
  d.plan.half_x = std::max(d.plan.half_x, 45.0);
  d.plan.half_y = std::max(d.plan.half_y, 28.0);
  d.height = std::max(d.height, 24.0);
  // Keep the blends below r_max and small against the bay (the fillet stage takes them).
  d.plan.corner_radius = std::min(d.plan.corner_radius, d.thickness + 5.0);
  d.bottom_radius = std::min(d.bottom_radius, d.thickness + 4.0);
  const double t = d.thickness;
  const int kind = variant % 4;
  plan.rim_inner_fillet = rng.Chance(0.5) ? rng.Uniform(0.2, 0.4) * t : 0;

  const double ihx = InnerHalf(d.plan.half_x, d, t), ihy = InnerHalf(d.plan.half_y, d, t);
  // Partition: the bay takes 30-42 % of the cavity's length.
  BayPartition& p = plan.partition;
  p.side = rng.Chance(0.5) ? 1 : -1;
  const double bay_length = rng.Uniform(0.30, 0.42) * 2 * ihx;
  p.x = p.side * (ihx - bay_length);
  p.thickness = rng.Uniform(1.2, 2.0);
  p.top_z = std::max(t + 9, d.height - t - rng.Uniform(3, 7));
  p.draft_rad = rng.Uniform(0.5, 1.5) * M_PI / 180;

  plan.has_divider = kind == 0 || kind == 2 || (kind == 3 && rng.Chance(0.5));
  std::vector<double> cells;  // y of the cells' centres
  if (plan.has_divider) {
    BayDivider& v = plan.divider;
    v.y = rng.Uniform(-0.15, 0.15) * ihy;
    v.thickness = rng.Uniform(1.0, 1.6);
    v.top_z = p.top_z - rng.Uniform(2, 4);
    v.draft_rad = rng.Uniform(0.5, 1.5) * M_PI / 180;
    cells = {(v.y - ihy) / 2, (v.y + ihy) / 2};
  } else {
    cells = {rng.Uniform(-0.3, 0.3) * ihy};
  }
  for (double y : cells) {
    SpringSlot s;
    s.y = y;
    s.width = rng.Uniform(1.0, 1.8);
    s.depth = rng.Uniform(3, std::min(6.0, p.top_z - t - 4));
    plan.slots.push_back(s);
  }

  // The main cavity: from the far end wall to the partition.
  const double main_far = -p.side * ihx, main_len = std::abs(p.x - main_far);
  const double xm = (p.x + main_far) / 2;
  if (kind != 1) {
    HexStandoff h;
    h.radius = rng.Uniform(3.0, 4.5);
    h.top_z = rng.Uniform(t + 6, std::max(t + 6, d.height - t - 4));
    h.hex_radius = rng.Uniform(0.5, 0.7) * h.radius;
    h.pocket_depth = rng.Uniform(2, std::min(4.0, h.top_z - t - 3));
    const double ys = rng.Uniform(0.3, 0.55) * ihy;
    h.x = xm + rng.Uniform(-0.15, 0.15) * main_len;
    for (double y : {-ys, ys}) {
      HexStandoff hi = h;
      hi.y = y;
      plan.standoffs.push_back(hi);
    }
  }
  if (kind != 0) {
    SnapWindow w;
    w.width = rng.Uniform(6, 12);
    w.height = rng.Uniform(2, 3.5);
    w.top_z = d.height - rng.Uniform(2.5, 4);
    std::vector<double> xs;
    if (kind == 3) {
      const double dx = rng.Uniform(0.15, 0.2) * main_len;
      xs = {xm - dx, xm + dx};
    } else {
      xs = {xm + rng.Uniform(-0.1, 0.1) * main_len};
    }
    for (double x : xs) {
      for (int side : {1, -1}) {
        SnapWindow wi = w;
        wi.side = side;
        wi.x = x;
        plan.windows.push_back(wi);
      }
    }
  }
  plan.foot_fillet = rng.Chance(0.5) ? rng.Uniform(0.3, 0.6) : 0;
  return plan;
}

namespace {

// A box from (x0, y0, 0) to (x1, y1, top) with the faces normal to X (normal_x) or to Y
// drafted about the top plane (thinner at the top), labeled `role`, clipped to `mid`.
absl::StatusOr<LabeledShape> DraftedBar(double x0, double y0, double x1, double y1,
                                        double top, bool normal_x, double draft_rad,
                                        const FaceRole& role, const LabeledShape& mid) {
  absl::StatusOr<LabeledShape> box;
  std::vector<TopoDS_Face> sides;
  try {
    BRepPrimAPI_MakeBox make(gp_Pnt(x0, y0, 0), gp_Pnt(x1, y1, top));
    make.Build();
    sides = normal_x ? std::vector<TopoDS_Face>{make.BackFace(), make.FrontFace()}
                     : std::vector<TopoDS_Face>{make.LeftFace(), make.RightFace()};
    box = LabelAll(make.Shape(), role);
  } catch (const Standard_Failure& e) {
    return absl::InternalError(absl::StrCat(role.origin, ": ", OcctMessage(e)));
  }
  if (!box.ok()) return box.status();
  // A positive angle about +Z leans the sides inwards going up (families_compartments.cc).
  box = Draft(*box, sides, gp_Dir(0, 0, 1), draft_rad,
              gp_Pln(gp_Pnt(0, 0, top), gp_Dir(0, 0, 1)));
  if (!box.ok()) return box.status();
  return Common(*box, mid);
}

absl::StatusOr<LabeledShape> BuildShape(const BatteryBayPlan& plan) {
  const ShellDims& d = plan.dims;
  const double t = d.thickness;
  absl::StatusOr<LabeledShape> part = shell_blocks::OuterBody(
      d, d.height, Role(FaceType::kTransition, "rim (simple transition, 4.2.4)"));
  if (!part.ok()) return part.status();
  absl::StatusOr<LabeledShape> cavity =
      shell_blocks::Cavity(d, t, std::max(0.0, d.bottom_radius - t));
  if (!cavity.ok()) return cavity.status();
  part = Cut(*part, *cavity);
  if (!part.ok()) return part.status();

  // Mid-surface solid: ribs and bosses clipped to it have their roots buried in the shell.
  absl::StatusOr<LabeledShape> mid = shell_blocks::Block(
      d.plan, t / 2, t / 2, d.height + 5, std::max(0.0, d.bottom_radius - t / 2),
      [](BlockFace f) {
        return Role(FaceType::kInnerProtrusion,
                    shell_blocks::SideOrigin("battery bay rib root (buried in the shell)", f));
      });
  if (!mid.ok()) return mid.status();
  const double far = d.plan.half_x + d.plan.half_y + 10;

  // Partition across the cavity (a rib lower than the rim: INNER_PROTRUSION, 4.3.4).
  const BayPartition& p = plan.partition;
  absl::StatusOr<LabeledShape> partition = DraftedBar(
      p.x - p.thickness / 2, -far, p.x + p.thickness / 2, far, p.top_z, /*normal_x=*/true,
      p.draft_rad,
      Role(FaceType::kInnerProtrusion,
           absl::StrCat(kBayPartitionName, ": rib lower than the rim across the cavity "
                                           "(inner protrusion, paper 3 / 4.3.4)")),
      *mid);
  if (!partition.ok()) return partition.status();
  part = Fuse(*part, *partition);
  if (!part.ok()) return part.status();
  if (plan.has_divider) {
    const BayDivider& v = plan.divider;
    const double x0 = p.side > 0 ? p.x : -far, x1 = p.side > 0 ? far : p.x;
    absl::StatusOr<LabeledShape> divider = DraftedBar(
        x0, v.y - v.thickness / 2, x1, v.y + v.thickness / 2, v.top_z, /*normal_x=*/false,
        v.draft_rad,
        Role(FaceType::kInnerProtrusion,
             absl::StrCat(kBayDividerName, ": low rib between the cells (inner protrusion, "
                                           "4.3.4; joins the partition's group)")),
        *mid);
    if (!divider.ok()) return divider.status();
    part = Fuse(*part, *divider);
    if (!part.ok()) return part.status();
  }

  // Standoffs (INNER_PROTRUSION, 4.3.4), pairwise disjoint: one fuse.
  std::vector<LabeledShape> bosses;
  try {
    for (size_t i = 0; i < plan.standoffs.size(); ++i) {
      const HexStandoff& h = plan.standoffs[i];
      absl::StatusOr<LabeledShape> body = LabelAll(
          BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(h.x, h.y, 0), gp_Dir(0, 0, 1)), h.radius,
                                   h.top_z)
              .Shape(),
          Role(FaceType::kInnerProtrusion,
               absl::StrCat(StandoffName(static_cast<int>(i)),
                            ": boss on the floor (inner protrusion, 4.3.4)")));
      if (!body.ok()) return body.status();
      body = Common(*body, *mid);
      if (!body.ok()) return body.status();
      bosses.push_back(*std::move(body));
    }
  } catch (const Standard_Failure& e) {
    return absl::InternalError(absl::StrCat("standoffs: ", OcctMessage(e)));
  }
  if (!bosses.empty()) {
    part = Fuse(*part, MakeCompound(bosses));
    if (!part.ok()) return part.status();
  }

  // Foot fillets on the floor (INNER_PROTRUSION, 4.3 intro: protrusion > bottom): if OCCT
  // cannot build them the part goes on without (same input, same outcome).
  {
    absl::StatusOr<LabeledShape> filleted = shell_blocks::FilletSelected(
        *part,
        [](const FaceRole& a, const FaceRole& b) {
          return !a.fillet &&
                 (absl::StartsWith(a.origin, "battery bay") ||
                  absl::StartsWith(a.origin, "hex standoff")) &&
                 shell_blocks::OriginIs(b, "inner bottom");
        },
        plan.foot_fillet);
    if (filleted.ok()) part = *std::move(filleted);
  }

  // Cuts: spring slots, hex pockets, snap windows.
  std::vector<LabeledShape> cuts;
  try {
    for (size_t i = 0; i < plan.slots.size(); ++i) {
      const SpringSlot& s = plan.slots[i];
      // Through the partition's thickness (wider at the slot's floor: the draft).
      const double half = p.thickness / 2 + 1.0;
      absl::StatusOr<LabeledShape> slot = LabelAll(
          BRepPrimAPI_MakeBox(gp_Pnt(p.x - half, s.y - s.width / 2, p.top_z - s.depth),
                              gp_Pnt(p.x + half, s.y + s.width / 2, p.top_z + 1))
              .Shape(),
          Role(FaceType::kInnerProtrusion,
               absl::StrCat(SpringSlotName(static_cast<int>(i)),
                            ": slit in the partition (a face of the rib, inner protrusion, "
                            "4.3.4 (1))")));
      if (!slot.ok()) return slot.status();
      cuts.push_back(*std::move(slot));
    }
    for (size_t i = 0; i < plan.standoffs.size(); ++i) {
      const HexStandoff& h = plan.standoffs[i];
      const double z0 = h.top_z - h.pocket_depth;
      BRepBuilderAPI_MakePolygon hex;
      for (int k = 0; k < 6; ++k) {
        const double a = k * M_PI / 3;
        hex.Add(gp_Pnt(h.x + h.hex_radius * std::cos(a), h.y + h.hex_radius * std::sin(a), z0));
      }
      hex.Close();
      BRepBuilderAPI_MakeFace face(hex.Wire(), /*OnlyPlane=*/true);
      absl::StatusOr<LabeledShape> pocket = LabelAll(
          BRepPrimAPI_MakePrism(face.Face(), gp_Vec(0, 0, h.pocket_depth + 1)).Shape(),
          Role(FaceType::kInnerProtrusion,
               absl::StrCat(StandoffName(static_cast<int>(i)),
                            " hex pocket: blind nut pocket in the boss top (inner protrusion, "
                            "4.3.4 (1), as a boss's blind hole)")));
      if (!pocket.ok()) return pocket.status();
      cuts.push_back(*std::move(pocket));
    }
    for (size_t i = 0; i < plan.windows.size(); ++i) {
      const SnapWindow& w = plan.windows[i];
      const double z0 = w.top_z - w.height;
      const double in = InnerHalf(d.plan.half_y, d, w.top_z) - 1.0;
      const double out = shell_blocks::HalfExtentAt(d.plan.half_y, d.plan, 0, w.top_z) + 1.0;
      const double y0 = w.side > 0 ? in : -out, y1 = w.side > 0 ? out : -in;
      absl::StatusOr<LabeledShape> win = LabelAll(
          BRepPrimAPI_MakeBox(gp_Pnt(w.x - w.width / 2, y0, z0),
                              gp_Pnt(w.x + w.width / 2, y1, w.top_z))
              .Shape(),
          Role(FaceType::kThroughHole,
               absl::StrCat(WindowName(static_cast<int>(i)),
                            ": rectangular opening through the wall below l_max (through "
                            "hole, paper 3 holes)")));
      if (!win.ok()) return win.status();
      cuts.push_back(*std::move(win));
    }
  } catch (const Standard_Failure& e) {
    return absl::InternalError(absl::StrCat("cuts: ", OcctMessage(e)));
  }
  if (!cuts.empty()) {
    part = Cut(*part, MakeCompound(cuts));
    if (!part.ok()) return part.status();
  }

  // Rim fillet on the cavity side (TRANSITION, 4.2.4).
  return shell_blocks::FilletRimInside(*part, plan.rim_inner_fillet);
}

}  // namespace

absl::StatusOr<LabeledPart> BuildBatteryBay(int variant, uint32_t seed) {
  const BatteryBayPlan plan = PlanBatteryBay(variant, seed);
  absl::StatusOr<LabeledShape> shape = BuildShape(plan);
  if (!shape.ok()) {
    return absl::Status(shape.status().code(),
                        absl::StrCat("battery_bay-", variant, ": ", shape.status().message()));
  }
  // Few, separate features: NON_CONCAVE wall (3, Fig. 3b) and bottom (4.4.2).
  return FinishPart("battery_bay", variant, seed, *shape, PartTypes{});
}

}  // namespace shellseg::gen
