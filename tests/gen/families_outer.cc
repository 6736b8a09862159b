// GEN-B families with complex outer faces (paper section 3, Figs. 1c and 3; 4.4):
//   outer_sparse   sparse outer protrusions (bosses, pads, a raised logo): NON_CONCAVE wall
//   outer_ribs     continuous outer ribs dividing the outer walls (Fig. 3a): CONCAVE wall
//   flange         a lip around the rim stepping outwards (Fig. 1c): FLANGE faces
//   concave_bottom outer bottom sunken into the part (Fig. 3c): CONCAVE bottom
// plus the block kit (namespace shell_blocks) that families_rim.cc builds on too.
//
// Every part is made of "blocks": boxes whose side faces are drafted about z = 0 and whose
// vertical edges are filleted. A block inset by d has its side faces offset by exactly d
// from the block it is inset from (same draft, corner radius - d), so a cavity inset by the
// thickness t is a shell of constant thickness, and an outward inset (d < 0) gives ribs and
// flanges that follow the wall at constant height. Each block face gets its role when the
// block is made; every later operation carries roles through OCCT's history
// (tests/gen/labeled_shape.h), so no face is ever typed by looking at its geometry.
#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <BRepAdaptor_Surface.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakePolygon.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCone.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRepPrimAPI_MakePrism.hxx>
#include <BRep_Tool.hxx>
#include <Standard_Failure.hxx>
#include <TopExp.hxx>
#include <TopTools_IndexedDataMapOfShapeListOfShape.hxx>
#include <TopoDS.hxx>
#include <gp_Ax2.hxx>
#include <gp_Pnt2d.hxx>
#include <gp_Pln.hxx>

#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "tests/gen/families.h"
#include "tests/gen/labeled_shape.h"
#include "tests/gen/shell_blocks.h"

namespace shellseg::gen {
namespace shell_blocks {

double HalfExtentAt(double half_at_zero, const Plan& plan, double inset, double z) {
  return half_at_zero - inset / std::cos(plan.draft_rad) + z * std::tan(plan.draft_rad);
}

absl::StatusOr<LabeledShape> Block(const Plan& plan, double inset, double z0, double z1,
                                   double bottom_radius, const BlockRoleFn& role_of) {
  const double hx = plan.half_x - inset / std::cos(plan.draft_rad);
  const double hy = plan.half_y - inset / std::cos(plan.draft_rad);
  const double corner = plan.corner_radius - inset;
  if (!(hx > 0 && hy > 0 && z1 > z0)) {
    return absl::InvalidArgumentError(absl::StrCat("block inset ", inset, " of plan ",
                                                   plan.half_x, "x", plan.half_y,
                                                   " is empty"));
  }
  LabeledShape block;
  try {
    BRepPrimAPI_MakeBox make(gp_Pnt(-hx, -hy, z0), gp_Pnt(hx, hy, z1));
    make.Build();
    const TopoDS_Face bottom = make.BottomFace();
    const TopoDS_Face top = make.TopFace();
    // BRepPrimAPI_MakeBox: Back = XMin, Front = XMax, Left = YMin, Right = YMax.
    const TopoDS_Face x_neg = make.BackFace();
    const TopoDS_Face x_pos = make.FrontFace();
    const TopoDS_Face y_neg = make.LeftFace();
    const TopoDS_Face y_pos = make.RightFace();
    absl::StatusOr<LabeledShape> labeled =
        LabelShape(make.Shape(), [&](const TopoDS_Face& f) -> std::optional<FaceRole> {
          if (f.IsSame(bottom)) return role_of(BlockFace::kBottom);
          if (f.IsSame(top)) return role_of(BlockFace::kTop);
          if (f.IsSame(x_neg)) return role_of(BlockFace::kSideXNeg);
          if (f.IsSame(x_pos)) return role_of(BlockFace::kSideXPos);
          if (f.IsSame(y_neg)) return role_of(BlockFace::kSideYNeg);
          if (f.IsSame(y_pos)) return role_of(BlockFace::kSideYPos);
          return std::nullopt;
        });
    if (!labeled.ok()) return labeled.status();
    block = *std::move(labeled);
    if (plan.draft_rad != 0) {
      // Neutral plane z = 0 for every block, so insets stay exact offsets. A negative
      // angle about +Z leans the sides outwards going up (the part releases along +Z).
      absl::StatusOr<LabeledShape> drafted =
          Draft(block, {x_neg, x_pos, y_neg, y_pos}, gp_Dir(0, 0, 1), -plan.draft_rad,
                gp_Pln(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1)));
      if (!drafted.ok()) return drafted.status();
      block = *std::move(drafted);
    }
  } catch (const Standard_Failure& e) {
    return absl::InternalError(absl::StrCat("block: ", e.GetMessageString()));
  }
  // Vertical (drafted) corner edges and bottom edges in one fillet: OCCT then blends the
  // corners with faces that survive the STEP round trip unchanged (filleting the bottom
  // loop after the corners gives approximated patches whose area drifts on read-back).
  std::vector<FilletEdge> fillets;
  if (corner > kMinRadius) {
    for (const TopoDS_Edge& e : SelectEdges(block, [](const FaceRole& a, const FaceRole& b) {
           return a.origin != b.origin && IsBlockSide(a) && IsBlockSide(b);
         })) {
      fillets.push_back({e, corner});
    }
  }
  if (bottom_radius > kMinRadius) {
    const FaceRole bottom_role = role_of(BlockFace::kBottom);
    for (const TopoDS_Edge& e :
         SelectEdges(block, [&](const FaceRole& a, const FaceRole& b) {
           return a.origin == bottom_role.origin && b.origin != a.origin;
         })) {
      fillets.push_back({e, bottom_radius});
    }
  }
  if (!fillets.empty()) {
    absl::StatusOr<LabeledShape> filleted = FilletEdges(block, fillets);
    if (!filleted.ok()) return filleted.status();
    block = *std::move(filleted);
  }
  return block;
}

bool IsBlockSide(const FaceRole& r) {
  // Side faces and the corner fillets between them (the fillet origin names both sides).
  return absl::StrContains(r.origin, kSideTag);
}

std::vector<TopoDS_Edge> SelectEdges(const LabeledShape& s, const EdgePredicate& between) {
  std::vector<TopoDS_Edge> out;
  TopTools_IndexedDataMapOfShapeListOfShape edge_faces;
  TopExp::MapShapesAndAncestors(s.shape, TopAbs_EDGE, TopAbs_FACE, edge_faces);
  for (int i = 1; i <= edge_faces.Extent(); ++i) {
    const TopTools_ListOfShape& faces = edge_faces(i);
    if (faces.Extent() != 2) continue;
    const TopoDS_Edge edge = TopoDS::Edge(edge_faces.FindKey(i));
    if (BRep_Tool::Degenerated(edge)) continue;
    const FaceRole* a = s.RoleOf(faces.First());
    const FaceRole* b = s.RoleOf(faces.Last());
    if (a == nullptr || b == nullptr || faces.First().IsSame(faces.Last())) continue;
    if (between(*a, *b) || between(*b, *a)) out.push_back(edge);
  }
  return out;
}

absl::StatusOr<LabeledShape> FilletSelected(const LabeledShape& s, const EdgePredicate& between,
                                            double radius) {
  if (radius <= kMinRadius) return s;
  std::vector<FilletEdge> fillets;
  for (const TopoDS_Edge& e : SelectEdges(s, between)) fillets.push_back({e, radius});
  if (fillets.empty()) return s;
  return FilletEdges(s, fillets);
}

absl::StatusOr<LabeledShape> FilletRimInside(const LabeledShape& s, double radius) {
  return FilletSelected(
      s,
      [](const FaceRole& a, const FaceRole& b) {
        return !a.fillet && Accepts(a, FaceType::kTransition) && Accepts(b, FaceType::kInnerWall);
      },
      radius);
}

bool OriginIs(const FaceRole& r, std::string_view origin) {
  return !r.fillet && r.origin == origin;
}

bool Accepts(const FaceRole& r, FaceType t) {
  return std::find(r.accepted.begin(), r.accepted.end(), t) != r.accepted.end();
}

ShellDims RandomShellDims(Rng& rng, double min_thickness, double max_thickness) {
  ShellDims d;
  d.thickness = rng.Uniform(min_thickness, max_thickness);
  const double t = d.thickness;
  d.plan.half_x = rng.Uniform(35, 80);
  d.plan.half_y = rng.Uniform(25, std::min(60.0, d.plan.half_x));
  d.height = rng.Uniform(22, std::min(55.0, 1.2 * d.plan.half_y));
  d.plan.draft_rad = rng.Uniform(1, 5) * M_PI / 180;
  // Outer radii above the thickness so the cavity keeps a real fillet (radius - t).
  d.plan.corner_radius = rng.Uniform(t + 1.5, t + std::min(10.0, d.plan.half_y / 4));
  d.bottom_radius = rng.Uniform(t + 0.8, t + std::min(5.0, d.height / 6));
  return d;
}

absl::StatusOr<LabeledShape> OuterBody(const ShellDims& d, double top_z,
                                       const FaceRole& top_role) {
  return Block(d.plan, 0, 0, top_z, d.bottom_radius, [&](BlockFace f) {
    switch (f) {
      case BlockFace::kBottom: return Role(FaceType::kOuterBottom, "outer bottom");
      case BlockFace::kTop: return top_role;
      default: return Role(FaceType::kOuterWall, SideOrigin("outer wall", f));
    }
  });
}

absl::StatusOr<LabeledShape> Cavity(const ShellDims& d, double bottom_z, double bottom_radius) {
  // The cavity rises above the rim so cutting it opens the shell at the top.
  return Block(d.plan, d.thickness, bottom_z, d.height + 5, bottom_radius, [&](BlockFace f) {
                 switch (f) {
                   case BlockFace::kBottom: return Role(FaceType::kInnerBottom, "inner bottom");
                   case BlockFace::kTop: return Role(FaceType::kTransition, "cavity cap");
                   default: return Role(FaceType::kInnerWall, SideOrigin("inner wall", f));
                 }
               });
}

std::string SideOrigin(std::string_view what, BlockFace f) {
  // Only the four sides carry kSideTag: IsBlockSide must never match a top or bottom.
  switch (f) {
    case BlockFace::kSideXNeg: return absl::StrCat(std::string(what), " ", kSideTag, "-X)");
    case BlockFace::kSideXPos: return absl::StrCat(std::string(what), " ", kSideTag, "+X)");
    case BlockFace::kSideYNeg: return absl::StrCat(std::string(what), " ", kSideTag, "-Y)");
    case BlockFace::kSideYPos: return absl::StrCat(std::string(what), " ", kSideTag, "+Y)");
    case BlockFace::kBottom: return absl::StrCat(std::string(what), " (bottom)");
    case BlockFace::kTop: return absl::StrCat(std::string(what), " (top)");
  }
  return std::string(what);
}

absl::StatusOr<LabeledShape> SlabTool(const ShellDims& d, double z0, double z1,
                                      const FaceRole& bottom_role, const FaceRole& other) {
  const double big = 2 * (d.plan.half_x + d.height + 20);
  LabeledShape slab;
  try {
    BRepPrimAPI_MakeBox make(gp_Pnt(-big, -big, z0), gp_Pnt(big, big, z1));
    make.Build();
    const TopoDS_Face bottom = make.BottomFace();
    return LabelShape(make.Shape(), [&](const TopoDS_Face& f) -> std::optional<FaceRole> {
      return f.IsSame(bottom) ? bottom_role : other;
    });
  } catch (const Standard_Failure& e) {
    return absl::InternalError(absl::StrCat("slab: ", e.GetMessageString()));
  }
}

}  // namespace shell_blocks

namespace {

using shell_blocks::Accepts;
using shell_blocks::BlockFace;
using shell_blocks::OriginIs;
using shell_blocks::ShellDims;

constexpr FaceType kOuterProtrusion = FaceType::kOuterProtrusion;

// A labeled tool solid: every face gets `role` (a boss, a pad, a rib...).
absl::StatusOr<LabeledShape> ToolSolid(const std::function<TopoDS_Shape()>& make,
                                       const FaceRole& role) {
  try {
    return LabelAll(make(), role);
  } catch (const Standard_Failure& e) {
    return absl::InternalError(absl::StrCat("tool solid (", role.origin,
                                            "): ", e.GetMessageString()));
  }
}

// The shell opened at the top: outer body minus the cavity (cavity bottom at z = t).
// The inner bottom fillet defaults to the offset of the outer one (radius - t).
absl::StatusOr<LabeledShape> CutCavity(const LabeledShape& body, const ShellDims& d,
                                       double cavity_bottom_z, double bottom_radius = -1) {
  absl::StatusOr<LabeledShape> cavity = shell_blocks::Cavity(
      d, cavity_bottom_z,
      bottom_radius >= 0 ? bottom_radius : std::max(0.0, d.bottom_radius - d.thickness));
  if (!cavity.ok()) return cavity.status();
  return Cut(body, *cavity);
}

// Optional rim fillets of a simple transition (4.2.4: they are TRANSITION faces).
absl::StatusOr<LabeledShape> FilletRim(const LabeledShape& s, double outer_r, double inner_r) {
  absl::StatusOr<LabeledShape> out = shell_blocks::FilletSelected(
      s,
      [](const FaceRole& a, const FaceRole& b) {
        return !a.fillet && Accepts(a, FaceType::kTransition) && Accepts(b, FaceType::kOuterWall);
      },
      outer_r);
  if (!out.ok()) return out;
  return shell_blocks::FilletSelected(
      *out,
      [](const FaceRole& a, const FaceRole& b) {
        return !a.fillet && Accepts(a, FaceType::kTransition) && Accepts(b, FaceType::kInnerWall);
      },
      inner_r);
}

// ---- Placement of sparse features --------------------------------------------------

// Where a feature sits: on one of the four outer walls (u along the wall, z up) or on
// the outer bottom (u = x, v = y).
enum class Surface { kWallXPos, kWallXNeg, kWallYPos, kWallYNeg, kBottom };

struct Footprint {
  Surface surface;
  double u, v, radius;  // bounding circle in the surface's (u, v)
};

bool Overlaps(const std::vector<Footprint>& placed, const Footprint& f, double gap) {
  for (const Footprint& p : placed) {
    if (p.surface != f.surface) continue;
    if (std::hypot(p.u - f.u, p.v - f.v) < p.radius + f.radius + gap) return true;
  }
  return false;
}

// Outward normal (in XY) and tangent of a wall, and its half extent at z = 0.
struct WallFrame {
  gp_Dir normal, tangent;
  double half_offset;  // distance of the outer wall from the Z axis at z = 0
  double half_length;  // half extent of the wall along `tangent` at z = 0
};

WallFrame FrameOf(Surface s, const ShellDims& d) {
  switch (s) {
    case Surface::kWallXPos:
      return {gp_Dir(1, 0, 0), gp_Dir(0, 1, 0), d.plan.half_x, d.plan.half_y};
    case Surface::kWallXNeg:
      return {gp_Dir(-1, 0, 0), gp_Dir(0, -1, 0), d.plan.half_x, d.plan.half_y};
    case Surface::kWallYPos:
      return {gp_Dir(0, 1, 0), gp_Dir(-1, 0, 0), d.plan.half_y, d.plan.half_x};
    default:
      return {gp_Dir(0, -1, 0), gp_Dir(1, 0, 0), d.plan.half_y, d.plan.half_x};
  }
}

// A feature leaving a wall along its outward normal: it starts inside the cavity region
// (removed by the cavity cut, so the inner wall stays whole) and ends `protrude` beyond
// the drafted wall over its whole height range [zc - half_z, zc + half_z].
struct WallSpan {
  double start, length;
};
WallSpan WallFeatureSpan(const WallFrame& w, const ShellDims& d, double zc, double half_z,
                         double protrude) {
  const double tan_d = std::tan(d.plan.draft_rad);
  const double wall_low = w.half_offset + (zc - half_z) * tan_d;
  const double wall_high = w.half_offset + (zc + half_z) * tan_d;
  const double start = wall_low - d.thickness / std::cos(d.plan.draft_rad) - 1.0;
  return {start, wall_high + protrude - start};
}

gp_Pnt OnWall(const WallFrame& w, double along_normal, double u, double z) {
  return gp_Pnt(w.normal.X() * along_normal + w.tangent.X() * u,
                w.normal.Y() * along_normal + w.tangent.Y() * u, z);
}

// Letter outlines for the raised logo (unit: stroke width w, letter height h).
std::vector<gp_Pnt2d> LetterOutline(char letter, double w, double h) {
  const double a = 0.4 * h;  // half width of the letter
  switch (letter) {
    case 'T':
      return {{-a, h / 2}, {a, h / 2}, {a, h / 2 - w}, {w / 2, h / 2 - w},
              {w / 2, -h / 2}, {-w / 2, -h / 2}, {-w / 2, h / 2 - w}, {-a, h / 2 - w}};
    case 'L':
      return {{-a, h / 2}, {-a + w, h / 2}, {-a + w, -h / 2 + w}, {a, -h / 2 + w},
              {a, -h / 2}, {-a, -h / 2}};
    default:  // 'U'
      return {{-a, h / 2}, {-a + w, h / 2}, {-a + w, -h / 2 + w}, {a - w, -h / 2 + w},
              {a - w, h / 2}, {a, h / 2}, {a, -h / 2}, {-a, -h / 2}};
  }
}

// A letter raised `height` below the outer bottom (z = 0), rooted inside the bottom.
TopoDS_Shape LetterSolid(char letter, double w, double h, double cx, double cy, double root_z,
                         double height) {
  BRepBuilderAPI_MakePolygon poly;
  for (const gp_Pnt2d& p : LetterOutline(letter, w, h)) {
    poly.Add(gp_Pnt(cx + p.X(), cy + p.Y(), root_z));
  }
  poly.Close();
  const TopoDS_Face face = BRepBuilderAPI_MakeFace(poly.Wire(), /*OnlyPlane=*/true).Face();
  return BRepPrimAPI_MakePrism(face, gp_Vec(0, 0, -(root_z + height))).Shape();
}

// Radius of the root fillet of each feature, by the feature's origin.
struct RootFillet {
  std::string origin;
  double radius;
};

absl::StatusOr<LabeledShape> FilletRoots(const LabeledShape& s,
                                         const std::vector<RootFillet>& roots) {
  std::vector<FilletEdge> fillets;
  for (const RootFillet& root : roots) {
    for (const TopoDS_Edge& e :
         shell_blocks::SelectEdges(s, [&](const FaceRole& a, const FaceRole& b) {
           return OriginIs(a, root.origin) && !b.fillet &&
                  (OriginIs(b, "outer bottom") || absl::StartsWith(b.origin, "outer wall"));
         })) {
      fillets.push_back({e, root.radius});
    }
  }
  if (fillets.empty()) return s;
  return FilletEdges(s, fillets);
}

}  // namespace

// ---- outer_sparse -------------------------------------------------------------------
// Paper 3 / Fig. 3b: protrusions on the outside "distributed sparsely" leave the outer
// walls undivided: NON_CONCAVE wall type. Bosses and pads on the walls and the bottom,
// blind holes in bottom bosses (their faces join the boss's group, as 4.3.4 (1) does for
// inner bosses), a raised logo on the bottom; root fillets are protrusion (4.4.5 (5)).
absl::StatusOr<LabeledPart> BuildOuterSparse(int variant, uint32_t seed) {
  Rng rng("outer_sparse", variant, seed);
  const ShellDims d = shell_blocks::RandomShellDims(rng, 1.2, 3.0);
  const double t = d.thickness;
  const double tan_d = std::tan(d.plan.draft_rad);
  absl::StatusOr<LabeledShape> part =
      shell_blocks::OuterBody(d, d.height, Role(FaceType::kTransition, "rim"));
  if (!part.ok()) return part.status();

  std::vector<Footprint> placed;
  std::vector<RootFillet> roots;
  struct BlindHole {
    gp_Pnt bottom;
    double radius, depth;
    std::string origin;
  };
  std::vector<BlindHole> holes;
  auto add_feature = [&](const std::function<TopoDS_Shape()>& make, const std::string& origin,
                         double root_radius) -> absl::Status {
    absl::StatusOr<LabeledShape> tool = ToolSolid(make, Role(kOuterProtrusion, origin));
    if (!tool.ok()) return tool.status();
    absl::StatusOr<LabeledShape> fused = Fuse(*part, *tool);
    if (!fused.ok()) return fused.status();
    part = *std::move(fused);
    if (root_radius > 0) roots.push_back({origin, root_radius});
    return absl::OkStatus();
  };

  // Wall features: a margin keeps them off the corner fillets, the bottom fillet band
  // and the rim.
  const int wall_features = rng.UniformInt(1, 4);
  for (int i = 0, attempts = 0; i < wall_features && attempts < 60; ++attempts) {
    const Surface s = static_cast<Surface>(rng.UniformInt(0, 3));
    const WallFrame w = FrameOf(s, d);
    const bool boss = rng.Chance(0.55);
    const double half_u = boss ? rng.Uniform(2.5, 5) : rng.Uniform(3, 8);
    const double half_z = boss ? half_u : rng.Uniform(2, std::min(6.0, d.height / 5));
    const double u_room = w.half_length - d.plan.corner_radius - half_u - 2;
    const double z_lo = d.bottom_radius + half_z + 2, z_hi = d.height - half_z - 3;
    if (u_room <= 0 || z_hi <= z_lo) continue;
    const Footprint fp{s, rng.Uniform(-u_room, u_room), rng.Uniform(z_lo, z_hi),
                       std::hypot(half_u, half_z)};
    if (Overlaps(placed, fp, 3)) continue;
    const double protrude = boss ? rng.Uniform(2, 6) : rng.Uniform(1, 3);
    const WallSpan span = WallFeatureSpan(w, d, fp.v, half_z, protrude);
    const double root = rng.Chance(0.6) ? rng.Uniform(0.4, std::min(1.2, 0.4 * protrude)) : 0;
    const std::string origin = absl::StrCat(boss ? "wall boss " : "wall pad ", i);
    absl::Status st;
    if (boss) {
      st = add_feature(
          [&] {
            return BRepPrimAPI_MakeCylinder(gp_Ax2(OnWall(w, span.start, fp.u, fp.v), w.normal),
                                            half_u, span.length)
                .Shape();
          },
          origin, root);
    } else {
      st = add_feature(
          [&] {
            // Local frame: X along the wall normal, Z up, Y = Z x X along the wall; the
            // pad is centred on (fp.u, fp.v).
            const gp_Dir y_dir = gp_Dir(0, 0, 1).Crossed(w.normal);
            const gp_Pnt corner = OnWall(w, span.start, fp.u, fp.v)
                                      .Translated(gp_Vec(y_dir) * -half_u + gp_Vec(0, 0, -half_z));
            return BRepPrimAPI_MakeBox(gp_Ax2(corner, gp_Dir(0, 0, 1), w.normal), span.length,
                                       2 * half_u, 2 * half_z)
                .Shape();
          },
          origin, root);
    }
    if (!st.ok()) return st;
    placed.push_back(fp);
    ++i;
  }

  // Bottom features inside the flat part of the outer bottom.
  const double room_x = d.plan.half_x - std::max(d.plan.corner_radius, d.bottom_radius) - 3;
  const double room_y = d.plan.half_y - std::max(d.plan.corner_radius, d.bottom_radius) - 3;
  const double root_z = 0.4 * t;  // tools start inside the bottom, below the cavity (z = t)
  const int bottom_features = rng.UniformInt(1, 3);
  for (int i = 0, attempts = 0; i < bottom_features && attempts < 60; ++attempts) {
    const bool boss = rng.Chance(0.65);
    const double r = boss ? rng.Uniform(2.5, 6) : rng.Uniform(3, 8);
    if (room_x <= r || room_y <= r) break;
    const Footprint fp{Surface::kBottom, rng.Uniform(-room_x + r, room_x - r),
                       rng.Uniform(-room_y + r, room_y - r), boss ? r : r * std::sqrt(2.0)};
    if (Overlaps(placed, fp, 3)) continue;
    const double height = boss ? rng.Uniform(3, 10) : rng.Uniform(1, 3);
    const double root = rng.Chance(0.6) ? rng.Uniform(0.4, std::min(1.5, 0.3 * height)) : 0;
    const std::string origin = absl::StrCat(boss ? "bottom boss " : "bottom pad ", i);
    absl::Status st;
    if (boss) {
      // A boss is drafted like the walls (it releases along -Z from the cavity half).
      const double r_tip = r;
      const double r_root = r + (height + root_z) * tan_d;
      st = add_feature(
          [&] {
            return BRepPrimAPI_MakeCone(gp_Ax2(gp_Pnt(fp.u, fp.v, -height), gp_Dir(0, 0, 1)),
                                        r_tip, r_root, height + root_z)
                .Shape();
          },
          origin, root);
      if (st.ok() && rng.Chance(0.6)) {
        holes.push_back({gp_Pnt(fp.u, fp.v, -height - 1), rng.Uniform(0.35, 0.6) * r_tip,
                         1 + rng.Uniform(0.4, 0.8) * height, absl::StrCat(origin, " blind hole")});
      }
    } else {
      st = add_feature(
          [&] {
            return BRepPrimAPI_MakeBox(gp_Pnt(fp.u - r, fp.v - r * 0.7, -height),
                                       gp_Pnt(fp.u + r, fp.v + r * 0.7, root_z))
                .Shape();
          },
          origin, root);
    }
    if (!st.ok()) return st;
    placed.push_back(fp);
    ++i;
  }
  // A raised logo of two or three letters (paper 1: "logos" are outer protrusions too).
  if (rng.Chance(0.6)) {
    const double h = rng.Uniform(6, 10), w = rng.Uniform(1.2, 2.0);
    const double relief = rng.Uniform(0.5, 1.0);
    const int letters = rng.UniformInt(2, 3);
    const double pitch = 0.8 * h + 2.5;
    const double half_len = 0.5 * (letters - 1) * pitch + 0.4 * h;
    const Footprint fp{Surface::kBottom, 0, 0, std::hypot(half_len, h / 2)};
    for (int attempts = 0; attempts < 30; ++attempts) {
      Footprint at = fp;
      if (room_x <= half_len || room_y <= h / 2) break;
      at.u = rng.Uniform(-room_x + half_len, room_x - half_len);
      at.v = rng.Uniform(-room_y + h / 2, room_y - h / 2);
      if (Overlaps(placed, at, 3)) continue;
      const char kLetters[] = {'T', 'L', 'U'};
      for (int k = 0; k < letters; ++k) {
        const char letter = kLetters[rng.UniformInt(0, 2)];
        const double cx = at.u - 0.5 * (letters - 1) * pitch + k * pitch;
        absl::Status st = add_feature(
            [&] { return LetterSolid(letter, w, h, cx, at.v, root_z, relief); },
            absl::StrCat("logo letter ", k, " '", std::string(1, letter), "'"), 0);
        if (!st.ok()) return st;
      }
      placed.push_back(at);
      break;
    }
  }

  part = FilletRoots(*part, roots);
  if (!part.ok()) return part.status();
  for (const BlindHole& h : holes) {
    absl::StatusOr<LabeledShape> tool = ToolSolid(
        [&] {
          return BRepPrimAPI_MakeCylinder(gp_Ax2(h.bottom, gp_Dir(0, 0, 1)), h.radius, h.depth)
              .Shape();
        },
        Role(kOuterProtrusion, h.origin));
    if (!tool.ok()) return tool.status();
    part = Cut(*part, *tool);
    if (!part.ok()) return part.status();
  }
  part = CutCavity(*part, d, t);
  if (!part.ok()) return part.status();
  part = FilletRim(*part, rng.Chance(0.5) ? rng.Uniform(0.2, 0.4) * t : 0,
                   rng.Chance(0.5) ? rng.Uniform(0.2, 0.4) * t : 0);
  if (!part.ok()) return part.status();
  return FinishPart("outer_sparse", variant, seed, *part, PartTypes{});
}

// ---- outer_ribs ---------------------------------------------------------------------
// Paper 3 / Fig. 3a: outer protrusions "distributed continuously" that "partition the wall
// faces into many regions": CONCAVE wall type where two vertical ribs stand side by side on
// a wall (see the label at the end). One or two girdle ribs run round all four
// walls at constant height off the wall; vertical ribs cross them, and may wrap round
// under the bottom. All rib faces (and root fillets, 4.4.5 (5)) are OUTER_PROTRUSION; the
// ribs touch each other, so they form one connected protrusion group.
absl::StatusOr<LabeledPart> BuildOuterRibs(int variant, uint32_t seed) {
  Rng rng("outer_ribs", variant, seed);
  const ShellDims d = shell_blocks::RandomShellDims(rng, 1.2, 3.0);
  const double t = d.thickness;
  absl::StatusOr<LabeledShape> part =
      shell_blocks::OuterBody(d, d.height, Role(FaceType::kTransition, "rim"));
  if (!part.ok()) return part.status();
  auto rib_role = [](const std::string& origin) {
    return [origin](BlockFace) { return Role(kOuterProtrusion, origin); };
  };

  // Girdles: a low one always, a high one below the rim sometimes. Heights (how far a rib
  // stands off the wall) stay below the corner radius growth that keeps corners round.
  struct Band {
    double z0, z1;
  };
  std::vector<Band> girdles;
  const double girdle_w = rng.Uniform(1.5, 3);
  const double low_z0 =
      rng.Uniform(d.bottom_radius + 2, std::max(d.bottom_radius + 2.5, 0.4 * d.height));
  girdles.push_back({low_z0, low_z0 + girdle_w});
  if (rng.Chance(0.6)) {
    const double top_gap = rng.Uniform(2, 4);
    if (d.height - top_gap - girdle_w > low_z0 + girdle_w + 6) {
      girdles.push_back({d.height - top_gap - girdle_w, d.height - top_gap});
    }
  }
  const double girdle_h = rng.Uniform(2, 5);
  for (size_t g = 0; g < girdles.size(); ++g) {
    absl::StatusOr<LabeledShape> girdle =
        shell_blocks::Block(d.plan, -girdle_h, girdles[g].z0, girdles[g].z1, 0,
                            rib_role(absl::StrCat("girdle rib ", g)));
    if (!girdle.ok()) return girdle.status();
    part = Fuse(*part, *girdle);
    if (!part.ok()) return part.status();
  }

  // Vertical ribs: slabs across the part (normal X: ribs on the +-Y walls; normal Y: on
  // the +-X walls) intersected with the outward-inset block, so they follow the draft.
  const double rib_h = rng.Uniform(2, 5);
  const double rib_w = rng.Uniform(1.2, 2.5);
  const bool wrap = rng.Chance(0.5);  // ribs continue under the outer bottom
  const double top_z = girdles.size() > 1 ? girdles.back().z1 : d.height - rng.Uniform(2, 4);
  const double bottom_z = wrap ? -rib_h : girdles.front().z0;
  absl::StatusOr<LabeledShape> envelope =
      shell_blocks::Block(d.plan, -rib_h, bottom_z, top_z, wrap ? d.bottom_radius + rib_h : 0,
                          rib_role("vertical rib envelope"));
  if (!envelope.ok()) return envelope.status();
  const double big = 2 * (d.plan.half_x + rib_h + d.height);
  int rib_index = 0;
  int most_ribs_on_a_wall = 0;
  for (int axis = 0; axis < 2; ++axis) {
    // axis 0: ribs at x = const; axis 1: ribs at y = const.
    const double half_along = axis == 0 ? d.plan.half_x : d.plan.half_y;
    const double room = half_along - d.plan.corner_radius - rib_w - 2;
    const int count = rng.UniformInt(axis == 0 ? 1 : 0, 3);
    if (room <= 0) continue;
    most_ribs_on_a_wall = std::max(most_ribs_on_a_wall, count);
    for (int k = 0; k < count; ++k) {
      // Evenly spread with jitter so ribs never touch each other side by side.
      const double pitch = 2 * room / count;
      const double c = -room + pitch * (k + 0.5) + rng.Uniform(-0.2, 0.2) * pitch;
      const std::string origin = absl::StrCat("vertical rib ", rib_index++);
      absl::StatusOr<LabeledShape> slab = ToolSolid(
          [&] {
            return axis == 0
                       ? BRepPrimAPI_MakeBox(gp_Pnt(c - rib_w / 2, -big, bottom_z - 1),
                                             gp_Pnt(c + rib_w / 2, big, top_z + 1)).Shape()
                       : BRepPrimAPI_MakeBox(gp_Pnt(-big, c - rib_w / 2, bottom_z - 1),
                                             gp_Pnt(big, c + rib_w / 2, top_z + 1)).Shape();
          },
          Role(kOuterProtrusion, origin));
      if (!slab.ok()) return slab.status();
      // Common(slab, envelope) = slab - (slab - envelope).
      absl::StatusOr<LabeledShape> outside = Cut(*slab, *envelope);
      if (!outside.ok()) return outside.status();
      absl::StatusOr<LabeledShape> rib = Cut(*slab, *outside);
      if (!rib.ok()) return rib.status();
      part = Fuse(*part, *rib);
      if (!part.ok()) return part.status();
    }
  }
  // Root fillets between ribs and the walls / bottom (protrusion by 4.4.5 (5)).
  if (rng.Chance(0.6)) {
    part = shell_blocks::FilletSelected(
        *part,
        [](const FaceRole& a, const FaceRole& b) {
          return !a.fillet && !b.fillet && Accepts(a, kOuterProtrusion) &&
                 (Accepts(b, FaceType::kOuterWall) || Accepts(b, FaceType::kOuterBottom));
        },
        rng.Uniform(0.3, 0.8));
    if (!part.ok()) return part.status();
  }
  part = CutCavity(*part, d, t);
  if (!part.ok()) return part.status();
  part = FilletRim(*part, 0, rng.Chance(0.5) ? rng.Uniform(0.2, 0.4) * t : 0);
  if (!part.ok()) return part.status();
  // 4.4.3.5: the wall type is concave where the ribs enclose concave regions, whose
  // faces look at each other (n_cif > 2) round a facing-up one: two vertical ribs side by
  // side on a wall (each slab makes one on both opposite walls) face each other across
  // the band above a girdle. Girdles and one vertical rib per wall leave bands that run
  // round the part, open along it: only a girdle's top and the underside above it face
  // each other, and the paper's test reads non-concave.
  PartTypes types;
  types.outer_wall = most_ribs_on_a_wall >= 2 ? ConcavityType::kConcave
                                              : ConcavityType::kNonConcave;
  return FinishPart("outer_ribs", variant, seed, *part, types);
}

// ---- flange -------------------------------------------------------------------------
// Paper 3 / Fig. 1c: "faces between outer wall and transition faces are called flange
// faces". The top of the wall widens outwards into a lip: its underside (facing down, the
// reverse side of the transition face, as in the paper's case 16) and its outer edge face
// lie between the outer wall and the rim, so both are FLANGE. The rim (the lip's top) is
// the transition. Some variants have screw holes through the lip (THROUGH_HOLE).
// Mounting tabs: lips along part of the rim only (a screw tab each side, as on real
// enclosures, e.g. the corpus' gp-bench display box). The tab's top continues the rim
// (TRANSITION), its underside and edges are FLANGE (Fig. 1c); the outer wall they stand
// out of still runs from the rim down to the bottom and stays OUTER_WALL, even where it
// meets a tab's edge and the rim at once (4.4.3.4 (4) must not spread along it).
absl::StatusOr<LabeledPart> BuildFlangeTabs(int variant, uint32_t seed) {
  Rng rng("flange_tabs", variant, seed);
  const ShellDims d = shell_blocks::RandomShellDims(rng, 1.5, 3.0);
  const double t = d.thickness;
  const double lip_width = rng.Uniform(5, 12);
  const double lip_thickness = rng.Uniform(1.5, 4);
  const double lip_z0 = d.height - lip_thickness;
  absl::StatusOr<LabeledShape> part =
      shell_blocks::OuterBody(d, d.height, Role(FaceType::kTransition, "rim"));
  if (!part.ok()) return part.status();
  // Tabs on the straight stretch of the X sides, and of the Y sides on some parts. The
  // tab's root sits inside the wall (half a thickness in), never reaching the cavity.
  const double wall_x = shell_blocks::HalfExtentAt(d.plan.half_x, d.plan, 0, lip_z0);
  const double wall_y = shell_blocks::HalfExtentAt(d.plan.half_y, d.plan, 0, lip_z0);
  const bool y_tabs = rng.Chance(0.5);
  const double tab_w = rng.Uniform(8, std::max(9.0, std::min(20.0, d.plan.half_y - d.plan.corner_radius)));
  struct Tab {
    double x0, x1, y0, y1;
  };
  std::vector<Tab> tabs = {{wall_x - t / 2, wall_x + lip_width, -tab_w / 2, tab_w / 2},
                           {-wall_x - lip_width, -wall_x + t / 2, -tab_w / 2, tab_w / 2}};
  if (y_tabs) {
    tabs.push_back({-tab_w / 2, tab_w / 2, wall_y - t / 2, wall_y + lip_width});
    tabs.push_back({-tab_w / 2, tab_w / 2, -wall_y - lip_width, -wall_y + t / 2});
  }
  const bool screw_holes = rng.Chance(0.6);
  for (size_t i = 0; i < tabs.size(); ++i) {
    const Tab& b = tabs[i];
    TopoDS_Shape box;
    try {
      box = BRepPrimAPI_MakeBox(gp_Pnt(b.x0, b.y0, lip_z0), gp_Pnt(b.x1, b.y1, d.height)).Shape();
    } catch (const Standard_Failure& e) {
      return absl::InternalError(absl::StrCat("flange tab: ", e.GetMessageString()));
    }
    absl::StatusOr<LabeledShape> tab = LabelShape(box, [&](const TopoDS_Face& f)
                                                       -> std::optional<FaceRole> {
      const gp_Pln pln = BRepAdaptor_Surface(f).Plane();
      const gp_Dir n = pln.Axis().Direction();
      if (std::fabs(n.Z()) > 0.9) {
        const bool top = pln.Location().Z() > lip_z0 + lip_thickness / 2;
        return top ? Role(FaceType::kTransition, "tab top")
                   : Role(FaceType::kFlange, "tab underside");
      }
      return Role(FaceType::kFlange, "tab edge");
    });
    if (!tab.ok()) return tab.status();
    part = Fuse(*part, *tab);
    if (!part.ok()) return part.status();
    if (screw_holes) {
      // The first two tabs stand out along X, the others along Y.
      const double mid = (i < 2 ? wall_x : wall_y) + lip_width / 2;
      const double cx = i < 2 ? (b.x0 > 0 ? mid : -mid) : 0;
      const double cy = i < 2 ? 0 : (b.y0 > 0 ? mid : -mid);
      const double r = std::min(0.3 * lip_width, 0.3 * tab_w);
      absl::StatusOr<LabeledShape> hole = ToolSolid(
          [&] {
            return BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(cx, cy, lip_z0 - 1), gp_Dir(0, 0, 1)), r,
                                            lip_thickness + 2)
                .Shape();
          },
          Role(FaceType::kThroughHole, absl::StrCat("tab screw hole ", i)));
      if (!hole.ok()) return hole.status();
      part = Cut(*part, *hole);
      if (!part.ok()) return part.status();
    }
  }
  part = CutCavity(*part, d, t);
  if (!part.ok()) return part.status();
  // Root fillet between a tab's underside and the wall (concave: FLANGE or OUTER_WALL).
  const double r_root = rng.Chance(0.6) ? rng.Uniform(0.4, std::min(1.5, 0.3 * lip_width)) : 0;
  part = shell_blocks::FilletSelected(
      *part,
      [](const FaceRole& a, const FaceRole& b) {
        return OriginIs(a, "tab underside") && !b.fillet && Accepts(b, FaceType::kOuterWall);
      },
      r_root);
  if (!part.ok()) return part.status();
  part = FilletRim(*part, 0, rng.Chance(0.5) ? rng.Uniform(0.2, 0.4) * t : 0);
  if (!part.ok()) return part.status();
  return FinishPart("flange", variant, seed, *part, PartTypes{});
}

absl::StatusOr<LabeledPart> BuildFlange(int variant, uint32_t seed) {
  // Odd variants: tabs along part of the rim; even: a lip all round.
  if (variant % 2 == 1) return BuildFlangeTabs(variant, seed);
  Rng rng("flange", variant, seed);
  const ShellDims d = shell_blocks::RandomShellDims(rng, 1.5, 3.0);
  const double t = d.thickness;
  const double lip_width = rng.Uniform(3, 10);       // how far the lip stands out
  const double lip_thickness = rng.Uniform(1.5, 4);  // vertical thickness of the lip
  const double lip_z0 = d.height - lip_thickness;
  // The outer body ends inside the lip so that the lip's top is the only top face.
  absl::StatusOr<LabeledShape> part = shell_blocks::OuterBody(
      d, d.height - lip_thickness / 2, Role(FaceType::kTransition, "outer body top"));
  if (!part.ok()) return part.status();
  absl::StatusOr<LabeledShape> lip = shell_blocks::Block(
      d.plan, -lip_width, lip_z0, d.height, 0, [](BlockFace f) {
        switch (f) {
          case BlockFace::kTop: return Role(FaceType::kTransition, "rim (top of the flange)");
          case BlockFace::kBottom: return Role(FaceType::kFlange, "flange underside");
          default: return Role(FaceType::kFlange, shell_blocks::SideOrigin("flange edge", f));
        }
      });
  if (!lip.ok()) return lip.status();
  part = Fuse(*part, *lip);
  if (!part.ok()) return part.status();
  part = CutCavity(*part, d, t);
  if (!part.ok()) return part.status();

  // Fillets: underside/outer wall (concave; FLANGE or OUTER_WALL, BlendRoles), underside/
  // edge (FLANGE), edge/rim and rim/inner wall (TRANSITION by 4.2.4).
  const double r_root = rng.Chance(0.7) ? rng.Uniform(0.5, std::min(2.0, 0.4 * lip_width)) : 0;
  const double r_under = rng.Chance(0.6) ? rng.Uniform(0.3, 0.4 * lip_thickness) : 0;
  const double r_top = rng.Chance(0.6) ? rng.Uniform(0.3, 0.3 * lip_thickness) : 0;
  part = shell_blocks::FilletSelected(
      *part,
      [](const FaceRole& a, const FaceRole& b) {
        return OriginIs(a, "flange underside") && !b.fillet && Accepts(b, FaceType::kOuterWall);
      },
      r_root);
  if (!part.ok()) return part.status();
  part = shell_blocks::FilletSelected(
      *part,
      [](const FaceRole& a, const FaceRole& b) {
        return OriginIs(a, "flange underside") && !b.fillet &&
               absl::StartsWith(b.origin, "flange edge");
      },
      r_under);
  if (!part.ok()) return part.status();
  part = shell_blocks::FilletSelected(
      *part,
      [](const FaceRole& a, const FaceRole& b) {
        return OriginIs(a, "rim (top of the flange)") && !b.fillet &&
               absl::StartsWith(b.origin, "flange edge");
      },
      r_top);
  if (!part.ok()) return part.status();
  part = FilletRim(*part, 0, rng.Chance(0.5) ? rng.Uniform(0.2, 0.4) * t : 0);
  if (!part.ok()) return part.status();

  // Screw holes through the lip, centred between the wall and the lip's edge, on the
  // straight stretch of the X sides (and the Y sides on long parts).
  if (lip_width >= 6 && rng.Chance(0.6)) {
    const double zc = lip_z0 + lip_thickness / 2;
    const double wall_x = shell_blocks::HalfExtentAt(d.plan.half_x, d.plan, 0, zc);
    const double wall_y = shell_blocks::HalfExtentAt(d.plan.half_y, d.plan, 0, zc);
    const double r = rng.Uniform(0.8, std::min(2.0, lip_width / 2 - 2.2));
    const double along = rng.Uniform(0, 0.5) * (d.plan.half_y - d.plan.corner_radius - r - 2);
    std::vector<gp_Pnt> centres = {{wall_x + lip_width / 2, along, 0},
                                   {-wall_x - lip_width / 2, -along, 0}};
    if (rng.Chance(0.5)) {
      centres.push_back({0, wall_y + lip_width / 2, 0});
      centres.push_back({0, -wall_y - lip_width / 2, 0});
    }
    for (size_t i = 0; i < centres.size(); ++i) {
      absl::StatusOr<LabeledShape> hole = ToolSolid(
          [&] {
            return BRepPrimAPI_MakeCylinder(
                       gp_Ax2(gp_Pnt(centres[i].X(), centres[i].Y(), lip_z0 - 1), gp_Dir(0, 0, 1)),
                       r, lip_thickness + 2)
                .Shape();
          },
          Role(FaceType::kThroughHole, absl::StrCat("flange screw hole ", i)));
      if (!hole.ok()) return hole.status();
      part = Cut(*part, *hole);
      if (!part.ok()) return part.status();
    }
  }
  return FinishPart("flange", variant, seed, *part, PartTypes{});
}

// ---- concave_bottom -----------------------------------------------------------------
// Paper 3 / Fig. 3c, 4.4.2, 4.4.4: the outer bottom is "sunken inside and becomes higher
// than its neighbouring wall faces". The walls continue below the sunken bottom as a skirt
// of the wall thickness; the skirt's foot (facing down) is the first-region outer bottom,
// the skirt's inner faces are the second layer of outer wall ("concave wall faces"), the
// sunken face is outer bottom again. Some variants have bosses and a rib inside the recess
// (outer protrusions there, like the paper's case 19).
absl::StatusOr<LabeledPart> BuildConcaveBottom(int variant, uint32_t seed) {
  Rng rng("concave_bottom", variant, seed);
  ShellDims d = shell_blocks::RandomShellDims(rng, 1.5, 3.0);
  const double t = d.thickness;
  // The foot ring is t wide, so the outer bottom fillet stays well below t.
  d.bottom_radius = rng.Chance(0.7) ? rng.Uniform(0.25, 0.5) * t : 0;
  const double depth = rng.Uniform(3, std::min(10.0, d.height / 3));  // sunken bottom z
  absl::StatusOr<LabeledShape> part =
      shell_blocks::OuterBody(d, d.height, Role(FaceType::kTransition, "rim"));
  if (!part.ok()) return part.status();

  // The recess releases along -Z: its sides lean inwards going up (negative draft).
  shell_blocks::Plan recess_plan = d.plan;
  recess_plan.half_x = d.plan.half_x - t / std::cos(d.plan.draft_rad);
  recess_plan.half_y = d.plan.half_y - t / std::cos(d.plan.draft_rad);
  recess_plan.corner_radius = d.plan.corner_radius - t;
  recess_plan.draft_rad = -rng.Uniform(1, 5) * M_PI / 180;
  absl::StatusOr<LabeledShape> recess =
      shell_blocks::Block(recess_plan, 0, -1, depth, 0, [](BlockFace f) {
        switch (f) {
          case BlockFace::kTop: return Role(FaceType::kOuterBottom, "sunken outer bottom");
          case BlockFace::kBottom: return Role(FaceType::kOuterBottom, "recess cap");
          default:
            return Role(FaceType::kOuterWall, shell_blocks::SideOrigin("concave wall", f));
        }
      });
  if (!recess.ok()) return recess.status();
  part = Cut(*part, *recess);
  if (!part.ok()) return part.status();

  // Protrusions inside the recess, shorter than its depth so the foot stays lowest.
  const double recess_x = shell_blocks::HalfExtentAt(recess_plan.half_x, recess_plan, 0, depth);
  const double recess_y = shell_blocks::HalfExtentAt(recess_plan.half_y, recess_plan, 0, depth);
  const double root_z = depth + 0.4 * t;
  std::vector<Footprint> placed;
  std::optional<double> rib_x;  // bosses keep off the rib's line
  const double rib_w = rng.Uniform(1.2, 2.5);
  if (rng.Chance(0.5)) {
    // A rib across the recess (along Y), rooted in the skirt at both ends.
    const double w = rib_w;
    const double x = rng.Uniform(-0.5, 0.5) * (recess_x - recess_plan.corner_radius - w);
    const double h = rng.Uniform(0.4, 0.8) * depth;
    const double half_y = d.plan.half_y - 0.5 * t;
    absl::StatusOr<LabeledShape> rib = ToolSolid(
        [&] {
          return BRepPrimAPI_MakeBox(gp_Pnt(x - w / 2, -half_y, depth - h),
                                     gp_Pnt(x + w / 2, half_y, root_z)).Shape();
        },
        Role(kOuterProtrusion, "recess rib"));
    if (!rib.ok()) return rib.status();
    part = Fuse(*part, *rib);
    if (!part.ok()) return part.status();
    rib_x = x;
  }
  const int bosses = rng.Chance(0.6) ? rng.UniformInt(1, 3) : 0;
  for (int i = 0, attempts = 0; i < bosses && attempts < 40; ++attempts) {
    const double r = rng.Uniform(2, 5);
    const double room_x = recess_x - recess_plan.corner_radius - r - 3;
    const double room_y = recess_y - recess_plan.corner_radius - r - 3;
    if (room_x <= 0 || room_y <= 0) break;
    const Footprint fp{Surface::kBottom, rng.Uniform(-room_x, room_x),
                       rng.Uniform(-room_y, room_y), r};
    if (Overlaps(placed, fp, 3)) continue;
    if (rib_x.has_value() && std::abs(fp.u - *rib_x) < r + rib_w / 2 + 3) continue;
    const double h = rng.Uniform(0.4, 0.85) * depth;
    absl::StatusOr<LabeledShape> boss = ToolSolid(
        [&] {
          return BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(fp.u, fp.v, depth - h), gp_Dir(0, 0, 1)),
                                          r, h + 0.4 * t).Shape();
        },
        Role(kOuterProtrusion, absl::StrCat("recess boss ", i)));
    if (!boss.ok()) return boss.status();
    part = Fuse(*part, *boss);
    if (!part.ok()) return part.status();
    placed.push_back(fp);
    ++i;
  }

  // Fillets: sunken bottom / concave wall (concave; OUTER_BOTTOM or OUTER_WALL), foot /
  // concave wall (convex; likewise). Protrusion roots in the recess are protrusion. Where
  // OCCT cannot blend the chain (a faulty contour, seed 24 variant 2), the variant keeps
  // those edges sharp rather than failing to build.
  auto fillet_or_keep = [](const LabeledShape& before, absl::StatusOr<LabeledShape> after) {
    return after.ok() ? after : absl::StatusOr<LabeledShape>(before);
  };
  part = fillet_or_keep(*part, shell_blocks::FilletSelected(
      *part,
      [](const FaceRole& a, const FaceRole& b) {
        return OriginIs(a, "sunken outer bottom") && !b.fillet &&
               absl::StartsWith(b.origin, "concave wall");
      },
      rng.Chance(0.7) ? rng.Uniform(0.5, std::min(2.0, depth / 3)) : 0));
  part = fillet_or_keep(*part, shell_blocks::FilletSelected(
      *part,
      [](const FaceRole& a, const FaceRole& b) {
        return OriginIs(a, "outer bottom") && !b.fillet &&
               absl::StartsWith(b.origin, "concave wall");
      },
      rng.Chance(0.5) ? rng.Uniform(0.2, 0.3) * t : 0));
  part = CutCavity(*part, d, depth + t, rng.Chance(0.7) ? rng.Uniform(0.5, 3) : 0);
  if (!part.ok()) return part.status();
  part = FilletRim(*part, rng.Chance(0.5) ? rng.Uniform(0.2, 0.4) * t : 0,
                   rng.Chance(0.5) ? rng.Uniform(0.2, 0.4) * t : 0);
  if (!part.ok()) return part.status();
  PartTypes types;
  types.outer_bottom = ConcavityType::kConcave;
  return FinishPart("concave_bottom", variant, seed, *part, types);
}

}  // namespace shellseg::gen
