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
            literal_key/2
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
    nmr_read_options(_, Options),
    catch(term_string(Term, Text, Options), E, true),
    (   var(E)
    ->  true
    ;   syntax_message(E, Why),
        format(string(Msg), "literal \"~w\": syntax error: ~w", [Text, Why]),
        throw(nmr_error(syntax, Msg))
    ),
    (   var(Term)
    ->  format(string(Msg), "literal \"~w\" is empty or a variable", [Text]),
        throw(nmr_error(invalid_argument, Msg))
    ;   \+ ground(Term)
    ->  format(string(Msg), "literal \"~w\" is not ground", [Text]),
        throw(nmr_error(invalid_argument, Msg))
    ;   literal(Term)
    ->  Literal = Term
    ;   format(string(Msg), "\"~w\" is not a literal (P or ~~P)", [Text]),
        throw(nmr_error(invalid_argument, Msg))
    ).

syntax_message(error(syntax_error(What), _), Why) :-
    !,
    format(string(Why), "~w", [What]).
syntax_message(E, Why) :-
    message_to_codes(E, Why).

message_to_codes(E, Text) :-
    catch(( message_to_codes_(E, Text) ), _, format(string(Text), "~q", [E])).

message_to_codes_(E, Text) :-
    '$messages':translate_message(E, Lines, []),
    with_output_to(string(Text), print_message_lines(current_output, '', Lines)).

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

atom_literal(A) :-
    callable(A),
    \+ connective(A),
    A \== true,
    A \== false.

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

texts([], _, []).
texts([L|Ls], Cache, [T|Ts]) :-
    (   trie_lookup(Cache, L, T0)
    ->  T = T0,
        texts(Ls, Cache, Ts)
    ;   literal_atom(L, T),
        text_cache(Cache1),
        texts(Ls, Cache1, Ts)
    ).

%   The texts of the literals written lately, in a trie (the global
%   variable nmr_texts, of the thread that writes): the same literals come
%   back every decision cycle, and writing a term costs far more than
%   finding it here.  The cache is replaced by an empty one when it holds
%   max_cached_texts/1.  Only ground literals are cached (a trie holds
%   variants, not instances).

text_cache(Cache) :-
    (   nb_current(nmr_texts, Cache0)
    ->  Cache = Cache0
    ;   new_text_cache,
        nb_getval(nmr_texts, Cache)
    ).

new_text_cache :-
    trie_new(Cache),
    nb_setval(nmr_texts, Cache).

%   As with the store's trie (max_released/1 in nmr_extension), a literal
%   holding a number computed from the observations is new almost every
%   cycle: the bound is what keeps the cache (and the atoms it holds) to a
%   few MB over a long run, and 20,000 is far above the texts that recur.

max_cached_texts(20000).

remember_text(Cache, Literal, Text) :-
    (   ground(Literal)
    ->  trie_property(Cache, value_count(N)),
        max_cached_texts(Max),
        (   N >= Max
        ->  new_text_cache,
            nb_getval(nmr_texts, Cache1)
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
