#include "fraccol/common/file_text.h"

#include <fstream>
#include <sstream>

namespace fraccol::sumo_bridge {

std::string file_text(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace fraccol::sumo_bridge
