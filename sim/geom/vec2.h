// SPDX-License-Identifier: MIT
#pragma once

#include <cmath>
#include <numbers>

namespace rc2d::geom {

/// A 2-D vector in the server's world frame (metres, or metres/cycle; +y towards the bottom
/// touch line). Kept tiny and constexpr so the physics hot path inlines it.
struct Vec2 {
    double x = 0.0;
    double y = 0.0;

    constexpr Vec2() = default;
    constexpr Vec2(double x_, double y_) : x(x_), y(y_) {}

    constexpr Vec2 operator+(Vec2 o) const { return {x + o.x, y + o.y}; }
    constexpr Vec2 operator-(Vec2 o) const { return {x - o.x, y - o.y}; }
    constexpr Vec2 operator-() const { return {-x, -y}; }
    constexpr Vec2 operator*(double s) const { return {x * s, y * s}; }
    constexpr Vec2 operator/(double s) const { return {x / s, y / s}; }
    constexpr Vec2& operator+=(Vec2 o) { x += o.x; y += o.y; return *this; }
    constexpr Vec2& operator-=(Vec2 o) { x -= o.x; y -= o.y; return *this; }
    constexpr Vec2& operator*=(double s) { x *= s; y *= s; return *this; }
    constexpr bool operator==(const Vec2&) const = default;

    /// Euclidean length.
    double norm() const { return std::hypot(x, y); }
    /// Squared length (no sqrt).
    constexpr double squaredNorm() const { return x * x + y * y; }
    /// Direction in radians, atan2(y, x); 0 for the zero vector (as the server's PVector::th).
    double angleRad() const { return (x == 0.0 && y == 0.0) ? 0.0 : std::atan2(y, x); }
    constexpr double dot(Vec2 o) const { return x * o.x + y * o.y; }
    /// z component of the 3-D cross product.
    constexpr double cross(Vec2 o) const { return x * o.y - y * o.x; }
    /// Rotated counter-clockwise (towards +y) by a radians.
    Vec2 rotated(double a) const { return rotated(std::cos(a), std::sin(a)); }
    /// Rotated by the angle whose cosine and sine are c and s (to rotate several vectors by
    /// one angle with one cos/sin pair).
    Vec2 rotated(double c, double s) const { return {x * c - y * s, x * s + y * c}; }

    /// polar(r, theta) = (r cos theta, r sin theta), theta in radians.
    static Vec2 polar(double r, double theta_rad) {
        return {r * std::cos(theta_rad), r * std::sin(theta_rad)};
    }
};

inline constexpr double kPi = std::numbers::pi;

constexpr double degToRad(double deg) { return deg * kPi / 180.0; }
constexpr double radToDeg(double rad) { return rad * 180.0 / kPi; }

/// Normalises an angle into [-pi, pi] (the server's normalize_angle).
inline double normalizeRad(double a) {
    if (std::abs(a) > 2.0 * kPi) a = std::fmod(a, 2.0 * kPi);
    if (a < -kPi) a += 2.0 * kPi;
    if (a > kPi) a -= 2.0 * kPi;
    return a;
}

/// Normalises an angle into [-180, 180] degrees.
inline double normalizeDeg(double a) { return radToDeg(normalizeRad(degToRad(a))); }

}  // namespace rc2d::geom
