#!/bin/sh
# A planner that answers like FF 2.3 with a three-step plan.
#   prints_plan.sh [--record FILE] -o DOMAIN -f PROBLEM
# Checks that DOMAIN and PROBLEM are readable (exit 2 otherwise). With
# --record, writes its working directory to FILE and leaves files in it.
record=
domain=
problem=
while [ $# -gt 0 ]; do
  case "$1" in
    --record) record=$2; shift ;;
    -o) domain=$2; shift ;;
    -f) problem=$2; shift ;;
    *) echo "prints_plan.sh: unknown argument '$1'" >&2; exit 1 ;;
  esac
  shift
done
for f in "$domain" "$problem"; do
  [ -r "$f" ] || { echo "$f:1:1: cannot open file" >&2; exit 2; }
done
if [ -n "$record" ]; then
  pwd >"$record"
  echo scratch >scratch.txt
  mkdir -p sub && echo more >sub/more.txt
fi
cat <<'OUT'

ff: parsing domain file
domain 'AUV' defined
 ... done.
ff: parsing problem file
problem 'MISSION' defined
 ... done.



Cueing down from goal distance:    3 into depth [1]
                                   2            [1]
                                   1            [1]
                                   0            

ff: found legal plan as follows

step    0: MOVE_TO HOME T1_START
        1: SURVEY_TRANSECT T1_START T1_END
        2: GO_BOAT T1_END
     

time spent:    0.00 seconds instantiating 12 easy, 0 hard action templates
               0.00 seconds reachability analysis, yielding 9 facts and 12 actions
               0.00 seconds creating final representation with 9 relevant facts
               0.00 seconds building connectivity graph
               0.00 seconds searching, evaluating 4 states, to a max depth of 1
               0.00 seconds total time

OUT
