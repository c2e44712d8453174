#include "brute_force.h"

#include <algorithm>
#include <sstream>

namespace nmr_deliberation::reasoning::reference {
namespace {

LiteralSet Bit(int literal) { return LiteralSet{1} << literal; }

LiteralSet SetOf(const std::vector<int>& literals) {
  LiteralSet set = 0;
  for (int literal : literals) set |= Bit(literal);
  return set;
}

bool Holds(LiteralSet set, const std::vector<int>& conjunction) {
  const LiteralSet needed = SetOf(conjunction);
  return (set & needed) == needed;
}

std::string Conjunction(const std::vector<int>& literals) {
  if (literals.empty()) return "true";
  std::string text;
  for (std::size_t i = 0; i < literals.size(); ++i) {
    if (i > 0) text += ", ";
    text += LiteralName(literals[i]);
  }
  return text;
}

int RandomLiteral(std::mt19937& random, int atoms) {
  std::uniform_int_distribution<int> atom(0, atoms - 1);
  std::uniform_int_distribution<int> sign(0, 1);
  return 2 * atom(random) + sign(random);
}

std::vector<int> RandomConjunction(std::mt19937& random, int atoms,
                                   int max_size) {
  std::uniform_int_distribution<int> size(1, max_size);
  std::vector<int> literals;
  const int n = size(random);
  for (int i = 0; i < n; ++i) {
    const int literal = RandomLiteral(random, atoms);
    if (std::find(literals.begin(), literals.end(), literal) ==
        literals.end()) {
      literals.push_back(literal);
    }
  }
  return literals;
}

}  // namespace

LiteralSet Closure(const Theory& theory, LiteralSet set) {
  bool changed = true;
  while (changed) {
    changed = false;
    for (const WRule& rule : theory.rules) {
      if ((set & Bit(rule.head)) == 0 && Holds(set, rule.body)) {
        set |= Bit(rule.head);
        changed = true;
      }
    }
  }
  return set;
}

bool Consistent(LiteralSet set) {
  if (set & Bit(kFalse)) return false;
  const LiteralSet positives = set & 0x5555u;
  const LiteralSet negatives = (set >> 1) & 0x5555u;
  return (positives & negatives) == 0;
}

LiteralSet ObservationSet(const Theory& theory) {
  return SetOf(theory.observations);
}

LiteralSet Gamma(const Theory& theory, LiteralSet candidate) {
  // Which consequents are justified against the fixed candidate E.
  std::vector<bool> justified;
  for (const Default& d : theory.defaults) {
    justified.push_back(
        Consistent(Closure(theory, candidate | Bit(d.consequent))));
  }
  LiteralSet t = Closure(theory, ObservationSet(theory));
  bool changed = true;
  while (changed) {
    changed = false;
    for (std::size_t i = 0; i < theory.defaults.size(); ++i) {
      const Default& d = theory.defaults[i];
      if (justified[i] && (t & Bit(d.consequent)) == 0 &&
          Holds(t, d.prerequisite)) {
        t = Closure(theory, t | Bit(d.consequent));
        changed = true;
      }
    }
  }
  return t;
}

std::set<LiteralSet> AllExtensions(const Theory& theory) {
  std::set<LiteralSet> extensions;
  const LiteralSet base = ObservationSet(theory);
  if (!Consistent(Closure(theory, base))) return extensions;
  const std::size_t n = theory.defaults.size();
  for (std::uint32_t subset = 0; subset < (1u << n); ++subset) {
    LiteralSet candidate = base;
    for (std::size_t i = 0; i < n; ++i) {
      if (subset & (1u << i)) candidate |= Bit(theory.defaults[i].consequent);
    }
    candidate = Closure(theory, candidate);
    if (Consistent(candidate) && Gamma(theory, candidate) == candidate) {
      extensions.insert(candidate);
    }
  }
  return extensions;
}

LiteralSet PriorityExtension(const Theory& theory) {
  LiteralSet e = Closure(theory, ObservationSet(theory));
  bool applied = true;
  while (applied) {
    applied = false;
    for (const Default& d : theory.defaults) {
      if ((e & Bit(d.consequent)) != 0 || !Holds(e, d.prerequisite)) continue;
      const LiteralSet next = Closure(theory, e | Bit(d.consequent));
      if (Consistent(next)) {
        e = next;
        applied = true;
        break;
      }
    }
  }
  return e;
}

std::string LiteralName(int literal) {
  if (literal == kFalse) return "false";
  return std::string(literal % 2 ? "~" : "") + "p" +
         std::to_string(literal / 2);
}

std::vector<std::string> LiteralNames(LiteralSet set) {
  std::vector<std::string> names;
  for (int literal = 0; literal <= kFalse; ++literal) {
    if (set & Bit(literal)) names.push_back(LiteralName(literal));
  }
  std::sort(names.begin(), names.end());
  return names;
}

std::string ToString(LiteralSet set) {
  std::string text = "{";
  const std::vector<std::string> names = LiteralNames(set);
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) text += ", ";
    text += names[i];
  }
  return text + "}";
}

std::string RuleFileText(const Theory& theory) {
  std::ostringstream out;
  out << "% A random propositional theory over " << theory.atoms << " atoms.\n";
  const std::size_t n = std::max(theory.rules.size(), theory.defaults.size());
  for (std::size_t i = 0; i < n; ++i) {
    if (i < theory.defaults.size()) {
      const Default& d = theory.defaults[i];
      out << "d" << i << " :: " << Conjunction(d.prerequisite) << " :> "
          << LiteralName(d.consequent) << ".\n";
    }
    if (i < theory.rules.size()) {
      const WRule& rule = theory.rules[i];
      out << "w" << i << " :: " << Conjunction(rule.body) << " -> "
          << LiteralName(rule.head) << ".\n";
    }
  }
  return out.str();
}

std::vector<std::string> ObservationLiterals(const Theory& theory) {
  std::vector<std::string> literals;
  for (int literal : theory.observations) {
    literals.push_back(LiteralName(literal));
  }
  return literals;
}

Theory RandomTheory(std::mt19937& random, const GeneratorLimits& limits) {
  Theory theory;
  theory.atoms =
      std::uniform_int_distribution<int>(1, limits.max_atoms)(random);
  const int observations =
      std::uniform_int_distribution<int>(0, limits.max_observations)(random);
  for (int i = 0; i < observations; ++i) {
    const int literal = RandomLiteral(random, theory.atoms);
    if (std::find(theory.observations.begin(), theory.observations.end(),
                  literal) == theory.observations.end()) {
      theory.observations.push_back(literal);
    }
  }
  const int rules =
      std::uniform_int_distribution<int>(0, limits.max_rules)(random);
  std::uniform_int_distribution<int> percent(0, 99);
  for (int i = 0; i < rules; ++i) {
    WRule rule;
    // A few static facts (body true), a few constraints (head false).
    if (percent(random) >= 5) {
      rule.body = RandomConjunction(random, theory.atoms, limits.max_body);
    }
    rule.head =
        percent(random) < 10 ? kFalse : RandomLiteral(random, theory.atoms);
    theory.rules.push_back(rule);
  }
  const int defaults =
      std::uniform_int_distribution<int>(0, limits.max_defaults)(random);
  for (int i = 0; i < defaults; ++i) {
    Default d;
    if (percent(random) >= 40) {
      d.prerequisite = RandomConjunction(random, theory.atoms, 2);
    }
    d.consequent = RandomLiteral(random, theory.atoms);
    theory.defaults.push_back(d);
  }
  return theory;
}

Theory ConflictingTheory(std::mt19937& random) {
  Theory theory;
  theory.atoms = std::uniform_int_distribution<int>(2, kMaxAtoms)(random);
  std::uniform_int_distribution<int> percent(0, 99);
  std::uniform_int_distribution<int> atom(0, theory.atoms - 1);
  std::uniform_int_distribution<int> sign(0, 1);
  // The chain along the atoms.
  for (int i = 0; i + 1 < theory.atoms; ++i) {
    if (percent(random) < 75) {
      theory.rules.push_back(
          WRule{{2 * i + sign(random)}, 2 * (i + 1) + sign(random)});
    }
  }
  // A few other rules, some of them constraints.
  const int others = std::uniform_int_distribution<int>(0, 3)(random);
  for (int i = 0; i < others; ++i) {
    WRule rule;
    rule.body = RandomConjunction(random, theory.atoms, 2);
    rule.head =
        percent(random) < 30 ? kFalse : RandomLiteral(random, theory.atoms);
    theory.rules.push_back(rule);
  }
  while (static_cast<int>(theory.defaults.size()) < kMaxDefaults &&
         percent(random) < 90) {
    Default d;
    if (percent(random) < 40)
      d.prerequisite = {RandomLiteral(random, theory.atoms)};
    d.consequent = 2 * atom(random) + sign(random);
    theory.defaults.push_back(d);
    if (static_cast<int>(theory.defaults.size()) < kMaxDefaults &&
        percent(random) < 60) {
      // Its opposite, under a prerequisite of its own.
      Default opposite;
      if (percent(random) < 40) {
        opposite.prerequisite = {RandomLiteral(random, theory.atoms)};
      }
      opposite.consequent = d.consequent ^ 1;
      theory.defaults.push_back(opposite);
    }
  }
  if (percent(random) < 30) {
    theory.observations.push_back(RandomLiteral(random, theory.atoms));
  }
  return theory;
}

Theory BlockTheory(std::mt19937& random) {
  Theory theory;
  const int blocks = std::uniform_int_distribution<int>(2, 4)(random);
  const int width = kMaxAtoms / blocks;  // atoms per block
  theory.atoms = blocks * width;
  std::uniform_int_distribution<int> percent(0, 99);
  std::uniform_int_distribution<int> sign(0, 1);
  auto add_default = [&theory](std::vector<int> pre, int consequent) {
    if (static_cast<int>(theory.defaults.size()) < kMaxDefaults) {
      theory.defaults.push_back(Default{std::move(pre), consequent});
    }
  };
  for (int b = 0; b < blocks; ++b) {
    const int first = b * width;
    const int last = first + width - 1;
    // The chain p_first -> ... -> p_last, each link of either sign.
    int literal = 2 * first;
    for (int a = first; a < last; ++a) {
      const int next = 2 * (a + 1) + sign(random);
      theory.rules.push_back(WRule{{literal}, next});
      literal = next;
    }
    // A default at the chain's start, one against its end (blocked by the
    // chain, or blocking its start), sometimes a third on the start's
    // opposite.
    add_default({}, 2 * first);
    add_default({}, literal ^ 1);
    if (percent(random) < 40) add_default({}, 2 * first + 1);
  }
  // Now and then a bridge between two blocks: a rule or a constraint.
  const int bridges = percent(random) < 50 ? 0 : 1 + percent(random) % 2;
  std::uniform_int_distribution<int> block(0, blocks - 1);
  for (int i = 0; i < bridges; ++i) {
    const int from = block(random), to = block(random);
    const int a = 2 * (from * width + percent(random) % width) + sign(random);
    const int c = 2 * (to * width + percent(random) % width) + sign(random);
    if (percent(random) < 50) {
      theory.rules.push_back(WRule{{a}, c});
    } else {
      theory.rules.push_back(WRule{{a, c}, kFalse});
    }
  }
  if (percent(random) < 20) {
    theory.observations.push_back(RandomLiteral(random, theory.atoms));
  }
  return theory;
}

}  // namespace nmr_deliberation::reasoning::reference
