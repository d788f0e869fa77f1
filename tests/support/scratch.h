#pragma once
// Scratch folders for tests. ctest runs every test in its own process, in parallel, so each test
// gets a folder of its own under the build's test area (SWATH_TEST_TMP_DIR), emptied first.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <unistd.h>

namespace swath::test {

/// SWATH_TEST_TMP_DIR/<area>/<suite>.<test>, empty.
inline std::filesystem::path freshTestDir(const std::string& area) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string name = info != nullptr
                               ? std::string(info->test_suite_name()) + "." + info->name()
                               : "process_" + std::to_string(::getpid());
  const std::filesystem::path dir = std::filesystem::path(SWATH_TEST_TMP_DIR) / area / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace swath::test
