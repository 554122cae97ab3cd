"""`make bench`: run every benchmarks/bench_*.py script and print its timings.

Benchmarks measure; tests never assert timings.
"""

import os
import runpy
import sys
import time
from pathlib import Path

# One BLAS thread, as the CLI runs (reportgen/cli.py): small dense eigenproblems are
# slower with several threads on a shared 2-core machine. Set before numpy is imported.
for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

HERE = Path(__file__).resolve().parent


def bench_sdof_report() -> None:
    from reportgen import scenario
    from reportgen.compute import compute

    sc, text = scenario.load(HERE.parent / "scenarios" / "manning1975_sdof.yaml")
    t0 = time.perf_counter()
    for _ in range(20):
        compute(sc, text)
    print(f"sdof compute: {(time.perf_counter() - t0) / 20 * 1e3:.2f} ms per scenario")


if __name__ == "__main__":
    bench_sdof_report()
    for script in sorted(HERE.glob("bench_*.py")):
        print(f"--- {script.name}")
        sys.stdout.flush()
        runpy.run_path(str(script), run_name="__main__")
