#include "polyform/render/video_encoder.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ctime>
#include <stdexcept>
#include <vector>

namespace polyform::render {
namespace {

/// argv for posix_spawnp; keeps the strings alive.
struct Argv {
  std::vector<std::string> args;
  std::vector<char*> ptrs;
  char* const* get() {
    ptrs.clear();
    for (std::string& a : args) {
      ptrs.push_back(a.data());
    }
    ptrs.push_back(nullptr);
    return ptrs.data();
  }
};

std::string describe_status(int status) {
  if (WIFEXITED(status)) {
    return "exit status " + std::to_string(WEXITSTATUS(status));
  }
  if (WIFSIGNALED(status)) {
    return "signal " + std::to_string(WTERMSIG(status));
  }
  return "status " + std::to_string(status);
}

int wait_child(pid_t pid) {
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) {
      return -1;
    }
  }
  return status;
}

/// Writes all bytes; false if the reader has gone (EPIPE). SIGPIPE is blocked meanwhile and a
/// pending one is consumed, so a dead ffmpeg does not kill the simulation.
bool write_all(int fd, const std::uint8_t* data, std::size_t size) {
  sigset_t pipe_set;
  sigset_t old_set;
  sigemptyset(&pipe_set);
  sigaddset(&pipe_set, SIGPIPE);
  pthread_sigmask(SIG_BLOCK, &pipe_set, &old_set);
  bool ok = true;
  while (size > 0) {
    const ssize_t n = ::write(fd, data, size);
    if (n < 0) {
      if (errno == EINTR) {
        continue;
      }
      ok = false;
      break;
    }
    data += n;
    size -= static_cast<std::size_t>(n);
  }
  if (!ok) {
    const timespec zero{0, 0};
    sigtimedwait(&pipe_set, nullptr, &zero);
  }
  pthread_sigmask(SIG_SETMASK, &old_set, nullptr);
  return ok;
}

std::string format_fps(double fps) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", fps);
  return buf;
}

}  // namespace

void check_ffmpeg(const std::string& ffmpeg) {
  int out[2];
  if (pipe(out) != 0) {
    throw std::runtime_error("check_ffmpeg: pipe() failed: " + std::string(std::strerror(errno)));
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, out[1], STDOUT_FILENO);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addclose(&actions, out[0]);
  posix_spawn_file_actions_addclose(&actions, out[1]);
  Argv argv{{ffmpeg, "-hide_banner", "-encoders"}, {}};
  pid_t pid = -1;
  const int rc = posix_spawnp(&pid, ffmpeg.c_str(), &actions, nullptr, argv.get(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(out[1]);
  if (rc != 0) {
    close(out[0]);
    throw std::runtime_error("ffmpeg not found (" + ffmpeg + ": " + std::strerror(rc) +
                             "): video output needs it; install the Debian package ffmpeg, or turn video off");
  }
  std::string text;
  char buf[4096];
  ssize_t n = 0;
  while ((n = read(out[0], buf, sizeof buf)) > 0 || (n < 0 && errno == EINTR)) {
    if (n > 0) {
      text.append(buf, static_cast<std::size_t>(n));
    }
  }
  close(out[0]);
  const int status = wait_child(pid);
  if (status < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw std::runtime_error(ffmpeg + " -encoders failed (" + describe_status(status) +
                             "): is ffmpeg installed correctly?");
  }
  if (text.find("libx264") == std::string::npos) {
    throw std::runtime_error(ffmpeg + " has no libx264 encoder: install Debian's ffmpeg package (built with libx264)");
  }
}

VideoEncoder::VideoEncoder(const std::filesystem::path& file, const std::filesystem::path& log,
                           const VideoOptions& options)
    : file_(file), log_(log), options_(options) {
  if (options.width <= 0 || options.height <= 0 || !(options.fps > 0.0)) {
    throw std::runtime_error("video: size and fps must be positive, got " + std::to_string(options.width) + "x" +
                             std::to_string(options.height) + " at " + format_fps(options.fps) + " fps");
  }
  int in[2];
  if (pipe(in) != 0) {
    throw std::runtime_error("video: pipe() failed: " + std::string(std::strerror(errno)));
  }
  fcntl(in[1], F_SETFD, FD_CLOEXEC);
  fcntl(in[1], F_SETPIPE_SZ, 1 << 20);  // fewer wake-ups per frame; the default 64 KiB also works
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, in[0], STDIN_FILENO);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addclose(&actions, in[0]);
  const std::string size = std::to_string(options.width) + "x" + std::to_string(options.height);
  Argv argv{{options.ffmpeg, "-hide_banner", "-nostdin", "-y", "-f", "rawvideo", "-pix_fmt", "rgba", "-s", size,
             "-framerate", format_fps(options.fps), "-i", "-"},
            {}};
  if (options.width % 2 != 0 || options.height % 2 != 0) {
    // yuv420p needs even sizes: add one black column and/or row (no scaling, pixels stay sharp).
    argv.args.insert(argv.args.end(), {"-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2"});
  }
  argv.args.insert(argv.args.end(), {"-c:v", "libx264", "-preset", options.preset, "-crf", std::to_string(options.crf),
                                     "-pix_fmt", "yuv420p", "-movflags", "+faststart", file.string()});
  const int rc = posix_spawnp(&pid_, options.ffmpeg.c_str(), &actions, nullptr, argv.get(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(in[0]);
  if (rc != 0) {
    close(in[1]);
    throw std::runtime_error("video: cannot start " + options.ffmpeg + ": " + std::strerror(rc) +
                             " (install the Debian package ffmpeg)");
  }
  fd_ = in[1];
}

VideoEncoder::~VideoEncoder() {
  if (fd_ >= 0) {
    close(fd_);
  }
  if (pid_ > 0) {
    kill(pid_, SIGTERM);
    wait_child(pid_);
  }
}

void VideoEncoder::fail(const std::string& what) {
  if (fd_ >= 0) {
    close(fd_);
    fd_ = -1;
  }
  std::string status;
  if (pid_ > 0) {
    status = " (" + describe_status(wait_child(pid_)) + ")";
    pid_ = -1;
  }
  throw std::runtime_error("video " + file_.string() + ": " + what + status + "; see " + log_.string());
}

void VideoEncoder::add_frame(const Image& frame) {
  if (frame.width != options_.width || frame.height != options_.height) {
    throw std::runtime_error("video: frame is " + std::to_string(frame.width) + "x" + std::to_string(frame.height) +
                             ", the video " + std::to_string(options_.width) + "x" + std::to_string(options_.height));
  }
  if (fd_ < 0) {
    throw std::runtime_error("video: add_frame() after finish()");
  }
  if (!write_all(fd_, frame.rgba.data(), frame.rgba.size())) {
    fail("ffmpeg stopped taking frames after " + std::to_string(frames_));
  }
  ++frames_;
}

void VideoEncoder::finish() {
  if (fd_ < 0) {
    return;
  }
  close(fd_);
  fd_ = -1;
  const int status = wait_child(pid_);
  pid_ = -1;
  if (status < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw std::runtime_error("video " + file_.string() + ": ffmpeg failed (" + describe_status(status) + "); see " +
                             log_.string());
  }
}

}  // namespace polyform::render
