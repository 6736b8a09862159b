#include "tests/gen/box_shell.h"

#include <algorithm>
#include <cmath>

#include <BRepPrimAPI_MakeBox.hxx>
#include <gp_Pln.hxx>

#include "absl/strings/str_cat.h"

namespace shellseg::gen {

BoxShellParams RandomBoxShellParams(Rng& rng) {
  BoxShellParams p;
  p.length = rng.Uniform(60, 200);
  p.width = rng.Uniform(40, std::min(150.0, p.length));
  p.height = rng.Uniform(20, std::min(80.0, 0.8 * p.width));
  p.draft_deg = rng.Uniform(1, 5);
  p.thickness = rng.Uniform(1, 3);
  p.fillet_before_shell = rng.Chance(0.5);
  const double t = p.thickness;
  // Outer radii above the thickness, so the offset keeps a real inner fillet
  // (radius - t >= 1 mm) instead of a degenerate edge. Molded boxes always have rounded
  // vertical corners and at least one rounded bottom edge loop (which also keeps every
  // variant above 20 faces).
  p.vertical_fillet = rng.Uniform(t + 1, t + std::min(12.0, p.width / 6));
  p.bottom_fillet = rng.Uniform(t + 1, t + std::min(8.0, p.height / 5));
  if (!p.fillet_before_shell) {
    // Shelled sharp, then filleted: outer radius = inner radius + t keeps the wall
    // uniformly thick (a larger outer radius would cut through the inner corner).
    p.inner_vertical_fillet = rng.Uniform(1, std::min(8.0, p.width / 8));
    p.inner_bottom_fillet = rng.Uniform(1, std::min(6.0, p.height / 6));
    p.vertical_fillet = p.inner_vertical_fillet + t;
    p.bottom_fillet = p.inner_bottom_fillet + t;
    // Either bottom loop may stay sharp, not both; a round outer edge over a sharp
    // inner one stays below the thickness.
    const int sharp = rng.UniformInt(0, 3);  // 1: outer sharp, 2: inner sharp, else none
    if (sharp == 1) p.bottom_fillet = 0;
    if (sharp == 2) {
      p.inner_bottom_fillet = 0;
      p.bottom_fillet = rng.Uniform(0.5, 1.0) * t;
    }
  }
  // Rim fillets stay below half the thickness so the flat rim face survives.
  p.rim_outer_fillet = rng.Chance(0.5) ? rng.Uniform(0.2, 0.45) * t : 0;
  p.rim_inner_fillet = rng.Chance(0.5) ? rng.Uniform(0.2, 0.45) * t : 0;
  return p;
}

absl::StatusOr<LabeledShape> MakeBoxBlank(const BoxShellParams& p) {
  if (!(p.length > 0 && p.width > 0 && p.height > 0 && p.thickness > 0)) {
    return absl::InvalidArgumentError("box shell: dimensions must be positive");
  }
  if (p.draft_deg < 0 || p.draft_deg >= 30) {
    return absl::InvalidArgumentError("box shell: draft must be in [0, 30) degrees");
  }
  BRepPrimAPI_MakeBox make(gp_Pnt(-p.length / 2, -p.width / 2, 0), p.length, p.width, p.height);
  make.Build();
  const TopoDS_Face bottom = make.BottomFace();
  const TopoDS_Face top = make.TopFace();
  // BRepPrimAPI_MakeBox: Back = X min, Front = X max, Left = Y min, Right = Y max.
  const TopoDS_Face sides[4] = {make.BackFace(), make.FrontFace(), make.LeftFace(),
                                make.RightFace()};
  const char* side_names[4] = {"-X", "+X", "-Y", "+Y"};
  absl::StatusOr<LabeledShape> box =
      LabelShape(make.Shape(), [&](const TopoDS_Face& f) -> std::optional<FaceRole> {
        if (f.IsSame(bottom)) return Role(FaceType::kOuterBottom, "outer bottom");
        if (f.IsSame(top)) return Role(FaceType::kTransition, "opening cap");
        for (int i = 0; i < 4; ++i) {
          if (f.IsSame(sides[i])) {
            return Role(FaceType::kOuterWall, absl::StrCat("outer side wall ", side_names[i]));
          }
        }
        return std::nullopt;
      });
  if (!box.ok()) return box.status();
  if (p.draft_deg > 0) {
    // Neutral plane at the outer bottom; the walls lean outwards going up (+Z).
    box = Draft(*box, {sides[0], sides[1], sides[2], sides[3]}, gp_Dir(0, 0, 1),
                -p.draft_deg * M_PI / 180, gp_Pln(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1)));
    if (!box.ok()) return box.status();
  }
  if (!p.fillet_before_shell) return box;
  std::vector<FilletEdge> fillets;
  if (p.vertical_fillet > 0) {
    for (const TopoDS_Edge& e : EdgesBetween(*box, FaceType::kOuterWall, FaceType::kOuterWall)) {
      fillets.push_back({e, p.vertical_fillet});
    }
  }
  if (p.bottom_fillet > 0) {
    for (const TopoDS_Edge& e :
         EdgesBetween(*box, FaceType::kOuterWall, FaceType::kOuterBottom)) {
      fillets.push_back({e, p.bottom_fillet});
    }
  }
  return FilletEdges(*box, fillets);
}

absl::StatusOr<LabeledShape> MakeBoxShell(const BoxShellParams& p) {
  absl::StatusOr<LabeledShape> blank = MakeBoxBlank(p);
  if (!blank.ok()) return blank.status();
  absl::StatusOr<LabeledShape> shell = ShellThroughCap(*blank, p.thickness);
  if (!shell.ok()) return shell.status();
  if (!p.fillet_before_shell) {
    // Inner fillets first: an outer fillet of radius r_i + t is only clear of the inner
    // skin once the inner corner is rounded. Roles come from BlendRoles (inner
    // wall/bottom -> INNER_BOTTOM by 4.3's priority).
    std::vector<FilletEdge> inner, outer;
    if (p.inner_vertical_fillet > 0) {
      for (const TopoDS_Edge& e :
           EdgesBetween(*shell, FaceType::kInnerWall, FaceType::kInnerWall)) {
        inner.push_back({e, p.inner_vertical_fillet});
      }
    }
    if (p.inner_bottom_fillet > 0) {
      for (const TopoDS_Edge& e :
           EdgesBetween(*shell, FaceType::kInnerWall, FaceType::kInnerBottom)) {
        inner.push_back({e, p.inner_bottom_fillet});
      }
    }
    shell = FilletEdges(*shell, inner);
    if (!shell.ok()) return shell.status();
    if (p.vertical_fillet > 0) {
      for (const TopoDS_Edge& e :
           EdgesBetween(*shell, FaceType::kOuterWall, FaceType::kOuterWall)) {
        outer.push_back({e, p.vertical_fillet});
      }
    }
    if (p.bottom_fillet > 0) {
      for (const TopoDS_Edge& e :
           EdgesBetween(*shell, FaceType::kOuterWall, FaceType::kOuterBottom)) {
        outer.push_back({e, p.bottom_fillet});
      }
    }
    shell = FilletEdges(*shell, outer);
    if (!shell.ok()) return shell.status();
  }
  return FilletRim(*shell, p.rim_outer_fillet, p.rim_inner_fillet);
}

absl::StatusOr<LabeledShape> ShellThroughCap(const LabeledShape& blank, double thickness) {
  const std::vector<TopoDS_Face> cap = blank.FacesWith(FaceType::kTransition);
  if (cap.size() != 1) return absl::InternalError("shell: blank has no single opening cap");
  return ThickSolid(blank, cap, -thickness, InnerTwinRole, SimpleRimRole);
}

absl::StatusOr<LabeledShape> FilletRim(const LabeledShape& shell, double outer_radius,
                                       double inner_radius) {
  // Every edge between the rim and the outer (resp. inner) side, including the arcs
  // where the rim meets corner fillets.
  std::vector<FilletEdge> rim;
  if (outer_radius > 0) {
    for (const TopoDS_Edge& e : EdgesBetween(shell, FaceType::kTransition, FaceType::kOuterWall)) {
      rim.push_back({e, outer_radius});
    }
  }
  if (inner_radius > 0) {
    for (const TopoDS_Edge& e : EdgesBetween(shell, FaceType::kTransition, FaceType::kInnerWall)) {
      rim.push_back({e, inner_radius});
    }
  }
  return FilletEdges(shell, rim);
}

}  // namespace shellseg::gen
