:- module(nmr_extension,
          [ initial_state/2,
            priority_extension/2,
            all_extensions/3,
            state_literals/2,
            state_applied/2,
            state_blocked/2,
            state_derivation/3,
            by_derivation/4
          ]).

/** <module> Closure under the W rules and extensions of the theory

The theory in force is the one nmr_loader compiled into module nmr_theory.
A state holds the literals derived so far, each with the first derivation
found for it, the default instances waiting to be tried, and the record of
the instances already applied or blocked:

    st(Facts, Index, Order, Cands, Seq, Refused, Applied, Blocked)

  - Facts: red-black tree Literal -> by(Label, Kind, Premises), Kind one of
    observation, rule, default.
  - Index: red-black tree Key -> literals (Key: sign, name, arity), for
    the keys some body literal scans (nmr_theory:index_key/1).
  - Order: the literals, most recent first.
  - Cands: pairing heap (library(heaps)) of cand(Label, Consequent,
    Premises) by priority DefaultIndex-Seq: instances whose prerequisite
    holds, waiting to be tried.
  - Refused: red-black tree DefaultIndex-Consequent -> true for the
    instances found blocked (or, in the search for all extensions, left
    out).  An instance whose consequent is derived, or that is refused, is
    never tried again.
  - Applied, Blocked: most recent first.

States are terms and never change: trying a consequent that turns out to
be inconsistent costs nothing to undo.

The closure is semi-naive and agenda driven: each new literal fires only
the W rules and defaults that have a body literal unifying with it (first
argument indexing of nmr_theory:w_trigger/5 and d_trigger/6), and the rest
of that body is matched against the literals already derived.
*/

:- use_module(library(rbtrees)).
:- use_module(library(heaps)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(syntax).

%!  initial_state(+Observations:list, -Result) is det.
%
%   Result is ok(State) with State = Cl(W_obs) (observations, static facts
%   and the closure under the W rules) and the defaults whose prerequisite
%   holds in it queued, or conflict(L, ByL, CL, ByCL, Facts) when the closure is
%   inconsistent: L (or `false`) was derived by ByL while its complement CL
%   was already derived by ByCL (CL = none for `false`); Facts are the
%   literals derived until then, with their derivations.

initial_state(Observations, Result) :-
    empty_state(S0),
    findall(c(I, Label, C, []), nmr_theory:d_start(I, Label, C), Starts),
    push_cands(Starts, S0, S1),
    findall(L-by(observation, observation, []), member(L, Observations), Obs),
    findall(H-by(Label, rule, []), nmr_theory:w_fact(H, Label), Facts),
    append(Obs, Facts, Seeds),
    add_and_close(Seeds, S1, R),
    (   R = ok(S)
    ->  Result = ok(S)
    ;   Result = R
    ).

empty_state(st(F, I, [], C, 0, D, [], [])) :-
    rb_empty(F),
    rb_empty(I),
    empty_heap(C),
    rb_empty(D).

%!  priority_extension(+State0, -State) is det.
%
%   Applies defaults to State0 until none applies, always trying first the
%   waiting instance of the earliest default (file order; among instances
%   of one default, the first queued).  An instance is applied when the
%   closure with its consequent is consistent, and blocked otherwise; a
%   blocked instance stays blocked, since states only grow.

priority_extension(S0, S) :-
    (   next_candidate(S0, Key, Cand, S1)
    ->  decide(S1, Key, Cand, Outcome),
        outcome_state(Outcome, S2),
        priority_extension(S2, S)
    ;   S = S0
    ).

outcome_state(blocked(S), S).
outcome_state(open(_, SApply, _), SApply).

%   next_candidate(+S0, -Key, -Cand, -S): pops the lowest waiting instance
%   that was not decided yet.

next_candidate(S0, Key, Cand, S) :-
    S0 = st(F, I, O, Cands0, Seq, D, A, B),
    get_from_heap(Cands0, Idx-_, Cand0, Cands1),
    Cand0 = cand(_, C0, _),
    (   (   rb_lookup(C0, _, F)
        ;   rb_lookup(Idx-C0, _, D)
        )
    ->  next_candidate(st(F, I, O, Cands1, Seq, D, A, B), Key, Cand, S)
    ;   Key = Idx-C0,
        Cand = Cand0,
        S = st(F, I, O, Cands1, Seq, D, A, B)
    ).

%   decide(+S0, +Key, +Cand, -Outcome)
%   Tries an instance whose consequent is not derived yet.  Outcome:
%   blocked(S) when adding it is inconsistent, open(Info, SApply, SLeft)
%   otherwise: it may be applied (SApply), or left out by another
%   extension (SLeft, where it is refused).  An instance whose consequent
%   is derived already adds nothing and is reported neither applied nor
%   blocked.

decide(S0, Key, cand(Label, C, Prems), Outcome) :-
    S0 = st(F, _, _, _, _, _, _, _),
    add_and_close([C-by(Label, default, Prems)], S0, R),
    (   R = ok(S1)
    ->  add_applied(Label, C, S1, SApply),
        refuse(Key, S0, SLeft),
        Outcome = open(cand(Label, C, Prems), SApply, SLeft)
    ;   blocker(R, F, BLit, BRule),
        add_blocked(blk(Label, C, BLit, BRule), S0, S2),
        refuse(Key, S2, S),
        Outcome = blocked(S)
    ).

refuse(Key, st(F, I, O, Cs, Seq, D0, A, B), st(F, I, O, Cs, Seq, D, A, B)) :-
    rb_insert_new(D0, Key, true, D).

add_applied(Label, C, st(F, I, O, Cs, Seq, D, A, B),
            st(F, I, O, Cs, Seq, D, [app(Label, C)|A], B)).

add_blocked(Blk, st(F, I, O, Cs, Seq, D, A, B),
            st(F, I, O, Cs, Seq, D, A, [Blk|B])).

%   blocker(+Conflict, +FactsBefore, -Literal, -RuleLabel): the literal that
%   blocks a consequent: the derived literal it contradicts when that one
%   was derived before the attempt, else the literal the attempt derived.

blocker(conflict(false, by(Label, _, _), none, none, _), _, false, Label) :- !.
blocker(conflict(L, by(LLabel, _, _), CL, by(CLabel, _, _), _), F0, BLit, BRule) :-
    (   rb_lookup(CL, _, F0)
    ->  BLit = CL, BRule = CLabel
    ;   BLit = L, BRule = LLabel
    ).

%!  all_extensions(+State0, +Max, -Result) is det.
%
%   Enumerates the extensions reachable from State0 = Cl(W_obs), the
%   priority one first, stopping after Max + 1.  Result is
%   found(States, More) with at most Max final states and More = true when
%   another extension exists beyond them.
%
%   The search branches on the lowest waiting instance that may be
%   applied: either it is applied, or it must end up blocked.  A final
%   state in which a left-out instance is not blocked is no extension and
%   is dropped; every extension is found exactly once, since the branches
%   split on which defaults generate it.

all_extensions(S0, Max, found(States, More)) :-
    Limit is Max + 1,
    search(S0, [], Limit, 0-[], _-Found0),
    reverse(Found0, Found),
    length(Found, N),
    (   N > Max
    ->  length(States, Max),
        append(States, _, Found),
        More = true
    ;   States = Found,
        More = false
    ).

search(_, _, Limit, N-Acc, N-Acc) :-
    N >= Limit,
    !.
search(S0, Excluded, Limit, Acc0, Acc) :-
    (   next_candidate(S0, Key, Cand, S1)
    ->  decide(S1, Key, Cand, Outcome),
        (   Outcome = open(Info, SApply, SBlock)
        ->  search(SApply, Excluded, Limit, Acc0, Acc1),
            search(SBlock, [Info|Excluded], Limit, Acc1, Acc)
        ;   outcome_state(Outcome, S2),
            search(S2, Excluded, Limit, Acc0, Acc)
        )
    ;   (   all_blocked(Excluded, S0, S)
        ->  Acc0 = N0-L0,
            N is N0 + 1,
            Acc = N-[S|L0]
        ;   Acc = Acc0
        )
    ).

%   all_blocked(+Excluded, +S0, -S): every left-out instance is blocked in
%   the final state S0; S records them as blocked.

all_blocked([], S, S).
all_blocked([cand(Label, C, Prems)|T], S0, S) :-
    S0 = st(F, _, _, _, _, _, _, _),
    \+ rb_lookup(C, _, F),
    add_and_close([C-by(Label, default, Prems)], S0, R),
    R \= ok(_),
    blocker(R, F, BLit, BRule),
    add_blocked(blk(Label, C, BLit, BRule), S0, S1),
    all_blocked(T, S1, S).

%!  state_literals(+State, -Literals) is det.
%
%   The literals of State in the order they were derived.

state_literals(st(_, _, O, _, _, _, _, _), Ls) :- reverse(O, Ls).

%!  state_applied(+State, -Applied) is det.
%
%   app(Label, Consequent) for each applied instance, in order.

state_applied(st(_, _, _, _, _, _, A, _), As) :- reverse(A, As).

%!  state_blocked(+State, -Blocked) is det.
%
%   blk(Label, Consequent, BlockingLiteral, BlockingRule) for each blocked
%   instance, in the order they were tried.

state_blocked(st(_, _, _, _, _, _, _, B), Bs) :- reverse(B, Bs).

%!  state_derivation(+State, +Literal, -Derivation) is semidet.
%
%   Derivation is d(Literal, Label, Kind, Premises) for a literal of
%   State, Premises holding the derivations of the body literals the rule
%   used, recursively.  Fails when Literal is not in State.

state_derivation(st(F, _, _, _, _, _, _, _), L, D) :-
    rb_lookup(L, By, F),
    by_derivation(F, L, By, D).

%!  by_derivation(+Facts, +Literal, +By, -Derivation) is det.

by_derivation(F, L, by(Label, Kind, Prems), d(L, Label, Kind, Ds)) :-
    maplist(premise_derivation(F), Prems, Ds).

premise_derivation(F, L, D) :-
    (   rb_lookup(L, By, F)
    ->  by_derivation(F, L, By, D)
    ;   D = d(L, unknown, rule, [])
    ).

%   add_and_close(+Pending, +S0, -Result): adds the literals L-By of
%   Pending and closes under the W rules, queueing the defaults they make
%   applicable.  Result is ok(S) or conflict(L, ByL, CL, ByCL, Facts).

add_and_close(Pending, S0, Result) :-
    add_news(Pending, S0, Q, QT, R0),
    (   R0 = ok(S1)
    ->  close_queue(Q, QT, S1, Result)
    ;   Result = R0
    ).

close_queue(Q, QT, S0, Result) :-
    (   Q == QT
    ->  Result = ok(S0)
    ;   Q = [L|Q1],
        fire(L, S0, News, DCands),
        push_cands(DCands, S0, S1),
        add_news(News, S1, QT, QT1, R0),
        (   R0 = ok(S2)
        ->  close_queue(Q1, QT1, S2, Result)
        ;   Result = R0
        )
    ).

fire(L, S, News, DCands) :-
    findall(X, fired(L, S, X), Xs),
    split_fired(Xs, News, DCands).

fired(L, S, H-by(Label, rule, Prems)) :-
    nmr_theory:w_trigger(L, Label, Rest, H, Prems),
    match(Rest, S).
fired(L, S, c(I, Label, C, Prems)) :-
    nmr_theory:d_trigger(L, I, Label, Rest, C, Prems),
    match(Rest, S).

split_fired([], [], []).
split_fired([X|Xs], News, DCands) :-
    (   X = c(_, _, _, _)
    ->  DCands = [X|DCands1],
        split_fired(Xs, News, DCands1)
    ;   News = [X|News1],
        split_fired(Xs, News1, DCands)
    ).

match([], _).
match([G|Gs], S) :-
    match_goal(G, S),
    match(Gs, S).

match_goal(gnd(L), st(F, _, _, _, _, _, _, _)) :-
    rb_lookup(L, _, F).
match_goal(idx(K, L), st(_, I, _, _, _, _, _, _)) :-
    rb_lookup(K, Ls, I),
    member(L, Ls).
match_goal(cmp(G), _) :-
    catch(G, error(_, _), fail).

%   add_news(+Items, +S0, ?QT0, -QT, -Result): adds each L-By; appends the
%   new literals to the agenda QT0.

add_news([], S, QT, QT, ok(S)).
add_news([L-By|T], S0, QT0, QT, Result) :-
    add_lit(L, By, S0, R0),
    (   R0 = new(S1)
    ->  QT0 = [L|QT1],
        add_news(T, S1, QT1, QT, Result)
    ;   R0 = old
    ->  add_news(T, S0, QT0, QT, Result)
    ;   Result = R0
    ).

add_lit(L, By, S0, R) :-
    S0 = st(F0, I0, O, Cs, Seq, D, A, B),
    (   \+ small_literal(L)
    ->  too_large(L, By)
    ;   L == false
    ->  R = conflict(false, By, none, none, F0)
    ;   rb_lookup(L, _, F0)
    ->  R = old
    ;   complement(L, CL),
        rb_lookup(CL, CBy, F0)
    ->  R = conflict(L, By, CL, CBy, F0)
    ;   rb_insert_new(F0, L, By, F1),
        literal_key(L, K),
        (   nmr_theory:index_key(K)
        ->  index_add(K, L, I0, I1)
        ;   I1 = I0
        ),
        R = new(st(F1, I1, [L|O], Cs, Seq, D, A, B))
    ).

%   small_literal(+L): L has at most max_literal_size/1 nodes, counted as
%   a tree (shared subterms count each time they occur).  A rule such as
%   p(X) -> p(s(X)) derives ever larger literals; comparing them would cost
%   time out of proportion with the inference count, so they are stopped
%   here.

max_literal_size(1000).

small_literal(L) :-
    max_literal_size(Max),
    size_within(L, Max, _).

size_within(T, B0, B) :-
    B0 > 0,
    B1 is B0 - 1,
    (   compound(T)
    ->  functor(T, _, Arity),
        args_within(1, Arity, T, B1, B)
    ;   B = B1
    ).

args_within(I, Arity, T, B0, B) :-
    (   I > Arity
    ->  B = B0
    ;   arg(I, T, X),
        size_within(X, B0, B1),
        I2 is I + 1,
        args_within(I2, Arity, T, B1, B)
    ).

too_large(L, by(Label, _, _)) :-
    max_literal_size(Max),
    literal_key(L, Key),
    arg(1, Key, N),
    arg(2, Key, A),
    format(string(Msg),
           "rule ~w derived a literal of ~w/~w with more than ~D nodes: does the theory derive without end?",
           [Label, N, A, Max]),
    throw(nmr_error(resource, Msg)).

index_add(K, L, I0, I) :-
    (   rb_update(I0, K, Ls, [L|Ls], I)
    ->  true
    ;   rb_insert_new(I0, K, [L], I)
    ).

push_cands([], S, S).
push_cands([c(Idx, Label, C, Prems)|T], S0, S) :-
    S0 = st(F, I, O, Cs0, Seq0, D, A, B),
    (   (   rb_lookup(C, _, F)
        ;   rb_lookup(Idx-C, _, D)
        )
    ->  S1 = S0
    ;   Seq is Seq0 + 1,
        add_to_heap(Cs0, Idx-Seq, cand(Label, C, Prems), Cs1),
        S1 = st(F, I, O, Cs1, Seq, D, A, B)
    ),
    push_cands(T, S1, S).
