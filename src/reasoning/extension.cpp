// The accessors of an extension's literals (engine.h).
#include <algorithm>
#include <string>
#include <string_view>
#include <vector>

#include "nmr_deliberation/reasoning/engine.h"

namespace nmr_deliberation::reasoning {
namespace {

// The argument text of `literal` when it is `name(Argument)`.
bool UnaryArgument(std::string_view literal, std::string_view name,
                   std::string* argument) {
  if (literal.size() < name.size() + 2 ||
      literal.substr(0, name.size()) != name || literal[name.size()] != '(' ||
      literal.back() != ')') {
    return false;
  }
  if (argument != nullptr) {
    *argument = std::string(
        literal.substr(name.size() + 1, literal.size() - name.size() - 2));
  }
  return true;
}

std::vector<Literal> Arguments(const std::vector<Literal>& literals,
                               std::string_view name) {
  std::vector<Literal> out;
  std::string argument;
  for (const Literal& literal : literals) {
    if (UnaryArgument(literal, name, &argument)) out.push_back(argument);
  }
  return out;
}

}  // namespace

bool Extension::Contains(const Literal& literal) const {
  return std::find(literals.begin(), literals.end(), literal) != literals.end();
}

std::vector<Literal> Extension::SafeActions() const {
  return Arguments(literals, "do_safe");
}

std::vector<Literal> Extension::Goals() const {
  return Arguments(literals, "goal");
}

std::vector<Literal> Extension::State() const {
  std::vector<Literal> state;
  for (const Literal& literal : literals) {
    std::string_view text(literal);
    if (!text.empty() && text.front() == '~') text.remove_prefix(1);
    if (!UnaryArgument(text, "goal", nullptr)) state.push_back(literal);
  }
  return state;
}

}  // namespace nmr_deliberation::reasoning
