#include "polyform/sweep/runner.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sched.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <map>
#include <stdexcept>

#include "polyform/run/run.hpp"
#include "polyform/sim/simulation.hpp"

namespace polyform::sweep {

namespace {

using Clock = std::chrono::steady_clock;

struct Worker {
  std::size_t index = 0;
  int message_fd = -1;  // read end of a pipe the worker writes its error message into
  Clock::time_point start;
};

std::string read_all(int fd) {
  std::string out;
  char buf[4096];
  for (;;) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n > 0) {
      out.append(buf, static_cast<std::size_t>(n));
    } else if (n < 0 && errno == EINTR) {
      continue;
    } else {
      break;
    }
  }
  return out;
}

// Short (below the pipe's capacity): the sweep process reads it only after the worker exits.
void write_all(int fd, const std::string& message) {
  const std::string text = message.substr(0, 4000);
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;
    done += static_cast<std::size_t>(n);
  }
}

extern "C" void on_child(int /*signal*/) {}  // only so that sigsuspend returns when a worker ends

// Waits for a worker to end or for a stop request, with no window between the check of the
// request and the wait: SIGINT, SIGTERM and SIGCHLD stay blocked except inside ppoll, which
// unblocks them and waits in one step (a stop signal arriving just before a blocking waitpid
// would otherwise wait for the running worker to end).
class ChildOrStop {
 public:
  ChildOrStop() {
    struct sigaction action {};
    action.sa_handler = on_child;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_NOCLDSTOP;
    ::sigaction(SIGCHLD, &action, &old_child_);
    sigset_t blocked;
    sigemptyset(&blocked);
    for (const int signal : {SIGINT, SIGTERM, SIGCHLD}) sigaddset(&blocked, signal);
    ::sigprocmask(SIG_BLOCK, &blocked, &original_);
  }
  ChildOrStop(const ChildOrStop&) = delete;
  ChildOrStop& operator=(const ChildOrStop&) = delete;
  ChildOrStop(ChildOrStop&&) = delete;
  ChildOrStop& operator=(ChildOrStop&&) = delete;
  ~ChildOrStop() {
    ::sigprocmask(SIG_SETMASK, &original_, nullptr);
    ::sigaction(SIGCHLD, &old_child_, nullptr);
  }

  /// A worker's pid and status, or 0 once `stopping()` holds.
  template <typename Stopping>
  pid_t wait(int& status, const Stopping& stopping) const {
    for (;;) {
      const pid_t pid = ::waitpid(-1, &status, WNOHANG);
      if (pid != 0) return pid;
      if (stopping()) return 0;
      // sigsuspend with a bound: returns after any handler ran (a worker ended, a stop signal), or
      // after a second should another thread of the process have taken the SIGCHLD.
      const timespec bound{1, 0};
      ::ppoll(nullptr, 0, &bound, &original_);
    }
  }
  /// What a forked worker restores: the signal mask and SIGCHLD's action of before.
  void restore_in_child() const {
    ::sigaction(SIGCHLD, &old_child_, nullptr);
    ::sigprocmask(SIG_SETMASK, &original_, nullptr);
  }

 private:
  struct sigaction old_child_ {};
  sigset_t original_{};
};

// The child side: never returns.
[[noreturn]] void worker_main(const Sweep& sweep, const SweepDir& dir, std::size_t index, pid_t parent, int fd,
                              const ChildOrStop& waiter) {
  // Die with the sweep process, so that a killed sweep leaves no run being written behind it
  // (a rerun would otherwise race it for the same folder).
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (::getppid() != parent) ::_exit(1);
  // The sweep's stop handler is not the worker's: a stop signal ends the attempt at once (a
  // rerun redoes it), unless the sweep was started with it ignored.
  for (const int signal : {SIGINT, SIGTERM}) {
    struct sigaction old {};
    ::sigaction(signal, nullptr, &old);
    if (old.sa_handler != SIG_IGN) std::signal(signal, SIG_DFL);
  }
  waiter.restore_in_child();  // only now: a stop signal before this would have met the sweep's handler
  int code = 1;
  try {
    code = execute_run(sweep, dir, index);
  } catch (const std::exception& e) {
    write_all(fd, e.what());
  } catch (...) {
    write_all(fd, "unknown exception");
  }
  ::_exit(code);  // no atexit handlers or static destructors of the sweep process
}

}  // namespace

int execute_run(const Sweep& sweep, const SweepDir& dir, std::size_t index) {
  const Run run = sweep.runs.at(index);
  const Experiment experiment = sweep.experiment(run);  // built here, in the worker: the sweep keeps none
  const auto start = Clock::now();
  RunOptions options;
  options.out_dir = dir.run_dir(run.id);
  try {
    (void)run_experiment(experiment, options);
    return 0;
  } catch (const RunError& e) {
    dir.record_failure(run.id, e.what(), std::chrono::duration<double>(Clock::now() - start).count());
    return kWorkerFailed;
  }
}

unsigned available_cpus() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (::sched_getaffinity(0, sizeof set, &set) == 0) {
    const int n = CPU_COUNT(&set);
    if (n > 0) return static_cast<unsigned>(n);
  }
  const long n = ::sysconf(_SC_NPROCESSORS_ONLN);
  return n > 0 ? static_cast<unsigned>(n) : 1U;
}

std::vector<Outcome> run_pool(const Sweep& sweep, const SweepDir& dir, const std::vector<std::size_t>& todo,
                              unsigned jobs, const std::function<void(const Outcome&)>& on_done,
                              const std::atomic<int>* stop) {
  if (jobs == 0) jobs = 1;
  const auto stopping = [stop] { return stop != nullptr && stop->load() != 0; };
  bool stopped = false;  // the running workers were told to stop
  std::vector<Outcome> outcomes;
  outcomes.reserve(todo.size());
  std::map<pid_t, Worker> running;
  std::size_t next = 0;
  const pid_t self = ::getpid();
  const ChildOrStop waiter;
  while ((next < todo.size() && !stopping()) || !running.empty()) {
    if (stopping() && !stopped) {
      for (const auto& entry : running) ::kill(entry.first, SIGTERM);
      stopped = true;
    }
    while (running.size() < jobs && next < todo.size() && !stopping()) {
      int fds[2];
      if (::pipe2(fds, O_CLOEXEC) != 0) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
      std::cout.flush();
      std::cerr.flush();
      std::fflush(nullptr);  // the child must not write the parent's buffered output again
      const pid_t pid = ::fork();
      if (pid < 0) {
        ::close(fds[0]);
        ::close(fds[1]);
        throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
      }
      if (pid == 0) {
        ::close(fds[0]);
        worker_main(sweep, dir, todo[next], self, fds[1], waiter);
      }
      ::close(fds[1]);
      running[pid] = Worker{todo[next], fds[0], Clock::now()};
      ++next;
    }
    int status = 0;
    if (running.empty()) continue;  // stopped before starting the next run
    // Once the workers were told to stop, only their ends are waited for.
    const pid_t pid = waiter.wait(status, [&] { return stopping() && !stopped; });
    if (pid == 0) continue;  // a stop request: seen at the top of the loop
    if (pid < 0) throw std::runtime_error(std::string("waitpid: ") + std::strerror(errno));
    const auto it = running.find(pid);
    if (it == running.end()) continue;  // not one of our workers
    const Worker w = it->second;
    running.erase(it);
    Outcome o;
    o.index = w.index;
    o.wall_time_s = std::chrono::duration<double>(Clock::now() - w.start).count();
    const std::string message = read_all(w.message_fd);
    ::close(w.message_fd);
    const std::string id = sweep.runs.id(w.index);
    if (WIFEXITED(status) && WEXITSTATUS(status) == 0) {
      o.kind = Outcome::Kind::Ok;
    } else if (WIFEXITED(status) && WEXITSTATUS(status) == kWorkerFailed) {
      o.kind = Outcome::Kind::Failed;
      o.message = dir.read(id).message;
    } else if (const RunRecord r = dir.read(id); r.status != RunStatus::Missing) {
      // Killed or crashed after its folder was renamed into place: the run is complete.
      o.kind = r.status == RunStatus::Ok ? Outcome::Kind::Ok : Outcome::Kind::Failed;
      o.message = r.message;
    } else if (stopped) {
      continue;  // stopped on request: not an error, and redone by a rerun
    } else {
      o.kind = Outcome::Kind::Error;
      if (WIFSIGNALED(status)) {
        o.message =
            "worker killed by signal " + std::to_string(WTERMSIG(status)) + " (" + strsignal(WTERMSIG(status)) + ")";
      } else {
        o.message = message.empty() ? "worker exited with status " + std::to_string(WEXITSTATUS(status)) : message;
      }
    }
    outcomes.push_back(o);
    if (on_done) on_done(o);
  }
  return outcomes;
}

}  // namespace polyform::sweep
