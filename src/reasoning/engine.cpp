// The embedded SWI-Prolog behind Engine (engine.h). Every PL_* call of the
// package is in this file. The Prolog side (rules/nmr/engine.pl) answers
// each request with ok(...) or error(Code, Message) and never throws; the
// query is still opened with PL_Q_CATCH_EXCEPTION so that an exception
// raised outside its guard (a resource error while unwinding, say) becomes
// an error value too.
#include "nmr_deliberation/reasoning/engine.h"

#include <SWI-Prolog.h>
#include <pthread.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <climits>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "nmr_deliberation/common/utf8.h"

namespace nmr_deliberation::reasoning {
namespace {

// One Engine at a time; Prolog itself is initialised once per process, on
// the thread that created the first Engine.
bool g_engine_alive = false;
bool g_prolog_initialised = false;
std::thread::id g_prolog_thread;

// Discards the terms and bindings a request created, and the text buffers
// of its PL_get_nchars() calls: outside a foreign predicate nothing else
// releases those, and the process would grow with every literal read.
class ForeignFrame {
 public:
  ForeignFrame() : frame_(PL_open_foreign_frame()) {
    PL_mark_string_buffers(&strings_);
  }
  ~ForeignFrame() {
    PL_release_string_buffers_from_mark(strings_);
    PL_discard_foreign_frame(frame_);
  }
  ForeignFrame(const ForeignFrame&) = delete;
  ForeignFrame& operator=(const ForeignFrame&) = delete;

 private:
  fid_t frame_;
  buf_mark_t strings_;
};

// SWI-Prolog guards its term reader and writer, which recurse on a term's
// nesting, with a SIGSEGV handler on an alternate stack: an overflow of the
// C stack inside them becomes resource_error(c_stack). Started with
// --no-signals it installs no handler, and a term nested some 20,000 deep
// in a rule file or an observation killed the process. So Prolog is started
// with its signal handling, and every signal but SIGSEGV (and SIGUSR2, which
// it claims either way to wake its threads) is handed back as the host had
// it: SIGINT, SIGTERM, SIGPIPE and the rest stay the host's. SIGSEGV goes
// to HandleSegv(), which gives it to Prolog's handler while the Prolog
// thread is inside a Prolog call, and to the host's handler (the default,
// or a sanitizer's) otherwise.
struct sigaction g_prolog_segv;
struct sigaction g_host_segv;
pthread_t g_prolog_pthread;
volatile sig_atomic_t g_in_prolog = 0;

// Marks the Prolog thread as inside a Prolog call for its lifetime.
class InProlog {
 public:
  InProlog() { ++g_in_prolog; }
  ~InProlog() { --g_in_prolog; }
  InProlog(const InProlog&) = delete;
  InProlog& operator=(const InProlog&) = delete;
};

void CallHandler(const struct sigaction& action, int sig, siginfo_t* info,
                 void* context) {
  if ((action.sa_flags & SA_SIGINFO) != 0) {
    action.sa_sigaction(sig, info, context);
  } else if (action.sa_handler != SIG_DFL && action.sa_handler != SIG_IGN) {
    action.sa_handler(sig);
  } else {
    // The fault happens again on return, and the default action ends the
    // process.
    signal(sig, SIG_DFL);
  }
}

void HandleSegv(int sig, siginfo_t* info, void* context) {
  if (g_in_prolog > 0 && pthread_equal(pthread_self(), g_prolog_pthread)) {
    CallHandler(g_prolog_segv, sig, info, context);
  } else {
    CallHandler(g_host_segv, sig, info, context);
  }
}

// The alternate stack HandleSegv() runs on, on the Prolog thread: larger
// than the one Prolog sets up, for a sanitizer's report.
constexpr std::size_t kSignalStackBytes = std::size_t{256} << 10;

// PL_initialise(), keeping the host's signal dispositions but SIGSEGV's.
bool InitialisePrologWithStackGuard(int argc, char** argv) {
  std::vector<struct sigaction> host(NSIG);
  for (int sig = 1; sig < NSIG; ++sig) sigaction(sig, nullptr, &host[sig]);
  if (!PL_initialise(argc, argv)) return false;
  for (int sig = 1; sig < NSIG; ++sig) {
    if (sig == SIGSEGV || sig == SIGUSR2 || sig == SIGKILL || sig == SIGSTOP) {
      continue;
    }
    sigaction(sig, &host[sig], nullptr);
  }
  g_host_segv = host[SIGSEGV];
  sigaction(SIGSEGV, nullptr, &g_prolog_segv);
  g_prolog_pthread = pthread_self();
  static std::vector<char> signal_stack(kSignalStackBytes);
  stack_t stack{};
  stack.ss_sp = signal_stack.data();
  stack.ss_size = signal_stack.size();
  sigaltstack(&stack, nullptr);
  struct sigaction segv {};
  segv.sa_sigaction = HandleSegv;
  segv.sa_flags = SA_SIGINFO | SA_ONSTACK;
  sigemptyset(&segv.sa_mask);
  sigaction(SIGSEGV, &segv, nullptr);
  // As with --no-signals, collecting garbage stays on this thread.
  return PL_set_prolog_flag("gc_thread", PL_BOOL, FALSE);
}

std::string ExecutablePath() {
  std::array<char, PATH_MAX> buffer{};
  const ssize_t n =
      readlink("/proc/self/exe", buffer.data(), buffer.size() - 1);
  if (n <= 0) return "nmr_deliberation";
  return std::string(buffer.data(), static_cast<std::size_t>(n));
}

// The text of an atom, string or number term. An atom whose text is ASCII
// (every literal the engine hands out, as a rule) is read in place. For
// the others, the buffer PL_get_nchars() may push on the string buffer
// stack is released at once, the text being copied: an extension of a
// large theory reads tens of thousands of texts, and one buffer (over 500
// bytes) each, released only with the request's frame, made the stack tens
// of megabytes, touched afresh at every request.
bool GetText(term_t t, std::string* out) {
  char* s = nullptr;
  std::size_t len = 0;
  atom_t atom;
  if (PL_get_atom(t, &atom)) {
    // NULL for an atom held as wide characters; ISO Latin-1 text beyond
    // ASCII would need re-encoding as UTF-8.
    const char* latin1 = PL_atom_nchars(atom, &len);
    if (latin1 != nullptr && std::all_of(latin1, latin1 + len, [](char c) {
          return static_cast<unsigned char>(c) < 0x80;
        })) {
      out->assign(latin1, len);
      return true;
    }
  }
  buf_mark_t mark;
  PL_mark_string_buffers(&mark);
  const bool ok = PL_get_nchars(
      t, &len, &s,
      CVT_ATOM | CVT_STRING | CVT_INTEGER | CVT_FLOAT | REP_UTF8 | BUF_STACK);
  if (ok) out->assign(s, len);
  PL_release_string_buffers_from_mark(mark);
  return ok;
}

std::string TermText(term_t t) {
  InProlog in_prolog;
  char* s = nullptr;
  std::size_t len = 0;
  if (PL_get_nchars(t, &len, &s,
                    CVT_WRITEQ | CVT_ALL | REP_UTF8 | BUF_DISCARDABLE)) {
    return std::string(s, len);
  }
  return "<unprintable term>";
}

std::string Arg(term_t t, int index) {
  term_t a = PL_new_term_ref();
  std::string text;
  if (!PL_get_arg(index, t, a) || !GetText(a, &text)) return std::string();
  return text;
}

bool IsFunctor(term_t t, const char* name, int arity) {
  atom_t atom = 0;
  std::size_t got = 0;
  return PL_get_name_arity(t, &atom, &got) &&
         got == static_cast<std::size_t>(arity) &&
         std::string(PL_atom_chars(atom)) == name;
}

// error(resource_error(What), _): a Prolog stack, the C stack or memory ran
// out.
bool IsResourceError(term_t exception) {
  term_t formal = PL_new_term_ref();
  return IsFunctor(exception, "error", 2) && PL_get_arg(1, exception, formal) &&
         IsFunctor(formal, "resource_error", 1);
}

// Calls each element of a Prolog list.
template <typename F>
bool ForEach(term_t list, F&& f) {
  term_t tail = PL_copy_term_ref(list);
  term_t head = PL_new_term_ref();
  while (PL_get_list(tail, head, tail)) {
    if (!f(head)) return false;
  }
  return PL_get_nil(tail);
}

bool PutStringList(term_t list, const std::vector<std::string>& items) {
  term_t head = PL_new_term_ref();
  if (!PL_put_nil(list)) return false;
  for (auto it = items.rbegin(); it != items.rend(); ++it) {
    if (!PL_put_chars(head, PL_STRING | REP_UTF8, it->size(), it->data()) ||
        !PL_cons_list(list, head, list)) {
      return false;
    }
  }
  return true;
}

// An error for the first of `texts` that is not UTF-8.
Expected<void> CheckUtf8(const std::vector<std::string>& texts) {
  for (const std::string& text : texts) {
    if (const auto offset = InvalidUtf8Offset(text)) {
      constexpr std::size_t kShown = 60;
      return Unexpected(ErrorCode::kSyntax,
                        "literal \"" +
                            text.substr(0, std::min(*offset, kShown)) +
                            "...\": " + DescribeInvalidUtf8(text, *offset));
    }
  }
  return {};
}

ErrorCode CodeOf(const std::string& name) {
  if (name == "syntax") return ErrorCode::kSyntax;
  if (name == "semantic") return ErrorCode::kSemantic;
  if (name == "io") return ErrorCode::kIo;
  if (name == "invalid_argument") return ErrorCode::kInvalidArgument;
  if (name == "resource") return ErrorCode::kResource;
  if (name == "prolog") return ErrorCode::kProlog;
  return ErrorCode::kInternal;
}

Unexpected Malformed(const char* what) {
  return Unexpected(
      ErrorCode::kInternal,
      std::string("unexpected reply from the Prolog side to ") + what);
}

// Building the arguments of a request failed: a Prolog stack ran out
// (the exception is pending and is cleared here, so that the next request
// starts afresh), or the terms could not be built.
Unexpected ArgumentsFailed(const char* what) {
  if (term_t exception = PL_exception(0); exception != 0) {
    const std::string text = TermText(exception);
    const bool resource = IsResourceError(exception);
    PL_clear_exception();
    if (resource) {
      return Unexpected(ErrorCode::kResource,
                        std::string("Prolog ran out of a resource building "
                                    "the arguments of ") +
                            what + ": " + text);
    }
    return Unexpected(
        ErrorCode::kProlog,
        std::string("building the arguments of ") + what + " raised " + text);
  }
  return Malformed(what);
}

bool ReadDerivation(term_t t, Derivation* out) {
  // d(Literal, Label, Kind, Premises)
  if (!IsFunctor(t, "d", 4)) return false;
  out->literal = Arg(t, 1);
  out->rule = Arg(t, 2);
  out->by_default = Arg(t, 3) == "default";
  term_t premises = PL_new_term_ref();
  if (!PL_get_arg(4, t, premises)) return false;
  if (IsFunctor(premises, "cut", 0)) {
    out->truncated = true;
    return true;
  }
  return ForEach(premises, [out](term_t p) {
    Derivation d;
    if (!ReadDerivation(p, &d)) return false;
    out->premises.push_back(std::move(d));
    return true;
  });
}

// The length of a proper list, 0 for anything else.
std::size_t ListLength(term_t list) {
  std::size_t length = 0;
  return PL_skip_list(list, 0, &length) == PL_LIST ? length : 0;
}

// Appends the texts of a list of atoms or strings.
bool AppendTexts(term_t list, std::vector<std::string>* out) {
  return ForEach(list, [out](term_t item) {
    std::string text;
    if (!GetText(item, &text)) return false;
    out->push_back(std::move(text));
    return true;
  });
}

// `static_literals` are those of the static level, which every extension
// begins with; the reply holds the literals beyond them.
bool ReadExtension(term_t t, const std::vector<Literal>& static_literals,
                   Extension* out) {
  // extension(Literals, [app(Label, C)], [blk(Label, C, BL, BR)])
  if (!IsFunctor(t, "extension", 3)) return false;
  term_t a = PL_new_term_ref();
  // Sized first, rather than grown one reallocation at a time.
  if (!PL_get_arg(1, t, a)) return false;
  out->literals.reserve(static_literals.size() + ListLength(a));
  out->literals = static_literals;
  if (!PL_get_arg(2, t, a)) return false;
  out->applied.reserve(ListLength(a));
  if (!PL_get_arg(3, t, a)) return false;
  out->blocked.reserve(ListLength(a));
  if (!PL_get_arg(1, t, a) || !AppendTexts(a, &out->literals)) return false;
  if (!PL_get_arg(2, t, a) || !ForEach(a, [out](term_t x) {
        out->applied.push_back(AppliedDefault{Arg(x, 1), Arg(x, 2)});
        return true;
      })) {
    return false;
  }
  return PL_get_arg(3, t, a) && ForEach(a, [out](term_t x) {
           out->blocked.push_back(
               BlockedDefault{Arg(x, 1), Arg(x, 2), Arg(x, 3), Arg(x, 4)});
           return true;
         });
}

// inconsistent(Positive, Negative), Negative `none` for `false`.
bool ReadConflict(term_t t, std::optional<Conflict>* out) {
  if (!IsFunctor(t, "inconsistent", 2)) return false;
  Conflict conflict;
  term_t a = PL_new_term_ref();
  if (!PL_get_arg(1, t, a) || !ReadDerivation(a, &conflict.positive)) {
    return false;
  }
  if (!PL_get_arg(2, t, a)) return false;
  if (!IsFunctor(a, "none", 0) && !ReadDerivation(a, &conflict.negative)) {
    return false;
  }
  *out = std::move(conflict);
  return true;
}

// result(Label, File, Line, counts(Space, Cone, Pruned, Evaluated), V)
// with V one of holds, undecided(Why), fails(N, [cx(Obs, Extra, Off)]).
bool ReadPropertyResult(term_t t, std::vector<PropertyResult>* out) {
  if (!IsFunctor(t, "result", 5)) return false;
  PropertyResult result;
  result.label = Arg(t, 1);
  result.file = Arg(t, 2);
  term_t a = PL_new_term_ref();
  term_t b = PL_new_term_ref();
  if (!PL_get_arg(3, t, a) || !PL_get_integer(a, &result.line)) return false;
  if (!PL_get_arg(4, t, a) || !IsFunctor(a, "counts", 4)) return false;
  double* counts[] = {&result.space, &result.cone, &result.pruned};
  for (int i = 0; i < 3; ++i) {
    if (!PL_get_arg(i + 1, a, b) || !PL_get_float(b, counts[i])) return false;
  }
  int64_t evaluated = 0;
  if (!PL_get_arg(4, a, b) || !PL_get_int64(b, &evaluated)) return false;
  result.evaluated = static_cast<std::uint64_t>(evaluated);
  if (!PL_get_arg(5, t, a)) return false;
  if (IsFunctor(a, "holds", 0)) {
    result.verdict = "holds";
  } else if (IsFunctor(a, "undecided", 1)) {
    result.verdict = "undecided";
    result.why = Arg(a, 1);
  } else if (IsFunctor(a, "fails", 2)) {
    result.verdict = "fails";
    int64_t violations = 0;
    if (!PL_get_arg(1, a, b) || !PL_get_int64(b, &violations)) return false;
    result.violations = static_cast<std::uint64_t>(violations);
    if (!PL_get_arg(2, a, b) || !ForEach(b, [&result](term_t cx) {
          Counterexample c;
          term_t part = PL_new_term_ref();
          if (!IsFunctor(cx, "cx", 3) || !PL_get_arg(1, cx, part) ||
              !AppendTexts(part, &c.observations) || !PL_get_arg(2, cx, part) ||
              !AppendTexts(part, &c.extra) || !PL_get_arg(3, cx, part) ||
              !AppendTexts(part, &c.offending)) {
            return false;
          }
          result.counterexamples.push_back(std::move(c));
          return true;
        })) {
      return false;
    }
  } else {
    return false;
  }
  out->push_back(std::move(result));
  return true;
}

}  // namespace

class Engine::Impl {
 public:
  explicit Impl(EngineOptions options) : options_(std::move(options)) {}

  ~Impl() { g_engine_alive = false; }

  Expected<void> Start() {
    if (!g_prolog_initialised) {
      const std::string stack = "--stack-limit=" +
                                std::to_string(std::max<std::size_t>(
                                    options_.stack_limit_bytes >> 10, 1024)) +
                                "k";
      // No init file and no packs: nothing but the engine's own modules runs.
      std::vector<std::string> args = {
          ExecutablePath(), "-q", "--no-tty", "--no-packs", "-f",
          "none",           stack};
      std::vector<char*> argv;
      argv.reserve(args.size() + 1);
      for (std::string& arg : args) argv.push_back(arg.data());
      argv.push_back(nullptr);
      if (!InitialisePrologWithStackGuard(static_cast<int>(args.size()),
                                          argv.data())) {
        return Unexpected(ErrorCode::kProlog,
                          "SWI-Prolog could not be initialised");
      }
      g_prolog_initialised = true;
      g_prolog_thread = std::this_thread::get_id();
    }
    const std::string file = options_.nmr_dir + "/engine.pl";
    if (access(file.c_str(), R_OK) != 0) {
      return Unexpected(ErrorCode::kIo,
                        file +
                            ": cannot read the engine's Prolog module "
                            "(EngineOptions::nmr_dir)");
    }
    {
      ForeignFrame frame;
      term_t arg = PL_new_term_ref();
      if (!PL_put_chars(arg, PL_ATOM | REP_UTF8, file.size(), file.data())) {
        return Unexpected(ErrorCode::kInternal, "cannot build a term");
      }
      term_t ignored = 0;
      Expected<void> loaded = Call("user", "use_module", 1, arg, &ignored);
      if (!loaded) {
        return Unexpected(loaded.error().code,
                          file + ": " + loaded.error().message);
      }
    }
    ForeignFrame frame;
    term_t args = PL_new_term_refs(1);
    if (!PL_put_int64(args, static_cast<int64_t>(options_.stack_limit_bytes))) {
      return Unexpected(ErrorCode::kInternal, "cannot build a term");
    }
    term_t ignored = 0;
    Expected<void> set =
        Call("nmr_engine", "api_set_stack_limit", 1, args, &ignored);
    if (!set) return set;
    // A new Engine starts from an empty theory and no observations.
    if (Expected<TheoryInfo> reset = LoadTheory({}); !reset) {
      return Unexpected(reset.error());
    }
    if (Expected<void> cleared = SetStaticFacts({}); !cleared) {
      return cleared;
    }
    if (Expected<void> cleared = SetObservations({}); !cleared) {
      return cleared;
    }
    return {};
  }

  Expected<void> CheckThread() const {
    if (std::this_thread::get_id() != g_prolog_thread) {
      return Unexpected(ErrorCode::kInvalidArgument,
                        "the Engine was used from a thread other than the "
                        "one that created it");
    }
    return {};
  }

  Expected<TheoryInfo> LoadTheory(const std::vector<std::string>& files) {
    if (Expected<void> ok = CheckThread(); !ok) return Unexpected(ok.error());
    ForeignFrame frame;
    term_t args = PL_new_term_refs(2);
    if (!PutStringList(args, files)) return ArgumentsFailed("load");
    term_t reply = 0;
    if (Expected<void> ok = Call("nmr_engine", "api_load", 2, args, &reply);
        !ok) {
      return Unexpected(ok.error());
    }
    term_t value = PL_new_term_ref();
    if (Expected<void> ok = Reply(reply, value, nullptr); !ok) {
      return Unexpected(ok.error());
    }
    // info(Files, Defaults, WRules, Hash)
    TheoryInfo info;
    info.files = files;
    int64_t defaults = 0;
    int64_t w_rules = 0;
    term_t a = PL_new_term_ref();
    if (!IsFunctor(value, "info", 4) || !PL_get_arg(2, value, a) ||
        !PL_get_int64(a, &defaults) || !PL_get_arg(3, value, a) ||
        !PL_get_int64(a, &w_rules)) {
      return Malformed("load");
    }
    info.defaults = static_cast<std::size_t>(defaults);
    info.w_rules = static_cast<std::size_t>(w_rules);
    info.hash = Arg(value, 4);
    return info;
  }

  Expected<void> SetStaticFacts(const std::vector<Literal>& literals) {
    return SetGiven("api_set_static_facts", literals);
  }

  Expected<void> SetObservations(const std::vector<Literal>& literals) {
    return SetGiven("api_set_observations", literals);
  }

  Expected<ExtensionResult> ComputeExtension(
      const std::vector<Literal>& extra) {
    if (Expected<void> ok = CheckThread(); !ok) return Unexpected(ok.error());
    if (Expected<void> ok = CheckUtf8(extra); !ok) {
      return Unexpected(ok.error());
    }
    const auto start = std::chrono::steady_clock::now();
    ForeignFrame frame;
    term_t args = PL_new_term_refs(4);
    if (!PutStringList(args, extra) ||
        !PL_put_int64(args + 1, static_serial_) ||
        !PL_put_int64(args + 2, options_.inference_limit)) {
      return ArgumentsFailed("extension");
    }
    term_t reply = 0;
    if (Expected<void> ok =
            Call("nmr_engine", "api_extension", 4, args, &reply);
        !ok) {
      return Unexpected(ok.error());
    }
    term_t value = PL_new_term_ref();
    ExtensionResult result;
    if (Expected<void> ok = Reply(reply, value, &result.cost.inferences); !ok) {
      return Unexpected(ok.error());
    }
    term_t inner = PL_new_term_ref();
    if (!ReadStatic(value, inner) ||
        (!ReadConflict(inner, &result.inconsistency) &&
         !ReadExtension(inner, static_literals_, &result.extension))) {
      return Malformed("extension");
    }
    result.cost.time_ms = MillisecondsSince(start);
    return result;
  }

  Expected<AllExtensionsResult> ComputeAllExtensions(std::size_t max_count) {
    if (Expected<void> ok = CheckThread(); !ok) return Unexpected(ok.error());
    if (max_count == 0) {
      return Unexpected(ErrorCode::kInvalidArgument,
                        "the bound on the number of extensions must be at "
                        "least 1");
    }
    const auto start = std::chrono::steady_clock::now();
    ForeignFrame frame;
    term_t args = PL_new_term_refs(4);
    if (!PL_put_int64(args, static_cast<int64_t>(max_count)) ||
        !PL_put_int64(args + 1, static_serial_) ||
        !PL_put_int64(args + 2, options_.inference_limit)) {
      return Malformed("all extensions");
    }
    term_t reply = 0;
    if (Expected<void> ok =
            Call("nmr_engine", "api_all_extensions", 4, args, &reply);
        !ok) {
      return Unexpected(ok.error());
    }
    term_t value = PL_new_term_ref();
    AllExtensionsResult result;
    if (Expected<void> ok = Reply(reply, value, &result.cost.inferences); !ok) {
      return Unexpected(ok.error());
    }
    term_t inner = PL_new_term_ref();
    if (!ReadStatic(value, inner)) return Malformed("all extensions");
    if (!ReadConflict(inner, &result.inconsistency)) {
      // all(Extensions, More)
      term_t a = PL_new_term_ref();
      if (!IsFunctor(inner, "all", 2) || !PL_get_arg(1, inner, a) ||
          !ForEach(a, [this, &result](term_t e) {
            Extension extension;
            if (!ReadExtension(e, static_literals_, &extension)) return false;
            result.extensions.push_back(std::move(extension));
            return true;
          })) {
        return Malformed("all extensions");
      }
      result.truncated = Arg(inner, 2) == "true";
      result.multiple = result.extensions.size() > 1 || result.truncated;
    }
    result.cost.time_ms = MillisecondsSince(start);
    return result;
  }

  Expected<Derivation> Explain(const Literal& literal) {
    if (Expected<void> ok = CheckThread(); !ok) return Unexpected(ok.error());
    if (Expected<void> ok = CheckUtf8({literal}); !ok) {
      return Unexpected(ok.error());
    }
    ForeignFrame frame;
    term_t args = PL_new_term_refs(3);
    if (!PL_put_chars(args, PL_STRING | REP_UTF8, literal.size(),
                      literal.data()) ||
        !PL_put_int64(args + 1, options_.inference_limit)) {
      return Malformed("explain");
    }
    term_t reply = 0;
    if (Expected<void> ok = Call("nmr_engine", "api_explain", 3, args, &reply);
        !ok) {
      return Unexpected(ok.error());
    }
    term_t value = PL_new_term_ref();
    int64_t inferences = 0;
    if (Expected<void> ok = Reply(reply, value, &inferences); !ok) {
      return Unexpected(ok.error());
    }
    Derivation derivation;
    if (!ReadDerivation(value, &derivation)) return Malformed("explain");
    return derivation;
  }

  Expected<std::vector<PropertyResult>> CheckProperties(
      const std::vector<std::string>& files, const std::string& property_file,
      const std::vector<std::string>& space, const CheckOptions& options) {
    if (Expected<void> ok = CheckThread(); !ok) return Unexpected(ok.error());
    ForeignFrame frame;
    term_t args = PL_new_term_refs(5);
    term_t option = PL_new_term_ref();
    functor_t max_cases = PL_new_functor(PL_new_atom("max_cases"), 1);
    functor_t max_cx = PL_new_functor(PL_new_atom("max_counterexamples"), 1);
    if (!PutStringList(args, files) ||
        !PL_put_chars(args + 1, PL_STRING | REP_UTF8, property_file.size(),
                      property_file.data()) ||
        !PutStringList(args + 2, space) || !PL_put_nil(args + 3) ||
        !PL_unify_term(option, PL_FUNCTOR, max_cases, PL_INT64,
                       static_cast<int64_t>(options.max_cases)) ||
        !PL_cons_list(args + 3, option, args + 3)) {
      return Malformed("check");
    }
    term_t option2 = PL_new_term_ref();
    if (!PL_unify_term(option2, PL_FUNCTOR, max_cx, PL_INT64,
                       static_cast<int64_t>(options.max_counterexamples)) ||
        !PL_cons_list(args + 3, option2, args + 3)) {
      return Malformed("check");
    }
    for (auto [flag, name] :
         {std::pair{options.all_extensions, "all_extensions"},
          std::pair{options.brute_force, "brute_force"},
          std::pair{options.no_builtins, "no_builtins"}}) {
      if (!flag) continue;
      term_t on = PL_new_term_ref();
      functor_t f = PL_new_functor(PL_new_atom(name), 1);
      if (!PL_unify_term(on, PL_FUNCTOR, f, PL_ATOM, PL_new_atom("true")) ||
          !PL_cons_list(args + 3, on, args + 3)) {
        return Malformed("check");
      }
    }
    term_t reply = 0;
    if (Expected<void> ok = Call("nmr_engine", "api_check", 5, args, &reply);
        !ok) {
      return Unexpected(ok.error());
    }
    term_t value = PL_new_term_ref();
    if (Expected<void> ok = Reply(reply, value, nullptr); !ok) {
      return Unexpected(ok.error());
    }
    std::vector<PropertyResult> results;
    if (!ForEach(value, [&results](term_t r) {
          return ReadPropertyResult(r, &results);
        })) {
      return Malformed("check");
    }
    return results;
  }

  Expected<std::vector<LintFinding>> Lint(
      const std::vector<std::string>& files,
      const std::vector<std::string>& vocabulary) {
    if (Expected<void> ok = CheckThread(); !ok) return Unexpected(ok.error());
    ForeignFrame frame;
    term_t args = PL_new_term_refs(3);
    if (!PutStringList(args, files) || !PutStringList(args + 1, vocabulary)) {
      return Malformed("lint");
    }
    term_t reply = 0;
    if (Expected<void> ok = Call("nmr_engine", "api_lint", 3, args, &reply);
        !ok) {
      return Unexpected(ok.error());
    }
    term_t value = PL_new_term_ref();
    if (Expected<void> ok = Reply(reply, value, nullptr); !ok) {
      return Unexpected(ok.error());
    }
    // [finding(Severity, Check, File, Line, Label, Message)]
    std::vector<LintFinding> findings;
    if (!ForEach(value, [&findings](term_t f) {
          if (!IsFunctor(f, "finding", 6)) return false;
          term_t a = PL_new_term_ref();
          int line = 0;
          if (!PL_get_arg(4, f, a) || !PL_get_integer(a, &line)) return false;
          findings.push_back(LintFinding{Arg(f, 1), Arg(f, 2), Arg(f, 3), line,
                                         Arg(f, 5), Arg(f, 6)});
          return true;
        })) {
      return Malformed("lint");
    }
    return findings;
  }

 private:
  Expected<void> SetGiven(const char* api,
                          const std::vector<Literal>& literals) {
    if (Expected<void> ok = CheckThread(); !ok) return ok;
    if (Expected<void> ok = CheckUtf8(literals); !ok) return ok;
    ForeignFrame frame;
    term_t args = PL_new_term_refs(2);
    if (!PutStringList(args, literals)) {
      return ArgumentsFailed("observations");
    }
    term_t reply = 0;
    if (Expected<void> ok = Call("nmr_engine", api, 2, args, &reply); !ok) {
      return ok;
    }
    term_t value = PL_new_term_ref();
    return Reply(reply, value, nullptr);
  }

  // with(Static, Result): Static is `same` (the static level is still the
  // one numbered static_serial_) or static(Serial, Literals), which
  // replaces the copy kept here. `result` receives Result.
  bool ReadStatic(term_t with, term_t result) {
    if (!IsFunctor(with, "with", 2)) return false;
    term_t a = PL_new_term_ref();
    if (!PL_get_arg(1, with, a)) return false;
    if (!IsFunctor(a, "same", 0)) {
      term_t b = PL_new_term_ref();
      int64_t serial = 0;
      std::vector<Literal> literals;
      if (!IsFunctor(a, "static", 2) || !PL_get_arg(1, a, b) ||
          !PL_get_int64(b, &serial) || !PL_get_arg(2, a, b) ||
          !AppendTexts(b, &literals)) {
        return false;
      }
      static_serial_ = serial;
      static_literals_ = std::move(literals);
    }
    return PL_get_arg(2, with, result);
  }

  static double MillisecondsSince(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(
               std::chrono::steady_clock::now() - t0)
        .count();
  }

  // Calls Module:Name(Args..., Reply) where the last of the `arity`
  // consecutive terms from `args` receives the reply; *reply is that term.
  // Every exception becomes an error.
  Expected<void> Call(const char* module, const char* name, int arity,
                      term_t args, term_t* reply) {
    predicate_t predicate = PL_predicate(name, arity, module);
    qid_t query = PL_open_query(nullptr, PL_Q_CATCH_EXCEPTION | PL_Q_NODEBUG,
                                predicate, args);
    if (query == 0) {
      return Unexpected(ErrorCode::kProlog, "cannot open a Prolog query");
    }
    const int ok = [query] {
      InProlog in_prolog;
      return PL_next_solution(query);
    }();
    Expected<void> result;
    if (!ok) {
      if (term_t exception = PL_exception(query); exception != 0) {
        term_t copy = PL_copy_term_ref(exception);
        std::string text = TermText(copy);
        const bool resource = IsResourceError(copy);
        PL_clear_exception();
        result =
            Unexpected(resource ? ErrorCode::kResource : ErrorCode::kProlog,
                       std::string(module) + ":" + name + " raised " + text);
      } else {
        result = Unexpected(ErrorCode::kProlog,
                            std::string(module) + ":" + name + " failed");
      }
    }
    PL_cut_query(query);
    *reply = args + arity - 1;
    return result;
  }

  // Splits ok(Value) / ok(Value, Inferences) / error(Code, Message).
  static Expected<void> Reply(term_t reply, term_t value,
                              std::int64_t* inferences) {
    term_t a = PL_new_term_ref();
    if (IsFunctor(reply, "error", 2)) {
      return Unexpected(CodeOf(Arg(reply, 1)), Arg(reply, 2));
    }
    if (IsFunctor(reply, "ok", 1) && PL_get_arg(1, reply, value)) return {};
    if (IsFunctor(reply, "ok", 2) && PL_get_arg(1, reply, value) &&
        PL_get_arg(2, reply, a)) {
      int64_t n = 0;
      if (!PL_get_int64(a, &n)) return Malformed("a request");
      if (inferences != nullptr) *inferences = n;
      return {};
    }
    return Unexpected(
        ErrorCode::kInternal,
        "unexpected reply from the Prolog side: " + TermText(reply));
  }

  EngineOptions options_;
  // The static level's literals, as the Prolog side numbered it last.
  int64_t static_serial_ = -1;
  std::vector<Literal> static_literals_;
};

Engine::Engine(Passkey) {}
Engine::~Engine() = default;

Expected<std::unique_ptr<Engine>> Engine::Create(const EngineOptions& options) {
  if (g_engine_alive) {
    return Unexpected(ErrorCode::kInvalidArgument,
                      "an Engine already exists in this process (SWI-Prolog "
                      "is embedded once)");
  }
  if (g_prolog_initialised && std::this_thread::get_id() != g_prolog_thread) {
    return Unexpected(ErrorCode::kInvalidArgument,
                      "SWI-Prolog was initialised on another thread");
  }
  if (options.nmr_dir.empty()) {
    return Unexpected(ErrorCode::kInvalidArgument,
                      "EngineOptions::nmr_dir is empty");
  }
  if (options.inference_limit <= 0) {
    return Unexpected(ErrorCode::kInvalidArgument,
                      "EngineOptions::inference_limit must be positive");
  }
  auto engine = std::make_unique<Engine>(Passkey{});
  engine->impl_ = std::make_unique<Impl>(options);
  g_engine_alive = true;
  if (Expected<void> started = engine->impl_->Start(); !started) {
    return Unexpected(started.error());
  }
  return engine;
}

Expected<TheoryInfo> Engine::LoadTheory(const std::vector<std::string>& files) {
  return impl_->LoadTheory(files);
}

Expected<void> Engine::SetStaticFacts(const std::vector<Literal>& literals) {
  return impl_->SetStaticFacts(literals);
}

Expected<void> Engine::SetObservations(const std::vector<Literal>& literals) {
  return impl_->SetObservations(literals);
}

Expected<ExtensionResult> Engine::ComputeExtension() {
  return impl_->ComputeExtension({});
}

Expected<ExtensionResult> Engine::ComputeExtensionWith(
    const std::vector<Literal>& extra) {
  return impl_->ComputeExtension(extra);
}

Expected<AllExtensionsResult> Engine::ComputeAllExtensions(
    std::size_t max_count) {
  return impl_->ComputeAllExtensions(max_count);
}

Expected<Derivation> Engine::Explain(const Literal& literal) {
  return impl_->Explain(literal);
}

Expected<std::vector<PropertyResult>> Engine::CheckProperties(
    const std::vector<std::string>& files, const std::string& property_file,
    const std::vector<std::string>& space, const CheckOptions& options) {
  return impl_->CheckProperties(files, property_file, space, options);
}

Expected<std::vector<LintFinding>> Engine::Lint(
    const std::vector<std::string>& files,
    const std::vector<std::string>& vocabulary) {
  return impl_->Lint(files, vocabulary);
}

}  // namespace nmr_deliberation::reasoning
