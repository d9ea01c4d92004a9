#pragma once
// The conflict detector's broad phase: which of a step's axis-aligned boxes overlap. A uniform
// grid lists each agent in the cells its box touches, and a pair is reported in the one cell
// holding the lower-left corner of the intersection of its boxes, so that none is reported
// twice. Agents barely move from one step to the next, so the grid is kept across steps: only
// an agent whose range of cells changed, or that came or went, is moved in it.
// World frame, metres.
#include <cstddef>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

namespace fraccol::risk {

/// The closed box [x0, x1] × [y0, y1] [m]. A box with a NaN coordinate overlaps nothing.
struct Aabb {
  double x0, y0, x1, y1;
};

/// ⌊x⌋ without a library call (std::floor is one unless SSE4.1 is enabled), saturated to
/// ±2³⁰ so that infinite, huge or NaN times and coordinates convert without undefined
/// behaviour (NaN gives −2³⁰). The grid's cells, and the detector's sample indices.
inline std::int32_t floor_to_int(double x) {
  constexpr double kLimit = 1 << 30;
  const double clamped = x > kLimit ? kLimit : (x > -kLimit ? x : -kLimit);
  const auto i = static_cast<std::int32_t>(clamped);
  return i - static_cast<std::int32_t>(clamped < i);
}

inline bool overlap(const Aabb& a, const Aabb& b) {
  return (a.x0 <= b.x1) & (b.x0 <= a.x1) & (a.y0 <= b.y1) & (b.y0 <= a.y1);
}

class BroadPhase {
 public:
  /// `cell`: the grid's cell size [m]; 0 picks the mean larger side of the boxes, and picks it
  /// again when that mean has drifted by more than a factor 2 (the pairs found do not depend
  /// on it, only the work does).
  explicit BroadPhase(double cell = 0) : fixed_cell_(cell) {}

  /// Sets `pairs` to the index pairs (i, j) of `boxes` that overlap, each unordered pair once,
  /// in no particular order. `keys[i]` names the agent of `boxes[i]`: distinct within a call,
  /// ≥ 0 and small (an index into per-agent tables). The grid remembers each key's cells, so
  /// the work is least when an agent keeps its key from call to call (the detector's handles);
  /// the pairs found do not depend on it.
  void find(std::span<const int> keys, std::span<const Aabb> boxes,
            std::vector<std::pair<std::uint32_t, std::uint32_t>>& pairs);

 private:
  struct Range {
    std::int32_t ix0, iy0, ix1, iy1;
    bool operator==(const Range&) const = default;
  };
  // A cell's agents are members_[first, first + count), room for `capacity`: one array for all
  // cells, so that the step's walk over them reads memory in order (a vector per cell would
  // scatter them over the heap, where SUMO's step has evicted them). Each member is
  // key << 2 | bit 0 "the cell is in the lowest column the agent's box touches" | bit 1 "in
  // its lowest row".
  struct Cell {
    std::int32_t ix, iy;
    std::uint32_t first, count, capacity;
  };
  struct alignas(32) Agent {  // in one cache line: its first read is a miss
    std::uint64_t call = 0;  // the last call it was present in
    bool listed = false;     // in the grid over `range`
    Range range{};
  };

  Range range_of(const Aabb& b) const;
  std::uint32_t cell_index(std::int32_t ix, std::int32_t iy);  // adds the cell if new
  void list(std::uint32_t key, const Range& r);
  void unlist(std::uint32_t key);
  void clear_grid();

  double fixed_cell_;
  double cell_ = 0;  // in use; 0 before the first pick
  double inv_cell_ = 0;
  std::uint64_t call_ = 0;
  std::size_t listed_entries_ = 0;
  std::vector<Agent> agents_;               // by key
  std::vector<std::uint32_t> index_;        // by key: its index in this call's boxes
  std::vector<int> previous_keys_;          // the last call's keys
  std::vector<Cell> cells_;                 // every cell in use since the grid was cleared
  std::vector<std::uint32_t> members_;      // the cells' members, cell after cell
  std::vector<std::uint32_t> table_;        // open addressing: cell index + 1, 0 empty
  std::vector<std::uint32_t> unhashed_;     // this call's agents too large for the grid
};

}  // namespace fraccol::risk
