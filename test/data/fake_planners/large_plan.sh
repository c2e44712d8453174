#!/bin/sh
# A planner that prints a plan of N steps (default 5000), more than a pipe
# holds, and a long stderr at the same time.
n=${1:-5000}
awk -v n="$n" 'BEGIN {
  for (i = 0; i < n; i++) printf "progress %d of %d\n", i, n > "/dev/stderr"
  printf "\nff: found legal plan as follows\n\nstep "
  for (i = 0; i < n; i++) printf "%4d: STEP_ACTION OBJECT_%d\n     ", i, i
  printf "\n\ntime spent:    0.00 seconds searching, evaluating %d states, to a max depth of 1\n", n
  printf "               0.00 seconds total time\n"
}'
