#include "stop_signals.hpp"

#include <signal.h>

namespace polyform::cli {
namespace {

std::atomic<int> g_stop{0};

extern "C" void on_stop(int signal) {
  g_stop.store(signal);
  struct sigaction dfl {};
  dfl.sa_handler = SIG_DFL;
  ::sigaction(signal, &dfl, nullptr);  // the second one kills
}

}  // namespace

std::atomic<int>& stop_signal() { return g_stop; }

void catch_stop_signals(Interrupted calls) {
  for (const int signal : {SIGINT, SIGTERM}) {
    struct sigaction old {};
    ::sigaction(signal, nullptr, &old);
    if (old.sa_handler == SIG_IGN) continue;
    struct sigaction action {};
    action.sa_handler = on_stop;
    sigemptyset(&action.sa_mask);
    action.sa_flags = calls == Interrupted::Restart ? SA_RESTART : 0;
    ::sigaction(signal, &action, nullptr);
  }
}

}  // namespace polyform::cli
