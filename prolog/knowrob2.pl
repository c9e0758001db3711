/*  How-models as a KnowRob 2 reasoner.

    A KnowRob 2 settings file names this file as a Prolog reasoner:

        { "type": "Prolog", "name": "howmodels", "data-backend": "pl",
          "imports": [ { "path": "/path/to/howmodels/prolog/knowrob2.pl", "format": "prolog" } ] }

    ("data-backend" must name a "Prolog:rdf_db" backend). KnowRob consults it into the
    reasoner's module; it loads library how_models (the foreign library is found as
    prolog/how_models.pl says: HOWMODELS_FOREIGN, or target/release of this checkout after
    `make build`), declares the relations of how_models_kr2.pl and answers them. Optional
    reasoner settings (strings):
      "knowledge-base"      the files kb_save/1 wrote, comma-separated, loaded into the
                            how-models store as they are (list them among KnowRob's
                            "data-sources" too); see how_models_kr2.pl
      "knowrob-namespace"   the KnowRob namespace of the how-models store (e.g.
                            "http://knowrob.org/kb/knowrob.owl#"; default the paper's)
    An example settings file and its queries: examples/knowrob2/.
*/
:- use_module(how_models_kr2).

setting_option(knowrob_namespace(NS)) :-
    catch(reasoner_setting('knowrob-namespace', S), _, fail),
    atom_string(NS, S).
setting_option(knowledge_base(Files)) :-
    catch(reasoner_setting('knowledge-base', S), _, fail),
    split_string(S, ",", " ", Parts),
    findall(F, ( member(P, Parts), P \== "", atom_string(F, P) ), Files).

:- findall(O, setting_option(O), Options),
   kr2_start(Options).

:- forall(kr2_relation(R), reasoner_define_relation(R, 2)).

triple(S, P, O) :-
    kr2_triple(S, P, O).
