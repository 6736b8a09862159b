// Small value types shared by every stage, so that headers above the model layer
// need no OCCT include.
#ifndef SHELLSEG_CORE_GEOM_H_
#define SHELLSEG_CORE_GEOM_H_

#include <algorithm>
#include <cmath>
#include <limits>

namespace shellseg {

struct Vec3 {
  double x = 0, y = 0, z = 0;

  Vec3 operator+(const Vec3& o) const { return {x + o.x, y + o.y, z + o.z}; }
  Vec3 operator-(const Vec3& o) const { return {x - o.x, y - o.y, z - o.z}; }
  Vec3 operator*(double s) const { return {x * s, y * s, z * s}; }
  Vec3 operator-() const { return {-x, -y, -z}; }
  double Dot(const Vec3& o) const { return x * o.x + y * o.y + z * o.z; }
  Vec3 Cross(const Vec3& o) const {
    return {y * o.z - z * o.y, z * o.x - x * o.z, x * o.y - y * o.x};
  }
  double Norm() const { return std::sqrt(Dot(*this)); }
  Vec3 Normalized() const {
    const double n = Norm();
    return n > 0 ? Vec3{x / n, y / n, z / n} : Vec3{};
  }
  double operator[](int i) const { return i == 0 ? x : (i == 1 ? y : z); }
};

// Angle between two unit vectors, in degrees (0..180).
inline double AngleDeg(const Vec3& a, const Vec3& b) {
  const double c = std::clamp(a.Dot(b), -1.0, 1.0);
  return std::acos(c) * 180.0 / M_PI;
}

struct Box3 {
  Vec3 min{std::numeric_limits<double>::max(), std::numeric_limits<double>::max(),
           std::numeric_limits<double>::max()};
  Vec3 max{std::numeric_limits<double>::lowest(), std::numeric_limits<double>::lowest(),
           std::numeric_limits<double>::lowest()};

  bool IsEmpty() const { return min.x > max.x; }
  void Add(const Vec3& p) {
    min = {std::min(min.x, p.x), std::min(min.y, p.y), std::min(min.z, p.z)};
    max = {std::max(max.x, p.x), std::max(max.y, p.y), std::max(max.z, p.z)};
  }
  void Add(const Box3& b) {
    if (b.IsEmpty()) return;
    Add(b.min);
    Add(b.max);
  }
  Vec3 Size() const { return IsEmpty() ? Vec3{} : max - min; }
  double Diagonal() const { return Size().Norm(); }
};

}  // namespace shellseg

#endif  // SHELLSEG_CORE_GEOM_H_
