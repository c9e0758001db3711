//! The report, `index.html`: one page per output directory that needs nothing but the files
//! beside it (the style is inline, there is no script, nothing is fetched from the network).
//! Each model is a section: its summary at the top (the facts the caller gives, such as where
//! the data came from; the trajectories and clusters; the adjusted Rand index against the known
//! classes; the stop rule and split as the model holds them; the learned table as an HTML table
//! and the rules), then its figures, each with a one-line caption. [`write_page`] writes a page
//! of several sections (the experiment's, with the figures in subdirectories).

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::Path;

use super::clusters::rule_text;
use super::describe::{split_rule, stop_rule};
use super::style::escape;
use super::{Inputs, Rendered, Scene};
use crate::error::{Error, Result};
use howmodels_core::eval::adjusted_rand_index;
use howmodels_core::gram::UNKNOWN;

/// A table of the summary.
#[derive(Clone, Debug, PartialEq)]
pub struct Table {
    /// Its heading.
    pub caption: String,
    /// Column names.
    pub header: Vec<String>,
    /// Rows of cells (as many as the header).
    pub rows: Vec<Vec<String>>,
}

/// The summary of one model, at the top of its section.
#[derive(Clone, Debug, PartialEq)]
pub struct Summary {
    /// The section's heading: what was clustered (and the model's name when it has rules).
    pub heading: String,
    /// (label, text) rows: the caller's facts first, then the counts, the ARI, the rules.
    pub facts: Vec<(String, String)>,
    /// The learned table (Table I), when rules were given.
    pub table: Option<Table>,
    /// The learned rules, one a line.
    pub rules: Vec<String>,
}

/// A section of a page: a model's summary and figures, the figures in `dir` (relative to the
/// page, `""` or ending in `/`).
#[derive(Clone, Debug)]
pub struct Section<'a> {
    /// Where the figures are, relative to the page.
    pub dir: String,
    /// The rendered model.
    pub rendered: &'a Rendered,
}

/// The summary of `scene` with what `inputs` add.
pub fn summarise(scene: &Scene, inputs: &Inputs) -> Summary {
    let model = scene.model;
    let mut facts: Vec<(String, String)> = inputs.facts.to_vec();
    let root = model.root.size;
    facts.push((
        "Trajectories".into(),
        match scene.members {
            Some(m) => format!("{} drawn; {root} in the tree's root after outlier removal", m.len()),
            None => format!("{root} in the tree's root after outlier removal"),
        },
    ));
    let inner = model.root.walk().iter().filter(|n| !n.is_leaf()).count();
    facts.push(("Clusters".into(), format!("{} ({inner} splits)", model.n_clusters)));
    if let (Some(m), Some(classes)) = (scene.members, inputs.classes) {
        let labelled: Vec<(usize, &str)> =
            m.iter().filter_map(|m| classes.get(&m.segment.id).map(|c| (m.cluster, c.as_str()))).collect();
        if !labelled.is_empty() {
            let got: Vec<usize> = labelled.iter().map(|l| l.0).collect();
            let truth: Vec<&str> = labelled.iter().map(|l| l.1).collect();
            let k = truth.iter().collect::<std::collections::BTreeSet<_>>().len();
            facts.push((
                "Adjusted Rand index".into(),
                format!(
                    "{:.3} against {} ({k} classes, {} trajectories)",
                    adjusted_rand_index(&got, &truth),
                    inputs.class_kind.unwrap_or("the known classes"),
                    labelled.len()
                ),
            ));
        }
    }
    let (kind, stop) = stop_rule(model);
    facts.push(("Stop rule".into(), format!("{kind}: {stop}")));
    facts.push(("Split".into(), split_rule(model)));
    let heading = match inputs.rules {
        Some(r) => format!("{} ({})", scene.subject, r.spec.name),
        None => scene.subject.clone(),
    };
    let table = inputs.rules.map(|r| learned_table(scene, inputs, r));
    let rules = inputs
        .rules
        .map(|r| {
            r.rules
                .iter()
                .map(|x| {
                    format!(
                        "{} → cluster {} (support {}, confidence {:.2})",
                        rule_text(x),
                        x.cluster,
                        x.support,
                        x.confidence
                    )
                })
                .collect()
        })
        .unwrap_or_default();
    Summary { heading, facts, table, rules }
}

/// Table I: every observed combination of the observables, its cluster (every cluster with its
/// count where its trajectories spread; the rules' cluster where it differs), its number of
/// trajectories and, when classes are known, the majority class of its members.
fn learned_table(scene: &Scene, inputs: &Inputs, r: &howmodels_core::gram::ActionModel) -> Table {
    let obs = &r.spec.observables;
    // classes of the members per combination of values
    let mut by_combo: BTreeMap<Vec<&str>, BTreeMap<&str, usize>> = BTreeMap::new();
    if let (Some(m), Some(classes)) = (scene.members, inputs.classes) {
        for m in m {
            let Some(c) = classes.get(&m.segment.id) else { continue };
            let key: Vec<&str> = obs
                .iter()
                .map(|o| m.segment.observables.get(o).map(String::as_str).filter(|v| !v.is_empty()).unwrap_or(UNKNOWN))
                .collect();
            *by_combo.entry(key).or_default().entry(c.as_str()).or_default() += 1;
        }
    }
    let with_classes = !by_combo.is_empty();
    let mut header: Vec<String> = obs.clone();
    header.extend(["cluster".to_string(), "n".to_string()]);
    if with_classes {
        header.push(format!("majority of {}", inputs.class_kind.unwrap_or("the known classes")));
    }
    let rows = r
        .table
        .iter()
        .map(|row| {
            let mut cells: Vec<String> = row.values.iter().map(|(_, v)| v.clone()).collect();
            // The majority cluster; where the instances spread, every cluster with its count.
            let mut cell = if row.counts.len() > 1 {
                let mut counts: Vec<(&usize, &usize)> = row.counts.iter().collect();
                counts.sort_by(|a, b| b.1.cmp(a.1).then(a.0.cmp(b.0)));
                counts.iter().map(|(c, k)| format!("{c} ({k})")).collect::<Vec<_>>().join(", ")
            } else {
                row.cluster.to_string()
            };
            if row.predicted != row.cluster {
                cell += &format!("; the rules: {}", row.predicted);
            }
            cells.push(cell);
            cells.push(row.support.to_string());
            if with_classes {
                let key: Vec<&str> = row.values.iter().map(|(_, v)| v.as_str()).collect();
                let cell = by_combo
                    .get(&key)
                    .and_then(|counts| {
                        let total: usize = counts.values().sum();
                        counts
                            .iter()
                            .max_by(|a, b| a.1.cmp(b.1).then_with(|| b.0.cmp(a.0)))
                            .map(|(c, k)| format!("{c} ({k} of {total})"))
                    })
                    .unwrap_or_default();
                cells.push(cell);
            }
            cells
        })
        .collect();
    Table { caption: "The learned table (Table I)".into(), header, rows }
}

const STYLE: &str = "\
body { font-family: sans-serif; max-width: 1450px; margin: 1em auto; padding: 0 1em; line-height: 1.4; color: #222; }
h1 { font-size: 1.6em; margin-bottom: .3em; } h2 { margin-top: 2em; border-bottom: 1px solid #ccc; }
h3 { margin-bottom: .3em; }
table { border-collapse: collapse; margin: .3em 0 1em; }
th, td { border: 1px solid #ccc; padding: .2em .6em; text-align: left; vertical-align: top; }
thead th { background: #f2f2f2; }
table.facts th { background: #f7f7f7; white-space: nowrap; }
ul.rules { font-family: monospace; padding-left: 1.2em; }
figure { margin: 1.5em 0 2.5em; } img { max-width: 100%; height: auto; border: 1px solid #ddd; }
figcaption { margin-top: .4em; }
nav a { margin-right: 1.2em; }
p, li, td { overflow-wrap: anywhere; }
";

fn table_html(html: &mut String, t: &Table) {
    let _ = write!(html, "<h3>{}</h3>\n<table>\n<thead><tr>", escape(&t.caption));
    for h in &t.header {
        let _ = write!(html, "<th>{}</th>", escape(h));
    }
    html.push_str("</tr></thead>\n<tbody>\n");
    for row in &t.rows {
        html.push_str("<tr>");
        for c in row {
            let _ = write!(html, "<td>{}</td>", escape(c));
        }
        html.push_str("</tr>\n");
    }
    html.push_str("</tbody>\n</table>\n");
}

/// An HTML id from a heading: letters and digits, the rest `-`.
fn anchor(s: &str) -> String {
    s.chars().map(|c| if c.is_ascii_alphanumeric() { c.to_ascii_lowercase() } else { '-' }).collect()
}

/// Writes the page `path`: `title`, the `intro` paragraphs, a table of contents when there are
/// several sections, and every section (summary, then figures with captions).
pub fn write_page(path: &Path, title: &str, intro: &[String], sections: &[Section]) -> Result<()> {
    let mut html = format!(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n\
         <meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>{t}</title>\n\
         <style>\n{STYLE}</style>\n</head>\n<body>\n<h1>{t}</h1>\n",
        t = escape(title)
    );
    for p in intro {
        let _ = writeln!(html, "<p>{}</p>", escape(p));
    }
    let ids: Vec<String> =
        sections.iter().enumerate().map(|(k, s)| format!("s{k}-{}", anchor(&s.rendered.summary.heading))).collect();
    if sections.len() > 1 {
        html.push_str("<nav>Contents:");
        for (s, id) in sections.iter().zip(&ids) {
            let _ = write!(html, " <a href=\"#{id}\">{}</a>", escape(&s.rendered.summary.heading));
        }
        html.push_str("</nav>\n");
    }
    for (s, id) in sections.iter().zip(&ids) {
        let sum = &s.rendered.summary;
        let _ = writeln!(html, "<section id=\"{id}\">\n<h2>{}</h2>\n<table class=\"facts\">", escape(&sum.heading));
        for (k, v) in &sum.facts {
            let _ = writeln!(html, "<tr><th>{}</th><td>{}</td></tr>", escape(k), escape(v));
        }
        html.push_str("</table>\n");
        if let Some(t) = &sum.table {
            table_html(&mut html, t);
        }
        if !sum.rules.is_empty() {
            html.push_str("<h3>The learned rules</h3>\n<ul class=\"rules\">\n");
            for r in &sum.rules {
                let _ = writeln!(html, "<li>{}</li>", escape(r));
            }
            html.push_str("</ul>\n");
        }
        html.push_str("<h3>Figures</h3>\n");
        for f in &s.rendered.figures {
            let src = format!("{}{}", s.dir, f.file);
            let _ = writeln!(
                html,
                "<figure>\n<img src=\"{src}\" alt=\"{alt}\">\n<figcaption>{cap}</figcaption>\n</figure>",
                src = escape(&src),
                alt = escape(&f.caption),
                cap = escape(&f.caption)
            );
        }
        html.push_str("</section>\n");
    }
    html.push_str("</body>\n</html>\n");
    std::fs::write(path, html).map_err(|e| Error::io(path, e))
}
