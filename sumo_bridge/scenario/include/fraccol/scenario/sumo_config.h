#pragma once
// What a scenario takes from a user's SUMO configuration (.sumocfg): its input files and
// timing options, read before SUMO starts and never written to (its directory may be
// read-only). Shared by the scenario reader and writer.
#include <filesystem>
#include <vector>

#include "fraccol/risk/yaml_reader.h"

namespace fraccol::sumo_bridge {

struct SumoConfig {
  risk::Reader reader;  ///< names the configuration in messages
  std::filesystem::path net;
  std::vector<std::filesystem::path> routes;
  std::vector<std::filesystem::path> additional;
  risk::Entries options;  ///< the options read (net-file, …, step-length, end, seed) as YAML scalars
};

/// Reads `<net-file value="…"/>` and the like (SUMO also accepts `v="…"`); the files are
/// relative to the configuration and must exist. risk::InputError naming it otherwise.
SumoConfig read_sumo_config(const std::filesystem::path& file);

}  // namespace fraccol::sumo_bridge
