// The editor's document: nothing is lost when a save fails (a read-only folder, a full disk, a
// file size limit), autosaves survive a crash and are offered back, a clean save removes them.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>

#include "app/gui/motion_document.h"
#include "keyframes/io/input_error.h"
#include "keyframes/motion_edit.h"
#include "keyframes/motion_file.h"
#include "tests/app/tmpfs_mount.h"
#include "tests/core/robot_fixture.h"

namespace sg {
namespace {

namespace fs = std::filesystem;

class MotionDocumentTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("sg_doc_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    path_ = (dir_ / "crawl.json").string();
    fs::copy_file(test::asset("assets/motions/crawl.json"), path_);
    MotionDocument::set_autosave_folder(dir_ / "cache");
  }
  void TearDown() override {
    ::chmod(dir_.c_str(), 0755);
    fs::remove_all(dir_);
  }
  static const std::vector<JointLimit>& limits() {
    static const std::vector<JointLimit> l = test::humanoid().joint_limits();
    return l;
  }

  fs::path dir_;
  std::string path_;
};

std::string slurp(const std::string& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// Every entry of a folder, so that a test can tell no temporary file was left behind.
std::vector<std::string> entries(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) names.push_back(entry.path().filename());
  std::sort(names.begin(), names.end());
  return names;
}

// The message of the std::runtime_error that save throws, "" if it did not throw.
std::string save_error(const std::function<void()>& save) {
  try {
    save();
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST_F(MotionDocumentTest, AnEditMakesItDirtyAndSavingMakesItClean) {
  MotionDocument doc = MotionDocument::open(path_, limits());
  EXPECT_FALSE(doc.dirty());
  EXPECT_EQ(doc.title(), "crawl.json");
  doc.history().perform(std::make_unique<SetAngle>(0, 0, 0.1));
  EXPECT_TRUE(doc.dirty());
  EXPECT_EQ(doc.title(), "crawl.json*");
  doc.save();
  EXPECT_FALSE(doc.dirty());
  const Motion back = load_motion(path_, limits());
  EXPECT_DOUBLE_EQ(back.keys[0].angles[0], 0.1);
}

TEST_F(MotionDocumentTest, AFailedSaveKeepsTheOldFileAndTheDocumentDirty) {
  if (::geteuid() == 0) GTEST_SKIP() << "root ignores directory permissions";
  MotionDocument doc = MotionDocument::open(path_, limits());
  const std::string before = slurp(path_);
  doc.history().perform(std::make_unique<SetAngle>(0, 0, 0.2));
  ASSERT_EQ(::chmod(dir_.c_str(), 0555), 0);  // read-only folder: no temporary file, no rename
  EXPECT_THROW(doc.save(), std::runtime_error);
  ::chmod(dir_.c_str(), 0755);
  EXPECT_TRUE(doc.dirty());
  EXPECT_DOUBLE_EQ(doc.motion().keys[0].angles[0], 0.2);
  EXPECT_EQ(slurp(path_), before);
}

using MotionDocumentDeathTest = MotionDocumentTest;

TEST_F(MotionDocumentDeathTest, ASaveBeyondTheFileSizeLimitKeepsTheOldFileAndTheEdit) {
  // A file size limit makes write() fail part-way (EFBIG), as a full disk would, whatever the
  // user's privileges. It is set in a child process so that the test runner keeps its own;
  // the child reports what it saw on stderr and exits 0 only if everything was kept.
  const std::string before = slurp(path_);
  const auto edit_and_save_under_the_limit = [&] {
    MotionDocument doc = MotionDocument::open(path_, limits());
    doc.history().perform(std::make_unique<SetAngle>(0, 0, 0.2));
    std::signal(SIGXFSZ, SIG_IGN);   // get EFBIG instead of being killed
    const rlimit limit{1024, 1024};  // crawl.json is some 9.6 kB
    setrlimit(RLIMIT_FSIZE, &limit);
    const std::string save = save_error([&] { doc.save(); });
    const std::string autosave = save_error([&] { doc.autosave(); });
    const bool kept = doc.dirty() && doc.path() == path_ && doc.motion().keys[0].angles[0] == 0.2;
    std::fprintf(stderr, "save: '%s'\nautosave: '%s'\nkept: %d\n", save.c_str(), autosave.c_str(),
                 kept);
    std::exit(save == path_ + ": cannot save: File too large" &&
                      autosave.find("File too large") != std::string::npos && kept
                  ? 0
                  : 1);
  };
  EXPECT_EXIT(edit_and_save_under_the_limit(), ::testing::ExitedWithCode(0), "");
  EXPECT_EQ(slurp(path_), before);
  EXPECT_EQ(entries(dir_), std::vector<std::string>{"crawl.json"});  // no temporary, no autosave
}

TEST_F(MotionDocumentTest, ASaveOnAFullDiskFailsWithNoSpaceAndKeepsTheOldFileAndTheEdit) {
  test::TmpfsMount disk(dir_ / "disk", 64 * 1024);
  if (!disk.ok()) GTEST_SKIP() << disk.error();
  const std::string path = (disk.folder() / "crawl.json").string();
  fs::copy_file(path_, path);
  const std::string before = slurp(path);
  MotionDocument doc = MotionDocument::open(path, limits());
  doc.history().perform(std::make_unique<SetAngle>(0, 0, 0.2));
  ASSERT_TRUE(disk.fill("filler"));

  EXPECT_EQ(save_error([&] { doc.save(); }), path + ": cannot save: No space left on device");
  EXPECT_NE(save_error([&] { doc.autosave(); }).find("No space left on device"), std::string::npos);
  EXPECT_TRUE(doc.dirty());
  EXPECT_EQ(doc.path(), path);
  EXPECT_DOUBLE_EQ(doc.motion().keys[0].angles[0], 0.2);
  EXPECT_EQ(slurp(path), before);
  EXPECT_EQ(entries(disk.folder()), (std::vector<std::string>{"crawl.json", "filler"}));

  // Once there is room again the same document saves its edit.
  fs::remove(disk.folder() / "filler");
  doc.save();
  EXPECT_FALSE(doc.dirty());
  EXPECT_DOUBLE_EQ(load_motion(path, limits()).keys[0].angles[0], 0.2);
  EXPECT_EQ(entries(disk.folder()), std::vector<std::string>{"crawl.json"});
}

TEST_F(MotionDocumentTest, ASaveOnAReadOnlyDiskFailsEvenForRootAndKeepsTheOldFileAndTheEdit) {
  // The chmod test above is skipped for root; a read-only file system stops root too.
  test::TmpfsMount disk(dir_ / "disk", 64 * 1024);
  if (!disk.ok()) GTEST_SKIP() << disk.error();
  const std::string path = (disk.folder() / "crawl.json").string();
  fs::copy_file(path_, path);
  const std::string before = slurp(path);
  MotionDocument doc = MotionDocument::open(path, limits());
  doc.history().perform(std::make_unique<SetAngle>(0, 0, 0.2));
  if (!disk.make_read_only()) GTEST_SKIP() << disk.error();

  EXPECT_EQ(save_error([&] { doc.save(); }), path + ": cannot save: Read-only file system");
  const std::string other = (disk.folder() / "other.json").string();
  EXPECT_EQ(save_error([&] { doc.save_as(other); }),
            other + ": cannot save: Read-only file system");
  EXPECT_NE(save_error([&] { doc.autosave(); }).find("Read-only file system"), std::string::npos);
  EXPECT_TRUE(doc.dirty());
  EXPECT_EQ(doc.path(), path);
  EXPECT_DOUBLE_EQ(doc.motion().keys[0].angles[0], 0.2);
  EXPECT_EQ(slurp(path), before);
  EXPECT_EQ(entries(disk.folder()), std::vector<std::string>{"crawl.json"});

  // Save As onto a writable disk keeps the edit.
  const std::string elsewhere = (dir_ / "elsewhere.json").string();
  doc.save_as(elsewhere);
  EXPECT_FALSE(doc.dirty());
  EXPECT_DOUBLE_EQ(load_motion(elsewhere, limits()).keys[0].angles[0], 0.2);
}

TEST_F(MotionDocumentTest, SavingIntoAFolderThatIsNotThereChangesNothing) {
  // Works as root too (the read-only folder above does not stop root).
  MotionDocument doc = MotionDocument::open(path_, limits());
  const std::string before = slurp(path_);
  doc.history().perform(std::make_unique<SetAngle>(0, 0, 0.2));
  EXPECT_THROW(doc.save_as((dir_ / "missing" / "x.json").string()), std::runtime_error);
  EXPECT_EQ(doc.path(), path_);
  EXPECT_TRUE(doc.dirty());
  EXPECT_EQ(slurp(path_), before);
  EXPECT_FALSE(fs::exists(dir_ / "missing"));
}

TEST_F(MotionDocumentTest, AutosaveIsWrittenBesideTheDocumentAndOfferedBack) {
  {
    MotionDocument doc = MotionDocument::open(path_, limits());
    EXPECT_FALSE(doc.autosave());  // nothing to save
    doc.history().perform(std::make_unique<SetAngle>(1, 0, 0.3));
    EXPECT_TRUE(doc.autosave());
    EXPECT_FALSE(doc.autosave());  // unchanged since
    EXPECT_EQ(doc.autosave_path(), (dir_ / ".crawl.json.autosave.json").string());
    EXPECT_TRUE(fs::exists(doc.autosave_path()));
    // The process dies here without saving.
  }
  const auto found = MotionDocument::recoverable_autosave(path_);
  ASSERT_TRUE(found.has_value());
  MotionDocument recovered = MotionDocument::recover(path_, limits());
  EXPECT_TRUE(recovered.dirty());
  EXPECT_DOUBLE_EQ(recovered.motion().keys[1].angles[0], 0.3);
  EXPECT_EQ(recovered.path(), path_);
  // Undo goes back to the file's version; saving keeps the recovered edit and removes the
  // autosave.
  recovered.save();
  EXPECT_FALSE(fs::exists(autosave_path_for(path_)));
  EXPECT_FALSE(MotionDocument::recoverable_autosave(path_).has_value());
  EXPECT_DOUBLE_EQ(load_motion(path_, limits()).keys[1].angles[0], 0.3);
}

TEST_F(MotionDocumentTest, AnAutosaveOlderThanTheDocumentIsNotOffered) {
  MotionDocument doc = MotionDocument::open(path_, limits());
  doc.history().perform(std::make_unique<SetAngle>(1, 0, 0.3));
  doc.autosave();
  // The document is saved later by something else.
  fs::last_write_time(path_, fs::last_write_time(doc.autosave_path()) + std::chrono::seconds(5));
  EXPECT_FALSE(MotionDocument::recoverable_autosave(path_).has_value());
}

TEST_F(MotionDocumentTest, OpeningABadFileThrowsAndChangesNothing) {
  const std::string bad = (dir_ / "bad.json").string();
  std::ofstream(bad) << "{\"format\": \"sensegraph-motion\", \"version\": 1,\n \"keys\": 3}\n";
  MotionDocument doc = MotionDocument::open(path_, limits());
  doc.history().perform(std::make_unique<SetAngle>(0, 0, 0.4));
  try {
    doc = MotionDocument::open(bad, limits());
    FAIL() << "a bad file opened";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), bad);
    EXPECT_GT(e.line(), 0);
  }
  EXPECT_EQ(doc.path(), path_);
  EXPECT_TRUE(doc.dirty());
  EXPECT_DOUBLE_EQ(doc.motion().keys[0].angles[0], 0.4);
}

TEST_F(MotionDocumentTest, ANewDocumentAutosavesIntoTheCacheFolder) {
  MotionDocument doc(load_motion(path_, limits()), limits());
  EXPECT_THROW(doc.save(), std::runtime_error);  // no file yet
  doc.history().perform(std::make_unique<SetAngle>(0, 0, 0.1));
  EXPECT_TRUE(doc.autosave());
  EXPECT_EQ(fs::path(doc.autosave_path()).parent_path(), dir_ / "cache");
  const std::string target = (dir_ / "copy.json").string();
  doc.save_as(target);
  EXPECT_EQ(doc.path(), target);
  EXPECT_FALSE(doc.dirty());
}

TEST_F(MotionDocumentTest, AWebotsMotionIsImportedAsANewDirtyDocumentThatAutosaves) {
  const std::string webots = (dir_ / "wave.motion").string();
  std::ofstream(webots) << "#WEBOTS_MOTION,V1.0,l_knee_pitch\n00:00:000,P1,0.5\n00:01:000,P2,1\n";
  std::vector<std::string> unkeyed;
  MotionDocument doc = MotionDocument::import(webots, limits(), &unkeyed);
  EXPECT_EQ(doc.path(), "");  // Save asks where its JSON goes; wave.motion is never overwritten
  EXPECT_TRUE(doc.dirty());
  EXPECT_EQ(doc.motion().name, "wave");
  EXPECT_EQ(doc.motion().keys.size(), 2u);
  EXPECT_EQ(unkeyed.size(), limits().size() - 1);
  EXPECT_TRUE(doc.autosave());
  EXPECT_EQ(load_motion(doc.autosave_path(), limits()).keys.size(), 2u);
  EXPECT_EQ(doc.autosave_path(), (dir_ / "cache" / "new-wave.autosave.json").string());
  const std::string json = (dir_ / "wave.json").string();
  doc.save_as(json);
  EXPECT_FALSE(doc.dirty());
  EXPECT_EQ(load_motion(json, limits()).name, "wave");
  EXPECT_EQ(slurp(webots).rfind("#WEBOTS_MOTION", 0), 0u);
}

TEST_F(MotionDocumentTest, ABadImportThrowsWithItsLine) {
  const std::string csv = (dir_ / "bad.csv").string();
  std::ofstream(csv) << "time_s,l_knee_pitch\n0,10\n0,20\n";
  try {
    MotionDocument::import(csv, limits());
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 3);
  }
}

}  // namespace
}  // namespace sg
