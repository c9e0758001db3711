#!/usr/bin/env python3
"""Peer comparison: howmodels (CLUSTERTRAJ) against the tools users would pick instead.

One data set per size is generated with `howmodels families` (four labelled reaching-like
families, 5% tracking glitches); `howmodels steps` writes the very representation CLUSTERTRAJ
clusters (99 step vectors per trajectory after the default preprocessing), flattened to 297
numbers, and every peer clusters exactly those rows. Every run is a fresh process measured the
same way: wall time of the process, peak resident memory (rusage of the child, ru_maxrss), and
for the Python peers also the time of the fit alone (imports and data loading excluded).
Agreement is the adjusted Rand index (ARI) against the known families.

Usage: see bench/peers/README.md (normally `bash bench/peers/run.sh`). Run with the virtual
environment that run.sh creates; `run.py worker ...` is the internal entry point of one
measured peer run, `run.py folds STEPS.csv` prints the peers' leave-one-participant-out folds
on real recordings as JSON (for crates/cli/tests/mocap_experiment.rs).
"""

from __future__ import annotations

import argparse
import csv
import datetime as dt
import json
import os
import re
import signal
import subprocess
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

# --------------------------------------------------------------------------------------------
# One measured process
# --------------------------------------------------------------------------------------------


@dataclass
class Run:
    """The outcome of one measured process."""

    status: str  # "ok", "timeout", "OOM", "failed (...)"
    wall_s: float
    peak_mib: float | None  # None when the run was killed before GNU time could report
    stdout: str = ""
    stderr: str = ""
    extra: dict = field(default_factory=dict)

    @property
    def ok(self) -> bool:
        return self.status == "ok"


def _tree_rss_bytes(pid: int) -> int:
    """Resident set size of a live process and all its descendants (0 when gone)."""
    total = 0
    try:
        with open(f"/proc/{pid}/status") as f:
            for line in f:
                if line.startswith("VmRSS:"):
                    total += int(line.split()[1]) * 1024
        for task in os.listdir(f"/proc/{pid}/task"):
            with open(f"/proc/{pid}/task/{task}/children") as f:
                total += sum(_tree_rss_bytes(int(c)) for c in f.read().split())
    except (FileNotFoundError, ProcessLookupError, PermissionError, ValueError):
        pass
    return total


TIME = "/usr/bin/time"


def measure(cmd: list[str], workdir: Path, tag: str, timeout_s: float, mem_limit_mib: float) -> Run:
    """Runs `cmd` under GNU time; kills it past `timeout_s` or `mem_limit_mib` of RSS.

    Peak memory is GNU time's %M (the child's ru_maxrss), so it is measured the same way for the
    Rust binary and the Python peers, and a child forked from this (large) Python process does
    not inherit this process's resident pages into its figure. The command runs in its own
    process group, which is killed as a whole at a limit.
    """
    out_path, err_path, time_path = (workdir / f"{tag}.{s}" for s in ("stdout", "stderr", "time"))
    time_path.unlink(missing_ok=True)
    with open(out_path, "w") as out, open(err_path, "w") as err:
        start = time.perf_counter()
        proc = subprocess.Popen([TIME, "-f", "%M %e", "-o", str(time_path), *cmd], stdout=out, stderr=err, stdin=subprocess.DEVNULL, start_new_session=True)
        killed = None
        while proc.poll() is None:
            elapsed = time.perf_counter() - start
            if killed is None and elapsed > timeout_s:
                killed = "timeout"
            elif killed is None and _tree_rss_bytes(proc.pid) > mem_limit_mib * 2**20:
                killed = "OOM"
            if killed is not None:
                try:
                    os.killpg(proc.pid, signal.SIGKILL)
                except ProcessLookupError:
                    pass  # it ended in the meantime
                proc.wait()
                break
            time.sleep(0.02)
        wall = time.perf_counter() - start
    stdout, stderr = out_path.read_text(), err_path.read_text()
    peak = None
    if time_path.exists():
        # The last line is "%M %e"; a line before it may say "Command exited with non-zero status".
        # The wall time is ours (perf_counter, finer than %e's 10 ms).
        text = time_path.read_text().strip()
        fields = text.splitlines()[-1].split() if text else []
        if len(fields) == 2 and fields[0].isdigit():
            peak = int(fields[0]) / 1024.0
    if killed == "timeout":
        return Run(f"timeout (> {timeout_s:.0f} s)", wall, peak, stdout, stderr)
    if killed == "OOM":
        return Run(f"OOM (> {mem_limit_mib / 1024:g} GiB)", wall, peak, stdout, stderr)
    code = proc.returncode
    status_line = re.search(r"Command (?:exited with non-zero status (\d+)|terminated by signal (\d+))", time_path.read_text() if time_path.exists() else "")
    if status_line and status_line.group(1):
        code = int(status_line.group(1))
    elif status_line and status_line.group(2):
        code = -int(status_line.group(2))
    if code == 3 or "MemoryError" in stderr:
        return Run("OOM (MemoryError)", wall, peak, stdout, stderr)
    if code == -signal.SIGKILL:
        return Run("OOM (killed by the kernel)", wall, peak, stdout, stderr)
    if code != 0:
        last = stderr.strip().splitlines()[-1] if stderr.strip() else ""
        return Run(f"failed (exit {code}: {last[:120]})", wall, peak, stdout, stderr)
    return Run("ok", wall, peak, stdout, stderr)


# --------------------------------------------------------------------------------------------
# The peers (run in a fresh process each: `run.py worker METHOD ...`)
# --------------------------------------------------------------------------------------------

PEERS = {
    # name: (description, largest n it is run at, None = no limit)
    "sklearn-bisecting-kmeans": ("scikit-learn BisectingKMeans (k = howmodels' k)", None),
    "sklearn-kmeans": ("scikit-learn KMeans, k-means++, default n_init (k = howmodels' k)", None),
    "sklearn-kmeans-10": ("scikit-learn KMeans, k-means++, best of n_init=10 (k = howmodels' k)", None),
    "sklearn-ward": ("scikit-learn AgglomerativeClustering, ward (k = howmodels' k)", 10_000),
    "sklearn-hdbscan": ("scikit-learn HDBSCAN (finds k itself; min_cluster_size = 1% of n)", 10_000),
    "tslearn-dtw-kmeans": ("tslearn TimeSeriesKMeans, DTW (k = howmodels' k)", 1_000),
}


def worker(argv: list[str]) -> int:
    """One peer on one data set; writes `{"fit_s", "labels"}` (or the Hopkins value) as JSON."""
    p = argparse.ArgumentParser(prog="run.py worker")
    p.add_argument("method")
    p.add_argument("data")
    p.add_argument("out")
    p.add_argument("--k", type=int, default=0)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--frame", default="hull")
    p.add_argument("--samples", type=int, default=100)
    p.add_argument("--repeats", type=int, default=10)
    a = p.parse_args(argv)
    try:
        import numpy as np

        X = np.load(a.data)
        result: dict = {}
        if a.method == "hopkins-statistic":
            from hopkins_statistic import hopkins

            rng = np.random.default_rng(a.seed)
            t0 = time.perf_counter()
            vals = [hopkins(X, m=a.samples, frame=a.frame, rng=rng) for _ in range(a.repeats)]
            result = {"fit_s": time.perf_counter() - t0, "value": float(np.mean(vals))}
        else:
            fit = _peer(a.method, X, a.k, a.seed)
            t0 = time.perf_counter()
            labels = fit()
            result = {"fit_s": time.perf_counter() - t0, "labels": [int(v) for v in labels]}
        Path(a.out).write_text(json.dumps(result))
        return 0
    except MemoryError:
        print("MemoryError", file=sys.stderr)
        return 3


def _peer(method: str, X, k: int, seed: int):
    """Imports and configures a peer; returns the call that fits it and gives the labels."""
    if method == "sklearn-bisecting-kmeans":
        from sklearn.cluster import BisectingKMeans

        return lambda: BisectingKMeans(n_clusters=k, random_state=seed).fit_predict(X)
    if method == "sklearn-kmeans":
        from sklearn.cluster import KMeans

        return lambda: KMeans(n_clusters=k, n_init="auto", random_state=seed).fit_predict(X)
    if method == "sklearn-kmeans-10":
        from sklearn.cluster import KMeans

        return lambda: KMeans(n_clusters=k, n_init=10, random_state=seed).fit_predict(X)
    if method == "sklearn-ward":
        from sklearn.cluster import AgglomerativeClustering

        return lambda: AgglomerativeClustering(n_clusters=k, linkage="ward").fit_predict(X)
    if method == "sklearn-hdbscan":
        from sklearn.cluster import HDBSCAN

        mcs = max(5, len(X) // 100)
        return lambda: HDBSCAN(min_cluster_size=mcs, copy=True).fit_predict(X)
    if method == "tslearn-dtw-kmeans":
        from tslearn.clustering import TimeSeriesKMeans

        series = X.reshape(len(X), -1, 3)  # (n, 99 steps, xyz)
        # Compile tslearn's numba kernels on a few series first: the JIT is a one-off per
        # installation and session, not a cost of the clustering (it is in the process time).
        TimeSeriesKMeans(n_clusters=2, metric="dtw", max_iter=1, random_state=seed).fit(series[:8])
        return lambda: TimeSeriesKMeans(n_clusters=k, metric="dtw", max_iter=10, n_init=1, random_state=seed).fit_predict(series)
    raise SystemExit(f"unknown method {method}")


# --------------------------------------------------------------------------------------------
# Data sets
# --------------------------------------------------------------------------------------------


def find_binary() -> Path:
    """The release CLI: $HOWMODELS_BIN, else $CARGO_TARGET_DIR/release, else target/release."""
    if os.environ.get("HOWMODELS_BIN"):
        return Path(os.environ["HOWMODELS_BIN"])
    root = Path(__file__).resolve().parents[2]
    target = Path(os.environ.get("CARGO_TARGET_DIR", root / "target"))
    return target / "release" / "howmodels"


def check(cmd: list[str]) -> str:
    """Runs a preparation step that must succeed; returns its stdout."""
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        raise SystemExit(f"{' '.join(map(str, cmd))} failed ({r.returncode}):\n{r.stderr}")
    return r.stdout


@dataclass
class DataSet:
    n: int
    segments: Path
    labels: Path  # id,family
    steps_npy: Path
    family: list[str]  # per row of steps_npy
    ids: list[str]
    steps_run: Run  # `howmodels steps` as measured


def _sha256(path: Path) -> str:
    import hashlib

    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def make_dataset(hm: Path, n: int, seed: int, glitch_share: float, work: Path, reuse: bool, timeout: float, mem: float) -> DataSet:
    import numpy as np

    per_family = max(1, n // 4)
    n = 4 * per_family
    glitches = int(round(glitch_share * n))
    stem = work / f"families-n{n}-g{glitches}-s{seed}"
    seg, lab, steps_csv, npy = (Path(f"{stem}{s}") for s in (".jsonl", ".labels.csv", ".steps.csv", ".steps.npy"))
    if not (reuse and seg.exists() and lab.exists()):
        check([str(hm), "families", "--per-family", str(per_family), "--glitches", str(glitches), "--seed", str(seed), "--out", str(seg), "--labels", str(lab)])
    # The preprocessing is timed on every run; only the conversion to .npy is reused.
    steps_run = measure([str(hm), "steps", str(seg), "--out", str(steps_csv)], work, f"steps-n{n}", timeout, mem)
    if not steps_run.ok:
        raise SystemExit(f"howmodels steps failed: {steps_run.status}\n{steps_run.stderr}")
    digest = _sha256(steps_csv)
    sha_path = Path(f"{stem}.steps.sha256")
    if not (reuse and npy.exists() and sha_path.exists() and sha_path.read_text() == digest):
        with open(steps_csv) as f:
            width = len(f.readline().split(","))
        ids = np.loadtxt(steps_csv, delimiter=",", skiprows=1, usecols=0, dtype=str, ndmin=1)
        X = np.loadtxt(steps_csv, delimiter=",", skiprows=1, usecols=range(1, width), dtype=np.float64, ndmin=2)
        np.save(npy, X)
        Path(f"{stem}.ids.json").write_text(json.dumps(ids.tolist()))
        sha_path.write_text(digest)
    steps_csv.unlink()  # large and no longer needed
    ids = json.loads(Path(f"{stem}.ids.json").read_text())
    with open(lab) as f:
        fam = {row["id"]: row["family"] for row in csv.DictReader(f)}
    if set(fam) != set(ids):
        raise SystemExit(f"{lab}: ids differ from the steps file")
    return DataSet(n, seg, lab, npy, [fam[i] for i in ids], ids, steps_run)


def hopkins_points(work: Path, n: int, kind: str, seed: int) -> tuple[Path, Path]:
    """A 2-D point set (CSV for howmodels, .npy for the package): two Gaussians or uniform."""
    import numpy as np

    # A seed sequence of its own: with the plain seed, the package's reference points (drawn
    # with default_rng(seed) too) would replay the data points and give H ~ 0.
    rng = np.random.default_rng([seed, 0x5EED])
    if kind == "two-gaussians":
        half = n // 2
        X = np.vstack([rng.normal([0.0, 0.0], 1.0, (half, 2)), rng.normal([6.0, 3.0], 1.0, (n - half, 2))])
    else:
        X = rng.uniform(0.0, 10.0, (n, 2))
    base = work / f"hopkins-{kind}-n{n}-s{seed}"
    np.savetxt(f"{base}.csv", X, delimiter=",", header="x,y", comments="", fmt="%.17g")
    np.save(f"{base}.npy", X)
    return Path(f"{base}.csv"), Path(f"{base}.npy")


# --------------------------------------------------------------------------------------------
# The comparison
# --------------------------------------------------------------------------------------------


def ari(truth: list[str], labels: list) -> float:
    from sklearn.metrics import adjusted_rand_score

    return float(adjusted_rand_score(truth, labels))


def fmt_s(v: float | None) -> str:
    if v is None:
        return "–"
    return f"{v:.2f}" if v < 100 else f"{v:.0f}"


def library_seconds(r: Run) -> float | None:
    """The clustering library call's time that `howmodels cluster --timings` prints: what a
    program calling howmodels_core sees, as a Python program sees a peer's `fit`."""
    m = re.search(r"clustering \(the library call\) ([0-9.]+) s", r.stderr)
    return float(m.group(1)) if m else None


def cluster_rows(hm: Path, ds: DataSet, args, py: str) -> list[dict]:
    """howmodels and every peer on one data set; one table row each."""
    work = args.work
    rows = []
    if ds.steps_run.ok:
        rows.append(dict(n=ds.n, tool="howmodels steps (preprocessing only: trim, spline, shoulder frame)", k="–", wall=ds.steps_run.wall_s, fit=None, mib=ds.steps_run.peak_mib, ari=None, note="writes the peers' input"))
    model, asg = work / f"model-n{ds.n}.json", work / f"asg-n{ds.n}.csv"
    cmd = [str(hm), "cluster", str(ds.segments), "--out", str(model), "--assignments", str(asg), "--seed", str(args.seed), "--timings"]
    r = measure(cmd, work, f"howmodels-n{ds.n}", args.timeout, args.mem_limit_mib)
    k = None
    if r.ok:
        m = re.search(r"(\d+) segments, (\d+) clusters, (\d+) outliers", r.stdout)
        k, outliers = int(m.group(2)), int(m.group(3))
        with open(asg) as f:
            cl = {row["id"]: row["cluster"] for row in csv.DictReader(f)}
        rows.append(dict(n=ds.n, tool="**howmodels cluster** (CLUSTERTRAJ, defaults)", k=k, wall=r.wall_s, fit=library_seconds(r), mib=r.peak_mib, ari=ari(ds.family, [cl[i] for i in ds.ids]), note=f"{outliers} outliers, reads JSON + preprocesses"))
    else:
        rows.append(dict(n=ds.n, tool="**howmodels cluster**", k="–", wall=r.wall_s, fit=None, mib=r.peak_mib, ari=None, note=r.status))
    # The same CLUSTERTRAJ on the very array the peers get (their .npy of the step vectors):
    # clustering against clustering, without the JSON reading and the preprocessing.
    model_n, asg_n = work / f"model-npy-n{ds.n}.json", work / f"asg-npy-n{ds.n}.csv"
    r = measure([str(hm), "cluster", str(ds.steps_npy), "--out", str(model_n), "--assignments", str(asg_n), "--seed", str(args.seed), "--timings"], work, f"howmodels-npy-n{ds.n}", args.timeout, args.mem_limit_mib)
    if r.ok:
        m = re.search(r"(\d+) segments, (\d+) clusters, (\d+) outliers", r.stdout)
        with open(asg_n) as f:
            cl_rows = {int(row["id"]): row["cluster"] for row in csv.DictReader(f)}
        rows.append(dict(n=ds.n, tool="**howmodels cluster** on the peers' .npy (CLUSTERTRAJ, defaults)", k=int(m.group(2)), wall=r.wall_s, fit=library_seconds(r), mib=r.peak_mib, ari=ari(ds.family, [cl_rows[i] for i in range(len(ds.ids))]), note=f"{m.group(3)} outliers, reads the step vectors"))
    else:
        rows.append(dict(n=ds.n, tool="**howmodels cluster** on the peers' .npy", k="–", wall=r.wall_s, fit=None, mib=r.peak_mib, ari=None, note=r.status))
    k_peer = k if k is not None else 4
    for name, (desc, max_n) in PEERS.items():
        if args.only and name not in args.only:
            continue
        if max_n is not None and ds.n > max_n:
            rows.append(dict(n=ds.n, tool=desc, k="–", wall=None, fit=None, mib=None, ari=None, note=f"skipped (run at n ≤ {max_n:,} only)"))
            continue
        out = work / f"{name}-n{ds.n}.json"
        out.unlink(missing_ok=True)
        cmd = [py, str(Path(__file__).resolve()), "worker", name, str(ds.steps_npy), str(out), "--k", str(k_peer), "--seed", str(args.seed)]
        r = measure(cmd, work, f"{name}-n{ds.n}", args.timeout, args.mem_limit_mib)
        if r.ok:
            res = json.loads(out.read_text())
            found = len(set(res["labels"]) - {-1})
            note = "" if k is not None else "k = 4, the true number: howmodels gave none"
            if name == "sklearn-hdbscan":
                noise = sum(1 for v in res["labels"] if v == -1)
                note = f"{noise} noise points (one label for the ARI)"
            rows.append(dict(n=ds.n, tool=desc, k=found, wall=r.wall_s, fit=res["fit_s"], mib=r.peak_mib, ari=ari(ds.family, res["labels"]), note=note))
        else:
            rows.append(dict(n=ds.n, tool=desc, k="–", wall=r.wall_s, fit=None, mib=r.peak_mib, ari=None, note=r.status))
        print(f"  n={ds.n} {name}: {r.status}, {r.wall_s:.1f} s", file=sys.stderr)
    return rows


def hopkins_rows(hm: Path, args, py: str) -> list[dict]:
    rows = []
    for n in args.hopkins_sizes:
        for kind in ("two-gaussians", "uniform"):
            csv_path, npy = hopkins_points(args.work, n, kind, args.seed)
            m = min(n, max(10, min(100, n // 10)))  # howmodels' default sample size
            for frame in ("hull", "bbox"):
                tag = f"hopkins-{kind}-n{n}-{frame}"
                r = measure([str(hm), "hopkins", str(csv_path), "--k", "1", "--frame", frame, "--repeats", "10", "--seed", str(args.seed)], args.work, f"hm-{tag}", args.timeout, args.mem_limit_mib)
                hv = float(r.stdout.strip().splitlines()[-1]) if r.ok else None
                out = args.work / f"{tag}.json"
                p = measure([py, str(Path(__file__).resolve()), "worker", "hopkins-statistic", str(npy), str(out), "--frame", frame, "--samples", str(m), "--repeats", "10", "--seed", str(args.seed)], args.work, f"py-{tag}", args.timeout, args.mem_limit_mib)
                pres = json.loads(out.read_text()) if p.ok else {}
                rows.append(dict(n=n, kind=kind, frame=frame, m=m, hm=hv, hm_wall=r.wall_s, hm_mib=r.peak_mib, hm_status=r.status, py=pres.get("value"), py_wall=p.wall_s, py_fit=pres.get("fit_s"), py_mib=p.peak_mib, py_status=p.status))
    return rows


def machine() -> str:
    def sh(c: str) -> str:
        return subprocess.run(c, shell=True, capture_output=True, text=True).stdout.strip()

    mem = sh("free -h | awk '/Mem:/ {print $2}'")
    return "\n".join([
        f"- date: {dt.datetime.now(dt.timezone.utc).strftime('%Y-%m-%d %H:%M UTC')}",
        f"- nproc: {sh('nproc')}",
        f"- memory: {mem} total",
        f"- load at the start (`uptime`): {sh('uptime')}",
        "- `lscpu | head`:",
        "",
        "```",
        sh("lscpu | head"),
        "```",
    ])


def markdown(crows: list[dict], hrows: list[dict], args, hm: Path, start_machine: str, end_load: str) -> str:
    def num(v, f="{:.3f}"):
        return "–" if v is None else f.format(v)

    lines = [
        "# Peer comparison: howmodels against scikit-learn and tslearn",
        "",
        "Generated by `bash bench/peers/run.sh` (bench/peers/run.py); see README.md for what is measured.",
        "",
        "## Machine",
        "",
        start_machine,
        f"- load at the end (`uptime`): {end_load}",
        f"- howmodels binary: `{hm}` ({'debug' if '/debug/' in str(hm) else 'release'} build)",
        f"- settings: seed {args.seed}, {args.glitches:.0%} glitched trajectories, time limit {args.timeout:.0f} s, memory limit {args.mem_limit_mib / 1024:.0f} GiB per run",
        "",
        "## Clustering the same trajectories",
        "",
        "Wall = the whole process (start, imports, reading the data, fit, writing); fit = the fit",
        "call alone, in process: the Python peers' `fit` (their input is the .npy of the step vectors),",
        "howmodels' clustering library call (`howmodels cluster --timings`; on the segments file it",
        "includes the preprocessing, on the .npy it does not). Peak = ru_maxrss.",
        "ARI = adjusted Rand index against the four known families (1 = the families exactly).",
        "",
        "| n | tool | k | wall s | fit s | peak MiB | ARI | note |",
        "|---:|---|---:|---:|---:|---:|---:|---|",
    ]
    for r in crows:
        lines.append(f"| {r['n']:,} | {r['tool']} | {r['k']} | {fmt_s(r['wall'])} | {fmt_s(r['fit'])} | {num(r['mib'], '{:.0f}')} | {num(r['ari'])} | {r['note']} |")
    if hrows:
        lines += [
            "",
            "## Hopkins index alone (k = 1), 2-D point sets",
            "",
            "Both: m = clamp(n/10, 10, 100) sample points, the mean of 10 draws, exponent = dimension,",
            "reference points uniform in the convex hull (`hull`) or the bounding box (`bbox`).",
            "howmodels: `howmodels hopkins POINTS.csv --k 1 --frame F --repeats 10` (wall includes",
            "reading the CSV); hopkins-statistic: `hopkins(X, m=m, frame=F)` 10 times (fit = those calls).",
            "",
            "| n | points | frame | howmodels H | wall s | peak MiB | hopkins-statistic H | wall s | fit s | peak MiB |",
            "|---:|---|---|---:|---:|---:|---:|---:|---:|---:|",
        ]
        for r in hrows:
            hm_v = num(r["hm"]) if r["hm_status"] == "ok" else r["hm_status"]
            py_v = num(r["py"]) if r["py_status"] == "ok" else r["py_status"]
            lines.append(f"| {r['n']:,} | {r['kind']} | {r['frame']} | {hm_v} | {fmt_s(r['hm_wall'])} | {num(r['hm_mib'], '{:.0f}')} | {py_v} | {fmt_s(r['py_wall'])} | {fmt_s(r['py_fit'])} | {num(r['py_mib'], '{:.0f}')} |")
    return "\n".join(lines) + "\n"


# --------------------------------------------------------------------------------------------
# Real motion capture (issue 11): the UE-ADL recordings, leaving one participant out
# --------------------------------------------------------------------------------------------

REAL_TASKS = {"F": "ReachForward", "A": "ReachAcross", "D": "Drinking", "C": "CombingHair"}


def _fold_tables(text: str) -> dict[str, dict[str, tuple[int, float]]]:
    """The fold tables `howmodels experiment --mocap` prints: title -> participant -> (clusters, held-out ARI)."""
    tables: dict[str, dict[str, tuple[int, float]]] = {}
    title = None
    for line in text.splitlines():
        if "leaving one participant out" in line:
            title = line.split(":")[0]
            tables[title] = {}
        elif title and re.match(r"^ADL\d+\s", line):
            f = line.split()
            tables[title][f[0]] = (int(f[-3]), float(f[-1]))
        elif not line.strip():
            title = None
    return tables


def load_steps(steps_csv: Path):
    """The ids, step vectors, participants and task x arm classes of a `howmodels steps` CSV of
    UE-ADL recordings."""
    import numpy as np

    with open(steps_csv) as f:
        width = len(f.readline().split(","))
    ids = np.loadtxt(steps_csv, delimiter=",", skiprows=1, usecols=0, dtype=str, ndmin=1)
    X = np.loadtxt(steps_csv, delimiter=",", skiprows=1, usecols=range(1, width), dtype=np.float64, ndmin=2)
    name = re.compile(r"(ADL\d+)_?([FADC])([LR])\d+$")
    parsed = [name.search(i.split("/")[-1].split(":")[0]) for i in ids]
    if any(m is None for m in parsed):
        raise SystemExit(f"{steps_csv}: an id is not a UE-ADL name")
    part = np.array([m.group(1) for m in parsed])
    task = np.array([m.group(2) for m in parsed])
    cls = np.array([m.group(2) + m.group(3) for m in parsed])
    return ids, X, part, task, cls


# The two evaluations: all tasks, and the reaching tasks alone.
SUBSETS = (("all", "all tasks (8 classes)", "All tasks (classes task x arm), at the defaults"),
           ("reaching", "reaching tasks alone (4 classes)", "Reaching tasks alone, at the defaults"))


def peer_folds(X, part, task, cls, seed: int) -> dict:
    """The peers on the step vectors, leaving one participant out: every tool is fitted on the
    other participants and labels the held-out one (KMeans and BisectingKMeans by their nearest
    centre, HDBSCAN, which has no predict, by the label of the nearest training movement); ARI of
    those labels against task x arm. Also "none": all participants clustered together.
    Returns {subset: {participant or "none": {"hdbscan": ari, "hdbscan_k": k, "kmeans": ari,
    "bisecting": ari}}} for the subsets "all" and "reaching"."""
    import numpy as np
    from sklearn.cluster import HDBSCAN, BisectingKMeans, KMeans
    from sklearn.metrics import adjusted_rand_score
    from sklearn.neighbors import KNeighborsClassifier

    out: dict = {}
    for key, _, _ in SUBSETS:
        keep = np.ones(len(X), bool) if key == "all" else np.isin(task, ["F", "A"])
        Xs, ps, ys = X[keep], part[keep], cls[keep]
        k = len(set(ys))
        rows = {}
        for p in sorted(set(ps)):
            tr, te = ps != p, ps == p
            h = HDBSCAN(min_cluster_size=5, copy=True).fit_predict(Xs[tr])
            hp = KNeighborsClassifier(n_neighbors=1).fit(Xs[tr], h).predict(Xs[te])
            km = KMeans(n_clusters=k, n_init=10, random_state=seed).fit(Xs[tr])
            bk = BisectingKMeans(n_clusters=k, random_state=seed).fit(Xs[tr])
            rows[p] = {"hdbscan": adjusted_rand_score(ys[te], hp), "hdbscan_k": len(set(h) - {-1}),
                       "kmeans": adjusted_rand_score(ys[te], km.predict(Xs[te])),
                       "bisecting": adjusted_rand_score(ys[te], bk.predict(Xs[te]))}
        h = HDBSCAN(min_cluster_size=5, copy=True).fit_predict(Xs)
        rows["none"] = {"hdbscan": adjusted_rand_score(ys, h), "hdbscan_k": len(set(h) - {-1}),
                        "kmeans": adjusted_rand_score(ys, KMeans(n_clusters=k, n_init=10, random_state=seed).fit_predict(Xs)),
                        "bisecting": adjusted_rand_score(ys, BisectingKMeans(n_clusters=k, random_state=seed).fit_predict(Xs))}
        out[key] = rows
    return out


def folds_main(argv: list[str]) -> int:
    """`run.py folds STEPS.csv [--seed S]`: the peers' folds (peer_folds) as JSON on stdout, for
    the Rust test that compares howmodels with them (crates/cli/tests/mocap_experiment.rs)."""
    p = argparse.ArgumentParser(prog="run.py folds")
    p.add_argument("steps", type=Path)
    p.add_argument("--seed", type=int, default=0)
    a = p.parse_args(argv)
    _, X, part, task, cls = load_steps(a.steps)
    print(json.dumps(peer_folds(X, part, task, cls, a.seed)))
    return 0


def real_rows(hm: Path, mocap: Path, args) -> str:
    """howmodels (defaults) against HDBSCAN, KMeans(k) and BisectingKMeans(k) on the very same
    step vectors of the real recordings, leaving one participant out (peer_folds)."""
    work = args.work
    steps_csv = work / "real-steps.csv"
    check([str(hm), "steps", str(mocap), "--out", str(steps_csv)])
    ids, X, part, task, cls = load_steps(steps_csv)
    r = measure([str(hm), "experiment", "--mocap", str(mocap), "--out", str(work / "real-experiment"), "--no-plots", "--seed", str(args.seed)], work, "real-experiment", args.timeout, args.mem_limit_mib)
    if not r.ok:
        raise SystemExit(f"howmodels experiment --mocap failed: {r.status}\n{r.stderr}")
    hm_tables = _fold_tables(r.stdout)
    whole = re.findall(r"(\d+) segments, (\d+) clusters, \d+ outliers, adjusted Rand index vs. families ([0-9.]+)", r.stdout)
    peers = peer_folds(X, part, task, cls, args.seed)
    lines = ["# Real motion capture: howmodels against its peers, leaving one participant out", "",
             f"Recordings: `{mocap}` ({len(ids)} movements); step vectors from `howmodels steps` (the very rows every tool clusters).",
             "Each tool is fitted on three participants and labels the fourth; ARI of the fourth's labels against task x arm.", ""]
    import numpy as np

    for w, (key, subset, title) in enumerate(SUBSETS):
        k = len(set(cls if key == "all" else cls[np.isin(task, ["F", "A"])]))
        lines += [f"## {subset}", "", f"| held out | howmodels (defaults) k | ARI | HDBSCAN (mcs 5) k | ARI | KMeans k={k} n_init 10 ARI | BisectingKMeans k={k} ARI |", "|---|---:|---:|---:|---:|---:|---:|"]
        for p, f in peers[key].items():
            if p == "none":
                hk, ha = (whole[w][1], float(whole[w][2])) if len(whole) > w else ("–", float("nan"))
                label = "none (all clustered)"
            else:
                hk, ha = hm_tables.get(title, {}).get(p, ("–", float("nan")))
                label = p
            lines.append(f"| {label} | {hk} | {ha:.3f} | {f['hdbscan_k']} | {f['hdbscan']:.3f} | {f['kmeans']:.3f} | {f['bisecting']:.3f} |")
        lines.append("")
    return "\n".join(lines) + "\n"


def main() -> int:
    if len(sys.argv) > 1 and sys.argv[1] == "worker":
        return worker(sys.argv[2:])
    if len(sys.argv) > 1 and sys.argv[1] == "folds":
        return folds_main(sys.argv[2:])
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--sizes", default="1000,10000,100000", help="trajectory counts, comma-separated (rounded down to multiples of 4)")
    p.add_argument("--hopkins-sizes", default="1000,100000", help="point counts of the Hopkins comparison ('' = none)")
    p.add_argument("--timeout", type=float, default=300.0, help="seconds per run before it is killed")
    p.add_argument("--mem-limit-gib", type=float, default=8.0, help="resident memory per run before it is killed")
    p.add_argument("--glitches", type=float, default=0.05, help="share of trajectories with a tracking glitch")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--work", type=Path, default=None, help="scratch directory (default: <target>/peers-work)")
    p.add_argument("--reuse", action="store_true", help="reuse data sets already in the scratch directory")
    p.add_argument("--prepare", action="store_true", help="only generate the data sets (for a later --reuse) and exit")
    p.add_argument("--only", default="", help="peers to run, comma-separated (default all): " + ", ".join(PEERS))
    p.add_argument("--results", type=Path, default=None, help="also write the Markdown here (e.g. bench/peers/RESULTS.md)")
    p.add_argument("--mocap", type=Path, default=None, help="real-data mode: a directory of UE-ADL recordings (e.g. ../shared/data/ue_adl), leaving one participant out")
    p.add_argument("--paths", type=Path, default=None, help="path mode (paths.py): the how-model's primitive against movement-primitives' ProMP on a directory of UE-ADL recordings, leaving one participant out")
    p.add_argument("--promp-basis", type=int, default=15, help="with --paths: basis functions per coordinate of both ProMPs")
    args = p.parse_args()
    args.sizes = [int(s) for s in args.sizes.split(",") if s.strip()]
    args.hopkins_sizes = [int(s) for s in args.hopkins_sizes.split(",") if s.strip()]
    args.mem_limit_mib = args.mem_limit_gib * 1024
    args.only = [s for s in args.only.split(",") if s]
    unknown = set(args.only) - set(PEERS)
    if unknown:
        p.error(f"unknown peers: {', '.join(sorted(unknown))}")
    hm = find_binary()
    if not hm.exists():
        p.error(f"{hm} not found: build it with `cargo build --release` or set HOWMODELS_BIN")
    args.work = args.work or hm.parent.parent / "peers-work"
    args.work.mkdir(parents=True, exist_ok=True)
    py = sys.executable
    if args.paths:
        from paths import path_rows

        md = path_rows(hm, args.paths, args.work, args.seed, args.promp_basis)
        print(md)
        if args.results:
            args.results.write_text(md)
        return 0
    if args.mocap:
        md = real_rows(hm, args.mocap, args)
        print(md)
        if args.results:
            args.results.write_text(md)
        return 0
    start_machine = machine()
    crows: list[dict] = []
    for n in args.sizes:
        print(f"n = {n}: data", file=sys.stderr)
        ds = make_dataset(hm, n, args.seed, args.glitches, args.work, args.reuse, args.timeout, args.mem_limit_mib)
        if not args.prepare:
            crows += cluster_rows(hm, ds, args, py)
    if args.prepare:
        print(f"data sets ready in {args.work}", file=sys.stderr)
        return 0
    print("Hopkins", file=sys.stderr)
    hrows = hopkins_rows(hm, args, py)
    end_load = subprocess.run(["uptime"], capture_output=True, text=True).stdout.strip()
    md = markdown(crows, hrows, args, hm, start_machine, end_load)
    print(md)
    if args.results:
        args.results.write_text(md)
    return 0


if __name__ == "__main__":
    sys.exit(main())
