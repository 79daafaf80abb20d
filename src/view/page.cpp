#include "polyform/view/page.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "polyform/run/output_file.hpp"

namespace polyform::view {
namespace {

// Text placed inside a <script> or <style> element must not close it early.
std::string inside_element(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '<' && i + 1 < text.size() && text[i + 1] == '/') {
      out += "<\\/";
      ++i;
    } else {
      out += text[i];
    }
  }
  return out;
}

std::string escape_html(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

}  // namespace

std::string page_html(const std::string& title, const std::string& script, const std::string& style,
                      const nlohmann::json& data) {
  std::string html = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  html += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
  html += "<meta name=\"generator\" content=\"polyform view\">\n<title>";
  html += escape_html(title);
  html += "</title>\n<style>\n";
  html += inside_element(style);
  html += "\n</style>\n</head>\n<body>\n<div id=\"app\"></div>\n";
  html += "<script id=\"polyform-data\" type=\"application/json\">";
  // JSON escapes '/' nowhere, so "</" inside a string would end the element: write it "<\/".
  html += inside_element(data.dump(-1, ' ', true, nlohmann::json::error_handler_t::replace));
  html += "</script>\n<script>\n";
  // The bundle may contain "</script>" inside its own strings (a library's template, say).
  html += inside_element(script);
  html += "\n</script>\n</body>\n</html>\n";
  return html;
}

void write_page(const std::filesystem::path& path, const std::string& html) {
  // A hidden name that polyform's output folders count as their own (.polyform*), so a page left
  // half-written by a killed process never blocks the folder's next run.
  std::filesystem::path tmp = path.parent_path();
  tmp /= ".polyform-" + path.filename().string() + ".tmp-" + std::to_string(::getpid());
  try {
    write_file(tmp, html);  // every write, the fsync and the close checked
  } catch (...) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw;
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int error = errno;
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw std::runtime_error("cannot write " + path.string() + ": " + std::strerror(error));
  }
}

}  // namespace polyform::view
