"""The AOSTP nonlinear program (7.15)-(7.19) for stage 0 and stage 1, in CasADi.

Decision variables are the 21 free coefficients (7.14)
    x = (gamma_2beta..gamma_7beta, gamma_3theta1..gamma_7theta1, ..theta2, ..theta3);
the fixed coefficients (7.3)-(7.13) and everything known about the bag form the parameter
vector ``p`` (see :data:`PARAMETERS`), so one symbolic problem (and one compiled library)
serves every scenario, stage, mass model and end position.

Formulation choices (see docs/aostp-formulation.md):
* chance constraints (6.36)-(6.41): tau is affine in m, so "tau within limits for every m in
  [m_lo, m_hi]" is exactly "within limits at m_lo and at m_hi"; both ends are constrained,
  which replaces the sign-dependent case split of the source by smooth rows;
* velocity rows use (c theta'_e)^2 beta <= thetadot_max^2, which equals |thetadot| <= max for
  beta >= 0 and avoids the non-differentiable sqrt(beta) at beta = 0;
* the velocity part of the torque is beta * quadratic(c theta'_e), again without sqrt(beta);
* the time and energy integrals use :class:`~aostp_planner.spline.TimeQuadrature`, exact in
  the treatment of the (1 - s)^(-1/2) singularity at the end point;
* energy is integral of E[sum_i u_i^2] dt with u = tau / (rho V) (5.6) in V^2 s, incl. the
  sigma^2 term of (6.18); it reproduces Table 11.1.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property, lru_cache

import casadi as ca
import numpy as np

from aostp_planner.config import AostpConfig, default_config
from aostp_planner.mass_model import MassModel
from aostp_planner.model.dynamics import mass_coefficient_terms, mass_free_terms
from aostp_planner.spline import BSplineBasis, TimeQuadrature

#: Names of the entries of the parameter vector p, in order.
PARAMETERS: tuple[str, ...] = (
    "theta_j1", "theta_j2", "theta_j3",          # rad, start angles
    "thetadot_j1", "thetadot_j2", "thetadot_j3",  # rad/s, start velocities
    "s_j",                                        # start path parameter
    "beta_j",                                     # 1/s^2, gamma_1beta = beta(s_j)
    "theta_f1", "theta_f2", "theta_f3",          # rad, end angles
    "mass_mean", "mass_sigma",                    # kg, objective (6.18)
    "mass_lo", "mass_hi",                         # kg, chance-constraint interval ends
    "k_t", "k_e",                                 # weights
)
P_INDEX = {name: i for i, name in enumerate(PARAMETERS)}
N_FREE = 21
#: Rows per collocation point: tau(m_lo) 3, tau(m_hi) 3, theta 3, thetadot^2 3, beta 1.
ROW_KINDS: tuple[str, ...] = ("tau_lo", "tau_hi", "theta", "thetadot_sq", "beta")


@dataclass(frozen=True)
class StartState:
    """Where a stage starts: t_j [s], s_j, theta_j [rad], thetadot_j [rad/s], beta(s_j) [1/s^2]."""

    theta: tuple[float, float, float]
    thetadot: tuple[float, float, float] = (0.0, 0.0, 0.0)
    s: float = 0.0
    beta: float = 0.1
    t: float = 0.0
    stage: int = 0


@dataclass(frozen=True)
class PlanningInput:
    """The input vector p_E of one planning problem."""

    start: StartState
    theta_f: tuple[float, float, float]
    mass: MassModel

    def parameter_vector(self, k_t: float, k_e: float) -> np.ndarray:
        m_lo, m_hi = self.mass.interval
        st = self.start
        return np.array(
            [*st.theta, *st.thetadot, st.s, st.beta, *self.theta_f,
             self.mass.mean, self.mass.sigma, m_lo, m_hi, k_t, k_e],
            dtype=float,
        )


@lru_cache(maxsize=8)
def _start_slope(basis: BSplineBasis) -> float:
    return float(basis.evaluate(0.0, 1)[0, 1])


def coefficients(basis: BSplineBasis, x: ca.SX | np.ndarray, p: ca.SX | np.ndarray):
    """The full coefficient matrices from free variables and parameters, (7.3)-(7.13).

    Returns (gamma_beta (K,), gamma_theta (3, K)) as CasADi or NumPy objects.
    """
    K = basis.size
    symbolic = isinstance(x, (ca.SX, ca.MX)) or isinstance(p, (ca.SX, ca.MX))
    d0 = _start_slope(basis)  # B'_2(0) = -B'_1(0) = 16
    c = 1.0 / (1.0 - p[P_INDEX["s_j"]])
    beta_j = p[P_INDEX["beta_j"]]
    n_beta = K - 2
    n_path = K - 3
    if symbolic:
        gamma_beta = ca.vertcat(beta_j, x[0:n_beta], 0.0)
        rows = []
        for i in range(3):
            th = p[P_INDEX[f"theta_j{i + 1}"]]
            thd = p[P_INDEX[f"thetadot_j{i + 1}"]]
            second = th + thd / (d0 * c * ca.sqrt(beta_j))
            free = x[n_beta + i * n_path: n_beta + (i + 1) * n_path]
            rows.append(ca.vertcat(th, second, free, p[P_INDEX[f"theta_f{i + 1}"]]).T)
        return gamma_beta, ca.vertcat(*rows)
    x = np.asarray(x, dtype=float)
    p = np.asarray(p, dtype=float)
    gamma_beta = np.concatenate([[beta_j], x[0:n_beta], [0.0]])
    gamma_theta = np.zeros((3, K))
    for i in range(3):
        th = p[P_INDEX[f"theta_j{i + 1}"]]
        thd = p[P_INDEX[f"thetadot_j{i + 1}"]]
        gamma_theta[i, 0] = th
        gamma_theta[i, 1] = th + thd / (d0 * c * np.sqrt(beta_j))
        gamma_theta[i, 2:K - 1] = x[n_beta + i * n_path: n_beta + (i + 1) * n_path]
        gamma_theta[i, K - 1] = p[P_INDEX[f"theta_f{i + 1}"]]
    return gamma_beta, gamma_theta


class AostpProblem:
    """The symbolic NLP: x (21), p (17) -> objective f, constraint rows g.

    The constraint rows are ordered point by point: for collocation point J the rows
    tau_lo (3), tau_hi (3), theta (3), thetadot^2 (3), beta (1). At the end point s = 1 the
    velocity and beta rows vanish identically (beta(1) = 0) and are omitted.
    """

    def __init__(self, config: AostpConfig | None = None) -> None:
        self.config = config or default_config()
        prob = self.config.problem
        self.basis = BSplineBasis(prob.intervals, prob.order)
        self.quadrature = TimeQuadrature(prob.intervals, prob.quadrature_points)
        self.collocation = np.linspace(0.0, 1.0, prob.collocation_points)

    # -- per-point building blocks (SX) -------------------------------------------------
    def _path_torques(self, th, d1, d2, beta, dbeta, c, masses):
        """tau(m) along the path for each m in masses, (6.49)-(6.51) with (6.60)/(6.61)."""
        robot = self.config.robot
        v = [c * d1[i] for i in range(3)]                        # c theta'_e
        acc = [c * c * (d2[i] * beta + 0.5 * d1[i] * dbeta) for i in range(3)]
        t0 = mass_free_terms(robot, th).torque(v, acc, velocity_scale=beta)
        t1 = mass_coefficient_terms(robot, th).torque(v, acc, velocity_scale=beta)
        return t0, t1, [[t0[i] + m * t1[i] for i in range(3)] for m in masses]

    @cached_property
    def point_functions(self) -> dict[str, ca.Function]:
        """Per-point SX functions, mapped over the collocation and quadrature points.

        colloc: (theta, theta', theta'', beta, beta', c, m_lo, m_hi) -> 13 rows;
        colloc_end: the same at s = 1 -> 9 rows (thetadot = beta = 0 there identically);
        quad: (theta, theta', theta'', beta, beta', c, mean, sigma, w, jac2) -> (dt, dt E[sum u^2]).
        """
        th, d1, d2 = ca.SX.sym("th", 3), ca.SX.sym("d1", 3), ca.SX.sym("d2", 3)
        beta, dbeta, c = ca.SX.sym("beta"), ca.SX.sym("dbeta"), ca.SX.sym("c")
        m_lo, m_hi = ca.SX.sym("m_lo"), ca.SX.sym("m_hi")
        mean, sigma = ca.SX.sym("mean"), ca.SX.sym("sigma")
        w, jac2 = ca.SX.sym("w"), ca.SX.sym("jac2")
        t0, t1, (lo, hi) = self._path_torques(th, d1, d2, beta, dbeta, c, (m_lo, m_hi))
        base = [*lo, *hi, th[0], th[1], th[2]]
        vel = [(c * d1[i]) ** 2 * beta for i in range(3)]
        args = [th, d1, d2, beta, dbeta, c]
        volt = self.config.robot.tau_per_volt
        expected_u2 = sum(
            ((t0[i] + mean * t1[i]) ** 2 + sigma**2 * t1[i] ** 2) / volt[i] ** 2 for i in range(3)
        )
        dt = w / (c * ca.sqrt(beta / jac2))
        return {
            "colloc": ca.Function("colloc", [*args, m_lo, m_hi], [ca.vertcat(*base, *vel, beta)]),
            "colloc_end": ca.Function("colloc_end", [*args, m_lo, m_hi], [ca.vertcat(*base)]),
            "quad": ca.Function("quad", [*args, mean, sigma, w, jac2],
                                [ca.vertcat(dt, dt * expected_u2)]),
        }

    @staticmethod
    def _basis_dm(matrix: np.ndarray) -> ca.DM:
        """Transpose of a basis matrix as a sparse DM (local support becomes structure)."""
        return ca.sparsify(ca.DM(matrix.T))

    def _path_at(self, gb, gt, points: np.ndarray):
        B, B1, B2 = self.basis.matrices(points)
        Bt, B1t, B2t = (self._basis_dm(M) for M in (B, B1, B2))
        return (ca.mtimes(gt, Bt), ca.mtimes(gt, B1t), ca.mtimes(gt, B2t),
                ca.mtimes(gb.T, Bt), ca.mtimes(gb.T, B1t))

    @cached_property
    def symbols(self) -> tuple[ca.MX, ca.MX]:
        return ca.MX.sym("x", N_FREE), ca.MX.sym("p", len(PARAMETERS))

    @cached_property
    def expressions(self) -> dict[str, ca.MX]:
        """f, g and the time and energy integrals as MX expressions of (x, p)."""
        x, p = self.symbols
        fns = self.point_functions
        gb, gt = coefficients(self.basis, x, p)
        c = 1.0 / (1.0 - p[P_INDEX["s_j"]])
        m_lo, m_hi = p[P_INDEX["mass_lo"]], p[P_INDEX["mass_hi"]]
        mean, sigma = p[P_INDEX["mass_mean"]], p[P_INDEX["mass_sigma"]]
        k_t, k_e = p[P_INDEX["k_t"]], p[P_INDEX["k_e"]]

        n = len(self.collocation)
        TH, D1, D2, BE, DBE = self._path_at(gb, gt, self.collocation)
        inner = fns["colloc"].map(n - 1)(
            TH[:, : n - 1], D1[:, : n - 1], D2[:, : n - 1], BE[:, : n - 1], DBE[:, : n - 1],
            c, m_lo, m_hi,
        )
        end = fns["colloc_end"](TH[:, n - 1], D1[:, n - 1], D2[:, n - 1], BE[:, n - 1],
                                DBE[:, n - 1], c, m_lo, m_hi)
        g = ca.vertcat(ca.vec(inner), end)

        q = self.quadrature
        TH, D1, D2, BE, DBE = self._path_at(gb, gt, q.nodes)
        nq = len(q.nodes)
        terms = fns["quad"].map(nq)(TH, D1, D2, BE, DBE, c, mean, sigma,
                                    ca.DM(q.weights).T, ca.DM(q.jac2).T)
        duration = ca.sum2(terms[0, :])
        energy = ca.sum2(terms[1, :])
        return {"f": k_t * duration + k_e * energy, "g": g, "duration": duration,
                "energy": energy}

    # -- bounds ---------------------------------------------------------------------------
    @cached_property
    def row_layout(self) -> list[tuple[str, int, int]]:
        """(kind, joint, collocation index) for every constraint row, in order."""
        layout = []
        for J, s in enumerate(self.collocation):
            for kind in ("tau_lo", "tau_hi", "theta"):
                layout += [(kind, i, J) for i in range(3)]
            if s < 1.0:
                layout += [("thetadot_sq", i, J) for i in range(3)]
                layout.append(("beta", 0, J))
        return layout

    @cached_property
    def row_points(self) -> np.ndarray:
        """Collocation index of every constraint row."""
        return np.array([J for _, _, J in self.row_layout])

    @cached_property
    def _bound_tables(self) -> tuple[list[tuple[str, int]], np.ndarray, np.ndarray,
                                     np.ndarray, np.ndarray]:
        """(margin keys, key index per row, unshrunk bound per row, thetadot_sq rows, beta
        rows) of :meth:`constraint_bounds`, from the row layout and the limits."""
        lim = self.config.limits
        layout = self.row_layout
        keys = sorted({(kind, joint) for kind, joint, _ in layout})
        index = {key: k for k, key in enumerate(keys)}
        row_key = np.array([index[(kind, joint)] for kind, joint, _ in layout])
        base = np.zeros(len(layout))
        thd = np.zeros(len(layout), dtype=bool)
        beta = np.zeros(len(layout), dtype=bool)
        for r, (kind, i, _) in enumerate(layout):
            if kind in ("tau_lo", "tau_hi"):
                base[r] = lim.tau_max[i] * (1.0 - self.config.problem.torque_margin)
            elif kind == "theta":
                base[r] = lim.theta_max[i]
            elif kind == "thetadot_sq":
                base[r], thd[r] = lim.thetadot_max[i], True
            else:
                beta[r] = True
        return keys, row_key, base, thd, beta

    def constraint_bounds(
        self, margins: dict[tuple[str, int], float] | None = None
    ) -> tuple[np.ndarray, np.ndarray]:
        """lbg, ubg with each limit shrunk by its relative margin (kind, joint) -> fraction.

        Torque and joint rows: -+ limit * (1 - margin); thetadot_sq rows: (-inf, (limit *
        (1 - margin))^2]; beta rows: [0, inf). Vectorised over the rows (margins change with
        every warm start: each database point has its own), the same products in the same
        order as row by row.
        """
        keys, row_key, base, thd, beta = self._bound_tables
        margins = margins or {}
        per_key = np.array([1.0 - margins.get(key, 0.0) for key in keys])
        bound = base * per_key[row_key]
        lbg = np.where(thd, -np.inf, -bound)
        ubg = np.where(thd, bound * bound, bound)
        lbg[beta] = 0.0
        ubg[beta] = np.inf
        return lbg, ubg

    def variable_bounds(self) -> tuple[np.ndarray, np.ndarray]:
        """Box on x: beta coefficients in [-inf, beta_upper_bound] (never binding), paths free."""
        n_beta = self.basis.size - 2
        lbx = np.full(N_FREE, -np.inf)
        ubx = np.full(N_FREE, np.inf)
        ubx[:n_beta] = self.config.problem.beta_upper_bound
        return lbx, ubx

    # -- functions ---------------------------------------------------------------------------
    @cached_property
    def nlp(self) -> dict[str, ca.SX]:
        x, p = self.symbols
        e = self.expressions
        return {"x": x, "p": p, "f": e["f"], "g": e["g"]}

    @cached_property
    def integrals(self) -> ca.Function:
        """(x, p) -> (objective, duration t_f - t_j [s], energy [V^2 s])."""
        x, p = self.symbols
        e = self.expressions
        return ca.Function("aostp_integrals", [x, p], [e["f"], e["duration"], e["energy"]],
                           ["x", "p"], ["f", "duration", "energy"])

    @cached_property
    def sensitivity_function(self) -> ca.Function:
        """(x, p, lam_g) -> (L_xx, L_xp, g_x, g_p) with L = f + lam_g^T g, for (8.36)."""
        x, p = self.symbols
        e = self.expressions
        lam = ca.MX.sym("lam_g", e["g"].shape[0])
        lagrangian = e["f"] + ca.dot(lam, e["g"])
        grad_x = ca.gradient(lagrangian, x)
        return ca.Function(
            "aostp_sens",
            [x, p, lam],
            [ca.jacobian(grad_x, x), ca.jacobian(grad_x, p), ca.jacobian(e["g"], x),
             ca.jacobian(e["g"], p)],
            ["x", "p", "lam_g"],
            ["L_xx", "L_xp", "g_x", "g_p"],
        )

    def initial_guess(self, inp: PlanningInput, beta_level: float = 0.6,
                      bend: tuple[float, float, float] = (0.0, 0.0, 0.0)) -> np.ndarray:
        """A cold start: straight joint-space path (optionally bent) at a constant beta level."""
        K = self.basis.size
        greville = np.array([np.mean(self.basis.knots[k + 1:k + self.basis.order])
                             for k in range(K)])
        n_beta = K - 2
        beta = np.full(n_beta, beta_level)
        th0 = np.asarray(inp.start.theta)
        thf = np.asarray(inp.theta_f)
        path = []
        for i in range(3):
            xi = greville[2:K - 1]
            line = th0[i] + (thf[i] - th0[i]) * xi + bend[i] * np.sin(np.pi * xi)
            path.append(line)
        return np.concatenate([beta, *path])

    def remainder_guess(self, inp: PlanningInput, previous, samples: int = 200) -> np.ndarray:
        """Free coefficients of stage ``inp`` that continue ``previous`` (a Trajectory) from s_j.

        The previous stage's path theta~(s~) and velocity profile beta~ (both on the global
        path parameter, (6.52)-(6.61)) are sampled on [s_j, 1] and the stage-1 B-splines are
        fitted to them by least squares with the fixed coefficients (7.3)-(7.13) held: the
        first two path coefficients (state at t_j), gamma_1beta = beta(s_j) and the end
        coefficients. The fit is exact up to the knot mismatch of the two stages.
        Edge case: a ``previous`` that ends before s_j is clipped to its end point.
        """
        basis = self.basis
        K = basis.size
        p = inp.parameter_vector(self.config.problem.k_t, self.config.problem.k_e)
        sigma = np.linspace(0.0, 1.0, samples)
        s_global = inp.start.s + sigma * (1.0 - inp.start.s)
        s_prev = np.clip((s_global - previous.s_start) / (1.0 - previous.s_start), 0.0, 1.0)
        theta, _, _, beta, _ = previous.path(s_prev)
        B = basis.evaluate(sigma, 0)
        gb, gt = coefficients(basis, np.zeros(N_FREE), p)
        ends = [0, K - 1]
        parts = [np.linalg.lstsq(B[:, 1:K - 1], beta - B[:, ends] @ gb[ends], rcond=None)[0]]
        fixed = [0, 1, K - 1]
        for i in range(3):
            parts.append(np.linalg.lstsq(B[:, 2:K - 1], theta[i] - B[:, fixed] @ gt[i, fixed],
                                         rcond=None)[0])
        return np.concatenate(parts)

    def transfer_multipliers(self, inp: PlanningInput, previous_s_start: float,
                             lam_g: np.ndarray) -> np.ndarray:
        """Multipliers of a previous stage moved to the nearest collocation point of ``inp``.

        Each row's multiplier is added to the row of the same kind and joint at the stage-1
        point nearest in the global path parameter; rows before s_j are dropped, and the
        velocity and beta rows have no row at the end point (their multipliers are dropped
        there). A point constraint's multiplier stands for the constraint force near that
        point, so the sum is kept where the new grid is coarser or finer.
        """
        layout = self.row_layout
        n = len(self.collocation)
        index = {key: r for r, key in enumerate(layout)}
        s_global = previous_s_start + self.collocation * (1.0 - previous_s_start)
        sigma = (s_global - inp.start.s) / (1.0 - inp.start.s)
        out = np.zeros(len(layout))
        for r in np.nonzero(lam_g)[0]:
            kind, joint, point = layout[r]
            if sigma[point] < 0.0:
                continue
            target = index.get((kind, joint, int(np.clip(np.rint(sigma[point] * (n - 1)), 0,
                                                        n - 1))))
            if target is not None:
                out[target] += lam_g[r]
        return out

    def multistart_guesses(self, inp: PlanningInput) -> list[np.ndarray]:
        """Cold starts for a multistart: beta levels times straight and bent paths."""
        guesses = []
        for level in (0.6, 0.3, 1.0, 2.0):
            guesses.append(self.initial_guess(inp, level))
        for bend in ((0.3, 0.0, 0.0), (0.0, 0.2, -0.3), (0.0, -0.2, 0.3), (-0.3, 0.1, 0.1)):
            guesses.append(self.initial_guess(inp, 0.6, bend))
        return guesses
