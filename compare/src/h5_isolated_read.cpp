#include "h5_isolated_read.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>

namespace shellfrag::h5 {
namespace {

constexpr unsigned time_limit_s = 10;                      // a string of a mass sample reads in microseconds
constexpr std::uint64_t extra_address_space = 1ull << 30;  // beyond what the process already maps

#if defined(__SANITIZE_ADDRESS__)
constexpr bool address_space_limit = false;  // ASan reserves terabytes of address space up front
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool address_space_limit = false;
#else
constexpr bool address_space_limit = true;
#endif
#else
constexpr bool address_space_limit = true;
#endif

// The address space this process maps now (first field of /proc/self/statm, in pages).
std::uint64_t mapped_bytes() {
  std::FILE* f = std::fopen("/proc/self/statm", "r");
  unsigned long long pages = 0;
  if (f != nullptr) {
    if (std::fscanf(f, "%llu", &pages) != 1) pages = 0;
    std::fclose(f);
  }
  return pages * static_cast<std::uint64_t>(::sysconf(_SC_PAGESIZE));
}

bool write_all(int fd, const void* data, std::size_t n) {
  const auto* p = static_cast<const char*>(data);
  while (n > 0) {
    const ssize_t w = ::write(fd, p, n);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return false;
    p += w;
    n -= static_cast<std::size_t>(w);
  }
  return true;
}

// In the child: read, send length and bytes, leave without running any exit handler.
[[noreturn]] void child_read(hid_t attribute, hid_t memory_type, int out, std::uint64_t address_space) {
  // What the library or a sanitizer would print about the failure is not the user's business:
  // the parent reports it in one line.
  const int null_fd = ::open("/dev/null", O_WRONLY);
  if (null_fd >= 0) ::dup2(null_fd, STDERR_FILENO);
  if (address_space_limit) {
    const rlimit limit{address_space, address_space};
    ::setrlimit(RLIMIT_AS, &limit);
  }
  ::alarm(time_limit_s);
  char* text = nullptr;
  if (H5Aread(attribute, memory_type, &text) < 0) ::_exit(2);
  const std::uint64_t length = text != nullptr ? std::strlen(text) : 0;
  const bool sent = write_all(out, &length, sizeof length) && write_all(out, text != nullptr ? text : "", length);
  ::_exit(sent ? 0 : 3);
}

}  // namespace

std::optional<std::string> read_variable_string_isolated(hid_t attribute, hid_t memory_type, std::string& failure) {
  int pipe_fds[2];
  if (::pipe(pipe_fds) != 0) {
    failure = "cannot create a pipe";
    return std::nullopt;
  }
  const std::uint64_t address_space = mapped_bytes() + extra_address_space;
  std::fflush(nullptr);  // nothing buffered is written twice
  const pid_t child = ::fork();
  if (child < 0) {
    ::close(pipe_fds[0]);
    ::close(pipe_fds[1]);
    failure = "cannot fork";
    return std::nullopt;
  }
  if (child == 0) {
    ::close(pipe_fds[0]);
    child_read(attribute, memory_type, pipe_fds[1], address_space);
  }
  ::close(pipe_fds[1]);
  std::string received;
  char buffer[4096];
  for (ssize_t n; (n = ::read(pipe_fds[0], buffer, sizeof buffer)) != 0;) {
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) break;
    received.append(buffer, static_cast<std::size_t>(n));
  }
  ::close(pipe_fds[0]);
  int status = 0;
  while (::waitpid(child, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFSIGNALED(status)) {
    failure = WTERMSIG(status) == SIGALRM ? "libhdf5 took longer than " + std::to_string(time_limit_s) + " s on it"
                                          : "libhdf5 crashed on it (signal " + std::to_string(WTERMSIG(status)) + ")";
    return std::nullopt;
  }
  std::uint64_t length = 0;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || received.size() < sizeof length) {
    failure = "libhdf5 could not read it";
    return std::nullopt;
  }
  std::memcpy(&length, received.data(), sizeof length);
  if (received.size() != sizeof length + length) {
    failure = "libhdf5 could not read it";
    return std::nullopt;
  }
  return received.substr(sizeof length);
}

}  // namespace shellfrag::h5
