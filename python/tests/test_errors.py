"""Bad arguments: ValueError with the message wmr_sim gives for the same flags."""
import pytest

from conftest import TEST_DATA, sim_error

# (keyword arguments, the same as wmr_sim flags)
BAD = [
    ({"gain_k": -1}, ["--gain-k", "-1"]),
    ({"traj": "square"}, ["--traj", "square"]),
    ({"controller": "pid"}, ["--controller", "pid"]),
    ({"duration": 1e300}, ["--duration", "1e300"]),
    ({"duration": 0.0004}, ["--duration", "0.0004"]),
    ({"duration": float("nan")}, ["--duration", "nan"]),
    ({"tau_max": 0}, ["--tau-max", "0"]),
    ({"product_nodes": 3}, ["--product-nodes", "3"]),
    ({"log_every": 0}, ["--log-every", "0"]),
    ({"seed": -1}, ["--seed", "-1"]),
    ({"seed": 2 ** 64}, ["--seed", str(2 ** 64)]),
    ({"lambda": "x"}, ["--lambda", "x"]),
    ({"delay": 1.5}, ["--delay", "1.5"]),
    ({"duration": 0.004, "dt": 0.02}, ["--duration", "0.004", "--dt", "0.02"]),
    ({"robot": "/nonexistent/no-such-robot.urdf"}, ["--robot", "/nonexistent/no-such-robot.urdf"]),
    ({"robot": TEST_DATA + "/urdf/not_xml.urdf"}, ["--robot", TEST_DATA + "/urdf/not_xml.urdf"]),
    ({"traj": "file:/nonexistent/path.csv"}, ["--traj", "file:/nonexistent/path.csv"]),
]


@pytest.mark.parametrize("kwargs,flags", BAD, ids=[" ".join(b[1]) for b in BAD])
def test_value_error_with_the_cli_message(wmr, kwargs, flags):
    expected = sim_error(*flags)
    with pytest.raises(ValueError) as e:
        wmr.run(**kwargs)
    assert str(e.value) == expected


def test_unknown_keyword(wmr):
    with pytest.raises(ValueError, match="unknown option 'bogus'"):
        wmr.run(bogus=1)
    with pytest.raises(ValueError, match="unknown option"):
        wmr.run(**{"gain-k": 6})  # the keyword spelling is gain_k


def test_too_many_components(wmr):
    # On the command line CLI11 counts the arguments first ("At Most 2 required but
    # received 3"); here the option table does, as for a scenario file.
    with pytest.raises(ValueError, match=r"^--gain-k: takes 1 or 2 values, got 3$"):
        wmr.run(gain_k=(1, 2, 3))


def test_values_that_no_command_line_can_give(wmr):
    with pytest.raises(ValueError, match="--gain-k: expects a number"):
        wmr.run(gain_k=True)
    with pytest.raises(ValueError, match="--gain-k: expects a number"):
        wmr.run(gain_k=[object()])


# Issue 26 B: numbers in range but meaningless are refused as on the command line.
MEANINGLESS = [
    ({"gain_k": 1e-320}, ["--gain-k", "1e-320"]),
    ({"mhat_ratio": 1e-3}, ["--mhat-ratio", "0.001"]),
    ({"sigma": 5e-324}, ["--sigma", "5e-324"]),
]


@pytest.mark.parametrize("kwargs,flags", MEANINGLESS, ids=[" ".join(b[1]) for b in MEANINGLESS])
def test_meaningless_numbers_refused_alike(wmr, kwargs, flags):
    with pytest.raises(ValueError) as e:
        wmr.run(**kwargs)
    assert str(e.value) == sim_error(*flags)


def test_asmc_and_plant_refuse_through_the_same_table(wmr):
    with pytest.raises(ValueError, match=r"--mhat-ratio: must be in \[0.01, 100\], got -1"):
        wmr.Asmc(mhat_ratio=-1)
    with pytest.raises(ValueError, match="--gain-k: '1e-310' is subnormal"):
        wmr.Asmc(K=1e-310)
    with pytest.raises(ValueError, match="dt"):
        wmr.Plant(dt=1e300)
    # The option table's one refusal, as wmr_sim --dt gives it (no check of Python's own before it).
    for dt in (-1.0, 0.0, float("nan")):
        with pytest.raises(ValueError, match=r"^Plant: --dt: must be in \[1e-04, 0.05\], got "):
            wmr.Plant(dt=dt)
    # A parameter dict meets the bounds a URDF's parameters meet (urdf/physical_bounds.hpp).
    base = wmr.load_urdf(wmr.DEFAULT_ROBOT)
    for key, value, says in (("m_G", 1e-320, "m_G = 1e-320 kg, outside 0.001 to 1e+06 kg"),
                             ("I_G", 1e300, "I_G = 1e+300 kg m^2, outside"), ("r", 20.0, "r = 20 m, outside"),
                             ("a", -60.0, "a = -60 m, outside -50 to 50 m")):
        with pytest.raises(ValueError, match=says.replace("^", r"\^").replace("+", r"\+")):
            wmr.Plant(robot=dict(base, **{key: value}))
    with pytest.raises(ValueError, match="start-x"):
        wmr.Plant(start=[float("nan"), 0, 0])


def test_interrupt_with_other_threads_running(wmr):
    # Issue 26 E: Ctrl-C in one wmr.run while other threads run it raises
    # KeyboardInterrupt there, never SystemError ("returned a result with an
    # exception set"), and the other threads' runs finish normally.
    import signal
    import threading

    stop = threading.Event()
    errors = []

    def others():
        while not stop.is_set():
            try:
                wmr.run("line", "fl", 0.5)
            except BaseException as e:  # noqa: BLE001 -- any exception is the failure
                errors.append(e)

    workers = [threading.Thread(target=others) for _ in range(3)]
    for w in workers:
        w.start()
    try:
        for _ in range(12):
            threading.Timer(0.05, signal.raise_signal, (signal.SIGINT,)).start()
            with pytest.raises(KeyboardInterrupt):
                wmr.run("circle", "asmc", 600, log_every=1000)  # about 1 s: the signal comes mid-run
    finally:
        stop.set()
        for w in workers:
            w.join()
    assert not errors, errors


def test_locale_leaves_numbers_alone(wmr, tmp_path):
    # Issue 26 J: after setlocale to a decimal-comma locale the messages keep
    # their points (where such a locale is installed).
    import locale

    old = locale.setlocale(locale.LC_ALL)
    for name in ("de_DE.UTF-8", "fr_FR.UTF-8", "C.UTF-8"):
        try:
            locale.setlocale(locale.LC_ALL, name)
            break
        except locale.Error:
            continue
    try:
        with pytest.raises(ValueError) as e:
            wmr.run(gain_k=0.5e-320)
        assert "2.2e-308" in str(e.value)
    finally:
        locale.setlocale(locale.LC_ALL, old)


def test_path_file_read_again_when_rewritten(wmr, tmp_path):
    # Issue 26 J: the path cache keeps a file only while it is the same file.
    p = tmp_path / "p.csv"
    p.write_text("t,x,y\n0,0,0\n1,0.5,0\n2,1,0\n3,1.5,0\n4,2,0\n")
    a = wmr.run(traj=f"file:{p}", duration=2)
    p.write_text("t,x,y\n0,0,0\n1,0,0.5\n2,0,1\n3,0,1.5\n4,0,2\n5,0,2.5\n")
    b = wmr.run(traj=f"file:{p}", duration=2)
    assert abs(a["y_D"][-1]) < 1e-9 and b["y_D"][-1] > 0.5


def test_missing_numpy_is_named(wmr):
    # Issue 25: without numpy the import says so (pybind11 alone says "initialization failed").
    import os
    import subprocess
    import sys

    module_dir = os.path.dirname(wmr.__file__)
    p = subprocess.run([sys.executable, "-S", "-c", f"import sys; sys.path.insert(0, {module_dir!r}); import wmr"],
                       capture_output=True, text=True)
    assert p.returncode != 0
    assert "wmr needs numpy" in p.stderr and "python3-numpy" in p.stderr, p.stderr
    assert wmr.__version__.count(".") == 2
