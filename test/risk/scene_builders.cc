#include "scene_builders.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Geometry>

namespace fraccol::test {
namespace {

risk::Trajectory car(const std::string& id, double length = 4.5, double width = 1.8) {
  risk::Trajectory t;
  t.id = id;
  t.type = risk::AgentType::kPassenger;
  t.length = length;
  t.width = width;
  return t;
}

int sample_count(double duration, double dt) {
  return static_cast<int>(std::floor(duration / dt + 1e-9)) + 1;
}

}  // namespace

risk::ConflictCase rear_end(const RearEndSpec& spec) {
  risk::ConflictCase c;
  c.scene_id = "rear_end";
  c.type = risk::ConflictType::kRearEndLeadDecelerating;
  c.initiator = car("L");
  c.responder = car("F");
  const double lead_x0 = spec.gap + 4.5;  // centre-to-centre = gap + half lengths
  for (int k = 0; k < sample_count(spec.duration, spec.dt); ++k) {
    const double t = k * spec.dt;
    c.responder.samples.push_back({t, spec.speed * t, 0, 0, spec.speed});
    double x, v;
    if (t <= spec.t_brake) {
      x = lead_x0 + spec.lead_speed * t;
      v = spec.lead_speed;
    } else {
      const double tau = std::min(t - spec.t_brake, spec.lead_speed / spec.lead_decel);
      x = lead_x0 + spec.lead_speed * spec.t_brake + spec.lead_speed * tau -
          0.5 * spec.lead_decel * tau * tau;
      v = spec.lead_speed - spec.lead_decel * tau;
    }
    c.initiator.samples.push_back({t, x, 0, 0, v});
  }
  c.por = spec.t_brake;
  return c;
}

risk::ConflictCase crossing(const CrossingSpec& spec) {
  risk::ConflictCase c;
  c.scene_id = "crossing";
  c.type = risk::ConflictType::kStraightCrossingPath;
  c.initiator = car("I");
  c.responder = car("R");
  // The responder's front reaches x = 0 at t_r; the initiator's centre reaches the
  // origin `offset` later.
  const double t_r = (spec.distance - 2.25) / spec.speed;
  const double t_i = t_r + spec.offset;
  const risk::Vec2 u = risk::direction(spec.angle);
  for (int k = 0; k < sample_count(spec.duration, spec.dt); ++k) {
    const double t = k * spec.dt;
    c.responder.samples.push_back({t, -spec.distance + spec.speed * t, 0, 0, spec.speed});
    const risk::Vec2 p = u * (spec.initiator_speed * (t - t_i));
    c.initiator.samples.push_back({t, p.x(), p.y(), spec.angle, spec.initiator_speed});
  }
  c.por = spec.por;
  return c;
}

risk::ConflictCase random_scene(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> U(0.0, 1.0);
  auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * U(rng); };
  risk::ConflictCase c;
  c.scene_id = "random";
  c.type = risk::ConflictType::kOther;
  c.initiator = car("I", uniform(0.5, 12.0), uniform(0.5, 2.6));
  c.responder = car("R", uniform(0.5, 12.0), uniform(0.5, 2.6));
  const double dt = U(rng) < 0.5 ? 0.1 : 0.04;
  const double duration = uniform(4.0, 10.0);
  // Responder: from the origin heading +x, speed with an optional trend, curving.
  const double v_r = uniform(0.0, 30.0);
  const double a_r = uniform(-3.0, 1.5);
  const double yaw_r = U(rng) < 0.5 ? 0.0 : uniform(-0.25, 0.25);
  // Initiator: crosses the responder's straight-line path near x_c at a random angle.
  const double v_i = uniform(0.0, 25.0);
  const double angle = uniform(-std::numbers::pi, std::numbers::pi);
  const double t_meet = uniform(1.0, duration);
  const risk::Vec2 meet(v_r * t_meet + uniform(-5.0, 5.0), uniform(-3.0, 3.0));
  const risk::Vec2 u = risk::direction(angle);
  double x = 0, y = 0, heading = 0, v = v_r;
  for (int k = 0; k < sample_count(duration, dt); ++k) {
    const double t = k * dt;
    c.responder.samples.push_back({t, x, y, heading, v});
    const double v_next = std::max(0.0, v + a_r * dt);
    const double step = 0.5 * (v + v_next) * dt;
    x += step * std::cos(heading + 0.5 * yaw_r * dt);
    y += step * std::sin(heading + 0.5 * yaw_r * dt);
    heading += yaw_r * dt * (v > 0.1 ? 1.0 : 0.0);
    v = v_next;
    const risk::Vec2 p = meet + u * (v_i * (t - t_meet));
    c.initiator.samples.push_back({t, p.x(), p.y(), angle, v_i});
  }
  c.por = uniform(0.0, 0.6 * duration);
  return c;
}

risk::ConflictCase transformed(const risk::ConflictCase& c, double rotation,
                               const risk::Vec2& shift) {
  risk::ConflictCase out = c;
  const Eigen::Rotation2Dd rot(rotation);
  for (risk::Trajectory* t : {&out.initiator, &out.responder}) {
    for (risk::AgentState& s : t->samples) {
      const risk::Vec2 p = rot * risk::Vec2(s.x, s.y) + shift;
      s.x = p.x();
      s.y = p.y();
      s.heading = risk::wrap_angle(s.heading + rotation);
    }
  }
  return out;
}

double profile_speed(double t, double v0, double t_r, double j, double d) {
  const double tau = t - t_r;
  if (tau <= 0) return v0;
  const double ramp = d / j;
  const double v = tau <= ramp ? v0 - 0.5 * j * tau * tau : v0 - 0.5 * d * ramp - d * (tau - ramp);
  return std::max(v, 0.0);
}

}  // namespace fraccol::test
