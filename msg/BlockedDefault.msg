# A default instance whose prerequisite held but which was not applied.
string label             # the default's label in its rule file
string consequent        # the instance's consequent, e.g. "do_safe(shut_down)"
string blocking_literal  # the literal whose presence blocked it, e.g. "~do_safe(shut_down)"
string blocking_rule     # the label of the rule or default that derived that literal
