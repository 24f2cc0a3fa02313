#pragma once
// Version of this build and the git commit it was built from ("<hash>-dirty" when the
// tracked files differed from that commit, "unknown" outside a git checkout).
// Every output file records both (see written_by()).
#include <string>
#include <string_view>

namespace shellfrag {

std::string_view version();
std::string_view git_commit();

// "shellfrag 0.1.0 (commit 0123456789ab)": the stamp written into every output file.
std::string written_by();

}  // namespace shellfrag
