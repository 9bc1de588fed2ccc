// The transport's Space: a play just asked for counts as running before the simulation thread
// has taken it, so a second press in the same frame pauses it instead of starting another.
#include <gtest/gtest.h>

#include "tests/app/headless_app.h"

namespace sg {
namespace {

TEST(GuiTransport, TwoSpacesInOneFramePauseThePlayTheFirstStarted) {
  test::HeadlessApp h(640, 400);
  h.app.experiment.play_seconds = 3600;  // still running when the frames below look
  h.frame();
  const std::uint64_t jobs_before = h.app.experiment.view().job_id;
  h.app.toggle_pause();                        // starts the play
  EXPECT_TRUE(h.app.experiment.job_active());  // at once, before any sync
  h.app.toggle_pause();                        // the same frame: pauses it
  for (int i = 0; i < 3; ++i) h.frame();
  const SimView& v = h.app.experiment.view();
  EXPECT_EQ(v.job_id, jobs_before + 1) << "a second play was started";
  EXPECT_EQ(v.job, SimJobKind::Play);
  EXPECT_TRUE(v.running);
  EXPECT_TRUE(v.paused);
  h.app.toggle_pause();  // resumes the same job
  h.frame();
  EXPECT_EQ(h.app.experiment.view().job_id, jobs_before + 1);
  EXPECT_FALSE(h.app.experiment.view().paused);
  h.app.experiment.stop();
}

}  // namespace
}  // namespace sg
