#!/bin/sh
# Prints on stderr what it inherited: whether descriptor $1 is open, its
# ignored and blocked signal masks, its pid and process group; then exits 7.
if [ -e "/proc/$$/fd/$1" ]; then echo "fd $1: open" >&2; else echo "fd $1: closed" >&2; fi
# Read by the shell itself: a command it forks would see the shell's state
# while it forks, with every signal blocked for that moment.
while IFS= read -r line; do
  case $line in SigIgn:* | SigBlk:*) printf '%s\n' "$line" >&2 ;; esac
done <"/proc/$$/status"
awk '{ print "pid " $1 " pgrp " $5 }' "/proc/$$/stat" >&2
exit 7
