#pragma once
// Shared by the libFuzzer harnesses: a scratch folder for readers that take a path, and the
// rule that decides what counts as a finding.
//
// A reader may refuse any input, but only with one of shellfrag's own errors (Error: a
// one-line message for the user). Any other exception escaping it (std::out_of_range, a raw
// cv::Exception, std::bad_alloc from an unchecked size) is a defect, and so are the crashes,
// leaks, overflows and undefined behaviour that ASan and UBSan catch: each aborts the run,
// and libFuzzer saves the input that caused it.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include "shellfrag/core/errors.hpp"

namespace shellfrag::fuzz {

// A folder of this process's own under TMPDIR (scripts/fuzz.sh points it at /dev/shm when it
// can), removed at exit.
inline const std::filesystem::path& scratch_folder() {
  static const std::filesystem::path folder = [] {
    auto path = std::filesystem::temp_directory_path() / ("shellfrag-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(path);
    std::atexit([] { std::filesystem::remove_all(scratch_folder()); });
    return path;
  }();
  return folder;
}

// Writes the fuzzer's bytes to `name` in the scratch folder and returns its path.
inline std::filesystem::path scratch_file(std::string_view name, const std::uint8_t* data, std::size_t size) {
  const std::filesystem::path path = scratch_folder() / name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  if (!out) {
    std::fprintf(stderr, "fuzz: cannot write %s\n", path.c_str());
    std::abort();
  }
  return path;
}

// A broken invariant of the code under test: report and abort, so that libFuzzer keeps the input.
[[noreturn]] inline void finding(const std::string& what) {
  std::fprintf(stderr, "fuzz finding: %s\n", what.c_str());
  std::abort();
}

// Runs `body`; shellfrag's own errors are the expected way to refuse an input, anything else
// that escapes is a finding.
template <class Body>
void expect_only_shellfrag_errors(Body&& body) {
  try {
    body();
  } catch (const Error&) {
  } catch (const std::exception& e) {
    finding(std::string("an exception other than shellfrag::Error escaped: ") + e.what());
  } catch (...) {
    finding("a non-standard exception escaped");
  }
}

}  // namespace shellfrag::fuzz
