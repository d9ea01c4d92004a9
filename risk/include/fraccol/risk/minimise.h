#pragma once
// Derivative-free minimisation of a smooth function of a few variables: the Nelder–Mead
// simplex (Nelder & Mead 1965, Comput. J. 7:308–313) with the standard coefficients
// (reflection 1, expansion 2, contraction ½, shrink ½), used by the reaction measurement
// and the maximum-likelihood fits. Deterministic: same start, same result.
#include <functional>
#include <vector>

namespace fraccol::risk {

struct Minimum {
  std::vector<double> x;
  double value = 0;
};

/// Minimises `f` from `start`, the initial simplex spanned by `start` and `start + step_i·e_i`;
/// stops when the simplex's values differ by less than `tolerance` (absolute) and its
/// vertices by less than `tolerance` in every coordinate, or after `max_evaluations`.
/// `f` may return +∞ (a point outside the domain).
Minimum nelder_mead(const std::function<double(const std::vector<double>&)>& f,
                    std::vector<double> start, const std::vector<double>& step,
                    double tolerance = 1e-10, int max_evaluations = 4000);

}  // namespace fraccol::risk
