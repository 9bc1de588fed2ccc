// `sensegraph gui` killed in the middle of an edit session. SIGKILL runs no handler and no
// destructor, which is how a crash or a power cut looks to the files: the document must be
// untouched, the autosave must hold the last edit, and the next session must offer it back
// and save it.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "keyframes/angle_units.h"
#include "keyframes/io/input_error.h"
#include "keyframes/motion_file.h"
#include "tests/core/robot_fixture.h"
#include "tests/render/figure_fixtures.h"

namespace sg {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using test::TempDir;

// How long to wait for the app before calling it stuck: generous for ASan on a shared 2-core
// machine. It bounds a hang; nothing asserts how fast the app is.
constexpr std::chrono::seconds kPatience(120);

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// The app as a child process, its stdout and stderr in one log file. It dies with the test
// runner (PR_SET_PDEATHSIG), so a session told to idle for minutes never outlives a failure.
class GuiProcess {
 public:
  GuiProcess(const std::vector<std::string>& args, std::string log) : log_(std::move(log)) {
    std::vector<std::string> words{SG_SENSEGRAPH_EXE};
    words.insert(words.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (std::string& w : words) argv.push_back(w.data());
    argv.push_back(nullptr);
    pid_ = ::fork();
    if (pid_ == 0) {
      ::prctl(PR_SET_PDEATHSIG, SIGKILL);
      const int fd = ::open(log_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (fd >= 0) {
        ::dup2(fd, 1);
        ::dup2(fd, 2);
      }
      ::execv(argv[0], argv.data());
      ::_exit(127);
    }
  }
  GuiProcess(const GuiProcess&) = delete;
  GuiProcess& operator=(const GuiProcess&) = delete;
  ~GuiProcess() {
    if (running()) kill_and_wait();
  }

  bool started() const { return pid_ > 0; }
  // False once it has ended (and been reaped); status() is then its wait status.
  bool running() {
    if (pid_ <= 0 || reaped_) return false;
    reaped_ = ::waitpid(pid_, &status_, WNOHANG) == pid_;
    return !reaped_;
  }
  int kill_and_wait() {
    ::kill(pid_, SIGKILL);
    ::waitpid(pid_, &status_, 0);
    reaped_ = true;
    return status_;
  }
  // Waits for it to end by itself; kills it after kPatience. Returns the exit code, -1 if it
  // did not exit normally.
  int wait() {
    const auto deadline = Clock::now() + kPatience;
    while (running() && Clock::now() < deadline)
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    if (!reaped_) kill_and_wait();
    return WIFEXITED(status_) ? WEXITSTATUS(status_) : -1;
  }
  int status() const { return status_; }
  std::string log() const { return slurp(log_); }

 private:
  std::string log_;
  pid_t pid_ = -1;
  int status_ = 0;
  bool reaped_ = false;
};

double angle_deg(const Motion& m, std::size_t key, const std::string& joint) {
  return radians_to_degrees(m.keys[key].angles[static_cast<std::size_t>(m.joint_index(joint))]);
}

// The three edits of the session, on different keys and joints: key, joint, degrees.
struct Edit {
  std::size_t key;
  const char* joint;
  double degrees;
};
constexpr Edit kEdits[] = {
    {3, "l_shoulder_pitch", -60}, {7, "r_elbow_pitch", -40}, {10, "l_knee_pitch", 80}};

bool holds(const Motion& m, const Edit& e) {
  return std::abs(angle_deg(m, e.key, e.joint) - e.degrees) < 1e-9;
}

bool has_temporary(const fs::path& dir) {
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.path().filename().string().find(".tmp-") != std::string::npos) return true;
  return false;
}

TEST(GuiCrashRecovery, AKilledEditSessionLosesNoEditAndTheNextSessionRecoversThem) {
  TempDir dir("gui_crash");
  const std::string doc = dir / "crawl.json";
  fs::copy_file(test::asset("assets/motions/crawl.json"), doc);
  const std::string original = slurp(doc);
  const std::string autosave = dir / ".crawl.json.autosave.json";
  const auto& limits = test::humanoid().joint_limits();

  // Each edit is followed by idle time in which the autosave (every 0.3 s of real time here)
  // catches up, as when a user pauses; after the last one the session idles until killed.
  std::string script = "load " + doc + "\n";
  for (const Edit& e : kEdits)
    script += std::string("select ") + e.joint + " " + std::to_string(e.key) + "\nset " + e.joint +
              " " + std::to_string(e.degrees) + "\nsleep 1\n";
  script += "sleep 600\n";
  std::ofstream(dir / "edit.txt") << script;
  GuiProcess session({"gui", "--headless", "--size", "640x480", "--autosave-seconds", "0.3",
                      "--script", dir / "edit.txt"},
                     dir / "edit.log");
  ASSERT_TRUE(session.started());

  // Written atomically, the autosave is a whole motion whenever it is there; wait until it
  // holds the last edit.
  bool last_edit_saved = false;
  const auto deadline = Clock::now() + kPatience;
  while (!last_edit_saved && Clock::now() < deadline) {
    ASSERT_TRUE(session.running()) << "the session ended before it was killed:\n" << session.log();
    if (fs::exists(autosave)) {
      try {
        last_edit_saved = holds(load_motion(autosave, limits), kEdits[2]);
      } catch (const InputError& e) {
        FAIL() << "a half-written autosave: " << e.what();
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ASSERT_TRUE(last_edit_saved) << "no autosave with the last edit:\n" << session.log();

  const int status = session.kill_and_wait();
  ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << session.log();
  EXPECT_EQ(slurp(doc), original);  // never saved: the file is as it was, byte for byte
  const Motion autosaved = load_motion(autosave, limits);
  for (const Edit& e : kEdits) EXPECT_TRUE(holds(autosaved, e)) << e.joint;
  EXPECT_FALSE(has_temporary(dir.path()));

  // The next session finds the autosave newer than the file and offers it (`recover` accepts
  // the offer, and fails without one); saving writes the edits into the file.
  std::ofstream(dir / "recover.txt") << "load " << doc << "\nrecover\nsave\n";
  GuiProcess next({"gui", "--headless", "--size", "640x480", "--script", dir / "recover.txt"},
                  dir / "recover.log");
  ASSERT_EQ(next.wait(), 0) << next.log();
  const Motion saved = load_motion(doc, limits);
  for (const Edit& e : kEdits) EXPECT_TRUE(holds(saved, e)) << e.joint;
  EXPECT_EQ(saved, autosaved);
  EXPECT_FALSE(fs::exists(autosave));  // a clean save removes it
  EXPECT_FALSE(has_temporary(dir.path()));
}

}  // namespace
}  // namespace sg
