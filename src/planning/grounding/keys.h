// Atoms and bindings as fixed-size keys, the open-addressing map the
// grounding phases look them up in, and the index of which objects complete
// a partial atom.
#ifndef NMR_DELIBERATION_SRC_PLANNING_GROUNDING_KEYS_H_
#define NMR_DELIBERATION_SRC_PLANNING_GROUNDING_KEYS_H_

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace nmr_deliberation::planning::grounding {

// An atom (predicate + 1 in field 0, argument i + 1 in field i + 1) or a
// binding (parameter k's object + 1 in field k), 16 bits per number.
struct Key {
  uint64_t w[4] = {0, 0, 0, 0};
  bool operator==(const Key& o) const {
    return w[0] == o.w[0] && w[1] == o.w[1] && w[2] == o.w[2] && w[3] == o.w[3];
  }
};
constexpr size_t kMaxKeyNumbers = 16;

inline uint64_t KeyField(const Key& k, size_t i) {
  return (k.w[i >> 2] >> ((i & 3) * 16)) & 0xFFFF;
}

inline void ClearKeyField(Key* k, size_t i) {
  k->w[i >> 2] &= ~(uint64_t{0xFFFF} << ((i & 3) * 16));
}

// Field `i`, which must be zero, set to `value`.
inline void PutKeyField(Key* k, size_t i, int value) {
  k->w[i >> 2] |= static_cast<uint64_t>(value) << ((i & 3) * 16);
}

// The key of the atom `predicate`(`objects`...).
inline Key AtomKey(int predicate, const std::vector<int>& objects) {
  Key key;
  PutKeyField(&key, 0, predicate + 1);
  for (size_t i = 0; i < objects.size(); ++i) {
    PutKeyField(&key, i + 1, objects[i] + 1);
  }
  return key;
}

// The words folded with odd multipliers, then a 64-bit finaliser (the
// last steps of SplitMix64): keys of up to three arguments fill w[0] only.
inline uint64_t HashKey(const Key& k) {
  uint64_t h = k.w[0] ^ (k.w[1] * 0x9E3779B97F4A7C15ULL) ^
               (k.w[2] * 0xC2B2AE3D27D4EB4FULL) ^
               (k.w[3] * 0x165667B19E3779F9ULL);
  h ^= h >> 30;
  h *= 0xBF58476D1CE4E5B9ULL;
  h ^= h >> 27;
  h *= 0x94D049BB133111EBULL;
  h ^= h >> 31;
  return h;
}

// Open-addressing map from keys to ints.
class KeyMap {
 public:
  KeyMap() : slots_(64), used_(64, 0) {}
  size_t size() const { return size_; }
  const int* Find(const Key& k) const {
    const size_t mask = slots_.size() - 1;
    for (size_t i = HashKey(k) & mask;; i = (i + 1) & mask) {
      if (!used_[i]) return nullptr;
      if (slots_[i].first == k) return &slots_[i].second;
    }
  }
  bool Contains(const Key& k) const { return Find(k) != nullptr; }
  // False if already present (the value is kept).
  bool Insert(const Key& k, int value) {
    bool inserted = false;
    FindOrInsert(k, value, &inserted);
    return inserted;
  }
  // The value of `k`, inserting `value` for it if absent.
  int FindOrInsert(const Key& k, int value, bool* inserted) {
    if ((size_ + 1) * 2 > slots_.size()) Grow();
    const size_t mask = slots_.size() - 1;
    size_t i = HashKey(k) & mask;
    for (; used_[i]; i = (i + 1) & mask) {
      if (slots_[i].first == k) {
        *inserted = false;
        return slots_[i].second;
      }
    }
    used_[i] = 1;
    slots_[i] = {k, value};
    ++size_;
    *inserted = true;
    return value;
  }

 private:
  void Grow() {
    std::vector<std::pair<Key, int>> old;
    for (size_t i = 0; i < slots_.size(); ++i) {
      if (used_[i]) old.push_back(slots_[i]);
    }
    slots_.assign(slots_.size() * 2, {});
    used_.assign(slots_.size(), 0);
    size_ = 0;
    for (const auto& [k, v] : old) Insert(k, v);
  }
  std::vector<std::pair<Key, int>> slots_;
  std::vector<char> used_;
  size_t size_ = 0;
};

// Which objects complete a partial atom: for a predicate and one argument
// position, the atoms that agree on the other arguments (a key whose field
// for that position is zero) share a bitset of the objects found there.
// Bitsets are in object order, so walking their bits visits objects in the
// order of the type lists.
class AtomIndex {
 public:
  void Init(size_t words, size_t predicates) {
    words_ = words;
    positions_.assign(predicates, {});
  }
  // Keep the bitsets for `position` of `predicate` (before any Add).
  void Want(int predicate, int position) {
    std::vector<int>& p = positions_[predicate];
    if (std::find(p.begin(), p.end(), position) == p.end()) {
      p.push_back(position);
    }
  }
  bool Wanted(int predicate) const { return !positions_[predicate].empty(); }
  // `atom`: a full key.
  void Add(const Key& atom) {
    const int predicate = static_cast<int>(KeyField(atom, 0)) - 1;
    for (int position : positions_[predicate]) {
      Key partial = atom;
      ClearKeyField(&partial, position + 1);
      const uint64_t object = KeyField(atom, position + 1) - 1;
      bool inserted = false;
      const int id = map_.FindOrInsert(
          partial, static_cast<int>(bits_.size() / words_), &inserted);
      if (inserted) bits_.resize(bits_.size() + words_, 0);
      bits_[id * words_ + (object >> 6)] |= uint64_t{1} << (object & 63);
    }
  }
  // The bitset id of a partial key, -1 if no atom matches it (yet).
  int Find(const Key& partial) const {
    const int* id = map_.Find(partial);
    return id == nullptr ? -1 : *id;
  }
  // Valid until the next Add.
  const uint64_t* Bits(int id) const { return &bits_[id * words_]; }

 private:
  size_t words_ = 1;
  std::vector<std::vector<int>> positions_;
  KeyMap map_;
  std::vector<uint64_t> bits_;
};

}  // namespace nmr_deliberation::planning::grounding

#endif  // NMR_DELIBERATION_SRC_PLANNING_GROUNDING_KEYS_H_
