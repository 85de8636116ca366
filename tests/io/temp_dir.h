// A fresh folder per test (named after the process and the running test), removed at
// the end; file() writes into it, creating subfolders as needed.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <system_error>

#include "fixtures.h"

namespace gsb::fixtures {

struct TempDir {
  std::filesystem::path dir;
  explicit TempDir(const std::string& prefix = "gsbump-io-") {
    dir = std::filesystem::temp_directory_path() /
          (prefix + std::to_string(::getpid()) + "-" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::string file(const std::string& name, const std::string& bytes) const {
    std::filesystem::create_directories((dir / name).parent_path());
    writeFile(dir / name, bytes);
    return (dir / name).string();
  }
};

}  // namespace gsb::fixtures
