#include "fraccol/scenario/sumo_config.h"

#include <array>
#include <sstream>
#include <string_view>

#include "fraccol/risk/input_file.h"
#include "fraccol/scenario/xml_scan.h"

namespace fraccol::sumo_bridge {

using risk::Field;
using risk::Reader;

namespace {

namespace fs = std::filesystem;

/// The files of a list option (`a.rou.xml, b.rou.xml`), relative to the configuration.
std::vector<fs::path> config_files(const SumoConfig& config, std::string_view option,
                                   const fs::path& base) {
  std::vector<fs::path> out;
  const Field* field = find(config.options, option);
  if (!field) return out;
  std::istringstream list(field->node.Scalar());
  for (std::string item; std::getline(list, item, ',');) {
    const std::size_t first = item.find_first_not_of(" \t\r\n");
    if (first == std::string::npos) continue;
    const std::size_t last = item.find_last_not_of(" \t\r\n");
    out.push_back(config.reader.existing_file(*field, item.substr(first, last - first + 1), base));
  }
  return out;
}

}  // namespace

SumoConfig read_sumo_config(const fs::path& file) {
  static constexpr std::array<std::string_view, 6> kOptions = {
      "net-file", "route-files", "additional-files", "step-length", "end", "seed"};
  SumoConfig config{Reader(file.string()), {}, {}, {}, {}};
  for (const XmlElement& element :
       xml_elements(risk::read_text(file, "SUMO configuration"), kOptions, file.string())) {
    const std::string* value = element.attribute("value");
    if (!value) value = element.attribute("v");
    const Field field{YAML::Node(value ? *value : std::string()), element.name, element.line};
    if (!value) config.reader.fail(field, "expected <" + element.name + " value=\"...\"/>");
    if (config.options.contains(element.name)) config.reader.fail(field, "given twice");
    config.options.add(element.name, field);
  }
  const fs::path base = file.parent_path();
  const std::vector<fs::path> nets = config_files(config, "net-file", base);
  if (nets.size() != 1) {
    const Field* field = find(config.options, "net-file");
    config.reader.fail(field ? *field : Field{{}, "net-file", 0},
                       "the configuration must name exactly one network (net-file)");
  }
  config.net = nets.front();
  config.routes = config_files(config, "route-files", base);
  config.additional = config_files(config, "additional-files", base);
  return config;
}

}  // namespace fraccol::sumo_bridge
