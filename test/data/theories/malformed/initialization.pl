% A directive: never executed, a load error (line 3).
d_loc :: true :> localized.
:- initialization(shell('touch /tmp/nmr_eval_cli_initialization_marker')).
