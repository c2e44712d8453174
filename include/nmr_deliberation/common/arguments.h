// ArgumentParser: the command line of the package's programs, read against
// one table of options.
//
// A program declares its options (flags, options with a value, options with
// a positive integer) and gets back its operands in order. `--` ends the
// options; `-` and every word not starting with `-` is an operand. A value
// option given twice, a missing value, a bad number and an unknown option
// are errors of kind kInvalidArgument whose message names the option, e.g.
// "--max needs a positive integer, not '0'".
#ifndef NMR_DELIBERATION_COMMON_ARGUMENTS_H_
#define NMR_DELIBERATION_COMMON_ARGUMENTS_H_

#include <cmath>
#include <cstddef>
#include <exception>
#include <functional>
#include <limits>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "nmr_deliberation/common/expected.h"

namespace nmr_deliberation {

class ArgumentParser {
 public:
  // Reads the value of an option; an error's message is the whole message.
  using Reader = std::function<Expected<void>(const std::string& value)>;

  // `name` (and `alias`, if given, e.g. "-h") sets *into.
  ArgumentParser& Flag(std::string name, bool* into, std::string alias = "") {
    Option option{std::move(name), std::move(alias), nullptr, into};
    options_.push_back(std::move(option));
    return *this;
  }

  // `name VALUE` hands VALUE to `read`.
  ArgumentParser& Value(std::string name, Reader read) {
    options_.push_back({std::move(name), "", std::move(read), nullptr});
    return *this;
  }
  ArgumentParser& Value(std::string name, std::string* into) {
    return Value(std::move(name), [into](const std::string& value) {
      *into = value;
      return Expected<void>();
    });
  }
  ArgumentParser& Value(std::string name, std::optional<std::string>* into) {
    return Value(std::move(name), [into](const std::string& value) {
      *into = value;
      return Expected<void>();
    });
  }

  // `name N`, N a decimal integer (PositiveInteger: at least 1).
  template <typename Int>
  ArgumentParser& Integer(const std::string& name, Int* into) {
    return IntegerAtLeast(name, into, std::numeric_limits<Int>::min(),
                          "an integer");
  }
  template <typename Int>
  ArgumentParser& PositiveInteger(const std::string& name, Int* into) {
    return IntegerAtLeast(name, into, 1, "a positive integer");
  }

  // `name X`, X a finite decimal number.
  ArgumentParser& Number(const std::string& name, double* into) {
    return Value(
        name, [name, into](const std::string& value) -> Expected<void> {
          std::size_t used = 0;
          double x = 0;
          try {
            x = std::stod(value, &used);
          } catch (const std::exception&) {
            used = 0;
          }
          if (used == 0 || used != value.size() || !std::isfinite(x)) {
            return Unexpected(ErrorCode::kInvalidArgument,
                              name + " needs a number, not '" + value + "'");
          }
          *into = x;
          return {};
        });
  }

  // A program without operands: an operand is an error that names it.
  Expected<void> ParseOptionsOnly(int argc, const char* const* argv) const {
    auto operands = Parse(std::vector<std::string>(argv + 1, argv + argc));
    if (!operands) return Unexpected(operands.error());
    if (!operands->empty()) {
      return Unexpected(ErrorCode::kInvalidArgument,
                        "unexpected operand '" + operands->front() + "'");
    }
    return {};
  }

  // Reads `args` (argv[1], argv[2], ...); returns the operands.
  Expected<std::vector<std::string>> Parse(
      const std::vector<std::string>& args) const {
    std::vector<std::string> operands;
    std::set<std::string> given;
    bool only_operands = false;
    for (std::size_t i = 0; i < args.size(); ++i) {
      const std::string& arg = args[i];
      if (only_operands || arg.empty() || arg[0] != '-' || arg == "-") {
        operands.push_back(arg);
        continue;
      }
      if (arg == "--") {
        only_operands = true;
        continue;
      }
      const Option* option = Find(arg);
      if (option == nullptr) {
        return Unexpected(ErrorCode::kInvalidArgument,
                          "unknown option '" + arg + "'");
      }
      if (option->flag != nullptr) {
        *option->flag = true;
        continue;
      }
      if (i + 1 >= args.size()) {
        return Unexpected(ErrorCode::kInvalidArgument,
                          option->name + " needs a value");
      }
      if (!given.insert(option->name).second) {
        return Unexpected(ErrorCode::kInvalidArgument,
                          option->name + " given twice");
      }
      if (auto read = option->read(args[++i]); !read) {
        return Unexpected(read.error());
      }
    }
    return operands;
  }

 private:
  struct Option {
    std::string name;
    std::string alias;
    Reader read;  // an option with a value
    bool* flag;   // a flag
  };

  template <typename Int>
  ArgumentParser& IntegerAtLeast(const std::string& name, Int* into,
                                 long long least, const char* what) {
    return Value(name, [=](const std::string& value) -> Expected<void> {
      std::size_t used = 0;
      long long n = 0;
      try {
        n = std::stoll(value, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      constexpr auto kMost =
          static_cast<unsigned long long>(std::numeric_limits<Int>::max());
      if (used == 0 || used != value.size() || n < least ||
          (n > 0 && static_cast<unsigned long long>(n) > kMost)) {
        return Unexpected(ErrorCode::kInvalidArgument,
                          name + " needs " + what + ", not '" + value + "'");
      }
      *into = static_cast<Int>(n);
      return {};
    });
  }

  const Option* Find(const std::string& arg) const {
    for (const Option& option : options_) {
      if (arg == option.name ||
          (!option.alias.empty() && arg == option.alias)) {
        return &option;
      }
    }
    return nullptr;
  }

  std::vector<Option> options_;
};

}  // namespace nmr_deliberation

#endif  // NMR_DELIBERATION_COMMON_ARGUMENTS_H_
