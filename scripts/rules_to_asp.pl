% rules_to_asp: a theory in the rule language, with its observations, as a
% ground answer-set program whose answer sets are the theory's extensions
% (the extensions' literals are the h/1 atoms shown; a comment line
% "% lit N LITERAL" names each literal id N).
%
%   swipl scripts/rules_to_asp.pl [--obs FILE] RULE_FILE...  > theory.lp
%
% The observation file holds one literal per line ('%' comments), as
% nmr_eval's --obs.  The program is ground: the theory's literals are
% numbered and the rules instantiated over the literals that could ever be
% derived (the closure of the observations under every W rule and every
% default, consistency ignored: every extension lies within it), the
% comparisons evaluated here, so that the program needs neither variables
% nor arithmetic (clingo's integers cannot hold the rule language's
% floats).
%
% The encoding: h(L) holds the extension's literals.  A W rule instance is
% h(Head) :- h(Body...).  A default instance D (consequent C) is applied
% unless blocked: h(C) :- h(Pre...), not blk(D).  Blocked means that the
% closure of the extension with C is inconsistent; x(D, L) is that closure
% beyond the extension (x(D, C), then every W rule instance with a body
% literal in x(D, _) and the others in h or x(D, _)), and blk(D) holds
% when x(D, _) meets its own or h's complement, or `false` (literal 0).
% The extension itself is consistent (the two constraints).  With
% the reduct taken against a candidate E, h is the least set closed under
% the W rules and the defaults not blocked in E: the definition of an
% extension, so answer sets and extensions are the same sets.
:- initialization(main, main).

:- prolog_load_context(directory, Dir),
   atom_concat(Dir, '/../rules/nmr', Nmr),
   asserta(user:file_search_path(nmr, Nmr)).
:- use_module(nmr(syntax)).
:- use_module(library(lists)).
:- use_module(library(apply)).

:- dynamic rule/4, trig/6, w_by/2, pot/1, lit_id/2, w_inst/2, d_inst/3,
   counter/1, agenda/1, seen/1.

main(Argv) :-
    args(Argv, Obs, Files),
    (   Files == []
    ->  format(user_error, "usage: rules_to_asp.pl [--obs FILE] RULE_FILE...~n", []),
        halt(2)
    ;   true
    ),
    maplist(read_rules, Files),
    (   var(Obs) -> Observed = [] ; read_observations(Obs, Observed) ),
    assertz(counter(0)),
    ground_theory(Observed),
    write_program(Observed).

args([], _, []).
args(['--obs', F|T], F, Fs) :- !, args(T, F, Fs).
args([F|T], O, [F|Fs]) :- args(T, O, Fs).

%   read_rules(+File): rule(Kind, Index, BodyLits-Cmps, Head) for each
%   rule, Index counting the defaults of all files in order.

read_rules(File) :-
    setup_call_cleanup(open(File, read, S),
                       read_all(S),
                       close(S)).

read_all(S) :-
    nmr_read_options(_, Options),
    read_term(S, T, Options),
    (   T == end_of_file
    ->  true
    ;   add_rule(T),
        read_all(S)
    ).

add_rule(_Label :: (Pre :> Cons)) :-
    !,
    body(Pre, B),
    aggregate_all(count, rule(default, _, _, _), N),
    I is N + 1,
    assert_rule(default, I, B, Cons).
add_rule(_Label :: (Body -> Head)) :-
    !,
    body(Body, B),
    assert_rule(w, 0, B, Head).
add_rule(T) :-
    format(user_error, "rules_to_asp: not a rule: ~q~n", [T]),
    halt(1).

%   assert_rule(+Kind, +I, +Body, +Head): the rule, and a trigger
%   trig(Key, L, Others, Rule) for each body literal L of key Key.

assert_rule(Kind, I, Lits-Cmps, Head) :-
    assertz(rule(Kind, I, Lits-Cmps, Head)),
    forall(select(L, Lits, Others),
           ( literal_key(L, Key),
             assertz(trig(Key, L, Others, Cmps, Lits, r(Kind, I, Head))) )).

body(T, Lits-Cmps) :-
    conj_list(T, Items),
    partition(is_comparison, Items, Cmps, Lits).

conj_list(true, []) :- !.
conj_list((A, B), L) :- !, conj_list(A, LA), conj_list(B, LB), append(LA, LB, L).
conj_list(G, [G]).

is_comparison(G) :-
    compound(G),
    compound_name_arity(G, Op, 2),
    memberchk(Op, [<, =<, >, >=, =:=, =\=, is, ==, \==]).

read_observations(File, Lits) :-
    read_file_to_string(File, Text, []),
    split_string(Text, "\n", " \t\r", Lines),
    findall(L, ( member(Line, Lines),
                 Line \== "",
                 \+ sub_string(Line, 0, 1, _, "%"),
                 parse_literal(Line, L) ),
            Lits).

%   ground_theory(+Observed): pot/1 is the closure of Observed under every
%   rule, consistency ignored; w_inst/2 and d_inst/3 the instances found.

ground_theory(Observed) :-
    forall(( rule(Kind, I, []-Cmps, Head), holds_all(Cmps) ),
           instance(Kind, I, [], Head)),
    maplist(add_pot, Observed),
    saturate.

saturate :-
    (   retract(agenda(L))
    ->  fire(L),
        saturate
    ;   true
    ).



add_pot(L) :-
    (   pot(L)
    ->  true
    ;   assertz(pot(L)),
        assertz(agenda(L))
    ).

%   fire(+L): every rule instance with L as a body literal (the others
%   already in pot/1).

fire(L) :-
    literal_key(L, Key),
    forall(( trig(Key, L, Others, Cmps, Lits, r(Kind, I, Head)),
             all_pot(Others),
             holds_all(Cmps) ),
           instance(Kind, I, Lits, Head)).

all_pot([]).
all_pot([L|Ls]) :- pot(L), all_pot(Ls).

holds_all(Cmps) :-
    forall(member(G, Cmps), catch(G, error(_, _), fail)).

instance(Kind, I, Body, Head) :-
    Key = inst(Kind, I, Body, Head),
    (   seen(Key)
    ->  true
    ;   assertz(seen(Key)),
        (   Kind == w
        ->  assertz(w_inst(Body, Head), Ref),
            forall(member(L, Body), assertz(w_by(L, Ref)))
        ;   assertz(d_inst(I, Body, Head))
        ),
        (   Head == false -> true ; add_pot(Head) )
    ).



id(false, 0) :- !.
id(L, N) :-
    (   lit_id(L, N)
    ->  true
    ;   retract(counter(N0)),
        N is N0 + 1,
        assertz(counter(N)),
        assertz(lit_id(L, N))
    ).

write_program(Observed) :-
    format("% Ground answer-set program written by scripts/rules_to_asp.pl.~n"),
    forall(pot(L), id(L, _)),
    forall(lit_id(L, N),
           ( literal_text(L, T), format("% lit ~w ~w~n", [N, T]) )),
    forall(member(L, Observed), ( id(L, N), format("h(~w).~n", [N]) )),
    forall(( lit_id(L, N), complement(L, CL), lit_id(CL, M) ),
           format("comp(~w,~w).~n", [N, M])),
    forall(w_inst(Body, Head), write_w(Body, Head)),
    findall(Body-Head, d_inst(_, Body, Head), Ds),
    foldl(write_d, Ds, 1, _),
    format("#defined x/2.~n"),
    format(":- h(0).~n:- h(L), h(M), comp(L,M).~n"),
    format("blk(D) :- x(D,0).~n"),
    format("blk(D) :- x(D,L), h(M), comp(L,M).~n"),
    format("blk(D) :- x(D,L), x(D,M), comp(L,M).~n"),
    format("#show h/1.~n").

write_w(Body, Head) :-
    id(Head, H),
    maplist(id, Body, Bs),
    format("h(~w)", [H]),
    rule_body(Bs).

rule_body([]) :- format(".~n").
rule_body([B|Bs]) :-
    format(" :- h(~w)", [B]),
    forall(member(X, Bs), format(", h(~w)", [X])),
    format(".~n").

%   write_d(+Body-Head, +D, -D1): default instance D, and the rules of
%   x(D, _) over its cone: the literals reached from its consequent
%   through W rule instances.  An instance with a body literal in the
%   cone gets one rule for each non-empty part of its cone literals read
%   in x(D, _), the others in h.

write_d(Body-Head, D, D1) :-
    D1 is D + 1,
    id(Head, C),
    maplist(id, Body, Bs),
    findall(T, ( member(B, Bs), format(atom(T), "h(~w)", [B]) ), Pre),
    (   Pre == []
    ->  format("h(~w) :- not blk(~w).~n", [C, D]),
        format("x(~w,~w).~n", [D, C])
    ;   atomic_list_concat(Pre, ', ', PreText),
        format("h(~w) :- ~w, not blk(~w).~n", [C, PreText, D]),
        format("x(~w,~w) :- ~w.~n", [D, C, PreText])
    ),
    (   Head == false
    ->  true
    ;   cone([Head], [Head], Cone),
        findall(Ref, ( member(L, Cone), w_by(L, Ref) ), Refs0),
        sort(Refs0, Refs),
        forall(member(Ref, Refs),
               ( clause(w_inst(WB, WH), true, Ref),
                 write_x(D, Cone, WB, WH) ))
    ).

cone([], Cone, Cone).
cone([L|Ls], Seen, Cone) :-
    findall(H, ( w_by(L, Ref), clause(w_inst(_, H), true, Ref),
                 H \== false, \+ memberchk(H, Seen) ), Hs0),
    sort(Hs0, Hs),
    append(Hs, Seen, Seen1),
    append(Ls, Hs, Ls1),
    cone(Ls1, Seen1, Cone).

write_x(D, Cone, Body, Head) :-
    id(Head, H),
    partition([L]>>memberchk(L, Cone), Body, In, Out),
    maplist(id, In, Is),
    maplist(id, Out, Os),
    length(Is, K),
    Top is (1 << K) - 1,
    forall(between(1, Top, Mask),
           ( masked(Is, D, 0, Mask, Items0),
             findall(T, ( member(O, Os), format(atom(T), "h(~w)", [O]) ), Hs),
             append(Items0, Hs, Items),
             atomic_list_concat(Items, ', ', Text),
             format("x(~w,~w) :- ~w.~n", [D, H, Text]) )).

masked([], _, _, _, []).
masked([B|Bs], D, I, Mask, [Item|Items]) :-
    (   Mask /\ (1 << I) =\= 0
    ->  format(atom(Item), "x(~w,~w)", [D, B])
    ;   format(atom(Item), "h(~w)", [B])
    ),
    I1 is I + 1,
    masked(Bs, D, I1, Mask, Items).
