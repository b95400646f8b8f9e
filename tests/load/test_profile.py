"""Profile (mdsel/load/profile.py) validates what the API gives it and copies it (issue 23):
real, finite samples, t from 0, increasing, J_l >= 0, arrays that the caller cannot change
afterwards; and the one sample budget of a case (sample_budget, claim_samples)."""

import numpy as np
import pytest

from mdsel.exceptions import InputError, ProfileError
from mdsel.load.profile import (
    MAX_SAMPLES,
    Profile,
    TooManySamples,
    claim_samples,
    sample_budget,
)

T = np.array([0.0, 0.5, 1.0])


def make(**kw):
    args = {"t": T, "omega_l": [0.0, 1.0, 0.0], "omega_l_dot": [2.0, 0.0, -2.0],
            "L": [1.0, 1.0, 1.0], "name": "p"} | kw  # fmt: skip
    return Profile(**args)


@pytest.mark.parametrize(
    ("kw", "why"),
    [
        ({"J_l": -1.0}, "J_l = -1.0 kg m^2 must be finite and >= 0"),
        ({"J_l": float("nan")}, "must be finite and >= 0"),
        ({"J_l": float("inf")}, "must be finite and >= 0"),
        ({"J_l": "2"}, "J_l must be a number"),
        ({"J_l": True}, "J_l must be a number"),
        ({"t": [0.1, 0.5, 1.0]}, "time must start at 0 s, got t[0] = 0.1 s"),
        ({"t": [0.0, 1.0, 0.5]}, "time is not increasing"),
        ({"L": [1.0, np.nan, 1.0]}, "L is not finite at sample 1"),
        ({"L": [1.0, np.inf, 1.0]}, "L is not finite at sample 1"),
        ({"L": [1 + 1j, 1.0, 1.0]}, "L has complex samples"),
        ({"L": ["a", "b", "c"]}, "L must be an array of real numbers"),
        ({"L": [1.0, [2.0], 3.0]}, "L is not an array of numbers"),
        ({"omega_l": None}, "omega_l must be an array of real numbers"),
        ({"name": 5}, "name and source must be text"),
    ],
)
def test_bad_profiles_are_profile_errors(kw, why):
    with pytest.raises(ProfileError, match=None) as exc:
        make(**kw)
    assert isinstance(exc.value, InputError)
    assert why in str(exc.value)


def test_a_complex_array_with_zero_imaginary_part_is_real():
    p = make(L=np.array([1.0, 2.0, 3.0], dtype=complex))
    assert p.L.dtype == float and p.L.tolist() == [1.0, 2.0, 3.0]


def test_arrays_are_copied_and_read_only():
    L = np.array([1.0, 1.0, 1.0])
    p = make(L=L, J_l=0.5)
    before = p.L_rms
    L[:] = 100.0  # the caller changes its array afterwards
    assert p.L.tolist() == [1.0, 1.0, 1.0] and make(L=[1.0] * 3).L_rms == before
    with pytest.raises(ValueError, match="read-only"):
        p.L[0] = 5.0
    assert p.J_l == 0.5


def test_no_inertia_is_none_and_zero_is_allowed():
    assert make().J_l is None
    assert make(J_l=0).J_l == 0.0


def test_one_budget_over_several_loads():
    with sample_budget():
        claim_samples(600_000)
        with sample_budget():  # nested: the same budget
            claim_samples(300_000)
            with pytest.raises(TooManySamples, match="after 900,000 in the loads before it"):
                claim_samples(100_001)
    claim_samples(MAX_SAMPLES)  # without a budget: one load at a time
    with pytest.raises(TooManySamples, match="the limit is 1,000,000"):
        claim_samples(MAX_SAMPLES + 1)
