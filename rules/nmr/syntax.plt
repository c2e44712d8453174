:- begin_tests(nmr_syntax).

:- use_module(syntax).

test(parse_negated) :-
    parse_literal("~p(a)", L),
    L == ~(p(a)).

test(write_round_trip, T == "do_safe(move_to(home,t1_start))") :-
    parse_literal("do_safe(move_to(home, t1_start))", L),
    literal_text(L, T).

test(write_negation, T == "~localized") :-
    literal_text(~(localized), T).

test(write_quotes, T == "at('T1 start')") :-
    parse_literal("at('T1 start')", L),
    literal_text(L, T).

test(non_ground, throws(nmr_error(invalid_argument, _))) :-
    parse_literal("p(X)", _).

test(syntax, throws(nmr_error(syntax, _))) :-
    parse_literal("p((", _).

test(double_negation, throws(nmr_error(invalid_argument, _))) :-
    parse_literal("~ ~p", _).

test(false_is_no_literal, throws(nmr_error(invalid_argument, _))) :-
    parse_literal("false", _).

test(complement) :-
    complement(p, ~(p)),
    complement(~(p), p).

test(other_error_as_printed,
     Why == "Type error: `integer' expected, found `a' (an atom)") :-
    nmr_syntax:syntax_message(error(type_error(integer, a), _), Why).

:- end_tests(nmr_syntax).
