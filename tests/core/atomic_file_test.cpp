#include "shellfrag/core/atomic_file.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <stdexcept>

#include "shellfrag/core/errors.hpp"
#include "support/temp_dir.hpp"

namespace shellfrag {
namespace {

using testing::read_file;
using testing::TempDir;
using testing::write_file;

TEST(AtomicFile, FinalNameAppearsOnlyAtCommit) {
  TempDir dir;
  const auto final_path = dir / "result.txt";
  AtomicFile out(final_path);
  EXPECT_EQ(out.temp_path().parent_path(), final_path.parent_path());
  write_file(out.temp_path(), "complete");
  EXPECT_FALSE(std::filesystem::exists(final_path));
  out.commit();
  EXPECT_EQ(read_file(final_path), "complete");
  EXPECT_FALSE(std::filesystem::exists(out.temp_path()));
  EXPECT_EQ(dir.entry_count(), 1u);
}

TEST(AtomicFile, AbandonedWriteLeavesNothingBehind) {
  TempDir dir;
  const auto final_path = dir / "result.txt";
  try {
    AtomicFile out(final_path);
    write_file(out.temp_path(), "half");
    throw std::runtime_error("simulated failure while writing");
  } catch (const std::runtime_error&) {
  }
  EXPECT_FALSE(std::filesystem::exists(final_path));
  EXPECT_EQ(dir.entry_count(), 0u);
}

TEST(AtomicFile, ExistingResultIsReplacedOnlyAtCommit) {
  TempDir dir;
  const auto final_path = dir / "result.txt";
  write_file(final_path, "old");
  {
    AtomicFile out(final_path);
    write_file(out.temp_path(), "new but abandoned");
  }
  EXPECT_EQ(read_file(final_path), "old");
  AtomicFile out(final_path);
  write_file(out.temp_path(), "new");
  out.commit();
  EXPECT_EQ(read_file(final_path), "new");
}

TEST(AtomicFile, MissingDirectoryIsAnInputErrorNamingIt) {
  TempDir dir;
  try {
    AtomicFile out(dir / "no-such-dir" / "x.h5");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no-such-dir"), std::string::npos) << e.what();
  }
}

// A folder under the final name is found before any work, not at the rename.
TEST(AtomicFile, AFolderUnderTheFinalNameIsAnInputErrorAtOnce) {
  TempDir dir;
  std::filesystem::create_directories(dir / "run.xdmf");
  try {
    AtomicFile out(dir / "run.xdmf");
    FAIL() << "accepted a folder";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("run.xdmf: is a folder"), std::string::npos) << e.what();
  }
  EXPECT_EQ(dir.entry_count(), 1u);
}

// SIGTERM (or Ctrl-C) while a result is being written: the temporary is removed and the
// process still dies of the signal. In a child, so that the signal kills only it.
TEST(AtomicFile, ASignalDuringTheWriteRemovesTheTemporary) {
  TempDir dir;
  for (const int signal_number : {SIGTERM, SIGINT}) {
    const pid_t child = ::fork();
    if (child == 0) {
      AtomicFile out(dir / "result.txt");
      write_file(out.temp_path(), "half of it");
      ::raise(signal_number);
      ::_exit(0);  // not reached
    }
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == signal_number) << status;
    EXPECT_EQ(dir.entry_count(), 0u) << "signal " << signal_number;
  }
}

TEST(AtomicFile, CommitWithoutTemporaryFileFails) {
  TempDir dir;
  AtomicFile out(dir / "never-written.txt");
  EXPECT_THROW(out.commit(), InputError);
  EXPECT_FALSE(std::filesystem::exists(dir / "never-written.txt"));
}

}  // namespace
}  // namespace shellfrag
