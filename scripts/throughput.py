#!/usr/bin/env python3
"""Throughput and thread scaling of the pair loop, written to docs/benchmarks/throughput.md.

Runs `sphblast run --scene sod` (LLF, HLL, exact; corrected mode) at several resolutions on
1 and 2 threads (alternating), best wall time of K repeats (the least disturbed run), and reports
particle-steps per second (actual particle count x steps / wall seconds), the 2-thread
speed-up and the peak resident memory per particle (from the growth of the peak RSS with the
particle count). A second table gives the 2-thread speed-up of a run that holds 3200 particles
in every step (sod at N = 3200 models only the 1400 particles the waves reach):
`woodward_colella` at N = 3200 (3200 particles between two walls), cut short. Both tables
also give the speed-up measured step by step (`examples/paired_scaling`: one- and two-thread
copies advanced in lockstep, the median of the per-step time ratios), which a host whose
speed drifts from one run to the next disturbs far less than whole runs.

Usage: cargo build --release --example memory --example paired_scaling && scripts/throughput.py [path/to/sphblast] [--repeats K] [--out FILE]

The hand-written notes of an existing FILE (from a line starting with "Notes (" on) are kept
below the new table.
"""
import argparse
import datetime
import json
import os
import platform
import resource
import subprocess
import sys
import tempfile


def cpu_model():
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


def run(binary, solver, n, threads, t_end=None, scene="sod"):
    with tempfile.NamedTemporaryFile(suffix=".json") as tmp:
        cmd = [binary, "run", "--scene", scene, "--solver", solver, "--particles", str(n), "--threads", str(threads), "--summary-json", tmp.name]
        if t_end is not None:
            cmd += ["--t-end", str(t_end)]
        before = resource.getrusage(resource.RUSAGE_CHILDREN)
        subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
        after = resource.getrusage(resource.RUSAGE_CHILDREN)
        with open(tmp.name) as f:
            d = json.load(f)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return d, cpu


def paired(paired_bin, scene, solver, n, t_end=None):
    """Step-by-step speed-ups from `examples/paired_scaling`: the median of the per-step
    ratios, and the one-thread copy's median step alone over the median two-thread step."""
    cmd = [paired_bin, scene, solver, str(n)] + ([str(t_end)] if t_end is not None else [])
    out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout.strip()
    print(out, file=sys.stderr)
    ratio = float(out.split("median of per-step ratios ")[1].split()[0])
    two = float(out.split("2 threads ")[1].split()[0])
    alone = float(out.split("one thread alone: median step ")[1].split()[0])
    # The paired one-thread copy shares the first core's cache with the team's block (once the
    # two outgrow it, the copy alone is faster); the copy run again alone is timed in another
    # spell of the machine. Both ratios are reported.
    return ratio, alone / two


def peak_rss_kib(memory_bin, n):
    """Peak resident set (KiB) of `examples/memory` with n particles (its own process)."""
    out = subprocess.run([memory_bin, str(n)], check=True, capture_output=True, text=True).stdout.split()
    return int(out[3])


def kept_notes(path):
    """The hand-written notes of an existing report (from a line starting with "Notes (" on),
    kept when the table is regenerated; they may then need updating."""
    if not os.path.exists(path):
        return []
    with open(path) as f:
        old = f.read().split("\n")
    start = next((k for k, line in enumerate(old) if line.startswith("Notes (")), None)
    if start is None:
        return []
    print(f"kept the notes of {path} (from line {start + 1}); check them against the new table", file=sys.stderr)
    return old[start:]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("binary", nargs="?", default="target/release/sphblast")
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--out", default="docs/benchmarks/throughput.md")
    ap.add_argument("--memory-bin", default="target/release/examples/memory", help="built by `cargo build --release --example memory`")
    ap.add_argument("--paired-bin", default="target/release/examples/paired_scaling", help="built by `cargo build --release --example paired_scaling`")
    a = ap.parse_args()
    if a.repeats < 1:
        sys.exit(f"error: --repeats {a.repeats}: must be >= 1")
    rows = []
    # sod's own t_end (0.25) at N = 3200 (about 1400 particles: the scene models only the gas
    # the waves have reached) and N = 8000 (about 3300 particles); at higher N shorter end
    # times keep the runs short while the particle count grows (about 2700, 4200 and, averaged
    # over the run, 5400).
    cases = [(3200, None), (8000, None), (25600, 0.0625), (204800, 0.0125), (819200, 0.004)]
    def best_of(solver, n, t_end, scene="sod"):
        # One and two threads alternate, so that a slow spell of the machine hits both.
        runs = {1: [], 2: []}
        for _ in range(a.repeats):
            for threads in [1, 2]:
                runs[threads].append(run(a.binary, solver, n, threads, t_end, scene))
        return {t: min(r, key=lambda x: x[0]["wall_seconds"]) for t, r in runs.items()}

    for solver in ["llf", "hll", "exact"]:
        for n, t_end in cases:
            best = best_of(solver, n, t_end)
            d1, cpu1 = best[1]
            d2, _ = best[2]
            # Particle-steps computed (the summary's count; particle count x steps before it had one).
            ps = d1.get("particle_steps", d1["particle_count"] * d1["steps"])
            step_ratio = paired(a.paired_bin, "sod", solver, n, t_end)
            rows.append((solver, n, d1["particle_count"], d1["steps"], d1["wall_seconds"], cpu1, ps / d1["wall_seconds"], d2["wall_seconds"], ps / d2["wall_seconds"], d1["wall_seconds"] / d2["wall_seconds"], step_ratio))
            print(rows[-1], file=sys.stderr)
    # A run of 3200 particles in every step, cut short (its own t_end is 0.038): the first
    # 8470 steps.
    big = [("woodward_colella", 3200, 0.01)]
    scaling = []
    for solver in ["llf", "hll", "exact"]:
        for scene, n, t_end in big:
            best = best_of(solver, n, t_end, scene)
            d1, d2 = best[1][0], best[2][0]
            ps = d1["particle_steps"]
            step_ratio = paired(a.paired_bin, scene, solver, n, t_end)
            scaling.append((scene, solver, n, ps / d1["steps"], d1["steps"], d1["wall_seconds"], ps / d1["wall_seconds"], d2["wall_seconds"], ps / d2["wall_seconds"], d1["wall_seconds"] / d2["wall_seconds"], step_ratio))
            print(scaling[-1], file=sys.stderr)
    n_small, n_big = 100_000, 1_000_000
    rss_small = peak_rss_kib(a.memory_bin, n_small)
    rss_big = peak_rss_kib(a.memory_bin, n_big)
    per_particle = (rss_big - rss_small) * 1024 / (n_big - n_small)
    now = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
    lines = [
        "# Pair-loop throughput and thread scaling",
        "",
        f"Generated by `scripts/throughput.py {a.binary} --repeats {a.repeats}` on {now}; machine: {cpu_model()}, {os.cpu_count()} logical CPUs.",
        "Scene `sod`, corrected mode, default CFL 0.25; best wall time of the repeats (the least disturbed run).",
        "per-step speed-up: `examples/paired_scaling` (one- and two-thread copies of the run advanced in lockstep), the median over the steps of t(1 thread)/t(2 threads) for the same step; alone / 2 threads: the one-thread copy run again alone (the paired copies share the first core's cache, which slows the one-thread copy once they outgrow it), its median step over the median two-thread step (in another spell of the machine). One run each.",
        "particle-steps/s = particle-steps computed (the summary's `particle_steps`: active particles summed over the steps; the scene models only the gas the waves reach) / wall seconds; particles = the count at the end.",
        "",
        "| solver | N | particles | steps | 1 thread: wall s | cpu s | particle-steps/s | 2 threads: wall s | particle-steps/s | speed-up | per-step speed-up | alone / 2 threads |",
        "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|",
    ]
    for r in rows:
        lines.append(f"| {r[0]} | {r[1]} | {r[2]} | {r[3]} | {r[4]:.3f} | {r[5]:.3f} | {r[6]:.3g} | {r[7]:.3f} | {r[8]:.3g} | {r[9]:.2f} | {r[10][0]:.2f} | {r[10][1]:.2f} |")
    lines += [
        "",
        "Thread scaling of a run that holds 3200 particles in every step (sod at N = 3200 holds 1403 at the end; "
        "`woodward_colella` keeps its 3200 between two walls), cut short with `--t-end 0.01`; best of the repeats as above:",
        "",
        "| scene | solver | N | particles per step | steps | 1 thread: wall s | particle-steps/s | 2 threads: wall s | particle-steps/s | speed-up | per-step speed-up | alone / 2 threads |",
        "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|",
    ]
    for r in scaling:
        lines.append(f"| {r[0]} | {r[1]} | {r[2]} | {r[3]:.0f} | {r[4]} | {r[5]:.3f} | {r[6]:.3g} | {r[7]:.3f} | {r[8]:.3g} | {r[9]:.2f} | {r[10][0]:.2f} | {r[10][1]:.2f} |")
    llf = {r[1]: r for r in rows if r[0] == "llf"}
    lines += [
        "",
        "Cost of a step relative to LLF (1 thread, same N): " + ", ".join(
            f"{r[0]} at N = {r[1]}: {r[4] / llf[r[1]][4]:.2f}x" for r in rows if r[0] != "llf"),
        "",
        f"Peak resident memory (`examples/memory`: uniform gas, 3 steps, HLL, corrected mode): {rss_small / 1024:.1f} MiB with {n_small} particles, {rss_big / 1024:.1f} MiB with {n_big}: "
        f"**{per_particle:.0f} bytes per particle** (particle data, per-step scratch tables and the neighbour table).",
        "",
    ]
    notes = kept_notes(a.out)
    os.makedirs(os.path.dirname(a.out) or ".", exist_ok=True)
    with open(a.out, "w") as f:
        f.write("\n".join(lines + notes))
    print("\n".join(lines))


if __name__ == "__main__":
    main()
