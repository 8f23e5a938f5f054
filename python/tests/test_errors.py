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
