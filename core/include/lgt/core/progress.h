// A one-line progress display: redrawn in place on a terminal, a plain line every few
// seconds otherwise (CI logs).
#pragma once

#include <chrono>
#include <cstdio>
#include <string>

namespace lgt::core {

class Progress {
 public:
  // Draws on stderr, in place when stderr is a terminal.
  explicit Progress(bool enabled);
  // Draws on `out`; `tty` says whether to redraw in place (at most every 0.1 s) or to
  // print a line at most every `line_every_s` seconds (the first update always prints).
  Progress(bool enabled, std::FILE* out, bool tty, double line_every_s = 5.0);
  // fraction in [0, 1] or < 0 when unknown; text follows the bar.
  void update(double fraction, const std::string& text);
  // Ends an in-place line with a newline (nothing when nothing was drawn).
  void done();

 private:
  bool enabled_, tty_;
  std::FILE* out_;
  double line_every_s_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point last_{};
};

}  // namespace lgt::core
