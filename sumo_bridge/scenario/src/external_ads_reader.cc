#include "fraccol/scenario/external_ads_reader.h"

#include <array>
#include <stdexcept>
#include <string_view>

#include "fraccol/scenario/scenario_fields.h"

namespace fraccol::sumo_bridge {

std::optional<ExternalAdsConfig> read_external_ads(const Reader& reader, const Entries& entries,
                                                   const std::string& policy,
                                                   const std::filesystem::path& base_dir) {
  static constexpr std::array<std::string_view, 6> kKeys = {
      "listen", "command", "workdir", "connect_timeout", "step_timeout", "radius"};
  const Field* field = find(entries, "external");
  if (policy != "external") {
    if (field) reader.fail(*field, "'external' goes with policy: external only");
    return std::nullopt;
  }
  ExternalAdsConfig config;
  config.workdir = base_dir.empty() ? std::filesystem::current_path()
                                    : std::filesystem::absolute(base_dir).lexically_normal();
  if (!field) return config;
  const Entries e = reader.entries(*field, kKeys);
  if (const Field* f = find(e, "listen")) {
    config.listen = reader.text(*f);
    try {
      parse_listen_address(config.listen);
    } catch (const std::invalid_argument& error) {
      reader.fail(*f, error.what());
    }
  }
  if (const Field* f = find(e, "command")) config.command = reader.text(*f);
  if (const Field* f = find(e, "workdir")) {
    std::filesystem::path dir = reader.text(*f);
    if (dir.is_relative()) dir = base_dir / dir;
    if (!std::filesystem::is_directory(dir)) {
      reader.fail(*f, "'" + dir.string() + "' is not a directory");
    }
    config.workdir = std::filesystem::weakly_canonical(dir);
  }
  if (const Field* f = find(e, "connect_timeout")) {
    config.connect_timeout = reader.number(*f, Sign::kPositive);
  }
  if (const Field* f = find(e, "step_timeout")) config.step_timeout = reader.number(*f, Sign::kPositive);
  if (const Field* f = find(e, "radius")) config.radius = reader.number(*f, Sign::kNonNegative);
  return config;
}

}  // namespace fraccol::sumo_bridge
