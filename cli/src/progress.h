// A one-line progress display on stderr: redrawn in place on a terminal, a plain line
// every few seconds otherwise (CI logs).
#pragma once

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <string>

namespace lgt::cli {

class Progress {
 public:
  explicit Progress(bool enabled) : enabled_(enabled), tty_(::isatty(STDERR_FILENO) != 0) {}
  // fraction in [0, 1] or < 0 when unknown; text follows the bar.
  void update(double fraction, const std::string& text) {
    if (!enabled_) return;
    const auto now = std::chrono::steady_clock::now();
    const double since = std::chrono::duration<double>(now - last_).count();
    if (!tty_ && since < 5.0) return;
    if (tty_ && since < 0.1) return;
    last_ = now;
    std::string bar;
    if (fraction >= 0.0) {
      const int width = 24;
      const int filled = static_cast<int>(fraction * width + 0.5);
      bar = "[" + std::string(filled, '#') + std::string(width - filled, '.') + "] ";
      char pct[16];
      std::snprintf(pct, sizeof(pct), "%3.0f%% ", fraction * 100.0);
      bar += pct;
    }
    if (tty_) {
      std::fprintf(stderr, "\r%s%s\033[K", bar.c_str(), text.c_str());
    } else {
      std::fprintf(stderr, "%s%s\n", bar.c_str(), text.c_str());
    }
    std::fflush(stderr);
    drawn_ = true;
  }
  void done() {
    if (enabled_ && tty_ && drawn_) std::fprintf(stderr, "\n");
    drawn_ = false;
  }

 private:
  bool enabled_, tty_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point last_{};
};

}  // namespace lgt::cli
