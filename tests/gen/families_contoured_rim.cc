// Family contoured_rim: shells whose rim (parting line) is not planar. Plan, construction
// and labels in families_contoured_rim.h.
#include "tests/gen/families_contoured_rim.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include <BRepAdaptor_Surface.hxx>
#include <BRepBuilderAPI_MakeEdge.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakeWire.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRepPrimAPI_MakePrism.hxx>
#include <BRepPrimAPI_MakeSphere.hxx>
#include <GeomAPI_PointsToBSplineSurface.hxx>
#include <Geom_BSplineSurface.hxx>
#include <Standard_Failure.hxx>
#include <TColgp_Array2OfPnt.hxx>
#include <BRep_Tool.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <gp_Ax2.hxx>

#include "absl/strings/str_cat.h"
#include "tests/gen/families.h"
#include "tests/gen/shell_blocks.h"

namespace shellseg::gen {
namespace {

constexpr char kFamily[] = "contoured_rim";
constexpr char kOutside[] = "rim tool (outside the part)";
// The domed blank is made this much taller below z = 0 before the sphere trims it, so
// the sphere (lowest point z = 0) removes the box's flat bottom entirely.
constexpr double kDomeDrop = 5;

absl::Status Named(const absl::Status& s, int variant) {
  return absl::Status(s.code(), absl::StrCat(kFamily, "-", variant, ": ",
                                             std::string(s.message())));
}

double TanDraft(const BoxShellParams& b) { return std::tan(b.draft_deg * M_PI / 180); }

bool IsCylinder(const TopoDS_Face& f) {
  return BRepAdaptor_Surface(f).GetType() == GeomAbs_Cylinder;
}

// A profile in a vertical plane, one role per segment (segment i runs from point i to
// point i + 1, the last one closes the loop), extruded across the part. along_x: the
// profile's abscissa is x and the prism runs along Y; else the abscissa is y and the
// prism runs along X. Every face of the prism gets the role of the segment it sweeps;
// its two end caps lie outside the part.
absl::StatusOr<LabeledShape> ProfilePrism(const std::vector<std::pair<double, double>>& profile,
                                          const std::vector<FaceRole>& roles, bool along_x,
                                          double across) {
  if (profile.size() < 3 || roles.size() != profile.size()) {
    return absl::InternalError("rim tool: bad profile");
  }
  try {
    auto point = [&](size_t i) {
      const auto& [s, z] = profile[i % profile.size()];
      return along_x ? gp_Pnt(s, -across, z) : gp_Pnt(-across, s, z);
    };
    BRepBuilderAPI_MakeWire wire;
    for (size_t i = 0; i < profile.size(); ++i) {
      BRepBuilderAPI_MakeEdge edge(point(i), point(i + 1));
      if (!edge.IsDone()) return absl::InternalError("rim tool: profile edge failed");
      wire.Add(edge.Edge());
    }
    if (!wire.IsDone()) return absl::InternalError("rim tool: profile wire failed");
    BRepBuilderAPI_MakeFace face(wire.Wire(), /*OnlyPlane=*/true);
    if (!face.IsDone()) return absl::InternalError("rim tool: profile face failed");
    const gp_Vec sweep = along_x ? gp_Vec(0, 2 * across, 0) : gp_Vec(2 * across, 0, 0);
    BRepPrimAPI_MakePrism prism(face.Face(), sweep);
    prism.Build();
    if (!prism.IsDone()) return absl::InternalError("rim tool: prism failed");
    // The wire rebuilds edges to share vertices, so its edges are found again by their
    // end points: edge i joins point(i) and point(i + 1).
    FaceRoleMap by_face;
    const double tol = 1e-6 * across;
    for (TopExp_Explorer ex(face.Face(), TopAbs_EDGE); ex.More(); ex.Next()) {
      const TopoDS_Edge& e = TopoDS::Edge(ex.Current());
      const gp_Pnt a = BRep_Tool::Pnt(TopExp::FirstVertex(e));
      const gp_Pnt b = BRep_Tool::Pnt(TopExp::LastVertex(e));
      for (size_t i = 0; i < profile.size(); ++i) {
        const gp_Pnt p0 = point(i), p1 = point(i + 1);
        if ((a.Distance(p0) < tol && b.Distance(p1) < tol) ||
            (a.Distance(p1) < tol && b.Distance(p0) < tol)) {
          for (const TopoDS_Shape& f : prism.Generated(e)) by_face[f] = roles[i];
        }
      }
    }
    return LabelShape(prism.Shape(), [&](const TopoDS_Face& f) -> std::optional<FaceRole> {
      auto it = by_face.find(f);
      if (it != by_face.end()) return it->second;
      return Role(FaceType::kTransition, kOutside);  // the two end caps
    });
  } catch (const Standard_Failure& e) {
    return absl::InternalError(absl::StrCat("rim tool: ", OcctMessage(e)));
  }
}

// Half sizes of the rim tools: past the outer skin everywhere.
double ToolHalfX(const ContouredRimPlan& p) { return p.OuterHalfX() + 10; }
double ToolHalfY(const ContouredRimPlan& p) { return p.OuterHalfY() + 10; }
double ToolTop(const ContouredRimPlan& p) { return p.box.height + 10; }

absl::StatusOr<LabeledShape> SlopedTool(const ContouredRimPlan& p) {
  const double s = p.slope_along_x ? ToolHalfX(p) : ToolHalfY(p);
  const double k = std::tan(p.slope_rad);
  const FaceRole rim = Role(FaceType::kTransition, "rim (sloped cut)");
  const FaceRole out = Role(FaceType::kTransition, kOutside);
  return ProfilePrism({{-s, p.base_z - k * s}, {s, p.base_z + k * s}, {s, ToolTop(p)},
                       {-s, ToolTop(p)}},
                      {rim, out, out, out}, p.slope_along_x,
                      p.slope_along_x ? ToolHalfY(p) : ToolHalfX(p));
}

absl::StatusOr<LabeledShape> SteppedTool(const ContouredRimPlan& p) {
  const double s = ToolHalfX(p);
  const double low = p.base_z, high = p.base_z + p.step_rise;
  const double half_run = 0.5 * p.step_rise * std::tan(p.step_slant_rad);
  const FaceRole hi = Role(FaceType::kTransition, "rim (high level)");
  const FaceRole lo = Role(FaceType::kTransition, "rim (low level)");
  const FaceRole riser = Role(FaceType::kTransition, kRimRiserOrigin);
  const FaceRole out = Role(FaceType::kTransition, kOutside);
  // The level left of the riser (x < step_x) is the high one when step_sign > 0. A
  // slanted riser runs from step_x - half_run to step_x + half_run (a shut-off's draft).
  const bool left_high = p.step_sign > 0;
  return ProfilePrism({{-s, left_high ? high : low},
                       {p.step_x - half_run, left_high ? high : low},
                       {p.step_x + half_run, left_high ? low : high},
                       {s, left_high ? low : high},
                       {s, ToolTop(p)},
                       {-s, ToolTop(p)}},
                      {left_high ? hi : lo, riser, left_high ? lo : hi, out, out, out},
                      /*along_x=*/true, ToolHalfY(p));
}

absl::StatusOr<LabeledShape> CylinderTool(const ContouredRimPlan& p) {
  const double r = p.cylinder_radius, across = ToolHalfY(p);
  const FaceRole rim = Role(FaceType::kTransition, "rim (cylindrical cut)");
  try {
    if (p.concave_up) {
      // Everything inside the cylinder lies above the rim over the part (|x| < R).
      const TopoDS_Shape cyl =
          BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(0, -across, p.base_z + r), gp_Dir(0, 1, 0)), r,
                                   2 * across)
              .Shape();
      return LabelShape(cyl, [&](const TopoDS_Face& f) -> std::optional<FaceRole> {
        if (IsCylinder(f)) return rim;
        return Role(FaceType::kTransition, kOutside);
      });
    }
    // Concave down: a box from the cylinder's axis up, minus the cylinder; the box's
    // floor lies inside the cylinder, so the tool's underside is the arc.
    const double s = ToolHalfX(p);
    const double axis_z = p.base_z - r;
    absl::StatusOr<LabeledShape> box = LabelAll(
        BRepPrimAPI_MakeBox(gp_Pnt(-s, -across, axis_z), gp_Pnt(s, across, ToolTop(p))).Shape(),
        Role(FaceType::kTransition, kOutside));
    if (!box.ok()) return box.status();
    const TopoDS_Shape cyl =
        BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(0, -across - 5, axis_z), gp_Dir(0, 1, 0)), r,
                                 2 * across + 10)
            .Shape();
    absl::StatusOr<LabeledShape> arc =
        LabelShape(cyl, [&](const TopoDS_Face& f) -> std::optional<FaceRole> {
          if (IsCylinder(f)) return rim;
          return Role(FaceType::kTransition, kOutside);
        });
    if (!arc.ok()) return arc.status();
    return Cut(*box, *arc);
  } catch (const Standard_Failure& e) {
    return absl::InternalError(absl::StrCat("cylinder rim tool: ", OcctMessage(e)));
  }
}

absl::StatusOr<LabeledShape> SaddleTool(const ContouredRimPlan& p) {
  const double sx = ToolHalfX(p), sy = ToolHalfY(p);
  try {
    constexpr int kGrid = 13;
    TColgp_Array2OfPnt points(1, kGrid, 1, kGrid);
    for (int i = 0; i < kGrid; ++i) {
      for (int j = 0; j < kGrid; ++j) {
        const double x = -sx + 2 * sx * i / (kGrid - 1);
        const double y = -sy + 2 * sy * j / (kGrid - 1);
        points.SetValue(i + 1, j + 1, gp_Pnt(x, y, p.RimZ(x, y)));
      }
    }
    GeomAPI_PointsToBSplineSurface fit(points, 3, 8, GeomAbs_C2, 1e-4);
    if (!fit.IsDone()) return absl::InternalError("saddle rim tool: approximation failed");
    BRepBuilderAPI_MakeFace face(fit.Surface(), 1e-7);
    if (!face.IsDone()) return absl::InternalError("saddle rim tool: face failed");
    BRepPrimAPI_MakePrism prism(face.Face(), gp_Vec(0, 0, ToolTop(p)));
    prism.Build();
    if (!prism.IsDone()) return absl::InternalError("saddle rim tool: prism failed");
    const TopoDS_Shape bottom = prism.FirstShape();
    return LabelShape(prism.Shape(), [&](const TopoDS_Face& f) -> std::optional<FaceRole> {
      if (f.IsSame(bottom)) return Role(FaceType::kTransition, "rim (saddle cut)");
      return Role(FaceType::kTransition, kOutside);
    });
  } catch (const Standard_Failure& e) {
    return absl::InternalError(absl::StrCat("saddle rim tool: ", OcctMessage(e)));
  }
}

// The cable dip: a cylinder along the wall's normal from a few mm inside the cavity to
// past the outer skin, its top half in the air above the rim.
absl::StatusOr<LabeledShape> DipTool(const ContouredRimPlan& p, const CableDip& dip) {
  const double hy = p.box.width / 2, t = p.box.thickness;
  const double y0 = dip.wall_sign * (hy - t - 3);
  const double length = p.OuterHalfY() + 3 - (hy - t - 3);
  const double wall_rim = p.MinRimZ(dip.x - dip.radius, dip.x + dip.radius,
                                    dip.wall_sign > 0 ? hy - t - 3 : -p.OuterHalfY(),
                                    dip.wall_sign > 0 ? p.OuterHalfY() : -(hy - t - 3));
  const double zc = wall_rim - dip.depth + dip.radius;
  try {
    const TopoDS_Shape cyl =
        BRepPrimAPI_MakeCylinder(
            gp_Ax2(gp_Pnt(dip.x, y0, zc), gp_Dir(0, dip.wall_sign, 0)), dip.radius, length)
            .Shape();
    return LabelShape(cyl, [&](const TopoDS_Face& f) -> std::optional<FaceRole> {
      if (IsCylinder(f)) return Role(FaceType::kTransition, kCableDipOrigin);
      return Role(FaceType::kTransition, kOutside);
    });
  } catch (const Standard_Failure& e) {
    return absl::InternalError(absl::StrCat("cable dip tool: ", OcctMessage(e)));
  }
}

// The tall shell: a plain box shell, or (dome_radius > 0) a blank with a domed bottom
// hollowed through its flat top. `mid_out` receives the solid the features are clipped
// to (inner_features.h: their feet end half-way into the wall).
absl::StatusOr<LabeledShape> TallShell(const ContouredRimPlan& p, TopoDS_Shape* mid_out) {
  BoxShellParams b = p.box;
  if (p.dome_radius <= 0) {
    absl::StatusOr<TopoDS_Shape> mid = MakeMidSolid(b);
    if (!mid.ok()) return mid.status();
    *mid_out = *mid;
    return MakeBoxShell(b);
  }
  // Domed: OCCT does not hollow a filleted domed blank (ThickSolid fails on the
  // sphere/plane blends), so the shell is the outer body minus a cavity built the same
  // way from the offset skin: the drafted sides moved in by t / cos(draft) about the same
  // neutral plane (an exact offset of a drafted plane), corner radii less t, the sphere's
  // radius less t about the same centre, the bottom blend radius less t.
  const double t = b.thickness;
  const double cos_draft = std::cos(b.draft_deg * M_PI / 180);
  BoxShellParams outer = b;
  outer.height = b.height + kDomeDrop;
  outer.bottom_fillet = 0;
  outer.fillet_before_shell = true;
  BoxShellParams inner = outer;
  inner.length -= 2 * t / cos_draft;
  inner.width -= 2 * t / cos_draft;
  inner.vertical_fillet = std::max(0.0, b.vertical_fillet - t);
  inner.height = outer.height + 5;  // through the body's top: the cut opens it
  auto domed = [&](const BoxShellParams& box, double radius,
                   double blend) -> absl::StatusOr<LabeledShape> {
    absl::StatusOr<LabeledShape> solid = MakeBoxBlank(box);
    if (!solid.ok()) return solid.status();
    gp_Trsf down;
    down.SetTranslation(gp_Vec(0, 0, -kDomeDrop));
    solid = Transform(*solid, down);
    if (!solid.ok()) return solid.status();
    TopoDS_Shape sphere;
    try {
      // Axis along X, so neither pole nor seam lies on the bottom.
      sphere = BRepPrimAPI_MakeSphere(
                   gp_Ax2(gp_Pnt(0, 0, p.dome_radius), gp_Dir(1, 0, 0), gp_Dir(0, 0, 1)),
                   radius)
                   .Shape();
    } catch (const Standard_Failure& e) {
      return absl::InternalError(absl::StrCat("dome sphere: ", OcctMessage(e)));
    }
    absl::StatusOr<LabeledShape> dome =
        LabelAll(sphere, Role(FaceType::kOuterBottom, "domed outer bottom"));
    if (!dome.ok()) return dome.status();
    solid = Common(*solid, *dome);
    if (!solid.ok() || blend < shell_blocks::kMinRadius) return solid;
    std::vector<FilletEdge> edges;
    for (const TopoDS_Edge& e :
         EdgesBetween(*solid, FaceType::kOuterWall, FaceType::kOuterBottom)) {
      edges.push_back({e, blend});
    }
    return FilletEdges(*solid, edges);
  };
  // A bottom blend OCCT cannot build on the sphere is left out, on both skins.
  bool bottom_blended = b.bottom_fillet >= shell_blocks::kMinRadius;
  absl::StatusOr<LabeledShape> body = domed(outer, p.dome_radius, b.bottom_fillet);
  if (!body.ok() && bottom_blended) {
    bottom_blended = false;
    body = domed(outer, p.dome_radius, 0);
  }
  if (!body.ok()) return body.status();
  absl::StatusOr<LabeledShape> cavity =
      domed(inner, p.dome_radius - t, bottom_blended ? b.bottom_fillet - t : 0);
  if (!cavity.ok()) cavity = domed(inner, p.dome_radius - t, 0);
  if (!cavity.ok()) return cavity.status();
  // The cavity's faces become the inner skin: the twins of the outer skin's roles; its
  // cap lies above the body.
  for (auto& [face, role] : cavity->roles) {
    if (role.accepted == std::vector<FaceType>{FaceType::kTransition}) {
      role = Role(FaceType::kTransition, kOutside);
      continue;
    }
    absl::StatusOr<FaceRole> twin = InnerTwinRole(role);
    if (!twin.ok()) return twin.status();
    role = *std::move(twin);
  }
  // The features of the domed shell are bosses clear of the walls: their feet only need
  // burying half-way into the bottom, i.e. clipping to the sphere's mid-surface.
  try {
    *mid_out = BRepPrimAPI_MakeSphere(
                   gp_Ax2(gp_Pnt(0, 0, p.dome_radius), gp_Dir(1, 0, 0), gp_Dir(0, 0, 1)),
                   p.dome_radius - 0.5 * t)
                   .Shape();
  } catch (const Standard_Failure& e) {
    return absl::InternalError(absl::StrCat("dome mid sphere: ", OcctMessage(e)));
  }
  return Cut(*body, *cavity);
}

}  // namespace

const char* RimCutName(RimCut c) {
  switch (c) {
    case RimCut::kSloped: return "sloped";
    case RimCut::kStepped: return "stepped";
    case RimCut::kCylinder: return "cylinder";
    case RimCut::kSaddle: return "saddle";
  }
  return "?";
}

double ContouredRimPlan::RimZ(double x, double y) const {
  switch (cut) {
    case RimCut::kSloped:
      return base_z + std::tan(slope_rad) * (slope_along_x ? x : y);
    case RimCut::kStepped: {
      // Along the riser the height runs linearly between the levels.
      const double half_run = 0.5 * step_rise * std::tan(step_slant_rad);
      const double u = step_sign * (x - step_x);  // < 0 on the high side
      if (u <= -half_run) return base_z + step_rise;
      if (u >= half_run) return base_z;
      return base_z + step_rise * (half_run - u) / (2 * half_run);
    }
    case RimCut::kCylinder: {
      const double r = cylinder_radius;
      const double sag = r - std::sqrt(std::max(0.0, r * r - x * x));
      return concave_up ? base_z + sag : base_z - sag;
    }
    case RimCut::kSaddle: {
      const double u = x / (box.length / 2), v = y / (box.width / 2);
      return base_z + saddle_a * u * u - saddle_b * v * v;
    }
  }
  return base_z;
}

double ContouredRimPlan::MinRimZ(double x0, double x1, double y0, double y1) const {
  constexpr int kSamples = 24;
  double z = RimZ(x0, y0);
  for (int i = 0; i <= kSamples; ++i) {
    for (int j = 0; j <= kSamples; ++j) {
      z = std::min(z, RimZ(x0 + (x1 - x0) * i / kSamples, y0 + (y1 - y0) * j / kSamples));
    }
  }
  if (cut == RimCut::kStepped && x0 <= step_x + 1e-9 && step_x <= x1) {
    z = std::min(z, base_z);  // the low level starts at the riser
  }
  return z;
}

double ContouredRimPlan::MaxTiltDeg() const {
  if (cut == RimCut::kStepped) return 0;  // levels are horizontal; the riser is no rim top
  constexpr int kSamples = 40;
  constexpr double h = 1e-3;
  double tilt = 0;
  const double hx = OuterHalfX(), hy = OuterHalfY();
  for (int i = 0; i <= kSamples; ++i) {
    for (int j = 0; j <= kSamples; ++j) {
      const double x = -hx + 2 * hx * i / kSamples, y = -hy + 2 * hy * j / kSamples;
      const double gx = (RimZ(x + h, y) - RimZ(x - h, y)) / (2 * h);
      const double gy = (RimZ(x, y + h) - RimZ(x, y - h)) / (2 * h);
      tilt = std::max(tilt, std::atan(std::hypot(gx, gy)) * 180 / M_PI);
    }
  }
  return tilt;
}

double ContouredRimPlan::OuterHalfX() const {
  return box.length / 2 + (box.height + kDomeDrop) * TanDraft(box);
}
double ContouredRimPlan::OuterHalfY() const {
  return box.width / 2 + (box.height + kDomeDrop) * TanDraft(box);
}

double ContouredRimPlan::BottomZ(double x, double y) const {
  if (dome_radius <= 0) return 0;
  const double r = dome_radius;  // the sphere's centre is (0, 0, r)
  return r - std::sqrt(std::max(0.0, r * r - x * x - y * y));
}

ContouredRimPlan PlanContouredRim(int variant, uint32_t seed) {
  Rng rng(kFamily, variant, seed);
  ContouredRimPlan p;
  p.box = RandomBoxShellParams(rng);
  BoxShellParams& b = p.box;
  // Moldable walls: at least the paper's ε = 3° of draft (4.1.1).
  b.draft_deg = rng.Uniform(3, 5);
  // Rim fillets are made after the rim is cut (FilletRim on the contoured rim).
  p.rim_outer_fillet = b.rim_outer_fillet;
  p.rim_inner_fillet = b.rim_inner_fillet;
  b.rim_outer_fillet = b.rim_inner_fillet = 0;
  const int kind = variant % 4;
  p.cut = static_cast<RimCut>(kind);
  const double t = b.thickness;
  const double hx = b.length / 2, hy = b.width / 2;
  double h0 = std::max(b.height, 25.0);  // rim height at the centre (low level)
  double rise = 0;                       // highest rim point above h0
  if (p.cut == RimCut::kSloped) {
    p.slope_along_x = rng.Chance(0.5);
    const double e = p.slope_along_x ? hx : hy;
    // The rim falls by at most 0.4 h0 from the centre to the low end.
    const double max_deg =
        std::min(12.0, std::atan(0.4 * h0 / (e + 10)) * 180 / M_PI);
    p.slope_rad = rng.Uniform(std::min(4.0, max_deg), max_deg) * M_PI / 180;
    rise = (e + 10) * std::tan(p.slope_rad);
  } else if (p.cut == RimCut::kStepped) {
    p.step_rise = rng.Uniform(0.15, 0.35) * h0;
    p.step_x = rng.Uniform(-0.3, 0.3) * hx;
    p.step_sign = rng.Chance(0.5) ? 1 : -1;
    p.step_slant_rad = rng.Chance(0.5) ? 0 : rng.Uniform(10, 30) * M_PI / 180;
    rise = p.step_rise;
  } else if (p.cut == RimCut::kCylinder) {
    p.concave_up = rng.Chance(0.5);
    const double ex = hx + 10;
    const double want = rng.Uniform(0.1, 0.25) * h0;  // sag at the ends
    const double min_r = ex / std::sin(12 * M_PI / 180);
    p.cylinder_radius = std::max((ex * ex + want * want) / (2 * want), min_r);
    const double r = p.cylinder_radius;
    const double sag = r - std::sqrt(r * r - ex * ex);
    if (p.concave_up) rise = sag;  // concave down: the ends fall below h0
  } else {
    p.dome_radius = rng.Uniform(2.5, 4) * b.length;
    b.fillet_before_shell = true;
    b.bottom_fillet = std::min(b.bottom_fillet, t + 3);
    // The dome lifts the bottom's corners; the rim keeps well above them.
    const double r = p.dome_radius;
    const double corner_lift = r - std::sqrt(r * r - hx * hx - hy * hy);
    h0 = std::max(h0, corner_lift + 25);
    // Saddle: rises towards ±X, falls towards ±Y; gradients kept below tan(12°) each.
    const double k = std::tan(12 * M_PI / 180) / 2.4;
    p.saddle_a = rng.Uniform(0.4, 1.0) * k * hx;
    p.saddle_b = rng.Uniform(0.4, 1.0) * k * hy;
    // The gradients add up at the corners: shrink both until the tilt is within limits.
    // (The tilt is measured out to the outer skin at the top of the tall box, whose
    // height follows from the rise.)
    p.base_z = h0;
    for (b.height = h0 + 1.5 * p.saddle_a + 6; p.MaxTiltDeg() > kMaxRimTiltDeg - 1;
         b.height = h0 + 1.5 * p.saddle_a + 6) {
      p.saddle_a *= 0.9;
      p.saddle_b *= 0.9;
    }
    rise = p.saddle_a * 1.5;
  }
  p.base_z = h0;
  b.height = h0 + rise + 6;  // the tall shell's flat rim, above the whole parting surface

  // Features, below the rim over their own footprint.
  const double r_ib = InnerBottomRadius(b);
  const double r_iv = InnerVerticalRadius(b);
  const double wall_margin = t + std::max(r_ib, r_iv) + 4;
  auto top_under_rim = [&](double x0, double x1, double y0, double y1, double foot) {
    const double ceiling = p.MinRimZ(x0, x1, y0, y1) - kFeatureClearance;
    // Different heights: anywhere from half-way up to just under the rim.
    return std::max(foot + 3, rng.Uniform(0.5, 1.0) * (ceiling - foot) + foot);
  };
  const bool want_ribs = kind == 0 || kind == 2;
  const bool want_bosses = kind >= 1;
  if (want_ribs) {
    const int ribs_x = rng.UniformInt(1, 2);
    const int ribs_y = rng.UniformInt(0, 2);
    const double width = std::max(0.8, rng.Uniform(0.5, 0.9) * t);
    for (int i = 0; i < ribs_x + ribs_y; ++i) {
      RibSpec r;
      r.along_x = i < ribs_x;
      const int n = r.along_x ? ribs_x : ribs_y;
      const int k = r.along_x ? i : i - ribs_x;
      const double half = r.along_x ? 0.55 * hy : 0.6 * hx;
      const double slot = 2 * half / n;
      r.offset = -half + slot * (k + 0.5) + rng.Uniform(-0.15, 0.15) * slot;
      r.width = width;
      const double a = r.offset - width / 2, c = r.offset + width / 2;
      // A rib runs from wall to wall, its ends buried in the walls as they widen going
      // up: the rim over its whole length, out to the outer skin, is its ceiling.
      const double ox = p.OuterHalfX(), oy = p.OuterHalfY();
      const double ceiling_x0 = r.along_x ? -ox : a, ceiling_x1 = r.along_x ? ox : c;
      const double ceiling_y0 = r.along_x ? a : -oy, ceiling_y1 = r.along_x ? c : oy;
      r.top_z = top_under_rim(ceiling_x0, ceiling_x1, ceiling_y0, ceiling_y1, t);
      if (r.top_z + kFeatureClearance >
          p.MinRimZ(ceiling_x0, ceiling_x1, ceiling_y0, ceiling_y1)) {
        continue;
      }
      p.ribs.push_back(r);
    }
  }
  auto clear = [&](double x, double y, double radius) {
    const double gap = radius + 4;
    for (const RibSpec& r : p.ribs) {
      if (std::abs((r.along_x ? y : x) - r.offset) < gap + r.width / 2) return false;
    }
    for (const BossSpec& o : p.bosses) {
      if (std::hypot(x - o.x, y - o.y) < gap + o.radius) return false;
    }
    return true;
  };
  if (want_bosses) {
    const int count = rng.UniformInt(2, 4);
    for (int n = 0; n < count; ++n) {
      for (int attempt = 0; attempt < 25; ++attempt) {
        BossSpec boss;
        boss.radius = rng.Uniform(2.5, 5.5);
        const double rx = hx - wall_margin - boss.radius - 2;
        const double ry = hy - wall_margin - boss.radius - 3;
        if (rx <= 0 || ry <= 0) break;
        boss.x = rng.Uniform(-rx, rx);
        boss.y = rng.Uniform(-ry, ry);
        if (!clear(boss.x, boss.y, boss.radius)) continue;
        double foot = t;  // highest point of the inner bottom under the boss
        for (int a = 0; a < 16; ++a) {
          const double th = 2 * M_PI * a / 16;
          foot = std::max(foot, t + p.BottomZ(boss.x + boss.radius * std::cos(th),
                                              boss.y + boss.radius * std::sin(th)));
        }
        const double x0 = boss.x - boss.radius, x1 = boss.x + boss.radius;
        const double y0 = boss.y - boss.radius, y1 = boss.y + boss.radius;
        boss.top_z = top_under_rim(x0, x1, y0, y1, foot);
        if (boss.top_z + kFeatureClearance > p.MinRimZ(x0, x1, y0, y1)) continue;
        if (rng.Chance(0.6)) {
          boss.hole_radius = rng.Uniform(0.35, 0.6) * boss.radius;
          boss.hole_depth = rng.Uniform(0.3, 0.7) * (boss.top_z - foot - 1);
        }
        p.bosses.push_back(boss);
        break;
      }
    }
  }
  p.foot_fillet = (kind == 2 || rng.Chance(0.3)) ? rng.Uniform(0.25, 0.45) * t : 0;
  // Cable dip: always on the sloped rim, by chance on the cylindrical one.
  if (kind == 0 || (kind == 2 && rng.Chance(0.5))) {
    CableDip dip;
    dip.wall_sign = rng.Chance(0.5) ? 1 : -1;
    dip.radius = rng.Uniform(3, 7);
    const double room = hx - std::max(b.vertical_fillet, t + r_iv) - dip.radius - 5;
    for (int attempt = 0; attempt < 20 && room > 0; ++attempt) {
      dip.x = rng.Uniform(-room, room);
      bool clear_of_ribs = true;
      for (const RibSpec& r : p.ribs) {
        if (!r.along_x && std::abs(dip.x - r.offset) < dip.radius + r.width / 2 + 3) {
          clear_of_ribs = false;
        }
      }
      if (!clear_of_ribs) continue;
      const double wall_rim =
          p.MinRimZ(dip.x - dip.radius, dip.x + dip.radius, dip.wall_sign > 0 ? hy - t - 3 : -hy,
                    dip.wall_sign > 0 ? hy : -(hy - t - 3));
      // The dip's floor stays above the inner bottom fillet band.
      const double max_depth = wall_rim - (t + r_ib + 4);
      if (max_depth < 2) continue;
      dip.depth = std::min(max_depth, rng.Uniform(0.5, 1.2) * dip.radius);
      p.dip = dip;
      break;
    }
  }
  return p;
}

namespace {

std::vector<LabeledShape> Unwrap(std::vector<absl::StatusOr<LabeledShape>>& in,
                                 absl::Status* status) {
  std::vector<LabeledShape> out;
  for (auto& s : in) {
    if (!s.ok()) {
      *status = s.status();
      return {};
    }
    out.push_back(*std::move(s));
  }
  return out;
}

}  // namespace

absl::StatusOr<LabeledShape> MakeContouredRimShell(const ContouredRimPlan& p) {
  TopoDS_Shape mid;
  absl::StatusOr<LabeledShape> part = TallShell(p, &mid);
  if (!part.ok()) return part.status();
  std::vector<absl::StatusOr<LabeledShape>> ribs, bosses;
  for (const RibSpec& r : p.ribs) ribs.push_back(MakeRib(p.box, mid, r));
  for (const BossSpec& b : p.bosses) bosses.push_back(MakeBoss(p.box, mid, b));
  absl::Status status;
  const std::vector<LabeledShape> rib_shapes = Unwrap(ribs, &status);
  if (!status.ok()) return status;
  const std::vector<LabeledShape> boss_shapes = Unwrap(bosses, &status);
  if (!status.ok()) return status;
  if (!rib_shapes.empty() || !boss_shapes.empty()) {
    part = AddInnerFeatures(*part, rib_shapes, p.foot_fillet, nullptr, boss_shapes);
    if (!part.ok()) return part.status();
  }
  absl::StatusOr<LabeledShape> tool;
  switch (p.cut) {
    case RimCut::kSloped: tool = SlopedTool(p); break;
    case RimCut::kStepped: tool = SteppedTool(p); break;
    case RimCut::kCylinder: tool = CylinderTool(p); break;
    case RimCut::kSaddle: tool = SaddleTool(p); break;
  }
  if (!tool.ok()) return tool.status();
  part = Cut(*part, *tool);
  if (!part.ok()) return part.status();
  if (p.dip.has_value()) {
    absl::StatusOr<LabeledShape> dip = DipTool(p, *p.dip);
    if (!dip.ok()) return dip.status();
    part = Cut(*part, *dip);
    if (!part.ok()) return part.status();
  }
  part = Unify(*part);
  if (!part.ok()) return part.status();
  if (p.rim_outer_fillet > 0 || p.rim_inner_fillet > 0) {
    // Rim fillets OCCT cannot build round a step or a dip are left out: both loops,
    // else the inner loop alone, else none (deterministic for the same plan).
    absl::StatusOr<LabeledShape> filleted =
        FilletRim(*part, p.rim_outer_fillet, p.rim_inner_fillet);
    if (!filleted.ok() && p.rim_inner_fillet > 0) {
      filleted = FilletRim(*part, 0, p.rim_inner_fillet);
    }
    if (filleted.ok()) part = std::move(filleted);
  }
  return part;
}

absl::StatusOr<LabeledPart> BuildContouredRim(int variant, uint32_t seed) {
  const ContouredRimPlan plan = PlanContouredRim(variant, seed);
  absl::StatusOr<LabeledShape> part = MakeContouredRimShell(plan);
  if (!part.ok()) return Named(part.status(), variant);
  return FinishPart(kFamily, variant, seed, *part, PartTypes{});
}

}  // namespace shellseg::gen
