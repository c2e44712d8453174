# The planner client: running a planner as a child process, reading FF output.
