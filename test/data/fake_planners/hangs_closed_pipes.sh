#!/bin/sh
# A planner that closes stdout and stderr, then never exits.
exec >&- 2>&-
exec sleep 1000
