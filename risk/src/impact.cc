#include "fraccol/risk/impact.h"

#include <cmath>

namespace fraccol::risk {
namespace {

// ẑ × r for the planar cross product with the yaw axis.
Vec2 z_cross(const Vec2& r) { return {-r.y(), r.x()}; }

Vec2 contact_velocity(const ImpactBody& body) {
  return body.velocity + body.yaw_rate * z_cross(body.r);
}

// Impulse coefficients of Brach's planar impact (crash-severity.md): the contact velocity
// change is Δun = A·Pn − B·Pt and Δut = C·Pt − B·Pn.
struct Coefficients {
  double a;
  double b;
  double c;
};

Coefficients coefficients(const ImpactInput& in, const Vec2& n, const Vec2& t) {
  Coefficients k{0, 0, 0};
  for (const ImpactBody& body : in.bodies) {
    const double rn = body.r.dot(n);
    const double rt = body.r.dot(t);
    k.a += 1 / body.mass + rt * rt / body.yaw_inertia;
    k.b += rn * rt / body.yaw_inertia;
    k.c += 1 / body.mass + rn * rn / body.yaw_inertia;
  }
  return k;
}

// Response of one body to the impulse `p` acting on it at its contact point.
ImpactBodyResult body_response(const ImpactBody& body, const Vec2& p) {
  ImpactBodyResult r;
  r.delta_velocity = p / body.mass;
  r.delta_v = r.delta_velocity.norm();
  r.delta_yaw_rate = cross(body.r, p) / body.yaw_inertia;
  return r;
}

ImpactBody after_impact(ImpactBody body, const ImpactBodyResult& r) {
  body.velocity += r.delta_velocity;
  body.yaw_rate += r.delta_yaw_rate;
  return body;
}

double ratio(double pt, double pn) { return pn != 0 ? pt / pn : 0; }

// The impulse (crash-severity.md) with what it is solved from: what planar_impact and
// impact_delta_v share.
struct Solution {
  Vec2 u;        // contact velocity of body 1 relative to body 2 before impact
  double un;     // u·n
  double pn, pt, mu0;
  bool sliding = false;
  Vec2 impulse;  // P on body 1
};

Solution solve(const ImpactInput& in) {
  Solution s;
  const Vec2& n = in.normal;
  const Vec2 t = z_cross(n);
  s.u = contact_velocity(in.bodies[0]) - contact_velocity(in.bodies[1]);
  s.un = s.u.dot(n);
  const double ut = s.u.dot(t);
  const double e = in.restitution;
  const Coefficients k = coefficients(in, n, t);
  // (b) common tangential velocity: un' = −e·un, ut' = 0.
  const double d = k.a * k.c - k.b * k.b;
  s.pn = -((1 + e) * s.un * k.c + ut * k.b) / d;
  s.pt = -((1 + e) * s.un * k.b + ut * k.a) / d;
  s.mu0 = ratio(s.pt, s.pn);
  // (a) sliding: |Pt| = |μ|·|Pn| with the sign of μ0 (Brach), which opposes the slip when
  // the common-velocity impulse is compressive (Pn < 0).
  if (in.mu && std::abs(*in.mu) < std::abs(s.mu0)) {
    const double mu = std::copysign(std::abs(*in.mu), s.mu0);
    s.pn = -(1 + e) * s.un / (k.a - mu * k.b);
    s.pt = mu * s.pn;
    s.sliding = true;
  }
  s.impulse = s.pn * n + s.pt * t;
  return s;
}

}  // namespace

ImpactResult planar_impact(const ImpactInput& in) {
  const Solution s = solve(in);
  ImpactResult out;
  out.normal_velocity = s.un;
  out.mu0 = s.mu0;
  out.sliding = s.sliding;
  out.pn = s.pn;
  out.pt = s.pt;
  out.mu = ratio(s.pt, s.pn);
  out.impulse = s.impulse;

  out.bodies[0] = body_response(in.bodies[0], out.impulse);
  out.bodies[1] = body_response(in.bodies[1], -out.impulse);
  const Vec2 u_after = contact_velocity(after_impact(in.bodies[0], out.bodies[0])) -
                       contact_velocity(after_impact(in.bodies[1], out.bodies[1]));
  out.energy_loss = -0.5 * s.impulse.dot(s.u + u_after);
  return out;
}

ImpactDeltaV impact_delta_v(const ImpactInput& in) {
  const Solution s = solve(in);
  // As body_response: Δv = |P/m| of each body.
  return {{(s.impulse / in.bodies[0].mass).norm(), (-s.impulse / in.bodies[1].mass).norm()},
          s.un,
          s.u};
}

}  // namespace fraccol::risk
