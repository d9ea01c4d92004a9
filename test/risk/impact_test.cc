#include "fraccol/risk/impact.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace fraccol::risk {
namespace {

constexpr double kMph = 0.44704;       // m/s per mph
constexpr double kFoot = 0.3048;       // m per ft
constexpr double kPound = 0.45359237;  // kg per lb

ImpactBody body(double mass, double inertia, Vec2 velocity, double yaw_rate, Vec2 r) {
  return ImpactBody{mass, inertia, velocity, yaw_rate, r};
}

ImpactInput input(ImpactBody b1, ImpactBody b2, Vec2 normal, double e,
                  std::optional<double> mu = std::nullopt) {
  return ImpactInput{{b1, b2}, normal, e, mu};
}

Vec2 z_cross(const Vec2& r) { return {-r.y(), r.x()}; }

Vec2 contact_velocity(const ImpactBody& b) { return b.velocity + b.yaw_rate * z_cross(b.r); }

// Post-impact velocity of body i's contact point, from the result alone.
Vec2 contact_velocity_after(const ImpactInput& in, const ImpactResult& out, int i) {
  ImpactBody b = in.bodies[i];
  b.velocity += out.bodies[i].delta_velocity;
  b.yaw_rate += out.bodies[i].delta_yaw_rate;
  return contact_velocity(b);
}

double kinetic_energy(const ImpactInput& in, const ImpactResult* out) {
  double ke = 0;
  for (int i = 0; i < 2; ++i) {
    const ImpactBody& b = in.bodies[i];
    const Vec2 v = b.velocity + (out ? out->bodies[i].delta_velocity : Vec2::Zero());
    const double w = b.yaw_rate + (out ? out->bodies[i].delta_yaw_rate : 0.0);
    ke += 0.5 * b.mass * v.squaredNorm() + 0.5 * b.yaw_inertia * w * w;
  }
  return ke;
}

// Random oblique, rotating, car-like impacts.
class RandomImpacts {
 public:
  explicit RandomImpacts(unsigned seed) : rng_(seed) {}
  ImpactInput next() {
    std::uniform_real_distribution<double> mass(800, 3000), speed(-20, 20), yaw(-1, 1),
        arm(-2.5, 2.5), angle(-std::numbers::pi, std::numbers::pi), e(0, 1);
    auto b = [&] {
      const double m = mass(rng_);
      return body(m, m * 1.8, Vec2(speed(rng_), speed(rng_)), yaw(rng_),
                  Vec2(arm(rng_), arm(rng_)));
    };
    const ImpactBody b1 = b();
    const ImpactBody b2 = b();
    return input(b1, b2, direction(angle(rng_)), e(rng_));
  }

 private:
  std::mt19937 rng_;
};

TEST(PlanarImpact, D1EqualMassesCentral) {
  // 1500 kg at 10 m/s into a stationary 1500 kg car, front to rear along x.
  for (const auto& [e, expected] : {std::pair{0.0, 5.0}, std::pair{0.2, 6.0}}) {
    const ImpactResult r =
        planar_impact(input(body(1500, 2500, Vec2(10, 0), 0, Vec2(2.25, 0)),
                            body(1500, 2500, Vec2::Zero(), 0, Vec2(-2.25, 0)), Vec2::UnitX(), e));
    EXPECT_NEAR(r.bodies[0].delta_v, expected, 1e-12) << "e = " << e;
    EXPECT_NEAR(r.bodies[1].delta_v, expected, 1e-12) << "e = " << e;
    EXPECT_NEAR(r.bodies[0].delta_velocity.x(), -expected, 1e-12);
    EXPECT_NEAR(r.normal_velocity, 10, 1e-12);
    EXPECT_NEAR(r.bodies[0].delta_yaw_rate, 0, 1e-15);
    // Energy lost: ½·m·10² − ½·m·(5 ∓ e·5)² − ½·m·(5 ± e·5)² = ¼·m·100·(1 − e²).
    EXPECT_NEAR(r.energy_loss, 0.25 * 1500 * 100 * (1 - e * e), 1e-8);
  }
}

TEST(PlanarImpact, D2HeadOnInPoundsAndFeetBothStop) {
  // 5000 lb at 20 ft/s meets 2500 lb at 40 ft/s head-on: zero total momentum, e = 0.
  const double m1 = 5000 * kPound;
  const double m2 = 2500 * kPound;
  const ImpactInput in =
      input(body(m1, 3000, Vec2(20 * kFoot, 0), 0, Vec2(2.4, 0)),
            body(m2, 1500, Vec2(-40 * kFoot, 0), 0, Vec2(-2.0, 0)), Vec2::UnitX(), 0.0);
  const ImpactResult r = planar_impact(in);
  EXPECT_NEAR(r.bodies[0].delta_v / kMph, 13.64, 0.01);
  EXPECT_NEAR(r.bodies[1].delta_v / kMph, 27.27, 0.01);
  EXPECT_NEAR((in.bodies[0].velocity + r.bodies[0].delta_velocity).norm(), 0, 1e-12);
  EXPECT_NEAR((in.bodies[1].velocity + r.bodies[1].delta_velocity).norm(), 0, 1e-12);
}

TEST(PlanarImpact, D3OffsetPerpendicularStrikeSpinsTheStruckCar) {
  // Car 1 drives +x through its CG into the side of car 2, 1.0 m ahead of car 2's CG (+y),
  // μ = 0, e = 0: A = 2/1500 + 1.0²/2500, Pn = −10/A = −5769.2 N·s; Δv = 5769.2/1500 =
  // 3.846 m/s each; Δω2 = −(r2 × P)/I2 = −(1.0·5769.2)/2500 = −2.308 rad/s (clockwise).
  const ImpactInput in =
      input(body(1500, 2500, Vec2(10, 0), 0, Vec2(2.25, 0)),
            body(1500, 2500, Vec2::Zero(), 0, Vec2(-0.9, 1.0)), Vec2::UnitX(), 0.0, 0.0);
  const ImpactResult r = planar_impact(in);
  EXPECT_NEAR(r.pn, -5769.23, 0.01);
  EXPECT_NEAR(r.pt, 0, 1e-12);
  EXPECT_TRUE(r.sliding);
  EXPECT_NEAR(r.bodies[0].delta_v, 3.846, 1e-3);
  EXPECT_NEAR(r.bodies[1].delta_v, 3.846, 1e-3);
  EXPECT_NEAR(r.bodies[1].delta_yaw_rate, -2.308, 1e-3);
  EXPECT_NEAR(r.bodies[0].delta_yaw_rate, 0, 1e-15);
}

TEST(PlanarImpact, D4CarHitsPedestrian) {
  const ImpactResult r =
      planar_impact(input(body(1500, 2500, Vec2(10, 0), 0, Vec2(2.25, 0)),
                          body(75, 5, Vec2::Zero(), 0, Vec2(-0.2, 0)), Vec2::UnitX(), 0.0));
  EXPECT_NEAR(r.bodies[1].delta_v, 9.524, 1e-3);  // 1500/1575 · 10
  EXPECT_NEAR(r.bodies[0].delta_v, 0.476, 1e-3);  // 75/1575 · 10
}

TEST(PlanarImpact, OneDimensionalCentralLimit) {
  // Δv1 = m2/(m1+m2)·(1+e)·closing speed, along a normal at 30°.
  const Vec2 n = direction(std::numbers::pi / 6);
  const ImpactResult r = planar_impact(
      input(body(1000, 1200, 15 * n, 0, 1.8 * n), body(2000, 4000, -5 * n, 0, -2.1 * n), n, 0.4));
  EXPECT_NEAR(r.bodies[0].delta_v, 2000.0 / 3000 * 1.4 * 20, 1e-10);
  EXPECT_NEAR(r.bodies[1].delta_v, 1000.0 / 3000 * 1.4 * 20, 1e-10);
}

TEST(PlanarImpact, NoRotationLimitMatchesPointMassClosedForm) {
  // I → ∞: A = C = 1/m1 + 1/m2, B = 0, so P = −(m1·m2/(m1+m2))·((1+e)·un·n + ut·t).
  const double big = 1e15;
  const double m1 = 1200, m2 = 1800, e = 0.3;
  const Vec2 n = direction(0.4);
  const Vec2 t(-n.y(), n.x());
  const ImpactInput in = input(body(m1, big, Vec2(14, 3), 0.3, Vec2(2.0, 0.7)),
                               body(m2, big, Vec2(-2, 8), -0.2, Vec2(-1.1, -1.9)), n, e);
  const Vec2 u = contact_velocity(in.bodies[0]) - contact_velocity(in.bodies[1]);
  const double un = u.dot(n);
  const double ut = u.dot(t);
  const double expected1 = m2 / (m1 + m2) * ((1 + e) * un * n + ut * t).norm();
  const double expected2 = m1 / (m1 + m2) * ((1 + e) * un * n + ut * t).norm();
  const ImpactResult r = planar_impact(in);
  EXPECT_GT(std::abs(ut), 1.0);  // genuinely oblique
  EXPECT_NEAR(r.bodies[0].delta_v, expected1, 1e-8);
  EXPECT_NEAR(r.bodies[1].delta_v, expected2, 1e-8);
}

TEST(PlanarImpact, CommonVelocityRegimeMeetsItsKinematicConditions) {
  RandomImpacts impacts(1);
  for (int i = 0; i < 500; ++i) {
    const ImpactInput in = impacts.next();
    const ImpactResult r = planar_impact(in);
    const Vec2 t = z_cross(in.normal);
    const Vec2 u_after = contact_velocity_after(in, r, 0) - contact_velocity_after(in, r, 1);
    EXPECT_FALSE(r.sliding);
    EXPECT_NEAR(u_after.dot(in.normal), -in.restitution * r.normal_velocity, 1e-9);
    EXPECT_NEAR(u_after.dot(t), 0, 1e-9);
    EXPECT_NEAR(r.mu0, r.pt / r.pn, 1e-12);
  }
}

TEST(PlanarImpact, SlidingRegimeUsesMuWithTheSignOfMu0) {
  RandomImpacts impacts(2);
  int sliding = 0;
  for (int i = 0; i < 500; ++i) {
    ImpactInput in = impacts.next();
    const ImpactResult common = planar_impact(in);
    in.mu = 0.3;
    const ImpactResult r = planar_impact(in);
    ASSERT_EQ(r.sliding, std::abs(common.mu0) > 0.3);
    if (!r.sliding) {
      EXPECT_NEAR((r.impulse - common.impulse).norm(), 0, 1e-9 * (1 + common.impulse.norm()));
      continue;
    }
    ++sliding;
    EXPECT_NEAR(r.mu, std::copysign(0.3, common.mu0), 1e-12);
    EXPECT_NEAR(r.mu0, common.mu0, 1e-12);
    const Vec2 u_after = contact_velocity_after(in, r, 0) - contact_velocity_after(in, r, 1);
    EXPECT_NEAR(u_after.dot(in.normal), -in.restitution * r.normal_velocity, 1e-9);
  }
  EXPECT_GT(sliding, 50);
}

TEST(PlanarImpact, SlidingSolutionJoinsCommonVelocityAtMu0) {
  // Just below μ0 the sliding equations must give the common-velocity impulse.
  RandomImpacts impacts(3);
  for (int i = 0; i < 200; ++i) {
    ImpactInput in = impacts.next();
    const ImpactResult common = planar_impact(in);
    in.mu = common.mu0 * (1 - 1e-12);
    const ImpactResult r = planar_impact(in);
    ASSERT_TRUE(r.sliding);
    EXPECT_NEAR((r.impulse - common.impulse).norm(), 0, 1e-7 * (1 + common.impulse.norm()));
  }
}

TEST(PlanarImpact, LargeMuMeansCommonVelocity) {
  ImpactInput in = RandomImpacts(4).next();
  const ImpactResult common = planar_impact(in);
  in.mu = 1e6;
  const ImpactResult r = planar_impact(in);
  EXPECT_FALSE(r.sliding);
  EXPECT_EQ(r.impulse, common.impulse);
}

TEST(PlanarImpact, ConservesLinearAndAngularMomentum) {
  RandomImpacts impacts(5);
  const Vec2 contact(3.0, -4.0);  // world position of C; the CGs sit at C − r_i
  const Vec2 origin(-7.0, 2.0);   // fixed reference point for angular momentum
  for (int i = 0; i < 500; ++i) {
    ImpactInput in = impacts.next();
    if (i % 2) in.mu = 0.2;
    const ImpactResult r = planar_impact(in);
    Vec2 momentum = Vec2::Zero();
    double angular = 0;
    for (int k = 0; k < 2; ++k) {
      const ImpactBody& b = in.bodies[k];
      momentum += b.mass * r.bodies[k].delta_velocity;
      angular += b.yaw_inertia * r.bodies[k].delta_yaw_rate +
                 b.mass * cross(contact - b.r - origin, r.bodies[k].delta_velocity);
    }
    EXPECT_NEAR(momentum.norm(), 0, 1e-9 * (1 + r.impulse.norm()));
    EXPECT_NEAR(angular, 0, 1e-8 * (1 + r.impulse.norm()));
  }
}

TEST(PlanarImpact, EnergyLossMatchesKineticEnergyChange) {
  RandomImpacts impacts(6);
  for (int i = 0; i < 1000; ++i) {
    ImpactInput in = impacts.next();
    if (i % 3 == 1) in.mu = 0.1;
    if (i % 3 == 2) in.mu = -0.5;  // the sign of a given μ is irrelevant
    const ImpactResult r = planar_impact(in);
    const double lost = kinetic_energy(in, nullptr) - kinetic_energy(in, &r);
    EXPECT_NEAR(r.energy_loss, lost, 1e-7 * (1 + std::abs(lost)));
  }
}

TEST(PlanarImpact, EnergyLossIsNonNegativeForPlasticOrFrictionlessImpacts) {
  // μ = 0: a frictionless impact with 0 ≤ e ≤ 1 loses ½·un²·(1 − e²)/A ≥ 0.
  // e = 0: on the line of impulses with un' = 0 the loss is concave with its maximum at the
  // common-velocity impulse, so sliding impulses between the frictionless and the
  // common-velocity one lose energy too — provided the common-velocity impulse is
  // compressive (Pn < 0). When it is tensile, sticking is unreachable and Brach's rule
  // (sliding when |μ| < |μ0|, sign of μ0) can gain energy; see the next test.
  RandomImpacts impacts(10);
  int checked_sliding = 0;
  for (int i = 0; i < 1000; ++i) {
    ImpactInput in = impacts.next();
    if ((contact_velocity(in.bodies[0]) - contact_velocity(in.bodies[1])).dot(in.normal) < 0) {
      in.normal = -in.normal;  // keep the contact closing along n
    }
    if (i % 2 == 0) {
      in.restitution = 0;
      in.mu = 0.3;
      if (planar_impact(ImpactInput{in.bodies, in.normal, 0.0, std::nullopt}).pn >= 0) continue;
    } else {
      in.mu = 0.0;
    }
    const ImpactResult r = planar_impact(in);
    checked_sliding += in.restitution == 0 && r.sliding;
    EXPECT_GE(r.energy_loss, -1e-7 * (1 + kinetic_energy(in, nullptr)))
        << "e = " << in.restitution << " sliding = " << r.sliding;
  }
  EXPECT_GT(checked_sliding, 20);
}

TEST(PlanarImpact, TensileCommonVelocityImpulseIsAKnownLimitation) {
  // Large tangential slip relative to the closing speed, eccentric contact: the
  // common-velocity normal impulse −[(1+e)·un·C + ut·B]/D comes out positive (pulling the
  // bodies together), μ0 takes the sign that does not oppose the slip, and sliding with
  // that sign feeds energy in. The equations are kept as published; this pins the
  // behaviour. un = 1, ut = −20, B = 2·(2·2)/2500, C = 2/1500 + 2·2²/2500.
  ImpactInput in = input(body(1500, 2500, Vec2(1, -20), 0, Vec2(2, 2)),
                         body(1500, 2500, Vec2::Zero(), 0, Vec2(-2, -2)), Vec2::UnitX(), 0.0);
  const ImpactResult common = planar_impact(in);
  ASSERT_GT(common.normal_velocity, 0);
  EXPECT_GT(common.pn, 0);
  EXPECT_GT(common.energy_loss, 0);  // e = 0 common velocity still stops the contact
  in.mu = 0.3;
  const ImpactResult sliding = planar_impact(in);
  ASSERT_TRUE(sliding.sliding);
  EXPECT_LT(sliding.pn, 0);
  EXPECT_LT(sliding.pt, 0);           // Pt has the sign of the slip ut = −20 ...
  EXPECT_LT(sliding.energy_loss, 0);  // ... so energy is gained
}

TEST(PlanarImpact, CommonVelocityGainsEnergyOnlyBeyondTheEccentricityBound) {
  // Brach's common-velocity solution loses ½(uᵀK⁻¹u − e²·un²·C/D); minimised over ut this
  // is ½·un²·(1/A − e²·C/D), non-negative iff B² ≤ (1 − e²)·A·C. Eccentric impacts with
  // high restitution can therefore gain energy: a limitation of the model, kept visible.
  RandomImpacts impacts(11);
  int gains = 0;
  for (int i = 0; i < 2000; ++i) {
    const ImpactInput in = impacts.next();
    double a = 0, b = 0, c = 0;
    const Vec2 t = z_cross(in.normal);
    for (const ImpactBody& body : in.bodies) {
      const double rn = body.r.dot(in.normal), rt = body.r.dot(t);
      a += 1 / body.mass + rt * rt / body.yaw_inertia;
      b += rn * rt / body.yaw_inertia;
      c += 1 / body.mass + rn * rn / body.yaw_inertia;
    }
    const double e = in.restitution;
    const ImpactResult r = planar_impact(in);
    if (b * b <= (1 - e * e) * a * c) {
      EXPECT_GE(r.energy_loss, -1e-7 * (1 + kinetic_energy(in, nullptr)));
    }
    gains += r.energy_loss < 0;
  }
  EXPECT_GT(gains, 0);  // the bound is not vacuous for this sample
}

TEST(PlanarImpact, SwappingBodiesSwapsResults) {
  RandomImpacts impacts(7);
  for (int i = 0; i < 500; ++i) {
    ImpactInput in = impacts.next();
    if (i % 2) in.mu = 0.25;
    ImpactInput swapped = in;
    std::swap(swapped.bodies[0], swapped.bodies[1]);
    swapped.normal = -in.normal;  // still pointing from body 1 to body 2
    const ImpactResult r = planar_impact(in);
    const ImpactResult s = planar_impact(swapped);
    for (int k = 0; k < 2; ++k) {
      EXPECT_NEAR(s.bodies[k].delta_v, r.bodies[1 - k].delta_v, 1e-9);
      EXPECT_NEAR(s.bodies[k].delta_yaw_rate, r.bodies[1 - k].delta_yaw_rate, 1e-9);
    }
    EXPECT_NEAR(s.energy_loss, r.energy_loss, 1e-6 * (1 + std::abs(r.energy_loss)));
    EXPECT_NEAR(s.normal_velocity, r.normal_velocity, 1e-12);
    EXPECT_EQ(s.sliding, r.sliding);
  }
}

TEST(PlanarImpact, FlippingTheNormalGivesTheSameResponse) {
  RandomImpacts impacts(8);
  for (int i = 0; i < 500; ++i) {
    ImpactInput in = impacts.next();
    if (i % 2) in.mu = 0.25;
    ImpactInput flipped = in;
    flipped.normal = -in.normal;
    const ImpactResult r = planar_impact(in);
    const ImpactResult f = planar_impact(flipped);
    EXPECT_NEAR((f.impulse - r.impulse).norm(), 0, 1e-9 * (1 + r.impulse.norm()));
    EXPECT_NEAR(f.bodies[0].delta_yaw_rate, r.bodies[0].delta_yaw_rate, 1e-9);
    EXPECT_NEAR(f.mu0, r.mu0, 1e-9 * (1 + std::abs(r.mu0)));
    EXPECT_EQ(f.sliding, r.sliding);
  }
}

TEST(PlanarImpact, RotatingTheSceneRotatesTheImpulse) {
  RandomImpacts impacts(9);
  const double angle = 1.1;
  auto rot = [&](const Vec2& v) {
    return Vec2(std::cos(angle) * v.x() - std::sin(angle) * v.y(),
                std::sin(angle) * v.x() + std::cos(angle) * v.y());
  };
  for (int i = 0; i < 200; ++i) {
    const ImpactInput in = impacts.next();
    ImpactInput turned = in;
    for (ImpactBody& b : turned.bodies) {
      b.velocity = rot(b.velocity);
      b.r = rot(b.r);
    }
    turned.normal = rot(in.normal);
    const ImpactResult r = planar_impact(in);
    const ImpactResult t = planar_impact(turned);
    EXPECT_NEAR((t.impulse - rot(r.impulse)).norm(), 0, 1e-9 * (1 + r.impulse.norm()));
    EXPECT_NEAR(t.bodies[1].delta_yaw_rate, r.bodies[1].delta_yaw_rate, 1e-9);
  }
}

// What the crash severity uses per colliding rollout must be planar_impact's, bit for bit.
TEST(ImpactDeltaV, EqualsPlanarImpactExactly) {
  RandomImpacts impacts(14);
  for (int i = 0; i < 2000; ++i) {
    ImpactInput in = impacts.next();
    if (i % 2) in.mu = 0.5;  // both regimes
    const ImpactResult full = planar_impact(in);
    const ImpactDeltaV dv = impact_delta_v(in);
    ASSERT_EQ(dv.delta_v[0], full.bodies[0].delta_v) << i;
    ASSERT_EQ(dv.delta_v[1], full.bodies[1].delta_v) << i;
    ASSERT_EQ(dv.normal_velocity, full.normal_velocity) << i;
    ASSERT_EQ(dv.contact_velocity, contact_velocity(in.bodies[0]) - contact_velocity(in.bodies[1]))
        << i;
  }
}

}  // namespace
}  // namespace fraccol::risk
