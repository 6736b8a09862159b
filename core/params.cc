#include "core/params.h"

#include <cmath>

#include "absl/strings/str_cat.h"

namespace shellseg {
namespace {

absl::Status CheckRange(const char* name, double v, double lo, double hi) {
  if (std::isnan(v) || v < lo || v > hi) {
    return absl::InvalidArgumentError(
        absl::StrCat("parameter ", name, " = ", v, " is out of range [", lo, ", ", hi, "]"));
  }
  return absl::OkStatus();
}

}  // namespace

absl::Status Params::Validate() const {
  struct Check {
    const char* name;
    double value, lo, hi;
  };
  const Check checks[] = {
      {"draft_angle_deg", draft_angle_deg, 0.0, 30.0},
      {"inclined_angle_deg", inclined_angle_deg, 0.0, 45.0},
      {"facing_down_angle_deg", facing_down_angle_deg, 90.0, 180.0},
      {"gap_tilt_deg", gap_tilt_deg, 0.1, 45.0},
      {"fillet_max_radius_mm", fillet_max_radius_mm, 0.0, 1e6},
      {"hole_max_perimeter_mm", hole_max_perimeter_mm, 0.0, 1e7},
      {"ridge_max_width_mm", ridge_max_width_mm, 0.0, 1e6},
      {"linear_deflection_rel", linear_deflection_rel, 1e-5, 0.1},
      {"angular_deflection_deg", angular_deflection_deg, 1.0, 90.0},
      {"samples_per_face", static_cast<double>(samples_per_face), 1, 64},
      {"smooth_angle_deg", smooth_angle_deg, 0.01, 20.0},
      {"edge_samples", static_cast<double>(edge_samples), 1, 64},
      {"grazing_ray_lift_rel", grazing_ray_lift_rel, 0.0, 0.05},
      {"opening_grid_lines", static_cast<double>(opening_grid_lines), 16, 65536},
      {"opening_coarse_stride", static_cast<double>(opening_coarse_stride), 1, 8},
      {"opening_rescore_margin", opening_rescore_margin, 0.0, 2.0},
      {"opening_rescore_air_share", opening_rescore_air_share, 0.0, 1.0},
      {"opening_merge_angle_deg", opening_merge_angle_deg, 0.0, 30.0},
      {"opening_min_score", opening_min_score, 0.0, 1.0},
      {"opening_tie_margin", opening_tie_margin, 0.0, 1.0},
      {"opening_min_confidence", opening_min_confidence, 0.0, 1.0},
  };
  for (const Check& c : checks) {
    if (absl::Status s = CheckRange(c.name, c.value, c.lo, c.hi); !s.ok()) return s;
  }
  const Vec3& d = opening_direction;
  if (std::isnan(d.x) || std::isnan(d.y) || std::isnan(d.z) || d.Norm() < 1e-9) {
    return absl::InvalidArgumentError(
        "parameter opening_direction must be a non-zero finite vector");
  }
  return absl::OkStatus();
}

}  // namespace shellseg
