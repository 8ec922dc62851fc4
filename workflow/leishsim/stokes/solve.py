"""Resistance and mobility problems of rigid and deforming bodies, with or without a wall.

Single-layer formulation (Pozrikidis 1992, §4; the package conventions, README.md,
"Numerics") with µ = 1: the velocity on the surface S of the bodies is

    u(x) = u∞(x) + (1/8π) ∫_S G(x, y) q(y) dS(y),

G the Stokeslet or the Blakelet (wall x̂1 = 0), q the force per area that the
surface exerts on the fluid. For rigid motion q is the physical traction; for a
volume-conserving deformation it is a modified density with the same net force and
torque. The net force on the fluid is ∫ q dS and the torque about c is
∫ (y − c) × q dS.

The single layer of a closed surface annihilates q ∝ n (∫ G n dS = 0 by
incompressibility), so each closed part of the mesh adds one near-null mode to the
discrete operator. It is deflated (Wielandt): the velocity n̂(x) ∫_K q·n dS / |K| is
added on each part K, which leaves every solution with ∫_K q·n dS = 0 and the
operator invertible, and changes no force or torque.
"""

import warnings
from dataclasses import dataclass

import numpy as np
import scipy.linalg
from numba import njit

from leishsim.stokes.assembly import single_layer_matrix
from leishsim.stokes.quadrature import triangle_rule
from leishsim.stokes.surface_integrals import element_geometry, vertex_moments


def cross_matrix(r):
    """[r]× with [r]× v = r × v; r (..., 3) -> (..., 3, 3)."""
    r = np.asarray(r, dtype=float)
    out = np.zeros(r.shape[:-1] + (3, 3))
    out[..., 0, 1], out[..., 0, 2] = -r[..., 2], r[..., 1]
    out[..., 1, 0], out[..., 1, 2] = r[..., 2], -r[..., 0]
    out[..., 2, 0], out[..., 2, 1] = -r[..., 1], r[..., 0]
    return out


@dataclass(frozen=True)
class SingleLayer:
    """The assembled, deflated single-layer operator of a mesh and its surface moments.

    Attributes
    ----------
    nodes : (n, 3) collocation points (the mesh vertices)
    matrix : (3n, 3n) deflated single-layer matrix, velocity = matrix @ q.ravel()
    areas : (n,) ∫ λ_a dS, so that ∫ q dS = Σ_a areas[a] q_a
    position_moments : (n, 3) ∫ λ_a y dS
    wall : bool, whether the kernel is the Blakelet (wall x̂1 = 0)
    """

    nodes: np.ndarray
    matrix: np.ndarray
    areas: np.ndarray
    position_moments: np.ndarray
    wall: bool

    @classmethod
    def assemble(cls, mesh, *, wall, quadrature=None):
        """Assemble on ``mesh`` (vertices, faces, optional edge_midpoints); see module docstring."""
        if wall:
            require_above_wall(mesh)
        geometry = element_geometry(mesh)
        faces = np.ascontiguousarray(mesh.faces, dtype=np.int64)
        n = len(mesh.vertices)
        matrix = single_layer_matrix(mesh, kernel="blakelet" if wall else "stokeslet", quadrature=quadrature)
        bary, weights = triangle_rule(5)
        areas, positions, normals = vertex_moments(geometry, faces, n, bary, weights)
        unit_normals = normals / np.linalg.norm(normals, axis=1, keepdims=True)
        for part in _parts(faces, n):
            # velocity n̂_c ∫_K q·n dS / |K| at every node c of part K
            block = np.einsum("ci,aj->ciaj", unit_normals[part], normals[part]) / areas[part].sum()
            rows = (3 * part[:, None] + np.arange(3)).ravel()
            matrix[np.ix_(rows, rows)] += block.reshape(3 * len(part), 3 * len(part))
        return cls(np.asarray(mesh.vertices, dtype=float), matrix, areas, positions, bool(wall))

    def near_wall(self, placed, rotation, quadrature=None):
        """This free-space operator of a rigid surface, with the surface placed above the
        wall x̂1 = 0 by x = R y + offset: the Blakelet operator in the surface's own frame
        (the frame of this layer's nodes and of every vector of a solve with it).

        ``placed`` is the surface's mesh after the placement (lab frame). The Stokeslet
        part is the same in every placement, S(R r) = R S(r) Rᵀ, so only the wall image W
        is assembled, on ``placed``: matrix + P W Pᵀ with P = blockdiag(Rᵀ, …). The
        deflation is part of the free-space matrix and moves with it.
        """
        if self.wall:
            raise ValueError("near_wall takes a free-space operator (wall=False)")
        require_above_wall(placed)
        image = single_layer_matrix(placed, kernel="wall_image", quadrature=quadrature)
        rotation = np.asarray(rotation, dtype=float)
        return SingleLayer(self.nodes, plus_rotated_blocks(self.matrix, image, np.ascontiguousarray(rotation.T)),
                           self.areas, self.position_moments, True)

    def moment_arms(self, centre):
        """∫ λ_a (y − c) dS, shape (n, 3): torque about c = Σ_a arms[a] × q_a."""
        return self.position_moments - np.outer(self.areas, np.asarray(centre, dtype=float))

    def force_and_torque(self, density, centre):
        """Net force and torque about ``centre`` of density q (n, 3) on the fluid: (3,), (3,)."""
        density = np.asarray(density).reshape(-1, 3)
        force = self.areas @ density
        torque = np.cross(self.moment_arms(centre), density).sum(axis=0)
        return force, torque


@njit(cache=True, fastmath=False)
def plus_rotated_blocks(base, matrix, rotation):
    """base + (I ⊗ R) M (I ⊗ Rᵀ): every 3 × 3 block M_ca of M (3n, 3n) turned into
    R M_ca Rᵀ, the operator for vectors given in the frame rotated by R, and added to
    ``base`` (3n, 3n). One pass, no temporaries."""
    n = matrix.shape[0] // 3
    out = np.empty_like(base)
    for c in range(n):
        for a in range(n):
            for i in range(3):
                # row i of R M_ca
                m0 = rotation[i, 0] * matrix[3 * c, 3 * a] + rotation[i, 1] * matrix[3 * c + 1, 3 * a] \
                    + rotation[i, 2] * matrix[3 * c + 2, 3 * a]
                m1 = rotation[i, 0] * matrix[3 * c, 3 * a + 1] + rotation[i, 1] * matrix[3 * c + 1, 3 * a + 1] \
                    + rotation[i, 2] * matrix[3 * c + 2, 3 * a + 1]
                m2 = rotation[i, 0] * matrix[3 * c, 3 * a + 2] + rotation[i, 1] * matrix[3 * c + 1, 3 * a + 2] \
                    + rotation[i, 2] * matrix[3 * c + 2, 3 * a + 2]
                for j in range(3):
                    out[3 * c + i, 3 * a + j] = base[3 * c + i, 3 * a + j] + (
                        m0 * rotation[j, 0] + m1 * rotation[j, 1] + m2 * rotation[j, 2])
    return out


def require_above_wall(mesh):
    """Raise ValueError if any vertex or edge midpoint of ``mesh`` is not in the fluid x̂1 > 0."""
    points = [np.asarray(mesh.vertices)]
    if getattr(mesh, "edge_midpoints", None) is not None:
        points.append(np.asarray(mesh.edge_midpoints).reshape(-1, 3))
    lowest = min(p[:, 0].min() for p in points)
    if lowest <= 0.0:
        raise ValueError(f"the mesh intersects the wall x̂1 = 0: its lowest point is at x̂1 = {lowest:.6g}")


def _parts(faces, n_vertices):
    """Vertex indices of each connected closed part of the mesh (list of int arrays), in
    order of their lowest vertex.

    Each vertex takes the lowest label among its edge neighbours' and its own, then the
    label of its label (pointer jumping), until no label changes: the labels are then each
    part's lowest vertex. Written here, not scipy.sparse.csgraph, whose import was a tenth
    of a second of every solver job's start-up (tests/benchmarks/start_up.py).
    """
    edges = np.asarray(faces)[:, [0, 1, 1, 2, 2, 0]].reshape(-1, 2)
    label = np.arange(n_vertices)
    while True:
        lowest = label.copy()
        np.minimum.at(lowest, edges[:, 0], label[edges[:, 1]])
        np.minimum.at(lowest, edges[:, 1], label[edges[:, 0]])
        lowest = lowest[lowest]
        if np.array_equal(lowest, label):
            break
        label = lowest
    return [np.flatnonzero(label == root) for root in np.unique(label)]


def dense_factor(matrix):
    """LU factors (lu, pivots) of a dense system, refusing one that is singular to working
    precision (LAPACK's reciprocal condition estimate below 1000 ε) with a LinAlgError."""
    with warnings.catch_warnings():
        # an exactly singular factor is reported below, with its condition number
        warnings.simplefilter("ignore", scipy.linalg.LinAlgWarning)
        lu, pivots = scipy.linalg.lu_factor(matrix, check_finite=True)
    norm = np.linalg.norm(matrix, 1)
    rcond = scipy.linalg.lapack.dgecon(lu, norm, norm="1")[0]
    if not rcond > 1e3 * np.finfo(float).eps:
        raise np.linalg.LinAlgError(
            f"boundary element system is singular to working precision (reciprocal condition {rcond:.3g}): "
            "check the mesh for overlapping or degenerate parts"
        )
    return lu, pivots


def solve_lu(matrix, rhs):
    """LU solve of a dense system in double precision, refused with a LinAlgError if singular
    (:func:`dense_factor`); ``rhs`` (n,) or (n, k)."""
    return scipy.linalg.lu_solve(dense_factor(matrix), rhs)


#: a dense system of at least this many unknowns is solved in mixed precision (:func:`solve_dense`):
#: the near-contact study's meshes from 18 × 73 on (4 764 unknowns and more); below it the
#: double-precision LU takes a few tenths of a second at most (15 ms at the paper's 990)
MIXED_PRECISION_SIZE = 3000


def solve_dense(matrix, rhs):
    """Solve a dense system A x = b, ``rhs`` b (n,) or (n, k), refused with a LinAlgError
    if singular.

    Below :data:`MIXED_PRECISION_SIZE` unknowns by :func:`solve_lu`. From it on in mixed
    precision (GMRES-based iterative refinement; Carson & Higham 2018, SIAM J. Sci. Comput.
    40, A817): A is factorised in single precision, in about half the time and memory of
    the double-precision LU, and that factor preconditions GMRES in double precision
    (:func:`solve_preconditioned`), which stops at the relative residual
    :data:`GMRES_TOLERANCE` of every other solve of the package. The systems of the
    near-contact study's meshes converge in three iterations though LAPACK estimates their
    condition at 3e7 to 2e9, beyond single precision's 1/ε = 8e6: the preconditioned
    operator is far closer to the identity than that bound (tests/benchmarks/mixed_precision.py).
    Where the single-precision factor has a zero pivot, or GMRES does not converge, the
    double-precision LU solves it, with its refusal of a singular system.
    """
    matrix = np.asarray(matrix, dtype=float)
    rhs = np.asarray(rhs, dtype=float)
    if len(matrix) < MIXED_PRECISION_SIZE:
        return solve_lu(matrix, rhs)
    with warnings.catch_warnings():
        # a singular single-precision factor is caught by its pivots below
        warnings.simplefilter("ignore", scipy.linalg.LinAlgWarning)
        factor = scipy.linalg.lu_factor(matrix.astype(np.float32), overwrite_a=True, check_finite=True)
    if not np.all(np.diag(factor[0])):
        return solve_lu(matrix, rhs)
    columns = rhs.reshape(len(matrix), -1)
    return np.column_stack([solve_preconditioned(matrix, b, factor) for b in columns.T]).reshape(rhs.shape)


#: GMRES stops at a residual |b − A x| below this fraction of |b|
GMRES_TOLERANCE = 1e-12
#: and falls back to a fresh LU after this many iterations
GMRES_MAX_ITERATIONS = 40


def solve_preconditioned(matrix, rhs, factor, guess=None):
    """Solve A x = b by GMRES, right-preconditioned with the LU ``factor`` of a nearby
    system (:func:`dense_factor`, or a single-precision one of A itself, :func:`solve_dense`),
    or by a fresh double-precision LU (:func:`solve_lu`) if it has not converged in
    :data:`GMRES_MAX_ITERATIONS`. From a ``guess`` x₀, GMRES solves for the correction,
    A δ = b − A x₀, to the same absolute residual: a guess that already satisfies
    A x₀ = b to :data:`GMRES_TOLERANCE` |b| is returned as it is.

    Flexible GMRES (Saad 2003, *Iterative Methods for Sparse Linear Systems*, §9.4.1,
    Algorithm 9.6) minimises the true residual |b − A x| over x = x₀ + Σ_j c_j z_j, with
    z_j = M⁻¹ v_j kept for each basis vector v_j of the Krylov space: the solution is formed
    from the same z_j whose products A z_j built the space, so its residual is the one GMRES
    minimised even where applying M⁻¹ rounds in single precision. The basis is
    orthogonalised by classical Gram–Schmidt applied twice (as accurate as the modified one,
    in matrix-vector products). It stops when the residual, checked once more on x itself,
    is below :data:`GMRES_TOLERANCE` |b|. Each iteration costs a product with A and a solve
    with the factor, O(n²) against the O(n³) of a factorisation: a wall image added to a
    swimmer's free-space operator, preconditioned by that operator's factor, converges in 5
    (far from the wall) to about 20 iterations (a gap of 0.05 cell lengths).
    """
    rhs = np.asarray(rhs, dtype=float)
    size = len(rhs)
    scale = np.linalg.norm(rhs)
    if scale == 0.0:
        return np.zeros(size)
    start = np.zeros(size) if guess is None else np.asarray(guess, dtype=float)
    initial = rhs - matrix @ start if guess is not None else rhs
    initial_norm = np.linalg.norm(initial)
    if initial_norm <= GMRES_TOLERANCE * scale:
        return start
    precision = factor[0].dtype
    basis = np.empty((GMRES_MAX_ITERATIONS + 1, size))
    preconditioned = np.empty((GMRES_MAX_ITERATIONS, size))  # z_j = M⁻¹ v_j
    hessenberg = np.zeros((GMRES_MAX_ITERATIONS + 1, GMRES_MAX_ITERATIONS))
    cosines, sines = np.empty(GMRES_MAX_ITERATIONS), np.empty(GMRES_MAX_ITERATIONS)
    residual = np.zeros(GMRES_MAX_ITERATIONS + 1)  # |b − A x₀| e_1, turned by the Givens rotations
    basis[0], residual[0] = initial / initial_norm, initial_norm
    for j in range(GMRES_MAX_ITERATIONS):
        # in the factor's precision: a double-precision right-hand side would make LAPACK's
        # wrapper convert the whole single-precision factor on every call
        preconditioned[j] = scipy.linalg.lu_solve(factor, basis[j].astype(precision, copy=False))
        w = matrix @ preconditioned[j]
        for _ in range(2):
            projection = basis[:j + 1] @ w
            w -= projection @ basis[:j + 1]
            hessenberg[:j + 1, j] += projection
        hessenberg[j + 1, j] = np.linalg.norm(w)
        if hessenberg[j + 1, j] > 0.0:
            basis[j + 1] = w / hessenberg[j + 1, j]
        for k in range(j):
            upper, lower = hessenberg[k, j], hessenberg[k + 1, j]
            hessenberg[k, j] = cosines[k] * upper + sines[k] * lower
            hessenberg[k + 1, j] = -sines[k] * upper + cosines[k] * lower
        length = np.hypot(hessenberg[j, j], hessenberg[j + 1, j])
        cosines[j], sines[j] = hessenberg[j, j] / length, hessenberg[j + 1, j] / length
        hessenberg[j, j], hessenberg[j + 1, j] = length, 0.0
        residual[j + 1] = -sines[j] * residual[j]
        residual[j] *= cosines[j]
        if abs(residual[j + 1]) <= GMRES_TOLERANCE * scale:  # also on an exact (lucky) breakdown
            coefficients = scipy.linalg.solve_triangular(hessenberg[:j + 1, :j + 1], residual[:j + 1])
            solution = start + coefficients @ preconditioned[:j + 1]
            if np.linalg.norm(rhs - matrix @ solution) <= GMRES_TOLERANCE * scale:
                return solution
            break
    return solve_lu(matrix, rhs)


def rigid_velocity_basis(nodes, centre):
    """Surface velocities of the six unit rigid motions about ``centre``: (3n, 6).

    Columns 0–2: translation along x̂1, x̂2, x̂3; columns 3–5: rotation Ω = x̂k, u = Ω × (x − c).
    """
    arms = np.asarray(nodes, dtype=float) - np.asarray(centre, dtype=float)
    basis = np.zeros((len(arms), 3, 6))
    basis[:, :, :3] = np.eye(3)
    basis[:, :, 3:] = -cross_matrix(arms)  # Ω × r = −r × Ω
    return basis.reshape(-1, 6)


def resistance_matrix(mesh, *, wall, centre, quadrature=None):
    """Grand resistance matrix R (6, 6) of a rigid body, µ = 1.

    ``[F; T] = R [U; Ω]`` with (U, Ω) the rigid motion about ``centre`` (lab frame,
    wall x̂1 = 0 if ``wall``) and (F, T) the force and torque about ``centre`` that
    the body exerts on the fluid. R is symmetric positive definite (Happel & Brenner
    1965, §5-3); a sphere in free space has R = diag(6πa I, 8πa³ I).
    """
    layer = SingleLayer.assemble(mesh, wall=wall, quadrature=quadrature)
    densities = solve_dense(layer.matrix, rigid_velocity_basis(layer.nodes, centre))
    resistance = np.empty((6, 6))
    for k in range(6):
        resistance[:3, k], resistance[3:, k] = layer.force_and_torque(densities[:, k], centre)
    return resistance


@dataclass(frozen=True)
class Mobility:
    """Rigid velocity of a force- and torque-balanced body, and the density found with it.

    velocity, angular_velocity : (3,) lab frame, about the centre of the solve
    density : (n, 3) force per area on the fluid at the vertices
    """

    velocity: np.ndarray
    angular_velocity: np.ndarray
    density: np.ndarray


def mobility_system(layer, centre):
    """The matrix (3n + 6, 3n + 6) of the mobility problem on ``layer`` (:func:`solve_mobility`):
    rows of the collocation equations, then the force and the torque about ``centre``;
    columns of q (n, 3) row by row, then U and Ω."""
    nodes = layer.nodes
    n = len(nodes)
    system = np.zeros((3 * n + 6, 3 * n + 6))
    system[:3 * n, :3 * n] = layer.matrix
    system[:3 * n, 3 * n:] = -rigid_velocity_basis(nodes, centre)
    system[3 * n:3 * n + 3, :3 * n] = np.kron(layer.areas, np.eye(3))
    arms = cross_matrix(layer.moment_arms(centre))  # (n, 3, 3)
    system[3 * n + 3:, :3 * n] = arms.transpose(1, 0, 2).reshape(3, 3 * n)
    return system


def solve_mobility(mesh, *, wall, centre, deformation_velocity=None, force=None, torque=None,
                   background_flow=None, quadrature=None, layer=None, factor=None, guess=None):
    """The mobility problem: rigid (U, Ω) of a body with prescribed deformation and loads.

    Unknowns q (n, 3), U, Ω; equations, µ = 1:

        (1/8π) ∫ G q dS − U − Ω × (x_c − c) = u_def(x_c) − u∞(x_c)   at every vertex x_c,
        ∫ q dS = F_ext,   ∫ (y − c) × q dS = T_ext,

    i.e. the hydrodynamic force and torque on the body balance the external ones.

    Parameters
    ----------
    mesh : vertices (n, 3), faces, optional edge_midpoints — in the lab frame
    wall : bool, Blakelet with the wall x̂1 = 0 (else free space)
    centre : (3,) point about which Ω and the torques are taken
    deformation_velocity : (n, 3), optional, surface velocity relative to the rigid motion
    force, torque : (3,), optional, external force and torque on the body (e.g. a wall force)
    background_flow : callable, optional, u∞(points (n, 3)) -> (n, 3), a Stokes flow
    layer : SingleLayer, optional, an operator already assembled on this mesh
    factor : LU factors of a nearby :func:`mobility_system` (the same body's in free space,
        say), optional: then solved by GMRES preconditioned with them
        (:func:`solve_preconditioned`), else by a fresh LU
    guess : :class:`Mobility`, optional, the solution of a nearby problem, from which GMRES starts
    """
    if layer is None:
        layer = SingleLayer.assemble(mesh, wall=wall, quadrature=quadrature)
    n = len(layer.nodes)
    system = mobility_system(layer, centre)
    rhs = np.zeros(3 * n + 6)
    if deformation_velocity is not None:
        rhs[:3 * n] += np.asarray(deformation_velocity, dtype=float).reshape(3 * n)
    if background_flow is not None:
        rhs[:3 * n] -= np.asarray(background_flow(layer.nodes), dtype=float).reshape(3 * n)
    if force is not None:
        rhs[3 * n:3 * n + 3] = force
    if torque is not None:
        rhs[3 * n + 3:] = torque
    if factor is None:
        solution = solve_dense(system, rhs)
    else:
        start = None if guess is None else np.concatenate([guess.density.ravel(), guess.velocity,
                                                           guess.angular_velocity])
        solution = solve_preconditioned(system, rhs, factor, start)
    return Mobility(solution[3 * n:3 * n + 3], solution[3 * n + 3:], solution[:3 * n].reshape(n, 3))
