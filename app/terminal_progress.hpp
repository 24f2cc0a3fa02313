#pragma once
// One progress line on stderr, rewritten in place ("\r"), only when stderr is a terminal: logs,
// pipes and CI get the results alone. At most five updates a second; the time left is that of
// the current stage, from its own rate so far.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <string>
#include <string_view>

namespace shellfrag::app {

class TerminalProgress {
 public:
  explicit TerminalProgress(std::string what) : what_(std::move(what)), shown_(::isatty(STDERR_FILENO) != 0) {}
  TerminalProgress(const TerminalProgress&) = delete;
  TerminalProgress& operator=(const TerminalProgress&) = delete;
  ~TerminalProgress() { finish(); }

  // `fraction` of `stage` done, in [0, 1]; `detail` (may be empty) follows the time left.
  void update(std::string_view stage, double fraction, std::string_view detail = {}) {
    if (!shown_) return;
    const auto now = Clock::now();
    if (stage != stage_) {
      stage_ = std::string(stage);
      stage_start_ = now;
    } else if (now - last_ < std::chrono::milliseconds(200) && fraction < 1) {
      return;
    }
    last_ = now;
    const double elapsed = std::chrono::duration<double>(now - stage_start_).count();
    std::string eta;
    if (fraction > 0.02 && fraction < 1)
      eta = "  ETA " + std::to_string(static_cast<long>(elapsed * (1 - fraction) / fraction + 0.5)) + " s";
    const std::string tail = detail.empty() ? std::string() : "  " + std::string(detail);
    std::fprintf(stderr, "\r%s: %s %3.0f%%%s%s\033[K", what_.c_str(), stage_.c_str(), 100 * fraction, eta.c_str(),
                 tail.c_str());
    std::fflush(stderr);
    printed_ = true;
  }

  // Clears the line (once), so that the results print on a clean one.
  void finish() {
    if (printed_) std::fputs("\r\033[K", stderr);
    printed_ = false;
  }

 private:
  using Clock = std::chrono::steady_clock;
  std::string what_, stage_;
  bool shown_, printed_ = false;
  Clock::time_point stage_start_{}, last_{};
};

}  // namespace shellfrag::app
