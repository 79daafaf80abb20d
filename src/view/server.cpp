#include "polyform/view/server.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>

#include "polyform/view/view_error.hpp"

namespace polyform::view {
namespace fs = std::filesystem;
namespace {

std::string content_type(const fs::path& p) {
  const std::string ext = p.extension().string();
  if (ext == ".html") return "text/html; charset=utf-8";
  if (ext == ".js") return "text/javascript; charset=utf-8";
  if (ext == ".css") return "text/css; charset=utf-8";
  if (ext == ".json") return "application/json";
  if (ext == ".csv" || ext == ".md") return "text/plain; charset=utf-8";
  if (ext == ".png") return "image/png";
  if (ext == ".mp4") return "video/mp4";
  return "application/octet-stream";
}

void send_all(int fd, const std::string& text) {
  std::size_t sent = 0;
  while (sent < text.size()) {
    const ssize_t n = ::send(fd, text.data() + sent, text.size() - sent, MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;  // the browser went away
    sent += static_cast<std::size_t>(n);
  }
}

void respond(int fd, int code, const char* reason, const std::string& type, const std::string& body, bool head) {
  std::string h = "HTTP/1.0 ";
  h += std::to_string(code);
  h += ' ';
  h += reason;
  h += "\r\nContent-Type: ";
  h += type;
  h += "\r\nContent-Length: ";
  h += std::to_string(body.size());
  h += "\r\nCache-Control: no-store\r\nConnection: close\r\n\r\n";
  send_all(fd, h);
  if (!head) send_all(fd, body);
}

int hex(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

// The request path, %-decoded, without query; empty if malformed.
std::string decode_path(const std::string& target) {
  std::string out;
  for (std::size_t i = 0; i < target.size() && target[i] != '?' && target[i] != '#'; ++i) {
    if (target[i] == '%' && i + 2 < target.size() && hex(target[i + 1]) >= 0 && hex(target[i + 2]) >= 0) {
      out += static_cast<char>(hex(target[i + 1]) * 16 + hex(target[i + 2]));
      i += 2;
    } else if (target[i] == '%') {
      return {};
    } else {
      out += target[i];
    }
  }
  return out;
}

}  // namespace

Server::Server(const fs::path& root, std::uint16_t port) : root_(fs::canonical(root)) {
  fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd_ < 0) throw ViewError(std::string("cannot open a socket: ") + std::strerror(errno));
  const int yes = 1;
  ::setsockopt(fd_, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(port);
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::bind(fd_, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) != 0 || ::listen(fd_, 16) != 0) {
    const int error = errno;
    ::close(fd_);
    fd_ = -1;
    throw ViewError("cannot listen on 127.0.0.1:" + std::to_string(port) + ": " + std::strerror(error));
  }
  socklen_t len = sizeof addr;
  ::getsockname(fd_, reinterpret_cast<sockaddr*>(&addr), &len);
  port_ = ntohs(addr.sin_port);
}

Server::~Server() {
  if (fd_ >= 0) ::close(fd_);
}

void Server::serve(const std::function<bool()>& stop) {
  while (!stop()) {
    pollfd p{fd_, POLLIN, 0};
    const int ready = ::poll(&p, 1, 500);
    if (ready <= 0) continue;  // timeout, or a signal: check stop
    const int client = ::accept4(fd_, nullptr, nullptr, SOCK_CLOEXEC);
    if (client < 0) continue;
    timeval timeout{5, 0};
    ::setsockopt(client, SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof timeout);
    answer(client);
    ::close(client);
  }
}

void Server::answer(int client) const {
  std::string request;
  char buf[4096];
  while (request.find("\r\n\r\n") == std::string::npos && request.size() < 65536) {
    const ssize_t n = ::recv(client, buf, sizeof buf, 0);
    if (n <= 0) return;
    request.append(buf, static_cast<std::size_t>(n));
  }
  std::istringstream line(request.substr(0, request.find("\r\n")));
  std::string method;
  std::string target;
  line >> method >> target;
  const bool head = method == "HEAD";
  if (method != "GET" && !head) {
    respond(client, 405, "Method Not Allowed", "text/plain", "GET or HEAD only\n", false);
    return;
  }
  std::string path = decode_path(target);
  if (path.empty() || path[0] != '/' || path.find('\0') != std::string::npos) {
    respond(client, 400, "Bad Request", "text/plain", "bad path\n", head);
    return;
  }
  if (path.back() == '/') path += "view.html";
  std::error_code ec;
  const fs::path file = fs::weakly_canonical(root_ / fs::path(path).relative_path(), ec);
  const auto [end, rest] = std::mismatch(root_.begin(), root_.end(), file.begin(), file.end());
  if (ec || end != root_.end() || !fs::is_regular_file(file)) {
    respond(client, 404, "Not Found", "text/plain", "not found\n", head);
    return;
  }
  std::ifstream in(file, std::ios::binary);
  std::ostringstream body;
  body << in.rdbuf();
  respond(client, 200, "OK", content_type(file), body.str(), head);
}

}  // namespace polyform::view
