// nmr_check: properties of a theory decided over every observation the
// skill layer can send (doc/rule_designers.md).
#include <iostream>
#include <string>
#include <vector>

#include "check_run.h"
#include "eval_options.h"

int main(int argc, char** argv) {
  namespace reasoning = nmr_deliberation::reasoning;
  const std::vector<std::string> args(argv + 1, argv + argc);
  const std::string nmr_dir = reasoning::ResolveNmrDir(
      reasoning::EvalOptions{}, "/proc/self/exe", NMR_DEFAULT_NMR_DIR);
  return nmr_deliberation::tools::RunCheck(args, nmr_dir, std::cout, std::cerr);
}
