// Family housing_details (families_housing_details.h): mounting ears, hinge knuckles, a
// cable gland boss and PCB card guides on a block-kit shell (shell_blocks.h), some
// variants with blends larger than r_max.
#include "tests/gen/families_housing_details.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include <BRepBuilderAPI_MakeEdge.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakePolygon.hxx>
#include <BRepBuilderAPI_MakeWire.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRepPrimAPI_MakePrism.hxx>
#include <GC_MakeArcOfCircle.hxx>
#include <GC_MakeSegment.hxx>
#include <Standard_Failure.hxx>
#include <gp_Ax2.hxx>
#include <gp_Pln.hxx>

#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/string_view.h"
#include "tests/gen/families.h"
#include "tests/gen/labeled_shape.h"

namespace shellseg::gen {

using shell_blocks::BlockFace;
using shell_blocks::ShellDims;

int HousingDetailsPlan::ExpectedGroups() const {
  return static_cast<int>(ears.size() + knuckles.size() + glands.size() + 2 * guides.size());
}

std::string EarName(int index) { return absl::StrCat("mounting ear ", index); }
std::string KnuckleName(int index) { return absl::StrCat("hinge knuckle ", index); }
std::string GlandName(int index) { return absl::StrCat("cable gland ", index); }
std::string RailName(int guide, int rail) {
  return absl::StrCat("card guide ", guide, " rail ", rail);
}

namespace {

// Outer skin of a side wall at height z, measured from the Z axis along its normal.
double WallAt(double half, const ShellDims& d, double z) {
  return shell_blocks::HalfExtentAt(half, d.plan, 0, z);
}
// Inside the cavity behind the wall at height z (1 mm in from the inner skin): tools that
// start there are cut back to the wall by the cavity, so the inner wall stays whole.
double BehindWall(double half, const ShellDims& d, double z) {
  return shell_blocks::HalfExtentAt(half, d.plan, d.thickness, z) - 1.0;
}

}  // namespace

HousingDetailsPlan PlanHousingDetails(int variant, uint32_t seed) {
  Rng rng("housing_details", variant, seed);
  HousingDetailsPlan plan;
  ShellDims& d = plan.dims;
  d = shell_blocks::RandomShellDims(rng, 1.6, 3.0);
  d.plan.half_x = std::max(d.plan.half_x, 45.0);
  d.plan.half_y = std::max(d.plan.half_y, 32.0);
  d.height = std::max(d.height, 30.0);
  const double t = d.thickness;
  const int kind = variant % 4;
  plan.large_blends = kind == 1 || kind == 2;
  if (plan.large_blends) {
    // Inner offsets (radius - t) above r_max = 6.5 mm.
    d.height = std::max(d.height, 36.0);
    d.plan.corner_radius = rng.Uniform(t + 7.0, t + std::min(12.0, d.plan.half_y / 3));
    d.bottom_radius = rng.Uniform(t + 7.0, t + std::min(10.0, d.height / 4));
  }
  plan.ear_root_fillet = rng.Chance(0.5) ? rng.Uniform(0.3, 0.8) : 0;
  plan.rail_foot_fillet = rng.Chance(0.5) ? rng.Uniform(0.3, 0.6) : 0;
  plan.rim_inner_fillet = rng.Chance(0.5) ? rng.Uniform(0.2, 0.4) * t : 0;
  const double corner = d.plan.corner_radius, bottom = d.bottom_radius;

  // Mounting ears on both X walls, all at one height (they mount on one plane).
  {
    const bool flush = kind == 1 || kind == 3;
    MountingEar e;
    e.width = rng.Uniform(8, 13);
    e.thickness = rng.Uniform(std::max(t, 2.0), 3.5);
    e.hole_radius = rng.Uniform(1.5, 2.3);
    e.reach = e.width / 2 + e.hole_radius + rng.Uniform(1.8, 3.5);
    e.gusset = !flush && (kind == 0 || rng.Chance(0.5));
    e.gusset_thickness = rng.Uniform(1.2, 2.0);
    e.gusset_drop = rng.Uniform(4, 8);
    e.gusset_reach = std::max(1.2, rng.Uniform(0.5, 0.9) * (e.reach - e.width / 2 - e.hole_radius - 0.8));
    if (flush) {
      e.z0 = 0;
    } else {
      double lo = bottom + 2 + (e.gusset ? e.gusset_drop : 0);
      const double hi = d.height - 5 - e.thickness;
      if (hi < lo) {
        e.gusset = false;
        lo = bottom + 2;
      }
      e.z0 = rng.Uniform(lo, std::max(lo, hi));
    }
    const double u_limit = d.plan.half_y - corner - 2 - e.width / 2;
    std::vector<double> us;
    if (rng.Chance(0.5) && u_limit > e.width / 2 + 3) {
      const double u = rng.Uniform(std::max(0.45 * u_limit, e.width / 2 + 3), u_limit);
      us = {-u, u};
    } else {
      us = {rng.Uniform(-0.5, 0.5) * std::max(0.0, u_limit)};
    }
    for (int side : {1, -1}) {
      for (double u : us) {
        MountingEar ear = e;
        ear.side = side;
        ear.u = u;
        plan.ears.push_back(ear);
      }
    }
  }

  // Hinge knuckles along one Y wall, just below the rim.
  int knuckle_side = rng.Chance(0.5) ? 1 : -1;
  if (kind != 0) {
    HingeKnuckle k;
    k.side = knuckle_side;
    k.radius = rng.Uniform(2.5, 4.0);
    k.pin_radius = rng.Uniform(1.0, std::min(1.6, k.radius - 1.3));
    k.offset = k.radius + rng.Uniform(0.2, 1.5);
    k.zc = d.height - 3 - k.radius - rng.Uniform(0, 4);
    const int count = rng.UniformInt(2, 3);
    double len = rng.Uniform(6, 12);
    const double x_limit = d.plan.half_x - corner - 3;
    len = std::min(len, 2 * x_limit / (2 * count - 1));
    const double total = (2 * count - 1) * len;
    for (int i = 0; i < count; ++i) {
      HingeKnuckle ki = k;
      ki.x0 = -total / 2 + 2 * i * len;
      ki.x1 = ki.x0 + len;
      plan.knuckles.push_back(ki);
    }
  }

  // A cable gland boss on the other Y wall.
  if (kind != 1) {
    GlandBoss g;
    g.side = -knuckle_side;
    g.radius = rng.Uniform(4.0, 6.5);
    g.bore_radius = rng.Uniform(2.0, g.radius - 1.6);
    g.length = rng.Uniform(4, 9);
    const double z_lo = bottom + 2 + g.radius, z_hi = d.height - 4 - g.radius;
    g.zc = rng.Uniform(z_lo, std::max(z_lo, z_hi));
    const double u_limit = d.plan.half_x - corner - 3 - g.radius;
    g.u = rng.Uniform(-0.7, 0.7) * u_limit;
    g.root_fillet = rng.Chance(0.5) ? rng.Uniform(0.3, 0.8) : 0;
    plan.glands.push_back(g);
  }

  // Card guides: opposite pairs on the inner X walls (one board slides in both).
  if (kind != 1) {
    CardGuide c;
    c.rail_thickness = rng.Uniform(1.0, 1.6);
    c.gap = rng.Uniform(1.6, 2.4);
    c.depth = rng.Uniform(2.0, 4.0);
    c.top_z = std::max(t + 8, d.height - t - rng.Uniform(2.5, 8));
    c.side_draft_rad = rng.Uniform(0.5, 1.0) * M_PI / 180;
    // Half width of a pair at its foot (the drafted sides widen downwards).
    const double pair_half = c.gap / 2 + c.rail_thickness + c.top_z * std::tan(c.side_draft_rad);
    const double inner_half_y = shell_blocks::HalfExtentAt(d.plan.half_y, d.plan, t, t);
    const double u_limit = inner_half_y - (corner - t) - 2 - pair_half;
    std::vector<double> us;
    if (rng.Chance(0.5) && u_limit > 2 * pair_half + 6) {
      const double u = rng.Uniform(std::max(0.4 * u_limit, pair_half + 3), u_limit);
      us = {-u, u};
    } else {
      us = {rng.Uniform(-0.6, 0.6) * std::max(0.0, u_limit)};
    }
    for (int side : {1, -1}) {
      for (double u : us) {
        CardGuide ci = c;
        ci.side = side;
        ci.u = u;
        plan.guides.push_back(ci);
      }
    }
  }
  return plan;
}

namespace {

// A slab with a straight root end and a half-round tip: in the plane of (n, s) through
// `base`, from `root` to `centre` along n (the tip's half circle is centred there),
// `half_width` either side along s, extruded `length` along `e`. Returns the prism; the
// face at `base` is make.FirstShape(), the far one make.LastShape().
TopoDS_Shape RoundTab(const gp_Pnt& base, const gp_Vec& n, const gp_Vec& s, const gp_Vec& e,
                      double root, double centre, double half_width, double length,
                      TopoDS_Shape* first, TopoDS_Shape* last) {
  const gp_Pnt p1 = base.Translated(n * root - s * half_width);
  const gp_Pnt p2 = base.Translated(n * centre - s * half_width);
  const gp_Pnt tip = base.Translated(n * (centre + half_width));
  const gp_Pnt p3 = base.Translated(n * centre + s * half_width);
  const gp_Pnt p4 = base.Translated(n * root + s * half_width);
  BRepBuilderAPI_MakeWire wire;
  wire.Add(BRepBuilderAPI_MakeEdge(GC_MakeSegment(p1, p2).Value()).Edge());
  wire.Add(BRepBuilderAPI_MakeEdge(GC_MakeArcOfCircle(p2, tip, p3).Value()).Edge());
  wire.Add(BRepBuilderAPI_MakeEdge(GC_MakeSegment(p3, p4).Value()).Edge());
  wire.Add(BRepBuilderAPI_MakeEdge(GC_MakeSegment(p4, p1).Value()).Edge());
  BRepBuilderAPI_MakeFace face(wire.Wire(), /*OnlyPlane=*/true);
  BRepPrimAPI_MakePrism prism(face.Face(), e * length);
  prism.Build();
  if (first != nullptr) *first = prism.FirstShape();
  if (last != nullptr) *last = prism.LastShape();
  return prism.Shape();
}

gp_Vec XWallNormal(int side) { return gp_Vec(side, 0, 0); }
gp_Vec YWallNormal(int side) { return gp_Vec(0, side, 0); }

absl::StatusOr<LabeledShape> EarTool(const MountingEar& e, int index, const ShellDims& d) {
  const std::string name = EarName(index);
  const FaceRole role = Role(
      FaceType::kOuterProtrusion,
      absl::StrCat(name, ": stands out of the outer wall below the rim (outer protrusion, "
                         "4.4.5.2; no flange: it meets no transition face, paper 3)"));
  const gp_Vec n = XWallNormal(e.side), s(0, 1, 0), up(0, 0, 1);
  const double centre = WallAt(d.plan.half_x, d, e.z0 + e.thickness) + e.reach - e.width / 2;
  absl::StatusOr<LabeledShape> ear;
  try {
    TopoDS_Shape underside;
    // A flush ear's root reaches under the bottom blend onto the flat outer bottom, so its
    // underside overlaps the bottom's plane (no notch is left under the blend).
    const double root =
        e.Flush() ? std::min(BehindWall(d.plan.half_x, d, 0),
                             WallAt(d.plan.half_x, d, 0) - d.bottom_radius - 1.5)
                  : BehindWall(d.plan.half_x, d, e.z0);
    const TopoDS_Shape tab = RoundTab(gp_Pnt(0, e.u, e.z0), n, s, up, root, centre,
                                      e.width / 2, e.thickness, &underside, nullptr);
    ear = LabelShape(tab, [&](const TopoDS_Face& f) -> std::optional<FaceRole> {
      // A flush ear's underside lies in the outer bottom's plane and becomes one face with
      // it (Unify below): the outer bottom.
      if (e.Flush() && f.IsSame(underside)) {
        return Role(FaceType::kOuterBottom, "outer bottom");
      }
      return role;
    });
    if (!ear.ok()) return ear.status();
    if (!e.gusset) return ear;
    // Gusset: a quadrilateral in the (n, z) plane, from behind the wall up into the ear,
    // its free edge from the wall gusset_drop below the ear out to gusset_reach under it.
    const double z_low = e.z0 - e.gusset_drop;
    const double behind = BehindWall(d.plan.half_x, d, z_low);
    const double in_skin = WallAt(d.plan.half_x, d, z_low) - 0.3;
    const double out = WallAt(d.plan.half_x, d, e.z0) + e.gusset_reach;
    const double u0 = e.u - e.gusset_thickness / 2;
    auto at = [&](double a, double z) { return gp_Pnt(e.side * a, u0, z); };
    BRepBuilderAPI_MakePolygon poly(at(behind, e.z0 + 0.5), at(behind, z_low),
                                    at(in_skin, z_low), at(out, e.z0 + 0.5), /*Close=*/true);
    BRepBuilderAPI_MakeFace face(poly.Wire(), /*OnlyPlane=*/true);
    const TopoDS_Shape gusset =
        BRepPrimAPI_MakePrism(face.Face(), gp_Vec(0, e.gusset_thickness, 0)).Shape();
    absl::StatusOr<LabeledShape> g = LabelAll(
        gusset, Role(FaceType::kOuterProtrusion,
                     absl::StrCat(name, " gusset: rib under the ear, on the outer wall "
                                        "(outer protrusion, 4.4.5.2)")));
    if (!g.ok()) return g.status();
    return Fuse(*ear, *g);
  } catch (const Standard_Failure& e2) {
    return absl::InternalError(absl::StrCat(name, ": ", OcctMessage(e2)));
  }
}

absl::StatusOr<LabeledShape> KnuckleTool(const HingeKnuckle& k, int index, const ShellDims& d) {
  const std::string name = KnuckleName(index);
  const FaceRole role =
      Role(FaceType::kOuterProtrusion,
           absl::StrCat(name, ": D-section bar on the outer wall (outer protrusion, 4.4.5.2)"));
  try {
    const double axis = WallAt(d.plan.half_y, d, k.zc) + k.offset;
    const TopoDS_Shape bar =
        RoundTab(gp_Pnt(k.x0, 0, k.zc), YWallNormal(k.side), gp_Vec(0, 0, 1), gp_Vec(1, 0, 0),
                 BehindWall(d.plan.half_y, d, k.zc - k.radius), axis, k.radius, k.x1 - k.x0,
                 nullptr, nullptr);
    return LabelAll(bar, role);
  } catch (const Standard_Failure& e) {
    return absl::InternalError(absl::StrCat(name, ": ", OcctMessage(e)));
  }
}

absl::StatusOr<LabeledShape> GlandTool(const GlandBoss& g, int index, const ShellDims& d) {
  const std::string name = GlandName(index);
  const FaceRole role =
      Role(FaceType::kOuterProtrusion,
           absl::StrCat(name, " boss: tube out of the outer wall (outer protrusion, 4.4.5.2)"));
  try {
    const double start = BehindWall(d.plan.half_y, d, g.zc - g.radius);
    const double end = WallAt(d.plan.half_y, d, g.zc + g.radius) + g.length;
    const gp_Dir n(YWallNormal(g.side));
    return LabelAll(BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(g.u, g.side * start, g.zc), n),
                                             g.radius, end - start)
                        .Shape(),
                    role);
  } catch (const Standard_Failure& e) {
    return absl::InternalError(absl::StrCat(name, ": ", OcctMessage(e)));
  }
}

// A card-guide rail: a box from its vertical front into and beyond the wall, sides
// drafted (thinner at the top), clipped to the shell's mid-surface solid `mid`.
absl::StatusOr<LabeledShape> RailTool(const CardGuide& c, int guide, int rail, const ShellDims& d,
                                      const LabeledShape& mid) {
  const std::string name = RailName(guide, rail);
  const FaceRole role =
      Role(FaceType::kInnerProtrusion,
           absl::StrCat(name, ": rail on the inner wall (inner protrusion, 4.3.4)"));
  const double t = d.thickness;
  const double front = shell_blocks::HalfExtentAt(d.plan.half_x, d.plan, t, t) - c.depth;
  const double far = WallAt(d.plan.half_x, d, d.height) + 5;
  const double offset = c.gap / 2 + c.rail_thickness / 2;
  const double y = c.u + (rail == 0 ? -offset : offset);
  absl::StatusOr<LabeledShape> box;
  std::vector<TopoDS_Face> sides;
  try {
    const double x0 = c.side > 0 ? front : -far, x1 = c.side > 0 ? far : -front;
    BRepPrimAPI_MakeBox make(gp_Pnt(x0, y - c.rail_thickness / 2, 0),
                             gp_Pnt(x1, y + c.rail_thickness / 2, c.top_z));
    make.Build();
    sides = {make.LeftFace(), make.RightFace()};  // the faces normal to Y
    box = LabelAll(make.Shape(), role);
  } catch (const Standard_Failure& e) {
    return absl::InternalError(absl::StrCat(name, ": ", OcctMessage(e)));
  }
  if (!box.ok()) return box.status();
  // A positive angle about +Z leans the sides inwards going up (see families_compartments).
  box = Draft(*box, sides, gp_Dir(0, 0, 1), c.side_draft_rad,
              gp_Pln(gp_Pnt(0, 0, c.top_z), gp_Dir(0, 0, 1)));
  if (!box.ok()) return box.status();
  return Common(*box, mid);
}

// A fillet the plan asks for by chance: if OCCT cannot build it, the part goes on
// without it (same input, same outcome: deterministic).
LabeledShape OptionalFillet(const LabeledShape& s, const shell_blocks::EdgePredicate& between,
                            double radius) {
  absl::StatusOr<LabeledShape> out = shell_blocks::FilletSelected(s, between, radius);
  return out.ok() ? *std::move(out) : s;
}

bool Starts(const FaceRole& r, absl::string_view prefix) {
  return !r.fillet && absl::StartsWith(r.origin, prefix);
}

absl::StatusOr<LabeledShape> Tool(const TopoDS_Shape& shape, const FaceRole& role) {
  return LabelAll(shape, role);
}

absl::StatusOr<LabeledShape> BuildShape(const HousingDetailsPlan& plan) {
  const ShellDims& d = plan.dims;
  const double t = d.thickness;
  absl::StatusOr<LabeledShape> part = shell_blocks::OuterBody(
      d, d.height, Role(FaceType::kTransition, "rim (simple transition, 4.2.4)"));
  if (!part.ok()) return part.status();

  // Outer features (pairwise disjoint: one fuse), before the cavity so their roots behind
  // the wall are cut away with it.
  std::vector<LabeledShape> outer;
  bool flush = false;
  for (size_t i = 0; i < plan.ears.size(); ++i) {
    absl::StatusOr<LabeledShape> e = EarTool(plan.ears[i], static_cast<int>(i), d);
    if (!e.ok()) return e.status();
    outer.push_back(*std::move(e));
    flush = flush || plan.ears[i].Flush();
  }
  for (size_t i = 0; i < plan.knuckles.size(); ++i) {
    absl::StatusOr<LabeledShape> k = KnuckleTool(plan.knuckles[i], static_cast<int>(i), d);
    if (!k.ok()) return k.status();
    outer.push_back(*std::move(k));
  }
  for (size_t i = 0; i < plan.glands.size(); ++i) {
    absl::StatusOr<LabeledShape> g = GlandTool(plan.glands[i], static_cast<int>(i), d);
    if (!g.ok()) return g.status();
    outer.push_back(*std::move(g));
  }
  if (!outer.empty()) {
    part = Fuse(*part, MakeCompound(outer));
    if (!part.ok()) return part.status();
  }
  if (flush) {
    // The flush ears' undersides and the outer bottom: one face (as CAD models it).
    part = Unify(*part);
    if (!part.ok()) return part.status();
  }
  // Root fillets of the ears (and gussets) and of the gland bosses on the wall
  // (OUTER_PROTRUSION, 4.4.5 (5), via BlendRoles).
  *part = OptionalFillet(
      *part,
      [](const FaceRole& a, const FaceRole& b) {
        return Starts(a, "mounting ear") && Starts(b, "outer wall");
      },
      plan.ear_root_fillet);
  for (size_t i = 0; i < plan.glands.size(); ++i) {
    const std::string name = GlandName(static_cast<int>(i));
    *part = OptionalFillet(
        *part,
        [&](const FaceRole& a, const FaceRole& b) {
          return Starts(a, name) && Starts(b, "outer wall");
        },
        plan.glands[i].root_fillet);
  }

  absl::StatusOr<LabeledShape> cavity =
      shell_blocks::Cavity(d, t, std::max(0.0, d.bottom_radius - t));
  if (!cavity.ok()) return cavity.status();
  part = Cut(*part, *cavity);
  if (!part.ok()) return part.status();

  // Card-guide rails, clipped to the mid-surface solid (roots buried in wall and floor).
  if (!plan.guides.empty()) {
    absl::StatusOr<LabeledShape> mid = shell_blocks::Block(
        d.plan, t / 2, t / 2, d.height + 5, std::max(0.0, d.bottom_radius - t / 2),
        [](BlockFace f) {
          // Side origins (kSideTag) and a bottom of its own, so Block rounds the mid solid
          // like the skins (concentric blends); these faces end up inside the shell.
          return Role(FaceType::kInnerProtrusion,
                      shell_blocks::SideOrigin("card guide rail (buried in the wall)", f));
        });
    if (!mid.ok()) return mid.status();
    std::vector<LabeledShape> rails;
    for (size_t g = 0; g < plan.guides.size(); ++g) {
      for (int r = 0; r < 2; ++r) {
        absl::StatusOr<LabeledShape> rail =
            RailTool(plan.guides[g], static_cast<int>(g), r, d, *mid);
        if (!rail.ok()) return rail.status();
        rails.push_back(*std::move(rail));
      }
    }
    part = Fuse(*part, MakeCompound(rails));
    if (!part.ok()) return part.status();
    // Foot fillets on the floor (INNER_PROTRUSION, 4.3 intro: protrusion > bottom).
    *part = OptionalFillet(
        *part,
        [](const FaceRole& a, const FaceRole& b) {
          return Starts(a, "card guide") && shell_blocks::OriginIs(b, "inner bottom");
        },
        plan.rail_foot_fillet);
  }

  // Holes: ear screw holes, knuckle pin bores, gland bores (THROUGH_HOLE, paper 3).
  std::vector<LabeledShape> holes;
  try {
    for (size_t i = 0; i < plan.ears.size(); ++i) {
      const MountingEar& e = plan.ears[i];
      const double centre =
          WallAt(d.plan.half_x, d, e.z0 + e.thickness) + e.reach - e.width / 2;
      absl::StatusOr<LabeledShape> h = Tool(
          BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(e.side * centre, e.u, e.z0 - 1), gp_Dir(0, 0, 1)),
                                   e.hole_radius, e.thickness + 2)
              .Shape(),
          Role(FaceType::kThroughHole,
               absl::StrCat(EarName(static_cast<int>(i)),
                            " screw hole: through hole below l_max (paper 3, holes)")));
      if (!h.ok()) return h.status();
      holes.push_back(*std::move(h));
    }
    for (size_t i = 0; i < plan.knuckles.size(); ++i) {
      const HingeKnuckle& k = plan.knuckles[i];
      const double axis = WallAt(d.plan.half_y, d, k.zc) + k.offset;
      absl::StatusOr<LabeledShape> h = Tool(
          BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(k.x0 - 1, k.side * axis, k.zc), gp_Dir(1, 0, 0)),
                                   k.pin_radius, k.x1 - k.x0 + 2)
              .Shape(),
          Role(FaceType::kThroughHole,
               absl::StrCat(KnuckleName(static_cast<int>(i)),
                            " pin bore: through hole below l_max (paper 3, holes)")));
      if (!h.ok()) return h.status();
      holes.push_back(*std::move(h));
    }
    for (size_t i = 0; i < plan.glands.size(); ++i) {
      const GlandBoss& g = plan.glands[i];
      const double start = BehindWall(d.plan.half_y, d, g.zc + g.bore_radius) - 1;
      const double end = WallAt(d.plan.half_y, d, g.zc + g.radius) + g.length + 1;
      absl::StatusOr<LabeledShape> h = Tool(
          BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(g.u, g.side * start, g.zc),
                                          gp_Dir(YWallNormal(g.side))),
                                   g.bore_radius, end - start)
              .Shape(),
          Role(FaceType::kThroughHole,
               absl::StrCat(GlandName(static_cast<int>(i)),
                            " bore: through boss and wall, below l_max (paper 3, coaxial "
                            "holes)")));
      if (!h.ok()) return h.status();
      holes.push_back(*std::move(h));
    }
  } catch (const Standard_Failure& e) {
    return absl::InternalError(absl::StrCat("holes: ", OcctMessage(e)));
  }
  if (!holes.empty()) {
    part = Cut(*part, MakeCompound(holes));
    if (!part.ok()) return part.status();
  }

  // Rim fillet on the cavity side (TRANSITION, 4.2.4).
  return shell_blocks::FilletRimInside(*part, plan.rim_inner_fillet);
}

}  // namespace

absl::StatusOr<LabeledPart> BuildHousingDetails(int variant, uint32_t seed) {
  const HousingDetailsPlan plan = PlanHousingDetails(variant, seed);
  absl::StatusOr<LabeledShape> shape = BuildShape(plan);
  if (!shape.ok()) {
    return absl::Status(shape.status().code(),
                        absl::StrCat("housing_details-", variant, ": ", shape.status().message()));
  }
  // Few, separate features: NON_CONCAVE wall (3, Fig. 3b) and bottom (4.4.2).
  return FinishPart("housing_details", variant, seed, *shape, PartTypes{});
}

}  // namespace shellseg::gen
