#pragma once
// Planar geometry of agent footprints: oriented boxes, their overlap, and the contact
// configuration (point and normal) at first contact. World frame, metres, radians CCW from +x.
#include <array>
#include <cmath>
#include <numbers>
#include <optional>

#include <Eigen/Core>

namespace fraccol::risk {

using Vec2 = Eigen::Vector2d;

/// Penetrations at or below this count as touching, so that boxes placed edge to edge stay
/// apart after the rounding of a rotation. Far below any footprint scale. [m]
inline constexpr double kTouchTolerance = 1e-9;

namespace detail {
/// wrap_angle of an angle outside (-pi, pi), or NaN.
double wrap_angle_outside(double angle);
}  // namespace detail

/// Angle wrapped to (-pi, pi]. Inline for the common case, an angle strictly inside (a heading
/// change between two samples, ±0 included), which it returns as it is without a call; ±pi
/// and the rest go to the call.
inline double wrap_angle(double angle) {
  if (std::abs(angle) < std::numbers::pi) return angle;
  return detail::wrap_angle_outside(angle);
}
/// Unit vector of `heading`.
Vec2 direction(double heading);
/// z-component of the 2-D cross product a × b.
double cross(const Vec2& a, const Vec2& b);

struct OrientedBox {
  Vec2 center = Vec2::Zero();
  double heading = 0;  ///< [rad] direction of the length axis
  double length = 0;   ///< full extent along the heading [m]
  double width = 0;    ///< full extent across the heading [m]

  /// Corners counter-clockwise: front-left, rear-left, rear-right, front-right.
  std::array<Vec2, 4> corners() const;
};

/// True when the interiors intersect (separating-axis test over the four face normals).
/// Boxes that only touch along an edge or at a corner do not overlap.
bool boxes_overlap(const OrientedBox& a, const OrientedBox& b);

/// Signed separation along the best separating axis [m]: the negated least penetration over
/// the four face normals. Positive when apart, negative when overlapping; continuous in the
/// poses. boxes_overlap(a, b) ⇔ box_separation(a, b) < −kTouchTolerance.
double box_separation(const OrientedBox& a, const OrientedBox& b);

struct Contact {
  Vec2 point;      ///< centroid of the intersection polygon [m], world frame
  Vec2 normal;     ///< unit; the separating axis of least penetration, pointing from a to b
  double depth;    ///< penetration along `normal` [m], > 0
};

/// Contact configuration of two overlapping boxes; nullopt when they do not overlap.
/// Meant for the first-contact instant (small depth): the intersection centroid is the
/// contact point and the least-penetration face normal is the contact normal.
std::optional<Contact> box_contact(const OrientedBox& a, const OrientedBox& b);

/// A box with the unit vector of its heading computed once, u = direction(box.heading): what
/// repeated tests of one pose share (a TTC search, a contact refinement), so that they need no
/// trigonometry. Each function below returns, bit for bit, what its OrientedBox overload
/// returns for the same boxes.
struct FramedBox {
  OrientedBox box;
  Vec2 u = Vec2::UnitX();  ///< direction(box.heading)
};

FramedBox framed(const OrientedBox& box);
std::array<Vec2, 4> corners(const FramedBox& b);
bool boxes_overlap(const FramedBox& a, const FramedBox& b);
double box_separation(const FramedBox& a, const FramedBox& b);
std::optional<Contact> box_contact(const FramedBox& a, const FramedBox& b);

/// What the separating-axis test of two boxes takes from their headings and sizes alone: the
/// four face axes (a's u and v, then b's, as they are, not oriented canonically) and each
/// box's half extent along each. Poses that differ only in their centres share it (a contact
/// refinement while the initiator keeps its heading and the responder its path segment).
struct FaceAxes {
  std::array<Vec2, 4> axis;
  std::array<double, 4> half_a, half_b;
};
FaceAxes face_axes(const FramedBox& a, const FramedBox& b);
/// box_separation(a, b), bit for bit, of boxes with the axes `axes` = face_axes(a, b) and the
/// centres ca and cb.
double box_separation(const FaceAxes& axes, const Vec2& ca, const Vec2& cb);

/// Area and area centroid of the intersection of two boxes; area 0 (and the centroid
/// meaningless) when they do not overlap. Continuous in the poses.
struct Overlap {
  double area = 0;                  ///< [m²]
  Vec2 centroid = Vec2::Zero();     ///< [m], world frame
};
Overlap box_overlap(const FramedBox& a, const FramedBox& b);

/// One of the four face axes of a pair of boxes (a's two, then b's two): `normal` is the
/// unit axis oriented from a toward b, `depth` the translation of b along it that separates
/// the two projections (≤ 0: apart along this axis by −depth).
struct FacePenetration {
  Vec2 normal;
  double depth;
};
std::array<FacePenetration, 4> face_penetrations(const FramedBox& a, const FramedBox& b);
/// face_penetrations(a, b) where the boxes are apart along an axis (depth < 0), bit for bit;
/// the same depths elsewhere, with a normal that may be the opposite one there (what needs
/// only the axes that separate the boxes, without orienting the axes canonically).
std::array<FacePenetration, 4> face_separations(const FramedBox& a, const FramedBox& b);

}  // namespace fraccol::risk
