#pragma once
// The field rules scenario and sweep files share, on top of the one YAML field reader
// (risk/yaml_reader.h): a step length, a time before the end of the run, one of several keys,
// an ADS's `policy` and `params`; and the number text fraccol writes into its own files.
#include <map>
#include <span>
#include <string>
#include <string_view>

#include "fraccol/risk/yaml_reader.h"

namespace fraccol::sumo_bridge {

// The reader's names as the scenario and sweep readers use them.
using risk::Entries;
using risk::Field;
using risk::Reader;
using risk::Sign;

/// A step length in (0, 1] s.
double step_length(const Reader& reader, const Field& field);
/// A time ≥ 0 before the end of the run, `end` [s].
double time_before_end(const Reader& reader, const Field& field, double end);

/// Fails unless exactly one of `keys` is present.
void one_of(const Reader& reader, const Field& parent, const Entries& entries,
            std::span<const std::string_view> keys);

/// An ADS's `policy` (left as given when absent) and `params` among `entries` (a scenario's
/// `ads:`, a sweep's release), checked with the policy factory itself so that the names it
/// accepts are listed in one place; `parent` is named when `policy` is absent.
void read_policy(const Reader& reader, const Field& parent, const Entries& entries,
                 std::string& policy, std::map<std::string, double>& params);

/// `value` as the shortest text that the reader's number() reads back to the same double
/// (std::to_chars), for files and command lines fraccol writes for itself.
std::string exact_number_text(double value);

}  // namespace fraccol::sumo_bridge
