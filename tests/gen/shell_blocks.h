// The block kit of GEN-B's families (families_outer.cc defines it, families_rim.cc uses it).
//
// A block is a box whose four side faces are drafted about the plane z = 0 and whose
// vertical edges are filleted. A block inset by d from a plan has its sides offset by
// exactly d from the plan's block (same draft, corner radius - d), so a cavity inset by
// the wall thickness gives a shell of constant thickness, and outward insets (d < 0) give
// ribs and flanges at constant height off the wall. Every face gets its role when the
// block is made (BlockRoleFn), so labels come from construction only.
#ifndef SHELLSEG_TESTS_GEN_SHELL_BLOCKS_H_
#define SHELLSEG_TESTS_GEN_SHELL_BLOCKS_H_

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include <TopoDS_Edge.hxx>

#include "absl/status/statusor.h"
#include "tests/gen/labeled_shape.h"

namespace shellseg::gen::shell_blocks {

// Fillets below this radius (mm) are not made: a sliver face is no real blend.
inline constexpr double kMinRadius = 0.05;
// Tag in the origin of every block side face (and so of the fillets between sides).
inline constexpr char kSideTag[] = "(side ";

// Plan of the outer skin: half extents at z = 0, draft of the side faces (> 0: the block
// widens going up, as a shell that releases along +Z must), vertical corner radius.
struct Plan {
  double half_x = 60;
  double half_y = 40;
  double draft_rad = 0.035;
  double corner_radius = 6;
};

enum class BlockFace { kBottom, kTop, kSideXNeg, kSideXPos, kSideYNeg, kSideYPos };
using BlockRoleFn = std::function<FaceRole(BlockFace)>;

// Half extent at height z of a block side inset by `inset` (half_at_zero is plan.half_x or
// plan.half_y).
double HalfExtentAt(double half_at_zero, const Plan& plan, double inset, double z);

// The block of `plan` inset by `inset` (negative = outwards) between z0 and z1, vertical
// edges filleted with corner_radius - inset (if > kMinRadius), bottom edges with
// `bottom_radius` (if > kMinRadius). Side roles should carry kSideTag in their origin
// (SideOrigin does).
absl::StatusOr<LabeledShape> Block(const Plan& plan, double inset, double z0, double z1,
                                   double bottom_radius, const BlockRoleFn& role_of);
// "<what> (side +X)" etc. for the four sides, "<what> (top)" / "<what> (bottom)" else.
std::string SideOrigin(std::string_view what, BlockFace f);
bool IsBlockSide(const FaceRole& r);

// Edges between two faces whose roles satisfy `between` (tried both ways round).
using EdgePredicate = std::function<bool(const FaceRole& a, const FaceRole& b)>;
std::vector<TopoDS_Edge> SelectEdges(const LabeledShape& s, const EdgePredicate& between);
// Fillets every edge SelectEdges finds with `radius` (no-op for none or a tiny radius).
absl::StatusOr<LabeledShape> FilletSelected(const LabeledShape& s, const EdgePredicate& between,
                                            double radius);
// Rounds the rim's cavity-side edge (rim face onto an inner wall) with `radius`; the
// fillet is TRANSITION (4.2.4).
absl::StatusOr<LabeledShape> FilletRimInside(const LabeledShape& s, double radius);
// Non-fillet face made with exactly this origin.
bool OriginIs(const FaceRole& r, std::string_view origin);
bool Accepts(const FaceRole& r, FaceType t);

// Dimensions of a thin-shell box: outer plan, height (rim at z = height, outer bottom at
// z = 0), wall thickness, outer bottom fillet radius (the cavity's is radius - thickness).
struct ShellDims {
  Plan plan;
  double height = 30;
  double thickness = 2;
  double bottom_radius = 3;
};
// Ranges of gen_common.md: draft 1-5 deg, thickness in [min_thickness, max_thickness].
ShellDims RandomShellDims(Rng& rng, double min_thickness, double max_thickness);

// The outer skin as a solid block from z = 0 to top_z: sides OUTER_WALL ("outer wall side
// ..."), bottom OUTER_BOTTOM ("outer bottom"), top face `top_role`.
absl::StatusOr<LabeledShape> OuterBody(const ShellDims& d, double top_z, const FaceRole& top_role);
// The cavity: plan inset by the thickness from bottom_z to above the rim; sides INNER_WALL
// ("inner wall side ..."), bottom INNER_BOTTOM ("inner bottom") with `bottom_radius`
// fillets (usually d.bottom_radius - d.thickness, the offset of the outer ones).
absl::StatusOr<LabeledShape> Cavity(const ShellDims& d, double bottom_z, double bottom_radius);
// A slab larger than the part between z0 and z1 (a cutting tool): bottom face
// `bottom_role`, the other faces `other` (they lie outside the part).
absl::StatusOr<LabeledShape> SlabTool(const ShellDims& d, double z0, double z1,
                                      const FaceRole& bottom_role, const FaceRole& other);

}  // namespace shellseg::gen::shell_blocks

#endif  // SHELLSEG_TESTS_GEN_SHELL_BLOCKS_H_
