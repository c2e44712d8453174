#!/bin/sh
# A planner that prints far more on stderr than a pipe holds, then fails.
awk 'BEGIN { for (i = 0; i < 4000; i++) printf "warning %d: nothing to see here\n", i > "/dev/stderr" }'
echo "internal error: out of memory in search" >&2
exit 5
