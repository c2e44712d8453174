// What the fuzz targets' inputs share. The nesting macros, with which a
// few mutated bytes stand for deep nesting and long bodies, which plain
// byte mutation does not reach (20,000 nested formulas or terms):
//   {N*TEXT}  TEXT N times, e.g. "{20000*(and }(p){20000*)}"
//   {N#NAME}  "NAME0 NAME1 ... NAME<N-1> ", e.g. "(:objects {10000#o})"
// (TEXT and NAME end at the first '}'; N is decimal; the expansion stops
// growing at 4 MiB.)
#ifndef NMR_DELIBERATION_TEST_FUZZ_MACROS_H_
#define NMR_DELIBERATION_TEST_FUZZ_MACROS_H_

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace nmr_deliberation::fuzz {

constexpr std::size_t kMaxExpanded = std::size_t{4} << 20;

inline std::string Expand(std::string_view in) {
  std::string out;
  std::size_t i = 0;
  while (i < in.size()) {
    const char c = in[i];
    if (c != '{') {
      out += c;
      ++i;
      continue;
    }
    std::size_t j = i + 1;
    long long n = 0;
    while (j < in.size() && in[j] >= '0' && in[j] <= '9' && n < 10000000) {
      n = n * 10 + (in[j] - '0');
      ++j;
    }
    const std::size_t close = in.find('}', j);
    if (j == i + 1 || j >= in.size() || (in[j] != '*' && in[j] != '#') ||
        close == std::string_view::npos) {
      out += c;
      ++i;
      continue;
    }
    const std::string_view text = in.substr(j + 1, close - j - 1);
    for (long long k = 0; k < n && out.size() < kMaxExpanded; ++k) {
      out += text;
      if (in[j] == '#') {
        out += std::to_string(k);
        out += ' ';
      }
    }
    i = close + 1;
  }
  return out;
}

// The part of `text` between the line `from` (or the start, if empty) and
// the line `to` (or the end), "" if `from` is not there: the inputs hold
// several files, separated by marker lines.
inline std::string_view Part(std::string_view text, std::string_view from,
                             std::string_view to) {
  std::size_t begin = 0;
  if (!from.empty()) {
    begin = text.find(from);
    if (begin == std::string_view::npos) return {};
    begin += from.size();
  }
  const std::size_t end = to.empty() ? text.size() : text.find(to, begin);
  return text.substr(
      begin, end == std::string_view::npos ? text.size() - begin : end - begin);
}

// The parts of `text` between the separators, empty ones included.
inline std::vector<std::string> Split(std::string_view text, char separator) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t end = text.find(separator, start);
    parts.emplace_back(text.substr(start, end == std::string_view::npos
                                              ? std::string_view::npos
                                              : end - start));
    if (end == std::string_view::npos) return parts;
    start = end + 1;
  }
}

// For the structure-aware mutators: where the brackets of `kinds` ("([")
// open in `text`, and where the one opening at `open` closes (the last
// index if it does not).
inline std::vector<std::size_t> Openings(std::string_view text,
                                         std::string_view kinds) {
  std::vector<std::size_t> openings;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (kinds.find(text[i]) != std::string_view::npos) openings.push_back(i);
  }
  return openings;
}

inline std::size_t Closing(std::string_view text, std::size_t open) {
  const char close = text[open] == '[' ? ']' : ')';
  std::size_t end = open;
  for (int depth = 0; end < text.size(); ++end) {
    if (text[end] == text[open]) ++depth;
    if (text[end] == close && --depth == 0) break;
  }
  return end >= text.size() ? text.size() - 1 : end;
}

}  // namespace nmr_deliberation::fuzz

#endif  // NMR_DELIBERATION_TEST_FUZZ_MACROS_H_
