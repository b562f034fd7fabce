#pragma once
// Small fixed-size vectors of the DEM. Eigen gives value semantics and inlined arithmetic; the
// particle and bond stores keep arrays of these (one array per attribute, structure of arrays).
// LaneVec3 is the same arithmetic on three plain doubles, for the loops that run one bond or
// contact per SIMD lane: the compiler vectorises a loop of these across its iterations, where it
// does not vectorise one of Eigen vectors. The vector helpers and the contact law are templates
// over the two, so that each formula is written once.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>

namespace floe::dem
{
  using Vec3 = Eigen::Vector3d;

  constexpr double pi = 3.14159265358979323846;

  /// Three doubles with the few operations of Vec3 that the lane loops need (see above).
  struct LaneVec3
  {
    double x, y, z;

    double dot(const LaneVec3 &o) const { return x * o.x + y * o.y + z * o.z; }
    double squaredNorm() const { return dot(*this); }
    double norm() const { return std::sqrt(squaredNorm()); }
    LaneVec3
    cross(const LaneVec3 &o) const
    {
      return {y * o.z - z * o.y, z * o.x - x * o.z, x * o.y - y * o.x};
    }

    LaneVec3 operator+(const LaneVec3 &o) const { return {x + o.x, y + o.y, z + o.z}; }
    LaneVec3 operator-(const LaneVec3 &o) const { return {x - o.x, y - o.y, z - o.z}; }
    LaneVec3 operator*(const double s) const { return {x * s, y * s, z * s}; }
    LaneVec3 &operator+=(const LaneVec3 &o) { return *this = *this + o; }
    LaneVec3 &operator-=(const LaneVec3 &o) { return *this = *this - o; }
    LaneVec3 &operator*=(const double s) { return *this = *this * s; }
  };

  inline LaneVec3 operator*(const double s, const LaneVec3 &v) { return v * s; }

  /// @p v where @p condition holds, else zero: a lane's select, branch-free.
  inline LaneVec3
  zero_unless(const bool condition, const LaneVec3 &v)
  {
    return {condition ? v.x : 0.0, condition ? v.y : 0.0, condition ? v.z : 0.0};
  }

  /// The part of @p v normal to the unit vector @p n.
  template <class V>
  inline V
  tangential_part(const V &v, const V &n)
  {
    return v - v.dot(n) * n;
  }

  /// Rotates a vector that lay in the tangent plane of an old normal into the plane normal to the
  /// unit vector @p n, keeping its length (the usual DEM update of a contact or bond history).
  /// Zero when @p v is zero or along @p n. Branch-free, so that it runs in a lane loop.
  template <class V>
  inline V
  rotate_into_plane(const V &v, const V &n)
  {
    const double length_squared    = v.squaredNorm();
    const V      projected         = tangential_part(v, n);
    const double projected_squared = projected.squaredNorm();
    const double scale =
      projected_squared > 0.0 ? std::sqrt(length_squared / projected_squared) : 0.0;
    return projected * scale;
  }
} // namespace floe::dem
