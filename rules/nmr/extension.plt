:- begin_tests(nmr_extension, [cleanup(nmr_loader:load_theory([], _))]).

:- use_module(loader).
:- use_module(extension).
:- use_module(syntax).
:- use_module(engine_state).

theory(Text) :-
    tmp_file_stream(text, File, S),
    write(S, Text),
    close(S),
    load_theory([File], _),
    delete_file(File).

priority(Obs, Lits, Applied, Blocked) :-
    findall(Lits0-Applied0-Blocked0,
            ( initial_state(Obs, ok(S0)),
              priority_extension(S0, S),
              state_literals(S, Lits0),
              state_applied(S, Applied0),
              state_blocked(S, Blocked0)
            ),
            [Lits-Applied-Blocked]).

%   A predicate with more than 64 triggers (max_chunk/1) runs them in
%   chunks, which must match the new literal: here m(o) comes after c(o),
%   so every h<i>(o) is found by the trigger m(X).

test(chunked_triggers_match_the_new_literal) :-
    findall(R, ( between(1, 70, I),
                 format(string(R), "r~w :: c(X), m(X) -> h~w(X).~n", [I, I])
               ), Rules),
    atomic_list_concat(["w :: c(X) -> m(X).\n"|Rules], Text),
    theory(Text),
    priority([c(o)], Lits, [], []),
    findall(h, ( member(L, Lits), L =.. [F, o], sub_atom(F, 0, 1, _, h) ), Hs),
    length(Hs, 70),
    Lits = [c(o), m(o), h1(o)|_],
    ground(Lits).

test(blocked_by_w_rule) :-
    theory("d :: true :> p.\nw :: q -> ~p.\n"),
    priority([q], Lits, Applied, Blocked),
    Lits == [q, ~(p)],
    Applied == [],
    Blocked == [blk(d, p, ~(p), w)].

test(priority_is_file_order) :-
    theory("d1 :: a :> p.\nd2 :: true :> a.\nd3 :: true :> ~p.\n"),
    priority([], _, Applied, _),
    Applied == [app(d2, a), app(d1, p)].

test(instance_queued_twice) :-
    theory("d1 :: p(X), q(X) :> r(X).\nd2 :: true :> s.\n"),
    priority([p(a), q(a)], Lits, Applied, _),
    memberchk(r(a), Lits),
    Applied == [app(d1, r(a)), app(d2, s)].

%   Instances of one default found at different times are tried in the
%   order they were found, those of an earlier default first, whether
%   they wait in the sorted batch or in the heap: r(20) is found after
%   r(2)..r(8) (while they wait in a batch of eight), u(2) in between but
%   of an earlier default, and r(30)..r(37) in a second batch of eight
%   after r(20), which waits in the heap.

test(queue_order_across_batches) :-
    theory("d0 :: s(X) :> u(X).\nd1 :: p(X) :> r(X).\nw1 :: r(1) -> p(20).\nw2 :: r(8), n(Y) -> p(Y).\nw3 :: r(2) -> s(2).\n"),
    findall(p(I), between(1, 8, I), Ps),
    findall(n(I), between(30, 37, I), Ns),
    append(Ps, Ns, Obs),
    priority(Obs, _, Applied, []),
    findall(app(d1, r(I)), between(1, 2, I), A1),
    findall(app(d1, r(I)), between(3, 8, I), A2),
    findall(app(d1, r(I)), between(30, 37, I), A3),
    append([A1, [app(d0, u(2))], A2, [app(d1, r(20))], A3], Expected),
    Applied == Expected.

%   A body literal that scans an index (q(X, Y) once X is bound) gives
%   its instances in the order the scanned literals were derived, for W
%   rules (r) and defaults (t) alike.

test(scan_order) :-
    theory("w0 :: z -> p(a).\nw1 :: z -> s(a).\nw :: p(X), q(X, Y), Y > 1 -> r(X, Y).\nd :: s(X), q(X, Y) :> t(X, Y).\n"),
    priority([q(a, 1), q(b, 9), q(a, 2), q(a, 3), z], Lits, Applied, []),
    Lits == [q(a, 1), q(b, 9), q(a, 2), q(a, 3), z, p(a), s(a),
             r(a, 2), r(a, 3), t(a, 1), t(a, 2), t(a, 3)],
    Applied == [app(d, t(a, 1)), app(d, t(a, 2)), app(d, t(a, 3))].

test(later_prerequisite_reconsidered) :-
    theory("d1 :: b :> c.\nd2 :: true :> b.\n"),
    priority([], Lits, _, _),
    memberchk(c, Lits).

test(comparison) :-
    theory("w :: v(X), X >= 10 -> big(X).\n"),
    priority([v(5), v(12)], Lits, _, _),
    Lits == [v(5), v(12), big(12)].

test(is_binding) :-
    theory("r :: v(B), R is B - 10, R >= 50 -> reserve.\n"),
    priority([v(75)], Lits, _, _),
    memberchk(reserve, Lits),
    priority([v(55)], Lits2, _, _),
    \+ memberchk(reserve, Lits2).

test(redundant_default_is_not_applied) :-
    theory("d1 :: true :> p.\nd2 :: true :> q.\n"),
    priority([p], _, Applied, Blocked),
    Applied == [app(d2, q)],
    Blocked == [].

test(comparison_type_error_is_false) :-
    theory("w :: v(X), X > 3 -> big(X).\n"),
    priority([v(abc)], Lits, _, _),
    Lits == [v(abc)].

test(inconsistent_observations) :-
    theory("w :: a -> ~b.\n"),
    initial_state([a, b], R),
    R = conflict(~(b), by(w, rule, [a]), b, by(observation, observation, []), _).

test(constraint) :-
    theory("c :: a, b -> false.\n"),
    initial_state([a, b], conflict(false, by(c, rule, _), none, none, _)).

test(constraint_blocks_default) :-
    theory("d :: true :> b.\nc :: a, b -> false.\n"),
    priority([a], _, [], Blocked),
    Blocked == [blk(d, b, false, c)].

test(nixon_diamond, N == 2) :-
    theory("q :: quaker :> pacifist.\nr :: republican :> ~pacifist.\n"),
    initial_state([quaker, republican], ok(S0)),
    all_extensions(S0, 10, found(States, More)),
    More == false,
    length(States, N),
    States = [First|_],
    state_literals(First, Lits),
    memberchk(pacifist, Lits).

test(bound_reports_more) :-
    theory("q :: quaker :> pacifist.\nr :: republican :> ~pacifist.\n"),
    initial_state([quaker, republican], ok(S0)),
    all_extensions(S0, 1, found(States, More)),
    length(States, 1),
    More == true.

test(derivation) :-
    theory("d :: a :> p.\nw :: p, b -> q.\n"),
    initial_state([a, b], ok(S0)),
    priority_extension(S0, _),
    derivation(q, D),
    D = d(q, w, rule, [d(p, d, default, [d(a, observation, observation, [])]),
                       d(b, observation, observation, [])]).

test(runaway_is_resource_error, throws(nmr_error(resource, _))) :-
    theory("r :: p(X) -> p(s(X)).\n"),
    initial_state([p(a)], _).

test(runaway_doubling_is_resource_error, throws(nmr_error(resource, _))) :-
    theory("r :: p(X) -> p(f(X, X)).\n"),
    initial_state([p(a)], _).

test(store_clean_after_exception) :-
    theory("r :: p(X) -> p(s(X)).\n"),
    catch(initial_state([p(a)], _), nmr_error(resource, _), true),
    theory("w :: q -> r.\n"),
    priority([q], Lits, _, _),
    Lits == [q, r],
    \+ nmr_extension:holds(p(a)),
    nmr_extension:store_size(2).

test(store_empty_after_release) :-
    theory("d :: a :> b.\n"),
    initial_state([a], ok(S0)),
    priority_extension(S0, S),
    release(S),
    nmr_extension:store_size(0).

%   Released literals stay in the trie with the value 0: the next
%   computation must take them for not derived.

test(released_literals_are_not_derived) :-
    theory("w :: a -> b.\nd :: true :> ~b.\n"),
    initial_state([a], ok(S0)),
    priority_extension(S0, S),
    state_literals(S, Lits1),
    state_blocked(S, Blocked1),
    release(S),
    initial_state([], ok(T0)),
    priority_extension(T0, T),
    state_literals(T, Lits2),
    state_applied(T, Applied2),
    \+ nmr_extension:holds(b),
    release(T),
    Lits1 == [a, b],
    Blocked1 == [blk(d, ~(b), b, w)],
    Lits2 == [~(b)],
    Applied2 == [app(d, ~(b))],
    nmr_extension:store_size(0).

test(runaway_through_default_is_resource_error, throws(nmr_error(resource, _))) :-
    theory("d :: p(X) :> p(s(X)).\n"),
    initial_state([p(a)], ok(S0)),
    priority_extension(S0, _).

%   The static level stays in the store between computations, under its
%   key; the observation level is built on it and dropped when its key
%   changes; a new theory drops both.

%   closure_literals/4 runs as a request of the engine does: what the
%   computation changed with setarg/3 is undone by backtracking at its end.

closure_literals(Static, Observed, Extra, Lits) :-
    findall(Lits0,
            ( closure_state(Static, Observed, Extra, ok(S0)),
              priority_extension(S0, S),
              state_literals(S, Lits0),
              release(S)
            ),
            [Lits]).

test(levels_kept_and_dropped) :-
    theory("w :: a -> b.\nw2 :: c -> e.\nd :: b :> p.\n"),
    closure_literals(1-[a], 1-[c], [], L1),
    L1 == [a, b, c, e, p],
    nmr_extension:store_size(4),
    closure_literals(1-[a], 1-[c], [q], L2),
    L2 == [a, b, c, e, q, p],
    nmr_extension:store_size(4),
    closure_literals(1-[a], 2-[], [], L3),
    L3 == [a, b, p],
    nmr_extension:store_size(2),
    closure_literals(2-[c], 2-[], [], L4),
    L4 == [c, e],
    nmr_extension:store_size(2),
    theory("w :: c -> f.\n"),
    closure_literals(2-[c], 2-[], [], L5),
    L5 == [c, f],
    \+ nmr_extension:holds(e).

%   The literals beyond the static level, for the engine's replies.

test(new_literals) :-
    theory("w :: a -> b.\nw0 :: true -> z.\n"),
    closure_state(1-[a], 1-[c], [], ok(S)),
    state_new_literals(S, New),
    static_part(none, static(_, Static)),
    release(S),
    Static == [a, z, b],
    New == [c].

%   A computation that grows the derivations beyond the room of the static
%   level leaves the grown room to that level, and nothing else: the
%   literals it put on the level's index slots are gone for the next
%   computation.

test(level_keeps_grown_derivations) :-
    theory("d :: n(X) :> m(X).\nw :: t(X), s(Y) -> u(X, Y).\n"),
    numlist(1, 600, Ns),
    maplist([N, n(N)]>>true, Ns, Obs),
    closure_literals(1-[s(a)], 1-[], [], _),
    closure_literals(1-[s(a)], 2-[s(b)|Obs], [], _),
    static_level(level(_, _, _, h(A))),
    functor(A, _, Room),
    Room >= 1200,
    closure_literals(1-[s(a)], 3-[t(c)], [], L),
    L == [s(a), t(c), u(c, a)].

%   The observation level holds what it adds to the static level: put back
%   on it, it gives the same closure as computing it again.

test(observation_level_restored) :-
    theory("w :: a(X), b(Y) -> c(X, Y).\nw2 :: c(X, Y) -> e(Y, X).\n\
d :: e(Y, X), ~f(X) :> g(X).\nd2 :: b(Y) :> h(Y).\n"),
    closure_literals(1-[a(1), b(2)], 1-[b(3), ~f(1)], [], L1),
    kept_obs_level(_, obs_level(K, _, _, _, _, _)),
    K =:= 4,
    closure_literals(1-[a(1), b(2)], 1-[b(3), ~f(1)], [], L2),
    closure_literals(1-[a(1), b(2)], 1-[b(3), ~f(1)], [a(5)], L3),
    closure_literals(1-[a(1), b(2)], 1-[b(3), ~f(1)], [], L4),
    closure_literals(1-[a(1), b(2)], none-[b(3), ~f(1)], [], L5),
    L1 == L2, L2 == L4, L4 == L5,
    L1 == [a(1), b(2), c(1, 2), e(2, 1), b(3), ~f(1), c(1, 3), e(3, 1),
           g(1), h(2), h(3)],
    subtract(L3, L1, New),
    New == [a(5), c(5, 2), c(5, 3), e(2, 5), e(3, 5)].

%   A closure of the observations larger than max_kept_literals/1 is not
%   kept: each computation closes the observations again, and removes
%   them again at its end.

test(large_observation_closure_not_kept) :-
    theory("w :: n(X) -> m(X).\nd :: m(X), q :> r(X).\n"),
    nmr_extension:max_kept_literals(Max),
    Half is Max // 2 + 1,
    numlist(1, Half, Ns),
    maplist([N, n(N)]>>true, Ns, Obs),
    closure_literals(1-[], 1-Obs, [], L1),
    \+ kept_obs_level(_, _),
    nmr_extension:store_size(0),
    closure_literals(1-[], 1-Obs, [q], L2),
    nmr_extension:store_size(0),
    length(L1, N1),
    N1 =:= 2 * Half,
    length(L2, N2),
    N2 =:= 3 * Half + 1,
    memberchk(r(1), L2).

%   A body literal whose first argument is bound when reached scans only
%   the literals of its hash slot (nmr_loader:hash_buckets/1).  Each rule
%   q_i below has a twin r_i that reaches the same literal with its first
%   argument free and compares afterwards (a scan of the whole index
%   slot): on random literals of first arguments of every kind, spread
%   over the static facts, the observations and the extra literals, and
%   derived by rules too, the twins derive the same.

hashed_theory(
"q1 :: a(X), p(X, Y) -> q1(X, Y).
r1 :: a(X), p(Z, Y), Z == X -> r1(X, Y).
q2 :: a(X), ~p(X, Y) -> q2(X, Y).
r2 :: a(X), ~p(Z, Y), Z == X -> r2(X, Y).
q3 :: b(X, Y), p(Y, Z), p(Z, W) -> q3(X, W).
r3 :: b(X, Y), p(Y1, Z), Y1 == Y, p(Z1, W), Z1 == Z -> r3(X, W).
q4 :: a(X) :> m(X).
q5 :: m(X), p(X, Y), ~n(Y) :> q5(X, Y).
r5 :: m(X), p(Z, Y), Z == X, ~n(Y) :> r5(X, Y).
q6 :: a(X), p(k1, Y) -> q6(X, Y).
r6 :: a(X), p(Z, Y), Z == k1 -> r6(X, Y).
w1 :: s(X, Y) -> p(X, Y).
w2 :: t(X) -> p(f(X), X).
").

random_arg(X) :-
    random_member(X, [k1, k2, k3, 1, 2, 2.5, -3, f(k1), f(2), g(k2, 1),
                      "s", k4, k5, k6, k7, k8, k9, k10]).

random_literal(L) :-
    random_between(1, 9, K),
    random_arg(X),
    random_arg(Y),
    (   K =< 3
    ->  L = p(X, Y)
    ;   K =:= 4
    ->  L = ~(p(X, Y))
    ;   K =:= 5
    ->  L = a(X)
    ;   K =:= 6
    ->  L = b(X, Y)
    ;   K =:= 7
    ->  L = s(X, Y)
    ;   K =:= 8
    ->  L = t(X)
    ;   L = ~(n(Y))
    ).

consistent_literals(N, Ls) :-
    length(Ls0, N),
    maplist(random_literal, Ls0),
    include([L]>>(   L = ~(A)
                  ->  \+ memberchk(A, Ls0)
                  ;   \+ memberchk(~(L), Ls0)
                  ),
            Ls0, Ls).

twins_agree(Lits) :-
    forall(( member(L, Lits), L =.. [F, X, Y], atom_concat(q, I, F) ),
           ( atom_concat(r, I, G), T =.. [G, X, Y], memberchk(T, Lits) )),
    forall(( member(L, Lits), L =.. [F, X, Y], atom_concat(r, I, F) ),
           ( atom_concat(q, I, G), T =.. [G, X, Y], memberchk(T, Lits) )).

test(hashed_scans_match_full_scans) :-
    hashed_theory(Text),
    theory(Text),
    nmr_theory:index_key(hashed(p(p, 2)), _),
    nmr_theory:index_key(hashed(n(p, 2)), _),
    set_random(seed(7)),
    forall(between(1, 150, I),
           ( consistent_literals(24, Ls),
             length(Ls, N),
             random_between(0, N, NS),
             length(Static, NS),
             append(Static, Rest, Ls),
             length(Rest, NR),
             random_between(0, NR, NO),
             length(Obs, NO),
             append(Obs, Extra, Rest),
             SK is I // 3,
             (   closure_literals(SK-Static, I-Obs, Extra, Lits)
             ->  twins_agree(Lits),
                 closure_literals(SK-Static, I-Obs, [], Lits2),
                 twins_agree(Lits2)
             ;   true
             )
           )),
    set_random(seed(random)).

%   priority_extension/2 runs apply_loop/9, which takes in line the steps
%   the search for all extensions takes on the state term
%   (next_candidate/5, try_consequent/4, blocked_state/5).  With a plan
%   that classes every default `open` (none applied ahead of its turn),
%   the search tries the instances in the priority order and its first
%   final state is the priority extension: the same literals in the same
%   order, the same applied and blocked instances.  With the theory's own
%   plan (search_plan/2), which applies the safe instances first, the
%   first final state may be another extension (d3's y first lets d1's p
%   win over d2's ~p below), and the priority extension is one of those
%   the search finds.  Checked on the shipped rules with the AUV cases of
%   test/data, on the test theories with the observation files, and on
%   random theories.

nmr_root(Root) :-
    source_file(nmr_extension:initial_state(_, _), File),
    file_directory_name(File, Nmr),
    atomic_list_concat([Nmr, '/../..'], Root0),
    absolute_file_name(Root0, Root).

root_files(Pattern, Files) :-
    nmr_root(Root),
    atomic_list_concat([Root, '/', Pattern], Full),
    expand_file_name(Full, Files0),
    msort(Files0, Files).

%   observation_file(+File, -Literals) is semidet: the literals of an
%   observation file, one a line, `%` comments; fails when one does not
%   parse (a file of malformed input).

observation_file(File, Literals) :-
    read_file_to_string(File, Text, []),
    split_string(Text, "\n", " \t\r", Lines),
    exclude([L]>>( L == "" ; sub_string(L, 0, 1, _, "%") ), Lines, Texts),
    catch(maplist(parse_literal, Texts, Literals), nmr_error(_, _), fail).

%   extension_fields(+Observations, -Fields): the priority extension's
%   literals, applied and blocked instances, or `inconsistent`.

extension_fields(Obs, Fields) :-
    findall(F, ( closure_state(none-[], none-Obs, [], R),
                 (   R = ok(S0)
                 ->  priority_extension(S0, S),
                     state_fields(S, F),
                     release(S)
                 ;   F = inconsistent,
                     release(R)
                 ) ),
            [Fields]).

state_fields(S, fields(Lits, Applied, Blocked)) :-
    state_literals(S, Lits),
    state_applied(S, Applied),
    state_blocked(S, Blocked).

%   open_plan(-Plan): a search plan under which every default is `open`.

open_plan(plan(Kinds, Fixed)) :-
    (   aggregate_all(max(I), nmr_theory:rule_keys(default, I, _, _), N)
    ->  true
    ;   N = 0
    ),
    length(Opens, N),
    maplist(=(open), Opens),
    Kinds =.. [kinds|Opens],
    rb_empty(Fixed).

%   search_first_fields(+Observations, -Fields): the fields of the first
%   final state of the search under the open plan.

search_first_fields(Obs, Fields) :-
    findall(F, ( closure_state(none-[], none-Obs, [], R),
                 (   R = ok(S0)
                 ->  open_plan(Plan),
                     nmr_extension:search(S0, Plan, [], [], 1, 0-[], _-[S]),
                     state_fields(S, F),
                     release(S0)
                 ;   F = inconsistent,
                     release(R)
                 ) ),
            [Fields]).

%   priority_among_found(+Observations) is semidet: the search under the
%   theory's plan finds the priority extension (when it finds them all,
%   within 64).

priority_among_found(Obs) :-
    findall(Found, ( closure_state(none-[], none-Obs, [], R),
                     (   R = ok(S0)
                     ->  nmr_extension:priority_first(S0, S),
                         state_literals(S, L0),
                         msort(L0, Key),
                         nmr_extension:search_plan(S0, Plan),
                         nmr_extension:safe_first(S0, Plan, S1),
                         nmr_extension:search(S1, Plan, [], [], 65, 0-[], N-States),
                         (   N > 64
                         ->  Found = true
                         ;   member(E, States),
                             state_literals(E, L),
                             msort(L, Key)
                         ->  Found = true
                         ;   Found = false
                         ),
                         release(S0)
                     ;   Found = true,
                         release(R)
                     ) ),
            [true]).

same_first_extension(Obs) :-
    extension_fields(Obs, Priority),
    search_first_fields(Obs, First),
    assertion(Priority == First),
    priority_among_found(Obs).

test(priority_found_though_a_safe_instance_goes_first) :-
    theory("d1 :: y :> p.\nd2 :: true :> ~p.\nd3 :: true :> y.\n"),
    extension_fields([], fields(Lits, _, _)),
    msort(Lits, Sorted),
    Sorted == [y, ~(p)],
    same_first_extension([]).

test(search_first_is_priority_on_shipped_rules) :-
    root_files('rules/auv/*.pl', Rules),
    Rules = [_|_],
    load_theory(Rules, _),
    root_files('test/data/auv/two_transects.facts', [FactsFile]),
    observation_file(FactsFile, Facts),
    root_files('test/data/auv/*.obs', Cases),
    Cases = [_|_],
    same_first_extension([]),
    forall(( member(Case, Cases),
             observation_file(Case, Obs0) ),
           ( append(Facts, Obs0, Obs),
             same_first_extension(Obs) )).

test(search_first_is_priority_on_test_theories) :-
    root_files('test/data/theories/*.pl', Theories),
    root_files('test/data/theories/paper_size/*.pl', PaperSize),
    root_files('test/data/observations/*.obs', ObsFiles),
    findall(Obs, ( member(F, ObsFiles), observation_file(F, Obs) ), Cases),
    Theories = [_|_], PaperSize = [_|_], Cases = [_|_],
    forall(member(Files, [PaperSize|Theories]),
           ( (   is_list(Files) -> Fs = Files ; Fs = [Files] ),
             load_theory(Fs, _),
             forall(member(Obs, [[]|Cases]), same_first_extension(Obs)) )).

%   Random theories over a few propositions and one-argument predicates,
%   with defaults whose consequents conflict through W rules and
%   constraints.

random_atom(A) :-
    random_member(P, [a, b, c, d, e, f, g]),
    random_between(0, 2, K),
    (   K =:= 0
    ->  A = P
    ;   random_member(X, [k1, k2]),
        A =.. [P, X]
    ).

random_lit(L) :-
    random_atom(A),
    (   maybe(0.35) -> L = ~(A) ; L = A ).

random_body(Body) :-
    random_between(0, 2, N),
    length(Ls, N),
    maplist(random_lit, Ls),
    (   Ls == []
    ->  Body = "true"
    ;   maplist([L, T]>>literal_text(L, T), Ls, Ts),
        atomic_list_concat(Ts, ', ', Body)
    ).

random_rule(I, Text) :-
    random_body(Body),
    (   maybe(0.55)
    ->  random_lit(H), literal_text(H, HT),
        format(string(Text), "d~w :: ~w :> ~w.~n", [I, Body, HT])
    ;   Body \== "true",
        maybe(0.15)
    ->  format(string(Text), "c~w :: ~w -> false.~n", [I, Body])
    ;   random_lit(H), literal_text(H, HT),
        format(string(Text), "w~w :: ~w -> ~w.~n", [I, Body, HT])
    ).

random_theory(Text) :-
    random_between(2, 12, N),
    numlist(1, N, Is),
    maplist(random_rule, Is, Rules),
    atomic_list_concat(Rules, Text).

test(search_first_is_priority_on_random_theories) :-
    set_random(seed(17)),
    forall(between(1, 300, _),
           ( random_theory(Text),
             (   catch(theory(Text), nmr_error(_, _), fail)
             ->  random_between(0, 3, NO),
                 length(Obs0, NO),
                 maplist(random_lit, Obs0),
                 sort(Obs0, Obs),
                 same_first_extension(Obs)
             ;   true
             ) )),
    set_random(seed(random)).

:- end_tests(nmr_extension).
