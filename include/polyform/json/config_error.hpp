#pragma once
// A user's mistake in an experiment or model file: carries the JSON path and what was expected.
#include <stdexcept>
#include <string>

namespace polyform {

class ConfigError : public std::runtime_error {
 public:
  /// `path` is a JSON pointer such as "/obstacles/1/radius" ("" for the whole document);
  /// `file` names the file it came from, when there is one.
  ConfigError(std::string path, const std::string& message, std::string file = {})
      : std::runtime_error(format(file, path, message)), path_(std::move(path)), file_(std::move(file)) {}

  [[nodiscard]] const std::string& path() const { return path_; }
  [[nodiscard]] const std::string& file() const { return file_; }

 private:
  static std::string format(const std::string& file, const std::string& path, const std::string& message) {
    std::string out = file.empty() ? std::string{} : file + ": ";
    out += path.empty() ? std::string{"(document)"} : path;
    return out + ": " + message;
  }
  std::string path_;
  std::string file_;
};

}  // namespace polyform
