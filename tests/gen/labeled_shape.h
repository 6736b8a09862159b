// The labeled-shape framework of the generator: a solid whose every face carries the
// role it has by construction, and modelling operations that carry those roles through
// OCCT's history (Modified / Generated / IsDeleted). Families build parts only with
// the operations below, so no face ever gets a type from a geometric heuristic.
//
// Typical family:
//   LabeledShape box = LabelPrimitive(MakeBox(...), [](const TopoDS_Face& f, ...) {...});
//   auto drafted = Draft(box, side_faces, neutral_plane, angle_rad);
//   auto shell   = ThickSolid(*drafted, {top}, -t, InnerTwinRole, RimRole);
//   auto filleted = FilletEdges(*shell, edges_with_radii);   // fillet roles: BlendRoles
//   return FinishPart("open_box", variant, seed, *filleted, part_types);
//
// Every wrapper fails (absl::Status) rather than leave a face unlabeled, and catches
// OCCT's Standard_Failure at its boundary.
#ifndef SHELLSEG_TESTS_GEN_LABELED_SHAPE_H_
#define SHELLSEG_TESTS_GEN_LABELED_SHAPE_H_

#include <cstdint>
#include <functional>
#include <optional>
#include <random>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include <Standard_Failure.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopTools_ShapeMapHasher.hxx>
#include <TopoDS_Edge.hxx>
#include <TopoDS_Face.hxx>
#include <TopoDS_Shape.hxx>
#include <gp_Trsf.hxx>
#include <gp_Pln.hxx>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "core/face_type.h"
#include "tests/gen/generator.h"

namespace shellseg::gen {

// "<OCCT exception type>: <message>", for Status messages from caught Standard_Failure.
std::string OcctMessage(const Standard_Failure& e);
// The faces of s in TopExp::MapShapes order (the order Model and the labels use).
TopTools_IndexedMapOfShape FaceMap(const TopoDS_Shape& s);

// What a face is, as known from how it was made.
struct FaceRole {
  // Sorted, unique, non-empty. More than one member only where the paper leaves the
  // face ambiguous (e.g. a fillet between outer wall and outer bottom).
  std::vector<FaceType> accepted;
  bool fillet = false;
  std::string origin;  // human-readable construction note, e.g. "drafted side wall +X"
};

// A role with one accepted type.
FaceRole Role(FaceType type, std::string origin, bool fillet = false);
// A role with a set of accepted types (sorted and deduplicated here).
FaceRole RoleSet(std::vector<FaceType> types, std::string origin, bool fillet = false);

struct ShapeHash {
  size_t operator()(const TopoDS_Shape& s) const {
    return static_cast<size_t>(TopTools_ShapeMapHasher::HashCode(s, 0x7fffffff));
  }
};
struct ShapeSame {  // orientation-insensitive, like TopTools_ShapeMapHasher
  bool operator()(const TopoDS_Shape& a, const TopoDS_Shape& b) const { return a.IsSame(b); }
};
using FaceRoleMap = std::unordered_map<TopoDS_Shape, FaceRole, ShapeHash, ShapeSame>;

// A solid plus the role of each of its faces. Invariant (checked by Validate): every
// face of `shape` has a role in `roles`; roles of faces no longer in the shape are
// harmless and dropped by the wrappers.
struct LabeledShape {
  TopoDS_Shape shape;
  FaceRoleMap roles;

  // nullptr if the face has no role.
  const FaceRole* RoleOf(const TopoDS_Shape& face) const;
  // Faces of `shape` in TopExp::MapShapes order.
  std::vector<TopoDS_Face> Faces() const;
  // Faces of `shape` whose role accepts `type` (in MapShapes order).
  std::vector<TopoDS_Face> FacesWith(FaceType type) const;
  // OK if every face of `shape` has a non-empty role.
  absl::Status Validate(std::string_view context) const;
};

// Edges of `s` separating a face whose role accepts `a` from a face whose role accepts
// `b` (in either order), in TopExp::MapShapes order. Families pick the edges to fillet
// with it: the edge's meaning comes from the roles, i.e. from the construction.
std::vector<TopoDS_Edge> EdgesBetween(const LabeledShape& s, FaceType a, FaceType b);
// Edges of `s` whose two (distinct) faces' roles satisfy `pred` (called as (r1, r2) and,
// if false, (r2, r1)). For selections finer than types, e.g. by a feature's origin.
using EdgePredicate = std::function<bool(const FaceRole&, const FaceRole&)>;
std::vector<TopoDS_Edge> EdgesWhere(const LabeledShape& s, const EdgePredicate& pred);

// Labels every face of a freshly built shape (a primitive, prism, revol...) by asking
// `role_of`, which knows each face's role from the construction (e.g. BRepPrimAPI_MakeBox
// TopFace()). Fails if `role_of` returns nullopt for any face.
using RoleOfFace = std::function<std::optional<FaceRole>(const TopoDS_Face&)>;
absl::StatusOr<LabeledShape> LabelShape(const TopoDS_Shape& shape, const RoleOfFace& role_of);
// Labels every face of `shape` with the same role (tool solids: a rib, a hole cylinder).
absl::StatusOr<LabeledShape> LabelAll(const TopoDS_Shape& shape, const FaceRole& role);

// ---- Roles of faces created by blends ---------------------------------------------
// The role of a fillet blending faces with roles a and b, by the paper's rules:
//  - 4.2.4: a fillet on a transition face is a transition face;
//  - 4.3 intro: between two inner types, protrusion > bottom > (step-)wall;
//  - 4.4.5 (5): a fillet between an outer protrusion and other outer faces is protrusion;
//  - outer wall / outer bottom (and outer wall / flange, flange / outer bottom) is
//    ambiguous in the paper: the set of both;
//  - a fillet on a through-hole edge is THROUGH_HOLE (it is part of the opening).
// Sets combine member-wise (union over all pairs). Fails for pairs no part should have
// (e.g. inner wall with outer wall without a transition between them).
absl::StatusOr<FaceRole> BlendRoles(const FaceRole& a, const FaceRole& b);

// ---- Operations (each returns a new LabeledShape; inputs are not changed) ----------

// Boolean union. Faces of both operands keep their roles through splits.
absl::StatusOr<LabeledShape> Fuse(const LabeledShape& a, const LabeledShape& b);
// Boolean difference. Faces of `tool` that end up in the result (hole sides, pocket
// walls) carry the tool's roles.
absl::StatusOr<LabeledShape> Cut(const LabeledShape& a, const LabeledShape& tool);
// Several labeled solids as one compound (roles kept), so that one boolean applies them
// all at once. The members must be pairwise disjoint: a boolean argument may not
// intersect itself.
LabeledShape MakeCompound(const std::vector<LabeledShape>& members);

// Boolean intersection (e.g. clipping a rib to the region between a shell's skins).
absl::StatusOr<LabeledShape> Common(const LabeledShape& a, const LabeledShape& b);
// Merges coplanar / same-domain faces (ShapeUpgrade_UnifySameDomain) with history.
// Faces merged together must have equal accepted sets, else an error (the merge
// would hide a boundary between two types).
absl::StatusOr<LabeledShape> Unify(const LabeledShape& s);

struct FilletEdge {
  TopoDS_Edge edge;
  double radius = 1.0;
};
// Constant-radius fillets. The role of each fillet face comes from the two faces its
// edge separates in the input (BlendRoles); vertex-blend faces combine the roles of all
// faces around the vertex. `blend` may override BlendRoles for a family's special case.
// Fails if OCCT cannot build the fillets or the result is not a valid solid.
using BlendFn = std::function<absl::StatusOr<FaceRole>(const FaceRole&, const FaceRole&)>;
absl::StatusOr<LabeledShape> FilletEdges(const LabeledShape& s,
                                         const std::vector<FilletEdge>& edges,
                                         const BlendFn& blend = BlendRoles);

// Hollows a solid (BRepOffsetAPI_MakeThickSolid, join by intersection): removes
// `open_faces`, offsets the other faces by `offset` (negative = inwards, the usual
// case: original faces stay the outer skin). The offset twin of a face gets
// `twin_role(role of the face)`; faces generated from the edges of the removed faces
// (the rim of the opening) get `rim_role(role of the removed face)`.
// Equal-distance chamfers (`radius` is the distance); every chamfer face gets `role`.
absl::StatusOr<LabeledShape> ChamferEdges(const LabeledShape& s,
                                          const std::vector<FilletEdge>& edges,
                                          const FaceRole& role);

using RoleMapFn = std::function<absl::StatusOr<FaceRole>(const FaceRole&)>;
absl::StatusOr<LabeledShape> ThickSolid(const LabeledShape& s,
                                        const std::vector<TopoDS_Face>& open_faces,
                                        double offset, const RoleMapFn& twin_role,
                                        const RoleMapFn& rim_role);
// Twin role for an outer skin hollowed inwards: OUTER_WALL -> INNER_WALL, OUTER_BOTTOM ->
// INNER_BOTTOM, {OUTER_WALL, OUTER_BOTTOM} fillets -> INNER_BOTTOM (4.3: bottom > wall),
// FLANGE is not allowed (flanges are added after shelling).
absl::StatusOr<FaceRole> InnerTwinRole(const FaceRole& outer);
// Rim role of a simple transition: TRANSITION (paper 3, Fig. 2a).
absl::StatusOr<FaceRole> SimpleRimRole(const FaceRole& removed);

// Draft (BRepOffsetAPI_DraftAngle) of `faces` by `angle_rad` about `neutral`, pulling
// direction `direction`. Roles follow Modified.
absl::StatusOr<LabeledShape> Draft(const LabeledShape& s, const std::vector<TopoDS_Face>& faces,
                                   const gp_Dir& direction, double angle_rad,
                                   const gp_Pln& neutral);

// Rigid transform (copies the geometry); roles follow.
absl::StatusOr<LabeledShape> Transform(const LabeledShape& s, const gp_Trsf& trsf);

// ---- Random numbers ---------------------------------------------------------------
// Deterministic for (family, variant, seed) on every platform: mt19937 with our own
// mapping to ranges (std::*_distribution output is implementation-defined).
class Rng {
 public:
  Rng(std::string_view family, int variant, uint32_t seed);
  double Uniform(double lo, double hi);   // [lo, hi)
  int UniformInt(int lo, int hi);         // [lo, hi] inclusive
  bool Chance(double p);                  // true with probability p
 private:
  std::mt19937 engine_;
};

// ---- Finishing --------------------------------------------------------------------
struct PartTypes {
  TransitionType transition = TransitionType::kSimple;
  ConcavityType outer_bottom = ConcavityType::kNonConcave;
  ConcavityType outer_wall = ConcavityType::kNonConcave;
};

// Checks the solid (BRepCheck_Analyzer valid, exactly one solid, closed shell, every
// face labeled), writes STEP, reads it back, maps every read-back face one-to-one to a
// labeled face by geometry (surface type, area, centroid, bounding box; tolerance
// relative to the part's size), and returns the LabeledPart with labels in read-back
// face index order. Protrusion groups are the edge-connected components of the faces
// whose only accepted type is INNER_PROTRUSION (resp. OUTER_PROTRUSION).
absl::StatusOr<LabeledPart> FinishPart(std::string_view family, int variant, uint32_t seed,
                                       const LabeledShape& s, const PartTypes& types);

// Protrusion groups of a labeled part (used by FinishPart and LoadLabeledPart checks).
std::vector<GroupLabel> ProtrusionGroups(const TopoDS_Shape& shape,
                                         const std::vector<FaceLabel>& faces);

}  // namespace shellseg::gen

#endif  // SHELLSEG_TESTS_GEN_LABELED_SHAPE_H_
