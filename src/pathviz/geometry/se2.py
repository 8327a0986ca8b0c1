"""Rigid motions of the plane: place body-frame points at poses, in batches."""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

__all__ = ["transform_points", "circumscribed_radius"]


def transform_points(poses: NDArray[np.float64], points: NDArray[np.float64]
                     ) -> NDArray[np.float64]:
    """Place body-frame ``points`` (M, 2) at each of ``poses`` (N, >=3: x, y, theta, ...).

    Returns world coordinates of shape (N, M, 2).

    Examples
    --------
    >>> transform_points(np.array([[1.0, 2.0, np.pi / 2]]), np.array([[1.0, 0.0]])).round(12)
    array([[[1., 3.]]])
    """
    poses = np.atleast_2d(poses)
    c = np.cos(poses[:, 2])[:, None]
    s = np.sin(poses[:, 2])[:, None]
    px, py = points[:, 0][None, :], points[:, 1][None, :]
    out = np.empty((poses.shape[0], points.shape[0], 2))
    out[:, :, 0] = poses[:, 0:1] + c * px - s * py
    out[:, :, 1] = poses[:, 1:2] + s * px + c * py
    return out


def circumscribed_radius(points: NDArray[np.float64]) -> float:
    """Largest distance of a body-frame point from the reference point (the origin), metres.

    Examples
    --------
    >>> circumscribed_radius(np.array([[3.0, 4.0], [-1.0, 0.0]]))
    5.0
    """
    return float(np.max(np.hypot(points[:, 0], points[:, 1])))

