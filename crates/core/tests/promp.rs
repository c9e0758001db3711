//! The clusters' probabilistic movement primitives (`crates/core/src/promp`): learning,
//! conditioning, the corridor, recognition, the literal, and the primitives CLUSTERTRAJ learns.

use howmodels_core::cluster::cluster_traj;
use howmodels_core::eval::families::{families, Family, ALL};
use howmodels_core::gram::{conditioned_path, PathRequest, WorldFrame};
use howmodels_core::promp::{isotropic, phases, Observation, Promp, PrompFitter, PrompParams, EXACT};
use howmodels_core::trajectory::Point;
use howmodels_core::{ClusterParams, Preprocess};

/// A reach of 100 points ending at the origin (millimetres): forward and up, bulging sideways.
fn reach(length: f64, bulge: f64, lift: f64) -> Vec<Point> {
    phases(100)
        .map(|z| {
            let s = 0.5 - 0.5 * (std::f64::consts::PI * z).cos(); // bell-shaped speed
            let b = (std::f64::consts::PI * s).sin();
            [bulge * b, -length * (1.0 - s), -lift * (1.0 - s) + 0.2 * lift * b]
        })
        .collect()
}

fn learn(demos: &[Vec<Point>]) -> Promp {
    let mut f = PrompFitter::new(100, &PrompParams::default()).unwrap();
    for d in demos {
        f.push(d).unwrap();
    }
    f.finish().unwrap()
}

fn dist(a: Point, b: Point) -> f64 {
    (0..3).map(|d| (a[d] - b[d]).powi(2)).sum::<f64>().sqrt()
}

/// Varied reaches: lengths, bulges and lifts on a grid (deterministic).
fn varied() -> Vec<Vec<Point>> {
    let mut out = Vec::new();
    for i in 0..4 {
        for j in 0..4 {
            out.push(reach(350.0 + 30.0 * i as f64, -40.0 + 25.0 * j as f64, 120.0 + 10.0 * ((i + j) % 3) as f64));
        }
    }
    out
}

#[test]
fn conditioning_identical_demonstrations_on_their_own_start_and_goal_reproduces_them() {
    let demo = reach(400.0, 30.0, 150.0);
    let pm = learn(&vec![demo.clone(); 12]);
    let obs = [
        Observation { phase: 0.0, position: demo[0], cov: EXACT },
        Observation { phase: 1.0, position: demo[99], cov: EXACT },
    ];
    let c = pm.condition(&obs).unwrap().corridor(100);
    let worst = c.mean.iter().zip(&demo).map(|(a, b)| dist(*a, *b)).fold(0.0, f64::max);
    // The basis fit alone is good to a fraction of a millimetre on a 400 mm reach.
    assert!(worst < 1.0, "worst deviation {worst} mm");
    assert!(dist(c.mean[0], demo[0]) < 1e-6 && dist(c.mean[99], demo[99]) < 1e-6);
    // Identical demonstrations: the corridor is as narrow as the fit noise.
    let widest = c.sd().iter().flat_map(|s| s.iter().copied()).fold(0.0, f64::max);
    assert!(widest < 1.0, "widest sd {widest} mm");
}

#[test]
fn the_corridor_shrinks_to_the_observation_covariance_at_a_via_point() {
    let pm = learn(&varied());
    let z = 0.4;
    let m3 = |c: [[f64; 3]; 3]| nalgebra::Matrix3::from_fn(|i, j| c[i][j]);
    // The weights' part of the point's covariance (without the fit noise), before.
    let prior = m3(pm.marginal(z).1) - nalgebra::Matrix3::identity() * pm.noise;
    let smallest = prior.symmetric_eigenvalues().min();
    assert!(smallest > 0.0, "{smallest}");
    // An observation 10x narrower than the prior's narrowest direction.
    let sd = 0.1 * smallest.sqrt();
    let via = Observation { phase: z, position: [10.0, -200.0, -60.0], cov: isotropic(sd) };
    let c = pm.condition(&[via]).unwrap();
    let (mean, post) = c.marginal(z);
    let post = m3(post) - nalgebra::Matrix3::identity() * pm.noise;
    let r = m3(isotropic(sd));
    // Exactly (C^-1 + R^-1)^-1 ...
    let expect = (prior.try_inverse().unwrap() + r.try_inverse().unwrap()).try_inverse().unwrap();
    assert!((post - expect).norm() < 1e-6 * r.norm(), "{post} vs {expect}");
    // ... so at most R, and within 1% of it here.
    assert!((r - post).symmetric_eigenvalues().min() >= -1e-9 * r.norm());
    assert!((post - r).norm() < 0.01 * r.norm(), "{post} vs {r}");
    for (d, (m, v)) in mean.iter().zip(via.position).enumerate() {
        assert!((m - v).abs() < 3.0 * sd, "axis {d}: {m} vs {v}");
    }
    // Far from the via-point the corridor stays wide.
    assert!(c.marginal(0.95).1[1][1] > 0.5 * pm.marginal(0.95).1[1][1] || pm.marginal(0.95).1[1][1] < 1.0);
    // An exact via-point: the corridor there is the fit noise alone.
    let exact = pm.condition(&[Observation { cov: EXACT, ..via }]).unwrap();
    let e = exact.marginal(z).1;
    for d in 0..3 {
        assert!((e[d][d] - pm.noise).abs() < 1e-6 * prior[(d, d)], "axis {d}: {} vs noise {}", e[d][d], pm.noise);
    }
}

#[test]
fn the_weights_covariance_is_positive_definite() {
    // Fewer demonstrations (16) than weights (45), one, and identical ones: all positive definite.
    for demos in [varied(), vec![reach(400.0, 0.0, 100.0)], vec![reach(400.0, 0.0, 100.0); 5]] {
        let pm = learn(&demos);
        let chol = pm.cov_matrix().cholesky();
        assert!(chol.is_some(), "{} demonstrations: not positive definite", demos.len());
        pm.validate("test").unwrap();
    }
    let pm = learn(&varied());
    assert!(pm.shrinkage > 0.0 && pm.shrinkage <= 1.0, "{}", pm.shrinkage);
    // The clustering's primitives too.
    let (segs, _) = families(&ALL, 25, 2, 3);
    let c = cluster_traj(&segs, &ClusterParams::default(), &Preprocess::default()).unwrap();
    assert_eq!(c.model.promps.len(), c.model.n_clusters);
    for (k, p) in c.model.promps.iter().enumerate() {
        assert!(p.cov_matrix().cholesky().is_some(), "cluster {}", k + 1);
        assert_eq!(p.demonstrations, c.model.leaf(k + 1).unwrap().size, "cluster {}", k + 1);
    }
}

#[test]
fn the_same_seed_gives_the_same_model_whatever_the_thread_count() {
    let (segs, _) = families(&ALL, 30, 3, 5);
    let run = |threads: usize| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap()
            .install(|| cluster_traj(&segs, &ClusterParams::builder().seed(9).build().unwrap(), &Preprocess::default()))
            .unwrap()
            .model
    };
    let a = run(1);
    assert!(!a.promps.is_empty());
    assert_eq!(a, run(2));
    assert_eq!(a, run(1));
    // And it survives JSON unchanged.
    let back: howmodels_core::ClusterModel = serde_json::from_str(&serde_json::to_string(&a).unwrap()).unwrap();
    back.validate().unwrap();
    assert_eq!(back, a);
}

#[test]
fn no_primitives_with_basis_zero() {
    let (segs, _) = families(&ALL, 10, 0, 1);
    let p = ClusterParams::builder().promp(PrompParams { basis: 0 }).build().unwrap();
    let c = cluster_traj(&segs, &p, &Preprocess::default()).unwrap();
    assert!(c.model.promps.is_empty());
    assert!(!serde_json::to_string(&c.model).unwrap().contains("promps"));
    let e = conditioned_path(&c.model, 1, &PathRequest::to([0.0; 3])).unwrap_err();
    assert!(e.to_string().contains("no movement primitives"), "{e}");
    assert!(ClusterParams::builder().promp(PrompParams { basis: 1 }).build().is_err());
}

#[test]
fn the_literal_reads_back_exactly_and_bad_literals_are_refused() {
    let pm = learn(&varied());
    let text = pm.to_literal();
    assert!(text.starts_with("promp/1 basis=15 "), "{}", &text[..40]);
    assert!(!text.contains('\n'));
    assert_eq!(Promp::from_literal(&text).unwrap(), pm);
    for (bad, says) in [
        ("", "empty"),
        ("promp/2 basis=15", "promp/2"),
        ("promp/1 basis=x", "basis=`x`"),
        ("promp/1 basis=15 noise=1", "`n=` is missing"),
        ("promp/1 basis=15 noise=1 n=3 shrinkage=0.5 mean=1,2 cov=1", "2 mean weights"),
    ] {
        let e = Promp::from_literal(bad).unwrap_err().to_string();
        assert!(e.contains(says), "{bad:?}: {e}");
    }
    let trailing = format!("{text} extra");
    assert!(Promp::from_literal(&trailing).unwrap_err().to_string().contains("extra"));
    // A covariance that is not positive definite is refused.
    let mut broken = pm.clone();
    broken.cov[0] = -1.0;
    assert!(Promp::from_literal(&broken.to_literal()).unwrap_err().to_string().contains("positive definite"));
}

#[test]
fn a_robot_gets_a_path_from_its_start_to_its_goal_in_its_world() {
    let (segs, truth) = families(&[Family::Straight, Family::Up], 30, 0, 2);
    let c = cluster_traj(&segs, &ClusterParams::default(), &Preprocess::default()).unwrap();
    let m = &c.model;
    let k = c.assignments[truth.iter().position(|f| *f == Family::Up).unwrap()].cluster;
    let (goal, start) = ([2.0, 1.0, 0.9], [1.9, 0.6, 0.7]);
    let shoulders = ([1.8, 0.5, 1.4], [2.2, 0.6, 1.4]);
    let req = PathRequest { shoulders: Some(shoulders), ..PathRequest::to(goal).from(start) };
    let path = conditioned_path(m, k, &req).unwrap();
    assert_eq!(path.mean.len(), m.components + 1);
    assert!(dist(path.mean[0], start) < 1e-6, "start {:?}", path.mean[0]);
    assert!(dist(*path.mean.last().unwrap(), goal) < 1e-6, "end {:?}", path.mean.last());
    // The corridor is narrow at the exact ends and wider between them.
    let w = path.width();
    assert!(w[0] < w[50] && w[99] < w[50], "{} {} {}", w[0], w[50], w[99]);
    // The same as conditioning in the model's frame and turning the result into the world.
    let frame = WorldFrame::new(&m.preprocess, Some(shoulders), goal).unwrap();
    let local = m
        .promp(k)
        .unwrap()
        .condition(&[
            Observation { phase: 1.0, position: [0.0; 3], cov: EXACT },
            Observation { phase: 0.0, position: frame.to_model(start), cov: EXACT },
        ])
        .unwrap()
        .corridor(m.components + 1);
    for (a, b) in path.mean.iter().zip(&local.mean) {
        assert!(dist(*a, frame.to_world(*b)) < 1e-9);
    }
    // A via-point is passed.
    let via = Observation { phase: 0.5, position: [2.0, 0.8, 1.0], cov: EXACT };
    let p2 = conditioned_path(m, k, &PathRequest { via: vec![via], ..req.clone() }).unwrap();
    let mid = p2.phase.iter().position(|&z| (z - 0.5).abs() < 0.006).unwrap();
    assert!(dist(p2.mean[mid], via.position) < 0.01, "{:?}", p2.mean[mid]);
    // Bad requests name what is wrong.
    let bad = PathRequest { via: vec![Observation { phase: 1.5, ..via }], ..req.clone() };
    assert!(conditioned_path(m, k, &bad).unwrap_err().to_string().contains("via-point 1: phase 1.5"));
    let bad = PathRequest { goal: [f64::NAN, 0.0, 0.0], ..req.clone() };
    assert!(conditioned_path(m, k, &bad).unwrap_err().to_string().contains("goal"));
    assert!(conditioned_path(m, 99, &req).is_err());
}

#[test]
fn the_beginning_of_a_movement_is_most_likely_under_its_own_primitive() {
    let straight: Vec<Vec<Point>> = (0..10).map(|i| reach(380.0 + 5.0 * i as f64, 0.0, 100.0)).collect();
    let bulged: Vec<Vec<Point>> = (0..10).map(|i| reach(380.0 + 5.0 * i as f64, 120.0, 100.0)).collect();
    let (a, b) = (learn(&straight), learn(&bulged));
    for (probe, own, other) in [(reach(392.0, 0.0, 100.0), &a, &b), (reach(392.0, 120.0, 100.0), &b, &a)] {
        // Its first 40%, shifted anywhere: only displacements count.
        let part: Vec<Point> = probe[..40].iter().map(|p| [p[0] + 1000.0, p[1] - 50.0, p[2] + 7.0]).collect();
        let (l_own, l_other) =
            (own.log_likelihood_partial(&part).unwrap(), other.log_likelihood_partial(&part).unwrap());
        assert!(l_own > l_other + 5.0, "{l_own} vs {l_other}");
    }
    // Nothing moved yet: no evidence.
    assert_eq!(a.log_likelihood_partial(&[[1.0, 2.0, 3.0]; 5]).unwrap(), 0.0);
    assert!(a.log_likelihood_partial(&[]).is_err());
}
