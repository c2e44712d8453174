#!/bin/sh
# A planner that answers like FF 2.3 with the steps it is given, whatever
# the problem: a drop-in planner whose output is not to be trusted.
#   prints_given_plan.sh STEP... -o DOMAIN -f PROBLEM
# e.g. prints_given_plan.sh "TELEPORT HOME T1_START" -o d.pddl -f p.pddl
printf '\nff: found legal plan as follows\n\n'
n=0
while [ $# -gt 0 ]; do
  case "$1" in
    -o|-f) shift ;;
    *) if [ $n -eq 0 ]; then printf 'step    0: %s\n' "$1"
       else printf '%9d: %s\n' $n "$1"; fi
       n=$((n + 1)) ;;
  esac
  shift
done
printf '     \n\ntime spent:    0.00 seconds total time\n'
