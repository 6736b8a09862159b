// Family sloped_floor (families_sloped_floor.h): a drafted block cut by an inclined plane,
// hollowed with MakeThickSolid, vertical bosses and horizontal-topped ribs on the sloped
// floor, holes drilled along +Z through it.
#include "tests/gen/families_sloped_floor.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <BRepCheck_Analyzer.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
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

using shell_blocks::Accepts;
using shell_blocks::BlockFace;
using shell_blocks::ShellDims;

std::string SlopedRibName(int index) { return absl::StrCat("sloped-floor rib ", index); }
std::string SlopedBossName(int index) { return absl::StrCat("sloped-floor boss ", index); }
std::string SlopedHoleName(int index) { return absl::StrCat("sloped-floor hole ", index); }

double SlopedFloorPlan::OuterZ(double x, double y) const {
  return z0 + (dir_x * x + dir_y * y) * std::tan(slope_rad);
}
double SlopedFloorPlan::InnerZ(double x, double y) const {
  return OuterZ(x, y) + dims.thickness / std::cos(slope_rad);
}
double SlopedFloorPlan::FlatHalfX() const {
  const double t = dims.thickness;
  return shell_blocks::HalfExtentAt(dims.plan.half_x, dims.plan, t, 0) -
         std::max(0.0, dims.bottom_radius - t) - 0.5;
}
double SlopedFloorPlan::FlatHalfY() const {
  const double t = dims.thickness;
  return shell_blocks::HalfExtentAt(dims.plan.half_y, dims.plan, t, 0) -
         std::max(0.0, dims.bottom_radius - t) - 0.5;
}
int SlopedFloorPlan::ExpectedGroups() const {
  return static_cast<int>(ribs.size() + bosses.size());  // ribs are parallel, apart
}

SlopedFloorPlan PlanSlopedFloor(int variant, uint32_t seed) {
  Rng rng("sloped_floor", variant, seed);
  const int v = variant % 4;
  SlopedFloorPlan p;
  ShellDims& d = p.dims;
  d.thickness = rng.Uniform(1.6, 3.0);
  const double t = d.thickness;
  d.plan.half_x = rng.Uniform(40, 70);
  d.plan.half_y = rng.Uniform(30, std::min(48.0, d.plan.half_x));
  d.plan.draft_rad = rng.Uniform(1, 4) * M_PI / 180;
  d.plan.corner_radius = rng.Uniform(t + 1.5, t + 6);
  d.bottom_radius = rng.Uniform(t + 0.8, t + 4);
  p.slope_rad = (v == 1 ? rng.Uniform(5, 8) : rng.Uniform(3, 6.5)) * M_PI / 180;
  const int sign = rng.Chance(0.5) ? 1 : -1;
  if (v == 0 || v == 1) {
    p.dir_x = sign;
    p.dir_y = 0;
  } else if (v == 2) {
    p.dir_x = 0;
    p.dir_y = sign;
  } else {
    const double a = rng.Uniform(0.25, 0.75) * M_PI / 2;
    p.dir_x = sign * std::cos(a);
    p.dir_y = (rng.Chance(0.5) ? 1 : -1) * std::sin(a);
  }
  // The lowest point of the outer bottom at z = 0; the shallow end at least 14 deep.
  const double reach = std::abs(p.dir_x) * d.plan.half_x + std::abs(p.dir_y) * d.plan.half_y;
  p.z0 = reach * std::tan(p.slope_rad);
  d.height = 2 * p.z0 + rng.Uniform(16, 30);
  if (v == 2 || (v == 3 && rng.Chance(0.5))) p.rim_fillet = rng.Uniform(0.3, 0.45) * t;
  if (v == 1 || (v == 3 && rng.Chance(0.5))) p.root_fillet = rng.Uniform(0.4, 0.9);

  const double fx = p.FlatHalfX(), fy = p.FlatHalfY(), H = d.height;
  // Highest inner floor point over a segment / disk (the plane is linear).
  auto floor_max = [&](double x0, double y0, double x1, double y1) {
    return std::max(p.InnerZ(x0, y0), p.InnerZ(x1, y1));
  };
  // Ribs: parallel, in the middle of the part; along X (y = offset) only on variant 1
  // (down the slope) and by chance on 3, else along Y (x = offset).
  const bool along_x = v == 1 || (v == 3 && rng.Chance(0.5));
  const int n_ribs = v == 1 ? 1 : v == 3 ? rng.UniformInt(0, 2) : 2;
  double band0 = 0.15 * fx;  // bosses and holes at |x| in [band0, fx]
  for (int i = 0; i < n_ribs; ++i) {
    SlopedRib r;
    r.along_x = along_x;
    r.thickness = rng.Uniform(0.6, 0.9) * t + 0.4;
    if (along_x) {
      r.offset = n_ribs == 1 ? 0 : (i == 0 ? -1 : 1) * 0.15 * fy;
      const double top = floor_max(-fx, r.offset, fx, r.offset);
      r.top_z = rng.Uniform(std::min(top + 4, H - 4), H - 3);
    } else {
      r.offset = (n_ribs == 1 ? 0 : (i == 0 ? -1 : 1) * rng.Uniform(0.1, 0.18) * fx);
      const double top = floor_max(r.offset, -fy, r.offset, fy);
      r.top_z = rng.Uniform(std::min(top + 4, H - 4), H - 3);
    }
    p.ribs.push_back(r);
  }
  double rib_x = 0;
  for (const SlopedRib& r : p.ribs) {
    if (!r.along_x) rib_x = std::max(rib_x, std::abs(r.offset) + r.thickness / 2);
  }
  if (!p.ribs.empty() && !along_x) band0 = rib_x + 8;
  const double band_x = (band0 + fx) / 2;
  // Bosses at y = +-0.62 fy (clear of ribs along X at |y| <= 0.15 fy), holes at y = 0
  // (only when no rib runs along X).
  for (int side = -1; side <= 1; side += 2) {
    for (int k = -1; k <= 1; k += 2) {
      SlopedBoss b;
      b.x = side * band_x;
      b.y = k * 0.62 * fy;
      b.radius = rng.Uniform(2.8, 4);
      const double foot = p.InnerZ(b.x, b.y) + b.radius * std::tan(p.slope_rad);
      b.top_z = rng.Uniform(std::min(foot + 5, H - 4), H - 3);
      b.hole_radius = rng.Uniform(0.9, 1.4);
      b.hole_depth = rng.Uniform(2.5, std::max(2.6, std::min(6.0, b.top_z - foot - 1.5)));
      if (v == 3 && rng.Chance(0.3)) continue;
      p.bosses.push_back(b);
    }
    if (along_x || v == 1 || (v == 3 && rng.Chance(0.3))) continue;
    SlopedHole h;
    h.x = side * band_x;
    h.y = 0;
    h.radius = rng.Uniform(1.8, 3);
    p.holes.push_back(h);
  }
  return p;
}

namespace {

absl::Status Named(const absl::Status& s, int variant) {
  return absl::Status(s.code(), absl::StrCat("sloped_floor-", variant, ": ", s.message()));
}

bool HasPrefix(const FaceRole& r, absl::string_view prefix) {
  return absl::StartsWith(r.origin, prefix);
}

// Everything below the plane of the floor raised by `lift` along its normal: a big box
// whose top face (role `cut_face`) becomes that plane, its other faces `other`.
absl::StatusOr<LabeledShape> BelowPlane(const SlopedFloorPlan& p, double lift,
                                        const FaceRole& cut_face, const FaceRole& other) {
  const double big = 4 * (p.dims.plan.half_x + p.dims.plan.half_y + p.dims.height);
  absl::StatusOr<LabeledShape> box;
  try {
    BRepPrimAPI_MakeBox make(gp_Pnt(-big, -big, -big), gp_Pnt(big, big, 0));
    make.Build();
    const TopoDS_Face top = make.TopFace();
    box = LabelShape(make.Shape(), [&](const TopoDS_Face& f) -> std::optional<FaceRole> {
      return f.IsSame(top) ? cut_face : other;
    });
  } catch (const Standard_Failure& e) {
    return absl::InternalError(absl::StrCat("slope tool: ", OcctMessage(e)));
  }
  if (!box.ok()) return box.status();
  // Rotating about (dir_y, -dir_x, 0) by the slope turns +Z into the floor's normal
  // (-dir_x sin, -dir_y sin, cos): the plane rises along (dir_x, dir_y).
  gp_Trsf rot, move;
  rot.SetRotation(gp_Ax1(gp_Pnt(0, 0, 0), gp_Dir(p.dir_y, -p.dir_x, 0)), p.slope_rad);
  move.SetTranslation(gp_Vec(0, 0, p.z0 + lift / std::cos(p.slope_rad)));
  return Transform(*box, move * rot);
}

// The outer skin (inset 0) or the mid-surface solid (inset t/2): the drafted block inset
// by `inset` cut by the floor plane lifted by `inset`, its bottom loop rounded with
// bottom_radius - inset.
absl::StatusOr<LabeledShape> SlopedBlock(const SlopedFloorPlan& p, double inset, double z1,
                                         const FaceRole& wall, const FaceRole& bottom,
                                         const FaceRole& top) {
  const FaceRole away = Role(FaceType::kTransition, "slope tool (outside the part)");
  // Sharp block first; corners and bottom loop are rounded in one fillet after the cut
  // (as shell_blocks::Block does: OCCT then blends the corners with faces that survive
  // the STEP round trip).
  shell_blocks::Plan sharp = p.dims.plan;
  sharp.corner_radius = inset;
  absl::StatusOr<LabeledShape> block =
      shell_blocks::Block(sharp, inset, -2, z1, 0, [&](BlockFace f) {
        switch (f) {
          case BlockFace::kBottom: return away;
          case BlockFace::kTop: return top;
          default: {
            FaceRole r = wall;
            r.origin = shell_blocks::SideOrigin(wall.origin, f);
            return r;
          }
        }
      });
  if (!block.ok()) return block.status();
  absl::StatusOr<LabeledShape> below = BelowPlane(p, inset, bottom, away);
  if (!below.ok()) return below.status();
  block = Cut(*block, *below);
  if (!block.ok()) return block.status();
  std::vector<FilletEdge> fillets;
  for (const TopoDS_Edge& e : EdgesWhere(*block, [](const FaceRole& a, const FaceRole& b) {
         return a.origin != b.origin && shell_blocks::IsBlockSide(a) &&
                shell_blocks::IsBlockSide(b);
       })) {
    fillets.push_back({e, p.dims.plan.corner_radius - inset});
  }
  for (const TopoDS_Edge& e : EdgesWhere(*block, [&](const FaceRole& a, const FaceRole& b) {
         return a.origin == bottom.origin && shell_blocks::IsBlockSide(b);
       })) {
    fillets.push_back({e, p.dims.bottom_radius - inset});
  }
  return FilletEdges(*block, fillets);
}

absl::StatusOr<LabeledShape> BuildShape(const SlopedFloorPlan& p) {
  const ShellDims& d = p.dims;
  const double t = d.thickness;
  absl::StatusOr<LabeledShape> blank =
      SlopedBlock(p, 0, d.height, Role(FaceType::kOuterWall, "outer wall"),
                  Role(FaceType::kOuterBottom,
                       absl::StrCat(kSlopedOuterBottom, " (4.4.1 Region II)")),
                  Role(FaceType::kTransition, "rim"));
  if (!blank.ok()) return blank.status();
  absl::StatusOr<LabeledShape> part = ThickSolid(
      *blank, blank->FacesWith(FaceType::kTransition), -t, InnerTwinRole, SimpleRimRole);
  if (!part.ok() || !part->Validate("sloped shell").ok() ||
      !BRepCheck_Analyzer(part->shape).IsValid()) {
    absl::StatusOr<LabeledShape> cavity =
        SlopedBlock(p, t, d.height + 5, Role(FaceType::kInnerWall, "inner wall"),
                    Role(FaceType::kInnerBottom,
                         "sloped inner bottom (small inclination, 4.3.2 (1))"),
                    Role(FaceType::kTransition, "cavity cap (outside the part)"));
    if (!cavity.ok()) return cavity.status();
    part = Cut(*blank, *cavity);
    if (!part.ok()) return part.status();
  }
  if (p.rim_fillet > 0) {
    part = shell_blocks::FilletRimInside(*part, p.rim_fillet);
    if (!part.ok()) return part.status();
  }

  const FaceRole buried = Role(FaceType::kInnerProtrusion, "root (buried in the shell)");
  absl::StatusOr<LabeledShape> mid = SlopedBlock(p, t / 2, d.height + 5, buried, buried, buried);
  if (!mid.ok()) return mid.status();
  const double far = d.plan.half_x + d.plan.half_y + 10;
  std::vector<LabeledShape> inside;
  try {
    for (size_t i = 0; i < p.ribs.size(); ++i) {
      const SlopedRib& r = p.ribs[i];
      const double h = r.thickness / 2;
      const TopoDS_Shape box =
          r.along_x ? BRepPrimAPI_MakeBox(gp_Pnt(-far, r.offset - h, -2),
                                          gp_Pnt(far, r.offset + h, r.top_z))
                          .Shape()
                    : BRepPrimAPI_MakeBox(gp_Pnt(r.offset - h, -far, -2),
                                          gp_Pnt(r.offset + h, far, r.top_z))
                          .Shape();
      absl::StatusOr<LabeledShape> rib = LabelAll(
          box, Role(FaceType::kInnerProtrusion,
                    absl::StrCat(SlopedRibName(static_cast<int>(i)),
                                 r.along_x ? " (down the slope)" : " (across the slope)",
                                 ": wall to wall, horizontal top (inner protrusion, 4.3.4)")));
      if (!rib.ok()) return rib.status();
      rib = Common(*rib, *mid);
      if (!rib.ok()) return rib.status();
      inside.push_back(*std::move(rib));
    }
    for (size_t i = 0; i < p.bosses.size(); ++i) {
      const SlopedBoss& b = p.bosses[i];
      absl::StatusOr<LabeledShape> boss = LabelAll(
          BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(b.x, b.y, -2), gp_Dir(0, 0, 1)), b.radius,
                                   b.top_z + 2)
              .Shape(),
          Role(FaceType::kInnerProtrusion,
               absl::StrCat(SlopedBossName(static_cast<int>(i)),
                            ": vertical boss on the sloped floor (inner protrusion, 4.3.4)")));
      if (!boss.ok()) return boss.status();
      boss = Common(*boss, *mid);
      if (!boss.ok()) return boss.status();
      inside.push_back(*std::move(boss));
    }
  } catch (const Standard_Failure& e) {
    return absl::InternalError(absl::StrCat("features: ", OcctMessage(e)));
  }
  if (!inside.empty()) {
    part = Fuse(*part, MakeCompound(inside));
    if (!part.ok()) return part.status();
  }
  if (p.root_fillet > 0) {
    part = shell_blocks::FilletSelected(
        *part,
        [](const FaceRole& a, const FaceRole& b) {
          return !a.fillet &&
                 (HasPrefix(a, "sloped-floor rib") || HasPrefix(a, "sloped-floor boss")) &&
                 (Accepts(b, FaceType::kInnerBottom) || Accepts(b, FaceType::kInnerWall));
        },
        p.root_fillet);
    if (!part.ok()) return part.status();
  }
  std::vector<LabeledShape> cuts;
  try {
    for (size_t i = 0; i < p.bosses.size(); ++i) {
      const SlopedBoss& b = p.bosses[i];
      absl::StatusOr<LabeledShape> hole = LabelAll(
          BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(b.x, b.y, b.top_z - b.hole_depth),
                                          gp_Dir(0, 0, 1)),
                                   b.hole_radius, b.hole_depth + 1)
              .Shape(),
          Role(FaceType::kInnerProtrusion,
               absl::StrCat(SlopedBossName(static_cast<int>(i)),
                            " screw hole (blind hole in the boss, 4.3.4 (1))")));
      if (!hole.ok()) return hole.status();
      cuts.push_back(*std::move(hole));
    }
    for (size_t i = 0; i < p.holes.size(); ++i) {
      const SlopedHole& h = p.holes[i];
      const double top = p.InnerZ(h.x, h.y) + h.radius * std::tan(p.slope_rad) + 1;
      absl::StatusOr<LabeledShape> hole = LabelAll(
          BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(h.x, h.y, -2), gp_Dir(0, 0, 1)), h.radius,
                                   top + 2)
              .Shape(),
          Role(FaceType::kThroughHole,
               absl::StrCat(SlopedHoleName(static_cast<int>(i)),
                            ": drilled along +Z through the sloped bottom (paper 3, holes)")));
      if (!hole.ok()) return hole.status();
      cuts.push_back(*std::move(hole));
    }
  } catch (const Standard_Failure& e) {
    return absl::InternalError(absl::StrCat("holes: ", OcctMessage(e)));
  }
  if (!cuts.empty()) {
    part = Cut(*part, MakeCompound(cuts));
    if (!part.ok()) return part.status();
  }
  return part;
}

}  // namespace

absl::StatusOr<LabeledPart> BuildSlopedFloor(int variant, uint32_t seed) {
  const SlopedFloorPlan plan = PlanSlopedFloor(variant, seed);
  absl::StatusOr<LabeledShape> shape = BuildShape(plan);
  if (!shape.ok()) return Named(shape.status(), variant);
  // Few, separate features: NON_CONCAVE wall (3, Fig. 3b) and bottom (4.4.2); flat rim.
  return FinishPart("sloped_floor", variant, seed, *shape, PartTypes{});
}

}  // namespace shellseg::gen
