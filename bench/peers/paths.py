"""Paths a robot gets, measured on real people (issue 26): `bash bench/peers/run.sh --paths DIR`.

For every movement of the UE-ADL recordings in DIR, leaving its participant out: given its
context (task, arm), its start and its end, predict the path between them (the 100 preprocessed
points: trimmed, resampled, shoulder frame, end at the origin; millimetres) and measure the RMS
distance to the true points and the share of true points inside the 2-sd corridor (every
coordinate within two standard deviations of the predicted mean), for

- the paper's re-anchored mean: `howmodels select FOLD --context C --target 0,0,0` (the mean
  of the cluster the context selects, moved to end at the goal; no corridor);
- the how-model's primitive: `howmodels select FOLD --context C --target 0,0,0 --start S`
  (the selected cluster's ProMP conditioned on the exact start and goal);
- `movement-primitives`' ProMP (`ProMP(n_dims=3, n_weights_per_dim=J).imitate`) trained on the
  training people's movements of the held-out movement's class (task x arm), conditioned on the
  same start and goal (`condition_position`, covariance 0); its corridor is `var_trajectory`
  plus its own learned noise variance, as ours includes ours;
- howmodels' own estimator on the same class-level set (`howmodels cluster` of its step vectors
  into one leaf, the leaf's primitive conditioned the same way): what the grouping by the
  context's cluster adds, with the estimator held fixed;
- a straight line from the start to the goal at constant speed (no corridor).

FOLD is `howmodels learn DIR --skip '<calibration>|^<participant>' --observables
task,bodyPartsUsed`: the model of the three other people at the defaults. Every tool sees the
points `howmodels steps DIR` writes (the same preprocessing as `learn`).
"""

from __future__ import annotations

import re
import subprocess
from pathlib import Path

TASKS = {"F": "ReachForward", "A": "ReachAcross", "D": "Drinking", "C": "CombingHair"}
ARMS = {"L": "LeftHand", "R": "RightHand"}


def _run(cmd: list[str]) -> str:
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        raise SystemExit(f"{' '.join(map(str, cmd))} failed ({r.returncode}):\n{r.stderr}")
    return r.stdout


def _points(steps_csv: Path):
    """ids and the (n, 100, 3) points of `howmodels steps` (end at the origin)."""
    import numpy as np

    with open(steps_csv) as f:
        width = len(f.readline().split(","))
    ids = np.loadtxt(steps_csv, delimiter=",", skiprows=1, usecols=0, dtype=str, ndmin=1)
    steps = np.loadtxt(steps_csv, delimiter=",", skiprows=1, usecols=range(1, width), dtype=np.float64, ndmin=2)
    d = steps.reshape(len(ids), -1, 3)
    # p_k = -(d_k + ... + d_last): the end point is the origin.
    tail = np.cumsum(d[:, ::-1, :], axis=1)[:, ::-1, :]
    pts = np.concatenate([-tail, np.zeros((len(ids), 1, 3))], axis=1)
    return list(ids), pts


def _select(hm: Path, fold: Path, context: str, start=None):
    """The trajectory (and sd per coordinate, with a start) `howmodels select` prints."""
    import numpy as np

    cmd = [str(hm), "select", str(fold), "--context", context, "--target", "0,0,0"]
    if start is not None:
        cmd += ["--start", ",".join(repr(float(v)) for v in start)]
    out = _run(cmd)
    rows = [l for l in out.splitlines() if l and not l.startswith("#")]
    if not rows or "cluster none" in out:
        raise SystemExit(f"{' '.join(cmd)}: no cluster for the context\n{out}")
    data = np.array([[float(v) for v in r.split(",")] for r in rows[1:]])
    cluster = int(re.search(r"# cluster (\d+)", out).group(1))
    return cluster, data[:, :3], (data[:, 3:6] if data.shape[1] >= 6 else None)


def _class_promp(train, basis: int):
    """movement-primitives' ProMP of the training movements `train` (k, 100, 3) and its learned
    noise variance."""
    import numpy as np
    from movement_primitives.promp import ProMP

    t = np.linspace(0.0, 1.0, train.shape[1])
    p = ProMP(n_dims=3, n_weights_per_dim=basis)
    p.imitate(np.tile(t, (len(train), 1)), train)
    return p, float(getattr(p, "variance", 0.0))


def _condition(promp, noise: float, start, goal, m: int):
    """`promp` conditioned on start and goal (exactly): mean (m, 3) and sd (m, 3)."""
    import numpy as np

    t = np.linspace(0.0, 1.0, m)
    c = promp.condition_position(np.asarray(start), t=0.0, t_max=1.0)
    c = c.condition_position(np.asarray(goal), t=1.0, t_max=1.0)
    return c.mean_trajectory(t), np.sqrt(np.maximum(c.var_trajectory(t), 0.0) + noise)


def _own_class_promp(hm: Path, steps, work: Path, tag: str) -> dict:
    """howmodels' own primitive of the class-level training set: `howmodels cluster` on its step
    vectors with one leaf (`--stop paper --threshold 1e9 --keep-outliers`), the leaf's
    primitive read from the model JSON."""
    import json

    import numpy as np

    npy = work / f"paths-class-{tag}.npy"
    np.save(npy, steps.astype(np.float32))
    model = work / f"paths-class-{tag}.json"
    _run([str(hm), "cluster", str(npy), "--out", str(model), "--stop", "paper", "--threshold", "1e9", "--keep-outliers"])
    m = json.loads(model.read_text())
    if m["n_clusters"] != 1:
        raise SystemExit(f"{model}: {m['n_clusters']} clusters, expected one")
    return m["promps"][0]


def _own_condition(pm: dict, start, goal, m: int):
    """A primitive of the model JSON conditioned exactly on start and goal, as
    `crates/core/src/promp/condition.rs` does (eq. 5-6 of Paraschos et al.): mean and sd."""
    import numpy as np

    j, width, noise = pm["basis"], pm["width"], pm["noise"]
    p = 3 * j
    mu = np.array(pm["mean"])
    cov = np.zeros((p, p))
    cov[np.tril_indices(p)] = pm["cov"]
    cov = cov + np.tril(cov, -1).T

    def psi(z):
        e = -((z - np.arange(j) / (j - 1)) ** 2) / (2 * width * width)
        b = np.exp(e - e.max())
        out = np.zeros((3, p))
        for d in range(3):
            out[d, d * j:(d + 1) * j] = b / b.sum()
        return out

    big = np.vstack([psi(0.0), psi(1.0)])
    gain = cov @ big.T @ np.linalg.inv(big @ cov @ big.T)
    mu = mu + gain @ (np.concatenate([start, goal]) - big @ mu)
    a = np.eye(p) - gain @ big
    cov = a @ cov @ a.T
    zs = np.linspace(0.0, 1.0, m)
    mean = np.array([psi(z) @ mu for z in zs])
    var = np.array([np.diag(psi(z) @ cov @ psi(z).T) for z in zs]) + noise
    return mean, np.sqrt(np.maximum(var, 0.0))


def _measure(pred, truth, sd=None) -> tuple[float, float | None]:
    import numpy as np

    rms = float(np.sqrt(np.mean(np.sum((pred - truth) ** 2, axis=1))))
    if sd is None:
        return rms, None
    inside = np.all(np.abs(pred - truth) <= 2.0 * sd + 1e-9, axis=1)
    return rms, float(np.mean(inside))


def path_rows(hm: Path, mocap: Path, work: Path, seed: int, basis: int) -> str:
    import numpy as np

    steps_csv = work / "paths-steps.csv"
    _run([str(hm), "steps", str(mocap), "--out", str(steps_csv)])
    ids, pts = _points(steps_csv)
    steps = np.diff(pts, axis=1).reshape(len(ids), -1)
    name = re.compile(r"(ADL\d+)_?([FADC])([LR])\d+$")
    parsed = [name.search(i.split("/")[-1].split(":")[0]) for i in ids]
    if any(m is None for m in parsed):
        raise SystemExit(f"{steps_csv}: an id is not a UE-ADL name")
    part = np.array([m.group(1) for m in parsed])
    cls = np.array([m.group(2) + m.group(3) for m in parsed])
    methods = ["mean", "hm", "mp", "own", "line"]
    predicted: dict[tuple[str, str], list[list[float]]] = {}  # (method, fraction) -> per fold [n, cluster, task, arm]
    rows = []  # (participant, class, cluster, {method: (rms, coverage)})
    for p in sorted(set(part)):
        fold = work / f"paths-fold-{p}"
        _run([str(hm), "learn", str(mocap), "--skip", rf"(?i)_static$|^{p}", "--observables", "task,bodyPartsUsed",
              "--out", str(fold), "--seed", str(seed), "--promp-basis", str(basis)])
        for method in ("classify", "promp"):
            out = _run([str(hm), "predict", str(fold), str(mocap / p), "--evaluate", "--method", method])
            for line in out.splitlines()[1:]:
                f = line.split(",")
                predicted.setdefault((method, f[0]), []).append([float(f[2]), float(f[3]), float(f[4]), float(f[5])])
        class_models: dict[str, tuple] = {}
        for i in np.flatnonzero(part == p):
            truth = pts[i]
            start, goal = truth[0], truth[-1]
            c = cls[i]
            context = f"task={TASKS[c[0]]},bodyPartsUsed={ARMS[c[1]]}"
            k, mean, _ = _select(hm, fold, context)
            _, hm_mean, hm_sd = _select(hm, fold, context, start)
            if c not in class_models:
                train = (part != p) & (cls == c)
                class_models[c] = (_class_promp(pts[train], basis), _own_class_promp(hm, steps[train], work, f"{p}-{c}"))
            mp_mean, mp_sd = _condition(*class_models[c][0], start, goal, len(truth))
            own_mean, own_sd = _own_condition(class_models[c][1], start, goal, len(truth))
            line = start + np.linspace(0.0, 1.0, len(truth))[:, None] * (goal - start)
            rows.append((p, c, k, {"mean": _measure(mean, truth), "hm": _measure(hm_mean, truth, hm_sd),
                                   "mp": _measure(mp_mean, truth, mp_sd), "own": _measure(own_mean, truth, own_sd),
                                   "line": _measure(line, truth)}))

    def agg(sel):
        out = {}
        for m in methods:
            rms = [r[3][m][0] for r in sel]
            cov = [r[3][m][1] for r in sel if r[3][m][1] is not None]
            out[m] = (float(np.mean(rms)), float(np.mean(cov)) if cov else None)
        return out

    def cells(a):
        f = lambda v: "–" if v is None else f"{100 * v:.0f}%"
        return (f"{a['mean'][0]:.1f} | {a['hm'][0]:.1f} | {f(a['hm'][1])} | {a['mp'][0]:.1f} | {f(a['mp'][1])} | "
                f"{a['own'][0]:.1f} | {f(a['own'][1])} | {a['line'][0]:.1f}")

    head = ("| {} | n | paper's mean RMS mm | how-model ProMP RMS mm | inside 2 sd | class ProMP (movement-primitives) "
            "RMS mm | inside 2 sd | class ProMP (howmodels' estimator) RMS mm | inside 2 sd | straight line RMS mm |")
    rule = "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|"
    lines = ["# Paths on real people: the how-model's primitive against a class-level ProMP, leaving one participant out", "",
             f"Recordings: `{mocap}` ({len(ids)} movements), J = {basis} basis functions per coordinate for both ProMPs, "
             f"seed {seed}. RMS over the 100 points of each held-out movement, averaged over the movements; "
             "inside 2 sd = share of all true points whose every coordinate is within two standard deviations.", "",
             "## Per held-out participant", "", head.format("held out"), rule]
    for p in sorted(set(part)):
        sel = [r for r in rows if r[0] == p]
        lines.append(f"| {p} | {len(sel)} | {cells(agg(sel))} |")
    lines.append(f"| all | {len(rows)} | {cells(agg(rows))} |")
    lines += ["", "## Per class (task x arm), all folds", "", head.format("class") + " clusters chosen |", rule + "---|"]
    for c in sorted(set(cls), key=lambda c: ("FADC".index(c[0]), c[1])):
        sel = [r for r in rows if r[1] == c]
        chosen = sorted({(r[0], r[2]) for r in sel})
        lines.append(f"| {TASKS[c[0]]} {ARMS[c[1]]} | {len(sel)} | {cells(agg(sel))} | "
                     + ", ".join(f"{p[-1]}:{k}" for p, k in chosen) + " |")
    lines += ["", "## Predicting the context from the beginning of the movement", "",
              "`howmodels predict FOLD DIR/<participant> --evaluate --method classify|promp`: the held-out person's movements, "
              "observed up to a share of their duration; accuracy of the most probable task and arm (and the cluster's "
              "agreement with CLASSIFYTRAJ of the whole movement), over all four folds.", "",
              "| observed | classify: cluster | task | arm | promp: cluster | task | arm |", "|---:|---:|---:|---:|---:|---:|---:|"]
    fractions = sorted({f for (_, f) in predicted}, key=float)
    for fr in fractions:
        cols = []
        for method in ("classify", "promp"):
            folds = predicted.get((method, fr), [])
            n = sum(r[0] for r in folds)
            cols += [f"{sum(r[0] * r[k] for r in folds) / n:.3f}" for k in (1, 2, 3)]
        lines.append(f"| {float(fr):.0%} | " + " | ".join(cols) + " |")
    return "\n".join(lines) + "\n"
