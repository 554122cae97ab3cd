"""Wall time of computing and rendering each shipped design report (HTML + PDF + figures)."""

import tempfile
import time
from pathlib import Path

from reportgen import kinds, scenario

ROOT = Path(__file__).resolve().parents[1]

for name in ("manning1975_sdof", "manning1975_case1", "manning1975_ties", "nyc_parsons_1975"):
    sc, text = scenario.load(ROOT / "scenarios" / f"{name}.yaml")
    kind = kinds.KINDS[sc.kind]
    t0 = time.perf_counter()
    results = kind.compute(sc, text)
    t1 = time.perf_counter()
    with tempfile.TemporaryDirectory() as tmp:
        kind.render(sc, results, text, Path(tmp) / "out")
    t2 = time.perf_counter()
    print(f"{name:22s} compute {t1 - t0:6.2f} s   render {t2 - t1:6.2f} s   total {t2 - t0:6.2f} s")
