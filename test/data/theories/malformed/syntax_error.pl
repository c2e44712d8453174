% A rule whose term does not parse (line 4).
d_loc :: true :> localized.

w_broken :: localized -> ready(.
