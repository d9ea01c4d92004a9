#pragma once
// Reading an `external:` mapping (a scenario's ads, a sweep's release) with the errors of
// risk/yaml_reader.h: file, line and key path.
#include <filesystem>
#include <optional>
#include <string>

#include "fraccol/ads/external_ads_config.h"
#include "fraccol/risk/yaml_reader.h"

namespace fraccol::sumo_bridge {

/// The ADS's `external` settings among `entries`: with `policy` "external", the mapping's
/// values over the defaults (`workdir` relative to `base_dir`, default `base_dir`);
/// otherwise nullopt, and an `external` key is an error.
std::optional<ExternalAdsConfig> read_external_ads(const risk::Reader& reader,
                                                   const risk::Entries& entries,
                                                   const std::string& policy,
                                                   const std::filesystem::path& base_dir);

}  // namespace fraccol::sumo_bridge
