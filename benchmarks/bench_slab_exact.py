"""Benchmark: exact integrated tunnel-floor force spectrum, Appendix A case 1,
400 log-spaced frequencies 1-500 Hz, all cross-modes, converged to 0.05 dB.

Run:  .venv/bin/python benchmarks/bench_slab_exact.py
"""

import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests"))
from conftest import appendix_a  # noqa: E402

from reportgen.models import slab_exact as se  # noqa: E402


def main(repeat: int = 5):
    rail, slab = appendix_a(1.0)
    f = np.geomspace(1.0, 500.0, 400)
    se.integrated_force_spectrum(rail, slab, f[:4])  # warm-up (imports, caches)
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        r = se.integrated_force_spectrum(rail, slab, f)
        times.append(time.perf_counter() - t0)
    ref = se.integrated_force_spectrum(rail, slab, f, rtol=1e-4, n_elements=64)
    err = np.max(np.abs(10 * np.log10(r.total / ref.total)))
    print(f"integrated_force_spectrum, case 1, 400 freqs 1-500 Hz, {r.per_mode.shape[0]} modes")
    print(f"  best {min(times):.3f} s, median {np.median(times):.3f} s over {repeat} runs")
    print(f"  integrand evaluations: {r.n_evaluations}")
    print(f"  max deviation from (n_elements=64, rtol=1e-4) reference: {err:.4f} dB")


if __name__ == "__main__":
    main()
