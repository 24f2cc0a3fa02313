#include "shellfrag/io/isolated_call.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <exception>

#include "shellfrag/core/errors.hpp"

namespace shellfrag {
namespace {

constexpr unsigned time_limit_s = 30;                      // a mass sample reads in milliseconds
constexpr std::uint64_t extra_address_space = 2ull << 30;  // beyond what the process already maps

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

bool write_all(int fd, const std::string& bytes) {
  const char* p = bytes.data();
  std::size_t n = bytes.size();
  while (n > 0) {
    const ssize_t w = ::write(fd, p, n);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return false;
    p += w;
    n -= static_cast<std::size_t>(w);
  }
  return true;
}

// In the child: 'R' and the result, or 'E' and an error message; never runs exit handlers.
[[noreturn]] void child(const std::function<std::string()>& work, int out, std::uint64_t address_space) {
  // What the library or a sanitizer would print is not the user's business: the parent
  // reports the failure in one line.
  const int null_fd = ::open("/dev/null", O_WRONLY);
  if (null_fd >= 0) ::dup2(null_fd, STDERR_FILENO);
  if (address_space_limit) {
    const rlimit limit{address_space, address_space};
    ::setrlimit(RLIMIT_AS, &limit);
  }
  ::alarm(time_limit_s);
  std::string message;
  try {
    message = "R" + work();
  } catch (const Error& e) {
    message = std::string("E") + e.what();
  } catch (const std::bad_alloc&) {
    ::_exit(4);
  } catch (...) {
    ::_exit(5);
  }
  ::_exit(write_all(out, message) ? 0 : 3);
}

}  // namespace

std::string run_isolated(const std::function<std::string()>& work, const std::string& what) {
  int pipe_fds[2];
  if (::pipe(pipe_fds) != 0) throw InputError(what + ": cannot create a pipe" + errno_reason());
  const std::uint64_t address_space = mapped_bytes() + extra_address_space;
  std::fflush(nullptr);  // nothing buffered is written twice
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(pipe_fds[0]);
    ::close(pipe_fds[1]);
    throw InputError(what + ": cannot start a reader process" + errno_reason());
  }
  if (pid == 0) {
    ::close(pipe_fds[0]);
    child(work, pipe_fds[1], address_space);
  }
  ::close(pipe_fds[1]);
  std::string received;
  char buffer[65536];
  for (ssize_t n; (n = ::read(pipe_fds[0], buffer, sizeof buffer)) != 0;) {
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) break;
    received.append(buffer, static_cast<std::size_t>(n));
  }
  ::close(pipe_fds[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFSIGNALED(status)) {
    const std::string cause = WTERMSIG(status) == SIGALRM
                                  ? "took more than " + std::to_string(time_limit_s) + " s on it"
                                  : "crashed on it (signal " + std::to_string(WTERMSIG(status)) + ")";
    throw InputError(what + ": libhdf5 " + cause + "; a corrupt file?");
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || received.empty()) {
    const bool memory = WIFEXITED(status) && WEXITSTATUS(status) == 4;
    throw InputError(what + ": libhdf5 " + (memory ? "ran out of memory" : "failed") + " on it; a corrupt file?");
  }
  if (received.front() == 'E') throw InputError(received.substr(1));
  return received.substr(1);
}

}  // namespace shellfrag
