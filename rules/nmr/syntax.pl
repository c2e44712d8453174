:- module(nmr_syntax,
          [ op(1150, xfx, ::),
            op(1050, xfx, :>),
            op(900, fy, ~),
            nmr_read_options/2,
            parse_literal/2,
            literal_text/2,
            literal_atom/2,
            literal_texts/2,
            first_texts_reversed/3,
            literal/1,
            complement/2,
            literal_key/2,
            max_nesting/1,
            max_digits/1,
            nesting_within/2,
            long_number/2,
            text_excerpt/2
          ]).

/** <module> Operators and literals of the rule language

The rule language is read with the operator table of this module only:
`Label :: Prerequisite :> Consequent` (a default), `Label :: Body -> Head`
(a W rule) and `~P` (classical negation).  Rule files and literals are data:
nothing read with these operators is ever called.

Literals are written back with the same operators and quoting, so a literal
written by literal_text/2 reads back as the same term with parse_literal/2.
*/

:- op(1150, xfx, ::).
:- op(1050, xfx, :>).
:- op(900, fy, ~).

:- use_module(engine_state).

%!  nmr_read_options(-VarNames, -Options) is det.
%
%   Options for read_term/3 that read with the rule language's operators,
%   giving the variable names in VarNames.

nmr_read_options(VarNames,
                 [ module(nmr_syntax),
                   variable_names(VarNames),
                   double_quotes(string),
                   back_quotes(codes)
                 ]).

%!  parse_literal(+Text, -Literal) is det.
%
%   Parses Text as one ground literal.  Throws nmr_error(syntax, Message)
%   when Text does not parse and nmr_error(invalid_argument, Message) when
%   it parses to something that is not a ground literal.

parse_literal(Text, Literal) :-
    text_excerpt(Text, Shown),
    (   long_number(Text, _)
    ->  max_digits(MaxD),
        format(string(Msg), "literal \"~w\": a number of more than ~D digits (the bound on integers)", [Shown, MaxD]),
        throw(nmr_error(syntax, Msg))
    ;   true
    ),
    catch(read_literal_text(Text, Term, Rest), E, true),
    (   var(E)
    ->  true
    ;   E = error(resource_error(c_stack), _)
    ->  max_nesting(MaxN),
        format(string(Msg), "literal \"~w\": resource error: nested too deeply to read (the C stack ran out; terms nest at most ~D levels)", [Shown, MaxN]),
        throw(nmr_error(syntax, Msg))
    ;   syntax_message(E, Why),
        format(string(Msg), "literal \"~w\": syntax error: ~w", [Shown, Why]),
        throw(nmr_error(syntax, Msg))
    ),
    (   Rest \== ""
    ->  text_excerpt(Rest, ShownRest),
        format(string(Msg), "literal \"~w\": text after the literal: \"~w\" (one literal per text)", [Shown, ShownRest]),
        throw(nmr_error(syntax, Msg))
    ;   var(Term)
    ->  format(string(Msg), "literal \"~w\" is empty or a variable", [Shown]),
        throw(nmr_error(invalid_argument, Msg))
    ;   \+ nesting_within(Term, _)
    ->  max_nesting(MaxN),
        format(string(Msg), "literal \"~w\": nested deeper than ~D levels (the bound on terms)", [Shown, MaxN]),
        throw(nmr_error(syntax, Msg))
    ;   \+ ground(Term)
    ->  format(string(Msg), "literal \"~w\" is not ground", [Shown]),
        throw(nmr_error(invalid_argument, Msg))
    ;   literal(Term)
    ->  Literal = Term
    ;   format(string(Msg), "\"~w\" is not a literal (P or ~~P)", [Shown]),
        throw(nmr_error(invalid_argument, Msg))
    ).

%!  read_literal_text(+Text, -Term, -Rest).
%
%   Term is read from Text as term_string/3 reads it (a final "." is
%   optional); Rest is what follows it, blanks and a final "." removed: ""
%   unless Text holds more than one term ("p. q" is not read as p).

read_literal_text(Text, Term, Rest) :-
    nmr_read_options(_, Options),
    string_concat(Text, " . ", Padded),
    setup_call_cleanup(
        open_string(Padded, Stream),
        ( read_term(Stream, Term, [syntax_errors(error)|Options]),
          read_string(Stream, _, After)
        ),
        close(Stream)),
    split_string(After, "", " \t\r\n", [Rest0]),
    (   Rest0 == "."
    ->  Rest = ""
    ;   sub_string(Rest0, Before, 1, 0, "."),
        sub_string(Rest0, 0, Before, _, Rest1),
        split_string(Rest1, "", " \t\r\n", [Rest])
    ->  true
    ;   Rest = Rest0
    ).

%!  text_excerpt(+Text, -Shown) is det.
%
%   Text, cut after 60 characters, for a message.

text_excerpt(Text, Shown) :-
    string_length(Text, N),
    (   N =< 60
    ->  Shown = Text
    ;   sub_string(Text, 0, 60, _, Start),
        format(string(Shown), "~w... (~D characters)", [Start, N])
    ).

%!  max_nesting(-Depth) is det.
%
%   The deepest nesting of a term read from a rule file or a literal:
%   p(f(a)) nests 2 levels; the elements of a list and the literals of a
%   body (the tails of '[|]' and of ','/2) do not nest further.  Writing
%   and reading terms recurse on the C stack, which a nesting of some
%   20,000 exhausts.

max_nesting(1000).

%!  max_digits(-Digits) is det.
%
%   The most digits an integer read from a rule file or a literal, or
%   computed by a comparison, may have: reading an integer costs time
%   quadratic in its digits, and arithmetic on large ones is not counted
%   by the inference limit.

max_digits(1000).

%!  nesting_within(+Term, -Depth) is semidet.
%
%   Term nests at most max_nesting/1 levels; Depth is how deep.

nesting_within(Term, Depth) :-
    max_nesting(Max),
    nesting(Term, Max, Depth).

%!  nesting(+Term, +Max, -Depth) is semidet.
%!  args_nesting(+I, +Arity, +Term, +Max, +Depth0, -Depth) is semidet.
%
%   Depth is how deep Term (its arguments from I on, the deepest so far
%   Depth0) nests, at most Max levels; a list's elements and a
%   conjunction's goals count as one level.

nesting(T, Max, D) :-
    (   compound(T)
    ->  Max > 0,
        Max1 is Max - 1,
        compound_name_arity(T, Name, Arity),
        (   ( Name == '[|]' ; Name == ',' ), Arity =:= 2
        ->  arg(1, T, H),
            arg(2, T, Tail),
            nesting(H, Max1, DH),
            nesting(Tail, Max, DT),
            D is max(DH + 1, DT)
        ;   args_nesting(1, Arity, T, Max1, 0, DA),
            D is DA + 1
        )
    ;   D = 0
    ).

args_nesting(I, Arity, T, Max, D0, D) :-
    (   I > Arity
    ->  D = D0
    ;   arg(I, T, A),
        nesting(A, Max, DA),
        D1 is max(D0, DA),
        I1 is I + 1,
        args_nesting(I1, Arity, T, Max, D1, D)
    ).

%!  long_number(+Text, -Line) is semidet.
%
%   Text holds a run of more than max_digits/1 digits (digit groups
%   1_000_000 count as one run), on line Line: the reader would take time
%   quadratic in its length to read it as an integer.  Runs inside quoted
%   text and comments count too.

long_number(Text, Line) :-
    max_digits(Max),
    split_string(Text, "\n", "", Lines),
    long_number_line(Lines, Max, 1, 0, 0, Line).

%!  long_number_line(+Lines, +Max, +N, +Run0, +Prev0, -Line) is semidet.
%
%   The first of Lines (line N on) on which a run of digits grows beyond
%   Max.  The lines are walked one at a time, as code lists: string_code/3
%   is not constant time.  Run is the length of the run of digits so far,
%   Prev the code before (a newline between lines).

long_number_line([L|Ls], Max, N, Run0, Prev0, Line) :-
    string_codes(L, Codes),
    (   digit_runs(Codes, Max, Run0, Prev0, Run, Prev)
    ->  N1 is N + 1,
        long_number_line(Ls, Max, N1, Run, Prev, Line)
    ;   Line = N
    ).

%!  digit_runs(+Codes, +Max, +Run0, +Prev0, -Run, -Prev) is semidet.
%
%   Fails when a run grows beyond Max; Run and Prev are those after the
%   line's newline.

digit_runs([], _, Run0, Prev0, Run, Prev) :-
    (   Prev0 == 0'_
    ->  Run = Run0,
        Prev = Prev0
    ;   Run = 0,
        Prev = 0'\n
    ).
digit_runs([C|Cs], Max, Run0, Prev0, Run, Prev) :-
    (   C >= 0'0, C =< 0'9
    ->  Run1 is Run0 + 1,
        Run1 =< Max,
        digit_runs(Cs, Max, Run1, C, Run, Prev)
    ;   C == 0'_, Run0 > 0
    ->  digit_runs(Cs, Max, Run0, C, Run, Prev)
    ;   Prev0 == 0'_, Run0 > 0, code_type(C, space)
    ->  digit_runs(Cs, Max, Run0, Prev0, Run, Prev)
    ;   digit_runs(Cs, Max, 0, C, Run, Prev)
    ).

syntax_message(error(syntax_error(What), _), Why) :-
    !,
    format(string(Why), "~w", [What]).
syntax_message(E, Why) :-
    catch(message_to_string(E, Why), _, format(string(Why), "~q", [E])).

%!  literal(@Term) is semidet.
%
%   True when Term is a literal: an atom or compound that is not one of the
%   language's connectives, or ~ of one.  `false` and `true` are not
%   literals.

literal(Term) :-
    nonvar(Term),
    (   Term = ~(A)
    ->  atom_literal(A)
    ;   atom_literal(Term)
    ).

%!  atom_literal(@Term) is semidet.
%
%   Term is an atom or compound usable as a positive literal.

atom_literal(A) :-
    callable(A),
    \+ connective(A),
    A \== true,
    A \== false.

%!  connective(@Term) is semidet.
%
%   Term's principal functor is one of the language's connectives.

connective(_ :: _).
connective(_ :> _).
connective((_ -> _)).
connective((_ , _)).
connective((_ ; _)).
connective(~ _).
connective((_ :- _)).
connective((:- _)).

%!  literal_text(+Literal, -Text:string) is det.
%
%   Text is Literal written with quoting and the language's operators.

literal_text(Literal, Text) :-
    literal_atom(Literal, Atom),
    atom_string(Atom, Text).

%!  literal_atom(+Literal, -Text:atom) is det.
%
%   As literal_text/2, the text as an atom: the cache keeps atoms, which
%   a lookup hands out without copying.

literal_atom(Literal, Text) :-
    text_cache(Cache),
    (   trie_lookup(Cache, Literal, Text0)
    ->  Text = Text0
    ;   format(atom(Text), "~W",
               [Literal, [quoted(true), module(nmr_syntax), spacing(standard)]]),
        remember_text(Cache, Literal, Text)
    ).

%!  literal_texts(+Literals:list, -Texts:list(atom)) is det.
%
%   maplist(literal_atom, Literals, Texts), fetching the cache once.

literal_texts(Literals, Texts) :-
    text_cache(Cache),
    texts(Literals, Cache, Texts).

%!  first_texts_reversed(+N, +Literals:list, -Texts:list(atom)) is det.
%
%   The texts of the first N Literals, in reverse order (a list kept most
%   recent first, written in the order it grew), in one pass.

first_texts_reversed(N, Literals, Texts) :-
    text_cache(Cache),
    texts_reversed(N, Literals, Cache, [], Texts).

%!  texts_reversed(+N, +Literals, +Cache, +Acc, -Texts) is det.
%
%   first_texts_reversed/3 with the text cache Cache, followed by Acc.

texts_reversed(N, Ls, Cache, Acc, Texts) :-
    (   N =:= 0
    ->  Texts = Acc
    ;   Ls = [L|Ls1],
        N1 is N - 1,
        (   trie_lookup(Cache, L, T)
        ->  texts_reversed(N1, Ls1, Cache, [T|Acc], Texts)
        ;   literal_atom(L, T),
            text_cache(Cache1),
            texts_reversed(N1, Ls1, Cache1, [T|Acc], Texts)
        )
    ).

%!  texts(+Literals, +Cache, -Texts) is det.
%
%   literal_texts/2 with the text cache Cache (written texts may replace
%   it: text_cache/1 gives the one in force).

texts([], _, []).
texts([L|Ls], Cache, [T|Ts]) :-
    (   trie_lookup(Cache, L, T0)
    ->  T = T0,
        texts(Ls, Cache, Ts)
    ;   literal_atom(L, T),
        text_cache(Cache1),
        texts(Ls, Cache1, Ts)
    ).

%   The texts of the literals written lately, in a trie (text_cache/1 of
%   nmr_engine_state, of the thread that writes): the same literals come
%   back every decision cycle, and writing a term costs far more than
%   finding it here.  The cache is replaced by an empty one when it holds
%   max_cached_texts/1.  Only ground literals are cached (a trie holds
%   variants, not instances).

%!  max_cached_texts(-Max) is det.
%
%   As with the store's trie (max_released/1 in nmr_extension), a literal
%   holding a number computed from the observations is new almost every
%   cycle: the bound is what keeps the cache (and the atoms it holds) to a
%   few MB over a long run, and 20,000 is far above the texts that recur.

max_cached_texts(20000).

%!  remember_text(+Cache, +Literal, +Text) is det.
%
%   Keeps Text as the text of Literal when it is ground, in Cache or, when
%   Cache holds max_cached_texts/1, in a new one.

remember_text(Cache, Literal, Text) :-
    (   ground(Literal)
    ->  trie_property(Cache, value_count(N)),
        max_cached_texts(Max),
        (   N >= Max
        ->  new_text_cache(Cache1)
        ;   Cache1 = Cache
        ),
        trie_insert(Cache1, Literal, Text)
    ;   true
    ).

%!  complement(+Literal, -Complement) is det.
%
%   The complement of P is ~P and that of ~P is P.

complement(~(A), A) :- !.
complement(A, ~(A)).

%!  literal_key(+Literal, -Key) is det.
%
%   Key names Literal's sign, predicate name and arity: literals that can
%   unify have the same key.

literal_key(~(A), n(N, Ar)) :- !, functor(A, N, Ar).
literal_key(A, p(N, Ar)) :- functor(A, N, Ar).
