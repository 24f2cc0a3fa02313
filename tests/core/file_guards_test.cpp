#include "shellfrag/core/file_guards.hpp"

#include <gtest/gtest.h>

#include <string>

#include "shellfrag/core/errors.hpp"
#include "support/error_message.hpp"

namespace shellfrag {
namespace {

std::string refusal(const std::filesystem::path& path) {
  return testing::error_message_of<UsageError>([&] {
    require_output_extension(path, "-o", "a run file is HDF5", {".h5", ".hdf5"});
  });
}

TEST(OutputExtension, AcceptsTheListedExtensionsInAnyCase) {
  EXPECT_EQ(refusal("run.h5"), "(no error)");
  EXPECT_EQ(refusal("dir.x/run.HDF5"), "(no error)");
  EXPECT_EQ(refusal("run.H5"), "(no error)");
}

TEST(OutputExtension, RefusesAnyOtherNameAndSaysWhichExtensionsWould) {
  EXPECT_EQ(refusal("run.toml"), "-o run.toml: a run file is HDF5; use the extension .h5 or .hdf5");
  EXPECT_EQ(refusal("run"), "-o run: a run file is HDF5; use the extension .h5 or .hdf5");
  EXPECT_EQ(refusal("run.h5.bak"), "-o run.h5.bak: a run file is HDF5; use the extension .h5 or .hdf5");
  EXPECT_EQ(refusal("h5"), "-o h5: a run file is HDF5; use the extension .h5 or .hdf5");
}

}  // namespace
}  // namespace shellfrag
