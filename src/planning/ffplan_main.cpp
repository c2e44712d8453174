// ffplan: the FF planning system's command line (see planning/ffplan.h).
// Its operator new and delete are those of ffplan_allocator.cpp.
#include <cstdio>

#include "nmr_deliberation/planning/ffplan.h"

int main(int argc, char** argv) {
  return nmr_deliberation::planning::RunFfplan(argc, argv, stdout, stderr,
                                               /*watchdog=*/true);
}
