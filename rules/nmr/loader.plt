:- begin_tests(nmr_loader, [cleanup(nmr_loader:load_theory([], _))]).

:- use_module(loader).

%   with_rules(+Text, -File): File holds Text, removed at the end.

rule_file(Text, File) :-
    tmp_file_stream(text, File, S),
    write(S, Text),
    close(S).

load_text(Text, Result) :-
    rule_file(Text, File),
    catch(( load_theory([File], Info), Result = ok(Info) ),
          nmr_error(Code, Msg),
          Result = error(Code, Msg)),
    delete_file(File).

error_mentions(Text, Code, Parts) :-
    load_text(Text, error(Code, Msg)),
    forall(member(P, Parts), sub_string(Msg, _, _, _, P)).

test(counts, [D-W == 1-2]) :-
    load_text("d :: true :> p.\nw1 :: p -> q.\nw2 :: true -> r.\n",
              ok(info(_, D, W, _))).

test(directive) :-
    error_mentions(":- initialization(shell(ls)).\n", semantic,
                   [":1: ", "directive initialization/1"]).

test(unknown_builtin) :-
    error_mentions("x :: shell(ls) -> p.\n", semantic,
                   [":1: label x: ", "unknown builtin shell/1"]).

test(range_restriction_names_variable) :-
    error_mentions("\n\nr :: p(X) -> q(X, Y).\n", semantic,
                   [":3: label r: ", "variable Y"]).

test(range_restriction_comparison) :-
    error_mentions("r :: p(X), Y > 3 -> q(X).\n", semantic,
                   ["label r: ", "variable Y", "Y>3"]).

test(is_binds_comparison_variable) :-
    load_text("r :: v(B), R is B - 10, R >= 50 -> reserve.\n", ok(_)).

test(is_cannot_bind_head_variable) :-
    error_mentions("r :: v(B), R is B - 10 -> w(R).\n", semantic,
                   ["label r: ", "variable R of the head"]).

test(duplicate_label) :-
    error_mentions("a :: p -> q.\na :: q -> r.\n", semantic,
                   [":2: label a: duplicate label", ":1"]).

test(chained_default_is_syntax_error) :-
    error_mentions("dd :: a :> b :> c.\n", syntax, [":1: label dd: syntax error"]).

test(unlabelled_default) :-
    error_mentions("a :> b.\n", semantic, ["default without a label"]).

test(unlabelled_term) :-
    error_mentions("p.\n", semantic, ["p/0 is not a labelled rule"]).

test(double_negation) :-
    error_mentions("n :: ~ ~p -> q.\n", semantic, ["label n: ", "double negation"]).

test(conjunctive_head) :-
    error_mentions("h :: p -> q, r.\n", semantic, ["label h: ", "conjunction"]).

test(false_consequent) :-
    error_mentions("f :: p :> false.\n", semantic, ["label f: ", "cannot be false"]).

test(prolog_clause) :-
    error_mentions("p :- q.\n", semantic, ["Prolog clause"]).

test(missing_file, [nondet]) :-
    catch(load_theory(['/nonexistent/rules.pl'], _), nmr_error(Code, Msg), true),
    Code == io,
    sub_string(Msg, _, _, _, "/nonexistent/rules.pl").

test(all_errors_reported) :-
    load_text("a :: p -> q(X).\nb :: shell(x) -> q.\n", error(_, Msg)),
    split_string(Msg, "\n", "", Lines),
    length(Lines, 2).

test(failed_load_keeps_theory) :-
    load_text("keep :: true :> kept.\n", ok(_)),
    load_text("bad :: p -> q(X).\n", error(_, _)),
    nmr_loader:theory_rule(keep, default, _, 1).

:- end_tests(nmr_loader).
