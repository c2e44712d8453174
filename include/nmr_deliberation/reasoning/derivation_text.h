// The text of a derivation, as the node's ~explain, nmr_eval --why,
// nmr_check and nmr_replay show it. Header-only: the report code of
// nmr_eval, which embeds no Prolog, uses it too.
#ifndef NMR_DELIBERATION_REASONING_DERIVATION_TEXT_H_
#define NMR_DELIBERATION_REASONING_DERIVATION_TEXT_H_

#include <string>

#include "nmr_deliberation/reasoning/engine.h"

namespace nmr_deliberation::reasoning {

namespace derivation_text_detail {

inline void AppendTree(const Derivation& d, int indent, std::string& out) {
  out.append(static_cast<std::size_t>(indent), ' ');
  out += d.literal + "   <- ";
  if (d.rule == "observation") {
    out += "observation";
  } else {
    out += (d.by_default ? "default " : "W rule ") + d.rule;
  }
  out += "\n";
  for (const Derivation& premise : d.premises) {
    AppendTree(premise, indent + 2, out);
  }
  if (d.truncated) {
    out.append(static_cast<std::size_t>(indent) + 2, ' ');
    out +=
        "... (premises not shown: derivations are cut 1,000 levels deep or "
        "after 10,000 steps)\n";
  }
}

}  // namespace derivation_text_detail

// A derivation as a tree, one literal a line, `indent` columns in, with
// where it comes from ("at(boat)   <- W rule o_at", "   <- default d",
// "   <- observation"); each premise 2 columns further in.
inline std::string FormatDerivation(const Derivation& derivation,
                                    int indent = 0) {
  std::string out;
  derivation_text_detail::AppendTree(derivation, indent, out);
  return out;
}

}  // namespace nmr_deliberation::reasoning

#endif  // NMR_DELIBERATION_REASONING_DERIVATION_TEXT_H_
