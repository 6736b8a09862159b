// Family rim_details: rim details of real enclosures that the paper's figures do not
// show. Cable notches cut down from the rim through a side wall (the corpus' thermometer
// box, the Framework 16 tray): a notch's sides and floor cross the wall from the inner
// skin to the outer one, so by 4.2's definition they are TRANSITION faces; the rim stays
// a simple transition (a notch is no step: its sides are a wall thickness long, not a
// riser along the rim). Odd variants cut one notch down to the floor: the floor then
// runs out through the wall to the outer skin and must still read as INNER_BOTTOM
// (4.3.2). Variants 2 and 3 (mod 4) finish the rim with chamfers instead of fillets
// (the corpus' DMX controller box): outer chamfer, rim top and inner chamfer are all
// the rim (TRANSITION), as rim fillets are (4.2.4).
#include <algorithm>
#include <cmath>
#include <optional>

#include <BRepAdaptor_Surface.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <Standard_Failure.hxx>
#include <gp_Pln.hxx>

#include "absl/strings/str_cat.h"
#include "tests/gen/box_shell.h"
#include "tests/gen/families.h"
#include "tests/gen/plans.h"

namespace shellseg::gen {
namespace {

absl::Status Named(const absl::Status& s, std::string_view family, int variant) {
  return absl::Status(s.code(), absl::StrCat(std::string(family), "-", variant, ": ",
                                             std::string(s.message())));
}

struct Notch {
  bool x_wall;     // in a ±X wall (else ±Y)
  int sign;        // which of the two
  double along;    // centre along the wall
  double width;    // across the notch
  double floor_z;  // height of the notch's floor
  bool to_floor;   // floor_z is the inner floor's height
};

// The notch tool: a box across the wall, from inside the cavity (past the inner bottom
// fillet) to outside the drafted outer wall, from floor_z to above the rim. Its bottom
// becomes the notch floor, its two sides the notch sides; its other faces lie in air.
absl::StatusOr<LabeledShape> NotchTool(const BoxShellParams& p, const Notch& n, double inner_reach) {
  const double half = (n.x_wall ? p.length : p.width) / 2;
  const double outer = half + p.height * std::tan(p.draft_deg * M_PI / 180) + 2;
  const double a0 = half - inner_reach, a1 = outer;  // across the wall, along its normal
  const double b0 = n.along - n.width / 2, b1 = n.along + n.width / 2;
  const double z0 = n.floor_z, z1 = p.height + 2;
  gp_Pnt lo, hi;
  if (n.x_wall) {
    lo = n.sign > 0 ? gp_Pnt(a0, b0, z0) : gp_Pnt(-a1, b0, z0);
    hi = n.sign > 0 ? gp_Pnt(a1, b1, z1) : gp_Pnt(-a0, b1, z1);
  } else {
    lo = n.sign > 0 ? gp_Pnt(b0, a0, z0) : gp_Pnt(b0, -a1, z0);
    hi = n.sign > 0 ? gp_Pnt(b1, a1, z1) : gp_Pnt(b1, -a0, z1);
  }
  TopoDS_Shape box;
  try {
    box = BRepPrimAPI_MakeBox(lo, hi).Shape();
  } catch (const Standard_Failure& e) {
    return absl::InternalError(absl::StrCat("notch tool: ", e.GetMessageString()));
  }
  const FaceType floor_type = n.to_floor ? FaceType::kInnerBottom : FaceType::kTransition;
  return LabelShape(box, [&](const TopoDS_Face& f) -> std::optional<FaceRole> {
    const gp_Dir d = BRepAdaptor_Surface(f).Plane().Axis().Direction();
    if (std::abs(d.Z()) > 0.9) {
      return Role(floor_type, n.to_floor ? "inner bottom (through the notch)" : "notch floor");
    }
    return Role(FaceType::kTransition, "notch side");
  });
}

}  // namespace

absl::StatusOr<LabeledPart> BuildRimDetails(int variant, uint32_t seed) {
  constexpr std::string_view kFamily = "rim_details";
  Rng rng("rim_details", variant, seed);
  BoxShellParams p = RandomBoxShellParams(rng);
  p.height = std::max(p.height, 20.0);
  const double t = p.thickness;
  const double r_iv = p.fillet_before_shell ? std::max(0.0, p.vertical_fillet - t)
                                            : p.inner_vertical_fillet;
  const double r_ib = p.fillet_before_shell ? std::max(0.0, p.bottom_fillet - t)
                                            : p.inner_bottom_fillet;
  // Clear of the rim fillets and, inside, of the inner bottom fillet.
  const double inner_reach = t + r_ib + 3;
  const int count = rng.UniformInt(1, 3);
  std::vector<Notch> notches;
  for (int i = 0; i < count; ++i) {
    Notch n;
    n.x_wall = rng.Chance(0.5);
    n.sign = rng.Chance(0.5) ? 1 : -1;
    n.width = rng.Uniform(4, 12);
    const double side = n.x_wall ? p.width : p.length;  // the wall's length
    const double corner = std::max(p.vertical_fillet, t + r_iv) + 3;
    const double room = side / 2 - corner - n.width / 2;
    if (room <= 0) continue;
    n.along = rng.Uniform(-room, room);
    n.to_floor = variant % 2 == 1 && i == 0;
    n.floor_z = n.to_floor ? t : p.height - rng.Uniform(3, 0.5 * p.height);
    // Notches in one wall keep apart.
    bool clear = true;
    for (const Notch& o : notches) {
      if (o.x_wall == n.x_wall && o.sign == n.sign &&
          std::abs(o.along - n.along) < (o.width + n.width) / 2 + 4) {
        clear = false;
      }
    }
    if (clear) notches.push_back(n);
  }
  const bool chamfered = variant % 4 >= 2;
  if (chamfered) p.rim_outer_fillet = p.rim_inner_fillet = 0;
  absl::StatusOr<LabeledShape> part = MakeBoxShell(p);
  if (!part.ok()) return Named(part.status(), kFamily, variant);
  if (chamfered) {
    std::vector<FilletEdge> rim;
    for (FaceType side : {FaceType::kOuterWall, FaceType::kInnerWall}) {
      for (const TopoDS_Edge& e : EdgesBetween(*part, FaceType::kTransition, side)) {
        rim.push_back({e, 0.3 * t});
      }
    }
    part = ChamferEdges(*part, rim, Role(FaceType::kTransition, "rim chamfer"));
    if (!part.ok()) return Named(part.status(), kFamily, variant);
  }
  for (const Notch& n : notches) {
    absl::StatusOr<LabeledShape> tool = NotchTool(p, n, inner_reach);
    if (!tool.ok()) return Named(tool.status(), kFamily, variant);
    part = Cut(*part, *tool);
    if (!part.ok()) return Named(part.status(), kFamily, variant);
  }
  // The notch floor at floor height is the floor itself, as a CAD system leaves it.
  part = Unify(*part);
  if (!part.ok()) return Named(part.status(), kFamily, variant);
  return FinishPart(kFamily, variant, seed, *part, PartTypes{});
}

}  // namespace shellseg::gen
