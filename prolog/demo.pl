/*  The paper's section V through SWI-Prolog, on the episodes of the main job:

        swipl prolog/demo.pl DATA_DIR OUT_DIR

    Opens an in-memory knowledge base, loads the TUM-layout episodes in DATA_DIR as KnowRob
    action individuals, runs the paper's eight owl_assert/3 lines verbatim (the model is learned
    at the eighth), prints the learned rules and a robot's selection for each context, checks
    that KnowRob-style code sees the learned classes (rdf_db after kb_to_rdf_db/0), and saves the
    knowledge base as OUT_DIR/kb.owl (RDF/XML, loadable with plain rdf_load/1).
*/
:- use_module(library(semweb/rdf_db)).
% The listing is verbatim: in `trajectory-Mean`, Mean is a Prolog variable (see how_models.pl).
:- style_check(-singleton).
:- use_module(how_models).
:- initialization(main, main).

main :-
    current_prolog_flag(argv, [Data, Out|_]),
    kb_open([]),
    kb_load_tum(Data),
    aggregate_all(count, owl_has(_, type, 'Reaching'), NReach),
    format("~nKnowledge base: ~D Reaching individuals from ~w~n", [NReach, Data]),
    format("The paper's listing (section V), verbatim:~n"),
    owl_assert(reachTrajModel, type, 'ActionModel'),
    owl_assert(reachTrajModel, forAction, reachTraj),
    owl_assert(reachTraj, type, 'Restriction'),
    owl_assert(reachTraj, onProperty, type),
    owl_assert(reachTraj, hasValue, 'Reaching'),
    owl_assert(reachTrajModel, observable, objectActedOn),
    owl_assert(reachTrajModel, observable, bodyPartsUsed),
    owl_assert(reachTrajModel, predictable, trajectory-Mean),
    action_model_status(reachTrajModel, Status),
    format("  action_model_status(reachTrajModel, ~q)~n~nLearned rules (action_model_rule/3):~n", [Status]),
    forall(action_model_rule(reachTrajModel, Conditions, Cluster),
           ( kb_short(Cluster, Short), format("  ~q -> ~w~n", [Conditions, Short]) )),
    format("~nA robot's choice (select_trajectory/4):~n"),
    forall(member(Hand, ['LeftHand', 'RightHand']),
           forall(member(Obj, ['Cup', 'DinnerPlate', 'Napkin', 'PlaceMat', 'SilverwarePiece', 'Drawer', 'Cupboard']),
                  ( select_trajectory(reachTrajModel, [objectActedOn=Obj, bodyPartsUsed=Hand], C, Traj)
                  -> length(Traj, N), kb_short(C, S),
                     format("  ~w ~w -> ~w (~D points)~n", [Hand, Obj, S, N])
                  ;  format("  ~w ~w -> no rule~n", [Hand, Obj])
                  ))),
    kb_to_rdf_db,
    aggregate_all(count, C2, rdf_has(C2, rdfs:subClassOf, 'http://howmodels.org/ontology/howmodels.owl#TrajectoryCluster'), NC),
    format("~nrdf_db sees ~D learned cluster classes (rdf_has/3)~n", [NC]),
    directory_file_path(Out, 'kb.owl', File),
    kb_save(File),
    kb_size(Size),
    format("Knowledge base (~D triples) saved to ~w~n", [Size, File]),
    kb_close.
