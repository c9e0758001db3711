//! [`Kb`], the knowledge base: a thin facade over the storage layer ([`crate::storage`]: where
//! the triples live), the graph reads ([`crate::graph`]) and the models layer
//! ([`crate::models`]: learning, the trigger, the answers). [`Kb::open_with`] is the one place a
//! knowledge base is opened. Every method takes `&self`: a knowledge base is shared between
//! threads.

use std::collections::BTreeMap;
use std::path::Path;
use std::sync::Arc;

use oxigraph::model::{NamedNode, NamedNodeRef, NamedOrBlankNode, Term, Triple};

use crate::actions::segment_triples;
use crate::error::Result;
use crate::graph::{Graph, ModelSpec};
use crate::models::{ClusterInfo, KbConfig, LearnedModel, Models, OptValue, RuleInfo, Status, TrajectoryChoice};
use crate::names::Names;
use crate::storage::{Backing, Capabilities, Compaction, Location, Rows, Solutions, Storage, Triples};
use howmodels_core::trajectory::Segment;

/// How to open a knowledge base ([`Kb::open_with`]).
#[derive(Clone, Debug)]
pub struct OpenOptions {
    /// Which store.
    pub backing: Backing,
    /// The name resolution, its KnowRob namespace (option `knowrob_namespace`).
    pub names: Names,
}

impl Default for OpenOptions {
    /// In memory, the paper's KnowRob namespace.
    fn default() -> Self {
        OpenOptions { backing: Backing::Memory, names: Names::default() }
    }
}

impl OpenOptions {
    /// A knowledge base on `backing`, the paper's KnowRob namespace.
    pub fn new(backing: Backing) -> OpenOptions {
        OpenOptions { backing, names: Names::default() }
    }

    /// The same with the KnowRob namespace `ns` (one of the two KnowRob namespaces, see
    /// [`Names::for_knowrob`]).
    pub fn knowrob_namespace(mut self, ns: &str) -> Result<OpenOptions> {
        self.names = Names::for_knowrob(ns)?;
        Ok(self)
    }
}

/// The knowledge base.
pub struct Kb {
    storage: Storage,
    models: Models,
}

impl Kb {
    /// Opens the knowledge base `options` describes: the one place a knowledge base is opened
    /// (the store is chosen by `Storage::open`). A server that does not answer fails here.
    pub fn open_with(options: &OpenOptions) -> Result<Kb> {
        let storage = Storage::open(&options.backing)?;
        let models = Models::new(KbConfig { names: options.names, ..KbConfig::default() });
        Ok(Kb { storage, models })
    }

    /// A fresh in-memory knowledge base.
    pub fn memory() -> Result<Kb> {
        Kb::open_with(&OpenOptions::default())
    }

    /// Opens (or creates) a persistent knowledge base in `dir` (needs the `rocksdb` feature).
    /// Writes are durable once the call that made them returns (RocksDB's write-ahead log).
    pub fn open(dir: &Path) -> Result<Kb> {
        Kb::open_with(&OpenOptions::new(Backing::Directory(dir.to_path_buf())))
    }

    /// The knowledge base in the graph `graph` of the SPARQL server at `endpoint` (see
    /// `storage/remote.rs`); fails when the server does not answer.
    pub fn sparql_server(endpoint: howmodels_sparql::Endpoint, graph: NamedNode) -> Result<Kb> {
        Kb::open_with(&OpenOptions::new(Backing::Sparql { endpoint, graph }))
    }

    /// The storage layer.
    pub fn storage(&self) -> &Storage {
        &self.storage
    }

    /// The graph reads, with the knowledge base's names.
    pub fn graph(&self) -> Graph<'_> {
        self.models.graph(&self.storage)
    }

    /// Where the store lives.
    pub fn location(&self) -> &Location {
        self.storage.location()
    }

    /// What differs between backends.
    pub fn capabilities(&self) -> Capabilities {
        self.storage.capabilities()
    }

    /// Change counter, bumped by every change made through this API.
    pub fn generation(&self) -> u64 {
        self.storage.generation()
    }

    /// Flushes a persistent store's buffers (no-op elsewhere).
    pub fn flush(&self) -> Result<()> {
        self.storage.flush()
    }

    /// Rebuilds an in-memory store, freeing what removed triples still hold (see
    /// `storage/embedded.rs`); `None` for other stores.
    pub fn compact(&self) -> Result<Option<Compaction>> {
        self.storage.compact()
    }

    /// Compactions of the in-memory store so far.
    pub fn compactions(&self) -> u64 {
        self.storage.compactions()
    }

    /// Cursors ([`Kb::pattern`], [`Kb::sparql`]) of this knowledge base not yet dropped.
    pub fn open_cursors(&self) -> u64 {
        self.storage.open_cursors()
    }

    /// Answers (triples, solutions) the cursors of this knowledge base decoded so far.
    pub fn decoded(&self) -> u64 {
        self.storage.decoded()
    }

    // ---- writes ----

    /// Adds a triple to the default graph without running the model trigger; true when new.
    pub fn insert_raw(&self, t: &Triple) -> Result<bool> {
        self.models.insert(&self.storage, t)
    }

    /// Adds many triples in one atomic write (all or nothing), without the trigger.
    pub fn insert_all(&self, triples: &[Triple]) -> Result<()> {
        self.models.insert_all(&self.storage, triples)
    }

    /// Removes a triple from the default graph without the trigger; true if it was there.
    pub fn remove(&self, t: &Triple) -> Result<bool> {
        self.storage.remove(t)
    }

    /// Adds a triple and runs the model trigger; true when it was new.
    pub fn assert_triple(&self, t: &Triple) -> Result<bool> {
        self.models.assert_triple(&self.storage, t)
    }

    /// Removes a triple and runs the trigger; true when it was there.
    pub fn retract_triple(&self, t: &Triple) -> Result<bool> {
        self.models.retract_triple(&self.storage, t)
    }

    /// Adds many triples in one atomic write, then runs the trigger once for every model they
    /// touch (`owl_assert_all/1`).
    pub fn assert_all(&self, ts: &[Triple]) -> Result<()> {
        self.models.assert_all(&self.storage, ts)
    }

    /// Asserts every segment as an action individual (see [`crate::actions`]) in one atomic
    /// write, in the knowledge base's KnowRob namespace; the number of action individuals.
    pub fn assert_segments(&self, segments: &[Segment]) -> Result<usize> {
        let names = self.names();
        let mut all = Vec::new();
        for s in segments {
            all.extend(segment_triples(s, names)?);
        }
        self.insert_all(&all)?;
        Ok(segments.len())
    }

    /// Loads an RDF file (at most [`crate::storage::MAX_RDF_BYTES`]) into the default graph in
    /// one atomic write. The format comes from the extension: `.ttl` Turtle, `.nt` N-Triples,
    /// `.rdf` / `.owl` / `.xml` RDF/XML (whose DOCTYPE entities are expanded first, see
    /// [`crate::rdfxml`]), `.nq`, `.trig`, `.n3`.
    pub fn load(&self, path: &Path) -> Result<usize> {
        self.models.load(&self.storage, path)
    }

    /// A SPARQL 1.1 Update, in one atomic write, over the default graph (on a server, the
    /// knowledge base's graph), the prefixes of [`crate::names::PREFIXES`] predeclared; the
    /// trigger relearns the models whose spec it changed and answers the predictions it touched.
    pub fn sparql_update(&self, update: &str) -> Result<()> {
        self.models.sparql_update(&self.storage, update)
    }

    // ---- reads ----

    /// The default graph's triples matching a pattern (`None` = any), in store order.
    pub fn triples(
        &self,
        s: Option<&NamedOrBlankNode>,
        p: Option<&NamedNode>,
        o: Option<&Term>,
    ) -> Result<Vec<Triple>> {
        self.pattern(s, p, o).collect()
    }

    /// The same triples one at a time, from a snapshot of the store taken now (see
    /// [`Storage::pattern`]).
    pub fn pattern(&self, s: Option<&NamedOrBlankNode>, p: Option<&NamedNode>, o: Option<&Term>) -> Triples {
        self.storage.pattern(s, p, o)
    }

    /// True when the default graph holds `t`.
    pub fn contains(&self, t: &Triple) -> Result<bool> {
        self.storage.contains(t)
    }

    /// Objects of `(s, p, ?)`.
    pub fn objects(&self, s: &NamedOrBlankNode, p: NamedNodeRef<'_>) -> Result<Vec<Term>> {
        self.graph().objects(s, p)
    }

    /// Subjects of `(?, p, o)`.
    pub fn subjects(&self, p: NamedNodeRef<'_>, o: &Term) -> Result<Vec<NamedOrBlankNode>> {
        self.graph().subjects(p, o)
    }

    /// Number of triples in the default graph.
    pub fn len(&self) -> Result<usize> {
        self.storage.len()
    }

    /// True when the default graph is empty.
    pub fn is_empty(&self) -> Result<bool> {
        self.storage.is_empty()
    }

    /// Writes the default graph to `path` (format by extension as for [`Kb::load`]), with the
    /// known prefixes declared.
    pub fn save(&self, path: &Path) -> Result<usize> {
        self.storage.save(path, self.names())
    }

    /// A SPARQL SELECT (or ASK: one row with one boolean variable `ask`) over the default graph.
    /// The prefixes of [`crate::names::PREFIXES`] (`rdf:`, `owl:`, `knowrob:`, `am:`, `hm:`,
    /// `inst:`, ...) are predeclared, `knowrob:` as the knowledge base's KnowRob namespace.
    pub fn sparql_select(&self, query: &str) -> Result<Rows> {
        let sols = self.sparql(query)?;
        let variables = sols.variables().to_vec();
        let rows = sols.collect::<Result<_>>()?;
        Ok(Rows { variables, rows })
    }

    /// The same solutions one at a time, as [`Kb::pattern`] gives triples.
    pub fn sparql(&self, query: &str) -> Result<Solutions> {
        self.storage.sparql(query, self.names())
    }

    // ---- configuration ----

    /// Learning parameters (a copy).
    pub fn config(&self) -> KbConfig {
        self.models.config()
    }

    /// The knowledge base's name resolution (its KnowRob namespace).
    pub fn names(&self) -> Names {
        self.models.names()
    }

    /// Replaces the learning parameters (later learning uses them).
    pub fn set_config(&self, c: KbConfig) -> Result<()> {
        self.models.set_config(c)
    }

    /// Sets one learning option (validated with the rest of the configuration; see
    /// `models/config.rs` for the options).
    pub fn set_option(&self, name: &str, value: &OptValue) -> Result<()> {
        let mut c = self.config();
        c.set_option(name, value)?;
        self.set_config(c)
    }

    /// Every option with its current value, in the order of [`crate::models::OPTION_NAMES`].
    pub fn options(&self) -> Vec<(&'static str, OptValue)> {
        self.config().options()
    }

    // ---- specs and training sets ----

    /// Every individual typed `am:ActionModel`.
    pub fn models(&self) -> Result<Vec<NamedNode>> {
        self.graph().models()
    }

    /// The model's spec, or the list of what it lacks.
    pub fn model_spec(&self, m: &NamedNode) -> Result<std::result::Result<ModelSpec, Vec<String>>> {
        self.graph().model_spec(m)
    }

    /// The training individuals of a spec (sorted, deduplicated).
    pub fn training_individuals(&self, ms: &ModelSpec) -> Result<Vec<NamedOrBlankNode>> {
        self.graph().training_individuals(ms)
    }

    /// The segment stored for an action individual, or `None` when it has no trajectory.
    pub fn segment_of(&self, x: &NamedOrBlankNode, ms: Option<&ModelSpec>) -> Result<Option<Segment>> {
        self.graph().segment_of(x, ms)
    }

    /// The spec's observable values of `x`.
    pub fn context_of(&self, x: &NamedOrBlankNode, ms: &ModelSpec) -> Result<BTreeMap<String, String>> {
        self.graph().context_of(x, ms)
    }

    /// The value of an observable object (see `graph/values.rs`).
    pub fn value_of(&self, o: &Term) -> Result<String> {
        self.graph().value_of(o)
    }

    /// Every individual typed `am:Prediction`.
    pub fn predictions(&self) -> Result<Vec<NamedOrBlankNode>> {
        self.graph().predictions()
    }

    // ---- models ----

    /// Learns (or relearns) a model now and writes the result in one atomic write.
    pub fn learn(&self, m: &NamedNode) -> Result<Status> {
        self.models.learn(&self.storage, m)
    }

    /// The model's status (never learns).
    pub fn status(&self, m: &NamedNode) -> Result<Status> {
        self.models.status(&self.storage, m)
    }

    /// The learned model, relearning first when it is stale or not learned yet.
    pub fn ensure_learned(&self, m: &NamedNode) -> Result<Arc<LearnedModel>> {
        self.models.ensure_learned(&self.storage, m)
    }

    /// The learned rules.
    pub fn rules(&self, m: &NamedNode) -> Result<Vec<RuleInfo>> {
        self.models.rules(&self.storage, m)
    }

    /// The learned clusters (leaves of the tree), by id.
    pub fn clusters(&self, m: &NamedNode) -> Result<Vec<ClusterInfo>> {
        self.models.clusters(&self.storage, m)
    }

    /// Robot use: context (observable local name -> value local name) -> cluster and its mean
    /// trajectory.
    pub fn select(&self, m: &NamedNode, context: &BTreeMap<String, String>) -> Result<TrajectoryChoice> {
        self.models.select(&self.storage, m, context)
    }

    /// Robot use with the selected cluster's movement primitive: context -> cluster, and its
    /// primitive conditioned on the start, goal and via-points of `req` (the path and its
    /// corridor, in the robot's world; docs/promp.md).
    pub fn select_path(
        &self,
        m: &NamedNode,
        context: &BTreeMap<String, String>,
        req: &howmodels_core::gram::PathRequest,
    ) -> Result<(TrajectoryChoice, howmodels_core::promp::Corridor)> {
        self.models.select_path(&self.storage, m, context, req)
    }

    /// Human use: trajectory -> cluster (CLASSIFYTRAJ on the model's tree).
    pub fn classify(&self, m: &NamedNode, seg: &Segment) -> Result<(usize, NamedNode)> {
        self.models.classify(&self.storage, m, seg)
    }

    /// Human use: trajectory -> observable -> value -> probability.
    pub fn predict_context(&self, m: &NamedNode, seg: &Segment) -> Result<BTreeMap<String, BTreeMap<String, f64>>> {
        self.models.predict_context(&self.storage, m, seg)
    }

    /// Recomputes and writes the answers of prediction `p` now (see `models/learn.rs`).
    pub fn update_prediction(&self, p: &NamedOrBlankNode) -> Result<()> {
        self.models.update_prediction(&self.storage, p)
    }
}
