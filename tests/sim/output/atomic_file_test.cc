#include "sim/output/atomic_file.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <csignal>
#include <fstream>
#include <sstream>
#include <string>

namespace dve {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

fs::path Fresh(const std::string& name) {
  const fs::path path = ::testing::TempDir() + name;
  fs::remove_all(path);
  fs::remove_all(fs::path(path.string() + ".partial"));
  return path;
}

std::string ReadFile(const fs::path& path) {
  std::ifstream file(path, std::ios::binary);
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

// A file-size limit for this process while it lives, with SIGXFSZ ignored as `dve` does, so a
// write past it fails with EFBIG (as a full disk fails with ENOSPC).
class FileSizeLimit {
 public:
  explicit FileSizeLimit(rlim_t bytes) {
    getrlimit(RLIMIT_FSIZE, &saved_);
    rlimit limit = saved_;
    limit.rlim_cur = bytes;
    setrlimit(RLIMIT_FSIZE, &limit);
    saved_handler_ = std::signal(SIGXFSZ, SIG_IGN);
  }
  ~FileSizeLimit() {
    setrlimit(RLIMIT_FSIZE, &saved_);
    std::signal(SIGXFSZ, saved_handler_);
  }

 private:
  rlimit saved_{};
  void (*saved_handler_)(int) = SIG_DFL;
};

TEST(AtomicFileTest, PartialPathKeepsTheExtension) {
  EXPECT_EQ(PartialPath("run/top_view.png"), fs::path("run/top_view.partial.png"));
  EXPECT_EQ(PartialPath("run/notes"), fs::path("run/notes.partial"));
}

TEST(AtomicFileTest, WritesAndReplacesAFileWhole) {
  const fs::path path = Fresh("atomic_file.json");
  WriteFileAtomically(path, "{\"a\": 1}\n");
  WriteFileAtomically(path, "{\"a\": 2}\n");
  EXPECT_EQ(ReadFile(path), "{\"a\": 2}\n");
  EXPECT_FALSE(fs::exists(PartialPath(path)));
}

TEST(AtomicFileTest, AWriteThatDoesNotFitLeavesThePreviousFileAndNoPartial) {
  const fs::path path = Fresh("atomic_file_limit.txt");
  WriteFileAtomically(path, "previous result\n");
  {
    const FileSizeLimit limit(4096);
    EXPECT_THAT([&] { WriteFileAtomically(path, std::string(100000, 'x')); },
                ThrowsMessage<std::runtime_error>(
                    HasSubstr("cannot write '" + path.string() + "': File too large")));
  }
  EXPECT_EQ(ReadFile(path), "previous result\n");
  EXPECT_FALSE(fs::exists(PartialPath(path)));
}

TEST(AtomicFileTest, StagedDirectoryAppearsOnlyWhenCommitted) {
  const fs::path path = Fresh("staged_run");
  {
    StagedDirectory run(path, "report.json");
    EXPECT_EQ(run.staging(), fs::path(path.string() + ".partial"));
    WriteFileAtomically(run.staging() / "report.json", "{}\n");
    EXPECT_FALSE(fs::exists(path));
  }  // not committed: a failed run leaves nothing
  EXPECT_FALSE(fs::exists(path));
  EXPECT_FALSE(fs::exists(path.string() + ".partial"));

  StagedDirectory run(path, "report.json");
  WriteFileAtomically(run.staging() / "report.json", "{\"run\": 1}\n");
  run.Commit();
  EXPECT_EQ(ReadFile(path / "report.json"), "{\"run\": 1}\n");
  EXPECT_FALSE(fs::exists(run.staging()));
}

TEST(AtomicFileTest, StagedDirectoryReplacesAPreviousResult) {
  const fs::path path = Fresh("staged_replace");
  for (const char* content : {"old", "new"}) {
    StagedDirectory run(path, "report.json");
    WriteFileAtomically(run.staging() / "report.json", content);
    if (std::string(content) == "old") WriteFileAtomically(run.staging() / "only_old.csv", "1");
    run.Commit();
  }
  EXPECT_EQ(ReadFile(path / "report.json"), "new");
  EXPECT_FALSE(fs::exists(path / "only_old.csv"));  // nothing of the old run is mixed in
  EXPECT_FALSE(fs::exists(path.string() + ".previous"));
}

TEST(AtomicFileTest, StagedDirectoryRefusesAFolderThatIsNotAResult) {
  const fs::path path = Fresh("staged_foreign");
  fs::create_directories(path);
  std::ofstream(path / "thesis.tex") << "\\documentclass{article}\n";
  EXPECT_THAT([&] { StagedDirectory run(path, "report.json"); },
              ThrowsMessage<std::runtime_error>(HasSubstr(
                  "output folder '" + path.string() +
                  "' exists and is not a previous result (it has no report.json)")));
  EXPECT_TRUE(fs::exists(path / "thesis.tex"));
  EXPECT_FALSE(fs::exists(path.string() + ".partial"));
}

TEST(AtomicFileTest, CommitRefusesAResultWithoutItsMarker) {
  const fs::path path = Fresh("staged_incomplete");
  StagedDirectory run(path, "report.json");
  EXPECT_THAT([&] { run.Commit(); },
              ThrowsMessage<std::runtime_error>(HasSubstr("incomplete: no report.json")));
  EXPECT_FALSE(fs::exists(path));
}

}  // namespace
}  // namespace dve
