#pragma once
// A user's input file read whole (a model, a scenario, a sweep, a SUMO file), with the one
// wording of a file that cannot be opened.
#include <filesystem>
#include <string>

namespace fraccol::risk {

/// The whole text of `file`; InputError "cannot open the <what>" otherwise.
std::string read_text(const std::filesystem::path& file, const std::string& what);

}  // namespace fraccol::risk
