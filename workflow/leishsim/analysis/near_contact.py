"""Near-contact accuracy: the beat-averaged (ḣ, θ̇, ψ̇) at gaps below 0.01, under refinement.

The phase planes and the roll-rate map are evaluated down to gaps of a few thousandths,
where the flagellum (radius 0.015, elements about 0.016 around by 0.05 along at the
study's mesh) is closer to the wall than its own element size, and the wall image of
each element is nearly singular. Whether the production discretisation resolves that
gap flow is a question for refinement: at a few frozen configurations just above the
contact height (:func:`~leishsim.analysis.phase_plane.contact_height`) the beat-averaged
rates of :func:`~leishsim.analysis.beat_plane.configuration_rates` (ḣ, θ̇ and the roll
rate ψ̇; at ψ = 0 these are F, G of :mod:`leishsim.analysis.phase_plane`, and ψ̇
vanishes by symmetry) are recomputed

- on a sequence of flagellum meshes [points per band, bands, cap rings], the production
  mesh first, with the production quadrature, and
- on the production mesh with a refined near-field quadrature (the subdivision that the
  wall image shares; settings that change :data:`~leishsim.stokes.assembly.DEFAULT_QUADRATURE`).

The height of a configuration is fixed by the production swimmer, so every level solves
the same (h, θ, ψ); the curved elements follow the exact tube, so the gap changes little
between meshes, and each row records its own.

Only the phases that nearly touch need the fine meshes. The beat average is split into
the parts of the near phases (gap of the production swimmer below ``refine_below_gap``)
and of the far ones, v = v_near + v_far with v_part = (1/n) Σ_{k in part} v_k. The near
part is solved on every mesh; the far part on the first :data:`FAR_MESHES` only, the
fewest that show an order, and a finer level takes its far part from the last of them.
The finest meshes cost O(N⁶) (their LU), so solving one to three phases of eight there
instead of all halved the paper's study (43 to 21 job-minutes,
tests/benchmarks/workflow_jobs.py near_contact).

Convergence (:func:`convergence_summary`), per configuration, rate v and part, with N the
points per band of the meshes (the element size ∝ 1/N, bands ∝ N): from the part's last
three meshes the observed order p solves

    (v₁ − v₂)/(v₂ − v₃) = (N₁^−p − N₂^−p)/(N₂^−p − N₃^−p),

and the error of its finest mesh is estimated by Richardson extrapolation,
e₃ = |v₃ − v₂| / ((N₃/N₂)^p − 1), signed as v₃ − v₂ points. The parts' extrapolated values
add up to v_∞, and the finest value's error estimate is |v_finest − v_∞| / |v_finest|: the
parts' signed estimates added, which is what Richardson's estimate of the whole beat is when
both parts converge at one order. The production mesh's error is |v₁ − v_∞| / |v_∞|.
"""

import numpy as np
import pandas as pd

from leishsim.analysis.beat_plane import RATES, configuration_rates
from leishsim.analysis.convergence import richardson
from leishsim.analysis.phase_plane import averaging_error, contact_height, phase_samples, phase_times
from leishsim.dynamics.velocity import lab_mesh, minimum_gap
from leishsim.swimmer.beat import Beat
from leishsim.swimmer.frames import rolled_orientation
from leishsim.swimmer.morphology import Morphology
from leishsim.swimmer.promastigote import VirtualPromastigote

CONFIGURATION_COLUMNS = ("mode", "theta_over_pi", "roll_over_pi", "gap")
ROW_COLUMNS = (*CONFIGURATION_COLUMNS, "h", "level", "points_per_band", "bands", "cap_rings", "refined_quadrature",
               "min_gap", "near_phases", "far_solved", *RATES, *(f"{rate}_error" for rate in RATES),
               *(f"{rate}_near" for rate in RATES))
#: the meshes, the production one first, on which the phases far from the wall are solved:
#: three, the fewest that show an observed order
FAR_MESHES = 3
SUMMARY_COLUMNS = (*CONFIGURATION_COLUMNS, "h", "near_phases", "rate", "production", "finest", "extrapolated",
                   "observed_order", "far_observed_order", "finest_error", "production_error", "quadrature_effect",
                   "converged")


def mesh_swimmer(morphology, beat, mode, flagellum):
    """``morphology`` (Morphology) with the flagellum mesh [points_per_band, bands, cap_rings],
    beating as ``beat`` (dict) in ``mode``."""
    points, bands, rings = flagellum
    refined = Morphology(**{**morphology.as_dict(), "flagellum_points_per_band": points, "flagellum_bands": bands,
                            "flagellum_cap_rings": rings})
    return VirtualPromastigote(refined, Beat(**{**beat, "mode": mode}))


def near_contact_rows(morphology, beat, configuration, flagellum_meshes, refined_quadrature, *, n_phases,
                      refine_below_gap):
    """ḣ, θ̇, ψ̇ and their averaging errors at one near-contact configuration on every level.

    ``configuration``: dict with mode, theta_over_pi, roll_over_pi (optional, 0 by default)
    and gap (above the production swimmer's contact height over 4n phases at that θ and
    ψ); ``flagellum_meshes``: the meshes, the production one first;
    ``refined_quadrature``: quadrature settings of the extra level on the production mesh,
    which solves every phase; ``refine_below_gap``: the phases whose gap is below it are
    solved on every mesh, the others on the first :data:`FAR_MESHES` (module docstring).
    DataFrame with :data:`ROW_COLUMNS`, one row per level that solves any phase: the rates
    of the whole beat (a far part not solved on the level is its last solved one's),
    ``near_phases`` the number of near phases, ``far_solved`` whether the level solved the
    far ones, and ``<rate>_near`` the near part (1/n) Σ_near v_k.
    """
    theta, roll = np.pi * configuration["theta_over_pi"], np.pi * configuration.get("roll_over_pi", 0.0)
    named = (configuration["mode"], configuration["theta_over_pi"], roll / np.pi, configuration["gap"])
    levels = [(mesh, None) for mesh in flagellum_meshes] + [(flagellum_meshes[0], dict(refined_quadrature))]
    production = mesh_swimmer(morphology, beat, configuration["mode"], flagellum_meshes[0])
    h = contact_height(production, theta, n_phases=4 * n_phases, roll=roll) + configuration["gap"]
    x0, orientation = np.array([h, 0.0, 0.0]), rolled_orientation(theta, roll)
    near = np.array([minimum_gap(lab_mesh(production, t, x0, orientation)) < refine_below_gap
                     for t in phase_times(production, n_phases)])
    rows, samples = [], np.full((n_phases, len(RATES)), np.nan)
    for index, (mesh, quadrature) in enumerate(levels):
        far_solved = index < FAR_MESHES or quadrature is not None
        solved = np.flatnonzero(near | far_solved)
        if not len(solved):
            continue
        swimmer = mesh_swimmer(morphology, beat, configuration["mode"], mesh)
        # each phase is met once: solved directly, no phase state of a few GB kept
        level = samples.copy()
        level[solved] = phase_samples(swimmer, x0, orientation, configuration_rates, n_phases=n_phases,
                                      quadrature=quadrature, keep_states=False, phases=solved)
        if quadrature is None:
            samples = level  # a finer mesh's far part is this one's
        name = "×".join(str(n) for n in mesh) + (", refined quadrature" if quadrature else "")
        rows.append((*named, h, name, *mesh, quadrature is not None,
                     h - contact_height(swimmer, theta, n_phases=4 * n_phases, roll=roll), int(near.sum()), far_solved,
                     *level.mean(axis=0), *averaging_error(level), *(level[near].sum(axis=0) / n_phases)))
    return pd.DataFrame(rows, columns=list(ROW_COLUMNS))


def convergence_summary(rows, tolerance):
    """One row per configuration and rate (hdot, thetadot, and rolldot where the roll is not
    0: at ψ = 0 it vanishes by symmetry), :data:`SUMMARY_COLUMNS`.

    ``rows``: :func:`near_contact_rows` of one or more configurations, with at least three
    meshes. production, finest: the whole beat's values on the first and last mesh;
    observed_order: the near part's over its last three meshes (the whole beat's where no
    phase is near), far_observed_order: the far part's over its three; extrapolated: the
    parts' Richardson values added, finest_error: |finest − extrapolated| / |finest| (module
    docstring); production_error: |production − extrapolated| / |extrapolated|;
    quadrature_effect: |refined quadrature − production| / |production|; converged:
    finest_error and quadrature_effect both within ``tolerance``. Where a part's three values
    show no order (:func:`leishsim.analysis.convergence.observed_order` refuses them) the estimates are NaN and the row is
    not converged.
    """
    summary = []
    for configuration, group in rows.groupby(list(CONFIGURATION_COLUMNS), sort=False):
        rolled = dict(zip(CONFIGURATION_COLUMNS, configuration))["roll_over_pi"] != 0.0
        meshes = group[~group["refined_quadrature"]]
        quadrature = group[group["refined_quadrature"]].iloc[0]
        far_meshes = meshes[meshes["far_solved"]]
        if len(far_meshes) < 3:
            raise ValueError("the convergence summary needs at least three flagellum meshes")
        near_phases = int(group["near_phases"].iloc[0])
        for rate in RATES if rolled else RATES[:2]:  # ψ̇ vanishes at ψ = 0
            far = far_meshes[rate] - far_meshes[f"{rate}_near"]
            far_order, far_limit = richardson(far.to_numpy()[-3:], far_meshes["points_per_band"].to_numpy()[-3:])
            near_order, near_limit = (
                richardson(meshes[f"{rate}_near"].to_numpy()[-3:], meshes["points_per_band"].to_numpy()[-3:])
                if near_phases else (np.nan, 0.0))
            finest, production = meshes[rate].iloc[-1], meshes[rate].iloc[0]
            extrapolated = near_limit + far_limit
            finest_error = abs(finest - extrapolated) / abs(finest)
            effect = abs(quadrature[rate] - production) / abs(production)
            summary.append((*configuration, group["h"].iloc[0], near_phases, rate, production, finest, extrapolated,
                            near_order if near_phases else far_order, far_order, finest_error,
                            abs(production - extrapolated) / abs(extrapolated), effect,
                            bool(finest_error <= tolerance and effect <= tolerance)))
    return pd.DataFrame(summary, columns=list(SUMMARY_COLUMNS))
