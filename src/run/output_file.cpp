#include "polyform/run/output_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace polyform {
namespace {

constexpr std::size_t kBufferBytes = std::size_t{1} << 20;

}  // namespace

OutputFile::OutputFile(std::filesystem::path path) : path_(std::move(path)) {
  fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) fail("cannot create", errno);
  buffer_.reserve(kBufferBytes);
}

OutputFile::OutputFile(OutputFile&& other) noexcept
    : path_(std::move(other.path_)), fd_(other.fd_), buffer_(std::move(other.buffer_)) {
  other.fd_ = -1;
}

OutputFile::~OutputFile() {
  if (fd_ >= 0) ::close(fd_);
}

void OutputFile::fail(const char* what, int error) const {
  throw std::runtime_error(std::string(what) + " " + path_.string() + ": " + std::strerror(error));
}

void OutputFile::write(std::string_view text) {
  if (fd_ < 0) fail("cannot write", EBADF);
  if (buffer_.size() + text.size() > kBufferBytes) flush_buffer();
  if (text.size() >= kBufferBytes) {
    buffer_.assign(text);  // one large piece: written at once below
    flush_buffer();
    return;
  }
  buffer_.append(text);
}

void OutputFile::flush_buffer() {
  const char* p = buffer_.data();
  std::size_t left = buffer_.size();
  while (left > 0) {
    const ssize_t n = ::write(fd_, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) fail("cannot write", n < 0 ? errno : EIO);
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  buffer_.clear();
}

void OutputFile::close() {
  if (fd_ < 0) return;
  flush_buffer();
  if (fsync_call()(fd_) != 0 && errno != EINVAL && errno != EROFS) fail("cannot write", errno);  // EINVAL: e.g. a pipe
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) fail("cannot write", errno);
}

std::function<int(int fd)>& fsync_call() {
  static std::function<int(int)> call = [](int fd) { return ::fsync(fd); };
  return call;
}

void write_file(const std::filesystem::path& path, std::string_view text) {
  OutputFile out(path);
  out.write(text);
  out.close();
}

void sync_folder(const std::filesystem::path& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  const int rc = fsync_call()(fd);
  const int error = errno;
  ::close(fd);
  // Some file systems cannot sync a folder (EINVAL, ENOTSUP); any other error is a real one.
  if (rc != 0 && error != EINVAL && error != ENOTSUP) {
    throw std::runtime_error("cannot sync the folder " + dir.string() + ": " + std::strerror(error));
  }
}

}  // namespace polyform
