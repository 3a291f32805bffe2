"""The tile coder: Sutton's asymmetric offsets, dense indices, clipping, generalisation."""

import numpy as np
import pytest

from rlfd_teach.tiles import active_tiles, asymmetric_offsets, make_tile_coder


def test_offsets_follow_the_displacement_vector_1_3_5_7():
    offsets = asymmetric_offsets(16, 4)
    for t in range(16):
        for i in range(4):
            assert offsets[t, i] == ((t * (2 * i + 1)) % 16) / 16
    # tiling 1 is shifted by 1/16, 3/16, 5/16, 7/16 of a tile in x, ẋ, θ, θ̇
    np.testing.assert_array_equal(offsets[1], [1 / 16, 3 / 16, 5 / 16, 7 / 16])
    # every tiling has a different offset in every dimension (odd displacements are coprime with 16)
    for i in range(4):
        assert len(set(offsets[:, i])) == 16


def test_paper_tile_coder_size():
    coder = make_tile_coder(4)
    assert coder.n_tilings == 16 and coder.tiles_per_dim == 10
    assert coder.n_features == 16 * 11**4  # 10 tiles + 1 to cover the shift, per dimension


def test_exactly_one_active_tile_per_tiling_and_indices_dense():
    coder = make_tile_coder(4)
    rng = np.random.default_rng(0)
    seen = set()
    for x in rng.random((2000, 4)):
        tiles = active_tiles(coder, x)
        assert tiles.shape == (16,)
        # tile t lies in block t of the index space: one per tiling, no collisions across tilings
        np.testing.assert_array_equal(tiles // coder.tiles_per_tiling, np.arange(16))
        assert tiles.min() >= 0 and tiles.max() < coder.n_features
        seen.update(tiles.tolist())
    assert len(seen) > 10_000  # many distinct features are used: no hashing collapse


def test_inputs_are_clipped_to_the_bounds():
    coder = make_tile_coder(4)
    np.testing.assert_array_equal(active_tiles(coder, [-3.0, -0.1, 0.0, 0.0]),
                                  active_tiles(coder, [0.0, 0.0, 0.0, 0.0]))
    np.testing.assert_array_equal(active_tiles(coder, [7.0, 1.2, 1.0, 1.0]), active_tiles(coder, [1.0, 1.0, 1.0, 1.0]))


@pytest.mark.parametrize("fraction", [0.0, 0.25, 0.5, 0.75, 1.0])
def test_shared_tiles_fall_linearly_with_distance(fraction):
    """Two states a fraction f of a tile apart in one dimension share round(16 (1 − f)) tiles.

    In every dimension the 16 tilings' offsets are exactly the multiples 0, 1/16, ..., 15/16
    of a tile (in some order), so a shift by f crosses a tile boundary in 16 f of them,
    wherever the states sit.
    """
    coder = make_tile_coder(4)
    base = np.array([0.3, 0.55, 0.5, 0.45])
    for dim in range(4):
        other = base.copy()
        other[dim] += fraction / coder.tiles_per_dim
        shared = np.sum(active_tiles(coder, base) == active_tiles(coder, other))
        assert shared == round(16 * (1 - fraction))


def test_wrong_input_shape_is_a_clear_error():
    coder = make_tile_coder(4)
    with pytest.raises(ValueError, match=r"x must have shape \(4,\)"):
        active_tiles(coder, [0.1, 0.2])
    with pytest.raises(ValueError, match="n_tilings"):
        make_tile_coder(4, n_tilings=0)
