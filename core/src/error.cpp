#include "lgt/core/error.h"

#include <csignal>
#include <cstdio>

namespace lgt {

const char* signal_name(int signal) {
  if (signal == SIGINT) return "SIGINT";
  if (signal == SIGTERM) return "SIGTERM";
  static thread_local char buf[16];
  std::snprintf(buf, sizeof(buf), "signal %d", signal % 100);
  return buf;
}

}  // namespace lgt
