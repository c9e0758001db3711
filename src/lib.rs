//! # howmodels
//!
//! The SWI-Prolog foreign library of howmodels (feature `prolog`): the predicates of
//! `prolog/how_models.pl` (`owl_assert/3` of action-model specs, `owl_has/3`, `kb_sparql/2`, the
//! loaders, `select_trajectory/4`, ...), a thin layer over the knowledge base of `howmodels-kb`,
//! which in turn sits on the paper's algorithms in `howmodels-core`. The workspace:
//!
//! | crate | what |
//! |---|---|
//! | `howmodels-core` | trajectories, the angle distance, the Hopkins index, CLUSTERTRAJ / CLASSIFYTRAJ, GrAM |
//! | `howmodels-io` | file formats: segments, step vectors, TUM Kitchen, motion capture, models |
//! | `howmodels-synth` | the simulated kitchen |
//! | `howmodels-plot` | the paper's figures |
//! | `howmodels-kb` | the RDF knowledge base (oxigraph) |
//! | `howmodels-cli` | the `howmodels` command |
//! | `howmodels` (this) | the SWI-Prolog foreign library |

#[cfg(feature = "prolog")]
pub mod prolog;
