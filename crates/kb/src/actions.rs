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
//!   there (`objectActedOn`, `bodyPartsUsed` are KnowRob's), else `knowrob:k`; a value that is a
//!   valid local name is a class `knowrob:v`, and the action gets a fresh object individual
//!   `inst:<v>_<action individual>` of that class (e.g. `Cup_Reaching_12 a knowrob:Cup`): one
//!   individual per segment and value, since a segment names only the class of what it acted on
//!   (hands included: `LeftHand_Reaching_12 a knowrob:LeftHand`). Other values are string
//!   literals;
//! - with a source: `howmodels:hand "lefthand"`, and `knowrob:startTime` / `knowrob:endTime`
//!   time points `inst:timepoint_<episode>_<frame>` (`a knowrob:TimePoint`, `howmodels:episode`,
//!   `howmodels:frame`).
//!
//! Reading back ([`value_of`]): the value of an observable is the local name of the most specific
//! `rdf:type` of the object individual (types in the rdf, rdfs and owl namespaces do not count),
//! or the object's own local name when it has no such type (a class used directly), or a
//! literal's text. The same reading turns a context of `select` into values, so a context may
//! name classes (`'Cup'`) or individuals (`cup_3`).

use oxigraph::model::{Literal, NamedNode, NamedNodeRef, NamedOrBlankNode, Term, Triple};

use super::names::{in_ns, local_name, sanitize_local, valid_local, Names};
use super::owl::trajectory_literal;
use super::store::Kb;
use super::vocab::{howmodels, instance, owl, rdf, rdfs, xsd};
use crate::error::Result;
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
        if valid_local(v) {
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

/// Asserts every segment in one transaction, in the knowledge base's KnowRob namespace; returns
/// the number of action individuals.
pub fn assert_segments(kb: &Kb, segments: &[Segment]) -> Result<usize> {
    let names = kb.names();
    let mut all = Vec::new();
    for s in segments {
        all.extend(segment_triples(s, names)?);
    }
    kb.insert_all(&all)?;
    Ok(segments.len())
}

/// Types that say what kind of RDF resource something is (`owl:Class`, `owl:NamedIndividual`,
/// `rdfs:Class`, ...), not which class of things it belongs to: the rdf, rdfs and owl namespaces.
fn is_meta(iri: &str) -> bool {
    iri.starts_with(owl::NS) || iri.starts_with(rdfs::NS) || iri.starts_with(rdf::NS)
}

/// The value of an observable object (see the module doc). A class used as the value (typed
/// only `owl:Class` and the like, e.g. `knowrob:Cup` once knowrob.owl is loaded) is its own
/// local name, as is an individual without a type.
pub fn value_of(kb: &Kb, o: &Term) -> Result<String> {
    match o {
        Term::NamedNode(_) | Term::BlankNode(_) => {
            let s: NamedOrBlankNode = match o {
                Term::NamedNode(n) => n.clone().into(),
                Term::BlankNode(b) => b.clone().into(),
                _ => unreachable!(),
            };
            let mut types: Vec<String> = kb
                .objects(&s, rdf::TYPE)?
                .into_iter()
                .filter_map(|t| match t {
                    Term::NamedNode(n) if !is_meta(n.as_str()) => Some(n.into_string()),
                    _ => None,
                })
                .collect();
            types.sort();
            if types.is_empty() {
                return Ok(super::names::term_local(o));
            }
            // Most specific: a type that is no (direct) superclass of another of the types.
            let specific = types
                .iter()
                .find(|t| {
                    !types.iter().any(|u| {
                        u != *t
                            && kb
                                .triples(
                                    Some(&nn(u).into()),
                                    Some(&rdfs::SUB_CLASS_OF.into_owned()),
                                    Some(&nn(t).into()),
                                )
                                .is_ok_and(|v| !v.is_empty())
                    })
                })
                .unwrap_or(&types[0]);
            Ok(local_name(specific).to_string())
        }
        _ => Ok(super::names::term_local(o)),
    }
}
