import numpy as np
import shapely
from hypothesis import given
from hypothesis import strategies as st

from pathviz.geometry.discs import cover_polygon

points = st.lists(st.tuples(st.floats(-5, 5), st.floats(-3, 3)), min_size=3, max_size=12)


@given(points)
def test_discs_cover_the_polygon_and_the_inner_disc_lies_inside(pts):
    hull = shapely.MultiPoint(pts).convex_hull
    if hull.geom_type != "Polygon" or hull.area < 1e-3:
        return
    poly = np.asarray(hull.exterior.coords)[:-1]
    c = cover_polygon(poly)
    rng = np.random.default_rng(0)
    xmin, ymin, xmax, ymax = hull.bounds
    sample = rng.uniform([xmin, ymin], [xmax, ymax], (400, 2))
    inside = sample[shapely.contains_xy(hull, sample[:, 0], sample[:, 1])]
    inside = np.vstack([inside, poly])
    d = np.hypot(inside[:, None, 0] - c.centres[None, :, 0],
                 inside[:, None, 1] - c.centres[None, :, 1])
    assert np.all(d.min(axis=1) <= c.radius + 1e-9)
    if c.inner_radius > 0:
        disc = shapely.Point(*c.inner_centre).buffer(c.inner_radius * (1 - 1e-9))
        assert hull.buffer(1e-9).contains(disc)


def test_car_cover_is_much_tighter_than_the_circumscribed_circle():
    car = np.array([[-0.8, -0.9], [3.2, -0.9], [3.2, 0.9], [-0.8, 0.9]])
    c = cover_polygon(car)
    assert c.radius < 0.4 * np.max(np.hypot(*car.T))
    assert c.inner_radius == 0.9


@given(st.integers(3, 12).flatmap(lambda n: st.tuples(
    st.lists(st.floats(0.2, 2 * np.pi / n), min_size=n, max_size=n),
    st.lists(st.floats(0.2, 3.0), min_size=n, max_size=n))))
def test_discs_cover_a_non_convex_footprint_edge_by_edge(star):
    steps, radii = star
    ang = np.cumsum(steps)
    poly = np.column_stack((np.array(radii) * np.cos(ang) + 1.0, np.array(radii) * np.sin(ang)))
    shape = shapely.Polygon(poly)
    if not shape.is_valid:
        return
    c = cover_polygon(poly)
    t = np.linspace(0, 1, 50)[:, None, None]
    edges = (poly[None] * (1 - t) + np.roll(poly, -1, axis=0)[None] * t).reshape(-1, 2)
    xmin, ymin, xmax, ymax = shape.bounds
    sample = np.random.default_rng(0).uniform([xmin, ymin], [xmax, ymax], (400, 2))
    pts = np.vstack([edges, sample[shapely.contains_xy(shape, sample[:, 0], sample[:, 1])]])
    d = np.hypot(pts[:, None, 0] - c.centres[None, :, 0], pts[:, None, 1] - c.centres[None, :, 1])
    assert np.all(d.min(axis=1) <= c.radius + 1e-9)
    if c.inner_radius > 0:
        disc = shapely.Point(*c.inner_centre).buffer(c.inner_radius * (1 - 1e-9))
        assert shape.buffer(1e-9).contains(disc)
