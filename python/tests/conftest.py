"""Shared helpers: run wmr_sim (the C++ reference) and read its CSV exactly."""
import os
import subprocess

import numpy as np
import pytest

WMR_SIM = os.environ.get("WMR_SIM", "wmr_sim")
DATA = os.environ.get("WMR_DATA", os.path.join(os.path.dirname(__file__), "..", "..", "data"))
TEST_DATA = os.environ.get("WMR_TEST_DATA", os.path.join(os.path.dirname(__file__), "..", "..", "tests", "data"))


def sim_csv(tmp_path, *args):
    """wmr_sim's CSV for these arguments: (header, list of rows of texts)."""
    out = tmp_path / "run.csv"
    subprocess.run([WMR_SIM, "-o", str(out), *args], check=True, capture_output=True)
    lines = out.read_text().splitlines()
    return lines[0].split(","), [line.split(",") for line in lines[1:]]


def sim_error(*args):
    """wmr_sim's one error line for these arguments, without its "wmr_sim: error: " prefix."""
    p = subprocess.run([WMR_SIM, "--dry-run", *args], capture_output=True, text=True)
    assert p.returncode == 2, (args, p.stderr)
    lines = [line for line in p.stderr.splitlines() if line.startswith("wmr_sim: error: ")]
    assert len(lines) == 1, p.stderr
    return lines[0][len("wmr_sim: error: "):]


def column_as_read(texts, dtype):
    """A CSV column parsed as the shortest round-trip texts it holds ('nan', 'inf' too; an empty field,
    a quantity the plant does not have, is NaN as in the module's arrays)."""
    def real(x):
        return float(x) if x != "" else float("nan")
    if dtype == np.float32:
        return np.array([np.float32(real(x)) for x in texts], dtype=np.float32)
    if dtype == np.int64:
        return np.array([int(x) for x in texts], dtype=np.int64)
    return np.array([real(x) for x in texts], dtype=np.float64)


def same_bits(a, b):
    """Equal bit for bit (NaN payloads aside: the CSV writes every NaN as 'nan')."""
    a = np.asarray(a)
    b = np.asarray(b)
    if a.shape != b.shape or a.dtype != b.dtype:
        return False
    nan = np.isnan(a) if a.dtype.kind == "f" else np.zeros(a.shape, bool)
    if a.dtype.kind == "f" and not np.array_equal(nan, np.isnan(b)):
        return False
    ai = a.view(np.int64 if a.itemsize == 8 else np.int32)
    bi = b.view(np.int64 if b.itemsize == 8 else np.int32)
    return bool(np.array_equal(ai[~nan], bi[~nan]))


@pytest.fixture(scope="session")
def wmr():
    import wmr as module
    return module
