//! Actions <-> triples: segments as KnowRob-style action individuals.
//!
//! A [`Segment`] becomes (IRIs in the instance namespace `inst:` unless said otherwise; `knowrob:`
//! is the knowledge base's KnowRob namespace, option `knowrob_namespace`, the paper's
//! `http://ias.cs.tum.edu/kb/knowrob.owl#` by default, see [`super::names::Names`]):
//! - the action individual `inst:<id>` when the id is a valid local name starting with a letter,
//!   else `inst:<Action>_<id>` (e.g. `Reaching_12`), `rdf:type knowrob:<Action>` (`knowrob:Action`
//!   when the segment has no action), `howmodels:segmentId "<id>"`;
//! - its trajectory as one literal of datatype `howmodels:trajectory` (property
//!   `howmodels:trajectory`), the shoulders likewise (`howmodels:leftShoulderTrajectory`,
//!   `howmodels:rightShoulderTrajectory`), so that a saved file keeps the data;
//! - each observable `k = v`: the property is `k` resolved through the short-name table when it is
//!   there (`objectActedOn`, `bodyPartsUsed` are KnowRob's), else `knowrob:k`; a value that names
//!   a class as the learned OWL reads values (`owl::is_class_name`: an upper-case letter first,
//!   `Cup`, `LeftHand`, `ADL001`) is a class `knowrob:v`, and the action gets a fresh object
//!   individual `inst:<v>_<action individual>` of that class (e.g. `Cup_Reaching_12 a
//!   knowrob:Cup`): one individual per segment and value, since a segment names only the class of
//!   what it acted on (hands included: `LeftHand_Reaching_12 a knowrob:LeftHand`). Other values
//!   (a trial's `5`, a lower-case word) are string literals, as the learned OWL's `hasValue`
//!   restrictions have them (and a class named `5` would have no RDF/XML form: an XML element
//!   name cannot start with a digit);
//! - with a source: `howmodels:hand "lefthand"`, and `knowrob:startTime` / `knowrob:endTime`
//!   time points `inst:timepoint_<episode>_<frame>` (`a knowrob:TimePoint`, `howmodels:episode`,
//!   `howmodels:frame`).
//!
//! Reading back: `Graph::value_of` (`graph/values.rs`). Asserting: `Kb::assert_segments`.

use oxigraph::model::{Literal, NamedNode, NamedNodeRef, NamedOrBlankNode, Term, Triple};

use crate::error::Result;
use crate::names::{in_ns, local_name, sanitize_local, valid_local, Names};
use crate::owl::{is_class_name, trajectory_literal};
use crate::vocab::{howmodels, instance, rdf, xsd};
use howmodels_core::trajectory::Segment;

fn nn(s: &str) -> NamedNode {
    NamedNode::new_unchecked(s)
}

/// The action individual's IRI of a segment.
pub fn segment_iri(seg: &Segment) -> NamedNode {
    let action = if seg.action.is_empty() { "Action".to_string() } else { sanitize_local(&seg.action) };
    let local = if valid_local(&seg.id) && seg.id.starts_with(|c: char| c.is_alphabetic()) {
        seg.id.clone()
    } else {
        format!("{action}_{}", sanitize_local(&seg.id))
    };
    NamedNode::new_unchecked(format!("{}{local}", instance::NS))
}

/// The property IRI of an observable name: its short name's IRI, else `knowrob:name`.
pub fn observable_iri(names: Names, name: &str) -> Result<NamedNode> {
    if valid_local(name) {
        if let Ok(NamedOrBlankNode::NamedNode(n)) = names.resolve_name(name) {
            if !n.as_str().starts_with(instance::NS) {
                return Ok(n);
            }
        }
    }
    in_ns(names.knowrob(), &sanitize_local(name))
}

/// The triples of one segment (see the module doc), KnowRob terms in the namespace of `names`.
pub fn segment_triples(seg: &Segment, names: Names) -> Result<Vec<Triple>> {
    let kr = names.knowrob();
    seg.validate()?;
    let me = segment_iri(seg);
    let ind = local_name(me.as_str()).to_string();
    let s: NamedOrBlankNode = me.clone().into();
    let mut out = Vec::new();
    let mut add =
        |s: &NamedOrBlankNode, p: NamedNodeRef<'_>, o: Term| out.push(Triple::new(s.clone(), p.into_owned(), o));
    let action = if seg.action.is_empty() { "Action".to_string() } else { sanitize_local(&seg.action) };
    add(&s, rdf::TYPE, in_ns(kr, &action)?.into());
    add(&s, howmodels::SEGMENT_ID, Literal::new_simple_literal(seg.id.clone()).into());
    add(&s, howmodels::TRAJECTORY, trajectory_literal(&seg.points).into());
    if let (Some(l), Some(r)) = (&seg.left_shoulder, &seg.right_shoulder) {
        add(&s, howmodels::LEFT_SHOULDER, trajectory_literal(l).into());
        add(&s, howmodels::RIGHT_SHOULDER, trajectory_literal(r).into());
    }
    for (k, v) in &seg.observables {
        let p = observable_iri(names, k)?;
        if is_class_name(v) && valid_local(v) {
            let obj: NamedOrBlankNode = nn(&format!("{}{v}_{ind}", instance::NS)).into();
            add(&obj, rdf::TYPE, in_ns(kr, v)?.into());
            add(&s, p.as_ref(), obj.into());
        } else {
            add(&s, p.as_ref(), Literal::new_simple_literal(v.clone()).into());
        }
    }
    if let Some(src) = &seg.source {
        add(&s, howmodels::HAND, Literal::new_simple_literal(src.hand.clone()).into());
        for (prop, frame) in [("startTime", src.start), ("endTime", src.end)] {
            let prop = in_ns(kr, prop)?;
            let tp: NamedOrBlankNode =
                nn(&format!("{}timepoint_{}_{frame}", instance::NS, sanitize_local(&src.episode))).into();
            add(&tp, rdf::TYPE, in_ns(kr, "TimePoint")?.into());
            add(&tp, howmodels::EPISODE, Literal::new_simple_literal(src.episode.clone()).into());
            add(&tp, howmodels::FRAME, Literal::new_typed_literal(frame.to_string(), xsd::INTEGER.into_owned()).into());
            add(&s, prop.as_ref(), tp.into());
        }
    }
    Ok(out)
}
