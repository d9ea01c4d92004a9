#include "fraccol/risk/engagement.h"

#include <array>
#include <cmath>

namespace fraccol::risk {
namespace {

// Midpoints of kSteps equal parts of the engagement travel: the force-weighted mean is
// continuous in the poses whatever the number; two resolve the overlap's growth as well as
// four did in the property test (engagement_test) at half the cost per colliding rollout.
constexpr int kSteps = 2;
// Below this relative speed there is no direction of approach to follow [m/s].
constexpr double kStillSpeed = 1e-9;

FramedBox moved(FramedBox box, const Vec2& shift) {
  box.box.center += shift;
  return box;
}

// Face normals weighted by the separation along each a travel `back` before first touch.
std::optional<Vec2> approach_normal(const FramedBox& a, const FramedBox& b, const Vec2& back) {
  Vec2 sum = Vec2::Zero();
  for (const FacePenetration& f : face_separations(a, moved(b, -back))) {
    if (f.depth < 0) sum += -f.depth * f.normal;
  }
  const double norm = sum.norm();
  if (!(norm > 0)) return std::nullopt;
  return Vec2(sum / norm);
}

}  // namespace

std::optional<Engagement> engagement(const FramedBox& a, const FramedBox& b,
                                     const Vec2& relative_velocity) {
  if (!boxes_overlap(a, b)) return std::nullopt;  // as box_contact: touching is not overlapping
  return engagement_of_overlapping(a, b, relative_velocity);
}

Engagement engagement_of_overlapping(const FramedBox& a, const FramedBox& b,
                                     const Vec2& relative_velocity) {
  const double speed = relative_velocity.norm();
  if (speed > kStillSpeed) {
    const Vec2 travel = kEngagementTravel / speed * relative_velocity;
    double weight = 0;
    Vec2 r_a = Vec2::Zero(), r_b = Vec2::Zero();
    for (int k = 0; k < kSteps; ++k) {
      const FramedBox bk = moved(b, (k + 0.5) / kSteps * travel);
      const Overlap o = box_overlap(a, bk);
      weight += o.area;
      r_a += o.area * (o.centroid - a.box.center);
      r_b += o.area * (o.centroid - bk.box.center);
    }
    const std::optional<Vec2> n = approach_normal(a, b, travel);
    if (weight > 0 && n) return Engagement{r_a / weight, r_b / weight, *n};
  }
  // No relative motion to follow, or a graze the travel leaves: the first-touch contact.
  const std::optional<Contact> touch = box_contact(a, b);
  return Engagement{touch->point - a.box.center, touch->point - b.box.center, touch->normal};
}

}  // namespace fraccol::risk
