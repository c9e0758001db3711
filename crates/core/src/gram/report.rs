//! Text views of a learned model: the rules and the full table (Table I).

use std::fmt::Write;

use super::ActionModel;

impl ActionModel {
    /// The rules, one a line: `objectActedOn = Cup -> cluster 4   (support 12, confidence 1.00)`.
    pub fn rules_text(&self) -> String {
        let mut s = String::new();
        for r in &self.rules {
            let cond = if r.conditions.is_empty() {
                "(always)".to_string()
            } else {
                r.conditions.iter().map(|(o, v)| format!("{o} = {v}")).collect::<Vec<_>>().join(" AND ")
            };
            let _ = writeln!(
                s,
                "{cond} -> cluster {}   (support {}, confidence {:.2})",
                r.cluster, r.support, r.confidence
            );
        }
        s
    }

    /// The Table-I view: every observed combination, its majority cluster, the cluster the
    /// rules predict, and the instances per cluster. Tab-separated with a header.
    pub fn table_text(&self) -> String {
        let mut s = String::new();
        let _ = writeln!(s, "{}\tcluster\tpredicted\tsupport\tcounts", self.spec.observables.join("\t"));
        for row in &self.table {
            let vals: Vec<&str> = row.values.iter().map(|(_, v)| v.as_str()).collect();
            let counts: Vec<String> = row.counts.iter().map(|(k, c)| format!("{k}:{c}")).collect();
            let _ = writeln!(
                s,
                "{}\t{}\t{}\t{}\t{}",
                vals.join("\t"),
                row.cluster,
                row.predicted,
                row.support,
                counts.join(" ")
            );
        }
        s
    }
}
