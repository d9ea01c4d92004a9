#include "fraccol/cli/help_text.h"

#include <sched.h>

#include <algorithm>
#include <iostream>
#include <memory>
#include <sstream>
#include <thread>

#include "fraccol/risk/conflict.h"
#include "fraccol/risk/message_text.h"

namespace fraccol::cli {

std::string version_text() { return "fraccol " FRACCOL_VERSION; }

void add_kernel_option(CLI::App& cmd, std::string& kernel) {
  cmd.add_option("--kernel", kernel,
                 "Collision kernel: fast (exact arclength intervals) or reference (a box "
                 "test at every sample); both give the same results")
      ->check(CLI::IsMember({"fast", "reference"}))
      ->capture_default_str();
}

void add_threads_option(CLI::App& cmd, int& threads) {
  cmd.add_option("--threads", threads, "Scoring threads (outputs are the same for any number)")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
}

int all_cores() {
  // The CPUs this process may run on (as `nproc` counts them: `taskset -c 0 fraccol score`
  // scores on one thread), else the machine's.
  cpu_set_t allowed;
  if (sched_getaffinity(0, sizeof allowed, &allowed) == 0) return std::max(1, CPU_COUNT(&allowed));
  return static_cast<int>(std::max(1U, std::thread::hardware_concurrency()));
}

std::string conflict_types_text() { return risk::join_names(risk::conflict_type_names()); }

std::string documented_format(std::string_view yaml) {
  std::istringstream in{std::string(yaml)};
  std::string out;
  bool inside = false;
  for (std::string line; std::getline(in, line);) {
    const bool comment = !line.empty() && line[0] == '#';
    if (!inside) {
      inside = comment && line.find("---- ") != std::string::npos &&
               line.find("format") != std::string::npos;
      if (!inside) continue;
    } else if (!comment) {
      break;
    }
    const std::size_t text = line.size() > 1 && line[1] == ' ' ? 2 : 1;
    out += line.substr(text) + '\n';
  }
  return out;
}

void add_help_format(CLI::App& cmd, const std::string& what, std::string text) {
  auto shown = std::make_shared<std::string>(std::move(text));
  cmd.add_flag_callback(
         "--help-format",
         [shown] {
           std::cout << *shown;
           throw CLI::Success();
         },
         "Print the " + what + " file format (the documentation embedded in this binary) "
         "and exit")
      ->trigger_on_parse();
}

}  // namespace fraccol::cli
