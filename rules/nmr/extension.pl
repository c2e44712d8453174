:- module(nmr_extension,
          [ initial_state/2,
            release/1,
            priority_extension/2,
            all_extensions/3,
            state_literals/2,
            state_applied/2,
            state_blocked/2,
            derivation/2,
            by_derivation/3
          ]).

/** <module> Closure under the W rules and extensions of the theory

The theory in force is the one nmr_loader compiled into module nmr_theory.

The literals derived so far are kept in the store:

  - a trie (the global variable nmr_facts) mapping each derived Literal to
    by(Label, Kind, Premises), its first derivation, Kind one of
    observation, rule, default: trie_lookup/3, trie_insert/3 and
    trie_delete/3 are C, and cost far less than asserting and erasing a
    clause;
  - the index, for the predicates some body literal scans
    (nmr_theory:index_key/2): a term ix(List1, ..., ListN), the global
    variable nmr_ix (b_setval/2), whose argument Slot lists the derived
    literals of that key, most recent first.  It is updated in place with
    setarg/3, as cheap as a clause is costly to assert and erase.

The state keeps a log of what it added, most recent first: the literal
(its trie entry) or the index slot (an integer) it was added to.  A
consequent that proves inconsistent, or a branch of the search for all
extensions, is undone by removing what was added since the state it
started from; the additions are undone in the reverse order they were
made, so undoing an index slot drops the head of its list.
initial_state/2 empties the store first, so a computation cut short by an
exception leaves nothing behind that matters.

The state is a term threaded through the computation (and handed to release/1
at its end):

    st(Order, Cands, Seq, Refused, Applied, Blocked, Log)

  - Order: the literals, most recent first.
  - Cands: q(Sorted, Heap, Pending), the instances whose prerequisite
    holds, waiting to be tried, as Priority-cand(Label, Consequent,
    Premises) with Priority = DefaultIndex << 32 + Seq (the default's
    position, then the order of queueing).  New instances are consed on
    Pending; before each pop a large batch becomes the sorted list Sorted
    (when that is empty; msort/2 is cheap), others go to the pairing heap
    Heap (library(heaps)); the next instance is the smaller head.
  - Refused: the keys DefaultIndex-Consequent of the instances found
    blocked (or, in the search for all extensions, left out), most recent
    first; they are entries of a second trie (the global variable
    nmr_refused), a lookup there being far cheaper than in a red-black
    tree, and removed as literals are (release/1; each branch of the
    search removes its own).  An instance whose consequent is derived, or
    that is refused, is never tried again.
  - Applied, Blocked: most recent first.
  - Log: the literals and index slots added to, most recent first.

The closure is semi-naive and agenda driven: each new literal fires only
the W rules and defaults that have a body literal unifying with it (first
argument indexing of nmr_theory:w_trigger/6 and d_trigger/7), and the rest
of that body is matched against the literals already derived.
*/

:- use_module(library(rbtrees)).
:- use_module(library(heaps)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(syntax).

%   The lookups of the agenda loop are expanded in line (holds/1, fact_by/2
%   and refused/2 below are the same goals): one call fewer each, and they
%   run tens of thousands of times per extension of a large theory.

goal_expansion(holds(L), (nb_getval(nmr_facts, T), trie_lookup(T, L, _))).
goal_expansion(fact_by(L, By), (nb_getval(nmr_facts, T), trie_lookup(T, L, By))).
goal_expansion(refused(Idx, C), (nb_getval(nmr_refused, R), trie_lookup(R, Idx-C, _))).

%   The trie of the store (the global variable nmr_facts, of the thread that
%   computes): created at the first computation, replaced by a new one when
%   a computation was cut short.

facts_trie(T) :-
    nb_getval(nmr_facts, T).

new_facts_trie :-
    trie_new(T),
    nb_setval(nmr_facts, T),
    trie_new(R),
    nb_setval(nmr_refused, R).

%!  initial_state(+Observations:list, -Result) is det.
%
%   Result is ok(State) with State = Cl(W_obs) (observations, static facts
%   and the closure under the W rules) and the defaults whose prerequisite
%   holds in it queued, or conflict(L, ByL, CL, ByCL, Log) when the closure
%   is inconsistent: L (or `false`) was derived by ByL while its complement
%   CL was already derived by ByCL (CL = none for `false`).  The literals
%   derived until the conflict stay in the store (for derivation/2).

initial_state(Observations, Result) :-
    (   nb_current(nmr_facts, _),
        flag(nmr_store_in_use, 0, 1)
    ->  true
    ;   flag(nmr_store_in_use, _, 1),
        new_facts_trie
    ),
    empty_index,
    empty_state(S0),
    findall(c(I, Label, C, []), nmr_theory:d_start(I, Label, C), Starts),
    push_cands(Starts, S0, S1),
    findall(L-by(observation, observation, []), member(L, Observations), Obs),
    findall(H-by(Label, rule, []), nmr_theory:w_fact(H, Label), Facts),
    append(Obs, Facts, Seeds),
    add_and_close(Seeds, S1, Result).

%!  release(+StateOrConflict) is det.
%
%   Empties the store of the literals that StateOrConflict (a state, or the
%   conflict initial_state/2 found) added, entry by entry (trie_destroy/1
%   of the whole trie costs more).  A computation that does not end with
%   release/1 (an exception) leaves its literals to the next
%   initial_state/2, which then starts a new trie.

release(State) :-
    (   State = st(_, _, _, Refusals, _, _, Log)
    ->  unrefuse_to(Refusals, [])
    ;   arg(5, State, Log)
    ),
    facts_trie(T),
    undo_all(Log, T),
    flag(nmr_store_in_use, _, 0).

undo_all([], _).
undo_all([E|Es], T) :-
    undo_entry(E, T),
    undo_all(Es, T).

%   undo_entry(+LogEntry, +Trie): removes one addition to the store.

undo_entry(E, T) :-
    (   integer(E)
    ->  b_getval(nmr_ix, Ix),
        arg(E, Ix, [_|Tail]),
        setarg(E, Ix, Tail)
    ;   trie_delete(T, E, _)
    ).

%   empty_index: the index of an empty store, one empty list per slot.
%   Backtracking before empty_index/0 (the end of a request) discards it.

empty_index :-
    (   nmr_theory:index_slots(N)
    ->  true
    ;   N = 0
    ),
    length(Empties, N),
    maplist(=([]), Empties),
    Ix =.. [ix|Empties],
    b_setval(nmr_ix, Ix).

empty_state(st([], C, 0, [], [], [], [])) :-
    empty_heap(H),
    C = q([], H, []).

%!  priority_extension(+State0, -State) is det.
%
%   Applies defaults to State0 until none applies, always trying first the
%   waiting instance of the earliest default (file order; among instances
%   of one default, the first queued).  An instance is applied when the
%   closure with its consequent is consistent, and blocked otherwise; a
%   blocked instance stays blocked, since states only grow.

priority_extension(S0, S) :-
    (   next_candidate(S0, Key, Cand, S1)
    ->  try_consequent(Cand, S1, R),
        (   R = ok(SApply)
        ->  priority_extension(SApply, S)
        ;   blocked_state(Key, Cand, R, S1, S2),
            priority_extension(S2, S)
        )
    ;   S = S0
    ).

%   next_candidate(+S0, -Key, -Cand, -S): pops the lowest waiting instance
%   whose consequent is not derived and that is not refused.

next_candidate(S0, Key, Cand, S) :-
    S0 = st(O, Cands00, Seq, D, A, B, G),
    flush_pending(Cands00, Cands0),
    pop_candidate(Cands0, Priority, Cand0, Cands1),
    Idx is Priority >> 32,
    Cand0 = cand(_, C0, _),
    (   (   holds(C0)
        ;   refused(Idx, C0)
        )
    ->  next_candidate(st(O, Cands1, Seq, D, A, B, G), Key, Cand, S)
    ;   Key = Idx-C0,
        Cand = Cand0,
        S = st(O, Cands1, Seq, D, A, B, G)
    ).

flush_pending(q(Sorted, Heap, []), q(Sorted, Heap, [])) :- !.
flush_pending(q([], Heap, Pending), q(Sorted, Heap, [])) :-
    Pending = [_, _, _, _, _, _, _, _|_],
    !,
    msort(Pending, Sorted).
flush_pending(q(Sorted, Heap0, Pending), q(Sorted, Heap, [])) :-
    foldl(heap_add, Pending, Heap0, Heap).

heap_add(P-Cand, Heap0, Heap) :-
    add_to_heap(Heap0, P, Cand, Heap).

pop_candidate(q(Sorted, Heap, []), P, Cand, q(Sorted1, Heap1, [])) :-
    (   Sorted = [P0-Cand0|Rest]
    ->  (   min_of_heap(Heap, HP, _),
            HP < P0
        ->  get_from_heap(Heap, P, Cand, Heap1),
            Sorted1 = Sorted
        ;   P = P0, Cand = Cand0,
            Sorted1 = Rest, Heap1 = Heap
        )
    ;   get_from_heap(Heap, P, Cand, Heap1),
        Sorted1 = []
    ).

%   try_consequent(+Cand, +S0, -Result) is det.
%   Adds the instance's consequent and closes.  Result is ok(S), S
%   recording it applied, or the conflict, the store then being back to
%   that of S0.

try_consequent(cand(Label, C, Prems), S0, Result) :-
    add_and_close([C-by(Label, default, Prems)], S0, R),
    (   R = ok(S1)
    ->  add_applied(Label, C, S1, S),
        Result = ok(S)
    ;   arg(5, R, Log),
        state_log(S0, Log0),
        undo_to(Log, Log0),
        Result = R
    ).

%   blocked_state(+Key, +Cand, +Conflict, +S0, -S): S0 with the instance
%   blocked (and refused) after try_consequent/3 found Conflict.

blocked_state(Key, Cand, Conflict, S0, S) :-
    record_blocked(Cand, Conflict, S0, S1),
    refuse(Key, S1, S).

record_blocked(cand(Label, C, _), Conflict, S0, S) :-
    blocker(Conflict, BLit, BRule),
    add_blocked(blk(Label, C, BLit, BRule), S0, S).

add_applied(Label, C, st(O, Cs, Seq, D, A, B, G),
            st(O, Cs, Seq, D, [app(Label, C)|A], B, G)).

add_blocked(Blk, st(O, Cs, Seq, D, A, B, G),
            st(O, Cs, Seq, D, A, [Blk|B], G)).

refuse(Key, st(O, Cs, Seq, D, A, B, G), st(O, Cs, Seq, [Key|D], A, B, G)) :-
    nb_getval(nmr_refused, R),
    trie_insert(R, Key, true).

refused(Idx, C) :-
    nb_getval(nmr_refused, R),
    trie_lookup(R, Idx-C, _).

state_refusals(st(_, _, _, D, _, _, _), D).

%   unrefuse_to(+Refusals, +Refusals0): removes the refusals of Refusals
%   made after Refusals0 (a tail of it).

unrefuse_to(D, D0) :-
    (   D == D0
    ->  true
    ;   nb_getval(nmr_refused, R),
        unrefuse_to(D, D0, R)
    ).

unrefuse_to(D, D0, R) :-
    (   D == D0
    ->  true
    ;   D = [Key|D1],
        trie_delete(R, Key, _),
        unrefuse_to(D1, D0, R)
    ).

state_log(st(_, _, _, _, _, _, G), G).

%   undo_to(+Log, +Log0): erases the clauses of Log asserted after Log0
%   (Log0 is a tail of Log).

undo_to(Log, Log0) :-
    facts_trie(T),
    undo_to(Log, Log0, T).

undo_to(Log, Log0, T) :-
    (   Log == Log0
    ->  true
    ;   Log = [E|Log1],
        undo_entry(E, T),
        undo_to(Log1, Log0, T)
    ).

%   blocker(+Conflict, -Literal, -RuleLabel): the literal that blocks a
%   consequent, called once the attempt is undone: the derived literal it
%   contradicts when that one is still derived (it was there before the
%   attempt), else the literal the attempt derived.

blocker(conflict(false, by(Label, _, _), none, none, _), false, Label) :- !.
blocker(conflict(L, by(LLabel, _, _), CL, by(CLabel, _, _), _), BLit, BRule) :-
    (   holds(CL)
    ->  BLit = CL, BRule = CLabel
    ;   BLit = L, BRule = LLabel
    ).

%!  all_extensions(+State0, +Max, -Result) is det.
%
%   Enumerates the extensions reachable from State0 = Cl(W_obs), the
%   priority one first, stopping after Max + 1.  Result is
%   found(States, More) with at most Max final states and More = true when
%   another extension exists beyond them.  The final states hold their
%   literals in Order (the store is back to State0's afterwards).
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

%   search(+S0, +Excluded, +Limit, +Acc0, -Acc): depth-first; Acc is
%   Count-FinalStates (most recent first).  Each branch leaves the store as
%   it found it.

search(_, _, Limit, N-Acc, N-Acc) :-
    N >= Limit,
    !.
search(S0, Excluded, Limit, Acc0, Acc) :-
    (   next_candidate(S0, Key, Cand, S1)
    ->  try_consequent(Cand, S1, R),
        (   R = ok(SApply)
        ->  search(SApply, Excluded, Limit, Acc0, Acc1),
            state_log(SApply, LogApply),
            state_log(S1, Log1),
            undo_to(LogApply, Log1),
            refuse(Key, S1, SLeft),
            search(SLeft, [Cand|Excluded], Limit, Acc1, Acc),
            undo_refusals(SLeft, S1)
        ;   blocked_state(Key, Cand, R, S1, S2),
            search(S2, Excluded, Limit, Acc0, Acc),
            undo_refusals(S2, S1)
        )
    ;   (   all_blocked(Excluded, S0, S)
        ->  Acc0 = N0-L0,
            N is N0 + 1,
            Acc = N-[S|L0]
        ;   Acc = Acc0
        )
    ).

undo_refusals(S, S0) :-
    state_refusals(S, D),
    state_refusals(S0, D0),
    unrefuse_to(D, D0).

%   all_blocked(+Excluded, +S0, -S): every left-out instance is blocked in
%   the final state S0; S records them as blocked.

all_blocked([], S, S).
all_blocked([Cand|T], S0, S) :-
    Cand = cand(_, C, _),
    \+ holds(C),
    try_consequent(Cand, S0, R),
    (   R = ok(S1)
    ->  state_log(S1, Log1),
        state_log(S0, Log0),
        undo_to(Log1, Log0),
        fail
    ;   record_blocked(Cand, R, S0, S2),
        all_blocked(T, S2, S)
    ).

%!  state_literals(+State, -Literals) is det.
%
%   The literals of State in the order they were derived.

state_literals(st(O, _, _, _, _, _, _), Ls) :- reverse(O, Ls).

%!  state_applied(+State, -Applied) is det.
%
%   app(Label, Consequent) for each applied instance, in order.

state_applied(st(_, _, _, _, A, _, _), As) :- reverse(A, As).

%!  state_blocked(+State, -Blocked) is det.
%
%   blk(Label, Consequent, BlockingLiteral, BlockingRule) for each blocked
%   instance, in the order they were tried.

state_blocked(st(_, _, _, _, _, B, _), Bs) :- reverse(B, Bs).

%!  derivation(+Literal, -Derivation) is semidet.
%
%   Derivation is d(Literal, Label, Kind, Premises) for a literal of the
%   store, Premises holding the derivations of the body literals the rule
%   used, recursively.  Fails when Literal is not derived.

derivation(L, D) :-
    fact_by(L, By),
    by_derivation(L, By, D).

%!  by_derivation(+Literal, +By, -Derivation) is det.

by_derivation(L, by(Label, Kind, Prems), d(L, Label, Kind, Ds)) :-
    maplist(premise_derivation, Prems, Ds).

premise_derivation(L, D) :-
    (   fact_by(L, By)
    ->  by_derivation(L, By, D)
    ;   D = d(L, unknown, rule, [])
    ).

%   The store.

%   Literals are ground, so a trie lookup (of a variant) is the test of
%   identity that the clause store did by unification.

holds(L) :-
    nb_getval(nmr_facts, T),
    trie_lookup(T, L, _).

fact_by(L, By) :-
    nb_getval(nmr_facts, T),
    trie_lookup(T, L, By).

store(L, By, Log0, Log) :-
    nb_getval(nmr_facts, T),
    trie_insert(T, L, By),
    literal_key(L, K),
    (   nmr_theory:index_key(K, Slot)
    ->  b_getval(nmr_ix, Ix),
        arg(Slot, Ix, Ls),
        setarg(Slot, Ix, [L|Ls]),
        Log = [Slot, L|Log0]
    ;   Log = [L|Log0]
    ).

%!  store_size(-Count) is det.
%
%   The number of literals in the store (for tests).  (Not trie_gen/3:
%   SWI-Prolog 9.0.4 crashes enumerating a trie whose entries were all
%   deleted.)

store_size(N) :-
    facts_trie(T),
    trie_property(T, value_count(N)).

%   add_and_close(+Pending, +S0, -Result): adds the literals L-By of
%   Pending and closes under the W rules, queueing the defaults they make
%   applicable.  Result is ok(S) or conflict(L, ByL, CL, ByCL, Log), Log
%   the references of the clauses asserted until then.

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
        fire(L, News, DCands),
        push_cands(DCands, S0, S1),
        add_news(News, S1, QT, QT1, R0),
        (   R0 = ok(S2)
        ->  close_queue(Q1, QT1, S2, Result)
        ;   Result = R0
        )
    ).

fire(L, News, DCands) :-
    findall(X, fired(L, X), Xs),
    split_fired(Xs, News, DCands).

fired(L, H-by(Label, rule, Prems)) :-
    nmr_theory:w_trigger(L, Label, Rest, H, Prems, Grows),
    match(Rest),
    size_guard(Grows, H, Label).
fired(L, c(I, Label, C, Prems)) :-
    nmr_theory:d_trigger(L, I, Label, Rest, C, Prems, Grows),
    match(Rest),
    size_guard(Grows, C, Label).

%   size_guard(+Grows, +Literal, +Label): a rule whose head builds compound
%   arguments may derive ever larger literals (p(X) -> p(s(X))); comparing
%   and hashing them would cost time out of proportion with the inference
%   count, so a literal of more than max_literal_size/1 nodes (counted as
%   a tree) is a resource error.  Other rules only pass on terms that
%   already occur (nmr_loader).

size_guard(no, _, _).
size_guard(yes, L, Label) :-
    (   small_literal(L)
    ->  true
    ;   too_large(L, Label)
    ).

split_fired([], [], []).
split_fired([X|Xs], News, DCands) :-
    (   X = c(_, _, _, _)
    ->  DCands = [X|DCands1],
        split_fired(Xs, News, DCands1)
    ;   News = [X|News1],
        split_fired(Xs, News1, DCands)
    ).

match([]).
match([G|Gs]) :-
    match_goal(G),
    match(Gs).

match_goal(gnd(L)) :-
    nb_getval(nmr_facts, T),
    trie_lookup(T, L, _).
match_goal(idx(Slot, L)) :-
    b_getval(nmr_ix, Ix),
    arg(Slot, Ix, Ls),
    reverse(Ls, InOrder),
    member(L, InOrder).
match_goal(cmp(G)) :-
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
    S0 = st(O, Cs, Seq, D, A, B, G),
    (   L == false
    ->  R = conflict(false, By, none, none, G)
    ;   holds(L)
    ->  R = old
    ;   complement(L, CL),
        fact_by(CL, CBy)
    ->  R = conflict(L, By, CL, CBy, G)
    ;   store(L, By, G, G1),
        R = new(st([L|O], Cs, Seq, D, A, B, G1))
    ).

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

too_large(L, Label) :-
    max_literal_size(Max),
    literal_key(L, Key),
    arg(1, Key, N),
    arg(2, Key, A),
    format(string(Msg),
           "rule ~w derived a literal of ~w/~w with more than ~D nodes: does the theory derive without end?",
           [Label, N, A, Max]),
    throw(nmr_error(resource, Msg)).

push_cands([], S, S).
push_cands([c(Idx, Label, C, Prems)|T], S0, S) :-
    S0 = st(O, Cs0, Seq0, D, A, B, G),
    (   (   holds(C)
        ;   refused(Idx, C)
        )
    ->  S1 = S0
    ;   Seq is Seq0 + 1,
        Priority is Idx << 32 \/ Seq,
        Cs0 = q(Sorted, Heap, Pending),
        Cs1 = q(Sorted, Heap, [Priority-cand(Label, C, Prems)|Pending]),
        S1 = st(O, Cs1, Seq, D, A, B, G)
    ),
    push_cands(T, S1, S).
