#!/bin/sh
# Not executable (mode 644): running it must fail.
echo never
