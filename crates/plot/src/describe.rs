//! The model's parameters in words, read from the model (never from the defaults): the stop
//! rule with the cohesion threshold it gave, the split components, the distance, the outlier
//! test, and compact labels of component sets. Fig. 8's title and the report's summary use them.

use howmodels_core::cluster::{ClusterModel, SplitComponents, StopRule};
use howmodels_core::Metric;

/// A number as the figures print parameters: at most 3 decimals, trailing zeros dropped.
fn num(v: f64) -> String {
    super::style::tick(&v)
}

/// The stop rule (Fig. 5 step 5) with the parameters the model holds: its name and what it
/// says, e.g. ("relative", "a node is a leaf when its cohesion is below max(0.4 x root
/// cohesion 0.355, floor 0.12) = 0.142, when no component's Hopkins index reaches 0.5, or
/// below 6 trajectories").
pub fn stop_rule(model: &ClusterModel) -> (&'static str, String) {
    let p = &model.params;
    let rest = format!(
        "when no component's Hopkins index reaches {}, or below {} trajectories",
        num(p.hopkins_min()),
        p.min_split_size()
    );
    match p.stop() {
        StopRule::Relative => (
            "relative",
            format!(
                "a node is a leaf when its cohesion is below max({} x root cohesion {:.3}, floor {}) = {:.3}, {rest}",
                num(p.relative_threshold()),
                model.root.cohesion,
                num(p.relative_floor()),
                model.cohesion_threshold()
            ),
        ),
        StopRule::Paper => {
            ("the paper's", format!("a node is a leaf when its cohesion is below thr = {}, {rest}", num(p.threshold())))
        }
        StopRule::Separation => {
            let s = p.separation();
            (
                "separation test",
                format!(
                    "a node is split only where its 2-means halves are separated beyond {} structureless \
                     references by {} sd and a gain of {}; a leaf when its cohesion is below {}, {rest}",
                    s.references,
                    num(s.sigmas),
                    num(s.min_gain),
                    num(p.threshold())
                ),
            )
        }
    }
}

/// How a node is split (Fig. 5 step 6), the distance and the outlier test, e.g. "2-means on
/// every component whose Hopkins index reaches 0.5 (at least the d = 5 highest); distance eq. 5
/// (mean angle); outliers beyond 2 sd removed at every node (eq. 12)".
pub fn split_rule(model: &ClusterModel) -> String {
    let p = &model.params;
    let split = match p.split_components() {
        SplitComponents::Clustered => format!(
            "2-means on every component whose Hopkins index reaches {} (at least the d = {} highest)",
            num(p.hopkins_min()),
            p.dims()
        ),
        SplitComponents::Top => format!("2-means on the d = {} components of highest Hopkins index", p.dims()),
    };
    let metric = match p.metric() {
        Metric::Angle => "eq. 5 (mean angle)",
        Metric::AngleLength => "eq. 6 (angle and length)",
    };
    let outliers = if p.remove_outliers() {
        format!("outliers beyond {} sd removed at every node (eq. 12)", num(p.outlier_sigma()))
    } else {
        "no outlier removal".to_string()
    };
    format!("{split}; distance {metric}; {outliers}")
}

/// Components (0-based in the model) as the paper numbers them, from 1, in runs: `{1, 2, 3, 5}`
/// is `1-3, 5`. When the set is most of the `components`, the shorter form names what is left
/// out: `1-99 except 4, 17`.
pub fn components_label(dims: &[usize], components: usize) -> String {
    let mut d: Vec<usize> = dims.iter().map(|d| d + 1).collect();
    d.sort_unstable();
    d.dedup();
    if components > 0 && d.len() == components && d.last() == Some(&components) {
        return format!("all, 1-{components}");
    }
    let missing: Vec<usize> = (1..=components).filter(|k| d.binary_search(k).is_err()).collect();
    let except = format!("1-{components} except {}", runs_text(&missing));
    let plain = runs_text(&d);
    if components > 0 && !missing.is_empty() && except.len() < plain.len() {
        except
    } else {
        plain
    }
}

fn runs(d: &[usize]) -> Vec<(usize, usize)> {
    let mut out: Vec<(usize, usize)> = Vec::new();
    for &k in d {
        match out.last_mut() {
            Some((_, b)) if *b + 1 == k => *b = k,
            _ => out.push((k, k)),
        }
    }
    out
}

fn runs_text(d: &[usize]) -> String {
    runs(d)
        .into_iter()
        .map(|(a, b)| if a == b { a.to_string() } else { format!("{a}-{b}") })
        .collect::<Vec<_>>()
        .join(", ")
}

/// Splits `text` into lines of at most `width` characters at spaces (a longer word stays whole).
pub fn wrap(text: &str, width: usize) -> Vec<String> {
    let mut lines = Vec::new();
    let mut line = String::new();
    for word in text.split(' ').filter(|w| !w.is_empty()) {
        if !line.is_empty() && line.chars().count() + 1 + word.chars().count() > width {
            lines.push(std::mem::take(&mut line));
        }
        if !line.is_empty() {
            line.push(' ');
        }
        line.push_str(word);
    }
    if !line.is_empty() || lines.is_empty() {
        lines.push(line);
    }
    lines
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn components_in_runs_or_by_what_is_left_out() {
        assert_eq!(components_label(&[1, 2, 3, 4, 6, 10, 11, 13], 40), "2-5, 7, 11-12, 14");
        assert_eq!(components_label(&(0..99).collect::<Vec<_>>(), 99), "all, 1-99");
        let most: Vec<usize> = (0..99).filter(|&k| k != 3 && k != 16 && k != 40).collect();
        assert_eq!(components_label(&most, 99), "1-99 except 4, 17, 41");
        assert_eq!(components_label(&[0], 1), "all, 1-1");
        assert_eq!(components_label(&[4], 9), "5");
    }

    #[test]
    fn wrapping_keeps_words_and_width() {
        assert_eq!(wrap("a bb ccc dddd", 6), ["a bb", "ccc", "dddd"]);
        assert_eq!(wrap("", 5), [""]);
        assert_eq!(wrap("averyverylongword x", 4), ["averyverylongword", "x"]);
        for l in wrap("the quick brown fox jumps over the lazy dog", 10) {
            assert!(l.len() <= 10, "{l}");
        }
    }
}
