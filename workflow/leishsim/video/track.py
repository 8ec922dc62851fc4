"""Flagellum tracking in phase-contrast video: one frame at a time, into the cell frame.

Per frame (after Walker & Wheeler's ImageJ pipeline, made sub-pixel):

1. darkness d = max(0, (b − I)/b) against a background b = a wide median of the frame,
   which removes the illumination gradient and keeps cells dark, halos at zero;
2. body: the largest dark blob of the smoothed darkness above half its robust maximum,
   opened with a disc wider than the flagellum (but small enough to enter the body's
   pointed ends); centroid and length from its moments (length = 4√λ_max of the pixel
   covariance, exact for a filled ellipse);
3. flagellum: ridge strength −λ_min of the scale-normalised Hessian of d at the
   flagellum's scale σ_l (the blur of its image, measured by scale selection unless
   fixed, so that defocused cells are traced at their own width), outside the body,
   hysteresis-thresholded (seeds above a high threshold grown through a low one), the
   component that touches the body, thinned (Zhang & Suen 1984) and ordered along the
   longest geodesic path from the body;
4. the path moved across to the ridge of d smoothed by σ_l (sub-pixel), its tip followed
   to the half-level of the line's blurred end (:func:`_follow_tip`), its bends moved
   out by the inward shift blurring gives them (:func:`_unblur`), joined to the base
   (the body's anterior pole on its long axis), interpolated by a cubic spline and
   resampled at equal arclength;
5. the cell frame: origin at the base, x1 from the body centroid to the base.

The biases these steps remove, and those left, are measured by
``tests/benchmarks/tracking_bias.py`` on the paper's synthetic populations and on videos of
an independent renderer (``tests/reference_microscope.py``).

Coordinates: image x = column, y = row; lengths in µm via ``um_per_px``.
"""

import math
from dataclasses import dataclass, replace

import cv2
import numpy as np
from numba import njit

from leishsim.geometry.spline import not_a_knot_slopes

#: arclength step of the resampled flagellum, µm
ARCLENGTH_STEP_UM = 0.25


@dataclass(frozen=True)
class TrackingSettings:
    """Image-processing scales; lengths in µm so they follow the magnification.

    ``ridge_scale_um`` None (the default): the flagellum's blur σ_l, measured per video by
    :func:`line_scale_um` (per frame when :func:`track_frame` is called alone); the path's
    profile is smoothed by it as well, so bends are unblurred with σ = √2 σ_l.
    """

    background_window_um: float = 12.0
    body_smoothing_um: float = 0.15
    body_opening_um: float = 0.4
    ridge_scale_um: float | None = None  # None: the flagellum's own blur, measured (line_scale_um)
    high_threshold: float = 0.35  # of the strongest ridge response outside the body
    low_threshold: float = 0.12
    body_margin_um: float = 0.6


@dataclass(frozen=True)
class FrameTrace:
    """One frame's result (µm, image axes); ``ok`` False when no flagellum was found.

    points: (k, 2) flagellum from base to tip at equal arclength steps; waveform: (k, 2)
    the same points in the cell frame (x1, x2).
    """

    ok: bool
    centroid: np.ndarray = None
    base: np.ndarray = None
    body_length: float = np.nan
    flagellum_length: float = np.nan
    points: np.ndarray = None
    waveform: np.ndarray = None


def track_frame(frame, um_per_px, settings=TrackingSettings()):
    """Trace the cell in one uint8 frame; see the module docstring."""
    px = 1.0 / um_per_px
    darkness = _darkness(frame, settings.background_window_um * px)
    body = _body_mask(darkness, settings.body_smoothing_um * px, settings.body_opening_um * px)
    if body is None:
        return FrameTrace(False)
    if settings.ridge_scale_um is None:
        scale = _line_scale_px(darkness, body, settings, px)
        if scale is None:
            return FrameTrace(False)
        settings = replace(settings, ridge_scale_um=scale * um_per_px)
    ys, xs = np.nonzero(body)
    centroid = np.array([xs.mean(), ys.mean()])
    variances, axes = np.linalg.eigh(np.cov(np.vstack([xs, ys])))
    body_length = 4.0 * np.sqrt(variances[-1])

    margin = max(1, int(round(settings.body_margin_um * px)))
    near_body = cv2.dilate(body.astype(np.uint8), _disc(margin)).astype(bool)
    ridge = _ridge_strength(darkness, settings.ridge_scale_um * px)
    ridge[near_body] = 0.0
    flagellum = _hysteresis(ridge, settings.high_threshold, settings.low_threshold,
                            cv2.dilate(near_body.astype(np.uint8), _disc(2)).astype(bool))
    if flagellum is None:
        return FrameTrace(False, centroid * um_per_px, body_length=body_length * um_per_px)
    skeleton = _thin(flagellum.astype(np.uint8))
    path = _longest_path_from(skeleton, near_body)
    if path is None or len(path) < 6:
        return FrameTrace(False, centroid * um_per_px, body_length=body_length * um_per_px)
    scale = settings.ridge_scale_um * px
    profile = cv2.GaussianBlur(darkness, (0, 0), scale)
    path = _ridge_centres(path.astype(float), profile)
    path = _follow_tip(path, profile, 3.0 * math.sqrt(2.0) * scale + 1.0)
    if path is None:
        return FrameTrace(False, centroid * um_per_px, body_length=body_length * um_per_px)
    path = _unblur(path, math.sqrt(2.0) * scale, scale)
    # the base is the body's anterior pole: the end of its long axis on the flagellum's side
    axis = axes[:, -1] * np.sign((path[0] - centroid) @ axes[:, -1])
    base = centroid + 0.5 * body_length * axis
    points = _resample(np.vstack([base, path]), ARCLENGTH_STEP_UM * px)
    # to the traced tip, not to the last whole step before it (a mean half-step short)
    length = np.sum(np.linalg.norm(np.diff(points, axis=0), axis=1)) + np.linalg.norm(path[-1] - points[-1])
    axis = points[0] - centroid
    e1 = axis / np.linalg.norm(axis)
    e2 = np.array([-e1[1], e1[0]])
    relative = points - points[0]
    waveform = np.column_stack([relative @ e1, relative @ e2]) * um_per_px
    return FrameTrace(True, centroid * um_per_px, points[0] * um_per_px, body_length * um_per_px,
                      length * um_per_px, points * um_per_px, waveform)


#: the scales (µm) searched for the flagellum's blur
LINE_SCALES_UM = np.arange(0.08, 0.6001, 0.01)
#: pixels of the strongest ridge response averaged in the scale selection: about a
#: flagellum's length at the population's 0.25 µm/px, far more than noise peaks
_SCALE_SELECTION_PIXELS = 60


def line_scale_um(frames, um_per_px, settings=TrackingSettings(), samples=16):
    """The flagellum's blur σ_l (µm): the median over ``samples`` frames spread through the
    video (uint8 (n, h, w)) of the per-frame scale selection (:func:`_line_scale_px`)."""
    px = 1.0 / um_per_px
    scales = []
    for frame in frames[np.linspace(0, len(frames) - 1, min(samples, len(frames))).astype(int)]:
        darkness = _darkness(frame, settings.background_window_um * px)
        body = _body_mask(darkness, settings.body_smoothing_um * px, settings.body_opening_um * px)
        scale = None if body is None else _line_scale_px(darkness, body, settings, px)
        if scale is not None:
            scales.append(scale)
    if not scales:
        raise ValueError("no frame shows a cell body with a flagellum beside it, so the flagellum's "
                         "blur cannot be measured")
    return float(np.median(scales)) * um_per_px


def _line_scale_px(darkness, body, settings, px):
    """Scale selection (Lindeberg 1998): the σ (px) at which the γ-normalised ridge
    strength σ^(3/2) |λ_min| of the darkness, averaged over its strongest pixels outside
    the body, is largest. For a line of Gaussian profile of width σ_l it peaks at
    σ = σ_l, so the ridge detector and the crest model follow the blur of each video.
    None if too little of the frame lies outside the body."""
    near_body = cv2.dilate(body.astype(np.uint8), _disc(max(1, int(round(settings.body_margin_um * px))) + 2))
    outside = ~near_body.astype(bool)
    if np.count_nonzero(outside) < _SCALE_SELECTION_PIXELS:
        return None
    scales = LINE_SCALES_UM * px
    responses = []
    for scale in scales:
        strength = _ridge_strength(darkness, scale)[outside] * scale**-0.5
        responses.append(np.partition(strength, -_SCALE_SELECTION_PIXELS)[-_SCALE_SELECTION_PIXELS:].mean())
    return float(scales[int(np.argmax(responses))])


def _disc(radius):
    size = 2 * int(radius) + 1
    return cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (size, size))


def _darkness(frame, window_px):
    """max(0, (b − I)/b), b the frame's median over a window of ``window_px`` (odd)."""
    size = int(window_px) | 1
    background = cv2.medianBlur(frame, min(size, 255)).astype(np.float32) + 1.0
    return np.maximum(0.0, (background - frame.astype(np.float32)) / background)


def _body_mask(darkness, smoothing_px, opening_px):
    """The body: the largest blob of smoothed darkness above half its plateau.

    A first pass at half the 99.9th percentile finds the blob; the plateau is the median
    darkness inside it, and the second pass thresholds at half of that, where a blurred
    edge crosses the true one.
    """
    smooth = cv2.GaussianBlur(darkness, (0, 0), smoothing_px)
    top = _upper_percentile(smooth, 99.9)
    if top <= 0:
        return None
    blob = _largest_blob(smooth > 0.5 * top, opening_px)
    if blob is None:
        return None
    return _largest_blob(smooth > 0.5 * np.median(smooth[blob]), opening_px)


def _upper_percentile(image, percent):
    """``np.percentile(image, percent)`` of a finite float32 image (h, w), linear method, the
    same to the bit, for a ``percent`` in the upper tail: the sorted values at ⌊v⌋ and ⌊v⌋ + 1,
    v = (n − 1) percent/100, interpolated in float32 with the weights 1 − γ and γ (γ = v − ⌊v⌋,
    rounded from float64), as NumPy's ``_lerp`` does. The two are found among the n − ⌊v⌋
    largest values by a compiled heap in one pass: for the body's 99.9th percentile of a
    256 × 256 frame 0.06 ms, against 0.6 ms for NumPy's partition of a copy (the same to the
    bit: unit test)."""
    values = image.ravel()
    virtual = (values.size - 1) * (percent / 100)
    below = math.floor(virtual)
    if not 0 <= below < values.size - 1:
        raise ValueError(f"percentile {percent} of {values.size} values has no upper neighbour")
    low, high = _largest_two_of_top(values, values.size - below)
    gamma = virtual - below
    difference = high - low
    if gamma >= 0.5:
        return high - difference * np.float32(1.0 - gamma)
    return low + difference * np.float32(gamma)


@njit(cache=True)
def _largest_two_of_top(values, count):
    """(the count-th largest, the (count − 1)-th largest) of ``values`` (n,), count ≥ 2:
    the ``count`` largest kept in a min-heap, whose root is the first and whose smaller
    child of the root, once the root is set aside, the second."""
    heap = np.empty(count, values.dtype)
    size = 0
    for value in values:
        if size < count:
            # sift up
            k = size
            size += 1
            while k > 0 and heap[(k - 1) // 2] > value:
                heap[k] = heap[(k - 1) // 2]
                k = (k - 1) // 2
            heap[k] = value
        elif value > heap[0]:
            # replace the root and sift down
            k = 0
            while True:
                child = 2 * k + 1
                if child >= count:
                    break
                if child + 1 < count and heap[child + 1] < heap[child]:
                    child += 1
                if heap[child] >= value:
                    break
                heap[k] = heap[child]
                k = child
            heap[k] = value
    second = heap[1] if count == 2 or heap[1] <= heap[2] else heap[2]
    return heap[0], second


def _largest_blob(mask, opening_px):
    opened = cv2.morphologyEx(mask.astype(np.uint8), cv2.MORPH_OPEN, _disc(opening_px))
    # the same labels as connectedComponentsWithStats gives, and its areas counted from
    # them: OpenCV's statistics made the labelling seven times as long (0.56 ms a frame)
    count, labels = cv2.connectedComponents(opened, connectivity=8)
    if count < 2:
        return None
    return labels == 1 + np.argmax(np.bincount(labels.ravel(), minlength=count)[1:])


def _ridge_strength(darkness, scale_px):
    """σ² · max(0, −λ_min) of the Hessian of the Gaussian-smoothed darkness (bright ridges),
    (h, w) float32 as the darkness (h, w): the second derivatives are 3 × 3 Sobel
    differences over their weight 4, and λ_min = (dxx + dyy)/2 − √((dxx − dyy)²/4 + dxy²)."""
    smooth = cv2.GaussianBlur(darkness, (0, 0), scale_px)
    dxx, dyy, dxy = (cv2.Sobel(smooth, cv2.CV_32F, dx, dy, ksize=3, scale=0.25) for dx, dy in ((2, 0), (0, 2), (1, 1)))
    return _ridge_from_hessian(dxx, dyy, dxy, np.float32(scale_px**2))


@njit(cache=True)
def _ridge_from_hessian(dxx, dyy, dxy, weight):
    """weight · max(0, −λ_min) of the Hessian (dxx, dyy, dxy), each (h, w) float32, per
    pixel in one pass: (h, w) float32. Every operation is in float32, in the order that
    NumPy's array expression of :func:`_ridge_strength` took, so the result is the same to
    the bit (unit test); the expression made ten temporary frames, and measuring a video's
    blur (:func:`line_scale_um`, 53 scales on 16 frames) took 1.3 times as long with it."""
    out = np.empty_like(dxx)
    half, quarter, zero = np.float32(0.5), np.float32(0.25), np.float32(0.0)
    for i in range(dxx.shape[0]):
        for j in range(dxx.shape[1]):
            difference = dxx[i, j] - dyy[i, j]
            lowest = half * (dxx[i, j] + dyy[i, j]) - np.sqrt(quarter * (difference * difference)
                                                               + dxy[i, j] * dxy[i, j])
            # max(0, −λ) as np.maximum(0.0, ·) gives it: −λ itself where it is −0 or NaN
            negated = -lowest
            out[i, j] = weight * (zero if negated < zero else negated)
    return out


def _hysteresis(ridge, high, low, body_zone):
    """Pixels above ``low`` × max connected to pixels above ``high`` × max; the component
    touching ``body_zone`` with the most pixels, or None."""
    peak = ridge.max()
    if peak <= 0:
        return None
    # closing bridges the gaps that motion blur leaves in a fast-moving flagellum
    candidate = cv2.morphologyEx((ridge > low * peak).astype(np.uint8), cv2.MORPH_CLOSE, _disc(1))
    count, labels = cv2.connectedComponents(candidate, connectivity=8)
    seeded = np.unique(labels[ridge > high * peak])
    touching = np.unique(labels[body_zone & (labels > 0)])
    candidates = np.intersect1d(seeded[seeded > 0], touching)
    if len(candidates) == 0:
        return None
    sizes = np.bincount(labels.ravel(), minlength=count)[candidates]
    return labels == candidates[np.argmax(sizes)]


@njit(cache=True)
def _thin(image):
    """Zhang & Suen (1984) thinning of a binary uint8 image to a one-pixel skeleton."""
    img = image.copy()
    h, w = img.shape
    changed = True
    while changed:
        changed = False
        for step in range(2):
            remove = []
            for y in range(1, h - 1):
                for x in range(1, w - 1):
                    if img[y, x] == 0:
                        continue
                    p = (img[y - 1, x], img[y - 1, x + 1], img[y, x + 1], img[y + 1, x + 1],
                         img[y + 1, x], img[y + 1, x - 1], img[y, x - 1], img[y - 1, x - 1])
                    neighbours = 0
                    transitions = 0
                    for k in range(8):
                        neighbours += p[k]
                        if p[k] == 0 and p[(k + 1) % 8] == 1:
                            transitions += 1
                    if neighbours < 2 or neighbours > 6 or transitions != 1:
                        continue
                    if step == 0:
                        if p[0] * p[2] * p[4] == 0 and p[2] * p[4] * p[6] == 0:
                            remove.append((y, x))
                    else:
                        if p[0] * p[2] * p[6] == 0 and p[0] * p[4] * p[6] == 0:
                            remove.append((y, x))
            for y, x in remove:
                img[y, x] = 0
            if len(remove) > 0:
                changed = True
    return img


_CROSS = cv2.getStructuringElement(cv2.MORPH_CROSS, (3, 3))


def _longest_path_from(skeleton, body_zone):
    """Skeleton pixels (k, 2) as (x, y) from the one nearest the body along the longest
    geodesic (breadth-first, 8-connected), or None."""
    ys, xs = np.nonzero(skeleton)
    if len(xs) == 0:
        return None
    inside = np.flatnonzero(body_zone[ys, xs])
    if len(inside):
        nearest = inside[0]
    else:
        # the zone pixel nearest a pixel outside the zone has a 4-neighbour outside it (the
        # neighbour towards the pixel would be nearer), so only those need be searched
        edge = body_zone & ~cv2.erode(body_zone.astype(np.uint8), _CROSS).astype(bool)
        edge_y, edge_x = np.nonzero(edge)
        nearest = _nearest_to(xs, ys, edge_x, edge_y)
    return _breadth_first_path(skeleton, ys[nearest], xs[nearest])


@njit(cache=True)
def _breadth_first_path(skeleton, start_y, start_x):
    """The path (k, 2) as (x, y) from (start_x, start_y) to the pixel of ``skeleton`` (h, w)
    that a breadth-first search over its nonzero 8-neighbours reaches last, neighbours
    taken row by row from the top left: a farthest pixel, and the path to it a shortest one.
    Compiled: as a Python loop over a dict of parents it took 3 % of the tracking."""
    h, w = skeleton.shape
    parent = np.full(h * w, -2, np.int64)  # −2 unvisited, −1 the start
    queue = np.empty(h * w, np.int64)
    start = start_y * w + start_x
    parent[start] = -1
    queue[0] = start
    head, tail = 0, 1
    last = start
    while head < tail:
        last = queue[head]
        head += 1
        y, x = last // w, last % w
        for dy in range(-1, 2):
            for dx in range(-1, 2):
                ny, nx = y + dy, x + dx
                if (dy != 0 or dx != 0) and 0 <= ny < h and 0 <= nx < w and skeleton[ny, nx] != 0 \
                        and parent[ny * w + nx] == -2:
                    parent[ny * w + nx] = last
                    queue[tail] = ny * w + nx
                    tail += 1
    length = 0
    node = last
    while node != -1:
        length += 1
        node = parent[node]
    path = np.empty((length, 2), np.int64)
    node = last
    for k in range(length - 1, -1, -1):
        path[k, 0], path[k, 1] = node % w, node // w
        node = parent[node]
    return path


@njit(cache=True)
def _nearest_to(xs, ys, zone_x, zone_y):
    """Index of the first of the pixels (xs, ys) (k,) nearest to any of (zone_x, zone_y) (z,)."""
    best, nearest = np.inf, 0
    for i in range(xs.shape[0]):
        for j in range(zone_x.shape[0]):
            squared = (xs[i] - zone_x[j]) ** 2 + (ys[i] - zone_y[j]) ** 2
            if squared < best:
                best, nearest = squared, i
    return nearest


def _normals(points):
    tangent = np.gradient(points, axis=0)
    tangent /= np.maximum(np.linalg.norm(tangent, axis=1, keepdims=True), 1e-12)
    return np.column_stack([-tangent[:, 1], tangent[:, 0]])


def _refine_along(points, image, directions):
    """Move each point (k, 2) along its unit direction (k, 2) to the sub-pixel maximum of
    ``image``: the vertex of the parabola through the image at −1, 0, +1 px (at most ½ px)."""
    offset = _parabola_steps(lambda at: _sample(image, at), points, directions)
    return points + offset[:, None] * directions


def _parabola_steps(value_at, points, directions, sweeps=1):
    """Offsets (k,) along the unit directions (k, 2) from points (k, 2) to the maxima of
    ``value_at`` (a function of points (k, 2), giving (k,)): ``sweeps`` parabola steps,
    each through the values at −1, 0, +1 px about the current offset (at most ½ px)."""
    offset = np.zeros(len(points))
    for _ in range(sweeps):
        centre = points + offset[:, None] * directions
        left, middle, right = (value_at(centre + o * directions) for o in (-1.0, 0.0, 1.0))
        offset = offset + _parabola_vertex(left, middle, right)
    return offset


def _sample(image, points):
    """Bilinear samples of ``image`` at points (k, 2) px, (k,)."""
    return cv2.remap(image, points[:, 0].astype(np.float32)[None], points[:, 1].astype(np.float32)[None],
                     cv2.INTER_LINEAR)[0]


def _parabola_vertex(left, centre, right):
    """Offset (…) in [−½, ½] of the vertex of the parabola through (−1, left), (0, centre),
    (1, right); 0 where it is not a maximum."""
    curvature = left - 2 * centre + right
    offset = np.where(curvature < 0, 0.5 * (left - right) / np.where(curvature < 0, curvature, -1.0), 0.0)
    return np.clip(offset, -0.5, 0.5)


def _ridge_centres(points, profile, sweeps=3):
    """The skeleton's points (k, 2) moved across the path to the maxima of ``profile``:
    parabola steps along the normals of the current curve, repeated ``sweeps`` times so
    that each point converges to the maximum rather than one step towards it."""
    for _ in range(sweeps):
        points = _refine_along(points, profile, _normals(points))
    return points


#: the tip is followed in steps of this many px, refined across at each
_TIP_STEP_PX = 0.5
#: the line's darkness near the tip is the median of the profile over this many px of path
_TIP_REFERENCE_PX = 6.0


def _follow_tip(points, profile, side_px, max_steps=40):
    """The path (k, 2) px trimmed or extended at its tip to where ``profile`` falls halfway
    from the line's darkness just before the tip to the background beside it.

    The profile along a line's blurred end is b + c Φ((L − x)/σ) for a line of darkness c
    on a background b ending at x = L, so this half-level lies at the end whatever the
    blur; the faint, motion-blurred tip is lost to the ridge thresholds before that. The
    background is the median of the profile ``side_px`` to either side of the path's last
    stretch: not zero, as the darkness is clipped at zero and its noise so biased upwards.
    Points past the half-level are dropped; then the path is continued along its
    tangent, each step re-centred across, until the profile falls below it, the end
    placed between the last two steps by linear interpolation. None if the trimmed
    path's last point is still below the level.
    """
    values = _sample(profile, points)
    keep = len(points)
    # the line's level is taken before the tip: re-taken after each trim of a path that overshot
    for _ in range(3):
        tail = points[:keep]
        arclength = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(tail, axis=0), axis=1))])
        near_tip = arclength >= arclength[-1] - _TIP_REFERENCE_PX
        normals = _normals(tail)[near_tip]
        beside = np.concatenate([_sample(profile, tail[near_tip] + sign * side_px * normals) for sign in (-1, 1)])
        half = 0.5 * (np.median(values[:keep][near_tip]) + np.median(beside))
        while keep > 3 and values[keep - 1] < half:
            keep -= 1
    value = values[keep - 1]
    if value < half:
        # a trace that never reaches its own line's level (a stub on a gradient): its
        # end cannot be placed between a step above the level and one below it
        return None
    points = list(points[:keep])
    for _ in range(max_steps):
        tangent = points[-1] - points[-3]
        tangent /= max(np.linalg.norm(tangent), 1e-12)
        candidate = points[-1] + _TIP_STEP_PX * tangent
        normal = np.array([[-tangent[1], tangent[0]]])
        candidate = _refine_along(candidate[None], profile, normal)[0]
        next_value = _sample(profile, candidate[None])[0]
        if next_value < half:
            fraction = (value - half) / max(value - next_value, 1e-12)
            points.append(points[-1] + fraction * (candidate - points[-1]))
            break
        points.append(candidate)
        value = next_value
    return np.array(points)


#: the model line of :func:`_unblur` is sampled this finely (px), well below its σ
_MODEL_STEP_PX = 0.25


def _unblur(points, sigma_px, resolution_px, iterations=3):
    """The curve (k, 2) px whose blurred image has its ridge at ``points``.

    A curved line blurred by a Gaussian of σ has its darkness ridge inside the bend, by
    ≈ σ²κ/2 for curvature κ and more at bends of radius ≲ 2σ: the tracked crests are too
    low. The line is modelled as a chain of Gaussians of σ = ``sigma_px`` (its own image
    width and the profile's smoothing together), M(x) = Σ_j Δs_j exp(−|x − c_j|²/2σ²)
    over points c_j of the curve c = p − u n, p the tracked points and n their normals.
    The shift u is found by iterating u ← u − S(u − δ(c)), δ(c) the offset of M's ridge
    from c along n, until M's ridge lies on p.

    S is a Gaussian smoothing along the path of width ``resolution_px`` (the image's blur
    σ_l: no finer detail of the line survives in it), because the correction undoes a
    blur. Unsmoothed (u ← δ(c)), each step adds the tracked points' pixel-scale noise
    again, which the blurred model cannot follow: three steps made it four times larger,
    and the flagellum 1–2 % too long.

    The step is a fixed-point one, not a Newton one: near a bend of radius ≈ σ the ridge
    moves several times faster than the line, and a step that followed it would amplify
    the noise as much (on the low-SNR videos it lengthened the flagellum by 3 %). So the
    correction is exact to 0.03 px for bends of radius ≥ 2.3σ (unit test against the
    Bessel profile of a blurred ring), leaves 40 % of the shift at 1.9σ, and bends of
    radius below 1.4σ image as a blob with no ridge to undo. The ends keep their positions
    along the path; only the offsets across change.
    """
    normals = _normals(points)
    arclength = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(points, axis=0), axis=1))])
    smoothing = np.exp(-0.5 * ((arclength[:, None] - arclength[None, :]) / resolution_px) ** 2)
    smoothing /= smoothing.sum(axis=1, keepdims=True)
    shift = np.zeros(len(points))
    for _ in range(iterations):
        curve = points - shift[:, None] * normals
        offsets = _model_ridge_offsets(curve, normals, _resample(curve, _MODEL_STEP_PX), sigma_px)
        shift -= smoothing @ (shift - offsets)
    return points - shift[:, None] * normals


def _model_ridge_offsets(points, normals, line, sigma_px, sweeps=3):
    """Offsets (k,) px along the unit normals (k, 2) from ``points`` (k, 2) to the maxima
    of the model darkness of the curve sampled at ``line`` (m, 2) px, blurred by σ."""
    spacing = np.linalg.norm(np.gradient(line, axis=0), axis=1)
    line = np.ascontiguousarray(line, dtype=float)
    return _parabola_steps(lambda at: _chain_darkness(np.ascontiguousarray(at, dtype=float), line, spacing, sigma_px),
                           points, normals, sweeps)


#: the model line's points are visited in runs of this many, each skipped whole when its
#: bounding box lies beyond the cutoff of :func:`_chain_darkness`
_CHAIN_RUN = 16


@njit(cache=True)
def _chain_darkness(at, line, spacing, sigma_px):
    """The model darkness M(x) = Σ_j Δs_j exp(−|x − c_j|²/2σ²) of a chain of Gaussians at
    ``line`` (m, 2) px with weights ``spacing`` (m,), at the points ``at`` (k, 2): (k,).
    Terms below e^−37 (8.5e-17) of the largest are left out, which leaves the sum the same
    to round-off. A loop, not an (k, m, 2) array of differences: this was the tracker's
    hottest line, half of its time. A run of :data:`_CHAIN_RUN` points whose bounding box
    is beyond the cutoff is skipped without visiting its points: rounding is monotonic,
    so each of its terms would have been left out too, and the sum is the same to the bit.
    """
    m = line.shape[0]
    runs = (m + _CHAIN_RUN - 1) // _CHAIN_RUN
    box = np.empty((runs, 4))  # x min, x max, y min, y max
    for r in range(runs):
        part = line[r * _CHAIN_RUN:min(m, (r + 1) * _CHAIN_RUN)]
        box[r, 0], box[r, 1] = part[:, 0].min(), part[:, 0].max()
        box[r, 2], box[r, 3] = part[:, 1].min(), part[:, 1].max()
    out = np.empty(at.shape[0])
    cutoff = 74.0 * sigma_px**2
    for i in range(at.shape[0]):
        x, y = at[i, 0], at[i, 1]
        total = 0.0
        for r in range(runs):
            gap_x = max(box[r, 0] - x, x - box[r, 1], 0.0)
            gap_y = max(box[r, 2] - y, y - box[r, 3], 0.0)
            if gap_x * gap_x + gap_y * gap_y >= cutoff:
                continue
            for j in range(r * _CHAIN_RUN, min(m, (r + 1) * _CHAIN_RUN)):
                dx = x - line[j, 0]
                dy = y - line[j, 1]
                squared = dx * dx + dy * dy
                if squared < cutoff:
                    total += spacing[j] * np.exp(-0.5 * squared / sigma_px**2)
        out[i] = total
    return out


_MIN_KNOT_SPACING_PX = 0.1


def _resample(points, step_px):
    """A cubic spline through points (k, 2) in chord length, resampled every ``step_px`` of
    its arclength (interpolating, not smoothing: smoothing would cut the sharp crests).

    Points closer than ``_MIN_KNOT_SPACING_PX`` to the previous knot are left out (the last
    point is kept in place of its predecessor): such knots carry no shape, and where the
    path turns between them the spline's slope grows as their spacing shrinks. The spline
    is :func:`_spline_resample`'s.
    """
    knots = [0]
    xs, ys = points[:, 0].tolist(), points[:, 1].tolist()  # floats: this loop is hot
    for index in range(1, len(points)):
        dx, dy = xs[index] - xs[knots[-1]], ys[index] - ys[knots[-1]]
        if math.sqrt(dx * dx + dy * dy) > _MIN_KNOT_SPACING_PX:
            knots.append(index)
    if knots[-1] != len(points) - 1:
        if len(knots) > 1:
            knots[-1] = len(points) - 1
        else:
            knots.append(len(points) - 1)
    return _spline_resample(np.ascontiguousarray(points[knots], dtype=float), float(step_px))


@njit(cache=True)
def _spline_resample(points, step_px):
    """The not-a-knot cubic spline through ``points`` (n, 2), n ≥ 2, parametrised by chord
    length (slopes: :func:`leishsim.geometry.spline.not_a_knot_slopes`, the spline of
    ``scipy.interpolate.CubicSpline``'s default), resampled at equal arclength steps of
    ``step_px`` from its start: (k, 2). Compiled: scipy's set-up was a fifth of the
    tracker's time. The arclength is measured on the spline evaluated at 8n points, between
    which it is linear.
    """
    n = points.shape[0]
    dx = np.empty(n - 1)
    slope = np.empty((n - 1, 2))
    for i in range(n - 1):
        dx[i] = math.sqrt((points[i + 1, 0] - points[i, 0]) ** 2 + (points[i + 1, 1] - points[i, 1]) ** 2)
        for d in range(2):
            slope[i, d] = (points[i + 1, d] - points[i, d]) / dx[i]
    x = np.empty(n)
    x[0] = 0.0
    for i in range(n - 1):
        x[i + 1] = x[i] + dx[i]
    s = not_a_knot_slopes(x, dx, slope)
    # the cubic on chord i in powers of the distance u from its start, c0 + c1 u + c2 u² + c3 u³
    samples = 8 * n
    fine = np.empty((samples, 2))
    interval = 0
    spacing = x[n - 1] / (samples - 1)
    for k in range(samples):
        at = k * spacing if k < samples - 1 else x[n - 1]  # as np.linspace
        while interval < n - 2 and at >= x[interval + 1]:
            interval += 1
        u = at - x[interval]
        h = dx[interval]
        for d in range(2):
            excess = (s[interval, d] + s[interval + 1, d] - 2.0 * slope[interval, d]) / h
            fine[k, d] = points[interval, d] + u * (s[interval, d] + u * (
                (slope[interval, d] - s[interval, d]) / h - excess + u * excess / h))
    length = np.empty(samples)
    length[0] = 0.0
    for k in range(1, samples):
        length[k] = length[k - 1] + math.sqrt((fine[k, 0] - fine[k - 1, 0]) ** 2 + (fine[k, 1] - fine[k - 1, 1]) ** 2)
    targets = np.arange(0.0, length[-1] + 1e-9, step_px)
    out = np.empty((len(targets), 2))
    for d in range(2):
        out[:, d] = np.interp(targets, length, fine[:, d])
    return out
