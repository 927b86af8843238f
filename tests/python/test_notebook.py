"""examples/notebook.py runs as a script, prints the study's numbers and writes its figures.

Reference: the Freeflyer's 4 g corridor, -3.671 to -0.539 deg (docs/design-tools.md).
"""

import os
import re
import subprocess
import sys

from conftest import EXAMPLES


def test_the_notebook_runs(tmp_path):
    p = subprocess.run([sys.executable, os.path.join(EXAMPLES, "notebook.py"), str(tmp_path), "60"],
                       capture_output=True, text=True, timeout=600)
    assert p.returncode == 0, p.stderr
    for name in ("run.png", "sweep.png", "corridor.png", "montecarlo.png"):
        assert (tmp_path / name).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n", name
    assert "within 4 g" in p.stdout
    assert ("corridor: -3.671 to -0.539 deg (lower bound: max_load, upper bound: skip_out; "
            "59 runs)") in p.stdout
    m = re.search(r"Monte Carlo: (\d+) of (\d+) samples flown", p.stdout)
    assert m and m.group(2) == "60", p.stdout
    assert "3-sigma ellipse" in p.stdout
