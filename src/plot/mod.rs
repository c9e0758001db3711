//! The paper's figures as SVG. Filled in by the experiment work.
