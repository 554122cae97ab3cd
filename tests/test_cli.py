"""Command line: exit codes, one-line errors, atomic outputs."""

import hashlib
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
SDOF = ROOT / "scenarios" / "manning1975_sdof.yaml"


def run(*args, **kw):
    return subprocess.run([sys.executable, "-m", "reportgen", *map(str, args)], capture_output=True, text=True, cwd=ROOT, **kw)


def test_validate_all_shipped_scenarios():
    files = sorted((ROOT / "scenarios").glob("*.yaml"))
    p = run("validate", *files)
    assert p.returncode == 0, p.stderr
    assert p.stdout.count(": ok") == len(files)


@pytest.mark.parametrize("content, needle", [
    ("schema_version: 1\nname: x\ntitle: t\ntrack:\n  slab:\n    mass_per_length: \"34 lb\"\n", "34 lb"),
    ("a: [\n", "YAML syntax error"),
    ("", "empty"),
])
def test_bad_input_exit_2_one_line_no_output(tmp_path, content, needle):
    bad = tmp_path / "bad.yaml"
    bad.write_text(content)
    out = tmp_path / "out"
    for cmd in (["report", bad, "-o", out], ["compute", bad, "-o", tmp_path / "r.json"], ["validate", bad]):
        p = run(*cmd)
        assert p.returncode == 2, (cmd, p.stderr)
        lines = p.stderr.strip().splitlines()
        assert len(lines) == 1 and "Traceback" not in p.stderr, p.stderr
        assert lines[0].startswith(str(bad) + ":") and needle in lines[0]
        assert p.stdout == ""
    assert not out.exists() and not (tmp_path / "r.json").exists()
    assert sorted(x.name for x in tmp_path.iterdir()) == ["bad.yaml"]  # no temp leftovers


def test_missing_file_exit_2(tmp_path):
    p = run("report", tmp_path / "none.yaml", "-o", tmp_path / "o")
    assert p.returncode == 2 and "file not found" in p.stderr and "Traceback" not in p.stderr


def test_compute_writes_results_only(tmp_path):
    p = run("compute", SDOF, "-o", tmp_path / "r.json")
    assert p.returncode == 0, p.stderr
    r = json.loads((tmp_path / "r.json").read_text())
    assert r["schema_version"] == 1 and r["scenario"]["name"] == "manning1975_sdof"
    assert sorted(x.name for x in tmp_path.iterdir()) == ["r.json"]


def test_schema_command():
    p = run("schema")
    assert p.returncode == 0
    assert json.loads(p.stdout)["title"] == "reportgen scenario"


def _digest(d: Path) -> dict:
    return {str(p.relative_to(d)): hashlib.sha256(p.read_bytes()).hexdigest() for p in sorted(d.rglob("*")) if p.is_file()}


def test_failed_run_keeps_previous_report(tmp_path):
    out = tmp_path / "out"
    assert run("report", SDOF, "-o", out).returncode == 0
    before = _digest(out)
    bad = tmp_path / "bad.yaml"
    bad.write_text(SDOF.read_text().replace("loss_factor: 0.1", "loss_factor: -1"))
    p = run("report", bad, "-o", out)
    assert p.returncode == 2
    assert _digest(out) == before


def test_killed_run_leaves_no_half_report(tmp_path):
    out = tmp_path / "out"
    assert run("report", SDOF, "-o", out).returncode == 0
    before = _digest(out)
    # kill a second run at several moments; OUT must always be the complete previous report
    for delay in (0.3, 1.0, 1.8):
        proc = subprocess.Popen([sys.executable, "-m", "reportgen", "report", str(SDOF), "-o", str(out)],
                                cwd=ROOT, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        time.sleep(delay)
        proc.send_signal(signal.SIGKILL)
        proc.wait()
        assert _digest(out) == before or (proc.returncode == 0)
    # SIGTERM is turned into a clean stop that removes its temporary directory
    proc = subprocess.Popen([sys.executable, "-m", "reportgen", "report", str(SDOF), "-o", str(tmp_path / "new")],
                            cwd=ROOT, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    time.sleep(1.0)
    proc.send_signal(signal.SIGTERM)
    proc.wait()
    if proc.returncode != 0:
        assert not (tmp_path / "new").exists()
        assert not [p for p in tmp_path.iterdir() if p.name.startswith(".new.tmp-")]


def test_refuses_to_replace_foreign_directory(tmp_path):
    foreign = tmp_path / "precious"
    foreign.mkdir()
    (foreign / "thesis.tex").write_text("keep me")
    p = run("report", SDOF, "-o", foreign)
    assert p.returncode == 1 and "refusing" in p.stderr
    assert (foreign / "thesis.tex").read_text() == "keep me"
