"""Profiles from CSV files, and every error case with its message."""

import math

import numpy as np
import pytest

from mdsel.exceptions import ProfileError
from mdsel.load.csvprofile import read_csv_profile

GOOD = """# a comment line
t_s,omega_l_rad_s,omega_l_dot_rad_s2,L_Nm
0.0,0.0,1.0,2.0
0.5,0.5,1.0,2.0

1.0,0.0,-1.0,-2.0
"""


def write(tmp_path, text, name="p.csv"):
    path = tmp_path / name
    path.write_text(text) if isinstance(text, str) else path.write_bytes(text)
    return path


def test_reads_a_good_file(tmp_path):
    p = read_csv_profile(write(tmp_path, GOOD))
    np.testing.assert_array_equal(p.t, [0, 0.5, 1])
    np.testing.assert_array_equal(p.L, [2, 2, -2])
    np.testing.assert_array_equal(p.omega_l_dot, [1, 1, -1])
    assert p.name == "p" and "differentiated" not in p.source


def test_rpm_time_shift_and_differentiation(tmp_path):
    t = np.linspace(2.0, 3.0, 201)
    n = 100 * np.sin(2 * np.pi * (t - 2.0))
    rows = "\n".join(f"{a:.17g},{b:.17g},1.5" for a, b in zip(t, n, strict=True))
    p = read_csv_profile(write(tmp_path, "t_s,n_l_rpm,L_Nm\n" + rows), name="ax")
    assert p.t[0] == 0 and p.t_c == pytest.approx(1.0)
    assert "shifted by -2 s" in p.source and "differentiated" in p.source and "rpm" in p.source
    w = 100 * math.pi / 30 * 2 * np.pi * np.cos(2 * np.pi * p.t)
    np.testing.assert_allclose(p.omega_l_dot, w, atol=2e-3 * np.abs(w).max())
    assert p.omega_l.max() == pytest.approx(100 * math.pi / 30, rel=1e-3)
    assert p.name == "ax"


def test_non_periodic_allowed_when_asked(tmp_path):
    path = write(tmp_path, "t_s,omega_l_rad_s,L_Nm\n0,0,1\n1,5,1\n")
    with pytest.raises(ProfileError, match=r"line 3: not periodic"):
        read_csv_profile(path)
    p = read_csv_profile(path, periodic=False)
    np.testing.assert_allclose(p.omega_l_dot, [5, 5])


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("", r"empty file"),
        ("# only a comment\n\n", r"empty file"),
        ("t_s,omega_l_rad_s,L_Nm\n", r"at least two data rows, found 0"),
        ("t_s,omega_l_rad_s,L_Nm\n0,0,0\n", r"at least two data rows, found 1"),
        ("omega_l_rad_s,L_Nm\n0,0\n1,0\n", r"missing column 't_s'"),
        ("t_s,omega_l_rad_s\n0,0\n1,0\n", r"missing column 'L_Nm'"),
        ("t_s,L_Nm\n0,0\n1,0\n", r"missing column 'omega_l_rad_s' \(or 'n_l_rpm'\)"),
        ("t_s,omega_l_rad_s,n_l_rpm,L_Nm\n0,0,0,0\n1,0,0,0\n", r"not both"),
        (
            "t_s,omega_l_rad_s,omega_l_dot_rads2,L_Nm\n",
            r"line 1: unknown column 'omega_l_dot_rads2'; "
            r"did you mean 'omega_l_dot_rad_s2'\?",
        ),
        ("t_s,t_s,omega_l_rad_s,L_Nm\n", r"line 1: column 't_s' appears twice"),
        (
            "t_s,omega_l_rad_s,L_Nm\n0,0,0\n1,abc,0\n",
            r"line 3, column 'omega_l_rad_s': 'abc' is not",
        ),
        ("t_s,omega_l_rad_s,L_Nm\n0,0,0\n1,,0\n", r"line 3, column 'omega_l_rad_s': empty cell"),
        ("t_s,omega_l_rad_s,L_Nm\n0,0,0\n1,0,nan\n", r"line 3, column 'L_Nm': NaN"),
        ("t_s,omega_l_rad_s,L_Nm\n0,0,0\n1,0,inf\n", r"line 3, column 'L_Nm': 'inf' is not finite"),
        ("t_s,omega_l_rad_s,L_Nm\n0,0,0\n1,0\n", r"line 3: 2 cells, the header has 3"),
        (
            "t_s,omega_l_rad_s,L_Nm\n0,0,0\n1,0,0\n1,0,0\n",
            r"line 4, column 't_s': time 1 s is not "
            r"after 1 s \(line 3\)",
        ),
        ("t_s,omega_l_rad_s,L_Nm\n0,1,0\n# c\n2,0,0\n1,1,0\n", r"line 5, column 't_s': time 1 s"),
        ("t_s,omega_l_rad_s,L_Nm\n0,1,0\n1,2,0\n2,1.01,0\n", r"line 4: not periodic"),
    ],
)
def test_errors_name_file_line_and_column(tmp_path, text, message):
    path = write(tmp_path, text)
    with pytest.raises(ProfileError, match=message) as e:
        read_csv_profile(path)
    assert str(e.value).startswith(str(path) + ": ")
    assert e.value.exit_code == 5


def test_file_errors(tmp_path):
    with pytest.raises(ProfileError, match=r"missing\.csv: file not found"):
        read_csv_profile(tmp_path / "missing.csv")
    with pytest.raises(ProfileError, match="not a file"):
        read_csv_profile(tmp_path)
    with pytest.raises(ProfileError, match=r"not a text file \(binary content\)"):
        read_csv_profile(write(tmp_path, b"\x89PNG\r\n\x1a\n\x00\x00\x00\rIHDR"))
    with pytest.raises(ProfileError, match="not UTF-8 text"):
        read_csv_profile(write(tmp_path, b"t_s,L_Nm\n\xff\xfe1,2\n"))


def test_periodic_tolerance_is_relative(tmp_path):
    path = write(tmp_path, "t_s,omega_l_rad_s,L_Nm\n0,1,0\n1,100,0\n2,1.05,0\n")
    read_csv_profile(path)  # 0.05 <= 1e-3 * 100
    with pytest.raises(ProfileError, match="not periodic"):
        read_csv_profile(path, periodic_tol=1e-4)
