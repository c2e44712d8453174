#!/bin/sh
# A planner that prints a complete plan but does not exit.
printf '\nff: found legal plan as follows\n\nstep    0: GO_BOAT HOME\n     \n\n'
printf 'time spent:    0.00 seconds total time\n'
exec sleep 1000
