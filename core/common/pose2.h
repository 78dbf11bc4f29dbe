// A planar pose (x, y, theta) in SI units with SE(2) composition, REP-103 right-handed frames.
// Source: standard rigid-body algebra (e.g. Probabilistic Robotics, ch. 5); used by every layer.
#pragma once

#include <cmath>
#include <numbers>

namespace dsloc {

// Wraps an angle into [-pi, pi).
inline double NormalizeAngle(double a) {
  const double two_pi = 2.0 * std::numbers::pi;
  a = std::fmod(a + std::numbers::pi, two_pi);
  if (a < 0.0) a += two_pi;
  return a - std::numbers::pi;
}

struct Vec2 {
  double x = 0.0;
  double y = 0.0;
  friend Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
  friend Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
  friend Vec2 operator*(double s, Vec2 a) { return {s * a.x, s * a.y}; }
  friend bool operator==(Vec2, Vec2) = default;
  double Norm() const { return std::sqrt(x * x + y * y); }
};

inline double Dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
inline double Cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }

struct Pose2 {
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;

  Vec2 Translation() const { return {x, y}; }
  // this * p: p expressed in this frame, returned in the parent frame.
  Pose2 operator*(const Pose2& p) const {
    const double c = std::cos(theta), s = std::sin(theta);
    return {x + c * p.x - s * p.y, y + s * p.x + c * p.y, NormalizeAngle(theta + p.theta)};
  }
  Vec2 operator*(Vec2 v) const {
    const double c = std::cos(theta), s = std::sin(theta);
    return {x + c * v.x - s * v.y, y + s * v.x + c * v.y};
  }
  Pose2 Inverse() const {
    const double c = std::cos(theta), s = std::sin(theta);
    return {-c * x - s * y, s * x - c * y, NormalizeAngle(-theta)};
  }
  friend bool operator==(const Pose2&, const Pose2&) = default;
};

// The motion from a to b expressed in a's frame: a.Inverse() * b.
inline Pose2 Between(const Pose2& a, const Pose2& b) { return a.Inverse() * b; }

inline double Distance(const Pose2& a, const Pose2& b) {
  return (a.Translation() - b.Translation()).Norm();
}
inline double AngleDistance(double a, double b) { return std::abs(NormalizeAngle(a - b)); }

}  // namespace dsloc
