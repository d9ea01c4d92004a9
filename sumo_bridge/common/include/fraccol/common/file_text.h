#pragma once
// A file that fraccol or a tool it ran wrote (a child's log, a generated network), read
// whole for a message or a copy; unlike a user's input (risk/input_file.h) a missing one is
// not an error here: it reads as empty.
#include <filesystem>
#include <string>

namespace fraccol::sumo_bridge {

/// The whole text of `file`; "" when it cannot be read.
std::string file_text(const std::filesystem::path& file);

}  // namespace fraccol::sumo_bridge
