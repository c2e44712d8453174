// Theories the benchmarks generate (nmr_bench_engine, nmr_bench_extensions):
// the synthetic chain of growing size and its observations.
#ifndef NMR_DELIBERATION_SRC_REASONING_BENCH_THEORIES_H_
#define NMR_DELIBERATION_SRC_REASONING_BENCH_THEORIES_H_

#include <sstream>
#include <string>
#include <vector>

namespace nmr_deliberation::reasoning {

// The synthetic theory of `rules` rules, a chain of rules/4 stages; stage i:
//   w<i> :: c<i-1>(X) -> c<i>(X).                      (the chain)
//   d<i> :: c<i>(X) :> a<i>(X).                        (a default)
//   x<i> :: c<i>(X), mark<i mod 7>(X) -> ~a<i>(X).     (its exception)
//   v<i> :: a<i>(X), lim(X, L), L > <i mod 10> -> b<i>(X).  (arithmetic)
inline std::string SyntheticTheory(int rules) {
  std::ostringstream out;
  out << "% Synthetic benchmark theory, " << rules << " rules.\n";
  for (int i = 1; i <= rules / 4; ++i) {
    out << "w" << i << " :: c" << i - 1 << "(X) -> c" << i << "(X).\n"
        << "d" << i << " :: c" << i << "(X) :> a" << i << "(X).\n"
        << "x" << i << " :: c" << i << "(X), mark" << i % 7 << "(X) -> ~a" << i
        << "(X).\n"
        << "v" << i << " :: a" << i << "(X), lim(X, L), L > " << i % 10
        << " -> b" << i << "(X).\n";
  }
  return out.str();
}

// W_obs of the synthetic theory: 12 literals about four objects o1..o4
// (c0, marks, limits), so that every stage derives a few literals for each.
inline std::vector<std::string> SyntheticObservations() {
  return {"c0(o1)",    "c0(o2)",    "c0(o3)",    "c0(o4)",
          "mark1(o1)", "mark0(o2)", "mark3(o3)", "mark5(o4)",
          "lim(o1,5)", "lim(o2,2)", "lim(o3,8)", "lim(o4,1)"};
}

}  // namespace nmr_deliberation::reasoning

#endif  // NMR_DELIBERATION_SRC_REASONING_BENCH_THEORIES_H_
