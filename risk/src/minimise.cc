#include "fraccol/risk/minimise.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numeric>

namespace fraccol::risk {

Minimum nelder_mead(const std::function<double(const std::vector<double>&)>& f,
                    std::vector<double> start, const std::vector<double>& step, double tolerance,
                    int max_evaluations) {
  const std::size_t n = start.size();
  std::vector<std::vector<double>> x(n + 1, start);
  for (std::size_t i = 0; i < n; ++i) x[i + 1][i] += step[i];
  std::vector<double> fx(n + 1);
  int evaluations = 0;
  const auto eval = [&](const std::vector<double>& p) {
    ++evaluations;
    const double v = f(p);
    return std::isnan(v) ? std::numeric_limits<double>::infinity() : v;
  };
  for (std::size_t i = 0; i <= n; ++i) fx[i] = eval(x[i]);
  std::vector<std::size_t> order(n + 1);
  const auto along = [&](const std::vector<double>& c, const std::vector<double>& w, double t) {
    std::vector<double> p(n);
    for (std::size_t i = 0; i < n; ++i) p[i] = c[i] + t * (w[i] - c[i]);
    return p;
  };
  while (evaluations < max_evaluations) {
    std::iota(order.begin(), order.end(), 0);
    // Stable on ties, so the result never depends on anything but the values.
    std::stable_sort(order.begin(), order.end(), [&](auto a, auto b) { return fx[a] < fx[b]; });
    const std::size_t best = order.front(), worst = order.back(), second = order[n - 1];
    double spread = 0;
    for (std::size_t v = 0; v <= n; ++v) {
      for (std::size_t i = 0; i < n; ++i) spread = std::max(spread, std::abs(x[v][i] - x[best][i]));
    }
    if (std::abs(fx[worst] - fx[best]) < tolerance && spread < tolerance) break;
    std::vector<double> centroid(n, 0.0);
    for (std::size_t v = 0; v <= n; ++v) {
      if (v == worst) continue;
      for (std::size_t i = 0; i < n; ++i) centroid[i] += x[v][i] / static_cast<double>(n);
    }
    const std::vector<double> reflected = along(centroid, x[worst], -1.0);
    const double fr = eval(reflected);
    if (fr < fx[best]) {
      const std::vector<double> expanded = along(centroid, x[worst], -2.0);
      const double fe = eval(expanded);
      if (fe < fr) {
        x[worst] = expanded, fx[worst] = fe;
      } else {
        x[worst] = reflected, fx[worst] = fr;
      }
      continue;
    }
    if (fr < fx[second]) {
      x[worst] = reflected, fx[worst] = fr;
      continue;
    }
    const bool outside = fr < fx[worst];
    const std::vector<double> contracted = along(centroid, outside ? reflected : x[worst], 0.5);
    const double fc = eval(contracted);
    if (fc < (outside ? fr : fx[worst])) {
      x[worst] = contracted, fx[worst] = fc;
      continue;
    }
    for (std::size_t v = 0; v <= n; ++v) {
      if (v == best) continue;
      x[v] = along(x[best], x[v], 0.5);
      fx[v] = eval(x[v]);
    }
  }
  const std::size_t best =
      static_cast<std::size_t>(std::min_element(fx.begin(), fx.end()) - fx.begin());
  return {x[best], fx[best]};
}

}  // namespace fraccol::risk
