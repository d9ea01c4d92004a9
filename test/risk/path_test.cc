#include "fraccol/risk/path.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <random>

namespace fraccol::risk {
namespace {

using std::numbers::pi;
constexpr double kInf = std::numeric_limits<double>::infinity();

void expect_near(const Vec2& actual, const Vec2& expected, double tol) {
  EXPECT_NEAR(actual.x(), expected.x(), tol);
  EXPECT_NEAR(actual.y(), expected.y(), tol);
}

double s_end(const Path& path) { return path.point_arclengths().back(); }

// A random polyline with steps of 0.5–5 m turning by up to ±60° per vertex.
std::vector<Vec2> random_polyline(std::mt19937& rng, int n) {
  std::uniform_real_distribution<double> step(0.5, 5.0), turn(-pi / 3, pi / 3);
  std::vector<Vec2> pts{Vec2(3, -7)};
  double heading = 0.4;
  for (int i = 1; i < n; ++i) {
    heading += turn(rng);
    pts.push_back(pts.back() + step(rng) * direction(heading));
  }
  return pts;
}

TEST(Path, StraightLineIsParameterisedByDistance) {
  const Path path({Vec2(0, 0), Vec2(10, 0), Vec2(20, 0)}, 1.0);
  EXPECT_EQ(path.point_arclengths(), (std::vector<double>{0, 10, 20}));
  ASSERT_EQ(path.segments().size(), 1u);  // collinear steps form one segment
  const PathPose p = path.pose_at(15);
  expect_near(p.position, Vec2(15, 0), 1e-12);
  EXPECT_DOUBLE_EQ(p.heading, 0);  // the segment direction, not the fallback
}

TEST(Path, LShapedPathTurnsAtTheVertex) {
  const Path path({Vec2(0, 0), Vec2(10, 0), Vec2(10, 5)}, 0);
  EXPECT_EQ(path.point_arclengths(), (std::vector<double>{0, 10, 15}));
  const auto& seg = path.segments();
  ASSERT_EQ(seg.size(), 2u);
  EXPECT_DOUBLE_EQ(seg[0].s0, 0);
  EXPECT_DOUBLE_EQ(seg[0].s1, 10);
  EXPECT_DOUBLE_EQ(seg[1].s0, 10);
  EXPECT_EQ(seg[1].s1, kInf);
  EXPECT_DOUBLE_EQ(path.heading(0), 0);
  EXPECT_NEAR(path.heading(1), pi / 2, 1e-15);
  expect_near(seg[1].direction, Vec2(0, 1), 1e-15);

  const PathPose before = path.pose_at(9);
  expect_near(before.position, Vec2(9, 0), 1e-12);
  EXPECT_DOUBLE_EQ(before.heading, 0);
  const PathPose after = path.pose_at(12);
  expect_near(after.position, Vec2(10, 2), 1e-12);
  EXPECT_NEAR(after.heading, pi / 2, 1e-15);
}

TEST(Path, ExtendsStraightPastBothEnds) {
  const Path path({Vec2(0, 0), Vec2(10, 0), Vec2(10, 5)}, 0);
  const PathPose past = path.pose_at(40);  // 25 m beyond the last point, along +y
  expect_near(past.position, Vec2(10, 30), 1e-12);
  EXPECT_NEAR(past.heading, pi / 2, 1e-15);
  const PathPose behind = path.pose_at(-3);  // backwards along the first segment
  expect_near(behind.position, Vec2(-3, 0), 1e-12);
  EXPECT_DOUBLE_EQ(behind.heading, 0);
  EXPECT_EQ(path.segment_index(-3), 0u);
  EXPECT_EQ(path.segment_index(1e9), 1u);
}

TEST(Path, HeadingsAndAxesAreThoseOfTheSegmentDirectionsInAnyOrderOfUse) {
  // A wiggly polyline of many segments; axes asked for first, from the end, then headings.
  std::vector<Vec2> points;
  for (int k = 0; k < 200; ++k) points.emplace_back(0.4 * k, std::sin(0.1 * k) + 1e-9 * (k % 3));
  const Path path(points, 0);
  const std::size_t n = path.segments().size();
  ASSERT_GT(n, 100u);
  const auto bits = [](double x) { return std::bit_cast<std::uint64_t>(x); };
  for (std::size_t j = n; j-- > 0;) {
    const Vec2& d = path.segments()[j].direction;
    const Vec2 expected = direction(std::atan2(d.y(), d.x()));
    EXPECT_EQ(bits(path.axis(j).x()), bits(expected.x())) << j;
    EXPECT_EQ(bits(path.axis(j).y()), bits(expected.y())) << j;
  }
  const Path copy = path;
  for (std::size_t j = 0; j < n; ++j) {
    const Vec2& d = path.segments()[j].direction;
    EXPECT_EQ(bits(path.heading(j)), bits(std::atan2(d.y(), d.x()))) << j;
    EXPECT_EQ(bits(copy.heading(j)), bits(path.heading(j))) << j;
    EXPECT_EQ(bits(path.pose_at(path.segments()[j].s0).heading), bits(path.heading(j))) << j;
  }
}

TEST(Path, DuplicatePointsAreMergedAndShareArclength) {
  // (0,0) → (3,4) → (6,8): a 3-4-5 line with a repeated start and a 1e-7 m jitter.
  const Path path({Vec2(0, 0), Vec2(0, 0), Vec2(3, 4), Vec2(3, 4 + 1e-7), Vec2(6, 8)}, 0);
  EXPECT_EQ(path.point_arclengths(), (std::vector<double>{0, 0, 5, 5, 10}));
  ASSERT_EQ(path.segments().size(), 1u);
  EXPECT_NEAR(path.heading(0), std::atan2(4.0, 3.0), 1e-15);
  expect_near(path.pose_at(7.5).position, Vec2(4.5, 6), 1e-12);
}

TEST(Path, ABendOfMoreThanTheCollinearToleranceStartsASegment) {
  const Path path({Vec2(0, 0), Vec2(10, 0), Vec2(20, 1e-6)}, 0);  // 1e-7 rad bend
  ASSERT_EQ(path.segments().size(), 2u);
  EXPECT_NEAR(path.heading(1), 1e-7, 1e-15);
}

TEST(Path, DegeneratePathRunsAlongFallbackHeading) {
  const Path path({Vec2(1, 2), Vec2(1, 2), Vec2(1, 2 + 1e-8)}, pi / 2);
  EXPECT_EQ(path.point_arclengths(), (std::vector<double>{0, 0, 0}));
  ASSERT_EQ(path.segments().size(), 1u);
  EXPECT_DOUBLE_EQ(path.segments()[0].s0, 0);
  EXPECT_EQ(path.segments()[0].s1, kInf);
  const PathPose p = path.pose_at(3);
  expect_near(p.position, Vec2(1, 5), 1e-12);
  EXPECT_NEAR(p.heading, pi / 2, 1e-15);
  expect_near(path.pose_at(-1).position, Vec2(1, 1), 1e-12);
}

TEST(Path, SinglePointUsesFallbackHeading) {
  const Path path({Vec2(-4, 0)}, pi);
  expect_near(path.pose_at(2).position, Vec2(-6, 0), 1e-12);
  EXPECT_NEAR(std::abs(path.pose_at(2).heading), pi, 1e-15);
}

TEST(Path, SegmentIndexMatchesLinearScan) {
  std::mt19937 rng(3);
  const Path path(random_polyline(rng, 40), 0);
  const auto& seg = path.segments();
  auto linear = [&](double s) {
    std::size_t i = 0;
    while (i + 1 < seg.size() && s >= seg[i + 1].s0) ++i;
    return i;
  };
  std::uniform_real_distribution<double> s(-10.0, seg.back().s0 + 10.0);
  for (int k = 0; k < 5000; ++k) {
    const double v = s(rng);
    EXPECT_EQ(path.segment_index(v), linear(v)) << "s = " << v;
  }
  for (std::size_t i = 0; i < seg.size(); ++i) {
    EXPECT_EQ(path.segment_index(seg[i].s0), i);  // a vertex belongs to the segment it starts
  }
}

TEST(Path, SegmentIndexAndCurvatureSearchedFromAnySegmentAreTheSame) {
  std::mt19937 rng(5);
  const Path path(random_polyline(rng, 40), 0);
  const std::size_t n = path.segments().size();
  std::uniform_real_distribution<double> s(-10.0, path.segments().back().s0 + 10.0);
  std::uniform_int_distribution<std::size_t> near(0, n);  // n: one past the end
  for (int k = 0; k < 5000; ++k) {
    const double v = s(rng);
    const std::size_t from = near(rng);
    EXPECT_EQ(path.segment_index(v, from), path.segment_index(v)) << "s = " << v << " from " << from;
    EXPECT_EQ(path.curvature_at(v, from), path.curvature_at(v)) << "s = " << v << " from " << from;
  }
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t from : {std::size_t{0}, i, n - 1, n}) {
      EXPECT_EQ(path.segment_index(path.segments()[i].s0, from), i);
    }
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (std::size_t from : {std::size_t{0}, n / 2, n}) {
    EXPECT_EQ(path.segment_index(nan, from), path.segment_index(nan));
    EXPECT_EQ(path.segment_index(inf, from), n - 1);
    EXPECT_EQ(path.segment_index(-inf, from), 0u);
  }
}

TEST(Path, PosesPassThroughInputPointsAndAreContinuousAtVertices) {
  std::mt19937 rng(5);
  const std::vector<Vec2> pts = random_polyline(rng, 30);
  const Path path(pts, 0);
  const std::vector<double>& s = path.point_arclengths();
  ASSERT_EQ(s.size(), pts.size());
  const double eps = 1e-6;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    expect_near(path.pose_at(s[i]).position, pts[i], 1e-9);
    const Vec2 left = path.pose_at(s[i] - eps).position;
    const Vec2 right = path.pose_at(s[i] + eps).position;
    EXPECT_LE((left - pts[i]).norm(), eps + 1e-9);
    EXPECT_LE((right - pts[i]).norm(), eps + 1e-9);
  }
  for (std::size_t i = 1; i < pts.size(); ++i) {
    EXPECT_NEAR(s[i] - s[i - 1], (pts[i] - pts[i - 1]).norm(), 1e-9);
  }
}

// Issue 10 item 6: the curvature of a polyline sampling a circle of radius 20 m (every 2°,
// counter-clockwise) is 1/20 m⁻¹ along the arc, −1/20 clockwise, 0 on a straight run and on
// the straight extension past the last point.
TEST(Path, CurvatureOfASampledCircleIsOneOverItsRadius) {
  for (double turn : {1.0, -1.0}) {
    std::vector<Vec2> pts;
    for (int i = 0; i <= 45; ++i) {
      const double a = i * 2.0 * pi / 180.0;
      pts.emplace_back(20.0 * std::sin(a), turn * 20.0 * (1.0 - std::cos(a)));
    }
    const Path path(pts, 0.0);
    const double chord = 2.0 * 20.0 * std::sin(pi / 180.0);  // one 2° step
    for (double s : {5.0, 12.3, 20.0, 28.0}) {
      EXPECT_NEAR(path.curvature_at(s), turn * (2.0 * pi / 180.0) / chord, 1e-9) << s;
    }
    EXPECT_NEAR(path.curvature_at(s_end(path) + 3.0), 0.0, 0.0);
  }
  const Path straight({Vec2(0, 0), Vec2(10, 0), Vec2(20, 0)}, 0.0);
  EXPECT_EQ(straight.curvature_at(7.0), 0.0);
}

}  // namespace
}  // namespace fraccol::risk
