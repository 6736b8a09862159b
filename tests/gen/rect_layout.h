// Axis-aligned rectangles placed at random on a floor or a bottom, kept a gap apart: where
// families put features (slots, bosses, pockets, feet) so that none overlaps another.
#ifndef SHELLSEG_TESTS_GEN_RECT_LAYOUT_H_
#define SHELLSEG_TESTS_GEN_RECT_LAYOUT_H_

#include <optional>
#include <utility>
#include <vector>

#include "tests/gen/labeled_shape.h"

namespace shellseg::gen {

struct Rect {
  double x0, x1, y0, y1;  // x0 < x1, y0 < y1
};

inline Rect RectAround(double x, double y, double hx, double hy) {
  return {x - hx, x + hx, y - hy, y + hy};
}

class RectLayout {
 public:
  // The free area [x0, x1] x [y0, y1]; Place tries `attempts` random centres.
  RectLayout(double x0, double x1, double y0, double y1, int attempts)
      : x0_(x0), x1_(x1), y0_(y0), y1_(y1), attempts_(attempts) {}

  // Inside the area and `gap` away from every rectangle placed.
  bool Fits(const Rect& r, double gap) const {
    if (r.x0 < x0_ || r.x1 > x1_ || r.y0 < y0_ || r.y1 > y1_) return false;
    for (const Rect& o : placed_) {
      if (r.x0 < o.x1 + gap && o.x0 < r.x1 + gap && r.y0 < o.y1 + gap && o.y0 < r.y1 + gap) {
        return false;
      }
    }
    return true;
  }
  void Add(const Rect& r) { placed_.push_back(r); }

  // A random centre for a rectangle of half extents (hx, hy) that fits (and is added), or
  // nullopt when none of the attempts fits.
  std::optional<std::pair<double, double>> Place(Rng& rng, double hx, double hy, double gap) {
    if (x0_ + hx >= x1_ - hx || y0_ + hy >= y1_ - hy) return std::nullopt;
    for (int attempt = 0; attempt < attempts_; ++attempt) {
      const double x = rng.Uniform(x0_ + hx, x1_ - hx);
      const double y = rng.Uniform(y0_ + hy, y1_ - hy);
      if (Fits(RectAround(x, y, hx, hy), gap)) {
        Add(RectAround(x, y, hx, hy));
        return std::make_pair(x, y);
      }
    }
    return std::nullopt;
  }

 private:
  double x0_, x1_, y0_, y1_;
  int attempts_;
  std::vector<Rect> placed_;
};

}  // namespace shellseg::gen

#endif  // SHELLSEG_TESTS_GEN_RECT_LAYOUT_H_
