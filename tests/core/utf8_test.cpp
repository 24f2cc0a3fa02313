#include "shellfrag/core/utf8.hpp"

#include <gtest/gtest.h>

#include <string>

namespace {

using shellfrag::is_valid_utf8;

TEST(Utf8, AcceptsWellFormedTextOfEveryLength) {
  EXPECT_TRUE(is_valid_utf8(""));
  EXPECT_TRUE(is_valid_utf8("plain ascii"));
  EXPECT_TRUE(is_valid_utf8("\xC2\xA8"));          // U+00A8, two bytes
  EXPECT_TRUE(is_valid_utf8("Kr\xC3\xB6plin"));    // U+00F6 inside ascii
  EXPECT_TRUE(is_valid_utf8("\xE2\x82\xAC"));      // U+20AC, three bytes
  EXPECT_TRUE(is_valid_utf8("\xED\x9F\xBF"));      // U+D7FF, the last before the surrogates
  EXPECT_TRUE(is_valid_utf8("\xF0\x9F\xA5\x9A"));  // U+1F95A (egg), four bytes
  EXPECT_TRUE(is_valid_utf8("\xF4\x8F\xBF\xBF"));  // U+10FFFF, the last code point
  EXPECT_TRUE(is_valid_utf8(std::string("a\0b", 3)));
}

TEST(Utf8, RefusesEveryKindOfMalformedSequence) {
  EXPECT_FALSE(is_valid_utf8("\xA8"));              // a lone continuation byte
  EXPECT_FALSE(is_valid_utf8("q\xA8\xA8"));         // Latin-1 bytes, as a fuzzer found in --set
  EXPECT_FALSE(is_valid_utf8("\xC3"));              // truncated at the end
  EXPECT_FALSE(is_valid_utf8("\xE2\x82"));          // truncated three-byte sequence
  EXPECT_FALSE(is_valid_utf8("\xE2\x82x"));         // interrupted by ascii
  EXPECT_FALSE(is_valid_utf8("\xC0\xAF"));          // overlong '/'
  EXPECT_FALSE(is_valid_utf8("\xE0\x80\xAF"));      // overlong three-byte form
  EXPECT_FALSE(is_valid_utf8("\xF0\x80\x80\xAF"));  // overlong four-byte form
  EXPECT_FALSE(is_valid_utf8("\xED\xA0\x80"));      // U+D800, a surrogate
  EXPECT_FALSE(is_valid_utf8("\xF4\x90\x80\x80"));  // U+110000, beyond Unicode
  EXPECT_FALSE(is_valid_utf8("\xF5\x80\x80\x80"));  // lead byte F5
  EXPECT_FALSE(is_valid_utf8("\xFF"));
}

}  // namespace
