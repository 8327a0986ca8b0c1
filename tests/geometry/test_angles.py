import math

import numpy as np
from hypothesis import given
from hypothesis import strategies as st

from pathviz.geometry.angles import angle_diff, wrap_to_pi

angles = st.floats(-1e4, 1e4, allow_nan=False)


@given(angles)
def test_wrap_is_in_range_and_congruent(a):
    w = float(wrap_to_pi(a))
    assert -math.pi <= w < math.pi
    assert math.isclose(math.cos(w), math.cos(a), abs_tol=1e-9)
    assert math.isclose(math.sin(w), math.sin(a), abs_tol=1e-9)


@given(angles, angles)
def test_angle_diff_is_the_short_rotation(a, b):
    d = float(angle_diff(a, b))
    assert abs(d) <= math.pi
    assert math.isclose(math.cos(b + d), math.cos(a), abs_tol=1e-8)
    assert math.isclose(math.sin(b + d), math.sin(a), abs_tol=1e-8)


def test_wrap_vectorised_keeps_shape():
    assert wrap_to_pi(np.zeros((3, 2))).shape == (3, 2)
