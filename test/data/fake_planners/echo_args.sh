#!/bin/sh
# Prints on stderr its arguments, working directory and the file after -f,
# then exits 7 (a planner that failed).
for a in "$@"; do echo "arg: $a" >&2; done
echo "cwd: $(pwd)" >&2
while [ $# -gt 0 ]; do
  if [ "$1" = -f ]; then echo "problem: $(cat "$2")" >&2; fi
  shift
done
exit 7
