// nmr_lint: static checks of rule files for their designers
// (doc/rule_designers.md).
#include <iostream>
#include <string>
#include <vector>

#include "eval_options.h"
#include "lint_run.h"

int main(int argc, char** argv) {
  namespace reasoning = nmr_deliberation::reasoning;
  const std::vector<std::string> args(argv + 1, argv + argc);
  const std::string nmr_dir = reasoning::ResolveNmrDir(
      reasoning::EvalOptions{}, "/proc/self/exe", NMR_DEFAULT_NMR_DIR);
  return nmr_deliberation::tools::RunLint(args, nmr_dir, std::cout, std::cerr);
}
