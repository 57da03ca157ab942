#include "interrupt.h"

#include <signal.h>
#include <sys/prctl.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>

#include "lgt/maps/error.h"

namespace lgt::cli {
namespace {

std::atomic<int> g_signal{0};
static_assert(std::atomic<int>::is_always_lock_free, "the handler needs a lock-free flag");
// The line written on the first signal, composed before the handlers are installed.
char g_message[160] = "";
std::size_t g_message_size = 0;

struct sigaction g_old_int, g_old_term;
bool g_int_installed = false, g_term_installed = false;
bool g_active = false;

void on_signal(int sig) {
  int expected = 0;
  if (!g_signal.compare_exchange_strong(expected, sig)) _exit(128 + sig);  // the second one
  // write() is async-signal-safe; a failed write changes nothing.
  [[maybe_unused]] const ssize_t n = ::write(STDERR_FILENO, g_message, g_message_size);
}

// Installs the handler unless the signal is ignored; returns whether it did.
bool install(int sig, struct sigaction* old) {
  struct sigaction current {};
  sigaction(sig, nullptr, &current);
  if (current.sa_handler == SIG_IGN) return false;
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;  // no SA_RESTART: a blocking wait returns EINTR and sees the flag
  return sigaction(sig, &sa, old) == 0;
}

}  // namespace

InterruptGuard::InterruptGuard(const char* command) {
  if (g_active) throw Error("InterruptGuard: only one at a time");
  g_active = true;
  g_signal.store(0);
  const int n = std::snprintf(g_message, sizeof(g_message),
                              "\n%s: interrupted: stopping and writing what is done (a second "
                              "signal exits at once)\n",
                              command);
  g_message_size =
      n > 0 ? std::min<std::size_t>(static_cast<std::size_t>(n), sizeof(g_message) - 1) : 0;
  g_int_installed = install(SIGINT, &g_old_int);
  g_term_installed = install(SIGTERM, &g_old_term);
}

InterruptGuard::~InterruptGuard() {
  if (g_int_installed) sigaction(SIGINT, &g_old_int, nullptr);
  if (g_term_installed) sigaction(SIGTERM, &g_old_term, nullptr);
  g_int_installed = g_term_installed = g_active = false;
}

const std::atomic<int>& InterruptGuard::flag() const { return g_signal; }

void stop_with_suite() {
  const char* value = std::getenv(kSuitePidVariable);
  if (value == nullptr) return;
  const pid_t suite = static_cast<pid_t>(std::atol(value));
  unsetenv(kSuitePidVariable);  // not for this process's own children
  if (suite <= 0) return;
  prctl(PR_SET_PDEATHSIG, SIGTERM);
  // The suite died before the request was made: nobody will send that SIGTERM.
  if (getppid() != suite) ::kill(getpid(), SIGTERM);
}

}  // namespace lgt::cli
