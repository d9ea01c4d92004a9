#include "fraccol/sumo/road_context.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <libsumo/libsumo.h>

#include "fraccol/sumo/sumo_boundary.h"

namespace fraccol::sumo_bridge {
namespace {

// Beyond this distance from its lane's centre line a vehicle has changed lanes or left the
// lane: ask SUMO again (its lane's half width plus this) [m].
constexpr double kLateralSlack = 0.2;
// Prediction along the road needs the vehicle on its lane's line and heading along it;
// otherwise (mid lane change, pushed off the lane) it keeps its own yaw rate.
constexpr double kMaxOffset = 0.5;       // [m]
constexpr double kMaxHeadingSine = 0.15;  // ≈ 8.6°
// Segments whose directions differ by less than this (sine) count as one straight line.
constexpr double kStraightSine = 0.005;
// Margin added to the distance a vehicle covers within the horizon, and behind its rear [m].
constexpr double kReachMargin = 2.0;

risk::Vec2 front_of(const SumoAgent& a) { return sumo_front_from_state(a.state, a.u, a.length); }

// Projection of p on segment i of a lane: arclength and distance.
struct Projection {
  double s;
  double distance;
};

// On the segment from a (arclength s_a) to b (arclength s_b).
Projection project(const risk::Vec2& a, const risk::Vec2& b, double s_a, double s_b,
                   const risk::Vec2& p) {
  const risk::Vec2 d = b - a;
  const double l = s_b - s_a;
  const double f = std::clamp((p - a).dot(d) / (l * l), 0.0, 1.0);
  return {s_a + f * l, (a + f * d - p).norm()};
}

Projection project(const TopologyLane& lane, std::size_t i, const risk::Vec2& p) {
  return project(lane.shape[i], lane.shape[i + 1], lane.arclength[i], lane.arclength[i + 1], p);
}

}  // namespace

RoadContext::RoadContext(const LaneTopology& topology, double span)
    : topology_(topology), span_(span) {}

// Moves the front to the nearest point of its lane's centre line — over the whole line, or
// (tracking) over the segments around the one holding the estimated arclength — and keeps
// its distance from the line in offset_.
void RoadContext::locate(Track& k, const risk::Vec2& front, bool anywhere) {
  if (!anywhere && k.single) {  // the one segment, from the track
    const Projection p = project(k.from, k.to, k.from_s, k.to_s, front);
    k.s = p.s;
    offset_ = p.distance;
    return;
  }
  const TopologyLane& lane = topology_.lane(k.lane);
  const std::size_t segments = lane.shape.size() - 1;
  std::size_t lo = 0, hi = segments;
  if (!anywhere) {
    std::size_t i = std::min<std::size_t>(k.segment, segments - 1);
    while (i + 1 < segments && k.s > lane.arclength[i + 1]) ++i;
    while (i > 0 && k.s < lane.arclength[i]) --i;
    lo = i > 0 ? i - 1 : 0;
    hi = std::min(segments, i + 2);
  }
  Projection best{0, std::numeric_limits<double>::infinity()};
  for (std::size_t i = lo; i < hi; ++i) {
    const Projection p = project(lane, i, front);
    if (p.distance < best.distance) {
      best = p;
      k.segment = static_cast<std::uint32_t>(i);
    }
  }
  k.s = best.s;
  offset_ = best.distance;
  copy_segment(k, lane);
}

void RoadContext::copy_segment(Track& k, const TopologyLane& lane) const {
  const std::size_t i = k.segment;
  k.single = lane.shape.size() == 2;
  k.from = lane.shape[i];
  k.to = lane.shape[i + 1];
  k.from_s = lane.arclength[i];
  k.to_s = lane.arclength[i + 1];
  k.lane_length = lane.length();
  k.lane_width = lane.width;
}

void RoadContext::refresh(Track& k, const SumoAgent& a, const risk::Vec2& front) {
  ++lookups_;
  const int lane = topology_.lane_index(libsumo::Vehicle::getLaneID(a.id));
  if (lane != k.lane) {
    k.previous = k.lane;
    k.lane = lane;
  }
  if (lane < 0 || topology_.lane(lane).shape.size() < 2) {
    k.lane = -1;
    return;
  }
  locate(k, front, true);
  const int index = libsumo::Vehicle::getRouteIndex(a.id);
  const TopologyLane& l = topology_.lane(lane);
  const bool on_route = index >= 0 && static_cast<std::size_t>(index) < k.route.size() &&
                        (l.kind != LaneKind::kNormal ||
                         k.route[static_cast<std::size_t>(index)] == l.edge);
  if (!on_route) {
    k.route.clear();
    for (const std::string& e : libsumo::Vehicle::getRoute(a.id)) {
      k.route.push_back(topology_.edge_index(e));
    }
  }
  k.route_index = index;
}

// The lane after `lane` on the vehicle's way: an internal lane's successor, or from a normal
// lane the first link toward the route's next edge (`route_index` is that of `lane`'s
// edge). Other links toward that edge are added to the vehicle's reach. −1 at the route's end.
int RoadContext::next_lane(Track& k, int lane, int route_index) {
  const std::span<const LaneLink> links = topology_.links(lane);
  if (topology_.kind(lane) != LaneKind::kNormal) return links.empty() ? -1 : links.front().first;
  const std::size_t next = static_cast<std::size_t>(route_index) + 1;
  if (route_index < 0 || next >= k.route.size()) return -1;
  int chosen = -1;
  for (const LaneLink& link : links) {
    if (link.target_edge != k.route[next]) continue;
    if (chosen < 0) {
      chosen = link.first;
    } else if (k.reach_size < kMaxLanes) {
      k.reach[k.reach_size++] = link.first;
    }
  }
  return chosen;
}

// The vehicle's reach (its lanes within the horizon) and how to predict it.
void RoadContext::gather(Track& k, const SumoAgent& a) {
  k.reach_size = 0;
  k.kind = risk::PathKind::kYawRate;
  if (k.lane < 0) return;
  k.reach[k.reach_size++] = k.lane;
  if (k.previous >= 0 && k.s < a.length + kReachMargin) k.reach[k.reach_size++] = k.previous;

  const double speed = std::max(0.0, a.state.speed);
  const double ahead = speed * span_ + kReachMargin;
  std::array<int, kMaxWay> way{k.lane};
  std::size_t way_size = 1;
  double remaining = k.lane_length - k.s;
  int route_index = k.route_index;
  while (remaining < ahead && way_size < kMaxWay && k.reach_size < kMaxLanes) {
    const int cur = way[way_size - 1];
    const int next = next_lane(k, cur, route_index);
    if (next < 0 || k.reach_size >= kMaxLanes) break;
    if (topology_.kind(cur) == LaneKind::kNormal) ++route_index;
    k.reach[k.reach_size++] = next;
    way[way_size++] = next;
    remaining += topology_.length(next);
  }

  // Prediction: along the line of `way`, from the lane before (where the rear may still be)
  // to the reach of the horizon.
  if (speed <= 0) {
    k.kind = risk::PathKind::kStraight;
    return;
  }
  if (offset_ > kMaxOffset) return;  // beside its lane's line: its own yaw rate
  const double behind = a.length + kReachMargin;
  // Most vehicles are mid-way along one straight segment: no line to copy.
  if (way_size == 1 && k.s - behind >= k.from_s && k.s + ahead <= k.to_s) {
    k.kind = risk::PathKind::kStraight;
    return;
  }
  const TopologyLane& here = topology_.lane(k.lane);
  const TopologyLane* before = k.s < behind ? lane_before(k) : nullptr;
  const std::size_t path_begin = points_.size();
  bool straight = true;
  risk::Vec2 first_dir = risk::Vec2::Zero();
  auto add = [&](const risk::Vec2& q) {
    if (points_.size() > path_begin) {
      const risk::Vec2 d = q - points_.back();
      const double l = d.norm();
      if (l < 1e-6) return;
      if (points_.size() == path_begin + 1) first_dir = d / l;
      straight = straight && std::abs(risk::cross(first_dir, d / l)) < kStraightSine &&
                 first_dir.dot(d) > 0;
      arclength_.push_back(arclength_.back() + l);
    } else {
      arclength_.push_back(0);
    }
    points_.push_back(q);
  };
  // Adds the lane's line from arclength `from` on; false once the path reaches `until`.
  auto add_lane = [&](const TopologyLane& l, double from, double until) {
    std::size_t j = 0;
    while (j + 2 < l.shape.size() && l.arclength[j + 1] <= from) ++j;
    const double f = (from - l.arclength[j]) / (l.arclength[j + 1] - l.arclength[j]);
    add(l.shape[j] + f * (l.shape[j + 1] - l.shape[j]));
    for (std::size_t m = j + 1; m < l.shape.size(); ++m) {
      add(l.shape[m]);
      if (arclength_.back() >= until) return false;
    }
    return true;
  };
  const double inf = std::numeric_limits<double>::infinity();
  if (before != nullptr) add_lane(*before, std::max(0.0, before->length() - (behind - k.s)), inf);
  const double here_at = points_.size() > path_begin ? arclength_.back() : 0.0;
  const double here_from = before != nullptr ? 0.0 : std::max(0.0, k.s - behind);
  const double front = here_at + k.s - here_from;
  const double until = front + ahead;
  bool more = add_lane(here, here_from, until);
  for (std::size_t w = 1; w < way_size && more; ++w) {
    more = add_lane(topology_.lane(way[w]), 0.0, until);
  }
  const std::size_t n = points_.size() - path_begin;
  auto drop_path = [&] {
    points_.resize(path_begin);
    arclength_.resize(path_begin);
  };
  if (n < 2 || straight) {
    drop_path();
    k.kind = n < 2 ? risk::PathKind::kYawRate : risk::PathKind::kStraight;
    return;
  }
  // SUMO draws the vehicle along the chord from its rear point to its front point on the
  // line: a heading far from that one means it is not following the line (yet).
  const risk::RoadPath path{{points_.data() + path_begin, n},
                            {arclength_.data() + path_begin, n}, front};
  const risk::Vec2& u = a.u;
  const risk::RoadPose now = risk::pose_on_path(path, front, a.length);
  if (u.dot(now.u) <= 0 || std::abs(risk::cross(u, now.u)) > kMaxHeadingSine) {
    drop_path();
    return;
  }
  k.kind = risk::PathKind::kAlong;
  k.front = front;
  k.path_begin = static_cast<std::uint32_t>(path_begin);
  k.path_end = static_cast<std::uint32_t>(points_.size());
}

void RoadContext::update(double t, std::span<const SumoAgent> agents,
                         std::span<const risk::AgentSnapshot> snapshots) {
  ++step_;
  points_.clear();
  arclength_.clear();
  // Tracks are read in snapshot order, not memory order, and SUMO's step has evicted them and
  // the lane lines they point into: ask for a track a few agents ahead, and for the piece of
  // line it is on once the track has arrived.
  constexpr std::size_t kAhead = 8;
  constexpr std::size_t kLineAhead = 4;
  const std::size_t n = agents.size();
  for (std::size_t i = 0; i < std::min(kAhead, n); ++i) prefetch_track(snapshots[i].handle);
  for (std::size_t i = 0; i < std::min(kLineAhead, n); ++i) prefetch_line(snapshots[i].handle);
  for (std::size_t i = 0; i < n; ++i) {
    if (i + kAhead < n) prefetch_track(snapshots[i + kAhead].handle);
    if (i + kLineAhead < n) prefetch_line(snapshots[i + kLineAhead].handle);
    const SumoAgent& a = agents[i];
    const auto h = static_cast<std::size_t>(snapshots[i].handle);
    if (h >= tracks_.size()) tracks_.resize(h + 1);
    Track& k = tracks_[h];
    if (k.step + 1 != step_) {  // not present at the previous step: a new agent
      k = Track{};
      k.person = a.person;
    }
    if (k.person) {
      ++lookups_;
      k.lane = topology_.lane_index(libsumo::Person::getLaneID(a.id));
      k.reach_size = 0;
      k.kind = risk::PathKind::kYawRate;
      if (k.lane >= 0) {
        const std::vector<int>& reach = topology_.lane(k.lane).person_reach;
        if (reach.size() <= kMaxLanes) {
          std::copy(reach.begin(), reach.end(), k.reach.begin());
          k.reach_size = static_cast<std::uint32_t>(reach.size());
        }
      }
    } else {
      const risk::Vec2 front = front_of(a);
      bool fresh = k.lane < 0;
      if (!fresh) {
        k.s += a.state.speed * (t - last_t_);
        fresh = k.s > k.lane_length || k.s < 0;
        if (!fresh) {
          locate(k, front, false);
          fresh = offset_ > 0.5 * k.lane_width + kLateralSlack;
        }
      }
      if (fresh) refresh(k, a, front);
      gather(k, a);
    }
    k.step = step_;
  }
  last_t_ = t;
}

void RoadContext::prefetch_track(int handle) const {
  const auto h = static_cast<std::size_t>(handle);
  if (h >= tracks_.size()) return;
  const char* p = reinterpret_cast<const char*>(&tracks_[h]);
  for (std::size_t line = 0; line < sizeof(Track); line += 64) __builtin_prefetch(p + line);
}

void RoadContext::prefetch_line(int handle) const {
  const auto h = static_cast<std::size_t>(handle);
  if (h >= tracks_.size() || tracks_[h].lane < 0 || tracks_[h].single) return;
  const TopologyLane& lane = topology_.lane(tracks_[h].lane);
  if (lane.shape.size() < 2) return;
  // locate() reads the points around its segment: from the one before to two after.
  const std::size_t i = std::min<std::size_t>(tracks_[h].segment, lane.shape.size() - 2);
  const std::size_t first = i > 0 ? i - 1 : 0;
  const std::size_t last = std::min(i + 2, lane.shape.size() - 1);
  for (const std::size_t j : {first, last}) {
    __builtin_prefetch(lane.shape.data() + j);
    __builtin_prefetch(lane.arclength.data() + j);
  }
}

bool RoadContext::may_meet(int a, int b) const {
  const Track& x = tracks_[static_cast<std::size_t>(a)];
  const Track& y = tracks_[static_cast<std::size_t>(b)];
  if (x.reach_size == 0 || y.reach_size == 0) return true;
  return topology_.any_related({x.reach.data(), x.reach_size}, {y.reach.data(), y.reach_size});
}

risk::PathPrediction RoadContext::prediction(int handle) const {
  const Track& k = tracks_[static_cast<std::size_t>(handle)];
  risk::PathPrediction p;
  p.kind = k.kind;
  if (k.kind == risk::PathKind::kAlong) {
    const std::size_t n = k.path_end - k.path_begin;
    p.path = {{points_.data() + k.path_begin, n}, {arclength_.data() + k.path_begin, n}, k.front};
  }
  return p;
}

namespace {

// The point at arclength s of a lane's centre line.
risk::Vec2 point_on_lane(const TopologyLane& lane, double s) {
  std::size_t j = 0;
  while (j + 2 < lane.shape.size() && lane.arclength[j + 1] < s) ++j;
  const double l = lane.arclength[j + 1] - lane.arclength[j];
  const double f = std::clamp((s - lane.arclength[j]) / l, 0.0, 1.0);
  return lane.shape[j] + f * (lane.shape[j + 1] - lane.shape[j]);
}

}  // namespace

// The lane before the track's, when the vehicle came from it and it leads to the track's lane.
const TopologyLane* RoadContext::lane_before(const Track& k) const {
  if (k.previous < 0) return nullptr;
  const TopologyLane& p = topology_.lane(k.previous);
  const std::span<const LaneLink> links = topology_.links(k.previous);
  const bool leads_here = std::any_of(links.begin(), links.end(),
                                      [&](const LaneLink& l) { return l.first == k.lane; });
  return leads_here && p.shape.size() >= 2 ? &p : nullptr;
}

std::optional<risk::Vec2> RoadContext::back_position(int handle, double length) const {
  const Track& k = tracks_[static_cast<std::size_t>(handle)];
  if (k.person || k.lane < 0) return std::nullopt;
  const TopologyLane& here = topology_.lane(k.lane);
  if (k.s >= length) return point_on_lane(here, k.s - length);
  const TopologyLane* before = lane_before(k);
  if (before == nullptr || before->length() < length - k.s) return std::nullopt;
  return point_on_lane(*before, before->length() - (length - k.s));
}

bool RoadContext::on_junction_lane(int handle, double length) const {
  const Track& k = tracks_[static_cast<std::size_t>(handle)];
  if (k.person || k.lane < 0) return false;
  if (topology_.lane(k.lane).kind == LaneKind::kInternal) return true;
  const TopologyLane* before = k.s < length ? lane_before(k) : nullptr;
  return before != nullptr && before->kind == LaneKind::kInternal;
}

std::span<const int> RoadContext::lanes(int handle) const {
  const Track& k = tracks_[static_cast<std::size_t>(handle)];
  return {k.reach.data(), k.reach_size};
}

}  // namespace fraccol::sumo_bridge
