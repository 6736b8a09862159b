// Families with curved walls: curved (revolved cup, obround tub) and freeform.
// Labels follow the box shell's rules (box_shell.h): skin OUTER_WALL / OUTER_BOTTOM,
// inner offsets INNER_WALL / INNER_BOTTOM, rim TRANSITION, fillets by BlendRoles, ribs
// and bosses INNER_PROTRUSION (inner_features.h).
#include <algorithm>
#include <cmath>

#include <BRepBuilderAPI_MakeEdge.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakeWire.hxx>
#include <BRepPrimAPI_MakeCone.hxx>
#include <BRepPrimAPI_MakePrism.hxx>
#include <BRepPrim_Cone.hxx>
#include <BRepTools_WireExplorer.hxx>
#include <GC_MakeArcOfCircle.hxx>
#include <GC_MakeSegment.hxx>
#include <Standard_Failure.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_ListOfShape.hxx>
#include <TopoDS.hxx>
#include <gp_Ax2.hxx>
#include <gp_Pln.hxx>

#include "absl/strings/str_cat.h"
#include "tests/gen/box_shell.h"
#include "tests/gen/families.h"
#include "tests/gen/inner_features.h"
#include "tests/gen/plans.h"

namespace shellseg::gen {
namespace {

absl::Status Named(const absl::Status& s, std::string_view family, int variant) {
  return absl::Status(s.code(), absl::StrCat(std::string(family), "-", variant, ": ",
                                             std::string(s.message())));
}

// The cup's blank: a frustum widening upwards by the draft, bottom edge filleted.
absl::StatusOr<LabeledShape> CupBlank(const CurvedPlan& c) {
  const double top_radius = c.radius + c.height * std::tan(c.draft_deg * M_PI / 180);
  try {
    BRepPrimAPI_MakeCone make(gp_Ax2(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1)), c.radius, top_radius,
                              c.height);
    make.Build();
    const TopoDS_Face top = make.Cone().TopFace();
    const TopoDS_Face bottom = make.Cone().BottomFace();
    const TopoDS_Face side = make.Cone().LateralFace();
    absl::StatusOr<LabeledShape> blank =
        LabelShape(make.Shape(), [&](const TopoDS_Face& f) -> std::optional<FaceRole> {
          if (f.IsSame(top)) return Role(FaceType::kTransition, "opening cap");
          if (f.IsSame(bottom)) return Role(FaceType::kOuterBottom, "outer bottom");
          if (f.IsSame(side)) return Role(FaceType::kOuterWall, "outer conical wall");
          return std::nullopt;
        });
    if (!blank.ok()) return blank;
    std::vector<FilletEdge> edges;
    for (const TopoDS_Edge& e : EdgesBetween(*blank, FaceType::kOuterWall, FaceType::kOuterBottom)) {
      edges.push_back({e, c.bottom_fillet});
    }
    return FilletEdges(*blank, edges);
  } catch (const Standard_Failure& e) {
    return absl::InternalError(absl::StrCat("cup blank: ", e.GetMessageString()));
  }
}

// The obround tub's blank: a stadium outline swept up, sides drafted, bottom filleted.
absl::StatusOr<LabeledShape> ObroundBlank(const CurvedPlan& c) {
  const double a = c.straight / 2, r = c.radius;
  try {
    const TopoDS_Edge edges[4] = {
        BRepBuilderAPI_MakeEdge(GC_MakeSegment(gp_Pnt(-a, -r, 0), gp_Pnt(a, -r, 0)).Value()),
        BRepBuilderAPI_MakeEdge(
            GC_MakeArcOfCircle(gp_Pnt(a, -r, 0), gp_Pnt(a + r, 0, 0), gp_Pnt(a, r, 0)).Value()),
        BRepBuilderAPI_MakeEdge(GC_MakeSegment(gp_Pnt(a, r, 0), gp_Pnt(-a, r, 0)).Value()),
        BRepBuilderAPI_MakeEdge(
            GC_MakeArcOfCircle(gp_Pnt(-a, r, 0), gp_Pnt(-a - r, 0, 0), gp_Pnt(-a, -r, 0)).Value())};
    const char* edge_names[4] = {"outer straight side wall -Y", "outer rounded end wall +X",
                                 "outer straight side wall +Y", "outer rounded end wall -X"};
    BRepBuilderAPI_MakeWire wire;
    for (const TopoDS_Edge& e : edges) wire.Add(e);
    BRepBuilderAPI_MakeFace base(wire.Wire(), /*OnlyPlane=*/true);
    if (!base.IsDone()) return absl::InternalError("obround outline failed");
    BRepPrimAPI_MakePrism prism(base.Face(), gp_Vec(0, 0, c.height));
    const TopoDS_Shape bottom = prism.FirstShape();
    const TopoDS_Shape top = prism.LastShape();
    // Each side wall is the sweep of one outline edge (MakePrism's Generated).
    // MakeWire may rebuild edges to share vertices; its explorer keeps the added order.
    TopoDS_Shape sides[4];
    int i = 0;
    for (BRepTools_WireExplorer ex(wire.Wire()); ex.More() && i < 4; ex.Next(), ++i) {
      const TopTools_ListOfShape& g = prism.Generated(ex.Current());
      if (!g.IsEmpty()) sides[i] = g.First();
    }
    absl::StatusOr<LabeledShape> blank =
        LabelShape(prism.Shape(), [&](const TopoDS_Face& f) -> std::optional<FaceRole> {
          if (f.IsSame(top)) return Role(FaceType::kTransition, "opening cap");
          if (f.IsSame(bottom)) return Role(FaceType::kOuterBottom, "outer bottom");
          for (int i = 0; i < 4; ++i) {
            if (!sides[i].IsNull() && f.IsSame(sides[i])) {
              return Role(FaceType::kOuterWall, edge_names[i]);
            }
          }
          return std::nullopt;
        });
    if (!blank.ok()) return blank;
    if (c.draft_deg > 0) {
      blank = Draft(*blank, blank->FacesWith(FaceType::kOuterWall), gp_Dir(0, 0, 1),
                    -c.draft_deg * M_PI / 180, gp_Pln(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1)));
      if (!blank.ok()) return blank;
    }
    std::vector<FilletEdge> bottom_edges;
    for (const TopoDS_Edge& e : EdgesBetween(*blank, FaceType::kOuterWall, FaceType::kOuterBottom)) {
      bottom_edges.push_back({e, c.bottom_fillet});
    }
    return FilletEdges(*blank, bottom_edges);
  } catch (const Standard_Failure& e) {
    return absl::InternalError(absl::StrCat("obround blank: ", e.GetMessageString()));
  }
}

}  // namespace

BoxShellParams CurvedPlan::Extents() const {
  BoxShellParams p;
  const double top = radius + height * std::tan(draft_deg * M_PI / 180);
  p.length = 2 * top + straight;
  p.width = 2 * top;
  p.height = height;
  p.thickness = thickness;
  p.draft_deg = draft_deg;
  return p;
}

CurvedPlan PlanCurved(int variant, uint32_t seed) {
  Rng rng("curved", variant, seed);
  CurvedPlan c;
  // Alternate the two shapes so every pair of variants has both.
  c.kind = variant % 2 == 0 ? CurvedPlan::Kind::kCup : CurvedPlan::Kind::kObround;
  c.thickness = rng.Uniform(1, 3);
  c.draft_deg = rng.Uniform(1, 5);
  const double t = c.thickness;
  if (c.kind == CurvedPlan::Kind::kCup) {
    c.radius = rng.Uniform(25, 70);
    c.height = rng.Uniform(25, std::min(60.0, 1.5 * c.radius));
  } else {
    c.radius = rng.Uniform(15, 40);
    c.straight = rng.Uniform(30, 120);
    c.height = rng.Uniform(20, std::min(50.0, 1.5 * c.radius));
  }
  c.bottom_fillet = rng.Uniform(t + 1, t + std::min(6.0, c.height / 5));
  c.rim_outer_fillet = rng.Chance(0.5) ? rng.Uniform(0.2, 0.45) * t : 0;
  c.rim_inner_fillet = rng.Chance(0.5) ? rng.Uniform(0.2, 0.45) * t : 0;
  const double rib_width = std::max(0.8, rng.Uniform(0.5, 0.8) * t);
  const double max_top = c.height - t - 2;
  const double rib_top = rng.Uniform(t + 0.3 * (max_top - t), max_top - 3);
  if (c.kind == CurvedPlan::Kind::kCup) {
    // Diametral ribs (2..4, i.e. 4..8 radial arms) meeting inside a central boss.
    const int ribs = rng.UniformInt(2, 4);
    const double phase = rng.Uniform(0, 180.0 / ribs);
    for (int i = 0; i < ribs; ++i) {
      c.ribs.push_back({true, 0, rib_width, rib_top});
      c.rib_angles_deg.push_back(phase + i * 180.0 / ribs);
    }
    BossSpec boss;
    boss.radius = rng.Uniform(std::max(3.0, 2 * rib_width), 6.0);
    boss.top_z = rng.Uniform(rib_top + 2, max_top + 1);
    if (rng.Chance(0.8)) {
      boss.hole_radius = rng.Uniform(0.35, 0.6) * boss.radius;
      boss.hole_depth = rng.Uniform(0.4, 0.85) * (boss.top_z - t - 1);
    }
    c.boss = boss;
  } else {
    // Cross ribs over the straight part.
    const int ribs = rng.UniformInt(1, 3);
    for (int i = 0; i < ribs; ++i) {
      const double slot = c.straight / ribs;
      const double x = -c.straight / 2 + slot * (i + 0.5) + rng.Uniform(-0.2, 0.2) * slot;
      c.ribs.push_back({false, x, rib_width, rib_top});
    }
  }
  c.foot_fillet = rng.Chance(0.6) ? rng.Uniform(0.2, 0.4) * t : 0;
  return c;
}

absl::StatusOr<LabeledPart> BuildCurved(int variant, uint32_t seed) {
  constexpr std::string_view kFamily = "curved";
  const CurvedPlan c = PlanCurved(variant, seed);
  absl::StatusOr<LabeledShape> blank =
      c.kind == CurvedPlan::Kind::kCup ? CupBlank(c) : ObroundBlank(c);
  if (!blank.ok()) return Named(blank.status(), kFamily, variant);
  absl::StatusOr<LabeledShape> shell = ShellThroughCap(*blank, c.thickness);
  if (shell.ok()) shell = FilletRim(*shell, c.rim_outer_fillet, c.rim_inner_fillet);
  if (!shell.ok()) return Named(shell.status(), kFamily, variant);
  absl::StatusOr<TopoDS_Shape> mid = OffsetSolid(blank->shape, -0.5 * c.thickness);
  if (!mid.ok()) return Named(mid.status(), kFamily, variant);
  const BoxShellParams extents = c.Extents();
  std::vector<LabeledShape> features;
  for (size_t i = 0; i < c.ribs.size(); ++i) {
    absl::StatusOr<LabeledShape> rib = MakeRib(extents, *mid, c.ribs[i]);
    if (rib.ok() && i < c.rib_angles_deg.size()) {
      // The cup is rotationally symmetric, so the clipped rib stays buried when turned.
      gp_Trsf turn;
      turn.SetRotation(gp_Ax1(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1)),
                       c.rib_angles_deg[i] * M_PI / 180);
      rib = Transform(*rib, turn);
    }
    if (!rib.ok()) return Named(rib.status(), kFamily, variant);
    features.push_back(*std::move(rib));
  }
  if (c.boss.has_value()) {
    absl::StatusOr<LabeledShape> boss = MakeBoss(extents, *mid, *c.boss);
    if (!boss.ok()) return Named(boss.status(), kFamily, variant);
    features.push_back(*std::move(boss));
  }
  absl::StatusOr<LabeledShape> part = AddInnerFeatures(*shell, features, c.foot_fillet);
  if (!part.ok()) return Named(part.status(), kFamily, variant);
  return FinishPart(kFamily, variant, seed, *part, PartTypes{});
}

}  // namespace shellseg::gen
