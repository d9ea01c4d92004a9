#include "fraccol/risk/calibration.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "fraccol/risk/minimise.h"

namespace fraccol::risk {

std::string_view to_string(FitFamily family) {
  switch (family) {
    case FitFamily::kNormal: return "normal";
    case FitFamily::kLognormal: return "lognormal";
    case FitFamily::kPmf: return "pmf";
  }
  return "normal";
}

ParametricSpec DistributionFit::spec(std::size_t bins) const {
  ParametricSpec s;
  s.family = family == FitFamily::kLognormal ? Family::kLognormal : Family::kNormal;
  s.mu = mu;
  s.sigma = sigma;
  s.clip = clip;
  s.bins = bins;
  return s;
}

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kMaxSigmaSpans = 3.0;  // σ and |μ − mean| up to 3 data ranges (normal space)
// The inattentive share is a minority with a delay longer than attentive scatter.
constexpr double kMaxShare = 0.5, kMinDelay = 0.5;

double phi_cdf(double z) { return 0.5 * std::erfc(-z / std::numbers::sqrt2); }

// The family's variable in its normal space: x, or ln x (−∞ for x ≤ 0).
double to_normal_space(FitFamily family, double x) {
  if (family != FitFamily::kLognormal) return x;
  return x > 0 ? std::log(x) : -kInf;
}

// One family with its truncation: density, CDF, survival of x.
struct Truncated {
  FitFamily family;
  double mu, sigma;
  std::optional<std::pair<double, double>> clip;
  double lo_cdf = 0, mass = 1;

  Truncated(const DistributionFit& f) : family(f.family), mu(f.mu), sigma(f.sigma), clip(f.clip) {
    if (clip) {
      lo_cdf = raw_cdf(clip->first);
      mass = raw_cdf(clip->second) - lo_cdf;
    }
  }
  double raw_cdf(double x) const { return phi_cdf((to_normal_space(family, x) - mu) / sigma); }
  bool inside(double x) const { return !clip || (x >= clip->first && x <= clip->second); }
  double log_pdf(double x) const {
    if (!inside(x) || (family == FitFamily::kLognormal && x <= 0)) return -kInf;
    const double z = (to_normal_space(family, x) - mu) / sigma;
    double l = -0.5 * z * z - std::log(sigma) - 0.5 * std::log(2 * std::numbers::pi) - std::log(mass);
    if (family == FitFamily::kLognormal) l -= std::log(x);
    return l;
  }
  double cdf(double x) const {
    if (clip && x <= clip->first) return 0;
    if (clip && x >= clip->second) return 1;
    return (raw_cdf(x) - lo_cdf) / mass;
  }
};

double mixed_density(const Truncated& t, double x, double weight, double delay) {
  double p = (1 - weight) * std::exp(t.log_pdf(x));
  if (weight > 0) p += weight * std::exp(t.log_pdf(x - delay));
  return p;
}

double mixed_survival(const Truncated& t, double c, double weight, double delay) {
  double s = (1 - weight) * (1 - t.cdf(c));
  if (weight > 0) s += weight * (1 - t.cdf(c - delay));
  return s;
}

void set_criteria(DistributionFit& f) {
  const double n = static_cast<double>(f.n);
  f.aic = 2.0 * f.parameters - 2.0 * f.loglik;
  f.bic = f.parameters * std::log(n) - 2.0 * f.loglik;
}

double ks_distance(std::span<const Observation> obs, const Truncated& t) {
  std::vector<double> x;
  for (const Observation& o : obs) {
    if (!o.censored) x.push_back(o.value);
  }
  std::sort(x.begin(), x.end());
  double d = 0;
  const double n = static_cast<double>(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double f = t.cdf(x[i]);
    d = std::max({d, std::abs((i + 1) / n - f), std::abs(i / n - f)});
  }
  return d;
}

}  // namespace

double family_loglik(std::span<const Observation> obs, const DistributionFit& fit, double weight,
                     double delay) {
  if (!(fit.sigma > 0)) return -kInf;
  const Truncated t(fit);
  if (!(t.mass > 0)) return -kInf;
  double l = 0;
  for (const Observation& o : obs) {
    if (!o.censored) {
      l += weight > 0 ? std::log(mixed_density(t, o.value, weight, delay)) : t.log_pdf(o.value);
    } else {
      l += std::log(mixed_survival(t, o.value, weight, delay));
    }
  }
  return std::isnan(l) ? -kInf : l;
}

std::optional<std::pair<double, double>> observed_range(std::span<const Observation> obs) {
  std::optional<std::pair<double, double>> r;
  for (const Observation& o : obs) {
    if (o.censored) continue;
    if (!r) r.emplace(o.value, o.value);
    r->first = std::min(r->first, o.value);
    r->second = std::max(r->second, o.value);
  }
  return r;
}

namespace {

// fit_family with the simplex's tolerance: tight for results, loose inside the mixture's
// profile likelihood (the final refit there is tight again).
std::optional<DistributionFit> fit_family_to(std::span<const Observation> all, FitFamily family,
                                             std::optional<std::pair<double, double>> clip,
                                             double weight, double delay, double tolerance) {
  const std::optional<std::pair<double, double>> range = observed_range(all);
  if (!range || !(range->second > range->first)) return std::nullopt;
  if (family == FitFamily::kLognormal && range->first <= 0) return std::nullopt;
  DistributionFit f;
  f.family = family;
  f.clip = clip;
  f.parameters = 2;
  std::vector<Observation> obs;
  const double upper = clip ? clip->second : kInf;
  for (const Observation& o : all) {
    if (o.censored && o.value >= upper) {
      ++f.left_out;
      continue;
    }
    obs.push_back(o);
    f.censored += o.censored;
  }
  f.n = obs.size();
  // Start from the uncensored moments in the family's normal space.
  double sum = 0, sq = 0, m = 0;
  for (const Observation& o : obs) {
    if (o.censored) continue;
    const double y = to_normal_space(family, o.value);
    sum += y, sq += y * y, ++m;
  }
  const double mean = sum / m, sd = std::sqrt(std::max(sq / m - mean * mean, 1e-12));
  // A truncated family flattens towards a uniform when the data pile at the clip's edges,
  // and its (μ, σ) run off: the search is bounded, and a fit on the bound is no fit.
  const double span = to_normal_space(family, range->second) - to_normal_space(family, range->first);
  const double max_sigma = kMaxSigmaSpans * span;
  const auto nll = [&](const std::vector<double>& p) {
    if (std::abs(p[0] - mean) > max_sigma || std::exp(p[1]) > max_sigma) return kInf;
    DistributionFit trial = f;
    trial.mu = p[0];
    trial.sigma = std::exp(p[1]);
    return -family_loglik(obs, trial, weight, delay);
  };
  Minimum best = nelder_mead(nll, {mean, std::log(sd)}, {0.1 * sd, 0.1}, tolerance);
  // A restart from the first minimum guards against a simplex collapsed early.
  if (tolerance < 1e-8) best = nelder_mead(nll, best.x, {0.05 * sd, 0.05}, 0.1 * tolerance);
  f.mu = best.x[0];
  f.sigma = std::exp(best.x[1]);
  if (f.sigma > 0.99 * max_sigma || std::abs(f.mu - mean) > 0.99 * max_sigma) return std::nullopt;
  f.loglik = -best.value;
  set_criteria(f);
  f.ks = ks_distance(obs, Truncated(f));
  return f;
}

}  // namespace

std::optional<DistributionFit> fit_family(std::span<const Observation> obs, FitFamily family,
                                          std::optional<std::pair<double, double>> clip,
                                          double weight, double delay) {
  return fit_family_to(obs, family, clip, weight, delay, 1e-11);
}

std::optional<DistributionFit> fit_pmf(std::span<const Observation> obs, std::size_t bins) {
  const std::optional<std::pair<double, double>> range = observed_range(obs);
  if (!range || bins == 0) return std::nullopt;
  DistributionFit f;
  f.family = FitFamily::kPmf;
  std::vector<double> sum(bins, 0.0), count(bins, 0.0);
  const double width = (range->second - range->first) / static_cast<double>(bins);
  for (const Observation& o : obs) {
    if (o.censored) {
      ++f.left_out;
      continue;
    }
    std::size_t b = width > 0 ? static_cast<std::size_t>((o.value - range->first) / width) : 0;
    b = std::min(b, bins - 1);
    sum[b] += o.value, count[b] += 1;
    ++f.n;
  }
  std::vector<double> values, probs;
  const double n = static_cast<double>(f.n);
  for (std::size_t b = 0; b < bins; ++b) {
    if (count[b] == 0) continue;
    values.push_back(sum[b] / count[b]);
    probs.push_back(count[b] / n);
    f.loglik += count[b] * std::log(count[b] / n);  // multinomial over the bins
  }
  f.pmf = make_pmf(std::move(values), std::move(probs));
  f.parameters = static_cast<int>(f.pmf.values.size()) - 1;
  set_criteria(f);
  return f;
}

MixtureFit fit_inattentive_mixture(const std::vector<std::vector<Observation>>& groups,
                                   const std::vector<DistributionFit>& singles) {
  MixtureFit mix;
  mix.components = singles;
  int k_single = 0;
  for (std::size_t g = 0; g < groups.size(); ++g) {
    mix.single_loglik += singles[g].loglik;
    mix.n += singles[g].n;
    k_single += singles[g].parameters;
  }
  const double ln_n = std::log(static_cast<double>(std::max<std::size_t>(mix.n, 1)));
  mix.single_bic = k_single * ln_n - 2 * mix.single_loglik;
  // Profile likelihood of (w, δ): every group's (μ, σ) refitted for each pair.
  const auto profile = [&](double w, double delay, std::vector<DistributionFit>* fitted) {
    double total = 0;
    for (std::size_t g = 0; g < groups.size(); ++g) {
      const std::optional<DistributionFit> c = fit_family_to(
          groups[g], singles[g].family, singles[g].clip, w, delay, fitted ? 1e-11 : 1e-6);
      if (!c) return -kInf;
      if (fitted) (*fitted)[g] = *c;
      total += c->loglik;
    }
    return total;
  };
  double best_w = 0.1, best_d = 1.0, best = -kInf;
  // A coarse grid (w 0.1 … 0.5, δ 0.5 … 3 s), then the simplex from its best point.
  for (int i = 1; i <= 5; ++i) {
    for (int j = 1; j <= 6; ++j) {
      const double l = profile(0.1 * i, 0.5 * j, nullptr);
      if (l > best) best = l, best_w = 0.1 * i, best_d = 0.5 * j;
    }
  }
  const Minimum m = nelder_mead(
      [&](const std::vector<double>& p) {
        if (p[0] <= 0 || p[0] > kMaxShare || p[1] < kMinDelay) return kInf;
        return -profile(p[0], p[1], nullptr);
      },
      {best_w, best_d}, {0.05, 0.25}, 1e-6, 150);
  mix.weight = m.x[0];
  mix.delay = m.x[1];
  mix.loglik = profile(mix.weight, mix.delay, &mix.components);
  mix.bic = (k_single + 2) * ln_n - 2 * mix.loglik;
  mix.chosen = mix.bic < mix.single_bic;
  return mix;
}

}  // namespace fraccol::risk
