"""The example of docs/python.md runs as written: a parameter sweep in a few lines and a
matplotlib plot of it (Agg backend), in a scratch folder."""

import os
import re
import subprocess
import sys


def example(root, name):
    with open(os.path.join(root, "docs", "python.md")) as f:
        text = f.read()
    m = re.search(r"<!-- example: " + name + r" -->\s*```python\n(.*?)```", text, re.S)
    assert m, f"docs/python.md has no example '{name}'"
    return m.group(1)


def run_example(root, name, tmp_path):
    script = tmp_path / f"{name}.py"
    script.write_text(example(root, name))
    env = dict(os.environ, MPLBACKEND="Agg", SKINSIM_ROOT=root)
    p = subprocess.run([sys.executable, str(script)], cwd=tmp_path, env=env,
                       capture_output=True, text=True, timeout=600)
    assert p.returncode == 0, p.stdout + p.stderr
    return p.stdout


def test_sweep_example_runs_and_plots(root, tmp_path):
    out = run_example(root, "sweep", tmp_path)
    png = tmp_path / "sweep.png"
    assert png.exists() and png.stat().st_size > 1000
    with open(png, "rb") as f:
        assert f.read(8) == b"\x89PNG\r\n\x1a\n"
    assert len([l for l in out.splitlines() if "kp" in l]) >= 3


def test_stepping_example_runs(root, tmp_path):
    out = run_example(root, "stepping", tmp_path)
    assert "moved" in out
