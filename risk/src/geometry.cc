#include "fraccol/risk/geometry.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>
#include <type_traits>
#include <vector>

namespace fraccol::risk {
namespace {

// Depths closer than this are ties; ties break on the axis direction so that the chosen
// normal does not depend on which box is a and which is b.
constexpr double kDepthTieTolerance = 1e-12;  // [m]

struct AxisPenetration {
  Vec2 axis;     // unit, canonical orientation (see canonical_axis); breaks depth ties
  Vec2 normal;   // ±axis, the direction in which moving b separates the boxes soonest
  double depth;  // translation of b along `normal` that separates the projections; <= 0
                 // means they are already separate
};

// Axis with x > 0, or x == 0 and y > 0: a face normal and its opposite are the same axis.
Vec2 canonical_axis(const Vec2& axis) {
  const bool flip = axis.x() < 0 || (axis.x() == 0 && axis.y() < 0);
  return flip ? Vec2(-axis) : axis;
}

double dot(const Vec2& p, const Vec2& q) { return p.x() * q.x() + p.y() * q.y(); }

// face_axes (geometry.h): the separating-axis test's face normals and the half extent of
// each box's projection onto each.
// A box's half extent along a unit axis n is ½L·|u·n| + ½W·|v·n| (v = ẑ × u). The absolute
// values need no canonical orientation, and of the sixteen products only four differ, each
// computed once, bit for bit as the projection would: along its own axes a box's cross term
// is exactly 0 (so its extent is ½L·(u·u) or ½W·(u·u)), and between the boxes
// |u_a·u_b| = |v_a·v_b| and |u_a·v_b| = |v_a·u_b| exactly (IEEE products commute, and a
// difference rounds to the negation of the reversed difference).
FaceAxes axes_of(const OrientedBox& a, const Vec2& ua, const OrientedBox& b, const Vec2& ub) {
  const Vec2 va(-ua.y(), ua.x()), vb(-ub.y(), ub.x());
  const double la = 0.5 * a.length, wa = 0.5 * a.width;
  const double lb = 0.5 * b.length, wb = 0.5 * b.width;
  const double na = std::abs(dot(ua, ua)), nb = std::abs(dot(ub, ub));
  const double c = std::abs(dot(ua, ub)), s = std::abs(dot(va, ub));
  return {{ua, va, ub, vb},
          {la * na, wa * na, la * c + wa * s, la * s + wa * c},
          {lb * c + wb * s, lb * s + wb * c, lb * nb, wb * nb}};
}

// Along one axis, the translations of b that separate the projections: pushing b forward
// needs pa.hi − pb.lo, backward pb.hi − pa.lo; the smaller one is the direction from a's
// centre toward b's centre (their difference is 2·(c_a − c_b)·axis).
struct Push {
  double forward, backward;
};
Push push(const Vec2& axis, const Vec2& ca, double ha, const Vec2& cb, double hb) {
  const double pa = ca.dot(axis), pb = cb.dot(axis);
  return {(pa + ha) - (pb - hb), (pb + hb) - (pa - ha)};
}

// The four face normals of the two boxes with the projection overlap on each.
std::array<AxisPenetration, 4> penetrations(const FramedBox& a, const FramedBox& b) {
  const FaceAxes f = axes_of(a.box, a.u, b.box, b.u);
  std::array<AxisPenetration, 4> out;
  for (std::size_t i = 0; i < 4; ++i) {
    const Vec2 axis = canonical_axis(f.axis[i]);
    const Push p = push(axis, a.box.center, f.half_a[i], b.box.center, f.half_b[i]);
    out[i] = p.forward <= p.backward ? AxisPenetration{axis, axis, p.forward}
                                     : AxisPenetration{axis, -axis, p.backward};
  }
  return out;
}

// The least of the four penetrations' depths, without their normals: reversing an axis
// exactly swaps its two pushes, so the axes need no canonical orientation here.
double least_penetration_depth(const FaceAxes& f, const Vec2& ca, const Vec2& cb) {
  double least = 0;
  for (std::size_t i = 0; i < 4; ++i) {
    const Push p = push(f.axis[i], ca, f.half_a[i], cb, f.half_b[i]);
    const double depth = p.forward <= p.backward ? p.forward : p.backward;
    least = i == 0 ? depth : std::min(least, depth);
  }
  return least;
}

bool all_overlap(const std::array<AxisPenetration, 4>& pens) {
  return std::all_of(pens.begin(), pens.end(),
                     [](const AxisPenetration& p) { return p.depth > kTouchTolerance; });
}

const AxisPenetration& least_penetration(const std::array<AxisPenetration, 4>& pens) {
  auto worse = [](const AxisPenetration& p, const AxisPenetration& q) {
    if (std::abs(p.depth - q.depth) > kDepthTieTolerance) return p.depth < q.depth;
    return std::atan2(p.axis.y(), p.axis.x()) < std::atan2(q.axis.y(), q.axis.x());
  };
  return *std::min_element(pens.begin(), pens.end(), worse);
}

// A convex polygon of at most 8 vertices: the intersection of two quadrilaterals, kept on
// the stack because box_contact runs once per colliding rollout. v[n] repeats v[0] (close()),
// so that the edge from each vertex to the next needs no wrap.
struct Polygon {
  static constexpr std::size_t kMaxVertices = 8;
  std::array<Vec2, kMaxVertices + 1> v;
  std::size_t n = 0;
  void close() { v[n] = v[0]; }
};

// Sutherland–Hodgman: clips `subject` (closed) by the half-plane left of the directed edge
// p→q. Each vertex's side is computed once (the two edges at a vertex share it), and which
// vertices are kept and which edges cross the line are bits of two masks; a subject wholly
// inside or wholly outside is not copied (`out` is then left as it was). `count` is
// subject.n, as a std::integral_constant where the caller knows it.
enum class Clip { kInside, kOutside, kClipped };
template <class Count>
Clip clip_left_of(const Polygon& subject, const Vec2& p, const Vec2& q, Polygon& out, Count count) {
  const Vec2 edge = q - p;
  const std::size_t m = count;
  assert(m == subject.n);
  std::array<double, Polygon::kMaxVertices + 1> side;
  unsigned kept = 0;  // bit i: vertex i on the kept side (side ≥ 0)
  for (std::size_t i = 0; i < m; ++i) {
    side[i] = cross(edge, subject.v[i] - p);
    kept |= static_cast<unsigned>(side[i] >= 0) << i;
  }
  if (kept == (1u << m) - 1) return Clip::kInside;
  if (kept == 0) return Clip::kOutside;
  side[m] = side[0];
  // Bit i: vertex i and the next one lie on different sides.
  const unsigned crossing = kept ^ ((kept >> 1) | ((kept & 1u) << (m - 1)));
  std::size_t n = 0;
  for (std::size_t i = 0; i < m; ++i) {
    const Vec2& cur = subject.v[i];
    if ((kept >> i & 1u) && n < Polygon::kMaxVertices) out.v[n++] = cur;
    if ((crossing >> i & 1u) && n < Polygon::kMaxVertices) {
      out.v[n++] = cur + (side[i] / (side[i] - side[i + 1])) * (subject.v[i + 1] - cur);
    }
  }
  out.n = n;
  out.close();
  return Clip::kClipped;
}

// The intersection of a and b, clipped back and forth between the two polygons of
// `buffers`: the one that holds it (no vertices when the boxes are apart).
const Polygon& intersection_polygon(const FramedBox& a, const FramedBox& b,
                                    std::array<Polygon, 2>& buffers) {
  std::size_t now = 0;
  buffers[0].n = 0;
  for (const Vec2& c : corners(a)) buffers[0].v[buffers[0].n++] = c;
  buffers[0].close();
  const std::array<Vec2, 4> cb = corners(b);
  for (std::size_t i = 0; i < cb.size(); ++i) {
    const Polygon& subject = buffers[now];
    const Vec2& p = cb[i];
    const Vec2& q = cb[i + 1 == cb.size() ? 0 : i + 1];
    Polygon& out = buffers[1 - now];
    // The common counts (a's four corners until a clip cuts, then a corner or two cut off)
    // as constants, whose loops the compiler unrolls.
    using std::integral_constant;
    const Clip clip =
        subject.n == 4   ? clip_left_of(subject, p, q, out, integral_constant<std::size_t, 4>{})
        : subject.n == 5 ? clip_left_of(subject, p, q, out, integral_constant<std::size_t, 5>{})
        : subject.n == 6 ? clip_left_of(subject, p, q, out, integral_constant<std::size_t, 6>{})
                         : clip_left_of(subject, p, q, out, subject.n);
    switch (clip) {
      case Clip::kOutside:
        buffers[now].n = 0;
        return buffers[now];
      case Clip::kClipped:
        now = 1 - now;
        break;
      case Clip::kInside:
        break;
    }
  }
  return buffers[now];
}

// Area and area centroid of a simple closed polygon (shoelace); the vertex mean and area 0 when the
// area vanishes.
Overlap area_centroid(const Polygon& poly) {
  const Vec2 origin = poly.v[0];  // shifting to a vertex keeps the sums well conditioned
  double twice_area = 0;
  Vec2 weighted = Vec2::Zero();
  // The first term, from the origin itself, is an exact zero: the sums start at the second.
  for (std::size_t i = 1; i < poly.n; ++i) {
    const Vec2 p = poly.v[i] - origin;
    const Vec2 q = poly.v[i + 1] - origin;
    const double w = cross(p, q);
    twice_area += w;
    weighted += w * (p + q);
  }
  if (std::abs(twice_area) > 1e-18) {
    return {0.5 * std::abs(twice_area), origin + weighted / (3.0 * twice_area)};
  }
  Vec2 mean = Vec2::Zero();
  for (std::size_t i = 0; i < poly.n; ++i) mean += poly.v[i];
  return {0, mean / static_cast<double>(poly.n)};
}

}  // namespace

double detail::wrap_angle_outside(double angle) {
  constexpr double kPi = std::numbers::pi;
  // Angles in the hot paths are at most one turn off; remainder() handles the rest (pi
  // itself too: remainder(pi, 2 pi) = pi exactly).
  if (angle > kPi && angle <= 3 * kPi) return angle - 2 * kPi;
  if (angle <= -kPi && angle > -3 * kPi) return angle + 2 * kPi;
  const double wrapped = std::remainder(angle, 2 * kPi);
  return wrapped <= -kPi ? wrapped + 2 * kPi : wrapped;
}

Vec2 direction(double heading) { return {std::cos(heading), std::sin(heading)}; }

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

std::array<Vec2, 4> OrientedBox::corners() const { return risk::corners(framed(*this)); }

FramedBox framed(const OrientedBox& box) { return {box, direction(box.heading)}; }

std::array<Vec2, 4> corners(const FramedBox& b) {
  const Vec2& u = b.u;
  const Vec2 half_u = 0.5 * b.box.length * u;
  const Vec2 half_v = 0.5 * b.box.width * Vec2(-u.y(), u.x());
  const Vec2& center = b.box.center;
  return {center + half_u + half_v, center - half_u + half_v, center - half_u - half_v,
          center + half_u - half_v};
}

bool boxes_overlap(const OrientedBox& a, const OrientedBox& b) {
  return boxes_overlap(framed(a), framed(b));
}

double box_separation(const OrientedBox& a, const OrientedBox& b) {
  return box_separation(framed(a), framed(b));
}

std::optional<Contact> box_contact(const OrientedBox& a, const OrientedBox& b) {
  return box_contact(framed(a), framed(b));
}

// Every depth above the tolerance is the least one above it.
bool boxes_overlap(const FramedBox& a, const FramedBox& b) {
  return least_penetration_depth(axes_of(a.box, a.u, b.box, b.u), a.box.center, b.box.center) >
         kTouchTolerance;
}

double box_separation(const FramedBox& a, const FramedBox& b) {
  return -least_penetration_depth(axes_of(a.box, a.u, b.box, b.u), a.box.center, b.box.center);
}

FaceAxes face_axes(const FramedBox& a, const FramedBox& b) { return axes_of(a.box, a.u, b.box, b.u); }

double box_separation(const FaceAxes& axes, const Vec2& ca, const Vec2& cb) {
  return -least_penetration_depth(axes, ca, cb);
}

std::optional<Contact> box_contact(const FramedBox& a, const FramedBox& b) {
  const std::array<AxisPenetration, 4> pens = penetrations(a, b);
  if (!all_overlap(pens)) return std::nullopt;
  const AxisPenetration& least = least_penetration(pens);
  std::array<Polygon, 2> buffers;
  const Polygon& poly = intersection_polygon(a, b, buffers);
  const Vec2 point =
      poly.n == 0 ? Vec2(0.5 * (a.box.center + b.box.center)) : area_centroid(poly).centroid;
  return Contact{point, least.normal, least.depth};
}

Overlap box_overlap(const FramedBox& a, const FramedBox& b) {
  // Clipping boxes that do not overlap leaves nothing or a degenerate polygon of area 0.
  std::array<Polygon, 2> buffers;
  const Polygon& poly = intersection_polygon(a, b, buffers);
  return poly.n < 3 ? Overlap{} : area_centroid(poly);
}

// The axes as they are: reversing an axis exactly swaps its two pushes, and where the smaller
// is negative the other is positive (b's projection lies wholly beyond a's on one side), so
// both orientations pick the same normal and depth; only a tie, which needs a depth ≥ 0, could
// pick the opposite normal.
std::array<FacePenetration, 4> face_separations(const FramedBox& a, const FramedBox& b) {
  const FaceAxes f = axes_of(a.box, a.u, b.box, b.u);
  std::array<FacePenetration, 4> out;
  for (std::size_t i = 0; i < 4; ++i) {
    const Push p = push(f.axis[i], a.box.center, f.half_a[i], b.box.center, f.half_b[i]);
    out[i] = p.forward <= p.backward ? FacePenetration{f.axis[i], p.forward}
                                     : FacePenetration{-f.axis[i], p.backward};
  }
  return out;
}

std::array<FacePenetration, 4> face_penetrations(const FramedBox& a, const FramedBox& b) {
  const std::array<AxisPenetration, 4> pens = penetrations(a, b);
  std::array<FacePenetration, 4> out;
  for (std::size_t i = 0; i < pens.size(); ++i) out[i] = {pens[i].normal, pens[i].depth};
  return out;
}

}  // namespace fraccol::risk
