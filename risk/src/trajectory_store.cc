#include "fraccol/risk/trajectory_store.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <queue>
#include <sstream>
#include <stdexcept>
#include <unordered_map>
#include <vector>

#include "fraccol/risk/geometry.h"

namespace fraccol::risk {
namespace {

// Step times are sums of floating steps: compare them with this slack. [s]
constexpr double kTimeSlack = 1e-9;

// All agents present at one step, in observation order, and where each handle is among them.
struct Frame {
  std::uint64_t step = 0;
  double t = 0;
  std::vector<AgentState> samples;
  std::vector<int> handles;
  std::vector<std::int32_t> slot_of;  // by handle: index into samples, −1 when absent
};

struct History {
  std::string id;
  AgentType type = AgentType::kPassenger;
  double length = 0;
  double width = 0;
  double last_t = 0;            // time and heading of its latest sample, for the yaw rate
  double last_heading = 0;
  std::uint64_t first_step = 0;  // the first step at which the agent was present
  std::uint64_t last_step = 0;   // the last step at which the agent was present
  std::size_t slot = 0;          // its index among the agents present at that step
  bool in_use = false;
};

struct IdHash {
  using is_transparent = void;
  std::size_t operator()(std::string_view s) const { return std::hash<std::string_view>{}(s); }
};

}  // namespace

// The samples are kept frame by frame, one frame per step, in a ring of frames: a step
// writes one contiguous block, retention drops whole frames, and nothing per agent is
// touched but its small History record. A window reads the agent's slot in each frame.
struct TrajectoryStore::Impl {
  double retention = 0;
  std::uint64_t step = 0;
  double last_t = -std::numeric_limits<double>::infinity();
  std::vector<History> agents;  // by handle
  std::priority_queue<int, std::vector<int>, std::greater<>> free_handles;
  std::unordered_map<std::string, int, IdHash, std::equal_to<>> present_by_id;
  std::vector<Frame> frames;  // ring: frames[(head + i) % size], i < count, oldest first
  std::size_t head = 0;
  std::size_t count = 0;
  std::vector<AgentSnapshot> snapshot;
  std::size_t stored = 0;
  std::size_t in_use = 0;

  const Frame& frame(std::size_t i) const { return frames[(head + i) % frames.size()]; }
  Frame& push_frame();
  const History& known_or_throw(int handle) const;
  double oldest_t(const History& a) const;
  int handle_of(const AgentObservation& o, const Frame* previous, std::size_t& hint);
  int start_agent(const AgentObservation& o);
  void drop_expired(double t);
};

Frame& TrajectoryStore::Impl::push_frame() {
  if (count == frames.size()) {  // full: unroll the ring and add a frame at its end
    std::rotate(frames.begin(), frames.begin() + static_cast<std::ptrdiff_t>(head), frames.end());
    head = 0;
    frames.emplace_back();
  }
  ++count;
  return frames[(head + count - 1) % frames.size()];
}

// The agent present at the previous step under this id, or a new one. Simulators list agents
// in a stable order, so the agent after the previous observation's is tried before hashing.
int TrajectoryStore::Impl::handle_of(const AgentObservation& o, const Frame* previous,
                                     std::size_t& hint) {
  int h = -1;
  if (previous != nullptr && hint < previous->handles.size() &&
      agents[static_cast<std::size_t>(previous->handles[hint])].id == o.id) {
    h = previous->handles[hint];
  } else if (const auto it = present_by_id.find(o.id); it != present_by_id.end()) {
    h = it->second;
  }
  if (h < 0) return start_agent(o);
  hint = agents[static_cast<std::size_t>(h)].slot + 1;
  return h;
}

int TrajectoryStore::Impl::start_agent(const AgentObservation& o) {
  int h = static_cast<int>(agents.size());
  if (!free_handles.empty()) {
    h = free_handles.top();
    free_handles.pop();
  } else {
    agents.emplace_back();
  }
  History& a = agents[static_cast<std::size_t>(h)];
  a.id = o.id;
  a.type = o.type;
  a.length = o.length;
  a.width = o.width;
  a.first_step = step;
  a.in_use = true;
  ++in_use;
  present_by_id.emplace(a.id, h);
  return h;
}

// Drops the frames older than the retention at time t; an agent whose last frame goes is
// forgotten and its handle freed (for the next step on).
void TrajectoryStore::Impl::drop_expired(double t) {
  while (count > 1 && frames[head].t < t - retention - kTimeSlack) {
    Frame& f = frames[head];
    for (const int h : f.handles) {
      History& a = agents[static_cast<std::size_t>(h)];
      if (a.last_step != f.step) continue;
      a.in_use = false;
      a.id.clear();
      --in_use;
      free_handles.push(h);
    }
    stored -= f.samples.size();
    head = (head + 1) % frames.size();
    --count;
  }
}

// Time of the agent's oldest stored sample: one frame per step, and it is in every frame from
// its first step to its last.
double TrajectoryStore::Impl::oldest_t(const History& a) const {
  const std::uint64_t first = std::max(a.first_step, frame(0).step);
  return frame(static_cast<std::size_t>(first - frame(0).step)).t;
}

const History& TrajectoryStore::Impl::known_or_throw(int handle) const {
  if (handle < 0 || static_cast<std::size_t>(handle) >= agents.size() ||
      !agents[static_cast<std::size_t>(handle)].in_use) {
    throw std::out_of_range("TrajectoryStore: no agent has handle " + std::to_string(handle));
  }
  return agents[static_cast<std::size_t>(handle)];
}

TrajectoryStore::TrajectoryStore(double retention) : impl_(std::make_unique<Impl>()) {
  if (!(retention > 0) || !std::isfinite(retention)) {
    std::ostringstream text;
    text << "TrajectoryStore retention must be > 0 s, got " << retention;
    throw std::invalid_argument(text.str());
  }
  impl_->retention = retention;
}
TrajectoryStore::~TrajectoryStore() = default;
TrajectoryStore::TrajectoryStore(TrajectoryStore&&) noexcept = default;
TrajectoryStore& TrajectoryStore::operator=(TrajectoryStore&&) noexcept = default;

std::span<const AgentSnapshot> TrajectoryStore::record(double t,
                                                       std::span<const AgentObservation> agents) {
  Impl& s = *impl_;
  assert(t > s.last_t && "step times increase");
  s.last_t = t;
  ++s.step;
  // The new frame is filled while the previous one still names who was present. Its tables
  // and the snapshot get a row per agent: sized once, not grown agent by agent.
  const std::uint64_t previous_step = s.step - 1;
  Frame& f = s.push_frame();
  f.step = s.step;
  f.t = t;
  f.samples.resize(agents.size());
  f.handles.resize(agents.size());
  s.snapshot.resize(agents.size());
  const Frame* previous = s.count > 1 ? &s.frame(s.count - 2) : nullptr;
  std::size_t hint = 0;
  // The first read of an agent's History is otherwise a cache miss (the simulator's step has
  // evicted it), most of the store's time: the agent a few observations ahead is most likely
  // the one as far ahead in the previous frame (a stable order), so its History is fetched
  // while this one is worked on.
  constexpr std::size_t kAhead = 8;
  for (std::size_t i = 0; i < agents.size(); ++i) {
    const AgentObservation& o = agents[i];
    if (previous != nullptr && hint + kAhead < previous->handles.size()) {
      const auto* ahead = reinterpret_cast<const char*>(
          &s.agents[static_cast<std::size_t>(previous->handles[hint + kAhead])]);
      __builtin_prefetch(ahead);
      __builtin_prefetch(ahead + sizeof(History) - 1);
    }
    const int h = s.handle_of(o, previous, hint);
    History& a = s.agents[static_cast<std::size_t>(h)];
    assert(a.last_step != s.step && "an id appears twice in one step");
    const bool continuing = a.first_step != s.step;
    const double yaw_rate =
        continuing ? wrap_angle(o.heading - a.last_heading) / (t - a.last_t) : 0.0;
    a.last_t = t;
    a.last_heading = o.heading;
    a.last_step = s.step;
    a.slot = i;
    f.samples[i] = {t, o.x, o.y, o.heading, o.speed};
    f.handles[i] = h;
    s.snapshot[i] = {h, a.type, OrientedBox{Vec2(o.x, o.y), o.heading, a.length, a.width},
                     o.speed, yaw_rate, o.u};
  }
  f.slot_of.assign(s.agents.size(), -1);
  for (std::size_t i = 0; i < f.handles.size(); ++i) {
    f.slot_of[static_cast<std::size_t>(f.handles[i])] = static_cast<std::int32_t>(i);
  }
  s.stored += f.samples.size();
  if (previous != nullptr) {  // agents of the previous frame absent now have left
    for (const int h : previous->handles) {
      const History& a = s.agents[static_cast<std::size_t>(h)];
      if (a.last_step == previous_step) s.present_by_id.erase(a.id);
    }
  }
  s.drop_expired(t);
  return s.snapshot;
}

Trajectory TrajectoryStore::window(int handle, double t0, double t1) const {
  const Impl& s = *impl_;
  const History& a = s.known_or_throw(handle);
  Trajectory out;
  out.id = a.id;
  out.type = a.type;
  out.length = a.length;
  out.width = a.width;
  // First frame at or after t0: the frames are sorted by time.
  std::size_t lo = 0;
  std::size_t hi = s.count;
  while (lo < hi) {
    const std::size_t mid = (lo + hi) / 2;
    if (s.frame(mid).t < t0 - kTimeSlack) {
      lo = mid + 1;
    } else {
      hi = mid;
    }
  }
  const auto h = static_cast<std::size_t>(handle);
  for (std::size_t i = lo; i < s.count && s.frame(i).t <= t1 + kTimeSlack; ++i) {
    const Frame& f = s.frame(i);
    if (f.step < a.first_step || f.step > a.last_step) continue;
    assert(h < f.slot_of.size() && f.slot_of[h] >= 0 && "present in every frame of its life");
    out.samples.push_back(f.samples[static_cast<std::size_t>(f.slot_of[h])]);
  }
  if (out.samples.empty()) {
    std::ostringstream text;
    text << "TrajectoryStore: agent '" << a.id << "' (handle " << handle
         << ") has no sample in [" << t0 << ", " << t1 << "] s; it holds [" << s.oldest_t(a)
         << ", " << a.last_t << "] s";
    throw std::out_of_range(text.str());
  }
  return out;
}

bool TrajectoryStore::known(int handle) const {
  return handle >= 0 && static_cast<std::size_t>(handle) < impl_->agents.size() &&
         impl_->agents[static_cast<std::size_t>(handle)].in_use;
}

bool TrajectoryStore::present(int handle) const {
  return known(handle) && impl_->agents[static_cast<std::size_t>(handle)].last_step == impl_->step;
}

const std::string& TrajectoryStore::id(int handle) const {
  return impl_->known_or_throw(handle).id;
}

std::size_t TrajectoryStore::stored_samples() const { return impl_->stored; }
std::size_t TrajectoryStore::handles_in_use() const { return impl_->in_use; }

}  // namespace fraccol::risk
