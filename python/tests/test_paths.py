"""Paths as data (issue 24): a numpy array or a dict of columns runs as the same path file would,
bit for bit, under the same rules (src/wmr/tools/path_file.hpp, waypoints.hpp)."""
import numpy as np
import pytest

SQUARE = np.array([[0, 0], [4, 0], [4, 4], [0, 4], [0, 0]], dtype=float)


def write_csv(path, header, rows):
    with open(path, "w") as f:
        f.write(",".join(header) + "\n")
        for r in rows:
            f.write(",".join("" if (isinstance(x, float) and np.isnan(x)) else repr(float(x)) for x in r) + "\n")


def same_run(a, b):
    for k in ("t", "x_D", "y_D", "x_M", "y_M", "tau_R", "tau_L"):
        assert np.array_equal(a[k], b[k]), k


def test_waypoint_array_equals_its_csv(wmr, tmp_path):
    p = tmp_path / "square.csv"
    write_csv(p, ["x", "y"], SQUARE)
    from_file = wmr.run(traj=f"file:{p}", duration=40, log_every=10)
    from_array = wmr.run(traj=SQUARE, duration=40, log_every=10)
    same_run(from_file, from_array)
    assert from_array["outcome"] == "ok"
    # Closed: the target ends where it began, at rest.
    assert abs(from_array["x_D"][-1]) < 1e-9 and abs(from_array["y_D"][-1]) < 1e-9


def test_sample_array_and_dict_equal_their_csv(wmr, tmp_path):
    t = np.linspace(0, 10, 41)
    samples = np.c_[t, 0.3 * t, np.sin(t / 3)]
    p = tmp_path / "samples.csv"
    write_csv(p, ["t", "x", "y"], samples)
    from_file = wmr.run(traj=f"file:{p}", duration=12, log_every=10)
    same_run(from_file, wmr.run(traj=samples, duration=12, log_every=10))
    same_run(from_file, wmr.run(traj={"t": t, "x": 0.3 * t, "y": np.sin(t / 3)}, duration=12, log_every=10))


def test_speed_column_from_a_dict(wmr, tmp_path):
    cols = {"x": [0.0, 5.0, 10.0], "y": [0.0, 0.0, 0.0], "speed": [np.nan, 0.1, np.nan]}
    p = tmp_path / "speed.csv"
    write_csv(p, ["x", "y", "speed"], zip(cols["x"], cols["y"], cols["speed"]))
    same_run(wmr.run(traj=f"file:{p}", duration=60, log_every=10), wmr.run(traj=cols, duration=60, log_every=10))


def test_heading_column_from_a_dict(wmr, tmp_path):
    cols = {"x": [0.0, 2.0, 3.0], "y": [0.0, 0.0, 2.0], "heading": [0.0, 0.5, np.nan]}
    p = tmp_path / "heading.csv"
    write_csv(p, ["x", "y", "heading"], zip(cols["x"], cols["y"], cols["heading"]))
    from_file = wmr.run(traj=f"file:{p}", duration=20, log_every=10)
    same_run(from_file, wmr.run(traj=cols, duration=20, log_every=10))
    # The target crosses (2, 0) at 0.5 rad (without the heading, the spline's own direction there).
    k = int(np.argmin(np.hypot(from_file["x_D"] - 2, from_file["y_D"])))
    assert abs(np.arctan2(from_file["y_D"][k + 1] - from_file["y_D"][k - 1],
                          from_file["x_D"][k + 1] - from_file["x_D"][k - 1]) - 0.5) < 0.03
    with pytest.raises(ValueError, match="heading 3 rad points back"):
        wmr.run(traj={"x": [0.0, 1.0], "y": [0.0, 0.0], "heading": [np.nan, 3.0]}, duration=1)


def test_path_limits_change_the_timing(wmr):
    slow = wmr.run(traj=SQUARE, duration=60, log_every=10, path_speed=0.3)
    fast = wmr.run(traj=SQUARE, duration=60, log_every=10, path_speed=0.8)
    def arrival(r):
        moving = np.nonzero(np.hypot(np.diff(r["x_D"]), np.diff(r["y_D"])) > 0)[0]
        return r["t"][moving[-1] + 1]
    assert arrival(fast) < arrival(slow)


BAD = [
    (np.array([[0, 0], [1, 0], [1, 0]]), "traj row 2: the same point as the waypoint before it"),
    (np.array([[0, 0], [0, np.nan]]), "traj row 1: y 'nan' is not a finite number"),
    (np.array([[0, 0], [2, 0], [0, 0.001]]), "traj row 2: the path turns back by 180 degrees"),
    (np.array([[0, 0]]), "1 waypoint, too few"),
    (np.array([[0, 0, 0], [1e-300, 0, 0], [1, 1, 1], [2, 2, 2]]), "traj row 1: t = 1e-300 is"),
    (np.zeros((3, 4)), "an array must be N x 2"),
    ({"x": [0, 1], "q": [1, 2]}, "unknown column 'q'"),
    ({"x": [0, 1], "y": [0]}, "different lengths"),
    ({"x": [0, 1], "y": [0, 1], "speed": [1, 60]}, "traj row 1: speed 60 must be positive and at most 50"),
]


@pytest.mark.parametrize("traj,message", BAD, ids=[b[1][:40] for b in BAD])
def test_bad_arrays_name_the_row(wmr, traj, message):
    with pytest.raises(ValueError, match=message.replace("(", r"\(").replace(")", r"\)")):
        wmr.run(traj=traj, duration=1)
