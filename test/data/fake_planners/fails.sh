#!/bin/sh
# A planner that rejects its input: exit 2, the reason on stderr.
echo "ff: parsing domain file"
echo "domain.pddl:3:17: unknown requirement ':fluents'" >&2
exit 2
