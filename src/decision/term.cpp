#include "nmr_deliberation/decision/term.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>

namespace nmr_deliberation::decision {
namespace {

bool IsAlnum(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_';
}

// As deep as the engine lets a term nest (rules/nmr/syntax.pl,
// max_nesting/1): reading, writing and destroying a Term recurse on its
// nesting, and a text nested tens of thousands deep overflowed the stack.
constexpr int kMaxTermDepth = 1000;

class Reader {
 public:
  explicit Reader(std::string_view text) : text_(text) {}

  Expected<Term> ReadTerm() {
    SkipBlanks();
    if (AtEnd()) return Fail("a term");
    const char c = text_[pos_];
    if (c == '\'') {
      auto name = ReadQuoted();
      if (!name.ok()) return Unexpected(name.error());
      return ReadArgsOf(std::move(name).value());
    }
    if (std::islower(static_cast<unsigned char>(c))) {
      std::string name;
      while (!AtEnd() && IsAlnum(text_[pos_])) name += text_[pos_++];
      return ReadArgsOf(std::move(name));
    }
    if (c == '[' && pos_ + 1 < text_.size() && text_[pos_ + 1] == ']') {
      pos_ += 2;
      return Term{Term::Kind::kAtom, "[]", {}};
    }
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '-') {
      return ReadNumber();
    }
    if (std::isupper(static_cast<unsigned char>(c)) || c == '_') {
      return Fail("a ground term (variables are not allowed)");
    }
    return Fail("a term");
  }

  Expected<void> ExpectEnd() {
    SkipBlanks();
    if (!AtEnd()) {
      return Fail("the end of the term");
    }
    return {};
  }

  bool ConsumeTilde() {
    SkipBlanks();
    if (!AtEnd() && text_[pos_] == '~') {
      ++pos_;
      return true;
    }
    return false;
  }

 private:
  bool AtEnd() const { return pos_ >= text_.size(); }
  void SkipBlanks() {
    while (!AtEnd() && std::isspace(static_cast<unsigned char>(text_[pos_]))) {
      ++pos_;
    }
  }

  Unexpected Fail(const std::string& expected) const {
    std::string found = AtEnd() ? std::string("the end")
                                : "'" + std::string(1, text_[pos_]) + "'";
    // A long text is shown by its start.
    constexpr std::size_t kShown = 60;
    const std::string shown = text_.size() <= kShown
                                  ? std::string(text_)
                                  : std::string(text_.substr(0, kShown)) +
                                        "... (" + std::to_string(text_.size()) +
                                        " characters)";
    return Unexpected(ErrorCode::kSyntax,
                      "column " + std::to_string(pos_ + 1) + " of \"" + shown +
                          "\": expected " + expected + ", found " + found);
  }

  Expected<std::string> ReadQuoted() {
    ++pos_;  // opening quote
    std::string name;
    while (true) {
      if (AtEnd()) return Fail("a closing quote");
      const char c = text_[pos_++];
      if (c == '\'') {
        if (!AtEnd() && text_[pos_] == '\'') {
          name += '\'';
          ++pos_;
          continue;
        }
        return name;
      }
      if (c == '\\') {
        if (AtEnd()) return Fail("an escaped character");
        const char e = text_[pos_++];
        switch (e) {
          case 'n':
            name += '\n';
            break;
          case 't':
            name += '\t';
            break;
          case '\\':
          case '\'':
            name += e;
            break;
          default:
            --pos_;
            return Fail("a known escape (\\n \\t \\\\ \\')");
        }
        continue;
      }
      name += c;
    }
  }

  Expected<Term> ReadArgsOf(std::string name) {
    Term term{Term::Kind::kAtom, std::move(name), {}};
    if (AtEnd() || text_[pos_] != '(') return term;
    if (depth_ == kMaxTermDepth) {
      return Fail("a term nested at most " + std::to_string(kMaxTermDepth) +
                  " levels");
    }
    ++pos_;
    ++depth_;
    term.kind = Term::Kind::kCompound;
    while (true) {
      auto arg = ReadTerm();
      if (!arg.ok()) return arg;
      term.args.push_back(std::move(arg).value());
      SkipBlanks();
      if (AtEnd()) return Fail("',' or ')'");
      if (text_[pos_] == ',') {
        ++pos_;
        continue;
      }
      if (text_[pos_] == ')') {
        ++pos_;
        --depth_;
        return term;
      }
      return Fail("',' or ')'");
    }
  }

  Expected<Term> ReadNumber() {
    const std::size_t start = pos_;
    if (text_[pos_] == '-') ++pos_;
    std::size_t digits = 0;
    while (!AtEnd() && std::isdigit(static_cast<unsigned char>(text_[pos_]))) {
      ++pos_;
      ++digits;
    }
    if (digits == 0) return Fail("a digit");
    if (!AtEnd() && text_[pos_] == '.' && pos_ + 1 < text_.size() &&
        std::isdigit(static_cast<unsigned char>(text_[pos_ + 1]))) {
      ++pos_;
      while (!AtEnd() &&
             std::isdigit(static_cast<unsigned char>(text_[pos_]))) {
        ++pos_;
      }
    }
    if (!AtEnd() && (text_[pos_] == 'e' || text_[pos_] == 'E')) {
      std::size_t p = pos_ + 1;
      if (p < text_.size() && (text_[p] == '+' || text_[p] == '-')) ++p;
      if (p < text_.size() &&
          std::isdigit(static_cast<unsigned char>(text_[p]))) {
        pos_ = p;
        while (!AtEnd() &&
               std::isdigit(static_cast<unsigned char>(text_[pos_]))) {
          ++pos_;
        }
      }
    }
    return Term{Term::Kind::kNumber,
                std::string(text_.substr(start, pos_ - start)),
                {}};
  }

  std::string_view text_;
  std::size_t pos_ = 0;
  int depth_ = 0;  // compounds open at pos_
};

}  // namespace

bool IsPlainAtom(std::string_view name) {
  if (name.empty() || !std::islower(static_cast<unsigned char>(name[0]))) {
    return false;
  }
  for (char c : name) {
    if (!IsAlnum(c)) return false;
  }
  return true;
}

std::string FormatAtom(std::string_view name) {
  if (IsPlainAtom(name) || name == "[]") return std::string(name);
  std::string out = "'";
  for (char c : name) {
    switch (c) {
      case '\'':
        out += "\\'";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        out += c;
    }
  }
  return out + "'";
}

std::string FormatNumber(double value) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  std::string text(buffer, result.ptr);
  const std::size_t e = text.find_first_of("eE");
  const std::string mantissa = text.substr(0, e);
  std::string exponent = e == std::string::npos ? "" : text.substr(e + 1);
  std::string out = mantissa;
  if (out.find('.') == std::string::npos) out += ".0";
  if (!exponent.empty()) {
    if (exponent[0] == '+') exponent.erase(0, 1);
    out += "e" + exponent;
  }
  return out;
}

std::string FormatCompound(std::string_view name,
                           const std::vector<std::string>& args) {
  std::string out = FormatAtom(name);
  if (args.empty()) return out;
  out += '(';
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (i > 0) out += ',';
    out += FormatAtom(args[i]);
  }
  return out + ')';
}

Expected<Term> ParseTerm(std::string_view text) {
  Reader reader(text);
  auto term = reader.ReadTerm();
  if (!term.ok()) return term;
  auto end = reader.ExpectEnd();
  if (!end.ok()) return Unexpected(end.error());
  return term;
}

Expected<TermLiteral> ParseLiteral(std::string_view text) {
  Reader reader(text);
  TermLiteral literal;
  literal.negated = reader.ConsumeTilde();
  auto term = reader.ReadTerm();
  if (!term.ok()) return Unexpected(term.error());
  auto end = reader.ExpectEnd();
  if (!end.ok()) return Unexpected(end.error());
  literal.atom = std::move(term).value();
  return literal;
}

std::string ToString(const Term& term) {
  switch (term.kind) {
    case Term::Kind::kNumber:
      return term.name;
    case Term::Kind::kAtom:
      return FormatAtom(term.name);
    case Term::Kind::kCompound: {
      std::string out = FormatAtom(term.name) + "(";
      for (std::size_t i = 0; i < term.args.size(); ++i) {
        if (i > 0) out += ',';
        out += ToString(term.args[i]);
      }
      return out + ")";
    }
  }
  return term.name;
}

std::string ToString(const TermLiteral& literal) {
  return (literal.negated ? "~" : "") + ToString(literal.atom);
}

}  // namespace nmr_deliberation::decision
