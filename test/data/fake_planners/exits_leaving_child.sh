#!/bin/sh
# A planner that answers and exits, leaving a process of its group that
# holds its stdout open; writes that process's pid to $1.
sleep 1000 &
echo $! >"$1"
printf '\nff: found legal plan as follows\n\nstep    0: GO_BOAT HOME\n     \n\n'
printf 'time spent:    0.00 seconds total time\n'
