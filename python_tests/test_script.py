"""scripts/run_charge.py (the README's main command) prints the table, writes the CSV and
the PNG, and says where the .fmu is."""

import csv
import pathlib
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent


def test_run_charge_script(fmu, tmp_path):
    out = subprocess.run(
        [sys.executable, str(ROOT / "scripts" / "run_charge.py"), fmu, "--out-dir", str(tmp_path), "--stop", "1e-4", "--particles", "200"],
        capture_output=True, text=True, check=True,
    ).stdout
    assert "peak p [Pa]" in out and "impulse [Pa s]" in out and "arrival [ms]" in out
    assert f"FMU: {pathlib.Path(fmu).resolve()}" in out
    rows = list(csv.reader(open(tmp_path / "probe_pressure.csv")))
    assert len(rows[0]) == 9 and len(rows) > 10
    assert (tmp_path / "probe_pressure.png").stat().st_size > 10_000
