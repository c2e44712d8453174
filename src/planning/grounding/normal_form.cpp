#include "normal_form.h"

#include <algorithm>
#include <iterator>
#include <utility>

namespace nmr_deliberation::planning::grounding {

namespace {

Conj Merge(const Conj& a, const Conj& b) {
  Conj out;
  out.reserve(a.size() + b.size());
  std::set_union(a.begin(), a.end(), b.begin(), b.end(),
                 std::back_inserter(out));
  return out;
}

bool HasEmpty(const Dnf& dnf) {
  return std::any_of(dnf.begin(), dnf.end(),
                     [](const Conj& c) { return c.empty(); });
}

}  // namespace

bool NormalForms::Product(Dnf* acc, const Dnf& other) {
  if (other.size() == 1 && other[0].empty()) return true;
  Dnf out;
  size_t bytes = 0;
  for (const Conj& a : *acc) {
    for (const Conj& b : other) {
      out.push_back(Merge(a, b));
      if (out.size() > kMaxNormalForm) return false;
      bytes += Budget::Bytes(out.back());
      if (budget_.Spent(bytes)) return false;
    }
  }
  *acc = std::move(out);
  return true;
}

bool NormalForms::Quantified(const CFormula& f, size_t var, bool conjunctive,
                             bool neg, Dnf* out) {
  if (var == f.slots.size()) {
    Dnf child;
    if (!ToDnf(f.children[0], neg, &child)) return false;
    if (conjunctive) return Product(out, child);
    out->insert(out->end(), child.begin(), child.end());
    return out->size() <= kMaxNormalForm;
  }
  for (int o : f.domains[var]) {
    if (budget_.Spent(0)) return false;
    binding_.slots[f.slots[var]] = o;
    if (!Quantified(f, var + 1, conjunctive, neg, out)) return false;
    if (conjunctive && out->empty()) return true;
  }
  return true;
}

bool NormalForms::AtomDnf(const CFormula& f, bool neg, Dnf* out) {
  if (names_.is_static[f.predicate]) {
    if (InitiallyTrue(f) != neg) out->emplace_back();
    return true;
  }
  if (!names_.added[f.predicate] && !InitiallyTrue(f)) {
    if (neg) out->emplace_back();  // never added, never true
    return true;
  }
  const Key& key = binding_.KeyOf(f);
  out->push_back({neg ? facts_.Negative(key) : facts_.Positive(key)});
  return true;
}

bool NormalForms::ConjunctionDnf(const std::vector<CFormula>& children,
                                 bool neg, Dnf* out) {
  out->emplace_back();
  for (const CFormula& c : children) {
    Dnf child;
    if (!ToDnf(c, neg, &child)) return false;
    if (child.empty()) {
      out->clear();
      return true;
    }
    if (!Product(out, child)) return false;
  }
  return true;
}

bool NormalForms::DisjunctionDnf(const std::vector<CFormula>& children,
                                 bool neg, Dnf* out) {
  for (const CFormula& c : children) {
    Dnf child;
    if (!ToDnf(c, neg, &child)) return false;
    for (Conj& k : child) {
      if (k.empty()) {
        out->assign(1, Conj{});
        return true;
      }
      out->push_back(std::move(k));
    }
    if (out->size() > kMaxNormalForm) return false;
  }
  return true;
}

// a -> b  ==  (not a) or b;  not (a -> b)  ==  a and (not b)
bool NormalForms::ImplyDnf(const CFormula& f, bool neg, Dnf* out) {
  Dnf a, b;
  if (!ToDnf(f.children[0], !neg, &a)) return false;
  if (!ToDnf(f.children[1], neg, &b)) return false;
  *out = std::move(a);
  if (!neg) {
    for (Conj& k : b) out->push_back(std::move(k));
    if (HasEmpty(*out)) out->assign(1, Conj{});
    return out->size() <= kMaxNormalForm;
  }
  if (out->empty()) return true;
  if (b.empty()) {
    out->clear();
    return true;
  }
  return Product(out, b);
}

bool NormalForms::ToDnf(const CFormula& f, bool neg, Dnf* out) {
  out->clear();
  switch (f.kind) {
    case FormulaKind::kTrue:
      if (!neg) out->emplace_back();
      return true;
    case FormulaKind::kEquals:
      if ((KnownValue(f) == 1) != neg) out->emplace_back();
      return true;
    case FormulaKind::kAtom:
      return AtomDnf(f, neg, out);
    case FormulaKind::kNot:
      return ToDnf(f.children[0], !neg, out);
    case FormulaKind::kAnd:
    case FormulaKind::kOr:
      if ((f.kind == FormulaKind::kAnd) != neg) {
        return ConjunctionDnf(f.children, neg, out);
      }
      return DisjunctionDnf(f.children, neg, out);
    case FormulaKind::kImply:
      return ImplyDnf(f, neg, out);
    case FormulaKind::kExists:
    case FormulaKind::kForall: {
      const bool conjunctive = (f.kind == FormulaKind::kForall) != neg;
      if (conjunctive) out->emplace_back();
      return Quantified(f, 0, conjunctive, neg, out);
    }
  }
  return true;
}

bool NormalForms::CollectEffects(const CEffect& e, const Dnf& condition,
                                 std::map<Conj, EffectSets>* out) {
  switch (e.kind) {
    case EffectKind::kAnd:
      for (const CEffect& c : e.children) {
        if (!CollectEffects(c, condition, out)) return false;
      }
      return true;
    case EffectKind::kAdd:
    case EffectKind::kDelete: {
      const int fact = facts_.Positive(binding_.AtomKey(e.predicate, e.terms));
      for (const Conj& c : condition) {
        EffectSets& sets = (*out)[c];
        (e.kind == EffectKind::kAdd ? sets.add : sets.del).push_back(fact);
      }
      return true;
    }
    case EffectKind::kForall:
      return ForallEffects(e, 0, condition, out);
    case EffectKind::kWhen: {
      Dnf c;
      if (!ToDnf(e.condition, false, &c)) return false;
      if (c.empty()) return true;
      Dnf combined = condition;
      if (!Product(&combined, c)) return false;
      return CollectEffects(e.children[0], combined, out);
    }
  }
  return true;
}

bool NormalForms::ForallEffects(const CEffect& e, size_t var,
                                const Dnf& condition,
                                std::map<Conj, EffectSets>* out) {
  if (var == e.slots.size()) {
    return CollectEffects(e.children[0], condition, out);
  }
  for (int o : e.domains[var]) {
    if (budget_.Spent(0)) return false;
    binding_.slots[e.slots[var]] = o;
    if (!ForallEffects(e, var + 1, condition, out)) return false;
  }
  return true;
}

}  // namespace nmr_deliberation::planning::grounding
