// A writer killed mid-write (SIGKILL: no destructor, no cleanup) must leave no file under the
// final name. A child process writes a large sample; the parent kills it as soon as the
// temporary file shows up, then checks the final name.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <thread>

#include "shellfrag/compare/mass_sample_io.hpp"
#include "support/temp_dir.hpp"

namespace shellfrag {
namespace {

bool temporary_file_present(const std::filesystem::path& dir) {
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().filename().string().find(".tmp-") != std::string::npos) return true;
  }
  return false;
}

TEST(InterruptedWrite, KilledWriterLeavesNoFileUnderTheFinalName) {
  int interrupted = 0;
  for (std::size_t size = 2'000'000; size <= 32'000'000 && interrupted == 0; size *= 2) {
    testing::TempDir dir;
    const auto final_path = dir / "result.h5";
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      // Never unwind into gtest (or the parent's TempDir) from the child.
      try {
        MassSample sample;
        sample.masses.assign(size, 1.0);
        sample.total_mass = static_cast<double>(size);
        write_mass_sample(sample, final_path, SampleFormat::hdf5);
      } catch (...) {
        ::_exit(1);
      }
      ::_exit(0);
    }
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    bool seen_temporary = false;
    while (!std::filesystem::exists(final_path) && std::chrono::steady_clock::now() < deadline) {
      if (temporary_file_present(dir.path())) {
        seen_temporary = true;
        break;
      }
      std::this_thread::sleep_for(std::chrono::microseconds(100));
    }
    if (seen_temporary) {
      ::kill(child, SIGKILL);
    }
    int status = 0;
    ::waitpid(child, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status) || (WIFEXITED(status) && WEXITSTATUS(status) == 0)) << "writer failed";
    // The invariant, however the race went: no file under the final name, or a complete one.
    // (The kill can land between the rename and the exit.)
    if (std::filesystem::exists(final_path)) {
      EXPECT_EQ(read_mass_sample(final_path).sample.masses.size(), size) << "incomplete file under the final name";
    } else {
      ASSERT_TRUE(WIFSIGNALED(status)) << "writer exited normally but left no file";
      ++interrupted;
    }
  }
  EXPECT_GE(interrupted, 1) << "never managed to kill the writer mid-write";
}

}  // namespace
}  // namespace shellfrag
