// Every threshold of the recognizer, with the paper's symbol, unit and default.
// This is the one place where the defaults are documented; the proto, the CLI
// flags and the README refer here.
#ifndef SHELLSEG_CORE_PARAMS_H_
#define SHELLSEG_CORE_PARAMS_H_

#include "absl/status/status.h"
#include "core/geom.h"

namespace shellseg {

struct Params {
  // ε, degrees: draft angle; splits Region I (θ_f <= 90°+ε) from Region II
  // and bounds "nearly horizontal facing up" (θ_f <= ε). Paper 4.1.1, default 3°.
  double draft_angle_deg = 3.0;
  // θ_t, degrees: inclination allowed for inner wall and bottom faces. Paper 4.3.1, 10°.
  double inclined_angle_deg = 10.0;
  // θ_f above which a face counts as facing down (candidate outer, outer bottom).
  // Paper 4.1.1 (1), 4.4.1, 4.4.3: 170°.
  double facing_down_angle_deg = 170.0;
  // Degrees: a line from a face that escapes sees out only through a gap in the part (a
  // slit or window in the far wall of a cavity, not the open outside) when tilted by this
  // either way in one plane it meets the part both times. Extends 4.1.1's C2 (a cavity's
  // end wall facing a slit down the opposite wall is no candidate wall). Default 10°.
  double gap_tilt_deg = 10.0;
  // r_max, mm: largest fillet radius recognized as an edge/vertex blend. Paper 5: 6.5 mm.
  double fillet_max_radius_mm = 6.5;
  // l_max, mm: largest perimeter of a hole or pocket recognized as a hole. Paper 5: 100 mm.
  double hole_max_perimeter_mm = 100.0;
  // d_w, mm: largest ridge width for the extruded/depressed ridge transitions.
  // Paper 4.2.2 names it without a value; 10 mm covers rims of parts up to ~3 mm wall.
  double ridge_max_width_mm = 10.0;
  // Mold opening direction (unit vector, part coordinates). The part is rotated so
  // that this maps to +Z before recognition (paper 4.1 assumes +Z). Default +Z.
  // With auto_opening_direction it is only the default, kept for parts that show no
  // cavity (a flat plate) and preferred on ties.
  Vec3 opening_direction{0, 0, 1};
  // Choose the opening direction from the part's shape (core/opening_direction.h):
  // the axis its cavity opens towards. false: opening_direction is used as given.
  bool auto_opening_direction = true;
  // Lines per candidate axis in the air-depth grid over the part's footprint (two rays
  // per line, four more where a line sees air). Default 576 (24 x 24).
  int opening_grid_lines = 576;
  // Two-pass scoring of the candidate axes (issue 5, cost): every candidate is first
  // scored on every opening_coarse_stride-th line of its grid each way (a quarter of the
  // lines at 2); the lines left are then traced only for the default, the best two by
  // that coarse score, and the candidates that could tie with the best: coarse score
  // within opening_rescore_margin of the best coarse score, or coarse air volume at least
  // opening_rescore_air_share of the best one's, and then every one whose coarse score
  // comes within opening_rescore_margin of the runner-up's full score (the confidence
  // reads it). Those score exactly as in one pass (the same lines, summed in the same
  // order); the others, far below the best and the runner-up, keep the coarse estimate.
  // The bounds are five times the tie rule's opening_tie_margin and two thirds of its
  // half the air; the first pass's error on the real corpus (25 files, 90 candidates
  // scored both ways) has a median of 0.006 and is below 0.07 but for one leading axis
  // (ut61e +Z: 0.542 coarse, 0.646 full; the best is always completed). 1 = one pass,
  // every line of every candidate. Defaults 2, 0.1, 1/3.
  int opening_coarse_stride = 2;
  double opening_rescore_margin = 0.1;
  double opening_rescore_air_share = 1.0 / 3.0;
  // Candidate opening axes closer than this, degrees, are one candidate (axes first,
  // so a part modelled on the axes keeps exact axes). Default 3 (the draft angle).
  double opening_merge_angle_deg = 3.0;
  // Smallest cavity score (enclosed air depth seen from +d minus from -d, over the
  // extent along d; 0 = none, 1 = a full-depth cavity over the whole footprint) that
  // counts as a cavity; below it the default is kept with a warning. Default 0.05.
  double opening_min_score = 0.05;
  // The default direction wins when its score is within this of the best. Default 0.02.
  double opening_tie_margin = 0.02;
  // An automatic choice below this confidence (0..1) carries a warning. Default 0.3.
  double opening_min_confidence = 0.3;

  // Tessellation for the ray caster: linear deflection as a fraction of the part's
  // bounding-box diagonal, and angular deflection in degrees.
  double linear_deflection_rel = 0.002;
  double angular_deflection_deg = 20.0;
  // Sample points per face for ray checks; the verdict is a majority vote over them.
  // The paper used one (its Fig. 18a, b failures come from that); 1 reproduces it.
  int samples_per_face = 5;
  // Edge convexity: faces whose normals differ by less than this along the whole
  // edge meet tangentially (smooth, G1).
  double smooth_angle_deg = 2.0;
  // Points measured along each edge for convexity and continuity.
  int edge_samples = 5;
  // A ray that grazes its own face (e.g. ±X from a horizontal bottom) starts lifted off
  // the face along its outward normal by this fraction of the bounding-box diagonal,
  // so it does not run along the face into the neighbouring edge.
  double grazing_ray_lift_rel = 1e-3;

  // Returns InvalidArgument naming the first field that is out of range or NaN.
  absl::Status Validate() const;
};

}  // namespace shellseg

#endif  // SHELLSEG_CORE_PARAMS_H_
