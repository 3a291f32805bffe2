"""Tile coding with Sutton's asymmetric offsets.

Sutton & Barto (2018), section 9.5.4: a tile coder lays ``n_tilings`` grids over
the (normalised) input space, each shifted by a fraction of a tile.  Uniform
offsets line all tilings up along the diagonal; asymmetric offsets shift tiling
``t`` by ``t · (2i + 1) / n_tilings`` of a tile in dimension ``i`` (the
displacement vector (1, 3, 5, 7, ...)), which generalises more evenly.

Here the shift is taken modulo one tile, so every tiling needs
``tiles_per_dim + 1`` tiles per dimension to cover [0, 1] and the feature
indices are dense and collision-free::

    index = t · (tiles_per_dim + 1)^d + Σ_i c_i · (tiles_per_dim + 1)^i,
    c_i = ⌊ x_i · tiles_per_dim + offset[t, i] ⌋,   offset[t, i] = ((t · (2i + 1)) mod n) / n.

The paper (section 5.1) uses 16 tilings of 10 × 10 × 10 × 10 for Cart Pole.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
from numba import njit

from .validation import check_array, check_int


class TileCoder(NamedTuple):
    """Everything :func:`active_tiles` needs, as arrays a numba kernel can take.

    Build one with :func:`make_tile_coder`; inputs are already normalised to [0, 1].
    """

    n_tilings: int
    tiles_per_dim: int
    offsets: np.ndarray  # (n_tilings, n_dims), in units of one tile, in [0, 1)
    strides: np.ndarray  # (n_dims,) int64, (tiles_per_dim + 1) ** i
    tiles_per_tiling: int

    @property
    def n_dims(self) -> int:
        """The number of state variables the coder tiles."""
        return self.offsets.shape[1]

    @property
    def n_features(self) -> int:
        """Number of distinct binary features (all tilings)."""
        return self.n_tilings * self.tiles_per_tiling


def asymmetric_offsets(n_tilings: int, n_dims: int) -> np.ndarray:
    """offset[t, i] = ((t · (2i + 1)) mod n_tilings) / n_tilings, in units of one tile."""
    t = np.arange(n_tilings)[:, None]
    i = np.arange(n_dims)[None, :]
    return ((t * (2 * i + 1)) % n_tilings) / n_tilings


def make_tile_coder(n_dims: int, n_tilings: int = 16, tiles_per_dim: int = 10) -> TileCoder:
    """A tile coder over [0, 1]^n_dims.

    Parameters
    ----------
    n_dims:
        Dimension of the (normalised) input.
    n_tilings:
        Number of overlapping tilings; exactly this many features are active per input.
    tiles_per_dim:
        Tiles per dimension of one unshifted tiling (tile width 1 / tiles_per_dim).

    Examples
    --------
    >>> coder = make_tile_coder(4)
    >>> coder.n_features
    234256
    >>> active_tiles(coder, np.array([0.5, 0.5, 0.5, 0.5])).shape
    (16,)
    """
    n_dims = check_int("n_dims", n_dims, 1)
    n_tilings = check_int("n_tilings", n_tilings, 1)
    tiles_per_dim = check_int("tiles_per_dim", tiles_per_dim, 1)
    side = tiles_per_dim + 1
    return TileCoder(
        n_tilings=n_tilings,
        tiles_per_dim=tiles_per_dim,
        offsets=asymmetric_offsets(n_tilings, n_dims),
        strides=side ** np.arange(n_dims, dtype=np.int64),
        tiles_per_tiling=side**n_dims,
    )


@njit(cache=True, inline="always")
def active_tiles_into(coder: TileCoder, x: np.ndarray, out: np.ndarray) -> None:
    """Write the ``n_tilings`` active feature indices of input ``x`` (in [0, 1]^d) into ``out``.

    Inputs outside [0, 1] are clipped, so the edge tiles absorb everything beyond the bounds.
    """
    for t in range(coder.n_tilings):
        out[t] = t * coder.tiles_per_tiling
    for i in range(x.shape[0]):  # dimension by dimension: x_i is clipped and scaled once for all tilings
        scaled = min(max(x[i], 0.0), 1.0) * coder.tiles_per_dim
        for t in range(coder.n_tilings):
            out[t] += int(scaled + coder.offsets[t, i]) * coder.strides[i]  # int() is floor for values >= 0


def active_tiles(coder: TileCoder, x) -> np.ndarray:
    """The active feature indices of one normalised input (a Python convenience)."""
    x = check_array("x", x, shape=(coder.n_dims,), hint="pass one normalised state, e.g. domain.normalise(obs)")
    out = np.empty(coder.n_tilings, dtype=np.int64)
    active_tiles_into(coder, x, out)
    return out
