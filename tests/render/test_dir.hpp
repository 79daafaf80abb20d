#pragma once
// A fresh, empty folder per test under the GoogleTest temporary directory.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace polyform::render::testing {

inline std::filesystem::path fresh_dir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / "polyform_render_test" / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace polyform::render::testing
