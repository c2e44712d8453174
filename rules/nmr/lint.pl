:- module(nmr_lint,
          [ lint_theory/3
          ]).

/** <module> Static checks of a theory for its designers (nmr_lint)

lint_theory/3 reads rule files with the loader's reader (read_theory/3:
the same checks as a load, the theory in force untouched) and reports
what loads but is almost certainly wrong: a body literal that nothing
produces, a resource state, skill, datum, status or cause that the
skill-layer contract does not have, a conclusion nobody reads, a default
that can never apply or is always blocked, a goal that is not a predicate
of the planning domain, and two do_safe conclusions for different actions
with no precedence between them.

The vocabulary comes from the caller (the contract and the domain, read
in C++) as a list of ground terms:

  - produced(Name, Arity): the observations, mission facts and the
    literals the cycle adds;
  - output(Name, Arity): what the cycle reads from the extension;
  - resource(Name, Waypoints): a resource, Waypoints `true` when it also
    takes every waypoint name; state(Resource, State): one of its states;
  - datum(Name, Size), skill(Name, Arity), status(S), cause(C);
  - domain_predicate(Name, Arity): a predicate of the PDDL domain;
  - contract, domain: a contract (a domain) was given; without them the
    checks that need it are not made.

A finding a designer has judged harmless is allowed by a comment read with
its rule (the comment lines before it): `nmr_lint: allow(Check) reason`.
It is then reported with severity `allowed` and that reason.
*/

:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(pairs)).
:- use_module(syntax).
:- use_module(loader).

%!  lint_theory(+Files:list, +Vocabulary:list, -Findings:list) is det.
%
%   Findings is a list of finding(Severity, Check, File, Line, Label,
%   Message) in file and line order, Severity one of error, warning,
%   allowed.  Throws nmr_error(Code, Message) when a file does not load.

lint_theory(Files, Vocabulary, Findings) :-
    read_theory(Files, Rules0, Notes),
    maplist(rule_term, Rules0, Rules),
    findall(F, lint_finding(Rules, Vocabulary, F), Raw),
    maplist(apply_allowance(Notes), Raw, Allowed),
    sort(0, @=<, Allowed, Sorted0),
    maplist(drop_order, Sorted0, Findings).

rule_term(rule(Kind, Label, File, Line, Body, Head),
          r(Kind, Label, File, Line, Body, Head)).

% A raw finding: f(File, Line, Label, Severity, Check, Message, AlsoAt),
% AlsoAt a list of other labels whose comments may allow it.
drop_order(f(File, Line, Label, Severity, Check, Message, _),
           finding(Severity, Check, File, Line, Label, Message)).

apply_allowance(Notes, f(File, Line, Label, Severity, Check, Message, Also),
                f(File, Line, Label, Severity1, Check, Message1, Also)) :-
    (   member(L, [Label|Also]),
        memberchk(note(L, Comments), Notes),
        member(Comment, Comments),
        allowance(Comment, Check, Reason)
    ->  Severity1 = allowed,
        format(string(Message1), "~w (allowed at ~w: ~w)",
               [Message, L, Reason])
    ;   Severity1 = Severity,
        Message1 = Message
    ).

%   allowance(+Comment, +Check, -Reason): Comment allows Check; Reason is
%   the text after it, to the end of the comment's paragraph (the comment
%   lines that follow, up to an empty one).

allowance(Comment, Check, Reason) :-
    format(string(Key), "nmr_lint: allow(~w)", [Check]),
    sub_string(Comment, Before, Len, _, Key),
    Start is Before + Len,
    sub_string(Comment, Start, _, 0, Rest),
    split_string(Rest, "\n", "", Lines),
    maplist([L, T]>>split_string(L, "", " \t%", [T]), Lines, Texts),
    (   append(Paragraph, ["" |_], Texts)
    ->  true
    ;   Paragraph = Texts
    ),
    exclude(==(""), Paragraph, Words),
    (   Words == []
    ->  Reason = "no reason given"
    ;   atomic_list_concat(Words, ' ', Reason)
    ).

%   lint_finding(+Rules, +Vocabulary, -Finding) is nondet.

lint_finding(Rules, Vocab, F) :-
    memberchk(contract, Vocab),
    unproducible(Rules, Vocab, F).
lint_finding(Rules, Vocab, F) :-
    memberchk(contract, Vocab),
    member(R, Rules),
    rule_literal(R, L),
    vocabulary_error(L, Vocab, Check, Why),
    R = r(_, Label, File, Line, _, _),
    literal_text(L, Text),
    format(string(Msg), "~w: ~w", [Text, Why]),
    F = f(File, Line, Label, error, Check, Msg, []).
lint_finding(Rules, Vocab, F) :-
    unread(Rules, Vocab, F).
lint_finding(Rules, Vocab, F) :-
    memberchk(contract, Vocab),
    never_applies(Rules, Vocab, F).
lint_finding(Rules, _, F) :-
    always_blocked(Rules, F).
lint_finding(Rules, _, F) :-
    do_safe_conflict(Rules, F).

rule_literal(r(_, _, _, _, Body, _), L) :-
    member(lit(L), Body).
rule_literal(r(_, _, _, _, _, Head), Head) :-
    Head \== false.

positive(~(A), A) :- !.
positive(A, A).

%   --- nothing produces a body literal ---------------------------------

produced_key(Rules, Vocab, Key) :-
    (   member(r(_, _, _, _, _, H), Rules),
        H \== false,
        literal_key(H, Key)
    ;   member(produced(N, A), Vocab),
        Key = p(N, A)
    ).

unproducible(Rules, Vocab, f(File, Line, Label, error, unproducible, Msg, [])) :-
    findall(K, produced_key(Rules, Vocab, K), Ks0),
    sort(Ks0, Ks),
    member(r(_, Label, File, Line, Body, _), Rules),
    member(lit(L), Body),
    literal_key(L, Key),
    \+ memberchk(Key, Ks),
    key_text(Key, KeyText),
    literal_text(L, Text),
    format(string(Msg),
           "body literal ~w: nothing produces ~w (no rule head, no contract literal, no mission fact)",
           [Text, KeyText]).

key_text(p(N, A), Text) :- format(string(Text), "~w/~w", [N, A]).
key_text(n(N, A), Text) :- format(string(Text), "~~~w/~w", [N, A]).

%   --- the contract's vocabulary ---------------------------------------

vocabulary_error(L0, Vocab, Check, Why) :-
    positive(L0, L),
    vocabulary_error_(L, Vocab, Check, Why).

vocabulary_error_(L, Vocab, Check, Why) :-
    ( L = resource(R, S) ; L = was(R, S) ),
    resource_error(R, S, Vocab, Check, Why).
vocabulary_error_(L, Vocab, unknown_datum, Why) :-
    L =.. [data, D|Values],
    Values \== [],
    nonvar(D),
    length(Values, Size),
    \+ memberchk(datum(D, Size), Vocab),
    findall(N/S, member(datum(N, S), Vocab), Data),
    format(string(Why),
           "~q is not a datum of ~w number(s) in the contract (data: ~w)",
           [D, Size, Data]).
vocabulary_error_(skill(_, St), Vocab, unknown_status, Why) :-
    nonvar(St),
    \+ memberchk(status(St), Vocab),
    findall(S, member(status(S), Vocab), Ss),
    atomic_list_concat(Ss, ', ', List),
    format(string(Why), "~q is not a skill status (statuses: ~w)", [St, List]).
vocabulary_error_(L, Vocab, Check, Why) :-
    skill_argument(L, A, Check),
    nonvar(A),
    functor(A, N, Ar),
    \+ memberchk(skill(N, Ar), Vocab),
    findall(S/SA, member(skill(S, SA), Vocab), Skills),
    format(string(Why), "~w/~w is not a skill of the contract (skills: ~w)",
           [N, Ar, Skills]).
vocabulary_error_(decision_failure(C), Vocab, unknown_cause, Why) :-
    nonvar(C),
    \+ memberchk(cause(C), Vocab),
    findall(X, member(cause(X), Vocab), Cs),
    atomic_list_concat(Cs, ', ', List),
    format(string(Why), "~q is not a decision_failure cause (causes: ~w)",
           [C, List]).
vocabulary_error_(goal(X), Vocab, goal_not_in_domain, Why) :-
    memberchk(domain, Vocab),
    nonvar(X),
    positive(X, P),
    functor(P, N, Ar),
    \+ memberchk(domain_predicate(N, Ar), Vocab),
    format(string(Why),
           "~w/~w is not a predicate of the planning domain: the planner cannot pursue it",
           [N, Ar]).

skill_argument(skill(A, _), A, unknown_skill).
skill_argument(succeeded(A), A, unknown_skill).
skill_argument(failed(A), A, unknown_skill).
skill_argument(next_action(A), A, not_a_skill).
skill_argument(do_safe(A), A, not_a_skill).

resource_error(R, _, Vocab, unknown_resource, Why) :-
    nonvar(R),
    \+ memberchk(resource(R, _), Vocab),
    findall(X, member(resource(X, _), Vocab), Rs),
    atomic_list_concat(Rs, ', ', List),
    format(string(Why), "~q is not a resource of the contract (resources: ~w)",
           [R, List]).
resource_error(R, S, Vocab, unknown_state, Why) :-
    nonvar(R), nonvar(S),
    memberchk(resource(R, false), Vocab),
    \+ memberchk(state(R, S), Vocab),
    findall(X, member(state(R, X), Vocab), Ss),
    atomic_list_concat(Ss, ', ', List),
    format(string(Why), "~q has no state ~q (states: ~w)", [R, S, List]).
resource_error(R, S, Vocab, unknown_state, Why) :-
    var(R), nonvar(S),
    \+ memberchk(state(_, S), Vocab),
    \+ memberchk(resource(_, true), Vocab),
    format(string(Why), "no resource of the contract has the state ~q", [S]).

%   --- a conclusion nobody reads ---------------------------------------

unread(Rules, Vocab, f(File, Line, Label, warning, unread, Msg, [])) :-
    findall(N/A, ( member(r(_, _, _, _, Body, _), Rules),
                   member(lit(L), Body),
                   positive(L, P),
                   functor(P, N, A) ), Read0),
    sort(Read0, Read),
    findall(N/A-(Label0-File0:Line0),
            ( member(r(_, Label0, File0, Line0, _, H), Rules),
              H \== false,
              positive(H, P),
              functor(P, N, A) ), Heads0),
    % A conclusion that a default concludes too (of either sign) can
    % block it or be blocked by it: the defaults read it.
    findall(N/A, ( member(r(default, _, _, _, _, C), Rules),
                   positive(C, P),
                   functor(P, N, A) ), Both),
    keysort(Heads0, Heads),
    group_pairs_by_key(Heads, Grouped),
    member(N/A-[Label-File:Line|_], Grouped),
    \+ memberchk(N/A, Read),
    \+ memberchk(N/A, Both),
    \+ memberchk(output(N, A), Vocab),
    \+ memberchk(domain_predicate(N, A), Vocab),
    format(string(Msg),
           "conclusion ~w/~w is never read: no rule body mentions it, and it is neither an output of the cycle nor a predicate of the domain",
           [N, A]).

%   --- a default that can never apply, or is always blocked -----------

never_applies(Rules, Vocab, f(File, Line, Label, warning, never_applies, Msg, [])) :-
    findall(K, produced_key(Rules, Vocab, K), Ks0),
    sort(Ks0, Ks),
    member(r(default, Label, File, Line, Body, _), Rules),
    never_holds(Body, Ks, Why),
    format(string(Msg), "default ~w can never apply: its prerequisite ~w",
           [Label, Why]).

never_holds(Body, Ks, Why) :-
    member(lit(L), Body),
    literal_key(L, Key),
    \+ memberchk(Key, Ks),
    !,
    literal_text(L, Text),
    format(string(Why), "needs ~w, which nothing produces", [Text]).
never_holds(Body, _, Why) :-
    member(lit(L), Body),
    complement(L, C),
    member(lit(C1), Body),
    C1 == C,
    !,
    literal_text(L, Text),
    format(string(Why), "needs both ~w and its complement", [Text]).
never_holds(Body, _, Why) :-
    member(cmp(G), Body),
    ground(G),
    \+ catch(G, _, fail),
    !,
    format(string(Why), "holds the comparison ~q, which is false", [G]).

always_blocked(Rules, f(File, Line, Label, warning, always_blocked, Msg, [W])) :-
    member(r(default, Label, File, Line, Pre, Cons), Rules),
    member(r(w, W, WFile, WLine, WBody, WHead), Rules),
    WHead \== false,
    \+ \+ blocks_always(Pre-Cons, WBody-WHead),
    format(string(Msg),
           "default ~w is always blocked: W rule ~w (~w:~w) derives the complement of its consequent from the same or a weaker body",
           [Label, W, WFile, WLine]).

%   The W rule's instance under some substitution of its own variables
%   concludes the complement of the default's consequent from a part of
%   the default's prerequisite (the default's variables held fixed).

blocks_always(Default, WRule) :-
    copy_term(Default, Pre-Cons),
    copy_term(WRule, WBody-WHead),
    numbervars(Pre-Cons, 0, End),
    complement(Cons, Complement),
    WHead = Complement,
    maplist(weaker_item(Pre), WBody),
    numbervars(WBody, End, _).

weaker_item(Pre, lit(L)) :-
    member(lit(L), Pre).
weaker_item(Pre, cmp(G)) :-
    (   member(cmp(G1), Pre), G1 =@= G
    ->  true
    ;   ground(G),
        G \= (_ is _),
        catch(G, _, fail)
    ).

%   --- two do_safe orders that can hold together -----------------------

do_safe_conflict(Rules, f(File, Line, Label, warning, do_safe_conflict, Msg,
                          [Label1])) :-
    append(_, [r(_, Label1, File1, Line1, Body1, do_safe(A1))|Later], Rules),
    member(r(_, Label, File, Line, Body, do_safe(A)), Later),
    \+ \+ different_actions(A1, A),
    \+ exclusive(Body1, Body),
    \+ precedence(Rules, A1, A),
    \+ precedence(Rules, A, A1),
    copy_term(A1-A, T1-T),
    numbervars(T1-T, 0, _),
    format(string(Msg),
           "do_safe(~W) and do_safe(~W) of ~w (~w:~w) can hold together: no rule derives ~~do_safe of one from the other (no precedence)",
           [T, [numbervars(true), quoted(true)], T1,
            [numbervars(true), quoted(true)], Label1, File1, Line1]).

different_actions(A1, A2) :-
    copy_term(A1, B1),
    copy_term(A2, B2),
    B1 \= B2.

%   Two bodies that cannot hold together: a ground literal in one, its
%   complement in the other, or two states of one resource.

exclusive(B1, B2) :-
    member(lit(L1), B1), ground(L1),
    member(lit(L2), B2), ground(L2),
    (   complement(L1, L2)
    ->  true
    ;   L1 = resource(R, S1), L2 = resource(R, S2), S1 \== S2
    ),
    !.

%   A W rule derives ~do_safe(Y) from do_safe(X) with X the first action
%   and Y the second, the rest of its body holding by the theory's facts
%   (W rules with an empty body).

precedence(Rules, A1, A2) :-
    member(r(w, _, _, _, Body, ~(do_safe(Y))), Rules),
    select(lit(do_safe(X)), Body, Rest),
    \+ \+ ( copy_term(A1-A2, X-Y),
            maplist(holds_by_facts(Rules), Rest) ).

holds_by_facts(Rules, lit(L)) :-
    member(r(w, _, _, _, [], L), Rules).
holds_by_facts(_, cmp(G)) :-
    (   ground(G)
    ->  catch(G, _, fail)
    ;   true
    ).
