#pragma once
// `polyform view DIR --serve [PORT]`: the folder's files over HTTP on 127.0.0.1 only (GET and
// HEAD, no listing, nothing outside DIR), until the process is stopped.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>

namespace polyform::view {

/// The default port of --serve.
inline constexpr std::uint16_t kDefaultPort = 8765;

class Server {
 public:
  /// Listens on 127.0.0.1:`port` (0: a free port). Throws ViewError if it cannot (in use, say).
  Server(const std::filesystem::path& root, std::uint16_t port);
  Server(const Server&) = delete;
  Server& operator=(const Server&) = delete;
  ~Server();

  /// The port listened on.
  [[nodiscard]] std::uint16_t port() const { return port_; }
  /// Answers requests one at a time until `stop` returns true (checked at least once a second).
  void serve(const std::function<bool()>& stop);

 private:
  void answer(int client) const;

  std::filesystem::path root_;
  int fd_ = -1;
  std::uint16_t port_ = 0;
};

}  // namespace polyform::view
