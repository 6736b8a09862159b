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
  // r_max, mm: largest fillet radius recognized as an edge/vertex blend. Paper 5: 6.5 mm.
  double fillet_max_radius_mm = 6.5;
  // l_max, mm: largest perimeter of a hole or pocket recognized as a hole. Paper 5: 100 mm.
  double hole_max_perimeter_mm = 100.0;
  // d_w, mm: largest ridge width for the extruded/depressed ridge transitions.
  // Paper 4.2.2 names it without a value; 10 mm covers rims of parts up to ~3 mm wall.
  double ridge_max_width_mm = 10.0;
  // Mold opening direction (unit vector, part coordinates). The part is rotated so
  // that this maps to +Z before recognition (paper 4.1 assumes +Z). Default +Z.
  Vec3 opening_direction{0, 0, 1};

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
