//! Vocabularies as const modules: the namespaces and the terms this project uses.

/// `http://www.w3.org/1999/02/22-rdf-syntax-ns#`
pub mod rdf {
    pub const NS: &str = "http://www.w3.org/1999/02/22-rdf-syntax-ns#";
    pub const TYPE: &str = "http://www.w3.org/1999/02/22-rdf-syntax-ns#type";
    pub const FIRST: &str = "http://www.w3.org/1999/02/22-rdf-syntax-ns#first";
    pub const REST: &str = "http://www.w3.org/1999/02/22-rdf-syntax-ns#rest";
    pub const NIL: &str = "http://www.w3.org/1999/02/22-rdf-syntax-ns#nil";
}

/// `http://www.w3.org/2000/01/rdf-schema#`
pub mod rdfs {
    pub const NS: &str = "http://www.w3.org/2000/01/rdf-schema#";
    pub const SUB_CLASS_OF: &str = "http://www.w3.org/2000/01/rdf-schema#subClassOf";
    pub const LABEL: &str = "http://www.w3.org/2000/01/rdf-schema#label";
    pub const COMMENT: &str = "http://www.w3.org/2000/01/rdf-schema#comment";
}

/// `http://www.w3.org/2002/07/owl#`
pub mod owl {
    pub const NS: &str = "http://www.w3.org/2002/07/owl#";
    pub const CLASS: &str = "http://www.w3.org/2002/07/owl#Class";
    pub const RESTRICTION: &str = "http://www.w3.org/2002/07/owl#Restriction";
    pub const ON_PROPERTY: &str = "http://www.w3.org/2002/07/owl#onProperty";
    pub const HAS_VALUE: &str = "http://www.w3.org/2002/07/owl#hasValue";
    pub const SOME_VALUES_FROM: &str = "http://www.w3.org/2002/07/owl#someValuesFrom";
    pub const EQUIVALENT_CLASS: &str = "http://www.w3.org/2002/07/owl#equivalentClass";
    pub const INTERSECTION_OF: &str = "http://www.w3.org/2002/07/owl#intersectionOf";
    pub const UNION_OF: &str = "http://www.w3.org/2002/07/owl#unionOf";
    pub const OBJECT_PROPERTY: &str = "http://www.w3.org/2002/07/owl#ObjectProperty";
    pub const DATATYPE_PROPERTY: &str = "http://www.w3.org/2002/07/owl#DatatypeProperty";
    pub const ANNOTATION_PROPERTY: &str = "http://www.w3.org/2002/07/owl#AnnotationProperty";
    pub const NAMED_INDIVIDUAL: &str = "http://www.w3.org/2002/07/owl#NamedIndividual";
    pub const ONTOLOGY: &str = "http://www.w3.org/2002/07/owl#Ontology";
    pub const IMPORTS: &str = "http://www.w3.org/2002/07/owl#imports";
}

/// `http://www.w3.org/2001/XMLSchema#`
pub mod xsd {
    pub const NS: &str = "http://www.w3.org/2001/XMLSchema#";
    pub const STRING: &str = "http://www.w3.org/2001/XMLSchema#string";
    pub const INTEGER: &str = "http://www.w3.org/2001/XMLSchema#integer";
    pub const DOUBLE: &str = "http://www.w3.org/2001/XMLSchema#double";
    pub const DECIMAL: &str = "http://www.w3.org/2001/XMLSchema#decimal";
    pub const BOOLEAN: &str = "http://www.w3.org/2001/XMLSchema#boolean";
}

/// KnowRob, in the namespace of the paper's era (`http://ias.cs.tum.edu/kb/knowrob.owl#`).
pub mod knowrob {
    pub const NS: &str = "http://ias.cs.tum.edu/kb/knowrob.owl#";
    pub const REACHING: &str = "http://ias.cs.tum.edu/kb/knowrob.owl#Reaching";
    pub const OBJECT_ACTED_ON: &str = "http://ias.cs.tum.edu/kb/knowrob.owl#objectActedOn";
    pub const BODY_PARTS_USED: &str = "http://ias.cs.tum.edu/kb/knowrob.owl#bodyPartsUsed";
    pub const START_TIME: &str = "http://ias.cs.tum.edu/kb/knowrob.owl#startTime";
    pub const END_TIME: &str = "http://ias.cs.tum.edu/kb/knowrob.owl#endTime";
    pub const TIME_POINT: &str = "http://ias.cs.tum.edu/kb/knowrob.owl#TimePoint";
}

/// The GrAM / AM-EvA action-model vocabulary (`http://ias.cs.tum.edu/kb/actionmodel.owl#`).
pub mod actionmodel {
    pub const NS: &str = "http://ias.cs.tum.edu/kb/actionmodel.owl#";
    pub const ACTION_MODEL: &str = "http://ias.cs.tum.edu/kb/actionmodel.owl#ActionModel";
    pub const PREDICTION: &str = "http://ias.cs.tum.edu/kb/actionmodel.owl#Prediction";
    pub const FEATURE: &str = "http://ias.cs.tum.edu/kb/actionmodel.owl#Feature";
    pub const OBSERVABLE: &str = "http://ias.cs.tum.edu/kb/actionmodel.owl#observable";
    pub const PREDICTABLE: &str = "http://ias.cs.tum.edu/kb/actionmodel.owl#predictable";
    pub const FOR_ACTION: &str = "http://ias.cs.tum.edu/kb/actionmodel.owl#forAction";
}

/// This project's ontology (TBox in `owl/howmodels.owl`): cluster classes, trajectory literals,
/// rule statistics.
pub mod howmodels {
    pub const NS: &str = "http://howmodels.org/ontology/howmodels.owl#";
    /// Datatype of the compact trajectory literal.
    pub const TRAJECTORY: &str = "http://howmodels.org/ontology/howmodels.owl#trajectory";
}

/// Where individuals with unknown short names live.
pub mod instance {
    pub const NS: &str = "http://howmodels.org/kb/instance#";
}
