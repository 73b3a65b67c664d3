#include "core/interrupt.h"

#include <pthread.h>
#include <unistd.h>

#include <csignal>
#include <ctime>
#include <thread>

#include "core/atomic_file.h"

namespace tl {
namespace {

// How long polled work has to unwind by itself before the signal thread ends the process.
constexpr int kGraceMilliseconds = 1500;

std::atomic<bool> g_interrupted{false};
std::atomic<int> g_signal{0};

[[noreturn]] void remove_temporaries_and_exit(int sig) {
  remove_temporaries_for_exit();
  static const char kMessage[] =
      "tensorloom: interrupted; no output was written (earlier files are unchanged)\n";
  (void)!::write(STDERR_FILENO, kMessage, sizeof kMessage - 1);
  ::_exit(128 + sig);
}

// The signal thread: the first signal sets the flag; polled work then unwinds and main exits.
// If the process is still here after the grace period, or a second signal comes, it ends it.
void take_signals(sigset_t set) {
  int sig = 0;
  while (sigwait(&set, &sig) != 0) {
  }
  g_signal.store(sig);
  g_interrupted.store(true, std::memory_order_relaxed);
  timespec step{0, 50'000'000};
  for (int waited = 0; waited < kGraceMilliseconds; waited += 50) {
    const int second = sigtimedwait(&set, nullptr, &step);
    if (second > 0) break;
  }
  remove_temporaries_and_exit(sig);
}

}  // namespace

std::atomic<bool>& interrupt_flag() {
  return g_interrupted;
}

int interrupt_exit_status() {
  const int sig = g_signal.load();
  return 128 + (sig ? sig : SIGINT);
}

void install_interrupt_handlers() {
  std::signal(SIGXFSZ, SIG_IGN);
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  if (pthread_sigmask(SIG_BLOCK, &set, nullptr) != 0) return;  // then the default action
  std::thread(take_signals, set).detach();
}

}  // namespace tl
