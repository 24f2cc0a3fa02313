#include "shellfrag/core/atomic_file.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <stdexcept>
#include <string>

#include "shellfrag/core/errors.hpp"
#include "support/error_message.hpp"
#include "support/temp_dir.hpp"

namespace shellfrag {
namespace {

using namespace testing;  // the helpers of tests/support and tests/compare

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
  const std::string message =
      testing::error_message_of<InputError>([&] { AtomicFile out(dir / "no-such-dir" / "x.h5"); });
  EXPECT_NE(message.find("no-such-dir"), std::string::npos) << message;
}

// A folder under the final name is found before any work, not at the rename.
TEST(AtomicFile, AFolderUnderTheFinalNameIsAnInputErrorAtOnce) {
  TempDir dir;
  std::filesystem::create_directories(dir / "run.xdmf");
  const std::string message = testing::error_message_of<InputError>([&] { AtomicFile out(dir / "run.xdmf"); });
  EXPECT_NE(message.find("run.xdmf: is a folder"), std::string::npos) << message;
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

// A SIGKILLed writer cannot clean up; the next sweep in the folder removes what it left, but
// never a live process's temporary or another machine's (a folder shared by sweep shards).
TEST(AtomicFile, TemporariesOfDeadWritersOfThisHostAreRemovedOthersStay) {
  TempDir dir;
  std::string own_name;
  {
    AtomicFile probe(dir / "run.h5");
    own_name = probe.temp_path().filename().string();  // ".tmp-<host>~<pid>-<n>-run.h5"
  }
  const auto tilde = own_name.find('~');
  ASSERT_NE(tilde, std::string::npos) << own_name;
  const std::string host_prefix = own_name.substr(0, tilde + 1);
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ASSERT_GT(child, 0);
  ::waitpid(child, nullptr, 0);  // reaped: the pid names no process now
  const std::string dead = host_prefix + std::to_string(child) + "-0-run-a.h5";
  const std::string live = host_prefix + std::to_string(::getppid()) + "-0-run-b.h5";
  const std::string other_host = ".tmp-elsewhere~" + std::to_string(child) + "-0-run-c.h5";
  const std::string old_layout = ".tmp-" + std::to_string(child) + "-0-run-d.h5";
  for (const auto& name : {dead, live, other_host, old_layout}) write_file(dir / name, "partial");
  EXPECT_EQ(remove_dead_writers_temporaries(dir.path()), 1u);
  EXPECT_FALSE(std::filesystem::exists(dir / dead));
  for (const auto& name : {live, other_host, old_layout}) EXPECT_TRUE(std::filesystem::exists(dir / name)) << name;
}

// report.html + report.json, a run file + its sidecar: when the second rename fails, the first
// output is rolled back (before, report.json as a folder left report.html written).
TEST(AtomicFile, CommitTogetherIsAllOrNothing) {
  for (const bool existed_before : {false, true}) {
    SCOPED_TRACE(existed_before ? "replacing an earlier result" : "a new result");
    TempDir dir;
    if (existed_before) write_file(dir / "report.html", "old html");
    {
      AtomicFile html(dir / "report.html"), json(dir / "report.json");
      write_file(html.temp_path(), "new html");
      write_file(json.temp_path(), "new json");
      std::filesystem::create_directories(dir / "report.json" / "in-the-way");  // appears after the check
      AtomicFile* const both[] = {&html, &json};
      const std::string message = testing::error_message_of<InputError>([&] { AtomicFile::commit_together(both); });
      EXPECT_NE(message.find("report.json: cannot rename"), std::string::npos) << message;
      EXPECT_NE(message.find("rolled back"), std::string::npos) << message;
    }
    if (existed_before) {
      EXPECT_EQ(read_file(dir / "report.html"), "old html");
    } else {
      EXPECT_FALSE(std::filesystem::exists(dir / "report.html"));
    }
    EXPECT_EQ(dir.entry_count(), existed_before ? 2u : 1u);  // no temporary, no backup left
  }
  TempDir dir;
  write_file(dir / "b.txt", "old b");
  AtomicFile a(dir / "a.txt"), b(dir / "b.txt");
  write_file(a.temp_path(), "new a");
  write_file(b.temp_path(), "new b");
  AtomicFile* const both[] = {&a, &b};
  AtomicFile::commit_together(both);
  EXPECT_EQ(read_file(dir / "a.txt"), "new a");
  EXPECT_EQ(read_file(dir / "b.txt"), "new b");
  EXPECT_EQ(dir.entry_count(), 2u);
}

TEST(AtomicFile, CommitWithoutTemporaryFileFails) {
  TempDir dir;
  AtomicFile out(dir / "never-written.txt");
  EXPECT_THROW(out.commit(), InputError);
  EXPECT_FALSE(std::filesystem::exists(dir / "never-written.txt"));
}

}  // namespace
}  // namespace shellfrag
