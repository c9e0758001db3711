//! Names from Prolog (short names, prefixed names, full IRIs, literals) -> RDF terms, and back.
//!
//! # Resolution rules (documented in `prolog/how_models.pl` as well)
//! An atom-like name `N` is resolved as follows:
//! 1. `_:id` is a blank node.
//! 2. `prefix:local` with a prefix of [`PREFIXES`] (`rdf`, `rdfs`, `owl`, `xsd`, `knowrob`,
//!    `actionmodel` / `am`, `howmodels` / `hm`, `inst`) is that namespace plus `local`.
//! 3. Anything else containing `:` must be a full IRI: it must parse as an absolute IRI (RFC 3987)
//!    and contain `://` or start with `urn:`; otherwise it is rejected (an unknown prefix).
//! 4. A plain short name is looked up in the table [`short_table`]: rdf (`type`, `first`, ...),
//!    rdfs (`subClassOf`, `label`, ...), owl (`Class`, `Restriction`, `onProperty`, `hasValue`,
//!    ...), the action-model vocabulary (`ActionModel`, `forAction`, `observable`, `predictable`,
//!    ...), this project's vocabulary (`trajectory`, `trajectory-Mean`, `TrajectoryCluster`, ...)
//!    and the KnowRob terms of [`vocab::knowrob::SHORT_NAMES`] (`Reaching`, `Cup`, `LeftHand`,
//!    `objectActedOn`, ...).
//! 5. An unknown short name is an individual of the project's instance namespace
//!    [`vocab::instance::NS`].
//!
//! # The KnowRob namespace
//! KnowRob has two namespaces for the same terms: the paper's `http://ias.cs.tum.edu/kb/knowrob.owl#`
//! ([`vocab::knowrob`]) and, from ROS hydro on, `http://knowrob.org/kb/knowrob.owl#`
//! ([`vocab::knowrob_org`]). A [`Names`] says which one the KnowRob short names (rule 4) and the
//! prefix `knowrob:` (rule 2) stand for in a knowledge base (the option `knowrob_namespace`,
//! default the paper's); [`Names::short`] shortens only IRIs of that namespace, so that
//! `resolve(short(iri)) == iri` always holds. The free functions ([`resolve_name`], [`short`],
//! ...) are those of [`Names::PAPER`].
//!
//! Short names and local parts must be made of letters, digits, `_`, `-` and `.` (not first), so
//! that no name can carry IRI delimiters; full IRIs are validated by oxigraph. Nothing here
//! builds query or document text: the results are typed oxigraph terms, so a name can never
//! inject SPARQL or Turtle.

use std::collections::HashMap;
use std::sync::OnceLock;

use oxigraph::model::{BlankNode, Literal, NamedNode, NamedNodeRef, NamedOrBlankNode, Term};

use crate::error::{Error, Result};
use crate::vocab::{self, actionmodel, howmodels, knowrob, knowrob_org, owl, rdf, rdfs, xsd};

/// A term as it comes from Prolog, before resolution (the Prolog layer only sorts terms by shape).
#[derive(Clone, Debug, PartialEq)]
pub enum Arg {
    /// An atom: short name, `prefix:local`, `_:blank` or a full IRI. `a-b` terms arrive here as
    /// the atom `a-b` (the paper's `trajectory-Mean`).
    Atom(String),
    /// A `Prefix:Local` compound term.
    Prefixed(String, String),
    /// A string: an `xsd:string` literal.
    Str(String),
    /// `Text@Lang`.
    Lang(String, String),
    /// `Lexical^^Type`: Type is resolved like any name.
    Typed(String, Box<Arg>),
    /// An integer: `xsd:integer`.
    Int(i64),
    /// A float: `xsd:double`.
    Float(f64),
}

/// Known prefixes: `(prefix, namespace)`; the first prefix of a namespace is its canonical one.
pub const PREFIXES: &[(&str, &str)] = &[
    ("rdf", rdf::NS),
    ("rdfs", rdfs::NS),
    ("owl", owl::NS),
    ("xsd", xsd::NS),
    ("knowrob", knowrob::NS),
    ("actionmodel", actionmodel::NS),
    ("am", actionmodel::NS),
    ("howmodels", howmodels::NS),
    ("hm", howmodels::NS),
    ("inst", vocab::instance::NS),
];

/// A serializer for `format` declaring the canonical prefix of every known namespace (the
/// first of [`PREFIXES`] for it), as `kb_save/1` and the learned OWL files write them
/// ([`Names::PAPER`]'s; see [`Names::serializer`]).
pub fn serializer(format: oxigraph::io::RdfFormat) -> Result<oxigraph::io::RdfSerializer> {
    Names::PAPER.serializer(format)
}

/// The namespace of a known prefix ([`Names::PAPER`]'s).
pub fn prefix_ns(prefix: &str) -> Option<&'static str> {
    Names::PAPER.prefix_ns(prefix)
}

/// Name resolution of one knowledge base: which KnowRob namespace the KnowRob short names and
/// the prefix `knowrob:` stand for (see the module doc).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Names {
    knowrob: &'static str,
}

impl Default for Names {
    fn default() -> Self {
        Names::PAPER
    }
}

impl Names {
    /// The paper's KnowRob namespace `http://ias.cs.tum.edu/kb/knowrob.owl#` (the default).
    pub const PAPER: Names = Names { knowrob: knowrob::NS };
    /// KnowRob's namespace from ROS hydro on, `http://knowrob.org/kb/knowrob.owl#`.
    pub const KNOWROB_ORG: Names = Names { knowrob: knowrob_org::NS };

    /// The resolution for a KnowRob namespace given as its IRI (one of
    /// [`vocab::KNOWROB_NAMESPACES`]; anything else is an error listing them).
    pub fn for_knowrob(ns: &str) -> Result<Names> {
        match vocab::KNOWROB_NAMESPACES.iter().find(|k| **k == ns) {
            Some(k) => Ok(Names { knowrob: k }),
            None => Err(Error::domain(
                "knowrob_namespace",
                ns,
                format!(
                    "knowrob_namespace: {ns:?} is not a KnowRob namespace (known: {})",
                    vocab::KNOWROB_NAMESPACES.join(", ")
                ),
            )),
        }
    }

    /// The KnowRob namespace short names resolve into.
    pub fn knowrob(&self) -> &'static str {
        self.knowrob
    }

    /// [`PREFIXES`] with `knowrob` bound to this resolution's KnowRob namespace.
    pub fn prefixes(&self) -> impl Iterator<Item = (&'static str, &'static str)> + '_ {
        PREFIXES.iter().map(move |(p, ns)| (*p, if *ns == knowrob::NS { self.knowrob } else { *ns }))
    }

    /// The namespace of a known prefix.
    pub fn prefix_ns(&self, prefix: &str) -> Option<&'static str> {
        self.prefixes().find(|(p, _)| *p == prefix).map(|(_, ns)| ns)
    }

    /// A serializer for `format` declaring the canonical prefix of every known namespace.
    pub fn serializer(&self, format: oxigraph::io::RdfFormat) -> Result<oxigraph::io::RdfSerializer> {
        let mut ser = oxigraph::io::RdfSerializer::from_format(format);
        let mut seen: Vec<&str> = Vec::new();
        for (p, ns) in self.prefixes() {
            if seen.contains(&ns) {
                continue;
            }
            seen.push(ns);
            ser = ser.with_prefix(p, ns).map_err(|e| Error::name(format!("prefix {p}: {e}")))?;
        }
        Ok(ser)
    }

    /// A short name's IRI (the table's, moved into this KnowRob namespace).
    fn table_iri(&self, name: &str) -> Option<String> {
        let full = short_table().get(name)?;
        Some(if self.knowrob == knowrob::NS {
            full.clone()
        } else {
            vocab::knowrob_in(full, self.knowrob).unwrap_or_else(|| full.clone())
        })
    }

    /// The short name of an IRI, if the table has one in this resolution.
    fn table_short(&self, iri: &str) -> Option<&'static str> {
        let key = if self.knowrob == knowrob::NS {
            iri.to_string()
        } else if iri.starts_with(self.knowrob) {
            vocab::knowrob_in(iri, knowrob::NS)?
        } else if iri.starts_with(knowrob::NS) {
            return None; // the other KnowRob namespace: no short name here
        } else {
            iri.to_string()
        };
        reverse_table().get(&key).copied()
    }

    /// Resolution of an atom-like name (rules 1-5 of the module doc).
    pub fn resolve_name(&self, name: &str) -> Result<NamedOrBlankNode> {
        if let Some(id) = name.strip_prefix("_:") {
            return BlankNode::new(id)
                .map(Into::into)
                .map_err(|e| Error::domain("blank_node", name, format!("invalid blank node {name:?}: {e}")));
        }
        if let Some((prefix, local)) = name.split_once(':') {
            if let Some(ns) = self.prefix_ns(prefix) {
                return Ok(in_ns(ns, local)?.into());
            }
            if name.contains("://") || name.starts_with("urn:") {
                return Ok(iri(name.to_string())?.into());
            }
            return Err(Error::UnknownPrefix {
                prefix: prefix.to_string(),
                message: format!(
                    "{name:?}: unknown prefix {prefix:?} (known: {}) and not a full IRI",
                    PREFIXES.iter().map(|p| p.0).collect::<Vec<_>>().join(", ")
                ),
            });
        }
        if name.is_empty() {
            return Err(Error::name("empty name"));
        }
        if let Some(full) = self.table_iri(name) {
            return Ok(NamedNode::new_unchecked(full).into());
        }
        Ok(in_ns(vocab::instance::NS, name)?.into())
    }

    /// An argument as a subject (IRI or blank node).
    pub fn resolve_subject(&self, arg: &Arg) -> Result<NamedOrBlankNode> {
        match arg {
            Arg::Atom(a) => self.resolve_name(a),
            Arg::Prefixed(p, l) => {
                let ns = self.prefix_ns(p).ok_or_else(|| Error::UnknownPrefix {
                    prefix: p.clone(),
                    message: format!("unknown prefix {p:?} in {p}:{l}"),
                })?;
                Ok(in_ns(ns, l)?.into())
            }
            other => Err(Error::name(format!("a literal cannot be a subject or predicate: {other:?}"))),
        }
    }

    /// An argument as an IRI (predicates, datatypes).
    pub fn resolve_iri(&self, arg: &Arg) -> Result<NamedNode> {
        match self.resolve_subject(arg)? {
            NamedOrBlankNode::NamedNode(n) => Ok(n),
            NamedOrBlankNode::BlankNode(b) => {
                Err(Error::name(format!("a blank node (_:{}) is not allowed here", b.as_str())))
            }
        }
    }

    /// An argument as an object (any RDF term).
    pub fn resolve_object(&self, arg: &Arg) -> Result<Term> {
        Ok(match arg {
            Arg::Atom(_) | Arg::Prefixed(..) => self.resolve_subject(arg)?.into(),
            Arg::Str(s) => Literal::new_simple_literal(s.clone()).into(),
            Arg::Lang(s, l) => Literal::new_language_tagged_literal(s.clone(), l.clone())
                .map_err(|e| Error::domain("language_tag", l, format!("invalid language tag {l:?}: {e}")))?
                .into(),
            Arg::Typed(lex, ty) => {
                let ty = self.resolve_iri(ty)?;
                Literal::new_typed_literal(lex.clone(), ty).into()
            }
            Arg::Int(i) => Literal::new_typed_literal(i.to_string(), xsd::INTEGER.into_owned()).into(),
            Arg::Float(f) => {
                if !f.is_finite() {
                    return Err(Error::name(format!("non-finite float {f}")));
                }
                Literal::new_typed_literal(format!("{f:?}"), xsd::DOUBLE.into_owned()).into()
            }
        })
    }

    /// The inverse of [`Names::resolve_name`] for IRIs: `resolve_name(short(iri))` is `iri` again.
    pub fn short(&self, iri: &str) -> Short {
        if let Some(s) = self.table_short(iri) {
            return Short::Name(s.to_string());
        }
        if let Some(local) = iri.strip_prefix(vocab::instance::NS) {
            if valid_local(local) && !short_table().contains_key(local) {
                return Short::Name(local.to_string());
            }
        }
        for (p, ns) in self.prefixes() {
            if let Some(local) = iri.strip_prefix(ns) {
                if valid_local(local) {
                    return Short::Prefixed(p, local.to_string());
                }
            }
        }
        Short::Iri(iri.to_string())
    }
}

/// The short-name table: short name -> full IRI.
pub fn short_table() -> &'static HashMap<&'static str, String> {
    static TABLE: OnceLock<HashMap<&'static str, String>> = OnceLock::new();
    TABLE.get_or_init(|| {
        let mut t = HashMap::new();
        let mut add = |ns: &str, names: &[&'static str]| {
            for n in names {
                t.entry(*n).or_insert_with(|| format!("{ns}{n}"));
            }
        };
        add(rdf::NS, &["type", "first", "rest", "nil", "Property"]);
        add(
            owl::NS,
            &[
                "Class",
                "Restriction",
                "onProperty",
                "hasValue",
                "someValuesFrom",
                "allValuesFrom",
                "equivalentClass",
                "intersectionOf",
                "unionOf",
                "ObjectProperty",
                "DatatypeProperty",
                "AnnotationProperty",
                "NamedIndividual",
                "Thing",
                "Ontology",
                "imports",
                "sameAs",
            ],
        );
        add(rdfs::NS, &["subClassOf", "subPropertyOf", "label", "comment", "domain", "range"]);
        add(actionmodel::NS, actionmodel::SHORT_NAMES);
        add(howmodels::NS, howmodels::SHORT_NAMES);
        add(knowrob::NS, knowrob::SHORT_NAMES);
        t
    })
}

fn reverse_table() -> &'static HashMap<String, &'static str> {
    static REV: OnceLock<HashMap<String, &'static str>> = OnceLock::new();
    REV.get_or_init(|| short_table().iter().map(|(k, v)| (v.clone(), *k)).collect())
}

/// True for a valid short name / local part: letters, digits, `_`, `-`, `.`; not starting with
/// `-` or `.`.
pub fn valid_local(s: &str) -> bool {
    let mut chars = s.chars();
    match chars.next() {
        Some(c) if c.is_alphanumeric() || c == '_' => {}
        _ => return false,
    }
    chars.all(|c| c.is_alphanumeric() || matches!(c, '_' | '-' | '.'))
}

/// Turns any text into a valid local name (invalid characters become `_`).
pub fn sanitize_local(s: &str) -> String {
    let mut out: String =
        s.chars().map(|c| if c.is_alphanumeric() || matches!(c, '_' | '-' | '.') { c } else { '_' }).collect();
    if !out.chars().next().is_some_and(|c| c.is_alphanumeric() || c == '_') {
        out.insert(0, '_');
    }
    out
}

/// A full IRI, checked. One in a namespace of [`PREFIXES`] (or KnowRob's other one) whose
/// rest is a valid local name is an IRI for the reason [`in_ns`] gives, so it is not parsed
/// (the common case: every `owl_assert/3` and `owl_has/3` of full IRIs resolves three);
/// anything else is parsed as RFC 3987 says, without a copy.
fn iri(s: String) -> Result<NamedNode> {
    let known = PREFIXES.iter().map(|p| p.1).chain([knowrob_org::NS]);
    for ns in known {
        if let Some(local) = s.strip_prefix(ns) {
            if valid_local(local) {
                debug_assert!(NamedNode::new(s.as_str()).is_ok(), "{s}");
                return Ok(NamedNode::new_unchecked(s));
            }
        }
    }
    match NamedNodeRef::new(&s) {
        Ok(_) => Ok(NamedNode::new_unchecked(s)),
        Err(e) => Err(Error::domain("iri", s.as_str(), format!("invalid IRI <{s}>: {e}"))),
    }
}

/// `ns` + `local` after checking `local`.
pub fn in_ns(ns: &str, local: &str) -> Result<NamedNode> {
    if !valid_local(local) {
        return Err(Error::domain(
            "rdf_local_name",
            local,
            format!("invalid local name {local:?} (letters, digits, _ - . only)"),
        ));
    }
    // No second parse: every namespace here is an absolute IRI ending in `#` or `/`, and a valid
    // local name is made of iunreserved characters (Unicode letters and digits are all in
    // RFC 3987's ucschar ranges), so the concatenation is an IRI (checked in debug builds).
    let full = format!("{ns}{local}");
    debug_assert!(NamedNode::new(full.as_str()).is_ok(), "{full}");
    Ok(NamedNode::new_unchecked(full))
}

/// Resolution of an atom-like name (rules 1-5 of the module doc), [`Names::PAPER`]'s.
pub fn resolve_name(name: &str) -> Result<NamedOrBlankNode> {
    Names::PAPER.resolve_name(name)
}

/// An argument as a subject (IRI or blank node), [`Names::PAPER`]'s.
pub fn resolve_subject(arg: &Arg) -> Result<NamedOrBlankNode> {
    Names::PAPER.resolve_subject(arg)
}

/// An argument as an IRI (predicates, datatypes), [`Names::PAPER`]'s.
pub fn resolve_iri(arg: &Arg) -> Result<NamedNode> {
    Names::PAPER.resolve_iri(arg)
}

/// An argument as an object (any RDF term), [`Names::PAPER`]'s.
pub fn resolve_object(arg: &Arg) -> Result<Term> {
    Names::PAPER.resolve_object(arg)
}

/// The shortest name that resolves back to `iri`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Short {
    /// A short name of the table or an instance-namespace name.
    Name(String),
    /// `prefix:local`.
    Prefixed(&'static str, String),
    /// No shorter form: the IRI itself.
    Iri(String),
}

/// The inverse of [`resolve_name`] for IRIs: `resolve_name(short(iri))` is `iri` again.
pub fn short(iri: &str) -> Short {
    Names::PAPER.short(iri)
}

/// The local name of an IRI: the part after the last `#`, or else after the last `/`.
pub fn local_name(iri: &str) -> &str {
    match iri.rfind('#') {
        Some(i) => &iri[i + 1..],
        None => iri.rsplit('/').next().unwrap_or(iri),
    }
}

/// The local-name view of a term, as the action models use values: IRIs by local name,
/// literals by their lexical form.
pub fn term_local(t: &Term) -> String {
    match t {
        Term::NamedNode(n) => local_name(n.as_str()).to_string(),
        Term::BlankNode(b) => format!("_:{}", b.as_str()),
        Term::Literal(l) => l.value().to_string(),
        #[allow(unreachable_patterns)]
        _ => t.to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Full IRIs: the namespace shortcut gives what the RFC 3987 parse gives, and what is not an
    /// IRI is an error whether it starts with a known namespace or not.
    #[test]
    fn full_iris_in_known_namespaces_and_elsewhere() {
        let ok = [
            format!("{}e123", vocab::instance::NS),
            format!("{}Reaching", knowrob::NS),
            format!("{}Cup", knowrob_org::NS),
            format!("{}type", rdf::NS),
            format!("{}a-b.c_d", howmodels::NS),
            vocab::instance::NS.to_string(),           // the namespace itself: parsed
            format!("{}x/y?z=1", vocab::instance::NS), // not a local name: parsed
            "http://example.org/any/path#frag".to_string(),
            "urn:isbn:0451450523".to_string(),
        ];
        for s in ok {
            let n = iri(s.clone()).unwrap_or_else(|e| panic!("{s}: {e}"));
            assert_eq!(n.as_str(), s);
            assert_eq!(NamedNode::new(s.as_str()).unwrap(), n);
        }
        for s in [
            format!("{}a b", vocab::instance::NS),
            format!("{}x<y>", knowrob::NS),
            "http://example.org/a b".to_string(),
            "http://[bad-host/x".to_string(),
        ] {
            let e = iri(s.clone()).unwrap_err().to_string();
            assert!(e.contains("invalid IRI") && e.contains(&s), "{s}: {e}");
        }
    }
}
