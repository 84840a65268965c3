#pragma once
/// A progress line on stderr for long work: rewritten in place on a terminal, one line every few
/// seconds otherwise; silent for work that ends within the first second.

#include <chrono>
#include <cstdio>
#include <string>
#include <unistd.h>

namespace cmcl::apps {

class Progress {
 public:
  explicit Progress(std::string label) : label_(std::move(label)), start_(Clock::now()), last_(start_), tty_(isatty(2) != 0) {}
  ~Progress() { finish(); }

  /// Reports `done` of `total` units; `detail` is appended ("sim 12.0 s").
  void update(double done, double total, const std::string& detail = "") {
    const auto now = Clock::now();
    const double since_start = seconds(now - start_);
    if (since_start < 1.0 || seconds(now - last_) < (tty_ ? 0.2 : 5.0)) return;
    last_ = now;
    const double fraction = total > 0 ? done / total : 0.0;
    const double eta = fraction > 0 ? since_start * (1.0 - fraction) / fraction : 0.0;
    std::fprintf(stderr, "%s%s %5.1f%% %s elapsed %.0f s, eta %.0f s%s", tty_ ? "\r" : "", label_.c_str(), 100.0 * fraction, detail.c_str(),
                 since_start, eta, tty_ ? "   " : "\n");
    shown_ = true;
  }
  /// Ends the line (only when something was shown).
  void finish() {
    if (shown_ && tty_) std::fputc('\n', stderr);
    shown_ = false;
  }
  /// Seconds since construction.
  double elapsed_s() const { return seconds(Clock::now() - start_); }

 private:
  using Clock = std::chrono::steady_clock;
  static double seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }
  std::string label_;
  Clock::time_point start_;
  Clock::time_point last_;
  bool tty_;
  bool shown_ = false;
};

}  // namespace cmcl::apps
