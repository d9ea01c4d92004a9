#pragma once
// The two collision kernels. Both return, for each motion, the index of the first sample at
// which the responder's box overlaps the initiator's (−1: none); they must agree exactly.
//
// reference: builds the responder's box at every sample and runs the separating-axis test.
// fast: the responder is a rigid translation along each path segment, so for each sample
//   the arclengths where it would overlap the initiator form intervals that follow exactly
//   from the same four separating axes (linear in s). They are computed once per conflict;
//   each rollout is then one closed-form arclength and a comparison per blocked sample,
//   evaluated across all rollouts at once.
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "fraccol/risk/rollout.h"

namespace fraccol::risk {

enum class Kernel { kFast, kReference };

std::vector<int> first_hits_reference(const RolloutSetup& setup,
                                      std::span<const ResponderMotion> motions);
std::vector<int> first_hits_fast(const RolloutSetup& setup,
                                 std::span<const ResponderMotion> motions);
std::vector<int> first_hits(Kernel kernel, const RolloutSetup& setup,
                            std::span<const ResponderMotion> motions);

/// The fast kernel of one conflict, for several calls: every sample's blocked intervals are
/// built once, for the reach of the motions it is made for (the arclengths they can attain),
/// and reused by every call whose motions reach no farther. Each rollout is then found
/// without visiting every sample: after its reaction its speed never grows, so the line
/// s + v·(t − t_ref) from its last evaluated sample bounds it, and samples whose lowest
/// blocked arclength that line cannot reach are skipped (min-tables over sample ranges and
/// over each sample's remaining samples).
class FastKernel {
 public:
  FastKernel(const RolloutSetup& setup, std::span<const ResponderMotion> reach_of);
  ~FastKernel();
  /// Same as first_hits_fast(setup, motions).
  std::vector<int> first_hits(std::span<const ResponderMotion> motions) const;

  struct Table;  ///< intervals and search tables, defined in fast_kernel.cc

 private:
  const RolloutSetup* setup_;  ///< not owned
  std::shared_ptr<const Table> table_;
};

/// Arclength intervals (lo, hi) at which the responder overlaps the initiator at sample k,
/// merged and sorted; exposed for tests.
struct Interval {
  double lo, hi;
};
std::vector<Interval> blocked_intervals(const RolloutSetup& setup, std::size_t k, double s_lo,
                                        double s_hi);
/// The open interval (lo, hi) of σ = s − s0 on path segment j, extended beyond the segment's
/// ends, at which the responder overlaps the initiator at sample k; none when empty. Exposed
/// for tests.
std::optional<Interval> segment_blocked(const RolloutSetup& setup, std::size_t k, std::size_t j);

}  // namespace fraccol::risk
