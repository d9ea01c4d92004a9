#include "fraccol/scenario/scenario_fields.h"

#include <array>
#include <charconv>
#include <stdexcept>
#include <vector>

#include "fraccol/ads/ads_policy.h"
#include "fraccol/risk/message_text.h"

namespace fraccol::sumo_bridge {

double step_length(const Reader& reader, const Field& field) {
  const double value = reader.number(field, Sign::kPositive);
  if (value > 1) reader.fail(field, "must be in (0, 1] s, got " + risk::number_text(value));
  return value;
}

double time_before_end(const Reader& reader, const Field& field, double end) {
  const double t = reader.number(field, Sign::kNonNegative);
  if (t >= end) {
    reader.fail(field, "must be before the end of the run (" + risk::number_text(end) + " s), got " +
                           risk::number_text(t));
  }
  return t;
}

void one_of(const Reader& reader, const Field& parent, const Entries& entries,
            std::span<const std::string_view> keys) {
  std::vector<const Field*> given;
  for (std::string_view key : keys) {
    if (const Field* f = find(entries, key)) given.push_back(f);
  }
  if (given.size() > 1) reader.fail(*given[1], "give only one of: " + risk::join_names(keys));
  if (given.empty()) reader.missing(parent, keys[0], "give one of: " + risk::join_names(keys));
}

void read_policy(const Reader& reader, const Field& parent, const Entries& entries,
                 std::string& policy, std::map<std::string, double>& params) {
  const auto check = [&](const Field& field, const std::map<std::string, double>& given) {
    try {
      make_policy(policy, given);
    } catch (const std::invalid_argument& e) {
      reader.fail(field, e.what());
    }
  };
  const Field* name = find(entries, "policy");
  if (name) policy = reader.text(*name);
  check(name ? *name : parent, {});
  if (const Field* f = find(entries, "params")) {
    // Each parameter alone first, to point at its line; then all together.
    for (const auto& [key, value] : reader.entries(*f, {})) {
      params[key] = reader.number(value);
      check(value, {{key, params[key]}});
    }
    check(*f, params);
  }
}

std::string exact_number_text(double value) {
  std::array<char, 32> buffer{};
  const std::to_chars_result result =
      std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  return std::string(buffer.data(), result.ptr);
}

}  // namespace fraccol::sumo_bridge
