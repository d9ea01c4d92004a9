#include "fraccol/sumo/footprint_contact.h"

#include <algorithm>
#include <array>
#include <limits>

#include "fraccol/sumo/sumo_boundary.h"

namespace fraccol::sumo_bridge {
namespace {

// Least penetration of b into a along the normals of a's edges (negative: apart on one).
double least_penetration(std::span<const risk::Vec2> a, std::span<const risk::Vec2> b) {
  double least = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < a.size(); ++i) {
    const risk::Vec2 d = a[(i + 1) % a.size()] - a[i];
    const risk::Vec2 n(-d.y(), d.x());
    const double l = n.norm();
    if (l <= 0) continue;
    double a_lo = std::numeric_limits<double>::infinity(), a_hi = -a_lo;
    double b_lo = a_lo, b_hi = -a_lo;
    for (const risk::Vec2& p : a) {
      a_lo = std::min(a_lo, p.dot(n) / l);
      a_hi = std::max(a_hi, p.dot(n) / l);
    }
    for (const risk::Vec2& p : b) {
      b_lo = std::min(b_lo, p.dot(n) / l);
      b_hi = std::max(b_hi, p.dot(n) / l);
    }
    least = std::min(least, std::min(a_hi, b_hi) - std::max(a_lo, b_lo));
  }
  return least;
}

}  // namespace

bool convex_polygons_overlap(std::span<const risk::Vec2> a, std::span<const risk::Vec2> b) {
  if (a.size() < 3 || b.size() < 3) return false;
  return std::min(least_penetration(a, b), least_penetration(b, a)) > risk::kTouchTolerance;
}

std::vector<risk::Vec2> agent_footprint(const SumoAgent& a, const std::optional<risk::Vec2>& back,
                                        bool cut_corners) {
  if (back && !a.person) {
    std::vector<risk::Vec2> f =
        sumo_footprint(sumo_front_from_state(a.state, a.length), *back, a.width, cut_corners);
    if (!f.empty()) return f;
  }
  const risk::OrientedBox box{{a.state.x, a.state.y}, a.state.heading, a.length, a.width};
  const std::array<risk::Vec2, 4> c = box.corners();
  return {c.begin(), c.end()};
}

}  // namespace fraccol::sumo_bridge
