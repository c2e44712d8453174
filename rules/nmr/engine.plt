:- begin_tests(nmr_engine).

:- use_module(engine).

%   A Prolog error that is not the engine's own is told as SWI-Prolog
%   prints it, without a line break at the end; a resource error by its
%   term.

test(prolog_error_as_printed,
     Reply == error(prolog, "foo/2: Type error: `integer' expected, found `a' (an atom)")) :-
    nmr_engine:error_reply(error(type_error(integer, a), context(foo/2, _)),
                           Reply).

test(resource_error_by_term, Code == resource) :-
    nmr_engine:error_reply(error(resource_error(memory), _), error(Code, _)).

test(resource_error_in_text_only, Code == prolog) :-
    nmr_engine:error_reply(error(domain_error(module_header, resource_error), _),
                           error(Code, _)).

:- end_tests(nmr_engine).
