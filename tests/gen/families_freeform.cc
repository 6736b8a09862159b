// Family freeform: thin-shell tubs with B-spline walls and a domed B-spline bottom (see
// families_freeform.h for the construction and where every label comes from).
#include "tests/gen/families_freeform.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <BRepBuilderAPI_MakeEdge.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakeVertex.hxx>
#include <BRepBuilderAPI_MakeWire.hxx>
#include <BRepCheck_Analyzer.hxx>
#include <BRepOffsetAPI_ThruSections.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRepPrimAPI_MakePrism.hxx>
#include <BRepTools_WireExplorer.hxx>
#include <BRep_Tool.hxx>
#include <GeomAPI_Interpolate.hxx>
#include <GeomAPI_PointsToBSplineSurface.hxx>
#include <Geom_BSplineCurve.hxx>
#include <Geom_BSplineSurface.hxx>
#include <Standard_Failure.hxx>
#include <TColStd_HArray1OfReal.hxx>
#include <TColgp_Array2OfPnt.hxx>
#include <TColgp_HArray1OfPnt.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Vertex.hxx>
#include <TopoDS_Wire.hxx>
#include <gp_Ax2.hxx>

#include "absl/strings/str_cat.h"
#include "absl/strings/match.h"
#include "tests/gen/families.h"
#include "tests/gen/labeled_shape.h"

namespace shellseg::gen {
namespace {

constexpr std::string_view kFamily = "freeform";
// Origin tag of the faces of construction tools that must not survive into the part (the
// loft caps below the dome and above the rim, the dome tools' sides and floors). The
// builder checks after each boolean that none is left, so none can carry a wrong label.
constexpr char kDiscardTag[] = "[construction face, outside the part]";
// Lofts start below the lowest point of the dome (z = 0) and the cavity ends above the
// rim plane, so every boolean cuts through faces instead of touching them.
constexpr double kBelow = 3;
constexpr double kAbove = 3;
// Interpolation points per wall segment edge.
constexpr int kPointsPerSegment = 8;

absl::Status Named(const absl::Status& s, int variant) {
  return absl::Status(s.code(), absl::StrCat(std::string(kFamily), "-", variant, ": ",
                                             std::string(s.message())));
}

// The wall skins of a plan: the outline at height z, moved inwards by `inset` (distance
// normal to the drafted wall).
class Outline {
 public:
  explicit Outline(const FreeformPlan& p) : p_(p) {}

  // Plan outline (before the draft offset) at height z, as a 2D point.
  gp_XY Base(double theta, double z) const {
    const double n = p_.squareness;
    const double c = std::abs(std::cos(theta)) / p_.half_x;
    const double s = std::abs(std::sin(theta)) / p_.half_y;
    const double r0 = std::pow(std::pow(c, n) + std::pow(s, n), -1.0 / n);
    const double wave = p_.wave_lobes > 0
                            ? Wave(z) * std::cos(p_.wave_lobes * theta + p_.wave_phase)
                            : 0.0;
    const double r = r0 + wave;
    return gp_XY(r * std::cos(theta), r * std::sin(theta));
  }
  // Outward unit normal of the outline at height z (counter-clockwise curve).
  gp_XY BaseNormal(double theta, double z) const {
    constexpr double h = 1e-6;
    const gp_XY t = (Base(theta + h, z) - Base(theta - h, z)) / (2 * h);
    const gp_XY n(t.Y(), -t.X());
    return n / n.Modulus();
  }
  // Point of the skin inset by `inset` at (theta, z).
  gp_Pnt Point(double theta, double z, double inset) const {
    const double slope = DraftSlope(z);  // tan of the local draft
    const double offset = DraftOffset(z) - inset * std::sqrt(1 + slope * slope);
    const gp_XY q = Base(theta, z) + offset * BaseNormal(theta, z);
    return gp_Pnt(q.X(), q.Y(), z);
  }
  gp_Vec Tangent(double theta, double z, double inset) const {
    constexpr double h = 1e-5;
    return gp_Vec(Point(theta - h, z, inset), Point(theta + h, z, inset)) / (2 * h);
  }
  double DraftOffset(double z) const {
    const double tb = std::tan(p_.draft_bottom_deg * M_PI / 180);
    const double tt = std::tan(p_.draft_top_deg * M_PI / 180);
    return tb * z + (tt - tb) * z * z / (2 * p_.height);
  }
  double DraftSlope(double z) const {
    const double tb = std::tan(p_.draft_bottom_deg * M_PI / 180);
    const double tt = std::tan(p_.draft_top_deg * M_PI / 180);
    return tb + (tt - tb) * z / p_.height;
  }
  double Wave(double z) const {
    return p_.wave_bottom + (p_.wave_top - p_.wave_bottom) * z / p_.height;
  }
  // Start angle of wall segment j (segment j spans [SegmentStart(j), SegmentStart(j + 1)]).
  double SegmentStart(int j) const { return 2 * M_PI * j / p_.wall_segments; }

 private:
  const FreeformPlan& p_;
};

// One closed section of a skin: `wall_segments` B-spline edges interpolated through the
// outline with the outline's tangents at their ends, so consecutive edges (and the loft
// faces made from them) join tangent-continuously.
absl::StatusOr<TopoDS_Wire> Section(const Outline& outline, int segments, double z,
                                    double inset) {
  std::vector<TopoDS_Vertex> vertices;
  for (int j = 0; j < segments; ++j) {
    vertices.push_back(
        BRepBuilderAPI_MakeVertex(outline.Point(outline.SegmentStart(j), z, inset)).Vertex());
  }
  BRepBuilderAPI_MakeWire wire;
  for (int j = 0; j < segments; ++j) {
    const double t0 = outline.SegmentStart(j), t1 = outline.SegmentStart(j + 1);
    Handle(TColgp_HArray1OfPnt) points = new TColgp_HArray1OfPnt(1, kPointsPerSegment + 1);
    Handle(TColStd_HArray1OfReal) params = new TColStd_HArray1OfReal(1, kPointsPerSegment + 1);
    for (int i = 0; i <= kPointsPerSegment; ++i) {
      const double theta = t0 + (t1 - t0) * i / kPointsPerSegment;
      points->SetValue(i + 1, outline.Point(theta, z, inset));
      params->SetValue(i + 1, theta);
    }
    // The last segment ends where the first starts: use the very same point.
    points->SetValue(kPointsPerSegment + 1,
                     BRep_Tool::Pnt(vertices[(j + 1) % segments]));
    GeomAPI_Interpolate interpolate(points, params, /*PeriodicFlag=*/false, 1e-7);
    interpolate.Load(outline.Tangent(t0, z, inset), outline.Tangent(t1, z, inset),
                     /*Scale=*/false);
    interpolate.Perform();
    if (!interpolate.IsDone()) return absl::InternalError("section: interpolation failed");
    BRepBuilderAPI_MakeEdge edge(interpolate.Curve(), vertices[j], vertices[(j + 1) % segments]);
    if (!edge.IsDone()) return absl::InternalError("section: edge failed");
    wire.Add(edge.Edge());
  }
  if (!wire.IsDone()) return absl::InternalError("section: wire failed");
  return wire.Wire();
}

// A lofted solid through sections of one skin at heights `zs` (bottom to top). Side faces
// get `wall_type` ("<what> segment j", by the section edge each was lofted from); the
// caps get `bottom_cap` / `top_cap`.
absl::StatusOr<LabeledShape> Loft(const Outline& outline, int segments, double inset,
                                  const std::vector<double>& zs, FaceType wall_type,
                                  const std::string& what, const FaceRole& bottom_cap,
                                  const FaceRole& top_cap) {
  BRepOffsetAPI_ThruSections loft(/*isSolid=*/true, /*ruled=*/false, 1e-6);
  // Sections are built compatible (same edge count, start vertex and direction).
  loft.CheckCompatibility(false);
  TopoDS_Wire first;
  for (double z : zs) {
    absl::StatusOr<TopoDS_Wire> section = Section(outline, segments, z, inset);
    if (!section.ok()) return section.status();
    if (first.IsNull()) first = *section;
    loft.AddWire(*section);
  }
  loft.Build();
  if (!loft.IsDone()) return absl::InternalError(absl::StrCat("loft of the ", what, " failed"));
  std::vector<TopoDS_Shape> sides;
  for (BRepTools_WireExplorer ex(first); ex.More(); ex.Next()) {
    sides.push_back(loft.GeneratedFace(ex.Current()));
  }
  const TopoDS_Shape bottom = loft.FirstShape(), top = loft.LastShape();
  absl::StatusOr<LabeledShape> solid =
      LabelShape(loft.Shape(), [&](const TopoDS_Face& f) -> std::optional<FaceRole> {
        if (f.IsSame(bottom)) return bottom_cap;
        if (f.IsSame(top)) return top_cap;
        for (size_t j = 0; j < sides.size(); ++j) {
          if (!sides[j].IsNull() && f.IsSame(sides[j])) {
            return Role(wall_type, absl::StrCat(what, " segment ", j));
          }
        }
        // Every face of a loft but its caps is lofted from the sections.
        return Role(wall_type, what);
      });
  if (!solid.ok()) return solid.status();
  if (!BRepCheck_Analyzer(solid->shape).IsValid()) {
    return absl::InternalError(absl::StrCat("loft of the ", what, " is not a valid solid"));
  }
  return solid;
}

// The dome surface moved by `offset` along its upward normal (the inner bottom is the
// outer bottom offset by the thickness), approximated over [-rx, rx] x [-ry, ry].
absl::StatusOr<Handle(Geom_BSplineSurface)> DomeSurface(const FreeformPlan& p, double offset,
                                                         double rx, double ry) {
  constexpr int kGrid = 13;
  TColgp_Array2OfPnt points(1, kGrid, 1, kGrid);
  for (int i = 0; i < kGrid; ++i) {
    for (int j = 0; j < kGrid; ++j) {
      const double x = -rx + 2 * rx * i / (kGrid - 1);
      const double y = -ry + 2 * ry * j / (kGrid - 1);
      constexpr double h = 1e-4;
      const double zx = (p.DomeZ(x + h, y) - p.DomeZ(x - h, y)) / (2 * h);
      const double zy = (p.DomeZ(x, y + h) - p.DomeZ(x, y - h)) / (2 * h);
      const gp_Vec normal = gp_Vec(-zx, -zy, 1).Normalized();
      points.SetValue(i + 1, j + 1, gp_Pnt(x, y, p.DomeZ(x, y)).Translated(offset * normal));
    }
  }
  GeomAPI_PointsToBSplineSurface fit(points, 3, 8, GeomAbs_C2, 1e-4);
  if (!fit.IsDone()) return absl::InternalError("dome surface: approximation failed");
  return fit.Surface();
}

// The solid below a dome surface: its top face (the dome) gets `dome_role`; the prism's
// other faces lie outside the part.
absl::StatusOr<LabeledShape> BelowDome(const Handle(Geom_BSplineSurface)& surface, double depth,
                                       const FaceRole& dome_role) {
  BRepBuilderAPI_MakeFace face(surface, 1e-7);
  if (!face.IsDone()) return absl::InternalError("dome face failed");
  BRepPrimAPI_MakePrism prism(face.Face(), gp_Vec(0, 0, -depth));
  prism.Build();
  if (!prism.IsDone()) return absl::InternalError("dome prism failed");
  const TopoDS_Shape dome = prism.FirstShape();
  return LabelShape(prism.Shape(), [&](const TopoDS_Face& f) -> std::optional<FaceRole> {
    if (f.IsSame(dome)) return dome_role;
    return Role(dome_role.accepted.front(), absl::StrCat("dome tool side ", kDiscardTag));
  });
}

// `still_needed`: the origin of a construction face a later boolean removes (the cavity's
// top above the rim).
absl::Status NoConstructionFacesLeft(const LabeledShape& s, std::string_view step,
                                     std::string_view still_needed = "") {
  for (const TopoDS_Face& f : s.Faces()) {
    const FaceRole* r = s.RoleOf(f);
    if (r != nullptr && absl::StrContains(r->origin, kDiscardTag) && r->origin != still_needed) {
      return absl::InternalError(absl::StrCat(std::string(step), ": a construction face (",
                                              r->origin, ") is left in the part"));
    }
  }
  return absl::OkStatus();
}

// Rectangle half extents that cover the outer skin at every height, with a margin.
void CoverExtents(const Outline& outline, const FreeformPlan& p, double* rx, double* ry) {
  double mx = 0, my = 0;
  for (int i = 0; i < 360; ++i) {
    const gp_Pnt q = outline.Point(2 * M_PI * i / 360, p.height + kAbove, 0);
    mx = std::max(mx, std::abs(q.X()));
    my = std::max(my, std::abs(q.Y()));
  }
  *rx = 1.15 * mx + 5;
  *ry = 1.15 * my + 5;
}

// A skin solid: the loft of `inset` cut from below by the dome offset by `inset`.
absl::StatusOr<LabeledShape> SkinSolid(const FreeformPlan& p, const Outline& outline,
                                       double inset, double top_z, FaceType wall_type,
                                       const std::string& wall_what, const FaceRole& top_cap,
                                       FaceType bottom_type, const std::string& bottom_what) {
  const std::vector<double> zs = {-kBelow, top_z / 3, 2 * top_z / 3, top_z};
  absl::StatusOr<LabeledShape> loft =
      Loft(outline, p.wall_segments, inset, zs, wall_type, wall_what,
           Role(bottom_type, absl::StrCat("loft bottom cap ", kDiscardTag)), top_cap);
  if (!loft.ok()) return loft.status();
  double rx = 0, ry = 0;
  CoverExtents(outline, p, &rx, &ry);
  absl::StatusOr<Handle(Geom_BSplineSurface)> dome = DomeSurface(p, inset, rx, ry);
  if (!dome.ok()) return dome.status();
  absl::StatusOr<LabeledShape> below =
      BelowDome(*dome, p.height + 20 + 10 * p.dome_height, Role(bottom_type, bottom_what));
  if (!below.ok()) return below.status();
  absl::StatusOr<LabeledShape> skin = Cut(*loft, *below);
  if (!skin.ok()) return skin.status();
  if (absl::Status s = NoConstructionFacesLeft(*skin, wall_what, top_cap.origin); !s.ok()) {
    return s;
  }
  return skin;
}

// Fillets every edge between faces accepting `a` and `b` with `radius`.
absl::StatusOr<LabeledShape> FilletBetween(const LabeledShape& s, FaceType a, FaceType b,
                                           double radius) {
  std::vector<FilletEdge> edges;
  for (const TopoDS_Edge& e : EdgesBetween(s, a, b)) edges.push_back({e, radius});
  return FilletEdges(s, edges);
}

// Highest point of the outer dome over a disk (the feet of bosses and holes).
double DomeMaxOverDisk(const FreeformPlan& p, double x, double y, double radius) {
  double z = p.DomeZ(x, y);
  for (int i = 0; i < 32; ++i) {
    const double a = 2 * M_PI * i / 32;
    z = std::max(z, p.DomeZ(x + radius * std::cos(a), y + radius * std::sin(a)));
  }
  return z;
}

}  // namespace

double FreeformPlan::DomeZ(double x, double y) const {
  const double u = x / half_x, v = y / half_y;
  return dome_height * (u * u + v * v + dome_twist * u * v);
}

BoxShellParams FreeformPlan::Extents() const {
  const Outline outline(*this);
  double mx = 0, my = 0;
  for (int i = 0; i < 360; ++i) {
    const gp_Pnt q = outline.Point(2 * M_PI * i / 360, height, 0);
    mx = std::max(mx, std::abs(q.X()));
    my = std::max(my, std::abs(q.Y()));
  }
  BoxShellParams b;
  b.length = 2 * mx;
  b.width = 2 * my;
  b.height = height;
  b.thickness = thickness;
  b.draft_deg = std::min(draft_bottom_deg, draft_top_deg);
  return b;
}

FreeformPlan PlanFreeform(int variant, uint32_t seed) {
  Rng rng(kFamily, variant, seed);
  FreeformPlan p;
  p.thickness = rng.Uniform(1, 3);
  const double t = p.thickness;
  p.half_x = rng.Uniform(35, 90);
  p.half_y = rng.Uniform(25, std::min(70.0, p.half_x));
  p.squareness = rng.Uniform(2, 3.5);
  p.wall_segments = rng.UniformInt(5, 9);
  p.height = rng.Uniform(25, std::max(26.0, std::min(60.0, 1.2 * p.half_y)));
  p.draft_bottom_deg = rng.Uniform(1, 5);
  p.draft_top_deg = rng.Uniform(1, 5);
  // Waves on the outline (fluted walls). Their curvature w k² / r² stays small, so the
  // inward and outward offsets of the outline (up to a few mm) never fold.
  if (rng.Chance(0.7)) {
    p.wave_lobes = rng.UniformInt(3, 7);
    const double w_max =
        std::min(2.5, 0.05 * p.half_y * p.half_y / (p.wave_lobes * p.wave_lobes));
    p.wave_bottom = rng.Uniform(0.4, 1.0) * w_max;
    // The wave may grow or shrink going up, slower than the draft widens the wall, so
    // every wall point still moves outwards going up (the part releases along +Z).
    const double max_change =
        0.4 * p.height * std::tan(std::min(p.draft_bottom_deg, p.draft_top_deg) * M_PI / 180);
    p.wave_top = std::clamp(p.wave_bottom * rng.Uniform(0.6, 1.4),
                            std::max(0.0, p.wave_bottom - max_change),
                            std::min(w_max, p.wave_bottom + max_change));
    p.wave_phase = rng.Uniform(0, 2 * M_PI);
  }
  // Gentle dome: the bottom tilts by at most ~10 degrees inside the outline.
  p.dome_height = std::max(1.0, rng.Uniform(0.02, 0.06) * p.half_y);
  p.dome_twist = rng.Uniform(-0.4, 0.4);
  p.bottom_fillet = rng.Chance(0.7) ? rng.Uniform(t + 1, t + std::min(6.0, p.height / 5)) : 0;
  // Without bottom blends a shell has 2 segments' faces + 3; more segments keep every
  // variant above 20 faces (gen_common.md) whatever else it has.
  if (p.bottom_fillet == 0) p.wall_segments = std::max(p.wall_segments, 8);
  p.rim_outer_fillet = rng.Chance(0.5) ? rng.Uniform(0.2, 0.45) * t : 0;
  p.rim_inner_fillet = rng.Chance(0.5) ? rng.Uniform(0.2, 0.45) * t : 0;
  p.foot_fillet = rng.Chance(0.6) ? rng.Uniform(0.2, 0.4) * t : 0;

  // Features stand on the domed inner bottom, clear of the bottom fillet zone.
  const Outline outline(p);
  double dome_at_wall = 0;
  for (int i = 0; i < 360; ++i) {
    const gp_Pnt q = outline.Point(2 * M_PI * i / 360, 0, 0);
    dome_at_wall = std::max(dome_at_wall, p.DomeZ(q.X(), q.Y()));
  }
  const double max_top = p.height - t - 2;
  const double rib_width = std::max(0.8, rng.Uniform(0.5, 0.8) * t);
  const double rib_low = t + dome_at_wall + 3;
  const int ribs_x = rng.UniformInt(0, 1);
  const int ribs_y = rng.UniformInt(0, 2);
  for (int i = 0; i < ribs_x + ribs_y; ++i) {
    RibSpec r;
    r.along_x = i < ribs_x;
    const double half = r.along_x ? 0.5 * p.half_y : 0.6 * p.half_x;
    const int n = r.along_x ? ribs_x : ribs_y;
    const int k = r.along_x ? i : i - ribs_x;
    const double slot = 2 * half / n;
    r.offset = -half + slot * (k + 0.5) + rng.Uniform(-0.2, 0.2) * slot;
    r.width = rib_width;
    r.top_z = rng.Uniform(rib_low, std::max(rib_low + 1, max_top));
    p.ribs.push_back(r);
  }
  // Room inside the outline at angle theta, for a feature of radius `radius`.
  const double margin = std::max(p.bottom_fillet, t) + std::abs(p.wave_bottom) + 3;
  auto room = [&](double theta, double radius) {
    const gp_Pnt q = outline.Point(theta, 0, t);
    return std::hypot(q.X(), q.Y()) - margin - radius;
  };
  auto clear_of_features = [&](double x, double y, double radius, const FreeformPlan& plan) {
    const double gap = radius + plan.foot_fillet + 3;
    for (const RibSpec& r : plan.ribs) {
      if (std::abs((r.along_x ? y : x) - r.offset) < gap + r.width / 2) return false;
    }
    for (const BossSpec& b : plan.bosses) {
      if (std::hypot(x - b.x, y - b.y) < gap + b.radius) return false;
    }
    return true;
  };
  const int bosses = rng.UniformInt(p.ribs.empty() ? 1 : 0, 3);
  for (int b = 0; b < bosses; ++b) {
    for (int attempt = 0; attempt < 20; ++attempt) {
      BossSpec boss;
      boss.radius = rng.Uniform(2.5, 5.0);
      const double theta = rng.Uniform(0, 2 * M_PI);
      const double reach = room(theta, boss.radius);
      const double rho = rng.Uniform(0, 0.8) * std::max(0.0, reach);
      boss.x = rho * std::cos(theta);
      boss.y = rho * std::sin(theta);
      if (reach <= 0 || !clear_of_features(boss.x, boss.y, boss.radius, p)) continue;
      const double foot_z = t + DomeMaxOverDisk(p, boss.x, boss.y, boss.radius);
      if (foot_z + 5 >= max_top) continue;
      boss.top_z = rng.Uniform(foot_z + 5, max_top);
      if (rng.Chance(0.8)) {
        boss.hole_radius = rng.Uniform(0.35, 0.6) * boss.radius;
        // The blind hole's floor stays 1 mm above the domed inner bottom.
        boss.hole_depth = rng.Uniform(0.4, 0.85) * (boss.top_z - foot_z - 1);
      }
      p.bosses.push_back(boss);
      break;
    }
  }
  if (p.ribs.empty() && p.bosses.empty()) {
    // Every variant has a feature (and so more than 20 faces): a central boss.
    BossSpec boss;
    boss.radius = 3;
    boss.top_z = std::max(t + DomeMaxOverDisk(p, 0, 0, 3) + 5, max_top - 1);
    p.bosses.push_back(boss);
  }
  if (rng.Chance(0.8)) {
    for (int attempt = 0; attempt < 20; ++attempt) {
      FreeformPlan::Hole hole;
      hole.radius = rng.Uniform(1.5, 4.0);
      const double theta = rng.Uniform(0, 2 * M_PI);
      const double reach = room(theta, hole.radius);
      const double rho = rng.Uniform(0, 0.8) * std::max(0.0, reach);
      hole.x = rho * std::cos(theta);
      hole.y = rho * std::sin(theta);
      if (reach <= 0 || !clear_of_features(hole.x, hole.y, hole.radius, p)) continue;
      p.hole = hole;
      break;
    }
  }
  return p;
}

absl::StatusOr<LabeledShape> MakeFreeformShell(const FreeformPlan& p) {
  const Outline outline(p);
  const double t = p.thickness;
  try {
    // The outer skin's top cap becomes the rim once the cavity is cut through it.
    absl::StatusOr<LabeledShape> outer =
        SkinSolid(p, outline, 0, p.height, FaceType::kOuterWall, "outer freeform wall",
                  Role(FaceType::kTransition, "rim of the opening (simple transition)"),
                  FaceType::kOuterBottom, "domed outer bottom");
    if (!outer.ok()) return outer.status();
    absl::StatusOr<LabeledShape> cavity =
        SkinSolid(p, outline, t, p.height + kAbove, FaceType::kInnerWall, "inner freeform wall",
                  Role(FaceType::kTransition, absl::StrCat("cavity top ", kDiscardTag)),
                  FaceType::kInnerBottom, "domed inner bottom");
    if (!cavity.ok()) return cavity.status();
    const bool has_features = !p.ribs.empty() || !p.bosses.empty();
    // Ribs and bosses are clipped to the mid-surface solid, built like the skins (its
    // roles only select its edges; its faces never reach the part).
    absl::StatusOr<LabeledShape> mid = LabeledShape{};
    if (has_features) {
      mid = SkinSolid(p, outline, t / 2, p.height, FaceType::kInnerWall, "mid solid wall",
                      Role(FaceType::kTransition, "mid solid top"), FaceType::kInnerBottom,
                      "mid solid bottom");
      if (!mid.ok()) return mid.status();
    }
    // Bottom fillets: outer radius r on the outer skin, r - t on the cavity and r - t/2 on
    // the mid solid (offsets of the outer blend, so the wall keeps its thickness and the
    // features' buried ends stay inside it): all of them or none.
    if (p.bottom_fillet > 0) {
      absl::StatusOr<LabeledShape> outer_f =
          FilletBetween(*outer, FaceType::kOuterWall, FaceType::kOuterBottom, p.bottom_fillet);
      absl::StatusOr<LabeledShape> cavity_f = *cavity;
      absl::StatusOr<LabeledShape> mid_f = *mid;
      if (outer_f.ok() && p.bottom_fillet - t > 0.3) {
        cavity_f = FilletBetween(*cavity, FaceType::kInnerWall, FaceType::kInnerBottom,
                                 p.bottom_fillet - t);
      }
      if (outer_f.ok() && cavity_f.ok() && has_features) {
        mid_f = FilletBetween(*mid, FaceType::kInnerWall, FaceType::kInnerBottom,
                              p.bottom_fillet - t / 2);
      }
      if (outer_f.ok() && cavity_f.ok() && mid_f.ok()) {
        outer = *std::move(outer_f);
        cavity = *std::move(cavity_f);
        mid = *std::move(mid_f);
      }
    }
    absl::StatusOr<LabeledShape> shell = Cut(*outer, *cavity);
    if (!shell.ok()) return shell.status();
    if (absl::Status s = NoConstructionFacesLeft(*shell, "shell"); !s.ok()) return s;
    if (p.rim_outer_fillet > 0 || p.rim_inner_fillet > 0) {
      absl::StatusOr<LabeledShape> rim = FilletRim(*shell, p.rim_outer_fillet, p.rim_inner_fillet);
      if (rim.ok()) shell = *std::move(rim);
    }

    std::vector<LabeledShape> features;
    if (has_features) {
      const BoxShellParams extents = p.Extents();
      for (const RibSpec& r : p.ribs) {
        absl::StatusOr<LabeledShape> rib = MakeRib(extents, mid->shape, r);
        if (!rib.ok()) return rib.status();
        features.push_back(*std::move(rib));
      }
      for (const BossSpec& b : p.bosses) {
        absl::StatusOr<LabeledShape> boss = MakeBoss(extents, mid->shape, b);
        if (!boss.ok()) return boss.status();
        features.push_back(*std::move(boss));
      }
    }
    absl::StatusOr<LabeledShape> part = AddInnerFeatures(*shell, features, p.foot_fillet);
    if (!part.ok()) return part.status();
    if (p.hole.has_value()) {
      // Through both domed bottoms, ending in the cavity's air below any feature.
      const FreeformPlan::Hole& h = *p.hole;
      const double top = t + DomeMaxOverDisk(p, h.x, h.y, h.radius) + 2;
      absl::StatusOr<LabeledShape> tool = LabelAll(
          BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(h.x, h.y, -kBelow), gp_Dir(0, 0, 1)), h.radius,
                                   top + kBelow)
              .Shape(),
          Role(FaceType::kThroughHole, "round hole through the domed bottom"));
      if (!tool.ok()) return tool.status();
      part = Cut(*part, *tool);
      if (!part.ok()) return part.status();
    }
    return part;
  } catch (const Standard_Failure& e) {
    return absl::InternalError(absl::StrCat("freeform shell: ", OcctMessage(e)));
  }
}

absl::StatusOr<LabeledPart> BuildFreeform(int variant, uint32_t seed) {
  const FreeformPlan plan = PlanFreeform(variant, seed);
  absl::StatusOr<LabeledShape> shell = MakeFreeformShell(plan);
  if (!shell.ok()) return Named(shell.status(), variant);
  // Simple rim; the convex dome and the wall without outer features are non-concave
  // (paper 3, Fig. 3b).
  return FinishPart(kFamily, variant, seed, *shell, PartTypes{});
}

}  // namespace shellseg::gen
