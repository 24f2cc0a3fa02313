#include "shellfrag/core/errors.hpp"

#include <cerrno>
#include <cstring>

namespace shellfrag {

std::string errno_reason() { return errno != 0 ? std::string(": ") + std::strerror(errno) : std::string(); }

}  // namespace shellfrag
