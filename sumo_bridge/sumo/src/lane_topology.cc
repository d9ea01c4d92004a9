#include "fraccol/sumo/lane_topology.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <utility>

#include <libsumo/libsumo.h>

namespace fraccol::sumo_bridge {
namespace {

void relate(std::vector<std::vector<int>>& related, int a, int b) {
  related[static_cast<std::size_t>(a)].push_back(b);
  related[static_cast<std::size_t>(b)].push_back(a);
}

void sort_unique(std::vector<int>& v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
}

}  // namespace

LaneKind lane_kind_of_edge(std::string_view edge) {
  if (edge.empty() || edge[0] != ':') return LaneKind::kNormal;
  const std::size_t underscore = edge.rfind('_');
  if (underscore == std::string_view::npos || underscore + 2 > edge.size()) {
    return LaneKind::kInternal;
  }
  const char tag = edge[underscore + 1];
  const bool numbered = std::all_of(edge.begin() + static_cast<std::ptrdiff_t>(underscore) + 2,
                                    edge.end(), [](char c) { return std::isdigit(c) != 0; });
  if (numbered && underscore + 2 < edge.size() && tag == 'c') return LaneKind::kCrossing;
  if (numbered && underscore + 2 < edge.size() && tag == 'w') return LaneKind::kWalkingArea;
  return LaneKind::kInternal;
}

LaneTopology::LaneTopology(std::vector<LaneRecord> records) {
  lanes_.resize(records.size());
  for (std::size_t i = 0; i < records.size(); ++i) {
    LaneRecord& r = records[i];
    TopologyLane& l = lanes_[i];
    lane_ids_.emplace(r.id, static_cast<int>(i));
    const auto [edge, inserted] = edge_ids_.try_emplace(r.edge, static_cast<int>(edge_ids_.size()));
    l.id = std::move(r.id);
    l.edge = edge->second;
    l.kind = lane_kind_of_edge(r.edge);
    l.width = r.width;
    for (const risk::Vec2& p : r.shape) {
      if (!l.shape.empty() && (p - l.shape.back()).norm() < 1e-6) continue;
      l.arclength.push_back(l.shape.empty() ? 0.0
                                            : l.arclength.back() + (p - l.shape.back()).norm());
      l.shape.push_back(p);
    }
    l.total_length = l.arclength.empty() ? 0 : l.arclength.back();
  }
  std::vector<std::vector<LaneLink>> links(lanes_.size());  // by lane, in SUMO's order
  for (std::size_t i = 0; i < records.size(); ++i) {
    for (const LaneRecord::Link& link : records[i].links) {
      const int target = lane_index(link.lane);
      const int first = link.internal.empty() ? target : lane_index(link.internal);
      if (target < 0 || first < 0) continue;
      links[i].push_back({first, target, lanes_[static_cast<std::size_t>(target)].edge});
    }
  }

  std::vector<std::vector<int>> related(lanes_.size());
  std::vector<std::vector<int>> by_edge(edge_ids_.size());
  for (std::size_t i = 0; i < lanes_.size(); ++i) {
    by_edge[static_cast<std::size_t>(lanes_[i].edge)].push_back(static_cast<int>(i));
  }
  for (const std::vector<int>& lanes : by_edge) {
    for (const int a : lanes) {
      for (const int b : lanes) related[static_cast<std::size_t>(a)].push_back(b);
    }
  }
  // Consecutive: a lane, the internal lanes of a link and its target, pairwise.
  std::vector<int> chain;
  for (std::size_t i = 0; i < lanes_.size(); ++i) {
    for (const LaneLink& link : links[i]) {
      chain.assign({static_cast<int>(i)});
      int cur = link.first;
      while (cur >= 0 && cur != link.target && chain.size() < 8 &&
             lanes_[static_cast<std::size_t>(cur)].kind == LaneKind::kInternal) {
        chain.push_back(cur);
        const std::vector<LaneLink>& after = links[static_cast<std::size_t>(cur)];
        cur = after.empty() ? -1 : after.front().first;
      }
      chain.push_back(link.target);
      for (std::size_t a = 0; a < chain.size(); ++a) {
        for (std::size_t b = a + 1; b < chain.size(); ++b) relate(related, chain[a], chain[b]);
      }
    }
  }
  for (std::size_t i = 0; i < records.size(); ++i) {
    for (const std::string& foe : records[i].internal_foes) {
      const int f = lane_index(foe);
      if (f >= 0) relate(related, static_cast<int>(i), f);
    }
  }
  // A person moves on to the lanes linked to and from its own.
  std::vector<std::vector<int>> linked(lanes_.size());
  for (std::size_t i = 0; i < lanes_.size(); ++i) {
    linked[i].push_back(static_cast<int>(i));
    for (const LaneLink& link : links[i]) {
      for (const int other : {link.first, link.target}) {
        linked[i].push_back(other);
        linked[static_cast<std::size_t>(other)].push_back(static_cast<int>(i));
      }
    }
  }
  for (std::size_t i = 0; i < lanes_.size(); ++i) {
    related[i].push_back(static_cast<int>(i));
    sort_unique(related[i]);
    sort_unique(linked[i]);
    lanes_[i].person_reach = std::move(linked[i]);
    constexpr std::size_t kMax = std::numeric_limits<std::uint16_t>::max();
    if (links[i].size() > kMax || related[i].size() > kMax) {
      throw std::length_error("lane '" + lanes_[i].id +
                              "' has more than 65535 links or related lanes");
    }
    packed_.push_back({lanes_[i].total_length, static_cast<std::uint32_t>(links_.size()),
                       static_cast<std::uint32_t>(related_.size()),
                       static_cast<std::uint16_t>(links[i].size()),
                       static_cast<std::uint16_t>(related[i].size()), lanes_[i].kind});
    links_.insert(links_.end(), links[i].begin(), links[i].end());
    related_.insert(related_.end(), related[i].begin(), related[i].end());
  }
}

LaneTopology LaneTopology::from_simulation() {
  std::vector<LaneRecord> records;
  for (const std::string& id : libsumo::Lane::getIDList()) {
    LaneRecord& r = records.emplace_back();
    r.id = id;
    r.edge = libsumo::Lane::getEdgeID(id);
    r.width = libsumo::Lane::getWidth(id);
    for (const libsumo::TraCIPosition& p : libsumo::Lane::getShape(id).value) {
      r.shape.emplace_back(p.x, p.y);
    }
    for (const libsumo::TraCIConnection& c : libsumo::Lane::getLinks(id)) {
      r.links.push_back({c.approachedLane, c.approachedInternal});
    }
    if (!id.empty() && id[0] == ':') r.internal_foes = libsumo::Lane::getInternalFoes(id);
  }
  return LaneTopology(std::move(records));
}

int LaneTopology::lane_index(std::string_view id) const {
  const auto it = lane_ids_.find(id);
  return it == lane_ids_.end() ? -1 : it->second;
}

int LaneTopology::edge_index(std::string_view id) const {
  const auto it = edge_ids_.find(id);
  return it == edge_ids_.end() ? -1 : it->second;
}

bool LaneTopology::related(int a, int b) const {
  const std::span<const int> r = related_lanes(a);
  return std::binary_search(r.begin(), r.end(), b);
}

bool LaneTopology::any_related(std::span<const int> a, std::span<const int> b) const {
  for (const int x : a) {
    for (const int y : b) {
      if (related(x, y)) return true;
    }
  }
  return false;
}

}  // namespace fraccol::sumo_bridge
