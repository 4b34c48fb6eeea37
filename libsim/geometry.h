// 2-D vectors and angles in the soccer server's global frame (PHYSICS.md §1).
//
// +x points to the right goal, +y points down on the monitor; an angle is measured from +x
// towards +y, so positive angles are clockwise as drawn. The simulator stores angles in
// radians; commands and traces use degrees.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>
#include <numbers>

namespace stormer::sim {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kTwoPi = 2.0 * std::numbers::pi;

/// Degrees to radians, as the server converts command arguments.
inline double Deg2Rad(double deg) { return deg * kPi / 180.0; }
/// Radians to degrees.
inline double Rad2Deg(double rad) { return rad * 180.0 / kPi; }

/// Normalises an angle (radians) into [-pi, pi] the way the server does: fmod only when
/// |a| > 2*pi, then one shift by 2*pi.
inline double NormalizeAngle(double a) {
  if (std::fabs(a) > kTwoPi) a = std::fmod(a, kTwoPi);
  if (a < -kPi) a += kTwoPi;
  if (a > kPi) a -= kTwoPi;
  return a;
}

/// A 2-D vector (metres, metres/cycle or metres/cycle^2 depending on use).
struct Vec2 {
  double x = 0.0;
  double y = 0.0;

  constexpr Vec2 operator+(const Vec2& o) const { return {x + o.x, y + o.y}; }
  constexpr Vec2 operator-(const Vec2& o) const { return {x - o.x, y - o.y}; }
  constexpr Vec2 operator-() const { return {-x, -y}; }
  constexpr Vec2 operator*(double s) const { return {x * s, y * s}; }
  constexpr Vec2 operator/(double s) const { return {x / s, y / s}; }
  constexpr Vec2& operator+=(const Vec2& o) {
    x += o.x;
    y += o.y;
    return *this;
  }
  constexpr Vec2& operator-=(const Vec2& o) {
    x -= o.x;
    y -= o.y;
    return *this;
  }
  constexpr Vec2& operator*=(double s) {
    x *= s;
    y *= s;
    return *this;
  }
  constexpr bool operator==(const Vec2& o) const = default;

  /// Squared length.
  constexpr double R2() const { return x * x + y * y; }
  /// Length (the server's PVector::r()).
  double R() const { return std::sqrt(x * x + y * y); }
  /// Direction in radians, 0 for the zero vector (the server's PVector::th()).
  double Th() const { return (x == 0.0 && y == 0.0) ? 0.0 : std::atan2(y, x); }
  /// Rotates by an angle in radians.
  Vec2 Rotated(double rad) const {
    const double c = std::cos(rad);
    const double s = std::sin(rad);
    return {x * c - y * s, x * s + y * c};
  }
  /// Dot product.
  constexpr double Dot(const Vec2& o) const { return x * o.x + y * o.y; }

  /// The vector of length r in direction th (radians): the server's PVector::fromPolar.
  static Vec2 Polar(double r, double th) { return {r * std::cos(th), r * std::sin(th)}; }
};

inline constexpr Vec2 operator*(double s, const Vec2& v) { return v * s; }

/// Pitch geometry constants (PHYSICS.md §1); only goal_width is a parameter.
inline constexpr double kPitchHalfLength = 52.5;  // m
inline constexpr double kPitchHalfWidth = 34.0;   // m
inline constexpr double kPitchMargin = 5.0;       // m drawn outside the lines
inline constexpr double kGoalPostRadius = 0.06;   // m
inline constexpr double kPenaltyAreaLength = 16.5;
inline constexpr double kPenaltyAreaHalfWidth = 20.16;
inline constexpr double kGoalAreaLength = 5.5;
inline constexpr double kGoalAreaHalfWidth = 9.16;
inline constexpr double kCentreCircleRadius = 9.15;
inline constexpr double kCornerKickMargin = 1.0;

/// A one-entry memo of Vec2::Th and of the rotation's cos/sin, for loops over many states
/// that mostly share a direction (the candidates of one decision: every turn and kick leaves
/// the player where he is). Results are exactly Th() and Rotated(): keys are compared by their
/// bits (atan2 tells +0 from -0). One object per thread.
class TrigMemo {
 public:
  /// v.Th().
  double Th(Vec2 v) {
    if (!th_valid_ || !SameBits(v.x, th_key_.x) || !SameBits(v.y, th_key_.y)) {
      th_key_ = v;
      th_ = v.Th();
      th_valid_ = true;
    }
    return th_;
  }
  /// v.Rotated(rad).
  Vec2 Rotated(Vec2 v, double rad) {
    if (!rot_valid_ || !SameBits(rad, rot_key_)) {
      rot_key_ = rad;
      c_ = std::cos(rad);
      s_ = std::sin(rad);
      rot_valid_ = true;
    }
    return {v.x * c_ - v.y * s_, v.x * s_ + v.y * c_};
  }

 private:
  static bool SameBits(double a, double b) {
    uint64_t x, y;
    std::memcpy(&x, &a, sizeof x);
    std::memcpy(&y, &b, sizeof y);
    return x == y;
  }
  Vec2 th_key_;
  double th_ = 0.0;
  bool th_valid_ = false;
  double rot_key_ = 0.0;
  double c_ = 1.0, s_ = 0.0;
  bool rot_valid_ = false;
};

}  // namespace stormer::sim
