// A progress bar on stderr for long runs — drawn only when stderr is a terminal, so logs and
// CI output stay clean.
#pragma once

#include <memory>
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

// One bar per stage of an experiment's jobs ("paper: runs", "sweep: replays"): a new bar when
// the stage changes. update() is what run_job_stages' progress callback calls.
class StageProgress {
 public:
  explicit StageProgress(std::string command) : command_(std::move(command)) {}
  void update(const std::string& stage, int done, int total);
  void finish();

 private:
  std::string command_, stage_;
  std::unique_ptr<ProgressBar> bar_;
};

}  // namespace sg
