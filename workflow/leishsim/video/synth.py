"""Synthetic high-speed microscopy videos of a beating, swimming promastigote, with exact
ground truth.

Cell frame (µm), Walker et al. (2019), eq. (6), a puller: origin at the flagellar base,
x1 from the body centroid to the base; for ξ ∈ [0, ξ*(t)] the flagellum is

    x1 = ξ,   x2 = A [sin(kξ + φ(t)) − sin φ(t)],   k = 2π/λ,   φ(t) = 2πft + φ0,

with ξ*(t) such that its arclength equals the flagellum length L_f: the beat of the
virtual promastigote (:class:`leishsim.swimmer.beat.Beat`, here in µm and s). The body is
an ellipse of length L_b and width W_b centred at x1 = −L_b/2, so that its
anterior pole is the base.

Lab frame: image x = column, y = row, in pixels; µm = px × um_per_px, pixel (row r,
column c) is centred at (x, y) = (c, r) px. The cell frame is placed by the base p(t) and
the heading ψ(t), the angle of x1 from the image x axis (towards +y, i.e. clockwise on
screen, as y points down): lab = p + R(ψ) (x1, x2), R(ψ) = [[cos ψ, −sin ψ], [sin ψ, cos ψ]].
The cell swims along x1 at speed v and turns at rate ω:

    ψ(t) = ψ0 + ωt,   p(t) = p0 + vt · sinc(ωt/2) · (cos(ψ0 + ωt/2), sin(ψ0 + ωt/2)),

the exact integral of dp/dt = v (cos ψ, sin ψ), sinc x = sin x / x.

Frame k is at t_k = k/fps; its exposure spans t_k ± exposure/(2 fps), so t_k is also the
mid-exposure time at which the ground-truth centreline is given.

Image formation (phase contrast): an optical thickness map D (dimensionless: the body
contributes its contrast c_b, the flagellum c_f) is drawn with OpenCV on a grid
``supersample`` times finer than the camera's, averaged over the exposure (motion blur),
area-averaged to the camera grid and imaged as

    I = B · L(x, y) · (1 − G_psf ∗ D + h · max(G_halo ∗ D − G_psf ∗ D, 0)),

B the background level, L a linear illumination ramp, G Gaussians, h the halo strength
(the bright ring phase contrast puts around dark objects). Shot noise (photo-electrons
I · photons_per_level) and read noise are then added, and I rounded to 8 bits.
"""

import functools
import math
from dataclasses import dataclass, replace

import cv2
import numpy as np
import pandas as pd

from leishsim.swimmer.beat import Beat

CENTRELINE_POINTS = 101

# Fixed-point fraction bits of the coordinates passed to OpenCV's drawing: 1/256 px.
_SHIFT = 8
# vertices of the body's ellipse polygon: the chord sagitta R (1 − cos(π/n)) stays
# below 0.01 px of the supersampled grid for the largest bodies
_BODY_VERTICES = 256
# the flagellum polyline has at least this many points per wavelength (ξ spacing ≤ λ/64)
_POINTS_PER_WAVELENGTH = 64
# motion blur: at most this many camera pixels of travel between exposure sub-samples,
# so that, smoothed by the PSF (σ ≥ 0.6 px), the sub-images merge into one streak
_MAX_SUBSAMPLE_TRAVEL_PX = 1.0
_MIN_EXPOSURE_SAMPLES = 4


@dataclass(frozen=True)
class CellParameters:
    """One virtual promastigote: beat, morphology and swimming kinematics.

    Lengths in µm, frequency in Hz, angles in rad, speeds in µm/s, turning rate in
    rad/s. The defaults are the study's mean cell (Walker et al. 2019) swimming through
    the middle of the default ``Imaging`` frame (51.2 µm square).
    """

    frequency_hz: float = 31.4
    wavelength_um: float = 4.21
    amplitude_um: float = 1.77
    flagellum_length_um: float = 14.9
    body_length_um: float = 9.81
    body_width_um: float = 3.5
    flagellum_width_um: float = 0.3
    initial_phase: float = 0.0
    swim_speed_um_s: float = 5.0
    turning_rate: float = 0.2
    initial_heading: float = 0.0
    initial_base_um: tuple[float, float] = (28.0, 25.6)

    def __post_init__(self):
        for name in ("frequency_hz", "wavelength_um", "amplitude_um", "flagellum_length_um", "body_length_um",
                     "body_width_um", "flagellum_width_um"):
            if not getattr(self, name) > 0:
                raise ValueError(f"CellParameters.{name} must be positive, got {getattr(self, name)!r}")

    @property
    def beat(self):
        """The cell's flagellar wave (a puller) in µm and Hz."""
        return Beat(amplitude=self.amplitude_um, wavelength=self.wavelength_um, frequency=self.frequency_hz)


@dataclass(frozen=True)
class Imaging:
    """Camera and optics; defaults: the study's confined phase-contrast videos (63×).

    fps (frames/s), n_frames, size (h, w) px, um_per_px; exposure: fraction of the frame
    interval 1/fps the shutter is open; psf_sigma_um: Gaussian PSF σ (the 0.3 µm
    flagellum then images ≈ 2 px wide); body/flagellum_contrast: their optical
    thickness D; halo_sigma_um, halo_strength: the phase-contrast halo; background
    (grey levels); illumination_gradient: half the relative peak-to-peak of the linear
    illumination ramp across the frame (direction from the seed); photons_per_level:
    photo-electrons per grey level (shot noise variance I / photons_per_level, in
    levels²); read_noise (levels, SD); defocus (µm): the PSF and halo widen as
    √(σ² + (0.35 · defocus)²) and the contrasts fall as 1/(1 + defocus);
    dark_field: the bulk variant (dark background, bright bodies with brighter outlines,
    its own PSF), for montages only; supersample: drawing grid refinement.
    """

    fps: float = 200.0
    n_frames: int = 256
    size: tuple[int, int] = (256, 256)
    um_per_px: float = 0.2
    exposure: float = 0.5
    psf_sigma_um: float = 0.15
    body_contrast: float = 0.55
    flagellum_contrast: float = 0.45
    halo_sigma_um: float = 0.7
    halo_strength: float = 0.25
    background: float = 170.0
    illumination_gradient: float = 0.10
    photons_per_level: float = 20.0
    read_noise: float = 1.5
    defocus: float = 0.0
    dark_field: bool = False
    dark_field_background: float = 15.0
    dark_field_signal: float = 120.0
    dark_field_psf_sigma_um: float = 0.4
    supersample: int = 4

    def __post_init__(self):
        for name in ("fps", "um_per_px", "psf_sigma_um", "halo_sigma_um", "dark_field_psf_sigma_um",
                     "photons_per_level"):
            if not getattr(self, name) > 0:
                raise ValueError(f"Imaging.{name} must be positive, got {getattr(self, name)!r}")
        if not (isinstance(self.n_frames, int) and self.n_frames >= 1):
            raise ValueError(f"Imaging.n_frames must be a positive integer, got {self.n_frames!r}")
        if not (isinstance(self.supersample, int) and self.supersample >= 1):
            raise ValueError(f"Imaging.supersample must be a positive integer, got {self.supersample!r}")
        if not 0 <= self.exposure <= 1:
            raise ValueError(f"Imaging.exposure must be in [0, 1], got {self.exposure!r}")
        if not self.defocus >= 0:
            raise ValueError(f"Imaging.defocus must be ≥ 0, got {self.defocus!r}")


def beat_parameters(cell):
    """The ground truth a tracker must recover: Hz and µm."""
    return {
        "frequency_hz": cell.frequency_hz,
        "wavelength_um": cell.wavelength_um,
        "amplitude_um": cell.amplitude_um,
        "flagellum_length_um": cell.flagellum_length_um,
        "body_length_um": cell.body_length_um,
    }


# --- the cell in the cell frame ---------------------------------------------------------

def _phase(cell, t):
    """φ(t) = 2πft + φ0 (rad) at times t (…) s."""
    return cell.beat.phase(np.asarray(t, dtype=float)) + cell.initial_phase


def _body_outline_cell_frame(cell, shrink_um=0.0, n=_BODY_VERTICES):
    """The body ellipse as a polygon (n, 2) µm, semi-axes reduced by ``shrink_um``."""
    angle = np.linspace(0.0, 2.0 * math.pi, n, endpoint=False)
    half_length = 0.5 * cell.body_length_um
    return np.column_stack([-half_length + (half_length - shrink_um) * np.cos(angle),
                            (0.5 * cell.body_width_um - shrink_um) * np.sin(angle)])


def _polyline_points(cell):
    """Points of the drawn flagellum polyline: ξ spacing ≤ λ/64 for any ξ* ≤ L_f."""
    return max(32, math.ceil(_POINTS_PER_WAVELENGTH * cell.flagellum_length_um / cell.wavelength_um)) + 1


# --- placement in the lab ---------------------------------------------------------------

def placement(cell, t):
    """Base p(t) (…, 2) µm and heading ψ(t) (…) rad at times t (…) s (module docstring)."""
    t = np.asarray(t, dtype=float)
    turn = cell.turning_rate * t
    heading = cell.initial_heading + turn
    travel = cell.swim_speed_um_s * t * np.sinc(turn / (2.0 * math.pi))  # np.sinc(x) = sin(πx)/(πx)
    chord = cell.initial_heading + 0.5 * turn
    base = np.asarray(cell.initial_base_um, dtype=float) + np.stack([travel * np.cos(chord),
                                                                     travel * np.sin(chord)], axis=-1)
    return base, heading


def _to_lab(base, heading, x1, x2):
    """Lab (…, n, 2) µm of cell-frame points x1, x2 (…, n); base (…, 2), heading (…)."""
    cos, sin = np.cos(heading)[..., None], np.sin(heading)[..., None]
    return np.stack([base[..., 0, None] + cos * x1 - sin * x2,
                     base[..., 1, None] + sin * x1 + cos * x2], axis=-1)


def centreline(cell, t, n_points=CENTRELINE_POINTS):
    """The flagellum at times t (n,) s: arclengths s (n_points,) µm, equally spaced from
    the base (s = 0) to the tip (s = L_f), and their lab positions (n, n_points, 2) µm."""
    t = np.atleast_1d(np.asarray(t, dtype=float))
    s = np.linspace(0.0, cell.flagellum_length_um, n_points)
    phase = _phase(cell, t)[:, None]
    xi = cell.beat.parameter_at(s[None, :], phase)
    base, heading = placement(cell, t)
    return s, _to_lab(base, heading, xi, cell.beat.displacement(xi, phase))


def frame_limits_um(imaging):
    """The image's outer pixel edges (x_min, x_max, y_min, y_max) in µm."""
    height, width = imaging.size
    u = imaging.um_per_px
    return -0.5 * u, (width - 0.5) * u, -0.5 * u, (height - 0.5) * u


def _exposure_offsets(cell, imaging):
    """Sub-sample times (n_sub,) s relative to t_k: midpoints of n_sub equal parts of the
    exposure window t_k ± exposure/(2 fps); n_sub keeps the fastest point's travel
    between sub-samples ≤ 1 px (fastest: the beat's 2A · 2πf, plus swimming and turning)."""
    window = imaging.exposure / imaging.fps
    if window == 0:
        return np.zeros(1)
    speed = (4.0 * math.pi * cell.frequency_hz * cell.amplitude_um + cell.swim_speed_um_s
             + abs(cell.turning_rate) * (cell.body_length_um + cell.flagellum_length_um))
    n = max(_MIN_EXPOSURE_SAMPLES, math.ceil(speed * window / (_MAX_SUBSAMPLE_TRAVEL_PX * imaging.um_per_px)))
    return window * ((np.arange(n) + 0.5) / n - 0.5)


# the fields that fix the cell's outline over a beat cycle (not its kinematics)
_SHAPE_FIELDS = ("wavelength_um", "amplitude_um", "flagellum_length_um", "body_length_um", "body_width_um")


@functools.lru_cache(maxsize=256)
def _outline_envelope(shape, n_phases=256):
    """Cell-frame points µm whose convex hull holds the body and every beat shape of the
    flagellum centreline, for a cell ``shape`` carrying only _SHAPE_FIELDS (a cache key).

    Returns (body (128, 2), flagellum (n, 2)): the body polygon scaled to circumscribe
    the ellipse; at each ξ of a grid the highest and lowest x2 over ``n_phases`` phases
    of the cycle (among those whose flagellum reaches that ξ), and every sampled tip.
    """
    n_body = 128
    centre = np.array([-0.5 * shape.body_length_um, 0.0])
    body = centre + (_body_outline_cell_frame(shape, n=n_body) - centre) / math.cos(math.pi / n_body)
    phase = np.linspace(0.0, 2.0 * math.pi, n_phases, endpoint=False)[:, None]
    tip = shape.beat.parameter_at(shape.flagellum_length_um, phase)
    xi = np.linspace(0.0, tip.max(), _polyline_points(shape))
    x2 = np.where(xi <= tip, shape.beat.displacement(xi, phase), np.nan)
    reached = ~np.all(np.isnan(x2), axis=0)
    tips = np.column_stack([tip[:, 0], shape.beat.displacement(tip, phase)[:, 0]])
    return body, np.concatenate([np.column_stack([xi[reached], np.nanmax(x2[:, reached], axis=0)]),
                                 np.column_stack([xi[reached], np.nanmin(x2[:, reached], axis=0)]), tips])


def cell_bounds_um(cell, imaging):
    """Lab bounding box (x_min, x_max, y_min, y_max) µm of the whole cell (body and
    flagellum of its width) over the video: every frame time and both exposure ends.

    Conservative by the phase union: at each time the flagellum is allowed any shape of
    its beat cycle (all occur within a video of ≥ 1 beat).
    """
    shape = CellParameters(**{name: getattr(cell, name) for name in _SHAPE_FIELDS})
    body, flagellum = _outline_envelope(shape)
    half_window = 0.5 * imaging.exposure / imaging.fps
    t = np.concatenate([np.arange(imaging.n_frames) / imaging.fps,
                        [-half_window, (imaging.n_frames - 1) / imaging.fps + half_window]])
    base, heading = placement(cell, t)
    points = np.concatenate([body, flagellum])
    pad = np.concatenate([np.zeros(len(body)), np.full(len(flagellum), 0.5 * cell.flagellum_width_um)])
    lab = _to_lab(base, heading, points[:, 0], points[:, 1])
    return ((lab[..., 0] - pad).min(), (lab[..., 0] + pad).max(),
            (lab[..., 1] - pad).min(), (lab[..., 1] + pad).max())


# --- drawing ----------------------------------------------------------------------------

@functools.cache
def _aa_edge_spread():
    """How far (px) OpenCV's anti-aliased polygon fill spreads an edge outwards.

    Its coverage exceeds the polygon's area by ≈ 0.6 px per unit perimeter; measured
    here on a large regular polygon (all edge directions) so that drawn polygons can be
    offset inwards by it and filled areas come out unbiased.
    """
    angle = np.linspace(0.0, 2.0 * math.pi, 720, endpoint=False)
    vertices = np.round(np.column_stack([150.37 + 100.0 * np.cos(angle), 150.61 + 100.0 * np.sin(angle)])
                        * (1 << _SHIFT)).astype(np.int32)
    canvas = np.zeros((320, 320), np.uint8)
    cv2.fillPoly(canvas, [vertices], 255, cv2.LINE_AA, _SHIFT)
    exact = vertices / float(1 << _SHIFT)
    x, y = exact[:, 0], exact[:, 1]
    area = 0.5 * abs(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1)))
    perimeter = np.sum(np.hypot(*(np.roll(exact, -1, axis=0) - exact).T))
    return (canvas.sum() / 255.0 - area) / perimeter


def _flagellum_ribbons(cell, xi_tip, phase, half_width):
    """Cell-frame outlines (n, 2p, 2) µm of the flagellum drawn as a ribbon.

    The centreline (p points, uniform in ξ ∈ [0, ξ*]) offset by ±half_width along its
    normal N = (−x2', 1)/√(1 + x2'²), forward on one side and back on the other: flat
    ends, so the tip lies at arclength L_f. On the concave side of a bend sharper than
    the half-width (radius ρ = 1/|κ|, κ = x2''/(1 + x2'²)^(3/2)) the offset is limited to
    ρ: a larger offset folds the outline into a loop that OpenCV's even–odd fill would
    leave empty. The sliver so left out, beyond the centre of curvature and less than
    half_width − ρ deep, is far below the PSF's size.
    """
    beat = cell.beat
    xi = xi_tip[:, None] * np.linspace(0.0, 1.0, _polyline_points(cell))
    x2, slope, curvature = (f(xi, phase[:, None]) for f in (beat.displacement, beat.slope, beat.curvature))
    norm = np.sqrt(1.0 + slope * slope)
    radius = 1.0 / np.maximum(np.abs(curvature), 1e-12)
    plus = np.where(curvature > 0, np.minimum(half_width, radius), half_width)
    minus = np.where(curvature < 0, np.minimum(half_width, radius), half_width)
    n1, n2 = -slope / norm, 1.0 / norm
    side_plus = np.stack([xi + plus * n1, x2 + plus * n2], axis=-1)
    side_minus = np.stack([xi - minus * n1, x2 - minus * n2], axis=-1)
    return np.concatenate([side_plus, side_minus[:, ::-1]], axis=1)


def _optical_thickness(cell, imaging):
    """Yield, frame by frame, the optical thickness D (h, w) float32 on the camera grid.

    Per exposure sub-sample: the flagellum ribbon, then the body ellipse over it, are
    filled (anti-aliased, 1/256 px precision) on a uint8 canvas ``supersample`` times
    finer, at the levels 255 · c/c_max; the canvases are summed over the exposure and
    area-averaged to camera pixels. Only a window around the cell is drawn. Both outlines
    are offset inwards by OpenCV's anti-aliasing spread, so areas are unbiased.
    """
    height, width = imaging.size
    factor = imaging.supersample
    px = 1.0 / imaging.um_per_px
    contrast = np.array([imaging.flagellum_contrast, imaging.body_contrast]) / (1.0 + imaging.defocus)
    scale = contrast.max() if contrast.max() > 0 else 1.0
    level_flagellum, level_body = (int(v) for v in np.round(255.0 * contrast / scale))
    spread_um = _aa_edge_spread() / (factor * px)
    body = _body_outline_cell_frame(cell, shrink_um=spread_um)
    half_width = max(0.5 * cell.flagellum_width_um - spread_um, 0.0)

    offsets = _exposure_offsets(cell, imaging)
    times = np.arange(imaging.n_frames)[:, None] / imaging.fps + offsets  # (n_frames, n_sub)
    phases = _phase(cell, times)
    tips = cell.beat.parameter_at(cell.flagellum_length_um, phases)
    bases, headings = placement(cell, times)
    to_thickness = scale / (255.0 * len(offsets))  # canvas sums → mean D

    for frame in range(imaging.n_frames):
        ribbons = _flagellum_ribbons(cell, tips[frame], phases[frame], half_width)
        outlines = np.concatenate([ribbons, np.broadcast_to(body, (len(offsets),) + body.shape)], axis=1)
        lab_px = _to_lab(bases[frame], headings[frame], outlines[..., 0], outlines[..., 1]) * px
        # a window of whole camera pixels around the cell, 2 px wider for the AA spread
        col0, row0 = np.maximum(np.floor(lab_px.min(axis=(0, 1))).astype(int) - 2, 0)
        col1, row1 = np.minimum(np.ceil(lab_px.max(axis=(0, 1))).astype(int) + 3, (width, height))
        thickness = np.zeros((height, width), np.float32)
        if col1 > col0 and row1 > row0:
            # camera coordinate x ↦ supersampled (x + 0.5) · factor − 0.5, relative to the window
            fine = ((lab_px - (col0, row0) + 0.5) * factor - 0.5) * (1 << _SHIFT)
            fine = np.round(fine).astype(np.int32)
            split = ribbons.shape[1]
            canvas = np.empty(((row1 - row0) * factor, (col1 - col0) * factor), np.uint8)
            total = np.zeros(canvas.shape, np.float32)
            for outline in fine:
                canvas.fill(0)
                cv2.fillPoly(canvas, [outline[:split]], level_flagellum, cv2.LINE_AA, _SHIFT)
                cv2.fillPoly(canvas, [outline[split:]], level_body, cv2.LINE_AA, _SHIFT)
                cv2.accumulate(canvas, total)
            window = cv2.resize(total, (col1 - col0, row1 - row0), interpolation=cv2.INTER_AREA)
            thickness[row0:row1, col0:col1] = window * to_thickness
        yield thickness


# --- optics and camera ------------------------------------------------------------------

def _illumination(imaging, rng):
    """L(x, y) (h, w): 1 ± illumination_gradient at the extreme pixel centres along a
    random direction θ, linear in between."""
    height, width = imaging.size
    theta = rng.uniform(0.0, 2.0 * math.pi)
    c, s = math.cos(theta), math.sin(theta)
    reach = 0.5 * (abs(c) * (width - 1) + abs(s) * (height - 1))
    y, x = np.mgrid[0:height, 0:width].astype(np.float32)
    ramp = (x - 0.5 * (width - 1)) * c + (y - 0.5 * (height - 1)) * s
    return 1.0 + imaging.illumination_gradient * ramp / max(reach, 1.0)


def _blur(image, sigma_um, imaging):
    """Gaussian blur of σ √(σ² + (0.35 · defocus)²) µm; nothing lies outside the frame."""
    sigma_px = math.hypot(sigma_um, 0.35 * imaging.defocus) / imaging.um_per_px
    return cv2.GaussianBlur(image, (0, 0), sigma_px, borderType=cv2.BORDER_CONSTANT)


def _expected_image(thickness, imaging, illumination):
    """Noise-free grey levels (h, w) float32 from the optical thickness D."""
    if imaging.dark_field:
        # dark field: scattered light, bright where D is and brightest at its edges:
        # S = (G∗D + √(2π) σ |∇(G∗D)|) / (1.5 c_b), 1 at a sharp body edge, 2/3 inside
        sigma_px = math.hypot(imaging.dark_field_psf_sigma_um, 0.35 * imaging.defocus) / imaging.um_per_px
        blurred = _blur(thickness, imaging.dark_field_psf_sigma_um, imaging)
        gradient = np.hypot(cv2.Sobel(blurred, cv2.CV_32F, 1, 0, ksize=3, scale=0.125),
                            cv2.Sobel(blurred, cv2.CV_32F, 0, 1, ksize=3, scale=0.125))
        reference = 1.5 * max(imaging.body_contrast, 1e-12)
        signal = (blurred + math.sqrt(2.0 * math.pi) * sigma_px * gradient) / reference
        return illumination * (imaging.dark_field_background + imaging.dark_field_signal * signal)
    dark = _blur(thickness, imaging.psf_sigma_um, imaging)
    halo = np.maximum(_blur(thickness, imaging.halo_sigma_um, imaging) - dark, 0.0)
    return imaging.background * illumination * (1.0 - dark + imaging.halo_strength * halo)


def _camera(expected, imaging, rng):
    """8-bit frame: shot noise of variance I / photons_per_level levels² plus read noise,
    rounded and clipped to [0, 255].

    The N = I · photons_per_level photo-electrons are Poisson; they are drawn in the
    Gaussian limit, which differs from it only by a skewness 1/√N (0.02 at the default
    background's N ≈ 3400; ≤ 0.1 down to N = 100), at a third of the cost.
    """
    sd = np.sqrt(np.maximum(expected, 0.0) / imaging.photons_per_level + imaging.read_noise ** 2)
    noisy = expected + sd * rng.standard_normal(expected.shape, dtype=np.float32)
    return np.clip(np.rint(noisy), 0, 255).astype(np.uint8)


def _truth(cell, imaging):
    """Ground-truth tables at the frame (mid-exposure) times t_k = k/fps."""
    frame = np.arange(imaging.n_frames)
    t = frame / imaging.fps
    base, heading = placement(cell, t)
    centroid = base - 0.5 * cell.body_length_um * np.column_stack([np.cos(heading), np.sin(heading)])
    frames = pd.DataFrame({"frame": frame, "t": t, "base_x_um": base[:, 0], "base_y_um": base[:, 1],
                           "centroid_x_um": centroid[:, 0], "centroid_y_um": centroid[:, 1],
                           "heading": heading})
    s, points = centreline(cell, t)
    n_points = len(s)
    line = pd.DataFrame({"frame": np.repeat(frame, n_points), "index": np.tile(np.arange(n_points), len(frame)),
                         "s_um": np.tile(s, len(frame)), "x_um": points[..., 0].ravel(),
                         "y_um": points[..., 1].ravel()})
    return {"frames": frames, "centreline": line}


def render_video(cell, imaging=Imaging(), seed=0):
    """Render a video and its ground truth.

    Returns (frames, truth): frames uint8 (n_frames, h, w); truth a dict of DataFrames,
    ``frames`` (frame, t s, base_x_um, base_y_um, centroid_x_um, centroid_y_um, heading
    rad; centroid = body ellipse centre) and ``centreline`` (frame, index, s_um, x_um,
    y_um: 101 points per frame at equal arclength from base to tip, at t_k, lab µm).
    The seed sets the illumination ramp's direction and the noise; the same (cell,
    imaging, seed) gives bitwise identical frames.
    """
    light_seed, noise_seed = np.random.SeedSequence(seed).spawn(2)
    illumination = _illumination(imaging, np.random.default_rng(light_seed))
    noise = np.random.default_rng(noise_seed)
    frames = np.empty((imaging.n_frames,) + tuple(imaging.size), np.uint8)
    for k, thickness in enumerate(_optical_thickness(cell, imaging)):
        frames[k] = _camera(_expected_image(thickness, imaging, illumination), imaging, noise)
    return frames, _truth(cell, imaging)


def dark_field_montage(cell, *, images, interval_s, um_per_px=0.5, size=(192, 256), seed=0):
    """The bulk variant (the study's Fig. 1c): ``images`` dark-field frames of a cell taken
    ``interval_s`` apart at a low magnification, overlaid by their maximum, uint8 (h, w)."""
    fps = 1.0 / interval_s
    imaging = Imaging(fps=fps, n_frames=images, size=size, um_per_px=um_per_px, dark_field=True, exposure=0.01)
    centre = np.array([size[1], size[0]]) * um_per_px / 2
    frames, _ = render_video(replace(cell, initial_base_um=tuple(centre)), imaging, seed)
    return frames.max(axis=0)
