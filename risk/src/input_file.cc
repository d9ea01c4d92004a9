#include "fraccol/risk/input_file.h"

#include <fstream>
#include <sstream>

#include "fraccol/risk/error.h"

namespace fraccol::risk {

std::string read_text(const std::filesystem::path& file, const std::string& what) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string(), 0, "", "cannot open the " + what);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace fraccol::risk
