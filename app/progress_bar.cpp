#include "app/progress_bar.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace sg {

ProgressBar::ProgressBar(std::string label)
    : label_(std::move(label)), enabled_(isatty(STDERR_FILENO) == 1) {}

ProgressBar::~ProgressBar() {
  finish();
}

void ProgressBar::update(double fraction) {
  if (!enabled_) return;
  const int percent = std::clamp(static_cast<int>(fraction * 100.0), 0, 100);
  if (percent == last_percent_) return;
  last_percent_ = percent;
  const int width = 40, filled = percent * width / 100;
  std::fprintf(stderr, "\r%s [%.*s%*s] %3d%%", label_.c_str(), filled,
               "########################################", width - filled, "", percent);
  std::fflush(stderr);
}

void ProgressBar::finish() {
  if (enabled_ && last_percent_ >= 0) std::fprintf(stderr, "\n");
  last_percent_ = -1;
  enabled_ = false;
}

void StageProgress::update(const std::string& stage, int done, int total) {
  if (stage != stage_ || !bar_) {
    if (bar_) bar_->finish();
    stage_ = stage;
    bar_ = std::make_unique<ProgressBar>(command_ + ": " + stage);
  }
  bar_->update(total > 0 ? static_cast<double>(done) / total : 1.0);
}

void StageProgress::finish() {
  if (bar_) bar_->finish();
  bar_.reset();
}

}  // namespace sg
