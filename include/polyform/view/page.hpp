#pragma once
// One self-contained HTML page: its script, style and data inline, so that it opens from the
// file system with no server and no network.
#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

namespace polyform::view {

/// The page titled `title` running `script` (with `style`) on `data`, which the script reads
/// from the element #polyform-data.
[[nodiscard]] std::string page_html(const std::string& title, const std::string& script, const std::string& style,
                                    const nlohmann::json& data);

/// Writes `html` to `path` through a temporary file and a rename: never half a page.
void write_page(const std::filesystem::path& path, const std::string& html);

}  // namespace polyform::view
