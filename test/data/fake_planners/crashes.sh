#!/bin/sh
# A planner that dies of SIGSEGV after a word on stderr.
ulimit -c 0
echo "ff: parsing domain file"
echo "about to crash" >&2
kill -SEGV $$
