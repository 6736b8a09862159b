#include "tests/gen/inner_features.h"

#include <algorithm>
#include <cmath>

#include <BRepBuilderAPI_MakeSolid.hxx>
#include <BRepOffsetAPI_MakeOffsetShape.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <Standard_Failure.hxx>
#include <TopExp.hxx>
#include <TopTools_IndexedDataMapOfShapeListOfShape.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>
#include <gp_Ax2.hxx>

#include "absl/strings/str_cat.h"

namespace shellseg::gen {

absl::StatusOr<TopoDS_Shape> MakeMidSolid(const BoxShellParams& p) {
  // The mid-surface of the real wall has the outer radii minus t/2; a radius too small
  // for that is left sharp (a sharp mid-surface corner still lies inside the wall,
  // since the outer radius is then below the thickness).
  BoxShellParams blank = p;
  blank.fillet_before_shell = true;
  const double min_radius = 0.5 * p.thickness + 0.3;
  if (blank.vertical_fillet < min_radius) blank.vertical_fillet = 0;
  if (blank.bottom_fillet < min_radius) blank.bottom_fillet = 0;
  absl::StatusOr<LabeledShape> solid = MakeBoxBlank(blank);
  if (!solid.ok()) return solid.status();
  return OffsetSolid(solid->shape, -0.5 * p.thickness);
}

absl::StatusOr<TopoDS_Shape> OffsetSolid(const TopoDS_Shape& solid, double offset) {
  try {
    BRepOffsetAPI_MakeOffsetShape make;
    make.PerformByJoin(solid, offset, 1e-4 * std::abs(offset), BRepOffset_Skin, false, false,
                       GeomAbs_Intersection);
    if (!make.IsDone()) return absl::InternalError("offset solid: offset failed");
    // The offset of a solid's skin comes back as a closed shell; booleans need a solid.
    TopTools_IndexedMapOfShape solids, shells;
    TopExp::MapShapes(make.Shape(), TopAbs_SOLID, solids);
    if (solids.Extent() == 1) return solids(1);
    TopExp::MapShapes(make.Shape(), TopAbs_SHELL, shells);
    if (shells.Extent() != 1) {
      return absl::InternalError(absl::StrCat("offset solid: offset gave ", shells.Extent(),
                                              " shells"));
    }
    BRepBuilderAPI_MakeSolid make_solid(TopoDS::Shell(shells(1)));
    if (!make_solid.IsDone()) return absl::InternalError("offset solid: no solid from shell");
    return make_solid.Solid();
  } catch (const Standard_Failure& e) {
    return absl::InternalError(absl::StrCat("offset solid: ", e.GetMessageString()));
  }
}

absl::StatusOr<LabeledShape> MakeRib(const BoxShellParams& p, const TopoDS_Shape& mid_solid,
                                     const RibSpec& rib) {
  if (!(rib.width > 0) || rib.top_z <= p.thickness || rib.top_z >= p.height) {
    return absl::InvalidArgumentError("rib: bad width or height");
  }
  // Longer than the part in its direction; Common with the mid solid trims the ends.
  const double reach = p.length + p.width + p.height;
  const double z0 = 0;
  const gp_Pnt corner = rib.along_x ? gp_Pnt(-reach / 2, rib.offset - rib.width / 2, z0)
                                    : gp_Pnt(rib.offset - rib.width / 2, -reach / 2, z0);
  const double dx = rib.along_x ? reach : rib.width;
  const double dy = rib.along_x ? rib.width : reach;
  const std::string name = absl::StrCat("rib along ", rib.along_x ? "X at y=" : "Y at x=",
                                        std::round(rib.offset * 10) / 10);
  absl::StatusOr<LabeledShape> bar =
      LabelAll(BRepPrimAPI_MakeBox(corner, dx, dy, rib.top_z - z0).Shape(),
               Role(FaceType::kInnerProtrusion, name));
  if (!bar.ok()) return bar.status();
  absl::StatusOr<LabeledShape> mid =
      LabelAll(mid_solid, Role(FaceType::kInnerProtrusion, name + " (end buried in the wall)"));
  if (!mid.ok()) return mid.status();
  return Common(*bar, *mid);
}

absl::StatusOr<LabeledShape> MakeBoss(const BoxShellParams& p, const TopoDS_Shape& mid_solid,
                                      const BossSpec& boss) {
  if (!(boss.radius > 0) || boss.top_z <= p.thickness || boss.top_z >= p.height) {
    return absl::InvalidArgumentError("boss: bad radius or height");
  }
  const std::string name = absl::StrCat("boss at (", std::round(boss.x), ",",
                                        std::round(boss.y), ")");
  absl::StatusOr<LabeledShape> body = LabelAll(
      BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(boss.x, boss.y, 0), gp_Dir(0, 0, 1)), boss.radius,
                               boss.top_z)
          .Shape(),
      Role(FaceType::kInnerProtrusion, name));
  if (!body.ok()) return body.status();
  absl::StatusOr<LabeledShape> mid =
      LabelAll(mid_solid, Role(FaceType::kInnerProtrusion, name + " (foot)"));
  if (!mid.ok()) return mid.status();
  body = Common(*body, *mid);
  if (!body.ok()) return body.status();
  if (boss.hole_radius <= 0) return body;
  const double floor_z = boss.top_z - boss.hole_depth;
  if (boss.hole_radius >= boss.radius || floor_z <= p.thickness) {
    return absl::InvalidArgumentError("boss: hole too wide or too deep");
  }
  // 4.3.4 (1): the blind hole's faces are part of the boss's protrusion group.
  absl::StatusOr<LabeledShape> hole = LabelAll(
      BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(boss.x, boss.y, floor_z), gp_Dir(0, 0, 1)),
                               boss.hole_radius, boss.hole_depth + 1.0)
          .Shape(),
      Role(FaceType::kInnerProtrusion, name + ", blind hole"));
  if (!hole.ok()) return hole.status();
  return Cut(*body, *hole);
}

absl::StatusOr<LabeledShape> AddInnerFeatures(const LabeledShape& shell,
                                              const std::vector<LabeledShape>& features,
                                              double foot_fillet, int* filleted_feet,
                                              const std::vector<LabeledShape>& disjoint_features) {
  if (filleted_feet != nullptr) *filleted_feet = 0;
  absl::StatusOr<LabeledShape> s = shell;
  for (const LabeledShape& f : features) {
    s = Fuse(*s, f);
    if (!s.ok()) return s.status();
  }
  if (!disjoint_features.empty()) {
    s = Fuse(*s, MakeCompound(disjoint_features));
    if (!s.ok()) return s.status();
  }
  if (foot_fillet <= 0) return s;
  auto feet = [&](bool bosses_only) {
    std::vector<FilletEdge> out;
    TopTools_IndexedDataMapOfShapeListOfShape edge_faces;
    TopExp::MapShapesAndAncestors(s->shape, TopAbs_EDGE, TopAbs_FACE, edge_faces);
    for (FaceType other : {FaceType::kInnerBottom, FaceType::kInnerWall}) {
      for (const TopoDS_Edge& e : EdgesBetween(*s, FaceType::kInnerProtrusion, other)) {
        bool on_boss = false;
        for (const TopoDS_Shape& f : edge_faces.FindFromKey(e)) {
          const FaceRole* r = s->RoleOf(f);
          on_boss = on_boss || (r != nullptr && r->origin.rfind("boss", 0) == 0);
        }
        if (!bosses_only || on_boss) out.push_back({e, foot_fillet});
      }
    }
    return out;
  };
  for (bool bosses_only : {false, true}) {
    const std::vector<FilletEdge> edges = feet(bosses_only);
    if (edges.empty()) continue;
    absl::StatusOr<LabeledShape> filleted = FilletEdges(*s, edges);
    if (filleted.ok()) {
      if (filleted_feet != nullptr) *filleted_feet = static_cast<int>(edges.size());
      return filleted;
    }
  }
  return s;
}

InnerLayout RandomInnerLayout(const BoxShellParams& p, int ribs_x, int ribs_y, int bosses,
                              Rng& rng) {
  InnerLayout layout;
  const double t = p.thickness;
  // Inner half-extents at the bottom, minus the bottom fillet zone and a margin.
  const double inner_bottom_fillet =
      p.fillet_before_shell ? std::max(0.0, p.bottom_fillet - t) : p.inner_bottom_fillet;
  const double margin = inner_bottom_fillet + 3;
  const double hx = p.length / 2 - t - margin;
  const double hy = p.width / 2 - t - margin;
  const double max_top = p.height - t - 2;
  const double rib_width = std::max(0.8, rng.Uniform(0.5, 0.8) * t);
  auto spread = [&](int n, double half) {
    // n positions spread evenly over (-half, half), jittered by a fifth of a slot.
    std::vector<double> out;
    for (int i = 0; i < n; ++i) {
      const double slot = 2 * half / n;
      out.push_back(-half + slot * (i + 0.5) + rng.Uniform(-0.2, 0.2) * slot);
    }
    return out;
  };
  const double rib_top = rng.Uniform(t + 0.3 * (max_top - t), max_top);
  for (double y : spread(ribs_x, hy)) {
    layout.ribs.push_back({true, y, rib_width, rib_top});
  }
  for (double x : spread(ribs_y, hx)) {
    // Cross ribs may be lower than the main ones (a common stiffening pattern).
    layout.ribs.push_back(
        {false, x, rib_width, rng.Chance(0.5) ? rib_top : rng.Uniform(t + 3, rib_top)});
  }
  for (int b = 0; b < bosses; ++b) {
    for (int attempt = 0; attempt < 20; ++attempt) {
      BossSpec boss;
      boss.radius = rng.Uniform(2.5, 5.0);
      boss.x = rng.Uniform(-hx + boss.radius, hx - boss.radius);
      boss.y = rng.Uniform(-hy + boss.radius, hy - boss.radius);
      bool clear = hx > boss.radius && hy > boss.radius;
      for (const RibSpec& r : layout.ribs) {
        const double d = std::abs((r.along_x ? boss.y : boss.x) - r.offset);
        // 3 mm: more than the two foot fillets (<= 0.4 t each) need, so a boss never
        // touches a rib and stays its own protrusion group.
        clear = clear && d > boss.radius + r.width / 2 + 3;
      }
      for (const BossSpec& o : layout.bosses) {
        clear = clear && std::hypot(boss.x - o.x, boss.y - o.y) > boss.radius + o.radius + 3;
      }
      if (!clear) continue;
      boss.top_z = rng.Uniform(t + 5, max_top);
      if (rng.Chance(0.8)) {
        boss.hole_radius = rng.Uniform(0.35, 0.6) * boss.radius;
        boss.hole_depth = rng.Uniform(0.4, 0.85) * (boss.top_z - t - 1);
      }
      layout.bosses.push_back(boss);
      break;
    }
  }
  return layout;
}

}  // namespace shellseg::gen
