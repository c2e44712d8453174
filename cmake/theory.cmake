# The AUV theory and domain: checks that every shipped rule and PDDL file loads and behaves.
