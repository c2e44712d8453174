:- module(nmr_loader,
          [ load_theory/2,
            read_theory/3,
            theory_rule/4
          ]).

/** <module> Reading, checking and compiling rule files

Rule files are data.  load_theory/2 reads them term by term with the
operators of nmr_syntax, checks every term, and only when all files are
free of errors replaces the theory in force by the new one.  Nothing read
from a rule file is ever called: directives are load errors, and body
literals are matched against derived literals, never run.

The compiled theory lives in module nmr_theory:

  - w_fact(Head, Label): a W rule whose body holds unconditionally.
  - d_start(Index, Label, Consequent): a default whose prerequisite holds
    unconditionally; Index is its position in the theory (file order).
  - fire_p(Atom, Facts, Index, W0, W, D0, D) and fire_n(Atom, ...): what a
    newly derived literal Atom (fire_p) or ~Atom (fire_n) fires, as code
    compiled from the rules.  Each body literal of a rule is a trigger;
    the triggers of one predicate and sign are the body of one clause
    (first argument indexing finds it), in rule order, each matching the
    new literal against its body literal and the rest of its body against
    the store (Facts, the store's trie, and Index, its index term; see
    nmr_extension).  A W rule's instances are the difference list W0-W of
    Head-by(Label, rule, Premises), in the order they were found; a
    default's are consed on D0 (giving D), most recent first, as
    c(DefaultIndex, Label, Consequent, Premises).  Premises are the
    instance's body literals.  A head that builds a compound argument
    (p(s(X))) has its size bounded (nmr_extension:size_guard/3): a head
    whose arguments are variables and constants only passes on terms that
    already occur, so it cannot derive ever larger literals.  A literal
    that no body mentions has no clause.
  - fire_chunk(Id, Literal, Facts, Index, W0, W, D0, D): the triggers of a
    predicate that has more than max_chunk/1 of them, in chunks.
  - scan_list(Id, Slot, Vars, A, B): for a trigger whose rest scans one
    index slot, the walk over that slot's literals (see
    scan_list_goal/10).
  - scan(Id, Vars): the rest of the body of a trigger that scans more
    than one index slot, Vars holding its variables, the goal of that
    trigger's findall/3.
  - index_key(Key, Slot): the derived literals of Key = p(Name, Arity)
    (n(Name, Arity) for the negative ones) are matched by a body literal
    that is not ground when it is reached, so they are kept in slot Slot
    of the store's index term; for Key = hashed(K), by a body literal
    whose first argument is bound then, so those of K are kept in the
    hash_buckets/1 slots from Slot on, each in the slot of its first
    argument's hash (term_hash/2), and in the slot of K as well when K
    has one.
  - index_p(Atom, L, Ix, G0, G), index_n(Atom, L, Ix, G0, G): puts the
    new literal L (Atom, or ~Atom) on its index slots in Ix, G being the
    log G0 with those slots; no clause for a predicate not indexed.
  - index_slots(N): the number of slots of the index term.
  - rule_at(Label, Kind, File, Line): where each rule was read.
  - rule_keys(Kind, Index, BodyKeys, HeadKey): the keys (literal_key/2)
    of each rule's body literals and head, Kind `w` or `default`, Index
    the default's position (0 for a W rule); what nmr_extension's
    conflict analysis reads.

The rest of a body is compiled from a list of goals: gnd(L) (L is ground
when reached: a lookup in the trie), idx(Slot, L) (a scan of the derived
literals of L's predicate and sign, kept in index slot Slot, most recent
first; Slot is hashed(Base, First) for the slot of First's hash) and
cmp(G) (a comparison, false when it raises an error).  A trigger whose
rest has no scan has at most one instance per new literal and is
compiled to an if-then-else; the others collect their instances with
findall/3.  As the scans run most recent first, the instances come in the
reverse of derivation order, and are turned back (W rules) or consed as
they are (defaults).
*/

:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(sha)).
:- use_module(library(aggregate)).
:- use_module(library(rbtrees)).
:- use_module(library(pairs)).
:- use_module(syntax).
:- use_module(engine_state).

:- dynamic
    nmr_theory:w_fact/2,
    nmr_theory:d_start/3,
    nmr_theory:fire_p/7,
    nmr_theory:fire_n/7,
    nmr_theory:fire_chunk/8,
    nmr_theory:scan/2,
    nmr_theory:scan_list/5,
    nmr_theory:index_p/5,
    nmr_theory:index_n/5,
    nmr_theory:rule_at/4,
    nmr_theory:rule_keys/4,
    nmr_theory:index_key/2,
    nmr_theory:index_slots/1.

%!  load_theory(+Files:list, -Info) is det.
%
%   Reads Files, in order, as one theory and makes it the theory in force.
%   Info is info(Files, Defaults, WRules, Hash) with Hash the SHA-256 (hex)
%   of the files' contents concatenated in load order.  Throws
%   nmr_error(Code, Message) when any file cannot be read or holds an
%   error; Message then lists every error found, one a line, each as
%   "FILE:LINE: label LABEL: what is wrong".  The theory in force is left
%   untouched by a failed load.

load_theory(Files, info(Files, NDefaults, NWRules, Hash)) :-
    read_files(Files, Contents, Rules, _),
    maplist(constant_rule_bounded, Rules),
    atomic_list_concat(Contents, Concat),
    sha_hash(Concat, HashBytes, [algorithm(sha256), encoding(utf8)]),
    hash_atom(HashBytes, Hash),
    install(Rules, NDefaults, NWRules).

%!  read_theory(+Files:list, -Rules:list, -Notes:list) is det.
%
%   Reads and checks Files as load_theory/2 does, with the same errors,
%   but leaves the theory in force as it is.  Rules holds
%   rule(Kind, Label, File, Line, Body, Head) for every rule, in theory
%   order: Kind is `default` or `w`, Body a list of lit(Literal) and
%   cmp(Comparison), Head a literal or `false`, with the rule's variables
%   shared between Body and Head.  Notes holds note(Label, Comments) with
%   the text of each comment read with the rule (those before it, back to
%   the previous rule).  The designer tools (nmr_lint, nmr_check) read the
%   theory this way.

read_theory(Files, Rules, Notes) :-
    read_files(Files, _, Rules, Notes).

read_files(Files, Contents, Rules, Notes) :-
    must_be(list, Files),
    maplist(read_file_terms, Files, Contents, PerFile),
    append(PerFile, Items0),
    pairs_keys_values(Items0, Items, Notes0),
    partition([I]>>(I = err(_, _)), Items, Errors0, Rules),
    duplicate_errors(Rules, DupErrors),
    append(Errors0, DupErrors, Errors),
    (   Errors = [err(Code, _)|_]
    ->  findall(M, member(err(_, M), Errors), Messages),
        atomic_list_concat(Messages, '\n', Message),
        throw(nmr_error(Code, Message))
    ;   true
    ),
    include(nonvar, Notes0, Notes).

%!  theory_rule(?Label, ?Kind, ?File, ?Line) is nondet.
%
%   A rule of the theory in force: Kind is `default` or `w`.

theory_rule(Label, Kind, File, Line) :-
    nmr_theory:rule_at(Label, Kind, File, Line).

%   read_file_terms(+File, -Content, -Items)
%   Items holds Item-Note for each term: Item is rule(...) for a good term
%   and err(Code, Msg) otherwise; Note is note(Label, Comments) for a rule
%   and unbound for an error.

read_file_terms(File, Content, Items) :-
    (   unreadable(File, Why)
    ->  format(string(Msg), "~w: cannot read the rule file: ~w", [File, Why]),
        Content = "",
        Items = [err(io, Msg)-_]
    ;   catch(read_file_to_codes(File, Bytes, [encoding(octet)]), E, true),
        (   nonvar(E)
        ->  io_message(E, Why),
            format(string(Msg), "~w: cannot read the rule file: ~w", [File, Why]),
            Content = "",
            Items = [err(io, Msg)-_]
        ;   invalid_utf8(Bytes, 1, Line, Byte)
        ->  format(string(Msg), "~w:~w: not UTF-8 text (byte 0x~|~`0t~16r~2+ starts no valid character); rule files are UTF-8", [File, Line, Byte]),
            Content = "",
            Items = [err(syntax, Msg)-_]
        ;   utf8_codes(Codes, Bytes, []),
            string_codes(Content, Codes),
            file_items(File, Content, Items)
        )
    ).

%!  io_message(+Error, -Why).
%
%   What a failed read of a rule file says.

io_message(error(existence_error(_, _), _), "no such file") :- !.
io_message(error(permission_error(_, _, _), _), "permission denied") :- !.
io_message(E, Why) :- format(string(Why), "~q", [E]).

file_items(File, Content, Items) :-
    (   long_number(Content, Line)
    ->  max_digits(Max),
        format(string(Msg), "~w:~w: a number of more than ~D digits (the bound on integers); the file is not read further", [File, Line, Max]),
        Items = [err(syntax, Msg)-_]
    ;   setup_call_cleanup(
            open_string(Content, Stream),
            read_terms(Stream, File, Content, Items),
            close(Stream))
    ).

%!  unreadable(+File, -Why) is semidet.
%
%   File cannot be read as a rule file.

unreadable(File, Why) :-
    (   exists_directory(File)
    ->  Why = "a directory, not a file"
    ;   \+ exists_file(File)
    ->  Why = "no such file"
    ;   \+ access_file(File, read)
    ->  Why = "permission denied"
    ).

%!  invalid_utf8(+Bytes, +Line0, -Line, -Byte) is semidet.
%
%   Bytes is not UTF-8 (RFC 3629: no overlong forms, surrogates or code
%   points beyond U+10FFFF); Byte, on line Line, starts the first bad
%   sequence.  SWI's own decoder warns with a wrong line and passes such
%   code points on to text that cannot hold them.

invalid_utf8([B|Bs], Line0, Line, Byte) :-
    (   B < 0x80
    ->  ( B =:= 0'\n -> Line1 is Line0 + 1 ; Line1 = Line0 ),
        invalid_utf8(Bs, Line1, Line, Byte)
    ;   utf8_tail(B, Bs, Rest)
    ->  invalid_utf8(Rest, Line0, Line, Byte)
    ;   Line = Line0,
        Byte = B
    ).

utf8_tail(B, Bs, Rest) :-
    (   B >= 0xC2, B =< 0xDF
    ->  Bs = [C1|Rest], cont(C1)
    ;   B =:= 0xE0
    ->  Bs = [C1, C2|Rest], C1 >= 0xA0, C1 =< 0xBF, cont(C2)
    ;   B =:= 0xED
    ->  Bs = [C1, C2|Rest], C1 >= 0x80, C1 =< 0x9F, cont(C2)
    ;   B >= 0xE1, B =< 0xEF
    ->  Bs = [C1, C2|Rest], cont(C1), cont(C2)
    ;   B =:= 0xF0
    ->  Bs = [C1, C2, C3|Rest], C1 >= 0x90, C1 =< 0xBF, cont(C2), cont(C3)
    ;   B =:= 0xF4
    ->  Bs = [C1, C2, C3|Rest], C1 >= 0x80, C1 =< 0x8F, cont(C2), cont(C3)
    ;   B >= 0xF1, B =< 0xF3
    ->  Bs = [C1, C2, C3|Rest], cont(C1), cont(C2), cont(C3)
    ).

cont(C) :- C >= 0x80, C =< 0xBF.

%   utf8_codes(-Codes)// decodes valid UTF-8.

utf8_codes([C|Cs]) -->
    [B],
    !,
    (   { B < 0x80 }
    ->  { C = B }
    ;   { B < 0xE0 }
    ->  [B1],
        { C is (B /\ 0x1F) << 6 \/ (B1 /\ 0x3F) }
    ;   { B < 0xF0 }
    ->  [B1, B2],
        { C is (B /\ 0x0F) << 12 \/ (B1 /\ 0x3F) << 6 \/ (B2 /\ 0x3F) }
    ;   [B1, B2, B3],
        { C is (B /\ 0x07) << 18 \/ (B1 /\ 0x3F) << 12 \/ (B2 /\ 0x3F) << 6
             \/ (B3 /\ 0x3F) }
    ),
    utf8_codes(Cs).
utf8_codes([]) --> [].

read_terms(Stream, File, Content, Items) :-
    stream_property(Stream, position(Start)),
    stream_position_data(char_count, Start, StartChar),
    nmr_read_options(VarNames, Options0),
    Options = [term_position(Pos), comments(Comments)|Options0],
    catch(read_term(Stream, Term, Options), E, true),
    (   nonvar(E)
    ->  syntax_error_item(E, File, Content, StartChar, Item),
        Items = [Item-_|Rest],
        (   at_end_of_stream(Stream)
        ->  Rest = []
        ;   read_terms(Stream, File, Content, Rest)
        )
    ;   Term == end_of_file
    ->  Items = []
    ;   stream_position_data(line_count, Pos, Line),
        (   rule_nesting_within(Term)
        ->  check_term(Term, VarNames, File, Line, Item)
        ;   max_nesting(Max),
            format(string(Msg), "~w:~w: a term nested deeper than ~D levels (the bound on terms)", [File, Line, Max]),
            Item = err(syntax, Msg)
        ),
        item_note(Item, Comments, Note),
        Items = [Item-Note|Rest],
        read_terms(Stream, File, Content, Rest)
    ).

syntax_error_item(error(syntax_error(What), Context), File, Content, Start,
                  err(syntax, Msg)) :-
    !,
    (   Context = stream(_, Line, _, CharNo)
    ->  true
    ;   Line = '?', CharNo = Start
    ),
    (   Len is CharNo - Start, Len > 0,
        sub_string(Content, Start, Len, _, Raw),
        raw_label(Raw, Label)
    ->  format(string(Msg), "~w:~w: label ~w: syntax error: ~w",
               [File, Line, Label, What])
    ;   format(string(Msg), "~w:~w: syntax error: ~w", [File, Line, What])
    ).
syntax_error_item(error(resource_error(c_stack), _), File, Content, Start,
                  err(syntax, Msg)) :-
    !,
    term_start_line(Content, Start, Line),
    max_nesting(Max),
    format(string(Msg), "~w:~w: resource error: a term nested too deeply to read (the C stack ran out; terms nest at most ~D levels)", [File, Line, Max]).
syntax_error_item(E, File, _, _, err(syntax, Msg)) :-
    format(string(Msg), "~w: cannot read: ~q", [File, E]).

%!  rule_nesting_within(+Term).
%
%   Each literal and comparison of Term, a rule or what was read in its
%   place, nests at most max_nesting/1 levels (nesting_within/2; the rule's
%   connectives do not count).

rule_nesting_within(Term) :-
    (   compound(Term),
        Term = (Label :: Rule)
    ->  nesting_within(Label, _),
        (   compound(Rule),
            ( Rule = (Body :> Head) ; Rule = (Body -> Head) )
        ->  nesting_within(Body, _),
            nesting_within(Head, _)
        ;   nesting_within(Rule, _)
        )
    ;   nesting_within(Term, _)
    ).

%!  term_start_line(+Content, +Start, -Line).
%
%   The line of the first character at or after offset Start that is not
%   layout or comment.

term_start_line(Content, Start, Line) :-
    sub_string(Content, 0, Start, _, Before),
    sub_string(Content, Start, _, 0, After),
    string_codes(After, Codes),
    phrase(layout, Codes, Rest),
    length(Codes, N),
    length(Rest, R),
    Skipped is N - R,
    sub_string(After, 0, Skipped, _, Layout),
    string_concat(Before, Layout, Prefix),
    split_string(Prefix, "\n", "", Lines),
    length(Lines, Line).

%!  raw_label(+Text, -Label) is semidet.
%
%   The label of a term that did not parse, when its text starts with "label
%   ::".

raw_label(Text, Label) :-
    string_codes(Text, Codes),
    phrase((layout, label_codes(Cs), blanks, "::"), Codes, _),
    atom_codes(Label, Cs).

layout --> [C], { code_type(C, space) }, !, layout.
layout --> "%", !, string_without("\n", _), layout.
layout --> "/*", !, block_end, layout.
layout --> [].

block_end --> "*/", !.
block_end --> [_], block_end.

string_without(End, []) --> \+ End, !.
string_without(End, [C|Cs]) --> [C], { \+ string_codes(End, [C]) }, !,
    string_without(End, Cs).
string_without(_, []) --> [].

blanks --> [C], { code_type(C, space) }, !, blanks.
blanks --> [].

label_codes([C|Cs]) --> [C], { code_type(C, lower) }, label_rest(Cs).
label_rest([C|Cs]) --> [C], { code_type(C, csym) }, !, label_rest(Cs).
label_rest([]) --> [].

item_note(rule(_, Label, _, _, _, _), Comments, note(Label, Texts)) :-
    !,
    pairs_values(Comments, Texts).
item_note(_, _, _).

%   check_term(+Term, +VarNames, +File, +Line, -Item)

check_term(Term, VarNames, File, Line, Item) :-
    catch(( classify(Term, VarNames, Label, Kind, Body, Head),
            Item = rule(Kind, Label, File, Line, Body, Head)
          ),
          bad(Label0, Code, Why),
          ( error_message(File, Line, Label0, Why, Msg),
            Item = err(Code, Msg)
          )).

error_message(File, Line, Label, Why, Msg) :-
    (   var(Label)
    ->  format(string(Msg), "~w:~w: ~w", [File, Line, Why])
    ;   format(string(Msg), "~w:~w: label ~w: ~w", [File, Line, Label, Why])
    ).

classify(Term, _, _, _, _, _) :-
    var(Term),
    !,
    throw(bad(_, semantic, "a variable is not a rule")).
classify((:- Directive), _, _, _, _, _) :-
    !,
    functor_text(Directive, F),
    format(string(Why),
           "directive ~w is not allowed: rule files are data and are never run",
           [F]),
    throw(bad(_, semantic, Why)).
classify((_ :- _), _, _, _, _, _) :-
    !,
    throw(bad(_, semantic,
              "a Prolog clause (Head :- Body) is not a rule; write Label :: Body -> Head")).
classify(Label :: Rule, VarNames, Label, Kind, Body, Head) :-
    !,
    (   atom(Label)
    ->  true
    ;   throw(bad(_, semantic, "a rule's label must be an atom"))
    ),
    (   Rule = (Pre :> Cons)
    ->  Kind = default,
        body(Pre, Label, Body),
        head(Cons, default, Label, Head)
    ;   Rule = (B -> H)
    ->  Kind = w,
        body(B, Label, Body),
        head(H, w, Label, Head)
    ;   throw(bad(Label, semantic,
                  "expected Label :: Body -> Head or Label :: Prerequisite :> Consequent"))
    ),
    body_within_bound(Body, Label),
    range_restricted(Body, Head, VarNames, Label).
classify(_ :> _, _, _, _, _, _) :-
    !,
    throw(bad(_, semantic, "a default without a label (write Label :: Prerequisite :> Consequent)")).
classify((_ -> _), _, _, _, _, _) :-
    !,
    throw(bad(_, semantic, "a W rule without a label (write Label :: Body -> Head)")).
classify(Term, _, _, _, _, _) :-
    functor_text(Term, F),
    format(string(Why), "~w is not a labelled rule", [F]),
    throw(bad(_, semantic, Why)).

functor_text(T, Text) :-
    (   callable(T)
    ->  functor(T, N, A),
        format(string(Text), "~w/~w", [N, A])
    ;   format(string(Text), "~q", [T])
    ).

comparison_op(<).
comparison_op(=<).
comparison_op(>).
comparison_op(>=).
comparison_op(=:=).
comparison_op(=\=).
comparison_op(is).
comparison_op(==).
comparison_op(\==).

comparison(G) :-
    compound(G),
    compound_name_arity(G, Op, 2),
    comparison_op(Op).

%!  body_within_bound(+Items, +Label).
%
%   A body holds at most max_body_items/1 literals and comparisons.
%   Compiling a rule takes time and memory quadratic in its body (each body
%   literal is a trigger with the rest of the body): a body of 1,000
%   literals took half a minute and 350 MB to load.

body_within_bound(Items, Label) :-
    max_body_items(Max),
    length(Items, N),
    (   N =< Max
    ->  true
    ;   format(string(Why), "a body of ~D literals and comparisons (the bound on bodies is ~D)", [N, Max]),
        throw(bad(Label, semantic, Why))
    ).

max_body_items(64).

%!  body(+Term, +Label, -Items).
%
%   Items is a list of lit(L) and cmp(G).

body(T, Label, Items) :-
    phrase(body_items(T, Label), Items).

body_items(T, Label) -->
    { var(T) }, !,
    { throw(bad(Label, semantic, "a variable is not a body literal")) }.
body_items((A, B), Label) --> !, body_items(A, Label), body_items(B, Label).
body_items(true, _) --> !.
body_items(T, _) --> { comparison(T) }, !, [cmp(T)].
body_items(T, Label) --> { misuse(T, Why) }, !, { throw(bad(Label, semantic, Why)) }.
body_items(~ A, Label) --> !, { negated(A, Label) }, [lit(~A)].
body_items(T, Label) -->
    { callable(T) }, !,
    { not_builtin(T, Label) },
    [lit(T)].
body_items(T, Label) -->
    { format(string(Why), "~q is not a literal", [T]),
      throw(bad(Label, semantic, Why)) }.

negated(A, Label) :-
    (   var(A)
    ->  throw(bad(Label, semantic, "~ of a variable is not a literal"))
    ;   A = ~(_)
    ->  throw(bad(Label, semantic, "operator misuse: double negation ~~P (write P)"))
    ;   comparison(A)
    ->  throw(bad(Label, semantic, "operator misuse: ~ of a comparison"))
    ;   misuse(A, Why)
    ->  throw(bad(Label, semantic, Why))
    ;   callable(A), A \== true, A \== false
    ->  not_builtin(A, Label)
    ;   format(string(Why), "~~~q is not a literal", [A]),
        throw(bad(Label, semantic, Why))
    ).

misuse((_ ; _), "operator misuse: disjunction (;) is not part of the rule language").
misuse((_ -> _), "operator misuse: -> inside a body or head").
misuse((_ :> _), "operator misuse: :> inside a body or head").
misuse((_ :: _), "operator misuse: :: inside a rule").
misuse((_ :- _), "operator misuse: :- inside a rule").
misuse((\+ _), "operator misuse: \\+ is not part of the rule language (write ~P)").
misuse(false, "false is not a body literal").
misuse(fail, "fail is not a body literal").
misuse(!, "! is not a body literal").

not_builtin(T, Label) :-
    (   predicate_property(system:T, built_in)
    ->  functor(T, N, A),
        format(string(Why), "unknown builtin ~w/~w: body literals are matched, never called; only the comparisons <, =<, >, >=, =:=, =\\=, is, ==, \\== are evaluated", [N, A]),
        throw(bad(Label, semantic, Why))
    ;   true
    ).

head(T, _, Label, _) :-
    var(T),
    !,
    throw(bad(Label, semantic, "a variable is not a head")).
head(false, w, _, false) :- !.
head(false, default, Label, _) :-
    !,
    throw(bad(Label, semantic, "a default's consequent cannot be false")).
head((_, _), Kind, Label, _) :-
    !,
    kind_part(Kind, Part),
    format(string(Why), "operator misuse: the ~w is a conjunction (write one rule per literal)", [Part]),
    throw(bad(Label, semantic, Why)).
head(true, Kind, Label, _) :-
    !,
    kind_part(Kind, Part),
    format(string(Why), "the ~w cannot be true", [Part]),
    throw(bad(Label, semantic, Why)).
head(T, Kind, Label, _) :-
    comparison(T),
    !,
    kind_part(Kind, Part),
    format(string(Why), "the ~w cannot be a comparison", [Part]),
    throw(bad(Label, semantic, Why)).
head(T, _, Label, _) :-
    misuse(T, Why),
    !,
    throw(bad(Label, semantic, Why)).
head(~ A, _, Label, ~A) :-
    !,
    negated_head(A, Label).
head(T, _, _, T) :-
    callable(T),
    !.
head(T, Kind, Label, _) :-
    kind_part(Kind, Part),
    format(string(Why), "the ~w ~q is not a literal", [Part, T]),
    throw(bad(Label, semantic, Why)).

negated_head(A, Label) :-
    (   var(A)
    ->  throw(bad(Label, semantic, "~ of a variable is not a literal"))
    ;   A = ~(_)
    ->  throw(bad(Label, semantic, "operator misuse: double negation ~~P (write P)"))
    ;   misuse(A, Why)
    ->  throw(bad(Label, semantic, Why))
    ;   callable(A), A \== true, A \== false, \+ comparison(A)
    ->  true
    ;   format(string(Why), "~~~q is not a literal", [A]),
        throw(bad(Label, semantic, Why))
    ).

kind_part(w, head).
kind_part(default, consequent).

%   range_restricted(+Body, +Head, +VarNames, +Label)
%   Every variable of the head and of each comparison occurs in a body
%   literal.

range_restricted(Body, Head, VarNames, Label) :-
    body_parts(Body, Lits, _),
    term_variables(Lits, Bound),
    term_variables(Head, HeadVars),
    (   member(V, HeadVars), \+ memberchk_eq(V, Bound)
    ->  var_name(V, VarNames, Name),
        format(string(Why), "not range-restricted: variable ~w of the head occurs in no body literal", [Name]),
        throw(bad(Label, semantic, Why))
    ;   true
    ),
    body_parts(Body, _, Cmps),
    (   unbound_comparison_var(Cmps, Bound, G, V)
    ->  var_name(V, VarNames, Name),
        format(string(Why), "not range-restricted: variable ~w of the comparison ~W occurs in no body literal",
               [Name, G, [variable_names(VarNames), quoted(true)]]),
        throw(bad(Label, semantic, Why))
    ;   true
    ).

%!  unbound_comparison_var(+Cmps, +Bound, -G, -V).
%
%   V is a variable of comparison G bound neither by a body literal nor by
%   an earlier `V is Expr` (whose Expr is bound).

unbound_comparison_var([G|Gs], Bound, BadG, BadV) :-
    (   binds(G, Bound, V)
    ->  unbound_comparison_var(Gs, [V|Bound], BadG, BadV)
    ;   term_variables(G, GVars),
        member(V, GVars), \+ memberchk_eq(V, Bound)
    ->  BadG = G, BadV = V
    ;   unbound_comparison_var(Gs, Bound, BadG, BadV)
    ).

%!  binds(+Cmp, +Bound, -V).
%
%   Cmp is `V is Expr` with V a fresh variable and Expr's variables all
%   bound.

binds(V is Expr, Bound, V) :-
    var(V),
    \+ memberchk_eq(V, Bound),
    term_variables(Expr, EVars),
    forall(member(X, EVars), memberchk_eq(X, Bound)).

memberchk_eq(X, [Y|Ys]) :- ( X == Y -> true ; memberchk_eq(X, Ys) ).

var_name(V, VarNames, Name) :-
    (   member(Name = V0, VarNames), V0 == V
    ->  true
    ;   Name = '_'
    ).

%   duplicate_errors(+Rules, -Errors)

duplicate_errors(Rules, Errors) :-
    findall(Label-(File:Line), member(rule(_, Label, File, Line, _, _), Rules), Pairs),
    rb_empty(Seen),
    dup_scan(Pairs, Seen, Errors).

dup_scan([], _, []).
dup_scan([Label-(File:Line)|T], Seen, Errors) :-
    (   rb_lookup(Label, F0:L0, Seen)
    ->  format(string(Msg), "~w:~w: label ~w: duplicate label (first defined at ~w:~w)",
               [File, Line, Label, F0, L0]),
        Errors = [err(semantic, Msg)|Rest],
        dup_scan(T, Seen, Rest)
    ;   rb_insert_new(Seen, Label, File:Line, Seen1),
        dup_scan(T, Seen1, Errors)
    ).

%!  install(+Rules, -NDefaults, -NWRules).
%
%   Replaces the theory in force.

install(Rules, NDefaults, NWRules) :-
    retractall(nmr_theory:w_fact(_, _)),
    retractall(nmr_theory:d_start(_, _, _)),
    retractall(nmr_theory:fire_p(_, _, _, _, _, _, _)),
    retractall(nmr_theory:fire_n(_, _, _, _, _, _, _)),
    retractall(nmr_theory:fire_chunk(_, _, _, _, _, _, _, _)),
    retractall(nmr_theory:scan(_, _)),
    retractall(nmr_theory:scan_list(_, _, _, _, _)),
    new_theory_state,
    retractall(nmr_theory:index_p(_, _, _, _, _)),
    retractall(nmr_theory:index_n(_, _, _, _, _)),
    retractall(nmr_theory:rule_at(_, _, _, _)),
    retractall(nmr_theory:rule_keys(_, _, _, _)),
    retractall(nmr_theory:index_key(_, _)),
    retractall(nmr_theory:index_slots(_)),
    install_rules(Rules, Triggers, 0-0, NDefaults-NWRules),
    index_slots_used(NSlots),
    assertz(nmr_theory:index_slots(NSlots)),
    compile_index_updates,
    compile_triggers(Triggers).

%!  install_rules(+Rules, -Triggers, +Counts0, -Counts) is det.
%
%   install_rule/5 for each rule, in order; Counts is Defaults-WRules.

install_rules([], [], Counts, Counts).
install_rules([Rule|Rules], Triggers, Counts0, Counts) :-
    install_rule(Rule, Triggers, Tail, Counts0, Counts1),
    install_rules(Rules, Tail, Counts1, Counts).

%!  install_rule(+Rule, -Triggers, ?Tail, +Counts0, -Counts).
%
%   Asserts what Rule holds unconditionally and gives its triggers,
%   Key-trig(Kind, Literal, Rest, Head, Premises, Grows) with Kind w(Label)
%   or d(Index, Label), in body order.

install_rule(rule(Kind, Label, File, Line, Body, Head), Trs, Tail, D0-W0, D-W) :-
    assertz(nmr_theory:rule_at(Label, Kind, File, Line)),
    body_parts(Body, Lits, Cmps),
    grows(Head, Grows),
    (   Kind == w
    ->  W is W0 + 1, D = D0,
        TKind = w(Label),
        Fact = nmr_theory:w_fact(Head, Label)
    ;   D is D0 + 1, W = W0,
        TKind = d(D, Label),
        Fact = nmr_theory:d_start(D, Label, Head)
    ),
    maplist(literal_key, Lits, BodyKeys),
    literal_key(Head, HeadKey),
    (   Kind == w -> KIndex = 0 ; KIndex = D ),
    assertz(nmr_theory:rule_keys(Kind, KIndex, BodyKeys, HeadKey)),
    (   Lits == []
    ->  (   maplist(holds_now(Label), Cmps)
        ->  assertz(Fact)
        ;   true
        ),
        Trs = Tail
    ;   findall(Key-trig(TKind, L, Rest, Head, Lits, Grows),
                ( select(L, Lits, Others),
                  schedule(L, Others, Cmps, Rest0),
                  maplist(labelled(Label), Rest0, Rest),
                  literal_key(L, Key)
                ),
                Trs0),
        append(Trs0, Tail, Trs)
    ).

%!  compile_index_updates.
%
%   A clause of index_p/5 (index_n/5) for each predicate whose positive
%   (negative) literals are indexed.  It puts a new literal on its index
%   slots and adds them to the log.

compile_index_updates :-
    findall(Key, ( nmr_theory:index_key(K, _),
                   ( K = hashed(Key) -> true ; Key = K ) ), Keys0),
    sort(Keys0, Keys),
    maplist(compile_index_update, Keys).

%!  compile_index_update(+Key) is det.
%
%   The clause of index_p/5 or index_n/5 for the literals of Key.

compile_index_update(Key) :-
    Key =.. [Sign, Name, Arity],
    functor(Atom, Name, Arity),
    findall(K-Slot, ( member(K, [Key, hashed(Key)]),
                      nmr_theory:index_key(K, Slot) ), Slots),
    foldl(slot_update(Atom, L, Ix), Slots, Goals, G0, G),
    conj(Goals, Body),
    (   Sign == p
    ->  Head = index_p(Atom, L, Ix, G0, G)
    ;   Head = index_n(Atom, L, Ix, G0, G)
    ),
    assertz(nmr_theory:(Head :- Body)).

%!  slot_update(+Atom, +L, +Ix, +KeySlot, -Goal, +G0, -G) is det.
%
%   Goal puts L on the index slot of KeySlot (for a hashed key, the slot
%   of Atom's first argument), G the log G0 with that slot.

slot_update(Atom, L, Ix, K-Slot0, Goal, G0, [Slot|G0]) :-
    (   K = hashed(_)
    ->  arg(1, Atom, First),
        bucket_goal(Slot0, First, Slot, Bucket)
    ;   Slot = Slot0,
        Bucket = true
    ),
    exclude(==(true), [Bucket, arg(Slot, Ix, Ls), setarg(Slot, Ix, [L|Ls])],
            Goals),
    conj(Goals, Goal).

%!  compile_triggers(+Triggers).
%
%   The clauses of fire_p/7, fire_n/7 and fire_chunk/8, one clause per
%   predicate and sign that a body literal names, its triggers in rule order
%   (keysort/2 is stable).  They are compiled with the flag optimise, so
%   that a comparison of two numbers is a virtual machine instruction rather
%   than a call (comparisons are only reached that way when both sides are
%   numbers; see comparison_code/2).

compile_triggers(Triggers) :-
    keysort(Triggers, Sorted),
    group_pairs_by_key(Sorted, Groups),
    current_prolog_flag(optimise, Optimise),
    setup_call_cleanup(
        set_prolog_flag(optimise, true),
        foldl(compile_group, Groups, 1, _),
        set_prolog_flag(optimise, Optimise)).

%!  max_chunk(-Max) is det.
%
%   The most triggers compiled into one clause.

max_chunk(64).

%!  compile_group(+Group, +Chunk0, -Chunk) is det.
%
%   Group is Key-Trigs: the clause of fire_p/7 or fire_n/7 for the
%   triggers Trigs of Key, in
%   chunks of fire_chunk/8 numbered from Chunk0 when there are more than
%   max_chunk/1.

compile_group(Key-Trigs, Chunk0, Chunk) :-
    Key =.. [Sign, Name, Arity],
    functor(Lit, Name, Arity),
    Lit =.. [_|Args],
    max_chunk(Max),
    length(Trigs, NTrigs),
    (   NTrigs =< Max
    ->  triggers_code(Trigs, Args, T, Ix, W0, W, D0, D, Body),
        Chunk = Chunk0
    ;   chunks(Trigs, Max, Chunks),
        foldl(compile_chunk(Lit), Chunks, Calls, Chunk0, Chunk),
        chain(Calls, T, Ix, W0, W, D0, D, Body)
    ),
    (   Sign == p
    ->  Clause = nmr_theory:(fire_p(Lit, T, Ix, W0, W, D0, D) :- !, Body)
    ;   Clause = nmr_theory:(fire_n(Lit, T, Ix, W0, W, D0, D) :- !, Body)
    ),
    assertz(Clause).

%!  chunks(+List, +Max, -Chunks) is det.
%
%   List cut into lists of Max elements, the last one shorter.

chunks(List, Max, Chunks) :-
    length(Chunk, Max),
    (   append(Chunk, Rest, List),
        Rest \== []
    ->  Chunks = [Chunk|Chunks1],
        chunks(Rest, Max, Chunks1)
    ;   Chunks = [List]
    ).

%!  compile_chunk(+Lit, +Trigs, -Call, +Id, -Id1) is det.
%
%   The clause fire_chunk(Id, ...) of the triggers Trigs, Call what the
%   clause of fire_p/7 or fire_n/7 runs for it.

compile_chunk(Lit0, Trigs, call(Id, Lit0), Id, Id1) :-
    copy_term(Lit0, Lit),
    Lit =.. [_|Args],
    triggers_code(Trigs, Args, T, Ix, W0, W, D0, D, Body),
    assertz(nmr_theory:(fire_chunk(Id, Lit, T, Ix, W0, W, D0, D) :- Body)),
    Id1 is Id + 1.

%!  chain(+Calls, ?T, ?Ix, ?W0, ?W, ?D0, ?D, -Body) is det.
%
%   Body runs the chunks of Calls in turn, threading the instances'
%   lists through them.

chain([], _, _, W, W, D, D, true).
chain([call(Id, Lit)|Cs], T, Ix, W0, W, D0, D, Body) :-
    Goal = nmr_theory:fire_chunk(Id, Lit, T, Ix, W0, W1, D0, D1),
    (   Cs == []
    ->  Body = Goal, W1 = W, D1 = D
    ;   Body = (Goal, Rest),
        chain(Cs, T, Ix, W1, W, D1, D, Rest)
    ).

%!  triggers_code(+Trigs, +Args, ?T, ?Ix, ?W0, ?W, ?D0, ?D, -Body).
%
%   The code of the triggers, in order, for a new literal whose arguments
%   are Args (bound when it runs).

triggers_code([], _, _, _, W, W, D, D, true).
triggers_code([Trig0|Trigs], Args, T, Ix, W0, W, D0, D, Body) :-
    copy_term(Trig0, Trig),
    trigger_code(Trig, Args, T, Ix, W0, W1, D0, D1, Code),
    (   Trigs == []
    ->  Body = Code, W1 = W, D1 = D
    ;   Body = (Code, Rest),
        triggers_code(Trigs, Args, T, Ix, W1, W, D1, D, Rest)
    ).

%!  trigger_code(+Trigger, +Args, ?T, ?Ix, ?W0, ?W, ?D0, ?D, -Code) is det.
%
%   The code of one trigger for a new literal whose arguments are Args:
%   match the rest of the body, and give each instance found as an item
%   of the W rules' list W0-W or of the defaults' D-D0 (trigger_output/9),
%   leaving the other list as it is.  Without a scan the trigger has at
%   most one instance (if-then-else); with one scan it walks that index
%   slot (scan_list_goal/10); with more it collects them with findall/3.

trigger_code(trig(Kind, Lit, Rest, Head, Prems, Grows), Args, T, Ix,
             W0, W, D0, D, Code) :-
    (   Lit = ~(Pat)
    ->  true
    ;   Pat = Lit
    ),
    Pat =.. [_|Pats],
    arg_checks(Pats, Args, Args, Checks),
    goals_code(Rest, T, Ix, Goals),
    (   Grows == yes
    ->  Guard = [nmr_extension:size_guard(yes, Head, Label)]
    ;   Guard = []
    ),
    trigger_output(Kind, Head, Prems, W0, W, D0, D, Label,
                   output(ScanKind, Item, Out, In, ScanA-ScanB,
                          Items-Collect)),
    (   \+ memberchk(idx(_, _), Rest)
    ->  append(Guard, [Out = [Item|In]], Then),
        if_then(Checks, Goals, Then, Out = In, Code)
    ;   one_scan(Rest, Pre, Slot, L, Post)
    ->  goals_code(Pre, T, Ix, PreGoals),
        goals_code(Post, T, Ix, PostGoals),
        scan_list_goal(ScanKind, Args-Checks-PreGoals-T, L, PostGoals, Guard,
                       Item, Ls, ScanA, ScanB, ScanGoal),
        slot_goal(Slot, Ix, Ls, SlotGoal),
        if_then(Checks, PreGoals, [SlotGoal, ScanGoal], Out = In, Code)
    ;   append(Goals, Guard, Found),
        scan_goal(Found, Item, FoundGoal),
        if_then(Checks, [], [findall(Item, FoundGoal, Items), Collect],
                Out = In, Code)
    ).

%!  trigger_output(+Kind, +Head, +Prems, ?W0, ?W, ?D0, ?D, -Label,
%!                 -Output) is det.
%
%   Where a trigger of a rule of Kind puts its instances: Output is
%   output(ScanKind, Item, Out, In, A-B, Items-Collect), each instance an
%   Item consed on In to give Out (the other list is passed on as it is),
%   A and B the accumulator pair of scan_list_goal/10, and Collect the goal
%   that adds the Items findall/3 found.  A W rule's instances (W0-W) come
%   in derivation order: those found most recent first are reversed onto
%   W; a default's (D-D0), most recent first, are put before D0 as they
%   are.

trigger_output(w(Label), Head, Prems, W0, W, D0, D, Label,
               output(w, Head-by(Label, rule, Prems), W0, W, W-W0,
                      Items-(nmr_extension:rev_append(Items, W, W0)))) :-
    D = D0.
trigger_output(d(Index, Label), Head, Prems, W0, W, D0, D, Label,
               output(d, Index-cand(Label, Head, Prems), D, D0, D-D0,
                      Items-(lists:append(Items, D0, D)))) :-
    W = W0.

%!  one_scan(+Rest, -Pre, -Slot, -L, -Post).
%
%   Rest has one index scan idx(Slot, L), between the goals Pre and Post.

one_scan(Rest, Pre, Slot, L, Post) :-
    append(Pre, [idx(Slot, L)|Post], Rest),
    \+ memberchk(idx(_, _), Pre),
    \+ memberchk(idx(_, _), Post),
    !.

%!  scan_list_goal(+Kind, +Before, +L, +PostGoals, +Guard, +Item, ?Ls, ?A,
%!                 ?B, -Goal) is det.
%
%   Goal walks the index slot Ls (most recent first) with a clause of nmr_theory:scan_list/5 of its own: each
%   literal that matches L and passes PostGoals (which, with no scan,
%   succeed at most once) gives an Item.  A W rule's instances must come
%   in derivation order: they are consed on an accumulator that starts
%   with the tail W (A) and ends as W0 (B); a default's, most recent
%   first: a difference list D (A) - D0 (B).  The variables bound before
%   the scan (in Before) are passed; the others are the clause's own, new
%   for each literal of the slot.

scan_list_goal(Kind, Before, L, PostGoals, Guard, Item, Ls, A, B,
               nmr_theory:scan_list(Id, Ls, Vars, A, B)) :-
    next_scan_id(Id),
    term_variables(Before, VarList),
    Vars =.. [v|VarList],
    append([X = L|PostGoals], Guard, MatchGoals),
    conj(MatchGoals, Match),
    (   Kind == w
    ->  Step = ( Match -> Acc1 = [Item|Acc0] ; Acc1 = Acc0 ),
        Clause = ( scan_list(Id, Xs0, Vars, Acc0, Acc) :-
                     (   Xs0 = [X|Xs]
                     ->  Step,
                         scan_list(Id, Xs, Vars, Acc1, Acc)
                     ;   Acc = Acc0
                     ) )
    ;   Step = ( Match -> Out = [Item|Out1] ; Out = Out1 ),
        Clause = ( scan_list(Id, Xs0, Vars, Out, Tail) :-
                     (   Xs0 = [X|Xs]
                     ->  Step,
                         scan_list(Id, Xs, Vars, Out1, Tail)
                     ;   Out = Tail
                     ) )
    ),
    assertz(nmr_theory:Clause).

%!  scan_goal(+Goals, +Item, -Goal).
%
%   Goal runs Goals as a clause of nmr_theory:scan/2 of its own (a
%   conjunction given to findall/3 would be compiled again at each call),
%   passed every variable of Goals and Item.

scan_goal(Goals, Item, nmr_theory:scan(Id, Vars)) :-
    next_scan_id(Id),
    term_variables(Goals-Item, VarList),
    Vars =.. [v|VarList],
    conj(Goals, Body),
    assertz(nmr_theory:(scan(Id, Vars) :- Body)).

%!  arg_checks(+Pats, +Args, +AllArgs, -Checks).
%
%   Binds each argument pattern that is a variable met for the first time to
%   the new literal's argument; the others become tests (Arg = Pattern).

arg_checks([], [], _, []).
arg_checks([P|Ps], [A|As], All, Checks) :-
    (   var(P),
        \+ memberchk_eq(P, All)
    ->  P = A,
        Checks = Checks1
    ;   Checks = [A = P|Checks1]
    ),
    arg_checks(Ps, As, All, Checks1).

%!  goals_code(+Goals, ?T, ?Ix, -Codes) is det.
%!  goal_code(+Goal, ?T, ?Ix, -Code) is det.
%
%   The code of the goals gnd(L), idx(Slot, L) and cmp(G, Label) of a
%   body's rest, on the trie T and the index Ix.

goals_code([], _, _, []).
goals_code([G|Gs], T, Ix, [Code|Codes]) :-
    goal_code(G, T, Ix, Code),
    goals_code(Gs, T, Ix, Codes).

goal_code(gnd(L), T, _, Goal) :-
    (   L = ~(A)
    ->  Goal = (trie_lookup(T, A, V), V < 0)
    ;   Goal = (trie_lookup(T, L, V), V > 0)
    ).
goal_code(idx(Slot, L), _, Ix, (SlotGoal, lists:member(L, Ls))) :-
    slot_goal(Slot, Ix, Ls, SlotGoal).
goal_code(cmp(G, Label), _, _, Goal) :-
    comparison_code(G, Label, Goal).

%!  slot_goal(+Slot, +Ix, -Ls, -Goal).
%
%   Goal gives the list Ls of index slot Slot: an integer, or hashed(Base,
%   First) for the slot of First's hash.

slot_goal(Slot, Ix, Ls, arg(Slot, Ix, Ls)) :-
    integer(Slot),
    !.
slot_goal(hashed(Base, First), Ix, Ls, Goal) :-
    bucket_goal(Base, First, Slot, Bucket),
    exclude(==(true), [Bucket, arg(Slot, Ix, Ls)], Goals),
    conj(Goals, Goal).

%!  bucket_goal(+Base, +First, -Slot, -Goal).
%
%   Goal binds Slot to the slot of First's hash among the hash_buckets/1
%   slots from Base; it is `true`, Slot computed here, when First is ground.

bucket_goal(Base, First, Slot, Goal) :-
    hash_buckets(Buckets),
    (   ground(First)
    ->  term_hash(First, H),
        Slot is Base + H mod Buckets,
        Goal = true
    ;   Goal = ( term_hash(First, H),
                 Slot is Base + H mod Buckets )
    ).

%!  comparison_code(+Comparison, +Label, -Goal).
%
%   A comparison of rule Label that raises an error (its arguments are not
%   numbers) is false.  Comparing two numbers raises none, so that case is
%   tested first.  Arithmetic is not counted by the inference limit, so its
%   integers are bounded (max_digits/1 digits): the result of `is`, and the
%   operands of the operators whose result can outgrow them by far (^, **,
%   <<, >>), each evaluated first and checked by
%   nmr_extension:power_guard/4.  A larger integer is a resource error
%   naming the rule.

comparison_code(G, Label, Goal) :-
    G =.. [Op, X, Y],
    (   ( Op == (==) ; Op == (\==) )
    ->  Goal = G
    ;   Op \== is,
        simple_operand(X),
        simple_operand(Y)
    ->  include(var, [X, Y], Vars),
        maplist([V, number(V)]>>true, Vars, Tests),
        conj(Tests, Test),
        Goal = ( Test -> G ; catch(G, error(_, _), fail) )
    ;   bounded_operands(X, Label, X1, Pre0, Pre1),
        bounded_operands(Y, Label, Y1, Pre1, []),
        (   Op == is
        ->  max_digits(D),
            Max is 10^D,
            Check = ( integer(V), ( V >= Max ; V =< -Max )
                    -> nmr_extension:integer_guard(Label)
                    ;  true
                    ),
            append(Pre0, [V is Y1, Check, X1 = V], Goals)
        ;   G1 =.. [Op, X1, Y1],
            append(Pre0, [G1], Goals)
        ),
        conj(Goals, Body),
        Goal = catch(Body, error(_, _), fail)
    ).

%!  bounded_operands(+Expr, +Label, -Expr1, -Pre0, ?Pre).
%
%   Expr1 is Expr with the operands of each ^, **, << and >> evaluated
%   beforehand (the goals Pre0-Pre) and checked.

bounded_operands(E, _, E, Pre, Pre) :-
    \+ compound(E),
    !.
bounded_operands(E, Label, E1, Pre0, Pre) :-
    compound_name_arguments(E, Op, [A, B]),
    memberchk(Op, [^, **, <<, >>]),
    !,
    bounded_operands(A, Label, A1, Pre0, Pre1),
    bounded_operands(B, Label, B1, Pre1, Pre2),
    Pre2 = [VA is A1, VB is B1, nmr_extension:power_guard(Op, VA, VB, Label)|Pre],
    compound_name_arguments(E1, Op, [VA, VB]).
bounded_operands(E, Label, E1, Pre0, Pre) :-
    compound_name_arguments(E, Op, Args),
    foldl(bounded_operand(Label), Args, Args1, Pre0, Pre),
    compound_name_arguments(E1, Op, Args1).

bounded_operand(Label, A, A1, Pre0, Pre) :-
    bounded_operands(A, Label, A1, Pre0, Pre).

simple_operand(X) :- var(X), !.
simple_operand(X) :- number(X).

%   if_then(+Conds, +Goals, +Then, +Else, -Code)

%!  if_then(+Conds, +Goals, +Then, +Else, -Code) is det.
%
%   Code is (Conds, Goals -> Then ; Else), or Then when there is no
%   condition.

if_then([], [], Then, _, Code) :-
    !,
    conj(Then, Code).
if_then(Conds, Goals, Then, Else, (If -> ThenGoal ; Else)) :-
    append(Conds, Goals, IfGoals),
    conj(IfGoals, If),
    conj(Then, ThenGoal).

%!  conj(+Goals, -Conjunction) is det.

conj([], true).
conj([G], G) :- !.
conj([G|Gs], (G, C)) :- conj(Gs, C).

%!  grows(+Head, -Grows).
%
%   Yes when an argument of Head is compound.

grows(Head, Grows) :-
    (   Head = ~(A)
    ->  true
    ;   A = Head
    ),
    (   compound(A),
        arg(_, A, X),
        compound(X)
    ->  Grows = yes
    ;   Grows = no
    ).

%   body_parts(+Items, -Literals, -Comparisons), sharing their variables.

body_parts([], [], []).
body_parts([lit(L)|T], [L|Ls], Cs) :- body_parts(T, Ls, Cs).
body_parts([cmp(G)|T], Ls, [G|Cs]) :- body_parts(T, Ls, Cs).

holds_now(Label, G) :-
    comparison_code(G, Label, Goal),
    once(Goal).

%!  constant_rule_bounded(+Rule).
%
%   A rule without body literals, whose comparisons install/3 evaluates,
%   stays within the bounds on arithmetic (else a resource error, thrown
%   before the theory in force is replaced).

constant_rule_bounded(rule(_, Label, _, _, Body, _)) :-
    body_parts(Body, Lits, Cmps),
    (   Lits == []
    ->  ignore(maplist(holds_now(Label), Cmps))
    ;   true
    ).

%!  labelled(+Label, +Goal0, -Goal).
%
%   A comparison of the rule Label carries the label, for the bounds on its
%   arithmetic.

labelled(Label, cmp(G), cmp(G, Label)) :- !.
labelled(_, G, G).

%!  schedule(+Trigger, +Others, +Cmps, -Goals).
%
%   The goals left once Trigger matched, each comparison placed as soon as
%   its variables are bound.

schedule(Trigger, Others, Cmps, Goals) :-
    term_variables(Trigger, Bound0),
    ready(Cmps, Bound0, Now, Later),
    append(Now, Tail, Goals0),
    schedule_(Others, Bound0, Later, Tail),
    lookups(Goals0, Bound0, Goals).

%!  lookups(+Goals0, +Bound, -Goals).
%
%   Each lit(L) becomes gnd(L) when L is ground once the goals before it
%   matched, else idx(Slot, L): a scan of the derived literals of L's
%   predicate and sign, which are then indexed in slot Slot.

lookups([], _, []).
lookups([cmp(G)|Gs0], Bound0, [cmp(G)|Gs]) :-
    term_variables(G-Bound0, Bound),
    lookups(Gs0, Bound, Gs).
lookups([lit(L)|Gs0], Bound0, [G|Gs]) :-
    term_variables(L, Vs),
    (   forall(member(V, Vs), memberchk_eq(V, Bound0))
    ->  G = gnd(L)
    ;   literal_key(L, Key),
        (   first_bound(L, Bound0, First)
        ->  G = idx(hashed(Base, First), L),
            index_slot(hashed(Key), Base)
        ;   G = idx(Slot, L),
            index_slot(Key, Slot)
        )
    ),
    term_variables(Vs-Bound0, Bound),
    lookups(Gs0, Bound, Gs).

%!  first_bound(+L, +Bound, -First) is semidet.
%
%   First is the first argument of L's atom, all of whose variables are in
%   Bound.

first_bound(L, Bound, First) :-
    (   L = ~(A)
    ->  true
    ;   A = L
    ),
    compound(A),
    arg(1, A, First),
    term_variables(First, Vs),
    forall(member(V, Vs), memberchk_eq(V, Bound)).

%!  index_slot(+Key, -Slot).
%
%   The index slot of Key (p(Name, Arity) or n(Name, Arity): a list of the
%   derived literals of that predicate and sign), or the first of the
%   hash_buckets/1 slots of hashed(Key) (the same literals, each in the slot
%   of its first argument's hash), given the next free slots when it has
%   none yet.

index_slot(Key, Slot) :-
    (   nmr_theory:index_key(Key, Slot)
    ->  true
    ;   (   Key = hashed(_)
        ->  hash_buckets(Width)
        ;   Width = 1
        ),
        allocate_index_slots(Width, Slot),
        assertz(nmr_theory:index_key(Key, Slot))
    ).

%!  hash_buckets(-N).
%
%   A body literal whose first argument is bound when it is reached, and
%   that is not ground then, scans only the derived literals whose first
%   argument hashes (term_hash/2) to the same of N slots, rather than all
%   those of its predicate and sign.

hash_buckets(64).

schedule_([], _, Cmps, Goals) :-
    maplist([G, cmp(G)]>>true, Cmps, Goals).
schedule_([L|Ls], Bound0, Cmps, [lit(L)|Goals]) :-
    term_variables(L-Bound0, Bound),
    ready(Cmps, Bound, Now, Later),
    append(Now, Tail, Goals),
    schedule_(Ls, Bound, Later, Tail).

%!  ready(+Cmps, +Bound, -Now, -Later).
%
%   The comparisons that can run once the variables Bound are bound, in body
%   order (an `is` that binds a variable lets the comparisons after it that
%   read it run too), and the others.

ready(Cmps, Bound, Now, Later) :-
    ready_(Cmps, Bound, Now, Later).

ready_([], _, [], []).
ready_([G|Gs], Bound, Now, Later) :-
    (   binds(G, Bound, V)
    ->  Now = [cmp(G)|Now1], Later = Later1,
        ready_(Gs, [V|Bound], Now1, Later1)
    ;   term_variables(G, Vs),
        forall(member(V, Vs), memberchk_eq(V, Bound))
    ->  Now = [cmp(G)|Now1], Later = Later1,
        ready_(Gs, Bound, Now1, Later1)
    ;   Now = Now1, Later = [G|Later1],
        ready_(Gs, Bound, Now1, Later1)
    ).
