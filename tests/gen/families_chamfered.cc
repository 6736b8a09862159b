// Family chamfered (families_chamfered.h): a drafted box with chamfered corners and bottom
// edges hollowed with MakeThickSolid, ribs, bosses and standoffs with chamfered tops and
// roots, holes with chamfered edges.
#include "tests/gen/families_chamfered.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <BRepAdaptor_Surface.hxx>
#include <BRepCheck_Analyzer.hxx>
#include <BRepGProp.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <GProp_GProps.hxx>
#include <Standard_Failure.hxx>
#include <TopoDS.hxx>
#include <gp_Ax2.hxx>

#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "tests/gen/families.h"
#include "tests/gen/labeled_shape.h"

namespace shellseg::gen {

using shell_blocks::Accepts;
using shell_blocks::BlockFace;
using shell_blocks::ShellDims;

std::string ChamferedRibName(int index) { return absl::StrCat("chamfered rib ", index); }
std::string ChamferedBossName(int index) { return absl::StrCat("chamfered boss ", index); }
std::string ChamferedHoleName(int index) { return absl::StrCat("chamfered hole ", index); }

double ChamferedHole::Perimeter() const { return square ? 8 * radius : 2 * M_PI * radius; }

// The inner bottom chamfer is the outer one offset by t: its horizontal reach from the
// inner wall is about bottom_chamfer - (2 - sqrt2) t (45 deg chamfer, small draft).
double ChamferedPlan::FlatHalfX() const {
  const double t = dims.thickness;
  return shell_blocks::HalfExtentAt(dims.plan.half_x, dims.plan, t, t) -
         std::max(0.0, bottom_chamfer - (2 - std::sqrt(2.0)) * t);
}
double ChamferedPlan::FlatHalfY() const {
  const double t = dims.thickness;
  return shell_blocks::HalfExtentAt(dims.plan.half_y, dims.plan, t, t) -
         std::max(0.0, bottom_chamfer - (2 - std::sqrt(2.0)) * t);
}

ChamferedPlan PlanChamfered(int variant, uint32_t seed) {
  Rng rng("chamfered", variant, seed);
  const int v = variant % 4;
  ChamferedPlan p;
  ShellDims& d = p.dims;
  d.thickness = rng.Uniform(1.8, 3.0);
  const double t = d.thickness;
  d.plan.half_x = rng.Uniform(42, 70);
  d.plan.half_y = rng.Uniform(30, std::min(46.0, d.plan.half_x));
  d.height = rng.Uniform(20, 38);
  d.plan.draft_rad = rng.Uniform(1, 4) * M_PI / 180;
  p.chamfer_corners = v == 0 || v == 2 || (v == 3 && rng.Chance(0.5));
  // Chamfers wide enough that the inner twin keeps a face (its width is the outer one's
  // less (2 - sqrt2) t for a 45 deg chamfer of a right angle).
  p.corner_chamfer = rng.Uniform(t + 1.5, t + 6);
  d.plan.corner_radius = p.chamfer_corners ? 0 : rng.Uniform(t + 1.5, t + 5.5);
  p.bottom_chamfer = v == 2 ? rng.Uniform(1.8 * t, 2.5 * t) : rng.Uniform(0.9 * t, 1.6 * t);
  d.bottom_radius = 0;
  if (v == 1 || (v == 3 && rng.Chance(0.5))) p.rim_chamfer = rng.Uniform(0.3, 0.45) * t;
  if (v == 1 || v == 2 || (v == 3 && rng.Chance(0.5))) p.root_chamfer = rng.Uniform(0.4, 0.8);

  const double fx = p.FlatHalfX(), fy = p.FlatHalfY();
  const double H = d.height;
  // Ribs in the middle; the other features in the two end bands x in +-[x_band0, fx].
  int n_ribs = v == 0 ? 2 : v == 1 ? 1 : v == 2 ? 0 : rng.UniformInt(0, 2);
  double x_band0 = 0.12 * fx;
  const double rib_x = n_ribs == 2 ? rng.Uniform(0.12, 0.22) * fx : 0;
  for (int i = 0; i < n_ribs; ++i) {
    ChamferedRib r;
    r.x = n_ribs == 2 ? (i == 0 ? -rib_x : rib_x) : 0;
    r.thickness = rng.Uniform(0.6, 0.9) * t + 0.4;
    r.top_z = rng.Uniform(0.45, 0.8) * H;
    r.top_chamfer = rng.Uniform(0.2, 0.35) * r.thickness;
    p.ribs.push_back(r);
  }
  if (n_ribs > 0) x_band0 = rib_x + 0.5 * t + 8;
  const double band_x = (x_band0 + fx) / 2;  // the end bands' centre line
  // Two bosses per end band at y = +-0.6 fy, a hole between them at y = 0.
  for (int side = -1; side <= 1; side += 2) {
    for (int k = -1; k <= 1; k += 2) {
      ChamferedBoss b;
      b.square = v == 1 || ((v == 2 || v == 3) && rng.Chance(0.5));
      b.x = side * band_x;
      b.y = k * 0.6 * fy;
      b.radius = rng.Uniform(2.8, 4.0);
      b.top_z = rng.Uniform(t + 5, H - 3);
      b.top_chamfer = rng.Uniform(0.3, 0.6);
      b.edge_chamfer = rng.Uniform(0.5, 1.0);
      b.hole_radius = rng.Uniform(0.9, 1.4);
      b.hole_depth = rng.Uniform(3, std::min(6.0, b.top_z - t - 1.5));
      b.hole_chamfer = rng.Uniform(0.25, 0.45);
      if (v == 3 && rng.Chance(0.25)) continue;  // some end bands keep one boss
      p.bosses.push_back(b);
    }
    if (v == 3 && rng.Chance(0.3)) continue;
    ChamferedHole h;
    h.square = v == 1 || (v >= 2 && rng.Chance(0.5));
    h.x = side * band_x;
    h.y = 0;
    h.radius = rng.Uniform(2, 3);
    h.chamfer = rng.Uniform(0.3, 0.45) * t;
    h.outer_chamfer = v == 0 || (v != 1 && rng.Chance(0.5));
    p.holes.push_back(h);
  }
  return p;
}

namespace {

bool HasPrefix(const FaceRole& r, absl::string_view prefix) {
  return absl::StartsWith(r.origin, prefix);
}

absl::Status Context(const absl::Status& s, absl::string_view what) {
  return absl::Status(s.code(), absl::StrCat(what, ": ", s.message()));
}

absl::Status Named(const absl::Status& s, int variant) {
  return absl::Status(s.code(), absl::StrCat("chamfered-", variant, ": ", s.message()));
}

// The outer skin or the mid-surface solid: the drafted box inset by `inset`, corners
// chamfered (chamfer distance less (2 - sqrt2) inset, the offset of the outer chamfer)
// or rounded (Block), bottom edges chamfered likewise.
absl::StatusOr<LabeledShape> ChamferedBlock(const ChamferedPlan& p, double inset, double z1,
                                            const FaceRole& wall, const FaceRole& bottom,
                                            const FaceRole& top, const FaceRole& corner,
                                            const FaceRole& bottom_chamfer) {
  const double shrink = (2 - std::sqrt(2.0)) * inset;
  shell_blocks::Plan sharp = p.dims.plan;
  sharp.corner_radius = inset;  // corners chamfered or rounded below
  absl::StatusOr<LabeledShape> block =
      shell_blocks::Block(sharp, inset, inset, z1, 0, [&](BlockFace f) {
        switch (f) {
          case BlockFace::kBottom: return bottom;
          case BlockFace::kTop: return top;
          default: {
            FaceRole r = wall;
            r.origin = shell_blocks::SideOrigin(wall.origin, f);
            return r;
          }
        }
      });
  if (!block.ok()) return block.status();
  if (p.chamfer_corners) {
    std::vector<FilletEdge> edges;
    for (const TopoDS_Edge& e : EdgesWhere(*block, [](const FaceRole& a, const FaceRole& b) {
           return a.origin != b.origin && shell_blocks::IsBlockSide(a) &&
                  shell_blocks::IsBlockSide(b);
         })) {
      edges.push_back({e, p.corner_chamfer - shrink});
    }
    block = ChamferEdges(*block, edges, corner);
    if (!block.ok()) return block.status();
  }
  std::vector<FilletEdge> edges;
  for (const TopoDS_Edge& e : EdgesWhere(*block, [&](const FaceRole& a, const FaceRole& b) {
         return a.origin == bottom.origin && b.origin != bottom.origin;
       })) {
    edges.push_back({e, p.bottom_chamfer - shrink});
  }
  block = ChamferEdges(*block, edges, bottom_chamfer);
  if (!block.ok() || p.chamfer_corners) return block;
  // Rounded corners: OCCT cannot chamfer along a drafted corner round, so the sharp box
  // is chamfered first and the corners rounded after, down through the two bottom
  // chamfers' meeting edge (BlendRoles: OUTER_WALL corner, {OUTER_WALL, OUTER_BOTTOM}
  // between the chamfers).
  std::vector<FilletEdge> rounds;
  for (const TopoDS_Edge& e : EdgesWhere(*block, [&](const FaceRole& a, const FaceRole& b) {
         return (a.origin != b.origin && shell_blocks::IsBlockSide(a) &&
                 shell_blocks::IsBlockSide(b)) ||
                (a.origin == bottom_chamfer.origin && b.origin == bottom_chamfer.origin);
       })) {
    rounds.push_back({e, p.dims.plan.corner_radius - inset});
  }
  return FilletEdges(*block, rounds);
}

// Labels a primitive's faces: the planar face whose centroid is highest gets `top`, the
// others `other` (both INNER_PROTRUSION; the split only selects the edges to chamfer).
absl::StatusOr<LabeledShape> TopAndRest(const TopoDS_Shape& shape, const FaceRole& top,
                                        const FaceRole& other) {
  double best = -1e300;
  TopoDS_Shape top_face;
  const TopTools_IndexedMapOfShape faces = FaceMap(shape);
  for (int i = 1; i <= faces.Extent(); ++i) {
    const TopoDS_Face f = TopoDS::Face(faces(i));
    if (BRepAdaptor_Surface(f, false).GetType() != GeomAbs_Plane) continue;
    GProp_GProps props;
    BRepGProp::SurfaceProperties(f, props);
    if (props.CentreOfMass().Z() > best) {
      best = props.CentreOfMass().Z();
      top_face = f;
    }
  }
  return LabelShape(shape, [&](const TopoDS_Face& f) -> std::optional<FaceRole> {
    return f.IsSame(top_face) ? top : other;
  });
}

absl::StatusOr<LabeledShape> Rib(const ChamferedRib& r, int index, double far,
                                 const LabeledShape& mid) {
  const std::string name = ChamferedRibName(index);
  const FaceRole top = Role(FaceType::kInnerProtrusion, name + " top (inner protrusion, 4.3.4)");
  const FaceRole side =
      Role(FaceType::kInnerProtrusion, name + " side (inner protrusion, 4.3.1 (3), 4.3.4)");
  absl::StatusOr<LabeledShape> box;
  try {
    BRepPrimAPI_MakeBox make(gp_Pnt(r.x - r.thickness / 2, -far, 0),
                             gp_Pnt(r.x + r.thickness / 2, far, r.top_z));
    make.Build();
    const TopoDS_Face top_face = make.TopFace(), s0 = make.BackFace(), s1 = make.FrontFace();
    box = LabelShape(make.Shape(), [&](const TopoDS_Face& f) -> std::optional<FaceRole> {
      if (f.IsSame(top_face)) return top;
      if (f.IsSame(s0) || f.IsSame(s1)) return side;
      return Role(FaceType::kInnerProtrusion, name + " end (buried in the wall)");
    });
  } catch (const Standard_Failure& e) {
    return absl::InternalError(absl::StrCat(name, ": ", OcctMessage(e)));
  }
  if (!box.ok()) return box.status();
  std::vector<FilletEdge> edges;
  for (const TopoDS_Edge& e : EdgesWhere(*box, [&](const FaceRole& a, const FaceRole& b) {
         return a.origin == top.origin && b.origin == side.origin;
       })) {
    edges.push_back({e, r.top_chamfer});
  }
  box = ChamferEdges(*box, edges,
                     Role(FaceType::kInnerProtrusion,
                          name + " top chamfer (edge-connected to the rib, 4.3.4 (1))"));
  if (!box.ok()) return box.status();
  return Common(*box, mid);
}

absl::StatusOr<LabeledShape> Boss(const ChamferedBoss& b, int index, double z0) {
  const std::string name = ChamferedBossName(index);
  const std::string what = b.square ? " (square standoff)" : " (round boss)";
  const FaceRole top =
      Role(FaceType::kInnerProtrusion, name + what + " top (inner protrusion, 4.3.4)");
  const FaceRole side =
      Role(FaceType::kInnerProtrusion, name + what + " side (inner protrusion, 4.3.4)");
  absl::StatusOr<LabeledShape> boss;
  try {
    const TopoDS_Shape shape =
        b.square ? BRepPrimAPI_MakeBox(gp_Pnt(b.x - b.radius, b.y - b.radius, z0),
                                       gp_Pnt(b.x + b.radius, b.y + b.radius, b.top_z))
                       .Shape()
                 : BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(b.x, b.y, z0), gp_Dir(0, 0, 1)),
                                            b.radius, b.top_z - z0)
                       .Shape();
    boss = TopAndRest(shape, top, side);
  } catch (const Standard_Failure& e) {
    return absl::InternalError(absl::StrCat(name, ": ", OcctMessage(e)));
  }
  if (!boss.ok()) return boss.status();
  if (b.square) {
    // Vertical edges first (side to side), then the whole top loop.
    std::vector<FilletEdge> edges;
    for (const TopoDS_Edge& e : EdgesWhere(*boss, [&](const FaceRole& a, const FaceRole& c) {
           return a.origin == side.origin && c.origin == side.origin;
         })) {
      edges.push_back({e, b.edge_chamfer});
    }
    boss = ChamferEdges(*boss, edges,
                        Role(FaceType::kInnerProtrusion,
                             name + " edge chamfer (a side of the standoff, 4.3.4 (1))"));
    if (!boss.ok()) return boss.status();
  }
  std::vector<FilletEdge> edges;
  for (const TopoDS_Edge& e : EdgesWhere(*boss, [&](const FaceRole& a, const FaceRole& c) {
         return a.origin == top.origin && c.origin != top.origin;
       })) {
    edges.push_back({e, b.top_chamfer});
  }
  return ChamferEdges(*boss, edges,
                      Role(FaceType::kInnerProtrusion,
                           name + " top chamfer (edge-connected to the boss, 4.3.4 (1))"));
}

bool IsFeature(const FaceRole& r) {
  return HasPrefix(r, "chamfered rib") || HasPrefix(r, "chamfered boss");
}

absl::StatusOr<LabeledShape> BuildShape(const ChamferedPlan& p) {
  const ShellDims& d = p.dims;
  const double t = d.thickness;
  const FaceRole rim = Role(FaceType::kTransition, "rim");
  absl::StatusOr<LabeledShape> blank = ChamferedBlock(
      p, 0, d.height, Role(FaceType::kOuterWall, "outer wall"),
      Role(FaceType::kOuterBottom, "outer bottom"), rim,
      Role(FaceType::kOuterWall, absl::StrCat(kOuterCornerChamfer, " (a vertical wall face)")),
      RoleSet({FaceType::kOuterWall, FaceType::kOuterBottom},
              absl::StrCat(kOuterBottomChamfer,
                           " (stands for the wall/bottom blend: ambiguous, 4.4.1)")));
  if (!blank.ok()) return blank.status();
  // Hollowed as CAD users do; where OCCT cannot, the same inner skin is cut out.
  // (Rounded corners: OCCT's offset of the round/chamfer corner patches can take minutes,
  // so those parts get the cut-out inner skin directly.)
  absl::StatusOr<LabeledShape> part = absl::InternalError("not hollowed");
  if (p.chamfer_corners) {
    part = ThickSolid(*blank, blank->FacesWith(FaceType::kTransition), -t, InnerTwinRole,
                      SimpleRimRole);
  }
  if (!part.ok() || !part->Validate("chamfered shell").ok() ||
      !BRepCheck_Analyzer(part->shape).IsValid()) {
    absl::StatusOr<LabeledShape> cavity = ChamferedBlock(
        p, t, d.height + 5, Role(FaceType::kInnerWall, "inner wall"),
        Role(FaceType::kInnerBottom, "inner bottom"),
        Role(FaceType::kTransition, "cavity cap (outside the part)"),
        Role(FaceType::kInnerWall, "inner corner chamfer (4.3.1 (1))"),
        Role(FaceType::kInnerBottom,
             "inner bottom chamfer (concave outer loop, 4.3.2 (1); 4.3 intro)"));
    if (!cavity.ok()) return cavity.status();
    part = Cut(*blank, *cavity);
    if (!part.ok()) return part.status();
  }
  if (p.rim_chamfer > 0) {
    std::vector<FilletEdge> edges;
    for (const TopoDS_Edge& e :
         EdgesBetween(*part, FaceType::kTransition, FaceType::kInnerWall)) {
      edges.push_back({e, p.rim_chamfer});
    }
    part = ChamferEdges(*part, edges,
                        Role(FaceType::kTransition,
                             absl::StrCat(kRimChamfer,
                                          " (part of the rim, as a rim fillet, 4.2.4)")));
    if (!part.ok()) return part.status();
  }

  // Ribs clipped to the mid-surface solid (roots buried in the shell), bosses from the
  // middle of the bottom slab.
  // Distinct origins: ChamferedBlock selects its edges by them.
  auto buried = [](const char* what) {
    return Role(FaceType::kInnerProtrusion, absl::StrCat("root (buried in the shell): ", what));
  };
  absl::StatusOr<LabeledShape> mid =
      ChamferedBlock(p, t / 2, d.height + 5, buried("side"), buried("bottom"),
                     buried("cap"), buried("corner"), buried("bottom chamfer"));
  if (!mid.ok()) return Context(mid.status(), "mid-surface solid");
  const double far = d.plan.half_x + d.plan.half_y + 10;
  std::vector<LabeledShape> inside;
  for (size_t i = 0; i < p.ribs.size(); ++i) {
    absl::StatusOr<LabeledShape> rib = Rib(p.ribs[i], static_cast<int>(i), far, *mid);
    if (!rib.ok()) return rib.status();
    inside.push_back(*std::move(rib));
  }
  for (size_t i = 0; i < p.bosses.size(); ++i) {
    absl::StatusOr<LabeledShape> boss = Boss(p.bosses[i], static_cast<int>(i), t / 2);
    if (!boss.ok()) return Context(boss.status(), "boss");
    inside.push_back(*std::move(boss));
  }
  if (!inside.empty()) {
    part = Fuse(*part, MakeCompound(inside));
    if (!part.ok()) return part.status();
  }
  // Root chamfers (4.3 intro: protrusion first): on the floor and up the walls; if OCCT
  // cannot end them where a rib meets the wall, on the floor only, else none.
  if (p.root_chamfer > 0) {
    const FaceRole root = Role(FaceType::kInnerProtrusion,
                               "chamfered rib/boss root chamfer (protrusion first, 4.3 intro)");
    for (bool walls : {true, false}) {
      std::vector<FilletEdge> edges;
      for (const TopoDS_Edge& e : EdgesWhere(*part, [&](const FaceRole& a, const FaceRole& b) {
             return IsFeature(a) && (Accepts(b, FaceType::kInnerBottom) ||
                                     (walls && Accepts(b, FaceType::kInnerWall)));
           })) {
        edges.push_back({e, p.root_chamfer});
      }
      absl::StatusOr<LabeledShape> chamfered = ChamferEdges(*part, edges, root);
      if (chamfered.ok()) {
        part = *std::move(chamfered);
        break;
      }
    }
  }
  // Blind holes in the round bosses, then their countersinks.
  std::vector<LabeledShape> cuts;
  try {
    for (size_t i = 0; i < p.bosses.size(); ++i) {
      const ChamferedBoss& b = p.bosses[i];
      if (b.square) continue;
      absl::StatusOr<LabeledShape> hole = LabelAll(
          BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(b.x, b.y, b.top_z - b.hole_depth),
                                          gp_Dir(0, 0, 1)),
                                   b.hole_radius, b.hole_depth + 1)
              .Shape(),
          Role(FaceType::kInnerProtrusion,
               absl::StrCat(ChamferedBossName(static_cast<int>(i)),
                            " screw hole (blind hole in the boss: 4.3.4 (1))")));
      if (!hole.ok()) return hole.status();
      cuts.push_back(*std::move(hole));
    }
  } catch (const Standard_Failure& e) {
    return absl::InternalError(absl::StrCat("boss holes: ", OcctMessage(e)));
  }
  if (!cuts.empty()) {
    part = Cut(*part, MakeCompound(cuts));
    if (!part.ok()) return part.status();
    std::vector<FilletEdge> edges;
    for (const TopoDS_Edge& e : EdgesWhere(*part, [&](const FaceRole& a, const FaceRole& b) {
           return absl::StrContains(a.origin, "screw hole") &&
                  absl::StrContains(b.origin, " top (");
         })) {
      edges.push_back({e, p.bosses[0].hole_chamfer});
    }
    part = ChamferEdges(*part, edges,
                        Role(FaceType::kInnerProtrusion,
                             "chamfered boss countersink (of its blind hole, 4.3.4 (1))"));
    if (!part.ok()) return Context(part.status(), "countersinks");
  }
  // Holes through the flat bottom, then their chamfers (part of the opening, paper 3).
  cuts.clear();
  try {
    for (size_t i = 0; i < p.holes.size(); ++i) {
      const ChamferedHole& h = p.holes[i];
      const TopoDS_Shape shape =
          h.square ? BRepPrimAPI_MakeBox(gp_Pnt(h.x - h.radius, h.y - h.radius, -1),
                                         gp_Pnt(h.x + h.radius, h.y + h.radius, t + 1))
                         .Shape()
                   : BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(h.x, h.y, -1), gp_Dir(0, 0, 1)),
                                              h.radius, t + 2)
                         .Shape();
      absl::StatusOr<LabeledShape> hole = LabelAll(
          shape, Role(FaceType::kThroughHole,
                      absl::StrCat(ChamferedHoleName(static_cast<int>(i)),
                                   ": through the bottom below l_max (paper 3, holes)")));
      if (!hole.ok()) return hole.status();
      cuts.push_back(*std::move(hole));
    }
  } catch (const Standard_Failure& e) {
    return absl::InternalError(absl::StrCat("holes: ", OcctMessage(e)));
  }
  if (!cuts.empty()) {
    part = Cut(*part, MakeCompound(cuts));
    if (!part.ok()) return part.status();
    std::vector<FilletEdge> edges;
    for (size_t i = 0; i < p.holes.size(); ++i) {
      const ChamferedHole& h = p.holes[i];
      const std::string name = ChamferedHoleName(static_cast<int>(i)) + ":";
      const FaceType skin = h.outer_chamfer ? FaceType::kOuterBottom : FaceType::kInnerBottom;
      for (const TopoDS_Edge& e : EdgesWhere(*part, [&](const FaceRole& a, const FaceRole& b) {
             return HasPrefix(a, name) && Accepts(b, skin);
           })) {
        edges.push_back({e, h.chamfer});
      }
    }
    part = ChamferEdges(*part, edges,
                        Role(FaceType::kThroughHole,
                             "chamfered hole chamfer (part of the opening, paper 3)"));
    if (!part.ok()) return Context(part.status(), "hole chamfers");
  }
  return part;
}

}  // namespace

absl::StatusOr<LabeledPart> BuildChamfered(int variant, uint32_t seed) {
  const ChamferedPlan plan = PlanChamfered(variant, seed);
  absl::StatusOr<LabeledShape> shape = BuildShape(plan);
  if (!shape.ok()) return Named(shape.status(), variant);
  // Few, separate features: NON_CONCAVE wall (3, Fig. 3b) and bottom (4.4.2); flat rim.
  return FinishPart("chamfered", variant, seed, *shape, PartTypes{});
}

}  // namespace shellseg::gen
