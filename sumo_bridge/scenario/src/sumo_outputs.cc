#include "fraccol/scenario/sumo_outputs.h"

#include <algorithm>
#include <span>
#include <sstream>
#include <string_view>

#include "fraccol/common/atomic_file.h"
#include "fraccol/scenario/xml_scan.h"
#include "fraccol/risk/input_file.h"

namespace fraccol::sumo_bridge {
namespace {

namespace fs = std::filesystem;

// SUMO 1.15's options that name a file it writes, as `sumo --save-template` lists them (type
// FILE or STR in the output, report, configuration and device sections), with the synonyms
// its MSFrame/SystemFrame register (ndump, netstate, summary, tripinfo, vehroutes, log-file).
// fraccol sets collision-output and error-log itself, so a configuration's are overridden.
constexpr std::string_view kOutputOptions[] = {
    "netstate-dump", "ndump", "netstate", "emission-output", "battery-output",
    "elechybrid-output", "chargingstations-output", "overheadwiresegments-output",
    "substations-output", "fcd-output", "full-output", "queue-output", "vtk-output",
    "amitran-output", "summary-output", "summary", "person-summary-output",
    "tripinfo-output", "tripinfo", "vehroute-output", "vehroutes", "personroute-output",
    "link-output", "railsignal-block-output", "bt-output", "lanechange-output",
    "stop-output", "collision-output", "edgedata-output", "lanedata-output",
    "statistic-output", "save-state.files", "device.rerouting.output", "device.ssm.file",
    "device.toc.file", "device.taxi.dispatch-algorithm.output",
    "device.taxi.idle-algorithm.output", "log", "log-file", "message-log", "error-log",
    "save-configuration", "save-template", "save-schema", "gui-testing.setting-output",
    "personinfo-output"};
constexpr std::string_view kOwnOptions[] = {"collision-output", "error-log"};

// The elements of additional files that hold file names. `file` names an output (detectors,
// edgeData/laneData, routeProbe, vTypeProbe, …) except on rerouters and variable speed
// signs, whose `file` is their definition; timedEvent's `dest` and calibrator's `output`
// are outputs; include's `href` and the GUI's `imgFile`/`osgFile` are inputs.
constexpr std::string_view kFileElements[] = {
    "e1Detector", "inductionLoop", "e2Detector", "laneAreaDetector", "e3Detector",
    "entryExitDetector", "instantInductionLoop", "edgeData", "laneData", "edgeRelations",
    "tazRelations", "routeProbe", "vTypeProbe", "timedEvent", "calibrator", "rerouter",
    "variableSpeedSign", "include", "poi", "poly", "vType"};
constexpr std::string_view kDefinitionFiles[] = {"rerouter", "variableSpeedSign"};

enum class Role { kNone, kOutput, kInput };

bool contains(std::span<const std::string_view> names, std::string_view name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

Role role(std::string_view element, std::string_view attribute) {
  if (attribute == "file") return contains(kDefinitionFiles, element) ? Role::kInput : Role::kOutput;
  if (attribute == "dest" && element == "timedEvent") return Role::kOutput;
  if (attribute == "output" && element == "calibrator") return Role::kOutput;
  if (attribute == "href" || attribute == "imgFile" || attribute == "osgFile") return Role::kInput;
  return Role::kNone;
}

/// Where an output SUMO would write at `value` (relative to `base`) goes instead.
fs::path redirected(const std::string& value, const fs::path& sumo_dir) {
  const fs::path given = fs::path(value).lexically_normal();
  const bool stays_inside =
      given.is_relative() && !given.empty() && *given.begin() != fs::path("..");
  const fs::path target = sumo_dir / (stays_inside ? given : given.filename());
  fs::create_directories(target.parent_path());
  return target;
}

/// Each item of a comma-separated list (SUMO's FILE[] options), `map` applied, rejoined.
template <typename Map>
std::string map_list(const std::string& list, Map map) {
  std::istringstream items(list);
  std::string out;
  for (std::string item; std::getline(items, item, ',');) {
    const std::size_t first = item.find_first_not_of(" \t\r\n");
    if (first == std::string::npos) continue;
    const std::size_t last = item.find_last_not_of(" \t\r\n");
    if (!out.empty()) out += ',';
    out += map(item.substr(first, last - first + 1));
  }
  return out;
}

std::string xml_escaped(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

/// The additional file to load in place of `file`: `file` itself when it declares no output,
/// else a rewritten copy in `sumo_dir/additional/` (prefixed with `index` so that two files
/// of one name cannot collide).
fs::path redirect_additional(const fs::path& file, std::size_t index, const fs::path& sumo_dir) {
  const std::string text = risk::read_text(file, "additional file");
  const fs::path base = file.parent_path();
  struct Edit {
    std::size_t offset, length;
    std::string value;
  };
  std::vector<Edit> edits;
  bool declares_output = false;
  for (const XmlElement& element : xml_elements(text, kFileElements, file.string())) {
    for (std::size_t i = 0; i < element.attributes.size(); ++i) {
      const auto& [key, value] = element.attributes[i];
      const Role r = role(element.name, key);
      if (r == Role::kNone || value.empty()) continue;
      declares_output |= r == Role::kOutput;
      const std::string mapped = map_list(value, [&](const std::string& item) {
        if (r == Role::kOutput) return redirected(item, sumo_dir).string();
        return fs::path(item).is_absolute() ? item : (base / item).lexically_normal().string();
      });
      edits.push_back({element.value_spans[i].first, element.value_spans[i].second,
                       xml_escaped(mapped)});
    }
  }
  if (!declares_output) return file;
  std::string rewritten;
  std::size_t kept = 0;
  for (const Edit& e : edits) {
    rewritten.append(text, kept, e.offset - kept);
    rewritten += e.value;
    kept = e.offset + e.length;
  }
  rewritten.append(text, kept);
  const fs::path copy =
      sumo_dir / "additional" / (std::to_string(index) + "-" + file.filename().string());
  fs::create_directories(copy.parent_path());
  AtomicFile out(copy);
  out.stream() << rewritten;
  out.commit();
  return copy;
}

}  // namespace

RedirectedInputs redirect_outputs(const std::optional<fs::path>& sumocfg,
                                  const std::vector<fs::path>& additional,
                                  const fs::path& out_dir) {
  // Absolute: SUMO reads a path in an additional file relative to that file, and the
  // rewritten copies live in sumo_dir/additional/ — a relative `--out` would be doubled.
  const fs::path sumo_dir = fs::absolute(out_dir) / "sumo";
  RedirectedInputs inputs;
  for (std::size_t i = 0; i < additional.size(); ++i) {
    inputs.additional.push_back(redirect_additional(additional[i], i, sumo_dir));
  }
  if (!sumocfg) return inputs;
  const std::string file = sumocfg->string();
  for (const XmlElement& element :
       xml_elements(risk::read_text(*sumocfg, "SUMO configuration"), kOutputOptions, file)) {
    const std::string* value = element.attribute("value");
    if (!value) value = element.attribute("v");
    if (!value || value->empty() || contains(kOwnOptions, element.name)) continue;
    inputs.options.push_back("--" + element.name);
    inputs.options.push_back(map_list(
        *value, [&](const std::string& item) { return redirected(item, sumo_dir).string(); }));
  }
  return inputs;
}

}  // namespace fraccol::sumo_bridge
