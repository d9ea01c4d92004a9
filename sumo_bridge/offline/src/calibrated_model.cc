#include "fraccol/offline/calibrated_model.h"

#include <sstream>

#include <fmt/format.h>

#include "fraccol/corpus/results_csv.h"

namespace fraccol::sumo_bridge {
namespace {

std::string list(const std::vector<double>& v) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + format_number(v[i]);
  return s + "]";
}

std::string parameter_yaml(const risk::DistributionFit& f, std::size_t bins) {
  if (f.family == risk::FitFamily::kPmf) {
    return "{values: " + list(f.pmf.values) + ", probs: " + list(f.pmf.probs) + "}";
  }
  std::string s = fmt::format("{{{}: {}", risk::to_string(f.family), list({f.mu, f.sigma}));
  if (f.clip) s += ", clip: " + list({f.clip->first, f.clip->second});
  return s + ", bins: " + std::to_string(bins) + "}";
}

}  // namespace

std::string fit_provenance(const risk::DistributionFit& f) {
  std::string s = fmt::format("[C] this data set: n {}", f.n);
  if (f.censored > 0) s += fmt::format(" ({} right-censored)", f.censored);
  s += fmt::format(", lnL {:.2f}, AIC {:.2f}, BIC {:.2f}", f.loglik, f.aic, f.bic);
  if (f.ks) s += fmt::format(", KS {:.3f}", *f.ks);
  return s;
}

std::string calibrated_model_yaml(const CalibratedModel& model) {
  std::ostringstream y;
  for (const std::string& line : model.header) y << (line.empty() ? "#" : "# " + line) << '\n';
  y << "\nbins: " << model.bins << "\n\n";
  const risk::SeverityConfig& s = model.severity;
  y << "# Crash-severity settings of the model the scenes were labelled with (not fitted).\n"
    << "severity:\n"
    << "  restitution: " << format_number(s.restitution) << '\n'
    << "  mu: " << (s.mu ? format_number(*s.mu) : std::string("null")) << '\n'
    << "  thresholds: {vehicle_l1_mph: " << format_number(s.thresholds.vehicle_l1_mph)
    << ", vehicle_l0_mph: " << format_number(s.thresholds.vehicle_l0_mph)
    << ", vru_l1_mph: " << format_number(s.thresholds.vru_l1_mph)
    << ", vru_l0_mph: " << format_number(s.thresholds.vru_l0_mph) << "}\n\n";
  y << "inattentive:\n";
  if (model.inattentive && model.inattentive->chosen) {
    const risk::MixtureFit& m = *model.inattentive;
    y << fmt::format(
             "  # [C] this data set: the mixture's BIC {:.2f} is below the single fits' {:.2f}"
             " (n {}, lnL {:.2f} against {:.2f})\n",
             m.bic, m.single_bic, m.n, m.loglik, m.single_loglik)
      << "  weight: " << format_number(m.weight) << '\n'
      << "  extra_delay: {values: [" << format_number(m.delay) << "], probs: [1]}\n";
  } else {
    if (model.inattentive) {
      const risk::MixtureFit& m = *model.inattentive;
      y << fmt::format(
          "  # [C] this data set: no mixture; its BIC {:.2f} (w {:.3f}, delay {:.3f} s) is not"
          " below the single fits' {:.2f}\n",
          m.bic, m.weight, m.delay, m.single_bic);
    } else {
      y << "  # not assessed (see calibration.json)\n";
    }
    y << "  weight: 0\n";
  }
  y << "\nresponders:\n";
  for (const TypeFits& t : model.types) {
    y << "  " << risk::to_string(t.type) << ":\n";
    for (const GroupFits& g : t.groups) {
      y << "    " << g.key << ":\n";
      if (g.markkula) y << "      timing: markkula2016\n";
      for (const ParameterFit& p : g.params) {
        y << "      # " << fit_provenance(p.fit) << (p.note.empty() ? "" : "; " + p.note) << '\n'
          << "      " << p.parameter << ": " << parameter_yaml(p.fit, model.bins) << '\n';
      }
      for (const KeptParameter& k : g.kept) {
        y << "      # [L] not fitted (--keep " << k.parameter << "): " << k.source << '\n'
          << "      " << k.parameter << ": " << k.yaml << '\n';
      }
    }
  }
  return y.str();
}

}  // namespace fraccol::sumo_bridge
