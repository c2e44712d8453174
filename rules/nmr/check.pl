:- module(nmr_check,
          [ check_theory/5
          ]).

/** <module> Properties decided over every observation the skill layer can send

check_theory/5 decides properties of the theory in force (loaded by
nmr_loader) over the space of cases the caller describes (from the
skill-layer contract and the mission, in C++), with the static facts in
force (the mission's) held fixed.

The space is a list of slots, each a term:

  - one(Id, Literals): at most one of Literals holds (a resource's latest
    state, the latest skill and its status, what the cycle adds);
  - any(Id, Literal): Literal holds or not (the was/2 history, a skill
    that succeeded or failed once);
  - number(Id, Form, Values, Min, Max): Form holds or not, Form being a
    literal whose variables Values are numbers in [Min, Max] (a datum).

Every slot may also be absent (a stale observation).  A property is a W
rule of the rule language read from the properties file: in every case
where its body holds in the priority extension, its head holds too (for
the head `false`, the body never holds).  The property `allow(inconsistency)`
with a body allows the cases where that body holds in the observations
to be inconsistent.  The built-in checks are: at most one do_safe in an
extension (at_most_one_do_safe), a do_safe in every extension with a
decision_failure literal (fallback), and Cl(W_obs) consistent
(consistency).

To keep the space small, for each property:

  1. the possible closure: every literal any case can derive, by all
     rules (W and default) from every slot literal at once, numbers as
     placeholders; each comparison of a datum with a number that is known
     there is a threshold of that datum;
  2. the dependency cone: the literals the property's literals depend on
     (backwards over the rule instances of the possible closure, and for
     a default instance forwards over what its consequent derives, since
     anything that contradicts those can block it); the slots whose
     literals are outside the cone, and the values of a slot outside it,
     are left absent;
  3. the classes: the values of a slot that match the same rule instances
     (with the same other premises and the same head) are one value; the
     any-slots that do are one slot; a number slot takes its thresholds,
     the midpoints between them and its bounds;
  4. the pruning: a value of a slot with which the property's body is not
     in the possible closure (that slot fixed to it) is never tried;
  5. the bounds: the subspace is split one slot at a time, and each part
     is settled without evaluating a case when two bounds on the priority
     extensions of all its cases decide the property (the literals every
     case derives, the literals some case may derive; the section
     "bounds" below), or when the cycle adds its literal to none of its
     cases; two literals no case has together (their derivations exclude
     each other: two values of one slot, comparisons no number meets
     together, a contradiction) settle a pair of do_safe literals and a
     literal with its complement in the consistency check;
  6. the parts left open with at most 16 cases are evaluated, the slot
     `cycle` innermost: the closure of the observations is kept while
     only what the cycle adds changes (nmr_extension keeps it as a level).
*/

:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(pairs)).
:- use_module(library(ordsets)).
:- use_module(library(assoc)).
:- use_module(library(aggregate)).
:- use_module(library(heaps)).
:- use_module(syntax).
:- use_module(loader).
:- use_module(extension).
:- use_module(engine_state).

:- dynamic poss/1, inst/4, inst_cmps/4, threshold/2.

%!  check_theory(+TheoryFiles, +PropertyFile, +Space, +Options, -Report)
%!      is det.
%
%   Options: max_cases(N) (a property whose cases after pruning exceed N
%   is not decided), max_counterexamples(N) (kept per property),
%   all_extensions(true), brute_force(true), no_builtins(true) (the
%   property file's properties only).  Report
%   is a list of result(Label, File, Line, Counts, Verdict) with Counts =
%   counts(Space, Cone, Pruned, Evaluated) and Verdict one of holds,
%   undecided(Why), fails(Violations, Counterexamples), each
%   counterexample cx(Observations, Extra, Offending).  Throws
%   nmr_error(Code, Message) for a property file with an error.

check_theory(Files, PropertyFile, Space0, Options, Report) :-
    cleanup,                            % nothing kept from an earlier call
    maplist(space_slot, Space0, Space),
    slot_index(Space),
    read_theory(Files, Rules0, _),
    maplist(rule_r, Rules0, Rules1),
    nb_setval(nmr_check_rules, Rules1),
    read_properties(PropertyFile, Properties, Allowances),
    static_literals(Static),
    % The properties take part in the possible closure as rules of their
    % own kind: their comparisons with numbers are thresholds too.
    findall(r(property, L, F, Ln, B, false),
            member(p(L, F, Ln, user(B, _)), Properties), PropertyRules),
    append(Rules1, PropertyRules, Rules),
    possible_closure(Rules, Static, Space, all),
    (   option_value(Options, no_builtins, false, true)
    ->  Builtins = []
    ;   builtin_properties(Rules, Space, Builtins)
    ),
    append(Properties, Builtins, All),
    space_size(Space, Total),
    nb_setval(nmr_check_total, Total),
    option_value(Options, all_extensions, false, AllExt),
    nb_setval(nmr_check_all_extensions, AllExt),
    retractall(reach_memo(_, _)),
    (   option_value(Options, brute_force, false, true)
    ->  brute_force(Static, Space, Allowances, Options, All, Report)
    ;   decide_all(Rules, Static, Space, Allowances, Options, All, Report)
    ),
    cleanup.

%   The caller writes a number slot as number(Id, Functor, FixedArgs,
%   Size, Min, Max): the literal Functor(FixedArgs..., V1, ..., VSize).

space_slot(number(Id, F, Fixed, Size, Min, Max),
           number(Id, Form, Vars, Min, Max)) :-
    !,
    length(Vars, Size),
    append(Fixed, Vars, Args),
    Form =.. [F|Args].
space_slot(Slot, Slot).

%   slot_index(+Space): the slots of the literals of one-slots (two of them
%   never hold together), as nmr_check_slot_of.

slot_index(Space) :-
    findall(L-Id, ( member(one(Id, Ls), Space), member(L, Ls) ), Pairs),
    ids_by_key(Pairs, Index),
    nb_setval(nmr_check_slot_of, Index).

rule_r(rule(Kind, Label, File, Line, Body, Head),
       r(Kind, Label, File, Line, Body, Head)).

cleanup :-
    retractall(poss(_)),
    retractall(inst(_, _, _, _)),
    retractall(inst_cmps(_, _, _, _)),
    retractall(forward_memo(_, _)),
    retractall(threshold(_, _)),
    retractall(req(_, _)),
    retractall(reach_memo(_, _)),
    retractall(unreached_memo(_, _)),
    retractall(with_cycle_memo(_, _)),
    retractall(independent_memo(_, _)),
    retractall(implied_memo(_, _)),
    retractall(closure_cache(_, _)),
    nb_setval(nmr_check_closure_key, none),
    nb_setval(nmr_check_premise_uses, none).

%   --- the properties file ---------------------------------------------

read_properties(File, Properties, Allowances) :-
    read_theory([File], Rules, _),
    (   member(rule(default, Label, F, Line, _, _), Rules)
    ->  format(string(Msg),
               "~w:~w: label ~w: a property is a W rule (Label :: Body -> Head), not a default",
               [F, Line, Label]),
        throw(nmr_error(semantic, Msg))
    ;   true
    ),
    partition([rule(_, _, _, _, _, H)]>>(H == allow(inconsistency)), Rules,
              Allow, Props),
    maplist([rule(_, L, F, Ln, B, H), p(L, F, Ln, user(B, H))]>>true,
            Props, Properties),
    maplist([rule(_, _, _, _, B, _), B]>>true, Allow, Allowances).

static_literals(Static) :-
    (   nb_current(nmr_given_static, given(_, Static0))
    ->  Static = Static0
    ;   Static = []
    ).

%   --- the possible closure --------------------------------------------

%   possible_closure(+Rules, +Static, +Space, +Fixed): every literal a
%   case can derive, as poss/1, and the rule instances, as inst/4; Fixed
%   is `all`, or Id=Value to take only Value for slot Id (`absent` for
%   none of its literals).

possible_closure(Rules, Static, Space, Fixed) :-
    % A closure of its own, until use_closure/4 names the one in force.
    flag(nmr_check_closures, N, N + 1),
    nb_setval(nmr_check_closure_key, computed(N)),
    retractall(poss(_)),
    retractall(inst(_, _, _, _)),
    retractall(inst_cmps(_, _, _, _)),
    retractall(forward_memo(_, _)),
    retractall(threshold(_, _)),
    forall(member(L, Static), add_poss(L)),
    findall(L, ( member(Slot, Space), slot_seed(Slot, Fixed, L) ), Seeds),
    nb_setval(nmr_check_seeds, Seeds),
    forall(member(L, Seeds), add_poss(L)),
    saturate(Rules).

slot_seed(one(Id, Ls), Fixed, L) :-
    (   fixed_value(Fixed, Id, V)
    ->  V \== absent, L = V
    ;   member(L, Ls)
    ).
slot_seed(any(Id, L), Fixed, L) :-
    \+ fixed_value(Fixed, Id, absent).
slot_seed(number(Id, Form, Vars, _, _), Fixed, L) :-
    \+ fixed_value(Fixed, Id, absent),
    copy_term(Form-Vars, L-Vs),
    number_placeholders(Vs, Id, 1).

%   fixed_value(+Fixed, +Id, -V): slot Id is fixed to V (`all`, Id=V or a
%   list of them).

fixed_value(Id=V, Id, V) :- !.
fixed_value(Fixed, Id, V) :-
    is_list(Fixed),
    memberchk(Id=V0, Fixed),
    V = V0.

number_placeholders([], _, _).
number_placeholders(['$n'(Id, I)|Vs], Id, I) :-
    I1 is I + 1,
    number_placeholders(Vs, Id, I1).

add_poss(L) :-
    (   poss(L)
    ->  true
    ;   assertz(poss(L))
    ).

saturate(Rules) :-
    predicate_property(poss(_), number_of_clauses(N0)),
    forall(member(r(Kind, Label, _, _, Body, Head), Rules),
           forall(possible_body(Body),
                  record_instance(Label, Kind, Head, Body))),
    predicate_property(poss(_), number_of_clauses(N)),
    (   N =:= N0
    ->  true
    ;   saturate(Rules)
    ).

record_instance(Label, Kind, Head, Body) :-
    findall(L, member(lit(L), Body), Lits),
    (   inst(Label, Kind, Head, Lits)
    ->  true
    ;   assertz(inst(Label, Kind, Head, Lits)),
        % The comparisons over numbers, for the bounds of a subspace
        % where the numbers are known.
        findall(G, ( member(cmp(G), Body), has_placeholder(G) ), Cmps),
        (   Cmps == []
        ->  true
        ;   assertz(inst_cmps(Label, Head, Lits, Cmps))
        ),
        (   Head == false
        ->  true
        ;   add_poss(Head)
        )
    ).

possible_body(Body) :-
    partition([X]>>(X = lit(_)), Body, Lits, Cmps),
    maplist([lit(L)]>>poss(L), Lits),
    maplist([cmp(G)]>>possible_comparison(G), Cmps).

%   possible_comparison(+G): G may hold in some case.  A comparison of a
%   number placeholder with a known number records that number as a
%   threshold of the placeholder's slot; any other with a placeholder may
%   hold; a ground one is evaluated.

possible_comparison(V is E) :-
    !,
    (   has_placeholder(E)
    ->  (   E = '$n'(_, _)
        ->  V = E
        ;   V = '$n'(unknown, 0)
        )
    ;   catch(V is E, _, fail)
    ).
possible_comparison(G) :-
    G =.. [_, X, Y],
    (   has_placeholder(X-Y)
    ->  record_threshold(X, Y),
        record_threshold(Y, X)
    ;   catch(G, _, fail)
    ).

has_placeholder(T) :-
    sub_term(S, T), compound(S), S = '$n'(_, _), !.

record_threshold(X, Y) :-
    (   X = '$n'(Id, I), Id \== unknown,
        \+ has_placeholder(Y),
        catch(V is Y, _, fail)
    ->  (   threshold('$n'(Id, I), V)
        ->  true
        ;   assertz(threshold('$n'(Id, I), V))
        )
    ;   true
    ).

%   --- the properties to decide ----------------------------------------

builtin_properties(_, _, [ p(at_most_one_do_safe, builtin, 0, at_most_one),
                           p(fallback, builtin, 0, fallback),
                           p(consistency, builtin, 0, consistency) ]).

%   The literals a property is about: its cone starts from them.

property_atoms(user(Body, Head), Atoms) :-
    findall(A, ( ( member(lit(L), Body) ; L = Head, L \== false ),
                 possible_instance(L),
                 atom_of(L, A) ), As),
    sort(As, Atoms).
property_atoms(do_safe_pair(X, Y), [X, Y]).
property_atoms(at_most_one, Atoms) :-
    findall(A, ( possible_instance(do_safe(X)), A = do_safe(X) ), As),
    sort(As, Atoms).
property_atoms(fallback(C), Atoms) :-
    findall(A, ( possible_instance(do_safe(X)), A = do_safe(X) ), As0),
    sort([decision_failure(C)|As0], Atoms).
property_atoms(fallback, Atoms) :-
    findall(A, ( possible_instance(do_safe(X)), A = do_safe(X) ), As0),
    findall(A, ( possible_instance(decision_failure(X)),
                 A = decision_failure(X) ), As1),
    append(As0, As1, As),
    sort(As, Atoms).
property_atoms(consistency, Atoms) :-
    findall(A, ( poss(L), L \= ~(_), poss(~L), A = L ), As0),
    % A constraint (a W rule whose head is false) that may apply.
    findall(A, ( inst(_, w, false, Lits), member(L, Lits), atom_of(L, A) ),
            As1),
    append(As0, As1, As),
    sort(As, Atoms).

possible_instance(L) :-
    (   poss(L)
    ;   complement(L, C), poss(C), atom_of(C, A), L = A
    ).

atom_of(~(A), A) :- !.
atom_of(A, A).

%   --- the cone ----------------------------------------------------------

%   cone(+Kind, +Atoms, -Cone): an assoc of the atoms the property's atoms
%   depend on.  For consistency only W rule instances count (Cl(W_obs)).
%
%   Each atom is reached with a limit: the defaults of index below it
%   matter to its derivation (the property's own atoms: all of them).  A
%   default instance of index J matters to an atom whose limit is above J;
%   then its premises matter with the same limit, and what can block it:
%   the derivations of every atom its consequent derives by W rules.  When
%   its premises need no default of index J or later in any case (the
%   instance waits from the start), only the defaults before it can have
%   applied when it is tried: those blockers get the limit J.

cone(Kind, Atoms, Cone) :-
    empty_assoc(E),
    no_limit(Inf),
    findall(A-Inf, member(A, Atoms), Items),
    cone_walk(Items, Kind, E, Cone).

no_limit(1000000000).

cone_walk([], _, Cone, Cone).
cone_walk([A-Lim|As], Kind, Seen, Cone) :-
    (   get_assoc(A, Seen, L0), L0 >= Lim
    ->  cone_walk(As, Kind, Seen, Cone)
    ;   put_assoc(A, Seen, Lim, Seen1),
        findall(Item, ( head_instance(A, Kind, Label, IKind, H, Lits),
                        cone_item(Label, IKind, Lits, H, Lim, Item) ), Items),
        append(Items, As, Next),
        cone_walk(Next, Kind, Seen1, Cone)
    ).

cone_item(_, w, Lits, _, Lim, B-Lim) :-
    member(L, Lits), atom_of(L, B).
cone_item(Label, default, Lits, H, Lim, Item) :-
    default_index(Label, J),
    J < Lim,
    (   member(L, Lits), atom_of(L, B), Item = B-Lim
    ;   (   \+ nb_getval(nmr_check_cone_mode, all_extensions),
            waits_from_start(Lits, J)
        ->  BL = J
        ;   no_limit(BL)
        ),
        forward_closure(H, Fs),
        member(B, Fs),
        Item = B-BL
    ).

head_instance(A, Kind, Label, IKind, H, Lits) :-
    ( H = A ; H = ~(A) ),
    inst(Label, IKind, H, Lits),
    ( Kind == consistency -> IKind == w ; true ).

%   forward_closure(+C, -Atoms): the atoms whose derivations can make the
%   consequent C inconsistent: those of the literals C derives by W rules,
%   directly or not (the consistency check of a default's consequent is
%   Cl(E + C), a closure under the W rules alone, and it fails when the
%   complement of one of them is in E), and the other premises of a
%   constraint (a W rule whose head is false) that one of them meets.

forward_closure(C, Atoms) :-
    (   forward_memo(C, Atoms0)
    ->  Atoms = Atoms0
    ;   forward_closure_(C, Atoms0),
        assertz(forward_memo(C, Atoms0)),
        Atoms = Atoms0
    ).

:- dynamic forward_memo/2.

forward_closure_(C, Atoms) :-
    forward_walk([C], [], Lits),
    findall(A, ( member(L, Lits), atom_of(L, A)
               ; inst(_, w, false, Body), member(L, Lits),
                 memberchk(L, Body), member(P, Body), atom_of(P, A) ), As),
    sort(As, Atoms).

forward_walk([], Seen, Seen).
forward_walk([L|Ls], Seen, Lits) :-
    (   memberchk(L, Seen)
    ->  forward_walk(Ls, Seen, Lits)
    ;   findall(H, ( inst(_, w, H, Body), H \== false, memberchk(L, Body) ),
                Hs),
        append(Hs, Ls, Next),
        forward_walk(Next, [L|Seen], Lits)
    ).

%   default_index(Label, J): the position of each default in the theory.

:- dynamic default_index/2, needs/2.

default_indexes :-
    retractall(default_index(_, _)),
    nb_getval(nmr_check_rules, Rules),
    foldl([r(K, L, _, _, _, _), J0, J]>>(   K == default
                                        ->  J is J0 + 1,
                                            assertz(default_index(L, J))
                                        ;   J = J0
                                        ), Rules, 0, _).

%   needs(L, J): in some case, deriving L takes a default of index J (the
%   largest over every derivation; 0 for observations and facts).

availability :-
    retractall(needs(_, _)),
    forall(poss(L), assertz(needs(L, 0))),
    availability_pass.

availability_pass :-
    findall(L-J, ( poss(L), literal_needs(L, J), needs(L, J0), J > J0 ),
            Raised),
    (   Raised == []
    ->  true
    ;   forall(member(L-J, Raised),
               ( retractall(needs(L, _)), assertz(needs(L, J)) )),
        availability_pass
    ).

literal_needs(L, J) :-
    aggregate_all(max(X), ( inst(Label, K, L, Lits),
                            instance_needs(Label, K, Lits, X) ), J0),
    J = J0.

instance_needs(Label, K, Lits, X) :-
    (   K == default, default_index(Label, D) -> true ; D = 0 ),
    foldl([P, M0, M]>>( ( needs(P, N) -> true ; N = 0 ), M is max(M0, N) ),
          Lits, D, X).

waits_from_start(Lits, J) :-
    forall(member(P, Lits), ( needs(P, N) -> N < J ; true )).

in_cone(Cone, L) :-
    atom_of(L, A),
    get_assoc(A, Cone, _).

%   --- classes -----------------------------------------------------------

%   signature(+Cone, +PropAtoms, +L, -Sig): the instances L takes part in
%   within the cone, L left out: values with the same signature derive
%   the same.

signature(Cone, PropAtoms, L, Sig) :-
    atom_of(L, A),
    (   memberchk(A, PropAtoms)
    ->  Sig = [self(L)]
    ;   premise_uses(L, Uses),
        include([_-H-_]>>( H == false -> true ; in_cone(Cone, H) ), Uses,
                Sig0),
        sort(Sig0, Sig)
    ).

%   premise_uses(+L, -Uses): Label-Head-OtherPremises for each rule
%   instance of the closure in force with the premise L, from an index
%   built once for the closure.

premise_uses(L, Uses) :-
    nb_getval(nmr_check_closure_key, Key),
    (   nb_current(nmr_check_premise_uses, Key-Index)
    ->  true
    ;   findall(L0-(Label-H-Others),
                ( inst(Label, _, H, Lits), select(L0, Lits, Others) ), Pairs),
        ids_by_key(Pairs, Index),
        nb_setval(nmr_check_premise_uses, Key-Index)
    ),
    (   get_assoc(L, Index, Uses0) -> Uses = Uses0 ; Uses = [] ).

%   slot_values(+Cone, +PropAtoms, +Slot, -Values): the values of a slot
%   to try: `absent` first, then one value per class; [absent] for a slot
%   outside the cone.

slot_values(Cone, PA, one(_, Ls), [absent|Vs]) :-
    findall(Sig-L, ( member(L, Ls), in_cone(Cone, L),
                     signature(Cone, PA, L, Sig), Sig \== [] ), Pairs),
    class_representatives(Pairs, Vs).
slot_values(Cone, PA, any(_, L), Values) :-
    (   in_cone(Cone, L), signature(Cone, PA, L, Sig), Sig \== []
    ->  Values = [absent, L]
    ;   Values = [absent]
    ).
slot_values(Cone, _, number(Id, Form, Vars, Min, Max), Values) :-
    copy_term(Form-Vars, L-Vs),
    number_placeholders(Vs, Id, 1),
    (   in_cone(Cone, L)
    ->  maplist(component_points(Min, Max), Vs, Points),
        findall(Form1, ( copy_term(Form-Vars, Form1-Vs1),
                         maplist(member, Vs1, Points) ), Forms),
        Values = [absent|Forms]
    ;   Values = [absent]
    ).

class_representatives(Pairs, Vs) :-
    findall(Sig, member(Sig-_, Pairs), Sigs0),
    list_to_set(Sigs0, Sigs),
    findall(V, ( member(Sig, Sigs), once(member(Sig-V, Pairs)) ), Vs).

%   The points to try for one number: its thresholds within [Min, Max],
%   the bounds, and the midpoints between consecutive ones.

component_points(Min, Max, P, Points) :-
    findall(T, ( threshold(P, T), T > Min, T < Max ), Ts),
    append([[Min], Ts, [Max]], Ps0),
    msort(Ps0, Ps1),
    list_to_set(Ps1, Ps),
    midpoints(Ps, Points).

midpoints([X], [X]) :- !.
midpoints([X, Y|T], [X, M|Rest]) :-
    M is (X + Y) / 2,
    midpoints([Y|T], Rest).

%   any-slots with the same signature are one slot.

merge_any(Cone, PA, Slots, Merged) :-
    foldl(merge_any_(Cone, PA), Slots, []-[], Rev-_),
    reverse(Rev, Merged).

merge_any_(Cone, PA, Slot, Acc-Sigs, Acc1-Sigs1) :-
    (   Slot = any(_, L),
        in_cone(Cone, L),
        signature(Cone, PA, L, Sig),
        Sig \== []
    ->  (   memberchk(Sig, Sigs)
        ->  Acc1 = Acc, Sigs1 = Sigs
        ;   Acc1 = [Slot|Acc], Sigs1 = [Sig|Sigs]
        )
    ;   Acc1 = [Slot|Acc], Sigs1 = Sigs
    ).

%   --- one property ----------------------------------------------------

%   decide_all(+Rules, +Static, +Space, +Allowances, +Options, +Props,
%   -Report): the properties the W rules entail hold for every case; the
%   others are decided one branch at a time, a branch being one value of
%   the slot `cycle` (what the cycle adds, or nothing).  The possible
%   closure of each branch is computed once, with that value fixed, and
%   serves every property: the thresholds, the cone and the classes of a
%   branch are those of its own closure (a next_action(A) brings only the
%   energy thresholds of A's travel, not those of every skill).

decide_all(Rules, Static, Space, Allowances, Options, Props, Report) :-
    nb_getval(nmr_check_total, Total),
    partition([p(_, _, _, Kind)]>>entailed(Rules, Static, Space, Kind),
              Props, Proved, Open),
    (   select(one(cycle, Cycle), Space, ObsSpace)
    ->  true
    ;   Cycle = [],
        ObsSpace = Space
    ),
    nb_setval(nmr_check_cycle, Cycle),
    reach_cone(Rules, Static, Space, Cycle, Reach),
    % The fallback check is one property per cause: each then needs the
    % branch of its own decision_failure literal only.
    foldl(split_fallback(Cycle), Open, [], Open1r),
    reverse(Open1r, Open1),
    findall(Label-b(0, 0, 0, [], []), member(p(Label, _, _, _), Open1),
            Acc0),
    list_to_assoc(Acc0, A0),
    foldl(decide_branch(Rules, Static, Space, ObsSpace, Reach, Allowances,
                        Options, Open1), [absent|Cycle], A0, A1),
    merge_fallback(A1, A),
    maplist(property_report(Total, Proved, A, Options), Props, Report).

split_fallback(Cycle, P, Acc0, Acc) :-
    (   P = p(fallback, F, L, fallback)
    ->  findall(p(fallback-C, F, L, fallback(C)),
                member(decision_failure(C), Cycle), Ps),
        reverse(Ps, RPs),
        append(RPs, Acc0, Acc)
    ;   Acc = [P|Acc0]
    ).

merge_fallback(A0, A) :-
    assoc_to_list(A0, Pairs),
    partition([K-_]>>(K = fallback-_), Pairs, Fs, Others),
    (   Fs == []
    ->  A = A0
    ;   foldl([_-b(C, E, V, X, U), b(C0, E0, V0, X0, U0),
               b(C1, E1, V1, X1, U1)]>>( C1 is C0 + C, E1 is E0 + E,
                                        V1 is V0 + V, append(X, X0, X1),
                                        append(U, U0, U1) ),
              Fs, b(0, 0, 0, [], []), Merged),
        list_to_assoc([fallback-Merged|Others], A)
    ).

property_report(Total, Proved, _, _, p(Label, File, Line, _),
                result(Label, File, Line, counts(Total, Total, Total, 0),
                       holds)) :-
    memberchk(p(Label, File, Line, _), Proved),
    !.
property_report(Total, _, A, _, p(Label, File, Line, _),
                result(Label, File, Line, counts(Total, Cone, Pruned, E),
                       Verdict)) :-
    get_assoc(Label, A, b(Cone, E, V, Cxs0, Undecided)),
    Pruned is max(0, Cone - E),
    reverse(Cxs0, Cxs),
    (   V > 0
    ->  Verdict = fails(V, Cxs)
    ;   Undecided \== []
    ->  reverse(Undecided, Ws),
        atomic_list_concat(Ws, '; ', Why),
        Verdict = undecided(Why)
    ;   Verdict = holds
    ).

%   reach_cone(+Rules, +Static, +Space, +Cycle, -Reach): the cone of every
%   do_safe literal when the cycle adds nothing.  The cycle adds its
%   literal only when that extension orders no do_safe (reachable/3), so a
%   case of a branch other than `absent` depends on these slots too.

reach_cone(_, _, _, [], Empty) :-
    !,
    empty_assoc(Empty).
reach_cone(Rules, Static, Space, _, Reach) :-
    possible_closure(Rules, Static, Space, cycle=absent),
    closure_tables,
    property_atoms(at_most_one, Atoms),
    nb_setval(nmr_check_cone_mode, priority),
    cone(at_most_one, Atoms, Reach).

closure_tables :-
    default_indexes,
    availability,
    compute_requirements.

decide_branch(Rules, Static, Space, ObsSpace, Reach, Allowances, Options,
              Open, C, A0, A) :-
    nb_setval(nmr_check_branch, C),
    use_closure(Rules, Static, Space, [cycle=C]),
    bounds_prepare(B),
    nb_setval(nmr_check_bounds, B),
    (   nb_getval(nmr_check_all_extensions, true)
    ->  nb_setval(nmr_check_cone_mode, all_extensions)
    ;   nb_setval(nmr_check_cone_mode, priority)
    ),
    retractall(unreached_memo(_, _)),
    foldl(property_branch(Rules, Static, Space, ObsSpace, Reach, Allowances,
                          Options, C),
          Open, A0, A),
    retractall(unreached_memo(_, _)),
    retractall(with_cycle_memo(_, _)),
    retractall(independent_memo(_, _)),
    retractall(implied_memo(_, _)),
    retractall(closure_cache(_, _)).

%   property_branch(..., +C, +Property, +A0, -A): the cases of the branch
%   C for one property.  A branch whose literal is outside the property's
%   cone is settled by the branch `absent`: each of its cases derives the
%   property's literals as the same case without the cycle's literal.

property_branch(Rules, Static, Space, ObsSpace, Reach, Allowances, Options,
                C, p(Label, _, _, Kind), A0, A) :-
    get_assoc(Label, A0, b(Cone0, E0, V0, Cx0, U0)),
    property_atoms(Kind, Atoms),
    cone(Kind, Atoms, Cone1),
    required_literals(Kind, Required),
    (   Kind = fallback(FC),
        C \== decision_failure(FC)
    ->  A = A0
    ;   C \== absent,
        \+ in_cone(Cone1, C)
    ->  A = A0
    ;   \+ cycle_allowed(Required, C)
    ->  A = A0
    ;   nb_setval(nmr_check_counts, counts(E0, V0, Cx0)),
        nb_setval(nmr_check_more, U0),
        nb_setval(nmr_check_cone_count, Cone0),
        (   Kind == consistency
        ->  % Cl(W_obs) is closed under the W rules alone: a literal only
            % a default derives is not in it.
            include([r(K, _, _, _, _, _)]>>(K \== default), Rules, Rules1),
            Fixed = [w_only, cycle=C],
            use_closure(Rules1, Static, Space, Fixed)
        ;   Rules1 = Rules,
            Fixed = [cycle=C]
        ),
        Ctx = ctx(Rules1, Static, Space, ObsSpace, Reach, Allowances, Options),
        settle_branch(Ctx, C, Fixed, Kind),
        use_closure(Rules, Static, Space, [cycle=C]),
        nb_getval(nmr_check_counts, counts(E, V, Cx)),
        nb_getval(nmr_check_more, U),
        nb_getval(nmr_check_cone_count, Cone2),
        put_assoc(Label, A0, b(Cone2, E, V, Cx, U), A)
    ).

%   decide_node(+Ctx, +C, +Fixed, +Kind): the cases of the subspace where
%   the slots of Fixed have their values, with the possible closure of
%   that subspace in force.  When more than split_bound/1 cases are left,
%   the slot of most classes is fixed to each of its classes in turn, each
%   with its own possible closure, cone and classes (fixing the place
%   leaves only the travels that start there, and so on); else the cases
%   are evaluated.

decide_node(Ctx, C, Fixed, Kind) :-
    node_values(Ctx, C, Fixed, Kind, SlotValues, ConeCount, Evaluate),
    Ctx = ctx(Rules, Static, Space, _, Reach, Allowances, Options),
    split_bound(Split),
    option_value(Options, max_cases, 2000000, Max),
    (   Evaluate > Split,
        split_slot(SlotValues, Fixed, Id, Vs)
    ->  forall(member(V, Vs),
               ( Fixed1 = [Id=V|Fixed],
                 use_closure(Rules, Static, Space, Fixed1),
                 decide_node(Ctx, C, Fixed1, Kind) )),
        use_closure(Rules, Static, Space, Fixed)
    ;   add_cone_count(ConeCount),
        (   Evaluate > Max
        ->  undecided_node(Fixed, SlotValues, Evaluate, Max)
        ;   option_value(Options, max_counterexamples, 3, MaxCx),
            evaluate_branch(C, SlotValues, Reach, Static, Kind, Allowances,
                            MaxCx)
        )
    ).

%   node_values(+Ctx, +C, +Fixed, +Kind, -SlotValues, -ConeCount,
%   -Evaluate): the values of each slot to try in the subspace Fixed (the
%   possible closure of that subspace in force), the number of its cases
%   in the cone, and the number left after the required literals.

node_values(Ctx, C, Fixed, Kind, SlotValues, ConeCount, Evaluate) :-
    Ctx = ctx(_, _, _, ObsSpace, Reach, _, _),
    property_atoms(Kind, Atoms),
    cone(Kind, Atoms, Cone1),
    (   C == absent
    ->  Cone = Cone1
    ;   union_cone(Cone1, Reach, Cone)
    ),
    required_literals(Kind, Required),
    merge_any(Cone, Atoms, ObsSpace, Space1),
    maplist(slot_values(Cone, Atoms), Space1, Values0),
    maplist(required_slot(Required, Cone, Atoms), Space1, Values0, Values1),
    maplist(fixed_slot(Fixed, Required), Space1, Values0, Values00),
    maplist(fixed_slot(Fixed, Required), Space1, Values1, Values),
    product_of(Values00, ConeCount),
    pairs_keys_values(SlotValues, Space1, Values),
    product_of(Values, Evaluate).

add_cone_count(N) :-
    nb_getval(nmr_check_cone_count, N0),
    N1 is N0 + N,
    nb_setval(nmr_check_cone_count, N1).

undecided_node(Where, SlotValues, Evaluate, Max) :-
    largest_slots(SlotValues, Largest),
    format(atom(W), "~w: ~D cases left after pruning, above the bound of ~D (--max-cases); the largest slots: ~w",
           [Where, Evaluate, Max, Largest]),
    nb_getval(nmr_check_more, U0),
    nb_setval(nmr_check_more, [W|U0]).

%   settle_branch(+Ctx, +C, +Fixed, +Kind): the cases of the branch C,
%   split one slot at a time while the bounds (below) leave the subspace
%   open: a settled subspace is not evaluated, one of at most 16 cases is.
%   The slot split next is the one nearest the literals that left it open
%   (see nearest_slot/3).  "At most one do_safe" is one check per pair of
%   do_safe literals.  With --all-extensions, and for
%   decision_failure(inconsistent_observations) (one case), the cases are
%   decided by decide_node/4 alone.

settle_branch(Ctx, C, Fixed, Kind) :-
    (   nb_getval(nmr_check_all_extensions, true)
    ;   C == decision_failure(inconsistent_observations)
    ),
    !,
    decide_node(Ctx, C, Fixed, Kind).
settle_branch(Ctx, C, Fixed, at_most_one) :-
    !,
    % One check per pair of do_safe literals that may hold together: each
    % has the cone of its two literals only.
    nb_getval(nmr_check_bounds, bd(_, _, _, _, _, Safe, _, _, _)),
    nb_setval(nmr_check_nodes, 0),
    catch(forall(( append(_, [X|Rest], Safe), member(Y, Rest) ),
                 settle_cases(Ctx, C, Fixed, do_safe_pair(X, Y))),
          nmr_check_budget(Nodes, Kind),
          budget_undecided(C, Kind, Nodes)).
settle_branch(Ctx, C, Fixed, Kind) :-
    nb_setval(nmr_check_nodes, 0),
    catch(settle_cases(Ctx, C, Fixed, Kind),
          nmr_check_budget(Nodes, _),
          budget_undecided(C, Kind, Nodes)).

%   settle_cases(+Ctx, +C, +Fixed, +Kind): the cases of the subspace
%   Fixed in the branch C.

settle_cases(Ctx, C, Fixed, Kind) :-
    node_values(Ctx, C, Fixed, Kind, SlotValues0, ConeCount, _),
    add_cone_count(ConeCount),
    % A slot left absent adds no literal and no case: the parts are
    % settled and split over the others only.
    exclude(absent_only, SlotValues0, SlotValues),
    nb_getval(nmr_check_bounds, BF),
    (   Kind == consistency
    ->  bounds_prepare(B)            % the W rules only, in force
    ;   B = BF
    ),
    required_literals(Kind, Required),
    settle_tree(t(Ctx, B, BF, Required, C, Kind), SlotValues).

%   The parts one property may split into in one branch (all its pairs
%   for at_most_one): a hundredth of --max-cases (each is tried with its
%   bounds, as costly as a few cases).  Over it, the property is undecided
%   in that branch.

node_budget(Options, Budget) :-
    option_value(Options, max_cases, 2000000, Max),
    Budget is max(50, Max // 100).

count_node(Options, Kind) :-
    nb_getval(nmr_check_nodes, N0),
    N is N0 + 1,
    nb_setval(nmr_check_nodes, N),
    node_budget(Options, Budget),
    (   N > Budget
    ->  throw(nmr_check_budget(Budget, Kind))
    ;   true
    ).

budget_undecided(C, Kind, Budget) :-
    (   Kind = do_safe_pair(X, Y)
    ->  format(atom(W), "~w, the pair ~w and ~w: more than ~D subspaces split in the branch, above a hundredth of --max-cases",
               [C, X, Y, Budget])
    ;   format(atom(W), "~w: more than ~D subspaces split, above a hundredth of --max-cases",
               [C, Budget])
    ),
    nb_getval(nmr_check_more, U0),
    nb_setval(nmr_check_more, [W|U0]).

settle_tree(T, SlotValues) :-
    T = t(Ctx, B, BF, Required, C, Kind),
    Ctx = ctx(_, _, _, _, _, _, Options0),
    count_node(Options0, Kind),
    product_of_values(SlotValues, N),
    (   N =:= 0
    ->  Verdict = settled
    ;   settled(B, BF, Kind, C, SlotValues, Required, Verdict)
    ),
    (   Verdict == settled
    ->  true
    ;   N > 16,
        Verdict = open(Focus),
        atom_depths(Focus, Depth),
        nearest_slot(SlotValues, Depth, Slot)
    ->  forall(narrowed(SlotValues, Slot, SlotValues1),
               settle_tree(T, SlotValues1))
    ;   Ctx = ctx(_, Static, _, _, ReachCone, Allowances, Options),
        option_value(Options, max_cases, 2000000, Max),
        option_value(Options, max_counterexamples, 3, MaxCx),
        (   N > Max
        ->  undecided_node(C, SlotValues, N, Max)
        ;   evaluate_branch(C, SlotValues, ReachCone, Static, Kind,
                            Allowances, MaxCx)
        )
    ).

product_of_values(SlotValues, N) :-
    pairs_values(SlotValues, Lists),
    product_of(Lists, N).

narrowed(SlotValues, Slot, SlotValues1) :-
    memberchk(Slot-Vs, SlotValues),
    member(V, Vs),
    narrow_slot(SlotValues, Slot, V, SlotValues1).

narrow_slot([], _, _, []).
narrow_slot([S-Vs0|T0], Slot, V, [S-Vs|T]) :-
    (   S == Slot -> Vs = [V] ; Vs = Vs0 ),
    narrow_slot(T0, Slot, V, T).

%   nearest_slot(+SlotValues, +Depth, -Slot): of the slots with two values
%   or more, the one whose literals reach the focus in the fewest rule
%   steps (four more for a slot of more than eight values), then the one
%   of fewest values.

nearest_slot(SlotValues, Depth, Slot) :-
    findall(K-N-S, ( member(S-Vs, SlotValues),
                     length(Vs, N), N > 1,
                     slot_depth(S, Vs, Depth, D),
                     % A slot of many values is split late: each of its
                     % values repeats the whole subtree below.
                     (   N > 8 -> K is D + 4 ; K = D ) ), Cands),
    Cands \== [],
    msort(Cands, [_-_-Slot|_]).

slot_depth(S, Vs, Depth, D) :-
    findall(D0, ( member(V, Vs), V \== absent,
                  value_literal(S, V, L), atom_of(L, A),
                  get_assoc(A, Depth, D0) ), Ds),
    (   Ds == [] -> D = 1000000 ; min_list(Ds, D) ).

value_literal(one(_, _), V, V).
value_literal(any(_, L), _, L).
value_literal(number(Id, Form, Vars, _, _), _, L) :-
    copy_term(Form-Vars, L-Ps),
    number_placeholders(Ps, Id, 1).

%   atom_depths(+Atoms, -Depth): the number of rule steps from each atom
%   the property's atoms depend on to them (backwards over the rule
%   instances of the possible closure in force).

atom_depths(Atoms, Depth) :-
    empty_assoc(E),
    findall(A-0, member(A, Atoms), Q),
    depth_walk(Q, [], E, Depth).

depth_walk([], [], D, D) :- !.
depth_walk([], Next, D0, D) :-
    !,
    reverse(Next, Q),
    depth_walk(Q, [], D0, D).
depth_walk([A-N|Q], Next0, D0, D) :-
    (   get_assoc(A, D0, _)
    ->  depth_walk(Q, Next0, D0, D)
    ;   put_assoc(A, D0, N, D1),
        N1 is N + 1,
        findall(P-N1, ( ( H = A ; H = ~(A) ), inst(_, _, H, Lits),
                        member(L, Lits), atom_of(L, P) ), Ps),
        append(Ps, Next0, Next1),
        depth_walk(Q, Next1, D1, D)
    ).

split_bound(20000).

%   fixed_slot(+Fixed, +Required, +Slot, +Values0, -Values): a slot of
%   Fixed takes its value only (none when a required literal excludes it).

fixed_slot(Fixed, Required, Slot, Values0, Values) :-
    slot_id(Slot, Id),
    (   fixed_value(Fixed, Id, V)
    ->  (   slot_literal(Slot, L), memberchk(L, Required), L \== V
        ->  Values = []
        ;   Values = [V]
        )
    ;   Values = Values0
    ).

%   split_slot(+SlotValues, +Fixed, -Id, -Values): the slot not yet fixed
%   with the most values (at least two), not a number.

split_slot(SlotValues, Fixed, Id, Vs) :-
    findall(N-(Id0-Vs0), ( member(Slot-Vs0, SlotValues),
                           Slot \= number(_, _, _, _, _),
                           slot_id(Slot, Id0),
                           \+ fixed_value(Fixed, Id0, _),
                           length(Vs0, N), N > 1 ), Pairs),
    Pairs \== [],
    keysort(Pairs, Sorted),
    last(Sorted, _-(Id-Vs)).

%   use_closure(+Rules, +Static, +Space, +Fixed): the possible closure of
%   the subspace Fixed in force, with its tables, computed once and kept.

:- dynamic closure_cache/2.

use_closure(Rules, Static, Space, Fixed) :-
    msort(Fixed, Key),
    (   nb_current(nmr_check_closure_key, Key)
    ->  true                            % already in force
    ;   use_closure_(Rules, Static, Space, Fixed, Key),
        nb_setval(nmr_check_closure_key, Key)
    ).

use_closure_(Rules, Static, Space, Fixed, Key) :-
    (   closure_cache(Key, snap(P, I, T, N, R, S, IC))
    ->  retractall(poss(_)), retractall(inst(_, _, _, _)),
        retractall(inst_cmps(_, _, _, _)), retractall(forward_memo(_, _)),
        retractall(threshold(_, _)), retractall(needs(_, _)),
        retractall(req(_, _)),
        forall(member(X, P), assertz(poss(X))),
        forall(member(inst(A1, A2, A3, A4), I), assertz(inst(A1, A2, A3, A4))),
        forall(member(inst_cmps(A1, A2, A3, A4), IC),
               assertz(inst_cmps(A1, A2, A3, A4))),
        forall(member(threshold(A1, A2), T), assertz(threshold(A1, A2))),
        forall(member(needs(A1, A2), N), assertz(needs(A1, A2))),
        forall(member(req(A1, A2), R), assertz(req(A1, A2))),
        nb_setval(nmr_check_seeds, S)
    ;   possible_closure(Rules, Static, Space, Fixed),
        closure_tables,
        findall(X, poss(X), P),
        findall(inst(A1, A2, A3, A4), inst(A1, A2, A3, A4), I),
        findall(inst_cmps(A1, A2, A3, A4), inst_cmps(A1, A2, A3, A4), IC),
        findall(threshold(A1, A2), threshold(A1, A2), T),
        findall(needs(A1, A2), needs(A1, A2), N),
        findall(req(A1, A2), req(A1, A2), R),
        nb_getval(nmr_check_seeds, S),
        assertz(closure_cache(Key, snap(P, I, T, N, R, S, IC)))
    ).

%   cycle_allowed(+Required, +C): the literals every derivation of the
%   property's premises uses leave C possible.

cycle_allowed(Required, C) :-
    include(cycle_literal, Required, Mine),
    (   Mine == []
    ->  true
    ;   Mine == [C]
    ).

cycle_literal(L) :-
    nb_getval(nmr_check_cycle, Cycle),
    memberchk(L, Cycle).

union_cone(Cone, Reach, Union) :-
    assoc_to_list(Reach, Pairs),
    foldl([K-V, U0, U]>>(   get_assoc(K, U0, V0)
                        ->  V1 is max(V0, V), put_assoc(K, U0, V1, U)
                        ;   put_assoc(K, U0, V, U)
                        ), Pairs, Cone, Union).

%   evaluate_branch(+C, +SlotValues, +Reach, ...): every combination of
%   the slot values with C.  For C other than `absent`, the slots of the
%   cone of the do_safe literals (Reach) come first: a combination of
%   theirs whose extension orders a do_safe is not reached by the cycle,
%   and none of the cases below it is evaluated.

evaluate_branch(absent, SlotValues, _, Static, Kind, Allowances, MaxCx) :-
    !,
    pairs_values(SlotValues, ValueLists),
    given_key(static, SK),
    forall(maplist(member, Values, ValueLists),
           ( exclude(==(absent), Values, Obs),
             next_given_key(observed, OK),
             evaluate_case(SK-Static, OK-Obs, absent, Kind, Allowances,
                           MaxCx) )).
evaluate_branch(decision_failure(inconsistent_observations), SlotValues, _,
                Static, Kind, Allowances, MaxCx) :-
    !,
    % W_obs is the mission's facts only: the case with every slot absent.
    (   forall(member(_-Vs, SlotValues), memberchk(absent, Vs))
    ->  given_key(static, SK),
        next_given_key(observed, OK),
        evaluate_case(SK-Static, OK-[],
                      decision_failure(inconsistent_observations), Kind,
                      Allowances, MaxCx)
    ;   true
    ).
evaluate_branch(C, SlotValues, Reach, Static, Kind, Allowances, MaxCx) :-
    partition(slot_value_in_cone(Reach), SlotValues, Outer, Inner),
    pairs_values(Outer, OuterLists),
    pairs_values(Inner, InnerLists),
    given_key(static, SK),
    forall(( maplist(member, OV, OuterLists),
             exclude(==(absent), OV, OObs),
             reachable_memo(SK-Static, OObs) ),
           forall(( maplist(member, IV, InnerLists),
                    exclude(==(absent), IV, IObs) ),
                  ( append(OObs, IObs, Obs),
                    next_given_key(observed, OK),
                    evaluate_case(SK-Static, OK-Obs, C, Kind, Allowances,
                                  MaxCx) ))).

slot_value_in_cone(Cone, S-_) :-
    slot_in_cone(Cone, S).

slot_in_cone(Cone, one(_, Ls)) :- member(L, Ls), in_cone(Cone, L), !.
slot_in_cone(Cone, any(_, L)) :- in_cone(Cone, L).
slot_in_cone(Cone, number(Id, Form, Vars, _, _)) :-
    copy_term(Form-Vars, L-Vs),
    number_placeholders(Vs, Id, 1),
    in_cone(Cone, L).

%   reachable_memo(+Static, +Obs): the priority extension of Obs, without
%   any literal of the cycle, orders no do_safe (Obs holds only slots of
%   the cone of the do_safe literals, so that it is the same for every
%   branch and every property).

:- dynamic reach_memo/2.

reachable_memo(Static, Obs) :-
    msort(Obs, Key),
    (   reach_memo(Key, R)
    ->  true
    ;   next_given_key(observed, OK),
        (   orders_no_do_safe(Static, OK-Obs)
        ->  R = true
        ;   R = false
        ),
        assertz(reach_memo(Key, R))
    ),
    R == true.

%   --- bounds: what every case of a subspace derives, or may --------------

%   A subspace (each slot left to a list of its values) is settled when
%   two bounds of its priority extensions decide the property for all of
%   its cases at once, no case evaluated:
%
%     - the possible literals, each with its rank: the least, over its
%       derivations from the subspace's possible slot literals, of the
%       largest default index the derivation uses (0: W rules only).  An
%       instance of a default whose consequent's complement is certain
%       never applies, and derives nothing;
%     - the certain literals: the closure under the W rules of the static
%       facts, the slot literals every case has and those every case the
%       property is about has (its required literals), then of the
%       consequents of the default instances that apply in every case.  An
%       instance applies in every case when its prerequisite is certain
%       without any default of a larger index (so it waits from before any
%       such default is tried, and is tried first) and nothing possible
%       with the defaults up to its own index can contradict what its
%       consequent derives by W rules.  Numbers are never certain: an
%       instance over a datum only ever is possible.
%
%   Both are computed alternately until the certain literals stay the
%   same; each round keeps them sound, since a default instance left out of
%   the possible literals is one that cannot apply.  For a branch other
%   than `absent`, the certain literals without the cycle's literal decide
%   whether the cycle adds it at all: a certain do_safe there means it
%   never does.

%   bounds_prepare(-B): the rule instances of the possible closure in
%   force, numbered: B = bd(Instances, PremiseIndex, NoPremise, Defaults,
%   Counts, Safe, NumberIndex, HeadIndex, Known), Defaults ordered by
%   index, Counts the number of distinct premises of each instance, Safe
%   the do_safe literals they conclude, NumberIndex the instances over
%   each number slot, HeadIndex the instances of each head, Known the
%   state of those whose numbers are known (with_numbers/3).

bounds_prepare(bd(Arr, PIdx, NoPrem, Defaults, Counts, Safe, PhIdx, HIdx,
                  E)) :-
    findall(i(K, J, H, Ps, St),
            ( inst(Label, K, H, Lits),
              K \== property,          % a property's own instance
              ( K == default -> default_index(Label, J) ; J = 0 ),
              sort(Lits, Ps),
              instance_status(Label, H, Lits, St) ),
            Is),
    Arr =.. [is|Is],
    numbered(Is, 1, Numbered),
    findall(P-Id, ( member(Id-i(_, _, _, Ps, _), Numbered), member(P, Ps) ),
            PremisePairs),
    ids_by_key(PremisePairs, PIdx),
    findall(H-Id, member(Id-i(_, _, H, _, _), Numbered), HeadPairs),
    ids_by_key(HeadPairs, HIdx),
    findall(Id, member(Id-i(_, _, _, [], _), Numbered), NoPrem),
    findall(J-Id, member(Id-i(default, J, _, _, _), Numbered), Ds0),
    keysort(Ds0, Ds),
    pairs_values(Ds, Defaults),
    findall(C, ( member(_-i(_, _, _, Ps, _), Numbered), length(Ps, C) ),
            Counts),
    findall(do_safe(A), member(i(_, _, do_safe(A), _, _), Is), Safe0),
    sort(Safe0, Safe),
    findall(S-Id, ( member(Id-i(_, _, _, _, ph(Ss, _)), Numbered),
                    member(S, Ss) ), PhPairs),
    ids_by_key(PhPairs, PhIdx),
    empty_assoc(E).

%   ids_by_key(+Pairs, -Index): an assoc of each key of the Key-Id pairs
%   to its ids.

ids_by_key(Pairs0, Index) :-
    keysort(Pairs0, Pairs),
    group_pairs_by_key(Pairs, Groups),
    list_to_assoc(Groups, Index).

%   instance_status(+Label, +Head, +Lits, -Status): `sure` for an instance
%   free of numbers; ph(SlotIds, Comparisons) for one over the numbers of
%   those slots, sure or impossible once they are known; `unknown` for
%   one over a number computed from them.

instance_status(Label, H, Lits, St) :-
    (   inst_cmps(Label, H, Lits, Cmps) -> true ; Cmps = [] ),
    findall(Id, sub_term('$n'(Id, _), H-Lits-Cmps), Ids0),
    sort(Ids0, Ids),
    (   Ids == []
    ->  St = sure
    ;   memberchk(unknown, Ids)
    ->  St = unknown
    ;   St = ph(Ids, Cmps)
    ).

%   with_numbers(+B0, +Subst, -B): B0 where the numbers of Subst
%   (SlotId-Numbers pairs) are known: each instance over them only is
%   sure or impossible (dead).

with_numbers(B, [], B) :- !.
with_numbers(B0, Subst, B) :-
    B0 = bd(Arr, PIdx, NoPrem, Defaults, Counts, Safe, PhIdx, HIdx, _),
    findall(Id, ( member(S-_, Subst), get_assoc(S, PhIdx, Ids),
                  member(Id, Ids) ), Touched0),
    sort(Touched0, Touched),
    findall(Id-State, ( member(Id, Touched),
                        arg(Id, Arr, i(_, _, _, _, ph(Ss, Cmps))),
                        forall(member(S, Ss), memberchk(S-_, Subst)),
                        known_state(Cmps, Subst, State) ), Over0),
    list_to_assoc(Over0, Over),
    B = bd(Arr, PIdx, NoPrem, Defaults, Counts, Safe, PhIdx, HIdx, Over).

known_state(Cmps, Subst, State) :-
    replace_numbers(Cmps, Subst, Gs),
    (   forall(member(G, Gs), catch(G, _, fail))
    ->  State = sure
    ;   State = dead
    ).

replace_numbers(T0, Subst, T) :-
    (   T0 = '$n'(Id, I), memberchk(Id-Ns, Subst)
    ->  nth1(I, Ns, T)
    ;   compound(T0)
    ->  T0 =.. [F|As0],
        maplist([A0, A]>>replace_numbers(A0, Subst, A), As0, As),
        T =.. [F|As]
    ;   T = T0
    ).

%   state(+B, +Id, -State): sure, possible or dead in the subspace.

state(bd(Arr, _, _, _, _, _, _, _, Over), Id, State) :-
    arg(Id, Arr, i(_, _, _, _, St)),
    (   St == sure
    ->  State = sure
    ;   get_assoc(Id, Over, State0)
    ->  State = State0
    ;   State = possible
    ).

numbered([], _, []).
numbered([X|Xs], N, [N-X|Ys]) :-
    N1 is N + 1,
    numbered(Xs, N1, Ys).

premise_users(PIdx, L, Ids) :-
    (   get_assoc(L, PIdx, Ids0)
    ->  Ids = Ids0
    ;   Ids = []
    ).

%   bounds(+B, +Possible, +Certain, -Sure, -Rank): the certain literals
%   (an assoc) and the possible ones with their rank (an assoc).

bounds(B, Possible, Certain, Sure, Rank) :-
    list_to_assoc([], E),
    w_close(B, Certain, E, Sure0),
    append(Certain, Possible, Seeds),
    bounds_rounds(4, B, Seeds, Certain, Sure0, Sure, Rank).

bounds_rounds(N, B, Seeds, Certain, Sure0, Sure, Rank) :-
    ranks(B, Seeds, Sure0, Rank0),
    certain_sweep(B, Certain, Rank0, Sure1),
    assoc_size(Sure0, N0),
    assoc_size(Sure1, N1),
    (   ( N1 =:= N0 ; N =< 1 )
    ->  Sure = Sure1,
        ranks(B, Seeds, Sure1, Rank)
    ;   N2 is N - 1,
        bounds_rounds(N2, B, Seeds, Certain, Sure1, Sure, Rank)
    ).

assoc_size(A, N) :-
    assoc_to_keys(A, Ks),
    length(Ks, N).

%   ranks(+B, +Seeds, +Sure, -Rank): the least largest default index over
%   the derivations of each possible literal (Dijkstra's order: a literal
%   is final when taken from the heap with the smallest rank).

ranks(B, Seeds, Sure, Rank) :-
    B = bd(Arr, _, NoPrem, _, Counts, _, _, _, _),
    Left =.. [c|Counts],
    findall(0-L, member(L, Seeds), P0),
    findall(J-H, ( member(Id, NoPrem), arg(Id, Arr, i(K, J, H, _, _)),
                   \+ excluded(K, H, Sure), \+ state(B, Id, dead) ), P1),
    append(P0, P1, Ps),
    list_to_heap(Ps, Heap),
    empty_assoc(R0),
    rank_loop(Heap, B, Left, Sure, R0, Rank).

excluded(default, H, Sure) :-
    complement(H, C),
    get_assoc(C, Sure, _).

rank_loop(Heap0, B, Left, Sure, R0, Rank) :-
    (   get_from_heap(Heap0, R, L, Heap1)
    ->  (   get_assoc(L, R0, _)
        ->  rank_loop(Heap1, B, Left, Sure, R0, Rank)
        ;   put_assoc(L, R0, R, R1),
            B = bd(Arr, PIdx, _, _, _, _, _, _, _),
            premise_users(PIdx, L, Ids),
            foldl(rank_fire(B, Arr, Left, Sure, R), Ids, Heap1, Heap2),
            rank_loop(Heap2, B, Left, Sure, R1, Rank)
        )
    ;   Rank = R0
    ).

rank_fire(B, Arr, Left, Sure, R, Id, H0, H) :-
    arg(Id, Left, N0),
    N is N0 - 1,
    nb_setarg(Id, Left, N),
    (   N =:= 0,
        arg(Id, Arr, i(K, J, Hd, _, _)),
        \+ excluded(K, Hd, Sure),
        \+ state(B, Id, dead)
    ->  R1 is max(R, J),
        add_to_heap(H0, R1, Hd, H)
    ;   H = H0
    ).

%   w_close(+B, +Lits, +Set0, -Set): Set0 with Lits, closed under the W
%   rule instances that are sure in the subspace.

w_close(B, Lits, Set0, Set) :-
    B = bd(Arr, _, NoPrem, _, _, _, _, _, _),
    (   get_assoc('$facts', Set0, _)
    ->  Start = Lits
    ;   findall(H, ( member(Id, NoPrem), arg(Id, Arr, i(w, _, H, _, sure)) ),
                Facts),
        append(Lits, Facts, Start)
    ),
    put_assoc('$facts', Set0, true, Set1),
    w_agenda(Start, B, Set1, Set).

w_agenda([], _, Set, Set).
w_agenda([L|Ls], B, Set0, Set) :-
    (   get_assoc(L, Set0, _)
    ->  w_agenda(Ls, B, Set0, Set)
    ;   put_assoc(L, Set0, true, Set1),
        B = bd(Arr, PIdx, _, _, _, _, _, _, _),
        premise_users(PIdx, L, Ids),
        findall(H, ( member(Id, Ids),
                     arg(Id, Arr, i(w, _, H, Ps, _)),
                     state(B, Id, sure),
                     \+ get_assoc(H, Set1, _),
                     forall(member(P, Ps), get_assoc(P, Set1, _)) ), New),
        append(New, Ls, Next),
        w_agenda(Next, B, Set1, Set)
    ).

%   certain_sweep(+B, +Certain, +Rank, -Sure): the certain literals, the
%   default instances taken in the order of their index.

certain_sweep(B, Certain, Rank, Sure) :-
    empty_assoc(E),
    w_close(B, Certain, E, Sure0),
    B = bd(Arr, _, _, Defaults, _, _, _, _, _),
    foldl(sweep_default(B, Arr, Rank), Defaults, Sure0, Sure).

sweep_default(B, Arr, Rank, Id, S0, S) :-
    arg(Id, Arr, i(default, J, H, Ps, _)),
    (   state(B, Id, sure),
        \+ get_assoc(H, S0, _),
        complement(H, CH),
        \+ get_assoc(CH, S0, _),
        forall(member(P, Ps), get_assoc(P, S0, _)),
        \+ may_contradict(B, H, rank(Rank, J))
    ->  w_close(B, [H], S0, S)
    ;   S = S0
    ).

%   may_contradict(+B, +Lits, +Present): what Lits derive by W rules, with
%   the literals Present (rank(Rank, J): possible with the defaults up to
%   index J; set(S): those of S), can meet a complement or a constraint.
%   With set(S) it is a proof that they do (exclusive/5): only the rule
%   instances sure in the subspace fire, not those over numbers that may
%   not meet their comparisons.

may_contradict(B, Lits0, Present) :-
    (   is_list(Lits0) -> Lits = Lits0 ; Lits = [Lits0] ),
    empty_assoc(E),
    contradiction_walk(Lits, B, Present, E).

present(rank(Rank, J), L) :-
    get_assoc(L, Rank, R),
    R =< J.
present(set(S), L) :-
    get_assoc(L, S, _).
present(all(Rank), L) :-
    get_assoc(L, Rank, _).

%   fired_w_heads(+B, +L, +Derived, +Present, -Heads): the heads of the W
%   rule instances with the premise L, not impossible in the subspace (sure
%   in it, for Present = set(_)), whose premises are all in Derived or
%   Present.

fired_w_heads(B, L, Derived, Present, Heads) :-
    B = bd(Arr, PIdx, _, _, _, _, _, _, _),
    premise_users(PIdx, L, Ids),
    findall(H, ( member(Id, Ids),
                 arg(Id, Arr, i(w, _, H, Ps, _)),
                 (   Present = set(_)
                 ->  state(B, Id, sure)
                 ;   \+ state(B, Id, dead)
                 ),
                 forall(member(P, Ps),
                        ( get_assoc(P, Derived, _) ; present(Present, P) )) ),
            Heads).

contradiction_walk([L|Ls], B, Present, Fwd0) :-
    (   get_assoc(L, Fwd0, _)
    ->  contradiction_walk(Ls, B, Present, Fwd0)
    ;   (   L == false
        ->  true
        ;   complement(L, CL),
            ( get_assoc(CL, Fwd0, _) ; present(Present, CL) )
        ->  true
        ;   put_assoc(L, Fwd0, true, Fwd1),
            fired_w_heads(B, L, Fwd1, Present, New),
            append(New, Ls, Next),
            contradiction_walk(Next, B, Present, Fwd1)
        )
    ).

%   --- settling a subspace ---------------------------------------------

%   node_seeds(+SlotValues, -Possible, -Certain, -Subst): the slot literals
%   some case of the subspace has, and those every case has (a datum's
%   literal with its number placeholders: its comparisons are never
%   certain); Subst the numbers of the number slots fixed to one value.

node_seeds(SlotValues, Possible, Certain, Subst) :-
    foldl(slot_seeds, SlotValues, []-[], Possible-Certain),
    findall(Id-Ns, ( member(number(Id, Form, Vars, _, _)-[V], SlotValues),
                     V \== absent,
                     copy_term(Form-Vars, V-Ns) ), Subst).

slot_seeds(one(_, _)-Vs, P0-C0, P-C) :-
    exclude(==(absent), Vs, Ls),
    append(Ls, P0, P),
    (   Vs = [V], V \== absent -> C = [V|C0] ; C = C0 ).
slot_seeds(any(_, L)-Vs, P0-C0, P-C) :-
    (   memberchk(L, Vs) -> P = [L|P0] ; P = P0 ),
    (   Vs == [L] -> C = [L|C0] ; C = C0 ).
slot_seeds(number(Id, Form, Vars, _, _)-Vs, P0-C0, P-C) :-
    (   member(V, Vs), V \== absent
    ->  copy_term(Form-Vars, L-Ps),
        number_placeholders(Ps, Id, 1),
        P = [L|P0],
        (   Vs = [_] -> C = [L|C0] ; C = C0 )
    ;   P = P0,
        C = C0
    ).

%   settled(+B, +BF, +Kind, +C, +SlotValues, +Required, -Verdict):
%   Verdict is `settled` when every case of the subspace satisfies the
%   property in the branch C, or the cycle adds C to none of them;
%   otherwise open(Focus), Focus the atoms whose values left it open (the
%   slot split next is the one nearest them).  B holds the rule instances
%   the property is decided over, BF those of every rule (for the do_safe
%   literals without C; B has the W rules only for the consistency check).

settled(B0, BF0, Kind, C, SlotValues, Required, Verdict) :-
    node_seeds(SlotValues, Possible, Certain0, Subst),
    with_numbers(B0, Subst, B),
    (   B0 == BF0                       % all but the consistency check
    ->  BF = B
    ;   with_numbers(BF0, Subst, BF)
    ),
    static_literals(Static),
    % A literal of the cycle is certain only with C (E1), never without.
    exclude(number_or_cycle, Required, Req),
    append([Static, Certain0, Req], Certain1),
    sort(Certain1, Certain),
    part_points(SlotValues, Points),
    nb_setval(nmr_check_part_points, Points),
    (   C == absent
    ->  bounds(B, Possible, Certain, Sure, Rank),
        kind_verdict(Kind, B, Sure, Rank, Verdict)
    ;   without_cycle(BF, Possible, Certain, Subst, Unreached, Rank0),
        (   Unreached == true
        ->  Verdict = settled
        ;   Kind = user(Body, _),
            body_orders_do_safe(BF, Body, Rank0)
        ->  Verdict = settled
        ;   nb_setval(nmr_check_e0_rank, Rank0),
            with_cycle(B, C, Possible, Certain, Subst, Sure, Rank),
            kind_verdict(Kind, B, Sure, Rank, Verdict0),
            (   Verdict0 = open([])     % the property's own literals are
            ->  BF = bd(_, _, _, _, _, Safe, _, _, _),  % settled: what the
                Verdict = open(Safe)                 % cycle reaches is not
            ;   Verdict = Verdict0
            )
        )
    ).

%   with_cycle(+B, +C, +Possible, +Certain, +Subst, -Sure, -Rank): the
%   bounds of the extensions with the cycle's literal C in the subspace,
%   kept for the branch and the closure in force (the properties and the
%   pairs of do_safe literals meet the same subspaces).

:- dynamic with_cycle_memo/2.

with_cycle(B, C, Possible, Certain, Subst, Sure, Rank) :-
    nb_getval(nmr_check_closure_key, Closure),
    variant_sha1(Closure-Possible-Certain-Subst, Key),
    (   with_cycle_memo(Key, Sure0-Rank0)
    ->  Sure = Sure0,
        Rank = Rank0
    ;   bounds(B, Possible, [C|Certain], Sure, Rank),
        assertz(with_cycle_memo(Key, Sure-Rank))
    ).

%   body_orders_do_safe(+BF, +Body, +Rank0): in a branch the cycle adds,
%   no case it reaches has the body of a property: every possible instance
%   of the body holds the premises of a rule instance that orders a do_safe
%   in the extension without the cycle's literal.  Each premise holds
%   there too (e0_stable/1), and the instance is a W rule or a default
%   that only a do_safe can block there (Rank0: the possible literals of
%   that extension), given the literals of the body that hold there too.

body_orders_do_safe(B, Body, Rank0) :-
    B = bd(Arr, _, _, _, _, Safe, _, _, _),
    forall(possible_body(Body),
           ( findall(L, member(lit(L), Body), Lits),
             include(e0_stable, Lits, Stable),
             member(S, Safe),
             head_instance_id(B, S, Id),
             arg(Id, Arr, i(K, _, S, Ps, _)),
             state(B, Id, sure),
             forall(member(P, Ps), memberchk(P, Stable)),
             (   K == w
             ->  true
             ;   only_do_safe_blocks(B, S, Stable, Rank0)
             ) )).

number_or_cycle(L) :-
    (   has_placeholder(L)
    ->  true
    ;   cycle_literal(L)
    ).

%   part_points(+SlotValues, -Points): the numbers each number slot of the
%   subspace may take (SlotId-[Numbers, ...]).

part_points(SlotValues, Points) :-
    findall(Id-Nss, ( member(number(Id, Form, Vars, _, _)-Vs, SlotValues),
                      findall(Ns, ( member(V, Vs), V \== absent,
                                    copy_term(Form-Vars, V-Ns) ), Nss) ),
            Points).

%   without_cycle(+BF, +Possible, +Certain, +Subst, -Unreached, -Rank0):
%   the extension without the cycle's literal, in the subspace: Unreached
%   is true when it orders a do_safe in every case (the cycle adds its
%   literal to none), and Rank0 holds its possible literals.  Both are kept
%   for the branch: the properties meet the same subspaces.

:- dynamic unreached_memo/2.

without_cycle(BF, Possible, Certain, Subst, R, Rank0) :-
    variant_sha1(Possible-Certain-Subst, Key),
    (   unreached_memo(Key, R-Rank0)
    ->  true
    ;   bounds(BF, Possible, Certain, Sure0, Rank0),
        (   some_do_safe(BF, Sure0, Rank0) -> R = true ; R = false ),
        assertz(unreached_memo(Key, R-Rank0))
    ).

%   some_do_safe(+B, +Sure, +Rank): every case of the subspace orders a
%   do_safe, maybe not always the same: a certain do_safe literal, or a
%   default instance concluding a do_safe whose prerequisite is certain
%   (so it is tried in every case) and which only a do_safe can block:
%   each literal that could block it is a do_safe, or derived only by rule
%   instances that have a do_safe premise.

some_do_safe(B, Sure, _) :-
    certain_do_safe(B, Sure),
    !.
some_do_safe(B, Sure, Rank) :-
    B = bd(Arr, _, _, Defaults, _, _, _, _, _),
    member(Id, Defaults),
    arg(Id, Arr, i(default, _, H, Ps, _)),
    H = do_safe(_),
    state(B, Id, sure),
    forall(member(P, Ps), get_assoc(P, Sure, _)),
    only_do_safe_blocks(B, H, Ps, Rank),
    !.

%   safe_implying(+B, +L, +Given, +Rank): L holds in no case where the
%   literals Given hold unless a do_safe does: L is a do_safe, or each rule
%   instance that may derive L has a do_safe premise or a premise that
%   cannot hold with Given (its complement is one of them, or they exclude
%   each other: implied_exclusive/2).

safe_implying(_, do_safe(_), _, _) :- !.
safe_implying(B, L, Given, Rank) :-
    B = bd(Arr, _, _, _, _, _, _, _, _),
    findall(Id, head_instance_id(B, L, Id), Ids),
    Ids \== [],
    forall(( member(Id, Ids), \+ state(B, Id, dead),
             arg(Id, Arr, i(_, _, _, Ps, _)),
             forall(member(P, Ps), get_assoc(P, Rank, _)),
             \+ premises_clash(Ps, Given) ),
           memberchk(do_safe(_), Ps)),
    \+ slot_seed_literal(L).

premises_clash(Ps, Given) :-
    member(P, Ps),
    (   complement(P, CP),
        memberchk(CP, Given)
    ->  true
    ;   % What derivations need is known for an extension only when
        % every rule is in force (not the W rules of the consistency check).
        nb_getval(nmr_check_closure_key, Key),
        \+ memberchk(w_only, Key),
        member(G, Given),
        implied_exclusive(P, G)
    ),
    !.

head_instance_id(bd(_, _, _, _, _, _, _, HIdx, _), L, Id) :-
    get_assoc(L, HIdx, Ids),
    member(Id, Ids).

slot_seed_literal(L) :-
    nb_getval(nmr_check_seeds, Seeds),
    memberchk(L, Seeds).

%   forward_set(+B, +L, +Rank, -Fwd): what L derives by W rules with the
%   possible literals.

forward_set(B, L, Rank, Fwd) :-
    empty_assoc(E),
    forward_agenda([L], B, Rank, E, Fwd).

forward_agenda([], _, _, Fwd, Fwd).
forward_agenda([L|Ls], B, Rank, Fwd0, Fwd) :-
    (   get_assoc(L, Fwd0, _)
    ->  forward_agenda(Ls, B, Rank, Fwd0, Fwd)
    ;   put_assoc(L, Fwd0, true, Fwd1),
        fired_w_heads(B, L, Fwd1, all(Rank), New),
        append(New, Ls, Next),
        forward_agenda(Next, B, Rank, Fwd1, Fwd)
    ).

certain_do_safe(bd(_, _, _, _, _, Safe, _, _, _), Sure) :-
    member(L, Safe),
    get_assoc(L, Sure, _),
    !.

may_hold_(Sure, Rank, L) :-
    may_hold(L, Sure, Rank).

may_hold(L, Sure, Rank) :-
    get_assoc(L, Rank, _),
    complement(L, CL),
    \+ get_assoc(CL, Sure, _).

%   kind_verdict(+Kind, +B, +Sure, +Rank, -Verdict): settled, or
%   open(Focus).  For a property: every instance of the body that may hold
%   has a literal that cannot, or a certain head; the focus is the body's
%   literals that may hold without being certain, or (all certain) the
%   head.

kind_verdict(user(Body, Head), _, Sure, Rank, Verdict) :-
    findall(Open, ( possible_body(Body),
                    \+ ( member(lit(L), Body), \+ may_hold(L, Sure, Rank) ),
                    \+ ( Head \== false, ground(Head), get_assoc(Head, Sure, _) ),
                    open_literals(Body, Head, Sure, Open) ), Opens),
    (   Opens == []
    ->  Verdict = settled
    ;   append(Opens, Focus0),
        sort(Focus0, Focus),
        Verdict = open(Focus)
    ).
kind_verdict(at_most_one, B, Sure, Rank, Verdict) :-
    B = bd(_, _, _, _, _, Safe0, _, _, _),
    include(may_hold_(Sure, Rank), Safe0, Safe),
    findall(X-Y, ( append(_, [X|Rest], Safe), member(Y, Rest),
                   \+ exclusive(B, X, Y, Sure, Rank) ), Pairs),
    (   Pairs == []
    ->  Verdict = settled
    ;   pairs_keys_values(Pairs, Xs, Ys),
        append(Xs, Ys, Focus0),
        exclude([L]>>get_assoc(L, Sure, _), Focus0, Focus1),
        sort(Focus1, Focus),
        Verdict = open(Focus)
    ).
kind_verdict(do_safe_pair(X, Y), B, Sure, Rank, Verdict) :-
    (   (   \+ may_hold(X, Sure, Rank)
        ;   \+ may_hold(Y, Sure, Rank)
        ;   exclusive(B, X, Y, Sure, Rank)
        )
    ->  Verdict = settled
    ;   exclude([L]>>get_assoc(L, Sure, _), [X, Y], Focus),
        Verdict = open(Focus)
    ).
kind_verdict(fallback(_), B, Sure, Rank, Verdict) :-
    (   some_do_safe(B, Sure, Rank)
    ->  Verdict = settled
    ;   B = bd(_, _, _, _, _, Safe, _, _, _),
        Verdict = open(Safe)
    ).
kind_verdict(consistency, B, _, Rank, Verdict) :-
    findall(A, ( gen_assoc(A, Rank, _), A \= ~(_), get_assoc(~A, Rank, _),
                 \+ derivations_exclusive(observations, B, A, ~A, Rank, 2) ),
            Pairs),
    (   get_assoc(false, Rank, _)
    ->  Verdict = open([false|Pairs])
    ;   Pairs == []
    ->  Verdict = settled
    ;   Verdict = open(Pairs)
    ).

%   exclusive(+B, +X, +Y, +Sure, +Rank): no case the cycle reaches has
%   both X and Y in its extension: the W rules derive a contradiction from
%   them with the certain literals, or their derivations exclude each
%   other (derivations_exclusive/6).

exclusive(B, X, Y, Sure, _) :-
    may_contradict(B, [X, Y], set(Sure)),
    !.
exclusive(B, X, Y, Sure, Rank) :-
    derivations_exclusive(extension(Sure), B, X, Y, Rank, 2).

%   derivations_exclusive(+Where, +B, +X, +Y, +Rank, +Depth): no case the
%   cycle reaches derives both X and Y.  Each literal of a case has a
%   derivation from the case's slot literals, so it is enough that every
%   derivation of X excludes every derivation of Y.  Two literals exclude
%   each other when the slot values each needs (implied_exclusive/2) meet
%   two values of one slot; or, at Depth > 0, when for every rule instance
%   that may derive X (X itself, for a slot literal) and every one for Y:
%
%     - both are over the same numbers and no number of the subspace
%       meets the comparisons of both;
%     - in an extension (Where = extension(Sure)), the W rules derive a
%       contradiction from the two literals and the premises of both;
%     - a premise of one and a premise of the other exclude each other at
%       Depth - 1.
%
%   Where = observations is the consistency check: Cl(W_obs) may be
%   inconsistent, so no contradiction is used.  A derivation that puts
%   the case out of the cycle's reach (unreaching/3) is left out.

derivations_exclusive(_, _, X, Y, _, _) :-
    implied_exclusive(X, Y),
    !.
derivations_exclusive(Where, B, X, Y, Rank, D) :-
    D > 0,
    D1 is D - 1,
    literal_derivations(B, X, Rank, Dx),
    literal_derivations(B, Y, Rank, Dy),
    forall(( member(A, Dx), member(C, Dy) ),
           derivation_pair_exclusive(Where, B, X-A, Y-C, Rank, D1)).

derivation_pair_exclusive(_, B, _-d(Ia, _), _-d(Ic, _), _, _) :-
    numbers_exclusive(B, Ia, Ic),
    !.
derivation_pair_exclusive(extension(Sure), B, X-A, Y-C, _, _) :-
    derivation_premises(A, Pa),
    derivation_premises(C, Pc),
    append([[X, Y], Pa, Pc], Lits),
    may_contradict(B, Lits, set(Sure)),
    !.
derivation_pair_exclusive(Where, B, _-A, _-C, Rank, D) :-
    \+ ( A = leaf(_), C = leaf(_) ),  % two slot literals: tried above
    derivation_premises(A, Pa),
    derivation_premises(C, Pc),
    member(P, Pa),
    member(Q, Pc),
    P \== Q,
    derivations_exclusive(Where, B, P, Q, Rank, D),
    !.

derivation_premises(leaf(L), [L]).
derivation_premises(d(_, Ps), Ps).

%   literal_derivations(+B, +L, +Rank, -Ds): leaf(L) for a slot literal,
%   and d(Id, Premises) for each rule instance that may derive L in the
%   subspace, unless it is unreaching.

literal_derivations(B, L, Rank, Ds) :-
    findall(d(Id, Ps), ( deriving_premises(B, L, Rank, Id, Ps),
                         \+ unreaching(B, Id) ), Ds0),
    (   slot_seed_literal(L)
    ->  Ds = [leaf(L)|Ds0]
    ;   Ds = Ds0
    ).

%   implied_exclusive(+X, +Y): X and Y never hold together: what every
%   derivation of X needs and what every one of Y needs hold two values of
%   one slot (or one of them has no derivation).

implied_exclusive(X, Y) :-
    implied_needs(X, Ix),
    implied_needs(Y, Iy),
    (   ( Ix == top ; Iy == top )
    ->  true
    ;   nb_getval(nmr_check_slot_of, SlotOf),
        member(Vx, Ix),
        get_assoc(Vx, SlotOf, Sx),
        member(Vy, Iy),
        Vy \== Vx,
        get_assoc(Vy, SlotOf, Sy),
        member(S, Sx),
        memberchk(S, Sy)
    ),
    !.

%   implied_needs(+L, -Needs): the one-slot values every derivation of L
%   needs in the closure in force (an ordered set; top when nothing
%   derives L), kept for the closure.  The values are the greatest
%   solution of: a literal needs what all of its sources need; an observed
%   slot literal needs itself (a value of a one-slot) or nothing, a static
%   fact nothing, a rule instance what its premises need together.  Any
%   solution is sound: by induction on a derivation, a literal that holds
%   has every value it needs.  The rule instances of the whole branch are
%   a superset of those of a subspace, so the values hold in every
%   subspace.  They are solved for the literals L depends on, when first
%   asked.

:- dynamic implied_memo/2.

implied_needs(L, Needs) :-
    nb_getval(nmr_check_closure_key, Key),
    (   implied_memo(Key-L, Needs0)
    ->  true
    ;   implied_solve(Key, L),
        implied_memo(Key-L, Needs0)
    ),
    Needs = Needs0.

implied_solve(Key, Root) :-
    static_literals(Static),
    nb_getval(nmr_check_seeds, Seeds),
    nb_getval(nmr_check_slot_of, SlotOf),
    implied_walk([Root], Key, Static, Seeds, SlotOf, [], Groups0),
    msort(Groups0, Groups),
    list_to_assoc(Groups, Sources),
    findall(P-L, ( member(L-Ss, Groups), member(premises(Ps), Ss),
                   member(P, Ps) ), UserPairs0),
    sort(UserPairs0, UserPairs),
    ids_by_key(UserPairs, Users),
    % The literals solved before are known; the new ones start at top.
    findall(P-N, ( member(P-_, UserPairs), \+ get_assoc(P, Sources, _),
                   implied_memo(Key-P, N) ), Known0),
    sort(Known0, Known),
    findall(L-top, member(L-_, Groups), Tops),
    append(Known, Tops, Start0),
    sort(Start0, Start),
    list_to_assoc(Start, Index0),
    pairs_keys(Groups, Agenda),
    implied_agenda(Agenda, Sources, Users, Index0, Index),
    forall(member(L-_, Groups),
           ( get_assoc(L, Index, N), assertz(implied_memo(Key-L, N)) )).

%   implied_walk(+Agenda, +Key, +Static, +Seeds, +SlotOf, +Seen, -Groups):
%   the sources of each literal L depends on that is not solved yet.

implied_walk([], _, _, _, _, _, []).
implied_walk([L|Ls], Key, Static, Seeds, SlotOf, Seen, Groups) :-
    (   ( memberchk(L, Seen) ; implied_memo(Key-L, _) )
    ->  implied_walk(Ls, Key, Static, Seeds, SlotOf, Seen, Groups)
    ;   findall(Src, literal_source(L, Static, Seeds, SlotOf, Src), Ss),
        findall(P, ( member(premises(Ps), Ss), member(P, Ps) ), Ps0),
        append(Ps0, Ls, Next),
        Groups = [L-Ss|Groups1],
        implied_walk(Next, Key, Static, Seeds, SlotOf, [L|Seen], Groups1)
    ).

implied_of(Index, L, I) :-
    (   get_assoc(L, Index, I0)
    ->  I = I0
    ;   I = top                         % nothing derives it
    ).

literal_source(L, Static, _, _, fixed([])) :-
    memberchk(L, Static).
literal_source(L, Static, Seeds, SlotOf, fixed(Needs)) :-
    \+ memberchk(L, Static),
    memberchk(L, Seeds),
    (   get_assoc(L, SlotOf, _)
    ->  Needs = [L]
    ;   Needs = []
    ).
literal_source(L, _, _, _, premises(Lits)) :-
    L \== false,
    inst(_, K, L, Lits),
    K \== property.

%   implied_agenda(+Agenda, +Sources, +Users, +Index0, -Index): each
%   literal of Agenda recomputed from its sources, in rounds: the users of
%   those that changed are the next round.

implied_agenda([], _, _, Index, Index) :-
    !.
implied_agenda(Agenda, Sources, Users, Index0, Index) :-
    foldl(implied_update(Sources, Users), Agenda, Index0-[], Index1-Next0),
    sort(Next0, Next),
    implied_agenda(Next, Sources, Users, Index1, Index).

implied_update(Sources, Users, L, Index0-Next0, Index-Next) :-
    get_assoc(L, Sources, Ss),
    foldl(source_needs(Index0), Ss, top, Needs),
    get_assoc(L, Index0, Before),
    (   Needs == Before
    ->  Index = Index0,
        Next = Next0
    ;   put_assoc(L, Index0, Needs, Index),
        (   get_assoc(L, Users, Us) -> true ; Us = [] ),
        append(Us, Next0, Next)
    ).

source_needs(_, fixed(S), Acc, Needs) :-
    !,
    meet_needs(Acc, S, Needs).
source_needs(Old, premises(Lits), Acc, Needs) :-
    foldl([P, U0, U]>>( implied_of(Old, P, IP),
                        (   ( U0 == top ; IP == top )
                        ->  U = top
                        ;   ord_union(U0, IP, U)
                        ) ),
          Lits, [], Union),
    meet_needs(Acc, Union, Needs).

meet_needs(top, S, S) :- !.
meet_needs(S, top, S) :- !.
meet_needs(A, B, S) :-
    ord_intersection(A, B, S).

%   numbers_exclusive(+B, +Ia, +Ic): instances Ia and Ic are over numbers
%   and no numbers the subspace gives their slots meet the comparisons of
%   both.

numbers_exclusive(B, Ia, Ic) :-
    B = bd(Arr, _, _, _, _, _, _, _, _),
    arg(Ia, Arr, i(_, _, _, _, ph(Sa, Ca))),
    arg(Ic, Arr, i(_, _, _, _, ph(Sc, Cc))),
    ord_union(Sa, Sc, Ss),
    nb_getval(nmr_check_part_points, Points),
    \+ ( maplist(slot_point(Points), Ss, Subst),
         known_state(Ca, Subst, sure),
         known_state(Cc, Subst, sure) ).

slot_point(Points, S, S-Ns) :-
    memberchk(S-Nss, Points),
    member(Ns, Nss).

%   unreaching(+B, +Id): in a branch the cycle adds, instance Id holds in
%   no case it reaches: it has a do_safe premise that the cycle's literal
%   cannot change (e0_stable/1, so it is in the extension without that
%   literal too), or it forces a do_safe first (forces_do_safe_first/2).

unreaching(B, Id) :-
    nb_getval(nmr_check_branch, C),
    C \== absent,
    B = bd(Arr, _, _, _, _, _, _, _, _),
    arg(Id, Arr, i(_, _, _, Ps, _)),
    (   member(P, Ps),
        P = do_safe(_),
        e0_stable(P)
    ->  true
    ;   forces_do_safe_first(B, Id)
    ).

%   cycle_independent(+L): the cone of L in the closure in force holds no
%   literal of the cycle: L is in an extension (or Cl(W_obs) for the W
%   rules only) with the cycle's literal exactly when it is in the one
%   without.

:- dynamic independent_memo/2.

cycle_independent(L) :-
    nb_getval(nmr_check_closure_key, Key),
    (   independent_memo(Key-L, R)
    ->  true
    ;   (   memberchk(w_only, Key) -> Kind = consistency ; Kind = all ),
        atom_of(L, A),
        cone(Kind, [A], Cone),
        nb_getval(nmr_check_cycle, Cycle),
        (   member(C, Cycle), in_cone(Cone, C) -> R = false ; R = true ),
        assertz(independent_memo(Key-L, R))
    ),
    R == true.

%   forces_do_safe_first(+B, +Id): in a branch the cycle adds (asked by
%   unreaching/2), instance Id cannot apply in a case it reaches: it
%   concludes a do_safe, each of its premises that holds with the cycle's
%   literal holds without it too (e0_stable/1), and it is a W rule, or a
%   default that only a do_safe can block in the extension without the
%   literal (its possible literals, nmr_check_e0_rank).  So that extension
%   orders a do_safe and the cycle adds nothing.

forces_do_safe_first(B, Id) :-
    B = bd(Arr, _, _, _, _, _, _, _, _),
    arg(Id, Arr, i(K, _, H, Ps, _)),
    H = do_safe(_),
    state(B, Id, sure),
    forall(member(P, Ps), e0_stable(P)),
    (   K == w
    ->  true
    ;   nb_getval(nmr_check_e0_rank, Rank0),
        only_do_safe_blocks(B, H, Ps, Rank0)
    ).

%   e0_stable(+L): in a branch the cycle adds, L holds in a case's
%   extension with the cycle's literal only if it holds in the one
%   without: a static fact, an observation, a literal only W rules derive
%   from those (w_from_observations/1), or one whose cone holds no literal
%   of the cycle.

e0_stable(L) :-
    (   w_from_observations(L)          % static facts and observations too
    ->  true
    ;   cycle_independent(L)            % never a literal of the cycle: its
    ).                                  % cone holds it

%   w_from_observations(+L): every rule instance of the closure in force
%   that derives L is a W rule whose premises are so too, down to
%   observations and static facts, none a literal of the cycle: L is in
%   Cl(W_obs) without the cycle's literal whenever it is in a case's
%   extension (and Cl(W_obs) is in every extension).  A cycle of
%   derivations counts as none.

w_from_observations(L) :-
    static_literals(Static),
    w_from_observations(L, Static, []).

w_from_observations(L, Static, Path) :-
    nb_getval(nmr_check_closure_key, Key),
    (   independent_memo(w(Key, L), R)
    ->  true
    ;   (   w_free(L, Static, Path) -> R = true ; R = false ),
        % A false found through a cycle is kept too: it is only weaker.
        assertz(independent_memo(w(Key, L), R))
    ),
    R == true.

w_free(L, Static, Path) :-
    (   memberchk(L, Static)
    ->  true
    ;   cycle_literal(L)
    ->  fail
    ;   memberchk(L, Path)
    ->  fail
    ;   forall(( inst(_, K, L, Lits), K \== property ),
               ( K == w,
                 forall(member(P, Lits),
                        w_from_observations(P, Static, [L|Path])) ))
    ).

%   only_do_safe_blocks(+B, +H, +Ps, +Rank): a default instance with the
%   premises Ps and the consequent H, its premises holding, can be blocked
%   by a do_safe only: each possible literal that contradicts what H
%   derives by W rules is safe_implying/4 given Ps.

only_do_safe_blocks(B, H, Ps, Rank) :-
    forward_set(B, H, Rank, Fwd),
    \+ get_assoc(false, Fwd, _),
    forall(( gen_assoc(X, Fwd, _), complement(X, Bl), get_assoc(Bl, Rank, _) ),
           safe_implying(B, Bl, Ps, Rank)).

deriving_premises(B, L, Rank, Id, Ps) :-
    head_instance_id(B, L, Id),
    \+ state(B, Id, dead),
    B = bd(Arr, _, _, _, _, _, _, _, _),
    arg(Id, Arr, i(_, _, _, Ps, _)),
    forall(member(P, Ps), get_assoc(P, Rank, _)).

open_literals(Body, Head, Sure, Open) :-
    findall(A, ( member(lit(L), Body), \+ get_assoc(L, Sure, _),
                 atom_of(L, A) ), Open0),
    (   Open0 == [], Head \== false
    ->  atom_of(Head, H),
        Open = [H]
    ;   Open = Open0
    ).

%   brute_force(+Static, +Space, +Allowances, +Options, +Props, -Report):
%   every case of the space, each value of each slot on its own (the
%   numbers at the thresholds of the whole space and between them), the
%   cycle's literal only where the node adds it, each case evaluated once
%   for every property: no proof, no cone, no class.  The reference the
%   decision above is tested against, for small spaces.

brute_force(Static, Space, Allowances, Options, Props, Report) :-
    nb_getval(nmr_check_total, Total),
    option_value(Options, max_cases, 2000000, Max),
    option_value(Options, max_counterexamples, 3, MaxCx),
    (   Total > Max
    ->  format(atom(Why), "~D cases, above the bound of ~D (--max-cases)",
               [Total, Max]),
        findall(result(L, F, Ln, counts(Total, Total, 0, 0), undecided(Why)),
                member(p(L, F, Ln, _), Props), Report)
    ;   (   select(one(cycle, Cycle), Space, ObsSpace)
        ->  true
        ;   Cycle = [],
            ObsSpace = Space
        ),
        maplist(all_values, ObsSpace, ValueLists),
        findall(counts(0, 0, []), member(_, Props), Counts0),
        nb_setval(nmr_check_brute, Counts0),
        nb_setval(nmr_check_more, []),
        given_key(static, SK),
        forall(maplist(member, Values, ValueLists),
               ( exclude(==(absent), Values, Obs),
                 next_given_key(observed, OK),
                 forall(( member(C, [absent|Cycle]),
                          reachable(C, SK-Static, OK-Obs) ),
                        ( case_outcome(SK-Static, OK-Obs, C, Extra, Out),
                          nb_getval(nmr_check_brute, Cs0),
                          maplist([p(_, _, _, Kind), K0, K]>>(
                                      offending(Kind, Out, Allowances, Obs,
                                                Extra, Off),
                                      count_case(K0, Off, Obs, Extra, MaxCx,
                                                 K)),
                                  Props, Cs0, Cs),
                          nb_setval(nmr_check_brute, Cs) )) )),
        nb_getval(nmr_check_brute, Counts),
        nb_getval(nmr_check_more, U),
        maplist(brute_result(Total, U), Props, Counts, Report)
    ).

brute_result(Total, U, p(L, F, Ln, _), counts(E, V, Cxs0),
             result(L, F, Ln, counts(Total, Total, 0, E), Verdict)) :-
    reverse(Cxs0, Cxs),
    (   V > 0
    ->  Verdict = fails(V, Cxs)
    ;   U \== []
    ->  atomic_list_concat(U, '; ', Why),
        Verdict = undecided(Why)
    ;   Verdict = holds
    ).

all_values(one(_, Ls), [absent|Ls]).
all_values(any(_, L), [absent, L]).
all_values(number(Id, Form, Vars, Min, Max), [absent|Forms]) :-
    copy_term(Form-Vars, _-Vs),
    number_placeholders(Vs, Id, 1),
    maplist(component_points(Min, Max), Vs, Points),
    findall(Form1, ( copy_term(Form-Vars, Form1-Vs1),
                     maplist(member, Vs1, Points) ), Forms).

largest_slots(SlotValues, Text) :-
    findall(N-Id, ( member(Slot-Vs, SlotValues), length(Vs, N), N > 1,
                    slot_id(Slot, Id) ), Pairs),
    sort(1, @>=, Pairs, Sorted),
    (   length(Top, 6), append(Top, _, Sorted) -> true ; Top = Sorted ),
    findall(T, ( member(N-Id, Top), format(string(T), "~w ~w", [Id, N]) ),
            Ts),
    atomic_list_concat(Ts, ', ', Text).

option_value(Options, Name, Default, Value) :-
    Opt =.. [Name, V],
    (   memberchk(Opt, Options)
    ->  Value = V
    ;   Value = Default
    ).

space_size(Space, Total) :-
    foldl([Slot, T0, T]>>( slot_count(Slot, N), T is T0 * N ), Space, 1,
          Total).

slot_count(one(_, Ls), N) :- length(Ls, N0), N is N0 + 1.
slot_count(any(_, _), 2).
slot_count(number(Id, Form, Vars, Min, Max), N) :-
    % absent, or each component at one of its points (with thresholds
    % found over the whole space).
    copy_term(Form-Vars, _-Vs),
    number_placeholders(Vs, Id, 1),
    maplist(component_points(Min, Max), Vs, Points),
    foldl([Ps, A0, A]>>( length(Ps, K), A is A0 * K ), Points, 1, M),
    N is M + 1.

product_of(Lists, N) :-
    foldl(times_length, Lists, 1, N).

times_length(L, A0, A) :-
    length(L, K),
    A is A0 * K.

absent_only(_-[absent]).

%   --- proof without evaluation: the W rules entail the property --------

%   entailed(+Rules, +Static, +Space, +Kind): the head follows from the body (its
%   variables taken as fresh constants) and the static facts by the W
%   rules alone, or the body is inconsistent under them.  Every extension
%   is closed under the W rules, so the property holds in every case where
%   its body holds (and a case without an extension has nothing to check).

entailed(Rules, Static, Space, user(Body0, Head0)) :-
    copy_term(Body0-Head0, Body-Head),
    numbervars(Body-Head, 0, End),
    include([X]>>(X = lit(_)), Body, Lits0),
    maplist([lit(L), L]>>true, Lits0, Lits1),
    include([X]>>(X = cmp(_)), Body, Given),
    foldl(default_support(Rules, Space), Lits1, Lits1-End, Lits-_),
    findall(F, member(r(w, _, _, _, [], F), Rules), Facts),
    append([Static, Facts, Lits], Start),
    w_closure(Rules, Given, Start, Closure),
    (   Head == false
    ->  inconsistent_set(Closure)
    ;   memberchk(Head, Closure)
    ;   inconsistent_set(Closure)
    ),
    !.

inconsistent_set(Set) :-
    (   memberchk(false, Set)
    ;   member(L, Set), L \= ~(_), memberchk(~L, Set)
    ),
    !.

%   default_support(+Rules, +Space, +L, +Lits0-N0, -Lits-N): when the
%   body literal L is no observation and only one rule concludes it, a
%   default, that default's prerequisite holds too (its new variables
%   frozen from N0 on): it is added.

default_support(Rules, Space, L, Lits0-N0, Lits-N) :-
    (   \+ ( member(Slot, Space), slot_literal(Slot, S), \+ S \= L ),
        findall(R, ( member(R, Rules), R = r(_, _, _, _, _, H0),
                     \+ H0 \= L ), [r(default, _, _, _, Pre0, H1)]),
        copy_term(Pre0-H1, Pre-H),
        H = L,
        findall(P, member(lit(P), Pre), Ps),
        Ps \== []
    ->  numbervars(Ps, N0, N),
        append(Lits0, Ps, Lits)
    ;   Lits = Lits0,
        N = N0
    ).

slot_literal(one(_, Ls), L) :- member(L, Ls).
slot_literal(any(_, L), L).
slot_literal(number(_, L, _, _, _), L).

%   w_closure(+Rules, +Given, +Set0, -Set): Set0 closed under the W rules;
%   a comparison of frozen variables holds only when it is one of Given
%   (the property's own).

w_closure(Rules, Given, Set0, Set) :-
    findall(H, ( member(r(w, _, _, _, Body, H), Rules),
                 Body \== [],
                 w_body_holds(Body, Given, Set0),
                 \+ memberchk(H, Set0) ), New0),
    sort(New0, New),
    (   New == []
    ->  Set = Set0
    ;   append(Set0, New, Set1),
        w_closure(Rules, Given, Set1, Set)
    ).

w_body_holds(Body, Given, Set) :-
    partition([X]>>(X = lit(_)), Body, Lits, Cmps),
    maplist([lit(L)]>>member(L, Set), Lits),
    maplist([cmp(G)]>>(   has_frozen(G)
                      ->  member(cmp(G1), Given), G1 == G
                      ;   catch(G, _, fail)
                      ), Cmps).

has_frozen(T) :-
    sub_term(S, T), compound(S), S = '$VAR'(_), !.

%   --- pruning: what the property's premises require ---------------------

%   required(L, Req): every derivation of the possible literal L uses each
%   slot literal of Req (the greatest fixpoint of Req(L) = the
%   intersection, over the instances deriving L, of the union of the Req
%   of their premises; a slot literal requires itself).

:- dynamic req/2.

required_literals(Kind, Required) :-
    premises(Kind, Alternatives),
    (   Alternatives == []
    ->  Required = []
    ;   maplist(requirement_of_set, Alternatives, Reqs),
        intersect_all(Reqs, Required)
    ).

premises(user(Body, _), Alts) :-
    findall(Lits, ( possible_body(Body),
                    findall(L, member(lit(L), Body), Lits) ), Alts0),
    sort(Alts0, Alts).
premises(at_most_one, []).
premises(do_safe_pair(_, _), []).
premises(fallback(C), [[decision_failure(C)]]).
premises(fallback, Alts) :-
    findall([decision_failure(C)], poss(decision_failure(C)), Alts).
premises(consistency, []).

requirement_of_set(Lits, Req) :-
    foldl([L, R0, R]>>( ( req(L, RL) -> true ; RL = [] ),
                        ord_union(R0, RL, R) ), Lits, [], Req).

intersect_all([R|Rs], Req) :-
    foldl([X, A0, A]>>ord_intersection(A0, X, A), Rs, R, Req).

compute_requirements :-
    retractall(req(_, _)),
    forall(seed_literal(L), assertz(req(L, [L]))),
    requirement_pass.

seed_literal(L) :-
    nb_getval(nmr_check_seeds, Seeds),
    member(L, Seeds).

requirement_pass :-
    findall(L-R, ( poss(L), \+ seed_literal(L), literal_requirement(L, R) ),
            Pairs),
    (   forall(member(L-R, Pairs), ( req(L, R) ))
    ->  true
    ;   forall(member(L-R, Pairs),
               ( retractall(req(L, _)), assertz(req(L, R)) )),
        requirement_pass
    ).

literal_requirement(L, Req) :-
    findall(R, ( inst(_, _, L, Lits),
                 premise_requirement(Lits, R) ), Rs),
    (   Rs == []
    ->  Req = []            % a static fact, or a default of no premise
    ;   intersect_all(Rs, Req)
    ).

premise_requirement(Lits, Req) :-
    foldl([P, R0, R]>>( (   req(P, RP)
                        ->  ord_union(R0, RP, R)
                        ;   seed_literal(P)
                        ->  ord_union(R0, [P], R)
                        ;   R = R0      % not yet known: the top, kept open
                        ) ), Lits, [], Req).

%   required_slot(+Required, +Cone, +PA, +Slot, +Values0, -Values): the
%   values of the slot that the required literals leave.

required_slot(Required, Cone, PA, one(Id, Ls), Values0, Values) :-
    include([L]>>memberchk(L, Ls), Required, Mine),
    (   Mine == []
    ->  Values = Values0
    ;   Mine = [L]
    ->  (   member(V, Values0), V \== absent,
            signature(Cone, PA, V, Sig), signature(Cone, PA, L, Sig)
        ->  Values = [V]
        ;   Values = [L]
        ),
        Id = Id
    ;   Values = []             % two values of one slot: no case
    ).
required_slot(Required, _, _, any(_, L), Values0, Values) :-
    (   memberchk(L, Required)
    ->  Values = [L]
    ;   Values = Values0
    ).
required_slot(Required, _, _, number(_, Form, _, _, _), Values0, Values) :-
    (   member(R, Required), subsumes_term(Form, R)
    ->  exclude(==(absent), Values0, Values)
    ;   Values = Values0
    ).

slot_id(one(Id, _), Id).
slot_id(any(Id, _), Id).
slot_id(number(Id, _, _, _, _), Id).

%   --- evaluation --------------------------------------------------------

%   reachable(+Cycle, +Static, +Observed): the cycle adds a literal only
%   when the extension without it orders no do_safe (a do_safe is executed
%   at once, without planning); decision_failure(inconsistent_observations)
%   replaces the observations by none.

reachable(absent, _, _) :- !.
reachable(decision_failure(inconsistent_observations), _, _-Obs) :-
    !,
    Obs == [].
reachable(_, Static, Observed) :-
    orders_no_do_safe(Static, Observed).

orders_no_do_safe(Static, Observed) :-
    closure_state(Static, Observed, [], R),
    (   R = ok(S0)
    ->  priority_extension(S0, S),
        state_literals(S, Lits),
        release(S),
        \+ memberchk(do_safe(_), Lits)
    ;   release(R),
        fail
    ).

evaluate_case(Static, OK-Obs, Cycle, Kind, Allowances, MaxCx) :-
    case_outcome(Static, OK-Obs, Cycle, Extra, Outcome),
    offending(Kind, Outcome, Allowances, Obs, Extra, Offending),
    nb_getval(nmr_check_counts, Counts0),
    count_case(Counts0, Offending, Obs, Extra, MaxCx, Counts),
    nb_setval(nmr_check_counts, Counts).

%   case_outcome(+Static, +Observed, +Cycle, -Extra, -Outcome): Outcome is
%   ext(LitSets), the literals of the extensions considered, or
%   conflict(L, CL) when Cl(W_obs) is inconsistent.

case_outcome(Static, OK-Obs, Cycle, Extra, Outcome) :-
    (   Cycle == absent
    ->  Extra = []
    ;   Extra = [Cycle]
    ),
    closure_state(Static, OK-Obs, Extra, R),
    (   R = ok(S0)
    ->  case_extensions(S0, LitSets),
        Outcome = ext(LitSets)
    ;   release(R),
        R = conflict(L, _, CL, _, _),
        Outcome = conflict(L, CL)
    ).

offending(Kind, ext(LitSets), _, _, _, Offending) :-
    foldl([Lits, O0, O]>>( violations(Kind, Lits, O1),
                           append(O0, O1, O) ), LitSets, [], Offending0),
    sort(Offending0, Offending).
offending(Kind, conflict(L, CL), Allowances, Obs, Extra, Offending) :-
    (   Kind == consistency,
        \+ allowed_inconsistency(Allowances, Obs, Extra)
    ->  ( CL == none -> Offending = [[L]] ; Offending = [[L, CL]] )
    ;   Offending = []
    ).

count_case(counts(E0, V0, C0), Offending, Obs, Extra, MaxCx,
           counts(E, V, C)) :-
    E is E0 + 1,
    length(Offending, NV),
    V is V0 + NV,
    (   Offending = [First|_], length(C0, NC), NC < MaxCx
    ->  C = [cx(Obs, Extra, First)|C0]
    ;   C = C0
    ).

%   case_extensions(+S0, -LitSets): the literals of the priority extension
%   of Cl(W_obs) = S0, or of each of its extensions with the option
%   all_extensions(true).  A case with more than max_extensions/1
%   extensions leaves the property undecided.

case_extensions(S0, LitSets) :-
    (   nb_getval(nmr_check_all_extensions, true)
    ->  max_extensions(Max),
        all_extensions(S0, Max, found(States, More)),
        maplist(state_literals, States, LitSets),
        release(S0),
        (   More == true
        ->  nb_getval(nmr_check_more, U0),
            format(atom(W), "a case has more than ~D extensions", [Max]),
            (   memberchk(W, U0)
            ->  true
            ;   nb_setval(nmr_check_more, [W|U0])
            )
        ;   true
        )
    ;   priority_extension(S0, S),
        state_literals(S, Lits),
        release(S),
        LitSets = [Lits]
    ).

max_extensions(1000).

allowed_inconsistency(Allowances, Obs, Extra) :-
    static_literals(Static),
    append([Static, Obs, Extra], Given),
    member(Body, Allowances),
    body_holds(Body, Given), !.

%   violations(+Kind, +Extension, -Offending): a list with, for each
%   violation, the literals that show it.

violations(user(Body, Head), Lits, Offending) :-
    findall(Shown, ( body_holds(Body, Lits),
                     \+ ( Head \== false, memberchk(Head, Lits) ),
                     findall(L, member(lit(L), Body), Shown) ),
            Offending0),
    sort(Offending0, Offending).
violations(at_most_one, Lits, Offending) :-
    findall(do_safe(A), member(do_safe(A), Lits), Safe),
    (   Safe = [_, _|_]
    ->  Offending = [Safe]
    ;   Offending = []
    ).
violations(do_safe_pair(X, Y), Lits, Offending) :-
    (   memberchk(X, Lits), memberchk(Y, Lits)
    ->  findall(do_safe(A), member(do_safe(A), Lits), Safe),
        Offending = [Safe]
    ;   Offending = []
    ).
violations(fallback(C), Lits, Offending) :-
    (   memberchk(decision_failure(C), Lits),
        \+ member(do_safe(_), Lits)
    ->  Offending = [[decision_failure(C)]]
    ;   Offending = []
    ).
violations(fallback, Lits, Offending) :-
    (   member(decision_failure(C), Lits),
        \+ member(do_safe(_), Lits)
    ->  Offending = [[decision_failure(C)]]
    ;   Offending = []
    ).
violations(consistency, _, []).

body_holds(Body, Lits) :-
    partition(is_lit, Body, Ls, Cs),
    body_lits_hold(Ls, Lits),
    cmps_hold(Cs).

is_lit(lit(_)).

cmps_hold([]).
cmps_hold([cmp(G)|Cs]) :-
    catch(G, _, fail),
    cmps_hold(Cs).

body_lits_hold([], _).
body_lits_hold([lit(L)|Ls], Lits) :-
    member(L, Lits),
    body_lits_hold(Ls, Lits).
