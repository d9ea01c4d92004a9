#pragma once
// A scratch directory private to the running GoogleTest test, emptied when asked for, and
// removed when the test program ends with every test passed (a failure's files stay, to be
// looked at).
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#include <gtest/gtest.h>

namespace fraccol::test {

namespace detail {
struct ScratchDirs {
  std::vector<std::filesystem::path> dirs;
  ScratchDirs() = default;
  ScratchDirs(const ScratchDirs&) = delete;
  ScratchDirs& operator=(const ScratchDirs&) = delete;
  // Runs at exit, before GoogleTest's UnitTest (constructed earlier, in main) is destroyed.
  ~ScratchDirs() {
    if (!::testing::UnitTest::GetInstance()->Passed()) return;
    std::error_code ignored;
    for (const std::filesystem::path& dir : dirs) std::filesystem::remove_all(dir, ignored);
  }
};
inline ScratchDirs& scratch_dirs() {
  static ScratchDirs dirs;
  return dirs;
}
}  // namespace detail

/// Removes `dir` when the test program ends with every test passed.
inline void remove_when_passed(const std::filesystem::path& dir) {
  detail::scratch_dirs().dirs.push_back(dir);
}

inline std::filesystem::path fresh_test_dir(const std::string& prefix) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    (prefix + "_" + info->test_suite_name() + "_" + info->name());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  remove_when_passed(dir);
  return dir;
}

}  // namespace fraccol::test
