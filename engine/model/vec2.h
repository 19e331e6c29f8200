#pragma once
// The engine is 2-D; the vector type sits behind one alias so a 3-D slab can come later.
#include <Eigen/Core>

namespace chipdem {
using Vec2 = Eigen::Vector2d;

// z-component of the 2-D cross product a x b.
inline double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }
// a rotated by +90 degrees.
inline Vec2 perp(const Vec2& a) { return Vec2(-a.y(), a.x()); }
}  // namespace chipdem
