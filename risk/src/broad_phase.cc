#include "fraccol/risk/broad_phase.h"

#include <algorithm>
#include <bit>
#include <cassert>
#include <cmath>

namespace fraccol::risk {
namespace {

// An agent whose box spans more cells than this is paired with every agent by its box instead
// of being listed (keeps a runaway speed from flooding the grid).
constexpr std::int64_t kMaxCellsPerAgent = 64;
// The grid is cleared (and refilled as agents are listed) once it holds this many cells, or
// room for this many members, per listed entry: most of them cells agents have left, or room
// left behind by cells that outgrew it.
constexpr std::size_t kCellsPerEntry = 4;
constexpr std::size_t kMinCells = 1024;
constexpr std::uint32_t kFirstCapacity = 4;  // members a new cell has room for

std::uint32_t cell_hash(std::int32_t ix, std::int32_t iy) {
  std::uint64_t h = (static_cast<std::uint64_t>(static_cast<std::uint32_t>(ix)) << 32) |
                    static_cast<std::uint32_t>(iy);
  h *= 0x9E3779B97F4A7C15ull;  // Fibonacci hashing: the high bits mix both coordinates
  return static_cast<std::uint32_t>(h >> 32);
}

// The mean larger side of the boxes (those of finite size): most boxes then touch a handful of
// cells, and a cell holds few boxes that do not reach each other. 0 when there is none.
double mean_extent(std::span<const Aabb> boxes) {
  double sum = 0;
  std::size_t n = 0;
  for (const Aabb& b : boxes) {
    const double extent = std::max(b.x1 - b.x0, b.y1 - b.y0);
    if (!std::isfinite(extent)) continue;
    sum += extent;
    ++n;
  }
  return n == 0 ? 0 : std::max(sum / static_cast<double>(n), 1e-3);
}

}  // namespace

// Inlined: called once per agent and step, its call cost as much as its four floors.
[[gnu::always_inline]] inline BroadPhase::Range BroadPhase::range_of(const Aabb& b) const {
  return {floor_to_int(b.x0 * inv_cell_), floor_to_int(b.y0 * inv_cell_),
          floor_to_int(b.x1 * inv_cell_), floor_to_int(b.y1 * inv_cell_)};
}

std::uint32_t BroadPhase::cell_index(std::int32_t ix, std::int32_t iy) {
  if (2 * (cells_.size() + 1) > table_.size()) {  // grow: at most half full
    table_.assign(std::max<std::size_t>(64, 2 * table_.size()), 0);
    const auto mask = static_cast<std::uint32_t>(table_.size() - 1);
    for (std::uint32_t c = 0; c < cells_.size(); ++c) {
      std::uint32_t slot = cell_hash(cells_[c].ix, cells_[c].iy) & mask;
      while (table_[slot] != 0) slot = (slot + 1) & mask;
      table_[slot] = c + 1;
    }
  }
  const auto mask = static_cast<std::uint32_t>(table_.size() - 1);
  std::uint32_t slot = cell_hash(ix, iy) & mask;
  for (; table_[slot] != 0; slot = (slot + 1) & mask) {
    const Cell& c = cells_[table_[slot] - 1];
    if (c.ix == ix && c.iy == iy) return table_[slot] - 1;
  }
  table_[slot] = static_cast<std::uint32_t>(cells_.size()) + 1;
  cells_.push_back({ix, iy, static_cast<std::uint32_t>(members_.size()), 0, kFirstCapacity});
  members_.resize(members_.size() + kFirstCapacity);
  return table_[slot] - 1;
}

void BroadPhase::list(std::uint32_t key, const Range& r) {
  assert(key < (std::uint32_t{1} << 30) && "a key fits beside its two bits");
  for (std::int32_t ix = r.ix0; ix <= r.ix1; ++ix) {
    for (std::int32_t iy = r.iy0; iy <= r.iy1; ++iy) {
      Cell& c = cells_[cell_index(ix, iy)];
      if (c.count == c.capacity) {  // moves to twice the room at the end
        const auto first = static_cast<std::uint32_t>(members_.size());
        members_.resize(members_.size() + 2 * c.capacity);
        std::copy_n(members_.begin() + c.first, c.count, members_.begin() + first);
        c.first = first;
        c.capacity *= 2;
      }
      members_[c.first + c.count++] =
          key << 2 | (ix == r.ix0 ? 1u : 0u) | (iy == r.iy0 ? 2u : 0u);
    }
  }
  Agent& a = agents_[key];
  a.listed = true;
  a.range = r;
  listed_entries_ += static_cast<std::size_t>(r.ix1 - r.ix0 + 1) * (r.iy1 - r.iy0 + 1);
}

void BroadPhase::unlist(std::uint32_t key) {
  Agent& a = agents_[key];
  const Range& r = a.range;
  for (std::int32_t ix = r.ix0; ix <= r.ix1; ++ix) {
    for (std::int32_t iy = r.iy0; iy <= r.iy1; ++iy) {
      Cell& c = cells_[cell_index(ix, iy)];
      std::uint32_t* m = members_.data() + c.first;
      std::uint32_t* it = std::find_if(m, m + c.count,
                                       [key](std::uint32_t e) { return e >> 2 == key; });
      assert(it != m + c.count && "a listed agent is in every cell of its range");
      *it = m[--c.count];
    }
  }
  a.listed = false;
  listed_entries_ -= static_cast<std::size_t>(r.ix1 - r.ix0 + 1) * (r.iy1 - r.iy0 + 1);
}

void BroadPhase::clear_grid() {
  cells_.clear();
  members_.clear();
  table_.clear();
  for (Agent& a : agents_) a.listed = false;
  listed_entries_ = 0;
}

void BroadPhase::find(std::span<const int> keys, std::span<const Aabb> boxes,
                      std::vector<std::pair<std::uint32_t, std::uint32_t>>& pairs) {
  assert(keys.size() == boxes.size());
  ++call_;
  pairs.clear();
  unhashed_.clear();
  // The cell size, and a clean grid when it changes or the grid is mostly cells left empty.
  const double mean = fixed_cell_ > 0 ? fixed_cell_ : mean_extent(boxes);
  if (mean > 0 && (cell_ == 0 || (fixed_cell_ == 0 && (mean > 2 * cell_ || 2 * mean < cell_)))) {
    cell_ = mean;
    inv_cell_ = 1 / cell_;
    clear_grid();
  } else if (cells_.size() > kCellsPerEntry * listed_entries_ + kMinCells ||
             members_.size() > kCellsPerEntry * kFirstCapacity * listed_entries_ + kMinCells) {
    clear_grid();
  }

  // Each agent present moves in the grid only if its range of cells changed. Its record is
  // read in key order, not memory order, and SUMO's step has evicted it: ask for the record a
  // few agents ahead.
  constexpr std::size_t kAhead = 8;
  for (std::uint32_t i = 0; i < keys.size(); ++i) {
    assert(keys[i] >= 0 && "keys are non-negative");
    if (i + kAhead < keys.size() && static_cast<std::size_t>(keys[i + kAhead]) < agents_.size()) {
      __builtin_prefetch(&agents_[static_cast<std::size_t>(keys[i + kAhead])]);
    }
    const auto key = static_cast<std::uint32_t>(keys[i]);
    if (key >= agents_.size()) {
      agents_.resize(key + 1);
      index_.resize(key + 1);
    }
    Agent& a = agents_[key];
    assert(a.call != call_ && "a key appears twice in one call");
    a.call = call_;
    index_[key] = i;
    const Range r = range_of(boxes[i]);
    const bool fits = (std::int64_t{r.ix1} - r.ix0 + 1) * (std::int64_t{r.iy1} - r.iy0 + 1) <=
                      kMaxCellsPerAgent;
    if (a.listed && (!fits || !(r == a.range))) unlist(key);
    if (!fits) {
      unhashed_.push_back(i);
    } else if (!a.listed) {
      list(key, r);
    }
  }
  // Agents of the last call absent now have left.
  for (const int k : previous_keys_) {
    const auto key = static_cast<std::uint32_t>(k);
    if (agents_[key].call != call_ && agents_[key].listed) unlist(key);
  }
  previous_keys_.assign(keys.begin(), keys.end());

  // Every pair in a cell is written and kept only if reported: the outcomes are
  // unpredictable, a branch per pair would cost more than the tests (hence also & for &&).
  const std::uint32_t* index = index_.data();
  std::size_t n = 0;
  for (const Cell& c : cells_) {
    const std::size_t m = c.count;
    if (m < 2) continue;
    if (n + m * (m - 1) / 2 > pairs.size()) pairs.resize(2 * (n + m * (m - 1) / 2));
    std::pair<std::uint32_t, std::uint32_t>* out = pairs.data();
    const std::uint32_t* member = members_.data() + c.first;
    for (std::size_t p = 0; p + 1 < m; ++p) {
      const std::uint32_t e = member[p];
      const std::uint32_t i = index[e >> 2];
      const Aabb& box = boxes[i];
      for (std::size_t q = p + 1; q < m; ++q) {
        const std::uint32_t f = member[q];
        const std::uint32_t j = index[f >> 2];
        // The cell of the intersection's lower-left corner is the larger of the two
        // lower-left cells, the floor being monotonic: the lowest column of one box and the
        // lowest row of one.
        const bool report = (((e | f) & 3) == 3) & overlap(box, boxes[j]);
        out[n] = {i, j};
        n += report;
      }
    }
  }
  pairs.resize(n);

  // Unhashed agents against all others; a pair of two unhashed agents once.
  for (const std::uint32_t i : unhashed_) {
    for (std::uint32_t j = 0; j < boxes.size(); ++j) {
      const bool j_unhashed = std::binary_search(unhashed_.begin(), unhashed_.end(), j);
      if (j == i || (j_unhashed && j < i) || !overlap(boxes[i], boxes[j])) continue;
      pairs.emplace_back(i, j);
    }
  }
}

}  // namespace fraccol::risk
