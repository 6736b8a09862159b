// Family revolved (families_revolved.h): screw caps, cups / buckets, bowls and knobs built
// from a revolved wall profile (BRepPrimAPI_MakeRevol), with threads swept along a helix,
// knurl and radial ribs, a foot ring, handle lugs and D-bored hubs.
#include "tests/gen/families_revolved.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <BRepAdaptor_Curve.hxx>
#include <BRepBuilderAPI_MakeVertex.hxx>
#include <BRepExtrema_DistShapeShape.hxx>
#include <BRepTools.hxx>
#include <BRepAlgoAPI_Common.hxx>
#include <BRepBuilderAPI_MakeEdge.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakeWire.hxx>
#include <BRepCheck_Analyzer.hxx>
#include <BRepLib.hxx>
#include <BRepOffsetAPI_MakePipeShell.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCone.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRepPrimAPI_MakeRevol.hxx>
#include <GC_MakeArcOfCircle.hxx>
#include <GCE2d_MakeLine.hxx>
#include <Geom2d_Line.hxx>
#include <GeomAPI_Interpolate.hxx>
#include <Geom_BSplineCurve.hxx>
#include <Geom_CylindricalSurface.hxx>
#include <Standard_Failure.hxx>
#include <TColgp_HArray1OfPnt.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <gp_Ax1.hxx>
#include <gp_Ax2.hxx>
#include <gp_Ax3.hxx>
#include <gp_Lin2d.hxx>
#include <gp_Pnt2d.hxx>
#include <gp_Trsf.hxx>

#include "absl/strings/str_cat.h"
#include "tests/gen/families.h"
#include "tests/gen/labeled_shape.h"

namespace shellseg::gen {

double RevolvedPlan::OuterRadiusAt(double z) const { return radius + z * std::tan(draft_rad); }
double RevolvedPlan::InnerRadiusAt(double z) const {
  return OuterRadiusAt(z) - thickness / std::cos(draft_rad);
}
double RevolvedPlan::LugHolePerimeter() const { return 2 * M_PI * lug_hole_radius; }

int RevolvedPlan::ExpectedGroups() const {
  int n = 0;
  if (has_plug_ring) ++n;
  if (has_hub) ++n;
  n += knurl_ribs + lugs;
  return n;  // plus the thread's groups (one helical rib, or one per ring)
}

RevolvedPlan PlanRevolved(int variant, uint32_t seed) {
  Rng rng("revolved", variant, seed);
  RevolvedPlan p;
  p.kind = static_cast<RevolvedKind>(variant % 4);
  const double deg = M_PI / 180;
  switch (p.kind) {
    case RevolvedKind::kScrewCap: {
      p.thickness = rng.Uniform(1.4, 2.0);
      const double t = p.thickness;
      p.radius = rng.Uniform(14, 24);
      p.corner_radius = rng.Uniform(t + 0.6, t + 2.5);
      p.has_thread = true;
      p.thread_pitch = rng.Uniform(2.5, 3.5);
      p.thread_turns = rng.Uniform(1.25, 2.0);
      p.thread_depth = rng.Uniform(0.6, 0.9);
      // Thread clear of the inner blend and of the rim by 1.5-3.5 mm.
      const double below = p.corner_radius + rng.Uniform(1.5, 2.5) + 0.3 * p.thread_pitch;
      const double above = rng.Uniform(2.5, 3.5) + 0.3 * p.thread_pitch;
      p.height = std::max(rng.Uniform(12, 18),
                          below + p.thread_turns * p.thread_pitch + above);
      p.thread_z0 = below;
      p.draft_rad = rng.Uniform(0.5, 2.0) * deg;
      p.has_plug_ring = rng.Chance(0.8);
      const double inner_flat = p.InnerRadiusAt(t) - (p.corner_radius - t);
      p.plug_width = rng.Uniform(0.8, 1.2);
      p.plug_radius = std::max(6.0, inner_flat - rng.Uniform(2.5, 4.0));
      p.plug_height = rng.Uniform(2, 3.5);
      if (rng.Chance(0.8)) {
        p.knurl_width = rng.Uniform(0.8, 1.2);
        p.knurl_height = rng.Uniform(0.4, 0.7);
        const int most = static_cast<int>(0.5 * 2 * M_PI * p.radius / p.knurl_width);
        p.knurl_ribs = std::min(rng.UniformInt(24, 40), most);
        p.knurl_z0 = p.corner_radius + rng.Uniform(1.2, 2);
        p.knurl_z1 = p.height - rng.Uniform(1.2, 2);
      }
      break;
    }
    case RevolvedKind::kCup: {
      p.thickness = rng.Uniform(1.6, 2.4);
      const double t = p.thickness;
      p.radius = rng.Uniform(30, 45);
      p.height = rng.Uniform(45, 70);
      p.draft_rad = rng.Uniform(4, 8) * deg;
      p.corner_radius = rng.Uniform(0.8, 2.5);  // the cavity's bottom blend
      p.bead_radius = rng.Chance(0.85) ? rng.Uniform(0.65, 0.85) * t : 0;
      if (rng.Chance(0.8)) {
        p.shoulder_z = rng.Uniform(0.55, 0.7) * p.height;
        p.shoulder_width = rng.Uniform(1.0, 2.0);
      }
      if (rng.Chance(0.75)) {
        p.foot_height = rng.Uniform(2, 4);
        p.foot_width = rng.Uniform(0.9, 1.3) * t;
      }
      p.lugs = 2;
      p.lug_height = rng.Uniform(6, 9);
      p.lug_width = rng.Uniform(6, 9);
      p.lug_length = rng.Uniform(5, 8);
      p.lug_hole_radius = rng.Uniform(1.2, std::min(2.0, 0.45 * p.lug_length - 0.9));
      p.lug_z = p.height - rng.Uniform(4, 7) - p.lug_height / 2;
      break;
    }
    case RevolvedKind::kBowl: {
      p.thickness = rng.Uniform(1.6, 2.4);
      p.height = rng.Uniform(25, 40);
      p.draft_rad = rng.Uniform(18, 30) * deg;  // the flared wall cone
      const double rim = rng.Uniform(38, 55);
      p.dish_height = rng.Uniform(0.3, 0.42) * p.height;
      p.dish_radius = rim - (p.height - p.dish_height) * std::tan(p.draft_rad);
      p.radius = rim - p.height * std::tan(p.draft_rad);
      p.dish_flat = rng.Uniform(9, 13);  // the hub stands on the flat centre
      break;
    }
    case RevolvedKind::kKnob: {
      p.thickness = rng.Uniform(1.5, 2.2);
      const double t = p.thickness;
      p.radius = rng.Uniform(13, 20);
      p.height = rng.Uniform(14, 22);
      p.draft_rad = rng.Uniform(0.5, 1.5) * deg;
      p.corner_radius = rng.Uniform(t + 1, std::min(5.5, t + 3.5));
      if (rng.Chance(0.5)) {
        p.knurl_width = rng.Uniform(1.0, 1.5);
        p.knurl_height = rng.Uniform(0.5, 0.8);
        p.knurl_ribs = rng.UniformInt(18, 30);
        p.knurl_z0 = p.corner_radius + rng.Uniform(1.2, 2);
        p.knurl_z1 = p.height - rng.Uniform(1.2, 2);
      }
      break;
    }
  }
  if (p.kind == RevolvedKind::kBowl || p.kind == RevolvedKind::kKnob) {
    const double t = p.thickness;
    p.has_hub = true;
    p.bore_radius = rng.Uniform(1.8, 3.0);
    p.bore_flat = rng.Uniform(0.25, 0.4) * p.bore_radius;
    p.hub_radius = p.bore_radius + rng.Uniform(1.6, 2.6);  // < 5.6: on a bowl's flat centre
    const double bottom_z = t;
    p.hub_top_z = std::min(p.height - rng.Uniform(2.5, 4), bottom_z + rng.Uniform(8, 14));
    p.bore_depth = rng.Uniform(0.5, 0.75) * (p.hub_top_z - bottom_z - 1.5);
    const int counts[] = {3, 4, 6};
    p.radial_ribs = counts[rng.UniformInt(0, 2)];
    p.rib_thickness = rng.Uniform(1.0, 1.5);
    p.rib_top_z = p.hub_top_z - rng.Uniform(1.2, 3);
  }
  return p;
}

namespace {

using T = FaceType;

// A profile segment in the (r, z) half plane (y = 0).
struct Seg {
  enum Kind { kLine, kArc, kSpline } kind = kLine;
  std::vector<gp_Pnt2d> pts;  // line: 2, arc: 3 (through the middle one), spline: >= 2
  gp_Vec2d t0, t1;            // spline end tangents
  std::optional<FaceRole> role;  // none for the closing edge on the axis
};

gp_Pnt P3(const gp_Pnt2d& p) { return gp_Pnt(p.X(), 0, p.Y()); }

class Profile {
 public:
  explicit Profile(gp_Pnt2d start) : last_(start) {}
  const gp_Pnt2d& Last() const { return last_; }
  void LineTo(gp_Pnt2d p, std::optional<FaceRole> role) {
    segs_.push_back({Seg::kLine, {last_, p}, {}, {}, std::move(role)});
    last_ = p;
  }
  void ArcTo(gp_Pnt2d mid, gp_Pnt2d p, FaceRole role) {
    segs_.push_back({Seg::kArc, {last_, mid, p}, {}, {}, std::move(role)});
    last_ = p;
  }
  // Through `pts` (the first is Last()), with end tangents t0, t1.
  void SplineTo(std::vector<gp_Pnt2d> pts, gp_Vec2d t0, gp_Vec2d t1, FaceRole role) {
    pts.insert(pts.begin(), last_);
    last_ = pts.back();
    segs_.push_back({Seg::kSpline, std::move(pts), t0, t1, std::move(role)});
  }
  // Revolves the closed profile by 360 degrees about Z; each face takes the role of the
  // profile edge it was generated from.
  absl::StatusOr<LabeledShape> Revolve(const std::string& what) const;

 private:
  std::vector<Seg> segs_;
  gp_Pnt2d last_;
};

Handle(Geom_BSplineCurve) Interpolate(const std::vector<gp_Pnt2d>& pts, gp_Vec2d t0,
                                      gp_Vec2d t1, bool scale = true) {
  Handle(TColgp_HArray1OfPnt) arr = new TColgp_HArray1OfPnt(1, static_cast<int>(pts.size()));
  for (size_t i = 0; i < pts.size(); ++i) arr->SetValue(static_cast<int>(i) + 1, P3(pts[i]));
  GeomAPI_Interpolate interp(arr, false, 1e-7);
  interp.Load(gp_Vec(t0.X(), 0, t0.Y()), gp_Vec(t1.X(), 0, t1.Y()), scale);
  interp.Perform();
  return interp.Curve();
}

absl::StatusOr<LabeledShape> Profile::Revolve(const std::string& what) const {
  try {
    BRepBuilderAPI_MakeWire wire;
    std::vector<std::pair<TopoDS_Edge, const Seg*>> edges;
    for (const Seg& s : segs_) {
      TopoDS_Edge e;
      switch (s.kind) {
        case Seg::kLine: e = BRepBuilderAPI_MakeEdge(P3(s.pts[0]), P3(s.pts[1])); break;
        case Seg::kArc:
          e = BRepBuilderAPI_MakeEdge(
              GC_MakeArcOfCircle(P3(s.pts[0]), P3(s.pts[1]), P3(s.pts[2])).Value());
          break;
        case Seg::kSpline: e = BRepBuilderAPI_MakeEdge(Interpolate(s.pts, s.t0, s.t1)); break;
      }
      wire.Add(e);
      if (!wire.IsDone()) return absl::InternalError(absl::StrCat(what, ": profile wire"));
      edges.emplace_back(wire.Edge(), &s);  // the edge as the wire holds it
    }
    const TopoDS_Wire w = wire.Wire();
    BRepBuilderAPI_MakeFace face(w, true);
    if (!face.IsDone()) return absl::InternalError(absl::StrCat(what, ": profile face"));
    BRepPrimAPI_MakeRevol revol(face.Face(), gp_Ax1(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1)), 2 * M_PI);
    revol.Build();
    if (!revol.IsDone()) return absl::InternalError(absl::StrCat(what, ": MakeRevol"));
    // Each face of the solid of revolution is swept by one profile edge and holds it
    // (at angle 0): the face through that edge's midpoint. (Generated() gives no face for
    // some edges, e.g. lines across the axis.)
    std::vector<TopoDS_Vertex> mids;
    for (const auto& [edge, from] : edges) {
      BRepAdaptor_Curve c(edge);
      mids.push_back(BRepBuilderAPI_MakeVertex(c.Value(0.5 * (c.FirstParameter() + c.LastParameter()))));
    }
    return LabelShape(revol.Shape(), [&](const TopoDS_Face& f) -> std::optional<FaceRole> {
      const Seg* best = nullptr;
      double best_d = 1e-4;
      for (size_t i = 0; i < edges.size(); ++i) {
        BRepExtrema_DistShapeShape dist(mids[i], f);
        if (dist.IsDone() && dist.Value() < best_d) {
          best_d = dist.Value();
          best = edges[i].second;
        }
      }
      if (best == nullptr || !best->role.has_value()) return std::nullopt;
      return *best->role;
    });
  } catch (const Standard_Failure& e) {
    return absl::InternalError(absl::StrCat(what, ": ", OcctMessage(e)));
  }
}

// The fillet of radius `rad` between the plane z = z0 and the line r = a + z tan(alpha)
// (the corner at larger r, smaller z): the tangent point on the plane, the arc's middle,
// the tangent point on the line.
struct Corner {
  gp_Pnt2d on_plane, mid, on_line;
};
Corner FilletCorner(double z0, double a, double alpha, double rad) {
  const double cz = z0 + rad;
  const double cr = a + cz * std::tan(alpha) - rad / std::cos(alpha);
  const gp_Vec2d n_line(std::cos(alpha), -std::sin(alpha)), n_plane(0, -1);
  gp_Vec2d bis = n_line + n_plane;
  bis.Normalize();
  return {gp_Pnt2d(cr, z0), gp_Pnt2d(cr + rad * bis.X(), cz + rad * bis.Y()),
          gp_Pnt2d(cr + rad * n_line.X(), cz + rad * n_line.Y())};
}

// The skin of a cap or knob offset `d` inwards: bottom plane z = d from the axis, the
// blend (radius corner_radius - d, left out below 0.3 mm), the wall line up to z_top.
void CornerSkin(const RevolvedPlan& p, double d, double z_top, const FaceRole& bottom,
                const FaceRole& blend, const FaceRole& wall, Profile* out) {
  const double a = p.radius - d / std::cos(p.draft_rad);
  const double rad = p.corner_radius - d;
  if (rad > 0.3) {
    const Corner c = FilletCorner(d, a, p.draft_rad, rad);
    out->LineTo(c.on_plane, bottom);
    out->ArcTo(c.mid, c.on_line, blend);
  } else {
    out->LineTo(gp_Pnt2d(a + d * std::tan(p.draft_rad), d), bottom);
  }
  out->LineTo(gp_Pnt2d(a + z_top * std::tan(p.draft_rad), z_top), wall);
}

// The bowl's outer dish (horizontal at the axis, tangent to the wall cone at the dish
// edge) offset `d` along its inner normal, as points for interpolation.
std::vector<gp_Pnt2d> DishPoints(const RevolvedPlan& p, double d) {
  // Hermite ends on the chord-length parameter: the end tangent shortened so the dish
  // never dips below its centre (z rises monotonically).
  const double chord = std::hypot(p.dish_radius - p.dish_flat, p.dish_height);
  const double k = std::min(1.0, 2 * p.dish_height / (chord * std::cos(p.draft_rad)));
  const gp_Vec2d t0(1, 0), t1(k * std::sin(p.draft_rad), k * std::cos(p.draft_rad));
  Handle(Geom_BSplineCurve) outer = Interpolate(
      {gp_Pnt2d(p.dish_flat, 0), gp_Pnt2d(p.dish_radius, p.dish_height)}, t0, t1, false);
  std::vector<gp_Pnt2d> out;
  const int n = 12;
  for (int i = 0; i <= n; ++i) {
    const double u = outer->FirstParameter() +
                     (outer->LastParameter() - outer->FirstParameter()) * i / n;
    gp_Pnt q;
    gp_Vec dq;
    outer->D1(u, q, dq);
    gp_Vec2d tan(dq.X(), dq.Z());
    tan.Normalize();
    out.emplace_back(q.X() - d * tan.Y(), q.Z() + d * tan.X());
  }
  out.front().SetX(p.dish_flat);
  return out;
}

// The bowl's skin offset d up to z_top: the dish and the wall cone.
void BowlSkin(const RevolvedPlan& p, double d, double z_top, const FaceRole& centre,
              const FaceRole& dish, const FaceRole& wall, Profile* out) {
  out->LineTo(gp_Pnt2d(p.dish_flat, d), centre);
  std::vector<gp_Pnt2d> pts = DishPoints(p, d);
  pts.erase(pts.begin());
  const gp_Vec2d t0(1, 0), t1(std::sin(p.draft_rad), std::cos(p.draft_rad));
  out->SplineTo(pts, t0, t1, dish);
  const gp_Pnt2d edge = out->Last();
  out->LineTo(gp_Pnt2d(edge.X() + (z_top - edge.Y()) * std::tan(p.draft_rad), z_top), wall);
}

// Profiles run from the axis up the outer skin, across the rim, down the inner skin and
// back along the axis.
absl::StatusOr<LabeledShape> MainBody(const RevolvedPlan& p) {
  const double t = p.thickness, h = p.height, a = p.draft_rad;
  const FaceRole rim = Role(T::kTransition, "rim (joins inner and outer wall: 3, 4.2.4)");
  switch (p.kind) {
    case RevolvedKind::kScrewCap:
    case RevolvedKind::kKnob: {
      const std::string what = p.kind == RevolvedKind::kScrewCap ? "cap" : "knob";
      Profile prof(gp_Pnt2d(0, 0));
      CornerSkin(p, 0, h, Role(T::kOuterBottom, what + " top disc (outer bottom, 3)"),
                 RoleSet({T::kOuterWall, T::kOuterBottom},
                         "torus blend top / skirt (outer wall / bottom)", true),
                 Role(T::kOuterWall, "drafted skirt cone (outer wall, 3)"), &prof);
      // Inner skin from the rim down.
      const double ai = p.radius - t / std::cos(a);
      prof.LineTo(gp_Pnt2d(ai + h * std::tan(a), h), rim);
      const double rad = p.corner_radius - t;
      const FaceRole inner_wall = Role(T::kInnerWall, "inner skirt cone (inner wall, 4.3.1)");
      const FaceRole inner_bottom = Role(T::kInnerBottom, "inner bottom (4.3.2)");
      gp_Pnt2d flat_end;
      if (rad > 0.3) {
        const Corner c = FilletCorner(t, ai, a, rad);
        prof.LineTo(c.on_line, inner_wall);
        prof.ArcTo(c.mid, c.on_plane,
                   Role(T::kInnerBottom, "inner torus blend (4.3: bottom > wall)", true));
      } else {
        prof.LineTo(gp_Pnt2d(ai + t * std::tan(a), t), inner_wall);
      }
      if (p.has_plug_ring) {
        const std::string n = kPlugRingName;
        const double r2 = p.plug_radius, r1 = r2 - p.plug_width, top = t + p.plug_height;
        prof.LineTo(gp_Pnt2d(r2, t), inner_bottom);
        prof.LineTo(gp_Pnt2d(r2, top), Role(T::kInnerProtrusion, n + " outer side (4.3.4)"));
        prof.LineTo(gp_Pnt2d(r1, top), Role(T::kInnerProtrusion, n + " top (4.3.4)"));
        prof.LineTo(gp_Pnt2d(r1, t), Role(T::kInnerProtrusion, n + " inner side (4.3.4)"));
      }
      prof.LineTo(gp_Pnt2d(0, t), inner_bottom);
      prof.LineTo(gp_Pnt2d(0, 0), std::nullopt);
      return prof.Revolve(what);
    }
    case RevolvedKind::kCup: {
      const double fh = p.foot_height;
      Profile prof(gp_Pnt2d(0, fh));
      if (fh > 0) {
        const double rf_in = p.radius - p.foot_width;
        const std::string n = kFootName;
        prof.LineTo(gp_Pnt2d(rf_in, fh),
                    Role(T::kOuterBottom, "sunken outer bottom inside the " + n + " (3, Fig. 3c)"));
        prof.LineTo(gp_Pnt2d(rf_in, 0),
                    Role(T::kOuterWall, n + " inner side (concave wall face, 4.4.2 (5))"));
      }
      prof.LineTo(gp_Pnt2d(p.radius, 0),
                  Role(T::kOuterBottom, fh > 0 ? std::string(kFootName) + " foot (outer bottom)"
                                               : std::string("outer bottom disc (3)")));
      const double ro_h = p.OuterRadiusAt(h), ri_h = p.InnerRadiusAt(h);
      const FaceRole outer_wall = Role(T::kOuterWall, "drafted wall cone (outer wall, 3)");
      if (p.bead_radius > 0) {
        // One arc from the inner wall's top over the rim and down outside to the outer
        // wall: the rim's cross section (simple transition, Fig. 2a).
        const double rb = p.bead_radius;
        // Tangent to the inner wall at its top (the wall runs smoothly into the bead).
        const gp_Pnt2d c(ri_h + rb * std::cos(a), h - rb * std::sin(a));
        // Where the circle meets the outer wall line r = radius + z tan(a), below c.
        const double ta = std::tan(a), k0 = p.radius - c.X();
        const double qa = 1 + ta * ta, qb = 2 * (k0 * ta - c.Y()),
                     qc = k0 * k0 + c.Y() * c.Y() - rb * rb;
        const double z_o = (-qb - std::sqrt(qb * qb - 4 * qa * qc)) / (2 * qa);
        const gp_Pnt2d p_o(p.OuterRadiusAt(z_o), z_o);
        prof.LineTo(p_o, outer_wall);
        prof.ArcTo(gp_Pnt2d(c.X(), c.Y() + rb), gp_Pnt2d(ri_h, h),
                   Role(T::kTransition, std::string(kBeadName) +
                                            " (rim: one arc joining inner and outer wall, 3, "
                                            "4.2.4)"));
      } else {
        prof.LineTo(gp_Pnt2d(ro_h, h), outer_wall);
        prof.LineTo(gp_Pnt2d(ri_h, h), rim);
      }
      const FaceRole inner_wall = Role(T::kInnerWall, "inner wall cone (4.3.1)");
      double ai = p.radius - t / std::cos(a);
      FaceRole lower = inner_wall;
      if (p.shoulder_width > 0) {
        const double zs = p.shoulder_z;
        prof.LineTo(gp_Pnt2d(ai + zs * std::tan(a), zs), inner_wall);
        ai -= p.shoulder_width;
        prof.LineTo(gp_Pnt2d(ai + zs * std::tan(a), zs),
                    Role(T::kInnerStepWall, std::string(kLedgeName) +
                                                " ledge (step-wall, 3 Fig. 1b, 4.3.3)"));
        lower = Role(T::kInnerStepWall,
                     std::string(kLedgeName) + " lower wall (step-wall layer, 4.3.3)");
      }
      const double zb = fh + t;
      const Corner c = FilletCorner(zb, ai, a, p.corner_radius);
      prof.LineTo(c.on_line, lower);
      prof.ArcTo(c.mid, c.on_plane,
                 Role(T::kInnerBottom, "inner bottom blend (4.3: bottom > wall)", true));
      prof.LineTo(gp_Pnt2d(0, zb), Role(T::kInnerBottom, "inner bottom (4.3.2)"));
      prof.LineTo(gp_Pnt2d(0, fh), std::nullopt);
      return prof.Revolve("cup");
    }
    case RevolvedKind::kBowl: {
      Profile prof(gp_Pnt2d(0, 0));
      BowlSkin(p, 0, h, Role(T::kOuterBottom, "flat centre of the dish (outer bottom, 3)"),
               Role(T::kOuterBottom, "B-spline dish of revolution (outer bottom, 3)"),
               Role(T::kOuterWall, "flared wall cone (outer wall, 3)"), &prof);
      const std::vector<gp_Pnt2d> inner = DishPoints(p, t);
      const gp_Pnt2d edge = inner.back();
      prof.LineTo(gp_Pnt2d(edge.X() + (h - edge.Y()) * std::tan(a), h), rim);
      prof.LineTo(edge, Role(T::kInnerWall, "inner wall cone (4.3.1)"));
      std::vector<gp_Pnt2d> down(inner.rbegin() + 1, inner.rend());
      prof.SplineTo(down, gp_Vec2d(-std::sin(a), -std::cos(a)), gp_Vec2d(-1, 0),
                    Role(T::kInnerBottom, "inner B-spline dish (inner bottom, 4.3.2)"));
      prof.LineTo(gp_Pnt2d(0, t), Role(T::kInnerBottom, "inner flat centre (inner bottom, 4.3.2)"));
      prof.LineTo(gp_Pnt2d(0, 0), std::nullopt);
      return prof.Revolve("bowl");
    }
  }
  return absl::InternalError("revolved: unknown kind");
}

// The solid inside the shell's mid-surface, up past the rim: features clipped to it have
// their roots buried in the shell.
absl::StatusOr<LabeledShape> MidSolid(const RevolvedPlan& p, const FaceRole& role) {
  const double d = p.thickness / 2, top = p.height + 5;
  Profile prof(gp_Pnt2d(0, d));
  if (p.kind == RevolvedKind::kBowl) {
    Profile bowl(gp_Pnt2d(0, d));
    BowlSkin(p, d, top, role, role, role, &bowl);
    bowl.LineTo(gp_Pnt2d(0, top), role);
    bowl.LineTo(gp_Pnt2d(0, d), std::nullopt);
    return bowl.Revolve("mid solid");
  }
  CornerSkin(p, d, top, role, role, role, &prof);
  prof.LineTo(gp_Pnt2d(0, top), role);
  prof.LineTo(gp_Pnt2d(0, d), std::nullopt);
  return prof.Revolve("mid solid");
}

// A cone solid on the outer skin's mid line between z0 and z1 (cuts a rib's root off at
// the mid-surface of a drafted wall).
absl::StatusOr<LabeledShape> MidCone(const RevolvedPlan& p, double z0, double z1,
                                     const FaceRole& role) {
  const double off = p.thickness / (2 * std::cos(p.draft_rad));
  try {
    return LabelAll(BRepPrimAPI_MakeCone(gp_Ax2(gp_Pnt(0, 0, z0), gp_Dir(0, 0, 1)),
                                         p.OuterRadiusAt(z0) - off, p.OuterRadiusAt(z1) - off,
                                         z1 - z0)
                        .Shape(),
                    role);
  } catch (const Standard_Failure& e) {
    return absl::InternalError(absl::StrCat("mid cone: ", OcctMessage(e)));
  }
}

gp_Trsf RotZ(double angle) {
  gp_Trsf r;
  r.SetRotation(gp_Ax1(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1)), angle);
  return r;
}

// Ribs on the outer skirt (knurl / grip): boxes from inside the wall out to the crest,
// their roots cut at the mid-surface.
absl::StatusOr<LabeledShape> Knurls(const RevolvedPlan& p) {
  std::vector<LabeledShape> ribs;
  const double z0 = p.knurl_z0, z1 = p.knurl_z1, w = p.knurl_width;
  const double crest = p.OuterRadiusAt(z1) + p.knurl_height;
  for (int k = 0; k < p.knurl_ribs; ++k) {
    const std::string name = absl::StrCat(kKnurlName, " ", k);
    absl::StatusOr<LabeledShape> box;
    try {
      box = LabelAll(BRepPrimAPI_MakeBox(gp_Pnt(p.OuterRadiusAt(z0) - p.thickness, -w / 2, z0),
                                         gp_Pnt(crest, w / 2, z1))
                         .Shape(),
                     Role(T::kOuterProtrusion, name + " (outer protrusion, 4.4.5.2)"));
    } catch (const Standard_Failure& e) {
      return absl::InternalError(absl::StrCat(name, ": ", OcctMessage(e)));
    }
    if (!box.ok()) return box.status();
    absl::StatusOr<LabeledShape> cone =
        MidCone(p, z0 - 1, z1 + 1, Role(T::kOuterProtrusion, name + " root (buried)"));
    if (!cone.ok()) return cone.status();
    box = Cut(*box, *cone);
    if (!box.ok()) return box.status();
    box = Transform(*box, RotZ(2 * M_PI * k / p.knurl_ribs));
    if (!box.ok()) return box.status();
    ribs.push_back(*std::move(box));
  }
  return MakeCompound(ribs);
}

// The handle lugs at +X and -X, with their pin holes (returned second).
absl::StatusOr<std::pair<LabeledShape, LabeledShape>> Lugs(const RevolvedPlan& p) {
  std::vector<LabeledShape> lugs, holes;
  const double z0 = p.lug_z - p.lug_height / 2, z1 = p.lug_z + p.lug_height / 2;
  const double w = p.lug_width, out = p.OuterRadiusAt(z1) + p.lug_length;
  const double hole_x = p.OuterRadiusAt(z1) + 0.55 * p.lug_length;
  for (int k = 0; k < p.lugs; ++k) {
    const std::string name = absl::StrCat(kLugName, " ", k);
    absl::StatusOr<LabeledShape> box, hole;
    try {
      box = LabelAll(BRepPrimAPI_MakeBox(gp_Pnt(p.OuterRadiusAt(z0) - p.thickness, -w / 2, z0),
                                         gp_Pnt(out, w / 2, z1))
                         .Shape(),
                     Role(T::kOuterProtrusion, name + " (outer protrusion, 4.4.5.2)"));
      hole = LabelAll(
          BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(hole_x, -w / 2 - 1, p.lug_z), gp_Dir(0, 1, 0)),
                                   p.lug_hole_radius, w + 2)
              .Shape(),
          Role(T::kThroughHole, name + " hole (through the lug below l_max, paper 3 holes)"));
    } catch (const Standard_Failure& e) {
      return absl::InternalError(absl::StrCat(name, ": ", OcctMessage(e)));
    }
    if (!box.ok()) return box.status();
    if (!hole.ok()) return hole.status();
    absl::StatusOr<LabeledShape> cone =
        MidCone(p, z0 - 1, z1 + 1, Role(T::kOuterProtrusion, name + " root (buried)"));
    if (!cone.ok()) return cone.status();
    box = Cut(*box, *cone);
    if (!box.ok()) return box.status();
    box = Transform(*box, RotZ(M_PI * k));
    hole = Transform(*hole, RotZ(M_PI * k));
    if (!box.ok()) return box.status();
    if (!hole.ok()) return hole.status();
    lugs.push_back(*std::move(box));
    holes.push_back(*std::move(hole));
  }
  return std::make_pair(MakeCompound(lugs), MakeCompound(holes));
}

// The thread profile (a trapezoid in the axis plane at angle 0, centred at height z):
// root buried 0.45 t in the skirt, crest `thread_depth` inside the inner wall.
TopoDS_Wire ThreadProfile(const RevolvedPlan& p, double r_wall, double z) {
  const double root = r_wall + 0.45 * p.thickness, crest = r_wall - p.thread_depth;
  const double hb = 0.3 * p.thread_pitch, hc = 0.1 * p.thread_pitch;
  const gp_Pnt q[4] = {gp_Pnt(root, 0, z - hb), gp_Pnt(crest, 0, z - hc),
                       gp_Pnt(crest, 0, z + hc), gp_Pnt(root, 0, z + hb)};
  BRepBuilderAPI_MakeWire wire;
  for (int i = 0; i < 4; ++i) wire.Add(BRepBuilderAPI_MakeEdge(q[i], q[(i + 1) % 4]));
  return wire.Wire();
}

// The helical thread: the profile swept along a helix (a 2D line on the cylinder of the
// inner wall at mid-thread), the binormal held along Z.
absl::StatusOr<LabeledShape> HelicalThread(const RevolvedPlan& p) {
  const double span = p.thread_turns * p.thread_pitch;
  const double r = p.InnerRadiusAt(p.thread_z0 + span / 2);
  try {
    Handle(Geom_CylindricalSurface) cyl =
        new Geom_CylindricalSurface(gp_Ax3(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1), gp_Dir(1, 0, 0)), r);
    const gp_Dir2d dir(2 * M_PI, p.thread_pitch);
    Handle(Geom2d_Line) line = new Geom2d_Line(gp_Pnt2d(0, p.thread_z0), dir);
    const double len = p.thread_turns * std::hypot(2 * M_PI, p.thread_pitch);
    TopoDS_Edge helix = BRepBuilderAPI_MakeEdge(line, cyl, 0, len);
    BRepLib::BuildCurves3d(helix);
    const TopoDS_Wire spine = BRepBuilderAPI_MakeWire(helix);
    BRepOffsetAPI_MakePipeShell pipe(spine);
    pipe.SetMode(gp_Dir(0, 0, 1));
    pipe.Add(ThreadProfile(p, r, p.thread_z0));
    pipe.Build();
    if (!pipe.IsDone() || !pipe.MakeSolid()) {
      return absl::InternalError("thread: MakePipeShell");
    }
    TopoDS_Shape solid;
    for (TopExp_Explorer ex(pipe.Shape(), TopAbs_SOLID); ex.More(); ex.Next()) {
      solid = ex.Current();
    }
    if (solid.IsNull() || !BRepCheck_Analyzer(solid).IsValid()) {
      return absl::InternalError("thread: swept solid invalid");
    }
    return LabelAll(solid, Role(T::kInnerProtrusion,
                                std::string(kThreadName) +
                                    " (helical rib on the inner skirt: inner protrusion, 3, "
                                    "4.3.4)"));
  } catch (const Standard_Failure& e) {
    return absl::InternalError(absl::StrCat("thread: ", OcctMessage(e)));
  }
}

// Stacked ring ribs of the thread's profile (the fallback where the sweep fails).
absl::StatusOr<LabeledShape> ThreadRings(const RevolvedPlan& p) {
  std::vector<LabeledShape> rings;
  const int n = static_cast<int>(std::floor(p.thread_turns)) + 1;
  for (int k = 0; k < n; ++k) {
    const double z = p.thread_z0 + k * p.thread_pitch;
    try {
      BRepBuilderAPI_MakeFace face(ThreadProfile(p, p.InnerRadiusAt(z), z), true);
      BRepPrimAPI_MakeRevol revol(face.Face(), gp_Ax1(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1)),
                                  2 * M_PI);
      absl::StatusOr<LabeledShape> ring = LabelAll(
          revol.Shape(), Role(T::kInnerProtrusion, absl::StrCat(kThreadName, " ring ", k,
                                                                " (inner protrusion, 4.3.4)")));
      if (!ring.ok()) return ring.status();
      rings.push_back(*std::move(ring));
    } catch (const Standard_Failure& e) {
      return absl::InternalError(absl::StrCat("thread ring: ", OcctMessage(e)));
    }
  }
  return MakeCompound(rings);
}

// Hub, D-bore tool and radial ribs of a bowl or knob: hub and ribs clipped to the mid
// solid (returned first), the bore tool second.
absl::StatusOr<std::pair<LabeledShape, LabeledShape>> Hub(const RevolvedPlan& p) {
  const FaceRole hub_role = Role(T::kInnerProtrusion, std::string(kHubName) + " (4.3.4)");
  absl::StatusOr<LabeledShape> hub, bore;
  std::vector<LabeledShape> ribs;
  try {
    hub = LabelAll(BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(0, 0, -1), gp_Dir(0, 0, 1)),
                                            p.hub_radius, p.hub_top_z + 1)
                       .Shape(),
                   hub_role);
    const double z0 = p.hub_top_z - p.bore_depth, r = p.bore_radius;
    const TopoDS_Shape cyl =
        BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(0, 0, z0), gp_Dir(0, 0, 1)), r, p.bore_depth + 2)
            .Shape();
    const TopoDS_Shape half = BRepPrimAPI_MakeBox(gp_Pnt(-r - 1, -r - 1, z0 - 1),
                                                  gp_Pnt(r - p.bore_flat, r + 1, z0 + p.bore_depth + 3))
                                  .Shape();
    BRepAlgoAPI_Common d(cyl, half);
    if (!d.IsDone()) return absl::InternalError("D-bore");
    bore = LabelAll(d.Shape(), Role(T::kInnerProtrusion,
                                    std::string(kHubName) +
                                        " D-bore (blind hole in the hub, 4.3.4 (1))"));
    const double dtheta = 2 * M_PI / p.radial_ribs;
    const double r_start = std::max(0.5 * p.hub_radius,
                                    p.rib_thickness / (2 * std::sin(dtheta / 2)) + 0.3);
    const double far = p.OuterRadiusAt(p.height) + 5;
    for (int k = 0; k < p.radial_ribs; ++k) {
      absl::StatusOr<LabeledShape> rib = LabelAll(
          BRepPrimAPI_MakeBox(gp_Pnt(r_start, -p.rib_thickness / 2, -1),
                              gp_Pnt(far, p.rib_thickness / 2, p.rib_top_z))
              .Shape(),
          Role(T::kInnerProtrusion, absl::StrCat(kRadialRibName, " ", k, " (4.3.4)")));
      if (!rib.ok()) return rib.status();
      rib = Transform(*rib, RotZ(dtheta * (k + 0.5)));
      if (!rib.ok()) return rib.status();
      ribs.push_back(*std::move(rib));
    }
  } catch (const Standard_Failure& e) {
    return absl::InternalError(absl::StrCat("hub: ", OcctMessage(e)));
  }
  if (!hub.ok()) return hub.status();
  if (!bore.ok()) return bore.status();
  if (!ribs.empty()) {
    hub = Fuse(*hub, MakeCompound(ribs));
    if (!hub.ok()) return hub.status();
  }
  absl::StatusOr<LabeledShape> mid =
      MidSolid(p, Role(T::kInnerProtrusion, std::string(kHubName) + " root (buried)"));
  if (!mid.ok()) return mid.status();
  hub = Common(*hub, *mid);
  if (!hub.ok()) return hub.status();
  return std::make_pair(*std::move(hub), *std::move(bore));
}

bool ValidSolid(const LabeledShape& s) {
  try {
    return BRepCheck_Analyzer(s.shape).IsValid();
  } catch (const Standard_Failure&) {
    return false;
  }
}

absl::StatusOr<LabeledShape> BuildShape(const RevolvedPlan& p) {
  absl::StatusOr<LabeledShape> part = MainBody(p);
  if (!part.ok()) return part.status();
  if (p.has_thread) {
    // The helical rib as CAD users sweep it; stacked rings where OCCT cannot.
    absl::StatusOr<LabeledShape> threaded;
    absl::StatusOr<LabeledShape> helix = HelicalThread(p);
    if (helix.ok()) threaded = Fuse(*part, *helix);
    if (!helix.ok() || !threaded.ok() || !ValidSolid(*threaded)) {
      absl::StatusOr<LabeledShape> rings = ThreadRings(p);
      if (!rings.ok()) return rings.status();
      threaded = Fuse(*part, *rings);
    }
    if (!threaded.ok()) return threaded.status();
    part = *std::move(threaded);
  }
  if (p.knurl_ribs > 0) {
    absl::StatusOr<LabeledShape> knurls = Knurls(p);
    if (!knurls.ok()) return knurls.status();
    part = Fuse(*part, *knurls);
    if (!part.ok()) return part.status();
  }
  if (p.lugs > 0) {
    auto lugs = Lugs(p);
    if (!lugs.ok()) return lugs.status();
    part = Fuse(*part, lugs->first);
    if (!part.ok()) return part.status();
    part = Cut(*part, lugs->second);
    if (!part.ok()) return part.status();
  }
  if (p.has_hub) {
    auto hub = Hub(p);
    if (!hub.ok()) return hub.status();
    part = Fuse(*part, hub->first);
    if (!part.ok()) return part.status();
    part = Cut(*part, hub->second);
    if (!part.ok()) return part.status();
  }
  return part;
}

}  // namespace

absl::StatusOr<LabeledPart> BuildRevolved(int variant, uint32_t seed) {
  const RevolvedPlan plan = PlanRevolved(variant, seed);
  absl::StatusOr<LabeledShape> shape = BuildShape(plan);
  if (!shape.ok()) {
    return absl::Status(shape.status().code(),
                        absl::StrCat("revolved-", variant, ": ", shape.status().message()));
  }
  PartTypes types;
  // A foot ring under the bottom sinks the bottom inside it (3, Fig. 3c); knurl ribs and
  // lugs leave the skirt one face (no partition into regions): NON_CONCAVE wall.
  if (plan.foot_height > 0) types.outer_bottom = ConcavityType::kConcave;
  return FinishPart("revolved", variant, seed, *shape, types);
}

}  // namespace shellseg::gen
