:- module(nmr_extension,
          [ initial_state/2,
            closure_state/4,
            release/1,
            static_part/2,
            state_new_literals/2,
            state_recent/3,
            state_applied_recent/2,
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

  - a trie (store_facts/1) whose keys are the atoms of the
    derived literals, P for both P and ~P (the store never holds both),
    with the value N for P and -N for ~P: one trie_lookup/3 tells whether
    a literal, its complement or neither is derived.  N (1, 2, ...)
    numbers the literals in derivation order; an integer value is stored
    in the trie as it is, and a lookup copies nothing.  A literal that is
    removed keeps its entry with the value 0 (neither it nor its
    complement is derived): the next computation derives mostly the same
    literals and updates their entries (trie_update/3) instead of
    inserting them again, and nothing is freed and allocated again (see
    release/1 for the bound on the entries kept).  trie_lookup/3 and
    trie_update/3 are C, and cost far less than asserting and erasing a
    clause;
  - the derivations: argument N of a term (store_derivations/1, kept for
    one computation) is by(Label, Kind, Premises), the first derivation of
    the literal numbered N, Kind one of observation, rule, default.  The
    term is set in place with setarg/3 and replaced by one twice as large
    when it is full;
  - the index, for the predicates some body literal scans: a term
    ix(List1, ..., ListN) (store_index/1, kept for one computation), whose
    arguments (slots) list derived literals, most recent first: all those
    of a predicate and sign, or those of them whose first argument hashes
    to the slot (for a body literal whose first argument is bound when it
    is reached; see nmr_loader).  nmr_theory:index_p/5 and index_n/5 put a
    new literal on its slots.  The index is updated in place with
    setarg/3, as cheap as a clause is costly to assert and erase.

The state keeps a log of what it added, most recent first: the key of the
literal (its trie entry) or the index slot (an integer) it was added to.
A consequent that proves inconsistent, or a branch of the search for all
extensions, is undone by removing what was added since the state it
started from; the additions are undone in the reverse order they were
made, so undoing an index slot drops the head of its list (and the
derivations numbered beyond the state's count are overwritten later).
initial_state/2 empties the store first, so a computation cut short by an
exception leaves nothing behind that matters.

The state is a term threaded through the computation (and handed to
release/1 at its end), read and built through named accessors
(state_log/2, state_count/2, add_applied/4, ...; the section `The state'
below):

    st(Order, Log, Count, Queue, Refusals, Applied, Blocked)

  - Order: the literals, most recent first.
  - Log: the keys and index slots added to, most recent first.
  - Count: the number of literals, the number of the last derivation.
  - Queue: q(Sorted, Heap, Pending, Seq), the instances whose
    prerequisite held when they were found, waiting to be tried in the
    order of their default's position, then of the order they were found.
    New instances are consed on Pending as DefaultIndex-cand(Label,
    Consequent, Premises), most recent first.  Before each pop, a large
    batch becomes the sorted list Sorted (when that is empty; keysort/2 is
    cheap), others go to the pairing heap Heap (library(heaps)) with the
    priority DefaultIndex << 32 + Seq (Seq counts them); the next
    instance is the smaller head (flush_pending/2, pop_candidate/4).
  - Refusals: the keys DefaultIndex-Consequent of the instances found
    blocked (or, in the search for all extensions, left out), most recent
    first; they are entries of a second trie
    (store_refused/1), and removed as literals are (release/1; each branch of
    the search removes its own).  An instance whose consequent is
    derived, or that is refused, is never tried again.
  - Applied, Blocked: most recent first.

The closure is semi-naive and agenda driven: each new literal runs the
code nmr_loader compiled from the triggers of its predicate and sign
(nmr_theory:fire_p/7, fire_n/7), which matches the rest of each body
against the literals already derived and gives the W rules' heads and
the defaults' instances it finds.
*/

:- use_module(library(heaps)).

%   Comparisons of numbers compiled in line (this file only).
:- set_prolog_flag(optimise, true).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(aggregate)).
:- use_module(library(rbtrees)).
:- use_module(library(pairs)).
:- use_module(library(ordsets)).
:- use_module(library(nb_set)).
:- use_module(syntax).
:- use_module(engine_state).

                 /*******************************
                 *          THE STATE           *
                 *******************************/

%   The state st(Order, Log, Count, Queue, Refusals, Applied, Blocked) (see
%   the module's comment) is read and built through the predicates below;
%   the loops that step through many states (apply_loop/9, news/11) match
%   it in their heads instead, to spare a call per step.

%!  new_state(+Pending:list, -State) is det.
%
%   The state of an empty store whose queue holds the instances Pending
%   (DefaultIndex-cand(Label, Consequent, Premises), most recent first).

new_state(Pending, st([], [], 0, q([], Heap, Pending, 0), [], [], [])) :-
    empty_heap(Heap).

%!  state_log(+State, -Log:list) is det.
%
%   The keys and index slots State added to the store, most recent first.

state_log(st(_, Log, _, _, _, _, _), Log).

%!  state_count(+State, -Count:integer) is det.
%
%   The number of literals of State (the number of the last derivation).

state_count(st(_, _, Count, _, _, _, _), Count).

%!  state_refusals(+State, -Refusals:list) is det.
%
%   The keys DefaultIndex-Consequent of the refused instances, most recent
%   first.

state_refusals(st(_, _, _, _, Refusals, _, _), Refusals).

%!  state_literals(+State, -Literals:list) is det.
%
%   The literals of State in the order they were derived.

state_literals(st(Order, _, _, _, _, _, _), Literals) :-
    reverse(Order, Literals).

%!  state_applied(+State, -Applied:list) is det.
%
%   app(Label, Consequent) for each applied instance, in order.

state_applied(st(_, _, _, _, _, Recent, _), Applied) :-
    reverse(Recent, Applied).

%!  state_applied_recent(+State, -Applied:list) is det.
%
%   As state_applied/2, most recent first.

state_applied_recent(st(_, _, _, _, _, Applied, _), Applied).

%!  state_blocked(+State, -Blocked:list) is det.
%
%   blk(Label, Consequent, BlockingLiteral, BlockingRule) for each blocked
%   instance, in the order they were tried.

state_blocked(st(_, _, _, _, _, _, Recent), Blocked) :-
    reverse(Recent, Blocked).

%!  add_applied(+Label, +Consequent, +State0, -State) is det.
%!  add_blocked(+Blk, +State0, -State) is det.
%
%   State0 with one more applied (app(Label, Consequent)) or blocked
%   (Blk) instance.

add_applied(Label, C, st(Order, Log, Count, Queue, Refusals, Applied, Blocked),
            st(Order, Log, Count, Queue, Refusals, [app(Label, C)|Applied],
               Blocked)).

add_blocked(Blk, st(Order, Log, Count, Queue, Refusals, Applied, Blocked),
            st(Order, Log, Count, Queue, Refusals, Applied, [Blk|Blocked])).

%!  refuse(+Key, +State0, -State) is det.
%
%   State0 with the instance Key (DefaultIndex-Consequent) refused, in
%   the state and in the store's trie of refusals.

refuse(Key, st(Order, Log, Count, Queue, Refusals, Applied, Blocked),
       st(Order, Log, Count, Queue, [Key|Refusals], Applied, Blocked)) :-
    store_refused(RefusedTrie),
    trie_insert(RefusedTrie, Key, true).

%!  conflict_log(+Conflict, -Log:list) is det.
%
%   The store's log when the closure found Conflict, conflict(L, ByL, CL,
%   ByCL, Log).

conflict_log(conflict(_, _, _, _, Log), Log).

                 /*******************************
                 *          THE STORE           *
                 *******************************/

%   The store's tries, its index, derivations, levels and floor are kept by
%   nmr_engine_state (store_facts/1, store_index/1, ...): a new store is
%   made at the first computation of a thread, and again when a
%   computation was cut short (open_store/0).

%!  initial_state(+Observations:list, -Result) is det.
%
%   closure_state/4 with no static facts and Observations kept for this
%   computation only.

initial_state(Observations, Result) :-
    closure_state(none-[], none-Observations, [], Result).

%!  closure_state(+Static, +Observed, +Extra:list, -Result) is det.
%
%   Result is ok(State) with State = Cl(W_obs), W_obs the static facts,
%   the observations and the Extra literals, the defaults whose
%   prerequisite holds in it queued; or conflict(L, ByL, CL, ByCL, Log)
%   when the closure is inconsistent: L (or `false`) was derived by ByL
%   while its complement CL was already derived by ByCL (CL = none for
%   `false`).  The literals derived until the conflict stay in the store
%   (for derivation/2) until release/1.
%
%   Static and Observed are Key-Literals.  The closure is built in three
%   steps, each closed before the next begins: the static facts with the
%   theory's own facts (the rules whose body is `true`), then the
%   observations, then Extra.  The first two are kept in the store
%   between computations, as levels (below), and not computed again
%   while the theory and their Key stay the same: an observation Key
%   `none` is never kept, nor a closure of the observations that adds
%   more than max_kept_literals/1 literals.

closure_state(SKey-SLits, OKey-OLits, Extra, Result) :-
    open_store,
    theory_generation(TG),
    StaticKey = k(TG, SKey),
    (   restore_level(StaticKey, S1)
    ->  R1 = ok(S1)
    ;   drop_level(observed),
        drop_level(static),
        set_store_floor(none, []),
        empty_index(_),
        empty_derivations(_),
        findall(I-cand(Label, C, []), nmr_theory:d_start(I, Label, C), Starts),
        reverse(Starts, Pending),
        new_state(Pending, S0),
        observed(SLits, Obs),
        findall(F-by(Label, rule, []), nmr_theory:w_fact(F, Label), Facts),
        append(Obs, Facts, Seeds),
        add_and_close(Seeds, S0, R1),
        keep_level(StaticKey, R1)
    ),
    ObsKey = k(StaticKey, OKey),
    (   R1 = ok(S1)
    ->  (   OKey \== none,
            restore_obs_level(ObsKey, S1, S2)
        ->  R2 = ok(S2)
        ;   drop_level(observed),
            observed(OLits, OSeeds),
            add_and_close(OSeeds, S1, R2),
            (   OKey \== none,
                R2 = ok(S2)
            ->  keep_obs_level(ObsKey, S1, S2)
            ;   true
            )
        ),
        (   R2 = ok(S2),
            Extra \== []
        ->  observed(Extra, ESeeds),
            add_and_close(ESeeds, S2, Result)
        ;   Result = R2
        )
    ;   Result = R1
    ).

%!  max_kept_literals(-Max).
%
%   The closure of the observations is kept when it adds at most Max
%   literals to the static level.  Keeping copies them (recorda/3), and
%   restoring copies them back: beyond about a thousand literals that costs
%   as much as closing the observations again (nmr_bench_engine, the
%   synthetic theory of 1,000 rules, about 1,200 literals in that closure:
%   3.3-3.4 ms per extension without keeping it, 6.3-6.5 ms with it).

max_kept_literals(1000).

%!  observed(+Literals:list, -Seeds:list) is det.
%
%   Seeds are the Literals as observations, L-by(observation, observation,
%   []).

observed(Literals, Seeds) :-
    findall(L-by(observation, observation, []), member(L, Literals), Seeds).

%   Levels.  A level is a closed state kept in the store between
%   computations: its literals stay in the trie, and what else it is made
%   of is kept apart.
%
%   The static level (static_level/1 of nmr_engine_state, a global
%   variable copied there by nb_setval/2) is level(Key, State, Index,
%   h(Derivations)).
%   A computation restores its index and derivations without copying them
%   (the derivations in a holder h/1 of its own, which a growth replaces):
%   what it changes in them (setarg/3) is undone by the backtracking that
%   ends it.
%
%   The observation level is built on the static one and holds only what
%   it adds to it, so that keeping and restoring it costs in proportion to
%   the observations' closure, not to the static facts: a record
%   (kept_obs_level/2 of nmr_engine_state, which tells why a record) of
%   obs_level(K, Order, Log, Pending, Slots, Derivations), its K literals'
%   derivations (oldest first) and,
%   as lists whose tail is left open, the heads it puts on the static
%   level's order, log and pending instances and on its index slots
%   (Slot-Heads).  Restoring it binds each open tail to what the static
%   level holds there (the bindings, as the changes to the index, are
%   undone by the backtracking that ends the computation); their trie
%   entries stayed.
%
%   The floor (store_floor/2) is the highest level in force, `static`,
%   `observed` or `none`, and its log, down to which release/1 undoes.  A
%   level holds no refusal, since no default was tried in it.

%!  restore_level(+Key, -State) is semidet.
%
%   State is the static level kept under Key, put back in force.

restore_level(Key, State) :-
    static_level(level(Key0, State, Ix, h(A))),
    Key0 == Key,
    set_store_index(Ix),
    set_store_derivations(h(A)),
    state_log(State, Log),
    set_store_floor(static, Log),
    note_static(State).

%!  keep_level(+Key, +Result) is det.
%
%   Keeps Result's state as the static level when it is consistent.  Its
%   derivations are kept with room for as many as the theory needed so
%   far (derivations_room/1), so that a computation from it seldom grows
%   them.

keep_level(Key, Result) :-
    (   Result = ok(State)
    ->  store_index(Ix),
        store_derivations(H0),
        roomy_derivations(H0, H),
        set_store_derivations(H),
        set_static_level(level(Key, State, Ix, H)),
        state_log(State, Log),
        set_store_floor(static, Log),
        new_static_serial,
        note_static(State)
    ;   true
    ).

%!  note_static(+State) is det.
%
%   Notes State as the static level of this computation
%   (note_static_count/2): its number and its literal count (see
%   state_new_literals/2).

note_static(State) :-
    static_serial(Serial),
    state_count(State, N),
    note_static_count(Serial, N).

%!  roomy_derivations(+H0, -H) is det.
%
%   H is the derivations H0, in an array with room for as many as the
%   theory needed so far (derivations_room/1).

roomy_derivations(H0, H) :-
    arg(1, H0, A0),
    functor(A0, _, Size0),
    derivations_room(Wanted),
    (   Size0 >= Wanted
    ->  H = H0
    ;   functor(A, by, Wanted),
        copy_args(Size0, A0, A),
        H = h(A)
    ).


%!  keep_obs_level(+Key, +S1, +S2).
%
%   Keeps what S2, the closure of the observations, adds to S1, the static
%   level, as the observation level, when it adds at most
%   max_kept_literals/1 literals.

keep_obs_level(Key, st(_, Log1, Count1, q(_, _, Pending1, _), _, _, _),
               st(Order2, Log2, Count2, q(_, _, Pending2, _), _, _, _)) :-
    K is Count2 - Count1,
    (   max_kept_literals(Max),
        K =< Max
    ->  open_heads(K, Order2, Order, OrderTail),
        open_heads_above(Log2, Log1, Log, LogTail, Added),
        open_heads_above(Pending2, Pending1, Pending, PendingTail, _),
        msort(Added, Sorted),
        clumped(Sorted, Counts),
        store_index(Ix),
        slot_heads(Counts, Ix, Slots),
        store_derivations(h(A)),
        derivations_above(Count1, Count2, A, Bys),
        keep_obs_level(Key,
                       obs_level(K, Order-OrderTail, Log-LogTail,
                                 Pending-PendingTail, Slots, Bys)),
        set_store_floor(observed, Log2)
    ;   true
    ).

%!  restore_obs_level(+Key, +S1, -S2).
%
%   S2 is the observation level kept under Key put back on S1, the static
%   level it was built on.

restore_obs_level(Key,
                  st(Order1, Log1, Count1, q(Sorted, Heap, Pending1, Seq),
                     Refusals, Applied, Blocked),
                  st(Order2, Log2, Count2, q(Sorted, Heap, Pending2, Seq),
                     Refusals, Applied, Blocked)) :-
    kept_obs_level(Key, obs_level(K, Order2-Order1, Log2-Log1,
                                  Pending2-Pending1, Slots, Bys)),
    Count2 is Count1 + K,
    store_index(Ix),
    restore_slots(Slots, Ix),
    store_derivations(By),
    (   Count2 > Count1
    ->  put_by(By, Count2, _),
        arg(1, By, Array),
        restore_derivations(Bys, Count1, Array)
    ;   true
    ),
    set_store_floor(observed, Log2).

%!  open_heads(+K, +List, -Heads, -Tail).
%
%   Heads is the first K elements of List followed by the variable Tail.

open_heads(K, List, Heads, Tail) :-
    (   K =:= 0
    ->  Heads = Tail
    ;   List = [X|List1],
        Heads = [X|Heads1],
        K1 is K - 1,
        open_heads(K1, List1, Heads1, Tail)
    ).

%!  open_heads_above(+List, +Below, -Heads, -Tail, -Integers).
%
%   List is the elements of Heads followed by Below (the very term Below);
%   Heads ends in the variable Tail.  Integers are those of its elements
%   that are integers (index slots, in a log).

open_heads_above(List, Below, Heads, Tail, Integers) :-
    (   same_term(List, Below)
    ->  Heads = Tail,
        Integers = []
    ;   List = [X|List1],
        Heads = [X|Heads1],
        (   integer(X)
        ->  Integers = [X|Integers1]
        ;   Integers = Integers1
        ),
        open_heads_above(List1, Below, Heads1, Tail, Integers1)
    ).

%!  slot_heads(+Counts, +Ix, -Slots).
%
%   Slot-(Heads-Tail) for each Slot-Count of Counts, Heads the first Count
%   literals of that index slot, ending in the variable Tail.

slot_heads([], _, []).
slot_heads([Slot-Count|Counts], Ix, [Slot-(Heads-Tail)|Slots]) :-
    arg(Slot, Ix, Ls),
    open_heads(Count, Ls, Heads, Tail),
    slot_heads(Counts, Ix, Slots).

%!  restore_slots(+Slots, +Ix) is det.
%
%   Puts back on the index Ix the heads of each Slot-(Heads-Tail) of
%   Slots (slot_heads/3), binding Tail to what the slot holds.

restore_slots([], _).
restore_slots([Slot-(Heads-Tail)|Slots], Ix) :-
    arg(Slot, Ix, Tail),
    setarg(Slot, Ix, Heads),
    restore_slots(Slots, Ix).

%!  derivations_above(+N1, +N2, +A, -Bys).
%
%   The derivations N1+1..N2 of the array A, oldest first.

derivations_above(N1, N2, A, Bys) :-
    (   N1 =:= N2
    ->  Bys = []
    ;   N is N1 + 1,
        arg(N, A, By),
        Bys = [By|Bys1],
        derivations_above(N, N2, A, Bys1)
    ).

%!  restore_derivations(+Bys, +N0, +A).
%
%   Puts Bys in the array A (which has room for them) from N0+1 on.

restore_derivations([], _, _).
restore_derivations([By|Bys], N0, A) :-
    N is N0 + 1,
    setarg(N, A, By),
    restore_derivations(Bys, N, A).

%!  drop_level(+Level) is det.
%
%   Removes the literals of Level (`observed` or `static`) from the store
%   and forgets it (the observation level first: the static level is
%   below it).

drop_level(observed) :-
    (   kept_obs_level(_, obs_level(_, _, Log-Below, _, _, _))
    ->  store_facts(T),
        forget_to(Log, Below, T),
        drop_kept_obs_level
    ;   true
    ).
drop_level(static) :-
    (   static_level(level(_, State, _, _))
    ->  state_log(State, Log),
        store_facts(T),
        forget_to(Log, [], T),
        clear_static_level
    ;   true
    ).

%!  forget_to(+Log, +Log0, +Trie) is det.
%
%   Sets to 0 the trie entries of the keys Log added after Log0 (its
%   tail); the index slots are left, as the level's index is dropped with
%   it.

forget_to(Log, Log0, T) :-
    (   Log == Log0
    ->  true
    ;   Log = [E|Log1],
        (   integer(E)
        ->  true
        ;   trie_update(T, E, 0)
        ),
        forget_to(Log1, Log0, T)
    ).

%!  open_store.
%
%   Marks the store in use; a store still marked (a computation cut short by
%   an exception) is replaced by an empty one.

open_store :-
    (   store_exists,
        claim_store
    ->  true
    ;   mark_store_in_use,
        new_store
    ),
    note_static_count(-1, 0).

%!  static_part(+Known, -Part) is det.
%
%   The static level the last closure_state/4 built on: Part is `same`
%   when it is numbered Known (a new static level gets a new number),
%   else static(Serial, Literals), its number and its literals in
%   derivation order.

static_part(Known, Part) :-
    noted_static(Serial, _),
    (   Serial == Known
    ->  Part = same
    ;   static_level(level(_, State, _, _))
    ->  state_literals(State, Literals),
        Part = static(Serial, Literals)
    ;   Part = static(Serial, [])
    ).

%!  state_new_literals(+State, -Literals) is det.
%
%   The literals of State beyond those of its static level, in the order
%   they were derived.

state_new_literals(State, Ls) :-
    state_recent(State, K, O),
    take_reversed(K, O, [], Ls).

%!  state_recent(+State, -K, -Recent) is det.
%
%   The literals of State beyond those of its static level are the first
%   K of Recent, most recent first.

state_recent(st(Order, _, Count, _, _, _, _), K, Order) :-
    noted_static(_, NS),
    K is Count - NS.

%!  take_reversed(+K, +List, +Acc, -Ls) is det.
%
%   Ls is the first K elements of List, reversed, followed by Acc.

take_reversed(K, O, Acc, Ls) :-
    (   K =:= 0
    ->  Ls = Acc
    ;   O = [L|O1],
        K1 is K - 1,
        take_reversed(K1, O1, [L|Acc], Ls)
    ).

%!  release(+StateOrConflict) is det.
%
%   Empties the store of the literals that StateOrConflict (a state, or the
%   conflict closure_state/4 found) added above the levels kept, entry by
%   entry (their values set to 0).  A computation
%   that does not end with release/1 (an exception) leaves its literals to
%   the next closure_state/4, which then starts a new trie.

release(State) :-
    (   State = st(_, Log, _, _, Refusals, _, _)
    ->  unrefuse_to(Refusals, [])
    ;   conflict_log(State, Log)
    ),
    store_facts(T),
    store_index(Ix),
    store_floor(_, Floor),
    undo_to(Log, Floor, T, Ix),
    roomy_levels,
    trie_property(T, value_count(Kept)),
    (   max_released(Max),
        Kept > Max
    ->  trie_destroy(T),
        new_store
    ;   true
    ),
    mark_store_free.

%!  max_released(-Max).
%
%   The released literals stay in the trie with the value 0 (they are not
%   derived), so that the next computation, which mostly derives the same
%   literals, updates their entries instead of inserting them again; past
%   Max entries the trie is replaced by an empty one (and the levels kept in
%   it are dropped).  A literal with a number computed from the observations
%   (an estimate from a position or a battery level) is new almost every
%   cycle, so the trie grows by a few entries a cycle until Max: 200,000
%   took a long mission about 60,000 cycles and tens of MB. 20,000 holds
%   every literal that comes back (a few thousand for the largest missions
%   of scripts/bench_mission) and bounds the trie to a few MB
%   (scripts/soak).

max_released(20000).

%!  roomy_levels.
%
%   The static level's derivations get room for as many as the theory needed
%   so far (derivations_room/1, which a computation that grew them raised),
%   so that the next computation from it does not grow them again; the
%   level's own entries are copied, none beyond.  Only its derivations are
%   replaced (nb_setarg/3): the rest of the level still holds what this
%   computation put on its index, which the backtracking that ends the
%   computation takes off.

roomy_levels :-
    (   static_level(Level),
        Level = level(_, State, _, h(A0)),
        functor(A0, _, Room),
        derivations_room(Wanted),
        Room < Wanted
    ->  state_count(State, N),
        functor(A, by, Wanted),
        copy_args(N, A0, A),
        nb_setarg(4, Level, h(A))
    ;   true
    ).

%!  undo_to(+Log, +Log0, +Trie, +Index).
%
%   Removes the additions of Log made after Log0 (a tail of it), most recent
%   first.

undo_to(Log, Log0, T, Ix) :-
    (   Log == Log0
    ->  true
    ;   Log = [E|Log1],
        (   integer(E)
        ->  arg(E, Ix, [_|Tail]),
            setarg(E, Ix, Tail)
        ;   trie_update(T, E, 0)
        ),
        undo_to(Log1, Log0, T, Ix)
    ).

%!  empty_index(-Ix).
%
%   The index of an empty store, one empty list per slot.  Backtracking
%   before it (the end of a request) discards it.

empty_index(Ix) :-
    (   nmr_theory:index_slots(N)
    ->  true
    ;   N = 0
    ),
    length(Empties, N),
    maplist(=([]), Empties),
    Ix =.. [ix|Empties],
    set_store_index(Ix).

%!  empty_derivations(-H).
%
%   The derivations of an empty store, h(Array), Array as large as the
%   largest one needed so far (derivations_room/1), which the same theory
%   needs again.

empty_derivations(H) :-
    derivations_room(Size0),
    Size is max(256, Size0),
    functor(A, by, Size),
    H = h(A),
    set_store_derivations(H).

%!  put_by(+H, +N, +By).
%
%   By is the derivation of literal N. (setarg/3 fails when N is beyond the
%   array, which then grows.) add_positive/8 and add_negative/9 run the
%   first two goals in line and call put_by/3 only when the array is full.

put_by(H, N, By) :-
    arg(1, H, A),
    (   setarg(N, A, By)
    ->  true
    ;   functor(A, _, Size),
        Size2 is Size * 2,
        functor(A2, by, Size2),
        set_derivations_room(Size2),
        copy_args(Size, A, A2),
        setarg(1, H, A2),
        setarg(N, A2, By)
    ).

%!  copy_args(+I, +A, +A2) is det.
%
%   Arguments 1..I of A2 are those of A.

copy_args(0, _, _) :- !.
copy_args(I, A, A2) :-
    arg(I, A, X),
    arg(I, A2, X),
    I1 is I - 1,
    copy_args(I1, A, A2).

%!  by_of(+N, -By) is det.
%
%   By is the derivation of literal N.

by_of(N, By) :-
    store_derivations(h(A)),
    arg(N, A, By).

%!  priority_extension(+State0, -State) is det.
%
%   Applies defaults to State0 until none applies, always trying first the
%   waiting instance of the earliest default (file order; among instances
%   of one default, the first queued).  An instance is applied when the
%   closure with its consequent is consistent, and blocked otherwise; a
%   blocked instance stays blocked, since states only grow.

priority_extension(st(Order, Log, Count, q(Sorted, Heap, Pending, Seq),
                       Refusals, Applied, Blocked), State) :-
    store_facts(Facts),
    store_refused(RefusedTrie),
    store_index(Index),
    store_derivations(Derivations),
    apply_loop(q(Sorted, Heap, Pending, Seq), Order, Log, Count,
               Refusals, Applied, Blocked,
               store(Facts, RefusedTrie, Index, Derivations), State).

%!  apply_loop(+Queue, +Order, +Log, +Count, +Refusals, +Applied, +Blocked,
%!             +Store, -State) is det.
%
%   The loop of priority_extension/2, on the fields of the state st/7
%   spread out as arguments, so that a step rebuilds no state term: the
%   same steps as next_candidate/5, try_consequent/4 and blocked_state/5,
%   which the search for all extensions takes on the state term.  Queue
%   is the state's q(Sorted, Heap, Pending, Seq); Store is store(Facts,
%   RefusedTrie, Index, Derivations), the handles of the store
%   (store_facts/1, store_refused/1, store_index/1, store_derivations/1),
%   the same at every step.  State is the final state, its queue empty.

apply_loop(q(Sorted0, Heap0, Pending, Seq0), Order, Log, Count,
           Refusals, Applied, Blocked, Store, State) :-
    (   Pending == []
    ->  Sorted1 = Sorted0, Heap1 = Heap0, Seq = Seq0
    ;   flush_pending(q(Sorted0, Heap0, Pending, Seq0),
                      q(Sorted1, Heap1, _, Seq))
    ),
    (   pop_sorted_or_heap(Sorted1, Heap1, Idx, Cand, Sorted, Heap)
    ->  Cand = cand(Label, C, Prems),
        Store = store(Facts, RefusedTrie, Index, Derivations),
        (   candidate_status(Idx, C, Facts, RefusedTrie, Status)
        ->  (   Status == free
            ->  fresh(C, by(Label, default, Prems), Facts, Index, Derivations,
                      Order, Log, Count, Result),
                (   Result = ok(Order1, Log1, Count1, Pending1)
                ->  apply_loop(q(Sorted, Heap, Pending1, Seq),
                               Order1, Log1, Count1, Refusals,
                               [app(Label, C)|Applied], Blocked, Store, State)
                ;   Result = conflict(_, _, _, _, ConflictLog),
                    undo_to(ConflictLog, Log, Facts, Index),
                    blocker(Result, BLit, BRule),
                    Key = Idx-C,
                    trie_insert(RefusedTrie, Key, true),
                    apply_loop(q(Sorted, Heap, [], Seq), Order, Log, Count,
                               [Key|Refusals], Applied,
                               [blk(Label, C, BLit, BRule)|Blocked],
                               Store, State)
                )
            ;   Status = clash(CL, by(CLabel, _, _)),
                Key = Idx-C,
                trie_insert(RefusedTrie, Key, true),
                apply_loop(q(Sorted, Heap, [], Seq), Order, Log, Count,
                           [Key|Refusals], Applied,
                           [blk(Label, C, CL, CLabel)|Blocked], Store, State)
            )
        ;   apply_loop(q(Sorted, Heap, [], Seq), Order, Log, Count,
                       Refusals, Applied, Blocked, Store, State)
        )
    ;   State = st(Order, Log, Count, q(Sorted1, Heap1, [], Seq), Refusals,
                   Applied, Blocked)
    ).

%!  next_candidate(+S0, -Key, -Cand, -Status, -S).
%
%   Pops the lowest waiting instance whose consequent is not derived and
%   that is not refused.  Status is `free` when the complement of the
%   consequent is not derived either, else clash(Complement, ItsDerivation).

next_candidate(S0, Key, Cand, Status, S) :-
    S0 = st(O, G, N, Q00, D, A, B),
    flush_pending(Q00, Q0),
    pop_candidate(Q0, Idx, Cand0, Q1),
    Cand0 = cand(_, C0, _),
    store_facts(T),
    store_refused(R),
    (   candidate_status(Idx, C0, T, R, Status0)
    ->  Key = Idx-C0,
        Cand = Cand0,
        Status = Status0,
        S = st(O, G, N, Q1, D, A, B)
    ;   next_candidate(st(O, G, N, Q1, D, A, B), Key, Cand, Status, S)
    ).

%!  candidate_status(+Idx, +C, +T, +R, -Status) is semidet.
%
%   Fails when C is derived (in the trie T) or Idx-C refused (in the trie
%   R).

candidate_status(Idx, C, T, R, Status) :-
    (   C = ~(K)
    ->  (   trie_lookup(T, K, V),
            V =\= 0
        ->  V > 0,
            \+ trie_lookup(R, Idx-C, _),
            by_of(V, By),
            Status = clash(K, By)
        ;   \+ trie_lookup(R, Idx-C, _),
            Status = free
        )
    ;   (   trie_lookup(T, C, V),
            V =\= 0
        ->  V < 0,
            \+ trie_lookup(R, Idx-C, _),
            M is -V,
            by_of(M, By),
            Status = clash(~(C), By)
        ;   \+ trie_lookup(R, Idx-C, _),
            Status = free
        )
    ).

%!  flush_pending(+Q0, -Q).
%
%   Q0 with its pending instances (in the order they were found) moved to
%   the sorted list or the heap.  A large batch arriving when the sorted
%   list is empty becomes that list, with what the heap held, sorted by
%   default index (keysort/2 is stable, so the instances of one default stay
%   in the order they were found, the heap's first): every instance in the
%   heap was then found after every instance in the sorted list.  Other
%   batches go to the heap, with the priority DefaultIndex << 32 + Seq.

flush_pending(Q, Q) :-
    arg(3, Q, []),
    !.
flush_pending(q(Sorted0, Heap0, Pending, Seq0), q(Sorted, Heap, [], Seq)) :-
    reverse(Pending, Batch),
    (   Sorted0 == [],
        Batch = [_, _, _, _, _, _, _, _|_]
    ->  heap_to_list(Heap0, Prioritised),
        by_index(Prioritised, Batch, Unsorted),
        keysort(Unsorted, Sorted),
        empty_heap(Heap),
        Seq = Seq0
    ;   Sorted = Sorted0,
        heap_add_all(Batch, Seq0, Seq, Heap0, Heap)
    ).

%!  by_index(+Prioritised, +Tail, -Indexed) is det.
%
%   The heap's Priority-Cand pairs as DefaultIndex-Cand, followed by Tail.

by_index([], Tail, Tail).
by_index([P-Cand|Ps], Tail, [Idx-Cand|Is]) :-
    Idx is P >> 32,
    by_index(Ps, Tail, Is).

%!  heap_add_all(+Batch, +Seq0, -Seq, +Heap0, -Heap) is det.
%
%   Adds each Idx-Cand of Batch to the heap with the priority Idx << 32
%   \/ Seq, Seq counting up from Seq0.

heap_add_all([], Seq, Seq, Heap, Heap).
heap_add_all([Idx-Cand|T], Seq0, Seq, Heap0, Heap) :-
    Seq1 is Seq0 + 1,
    Priority is Idx << 32 \/ Seq1,
    add_to_heap(Heap0, Priority, Cand, Heap1),
    heap_add_all(T, Seq1, Seq, Heap1, Heap).

%!  pop_candidate(+Q0, -Idx, -Cand, -Q).
%
%   The instance of the lowest default index, the first found among those of
%   that default (the sorted list's first on a tie, as the heap's are found
%   later).

pop_candidate(q(Sorted, Heap, [], Seq), Idx, Cand, q(Sorted1, Heap1, [], Seq)) :-
    pop_sorted_or_heap(Sorted, Heap, Idx, Cand, Sorted1, Heap1).

%!  pop_sorted_or_heap(+Sorted, +Heap, -Idx, -Cand, -Sorted1, -Heap1)
%!      is semidet.
%
%   pop_candidate/4 on the queue's sorted list and heap; fails when both
%   are empty.

pop_sorted_or_heap(Sorted, Heap, Idx, Cand, Sorted1, Heap1) :-
    (   Sorted = [Idx0-Cand0|Rest]
    ->  (   min_of_heap(Heap, HP, _),
            HP >> 32 < Idx0
        ->  get_from_heap(Heap, P, Cand, Heap1),
            Idx is P >> 32,
            Sorted1 = Sorted
        ;   Idx = Idx0, Cand = Cand0,
            Sorted1 = Rest, Heap1 = Heap
        )
    ;   get_from_heap(Heap, P, Cand, Heap1),
        Idx is P >> 32,
        Sorted1 = []
    ).

%!  try_consequent(+Cand, +Status, +S0, -Result) is det.
%
%   Adds the instance's consequent and closes.  Result is ok(S), S recording
%   it applied, or the conflict, the store then being back to that of S0.

try_consequent(cand(Label, C, Prems), Status, S0, Result) :-
    By = by(Label, default, Prems),
    (   Status = clash(CL, CBy)
    ->  state_log(S0, Log),
        Result = conflict(C, By, CL, CBy, Log)
    ;   add_and_close([C-By], S0, R),
        (   R = ok(S1)
        ->  add_applied(Label, C, S1, S),
            Result = ok(S)
        ;   conflict_log(R, Log),
            state_log(S0, Log0),
            undo_to(Log, Log0),
            Result = R
        )
    ).

%!  blocked_state(+Key, +Cand, +Conflict, +S0, -S).
%
%   S0 with the instance blocked (and refused) after try_consequent/4 found
%   Conflict.

blocked_state(Key, Cand, Conflict, S0, S) :-
    record_blocked(Cand, Conflict, S0, S1),
    refuse(Key, S1, S).

%!  record_blocked(+Cand, +Conflict, +S0, -S) is det.
%
%   S0 with the instance recorded as blocked by what blocker/3 finds in
%   Conflict.

record_blocked(cand(Label, C, _), Conflict, S0, S) :-
    blocker(Conflict, BLit, BRule),
    add_blocked(blk(Label, C, BLit, BRule), S0, S).

%!  unrefuse_to(+Refusals, +Refusals0).
%
%   Removes the refusals of Refusals made after Refusals0 (a tail of it).

unrefuse_to(D, D0) :-
    (   D == D0
    ->  true
    ;   store_refused(R),
        unrefuse_to(D, D0, R)
    ).

%!  unrefuse_to(+Refusals, +Refusals0, +RefusedTrie) is det.
%
%   unrefuse_to/2 on the trie of refusals RefusedTrie.

unrefuse_to(D, D0, R) :-
    (   D == D0
    ->  true
    ;   D = [Key|D1],
        trie_delete(R, Key, _),
        unrefuse_to(D1, D0, R)
    ).

%!  undo_to(+Log, +Log0).
%
%   Removes from the store what was added after Log0 (a tail of Log).

undo_to(Log, Log0) :-
    store_facts(T),
    store_index(Ix),
    undo_to(Log, Log0, T, Ix).

%!  blocker(+Conflict, -Literal, -RuleLabel).
%
%   The literal that blocks a consequent, called once the attempt is undone:
%   the derived literal it contradicts when that one is still derived (it
%   was there before the attempt), else the literal the attempt derived.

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
%   An instance whose consequent no extension can block (search_plan/2)
%   is applied without a choice, before any choice is made: every
%   extension above the current state holds its consequent, and what the
%   extensions share is computed once, above the branches.  The other
%   waiting instances are taken in the priority order; one that may be
%   applied is a choice: either it is applied, or it is left out and must end up
%   blocked.  A final state in which a left-out instance is not blocked is
%   no extension and is dropped; every extension is found exactly once,
%   since the branches split on which consequents it holds.  After each
%   left-out instance the search propagates: a branch in which a left-out
%   instance can no longer be blocked (no instance that could block it is
%   left) is cut at once instead of at its final states.  The priority
%   extension is computed apart (priority_extension/2) and put first.

all_extensions(S0, Max, found(States, More)) :-
    Limit is Max + 1,
    search_plan(S0, Plan),
    priority_first(S0, First),
    safe_first(S0, Plan, S1),
    search(S1, Plan, [], [], Limit, 0-[], _-Found0),
    reverse(Found0, Found1),
    with_first(First, Found1, Limit, Found),
    length(Found, N),
    (   N > Max
    ->  length(States, Max),
        append(States, _, Found),
        More = true
    ;   States = Found,
        More = false
    ).

%   priority_first(+S0, -First): the priority extension of S0 (the store
%   back to S0 afterwards).

priority_first(S0, First) :-
    priority_extension(S0, First),
    state_log(First, Log),
    state_log(S0, Log0),
    undo_to(Log, Log0),
    undo_refusals(First, S0).

%   with_first(+First, +Found, +Limit, -States): the final states Found
%   with the priority extension First in front: in place of the state of
%   Found with its literals, else (Found holds Limit states, so more
%   exist) before them.

with_first(First, Found, Limit, [First|Others]) :-
    state_literals(First, L0),
    msort(L0, Key),
    (   select(S, Found, Others),
        state_literals(S, L),
        msort(L, Key)
    ->  true
    ;   length(Found, N),
        (   N >= Limit
        ->  append(Others, [_], Found)
        ;   Others = Found
        )
    ).

%   safe_first(+S0, +Plan, -S): S0's queue with the safe instances taken
%   out of it, to be applied before any choice (search/7): the search
%   then computes once, above every branch, what all extensions share.

safe_first(st(O, G, N, q(Sorted, Heap, Pending, Seq), D, A, B), _,
           st(O, G, N, q([], Heap1, Queued, Seq), D, A, B)) :-
    heap_to_list(Heap, Prioritised),
    by_index(Prioritised, [], FromHeap),
    reverse(Pending, Found),
    append([Sorted, FromHeap, Found], InOrder),
    reverse(InOrder, Queued),
    empty_heap(Heap1).

%   search(+S0, +Plan, +Excluded, +Open, +Limit, +Acc0, -Acc): depth-first;
%   Acc is Count-FinalStates (most recent first).  Excluded holds the
%   left-out instances, Open those of them not blocked yet whose blockers
%   the search can count (search_plan/2), as Idx-Cand.  Each branch leaves
%   the store as it found it.

search(_, _, _, _, Limit, N-Acc, N-Acc) :-
    N >= Limit,
    !.
search(S00, Plan, Excluded, Open, Limit, Acc0, Acc) :-
    apply_safe(S00, Plan, S0),
    search_node(S0, Plan, Excluded, Open, Limit, Acc0, Acc),
    state_log(S0, Log),
    state_log(S00, Log0),
    undo_to(Log, Log0),
    undo_refusals(S0, S00).

%   apply_safe(+S0, +Plan, -S): S0 with every safe instance waiting in its
%   pending batch applied (or found blocked), and those their closures
%   queue in turn; the others stay waiting.

apply_safe(S0, Plan, S) :-
    S0 = st(O, G, N, q(So, H, P, Seq), D, A, B),
    (   P == []
    ->  S = S0
    ;   partition(safe_instance(Plan), P, Safe, Rest),
        (   Safe == []
        ->  S = S0
        ;   reverse(Safe, InOrder),
            foldl(apply_one_safe, InOrder,
                  st(O, G, N, q(So, H, Rest, Seq), D, A, B), S1),
            apply_safe(S1, Plan, S)
        )
    ).

safe_instance(Plan, Idx-_) :-
    plan_kind(Plan, Idx, safe).

%   apply_one_safe(+Idx-Cand, +S0, -S): the instance applied, or blocked,
%   unless its consequent is derived or it is refused.  Its closure's new
%   instances go to S's pending batch.

apply_one_safe(Idx-Cand, S0, S) :-
    Cand = cand(_, C, _),
    store_facts(T),
    store_refused(R),
    (   candidate_status(Idx, C, T, R, Status)
    ->  try_consequent(Cand, Status, S0, Res),
        (   Res = ok(S)
        ->  true
        ;   blocked_state(Idx-C, Cand, Res, S0, S)
        )
    ;   S = S0
    ).

search_node(S0, Plan, Excluded, Open, Limit, Acc0, Acc) :-
    (   next_candidate(S0, Key, Cand, Status, S1)
    ->  try_consequent(Cand, Status, S1, R),
        (   R = ok(SApply)
        ->  Key = Idx-_,
            search(SApply, Plan, Excluded, Open, Limit, Acc0, Acc1),
            state_log(SApply, LogApply),
            state_log(S1, Log1),
            undo_to(LogApply, Log1),
            plan_kind(Plan, Idx, Kind),
            (   Kind == safe
            ->  Acc = Acc1
            ;   refuse(Key, S1, SLeft),
                (   Kind == counted
                ->  Open0 = [Idx-Cand|Open]
                ;   Open0 = Open
                ),
                (   still_blockable(Open0, Plan, Open1)
                ->  search(SLeft, Plan, [Cand|Excluded], Open1, Limit,
                           Acc1, Acc)
                ;   Acc = Acc1
                ),
                undo_refusals(SLeft, S1)
            )
        ;   blocked_state(Key, Cand, R, S1, S2),
            search(S2, Plan, Excluded, Open, Limit, Acc0, Acc),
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

%   still_blockable(+Open0, +Plan, -Open) is semidet: fails when a
%   left-out instance of Open0 is not blocked and can no longer be: its
%   consequent's complement is not derived and every instance that has
%   that complement as its consequent is refused (left out or blocked).
%   Open is Open0 without the instances already blocked.

still_blockable([], _, []).
still_blockable([Idx-Cand|T], Plan, Open) :-
    Cand = cand(_, C, _),
    complement(C, NC),
    (   holds(NC)
    ->  Open = Open1
    ;   Plan = plan(_, Fixed),
        rb_lookup(NC, Js, Fixed),
        store_refused(R),
        member(J, Js),
        \+ trie_lookup(R, J-NC, _)
    ->  Open = [Idx-Cand|Open1]
    ;   fail
    ),
    still_blockable(T, Plan, Open1).

%   Conflict analysis.  Which instances need a choice is found on the
%   keys of the literals (predicate, arity and sign; literal_key/2), from
%   the rules' keys (nmr_theory:rule_keys/4), then refined on Cl(W_obs).
%
%   An instance with consequent C, of key K, is blocked in an extension E
%   when Cl(E + C) is inconsistent.  Let S be the state the search is in,
%   with C applicable (Cl(S + C) consistent), and E any extension above
%   S.  The literals of E not in S are derived from consequents of
%   defaults, so their keys are in Dyn: the keys of the consequents,
%   closed under the rules (a W rule or a default with a body key in the
%   set adds its head key).  The cone of K is the set of keys reachable
%   from K through one W rule or more.  A conflict in Cl(E + C) needs a
%   literal of the cone (or C) against its complement, or `false`.  So C
%   is never blocked above S when
%     - `false` is not in the cone of K,
%     - no key S of the cone has its complement in Dyn or among the keys
%       of Cl(W_obs) (a cone literal derived later may meet a literal
%       derived now), and
%     - the complement of K is not in Dyn (~C cannot be derived later;
%       it is not derived now, since C is applicable).
%   Such an instance is `safe`.  When the first two hold and the
%   complement of K is not in Prop, the keys derived in one step or more
%   from a key of Dyn, then ~C can only ever be the consequent of an
%   instance already waiting at the root (its prerequisite holds in
%   Cl(W_obs)): the instance is blocked in the end only if one of those
%   is applied, and is `counted` (still_blockable/3).  Any other instance
%   is `open`: a left-out one is checked at the final state only.

%   search_plan(+S0, -Plan): Plan is plan(Kinds, Fixed), Kinds a term
%   whose argument I is the kind (safe, counted, open) of the instances of
%   default I; Fixed maps each consequent C waiting in S0's queue to the
%   default indexes of its instances there.
%
%   Only the rules that can fire count: Avail is the least set of keys
%   that holds those of Cl(W_obs) and the head key of every rule (W rule
%   or default) whose body keys are all in it; a rule with a body key out
%   of Avail never fires, in an extension or in the closure of one with a
%   consequent.  Dyn and Prop are then taken over the rules that can fire.

search_plan(S0, plan(Kinds, Fixed)) :-
    conflict_graph(g(Rules, ByBody, Cons)),
    state_literals(S0, Lits),
    maplist(literal_key, Lits, Keys0),
    sort(Keys0, Present),
    available(Present, Rules, ByBody, Live),
    live_graph(Rules, Live, WPred, Succ, Starts),
    empty_nb_set(DynSet),
    walk_forward(Starts, Succ, DynSet),
    findall(K, gen_nb_set(DynSet, K), Dyn0),
    sort(Dyn0, Dyn),
    findall(H, ( member(K, Dyn), rb_lookup(K, Hs, Succ), member(H, Hs) ),
            Prop0),
    sort(Prop0, Prop),
    ord_union(Dyn, Present, Possible),
    maplist(complement_key, Possible, Bad0),
    sort([p(false, 0)|Bad0], Bad),
    reaches(Bad, WPred, Loud),
    length(Cons, N),
    functor(Kinds, kinds, N),
    foldl(default_kind(Loud, Dyn, Prop, Kinds), Cons, 1, _),
    arg(4, S0, q(Sorted, Heap, Pending, _)),
    heap_to_list(Heap, Prioritised),
    by_index(Prioritised, Pending, Queued0),
    append(Sorted, Queued0, Queued),
    findall(C-I, member(I-cand(_, C, _), Queued), Pairs0),
    sort(Pairs0, Pairs),
    group_pairs_by_key(Pairs, Groups),
    list_to_rbtree(Groups, Fixed).

%   available(+Present, +Rules, +ByBody, -Live): Live is a term whose
%   argument R is 0 when rule R can fire (all its body keys in Avail,
%   above).  ByBody maps a key to the rules it is a body key of.

available(Present, Rules, ByBody, Live) :-
    functor(Rules, _, N),
    functor(Live, live, N),
    forall(between(1, N, R),
           ( arg(R, Rules, r(_, _, Body, _)),
             length(Body, Missing),
             nb_setarg(R, Live, Missing) )),
    empty_nb_set(Seen),
    findall(R, ( between(1, N, R), arg(R, Live, 0) ), Free),
    heads_of(Free, Rules, Heads),
    append(Present, Heads, Keys),
    make_available(Keys, Rules, ByBody, Live, Seen).

make_available([], _, _, _, _).
make_available([K|Ks], Rules, ByBody, Live, Seen) :-
    (   add_nb_set(K, Seen, true)
    ->  (   rb_lookup(K, Rs, ByBody)
        ->  foldl(count_down(Live), Rs, [], Fired),
            heads_of(Fired, Rules, Heads),
            append(Heads, Ks, Ks1)
        ;   Ks1 = Ks
        )
    ;   Ks1 = Ks
    ),
    make_available(Ks1, Rules, ByBody, Live, Seen).

count_down(Live, R, Fired0, Fired) :-
    arg(R, Live, M0),
    M is M0 - 1,
    nb_setarg(R, Live, M),
    (   M =:= 0
    ->  Fired = [R|Fired0]
    ;   Fired = Fired0
    ).

heads_of([], _, []).
heads_of([R|Rs], Rules, [H|Hs]) :-
    arg(R, Rules, r(_, _, _, H)),
    heads_of(Rs, Rules, Hs).

%   live_graph(+Rules, +Live, -WPred, -Succ, -Starts): over the rules that
%   can fire, WPred maps a W rule head key to its body keys, Succ a body
%   key to the head keys, and Starts are the consequent keys of the
%   defaults.

live_graph(Rules, Live, WPred, Succ, Starts) :-
    functor(Rules, _, N),
    findall(R-Rule, ( between(1, N, R), arg(R, Live, 0),
                      arg(R, Rules, Rule) ), LiveRules),
    findall(H-B, ( member(_-r(w, _, Bs, H), LiveRules), member(B, Bs) ), WE),
    key_map(WE, WPred),
    findall(B-H, ( member(_-r(_, _, Bs, H), LiveRules), member(B, Bs) ), All),
    key_map(All, Succ),
    findall(C, member(_-r(default, _, _, C), LiveRules), Starts0),
    sort(Starts0, Starts).

default_kind(Loud, Dyn, Prop, Kinds, K, I, I1) :-
    I1 is I + 1,
    complement_key(K, NK),
    (   ord_memberchk(K, Loud)
    ->  Kind = open
    ;   \+ ord_memberchk(NK, Dyn)
    ->  Kind = safe
    ;   \+ ord_memberchk(NK, Prop)
    ->  Kind = counted
    ;   Kind = open
    ),
    nb_setarg(I, Kinds, Kind).

plan_kind(plan(Kinds, _), I, Kind) :-
    arg(I, Kinds, Kind).

complement_key(p(N, A), n(N, A)).
complement_key(n(N, A), p(N, A)).

%   reaches(+Targets, +Pred, -Keys): Keys (ordered) are the keys from which
%   a key of Targets is reached through one W rule or more; Pred maps a
%   key to the body keys of the W rules whose head it is.

reaches(Targets, Pred, Keys) :-
    predecessors(Targets, Pred, Next),
    empty_nb_set(Seen),
    walk_back(Next, Pred, Seen),
    findall(K, gen_nb_set(Seen, K), Keys0),
    sort(Keys0, Keys).

walk_back([], _, _).
walk_back([K|Ks], Pred, Seen) :-
    (   add_nb_set(K, Seen, true)
    ->  predecessors([K], Pred, Next),
        append(Next, Ks, Ks1)
    ;   Ks1 = Ks
    ),
    walk_back(Ks1, Pred, Seen).

predecessors(Keys, Pred, Next) :-
    findall(B, ( member(K, Keys),
                 rb_lookup(K, Bs, Pred),
                 member(B, Bs) ),
            Next).

%   conflict_graph(-Graph): g(Rules, ByBody, Cons) for the theory in
%   force, computed once per theory: Rules a term whose arguments are
%   r(Kind, Index, BodyKeys, HeadKey) for each rule (BodyKeys without
%   repetition), ByBody maps a key to the rules (argument numbers) it is a
%   body key of, Cons the consequent keys of the defaults in order.

conflict_graph(Graph) :-
    theory_generation(Gen),
    (   cached_conflict_graph(Gen, Graph0)
    ->  Graph = Graph0
    ;   build_conflict_graph(Graph),
        cache_conflict_graph(Gen, Graph)
    ).

build_conflict_graph(g(Rules, ByBody, Cons)) :-
    findall(r(Kind, I, Bs, H), ( nmr_theory:rule_keys(Kind, I, Bs0, H),
                                 sort(Bs0, Bs) ),
            RuleList),
    Rules =.. [rules|RuleList],
    findall(B-R, ( nth1(R, RuleList, r(_, _, Bs, _)), member(B, Bs) ), BR),
    key_map(BR, ByBody),
    findall(I-C, member(r(default, I, _, C), RuleList), IC0),
    keysort(IC0, IC),
    pairs_values(IC, Cons).

walk_forward([], _, _).
walk_forward([K|Ks], Succ, Seen) :-
    (   add_nb_set(K, Seen, true)
    ->  (   rb_lookup(K, Next, Succ)
        ->  append(Next, Ks, Ks1)
        ;   Ks1 = Ks
        )
    ;   Ks1 = Ks
    ),
    walk_forward(Ks1, Succ, Seen).

%   key_map(+Pairs, -Map): Map (an rbtree) maps each key of Pairs to the
%   ordered list of its values.

key_map(Pairs0, Map) :-
    sort(Pairs0, Pairs),
    group_pairs_by_key(Pairs, Groups),
    list_to_rbtree(Groups, Map).

%   all_blocked(+Excluded, +S0, -S): every left-out instance is blocked in
%   the final state S0; S records them as blocked.

all_blocked([], S, S).
all_blocked([Cand|T], S0, S) :-
    Cand = cand(_, C, _),
    consequent_status(C, Status),
    try_consequent(Cand, Status, S0, R),
    (   R = ok(S1)
    ->  state_log(S1, Log1),
        state_log(S0, Log0),
        undo_to(Log1, Log0),
        fail
    ;   record_blocked(Cand, R, S0, S2),
        all_blocked(T, S2, S)
    ).

%   consequent_status(+C, -Status) is semidet: as candidate_status/3,
%   without refusals.

consequent_status(C, Status) :-
    store_facts(T),
    (   C = ~(K)
    ->  (   trie_lookup(T, K, V),
            V =\= 0
        ->  V > 0,
            by_of(V, By),
            Status = clash(K, By)
        ;   Status = free
        )
    ;   (   trie_lookup(T, C, V),
            V =\= 0
        ->  V < 0,
            M is -V,
            by_of(M, By),
            Status = clash(~(C), By)
        ;   Status = free
        )
    ).

%!  derivation(+Literal, -Derivation) is semidet.
%
%   Derivation is d(Literal, Label, Kind, Premises) for a literal of the
%   store, Premises holding the derivations of the body literals the rule
%   used, recursively.  Fails when Literal is not derived.

derivation(L, D) :-
    fact_by(L, By),
    by_derivation(L, By, D).

%!  by_derivation(+Literal, +By, -Derivation) is det.
%
%   Derivation is d(Literal, Label, Kind, Premises), Premises the
%   derivations of the premises, or `cut` for a literal deeper than
%   max_derivation_depth/1 levels or beyond max_derivation_steps/1 steps:
%   the tree of a long chain of rules, or of premises shared many times,
%   would grow beyond what a caller can read or print.

by_derivation(L, By, D) :-
    max_derivation_depth(Depth),
    max_derivation_steps(Steps),
    by_derivation(L, By, Depth, Steps, _, D).

%!  max_derivation_depth(-Depth) is det.
%!  max_derivation_steps(-Steps) is det.

max_derivation_depth(1000).
max_derivation_steps(10000).

%!  by_derivation(+L, +By, +Depth, +Steps0, -Steps, -Derivation) is det.
%
%   by_derivation/3 within Depth levels and Steps0 steps, Steps those
%   left.

by_derivation(L, by(Label, Kind, Prems), Depth, B0, B, d(L, Label, Kind, Ds)) :-
    (   Prems == []
    ->  Ds = [], B = B0
    ;   Depth > 0,
        B0 > 0
    ->  Depth1 is Depth - 1,
        premise_derivations(Prems, Depth1, B0, B, Ds)
    ;   Ds = cut, B = B0
    ).

%!  premise_derivations(+Premises, +Depth, +Steps0, -Steps, -Ds) is det.
%
%   The derivations of Premises, each from the store (a premise no longer
%   derived is d(L, unknown, rule, [])).

premise_derivations([], _, B, B, []).
premise_derivations([L|Ls], Depth, B0, B, [D|Ds]) :-
    B1 is B0 - 1,
    (   fact_by(L, By)
    ->  by_derivation(L, By, Depth, B1, B2, D)
    ;   D = d(L, unknown, rule, []),
        B2 = B1
    ),
    premise_derivations(Ls, Depth, B2, B, Ds).

%   The store.

%!  holds(+Literal) is semidet.
%
%   Literal is derived.

holds(~(A)) :-
    !,
    store_facts(T),
    trie_lookup(T, A, V),
    V < 0.
holds(A) :-
    store_facts(T),
    trie_lookup(T, A, V),
    V > 0.

%!  fact_by(+Literal, -By) is semidet.
%
%   The derivation of a derived literal.

fact_by(L, By) :-
    store_facts(T),
    (   L = ~(A)
    ->  trie_lookup(T, A, V),
        V < 0,
        N is -V
    ;   trie_lookup(T, L, N),
        N > 0
    ),
    by_of(N, By).

%!  store_size(-Count) is det.
%
%   The number of literals in the store (for tests): the entries whose
%   value is not 0.  (SWI-Prolog 9.0.4 was seen to crash enumerating a
%   trie whose entries were all deleted; entries of this trie are set to
%   0, never deleted.)

store_size(N) :-
    store_facts(T),
    aggregate_all(count, (trie_gen(T, _, V), V =\= 0), N).

%!  add_and_close(+Pending, +S0, -Result).
%
%   Adds the literals L-By of Pending and closes under the W rules, queueing
%   the defaults they make applicable.  Result is ok(S) or conflict(L, ByL,
%   CL, ByCL, Log), Log the store's log when the conflict was found.

add_and_close(Items, st(Order0, Log0, Count0, q(Sorted, Heap, Pending0, Seq),
                        Refusals, Applied, Blocked), Result) :-
    store_facts(T),
    store_index(Ix),
    store_derivations(By),
    news(Items, T, Ix, By, Order0, Log0, Count0, Agenda, Agenda, Pending0, R),
    (   R = ok(Order, Log, Count, Pending)
    ->  Result = ok(st(Order, Log, Count, q(Sorted, Heap, Pending, Seq),
                       Refusals, Applied, Blocked))
    ;   Result = R
    ).

%!  news(+Items, +T, +Ix, +H, +O0, +G0, +N0, +Q, ?QT, +P0, -Result).
%
%   Adds each L-By of Items that is not derived yet, appending it to the
%   agenda Q-QT, then closes (close_queue/10).  Result is ok(O, G, N, P)
%   (order, log, count, pending instances) or the conflict.

news([], T, Ix, H, O, G, N, Q, QT, P, R) :-
    close_queue(Q, QT, T, Ix, H, O, G, N, P, R).
news([L-By|Xs], T, Ix, H, O0, G0, N0, Q, QT, P, R) :-
    (   L = ~(A)
    ->  (   trie_lookup(T, A, V),
            V =\= 0
        ->  (   V < 0
            ->  news(Xs, T, Ix, H, O0, G0, N0, Q, QT, P, R)
            ;   by_of(V, CBy),
                R = conflict(L, By, A, CBy, G0)
            )
        ;   N is N0 + 1,
            add_negative(L, A, N, By, T, Ix, H, G0, G),
            QT = [L|QT1],
            news(Xs, T, Ix, H, [L|O0], G, N, Q, QT1, P, R)
        )
    ;   L == false
    ->  R = conflict(false, By, none, none, G0)
    ;   trie_lookup(T, L, V),
        V =\= 0
    ->  (   V > 0
        ->  news(Xs, T, Ix, H, O0, G0, N0, Q, QT, P, R)
        ;   M is -V,
            by_of(M, CBy),
            R = conflict(L, By, ~(L), CBy, G0)
        )
    ;   N is N0 + 1,
        add_positive(L, N, By, T, Ix, H, G0, G),
        QT = [L|QT1],
        news(Xs, T, Ix, H, [L|O0], G, N, Q, QT1, P, R)
    ).

%!  fresh(+L, +By, +T, +Ix, +H, +O0, +G0, +N0, -Result).
%
%   News/11 for the one literal L (not `false`), which is known to be
%   neither derived nor contradicted (candidate_status/5 just looked it up).

fresh(L, By, T, Ix, H, O0, G0, N0, R) :-
    N is N0 + 1,
    (   L = ~(A)
    ->  add_negative(L, A, N, By, T, Ix, H, G0, G)
    ;   add_positive(L, N, By, T, Ix, H, G0, G)
    ),
    close_queue([L|Q], Q, T, Ix, H, [L|O0], G, N, [], R).

%!  add_positive(+L, +N, +By, +T, +Ix, +H, +G0, -G) is det.
%!  add_negative(+L, +A, +N, +By, +T, +Ix, +H, +G0, -G) is det.
%
%   Store the new literal L (L = ~A) as number N derived by By, in the
%   trie, the derivations and its index slot, G being the log G0 with what
%   they added.

add_positive(L, N, By, T, Ix, H, G0, G) :-
    trie_update(T, L, N),
    arg(1, H, BA),
    (   setarg(N, BA, By)
    ->  true
    ;   put_by(H, N, By)
    ),
    (   nmr_theory:index_p(L, L, Ix, [L|G0], G)
    ->  true
    ;   G = [L|G0]
    ).

add_negative(L, A, N, By, T, Ix, H, G0, G) :-
    NN is -N,
    trie_update(T, A, NN),
    arg(1, H, BA),
    (   setarg(N, BA, By)
    ->  true
    ;   put_by(H, N, By)
    ),
    (   nmr_theory:index_n(A, L, Ix, [A|G0], G)
    ->  true
    ;   G = [A|G0]
    ).

%!  close_queue(+Q, ?QT, +T, +Ix, +H, +O, +G, +N, +P, -Result).
%
%   Fires the literals of the agenda Q-QT in turn.  A literal that no body
%   mentions has no clause of fire_p/7 or fire_n/7 (a clause for every other
%   literal would leave a choice point at each call).

close_queue(Q, QT, T, Ix, H, O, G, N, P, R) :-
    (   Q == QT
    ->  R = ok(O, G, N, P)
    ;   Q = [L|Q1],
        (   L = ~(A)
        ->  (   nmr_theory:fire_n(A, T, Ix, News, [], P, P1)
            ->  true
            ;   News = [], P1 = P
            )
        ;   nmr_theory:fire_p(L, T, Ix, News, [], P, P1)
        ->  true
        ;   News = [], P1 = P
        ),
        news(News, T, Ix, H, O, G, N, Q1, QT, P1, R)
    ).

%!  rev_append(+Xs, +Tail, -List).
%
%   List is the reverse of Xs, then Tail.

rev_append([], L, L).
rev_append([X|Xs], L0, L) :-
    rev_append(Xs, [X|L0], L).

%!  size_guard(+Grows, +Literal, +Label).
%
%   A rule whose head builds compound arguments may derive ever larger
%   literals (p(X) -> p(s(X))); comparing and hashing them would cost time
%   out of proportion with the inference count, so a literal of more than
%   max_literal_size/1 nodes (counted as a tree) is a resource error.  Other
%   rules only pass on terms that already occur (nmr_loader).

size_guard(no, _, _).
size_guard(yes, L, Label) :-
    (   small_literal(L)
    ->  true
    ;   too_large(L, Label)
    ).

%!  max_literal_size(-Nodes) is det.

max_literal_size(1000).

%!  small_literal(+L) is semidet.
%
%   L has at most max_literal_size/1 nodes.

small_literal(L) :-
    max_literal_size(Max),
    size_within(L, Max, _).

%!  size_within(+T, +B0, -B) is semidet.
%!  args_within(+I, +Arity, +T, +B0, -B) is semidet.
%
%   T (its arguments from I on) has fewer than B0 nodes, B0 - B of them.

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

%!  integer_guard(+Label).
%
%   The rule Label computed an integer of more than max_digits/1 digits (see
%   nmr_loader, comparison_code/3).

integer_guard(Label) :-
    max_digits(D),
    format(string(Msg),
           "rule ~w computed an integer of more than ~D digits (the bound on integers)",
           [Label, D]),
    throw(nmr_error(resource, Msg)).

%!  power_guard(+Op, +A, +B, +Label).
%
%   A Op B (Op one of ^, **, <<, >>) is an integer of at most max_digits/1
%   digits, or not an integer.

power_guard(Op, A, B, Label) :-
    (   integer(A), integer(B),
        result_bits(Op, A, B, Bits),
        max_digits(D),
        Bits > D * 3.33
    ->  format(string(Msg),
               "rule ~w: ~w ~w ~w would be an integer of more than ~D digits (the bound on integers)",
               [Label, A, Op, B, D]),
        throw(nmr_error(resource, Msg))
    ;   true
    ).

%!  result_bits(+Op, +A, +B, -Bits) is semidet.
%
%   About the bits of A Op B; fails when it cannot be large.

result_bits(Op, A, B, Bits) :-
    (   ( Op == (^) ; Op == (**) )
    ->  B > 1,
        abs(A) > 1,
        Bits is B * msb(abs(A))
    ;   Op == (<<)
    ->  A =\= 0,
        Bits is B + msb(abs(A))
    ;   Op == (>>)
    ->  A =\= 0,
        Bits is -B + msb(abs(A))
    ).

%!  too_large(+L, +Label) is det.
%
%   Throws the resource error of a literal L of more than
%   max_literal_size/1 nodes derived by rule Label.

too_large(L, Label) :-
    max_literal_size(Max),
    literal_key(L, Key),
    arg(1, Key, N),
    arg(2, Key, A),
    format(string(Msg),
           "rule ~w derived a literal of ~w/~w with more than ~D nodes: does the theory derive without end?",
           [Label, N, A, Max]),
    throw(nmr_error(resource, Msg)).
