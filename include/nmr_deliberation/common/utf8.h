// Checking that text is UTF-8 before it reaches SWI-Prolog, whose decoder
// reads a stray byte as some Latin-1 character without a word.
#ifndef NMR_DELIBERATION_COMMON_UTF8_H_
#define NMR_DELIBERATION_COMMON_UTF8_H_

#include <cstddef>
#include <cstdio>
#include <optional>
#include <string>
#include <string_view>

namespace nmr_deliberation {

// The offset of the first byte of `text` that starts no valid UTF-8
// sequence (RFC 3629: no overlong forms, surrogates or code points beyond
// U+10FFFF), or nullopt when all of it is UTF-8.
inline std::optional<std::size_t> InvalidUtf8Offset(std::string_view text) {
  auto byte = [&text](std::size_t i) -> unsigned {
    return i < text.size() ? static_cast<unsigned char>(text[i]) : 0u;
  };
  auto cont = [&byte](std::size_t i) { return (byte(i) & 0xC0u) == 0x80u; };
  std::size_t i = 0;
  while (i < text.size()) {
    const unsigned b = byte(i);
    std::size_t length = 0;
    if (b < 0x80) {
      length = 1;
    } else if (b >= 0xC2 && b <= 0xDF) {
      length = cont(i + 1) ? 2 : 0;
    } else if (b >= 0xE0 && b <= 0xEF) {
      const unsigned low = b == 0xE0 ? 0xA0 : 0x80;
      const unsigned high = b == 0xED ? 0x9F : 0xBF;
      length = byte(i + 1) >= low && byte(i + 1) <= high && cont(i + 2) ? 3 : 0;
    } else if (b >= 0xF0 && b <= 0xF4) {
      const unsigned low = b == 0xF0 ? 0x90 : 0x80;
      const unsigned high = b == 0xF4 ? 0x8F : 0xBF;
      length = byte(i + 1) >= low && byte(i + 1) <= high && cont(i + 2) &&
                       cont(i + 3)
                   ? 4
                   : 0;
    }
    if (length == 0) return i;
    i += length;
  }
  return std::nullopt;
}

// "not UTF-8 text (byte 0xff at column 3)", for the byte at `offset`.
inline std::string DescribeInvalidUtf8(std::string_view text,
                                       std::size_t offset) {
  char byte[8];
  std::snprintf(byte, sizeof byte, "0x%02x",
                static_cast<unsigned char>(text[offset]));
  return std::string("not UTF-8 text (byte ") + byte + " at column " +
         std::to_string(offset + 1) + ")";
}

}  // namespace nmr_deliberation

#endif  // NMR_DELIBERATION_COMMON_UTF8_H_
