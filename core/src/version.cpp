#include "shellfrag/core/version.hpp"

namespace shellfrag {

std::string written_by() {
  return "shellfrag " + std::string(version()) + " (commit " + std::string(git_commit()) + ")";
}

}  // namespace shellfrag
