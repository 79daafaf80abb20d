#pragma once
// An output file that is either written whole or reported as failed: every write, the flush, the
// fsync and the close are checked, and the error names the file and the system's reason
// ("No space left on device"), so a full disk never passes for a complete run.
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>

namespace polyform {

class OutputFile {
 public:
  /// Creates (or truncates) `path`. Throws std::runtime_error naming the file and the reason.
  explicit OutputFile(std::filesystem::path path);
  OutputFile(OutputFile&& other) noexcept;
  OutputFile& operator=(OutputFile&&) = delete;
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;
  /// Closes without reporting: a file not close()d is an abandoned output.
  ~OutputFile();

  /// Buffered; throws as soon as the system refuses a write.
  void write(std::string_view text);
  /// Flushes, fsyncs and closes; throws if any of it fails. Idempotent.
  void close();

  [[nodiscard]] const std::filesystem::path& path() const { return path_; }

 private:
  void flush_buffer();
  [[noreturn]] void fail(const char* what, int error) const;

  std::filesystem::path path_;
  int fd_ = -1;
  std::string buffer_;
};

/// Writes `text` to `path` as one checked file (OutputFile: written, flushed, synced, closed).
void write_file(const std::filesystem::path& path, std::string_view text);

/// fsync of a folder, so that renames and new entries in it survive a power cut. A file system
/// that cannot sync a folder (EINVAL, ENOTSUP) is let be; other errors throw std::runtime_error.
void sync_folder(const std::filesystem::path& dir);

/// The fsync(2) that OutputFile::close and sync_folder call: the system's unless a test replaced
/// it to make a sync fail (fault injection). Returns 0, or -1 with errno set.
std::function<int(int fd)>& fsync_call();

}  // namespace polyform
