"""One front end (src/wmr/tools/prepare.hpp): the same scenario through wmr_sim, wmr_batch and wmr.run
gives the same run bit for bit, and a scenario one of them refuses, all three refuse."""
import csv
import os
import subprocess

import numpy as np
import pytest

from conftest import DATA, column_as_read, same_bits, sim_csv

WMR_BATCH = os.environ.get("WMR_BATCH", "wmr_batch")
WMR_SIM = os.environ.get("WMR_SIM", "wmr_sim")

# Each case: wmr_sim's flags (one value per flag; wmr_batch takes the same, a one-value list).
CASES = [
    ["--duration", "1"],
    ["--traj", "line", "--controller", "fl-i", "--duration", "1", "--preset", "paper"],
    ["--traj", "figure8", "--duration", "1", "--robot", DATA + "/robots/turtlebot3_burger.urdf"],
    ["--duration", "1", "--plant", "friction", "--controller", "fl-i", "--caster-front", "0.3",
     "--caster-back", "-0.2"],
    ["--duration", "0.5", "--controller", "backstepping", "--pose-noise", "0.001", "--delay", "5",
     "--log-every", "3"],
    ["--duration", "0.5", "--robot", DATA + "/robots/kobuki.urdf", "--wheel-radius", "0.04",
     "--motor-stall-torque", "2"],
]


def batch_flags(flags):
    """wmr_sim's flags as wmr_batch's: a vector option's components joined by '/'."""
    out, i = [], 0
    while i < len(flags):
        name = flags[i]
        j = i + 1
        vals = []
        while j < len(flags) and not flags[j].startswith("--"):
            vals.append(flags[j])
            j += 1
        out += [name, "/".join(vals)]
        i = j
    return out


def kwargs_of(flags):
    kw = {}
    for name, value in zip(batch_flags(flags)[0::2], batch_flags(flags)[1::2]):
        parts = value.split("/")
        try:  # a vector's components (gain-k 6/12); a path stays a text
            kw[name[2:].replace("-", "_")] = value if len(parts) == 1 else tuple(float(p) for p in parts)
        except ValueError:
            kw[name[2:].replace("-", "_")] = value
    kw.setdefault("traj", "circle")
    return kw


def run_batch(tmp_path, flags, *extra):
    trace_dir = tmp_path / "traces"
    trace_dir.mkdir(exist_ok=True)
    summary = tmp_path / "summary.csv"
    p = subprocess.run([WMR_BATCH, "-q", "--jobs", "1", "--trace-dir", str(trace_dir), "-o", str(summary),
                        *batch_flags(flags), *extra], capture_output=True, text=True)
    return p, trace_dir / "scenario_000000.csv", summary


@pytest.mark.parametrize("flags", CASES, ids=[" ".join(c) for c in CASES])
def test_three_front_ends_run_the_same_scenario(wmr, tmp_path, flags):
    sim_out = tmp_path / "sim.csv"
    ps = subprocess.run([WMR_SIM, "-o", str(sim_out), *flags], capture_output=True, text=True)
    assert ps.returncode == 0, ps.stderr
    pb, trace, summary = run_batch(tmp_path, flags)
    assert pb.returncode == 0, pb.stderr
    # wmr_batch's trace is wmr_sim's CSV, byte for byte.
    assert trace.read_bytes() == sim_out.read_bytes()
    # wmr.run's arrays are its numbers, bit for bit.
    header, rows = sim_csv(tmp_path, *flags)
    r = wmr.run(**kwargs_of(flags))
    for i, name in enumerate(header):
        expected = column_as_read([row[i] for row in rows], np.int64 if name == "status" else np.float64)
        assert same_bits(r[name], expected), name
    # The summary row's metrics are wmr.run's.
    with open(summary, newline="") as f:
        row = next(csv.DictReader(f))
    for key in ("rms_error", "steady_error", "max_torque", "energy", "max_wheel_speed", "min_normal_load"):
        got = float(row[key]) if row[key] != "" else float("nan")
        assert same_bits(np.float64(got), np.float64(r[key])), key
    assert row["status"] == r["outcome"]


# Scenarios wmr_sim refuses (each a class the issue found wmr_batch or Python running): every front end
# refuses them, wmr_sim and wmr_batch with exit 2 and one error line, wmr.run with ValueError.
REFUSED = [
    ("pose-rate bandwidth times dt above 1", ["--pose-rate", "estimated", "--pose-rate-bandwidth", "2000"],
     "pose-rate-bandwidth times --dt"),
    ("a run of no control step", ["--duration", "0.01", "--dt", "0.05"], "shorter than one control step"),
    ("slip-scale with the friction plant", ["--plant", "friction", "--slip-scale", "2"], "--slip-scale"),
    ("an unsupported number of product nodes", ["--product-nodes", "3"], "--product-nodes"),
    ("a wheel radius that is not a number", ["--wheel-radius", "banana"], "--wheel-radius"),
    ("a log-every of 0", ["--log-every", "0"], "--log-every"),
    ("more than 1e10 steps", ["--duration", "1e7", "--dt", "1e-4"], "too long"),
    ("casters the friction plant cannot stand on", ["--plant", "friction", "--caster-front", "0"],
     "not inside its support"),
]


@pytest.mark.parametrize("what,flags,message", REFUSED, ids=[c[0] for c in REFUSED])
def test_three_front_ends_refuse_alike(wmr, tmp_path, what, flags, message):
    ps = subprocess.run([WMR_SIM, "--dry-run", *flags], capture_output=True, text=True)
    assert ps.returncode == 2 and message in ps.stderr, ps.stderr
    for extra in ([], ["--dry-run"]):
        pb, trace, summary = run_batch(tmp_path, flags, *extra)
        assert pb.returncode == 2 and message in pb.stderr, (extra, pb.stderr)
        assert len([ln for ln in pb.stderr.splitlines() if ln.startswith("wmr_batch: error: ")]) == 1
        assert not summary.exists() and not trace.exists()
    with pytest.raises(ValueError, match=message.replace("(", r"\(").replace(")", r"\)")):
        wmr.run(**kwargs_of(flags))


def test_batch_checks_every_scenario_of_a_range(tmp_path):
    """--product-nodes 1..16 is a range whose ends are fine: 3 is not, and the batch says which scenario."""
    pb, _, summary = run_batch(tmp_path, ["--duration", "0.1"], "--product-nodes", "1..16")
    assert pb.returncode == 2 and "scenario 2: --product-nodes" in pb.stderr, pb.stderr
    assert not summary.exists()


def test_single_valued_options_as_batch_toml_keys(tmp_path):
    """log-every, wheel-radius and robot: one value in a batch's TOML file, as on its command line."""
    cfg = tmp_path / "plan.toml"
    cfg.write_text('log-every = 4\nduration = [0.2]\nrobot = "%s/robots/kobuki.urdf"\nwheel-radius = 0.04\n' % DATA)
    trace_dir = tmp_path / "t"
    trace_dir.mkdir()
    p = subprocess.run([WMR_BATCH, "-q", "--config", str(cfg), "--trace-dir", str(trace_dir), "-o",
                        str(tmp_path / "s.csv")], capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    sim = tmp_path / "sim.csv"
    ps = subprocess.run([WMR_SIM, "--log-every", "4", "--duration", "0.2", "--robot", DATA + "/robots/kobuki.urdf",
                         "--wheel-radius", "0.04", "-o", str(sim)], capture_output=True, text=True)
    assert ps.returncode == 0, ps.stderr
    assert (trace_dir / "scenario_000000.csv").read_bytes() == sim.read_bytes()
    cfg.write_text("log-every = [1, 2]\n")
    p = subprocess.run([WMR_BATCH, "-q", "--config", str(cfg), "-o", str(tmp_path / "s2.csv")],
                       capture_output=True, text=True)
    assert p.returncode == 2 and "log-every" in p.stderr and "one value" in p.stderr, p.stderr


def test_default_log_every_is_one_in_every_front_end(wmr, tmp_path):
    pb, trace, _ = run_batch(tmp_path, ["--duration", "0.05"])
    assert pb.returncode == 0, pb.stderr
    assert len(trace.read_text().splitlines()) == 1 + 50
    assert len(wmr.run("circle", "asmc", 0.05)["t"]) == 50


def test_caster_given_in_python_is_used(wmr):
    """Python used to drop a given caster position (caster_front=0.3 and 0 gave the same loads)."""
    a = wmr.run("circle", "asmc", 1, plant="friction", caster_front=0.3, caster_back=-0.2)
    b = wmr.run("circle", "asmc", 1, plant="friction", caster_front=0.45, caster_back=-0.2)
    assert a["min_normal_load"] != b["min_normal_load"]
    with pytest.raises(ValueError, match="not inside its support"):
        wmr.run("circle", "asmc", 1, plant="friction", caster_front=0)


def test_motors_unknown_is_said_by_every_front_end(wmr, tmp_path):
    """Issue 22's note: a robot without motor figures (Table 1), or Gazebo's placeholder (100 N m,
    100 rad/s), is never run silently: a warning, the final line, the summary's motors column, Python's key."""
    cases = [([], "unknown"), (["--motor-stall-torque", "100", "--motor-no-load-speed", "100"], "placeholder"),
             (["--motor-stall-torque", "20", "--motor-no-load-speed", "30"], "known")]
    for flags, want in cases:
        ps = subprocess.run([WMR_SIM, "--duration", "0.2", "-o", str(tmp_path / "m.csv"), *flags],
                            capture_output=True, text=True)
        assert ps.returncode == 0, ps.stderr
        last = ps.stderr.splitlines()[-1]
        assert (("motors unknown" in last) == (want != "known")), ps.stderr
        assert (("warning: motors unknown" in ps.stderr) == (want != "known")), ps.stderr
        pb, _, summary = run_batch(tmp_path, ["--duration", "0.2", *flags])
        assert pb.returncode == 0, pb.stderr
        with open(summary, newline="") as f:
            assert next(csv.DictReader(f))["motors"] == want
        kw = kwargs_of(["--duration", "0.2", *flags])
        r = wmr.run(**kw)
        assert r["motors"] == want
        assert any("motors unknown" in w for w in r["warnings"]) == (want != "known")


# Issue 26 A: every option of the table, walked: the same hostile values through wmr_sim, wmr_batch,
# a scenario TOML and wmr.run are accepted by all four or refused by all four (exit 2 / ValueError),
# and every refusal names the option.
HOSTILE = ["banana", "1e-320", "-1e300", "nan", ""]


def _toml_value(v):
    try:
        float(v)
        return v  # a TOML float literal (nan, 1e-320, -1e300)
    except ValueError:
        return '"' + v + '"'


def _python_value(v):
    try:
        return float(v)
    except ValueError:
        return v


def test_every_option_refused_alike(wmr, tmp_path):
    disagreements = []
    checked = 0
    for key, info in sorted(wmr.options().items()):
        flag = info["flag"]
        if flag in ("--duration",):  # huge values only make the run long: covered by REFUSED ("too long")
            continue
        for v in HOSTILE:
            sim = subprocess.run([WMR_SIM, "--dry-run", "--duration", "0.05", f"{flag}={v}"], capture_output=True,
                                 text=True)
            bat = subprocess.run([WMR_BATCH, "--dry-run", "--duration", "0.05", f"{flag}={v}"],
                                 capture_output=True, text=True)
            cfg = tmp_path / "s.toml"
            cfg.write_text(f"{flag[2:]} = {_toml_value(v)}\nduration = 0.05\n")
            tom = subprocess.run([WMR_SIM, "--dry-run", "--config", str(cfg)], capture_output=True, text=True)
            try:
                wmr.run(**{"duration": 0.05, "log_every": 50, key: _python_value(v)})
                py_refused, py_msg = False, ""
            except ValueError as e:
                py_refused, py_msg = True, str(e)
            refused = {"wmr_sim": sim.returncode == 2, "wmr_batch": bat.returncode == 2, "toml": tom.returncode == 2,
                       "python": py_refused}
            for name, p in (("wmr_sim", sim), ("wmr_batch", bat), ("toml", tom)):
                assert p.returncode in (0, 2, 3), (name, flag, v, p.returncode, p.stderr)
            if len(set(refused.values())) != 1:
                disagreements.append((flag, v, refused, sim.stderr.strip()[-200:], bat.stderr.strip()[-200:],
                                      tom.stderr.strip()[-200:], py_msg))
            elif refused["wmr_sim"]:
                for text in (sim.stderr, bat.stderr, tom.stderr, py_msg):
                    assert flag[2:] in text, (flag, v, text)
            checked += 1
    assert checked >= 300
    assert not disagreements, "\n".join(map(str, disagreements))
