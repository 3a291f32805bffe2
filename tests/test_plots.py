"""Figures: learning curves with CI bands, performance against demonstration length."""

import matplotlib

matplotlib.use("Agg")

import numpy as np  # noqa: E402
import pytest  # noqa: E402

from rlfd_teach.experiments import Results  # noqa: E402
from rlfd_teach.plots import plot_against_length, plot_learning_curves, smooth  # noqa: E402


def fake_results(level, n_trials=5, n_episodes=40, seed=0):
    rng = np.random.default_rng(seed)
    return Results(curves=level + rng.normal(0, 5, (n_trials, n_episodes)), final=level + rng.normal(0, 5, n_trials))


def test_smooth_is_a_trailing_moving_average():
    np.testing.assert_allclose(smooth(np.array([2.0, 4.0, 6.0, 8.0]), 2), [2.0, 3.0, 5.0, 7.0])
    np.testing.assert_array_equal(smooth(np.arange(5.0), 1), np.arange(5.0))


def test_learning_curves_draw_a_line_and_band_per_method_and_levels():
    ax = plot_learning_curves({"RL": fake_results(100), "RLfD (shaping)": fake_results(300, seed=1)},
                              levels={"LfD": fake_results(200, seed=2)})
    labels = [line.get_label() for line in ax.get_lines()]
    assert labels == ["RL", "RLfD (shaping)", "LfD"]
    assert len(ax.collections) == 2  # one CI band per learning method
    mean_line = ax.get_lines()[1].get_ydata()
    assert 250 < mean_line.mean() < 350
    matplotlib.pyplot.close("all")


def test_against_length_uses_log_x_and_error_bars():
    lengths = [1, 2, 4, 8]
    ax = plot_against_length(lengths, {"RL": [fake_results(100, seed=s) for s in range(4)]}, metric="final")
    assert ax.get_xscale() == "log"
    np.testing.assert_array_equal(ax.get_lines()[0].get_xdata(), lengths)
    matplotlib.pyplot.close("all")


def test_a_method_without_a_fixed_colour_gets_a_band_of_its_own_line_colour():
    ax = plot_learning_curves({"my method": fake_results(100), "another": fake_results(200, seed=3)})
    for line, band in zip(ax.get_lines(), ax.collections):
        np.testing.assert_allclose(band.get_facecolor()[0][:3], matplotlib.colors.to_rgb(line.get_color()))
    matplotlib.pyplot.close("all")


# Machado, Oliveira & Fernandes (2009), "A physiologically-based model for simulation of color vision
# deficiency", IEEE TVCG 15(6): their matrices at severity 1.0, applied to linear RGB.
COLOUR_VISION_DEFICIENCIES = {
    "deuteranopia": [[0.367322, 0.860646, -0.227968], [0.280085, 0.672501, 0.047413], [-0.011820, 0.042940, 0.968881]],
    "protanopia": [[0.152286, 1.052583, -0.204868], [0.114503, 0.786281, 0.099216], [-0.003882, -0.048116, 1.051998]],
    "tritanopia": [[1.255528, -0.076749, -0.178779], [-0.078411, 0.930809, 0.147602], [0.004733, 0.691367, 0.303900]],
}


def _linear(rgb):
    rgb = np.asarray(rgb, dtype=float)
    return np.where(rgb <= 0.04045, rgb / 12.92, ((rgb + 0.055) / 1.055) ** 2.4)


def _cie_lab(linear_rgb):
    """CIE L*a*b* (D65) of a linear sRGB colour."""
    xyz = np.array([[0.4124, 0.3576, 0.1805], [0.2126, 0.7152, 0.0722], [0.0193, 0.1192, 0.9505]]) @ linear_rgb
    f = xyz / np.array([0.95047, 1.0, 1.08883])
    f = np.where(f > 0.008856, np.cbrt(f), 7.787 * f + 16 / 116)
    return np.array([116 * f[1] - 16, 500 * (f[0] - f[1]), 200 * (f[1] - f[2])])


@pytest.mark.parametrize("deficiency", ["none", *COLOUR_VISION_DEFICIENCIES])
def test_the_method_colours_stay_apart_under_colour_vision_deficiencies(deficiency):
    """Every pair of method colours is at least ΔE*ab 12 apart, also as a dichromat sees them.

    The palette before (matplotlib's tab10 red and green for HAT and LfD) fails: ΔE 7 under deuteranopia.
    """
    from matplotlib.colors import to_rgb

    from rlfd_teach.plots import METHOD_COLOURS

    seen = np.eye(3) if deficiency == "none" else np.array(COLOUR_VISION_DEFICIENCIES[deficiency])
    labs = {label: _cie_lab(np.clip(seen @ _linear(to_rgb(colour)), 0.0, 1.0))
            for label, colour in METHOD_COLOURS.items()}
    closest = min((float(np.linalg.norm(labs[a] - labs[b])), a, b) for a in labs for b in labs if a < b)
    assert closest[0] >= 12.0, closest
