// Maximum-likelihood fits against worked numbers: the closed-form normal and lognormal MLE,
// the KS distance, AIC/BIC, the PMF; censoring, truncation and the mixture recovered from
// seeded samples of known distributions (tolerances: a few standard errors).
#include "fraccol/risk/calibration.h"

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include <gtest/gtest.h>

namespace fraccol::risk {
namespace {

std::vector<Observation> uncensored(const std::vector<double>& x) {
  std::vector<Observation> o;
  for (double v : x) o.push_back({v, false});
  return o;
}

// A standard normal draw by Box–Muller from an explicit uniform (platform-independent).
struct Draws {
  std::mt19937_64 engine;
  explicit Draws(std::uint64_t seed) : engine(seed) {}
  double uniform() { return (static_cast<double>(engine() >> 11) + 0.5) * 0x1.0p-53; }
  double normal() {
    return std::sqrt(-2 * std::log(uniform())) * std::cos(2 * std::numbers::pi * uniform());
  }
};

TEST(Calibration, NormalMleIsTheSampleMeanAndNDenominatorSd) {
  // {1, 2, 3, 4, 10}: mean 4, Σ(x − 4)² = 9 + 4 + 1 + 0 + 36 = 50, σ² = 50/5 = 10;
  // ln L = −(5/2)·ln(2π·10) − 5/2 = −12.8511553985.
  const auto fit = fit_family(uncensored({1, 2, 3, 4, 10}), FitFamily::kNormal, std::nullopt);
  ASSERT_TRUE(fit);
  EXPECT_NEAR(fit->mu, 4.0, 1e-6);
  EXPECT_NEAR(fit->sigma, std::sqrt(10.0), 1e-6);
  EXPECT_NEAR(fit->loglik, -12.8511553985, 1e-9);
  EXPECT_NEAR(fit->aic, 2 * 2 + 2 * 12.8511553985, 1e-8);
  EXPECT_NEAR(fit->bic, 2 * std::log(5.0) + 2 * 12.8511553985, 1e-8);
}

TEST(Calibration, LognormalMleIsTheNormalMleOfTheLogs) {
  // {0.5, 1, 1.5, 2, 4}: product 6, so mean of ln x = ln(6)/5 = 0.358351893846; the
  // n-denominator sd of ln x is 0.693547350696.
  const auto fit =
      fit_family(uncensored({0.5, 1.0, 1.5, 2.0, 4.0}), FitFamily::kLognormal, std::nullopt);
  ASSERT_TRUE(fit);
  EXPECT_NEAR(fit->mu, std::log(6.0) / 5, 1e-6);
  EXPECT_NEAR(fit->sigma, 0.693547350696, 1e-6);
  // ln L = −(5/2)·ln(2π·σ²) − 5/2 − Σ ln x = −7.05677331676.
  EXPECT_NEAR(fit->loglik, -7.05677331676, 1e-8);
  EXPECT_FALSE(fit_family(uncensored({0.0, 1.0}), FitFamily::kLognormal, std::nullopt));
}

TEST(Calibration, KolmogorovSmirnovDistance) {
  // {−1, 1}: N(0, 1); F(±1) = 0.158655, 0.841345: D = 0.5 − 0.158655 = 0.341345.
  const auto fit = fit_family(uncensored({-1, 1}), FitFamily::kNormal, std::nullopt);
  ASSERT_TRUE(fit);
  EXPECT_NEAR(*fit->ks, 0.341344746, 1e-6);
}

TEST(Calibration, PmfIsTheShareOfEachBin) {
  // 6 ×2, 12 ×5, 23 ×3 in 10 bins over [6, 23]: each value alone in its bin.
  const auto fit = fit_pmf(uncensored({6, 12, 23, 12, 6, 12, 23, 12, 12, 23}), 10);
  ASSERT_TRUE(fit);
  EXPECT_EQ(fit->pmf.values, (std::vector<double>{6, 12, 23}));
  EXPECT_NEAR(fit->pmf.probs[0], 0.2, 1e-12);
  EXPECT_NEAR(fit->pmf.probs[1], 0.5, 1e-12);
  EXPECT_NEAR(fit->pmf.probs[2], 0.3, 1e-12);
  // Multinomial ln L = 2 ln 0.2 + 5 ln 0.5 + 3 ln 0.3; two free probabilities.
  EXPECT_NEAR(fit->loglik, 2 * std::log(0.2) + 5 * std::log(0.5) + 3 * std::log(0.3), 1e-12);
  EXPECT_EQ(fit->parameters, 2);
  // Two bins split at 14.5: 6 and 12 merged at their mean (2·6 + 5·12)/7 = 72/7; 23 alone.
  const auto two = fit_pmf(uncensored({6, 12, 23, 12, 6, 12, 23, 12, 12, 23}), 2);
  ASSERT_EQ(two->pmf.values.size(), 2u);
  EXPECT_NEAR(two->pmf.values[0], 72.0 / 7, 1e-12);
  EXPECT_NEAR(two->pmf.probs[0], 0.7, 1e-12);
}

TEST(Calibration, RightCensoringRecoversWhatDroppingBiases) {
  // HRT ~ LN(0.1, 0.4); each observed only if below a uniform [0.5, 2.5] s window end.
  Draws d(7);
  std::vector<Observation> all, seen;
  for (int i = 0; i < 4000; ++i) {
    const double x = std::exp(0.1 + 0.4 * d.normal());
    const double c = 0.5 + 2.0 * d.uniform();
    all.push_back(x <= c ? Observation{x, false} : Observation{c, true});
    if (x <= c) seen.push_back({x, false});
  }
  const auto fit = fit_family(all, FitFamily::kLognormal, std::nullopt);
  const auto naive = fit_family(seen, FitFamily::kLognormal, std::nullopt);
  // Standard errors ≈ 0.4/√4000 = 0.006 (μ) and 0.0045 (σ), larger with censoring.
  EXPECT_NEAR(fit->mu, 0.1, 0.03);
  EXPECT_NEAR(fit->sigma, 0.4, 0.03);
  EXPECT_GT(fit->censored, 500u);
  EXPECT_LT(naive->mu, 0.05);  // dropping the censored ones biases it low
}

TEST(Calibration, TruncatedNormalWithinItsClip) {
  // N(6.7, 1.7) truncated to [3, 9.5] (5 % cut above, 1.5 % below), n = 4000.
  Draws d(11);
  std::vector<double> x;
  while (x.size() < 4000) {
    const double v = 6.7 + 1.7 * d.normal();
    if (v >= 3 && v <= 9.5) x.push_back(v);
  }
  const auto obs = uncensored(x);
  const auto fit = fit_family(obs, FitFamily::kNormal, observed_range(obs));
  EXPECT_NEAR(fit->mu, 6.7, 0.1);
  EXPECT_NEAR(fit->sigma, 1.7, 0.1);
  // The untruncated fit underestimates the spread.
  EXPECT_LT(fit_family(obs, FitFamily::kNormal, std::nullopt)->sigma, 1.6);
}

TEST(Calibration, MixtureChosenByBicOnlyWhereThereIsOne) {
  Draws d(3);
  std::vector<Observation> mixed, plain;
  for (int i = 0; i < 1500; ++i) {
    const double x = std::exp(-0.1 + 0.3 * d.normal());
    mixed.push_back({d.uniform() < 0.3 ? x + 1.5 : x, false});
    plain.push_back({std::exp(-0.1 + 0.3 * d.normal()), false});
  }
  for (const auto& [obs, expect] : {std::pair{mixed, true}, std::pair{plain, false}}) {
    const auto single = fit_family(obs, FitFamily::kLognormal, observed_range(obs));
    const MixtureFit m = fit_inattentive_mixture({obs}, {*single});
    EXPECT_EQ(m.chosen, expect) << m.bic << " vs " << m.single_bic;
    if (expect) {
      EXPECT_NEAR(m.weight, 0.3, 0.04);
      EXPECT_NEAR(m.delay, 1.5, 0.1);
      EXPECT_NEAR(m.components[0].mu, -0.1, 0.04);
      EXPECT_NEAR(m.components[0].sigma, 0.3, 0.04);
    }
  }
}

}  // namespace
}  // namespace fraccol::risk
