#pragma once
// A plain 3-vector for the DEM's hot loops: contiguous, trivially copyable, no deal.II
// Tensor machinery inside the contact loop (doc/ARCHITECTURE.md, "The DEM": nothing
// virtual, allocated or looked up per pair).

#include <cmath>

namespace eunoe::dem
{
struct Vec3
{
  double x = 0, y = 0, z = 0;
  double &operator[](unsigned int d) { return (&x)[d]; }
  double operator[](unsigned int d) const { return (&x)[d]; }
};

inline Vec3 operator+(const Vec3 &a, const Vec3 &b)
{
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
inline Vec3 operator-(const Vec3 &a, const Vec3 &b)
{
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
inline Vec3 operator-(const Vec3 &a)
{
  return {-a.x, -a.y, -a.z};
}
inline Vec3 operator*(double s, const Vec3 &a)
{
  return {s * a.x, s * a.y, s * a.z};
}
inline Vec3 &operator+=(Vec3 &a, const Vec3 &b)
{
  a.x += b.x;
  a.y += b.y;
  a.z += b.z;
  return a;
}
inline Vec3 &operator-=(Vec3 &a, const Vec3 &b)
{
  a.x -= b.x;
  a.y -= b.y;
  a.z -= b.z;
  return a;
}
inline double dot(const Vec3 &a, const Vec3 &b)
{
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
inline Vec3 cross(const Vec3 &a, const Vec3 &b)
{
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline double norm2(const Vec3 &a)
{
  return dot(a, a);
}
inline double norm(const Vec3 &a)
{
  return std::sqrt(dot(a, a));
}
} // namespace eunoe::dem
