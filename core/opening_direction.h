// Automatic choice of the mold opening direction. Paper 4.1 assumes the part is
// aligned with its opening along +Z; real STEP files come in whatever orientation the
// designer used (Y up, opening towards -Z, tilted). This stage finds the direction a
// thin shell's cavity opens towards, and the rotation that brings it to +Z.
//
// Measuring (a cavity open towards +d): for a candidate axis d, a grid of lines
// parallel to d covers the part's projected footprint; along each line that meets the
// part, the ray cast along -d from above the part and the ray cast along +d from below
// it each travel some "air depth" before the first hit. Summed over the grid this is
// the volume of air each side sees into the bounding slab, each depth counted by the
// share of it that is walled in (rays cast across the line from each quarter of it hit
// the part): air outside the shell, and above its rim among thin protrusions standing
// on it (a shallow lid's snap hooks), is not cavity. A shell open towards +d
// sees its cavity from +d (deep) and only its outer bottom from -d (shallow); along an
// axis across the shell both sides hit a wall at once. score(+d) = mean(depth from +d
// - depth from -d) / extent along d, in [-1, 1], and score(-d) = -score(+d), so each
// candidate axis costs one set of rays for both signs. Lines missing the part (through
// holes, outside the silhouette) are the same from both sides and are left out.
//
// Candidates: ±X, ±Y, ±Z of the model frame (which is the caller's frame already
// rotated by Params::opening_direction, so its +Z is the caller's default), the
// normals of the largest planar faces (a thin shell's outer bottom is usually its
// largest face and its normal is the cavity axis), the axes of large cylindrical and
// conical faces (a tube's bore and outside share one), the direction most nearly square
// to every face when the part is nearly all wall round it (the least eigenvector of the
// area-weighted normal scatter: a rectangular bore's draw axis), and the principal axes
// of the surface (curved shells have no large plane; a shell is thinnest along its
// opening). Candidates within Params::opening_merge_angle_deg of an earlier one are
// merged, axes first, so a part modelled on the axes keeps exact axis directions; the
// two estimated ones (walls, principal) merge within 6° of an exact one, which keys or
// ribs lean them off. A candidate off the model axes is scored in the part's own
// horizontal axes (the grid and the sideways rays square to its walls), so a part
// turned off the axes scores as it does upright. Last, the best candidate gives way to
// the walls' draw direction when that lies within 30° of it, scores nearly as well and
// the walls are clearly squarer to it: a wedge housing's sloped bottom (inclined below
// θ_t) looks into the cavity as deep as the opening does, but its walls are drafted
// about the opening, not about the bottom's normal (source "draw" when no earlier
// candidate is that direction).
#ifndef SHELLSEG_CORE_OPENING_DIRECTION_H_
#define SHELLSEG_CORE_OPENING_DIRECTION_H_

#include <memory>
#include <string>
#include <vector>

#include <TopoDS_Shape.hxx>
#include <gp_Trsf.hxx>

#include "absl/status/statusor.h"
#include "core/geom.h"
#include "core/model.h"
#include "core/params.h"
#include "core/ray_caster.h"

namespace shellseg {

struct OpeningCandidate {
  Vec3 axis;           // unit, model frame; the candidate is the line ±axis
  // "axis", "plane" (a large planar face's normal), "revolution" (axis of large
  // cylindrical/conical faces), "walls" (square to a part that is nearly all wall),
  // "principal" or "draw" (the walls' draw direction near the best one)
  const char* source;
  // Signed cavity score of +axis in [-1, 1] (see above); -axis scores the negative.
  double score = 0;
  int lines_hit = 0;   // grid lines that met the part
  // The enclosed air behind the score (mm^3, same sign): depth difference times the
  // grid cell's area, summed over the lines. Comparable across axes, unlike the score.
  double air_volume = 0;
  // True when only the first, coarse pass scored this candidate (every
  // Params::opening_coarse_stride-th grid line each way): score, lines_hit and air_volume
  // (scaled to the whole grid) are then estimates from those lines. A candidate scored
  // in full keeps its first-pass score in coarse_score (0 when there was one pass).
  bool coarse = false;
  double coarse_score = 0;
};

struct OpeningChoice {
  // Unit opening direction in the model frame, and the model-frame vector that the
  // aligned frame's +X takes (perpendicular to `direction`).
  Vec3 direction{0, 0, 1};
  Vec3 x_axis{1, 0, 0};
  // Cavity score of `direction` in [0, 1] (mean air depth difference / extent).
  double score = 0;
  // In [0, 1]: how clearly `direction` beats the best other candidate axis and how deep
  // its cavity is; below Params::opening_min_confidence a warning is added.
  double confidence = 0;
  // True when `direction` came from the scores; false when the default (+Z of the model
  // frame) was kept because no candidate showed a cavity or the default tied.
  bool chosen = false;
  std::vector<OpeningCandidate> candidates;  // every axis scored, best first
  std::string reason;                        // one line for humans
  std::vector<std::string> warnings;
};

// Scores the candidates on `model` (in its own frame, +Z = the caller's default) with
// rays through `rays` (built on `model`) and picks the opening direction. The default
// +Z is kept, with a warning, when no candidate shows a cavity (a flat plate) and wins
// ties within Params::opening_tie_margin. Never fails: a model with no triangles keeps
// the default.
OpeningChoice ChooseOpeningDirection(const Model& model, const RayCaster& rays,
                                     const Params& params);

// Rotation that takes `direction` (non-zero) to +Z by the smallest turn, so that axis
// directions keep the other axes on axes (-Z: half turn about X). Paper 4.1 then reads
// ±X, ±Y, ±Z in the rotated frame.
gp_Trsf RotationToPlusZ(const Vec3& direction);

// Rotation taking choice.direction to +Z and choice.x_axis to +X.
gp_Trsf RotationOf(const OpeningChoice& choice);

// The model every stage works on, its ray caster, and how its frame was found.
struct OrientedModel {
  std::unique_ptr<Model> model;    // built on the part rotated so the opening is +Z
  std::unique_ptr<RayCaster> rays; // built on *model
  Vec3 opening_direction;          // unit, in the part's own (file) coordinates
  bool automatic = false;          // chosen by ChooseOpeningDirection (not the caller's)
  OpeningChoice choice;            // empty candidates when auto was off
  std::vector<std::string> warnings;
  // Phases of the model build, ms (Model's own timings; turning the part rotates the
  // built model, so these are the part's real costs).
  struct BuildTimings {
    double topology_ms = 0, edges_ms = 0, mesh_ms = 0, face_geometry_ms = 0;
  } build;
  // ms: scoring the candidates; the extra cost of turning the part when the chosen
  // direction is not the default (Model::Rotated and the first, discarded BVH;
  // 0 otherwise); building the BVH the stages use.
  double choice_ms = 0, rebuild_ms = 0, bvh_ms = 0;
};

// Builds the model of `shape` with the mold opening along +Z: rotated by
// Params::opening_direction, then, if Params::auto_opening_direction, by the direction
// ChooseOpeningDirection picks on that model (when it differs from the default the model
// is turned with Model::Rotated and the ray caster rebuilt). Errors as Model::Build and
// RayCaster::Build.
absl::StatusOr<OrientedModel> BuildOrientedModel(const TopoDS_Shape& shape,
                                                 const Params& params);

}  // namespace shellseg

#endif  // SHELLSEG_CORE_OPENING_DIRECTION_H_
