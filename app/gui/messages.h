// The app's messages to the user: what an action did or why it failed ("crawl.json:12: ...").
// Errors stay until dismissed; notes fade after a few seconds.
#pragma once

#include <deque>
#include <string>

namespace sg {

struct Message {
  std::string text;
  bool error = false;
  double age_s = 0;
};

class Messages {
 public:
  static constexpr double kNoteSeconds = 6;
  static constexpr std::size_t kKept = 50;

  void post(std::string text, bool error);
  // Ages the messages by dt seconds.
  void tick(double dt);
  // The messages to show now: every undismissed error and the notes younger than
  // kNoteSeconds, oldest first.
  std::deque<const Message*> visible() const;
  void dismiss_all();
  const std::deque<Message>& log() const { return log_; }

 private:
  std::deque<Message> log_;    // newest last
  std::size_t dismissed_ = 0;  // messages before this index are dismissed
};

}  // namespace sg
