#include "app/gui/messages.h"

namespace sg {

void Messages::post(std::string text, bool error) {
  log_.push_back({std::move(text), error, 0});
  while (log_.size() > kKept) {
    log_.pop_front();
    if (dismissed_ > 0) --dismissed_;
  }
}

void Messages::tick(double dt) {
  for (Message& m : log_) m.age_s += dt;
}

std::deque<const Message*> Messages::visible() const {
  std::deque<const Message*> out;
  for (std::size_t i = dismissed_; i < log_.size(); ++i)
    if (log_[i].error || log_[i].age_s < kNoteSeconds) out.push_back(&log_[i]);
  return out;
}

void Messages::dismiss_all() {
  dismissed_ = log_.size();
}

}  // namespace sg
