"""A second phase-contrast renderer, independent of ``leishsim.video.synth``, for testing the
tracker against images it was not tuned on.

Only the cell's geometry is shared (the beat of ``CellParameters.beat`` and the cell frame
of the synth module's docstring); everything that forms the image is done differently:

- optical thickness evaluated point by point on a fine grid (``FINE`` × the camera's), not
  drawn by polygon fills: the flagellum a cylinder of diameter w, its projected thickness
  2√(r² − d²)/w at distance d < r = w/2 from the centreline, closed by a hemispherical cap
  that ends at arclength L_f (the centreline stops at L_f − r); the body a flat-topped
  ellipse whose thickness falls to half at the outline over a tanh edge of width
  ``BODY_EDGE_UM``, not a sharp one;
- point-spread function an Airy-like disc, a uniform disc of radius ``PSF_DISC_UM``
  convolved with a Gaussian of σ ``PSF_SIGMA_UM``, not a Gaussian; halo an exponential
  kernel e^(−r/ℓ), not a Gaussian;
- illumination a radial vignette, not a linear ramp; Poisson photo-electrons (not their
  Gaussian limit) and Gaussian read noise; motion blur by ``EXPOSURE_SAMPLES`` equal
  sub-exposures.

Slow (about 0.3 s a frame): meant for tests and benchmarks only.
"""

import math

import numpy as np
from scipy.signal import fftconvolve
from scipy.spatial import cKDTree

from leishsim.video.synth import centreline, placement

FINE = 3
PSF_DISC_UM = 0.18
PSF_SIGMA_UM = 0.08
HALO_LENGTH_UM = 0.45
HALO_STRENGTH = 0.3
BODY_EDGE_UM = 0.12
EXPOSURE_SAMPLES = 12
#: the centreline is sampled this finely (µm) for the distance queries
_CENTRELINE_STEP_UM = 0.01


def _kernel(radius_um, step_um, profile):
    """A normalised 2-D kernel of the radial ``profile`` on a grid of ``step_um``."""
    half = int(math.ceil(radius_um / step_um))
    y, x = np.mgrid[-half:half + 1, -half:half + 1] * step_um
    values = profile(np.hypot(x, y))
    return values / values.sum()


def _psf(step_um):
    disc = _kernel(PSF_DISC_UM + step_um, step_um, lambda r: (r <= PSF_DISC_UM).astype(float))
    gauss = _kernel(4 * PSF_SIGMA_UM, step_um, lambda r: np.exp(-0.5 * (r / PSF_SIGMA_UM) ** 2))
    return fftconvolve(disc, gauss)


def _thickness(cell, t, grid_x, grid_y):
    """The flagellum's and the body's optical thickness maps on the fine grid (fine h, fine w)
    at time t (s), each 1 where it is thickest; the caller weights them by their contrasts."""
    width = cell.flagellum_width_um
    radius = 0.5 * width
    # the centreline up to L_f − r, and its cap: a ball of radius r at that end
    n = int(math.ceil(cell.flagellum_length_um / _CENTRELINE_STEP_UM)) + 1
    s, line = centreline(cell, t, n_points=n)
    line = line[0][s <= cell.flagellum_length_um - radius]
    points = np.column_stack([grid_x.ravel(), grid_y.ravel()])
    low, high = line.min(axis=0) - radius, line.max(axis=0) + radius
    near = np.flatnonzero(np.all((points >= low) & (points <= high), axis=1))
    distance, _ = cKDTree(line).query(points[near], distance_upper_bound=radius)
    inside = np.isfinite(distance)
    flagellum = np.zeros(len(points))
    flagellum[near[inside]] = 2.0 * np.sqrt(np.maximum(radius**2 - distance[inside] ** 2, 0.0)) / width

    base, heading = placement(cell, np.array([t]))
    base, heading = base[0], heading[0]
    centre = base - 0.5 * cell.body_length_um * np.array([math.cos(heading), math.sin(heading)])
    relative = points - centre
    along = relative @ np.array([math.cos(heading), math.sin(heading)])
    across = relative @ np.array([-math.sin(heading), math.cos(heading)])
    a, b = 0.5 * cell.body_length_um, 0.5 * cell.body_width_um
    # signed distance to the outline, to first order: (1 − ρ) times the local radius
    rho = np.hypot(along / a, across / b)
    local_radius = np.hypot(along, across) / np.maximum(rho, 1e-12)
    edge = (1.0 - rho) * local_radius
    body = 0.5 * (1.0 + np.tanh(2.0 * edge / BODY_EDGE_UM))
    return flagellum.reshape(grid_x.shape), body.reshape(grid_x.shape)


def render(cell, *, n_frames, fps, um_per_px, size, exposure=0.5, body_contrast=0.5,
           flagellum_contrast=0.4, background=160.0, photons_per_level=15.0, read_noise=2.0,
           vignette=0.15, seed=0):
    """uint8 frames (n_frames, h, w) of ``cell`` (a ``leishsim.video.synth.CellParameters``).

    Pixel (row r, column c) is centred at (c, r) · um_per_px µm, as in the synth module,
    and frame k is exposed over k/fps ± exposure/(2 fps).
    """
    rng = np.random.default_rng(seed)
    height, width = size
    step = um_per_px / FINE
    psf = _psf(step)
    halo = _kernel(6 * HALO_LENGTH_UM, step, lambda r: np.exp(-r / HALO_LENGTH_UM))
    row, column = np.mgrid[0:height, 0:width]
    vignetting = 1.0 - vignette * ((column - width / 2) ** 2 + (row - height / 2) ** 2) / (0.5 * max(size)) ** 2
    offsets = exposure / fps * ((np.arange(EXPOSURE_SAMPLES) + 0.5) / EXPOSURE_SAMPLES - 0.5)
    reach = 0.5 * cell.body_length_um + 1.0  # µm beyond the body's centre and the centreline
    margin = 6 * HALO_LENGTH_UM + PSF_DISC_UM + 4 * PSF_SIGMA_UM
    frames = np.empty((n_frames, height, width), np.uint8)
    for k in range(n_frames):
        # only a window of whole camera pixels around the cell is computed: D = 0 elsewhere
        _, lines = centreline(cell, k / fps + offsets)
        base, heading = placement(cell, k / fps + offsets)
        centres = base - 0.5 * cell.body_length_um * np.column_stack([np.cos(heading), np.sin(heading)])
        extent = np.concatenate([lines.reshape(-1, 2), centres - reach, centres + reach])
        col0, row0 = np.maximum(np.floor((extent.min(axis=0) - margin) / um_per_px).astype(int), 0)
        col1, row1 = np.minimum(np.ceil((extent.max(axis=0) + margin) / um_per_px).astype(int) + 1, (width, height))
        fine_y, fine_x = np.mgrid[row0 * FINE:row1 * FINE, col0 * FINE:col1 * FINE]
        grid_x = (fine_x + 0.5) * step - 0.5 * um_per_px
        grid_y = (fine_y + 0.5) * step - 0.5 * um_per_px
        thickness = np.zeros(grid_x.shape)
        for offset in offsets:
            flagellum, body = _thickness(cell, k / fps + offset, grid_x, grid_y)
            thickness += np.maximum(flagellum_contrast * flagellum, body_contrast * body)
        thickness /= len(offsets)
        dark = fftconvolve(thickness, psf, mode="same")
        ring = np.maximum(fftconvolve(thickness, halo, mode="same") - dark, 0.0)
        window = 1.0 - dark + HALO_STRENGTH * ring
        fine = np.ones((height * FINE, width * FINE))
        fine[row0 * FINE:row1 * FINE, col0 * FINE:col1 * FINE] = window
        camera = fine.reshape(height, FINE, width, FINE).mean(axis=(1, 3))
        expected = background * vignetting * camera
        electrons = rng.poisson(np.maximum(expected, 0.0) * photons_per_level)
        noisy = electrons / photons_per_level + read_noise * rng.standard_normal(expected.shape)
        frames[k] = np.clip(np.rint(noisy), 0, 255).astype(np.uint8)
    return frames
