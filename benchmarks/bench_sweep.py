"""`make bench`: a 1000-design sweep of the exact floating-slab model on every core.

Case 1 of the 1975 report (without its train, so only the exact Pi_F model and the
SDOF model run), 40 slab resonances (8-25 Hz) x 25 support loss factors
(0.05-0.5), metrics on the sweep's own 60-point grid 10-180 Hz (full=False).
Target on the 2-core reference machine: <= 60 s (<= 0.12 s per design per core).
"""

import os
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SWEEP = f"""schema_version: 1
kind: sweep
name: bench_sweep
title: "1000-design benchmark sweep"
base: {(ROOT / "scenarios" / "manning1975_case1.yaml").as_posix()}
frequency: {{min: "10 Hz", max: "180 Hz", points: 60, spacing: log}}
metrics: [pi_f_10_175_db, il_exact_10_175_db]
sweep:
  sensitivity: false
  set: {{train: null, limits: null}}
  grid:
    - {{path: track.support.resonance_frequency, from: "8 Hz", to: "25 Hz", points: 40, spacing: log}}
    - {{path: track.support.damping.loss_factor, from: 0.05, to: 0.5, points: 25, spacing: log}}
"""


def main() -> None:
    from reportgen import scenario
    from reportgen.sweep.results import compute_sweep

    sc = scenario.load_text(SWEEP, str(ROOT / "benchmarks" / "bench_sweep.yaml"))
    workers = os.cpu_count() or 1
    load0 = os.getloadavg()[0]
    import resource

    def cpu() -> float:  # this process and its (finished) worker processes
        a, b = resource.getrusage(resource.RUSAGE_SELF), resource.getrusage(resource.RUSAGE_CHILDREN)
        return a.ru_utime + a.ru_stime + b.ru_utime + b.ru_stime

    c0, t0 = cpu(), time.perf_counter()
    r = compute_sweep(sc, SWEEP, workers=workers, progress=False)
    dt, dc = time.perf_counter() - t0, cpu() - c0
    n = r["n_designs"]
    bad = sum(1 for s in r["grid"]["samples"] if s["error"] is not None)
    print(
        f"sweep of {n} exact-model designs on {workers} workers: {dt:.1f} s "
        f"({dt / n * 1e3:.1f} ms per design, {dt * workers / n * 1e3:.1f} ms per design per core; target <= 60 s, "
        f"120 ms per design per core); CPU {dc * 1e3 / n:.1f} ms per design; load average before/after "
        f"{load0:.2f}/{os.getloadavg()[0]:.2f}; {bad} failed designs"
    )


if __name__ == "__main__":
    main()
