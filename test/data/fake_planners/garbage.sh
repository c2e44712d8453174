#!/bin/sh
# A planner that exits 0 having printed no FF answer.
echo "Hello from a program that is not a planner"
echo "0: PICK BALL1 ROOMA LEFT"
