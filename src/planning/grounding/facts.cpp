#include "facts.h"

#include <cstdint>
#include <string>

namespace nmr_deliberation::planning::grounding {

std::string FactTable::Name(int fact, const Names& names) const {
  const int pos = positive_of_[fact];
  const Key& key = keys_[pos >= 0 ? pos : fact];
  const uint64_t field = KeyField(key, 0);
  if (field == 0) return "(goal-reached)";
  const int predicate = static_cast<int>(field) - 1;
  const size_t arity = names.arity[predicate];
  size_t length = names.predicates[predicate].size() + 2 + (pos >= 0 ? 6 : 0);
  for (size_t i = 0; i < arity; ++i) {
    length += 1 + names.objects[KeyField(key, i + 1) - 1].size();
  }
  std::string s;
  s.reserve(length);
  if (pos >= 0) s += "(not ";
  s += '(';
  s += names.predicates[predicate];
  for (size_t i = 0; i < arity; ++i) {
    s += ' ';
    s += names.objects[KeyField(key, i + 1) - 1];
  }
  s += ')';
  if (pos >= 0) s += ')';
  return s;
}

}  // namespace nmr_deliberation::planning::grounding
