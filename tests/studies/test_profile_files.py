"""Profile files (issue 24): ``nan``/``inf`` and text between the points are refused with the
file and the line; header and comment lines are skipped; hostile geometry in a file is refused
by :func:`studies.profile_files.load_profile` with the parameter file and key."""

from __future__ import annotations

import pytest

from contact.profiles import ProfileError
from studies.parameters import ParameterError
from studies.profile_files import PROFILE_DIR, load_profile, read_points

S1002 = PROFILE_DIR / "MBench_S1002_v3.prw"


def edited_points(source, target, edit):
    """Copy a SIMPACK profile file with each point line ``y z`` replaced by ``edit(k, y, z)``
    (k counts the points from 0; ``None`` keeps the line)."""
    out, inside, k = [], False, 0
    for line in source.read_text().splitlines():
        if "point.begin" in line:
            inside = True
        elif "point.end" in line:
            inside = False
        else:
            cols = line.split("!")[0].split()
            if inside and len(cols) >= 2:
                new = edit(k, float(cols[0]), float(cols[1]))
                k += 1
                if new is not None:
                    line = f"{new[0]}\t{new[1]}"
        out.append(line)
    target.write_text("\n".join(out) + "\n")
    return target


@pytest.mark.parametrize("column", [0, 1])
def test_nan_in_either_column_is_refused_with_the_line(tmp_path, column):
    """A point line ``nan z`` used to be skipped as a header (it does not start with a
    digit); ``y nan`` was refused without a line. Both: file and line number."""
    def edit(k, y, z):
        if k != 5:
            return None
        return ("nan", z) if column == 0 else (y, "nan")
    path = edited_points(S1002, tmp_path / "nan.prw", edit)
    line = next(i for i, t in enumerate(path.read_text().splitlines(), 1) if "nan" in t)
    with pytest.raises(ProfileError, match=rf"^nan.prw: line {line}: expected two finite "
                                           "numbers y z"):
        read_points(path)
    with pytest.raises(ParameterError) as err:
        load_profile(str(path), kind="wheel", label="v.yaml", key="wheelset.profile")
    assert str(err.value).startswith(f"v.yaml: wheelset.profile: nan.prw: line {line}: ")
    assert err.value.file == "v.yaml" and err.value.key == "wheelset.profile"


@pytest.mark.parametrize("word", ["inf", "-Infinity", "NaN"])
def test_csv_non_finite_words_are_refused(tmp_path, word):
    path = tmp_path / "w.csv"
    path.write_text(f"y,z\n-60,1\n{word},2\n0,0\n30,-1\n")
    with pytest.raises(ProfileError, match="w.csv: line 3: expected two finite numbers"):
        read_points(path)


def test_headers_and_comments_are_skipped_text_between_points_refused(tmp_path):
    path = tmp_path / "w.csv"
    path.write_text("# a wheel\ny_mm; z_mm\n\n-60;1\n-30;2  # comment\n0;0\n30;-1\n")
    y, z, header = read_points(path)
    assert list(y) == [-60, -30, 0, 30] and list(z) == [1, 2, 0, -1] and header == {}
    path.write_text("y z\n-60 1\n-30 2\nsecond profile\n0 0\n30 -1\n")
    with pytest.raises(ProfileError, match="w.csv: line 4: expected two numbers y z between "
                                           "the points, got 'second profile'"):
        read_points(path)
    # the shipped SIMPACK files keep reading (their comment lines inside the point block)
    assert len(read_points(S1002)[0]) == 399


def test_load_profile_refuses_a_wheel_1000_times_too_large(tmp_path):
    path = edited_points(S1002, tmp_path / "big.prw", lambda k, y, z: (y * 1e3, z * 1e3))
    with pytest.raises(ParameterError) as err:
        load_profile(str(path), kind="wheel", label="v.yaml", key="wheelset.profile")
    message = str(err.value)
    assert message.startswith("v.yaml: wheelset.profile: big.prw: wheel profile width 129.6 m")
    assert "expected 0.05-0.3 m" in message and "1000 times too large" in message
