#!/bin/sh
# A fake ffplan_serve for the PlannerSession tests: serve_fake.sh MODE [MARKER]
# reads request lines on stdin and answers each as MODE says:
#   plan        a one-step plan, then "ffplan-serve: end 0 0"
#   hangs       never answers; a background sleep of its group writes its
#               pid to MARKER.pid first, to show that the whole group dies
#   crashes     starts an answer, says "about to crash" on stderr, SIGSEGV
#   garbage     a malformed end line
#   exits       exit 0 without answering
#   lingers     as plan, but sleeps on at end of file instead of exiting
#   hangs_once, crashes_once   as hangs / crashes when MARKER does not exist
#               (and create it), as plan otherwise: the first server
#               misbehaves, the one started after it answers
ulimit -c 0
mode=$1
marker=$2
case $mode in
  *_once)
    if [ -e "$marker" ]; then
      mode=plan
    else
      : >"$marker"
      mode=${mode%_once}
    fi
    ;;
esac
while read -r request; do
  case $mode in
    plan | lingers)
      printf '\nff: found legal plan as follows\n\nstep    0: MOVE A B\n     \n\n'
      printf 'time spent:    0.00 seconds total time\n'
      printf 'ffplan-serve: end 0 0\n'
      ;;
    hangs)
      sleep 1000 &
      echo $! >"$marker.pid.tmp"
      mv "$marker.pid.tmp" "$marker.pid"
      echo "searching forever" >&2
      wait
      ;;
    crashes)
      printf '\nff: parsing domain file\n'
      echo "about to crash" >&2
      kill -SEGV $$
      ;;
    garbage)
      printf 'hello\nffplan-serve: end zero\n'
      ;;
    exits)
      exit 0
      ;;
  esac
done
if [ "$mode" = lingers ]; then exec sleep 1000; fi
