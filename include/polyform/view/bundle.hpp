#pragma once
// The page's scripts and styles, bundled by esbuild from web/ at build time and compiled into
// the binary (CMake: web/embed.mjs writes view_bundle.cpp), so `polyform view` needs no files
// beside it, in the build tree or installed.
#include <string>

namespace polyform::view {

/// The replay page's script (web/src/run.js and its libraries) and style.
[[nodiscard]] std::string run_script();
[[nodiscard]] std::string run_style();
/// The sweep page's script (web/src/sweep.js and its libraries) and style.
[[nodiscard]] std::string sweep_script();
[[nodiscard]] std::string sweep_style();

}  // namespace polyform::view
