#include "fraccol/risk/geometry.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

namespace fraccol::risk {
namespace {

using std::numbers::pi;
constexpr double kTol = 1e-9;

OrientedBox box(double x, double y, double heading, double length, double width) {
  return OrientedBox{Vec2(x, y), heading, length, width};
}

void expect_near(const Vec2& actual, const Vec2& expected, double tol) {
  EXPECT_NEAR(actual.x(), expected.x(), tol);
  EXPECT_NEAR(actual.y(), expected.y(), tol);
}

// A rigid motion of the plane: rotate by `angle` about the origin, then translate.
struct Rigid {
  double angle;
  Vec2 shift;
  Vec2 point(const Vec2& p) const { return rotate(p) + shift; }
  Vec2 rotate(const Vec2& v) const {
    return {std::cos(angle) * v.x() - std::sin(angle) * v.y(),
            std::sin(angle) * v.x() + std::cos(angle) * v.y()};
  }
  OrientedBox apply(const OrientedBox& b) const {
    return {point(b.center), b.heading + angle, b.length, b.width};
  }
};

// Random pairs of car-sized boxes close enough that about half of them overlap.
class RandomPairs {
 public:
  explicit RandomPairs(unsigned seed) : rng_(seed) {}
  std::pair<OrientedBox, OrientedBox> next() {
    std::uniform_real_distribution<double> pos(-3.0, 3.0), ang(-pi, pi), len(0.5, 5.0);
    return {box(pos(rng_), pos(rng_), ang(rng_), len(rng_), len(rng_)),
            box(pos(rng_), pos(rng_), ang(rng_), len(rng_), len(rng_))};
  }
  Rigid next_motion() {
    std::uniform_real_distribution<double> pos(-1000.0, 1000.0), ang(-pi, pi);
    return {ang(rng_), Vec2(pos(rng_), pos(rng_))};
  }

 private:
  std::mt19937 rng_;
};

TEST(WrapAngle, MapsIntoHalfOpenInterval) {
  EXPECT_NEAR(wrap_angle(3 * pi / 2), -pi / 2, 1e-15);
  EXPECT_NEAR(wrap_angle(-3 * pi / 2), pi / 2, 1e-15);
  EXPECT_NEAR(wrap_angle(0.3 + 4 * pi), 0.3, 1e-14);
  EXPECT_DOUBLE_EQ(wrap_angle(pi), pi);
  EXPECT_DOUBLE_EQ(wrap_angle(-pi), pi);  // -pi is outside (-pi, pi]
}

// wrap_angle as it was before its inline in-range test: the reference for the one below.
double plain_wrap_angle(double angle) {
  if (angle > -pi && angle <= pi) return angle;
  if (angle > pi && angle <= 3 * pi) return angle - 2 * pi;
  if (angle <= -pi && angle > -3 * pi) return angle + 2 * pi;
  const double wrapped = std::remainder(angle, 2 * pi);
  return wrapped <= -pi ? wrapped + 2 * pi : wrapped;
}

TEST(WrapAngle, EqualsThePlainWrapBitForBit) {
  std::vector<double> angles = {0.0, -0.0, std::numeric_limits<double>::denorm_min(),
                                -std::numeric_limits<double>::denorm_min(),
                                std::numeric_limits<double>::infinity(),
                                -std::numeric_limits<double>::infinity(),
                                std::numeric_limits<double>::quiet_NaN(), 1e300, -1e300};
  // Each boundary of the branches, and the doubles next to it.
  for (double edge : {pi, -pi, 3 * pi, -3 * pi, 2 * pi, -2 * pi}) {
    double a = edge;
    for (int i = 0; i < 3; ++i) a = std::nextafter(a, -10.0);
    for (int i = 0; i < 7; ++i, a = std::nextafter(a, 10.0)) angles.push_back(a);
  }
  std::mt19937 rng(14);
  for (double scale : {1e-300, 1e-9, 1.0, pi, 4.0, 10.0, 1e3, 1e9}) {
    std::uniform_real_distribution<double> u(-scale, scale);
    for (int i = 0; i < 20000; ++i) angles.push_back(u(rng));
  }
  for (double a : angles) {
    EXPECT_EQ(std::bit_cast<std::uint64_t>(wrap_angle(a)),
              std::bit_cast<std::uint64_t>(plain_wrap_angle(a)))
        << a;
  }
}

TEST(Cross, IsZComponent) {
  EXPECT_DOUBLE_EQ(cross(Vec2(1, 0), Vec2(0, 1)), 1.0);
  EXPECT_DOUBLE_EQ(cross(Vec2(2, 3), Vec2(4, 5)), 2 * 5 - 3 * 4);
}

TEST(OrientedBox, CornersAreCounterClockwiseFromFrontLeft) {
  const auto c = box(1, 2, pi / 2, 4, 2).corners();  // facing +y
  expect_near(c[0], Vec2(0, 4), 1e-12);              // front-left
  expect_near(c[1], Vec2(0, 0), 1e-12);              // rear-left
  expect_near(c[2], Vec2(2, 0), 1e-12);              // rear-right
  expect_near(c[3], Vec2(2, 4), 1e-12);              // front-right
  for (int i = 0; i < 4; ++i) {
    EXPECT_GT(cross(c[(i + 1) % 4] - c[i], c[(i + 2) % 4] - c[(i + 1) % 4]), 0);
  }
}

TEST(BoxesOverlap, KnownConfigurations) {
  const OrientedBox a = box(0, 0, 0, 4, 2);
  EXPECT_TRUE(boxes_overlap(a, box(3.9, 0, 0, 4, 2)));
  EXPECT_FALSE(boxes_overlap(a, box(4.1, 0, 0, 4, 2)));
  EXPECT_TRUE(boxes_overlap(a, box(0, 0, 0, 1, 1)));  // contained
  // Rotated 45°: the corner of a 2×2 square reaches x = cx − √2.
  EXPECT_TRUE(boxes_overlap(a, box(2 + std::sqrt(2.0) - 0.01, 0, pi / 4, 2, 2)));
  EXPECT_FALSE(boxes_overlap(a, box(2 + std::sqrt(2.0) + 0.01, 0, pi / 4, 2, 2)));
  // Separated only along b's own face normal: a's axes overlap, b's do not.
  EXPECT_FALSE(boxes_overlap(box(0, 0, 0, 2, 2), box(1.9, 1.9, pi / 4, 2, 2)));
}

TEST(BoxesOverlap, TouchingEdgesAndCornersDoNotOverlap) {
  const OrientedBox a = box(0, 0, 0, 4, 2);
  EXPECT_FALSE(boxes_overlap(a, box(4, 0, 0, 4, 2)));                        // edge to edge
  EXPECT_FALSE(boxes_overlap(a, box(0, 2, 0, 4, 2)));                        // side by side
  EXPECT_FALSE(boxes_overlap(a, box(4, 2, 0, 4, 2)));                        // corner to corner
  EXPECT_FALSE(boxes_overlap(a, box(2 + std::sqrt(2.0), 0, pi / 4, 2, 2)));  // corner on face
  // The same edge contact in a rotated frame, where the rounding of cos/sin is not exact.
  const Rigid m{0.7, Vec2(12.3, -4.5)};
  EXPECT_FALSE(boxes_overlap(m.apply(a), m.apply(box(4, 0, 0, 4, 2))));
  EXPECT_FALSE(box_contact(m.apply(a), m.apply(box(4, 0, 0, 4, 2))).has_value());
}

TEST(BoxContact, AxisAlignedOffsetGivesKnownDepthNormalAndCentroid) {
  // a spans x∈[−2,2], y∈[−1,1]; b spans x∈[1.5,5.5], y∈[−0.5,1.5]: x-overlap 0.5 < y-overlap
  // 1.5, intersection x∈[1.5,2] × y∈[−0.5,1] with centroid (1.75, 0.25).
  const auto c = box_contact(box(0, 0, 0, 4, 2), box(3.5, 0.5, 0, 4, 2));
  ASSERT_TRUE(c.has_value());
  EXPECT_NEAR(c->depth, 0.5, kTol);
  expect_near(c->normal, Vec2(1, 0), kTol);
  expect_near(c->point, Vec2(1.75, 0.25), kTol);
}

TEST(BoxContact, NormalPointsFromAToB) {
  // b below-left of a, least penetration along y: 2×2 squares, x-overlap 1.5, y-overlap 0.2.
  const auto c = box_contact(box(0, 0, 0, 2, 2), box(-0.5, -1.8, 0, 2, 2));
  ASSERT_TRUE(c.has_value());
  EXPECT_NEAR(c->depth, 0.2, kTol);
  expect_near(c->normal, Vec2(0, -1), kTol);
  expect_near(c->point, Vec2(-0.25, -0.9), kTol);  // x∈[−1,0.5], y∈[−1,−0.8]
}

TEST(BoxContact, RotatedCornerIntoFace) {
  // A 2×2 square at 45° pushes its corner d = 0.1 into a's right face (x = 1). The penetrated
  // region is the triangle (1−d, 0), (1, d), (1, −d), centroid (1 − d/3, 0). On b's diagonal
  // axes the overlap is √2 − 1/√2 + d/√2 ≈ 0.78, so a's face normal is the least one.
  const double d = 0.1;
  const auto c = box_contact(box(0, 0, 0, 2, 2), box(1 + std::sqrt(2.0) - d, 0, pi / 4, 2, 2));
  ASSERT_TRUE(c.has_value());
  EXPECT_NEAR(c->depth, d, kTol);
  expect_near(c->normal, Vec2(1, 0), kTol);
  expect_near(c->point, Vec2(1 - d / 3, 0), kTol);
}

TEST(BoxContact, CrossedBoxesIntersectInTheCentralSquare) {
  const OrientedBox a = box(5, 5, 0, 4, 1);
  const OrientedBox b = box(5, 5, pi / 2, 4, 1);
  const auto ab = box_contact(a, b);
  const auto ba = box_contact(b, a);
  ASSERT_TRUE(ab.has_value());
  ASSERT_TRUE(ba.has_value());
  // Either axis: pushing b out lengthwise takes 2 + 0.5 = 2.5 m.
  EXPECT_NEAR(ab->depth, 2.5, kTol);
  EXPECT_NEAR(ba->depth, 2.5, kTol);
  expect_near(ab->point, Vec2(5, 5), kTol);
  expect_near(ba->point, Vec2(5, 5), kTol);
}

TEST(BoxContact, ContainedBoxDepthIsTheDistanceToPushItOut) {
  // b (1×1 at x = 1.2) lies inside a (x∈[−2,2], y∈[−1,1]): 2 − 0.7 = 1.3 m to the right face
  // beats 1 + 0.5 = 1.5 m to the top face. The intersection is b itself.
  const auto c = box_contact(box(0, 0, 0, 4, 2), box(1.2, 0, 0, 1, 1));
  ASSERT_TRUE(c.has_value());
  EXPECT_NEAR(c->depth, 1.3, kTol);
  expect_near(c->normal, Vec2(1, 0), kTol);
  expect_near(c->point, Vec2(1.2, 0), kTol);
}

TEST(BoxContact, SeparatedBoxesHaveNoContact) {
  EXPECT_FALSE(box_contact(box(0, 0, 0, 4, 2), box(10, 0, 1.0, 4, 2)).has_value());
}

TEST(BoxesOverlap, IsSymmetricAndAgreesWithBoxContact) {
  RandomPairs pairs(20250101);
  int overlapping = 0;
  for (int i = 0; i < 2000; ++i) {
    const auto [a, b] = pairs.next();
    const bool ab = boxes_overlap(a, b);
    EXPECT_EQ(ab, boxes_overlap(b, a));
    EXPECT_EQ(ab, box_contact(a, b).has_value());
    overlapping += ab;
  }
  EXPECT_GT(overlapping, 400);  // the sample exercises both outcomes
  EXPECT_LT(overlapping, 1600);
}

TEST(BoxContact, SwappingBoxesFlipsTheNormalOnly) {
  RandomPairs pairs(7);
  for (int i = 0; i < 2000; ++i) {
    const auto [a, b] = pairs.next();
    const auto ab = box_contact(a, b);
    if (!ab) continue;
    const auto ba = box_contact(b, a);
    ASSERT_TRUE(ba.has_value());
    EXPECT_NEAR(ba->depth, ab->depth, kTol);
    expect_near(ba->normal, -ab->normal, kTol);
    expect_near(ba->point, ab->point, 1e-8);
  }
}

TEST(BoxContact, DepthIsTheMinimalSeparatingTranslation) {
  // Moving b by (depth + ε)·n separates the boxes along n; by (depth − ε)·n it cannot, since
  // no other axis loses more overlap than the distance moved.
  RandomPairs pairs(11);
  const double eps = 1e-6;
  for (int i = 0; i < 2000; ++i) {
    auto [a, b] = pairs.next();
    const auto c = box_contact(a, b);
    if (!c) continue;
    EXPECT_GT(c->depth, 0);
    EXPECT_NEAR(c->normal.norm(), 1.0, 1e-12);
    OrientedBox moved = b;
    moved.center = b.center + (c->depth + eps) * c->normal;
    EXPECT_FALSE(boxes_overlap(a, moved));
    if (c->depth > 2 * eps) {
      moved.center = b.center + (c->depth - eps) * c->normal;
      EXPECT_TRUE(boxes_overlap(a, moved));
    }
  }
}

TEST(BoxContact, ContactPointLiesInsideBothBoxes) {
  RandomPairs pairs(13);
  auto inside = [](const OrientedBox& bx, const Vec2& p) {
    const Vec2 u = direction(bx.heading);
    const Vec2 d = p - bx.center;
    return std::abs(d.dot(u)) <= bx.length / 2 + 1e-9 &&
           std::abs(cross(u, d)) <= bx.width / 2 + 1e-9;
  };
  for (int i = 0; i < 2000; ++i) {
    const auto [a, b] = pairs.next();
    const auto c = box_contact(a, b);
    if (!c) continue;
    EXPECT_TRUE(inside(a, c->point));
    EXPECT_TRUE(inside(b, c->point));
  }
}

TEST(BoxContact, InvariantUnderRigidMotionOfBothBoxes) {
  RandomPairs pairs(42);
  for (int i = 0; i < 2000; ++i) {
    const auto [a, b] = pairs.next();
    const Rigid m = pairs.next_motion();
    const auto c = box_contact(a, b);
    const auto cm = box_contact(m.apply(a), m.apply(b));
    ASSERT_EQ(c.has_value(), cm.has_value());
    if (!c) continue;
    EXPECT_NEAR(cm->depth, c->depth, 1e-8);
    expect_near(cm->normal, m.rotate(c->normal), 1e-8);
    expect_near(cm->point, m.point(c->point), 1e-8);
  }
}

}  // namespace
}  // namespace fraccol::risk

namespace fraccol::risk {
namespace {

// The framed overloads must return what the OrientedBox ones return, bit for bit: the
// analysis and the contact refinement rely on it to keep outputs unchanged.
TEST(FramedBox, EveryTestEqualsItsOrientedBoxOverloadExactly) {
  std::mt19937_64 rng(14);
  std::uniform_real_distribution<double> pos(-3, 3), angle(-4, 4), size(0.3, 6);
  int overlapping = 0;
  for (int i = 0; i < 20000; ++i) {
    const OrientedBox a{Vec2(pos(rng), pos(rng)), angle(rng), size(rng), size(rng)};
    const OrientedBox b{Vec2(pos(rng), pos(rng)), angle(rng), size(rng), size(rng)};
    const FramedBox fa = framed(a), fb = framed(b);
    ASSERT_EQ(boxes_overlap(fa, fb), boxes_overlap(a, b));
    ASSERT_EQ(box_separation(fa, fb), box_separation(a, b));
    ASSERT_EQ(corners(fa), a.corners());
    const auto c = box_contact(a, b), fc = box_contact(fa, fb);
    ASSERT_EQ(c.has_value(), fc.has_value());
    if (c) {
      ++overlapping;
      ASSERT_EQ(c->point, fc->point);
      ASSERT_EQ(c->normal, fc->normal);
      ASSERT_EQ(c->depth, fc->depth);
    }
  }
  EXPECT_GT(overlapping, 2000);
}


// The separating-axis test and the overlap polygon are written for speed (geometry.cc); they
// must return, bit for bit, what the plain formulas give — a projection of each box onto each
// face normal, and a Sutherland–Hodgman clip of a's corners by b's edges — since every score
// depends on them. Headings include exact multiples of a right angle and equal headings,
// where the cross terms vanish.
struct PlainProjection {
  double lo, hi;
};
PlainProjection plain_project(const FramedBox& box, const Vec2& axis) {
  const Vec2 v(-box.u.y(), box.u.x());
  const double c = box.box.center.dot(axis);
  const double half = 0.5 * box.box.length * std::abs(box.u.dot(axis)) +
                      0.5 * box.box.width * std::abs(v.dot(axis));
  return {c - half, c + half};
}

std::array<FacePenetration, 4> plain_penetrations(const FramedBox& a, const FramedBox& b) {
  const std::array<Vec2, 4> axes = {a.u, Vec2(-a.u.y(), a.u.x()), b.u, Vec2(-b.u.y(), b.u.x())};
  std::array<FacePenetration, 4> out;
  for (std::size_t i = 0; i < 4; ++i) {
    const bool flip = axes[i].x() < 0 || (axes[i].x() == 0 && axes[i].y() < 0);
    const Vec2 axis = flip ? Vec2(-axes[i]) : axes[i];
    const PlainProjection pa = plain_project(a, axis), pb = plain_project(b, axis);
    const double forward = pa.hi - pb.lo, backward = pb.hi - pa.lo;
    out[i] = forward <= backward ? FacePenetration{axis, forward} : FacePenetration{-axis, backward};
  }
  return out;
}

std::vector<Vec2> plain_clip(const FramedBox& a, const FramedBox& b) {
  std::vector<Vec2> poly;
  for (const Vec2& c : corners(a)) poly.push_back(c);
  const std::array<Vec2, 4> cb = corners(b);
  for (std::size_t e = 0; e < 4 && !poly.empty(); ++e) {
    const Vec2 p = cb[e], edge = cb[(e + 1) % 4] - p;
    std::vector<Vec2> out;
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const Vec2 cur = poly[i], next = poly[(i + 1) % poly.size()];
      const double sc = cross(edge, cur - p), sn = cross(edge, next - p);
      if (sc >= 0 && out.size() < 8) out.push_back(cur);
      if ((sc >= 0) != (sn >= 0) && out.size() < 8) out.push_back(cur + (sc / (sc - sn)) * (next - cur));
    }
    poly = out;
  }
  return poly;
}

Overlap plain_area_centroid(const std::vector<Vec2>& poly) {
  const Vec2 origin = poly[0];
  double twice_area = 0;
  Vec2 weighted = Vec2::Zero();
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vec2 p = poly[i] - origin, q = poly[(i + 1) % poly.size()] - origin;
    twice_area += cross(p, q);
    weighted += cross(p, q) * (p + q);
  }
  if (!(std::abs(twice_area) > 1e-18)) {
    Vec2 mean = Vec2::Zero();
    for (const Vec2& v : poly) mean += v;
    return {0, mean / static_cast<double>(poly.size())};
  }
  return {0.5 * std::abs(twice_area), origin + weighted / (3.0 * twice_area)};
}

TEST(SeparatingAxes, EqualThePlainProjectionsAndClipBitForBit) {
  std::mt19937_64 rng(41);
  std::uniform_real_distribution<double> pos(-3, 3), angle(-4, 4), size(0.3, 6);
  std::uniform_int_distribution<int> quarter(-4, 4), kind(0, 3);
  int overlapping = 0;
  for (int i = 0; i < 40000; ++i) {
    const double ha = kind(rng) == 0 ? quarter(rng) * pi / 2 : angle(rng);
    const int k = kind(rng);
    const double hb = k == 0 ? quarter(rng) * pi / 2 : k == 1 ? ha : angle(rng);
    const FramedBox a = framed({Vec2(pos(rng), pos(rng)), ha, size(rng), size(rng)});
    const FramedBox b = framed({Vec2(pos(rng), pos(rng)), hb, size(rng), size(rng)});
    const std::array<FacePenetration, 4> fast = face_penetrations(a, b), plain = plain_penetrations(a, b);
    const std::array<FacePenetration, 4> apart = face_separations(a, b);
    double least = plain[0].depth;
    for (std::size_t j = 0; j < 4; ++j) {
      ASSERT_EQ(fast[j].normal, plain[j].normal) << i << ' ' << j;
      ASSERT_EQ(fast[j].depth, plain[j].depth) << i << ' ' << j;
      ASSERT_EQ(std::bit_cast<std::uint64_t>(apart[j].depth), std::bit_cast<std::uint64_t>(plain[j].depth)) << i << ' ' << j;
      // Apart along the axis: the same normal; else the same axis, either way round.
      const bool same = apart[j].normal == plain[j].normal;
      ASSERT_TRUE(same || (plain[j].depth >= 0 && apart[j].normal == -plain[j].normal)) << i << ' ' << j;
      least = std::min(least, plain[j].depth);
    }
    ASSERT_EQ(std::bit_cast<std::uint64_t>(box_separation(a, b)), std::bit_cast<std::uint64_t>(-least)) << i;
    // The axes of the frames with the centres apart (what the contact refinement reuses).
    ASSERT_EQ(std::bit_cast<std::uint64_t>(box_separation(face_axes(a, b), a.box.center, b.box.center)),
              std::bit_cast<std::uint64_t>(-least)) << i;
    ASSERT_EQ(boxes_overlap(a, b), least > kTouchTolerance) << i;
    const std::vector<Vec2> poly = plain_clip(a, b);
    const Overlap o = box_overlap(a, b);
    const Overlap q = poly.size() < 3 ? Overlap{} : plain_area_centroid(poly);
    ASSERT_EQ(o.area, q.area) << i;
    if (o.area > 0) ASSERT_EQ(o.centroid, q.centroid) << i;
    if (const std::optional<Contact> c = box_contact(a, b)) {
      ++overlapping;
      ASSERT_EQ(c->point, poly.empty() ? Vec2(0.5 * (a.box.center + b.box.center))
                                       : plain_area_centroid(poly).centroid) << i;
    }
  }
  EXPECT_GT(overlapping, 4000);
}

}  // namespace
}  // namespace fraccol::risk
