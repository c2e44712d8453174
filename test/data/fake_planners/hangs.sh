#!/bin/sh
# A planner that never answers. Starts a process of its own group in the
# background and writes its pid, then its working directory, to $1, to show
# that the whole group dies and the folder goes.
sleep 1000 &
if [ -n "$1" ]; then
  echo $! >"$1.tmp"
  pwd >>"$1.tmp"
  mv "$1.tmp" "$1"
fi
echo "searching forever" >&2
wait
