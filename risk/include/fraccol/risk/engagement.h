#pragma once
// The contact of two colliding footprints as it develops (README "Crash severity"): the
// impulse centre and the contact normal come from the engagement that follows first touch,
// not from the first-touch sliver, so that they do not jump when the poses move by a
// rounding error.
//
// Impulse centre: the contact force of crushing structures grows with the crushed area
// (a linear crush stiffness per unit of engaged width, Campbell) and acts at its centroid,
// so the impulse acts at the force-weighted mean of the overlap centroids while the boxes,
// on their pre-impact motion, travel kEngagementTravel into each other. Each body's lever
// arm is measured in its own pose at each instant of that travel.
// Normal: the mean of the face normals along which the boxes were still apart
// kEngagementTravel before first touch (on the same relative motion), each weighted by that
// separation — the faces the approach pushed through, blended where two of them are crossed
// at once (corner on corner).
#include <optional>

#include "fraccol/risk/geometry.h"

namespace fraccol::risk {

/// Relative travel over which the engagement is taken [m] [E]: the combined crush of two
/// cars at the L0 boundary (≈ 0.3 m each).
inline constexpr double kEngagementTravel = 0.5;

struct Engagement {
  Vec2 r_a = Vec2::Zero();        ///< a's CG → impulse centre [m]
  Vec2 r_b = Vec2::Zero();        ///< b's CG → impulse centre [m]
  Vec2 normal = Vec2::UnitX();    ///< unit contact normal, from a toward b
};

/// Engagement of two overlapping boxes at (or just after) first touch, b moving relative to
/// a at `relative_velocity` (v_b − v_a of the CGs) [m/s]; nullopt when they do not overlap.
/// Without relative motion (or when the travel finds no overlap or no face apart) it is
/// the first-touch contact of box_contact. Symmetric: swapping a and b (and negating the
/// velocity) swaps r_a and r_b and negates the normal.
std::optional<Engagement> engagement(const FramedBox& a, const FramedBox& b,
                                     const Vec2& relative_velocity);
/// engagement(a, b, relative_velocity) of boxes the caller knows to overlap
/// (boxes_overlap(a, b), e.g. a contact refinement that has just tested them), without
/// testing that again.
Engagement engagement_of_overlapping(const FramedBox& a, const FramedBox& b,
                                     const Vec2& relative_velocity);

}  // namespace fraccol::risk
