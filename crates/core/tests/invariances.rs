//! Invariances of the representation and properties of the metric (eq. 4-6).

use howmodels_core::{Metric, Preprocess, Segment, StepSet};
use proptest::prelude::*;

fn seg(points: Vec<[f64; 3]>, l: [f64; 3], r: [f64; 3]) -> Segment {
    let n = points.len();
    let mut s = Segment::new("s", points);
    s.left_shoulder = Some(vec![l; n]);
    s.right_shoulder = Some(vec![r; n]);
    s
}

fn curve(n: usize) -> Vec<[f64; 3]> {
    (0..n)
        .map(|i| {
            let t = i as f64 / (n - 1) as f64;
            [0.3 * (3.0 * t).sin(), 0.5 * t, 1.0 + 0.2 * t * t]
        })
        .collect()
}

fn steps(p: &Preprocess, s: &Segment) -> StepSet {
    let pts = p.apply(s).unwrap();
    StepSet::from_trajectories([&pts[..]], pts.len() - 1)
}

fn dist(m: Metric, a: &StepSet, b: &StepSet) -> f32 {
    m.distance(a.view(0), b.view(0))
}

#[test]
fn the_metric_ignores_translation_and_uniform_scale() {
    let p = Preprocess { shoulder_frame: false, ..Preprocess::default() };
    let base = seg(curve(40), [0.0; 3], [0.0; 3]);
    let moved = seg(
        curve(40).into_iter().map(|q| [3.0 * q[0] + 5.0, 3.0 * q[1] - 2.0, 3.0 * q[2] + 1.0]).collect(),
        [0.0; 3],
        [0.0; 3],
    );
    let (a, b) = (steps(&p, &base), steps(&p, &moved));
    assert!(dist(Metric::Angle, &a, &b) < 1e-3);
    // eq. 6 sees the scale: every step is 3x longer, so the length term is 1 - 1/3 per step.
    let d6 = dist(Metric::AngleLength, &a, &b);
    assert!((d6 - (1.0 - 1.0 / 3.0) / 2.0).abs() < 1e-3, "{d6}");
}

#[test]
fn the_shoulder_frame_removes_a_rotation_of_the_scene_about_z() {
    let p = Preprocess::default();
    let (l, r) = ([-0.2, -0.1, 1.4], [0.2, -0.1, 1.4]);
    let base = seg(curve(50), l, r);
    for theta in [0.3, 1.7, -2.5, 3.1] {
        let (c, s) = (f64::cos(theta), f64::sin(theta));
        let rot = |q: [f64; 3]| [4.0 + c * q[0] - s * q[1], -1.0 + s * q[0] + c * q[1], q[2]];
        let turned = seg(curve(50).into_iter().map(rot).collect(), rot(l), rot(r));
        let (a, b) = (p.apply(&base).unwrap(), p.apply(&turned).unwrap());
        for (x, y) in a.iter().zip(&b) {
            for k in 0..3 {
                assert!((x[k] - y[k]).abs() < 1e-9, "theta {theta}: {x:?} vs {y:?}");
            }
        }
        // Without the shoulder frame the rotation is seen.
        let q = Preprocess { shoulder_frame: false, ..Preprocess::default() };
        assert!(dist(Metric::Angle, &steps(&q, &base), &steps(&q, &turned)) > 0.05);
    }
}

fn vec3() -> impl Strategy<Value = [f64; 3]> {
    prop_oneof![
        1 => Just([0.0, 0.0, 0.0]),
        8 => prop::array::uniform3(-1e3f64..1e3),
        1 => prop::array::uniform3(-1e-6f64..1e-6),
    ]
}

fn set_of(a: &[[f64; 3]], b: &[[f64; 3]]) -> StepSet {
    let mut s = StepSet::with_components(a.len());
    s.push(a);
    s.push(b);
    s
}

proptest! {
    #[test]
    fn distances_are_in_unit_range_symmetric_and_zero_on_the_diagonal(
        pairs in prop::collection::vec((vec3(), vec3()), 1..20)
    ) {
        let a: Vec<[f64; 3]> = pairs.iter().map(|p| p.0).collect();
        let b: Vec<[f64; 3]> = pairs.iter().map(|p| p.1).collect();
        let s = set_of(&a, &b);
        for m in [Metric::Angle, Metric::AngleLength] {
            let ab = m.distance(s.view(0), s.view(1));
            let ba = m.distance(s.view(1), s.view(0));
            let aa = m.distance(s.view(0), s.view(0));
            prop_assert!(ab.is_finite() && (0.0..=1.0).contains(&ab), "{ab}");
            prop_assert!((ab - ba).abs() < 1e-6);
            prop_assert!(aa < 2e-3, "d(x, x) = {aa}");
        }
    }

    #[test]
    fn the_angle_metric_ignores_positive_scaling(
        a in prop::collection::vec(prop::array::uniform3(-10f64..10.0), 1..10),
        scale in 0.01f64..100.0,
    ) {
        let b: Vec<[f64; 3]> = a.iter().map(|v| [v[0] * scale, v[1] * scale, v[2] * scale]).collect();
        let s = set_of(&a, &b);
        let d = Metric::Angle.distance(s.view(0), s.view(1));
        prop_assert!(d < 2e-3, "{d}");
    }
}
