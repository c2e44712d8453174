:- module(nmr_engine,
          [ api_load/2,
            api_set_static_facts/2,
            api_set_observations/2,
            api_extension/4,
            api_all_extensions/4,
            api_explain/3,
            api_set_stack_limit/1,
            api_lint/3,
            api_check/5
          ]).

/** <module> The interface the C++ Engine calls

Every api_* predicate is det, never throws, and answers ok(...) or
error(Code, Message), Code one of syntax, semantic, io, invalid_argument,
resource, prolog.  Computations run under call_with_inference_limit/3 and
report the logical inferences they took.  Literals cross the interface as
text written by nmr_syntax (strings from literal_text/2; atoms, which the
text cache hands out without copying, from literal_texts/2 and
literal_atom/2 in extensions).
*/

:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(syntax).
:- use_module(loader).
:- use_module(extension).
:- use_module(lint).
:- use_module(check).
:- use_module(engine_state).

%   The static facts and the observations in force are kept by
%   nmr_engine_state (given/3, set_given/3), with keys numbering their
%   versions (given_key/2): the store keeps their closure (nmr_extension,
%   closure_state/4) while the key stays the same.

%!  api_load(+Files:list, -Reply) is det.
%
%   Reply is ok(info(Files, Defaults, WRules, Hash)) or error(Code, Msg).

api_load(Files0, Reply) :-
    maplist([F, A]>>atom_string(A, F), Files0, Files),
    guarded(load_theory(Files, Info), Info, Reply).

%!  api_set_static_facts(+Texts:list, -Reply) is det.
%
%   Replaces the static facts (the part of W_obs that stays from one
%   decision cycle to the next) with the literals written in Texts.
%   Reply is ok(N) or error(Code, Msg); on error they are unchanged.

api_set_static_facts(Texts, Reply) :-
    replace_given(static, Texts, Reply).

%!  api_set_observations(+Texts:list, -Reply) is det.
%
%   Replaces the observations (the rest of W_obs) with the literals
%   written in Texts.  Reply is ok(N) or error(Code, Msg); on error they
%   are unchanged.  The same texts as last time change nothing and are not
%   parsed again.

api_set_observations(Texts, Reply) :-
    replace_given(observed, Texts, Reply).

%!  replace_given(+Which, +Texts:list, -Reply) is det.
%
%   api_set_static_facts/2 (Which = static) and api_set_observations/2
%   (Which = observed).

replace_given(Which, Texts, Reply) :-
    (   given(Which, Texts0, _),
        Texts0 == Texts
    ->  length(Texts, N),
        Reply = ok(N)
    ;   catch(( maplist(observation_literal, Texts, Lits),
                set_given(Which, Texts, Lits),
                length(Lits, N),
                Reply = ok(N)
              ), E, given_error(E, Texts, Reply))
    ).

%!  given_error(+Error, +Texts:list, -Reply) is det.
%
%   A resource error is that of the literals as a whole, not of one of
%   them.

given_error(error(resource_error(What), _), Texts, error(resource, Msg)) :-
    !,
    length(Texts, N),
    current_prolog_flag(stack_limit, Limit),
    format(string(Msg), "Prolog ran out of a resource (~w) on ~D literals (stack limit ~D bytes): too many at once", [What, N, Limit]).
given_error(E, _, Reply) :-
    error_reply(E, Reply).

%!  observation_literal(+Text, -Literal) is det.
%
%   parse_literal/2, remembering the texts seen lately (observations
%   change little from one cycle to the next).

observation_literal(Text, Literal) :-
    atom_string(Key, Text),
    (   parsed_literal(Key, Literal0)
    ->  Literal = Literal0
    ;   parse_literal(Text, Literal),
        remember_parsed(Key, Literal)
    ).

%!  remember_parsed(+Key:atom, +Literal) is det.
%
%   A literal with a number in it (a datum's value: a position, a battery
%   level) seldom comes back, and one such text a cycle filled the cache
%   with entries of about 1 kB each (25 MB over the first 20,000, one long
%   run's growth): it is not remembered.  What is remembered is the
%   vocabulary of resource states, skills and goals, a few hundred texts;
%   past max_parsed/1 (2,000) the cache starts afresh.

remember_parsed(_, Literal) :-
    sub_term(X, Literal),
    number(X),
    !.
remember_parsed(Key, Literal) :-
    max_parsed(Max),
    remember_parsed_literal(Key, Literal, Max).

%!  max_parsed(-Max) is det.
%
%   The most observation texts remembered parsed.

max_parsed(2000).

%!  closure(+ExtraTexts:list, -Result) is det.
%
%   closure_state/4 of the static facts, the observations and the
%   literals of ExtraTexts.

closure(ExtraTexts, Result) :-
    given(static, _, Static),
    given_key(static, SK),
    given(observed, _, Observed),
    given_key(observed, OK),
    maplist(observation_literal, ExtraTexts, Extra),
    closure_state(SK-Static, OK-Observed, Extra, Result).

%!  api_extension(+ExtraTexts:list, +StaticSerial, +InferenceLimit,
%!                -Reply) is det.
%
%   The extension of W_obs and the literals of ExtraTexts (W_obs stays
%   as it is).  Reply is ok(Result, Inferences) with Result
%   with(Static, extension(Literals, Applied, Blocked)) or
%   with(Static, inconsistent(Pos, Neg)), or error(Code, Msg).  Literals
%   are those beyond the static level; Static is `same` when the static
%   level is the one numbered StaticSerial, else static(Serial, Literals)
%   (see static_reply/2).

api_extension(ExtraTexts, Serial, Limit, Reply) :-
    measured(Limit, extension_reply(ExtraTexts, Serial, Result), Result,
             Reply).

%!  extension_reply(+ExtraTexts:list, +StaticSerial, -Result) is det.
%
%   The Result of api_extension/4, before it is measured.

extension_reply(ExtraTexts, Serial, with(Static, Result)) :-
    closure(ExtraTexts, R),
    (   R = ok(S0)
    ->  priority_extension(S0, S),
        extension_term(S, Result),
        release(S)
    ;   conflict_term(R, Result),
        release(R)
    ),
    static_reply(Serial, Static).

%!  static_reply(+Serial, -Static).
%
%   `same` when the static level in force is numbered Serial, else
%   static(Serial1, Texts) with its number and its literals, in derivation
%   order, which every extension begins with.

static_reply(Serial, Static) :-
    static_part(Serial, Part),
    (   Part = static(Serial1, Lits)
    ->  literal_texts(Lits, Texts),
        Static = static(Serial1, Texts)
    ;   Static = same
    ).

%!  api_all_extensions(+Max, +StaticSerial, +InferenceLimit, -Reply) is det.
%
%   Reply is ok(with(Static, all(Extensions, More)), Inferences),
%   ok(with(Static, Inconsistent), Inferences) or error(Code, Msg).

api_all_extensions(Max, _, _, error(invalid_argument, Msg)) :-
    \+ (integer(Max), Max >= 1),
    !,
    format(string(Msg), "the bound on the number of extensions must be at least 1, not ~w", [Max]).
api_all_extensions(Max, Serial, Limit, Reply) :-
    measured(Limit, all_reply(Max, Serial, Result), Result, Reply).

%!  all_reply(+Max, +StaticSerial, -Result) is det.
%
%   The Result of api_all_extensions/4, before it is measured.

all_reply(Max, Serial, with(Static, Result)) :-
    closure([], R),
    (   R = ok(S0)
    ->  all_extensions(S0, Max, found(States, More)),
        maplist(extension_term, States, Terms),
        Result = all(Terms, More),
        release(S0)
    ;   conflict_term(R, Result),
        release(R)
    ),
    static_reply(Serial, Static).

%!  api_explain(+Text, +InferenceLimit, -Reply) is det.
%
%   Reply is ok(Derivation, Inferences) for a literal of the priority
%   extension, error(invalid_argument, Msg) when it is not in it.

api_explain(Text, Limit, Reply) :-
    measured(Limit, explain_reply(Text, Result), Result, Reply).

%!  explain_reply(+Text, -Result) is det.
%
%   The Result of api_explain/3, before it is measured; throws
%   nmr_error(invalid_argument, Msg) when Text is not in the priority
%   extension or W_obs is inconsistent.

explain_reply(Text, Result) :-
    parse_literal(Text, L),
    closure([], R),
    (   R = ok(S0)
    ->  priority_extension(S0, S),
        (   derivation(L, D)
        ->  release(S),
            derivation_term(D, Result)
        ;   release(S),
            format(string(Msg), "~w is not in the extension", [Text]),
            throw(nmr_error(invalid_argument, Msg))
        )
    ;   release(R),
        throw(nmr_error(invalid_argument,
                        "the observations are inconsistent: there is no extension"))
    ).

%!  api_lint(+Files:list, +VocabularyTexts:list, -Reply) is det.
%
%   Reply is ok(Findings) with the findings of lint_theory/3 (nmr_lint)
%   for the rule files Files and the vocabulary written in
%   VocabularyTexts (ground terms), or error(Code, Msg) when a file does
%   not load or a vocabulary term does not parse.  The theory in force is
%   left as it is.

api_lint(Files0, Texts, Reply) :-
    maplist([F, A]>>atom_string(A, F), Files0, Files),
    guarded(( maplist(parse_literal, Texts, Vocabulary),
              lint_theory(Files, Vocabulary, Findings) ),
            Findings, Reply).

%!  api_check(+Files:list, +PropertyFile, +SpaceTexts:list, +Options,
%!            -Reply) is det.
%
%   Reply is ok(Report) with the report of check_theory/5 (nmr_check) for
%   the theory in force, read from Files, the properties of PropertyFile
%   and the space of cases written in SpaceTexts, with the static facts in
%   force; or error(Code, Msg).  Numbers of cases are floats (they can
%   exceed any integer the caller holds); literals are texts.

api_check(Files0, PropertyFile0, Texts, Options, Reply) :-
    maplist([F, A]>>atom_string(A, F), Files0, Files),
    atom_string(PropertyFile, PropertyFile0),
    guarded(( maplist(parse_literal, Texts, Space),
              check_theory(Files, PropertyFile, Space, Options, Report0),
              maplist(check_result_term, Report0, Report) ),
            Report, Reply).

%!  check_result_term(+Result, -Term) is det.
%
%   A result of check_theory/5 as api_check/5 replies it: counts as
%   floats, counterexamples as texts.

check_result_term(result(Label, File, Line, counts(T, C, P, E), Verdict0),
                  result(Label, File, Line, counts(TF, CF, PF, E), Verdict)) :-
    TF is float(T), CF is float(C), PF is float(P),
    (   Verdict0 = fails(N, Cxs0)
    ->  maplist(counterexample_term, Cxs0, Cxs),
        Verdict = fails(N, Cxs)
    ;   Verdict = Verdict0
    ).

%!  counterexample_term(+Cx, -Term) is det.
%
%   A counterexample with its literals as texts.

counterexample_term(cx(Obs, Extra, Offending), cx(TO, TE, TF)) :-
    maplist(literal_text, Obs, TO),
    maplist(literal_text, Extra, TE),
    maplist(literal_text, Offending, TF).

%!  api_set_stack_limit(+Bytes) is det.

api_set_stack_limit(Bytes) :-
    catch(set_prolog_flag(stack_limit, Bytes), _, true).

%!  extension_term(+State, -Term).
%
%   The reply for State, each list in one pass over the state's own (kept
%   most recent first).

extension_term(S, extension(Texts, Applied, Blocked)) :-
    state_recent(S, K, Recent),
    first_texts_reversed(K, Recent, Texts),
    state_applied_recent(S, As),
    applied_texts_reversed(As, [], Applied),
    state_blocked(S, Bs),
    maplist(blocked_text, Bs, Blocked).

%!  applied_texts_reversed(+Recent, +Acc, -Applied) is det.
%
%   The applied instances Recent (most recent first) in order, their
%   consequents as atoms, followed by Acc.

applied_texts_reversed([], Applied, Applied).
applied_texts_reversed([app(Label, C)|As], Acc, Applied) :-
    literal_atom(C, T),
    applied_texts_reversed(As, [app(Label, T)|Acc], Applied).

%!  blocked_text(+Blk, -Term) is det.
%
%   A blocked instance with its literals as atoms.

blocked_text(blk(Label, C, BL, BR), blk(Label, T, BT, BR)) :-
    literal_atom(C, T),
    literal_atom(BL, BT).

%!  conflict_term(+Conflict, -Term) is det.
%
%   The reply for an inconsistent W_obs: inconsistent(Pos, Neg), the
%   derivations of the positive and the negative literal of the conflict
%   (Neg = none for `false`).

conflict_term(conflict(L, ByL, CL, ByCL, _), inconsistent(P, N)) :-
    !,
    by_derivation(L, ByL, DL),
    derivation_term(DL, TL),
    (   CL == none
    ->  P = TL, N = none
    ;   by_derivation(CL, ByCL, DCL),
        derivation_term(DCL, TCL),
        (   L = ~(_)
        ->  P = TCL, N = TL
        ;   P = TL, N = TCL
        )
    ).

%!  derivation_term(+Derivation, -Term) is det.
%
%   A derivation with its literals as texts.

derivation_term(d(L, Label, Kind, Ds), d(T, Label, Kind, Ts)) :-
    literal_text(L, T),
    (   Ds == cut
    ->  Ts = cut
    ;   maplist(derivation_term, Ds, Ts)
    ).

%!  measured(+Limit, +Goal, +Result, -Reply).
%
%   Runs Goal once under the inference limit, mapping every exception to an
%   error reply.

measured(Limit, Goal, Result, Reply) :-
    statistics(inferences, I0),
    catch(call_with_inference_limit(Goal, Limit, LR), E, true),
    statistics(inferences, I1),
    Inferences is I1 - I0,
    (   nonvar(E)
    ->  error_reply(E, Reply)
    ;   LR == inference_limit_exceeded
    ->  format(string(Msg), "the computation exceeded the inference limit (~D inferences): does the theory derive without end?", [Limit]),
        Reply = error(resource, Msg)
    ;   Reply = ok(Result, Inferences)
    ).

%!  guarded(:Goal, +Value, -Reply) is det.
%
%   Reply is ok(Value) after Goal succeeds once, else the error reply of
%   the exception it raised.

guarded(Goal, Value, Reply) :-
    catch(( once(Goal), Reply = ok(Value) ), E, error_reply(E, Reply)).

error_reply(nmr_error(Code, Msg), error(Code, Msg)) :- !.
error_reply(error(resource_error(What), _), error(resource, Msg)) :-
    !,
    format(string(Msg), "Prolog ran out of a resource (~w): does the theory derive without end?", [What]).
error_reply(E, error(prolog, Msg)) :-
    catch(message_to_string(E, Msg), _, format(string(Msg), "~q", [E])).
