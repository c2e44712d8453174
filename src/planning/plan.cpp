// Reading a plan: FF's output or one step a line.
#include "nmr_deliberation/planning/plan.h"

#include <cctype>
#include <string>
#include <utility>
#include <vector>

namespace nmr_deliberation::planning {

namespace {

std::string Lower(std::string s) {
  for (char& c : s) {
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return s;
}

std::vector<std::string> Words(std::string_view s) {
  std::vector<std::string> out;
  size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
    size_t j = i;
    while (j < s.size() && !std::isspace(static_cast<unsigned char>(s[j]))) ++j;
    if (j > i) out.push_back(Lower(std::string(s.substr(i, j - i))));
    i = j;
  }
  return out;
}

std::string_view TrimSpace(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) {
    s.remove_prefix(1);
  }
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) {
    s.remove_suffix(1);
  }
  return s;
}

// After "step" (any case) and spaces, or at the start: "N:" with N decimal;
// what follows in *rest; false if the line is not numbered.
bool StripNumber(std::string_view line, bool allow_step,
                 std::string_view* rest) {
  if (allow_step && line.size() >= 4 &&
      Lower(std::string(line.substr(0, 4))) == "step") {
    line = TrimSpace(line.substr(4));
  }
  size_t k = 0;
  while (k < line.size() && std::isdigit(static_cast<unsigned char>(line[k]))) {
    ++k;
  }
  if (k == 0 || k >= line.size() || line[k] != ':') return false;
  *rest = line.substr(k + 1);
  return true;
}

// A line only FF's output has: "ff: ..." or "step    0: ...".
bool IsFfLine(std::string_view line) {
  line = TrimSpace(line);
  if (line.substr(0, 3) == "ff:") return true;
  std::string_view rest;
  return line.size() >= 4 && Lower(std::string(line.substr(0, 4))) == "step" &&
         StripNumber(line, true, &rest);
}

}  // namespace

Expected<std::vector<PlanStep>> ParsePlan(std::string_view text,
                                          const std::string& file) {
  // FF's output is recognised by its "ff: ..." or "step    0: ..." lines;
  // there, the numbered lines are the steps and every other line is FF's
  // talk. Anywhere else, each line that is not blank or a comment must be one
  // step "(ACTION ARG ...)", optionally numbered "N: (...)".
  bool ff_output = false;
  for (size_t pos = 0; pos < text.size() && !ff_output;) {
    size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    ff_output = IsFfLine(text.substr(pos, end - pos));
    pos = end + 1;
  }
  std::vector<PlanStep> plan;
  int line_number = 0;
  size_t pos = 0;
  while (pos <= text.size()) {
    size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_number;
    const std::string where = file + ":" + std::to_string(line_number) + ": ";
    if (const size_t c = line.find(';'); c != std::string_view::npos) {
      line = line.substr(0, c);
    }
    line = TrimSpace(line);
    if (line.empty()) continue;
    std::string_view body;
    if (ff_output) {
      // FF: "step    0: A B", "        1: A B"
      if (!StripNumber(line, true, &body)) continue;
      body = TrimSpace(body);
    } else {
      if (line[0] != '(' && !StripNumber(line, false, &body)) {
        return Unexpected(ErrorCode::kSyntax,
                          where +
                              "expected a plan step '(ACTION ARG ...)', "
                              "found '" +
                              std::string(line) + "'");
      }
      if (line[0] == '(') body = line;
      body = TrimSpace(body);
      if (body.empty() || body[0] != '(') {
        return Unexpected(ErrorCode::kSyntax,
                          where +
                              "expected a plan step '(ACTION ARG ...)' "
                              "after the step number");
      }
    }
    if (!body.empty() && body[0] == '(') {
      const size_t close = body.find(')');
      if (body.find('(', 1) < close) {
        return Unexpected(ErrorCode::kSyntax,
                          where +
                              "expected names in the plan step, "
                              "found '('");
      }
      if (close == std::string_view::npos) {
        return Unexpected(ErrorCode::kSyntax,
                          where + "expected ')' closing the plan step");
      }
      const std::string_view after = TrimSpace(body.substr(close + 1));
      if (!after.empty()) {
        return Unexpected(ErrorCode::kSyntax,
                          where + "expected one plan step a line, found '" +
                              std::string(after) + "' after it");
      }
      body = body.substr(1, close - 1);
    }
    std::vector<std::string> words = Words(body);
    if (words.empty()) {
      return Unexpected(ErrorCode::kSyntax,
                        where + "expected an action name in the plan step");
    }
    PlanStep step;
    step.action = words[0];
    step.args.assign(words.begin() + 1, words.end());
    step.line = line_number;
    plan.push_back(std::move(step));
  }
  return plan;
}

}  // namespace nmr_deliberation::planning
