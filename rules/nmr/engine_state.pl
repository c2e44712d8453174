:- module(nmr_engine_state,
          [ % The theory in force (nmr_loader writes, nmr_extension reads)
            new_theory_state/0,
            theory_generation/1,
            next_scan_id/1,
            allocate_index_slots/2,
            index_slots_used/1,
            derivations_room/1,
            set_derivations_room/1,
            % W_obs as the caller gave it (nmr_engine, nmr_check)
            given/3,
            set_given/3,
            given_key/2,
            next_given_key/2,
            % Caches of parsed and written literals (nmr_engine, nmr_syntax)
            parsed_literal/2,
            remember_parsed_literal/3,
            text_cache/1,
            new_text_cache/1,
            % The store of derived literals (nmr_extension)
            store_exists/0,
            new_store/0,
            store_facts/1,
            store_refused/1,
            claim_store/0,
            mark_store_in_use/0,
            mark_store_free/0,
            store_index/1,
            set_store_index/1,
            store_derivations/1,
            set_store_derivations/1,
            store_floor/2,
            set_store_floor/2,
            static_level/1,
            set_static_level/1,
            clear_static_level/0,
            new_static_serial/0,
            static_serial/1,
            note_static_count/2,
            noted_static/2,
            kept_obs_level/2,
            keep_obs_level/2,
            drop_kept_obs_level/0,
            cached_conflict_graph/2,
            cache_conflict_graph/2,
            % The accessors above, expanded in line where they are called
            goal_expansion/2
          ]).

/** <module> Every piece of mutable state the engine keeps between goals

The engine's modules keep no global variable, flag, record or dynamic
predicate of their own: what outlives one goal is here, behind the
predicates below, so that the whole of it can be read in one place and no
module reads another's globals.  (The compiled theory, module nmr_theory,
is code rather than state: nmr_loader writes it and nmr_extension calls
it; see nmr_loader.  The designers' tool nmr_check keeps the tables of one
check in its own module, and reads W_obs's keys here.)

Four kinds of storage, each chosen for its cost and its lifetime:

  - Flags (flag/3) are global to the process and hold integers: the
    counters below.
  - Global variables of the thread: nb_setval/2 copies a value once and
    keeps it across goals (nb_getval/2 hands it out without copying);
    b_setval/2 keeps a value for one computation, undone by the
    backtracking that ends it.  The store's terms changed in place with
    setarg/3 are of the second kind.
  - A record (recorda/3) holds the observation level: a copy outside the
    stacks (see kept_obs_level/2).
  - Dynamic predicates: the cache of parsed literals (clauses found by
    first-argument indexing) and the reference to the observation level's
    record (thread_local).

The state, by owner:

  | State                     | Storage                 | Written by         | Read by            |
  |---------------------------|-------------------------|--------------------|--------------------|
  | theory generation         | flag nmr_theory_generation | nmr_loader      | nmr_extension      |
  | scan clause numbers       | flag nmr_scan_id        | nmr_loader         | nmr_loader         |
  | index slots allocated     | flag nmr_index_slots    | nmr_loader         | nmr_loader         |
  | derivation room           | flag nmr_by_size        | nmr_loader, nmr_extension | nmr_extension |
  | static facts, observations| nb nmr_given_static, nmr_given_observed | nmr_engine | nmr_engine |
  | their version keys        | flags nmr_static_key, nmr_observed_key | nmr_engine, nmr_check | nmr_engine, nmr_check |
  | parsed literals           | dynamic parsed/2, flag nmr_parsed | nmr_engine | nmr_engine        |
  | written literals          | nb nmr_texts (a trie)   | nmr_syntax         | nmr_syntax         |
  | the store's tries         | nb nmr_facts, nmr_refused | nmr_extension    | nmr_extension      |
  | store in use              | flag nmr_store_in_use   | nmr_extension      | nmr_extension      |
  | index, derivations        | b nmr_ix, nmr_by        | nmr_extension      | nmr_extension      |
  | floor of the levels       | b nmr_floor             | nmr_extension      | nmr_extension      |
  | static level              | nb nmr_level_static, flag nmr_static_serial, b nmr_static | nmr_extension | nmr_extension |
  | observation level         | record nmr_level_obs, thread_local kept_obs/2 | nmr_extension | nmr_extension |
  | conflict graph            | nb nmr_conflict_graph   | nmr_extension      | nmr_extension      |

Every predicate here is a thin wrapper over the builtin it names; what
the values mean is told where they are used.  Those that wrap one builtin
are expanded in line where they are called (goal_expansion/2, at the
end), so that reading the state costs what the builtin costs.
*/

                 /*******************************
                 *      THE THEORY IN FORCE     *
                 *******************************/

%!  new_theory_state is det.
%
%   A new theory is being installed: its generation is the next one, and
%   its scan clauses, index slots and derivation room start from none.

new_theory_state :-
    flag(nmr_scan_id, _, 0),
    flag(nmr_by_size, _, 0),
    flag(nmr_theory_generation, G, G + 1),
    flag(nmr_index_slots, _, 0).

%!  theory_generation(-Generation:integer) is det.
%
%   The number of the theory in force: a new one for each theory
%   installed, so that what was computed from the previous one is known
%   stale.

theory_generation(G) :-
    flag(nmr_theory_generation, G, G).

%!  next_scan_id(-Id:integer) is det.
%
%   A number for a new scan clause of the theory being compiled (1, 2, ...).

next_scan_id(Id) :-
    flag(nmr_scan_id, Id0, Id0 + 1),
    Id is Id0 + 1.

%!  allocate_index_slots(+Width:integer, -First:integer) is det.
%
%   Width new slots of the store's index term, First the first of them.

allocate_index_slots(Width, First) :-
    flag(nmr_index_slots, Used, Used + Width),
    First is Used + 1.

%!  index_slots_used(-N:integer) is det.

index_slots_used(N) :-
    flag(nmr_index_slots, N, N).

%!  derivations_room(-Size:integer) is det.
%
%   The size of the largest derivation array the theory in force needed
%   so far (0 for a new theory).

derivations_room(Size) :-
    flag(nmr_by_size, Size, Size).

%!  set_derivations_room(+Size:integer) is det.

set_derivations_room(Size) :-
    flag(nmr_by_size, _, Size).

                 /*******************************
                 *     W_OBS AS IT WAS GIVEN    *
                 *******************************/

%!  given(+Which, -Texts:list, -Literals:list) is det.
%
%   The static facts (Which = static) or the observations (Which =
%   observed) in force, as the texts the caller gave and as literals;
%   none before the first are set.

given(Which, Texts, Literals) :-
    given_variable(Which, Var),
    (   nb_current(Var, given(Texts0, Literals0))
    ->  Texts = Texts0,
        Literals = Literals0
    ;   Texts = [],
        Literals = []
    ).

%!  set_given(+Which, +Texts:list, +Literals:list) is det.
%
%   Replaces the static facts or the observations, which get a new key
%   (given_key/2).

set_given(Which, Texts, Literals) :-
    given_variable(Which, Var),
    nb_setval(Var, given(Texts, Literals)),
    given_flag(Which, Flag),
    flag(Flag, K, K + 1).

%!  given_key(+Which, -Key:integer) is det.
%
%   The version of the static facts or of the observations: the store
%   keeps their closure while it stays the same.

given_key(static, Key) :-
    flag(nmr_static_key, Key, Key).
given_key(observed, Key) :-
    flag(nmr_observed_key, Key, Key).

%!  next_given_key(+Which, -Key:integer) is det.
%
%   A new version Key, for literals given to closure_state/4 directly
%   (nmr_check evaluates its cases so): the closure the store keeps under
%   the previous key is not taken for theirs.

next_given_key(Which, Key) :-
    given_flag(Which, Flag),
    flag(Flag, K, K + 1),
    Key is K + 1.

given_variable(static, nmr_given_static).
given_variable(observed, nmr_given_observed).

given_flag(static, nmr_static_key).
given_flag(observed, nmr_observed_key).

                 /*******************************
                 *     CACHES OF LITERALS       *
                 *******************************/

:- dynamic parsed/2.

%!  parsed_literal(+Key:atom, -Literal) is semidet.
%
%   The literal parsed from the text Key, when it is remembered.

parsed_literal(Key, Literal) :-
    parsed(Key, Literal).

%!  remember_parsed_literal(+Key:atom, +Literal, +Max:integer) is det.
%
%   Remembers Literal as the parse of Key; a cache that holds Max entries
%   is emptied first.

remember_parsed_literal(Key, Literal, Max) :-
    flag(nmr_parsed, N, N + 1),
    (   N >= Max
    ->  retractall(parsed(_, _)),
        flag(nmr_parsed, _, 1)
    ;   true
    ),
    assertz(parsed(Key, Literal)).

%!  text_cache(-Cache) is det.
%
%   The trie of the texts of the literals written lately (of the thread
%   that writes), created when there is none.

text_cache(Cache) :-
    (   nb_current(nmr_texts, Cache0)
    ->  Cache = Cache0
    ;   new_text_cache(Cache)
    ).

%!  new_text_cache(-Cache) is det.
%
%   Replaces the text cache by an empty trie, Cache.

new_text_cache(Cache) :-
    trie_new(Cache),
    nb_setval(nmr_texts, Cache).

                 /*******************************
                 *          THE STORE           *
                 *******************************/

%!  store_exists is semidet.
%
%   The thread has a store (new_store/0 made it).

store_exists :-
    nb_current(nmr_facts, _).

%!  new_store is det.
%
%   Gives the thread an empty store: new tries of the derived literals
%   and of the refused instances, no static level and no observation
%   level.  (The tries of a previous store are left to the caller.)

new_store :-
    trie_new(T),
    nb_setval(nmr_facts, T),
    trie_new(R),
    nb_setval(nmr_refused, R),
    clear_static_level,
    drop_kept_obs_level.

%!  store_facts(-Trie) is det.
%
%   The trie of the derived literals.

store_facts(T) :-
    nb_getval(nmr_facts, T).

%!  store_refused(-Trie) is det.
%
%   The trie of the refused instances.

store_refused(R) :-
    nb_getval(nmr_refused, R).

%!  claim_store is semidet.
%
%   Marks the store in use; fails when it was (a computation cut short).

claim_store :-
    flag(nmr_store_in_use, 0, 1).

%!  mark_store_in_use is det.

mark_store_in_use :-
    flag(nmr_store_in_use, _, 1).

%!  mark_store_free is det.

mark_store_free :-
    flag(nmr_store_in_use, _, 0).

%!  store_index(-Index) is det.
%!  set_store_index(+Index) is det.
%
%   The index term of the computation (b_setval/2: backtracking before it
%   discards it).

store_index(Ix) :-
    b_getval(nmr_ix, Ix).

set_store_index(Ix) :-
    b_setval(nmr_ix, Ix).

%!  store_derivations(-Holder) is det.
%!  set_store_derivations(+Holder) is det.
%
%   The derivations of the computation, h(Array) (b_setval/2).

store_derivations(H) :-
    b_getval(nmr_by, H).

set_store_derivations(H) :-
    b_setval(nmr_by, H).

%!  store_floor(-Level, -Log) is det.
%!  set_store_floor(+Level, +Log) is det.
%
%   The highest level in force (`none`, `static` or `observed`) and its
%   log, down to which a computation is undone (b_setval/2).

store_floor(Level, Log) :-
    b_getval(nmr_floor, floor(Level, Log)).

set_store_floor(Level, Log) :-
    b_setval(nmr_floor, floor(Level, Log)).

%!  static_level(-Level) is semidet.
%
%   The static level kept, level(Key, State, Index, h(Derivations)),
%   itself (not a copy: nb_setarg/3 on it changes the level kept); fails
%   when none is.

static_level(Level) :-
    nb_current(nmr_level_static, Level),
    Level = level(_, _, _, _).

%!  set_static_level(+Level) is det.
%
%   Keeps a copy of Level as the static level.

set_static_level(Level) :-
    nb_setval(nmr_level_static, Level).

%!  clear_static_level is det.

clear_static_level :-
    nb_setval(nmr_level_static, none).

%!  new_static_serial is det.
%!  static_serial(-Serial:integer) is det.
%
%   Serial numbers the static levels computed so far (a new level, a new
%   number).

new_static_serial :-
    flag(nmr_static_serial, Serial, Serial + 1).

static_serial(Serial) :-
    flag(nmr_static_serial, Serial, Serial).

%!  note_static_count(+Serial:integer, +Count:integer) is det.
%!  noted_static(-Serial:integer, -Count:integer) is det.
%
%   The static level the computation built on, numbered Serial (-1 for
%   none), with Count literals (b_setval/2).

note_static_count(Serial, N) :-
    b_setval(nmr_static, static(Serial, N)).

noted_static(Serial, N) :-
    b_getval(nmr_static, static(Serial, N)).

%   kept_obs(Key, Ref): Ref is the record of the observation level kept
%   under Key; at most one.

:- thread_local kept_obs/2.

%!  kept_obs_level(?Key, -Level) is semidet.
%
%   Level is a copy of the observation level kept under Key.  A record,
%   rather than a global variable: a global variable's value lives on the
%   global stack, whose part below it then outlives the backtracking that
%   ends each computation, for the garbage collector to reclaim; the
%   observation level changes with the observations, at most every
%   computation.

kept_obs_level(Key, Level) :-
    kept_obs(Key, Ref),
    instance(Ref, Level).

%!  keep_obs_level(+Key, +Level) is det.
%
%   Keeps a copy of Level as the observation level, under Key, in place
%   of the one kept before.

keep_obs_level(Key, Level) :-
    drop_kept_obs_level,
    recorda(nmr_level_obs, Level, Ref),
    assertz(kept_obs(Key, Ref)).

%!  drop_kept_obs_level is det.

drop_kept_obs_level :-
    forall(retract(kept_obs(_, Ref)), erase(Ref)).

%!  cached_conflict_graph(+Generation, -Graph) is semidet.
%!  cache_conflict_graph(+Generation, +Graph) is det.
%
%   The conflict graph computed for the theory of that generation.

cached_conflict_graph(Gen, Graph) :-
    nb_current(nmr_conflict_graph, graph(Gen0, Graph0)),
    Gen0 == Gen,
    Graph = Graph0.

cache_conflict_graph(Gen, Graph) :-
    nb_setval(nmr_conflict_graph, graph(Gen, Graph)).

                 /*******************************
                 *      IN-LINE EXPANSION       *
                 *******************************/

%!  goal_expansion(+Goal, -Expansion) is semidet.
%
%   A call of an accessor that wraps one builtin (with a test or some
%   arithmetic) is compiled as the body of its clause, in the module that
%   calls it: the state is then read as cheaply as when each module read
%   its own globals, and is still named only here.  Exported, so that it
%   runs in every module that imports this one; only a call that matches
%   exactly one clause is expanded.  A body that calls a predicate of this
%   module runs as a goal of this module (Module:Body).

goal_expansion(Goal, Expansion) :-
    callable(Goal),
    functor(Goal, Name, Arity),
    (   in_line(Name/Arity)
    ->  findall(Goal-Body0, clause(Goal, Body0), [Goal-Expansion])
    ;   in_line_here(Name/Arity)
    ->  findall(Goal-Body0, clause(Goal, Body0), [Goal-Body]),
        Expansion = nmr_engine_state:Body
    ).

in_line(theory_generation/1).
in_line(next_scan_id/1).
in_line(allocate_index_slots/2).
in_line(index_slots_used/1).
in_line(derivations_room/1).
in_line(set_derivations_room/1).
in_line(given_key/2).
in_line(store_exists/0).
in_line(store_facts/1).
in_line(store_refused/1).
in_line(claim_store/0).
in_line(mark_store_in_use/0).
in_line(mark_store_free/0).
in_line(store_index/1).
in_line(set_store_index/1).
in_line(store_derivations/1).
in_line(set_store_derivations/1).
in_line(store_floor/2).
in_line(set_store_floor/2).
in_line(static_level/1).
in_line(set_static_level/1).
in_line(clear_static_level/0).
in_line(new_static_serial/0).
in_line(static_serial/1).
in_line(note_static_count/2).
in_line(noted_static/2).

%   Those that call a predicate of this module (the observation level's
%   table): expanded as a goal of this module.

in_line_here(kept_obs_level/2).
in_line_here(keep_obs_level/2).
in_line_here(drop_kept_obs_level/0).
