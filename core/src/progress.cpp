#include "lgt/core/progress.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>

namespace lgt::core {

Progress::Progress(bool enabled) : Progress(enabled, stderr, ::isatty(STDERR_FILENO) != 0) {}

Progress::Progress(bool enabled, std::FILE* out, bool tty, double line_every_s)
    : enabled_(enabled), tty_(tty), out_(out), line_every_s_(line_every_s) {}

void Progress::update(double fraction, const std::string& text) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  const double since = std::chrono::duration<double>(now - last_).count();
  if (drawn_ && !tty_ && since < line_every_s_) return;
  if (drawn_ && tty_ && since < 0.1) return;
  last_ = now;
  std::string bar;
  if (fraction >= 0.0) {
    const int width = 24;
    const int filled = static_cast<int>(std::lround(std::min(1.0, fraction) * width));
    bar = "[" + std::string(filled, '#') + std::string(width - filled, '.') + "] ";
    char pct[16];
    std::snprintf(pct, sizeof(pct), "%3.0f%% ", std::min(1.0, fraction) * 100.0);
    bar += pct;
  }
  if (tty_) {
    std::fprintf(out_, "\r%s%s\033[K", bar.c_str(), text.c_str());
  } else {
    std::fprintf(out_, "%s%s\n", bar.c_str(), text.c_str());
  }
  std::fflush(out_);
  drawn_ = true;
}

void Progress::done() {
  if (enabled_ && tty_ && drawn_) std::fprintf(out_, "\n");
  drawn_ = false;
}

}  // namespace lgt::core
