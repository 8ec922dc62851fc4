"""The phase portrait of a computed beat-averaged field: interpolation, trajectories, fixed points.

The field F(h, θ), G(h, θ) of :mod:`leishsim.analysis.phase_plane` is known on a
rectangular grid, NaN where the configuration is masked. Between grid points it is
interpolated bilinearly, which keeps it continuous and makes each grid cell's
nullclines and fixed points explicit: in a cell with corners (h_i, θ_j) … (h_i+1, θ_j+1)
and local coordinates (s, t) ∈ [0, 1]², F = a + b s + c t + d s t, and likewise G.
Trajectories of ḣ = F, θ̇ = G are integrated on the interpolant with the classical
Runge–Kutta method; θ = 0 and θ = π are invariant (G vanishes there by symmetry).
"""

from dataclasses import dataclass

import numpy as np
import pandas as pd

TRAJECTORY_ENDS = ("duration", "contact", "far field", "grid edge")


@dataclass(frozen=True)
class PlanarField:
    """F and G on a grid: ``h`` (m,), ``theta`` (k,) increasing; ``hdot``, ``thetadot`` (m, k),
    NaN where masked; ``contact`` (k,), the height of the masked region's edge at each θ."""

    h: np.ndarray
    theta: np.ndarray
    hdot: np.ndarray
    thetadot: np.ndarray
    contact: np.ndarray

    @classmethod
    def from_frame(cls, frame):
        """From a merged phase-plane table (columns h, theta, hdot, thetadot, min_gap)."""
        h = np.unique(frame["h"].to_numpy())
        theta = np.unique(frame["theta"].to_numpy())
        if len(frame) != len(h) * len(theta):
            raise ValueError(f"phase-plane table is not a full grid: {len(frame)} rows for "
                             f"{len(h)} heights × {len(theta)} angles")
        grid = frame.sort_values(["h", "theta"])
        shape = (len(h), len(theta))
        lowest = (grid["h"] - grid["min_gap"]).to_numpy().reshape(shape)[0]
        return cls(h, theta, grid["hdot"].to_numpy().reshape(shape), grid["thetadot"].to_numpy().reshape(shape),
                   lowest)

    def _cell(self, h, theta):
        i = np.searchsorted(self.h, h, side="right") - 1
        j = np.searchsorted(self.theta, theta, side="right") - 1
        i = min(max(i, 0), len(self.h) - 2)
        j = min(max(j, 0), len(self.theta) - 2)
        s = (h - self.h[i]) / (self.h[i + 1] - self.h[i])
        t = (theta - self.theta[j]) / (self.theta[j + 1] - self.theta[j])
        return i, j, s, t

    def inside(self, h, theta):
        return self.h[0] <= h <= self.h[-1] and self.theta[0] <= theta <= self.theta[-1]

    def exit_reason(self, h, theta):
        """Why the field is unknown at (h, θ): "far field" above the grid, "grid edge" beside
        or below it, else "contact" (a cell with a masked corner)."""
        if h > self.h[-1]:
            return "far field"
        if not self.inside(h, theta):
            return "grid edge"
        return "contact"

    def velocity(self, h, theta):
        """Bilinear (ḣ, θ̇) at (h, θ); NaN outside the grid or in a cell with a masked corner."""
        if not self.inside(h, theta):
            return np.nan, np.nan
        i, j, s, t = self._cell(h, theta)
        weights = np.array([(1 - s) * (1 - t), s * (1 - t), (1 - s) * t, s * t])
        out = []
        for values in (self.hdot, self.thetadot):
            corners = np.array([values[i, j], values[i + 1, j], values[i, j + 1], values[i + 1, j + 1]])
            out.append(float(weights @ corners))
        return tuple(out)


def trajectory(field, h0, theta0, *, duration, step):
    """Solution of ḣ = F, θ̇ = G on the interpolated ``field`` from (h0, θ0).

    Classical RK4 with a fixed ``step``, until ``duration`` or until the next step would
    need the field where it is unknown: in a masked cell ("contact"), above the grid
    ("far field") or beside it ("grid edge"). Returns (DataFrame with columns t, h,
    theta; the reason it ended, one of :data:`TRAJECTORY_ENDS`).
    """
    state = np.array([h0, theta0], dtype=float)
    rows = [(0.0, *state)]

    def rate(x):
        return np.array(field.velocity(*x))

    t = 0.0
    while t < duration - 1e-12:
        dt = min(step, duration - t)
        stages = []
        for fraction in (0.0, 0.5, 0.5, 1.0):
            point = state + fraction * dt * stages[-1] if stages else state
            k = rate(point)
            if not np.all(np.isfinite(k)):
                return pd.DataFrame(rows, columns=["t", "h", "theta"]), field.exit_reason(*point)
            stages.append(k)
        k1, k2, k3, k4 = stages
        state, t = state + dt / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4), t + dt
        rows.append((t, *state))
    return pd.DataFrame(rows, columns=["t", "h", "theta"]), "duration"


def _bilinear_roots(f, g):
    """Roots in [0, 1]² of two bilinear forms given by their corner values (f00, f10, f01, f11)."""
    def coefficients(v):
        return v[0], v[1] - v[0], v[2] - v[0], v[3] - v[2] - v[1] + v[0]

    a1, b1, c1, d1 = coefficients(f)
    a2, b2, c2, d2 = coefficients(g)
    # eliminate s from a + b s + c t + d s t = 0: s = −(a + c t)/(b + d t)
    quadratic = np.array([c2 * d1 - c1 * d2, a2 * d1 + c2 * b1 - a1 * d2 - c1 * b2, a2 * b1 - a1 * b2])
    roots = []
    for t in np.roots(quadratic) if np.any(quadratic[:2]) else []:
        if abs(t.imag) > 1e-12 or not -1e-12 <= t.real <= 1 + 1e-12:
            continue
        t = t.real
        denominator = b1 + d1 * t
        s = -(a1 + c1 * t) / denominator if abs(denominator) > 1e-300 else -(a2 + c2 * t) / (b2 + d2 * t)
        if -1e-12 <= s <= 1 + 1e-12:
            roots.append((s, t))
    return roots


def fixed_points(field):
    """Zeros of the interpolated field (F = G = 0) in unmasked cells, with their linear type.

    Returns a DataFrame with columns h, theta, trace, determinant, kind (stable node or
    focus, unstable node or focus, saddle), one row per zero; empty if there is none.
    """
    rows = []
    for i in range(len(field.h) - 1):
        for j in range(len(field.theta) - 1):
            f = np.array([field.hdot[i, j], field.hdot[i + 1, j], field.hdot[i, j + 1], field.hdot[i + 1, j + 1]])
            g = np.array([field.thetadot[i, j], field.thetadot[i + 1, j], field.thetadot[i, j + 1],
                          field.thetadot[i + 1, j + 1]])
            if not (np.all(np.isfinite(f)) and np.all(np.isfinite(g))):
                continue
            if f.min() > 0 or f.max() < 0 or g.min() > 0 or g.max() < 0:
                continue
            dh, dtheta = field.h[i + 1] - field.h[i], field.theta[j + 1] - field.theta[j]
            for s, t in _bilinear_roots(f, g):
                jacobian = np.array([
                    [((f[1] - f[0]) * (1 - t) + (f[3] - f[2]) * t) / dh, ((f[2] - f[0]) * (1 - s) + (f[3] - f[1]) * s) / dtheta],
                    [((g[1] - g[0]) * (1 - t) + (g[3] - g[2]) * t) / dh, ((g[2] - g[0]) * (1 - s) + (g[3] - g[1]) * s) / dtheta],
                ])
                trace, determinant = np.trace(jacobian), np.linalg.det(jacobian)
                rows.append({"h": field.h[i] + s * dh, "theta": field.theta[j] + t * dtheta, "trace": trace,
                             "determinant": determinant, "kind": _linear_type(trace, determinant)})
    return pd.DataFrame(rows, columns=["h", "theta", "trace", "determinant", "kind"])


def _linear_type(trace, determinant):
    if determinant < 0:
        return "saddle"
    stability = "stable" if trace < 0 else "unstable"
    return f"{stability} {'focus' if trace * trace < 4 * determinant else 'node'}"


def sample_trajectories(field, starts, *, duration, step):
    """:func:`trajectory` from each start (θ/π, h): one DataFrame with columns
    trajectory (its index), t, h, theta, end (the reason it ended)."""
    frames = []
    for k, (theta_over_pi, h) in enumerate(starts):
        path, end = trajectory(field, h, np.pi * theta_over_pi, duration=duration, step=step)
        frames.append(path.assign(trajectory=k, end=end))
    return pd.concat(frames, ignore_index=True)[["trajectory", "t", "h", "theta", "end"]]


def theta_nullcline(field):
    """Crossings of θ̇ = 0 along each grid row, away from θ = 0 and π (where θ̇ vanishes by
    symmetry): DataFrame with columns h, theta, dG_dtheta (the slope of θ̇ across it:
    negative where nearby orientations turn towards it) and hdot (ḣ there).
    """
    rows = []
    interior = np.sin(field.theta) > 1e-9
    for i, h in enumerate(field.h):
        g, f = field.thetadot[i], field.hdot[i]
        for j in range(len(field.theta) - 1):
            if not (interior[j] and interior[j + 1]) or not np.all(np.isfinite(g[j:j + 2])):
                continue
            if g[j] == 0.0 or g[j] * g[j + 1] < 0:
                weight = g[j] / (g[j] - g[j + 1])
                step = field.theta[j + 1] - field.theta[j]
                rows.append({"h": h, "theta": field.theta[j] + weight * step,
                             "dG_dtheta": (g[j + 1] - g[j]) / step,
                             "hdot": (1 - weight) * f[j] + weight * f[j + 1]})
    return pd.DataFrame(rows, columns=["h", "theta", "dG_dtheta", "hdot"])


def h_nullcline(field):
    """Crossings of ḣ = 0 along each grid column (h varies, θ fixed): DataFrame with columns
    h, theta, dF_dh (the slope of ḣ across it: negative where nearby heights move towards
    it) and thetadot (θ̇ there)."""
    rows = []
    for j, theta in enumerate(field.theta):
        f, g = field.hdot[:, j], field.thetadot[:, j]
        for i in range(len(field.h) - 1):
            if not np.all(np.isfinite(f[i:i + 2])):
                continue
            if f[i] == 0.0 or f[i] * f[i + 1] < 0:
                weight = f[i] / (f[i] - f[i + 1])
                step = field.h[i + 1] - field.h[i]
                rows.append({"h": field.h[i] + weight * step, "theta": theta, "dF_dh": (f[i + 1] - f[i]) / step,
                             "thetadot": (1 - weight) * g[i] + weight * g[i + 1]})
    return pd.DataFrame(rows, columns=["h", "theta", "dF_dh", "thetadot"])


#: The window near the parallel and the wall where :func:`plane_summary` reads the
#: nullclines: θ/π within 0.5 ± ``PARALLEL_HALF_WIDTH``, h ≤ ``NEAR_WALL_H``.
PARALLEL_HALF_WIDTH, NEAR_WALL_H = 0.1, 0.8


def _near_parallel_wall(table):
    return table[(np.abs(table["theta"] / np.pi - 0.5) <= PARALLEL_HALF_WIDTH + 1e-9) & (table["h"] <= NEAR_WALL_H)]


def plane_summary(frame, trajectories, points):
    """Key numbers of one phase plane: grid, averaging errors, fixed points, where trajectories go.

    ``frame``: the merged field table; ``trajectories``: :func:`sample_trajectories`;
    ``points``: :func:`fixed_points`. "uncertain_sign_fraction" is the share of solved
    points where |θ̇| does not exceed its averaging-error estimate. The ``parallel_…`` keys
    read the nullclines near the parallel and the wall (:data:`PARALLEL_HALF_WIDTH`,
    :data:`NEAR_WALL_H`): the lowest and highest ḣ on the θ-nullcline there, the points of
    the h-nullcline (ḣ = 0 along the grid's columns) and the fixed points, where the two
    cross.
    """
    # θ̇ vanishes by symmetry at θ = 0 and π, which says nothing of the averaging error
    solved = frame[~frame["masked"] & (np.sin(frame["theta"]) > 1e-9)]
    field = PlanarField.from_frame(frame)
    nullcline = theta_nullcline(field)
    parallel = _near_parallel_wall(nullcline)
    lowest = nullcline.loc[nullcline["h"].idxmin()] if len(nullcline) else None
    ends = trajectories.groupby("trajectory").tail(1)
    contact = ends[ends["end"] == "contact"]
    counts = ends["end"].value_counts()
    return {
        "grid_points": len(frame),
        "masked_points": int(frame["masked"].sum()),
        "max_hdot_error": float(solved["hdot_error"].max()),
        "max_thetadot_error": float(solved["thetadot_error"].max()),
        "median_thetadot_error": float(solved["thetadot_error"].median()),
        "min_abs_thetadot": float(solved["thetadot"].abs().min()),
        "uncertain_sign_fraction": float((solved["thetadot"].abs() <= solved["thetadot_error"]).mean()),
        "fixed_points": len(points),
        "fixed_point_kinds": "; ".join(f"{row.kind} at (θ/π, h) = ({row.theta / np.pi:.3f}, {row.h:.3f})"
                                       for row in points.itertuples()) or "none",
        "trajectories": len(ends),
        **{f"ending_{end.replace(' ', '_')}": int(counts.get(end, 0)) for end in TRAJECTORY_ENDS},
        "theta_nullcline_attracting": bool(len(nullcline)) and bool((nullcline["dG_dtheta"] < 0).all()),
        "theta_nullcline_repelling": bool(len(nullcline)) and bool((nullcline["dG_dtheta"] > 0).all()),
        "theta_nullcline_hdot_max": float(nullcline["hdot"].max()) if len(nullcline) else np.nan,
        "theta_nullcline_hdot_min": float(nullcline["hdot"].min()) if len(nullcline) else np.nan,
        "theta_nullcline_lowest_h": float(lowest["h"]) if lowest is not None else np.nan,
        "theta_nullcline_lowest_theta_over_pi": float(lowest["theta"] / np.pi) if lowest is not None else np.nan,
        "parallel_theta_nullcline_hdot_min": float(parallel["hdot"].min()) if len(parallel) else np.nan,
        "parallel_theta_nullcline_hdot_max": float(parallel["hdot"].max()) if len(parallel) else np.nan,
        "parallel_h_nullcline_points": len(_near_parallel_wall(h_nullcline(field))),
        "parallel_fixed_points": len(_near_parallel_wall(points)),
        "contact_theta_over_pi_mean": float(contact["theta"].mean() / np.pi) if len(contact) else np.nan,
        "contact_h_mean": float(contact["h"].mean()) if len(contact) else np.nan,
    }
