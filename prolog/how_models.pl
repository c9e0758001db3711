:- module(how_models,
          [ kb_open/1,                  % +Options
            kb_open/2,                  % +Options, -KB
            kb_default/1,               % -KB
            kb_close/0,
            kb_close/1,                 % +KB
            kb_feature/1,               % ?Feature
            kb_location/1,              % -Location
            kb_location/2,              % +KB, -Location
            kb_size/1,                  % -Count
            kb_size/2,                  % +KB, -Count
            kb_statistics/1,            % ?Statistic
            kb_statistics/2,            % +KB, ?Statistic
            kb_set_option/1,            % +Option
            kb_set_option/2,            % +KB, +Option
            kb_option/1,                % ?Option
            kb_option/2,                % +KB, ?Option
            owl_assert/3,               % +S, +P, +O
            owl_assert/4,               % +KB, +S, +P, +O
            owl_retract/3,              % +S, +P, +O
            owl_retract/4,              % +KB, +S, +P, +O
            owl_assert_all/1,           % +Triples
            owl_assert_all/2,           % +KB, +Triples
            owl_has/3,                  % ?S, ?P, ?O
            owl_has/4,                  % +KB, ?S, ?P, ?O
            kb_short/2,                 % ?IRI, ?Short
            kb_short/3,                 % +KB, ?IRI, ?Short
            kb_load/1,                  % +File
            kb_load/2,                  % +KB, +File
            kb_save/1,                  % +File
            kb_save/2,                  % +KB, +File
            kb_sparql/2,                % +Query, -Row
            kb_sparql/3,                % +KB, +Query, -Row
            kb_sparql_update/1,         % +Update
            kb_sparql_update/2,         % +KB, +Update
            kb_to_rdf_db/0,
            kb_to_rdf_db/1,             % +KB
            kb_load_segments/1,         % +File
            kb_load_segments/2,         % +KB, +File
            kb_load_tum/1,              % +Dir
            kb_load_tum/2,              % +KB, +Dir
            kb_load_mocap/1,            % +FileOrDir
            kb_load_mocap/2,            % +FileOrDir, +Options
            kb_load_mocap/3,            % +KB, +FileOrDir, +Options
            action_model/1,             % ?Model
            action_model/2,             % +KB, ?Model
            action_model_status/2,      % +Model, -Status
            action_model_status/3,      % +KB, +Model, -Status
            action_model_learn/1,       % +Model
            action_model_learn/2,       % +KB, +Model
            action_model_rule/3,        % ?Model, -Conditions, -Cluster
            action_model_rule/4,        % +KB, ?Model, -Conditions, -Cluster
            action_model_cluster/3,     % ?Model, ?Cluster, -Info
            action_model_cluster/4,     % +KB, ?Model, ?Cluster, -Info
            action_model_instance/2,    % ?Model, ?Individual
            action_model_instance/3,    % +KB, ?Model, ?Individual
            select_trajectory/4,        % +Model, +Context, -Cluster, -Trajectory
            select_trajectory/5,        % +KB, +Model, +Context, -Cluster, -Trajectory
            select_path/6,              % +Model, +Context, +Options, -Cluster, -Path, -Corridor
            select_path/7,              % +KB, +Model, +Context, +Options, -Cluster, -Path, -Corridor
            classify_trajectory/3,      % +Model, +Trajectory, -Cluster
            classify_trajectory/4,      % +KB, +Model, +Trajectory, -Cluster
            predict_context/3,          % +Model, +Trajectory, -Distribution
            predict_context/4,          % +KB, +Model, +Trajectory, -Distribution
            op(110, xfx, @),            % as library(semweb/rdf11)
            op(650, xfx, ^^)
          ]).
:- use_module(library(lists)).
:- use_module(library(option)).
:- use_module(library(error)).
:- use_module(library(semweb/rdf_db), [rdf_assert/4, rdf_retractall/4]).

/** <module> How-models: a knowledge base of human reaching movements

This module is the SWI-Prolog face of the howmodels Rust library (Nyga, Tenorth, Beetz:
"How-Models of Human Reaching Movements in the Context of Everyday Manipulation Activities"). It
keeps an RDF store (oxigraph, in the Rust library), lets KnowRob-style code assert the paper's
action models with owl_assert/3, learns them automatically (CLUSTERTRAJ on the trajectories of
the training set, then rules from observables to clusters), and answers with the learned
models: select_trajectory/4 for a robot (context -> trajectory), classify_trajectory/3 and
predict_context/3 for observing humans (trajectory -> cluster -> context).

The paper's listing (section V) works verbatim, after loading some data:

```
?- kb_load_segments('reaching.jsonl'),
   owl_assert(reachTrajModel, type, 'ActionModel'),
   owl_assert(reachTrajModel, forAction, reachTraj),
   owl_assert(reachTraj, type, 'Restriction'),
   owl_assert(reachTraj, onProperty, type),
   owl_assert(reachTraj, hasValue, 'Reaching'),
   owl_assert(reachTrajModel, observable, objectActedOn),
   owl_assert(reachTrajModel, observable, bodyPartsUsed),
   owl_assert(reachTrajModel, predictable, trajectory-Mean),
   select_trajectory(reachTrajModel, [objectActedOn='Cup', bodyPartsUsed='LeftHand'], C, T).
```

## Loading the foreign library

The module loads the Rust library `libhowmodels.so` (built with `cargo build --features prolog`,
release or debug) from the first of:

  1. the file named by the environment variable `HOWMODELS_FOREIGN` (an error when it does not
     exist);
  2. `target/release/libhowmodels.so`, then `target/debug/libhowmodels.so`, under the repository
     root (the directory above this file);
  3. `$CARGO_TARGET_DIR/release/libhowmodels.so`, then `$CARGO_TARGET_DIR/debug/libhowmodels.so`;
  4. `foreign(howmodels)` on SWI's `file_search_path/2` (a pack installation).

So `swipl` started at the repository root loads it with `?- use_module(prolog/how_models).`
after a build.

## Names

Subjects, predicates and objects may be given as

  - short names, resolved through a fixed table: rdf (`type`, `first`, `rest`, `nil`,
    `Property`), rdfs (`subClassOf`, `subPropertyOf`, `label`, `comment`, `domain`, `range`), owl
    (`Class`, `Restriction`, `onProperty`, `hasValue`, `someValuesFrom`, `allValuesFrom`,
    `equivalentClass`, `intersectionOf`, `unionOf`, `ObjectProperty`, `DatatypeProperty`,
    `AnnotationProperty`, `NamedIndividual`, `Thing`, `Ontology`, `imports`, `sameAs`), the
    action-model vocabulary `http://ias.cs.tum.edu/kb/actionmodel.owl#` (`ActionModel`,
    `Prediction`, `Feature`, `forAction`, `observable`, `predictable`, and AM-EvA's
    `byActionmodel`, `forSituation`, `toAction`, `toSituation`, `withProbability`), this project's vocabulary
    `http://howmodels.org/ontology/howmodels.owl#` (`trajectory`, `trajectory-Mean`,
    `TrajectoryCluster`, `clusterId`, ...) and the KnowRob terms of the paper
    (`http://ias.cs.tum.edu/kb/knowrob.owl#`: `Reaching`, `Cup`, `DinnerPlate`, `LeftHand`,
    `objectActedOn`, `bodyPartsUsed`, `startTime`, ...), or in `http://knowrob.org/kb/knowrob.owl#`
    when the knowledge base is set to that namespace (kb_set_option/1,
    `knowrob_namespace`). Any other short name is an individual
    of the instance namespace `http://howmodels.org/kb/instance#` (so `reachTrajModel` and
    `reachTraj` of the listing live there);
  - a term `A-B` (the listing's `trajectory-Mean`) is the short name `'A-B'`. Written
    verbatim in Prolog source, the listing's `Mean` is a variable: a term `A-Var` with Var
    unbound is read as `A-Mean` (so the listing works as printed);
  - prefixed names `Prefix:Local` with a prefix among `rdf`, `rdfs`, `owl`, `xsd`, `knowrob`,
    `actionmodel` (alias `am`), `howmodels` (alias `hm`) and `inst` (also as one atom
    `'knowrob:Cup'`);
  - full IRIs (atoms containing `://` or starting with `urn:`), validated;
  - blank nodes `'_:id'`;
  - literals as library(semweb/rdf11) writes them: `"text"` (xsd:string), `Value^^Type`,
    `"text"@Lang`, integers (xsd:integer), floats (xsd:double), and also rdf_db's
    `literal(...)` forms.

Names are validated (letters, digits, `_`, `-`, `.`), IRIs are parsed, and the store is used
through oxigraph's typed API, so no name can inject SPARQL or Turtle. Answers carry full IRIs
and rdf11-style literals; kb_short/2 converts.

## When models learn

A model learns as soon as its spec is complete (type `ActionModel`, a `forAction` class or
restriction with `onProperty` and `hasValue` or `someValuesFrom`, an `observable`, a
`predictable`): with the listing, at its eighth line. `someValuesFrom` is how SOMA (KnowRob 2's
vocabulary) describes an action: `forAction` the restriction `dul:executesTask some
soma:Reaching` trains on the `dul:Action`s that execute a Reaching task, its observables may be
SOMA's properties (`soma:involvesArtifact`, `soma:involvesEffector`), and the learned classes
are written under `dul:Action` and the restriction, with the data's own classes
(`soma:Cup`). action_model_instance/2 gives a model's training set. Later changes of the spec relearn at once. New training data only
makes the model `stale` (action_model_status/2); the next query (select, classify, predict,
rules, clusters) relearns first. Learning writes its results (cluster classes, rule classes,
the clustering tree and rules as JSON literals) in one transaction. A failure to learn does not
make owl_assert/3 fail: the status becomes failed(Message), and `stale` once the store
changes (the next query tries again).

## Asking a model through the knowledge base (AM-EvA's Prediction)

As in AM-EvA, a question to a model can be a `Prediction` individual, and its answer triples:

```
?- owl_assert(sit_1, objectActedOn, 'Cup'), owl_assert(sit_1, bodyPartsUsed, 'LeftHand'),
   owl_assert(pred_1, type, 'Prediction'),
   owl_assert(pred_1, byActionmodel, reachTrajModel),
   owl_assert(pred_1, forSituation, sit_1),          % or forAction(A), A carrying a context
   owl_has(pred_1, toAction, Cluster),               % the cluster class select_trajectory/4 gives
   owl_has(Cluster, 'trajectory-Mean', Mean),        % its mean trajectory (a literal)
   owl_has(pred_1, withProbability, P).              % the rule's confidence
```

`forAction A` with an action that has a trajectory (`howmodels:trajectory`) asks the other
way: `toAction` is its cluster (classify_trajectory/3), `toSituation` a node carrying the most
probable context of that cluster (`<pred>_situation objectActedOn ...`), `withProbability` that
context's share of the cluster. A prediction that cannot be answered has only
`predictionError` (a string saying why). The answers are materialised: written when the
prediction (its question node, or an individual that node points to) changes and rewritten,
in the same transaction, whenever the model relearns, so owl_has/3, kb_sparql/2 and, after
kb_to_rdf_db/0, rdf_has/3 read them alike. A model made stale by new data answers as last
learned until its next query or action_model_learn/1.

## Next to KnowRob's owl.pl

KnowRob's `owl.pl` (module t20_owl) and SWI-Prolog's old semweb OWL library export owl_has/3
too. To load both into `user`, import this module without it, under another name if wanted:

```
?- use_module(library(how_models), except([owl_has/3 as kb_owl_has])),
   use_module(owl).                       % KnowRob's owl_has/3, owl_individual_of/2, ...
```

The paper's listing needs only owl_assert/3; how_models:owl_has/3 stays callable qualified.

## Knowledge bases as handles

kb_open/2 opens a knowledge base as a handle KB (a blob `<howmodels_kb>(...)`); the default
knowledge base, which kb_open/1 opens and the plain forms of the predicates use, is a handle
too (kb_default/1 gives it). Every predicate that reads or writes a knowledge base has a form
with the handle first, one argument longer: owl_assert/4, owl_has/4, kb_sparql/3, kb_load/2,
kb_save/2, kb_set_option/2, kb_to_rdf_db/1, kb_load_segments/2, kb_load_tum/2,
kb_load_mocap/3, action_model_status/3, select_trajectory/5, ... Each knowledge base keeps its
own options, its KnowRob namespace among them (names given to a handle resolve with the
handle's namespace), and its own learned models: learning works on every handle, whatever its
store, several in one process.

## Errors

Errors are exceptions error(Formal, Context) as SWI-Prolog's own predicates raise them; unless
said otherwise Context is context(Name/Arity, Message), Name/Arity the predicate called:

  - instantiation_error: an unbound argument that needs a value (a triple to assert or retract
    must be ground);
  - type_error(Type, Culprit): a term of the wrong shape (`rdf_term`, `rdf_resource`, `list`,
    `trajectory`, `kb`, ...);
  - domain_error(Domain, Culprit): a value outside the known ones: an unknown option
    (`kb_open_option`, `kb_option`, `mocap_option`, the last also for a value out of range),
    a KnowRob namespace that is not one (`knowrob_namespace`), an IRI that does not parse
    (`iri`), a name that is no local name (`rdf_local_name`), a language tag that is not one
    (`language_tag`), a SPARQL Update given to kb_sparql/2 (`sparql_query`) or a query given
    to kb_sparql_update/1 (`sparql_update`);
  - existence_error(source_sink, File) and permission_error(open, source_sink, File) for a file
    that does not exist or cannot be opened, as open/3 raises them (kb_save/1 into a directory
    that does not exist, ...); existence_error(directory, Dir) and permission_error(create,
    directory, Dir) for a directory; existence_error(kb, KB) for a closed handle;
    existence_error(rdf_prefix, Prefix) for a prefix `Prefix:Local` that is not known (as
    rdf_global_id/2 raises it); permission_error(close, kb, KB) for a handle that a query still
    iterates over;
  - syntax_error(sparql(Message)) for a SPARQL syntax error, Message saying where (line,
    column) and what was expected; its Context is string(Text, CharNo), as for SWI's syntax
    errors in a text, CharNo the characters before the error (print_message/2 shows the text
    with `** here **` at the error);
  - howmodels_error(Kind) only where no ISO or SWI error fits (Kind one of io, parse, segment,
    param, model, kb, sparql): what only this library can say (a file's content that is not
    what its format says, a model that cannot learn, a value out of a learning parameter's
    range, an error of a SPARQL server), the message saying what and where.
*/

:- multifile prolog:error_message//1.
prolog:error_message(howmodels_error(Kind)) -->
    [ 'howmodels (~w)'-[Kind] ].

%   The warnings of kb_load_mocap/1,2,3 (a message_hook/3 sees the terms, documented there).
:- multifile prolog:message//1.
prolog:message(howmodels(mocap_skipped(_File, Reason))) -->
    { arg(1, Reason, Message) },
    [ 'kb_load_mocap: skipped ~w'-[Message] ].
prolog:message(howmodels(mocap_warning(Dir, Text))) -->
    [ 'kb_load_mocap: ~w: ~w'-[Dir, Text] ].
prolog:message(howmodels(mocap_summary(Dir, Files, Skipped))) -->
    { length(Skipped, N),
      findall(Order-P, ( member(_-P, Skipped), problem_order(P, Order) ), Ps0),
      sort(Ps0, Ps),
      findall(Count-What-Names,
              ( member(_-P, Ps),
                ( mocap_problem(P, What) -> true ; What = P ),
                findall(Name, member(Name-P, Skipped), Names),
                length(Names, Count) ),
              Parts) },
    [ 'kb_load_mocap: ~w: skipped ~d of ~d file(s): '-[Dir, N, Files] ],
    mocap_parts(Parts).

mocap_parts([]) --> [].
mocap_parts([Count-What-Names|Parts]) -->
    { atomic_list_concat(Names, ', ', List) },
    [ '~d ~w (~w)'-[Count, What, List] ],
    (   { Parts == [] }
    ->  []
    ;   [ '; ' ],
        mocap_parts(Parts)
    ).

problem_order(P, Order) :-
    findall(Q, mocap_problem(Q, _), Qs),
    (   nth1(I, Qs, P)
    ->  Order = I
    ;   Order = 99                      % a problem this table does not know: last, by its name
    ).

%   The problems of a file that cannot be used, as the summary says them (the command line's,
%   howmodels_io::mocap::Problem::describe).
mocap_problem(unreadable,  'unreadable or malformed').
mocap_problem(labels,      'name without labels').
mocap_problem(markers,     'markers not in the file').
mocap_problem(gap,         'marker gap not filled').
mocap_problem(no_movement, 'no movement').
mocap_problem(other,       'refused').


		 /*******************************
		 *     LOADING THE LIBRARY      *
		 *******************************/

:- dynamic foreign_loaded/1.

repo_root(Root) :-
    source_file(how_models:repo_root(_), File),
    file_directory_name(File, PlDir),
    file_directory_name(PlDir, Root).

%   installed_pack_library(-File) is semidet.
%
%   True when this module was loaded from an installed pack (pack_install/1,2 attached the
%   directory it lives in) and File is that pack's own foreign library, lib/<arch>/howmodels.so,
%   which pack_install built and stripped. An installed pack never falls back to a build tree
%   (a copied target/release link would point into someone's cargo cache).

installed_pack_library(File) :-
    repo_root(Root),
    catch('$pack':pack(howmodels, PackDir), _, fail),
    same_file(PackDir, Root),
    !,
    current_prolog_flag(arch, Arch),
    current_prolog_flag(shared_object_extension, Ext),
    atomic_list_concat([Root, '/lib/', Arch, '/howmodels.', Ext], File).

candidate(File) :-
    getenv('HOWMODELS_FOREIGN', File),
    File \== ''.
candidate(File) :-
    repo_root(Root),
    member(Build, [release, debug]),
    atomic_list_concat([Root, target, Build, 'libhowmodels.so'], /, File).
candidate(File) :-
    getenv('CARGO_TARGET_DIR', Dir),
    Dir \== '',
    member(Build, [release, debug]),
    atomic_list_concat([Dir, Build, 'libhowmodels.so'], /, File).

load_howmodels_foreign :-
    foreign_loaded(_),
    !.
load_howmodels_foreign :-
    getenv('HOWMODELS_FOREIGN', File),
    File \== '',
    \+ exists_file(File),
    !,
    existence_error(file, File).        % named explicitly: no silent fallback
load_howmodels_foreign :-
    \+ getenv('HOWMODELS_FOREIGN', _),
    installed_pack_library(File),
    !,
    (   exists_file(File)
    ->  load_foreign_library(File),
        assertz(foreign_loaded(File))
    ;   existence_error(foreign_library,
                        File-'the installed pack has no foreign library: pack_rebuild(howmodels)')
    ).
load_howmodels_foreign :-
    candidate(File),
    exists_file(File),
    !,
    load_foreign_library(File),
    assertz(foreign_loaded(File)).
load_howmodels_foreign :-
    catch(load_foreign_library(foreign(howmodels)), _, fail),
    !,
    assertz(foreign_loaded(foreign(howmodels))).
load_howmodels_foreign :-
    existence_error(foreign_library,
                    'libhowmodels.so (set HOWMODELS_FOREIGN or run `cargo build --release --features prolog`)').

:- initialization(load_howmodels_foreign, now).


		 /*******************************
		 *          THE STORE           *
		 *******************************/

%!  kb_open(+Options) is det.
%
%   Opens a new default knowledge base, closing the current one. Options:
%
%     - memory: in memory (the default; kb_open([]) is the same);
%     - directory(+Dir): a persistent store in Dir (created if needed). Needs a library built
%       with the cargo feature `rocksdb` (see kb_feature/1); otherwise this raises
%       howmodels_error(kb) saying so. Every owl_assert/3 that returned is kept when the
%       process dies;
%     - knowrob_namespace(+IRI): the KnowRob namespace of short names, loaders and learned
%       OWL, as kb_set_option/1 sets it (the default is the paper's);
%     - sparql(+URL): the knowledge base on a SPARQL 1.1 server, URL its query endpoint
%       (Oxigraph server: `http://HOST:PORT/query`, Virtuoso: `http://HOST:PORT/sparql`),
%       shared with every process that opens the same server and graph. With it:
%       update(+URL), the update endpoint where it differs (Oxigraph server: `/update`);
%       store(+URL), the Graph Store endpoint (`/store`, Virtuoso `/sparql-graph-crud`);
%       graph(+IRI), the named graph holding the knowledge base on the server (default
%       `http://howmodels.org/kb/graph`); user(+U) and password(+P), for a server that asks
%       for HTTP basic or digest authentication (default: the environment variables
%       `HOWMODELS_SPARQL_USER` and `HOWMODELS_SPARQL_PASSWORD`; never put them in a file of
%       the repository); timeout(+Seconds), the longest wait for the server to start answering
%       a request. A server that does not answer at kb_open raises howmodels_error(sparql) naming
%       the endpoint and the cause, and the current knowledge base stays open. Later errors
%       (the server gone, a time-out, an error answer, bad credentials, an answer that is not
%       SPARQL results) raise howmodels_error(sparql) naming the endpoint; the handle works again
%       once the server is back. Each write (a triple, owl_assert_all/1, kb_load/1, a learned
%       model, kb_sparql_update/1) is one update request: another process sees all of it or
%       nothing. Blank nodes read from a server cannot be used in later patterns or retractions
%       (an error says so).
%
%   Every option is checked before the current knowledge base changes: the current one stays
%   open when the new one cannot be opened (except the same directory, which must be let go
%   of first). Without kb_open/1, an in-memory knowledge base is opened on first use.
%
%   Errors: instantiation_error for an unbound option or value; type_error(list, Options);
%   type_error(atomic, V) for a directory, URL, graph, user or password that is not atomic;
%   type_error(atom, NS) and domain_error(knowrob_namespace, NS) for a knowrob_namespace that
%   is not one of the two KnowRob namespaces; type_error(number, S) and
%   domain_error(positive_number, S) for a timeout; domain_error(iri, G) for a graph that is no
%   IRI; domain_error(kb_open_option, O) for an unknown option; existence_error(directory,
%   Dir) and permission_error(create, directory, Dir) for a directory that cannot be made, as
%   make_directory/1 raises them; howmodels_error(sparql) for a server that does not answer;
%   howmodels_error(kb) for a store that cannot be opened otherwise (a build without RocksDB,
%   a directory another process holds).

kb_open(Options) :-
    must_be(list, Options),
    hm_open(Options).

%!  kb_open(+Options, -KB) is det.
%
%   Opens another knowledge base, as a handle KB (a blob `<howmodels_kb>(...)`), with the
%   options of kb_open/1; the default knowledge base stays as it is. Every predicate on a
%   knowledge base has a form that takes a handle as its first argument (owl_assert/4,
%   owl_has/4, kb_sparql/3, kb_load/2, kb_save/2, kb_set_option/2, kb_load_mocap/3,
%   action_model_status/3, select_trajectory/5, ...). Each handle keeps its own options and
%   KnowRob namespace (names given to it resolve with its namespace) and its own learned
%   models.
%
%   Errors: those of kb_open/1, and uninstantiation_error(KB) when KB is bound.

kb_open(Options, KB) :-
    must_be(list, Options),
    must_be(var, KB),
    hm_open_handle(Options, KB).

%!  kb_default(-KB) is det.
%
%   KB is the handle of the default knowledge base (opened in memory if none is open): the
%   plain forms of the predicates are the handle forms on it. It is closed by kb_close/0,
%   kb_close/1 or the next kb_open/1.
%
%   Errors: none (a KB bound to anything but the handle fails).

kb_default(KB) :-
    hm_default(KB0),
    KB = KB0.

%!  kb_close is det.
%
%   Closes the default knowledge base (flushing a persistent one). The next use opens a fresh
%   in-memory one. Unlike kb_close/1 it does not refuse while a query iterates over it: such a
%   query keeps reading the snapshot it holds (so that a cleanup can always close).
%
%   Errors: howmodels_error(kb) when a persistent store cannot be flushed (it is closed all
%   the same).

kb_close :-
    hm_close.

%!  kb_close(+KB) is det.
%
%   Closes the handle KB (flushing a persistent store).
%
%   Errors: permission_error(close, kb, KB) while a query (owl_has/4, kb_sparql/3) still
%   iterates over it (cut or finish it first); existence_error(kb, KB) when it is closed
%   already; instantiation_error and type_error(kb, KB) as must_be/2.

kb_close(KB) :-
    must_be_kb(KB),
    hm_statistics(KB, Open, _, _),
    (   Open > 0
    ->  permission_error(close, kb, KB)
    ;   hm_close_handle(KB)
    ->  true
    ;   existence_error(kb, KB)
    ).

%   An open handle: an instantiation error when unbound, type_error(kb, KB) when not a
%   handle, existence_error(kb, KB) when closed.
must_be_kb(KB) :-
    (   var(KB)
    ->  instantiation_error(KB)
    ;   blob(KB, howmodels_kb)
    ->  (   hm_handle_open(KB)
        ->  true
        ;   existence_error(kb, KB)
        )
    ;   type_error(kb, KB)
    ).

%!  kb_feature(?Feature) is nondet.
%
%   Features of the loaded library: `prolog` always, `rocksdb` when persistent knowledge bases
%   can be opened. Raises no error.

kb_feature(F) :-
    hm_features(Fs),
    member(F, Fs).

%!  kb_location(-Location) is det.
%!  kb_location(+KB, -Location) is det.
%
%   `memory`, directory(Dir), or sparql(Endpoint, Graph) for a knowledge base on a server.
%   Errors: those of the handle (kb_close/1).

kb_location(L) :-
    hm_location(default, L).

kb_location(KB, L) :-
    must_be_kb(KB),
    hm_location(KB, L).

%!  kb_size(-Count) is det.
%!  kb_size(+KB, -Count) is det.
%
%   Number of triples in the store. Errors: howmodels_error(sparql) when a server does not
%   answer; those of the handle.

kb_size(N) :-
    hm_len(default, N).

kb_size(KB, N) :-
    must_be_kb(KB),
    hm_len(KB, N).

%!  kb_statistics(?Statistic) is nondet.
%!  kb_statistics(+KB, ?Statistic) is nondet.
%
%   Statistics of the reads of the knowledge base: cursors(N), the owl_has/3 and kb_sparql/2
%   calls still open (each keeps its snapshot of the store until it gave its last answer,
%   failed, raised or was cut), and decoded(N), the answers they decoded so far (one ahead of
%   the answers given), and compactions(N), the rebuilds of the in-memory store that freed
%   what removed triples held. Errors: those of the handle.

kb_statistics(S) :-
    statistic(S, default).

kb_statistics(KB, S) :-
    must_be_kb(KB),
    statistic(S, KB).

statistic(cursors(N), KB) :-
    hm_statistics(KB, N, _, _).
statistic(decoded(N), KB) :-
    hm_statistics(KB, _, N, _).
statistic(compactions(N), KB) :-
    hm_statistics(KB, _, _, N).

%!  kb_set_option(+Option) is det.
%!  kb_set_option(+KB, +Option) is det.
%
%   Sets a learning option of the knowledge base, used by the next learning (it does not
%   relearn). Options (kb_option/1 lists them with their current values; right after kb_open/1
%   these are the defaults, which the Rust crates define once: ClusterParams, Preprocess and
%   LearnParams of howmodels-core): paper_stop(Bool) (the paper's cohesion-threshold stop rule
%   instead of the default one), separation_min_gain(Float), separation_sigmas(Float),
%   relative_threshold(Float) and relative_floor(Float) (the default rule's leaf threshold: this
%   share of the root's cohesion, at least the floor), cluster_threshold(Float) (the paper's
%   cohesion threshold), cluster_dims(Int) (components
%   per split), hopkins_min(Float), remove_outliers(Bool), outlier_sigma(Float),
%   min_split_size(Int), cluster_seed(Int), promp_basis(Int) (basis functions of each
%   cluster's movement primitive, 0 for none; select_path/6), trim_start(Float), trim_end(Float), resample(Int or
%   none), shoulder_frame(Bool), align_end(Bool), min_support(Int) and confidence_factor(Float)
%   (the rule learner's), and knowrob_namespace(IRI): the KnowRob namespace that KnowRob short
%   names (`Reaching`, `Cup`, `objectActedOn`, ...) and the prefix `knowrob:` resolve to, that
%   kb_load_segments/1 and kb_load_tum/1 write and that learned models use, either
%   `'http://ias.cs.tum.edu/kb/knowrob.owl#'` (the paper's, the default) or
%   `'http://knowrob.org/kb/knowrob.owl#'` (KnowRob from ROS hydro on). Training data, specs
%   and contexts are read under both namespaces whatever it is. Options belong to the
%   knowledge base: kb_open/1 resets them, and each handle has its own.
%
%   Errors: instantiation_error for an unbound option or value; type_error(compound, Option);
%   domain_error(option, Option) when it is not Name(Value); domain_error(kb_option, Option)
%   for an unknown option; type_error(option_value, V) for a value that is not a number,
%   true, false or none; domain_error(knowrob_namespace, IRI) for a namespace that is not
%   KnowRob's; howmodels_error(param) for a clustering value out of its range, naming it
%   (refused when set, not at the next learning).

kb_set_option(Option) :-
    set_option(default, Option).

kb_set_option(KB, Option) :-
    must_be_kb(KB),
    set_option(KB, Option).

set_option(KB, Option) :-
    must_be(compound, Option),
    (   Option =.. [Name, Value]
    ->  hm_set_option(KB, Name, Value)
    ;   domain_error(option, Option)        % not Name(Value): an error, not a silent failure
    ).

%!  kb_option(?Option) is nondet.
%!  kb_option(+KB, ?Option) is nondet.
%
%   The current learning options, as Name(Value) terms. Errors: those of the handle.

kb_option(Option) :-
    hm_options(default, Options),
    member(Option, Options).

kb_option(KB, Option) :-
    must_be_kb(KB),
    hm_options(KB, Options),
    member(Option, Options).

%!  owl_assert(+S, +P, +O) is det.
%!  owl_assert(+KB, +S, +P, +O) is det.
%
%   Adds the triple S P O (names and literals as in the module doc). Runs the action-model
%   trigger: a complete model spec is learned before this returns.
%
%   Errors: instantiation_error when S, P or O is not ground; type_error(rdf_term, X) for a
%   term that is no name or literal, type_error(rdf_resource, X) for a literal as subject or
%   predicate; existence_error(rdf_prefix, Prefix); domain_error(iri, X),
%   domain_error(rdf_local_name, X), domain_error(language_tag, Tag),
%   domain_error(blank_node, X) for a name that does not make a term; howmodels_error(kb) for
%   other terms the store cannot hold (a blank node where an IRI is needed, a blank node on a
%   SPARQL server); howmodels_error(sparql) for a server's error.

owl_assert(S, P, O) :-
    hm_assert(default, S, P, O).

owl_assert(KB, S, P, O) :-
    must_be_kb(KB),
    hm_assert(KB, S, P, O).

%!  owl_assert_all(+Triples) is det.
%!  owl_assert_all(+KB, +Triples) is det.
%
%   Adds every t(S, P, O) of the list Triples (names as for owl_assert/3) in one transaction:
%   all of them or, when one is bad, none. The trigger runs once for every model the triples
%   touch, after they are all in. Errors: those of owl_assert/3 for an element;
%   instantiation_error for a partial list or an unbound element; type_error(list, Triples);
%   type_error(triple, X) for an element that is not t(S, P, O).

owl_assert_all(Triples) :-
    hm_assert_all(default, Triples).

owl_assert_all(KB, Triples) :-
    must_be_kb(KB),
    hm_assert_all(KB, Triples).

%!  owl_retract(+S, +P, +O) is det.
%!  owl_retract(+KB, +S, +P, +O) is det.
%
%   Removes the triple S P O if present (a model spec losing a part stops being learnable).
%   Errors: those of owl_assert/3.

owl_retract(S, P, O) :-
    hm_retract(default, S, P, O).

owl_retract(KB, S, P, O) :-
    must_be_kb(KB),
    hm_retract(KB, S, P, O).

%!  owl_has(?S, ?P, ?O) is nondet.
%!  owl_has(+KB, ?S, ?P, ?O) is nondet.
%
%   True for each triple of the store matching the pattern. Bound arguments are resolved like
%   owl_assert/3's; answers are full IRIs and rdf11-style literals (`Value^^Type`,
%   `"text"@Lang`). A partially bound object such as `X^^xsd:integer` is matched by
%   unification. Answers come one at a time from a snapshot of the store taken at the call
%   (the first answer costs the same whatever the store's size; asserts made while backtracking
%   are not seen, and are not blocked); the last answer leaves no choice point. Errors: those
%   of owl_assert/3 for a bound argument.

owl_has(S, P, O) :-
    hm_has(default, S, P, O).

owl_has(KB, S, P, O) :-
    must_be_kb(KB),
    hm_has(KB, S, P, O).

%!  kb_short(?IRI, ?Short) is det.
%!  kb_short(+KB, ?IRI, ?Short) is det.
%
%   Short is the shortest name that resolves to IRI in the knowledge base's namespace: a short
%   name of the table or of the instance namespace (an atom), `Prefix:Local`, or the IRI
%   itself. With only Short bound, IRI is its resolution. Errors: instantiation_error when both
%   are unbound; type_error(iri, IRI); those of owl_assert/3 for Short.

kb_short(IRI, Short) :-
    short(default, IRI, Short).

kb_short(KB, IRI, Short) :-
    must_be_kb(KB),
    short(KB, IRI, Short).

short(KB, IRI, Short) :-
    (   nonvar(IRI)
    ->  hm_short(KB, IRI, Short0),
        Short = Short0
    ;   nonvar(Short)
    ->  hm_resolve(KB, Short, IRI)
    ;   instantiation_error(kb_short(IRI, Short))
    ).

%!  kb_load(+File) is det.
%!  kb_load(+KB, +File) is det.
%
%   Loads an RDF file: `.ttl` Turtle, `.nt` N-Triples, `.rdf`, `.owl` or `.xml` RDF/XML
%   (including what rdf_save/2 writes: its DOCTYPE entities are expanded), `.nq`, `.trig`, in
%   one transaction. Errors: existence_error(source_sink, File) and
%   permission_error(open, source_sink, File) for a file that cannot be read;
%   howmodels_error(kb) for an unknown extension or a syntax error of the file (naming the
%   file and line); howmodels_error(io) for a file larger than 4 GiB.

kb_load(File) :-
    absolute_file_name(File, Abs, [access(read)]),
    hm_load(default, Abs, _).

kb_load(KB, File) :-
    must_be_kb(KB),
    absolute_file_name(File, Abs, [access(read)]),
    hm_load(KB, Abs, _).

%!  kb_save(+File) is det.
%!  kb_save(+KB, +File) is det.
%
%   Writes the store to File, format by extension as for kb_load/1. The file loads into a
%   plain SWI-Prolog with rdf_load/1. Errors: existence_error(source_sink, File) when its
%   directory does not exist (or File is a directory), permission_error(open, source_sink,
%   File) when it cannot be written, as open/3 raises them; howmodels_error(kb) for an unknown
%   extension; howmodels_error(io) for other write errors (a full disk).

kb_save(File) :-
    absolute_file_name(File, Abs),
    hm_save(default, Abs, _).

kb_save(KB, File) :-
    must_be_kb(KB),
    absolute_file_name(File, Abs),
    hm_save(KB, Abs, _).

%!  kb_sparql(+Query, -Row) is nondet.
%!  kb_sparql(+KB, +Query, -Row) is nondet.
%
%   Row is a row(V1, ...) term for each solution of the SPARQL SELECT Query (values in
%   projection order, rdf11-style; `'$null$'` when unbound). ASK gives one row(true^^...)
%   or row(false^^...); a SELECT of no variables gives the atom `row` for each solution (what
%   `Row =.. [row|Values]` makes, as library(semweb/sparql_client) builds its rows). The
%   prefixes rdf, rdfs, owl, xsd, knowrob, actionmodel / am, howmodels / hm and inst are
%   predeclared. Query is passed to the SPARQL parser as it is: build it from names with care
%   (or use owl_has/3, which cannot be injected into). Solutions are computed one at a time, as
%   owl_has/3's answers are.
%
%   Errors: instantiation_error for an unbound Query; type_error(text, Query);
%   syntax_error(sparql(Message)) with context string(Query, CharNo) for a syntax error;
%   domain_error(sparql_query, Query) for a SPARQL Update (kb_sparql_update/1 runs it) or a
%   CONSTRUCT or DESCRIBE query; howmodels_error(sparql) for a server's error.

kb_sparql(Query, Row) :-
    hm_sparql(default, Query, Row).

kb_sparql(KB, Query, Row) :-
    must_be_kb(KB),
    hm_sparql(KB, Query, Row).

%!  kb_sparql_update(+Update) is det.
%!  kb_sparql_update(+KB, +Update) is det.
%
%   Runs the SPARQL 1.1 Update Update (`INSERT DATA`, `DELETE DATA`, `DELETE/INSERT ...
%   WHERE`, `DELETE WHERE`, `CLEAR`, ...; several operations separated by `;`) in one
%   transaction (on a server: one request), with the prefixes of kb_sparql/2 predeclared. Its
%   default graph is the knowledge base's (on a server, the knowledge base's graph, see
%   kb_open/1). Afterwards the action-model trigger runs as after owl_assert/3: a model whose
%   spec the update changed relearns at once, the predictions it touched are answered anew, and
%   new training data make the models stale (the next query relearns). `LOAD` is for a server
%   (the embedded store loads files with kb_load/1), and on a server `CLEAR` / `DROP` of `ALL`
%   or `NAMED` graphs is refused (the server's other graphs are not this knowledge base's).
%
%   Errors: instantiation_error for an unbound Update; type_error(text, Update);
%   syntax_error(sparql(Message)) with context string(Update, CharNo) for a syntax error;
%   domain_error(sparql_update, Update) for a query (kb_sparql/2 answers it);
%   howmodels_error(kb) for an update the store refuses (`LOAD` in memory, `CLEAR ALL` on a
%   server, ...); howmodels_error(sparql) for a server's error.

kb_sparql_update(Update) :-
    hm_sparql_update(default, Update).

kb_sparql_update(KB, Update) :-
    must_be_kb(KB),
    hm_sparql_update(KB, Update).

%!  kb_to_rdf_db is det.
%!  kb_to_rdf_db(+KB) is det.
%
%   Copies the whole store into library(semweb/rdf_db), graph `howmodels` (replacing what an
%   earlier call copied there), so that rdf/3, rdf_has/3 and KnowRob's owl_has/3 or
%   owl_individual_of/2 see it. Errors: those of the handle; howmodels_error(sparql) for a
%   server's error.

kb_to_rdf_db :-
    to_rdf_db(default).

kb_to_rdf_db(KB) :-
    must_be_kb(KB),
    to_rdf_db(KB).

to_rdf_db(KB) :-
    hm_triples_db(KB, Triples),
    rdf_retractall(_, _, _, howmodels),
    forall(member(t(S, P, O), Triples),
           rdf_assert(S, P, O, howmodels)).

%!  kb_load_segments(+File) is det.
%!  kb_load_segments(+KB, +File) is det.
%
%   Asserts each segment of a segments JSON Lines file (howmodels::io::segments) as a
%   KnowRob-style action individual: `inst:Reaching_12 a knowrob:Reaching`, its trajectory
%   (and shoulders) as literals of datatype howmodels:trajectory, each observable value `V`
%   as a fresh object individual `inst:V_<action>` of class `knowrob:V` (hands too), and its
%   time points when the segment has a source; KnowRob terms in the knowledge base's
%   namespace. All or nothing: a bad file asserts none. Errors:
%   existence_error(source_sink, File), permission_error(open, source_sink, File);
%   howmodels_error(parse) or howmodels_error(segment) for a bad record (naming the file and
%   line).

kb_load_segments(File) :-
    absolute_file_name(File, Abs, [access(read)]),
    hm_load_segments(default, Abs, _).

kb_load_segments(KB, File) :-
    must_be_kb(KB),
    absolute_file_name(File, Abs, [access(read)]),
    hm_load_segments(KB, Abs, _).

%!  kb_load_tum(+Dir) is det.
%!  kb_load_tum(+KB, +Dir) is det.
%
%   Like kb_load_segments/1 for a recording in the TUM Kitchen layout. Errors:
%   existence_error(source_sink, Dir) for a directory that does not exist (as
%   absolute_file_name/3 raises it); howmodels_error(parse) or howmodels_error(io) for a
%   directory that is no TUM recording.

kb_load_tum(Dir) :-
    absolute_file_name(Dir, Abs, [file_type(directory)]),
    hm_load_tum(default, Abs, _).

kb_load_tum(KB, Dir) :-
    must_be_kb(KB),
    absolute_file_name(Dir, Abs, [file_type(directory)]),
    hm_load_tum(KB, Abs, _).

%!  kb_load_mocap(+FileOrDir) is det.
%!  kb_load_mocap(+FileOrDir, +Options) is det.
%!  kb_load_mocap(+KB, +FileOrDir, +Options) is det.
%
%   Like kb_load_segments/1 for motion-capture recordings (howmodels::io::mocap): a Vicon
%   Nexus trajectories `.csv`, a `.c3d` or a `.bvh` file, or a directory of them at any
%   depth. The hand point and the shoulders are centroids of markers (a built-in marker set
%   is detected: Vicon upper limb L/RHAN1-4 + L/RSHO1-4, TUM HAL/HAR/SBL/SBR, BVH
%   LeftHand/...), labels come from the file name (default: UE_ADL names such as
%   `ADL001FL1`: observables `task`, `bodyPartsUsed`, `participant`, `trial`; action
%   `Reaching`) and each recording is cut into movements where the smoothed hand speed
%   exceeds 5% of its peak. kb_load_mocap/3 loads into the handle KB (`[]` for no options).
%
%   A directory (or a manifest) survives the files of it that cannot be used: each is
%   skipped, and nothing of it enters the knowledge base, with the warning
%   `howmodels(mocap_skipped(File, Reason))` (print_message/2; a message_hook/3 can catch
%   it), Reason one of unreadable(Message) (unreadable, malformed or cut short),
%   labels(Message) (a name the label pattern does not match), markers(Message) (markers
%   of the marker map missing), gap(Message) (a marker gap that neither the spline nor the
%   rigid-body fit of its cluster fills), no_movement(Message) or other(Message), Message
%   the file's error (naming the file and the line, frame or marker). The rest loads, and the
%   load ends with the warning `howmodels(mocap_summary(Dir, Files, Skipped))`: Files the
%   number of files read, Skipped the list of `Name-Problem`, Name the file relative to Dir.
%   Other warnings are `howmodels(mocap_warning(Dir, Text))` (movements cut by the start or
%   end of their recording). With strict(true) the first file that cannot be used (in file
%   order) raises its error and nothing is loaded; a file given on its own always raises its
%   error.
%
%   Options, the command line's (`howmodels cluster --help`), read by the same parser
%   (howmodels_io::mocap::options):
%
%     - markers(+Text): roles of the marker map, `right_hand=RFTP,left_hand=LFTP`
%     - marker_map(+File): a marker-map file (`role = M1 M2` per line)
%     - label_pattern(+Regex): file-name pattern with named groups
%     - manifest(+File): a manifest CSV `file,start,end,action,observable=value...`
%     - unlabelled(+Bool): load files whose name the pattern does not match, without labels
%     - skip(+Regex): leave out the files whose name matches
%     - action(+Name): the action of movements no label names
%     - max_gap(+Frames): the longest marker gap the spline fills (beyond it, the rigid-body
%       fit of the marker's cluster)
%     - speed_share(+Share), min_peak_speed(+MMPerSecond), smooth_frames(+Frames),
%       min_rest(+Seconds), min_peak_share(+Share), keep_incomplete(+Bool): the movement
%       segmentation
%     - segment(+Bool): `false`, each recording (or manifest range) is one movement
%     - bvh_unit_mm(+MM): millimetres per BVH unit
%     - strict(+Bool): abort at the first file that cannot be used
%
%   Errors: existence_error(source_sink, FileOrDir) (and for a marker_map or manifest file);
%   type_error(list, Options); instantiation_error for an unbound option or value;
%   domain_error(mocap_option, O) for an option that is none or a value out of range (a share
%   outside (0, 1), a regex that does not compile, manifest with label_pattern);
%   type_error(Type, V) for a value of the wrong kind, Type one of text, bool, number,
%   nonneg; howmodels_error(parse) (or io, param, segment) for a file that cannot be used
%   when given on its own, under strict(true), or when no file of a directory is usable
%   (naming every file and its problem).

kb_load_mocap(Path) :-
    load_mocap(default, Path, [], 1).

kb_load_mocap(Path, Options) :-
    must_be(list, Options),
    load_mocap(default, Path, Options, 2).

kb_load_mocap(KB, Path, Options) :-
    must_be_kb(KB),
    must_be(list, Options),
    load_mocap(KB, Path, Options, 3).

load_mocap(KB, Path, Options, Arity) :-
    mocap_abs(Path, Abs),
    hm_load_mocap(KB, Abs, Options, Arity, report(Files, Skipped, Warnings)),
    forall(member(skipped(File, Problem, Message), Skipped),
           ( Reason =.. [Problem, Message],
             print_message(warning, howmodels(mocap_skipped(File, Reason))) )),
    forall(member(W, Warnings), print_message(warning, howmodels(mocap_warning(Abs, W)))),
    (   Skipped == []
    ->  true
    ;   findall(Name-Problem,
                ( member(skipped(File, Problem, _), Skipped), relative_to(Abs, File, Name) ),
                Names),
        print_message(warning, howmodels(mocap_summary(Abs, Files, Names)))
    ).

relative_to(Dir, File, Name) :-
    (   atom_concat(Dir, '/', Prefix), atom_concat(Prefix, Name0, File)
    ->  Name = Name0
    ;   Name = File
    ).

mocap_abs(Path, Abs) :-
    (   atomic(Path), exists_directory(Path)
    ->  absolute_file_name(Path, Abs, [file_type(directory)])
    ;   absolute_file_name(Path, Abs, [access(read)])
    ).

		 /*******************************
		 *        ACTION MODELS         *
		 *******************************/

%!  action_model(?Model) is nondet.
%!  action_model(+KB, ?Model) is nondet.
%
%   Model is an individual of type ActionModel. Errors: those of owl_assert/3 for a bound
%   Model.

action_model(M) :-
    action_model_in(default, M, action_model/1).

action_model(KB, M) :-
    must_be_kb(KB),
    action_model_in(KB, M, action_model/2).

action_model_in(KB, M, PI) :-
    (   nonvar(M)
    ->  resolve_in(KB, M, I, PI),
        hm_models(KB, Ms),
        memberchk(I, Ms)
    ;   hm_models(KB, Ms),
        member(M, Ms)
    ).

model(KB, M, I, PI) :-
    (   var(M)
    ->  hm_models(KB, Ms),
        member(M, Ms),
        I = M
    ;   resolve_in(KB, M, I, PI)
    ).

%   hm_resolve/3, its errors reported as errors of the public predicate PI.
resolve_in(KB, Name, IRI, PI) :-
    catch(hm_resolve(KB, Name, IRI),
          error(Formal, context(_, Msg)),
          throw(error(Formal, context(PI, Msg)))).

%!  action_model_status(+Model, -Status) is det.
%!  action_model_status(+KB, +Model, -Status) is det.
%
%   Status is one of `learned`, `stale` (the training set changed; the next query relearns),
%   `not_learned`, incomplete(Missing) (a list of strings), failed(Message) and `not_a_model`.
%   Errors: instantiation_error for an unbound Model; those of owl_assert/3 for Model.

action_model_status(M, S) :-
    hm_status(default, M, S).

action_model_status(KB, M, S) :-
    must_be_kb(KB),
    hm_status(KB, M, S).

%!  action_model_learn(+Model) is det.
%!  action_model_learn(+KB, +Model) is det.
%
%   Relearns Model now. Errors: those of action_model_status/2; howmodels_error(model) when it
%   cannot learn (an incomplete spec, no training data), howmodels_error(param) for a
%   parameter the data do not allow.

action_model_learn(M) :-
    hm_learn(default, M, _).

action_model_learn(KB, M) :-
    must_be_kb(KB),
    hm_learn(KB, M, _).

%!  action_model_rule(?Model, -Conditions, -Cluster) is nondet.
%!  action_model_rule(+KB, ?Model, -Conditions, -Cluster) is nondet.
%
%   A learned rule: when every `Observable=Value` of Conditions holds (short names, e.g.
%   `[objectActedOn='Cup']`), the trajectory is of Cluster (the IRI of the learned cluster
%   class). Errors: those of action_model_learn/1.

action_model_rule(M, Conds, Cluster) :-
    rule(default, M, Conds, Cluster, action_model_rule/3).

action_model_rule(KB, M, Conds, Cluster) :-
    must_be_kb(KB),
    rule(KB, M, Conds, Cluster, action_model_rule/4).

rule(KB, M, Conds, Cluster, PI) :-
    model(KB, M, I, PI),
    hm_rules(KB, I, Rules),
    member(rule(Conds, Cluster, _, _), Rules).

%!  action_model_cluster(?Model, ?Cluster, -Info) is nondet.
%!  action_model_cluster(+KB, ?Model, ?Cluster, -Info) is nondet.
%
%   A learned cluster class and its Info: a list of id(Id), size(N) (members at training),
%   instances(N) (training instances assigned), cohesion(C) (eq. 11) and mean(Trajectory).
%   Errors: those of action_model_learn/1; those of owl_assert/3 for a bound Cluster.

action_model_cluster(M, Cluster, Info) :-
    cluster(default, M, Cluster, Info, action_model_cluster/3).

action_model_cluster(KB, M, Cluster, Info) :-
    must_be_kb(KB),
    cluster(KB, M, Cluster, Info, action_model_cluster/4).

cluster(KB, M, Cluster, Info, PI) :-
    model(KB, M, I, PI),
    hm_clusters(KB, I, Cs),
    (   var(Cluster)
    ->  member(cluster(Cluster, Info), Cs)
    ;   resolve_in(KB, Cluster, CI, PI),
        member(cluster(CI, Info), Cs)
    ).

%!  action_model_instance(?Model, ?Individual) is nondet.
%!  action_model_instance(+KB, ?Model, ?Individual) is nondet.
%
%   Individual is in the training set of Model as learning reads it from the model's
%   `forAction` (a class and its subclasses, a `hasValue` or a `someValuesFrom` restriction;
%   both KnowRob namespaces), with or without a trajectory (learning uses those with one).
%   Errors: those of action_model_status/2 for the names; howmodels_error(model) when the
%   model's spec is incomplete.

action_model_instance(M, X) :-
    training_instance(default, M, X, action_model_instance/2).

action_model_instance(KB, M, X) :-
    must_be_kb(KB),
    training_instance(KB, M, X, action_model_instance/3).

training_instance(KB, M, X, PI) :-
    model(KB, M, I, PI),
    hm_training(KB, I, Xs),
    (   var(X)
    ->  member(X, Xs)
    ;   resolve_in(KB, X, XI, PI),
        memberchk(XI, Xs)
    ).

%!  select_trajectory(+Model, +Context, -Cluster, -Trajectory) is det.
%!  select_trajectory(+KB, +Model, +Context, -Cluster, -Trajectory) is det.
%
%   Robot use: Context is a list `[objectActedOn='Cup', bodyPartsUsed='LeftHand']` naming the
%   classes of the observable values (short names, prefixed names or IRIs), or individuals of
%   those classes (`objectActedOn=cup_3` with `cup_3 a knowrob:Cup`); Cluster is the
%   IRI of the selected cluster class and Trajectory its mean trajectory (a list of [X,Y,Z] in
%   the model's preprocessed frame: end point at the origin, shoulder frame when known).
%   Errors: instantiation_error for a partial list; type_error(list, Context);
%   type_error(observable_value, X) for an element that is not Observable=Value; those of
%   owl_assert/3 for the names; those of action_model_learn/1; howmodels_error(model) when no
%   rule covers the context.

select_trajectory(M, Context, Cluster, Trajectory) :-
    must_be(list, Context),
    hm_select(default, M, Context, Cluster, Trajectory).

select_trajectory(KB, M, Context, Cluster, Trajectory) :-
    must_be_kb(KB),
    must_be(list, Context),
    hm_select(KB, M, Context, Cluster, Trajectory).

%!  select_path(+Model, +Context, +Options, -Cluster, -Path, -Corridor) is det.
%!  select_path(+KB, +Model, +Context, +Options, -Cluster, -Path, -Corridor) is det.
%
%   Robot use with the movement primitives (docs/promp.md): Context selects Cluster as in
%   select_trajectory/4, and the cluster's primitive (ProMP) is conditioned on where the path
%   must start, pass and end, in the robot's world. Path is the conditioned mean, a list of
%   [X,Y,Z] (the model's number of points, evenly over the movement's phase 0..1), and Corridor
%   how far people stray from it at each point: a list of [SX,SY,SZ] standard deviations, or
%   of 3x3 covariances with corridor(covariance). Units are the training data's. Options:
%
%     - goal(P), goal(P, Spread) (or target(...)): where the path ends (the object), P a
%       point [X,Y,Z]; required. Spread is a standard deviation (a number >= 0, the same in x,
%       y and z) or a 3x3 covariance [[Cxx,Cxy,Cxz],[Cyx,Cyy,Cyz],[Czx,Czy,Czz]]; without it
%       the point is exact, and the path ends at P exactly.
%     - start(P), start(P, Spread): where the path starts (the robot's hand, the movement
%       under way).
%     - via(Phase, P), via(Phase, P, Spread): a point the path passes at Phase in [0, 1]
%       (any number of them).
%     - shoulders(L, R): the left and right shoulder positions in the world, which turn the
%       model's shoulder frame (x from the left to the right shoulder, y forward, z up) into
%       the world's; without them the world's x, y, z are the person's right, forward, up.
%     - corridor(sd) (the default) or corridor(covariance): Corridor's form.
%
%   Errors: those of select_trajectory/4 for Model and Context; instantiation_error for a
%   partial Options list, an unbound option or a non-ground point; type_error(list, Options);
%   type_error(point, P) for a position that is not [X,Y,Z] of numbers; type_error(number,
%   Phase); type_error(covariance, Spread) for a spread that is neither a number nor a 3x3
%   list of numbers; domain_error(select_path_option, O) for an option that is none, given
%   twice (all but via/2,3), a phase outside [0, 1], a negative standard deviation or a
%   covariance that is not symmetric positive semi-definite; domain_error(select_path_options,
%   Options) without a goal; howmodels_error(model) for a model learned without primitives
%   (promp_basis 0) or exact observations that no path meets together.

select_path(M, Context, Options, Cluster, Path, Corridor) :-
    must_be(list, Context),
    must_be(list, Options),
    hm_select_path(default, M, Context, Options, path(Cluster, Path, Corridor)).

select_path(KB, M, Context, Options, Cluster, Path, Corridor) :-
    must_be_kb(KB),
    must_be(list, Context),
    must_be(list, Options),
    hm_select_path(KB, M, Context, Options, path(Cluster, Path, Corridor)).

%!  classify_trajectory(+Model, +Trajectory, -Cluster) is det.
%!  classify_trajectory(+KB, +Model, +Trajectory, -Cluster) is det.
%
%   Human use: the learned cluster class of Trajectory (a list of [X,Y,Z] as recorded, a
%   trajectory literal, or an action individual that has one), by CLASSIFYTRAJ. Errors:
%   type_error(trajectory, T) for a term that is none of these; howmodels_error(segment) for a
%   trajectory too short to classify; those of action_model_learn/1.

classify_trajectory(M, T, Cluster) :-
    hm_classify(default, M, T, Cluster).

classify_trajectory(KB, M, T, Cluster) :-
    must_be_kb(KB),
    hm_classify(KB, M, T, Cluster).

%!  predict_context(+Model, +Trajectory, -Distribution) is det.
%!  predict_context(+KB, +Model, +Trajectory, -Distribution) is det.
%
%   Human use: the context a trajectory suggests, as a list `Observable=[Value-P, ...]` of
%   the value shares among the training instances of its cluster. Errors: those of
%   classify_trajectory/3.

predict_context(M, T, D) :-
    hm_predict(default, M, T, D).

predict_context(KB, M, T, D) :-
    must_be_kb(KB),
    hm_predict(KB, M, T, D).
