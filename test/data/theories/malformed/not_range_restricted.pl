% The consequent's variable Where occurs in no positive body literal (line 3).
d_loc :: true :> localized.
d_goto :: localized :> goal(at(Where)).
