#!/bin/sh
# A planner that proves the problem unsolvable, as ffplan does (exit 3).
printf '\nff: found no plan\n\nbest first search space empty! problem proven unsolvable.\n\n'
printf 'time spent:    0.00 seconds searching, evaluating 6 states, to a max depth of 1\n'
exit 3
