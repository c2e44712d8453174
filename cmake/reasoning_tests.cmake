# Tests and benchmark of the reasoning engine.
