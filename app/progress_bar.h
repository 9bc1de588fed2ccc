// A progress bar on stderr for long runs — drawn only when stderr is a terminal, so logs and
// CI output stay clean.
#pragma once

#include <string>

namespace sg {

class ProgressBar {
 public:
  explicit ProgressBar(std::string label);
  ~ProgressBar();
  void update(double fraction);  // 0..1; redraws at most every 1 %
  void finish();

 private:
  std::string label_;
  bool enabled_;
  int last_percent_ = -1;
};

}  // namespace sg
