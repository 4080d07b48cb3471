# SPDX-License-Identifier: GPL-3.0-or-later
"""ik and fk from Python: the command line's keys and numbers, arrays as NumPy."""
import numpy as np
import pytest

import posturelab


def as_plain(value):
    """NumPy arrays as lists, recursively, to compare with the CLI's JSON."""
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, dict):
        return {k: as_plain(v) for k, v in value.items()}
    return value


@pytest.mark.parametrize("branch", ["+", "-"])
@pytest.mark.parametrize("exact_tip", [False, True])
def test_ik_equals_the_cli(cli_json, branch, exact_tip):
    args = ["ik", "--links", 10, "--link-length", 0.08, "--x", 0.45, "--y", -0.3, "--alpha0", 0.2, "--branch", branch]
    if exact_tip:
        args.append("--exact-tip")
    expected = cli_json(*args)
    result = posturelab.ik(10, 0.08, 0.45, -0.3, 0.2, branch=branch, exact_tip=exact_tip)
    assert set(result) == set(expected)
    assert as_plain(result) == expected
    assert isinstance(result["q"], np.ndarray) and result["q"].shape == (10,)
    assert isinstance(result["tip"], np.ndarray) and result["tip"].shape == (2,)


def test_exact_tip_puts_the_discrete_tip_on_the_target():
    result = posturelab.ik(7, 0.1, 0.3, 0.35, 0.8, exact_tip=True)
    assert np.allclose(result["tip"], [0.3, 0.35], atol=1e-10)


def test_fk_equals_the_cli(cli_json):
    expected = cli_json("fk", "--links", 12, "--link-length", 0.05, "--posture", 0.6, -0.3, 0.5)
    result = posturelab.fk(12, 0.05, (0.6, -0.3, 0.5))
    assert as_plain(result) == expected
    assert result["joints"].shape == (13, 2)
    assert np.array_equal(result["joints"][-1], result["tip"])


def test_fk_of_ik_reaches_the_tip():
    # exact_tip: the posture whose n-link tip (not the serpenoid curve's end) is the target
    solution = posturelab.ik(10, 0.08, 0.5, 0.2, 0.1, exact_tip=True)
    again = posturelab.fk(10, 0.08, np.array([solution["a1"], solution["a2"], solution["alpha0"]]))
    assert np.array_equal(again["q"], solution["q"])
    assert np.array_equal(again["tip"], solution["tip"])
    assert np.linalg.norm(again["tip"] - np.array([0.5, 0.2])) < 1e-9
    assert solution["tip_error"] < 1e-9
    # the closed form (eq. 5, 6) puts the curve's end at the target; the links' tip is near it
    closed = posturelab.ik(10, 0.08, 0.5, 0.2, 0.1)
    curve = posturelab.fk(10, 0.08, np.array([closed["a1"], closed["a2"], closed["alpha0"]]))
    assert np.linalg.norm(curve["curve_end"] - np.array([0.5, 0.2])) < 1e-12
    assert 0 < np.linalg.norm(curve["tip"] - np.array([0.5, 0.2])) < 0.05


def test_unreachable_targets_and_bad_arms_are_value_errors(cli):
    with pytest.raises(ValueError) as refused:
        posturelab.ik(10, 0.08, 2.0, 0.0, 0.0)
    done = cli("ik", "--links", 10, "--link-length", 0.08, "--x", 2.0, "--y", 0.0, "--alpha0", 0.0)
    assert done.returncode == 1
    assert str(refused.value) in done.stderr
    with pytest.raises(ValueError, match="links"):
        posturelab.fk(0, 0.08, (0, 0, 0))
    with pytest.raises(ValueError, match="link_length"):
        posturelab.fk(3, -1.0, (0, 0, 0))
    with pytest.raises(ValueError, match="branch"):
        posturelab.ik(10, 0.08, 0.4, 0.0, 0.0, branch="x")
