// The editor's document: nothing is lost when a save fails, autosaves survive a crash and
// are offered back, a clean save removes them.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "app/gui/motion_document.h"
#include "keyframes/input_error.h"
#include "keyframes/motion_edit.h"
#include "keyframes/motion_file.h"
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

}  // namespace
}  // namespace sg
