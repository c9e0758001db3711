//! Vocabularies as const modules: the namespaces (as `&str`, to build IRIs from) and the terms
//! this project uses as typed constants ([`oxigraph::model::NamedNodeRef`], as oxrdf's own
//! `vocab` has them): an IRI is written and checked once, here; a use is `rdf::TYPE` where a
//! term is wanted, `.into_owned()` for an owned `NamedNode`, `.as_str()` for the text.

/// `http://www.w3.org/1999/02/22-rdf-syntax-ns#`
pub mod rdf {
    use oxigraph::model::NamedNodeRef;

    pub const NS: &str = "http://www.w3.org/1999/02/22-rdf-syntax-ns#";
    pub const TYPE: NamedNodeRef<'static> =
        NamedNodeRef::new_unchecked("http://www.w3.org/1999/02/22-rdf-syntax-ns#type");
    pub const FIRST: NamedNodeRef<'static> =
        NamedNodeRef::new_unchecked("http://www.w3.org/1999/02/22-rdf-syntax-ns#first");
    pub const REST: NamedNodeRef<'static> =
        NamedNodeRef::new_unchecked("http://www.w3.org/1999/02/22-rdf-syntax-ns#rest");
    pub const NIL: NamedNodeRef<'static> =
        NamedNodeRef::new_unchecked("http://www.w3.org/1999/02/22-rdf-syntax-ns#nil");
    pub const PROPERTY: NamedNodeRef<'static> =
        NamedNodeRef::new_unchecked("http://www.w3.org/1999/02/22-rdf-syntax-ns#Property");
}

/// `http://www.w3.org/2000/01/rdf-schema#`
pub mod rdfs {
    use oxigraph::model::NamedNodeRef;

    pub const NS: &str = "http://www.w3.org/2000/01/rdf-schema#";
    pub const SUB_CLASS_OF: NamedNodeRef<'static> =
        NamedNodeRef::new_unchecked("http://www.w3.org/2000/01/rdf-schema#subClassOf");
    pub const LABEL: NamedNodeRef<'static> = NamedNodeRef::new_unchecked("http://www.w3.org/2000/01/rdf-schema#label");
    pub const COMMENT: NamedNodeRef<'static> =
        NamedNodeRef::new_unchecked("http://www.w3.org/2000/01/rdf-schema#comment");
    pub const DOMAIN: NamedNodeRef<'static> =
        NamedNodeRef::new_unchecked("http://www.w3.org/2000/01/rdf-schema#domain");
    pub const RANGE: NamedNodeRef<'static> = NamedNodeRef::new_unchecked("http://www.w3.org/2000/01/rdf-schema#range");
    pub const SUB_PROPERTY_OF: NamedNodeRef<'static> =
        NamedNodeRef::new_unchecked("http://www.w3.org/2000/01/rdf-schema#subPropertyOf");
    pub const CLASS: NamedNodeRef<'static> = NamedNodeRef::new_unchecked("http://www.w3.org/2000/01/rdf-schema#Class");
}

/// `http://www.w3.org/2002/07/owl#`
pub mod owl {
    use oxigraph::model::NamedNodeRef;

    pub const NS: &str = "http://www.w3.org/2002/07/owl#";
    pub const CLASS: NamedNodeRef<'static> = NamedNodeRef::new_unchecked("http://www.w3.org/2002/07/owl#Class");
    pub const RESTRICTION: NamedNodeRef<'static> =
        NamedNodeRef::new_unchecked("http://www.w3.org/2002/07/owl#Restriction");
    pub const ON_PROPERTY: NamedNodeRef<'static> =
        NamedNodeRef::new_unchecked("http://www.w3.org/2002/07/owl#onProperty");
    pub const HAS_VALUE: NamedNodeRef<'static> = NamedNodeRef::new_unchecked("http://www.w3.org/2002/07/owl#hasValue");
    pub const SOME_VALUES_FROM: NamedNodeRef<'static> =
        NamedNodeRef::new_unchecked("http://www.w3.org/2002/07/owl#someValuesFrom");
    pub const EQUIVALENT_CLASS: NamedNodeRef<'static> =
        NamedNodeRef::new_unchecked("http://www.w3.org/2002/07/owl#equivalentClass");
    pub const INTERSECTION_OF: NamedNodeRef<'static> =
        NamedNodeRef::new_unchecked("http://www.w3.org/2002/07/owl#intersectionOf");
    pub const UNION_OF: NamedNodeRef<'static> = NamedNodeRef::new_unchecked("http://www.w3.org/2002/07/owl#unionOf");
    pub const OBJECT_PROPERTY: NamedNodeRef<'static> =
        NamedNodeRef::new_unchecked("http://www.w3.org/2002/07/owl#ObjectProperty");
    pub const DATATYPE_PROPERTY: NamedNodeRef<'static> =
        NamedNodeRef::new_unchecked("http://www.w3.org/2002/07/owl#DatatypeProperty");
    pub const ANNOTATION_PROPERTY: NamedNodeRef<'static> =
        NamedNodeRef::new_unchecked("http://www.w3.org/2002/07/owl#AnnotationProperty");
    pub const NAMED_INDIVIDUAL: NamedNodeRef<'static> =
        NamedNodeRef::new_unchecked("http://www.w3.org/2002/07/owl#NamedIndividual");
    pub const ONTOLOGY: NamedNodeRef<'static> = NamedNodeRef::new_unchecked("http://www.w3.org/2002/07/owl#Ontology");
    pub const IMPORTS: NamedNodeRef<'static> = NamedNodeRef::new_unchecked("http://www.w3.org/2002/07/owl#imports");
    pub const THING: NamedNodeRef<'static> = NamedNodeRef::new_unchecked("http://www.w3.org/2002/07/owl#Thing");
    pub const ALL_VALUES_FROM: NamedNodeRef<'static> =
        NamedNodeRef::new_unchecked("http://www.w3.org/2002/07/owl#allValuesFrom");
    pub const SAME_AS: NamedNodeRef<'static> = NamedNodeRef::new_unchecked("http://www.w3.org/2002/07/owl#sameAs");
}

/// `http://www.w3.org/2001/XMLSchema#`
pub mod xsd {
    use oxigraph::model::NamedNodeRef;

    pub const NS: &str = "http://www.w3.org/2001/XMLSchema#";
    pub const STRING: NamedNodeRef<'static> = NamedNodeRef::new_unchecked("http://www.w3.org/2001/XMLSchema#string");
    pub const INTEGER: NamedNodeRef<'static> = NamedNodeRef::new_unchecked("http://www.w3.org/2001/XMLSchema#integer");
    pub const DOUBLE: NamedNodeRef<'static> = NamedNodeRef::new_unchecked("http://www.w3.org/2001/XMLSchema#double");
    pub const DECIMAL: NamedNodeRef<'static> = NamedNodeRef::new_unchecked("http://www.w3.org/2001/XMLSchema#decimal");
    pub const BOOLEAN: NamedNodeRef<'static> = NamedNodeRef::new_unchecked("http://www.w3.org/2001/XMLSchema#boolean");
    pub const FLOAT: NamedNodeRef<'static> = NamedNodeRef::new_unchecked("http://www.w3.org/2001/XMLSchema#float");
    pub const INT: NamedNodeRef<'static> = NamedNodeRef::new_unchecked("http://www.w3.org/2001/XMLSchema#int");
    pub const LONG: NamedNodeRef<'static> = NamedNodeRef::new_unchecked("http://www.w3.org/2001/XMLSchema#long");
    pub const NON_NEGATIVE_INTEGER: NamedNodeRef<'static> =
        NamedNodeRef::new_unchecked("http://www.w3.org/2001/XMLSchema#nonNegativeInteger");
}

/// KnowRob, in the namespace of the paper's era (`http://ias.cs.tum.edu/kb/knowrob.owl#`).
pub mod knowrob {
    use oxigraph::model::NamedNodeRef;

    pub const NS: &str = "http://ias.cs.tum.edu/kb/knowrob.owl#";
    pub const REACHING: NamedNodeRef<'static> =
        NamedNodeRef::new_unchecked("http://ias.cs.tum.edu/kb/knowrob.owl#Reaching");
    pub const OBJECT_ACTED_ON: NamedNodeRef<'static> =
        NamedNodeRef::new_unchecked("http://ias.cs.tum.edu/kb/knowrob.owl#objectActedOn");
    pub const BODY_PARTS_USED: NamedNodeRef<'static> =
        NamedNodeRef::new_unchecked("http://ias.cs.tum.edu/kb/knowrob.owl#bodyPartsUsed");
    pub const START_TIME: NamedNodeRef<'static> =
        NamedNodeRef::new_unchecked("http://ias.cs.tum.edu/kb/knowrob.owl#startTime");
    pub const END_TIME: NamedNodeRef<'static> =
        NamedNodeRef::new_unchecked("http://ias.cs.tum.edu/kb/knowrob.owl#endTime");
    pub const TIME_POINT: NamedNodeRef<'static> =
        NamedNodeRef::new_unchecked("http://ias.cs.tum.edu/kb/knowrob.owl#TimePoint");
    /// Local names of the KnowRob terms the short-name table resolves into this namespace, or
    /// into [`super::knowrob_org`]'s when the knowledge base is set to it (see
    /// [`crate::names`]); other KnowRob terms need `knowrob:Name` or the full IRI.
    pub const SHORT_NAMES: &[&str] = &[
        "Action",
        "Event",
        "PurposefulAction",
        "VoluntaryBodyMovement",
        "Movement-TranslationEvent",
        "ActionOnObject",
        "Reaching",
        "ReleasingGraspOfSomething",
        "TakingSomething",
        "LoweringAnObject",
        "OpeningADoor",
        "OpeningADrawer",
        "ClosingADoor",
        "ClosingADrawer",
        "OpeningAContainerArtifact",
        "ClosingAContainerArtifact",
        "CarryingWhileLocomoting",
        "TransportationEvent",
        "StandingStill",
        "HumanWalkingProcess",
        "Cup",
        "DrinkingVessel",
        "FoodVessel",
        "DinnerPlate",
        "EatingVessel",
        "PlaceMat",
        "TableCovering",
        "Napkin",
        "CleaningDevice",
        "SilverwarePiece",
        "FoodUtensil",
        "HandTool",
        "Drawer",
        "StorageConstruct",
        "Cupboard",
        "Box-Container",
        "LeftHand",
        "RightHand",
        "Hand",
        "AnimalBodyPart",
        "TimePoint",
        "objectActedOn",
        "bodyPartsUsed",
        "startTime",
        "endTime",
        "doneBy",
        "subAction",
        "subEvents",
    ];
}

/// KnowRob from ROS hydro on (2013; indigo, kinetic, openEASE): the same ontology as
/// [`knowrob`] under `http://knowrob.org/kb/knowrob.owl#`.
pub mod knowrob_org {
    pub const NS: &str = "http://knowrob.org/kb/knowrob.owl#";
}

/// The two KnowRob namespaces, the paper's first: the same terms (local names) and axioms, so the
/// knowledge base reads either as the other (`owl/knowrob-alignment.owl` states it in OWL).
pub const KNOWROB_NAMESPACES: [&str; 2] = [knowrob::NS, knowrob_org::NS];

/// `iri` with its KnowRob namespace replaced by `ns` (either of [`KNOWROB_NAMESPACES`]); `None`
/// when `iri` is in neither.
pub fn knowrob_in(iri: &str, ns: &str) -> Option<String> {
    KNOWROB_NAMESPACES.iter().find_map(|k| iri.strip_prefix(k)).map(|local| format!("{ns}{local}"))
}

/// The IRIs naming the same KnowRob term as `iri` under both namespaces (`iri` first), or just
/// `iri` when it is no KnowRob IRI.
pub fn knowrob_variants(iri: &str) -> Vec<String> {
    let mut v = vec![iri.to_string()];
    for ns in KNOWROB_NAMESPACES {
        if let Some(o) = knowrob_in(iri, ns) {
            if o != iri {
                v.push(o);
            }
        }
    }
    v
}

/// The GrAM / AM-EvA action-model vocabulary (`http://ias.cs.tum.edu/kb/actionmodel.owl#`).
pub mod actionmodel {
    use oxigraph::model::NamedNodeRef;

    pub const NS: &str = "http://ias.cs.tum.edu/kb/actionmodel.owl#";
    pub const ACTION_MODEL: NamedNodeRef<'static> =
        NamedNodeRef::new_unchecked("http://ias.cs.tum.edu/kb/actionmodel.owl#ActionModel");
    pub const PREDICTION: NamedNodeRef<'static> =
        NamedNodeRef::new_unchecked("http://ias.cs.tum.edu/kb/actionmodel.owl#Prediction");
    pub const FEATURE: NamedNodeRef<'static> =
        NamedNodeRef::new_unchecked("http://ias.cs.tum.edu/kb/actionmodel.owl#Feature");
    pub const OBSERVABLE: NamedNodeRef<'static> =
        NamedNodeRef::new_unchecked("http://ias.cs.tum.edu/kb/actionmodel.owl#observable");
    pub const PREDICTABLE: NamedNodeRef<'static> =
        NamedNodeRef::new_unchecked("http://ias.cs.tum.edu/kb/actionmodel.owl#predictable");
    pub const FOR_ACTION: NamedNodeRef<'static> =
        NamedNodeRef::new_unchecked("http://ias.cs.tum.edu/kb/actionmodel.owl#forAction");
    /// AM-EvA: the model a `Prediction` asks (Prediction -> ActionModel).
    pub const BY_ACTIONMODEL: NamedNodeRef<'static> =
        NamedNodeRef::new_unchecked("http://ias.cs.tum.edu/kb/actionmodel.owl#byActionmodel");
    /// AM-EvA: the situation of a `Prediction` given by its observable values (a node carrying
    /// them, see `models/predict.rs`).
    pub const FOR_SITUATION: NamedNodeRef<'static> =
        NamedNodeRef::new_unchecked("http://ias.cs.tum.edu/kb/actionmodel.owl#forSituation");
    /// AM-EvA: the predicted action class of a `Prediction` (a learned cluster class).
    pub const TO_ACTION: NamedNodeRef<'static> =
        NamedNodeRef::new_unchecked("http://ias.cs.tum.edu/kb/actionmodel.owl#toAction");
    /// AM-EvA: the predicted situation of a `Prediction` (a node carrying the most probable values).
    pub const TO_SITUATION: NamedNodeRef<'static> =
        NamedNodeRef::new_unchecked("http://ias.cs.tum.edu/kb/actionmodel.owl#toSituation");
    /// AM-EvA: the probability of a `Prediction`'s answer (`xsd:double`).
    pub const WITH_PROBABILITY: NamedNodeRef<'static> =
        NamedNodeRef::new_unchecked("http://ias.cs.tum.edu/kb/actionmodel.owl#withProbability");
    /// Local names of this namespace's terms (all resolve as short names).
    pub const SHORT_NAMES: &[&str] = &[
        "ActionModel",
        "Prediction",
        "Feature",
        "observable",
        "predictable",
        "forAction",
        "byActionmodel",
        "forSituation",
        "toAction",
        "toSituation",
        "withProbability",
    ];
}

/// This project's ontology (TBox in `owl/howmodels.owl`): cluster classes, trajectory literals,
/// rule statistics.
pub mod howmodels {
    use oxigraph::model::NamedNodeRef;

    pub const NS: &str = "http://howmodels.org/ontology/howmodels.owl#";
    /// Datatype of the compact trajectory literal.
    pub const TRAJECTORY: NamedNodeRef<'static> =
        NamedNodeRef::new_unchecked("http://howmodels.org/ontology/howmodels.owl#trajectory");
    /// The predictable of the paper's listing: the mean (centroid) of a trajectory cluster.
    pub const TRAJECTORY_MEAN: NamedNodeRef<'static> =
        NamedNodeRef::new_unchecked("http://howmodels.org/ontology/howmodels.owl#trajectory-Mean");
    /// Left shoulder (SBL) positions of a segment, a trajectory literal.
    pub const LEFT_SHOULDER: NamedNodeRef<'static> =
        NamedNodeRef::new_unchecked("http://howmodels.org/ontology/howmodels.owl#leftShoulderTrajectory");
    /// Right shoulder (SBR) positions of a segment, a trajectory literal.
    pub const RIGHT_SHOULDER: NamedNodeRef<'static> =
        NamedNodeRef::new_unchecked("http://howmodels.org/ontology/howmodels.owl#rightShoulderTrajectory");
    /// The id of the segment an action individual was loaded from (xsd:string).
    pub const SEGMENT_ID: NamedNodeRef<'static> =
        NamedNodeRef::new_unchecked("http://howmodels.org/ontology/howmodels.owl#segmentId");
    /// Episode of a time point (xsd:string).
    pub const EPISODE: NamedNodeRef<'static> =
        NamedNodeRef::new_unchecked("http://howmodels.org/ontology/howmodels.owl#episode");
    /// Hand of a segment as labelled (`lefthand` / `righthand`, xsd:string).
    pub const HAND: NamedNodeRef<'static> =
        NamedNodeRef::new_unchecked("http://howmodels.org/ontology/howmodels.owl#hand");
    /// Frame (`instance` number) of a time point (xsd:integer).
    pub const FRAME: NamedNodeRef<'static> =
        NamedNodeRef::new_unchecked("http://howmodels.org/ontology/howmodels.owl#frame");
    /// The parent class of every learned trajectory cluster class.
    pub const TRAJECTORY_CLUSTER: NamedNodeRef<'static> =
        NamedNodeRef::new_unchecked("http://howmodels.org/ontology/howmodels.owl#TrajectoryCluster");
    /// A cluster class's numeric id (xsd:integer).
    pub const CLUSTER_ID: NamedNodeRef<'static> =
        NamedNodeRef::new_unchecked("http://howmodels.org/ontology/howmodels.owl#clusterId");
    /// A learned model's cluster tree, JSON (`ClusterModel::to_json`), xsd:string.
    pub const CLUSTER_MODEL_JSON: NamedNodeRef<'static> =
        NamedNodeRef::new_unchecked("http://howmodels.org/ontology/howmodels.owl#clusterModelJson");
    /// A learned model's rules, JSON (the extensional action model), xsd:string.
    pub const ACTION_MODEL_JSON: NamedNodeRef<'static> =
        NamedNodeRef::new_unchecked("http://howmodels.org/ontology/howmodels.owl#actionModelJson");
    /// Fingerprint of the training set a model was learned from, xsd:string.
    pub const TRAINING_FINGERPRINT: NamedNodeRef<'static> =
        NamedNodeRef::new_unchecked("http://howmodels.org/ontology/howmodels.owl#trainingFingerprint");
    /// Number of training instances of a learned model (xsd:integer).
    pub const TRAINING_SIZE: NamedNodeRef<'static> =
        NamedNodeRef::new_unchecked("http://howmodels.org/ontology/howmodels.owl#trainingSize");
    /// A learned model's cluster classes (object property, model -> cluster class).
    pub const HAS_CLUSTER: NamedNodeRef<'static> =
        NamedNodeRef::new_unchecked("http://howmodels.org/ontology/howmodels.owl#hasCluster");
    /// Why a `Prediction` has no answer (xsd:string), see `models/predict.rs`.
    pub const PREDICTION_ERROR: NamedNodeRef<'static> =
        NamedNodeRef::new_unchecked("http://howmodels.org/ontology/howmodels.owl#predictionError");
    /// A cluster class's movement primitive (docs/promp.md), a literal of datatype [`PROMP`].
    pub const MOVEMENT_PRIMITIVE: NamedNodeRef<'static> =
        NamedNodeRef::new_unchecked("http://howmodels.org/ontology/howmodels.owl#movementPrimitive");
    /// Datatype of the movement-primitive literal (`Promp::to_literal`: `promp/1 basis=J ...`).
    pub const PROMP: NamedNodeRef<'static> =
        NamedNodeRef::new_unchecked("http://howmodels.org/ontology/howmodels.owl#promp");
    /// Local names of this namespace's terms (all resolve as short names).
    pub const SHORT_NAMES: &[&str] = &[
        "predictionError",
        "trajectory",
        "trajectory-Mean",
        "leftShoulderTrajectory",
        "rightShoulderTrajectory",
        "segmentId",
        "episode",
        "hand",
        "frame",
        "TrajectoryCluster",
        "clusterId",
        "clusterModelJson",
        "actionModelJson",
        "trainingFingerprint",
        "trainingSize",
        "hasCluster",
        "movementPrimitive",
    ];
}

/// Where individuals with unknown short names live.
pub mod instance {
    pub const NS: &str = "http://howmodels.org/kb/instance#";
}

/// Graph holding a copy of the triples learning asserted for a model (so that relearning can
/// retract exactly them): `<LEARNED_GRAPH_PREFIX><model IRI, percent-encoded>`.
pub const LEARNED_GRAPH_PREFIX: &str = "http://howmodels.org/kb/learned?model=";

/// Graph holding the answers written for a `Prediction` (so that recomputing replaces exactly
/// them): `<PREDICTION_GRAPH_PREFIX><prediction IRI or _:blank, percent-encoded>`.
pub const PREDICTION_GRAPH_PREFIX: &str = "http://howmodels.org/kb/prediction?p=";

/// The text of a node: an IRI as it is, a blank node as `_:id`.
pub fn node_text(n: &oxigraph::model::NamedOrBlankNode) -> String {
    match n {
        oxigraph::model::NamedOrBlankNode::NamedNode(n) => n.as_str().to_string(),
        oxigraph::model::NamedOrBlankNode::BlankNode(b) => format!("_:{}", b.as_str()),
    }
}

/// `prefix` + `name` percent-encoded (all but ASCII letters and digits): a graph name.
fn graph_name(prefix: &str, name: &str) -> oxigraph::model::NamedNode {
    let mut enc = String::new();
    for b in name.bytes() {
        if b.is_ascii_alphanumeric() {
            enc.push(b as char);
        } else {
            enc.push_str(&format!("%{b:02X}"));
        }
    }
    oxigraph::model::NamedNode::new_unchecked(format!("{prefix}{enc}"))
}

/// The named graph holding the triples learning asserted for `model` ([`LEARNED_GRAPH_PREFIX`]).
pub fn learned_graph(model: &oxigraph::model::NamedNode) -> oxigraph::model::NamedNode {
    graph_name(LEARNED_GRAPH_PREFIX, model.as_str())
}

/// The named graph holding the answers written for prediction `p` ([`PREDICTION_GRAPH_PREFIX`]).
pub fn prediction_graph(p: &oxigraph::model::NamedOrBlankNode) -> oxigraph::model::NamedNode {
    graph_name(PREDICTION_GRAPH_PREFIX, &node_text(p))
}

/// The named situation node of the answer to a named prediction (`<P>_situation`); a blank
/// prediction's is a fresh blank node.
pub fn situation_iri(p: &oxigraph::model::NamedOrBlankNode) -> Option<oxigraph::model::NamedNode> {
    match p {
        oxigraph::model::NamedOrBlankNode::NamedNode(n) => {
            oxigraph::model::NamedNode::new(format!("{}_situation", n.as_str())).ok()
        }
        oxigraph::model::NamedOrBlankNode::BlankNode(_) => None,
    }
}

/// The properties of a prediction's answers (what answering it anew replaces).
pub const PREDICTION_ANSWERS: [oxigraph::model::NamedNodeRef<'static>; 4] =
    [actionmodel::TO_ACTION, actionmodel::TO_SITUATION, actionmodel::WITH_PROBABILITY, howmodels::PREDICTION_ERROR];
