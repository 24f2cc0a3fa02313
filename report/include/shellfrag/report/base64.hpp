#pragma once
// Base64 (RFC 4648, standard alphabet, '=' padding), for images embedded as data: URIs.
#include <span>
#include <string>

namespace shellfrag::report {

std::string base64(std::span<const unsigned char> bytes);

}  // namespace shellfrag::report
