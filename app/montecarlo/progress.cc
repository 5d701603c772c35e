#include "app/montecarlo/progress.h"

#include <cmath>

namespace lander::montecarlo {

std::string FormatDuration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  const long s = std::lround(seconds);
  char text[32];
  if (s < 60) {
    std::snprintf(text, sizeof(text), "%lds", s);
  } else if (s < 3600) {
    std::snprintf(text, sizeof(text), "%ldm%02lds", s / 60, s % 60);
  } else {
    std::snprintf(text, sizeof(text), "%ldh%02ldm", s / 3600, (s % 3600) / 60);
  }
  return text;
}

Progress::Progress(int total, int done, int successes, int errors, bool bar, std::FILE* out)
    : total_(total), done_(done), successes_(successes), errors_(errors), bar_(bar), out_(out) {}

std::string Progress::Eta() const {
  if (session_done_ == 0) return "?";
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  return FormatDuration(elapsed / session_done_ * (total_ - done_));
}

void Progress::Finished(bool success, bool error, const std::string& what) {
  ++done_;
  ++session_done_;
  successes_ += success;
  errors_ += error;
  const double rate = 100.0 * successes_ / done_;
  if (bar_) {
    constexpr int kWidth = 30;
    const int filled = total_ > 0 ? kWidth * done_ / total_ : kWidth;
    const std::string bar = std::string(filled, '#') + std::string(kWidth - filled, '-');
    std::fprintf(out_, "\r[%s] %d/%d  success %.1f%% (%d/%d)  errors %d  ETA %s   ", bar.c_str(),
                 done_, total_, rate, successes_, done_, errors_, Eta().c_str());
  } else {
    std::fprintf(out_, "lander mc: %d/%d %s | success %d/%d (%.1f%%), errors %d, ETA %s\n", done_,
                 total_, what.c_str(), successes_, done_, rate, errors_, Eta().c_str());
  }
  std::fflush(out_);
}

void Progress::Close() {
  if (bar_ && session_done_ > 0) std::fprintf(out_, "\n");
  std::fflush(out_);
}

}  // namespace lander::montecarlo
