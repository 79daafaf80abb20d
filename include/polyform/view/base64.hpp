#pragma once
// Base64 (RFC 4648, with padding): how the page's binary arrays travel inside its HTML.
#include <string>
#include <string_view>

namespace polyform::view {

[[nodiscard]] std::string base64(std::string_view bytes);

}  // namespace polyform::view
