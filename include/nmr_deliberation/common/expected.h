// Expected<T>: a value or the reason it could not be produced.
//
// Every failure that depends on input (a malformed rule file, an unsolvable
// problem, a planner timeout, a bad parameter) is returned as an Error that
// carries a code and a message naming the file, line or field involved.
// Broken invariants are programming errors: accessing the value of an
// Expected that holds an error aborts.
#ifndef NMR_DELIBERATION_COMMON_EXPECTED_H_
#define NMR_DELIBERATION_COMMON_EXPECTED_H_

#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>
#include <utility>
#include <variant>

namespace nmr_deliberation {

enum class ErrorCode {
  kInvalidArgument,  // A caller passed a value outside the contract.
  kIo,               // A file or process could not be read or written.
  kSyntax,           // A rule, PDDL or observation file does not parse.
  kSemantic,         // It parses but violates the language's rules.
  kProlog,           // The Prolog engine raised an exception.
  kResource,         // A bounded resource ran out (stack, memory).
  kTimeout,          // A computation or child process ran out of time.
  kUnsolvable,       // A planning problem has no solution.
  kPlannerFailed,    // A planner process crashed, was missing or misbehaved.
  kInternal,         // A failure this package does not expect.
};

// A short, stable name for a code, for logs and JSON output.
constexpr std::string_view ErrorCodeName(ErrorCode code) {
  switch (code) {
    case ErrorCode::kInvalidArgument:
      return "invalid_argument";
    case ErrorCode::kIo:
      return "io";
    case ErrorCode::kSyntax:
      return "syntax";
    case ErrorCode::kSemantic:
      return "semantic";
    case ErrorCode::kProlog:
      return "prolog";
    case ErrorCode::kResource:
      return "resource";
    case ErrorCode::kTimeout:
      return "timeout";
    case ErrorCode::kUnsolvable:
      return "unsolvable";
    case ErrorCode::kPlannerFailed:
      return "planner_failed";
    case ErrorCode::kInternal:
      return "internal";
  }
  return "unknown";
}

struct Error {
  ErrorCode code;
  std::string message;
};

inline std::string ToString(const Error& error) {
  return std::string(ErrorCodeName(error.code)) + ": " + error.message;
}

// Tag type so that `return Unexpected(code, "...")` reads naturally.
struct Unexpected {
  Unexpected(ErrorCode code, std::string message)
      : error{code, std::move(message)} {}
  explicit Unexpected(Error e) : error(std::move(e)) {}
  Error error;
};

template <typename T>
class [[nodiscard]] Expected {
 public:
  Expected(T value) : storage_(std::move(value)) {}  // NOLINT: implicit
  Expected(Unexpected unexpected)                    // NOLINT: implicit
      : storage_(std::move(unexpected.error)) {}

  bool ok() const { return std::holds_alternative<T>(storage_); }
  explicit operator bool() const { return ok(); }

  const T& value() const& {
    CheckHasValue();
    return std::get<T>(storage_);
  }
  T& value() & {
    CheckHasValue();
    return std::get<T>(storage_);
  }
  T&& value() && {
    CheckHasValue();
    return std::get<T>(std::move(storage_));
  }
  const T& operator*() const& { return value(); }
  T& operator*() & { return value(); }
  const T* operator->() const { return &value(); }
  T* operator->() { return &value(); }

  const Error& error() const {
    if (ok()) {
      std::fprintf(stderr, "Expected::error() called on a value\n");
      std::abort();
    }
    return std::get<Error>(storage_);
  }

 private:
  void CheckHasValue() const {
    if (!ok()) {
      std::fprintf(stderr, "Expected::value() called on an error: %s\n",
                   ToString(std::get<Error>(storage_)).c_str());
      std::abort();
    }
  }

  std::variant<T, Error> storage_;
};

// Expected<void>: success, or an error.
template <>
class [[nodiscard]] Expected<void> {
 public:
  Expected() = default;
  Expected(Unexpected unexpected)  // NOLINT: implicit
      : error_(std::move(unexpected.error)), has_error_(true) {}

  bool ok() const { return !has_error_; }
  explicit operator bool() const { return ok(); }
  const Error& error() const {
    if (!has_error_) {
      std::fprintf(stderr, "Expected<void>::error() called on success\n");
      std::abort();
    }
    return error_;
  }

 private:
  Error error_{ErrorCode::kInternal, ""};
  bool has_error_ = false;
};

}  // namespace nmr_deliberation

#endif  // NMR_DELIBERATION_COMMON_EXPECTED_H_
