// The PDDL parser: a tokenizer that builds S-expressions with their source
// positions, then a reader that interprets them as a domain or a problem and
// checks every name against its declaration.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <map>
#include <set>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

#include "nmr_deliberation/planning/pddl.h"

namespace nmr_deliberation::planning {

std::string ToString(const SourceLocation& location) {
  return location.file + ":" + std::to_string(location.line) + ":" +
         std::to_string(location.column);
}

const Predicate* Domain::FindPredicate(std::string_view name) const {
  for (const Predicate& p : predicates) {
    if (p.name == name) return &p;
  }
  return nullptr;
}

const Action* Domain::FindAction(std::string_view name) const {
  for (const Action& a : actions) {
    if (a.name == name) return &a;
  }
  return nullptr;
}

bool IsSupportedRequirement(std::string_view r) {
  static const char* const kSupported[] = {
      ":strips",
      ":typing",
      ":negative-preconditions",
      ":equality",
      ":disjunctive-preconditions",
      ":existential-preconditions",
      ":universal-preconditions",
      ":quantified-preconditions",
      ":conditional-effects",
      ":adl",
  };
  for (const char* s : kSupported) {
    if (r == s) return true;
  }
  return false;
}

Expected<std::string> ReadTextFile(const std::string& path) {
  // open/read rather than stdio: no FILE and buffer to allocate, the bytes
  // go straight into the string.
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    return Unexpected(ErrorCode::kIo, "cannot open file '" + path + "'");
  }
  std::string text;
  struct stat st;
  if (::fstat(fd, &st) == 0 && S_ISREG(st.st_mode) && st.st_size > 0) {
    text.reserve(static_cast<size_t>(st.st_size) + 4096);
  }
  bool failed = false;
  while (true) {
    if (text.capacity() - text.size() < 4096)
      text.reserve(text.size() * 2 + 4096);
    const size_t size = text.size();
    const size_t room = text.capacity() - size;
    text.resize(text.capacity());
    const ssize_t n = ::read(fd, &text[size], room);
    if (n < 0 && errno == EINTR) {
      text.resize(size);
      continue;
    }
    text.resize(size + (n > 0 ? static_cast<size_t>(n) : 0));
    if (n <= 0) {
      failed = n < 0;
      break;
    }
  }
  ::close(fd);
  if (failed) {
    return Unexpected(ErrorCode::kIo, "cannot read file '" + path + "'");
  }
  return text;
}

namespace {

// An S-expression: an atom (lower-cased) or a list, with where it starts.
struct SExpr {
  bool is_list = false;
  std::string atom;
  std::vector<SExpr> items;
  int line = 0;
  int column = 0;

  SExpr() = default;
  SExpr(SExpr&&) = default;
  SExpr& operator=(SExpr&&) = default;
  SExpr(const SExpr&) = delete;
  SExpr& operator=(const SExpr&) = delete;
  // Frees the tree level by level: the implicit destructor would recurse
  // once per level of nesting.
  ~SExpr() {
    if (items.empty()) return;
    std::vector<std::vector<SExpr>> lists;
    lists.push_back(std::move(items));
    while (!lists.empty()) {
      std::vector<SExpr> list = std::move(lists.back());
      lists.pop_back();
      for (SExpr& e : list) {
        if (!e.items.empty()) lists.push_back(std::move(e.items));
      }
    }  // `list` goes here, its items without items of their own
  }
};

// Character classes of the tokenizer, for the C locale: white space (as
// std::isspace), the characters that end an atom, and lower case.
struct CharTable {
  bool space[256] = {};
  bool ends_atom[256] = {};
  char lower[256] = {};
  CharTable() {
    for (int c = 0; c < 256; ++c) {
      space[c] = c == ' ' || c == '\t' || c == '\n' || c == '\v' || c == '\f' ||
                 c == '\r';
      ends_atom[c] = space[c] || c == '(' || c == ')' || c == ';';
      lower[c] = static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
    }
  }
};
const CharTable kChars;

class Tokenizer {
 public:
  Tokenizer(std::string_view text, const std::string& file)
      : text_(text), file_(file) {}

  // Reads the single top-level expression of the file.
  Expected<SExpr> ReadTop() {
    SkipSpace();
    if (pos_ >= text_.size()) {
      return Error("expected '(' starting a definition, found end of file");
    }
    if (text_[pos_] != '(') {
      return Error("expected '(' starting a definition");
    }
    SExpr top;
    if (auto r = ReadList(&top); !r) return Unexpected(r.error());
    SkipSpace();
    if (pos_ < text_.size()) {
      return Error("expected end of file after the definition");
    }
    return top;
  }

 private:
  // Columns count bytes from 1, as lines do.
  int column() const { return static_cast<int>(pos_ - line_start_) + 1; }

  Unexpected Error(const std::string& what) const {
    return Unexpected(ErrorCode::kSyntax, file_ + ":" + std::to_string(line_) +
                                              ":" + std::to_string(column()) +
                                              ": syntax error: " + what);
  }

  void SkipSpace() {
    const size_t n = text_.size();
    while (pos_ < n) {
      const unsigned char c = static_cast<unsigned char>(text_[pos_]);
      if (c == ';') {
        while (pos_ < n && text_[pos_] != '\n') ++pos_;
      } else if (kChars.space[c]) {
        if (c == '\n') {
          ++line_;
          line_start_ = pos_ + 1;
        }
        ++pos_;
      } else {
        return;
      }
    }
  }

  // At '(' : reads up to the matching ')'. Iterative to bound stack use;
  // lists nested deeper than kMaxPddlNesting are an error, so that the
  // reader, the grounding and the validator, which recurse once per level,
  // never exhaust the stack.
  Expected<void> ReadList(SExpr* out) {
    std::vector<SExpr*> stack;
    out->is_list = true;
    out->line = line_;
    out->column = column();
    ++pos_;
    stack.push_back(out);
    while (!stack.empty()) {
      SkipSpace();
      if (pos_ >= text_.size()) {
        const SExpr* open = stack.back();
        return Error("expected ')' closing the list opened at line " +
                     std::to_string(open->line) + ", column " +
                     std::to_string(open->column) + ", found end of file");
      }
      const char c = text_[pos_];
      if (c == ')') {
        ++pos_;
        stack.pop_back();
        continue;
      }
      SExpr& item = stack.back()->items.emplace_back();
      item.line = line_;
      item.column = column();
      if (c == '(') {
        if (stack.size() >= kMaxPddlNesting) {
          return Error("lists nested deeper than " +
                       std::to_string(kMaxPddlNesting) + " levels");
        }
        item.is_list = true;
        ++pos_;
        stack.push_back(&item);
        continue;
      }
      // An atom: up to white space, a parenthesis or a comment; as in FF's
      // lexer, '?' starts a new name: "(aircraft?a)". No newline inside.
      const size_t begin = pos_;
      size_t end = begin;
      while (end < text_.size()) {
        const unsigned char d = static_cast<unsigned char>(text_[end]);
        if (kChars.ends_atom[d] || (d == '?' && end > begin)) break;
        ++end;
      }
      item.atom.resize(end - begin);
      for (size_t i = begin; i < end; ++i) {
        item.atom[i - begin] =
            kChars.lower[static_cast<unsigned char>(text_[i])];
      }
      pos_ = end;
    }
    return {};
  }

  std::string_view text_;
  const std::string& file_;
  size_t pos_ = 0;
  int line_ = 1;
  size_t line_start_ = 0;  // where line_ begins
};

bool IsAtom(const SExpr& e, const char* s) { return !e.is_list && e.atom == s; }

std::string Describe(const SExpr& e) {
  if (e.is_list) {
    if (e.items.empty()) return "'()'";
    if (!e.items[0].is_list) return "'(" + e.items[0].atom + " ...'";
    return "a list";
  }
  return "'" + e.atom + "'";
}

// Variables in scope while reading an action: name -> types.
using Scope = std::vector<std::pair<std::string, std::vector<std::string>>>;

class Reader {
 public:
  explicit Reader(const std::string& file) : file_(file) {}

  Expected<Domain> ReadDomain(const SExpr& top) {
    Domain domain;
    domain.file = file_;
    domain_ = &domain;
    if (auto r = ExpectHeader(top, "domain", &domain.name); !r) {
      return Unexpected(r.error());
    }
    std::vector<const SExpr*> actions;
    for (size_t i = 2; i < top.items.size(); ++i) {
      const SExpr& section = top.items[i];
      if (!section.is_list || section.items.empty() ||
          section.items[0].is_list) {
        return Syntax(section,
                      "expected a domain section such as "
                      "'(:predicates ...)', found " +
                          Describe(section));
      }
      const std::string& key = section.items[0].atom;
      Expected<void> r;
      if (key == ":requirements") {
        r = ReadRequirements(section, &domain.requirements);
      } else if (key == ":types") {
        r = ReadTypes(section);
      } else if (key == ":constants") {
        r = ReadObjects(section, &domain.constants, "constant");
      } else if (key == ":predicates") {
        r = ReadPredicates(section);
      } else if (key == ":action") {
        actions.push_back(&section);
      } else if (key == ":functions" || key == ":derived" ||
                 key == ":durative-action" || key == ":constraints") {
        r = Semantic(section, "unsupported domain section '" + key + "'");
      } else {
        r = Syntax(section.items[0],
                   "expected a domain section (:requirements, :types, "
                   ":constants, :predicates, :action), found '" +
                       key + "'");
      }
      if (!r) return Unexpected(r.error());
    }
    for (const SExpr* a : actions) {
      if (auto r = ReadAction(*a); !r) return Unexpected(r.error());
    }
    domain_ = nullptr;
    return domain;
  }

  Expected<Problem> ReadProblem(const SExpr& top, const Domain& domain) {
    Problem problem;
    problem.file = file_;
    domain_ = const_cast<Domain*>(&domain);  // read-only use below
    if (auto r = ExpectHeader(top, "problem", &problem.name); !r) {
      return Unexpected(r.error());
    }
    for (const TypeDecl& t : domain.types) declared_types_.insert(t.name);
    for (size_t i = 0; i < domain.predicates.size(); ++i) {
      predicate_index_.emplace(domain.predicates[i].name, i);
    }
    for (const TypedName& c : domain.constants) objects_.insert(c.name);
    bool have_goal = false;
    for (size_t i = 2; i < top.items.size(); ++i) {
      const SExpr& section = top.items[i];
      if (!section.is_list || section.items.empty() ||
          section.items[0].is_list) {
        return Syntax(section,
                      "expected a problem section such as '(:init ...)', "
                      "found " +
                          Describe(section));
      }
      const std::string& key = section.items[0].atom;
      Expected<void> r;
      if (key == ":domain") {
        if (section.items.size() != 2 || section.items[1].is_list) {
          r = Syntax(section, "expected '(:domain NAME)'");
        } else {
          problem.domain_name = section.items[1].atom;
          if (problem.domain_name != domain.name) {
            r = Semantic(section.items[1],
                         "problem is for domain '" + problem.domain_name +
                             "' but the domain file defines '" + domain.name +
                             "'");
          }
        }
      } else if (key == ":requirements") {
        r = ReadRequirements(section, &problem.requirements);
      } else if (key == ":objects") {
        r = ReadObjects(section, &problem.objects, "object");
      } else if (key == ":init") {
        r = ReadInit(section, &problem.init);
      } else if (key == ":goal") {
        if (section.items.size() != 2) {
          r = Syntax(section, "expected '(:goal FORMULA)'");
        } else {
          Scope scope;
          auto g = ReadFormula(section.items[1], &scope);
          if (!g) return Unexpected(g.error());
          problem.goal = std::move(*g);
          have_goal = true;
        }
      } else if (key == ":metric" || key == ":constraints" ||
                 key == ":length") {
        r = Semantic(section, "unsupported problem section '" + key + "'");
      } else {
        r = Syntax(section.items[0],
                   "expected a problem section (:domain, :requirements, "
                   ":objects, :init, :goal), found '" +
                       key + "'");
      }
      if (!r) return Unexpected(r.error());
    }
    if (problem.domain_name.empty()) {
      return Syntax(top, "expected '(:domain NAME)' in the problem");
    }
    if (!have_goal) return Syntax(top, "expected '(:goal ...)' in the problem");
    return problem;
  }

 private:
  SourceLocation Loc(const SExpr& e) const {
    return SourceLocation{file_, e.line, e.column};
  }
  Unexpected Syntax(const SExpr& e, const std::string& what) const {
    return Unexpected(ErrorCode::kSyntax,
                      ToString(Loc(e)) + ": syntax error: " + what);
  }
  Unexpected Semantic(const SExpr& e, const std::string& what) const {
    return Unexpected(ErrorCode::kSemantic, ToString(Loc(e)) + ": " + what);
  }
  static Unexpected SemanticAt(const SourceLocation& at,
                               const std::string& what) {
    return Unexpected(ErrorCode::kSemantic, ToString(at) + ": " + what);
  }

  // An error at the second of two names of `list` (from `begin` on) that
  // are the same: `what` is "parameter", "object", ...
  static Expected<void> CheckDistinct(const std::vector<TypedName>& list,
                                      size_t begin, const char* what) {
    std::unordered_map<std::string_view, const TypedName*> seen;
    for (size_t i = begin; i < list.size(); ++i) {
      auto [it, inserted] = seen.emplace(list[i].name, &list[i]);
      if (!inserted) {
        return SemanticAt(list[i].location,
                          std::string(what) + " '" + list[i].name +
                              "' declared twice (first at line " +
                              std::to_string(it->second->location.line) + ")");
      }
    }
    return {};
  }

  // An error unless the scope, grown by the list `at`, is within bounds.
  Expected<void> CheckScope(const Scope& scope, const SExpr& at) const {
    if (scope.size() <= kMaxPddlVariablesInScope) return {};
    return Semantic(at, "more than " +
                            std::to_string(kMaxPddlVariablesInScope) +
                            " variables in scope");
  }

  // An error naming the cycle if a type is its own ancestor
  // ("a - b  b - a"). Depth-first, iterative, linear in the declarations.
  Expected<void> CheckTypeCycles() const {
    const std::vector<TypeDecl>& types = domain_->types;
    std::unordered_map<std::string_view, size_t> index;
    for (size_t i = 0; i < types.size(); ++i) index.emplace(types[i].name, i);
    enum : char { kNew, kOnPath, kDone };
    std::vector<char> state(types.size(), kNew);
    std::vector<std::pair<size_t, size_t>> path;  // type, next parent
    for (size_t start = 0; start < types.size(); ++start) {
      if (state[start] != kNew) continue;
      path.emplace_back(start, 0);
      state[start] = kOnPath;
      while (!path.empty()) {
        auto& [type, next] = path.back();
        if (next == types[type].parents.size()) {
          state[type] = kDone;
          path.pop_back();
          continue;
        }
        auto it = index.find(types[type].parents[next++]);
        if (it == index.end() || state[it->second] == kDone) continue;
        const size_t parent = it->second;
        if (state[parent] == kNew) {
          state[parent] = kOnPath;
          path.emplace_back(parent, 0);
          continue;
        }
        std::string cycle;
        size_t k = 0;
        while (path[k].first != parent) ++k;
        for (; k < path.size(); ++k) cycle += types[path[k].first].name + " - ";
        cycle += types[parent].name;
        return SemanticAt(types[path.back().first].location,
                          "cyclic types: " + cycle);
      }
    }
    return {};
  }

  Expected<void> ExpectHeader(const SExpr& top, const char* kind,
                              std::string* name) {
    if (top.items.empty() || !IsAtom(top.items[0], "define")) {
      return Syntax(top.items.empty() ? top : top.items[0],
                    "expected 'define'");
    }
    if (top.items.size() < 2 || !top.items[1].is_list ||
        top.items[1].items.size() != 2 ||
        !IsAtom(top.items[1].items[0], kind) || top.items[1].items[1].is_list) {
      return Syntax(top.items.size() < 2 ? top : top.items[1],
                    std::string("expected '(") + kind + " NAME)'");
    }
    *name = top.items[1].items[1].atom;
    return {};
  }

  Expected<void> ReadRequirements(const SExpr& section,
                                  std::vector<std::string>* out) {
    for (size_t i = 1; i < section.items.size(); ++i) {
      const SExpr& r = section.items[i];
      if (r.is_list || r.atom.empty() || r.atom[0] != ':') {
        return Syntax(r, "expected a requirement such as ':strips', found " +
                             Describe(r));
      }
      if (!IsSupportedRequirement(r.atom)) {
        return Semantic(r, "unsupported requirement '" + r.atom + "'");
      }
      out->push_back(r.atom);
    }
    return {};
  }

  // A typed list "a b - t c - (either t1 t2) d" starting at items[first].
  // `variables`: the names must start with '?'; otherwise they must not.
  Expected<void> ReadTypedList(const SExpr& list, size_t first, bool variables,
                               std::vector<TypedName>* out) {
    const size_t begin = out->size();
    size_t pending = begin;  // first name without a type yet
    for (size_t i = first; i < list.items.size(); ++i) {
      const SExpr& e = list.items[i];
      if (IsAtom(e, "-")) {
        if (i + 1 >= list.items.size()) {
          return Syntax(e, "expected a type after '-'");
        }
        if (pending == out->size()) {
          return Syntax(e, "expected a name before '- TYPE'");
        }
        auto types = ReadType(list.items[++i]);
        if (!types) return Unexpected(types.error());
        for (size_t k = pending; k < out->size(); ++k) (*out)[k].types = *types;
        pending = out->size();
        continue;
      }
      if (e.is_list) {
        return Syntax(e, std::string("expected ") +
                             (variables ? "a variable" : "a name") +
                             ", found " + Describe(e));
      }
      const bool is_var = e.atom[0] == '?';
      if (variables != is_var || (is_var && e.atom.size() < 2)) {
        return Syntax(e, std::string("expected ") +
                             (variables ? "a variable '?name'" : "a name") +
                             ", found '" + e.atom + "'");
      }
      out->push_back(TypedName{e.atom, {}, Loc(e)});
    }
    for (size_t k = pending; k < out->size(); ++k) (*out)[k].types = {"object"};
    return {};
  }

  Expected<std::vector<std::string>> ReadType(const SExpr& e) {
    std::vector<std::string> types;
    if (e.is_list) {
      if (e.items.size() < 2 || !IsAtom(e.items[0], "either")) {
        return Syntax(e, "expected a type name or '(either TYPE ...)'");
      }
      for (size_t i = 1; i < e.items.size(); ++i) {
        if (e.items[i].is_list) {
          return Syntax(e.items[i], "expected a type name");
        }
        types.push_back(e.items[i].atom);
      }
    } else {
      types.push_back(e.atom);
    }
    for (size_t i = 0; i < types.size(); ++i) {
      const SExpr& at = e.is_list ? e.items[i + 1] : e;
      if (types[i] != "object" && declared_types_.count(types[i]) == 0) {
        if (reading_types_) {
          pending_parents_.emplace_back(types[i], Loc(at));
        } else {
          return Semantic(at, "undeclared type '" + types[i] + "'");
        }
      }
    }
    return types;
  }

  Expected<void> ReadTypes(const SExpr& section) {
    std::vector<TypedName> list;
    reading_types_ = true;
    // Types may be used as parents before they are declared in the list.
    for (size_t i = 1; i < section.items.size(); ++i) {
      const SExpr& e = section.items[i];
      if (IsAtom(e, "-")) {
        ++i;
        continue;
      }
      if (!e.is_list) declared_types_.insert(e.atom);
    }
    auto r = ReadTypedList(section, 1, false, &list);
    reading_types_ = false;
    if (!r) return r;
    for (const auto& [name, location] : pending_parents_) {
      if (declared_types_.count(name) == 0) {
        // A parent that is not itself declared is declared implicitly, as
        // FF does (e.g. "(:types truck - vehicle)").
        declared_types_.insert(name);
        domain_->types.push_back(TypeDecl{name, {"object"}, location});
      }
    }
    pending_parents_.clear();
    std::unordered_map<std::string_view, int> declared_at;
    for (const TypeDecl& d : domain_->types) {
      declared_at.emplace(d.name, d.location.line);
    }
    for (TypedName& t : list) {
      if (t.name == "object") continue;
      auto [it, inserted] = declared_at.emplace(t.name, t.location.line);
      if (!inserted) {
        return SemanticAt(t.location, "type '" + t.name +
                                          "' declared twice (first at line " +
                                          std::to_string(it->second) + ")");
      }
    }
    for (TypedName& t : list) {
      if (t.name == "object") continue;
      domain_->types.push_back(TypeDecl{t.name, t.types, t.location});
    }
    return CheckTypeCycles();
  }

  Expected<void> ReadObjects(const SExpr& section, std::vector<TypedName>* out,
                             const char* what) {
    const size_t before = out->size();
    if (auto r = ReadTypedList(section, 1, false, out); !r) return r;
    for (size_t i = before; i < out->size(); ++i) {
      const TypedName& o = (*out)[i];
      // Against every section of this kind so far (there may be several).
      auto [it, inserted] = listed_at_.emplace(o.name, o.location.line);
      if (!inserted) {
        return SemanticAt(o.location, std::string(what) + " '" + o.name +
                                          "' declared twice (first at line " +
                                          std::to_string(it->second) + ")");
      }
      objects_.insert(o.name);
    }
    return {};
  }

  Expected<void> ReadPredicates(const SExpr& section) {
    for (size_t i = 1; i < section.items.size(); ++i) {
      const SExpr& e = section.items[i];
      if (!e.is_list || e.items.empty() || e.items[0].is_list) {
        return Syntax(e,
                      "expected a predicate declaration '(NAME ?x ...)', "
                      "found " +
                          Describe(e));
      }
      Predicate p;
      p.name = e.items[0].atom;
      p.location = Loc(e);
      if (p.name == "=" || p.name[0] == '?' || p.name[0] == ':') {
        return Syntax(e.items[0],
                      "expected a predicate name, found '" + p.name + "'");
      }
      if (predicate_index_.count(p.name) > 0) {
        return Semantic(e, "predicate '" + p.name + "' declared twice");
      }
      if (auto r = ReadTypedList(e, 1, true, &p.parameters); !r) return r;
      // Parameters of a predicate only count (IPC's logistics declares
      // "(in ?obj ?obj)"): the same name twice is no error here.
      predicate_index_.emplace(p.name, domain_->predicates.size());
      domain_->predicates.push_back(std::move(p));
    }
    return {};
  }

  Expected<void> ReadAction(const SExpr& section) {
    Action action;
    action.location = Loc(section);
    action.effect.kind = EffectKind::kAnd;
    action.effect.location = action.location;
    action.precondition.location = action.location;
    if (section.items.size() < 2 || section.items[1].is_list) {
      return Syntax(section, "expected an action name after ':action'");
    }
    action.name = section.items[1].atom;
    if (!action_names_.insert(action.name).second) {
      return Semantic(section.items[1],
                      "action '" + action.name + "' declared twice");
    }
    Scope scope;
    bool have_params = false;
    for (size_t i = 2; i < section.items.size(); i += 2) {
      const SExpr& key = section.items[i];
      if (key.is_list ||
          (key.atom != ":parameters" && key.atom != ":precondition" &&
           key.atom != ":effect")) {
        return Syntax(key,
                      "expected ':parameters', ':precondition' or "
                      "':effect', found " +
                          Describe(key));
      }
      if (i + 1 >= section.items.size()) {
        return Syntax(key, "expected a value after '" + key.atom + "'");
      }
      const SExpr& value = section.items[i + 1];
      if (key.atom == ":parameters") {
        if (!value.is_list) {
          return Syntax(value, "expected a parameter list '(?x - TYPE ...)'");
        }
        if (auto r = ReadTypedList(value, 0, true, &action.parameters); !r) {
          return r;
        }
        if (auto r = CheckDistinct(action.parameters, 0, "parameter"); !r) {
          return r;
        }
        for (const TypedName& p : action.parameters) {
          scope.emplace_back(p.name, p.types);
        }
        if (auto r = CheckScope(scope, value); !r) return r;
        have_params = true;
      } else if (key.atom == ":precondition") {
        auto f = ReadFormula(value, &scope);
        if (!f) return Unexpected(f.error());
        action.precondition = std::move(*f);
      } else {
        auto eff = ReadEffect(value, &scope);
        if (!eff) return Unexpected(eff.error());
        action.effect = std::move(*eff);
      }
    }
    (void)have_params;
    domain_->actions.push_back(std::move(action));
    return {};
  }

  Expected<Term> ReadTerm(const SExpr& e, const Scope& scope) {
    if (e.is_list) {
      return Syntax(e,
                    "expected a variable or an object, found " + Describe(e));
    }
    if (e.atom[0] == '?') {
      for (const auto& v : scope) {
        if (v.first == e.atom) return Term{e.atom};
      }
      return Semantic(e, "undeclared parameter '" + e.atom + "'");
    }
    if (objects_.count(e.atom) == 0) {
      bool found = false;
      for (const TypedName& c : domain_->constants) {
        if (c.name == e.atom) found = true;
      }
      if (!found) {
        return Semantic(e, std::string("undeclared ") +
                               (reading_problem_ ? "object" : "constant") +
                               " '" + e.atom + "'");
      }
    }
    return Term{e.atom};
  }

  // (pred t ...) with its arguments checked.
  Expected<void> ReadAtom(const SExpr& e, const Scope& scope,
                          std::string* predicate, std::vector<Term>* terms) {
    if (!e.is_list || e.items.empty() || e.items[0].is_list) {
      return Syntax(
          e, "expected an atom '(PREDICATE ARG ...)', found " + Describe(e));
    }
    *predicate = e.items[0].atom;
    auto found = predicate_index_.find(*predicate);
    const Predicate* p = found == predicate_index_.end()
                             ? nullptr
                             : &domain_->predicates[found->second];
    if (p == nullptr) {
      return Semantic(e.items[0], "undeclared predicate '" + *predicate + "'");
    }
    if (p->parameters.size() != e.items.size() - 1) {
      return Semantic(e, "predicate '" + *predicate + "' takes " +
                             std::to_string(p->parameters.size()) +
                             " argument(s), found " +
                             std::to_string(e.items.size() - 1));
    }
    for (size_t i = 1; i < e.items.size(); ++i) {
      auto t = ReadTerm(e.items[i], scope);
      if (!t) return Unexpected(t.error());
      terms->push_back(std::move(*t));
    }
    return {};
  }

  Expected<Formula> ReadFormula(const SExpr& e, Scope* scope) {
    Formula f;
    f.location = Loc(e);
    if (!e.is_list) {
      return Syntax(e, "expected a formula '(...)', found " + Describe(e));
    }
    if (e.items.empty()) {
      f.kind = FormulaKind::kTrue;
      return f;
    }
    if (e.items[0].is_list) {
      return Syntax(e.items[0], "expected a connective or a predicate name");
    }
    const std::string& head = e.items[0].atom;
    if (head == "and" || head == "or") {
      f.kind = head == "and" ? FormulaKind::kAnd : FormulaKind::kOr;
      for (size_t i = 1; i < e.items.size(); ++i) {
        auto c = ReadFormula(e.items[i], scope);
        if (!c) return c;
        f.children.push_back(std::move(*c));
      }
      return f;
    }
    if (head == "not") {
      if (e.items.size() != 2) {
        return Syntax(e, "expected one formula in '(not ...)'");
      }
      f.kind = FormulaKind::kNot;
      auto c = ReadFormula(e.items[1], scope);
      if (!c) return c;
      f.children.push_back(std::move(*c));
      return f;
    }
    if (head == "imply") {
      if (e.items.size() != 3) {
        return Syntax(e, "expected two formulas in '(imply ...)'");
      }
      f.kind = FormulaKind::kImply;
      for (size_t i = 1; i < 3; ++i) {
        auto c = ReadFormula(e.items[i], scope);
        if (!c) return c;
        f.children.push_back(std::move(*c));
      }
      return f;
    }
    if (head == "exists" || head == "forall") {
      if (e.items.size() != 3 || !e.items[1].is_list) {
        return Syntax(e, "expected '(" + head + " (?x - TYPE ...) FORMULA)'");
      }
      f.kind = head == "exists" ? FormulaKind::kExists : FormulaKind::kForall;
      if (auto r = ReadTypedList(e.items[1], 0, true, &f.variables); !r) {
        return Unexpected(r.error());
      }
      if (auto r = CheckDistinct(f.variables, 0, "variable"); !r) {
        return Unexpected(r.error());
      }
      const size_t depth = scope->size();
      for (const TypedName& v : f.variables) {
        scope->emplace_back(v.name, v.types);
      }
      if (auto r = CheckScope(*scope, e.items[1]); !r) {
        return Unexpected(r.error());
      }
      auto c = ReadFormula(e.items[2], scope);
      scope->resize(depth);
      if (!c) return c;
      f.children.push_back(std::move(*c));
      return f;
    }
    if (head == "=") {
      if (e.items.size() != 3) {
        return Syntax(e, "expected two terms in '(= ...)'");
      }
      f.kind = FormulaKind::kEquals;
      for (size_t i = 1; i < 3; ++i) {
        auto t = ReadTerm(e.items[i], *scope);
        if (!t) return Unexpected(t.error());
        f.terms.push_back(std::move(*t));
      }
      return f;
    }
    if (head == "when" || head == "increase" || head == "decrease" ||
        head == "assign" || head == "<" || head == ">" || head == "<=" ||
        head == ">=") {
      return Semantic(e.items[0], "'" + head + "' is not supported here");
    }
    f.kind = FormulaKind::kAtom;
    if (auto r = ReadAtom(e, *scope, &f.predicate, &f.terms); !r) {
      return Unexpected(r.error());
    }
    return f;
  }

  Expected<Effect> ReadEffect(const SExpr& e, Scope* scope) {
    Effect eff;
    eff.location = Loc(e);
    if (!e.is_list) {
      return Syntax(e, "expected an effect '(...)', found " + Describe(e));
    }
    if (e.items.empty()) {
      eff.kind = EffectKind::kAnd;
      return eff;
    }
    if (e.items[0].is_list) {
      return Syntax(e.items[0],
                    "expected 'and', 'not', 'forall', 'when' or "
                    "a predicate name");
    }
    const std::string& head = e.items[0].atom;
    if (head == "and") {
      eff.kind = EffectKind::kAnd;
      for (size_t i = 1; i < e.items.size(); ++i) {
        auto c = ReadEffect(e.items[i], scope);
        if (!c) return c;
        eff.children.push_back(std::move(*c));
      }
      return eff;
    }
    if (head == "not") {
      if (e.items.size() != 2) {
        return Syntax(e, "expected one atom in '(not ...)'");
      }
      eff.kind = EffectKind::kDelete;
      if (auto r = ReadAtom(e.items[1], *scope, &eff.predicate, &eff.terms);
          !r) {
        return Unexpected(r.error());
      }
      return eff;
    }
    if (head == "forall") {
      if (e.items.size() != 3 || !e.items[1].is_list) {
        return Syntax(e, "expected '(forall (?x - TYPE ...) EFFECT)'");
      }
      eff.kind = EffectKind::kForall;
      if (auto r = ReadTypedList(e.items[1], 0, true, &eff.variables); !r) {
        return Unexpected(r.error());
      }
      if (auto r = CheckDistinct(eff.variables, 0, "variable"); !r) {
        return Unexpected(r.error());
      }
      const size_t depth = scope->size();
      for (const TypedName& v : eff.variables) {
        scope->emplace_back(v.name, v.types);
      }
      if (auto r = CheckScope(*scope, e.items[1]); !r) {
        return Unexpected(r.error());
      }
      auto c = ReadEffect(e.items[2], scope);
      scope->resize(depth);
      if (!c) return c;
      eff.children.push_back(std::move(*c));
      return eff;
    }
    if (head == "when") {
      if (e.items.size() != 3) {
        return Syntax(e, "expected '(when CONDITION EFFECT)'");
      }
      eff.kind = EffectKind::kWhen;
      auto cond = ReadFormula(e.items[1], scope);
      if (!cond) return Unexpected(cond.error());
      eff.condition = std::move(*cond);
      auto c = ReadEffect(e.items[2], scope);
      if (!c) return c;
      eff.children.push_back(std::move(*c));
      return eff;
    }
    if (head == "increase" || head == "decrease" || head == "assign" ||
        head == "scale-up" || head == "scale-down" || head == "or" ||
        head == "exists" || head == "imply" || head == "=") {
      return Semantic(e.items[0],
                      "'" + head + "' is not supported in an effect");
    }
    eff.kind = EffectKind::kAdd;
    if (auto r = ReadAtom(e, *scope, &eff.predicate, &eff.terms); !r) {
      return Unexpected(r.error());
    }
    return eff;
  }

  Expected<void> ReadInit(const SExpr& section, std::vector<GroundAtom>* out) {
    Scope empty;
    for (size_t i = 1; i < section.items.size(); ++i) {
      const SExpr& e = section.items[i];
      if (e.is_list && !e.items.empty() && !e.items[0].is_list &&
          (e.items[0].atom == "=" || e.items[0].atom == "not" ||
           e.items[0].atom == "at")) {
        if (e.items[0].atom == "=") {
          return Semantic(e,
                          "numeric fluents '(= ...)' are not supported "
                          "in ':init'");
        }
        if (e.items[0].atom == "not") {
          return Syntax(e,
                        "expected a ground atom in ':init' (everything "
                        "not listed is false)");
        }
      }
      GroundAtom atom;
      atom.location = Loc(e);
      std::vector<Term> terms;
      if (auto r = ReadAtom(e, empty, &atom.predicate, &terms); !r) return r;
      for (Term& t : terms) atom.args.push_back(std::move(t.name));
      out->push_back(std::move(atom));
    }
    return {};
  }

 public:
  bool reading_problem_ = false;

 private:
  const std::string& file_;
  Domain* domain_ = nullptr;
  std::set<std::string> declared_types_;
  std::unordered_set<std::string> objects_;  // only looked up
  // Lookups that would be linear in the declarations: the index of each
  // predicate in domain_->predicates, the actions read so far.
  std::unordered_map<std::string, size_t> predicate_index_;
  std::unordered_set<std::string> action_names_;
  // The constants or objects this reader listed, with their line.
  std::unordered_map<std::string, int> listed_at_;
  bool reading_types_ = false;
  std::vector<std::pair<std::string, SourceLocation>> pending_parents_;
};

}  // namespace

Expected<Domain> ParseDomain(std::string_view text, const std::string& file) {
  Tokenizer tokenizer(text, file);
  auto top = tokenizer.ReadTop();
  if (!top) return Unexpected(top.error());
  Reader reader(file);
  return reader.ReadDomain(*top);
}

Expected<Domain> ParseDomainFile(const std::string& path) {
  auto text = ReadTextFile(path);
  if (!text) return Unexpected(text.error());
  return ParseDomain(*text, path);
}

Expected<Problem> ParseProblem(std::string_view text, const std::string& file,
                               const Domain& domain) {
  Tokenizer tokenizer(text, file);
  auto top = tokenizer.ReadTop();
  if (!top) return Unexpected(top.error());
  Reader reader(file);
  reader.reading_problem_ = true;
  return reader.ReadProblem(*top, domain);
}

Expected<Problem> ParseProblemFile(const std::string& path,
                                   const Domain& domain) {
  auto text = ReadTextFile(path);
  if (!text) return Unexpected(text.error());
  return ParseProblem(*text, path, domain);
}

std::vector<TypedName> AllObjects(const Domain& domain,
                                  const Problem& problem) {
  std::vector<TypedName> all;
  std::unordered_map<std::string, size_t> index;
  auto add = [&](const TypedName& o) {
    auto it = index.find(o.name);
    if (it == index.end()) {
      index.emplace(o.name, all.size());
      all.push_back(o);
      return;
    }
    for (const std::string& t : o.types) {
      bool have = false;
      for (const std::string& u : all[it->second].types) have |= (u == t);
      if (!have) all[it->second].types.push_back(t);
    }
  };
  for (const TypedName& c : domain.constants) add(c);
  for (const TypedName& o : problem.objects) add(o);
  return all;
}

}  // namespace nmr_deliberation::planning
