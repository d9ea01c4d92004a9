#pragma once
// Maximum-likelihood fits of the behaviour model's parameter distributions to measured
// reactions (`fraccol calibrate`; README "Calibrating the responder model").
//
//   normal / lognormal  truncated to a clip [lo, hi]: the joint maximum-likelihood clip of
//                       a truncated family is the range of the observed values, and (μ, σ)
//                       maximise the truncated likelihood given it (Nelder–Mead from the
//                       moments). Right-censored observations (a reaction not seen before
//                       the window ended: the value exceeds c) enter as log P(X > c) — the
//                       survival-analysis treatment of unobserved brake onsets; a censoring
//                       point at or above the clip's upper end says nothing inside the clip
//                       and is left out (counted). A clip open above ([lo, +∞)) keeps them. The search is bounded (σ and
//                       |μ − mean| up to three data ranges): data piled at the clip's edges
//                       drive a truncated family towards a uniform, and a fit that ends on
//                       the bound is no fit (nullopt). Without a clip the fit is the plain
//                       family (for uncensored normal data: the sample mean and the
//                       n-denominator standard deviation).
//   pmf                 an explicit PMF: N equal-width bins over the observed range, each
//                       value the mean of its observations, each probability its share
//                       (censored observations cannot enter and are counted).
//   inattentive share   the model's mixture (1 − w)·f(x) + w·f(x − δ) of every group's HRT
//                       with one share w ≤ 0.5 and one extra delay δ ≥ 0.5 s (a minority,
//                       delayed by more than attentive scatter), chosen when its BIC
//                       (Schwarz 1978) is below that of the single-component fits.
// Goodness of fit: log-likelihood, AIC = 2k − 2 ln L, BIC = k ln n − 2 ln L (k = 2 for the
// families, bins − 1 for a PMF) and the Kolmogorov–Smirnov distance of the uncensored
// observations from the fitted CDF.
#include <cstddef>
#include <optional>
#include <span>
#include <string_view>
#include <utility>
#include <vector>

#include "fraccol/risk/distribution.h"

namespace fraccol::risk {

struct Observation {
  double value = 0;
  bool censored = false;  ///< the true value exceeds `value`
};

enum class FitFamily { kNormal, kLognormal, kPmf };
std::string_view to_string(FitFamily family);

struct DistributionFit {
  FitFamily family = FitFamily::kNormal;
  double mu = 0, sigma = 0;  ///< kNormal / kLognormal (of ln x for the lognormal)
  std::optional<std::pair<double, double>> clip;
  Pmf pmf;                   ///< kPmf
  std::size_t n = 0;         ///< observations used (uncensored + censored)
  std::size_t censored = 0;  ///< censored observations used
  std::size_t left_out = 0;  ///< censored observations left out (see above)
  double loglik = 0, aic = 0, bic = 0;
  int parameters = 0;
  std::optional<double> ks;  ///< families only
  /// The fitted distribution as the model's parameter spec (families; `bins` bins).
  ParametricSpec spec(std::size_t bins) const;
};

/// The range of the uncensored values (nullopt without any).
std::optional<std::pair<double, double>> observed_range(std::span<const Observation> obs);

/// Fits a family by maximum likelihood (above), optionally as the attentive component of
/// the inattentive mixture with share `weight` and delay `delay` held fixed. nullopt when it
/// cannot be fitted: fewer than two distinct uncensored values, a lognormal with a value
/// ≤ 0, or a fit on the search bound.
std::optional<DistributionFit> fit_family(std::span<const Observation> obs, FitFamily family,
                                          std::optional<std::pair<double, double>> clip,
                                          double weight = 0, double delay = 0);
/// The explicit PMF over `bins` bins; nullopt without uncensored values.
std::optional<DistributionFit> fit_pmf(std::span<const Observation> obs, std::size_t bins);

/// Log-likelihood of `obs` under a fitted family (its clip), with the mixture share w of the
/// component delayed by δ; −∞ when an observation is impossible.
double family_loglik(std::span<const Observation> obs, const DistributionFit& fit,
                     double weight = 0, double delay = 0);

struct MixtureFit {
  double weight = 0, delay = 0;
  std::vector<DistributionFit> components;  ///< per group, refitted under the mixture
  double loglik = 0, bic = 0;
  double single_loglik = 0, single_bic = 0;
  std::size_t n = 0;
  bool chosen = false;  ///< bic < single_bic
};

/// The inattentive mixture over groups whose single fits are `singles` (families, with
/// their observations in `groups`, same order).
MixtureFit fit_inattentive_mixture(const std::vector<std::vector<Observation>>& groups,
                                   const std::vector<DistributionFit>& singles);

}  // namespace fraccol::risk
