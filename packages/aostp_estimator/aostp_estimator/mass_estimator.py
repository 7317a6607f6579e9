"""Online payload-mass estimation from joint measurements: weighted recursive least squares.

Model (4.30)-(4.64): tau = tau0(q, qd, qdd) + m tau1(q, qd, qdd), affine in the payload m.
Per sample the three joints give y = tau_applied - tau0 = m phi + e, phi = tau1 [N m/kg].

Measurement model (section 2.4.5, footnote 20 - the MANUTEC r3 measures joint *velocities*):
the estimator is fed encoder angles (quantised), tachometer velocities (noisy) and the torques
the controller commanded. Accelerations are never measured; they are derived here.

Filter: a Savitzky-Golay fit (least-squares polynomial, default order 3) on a sliding window
of ``window_samples`` samples of the tachometer velocity (and of the encoder angle), evaluated
at the window's *centre*, not at its newest end. The window is fitted on the real time stamps, so
jitter and other sample rates (e.g. a 250 Hz JointState) are handled. Why: a centred fit is
unbiased for polynomial motion up to the fit order, its derivative noise gain is the smallest
of the linear-phase differentiators of that length, and the end-point ("zero delay") fit has a
noise gain several times larger. The price is a delay: the regression equation for sample k
is formed when sample k + (N-1)/2 arrives, i.e. (N-1)/2 sample periods (20 ms at 1 kHz with
the default N=41; at 250 Hz configure N=11, also 20 ms). Order 3, not 2: the order-2 centred
slope is biased by the fourth derivative of the angle, which the AOSTP trajectories have in
plenty (measured noise-free bias +0.04 kg at N=21); order 3 is exact for quartic motion
(noise-free closed loop: |bias| < 1e-3 kg). Its larger noise gain is paid for by the longer
window. With ``torque_hold: zoh`` (torque tau_k held on [t_k, t_k+1)) the fitted state at t_c
is paired with (tau_c-1 + tau_c)/2, since the centred slope is the mean acceleration over
[t_c-1, t_c+1]; pairing it with tau_c alone biases the estimate by ~0.01 kg.

Errors in variables: the derived acceleration is in the regressor phi = tau1(q, qd, qdd) as
well as in y, so plain least squares is biased by the differentiation noise (measured -0.03 kg
at order 3, N=21). With ``instrument: model`` the recursion is recursive instrumental variables:
the instrument z = tau1 at the model acceleration M^-1 (tau - h) for the prior mass, which is
correlated with phi but not with the tachometer noise; m = sum z'Wy / sum z'W phi.

Weights (WLS): joint i's equation error is actuator noise plus the filtered acceleration noise
propagated through the mass matrix, sigma_i^2 = sigma_tau,i^2 + sum_j (M_ij sigma_qdd,j)^2 with
sigma_qdd,j = sigma_v,j * |d/dt of the SG row| [rad/s^2]; weight 1/sigma_i^2.

Standard error (default ``rls``): sqrt(s^2 z'Wz) / z'W phi, which is sqrt(P s^2) with the RLS
covariance P = 1/sum(phi' W phi) when there is no instrument, s^2 the weighted residual
variance (1 if the noise model is right). The filter makes neighbouring residuals correlated,
but the differentiated noise's autocorrelation sums to ~zero over its lags and the regressor
varies slowly, so the white-noise formula does not understate: in Monte Carlo the spread of
the estimates is ~0.8 of it. ``hac`` (Newey-West, Bartlett) and ``ma`` (truncated kernel at
the filter's moving-average order N-1) are offered for correlated *unmodelled* errors; with
~200 samples their lag sums are noisy and they overstate here. All are accumulated
recursively from (lagged) sufficient statistics.

Weak excitation: near rest phi is the gravity column only, which does identify m (statically);
if the arm is in a pose where gravity does not load the payload and it barely moves, the
information stays small and ``estimate()`` says so (standard error above
``max_standard_error``) instead of returning a number.
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass

import numpy as np

from aostp_estimator.config import MassEstimatorConfig, default_estimator_config
from aostp_planner.config import RobotParameters, default_config
from aostp_planner.model.dynamics import forward_dynamics, mass_matrix, torque_split

# A new sample more than this many nominal periods after the last restarts the filter.
_MAX_GAP_PERIODS = 5.0


@dataclass(frozen=True)
class MassEstimate:
    """Payload estimate at time t [s] after motion start.

    ``mean`` and ``standard_error`` [kg] are the data estimate when ``valid``; otherwise the
    prior (category mean and sigma) and ``reason`` says why. ``data_mean`` and
    ``data_standard_error`` are always the data values (NaN before the first equation).
    """

    mean: float
    standard_error: float
    samples: int                # accepted input samples
    equations: int              # regression samples formed (after the filter delay)
    valid: bool
    reason: str
    rejected: int               # input samples ignored (NaN/inf, absurd, time not increasing)
    t: float                    # time of the newest accepted sample [s]
    data_mean: float
    data_standard_error: float  # by the configured method
    standard_error_rls: float   # sqrt(P s^2), for comparison
    residual_variance: float    # weighted, dimensionless (1 if the noise model is right)


class PayloadMassEstimator:
    """Weighted RLS for the payload mass m [kg], fed sample by sample."""

    def __init__(self, config: MassEstimatorConfig | None = None,
                 robot: RobotParameters | None = None) -> None:
        self.config = config if config is not None else default_estimator_config().mass_estimator
        self.robot = robot if robot is not None else default_config().robot
        self._lags = self.config.hac_lags or 2 * self.config.window_samples
        self.reset()

    # -- state -----------------------------------------------------------------------------
    def reset(self) -> None:
        """Forget everything (call at t_0 of each lift)."""
        cfg = self.config
        self._window: deque[tuple[float, np.ndarray, np.ndarray, np.ndarray]] = deque(
            maxlen=cfg.window_samples)
        self._m_ref = cfg.prior_mean              # centring of the sufficient statistics
        if cfg.use_prior_in_estimate:
            self._info = 1.0 / cfg.prior_sigma**2
        else:
            self._info = 0.0
        self._m = cfg.prior_mean                  # RLS state
        self._samples = 0
        self._equations = 0
        self._rejected = 0
        self._t_last = -math.inf
        self._dt_nominal = math.nan
        # lagged sums for the HAC covariance, scores g = a - b (m - m_ref)
        n = self._lags + 1
        self._s_aa = np.zeros(n)
        self._s_ab = np.zeros(n)
        self._s_bb = np.zeros(n)
        self._recent: deque[tuple[float, float]] = deque(maxlen=self._lags)
        # weighted residual sum of squares: sum(c) - 2 (m - m_ref) sum(a) + (m - m_ref)^2 sum(b)
        self._sum_py = 0.0      # sum phi' W y
        self._sum_pp = 0.0      # sum phi' W phi
        self._sum_yy = 0.0      # sum y' W y
        self._sum_zz = 0.0      # sum z' W z (instrument)
        self._last_equation_t = math.nan

    @property
    def delay_s(self) -> float:
        """Time from a sample's arrival to its regression equation [s] (nominal sampling)."""
        n = self.config.window_samples
        return (n - 1) / 2.0 * self._dt_nominal if math.isfinite(self._dt_nominal) else math.nan

    @property
    def last_equation_time(self) -> float:
        """Time of the state in the newest regression equation [s]."""
        return self._last_equation_t

    # -- input -----------------------------------------------------------------------------
    def _accept(self, t: float, *arrays: np.ndarray) -> bool:
        limit = self.config.max_abs_input
        ok = math.isfinite(t) and t > self._t_last
        for a in arrays:
            ok = ok and a.shape == (3,) and bool(np.all(np.isfinite(a)))
            ok = ok and bool(np.all(np.abs(a) <= limit))
        if not ok:
            self._rejected += 1
        return ok

    def update(self, t: float, q: np.ndarray, qd: np.ndarray, tau_applied: np.ndarray) -> bool:
        """Feed one sample: time [s], encoder angles [rad], tachometer velocities [rad/s],
        torques applied (commanded) [N m]. Returns False if the sample was rejected."""
        t = float(t)
        q = np.asarray(q, dtype=float)
        qd = np.asarray(qd, dtype=float)
        tau = np.asarray(tau_applied, dtype=float)
        if not self._accept(t, q, qd, tau):
            return False
        if self._window:
            dt = t - self._t_last
            if not math.isfinite(self._dt_nominal):
                self._dt_nominal = dt
            elif dt > _MAX_GAP_PERIODS * self._dt_nominal:
                self._window.clear()          # a gap: the polynomial would bridge it badly
            else:
                self._dt_nominal += 0.05 * (dt - self._dt_nominal)
        self._t_last = t
        self._samples += 1
        self._window.append((t, q, qd, tau))
        if len(self._window) == self._window.maxlen:
            self._filter_and_regress()
        return True

    def update_with_acceleration(self, t: float, q: np.ndarray, qd: np.ndarray,
                                 qdd: np.ndarray, tau_applied: np.ndarray) -> bool:
        """Feed a sample whose acceleration [rad/s^2] is known (no filtering, no delay):
        for replaying reference data and for checking the regression itself."""
        t = float(t)
        arrays = [np.asarray(a, dtype=float) for a in (q, qd, qdd, tau_applied)]
        if not self._accept(t, *arrays):
            return False
        self._t_last = t
        self._samples += 1
        zero = (0.0, 0.0, 0.0)
        self._regress(t, arrays[0], arrays[1], arrays[2], arrays[3], zero)
        return True

    # -- filter ----------------------------------------------------------------------------
    def _filter_and_regress(self) -> None:
        cfg = self.config
        w = self._window
        times = np.fromiter((s[0] for s in w), dtype=float, count=len(w))
        c = len(w) // 2
        t_eval = times[c]
        tau = w[c][3]
        if cfg.torque_hold == "zoh":
            # the centred fit's slope is the mean acceleration over [t_c-1, t_c+1], i.e. the
            # response to the torques held on both halves
            tau = 0.5 * (w[c - 1][3] + w[c][3])
        scale = (times[-1] - times[0]) / (len(w) - 1)
        x = (times - t_eval) / scale
        design = np.vander(x, cfg.poly_order + 1, increasing=True)
        rows = np.linalg.pinv(design)                  # (order+1, N): value, slope, ...
        q_win = np.stack([s[1] for s in w])
        qd_win = np.stack([s[2] for s in w])
        q_hat = rows[0] @ q_win
        qd_hat = rows[0] @ qd_win
        qdd_hat = (rows[1] @ qd_win) / scale
        gain = float(np.linalg.norm(rows[1])) / scale  # [1/s]: qdd noise = gain * qd noise
        sigma_qdd = tuple(gain * s for s in cfg.velocity_std)
        qdd_instr = None
        if cfg.instrument == "model":
            qdd_instr = forward_dynamics(self.robot, q_hat, qd_hat, tau, cfg.prior_mean)
        self._regress(t_eval, q_hat, qd_hat, qdd_hat, tau, sigma_qdd, qdd_instr)

    # -- regression ------------------------------------------------------------------------
    def _weights(self, q: np.ndarray, sigma_qdd: tuple[float, ...]) -> np.ndarray:
        var = np.asarray(self.config.torque_std, dtype=float) ** 2
        if any(s > 0.0 for s in sigma_qdd):
            m_w = self._m if self._info > 0.0 else self.config.prior_mean
            mm = mass_matrix(self.robot, q, max(m_w, 0.0))
            var = var + (mm**2) @ (np.asarray(sigma_qdd) ** 2)
        return 1.0 / var

    def _regress(self, t: float, q: np.ndarray, qd: np.ndarray, qdd: np.ndarray,
                 tau: np.ndarray, sigma_qdd: tuple[float, ...],
                 qdd_instrument: np.ndarray | None = None) -> None:
        tau0, tau1 = torque_split(self.robot, q, qd, qdd)
        phi = np.asarray(tau1, dtype=float)
        y = tau - np.asarray(tau0, dtype=float) - self._m_ref * phi   # centred at m_ref
        if qdd_instrument is None:
            z = phi
        else:
            z = np.asarray(torque_split(self.robot, q, qd, qdd_instrument)[1], dtype=float)
        wts = self._weights(q, sigma_qdd)
        a = float(np.sum(wts * z * y))
        b = float(np.sum(wts * z * phi))
        # RLS update (information form, scalar parameter, vector measurement, no forgetting)
        self._info += b
        if self._info > 0.0:
            innovation_score = a - b * (self._m - self._m_ref)
            self._m += innovation_score / self._info
        # sufficient statistics for residual variance and HAC
        self._sum_py += float(np.sum(wts * phi * y))
        self._sum_pp += float(np.sum(wts * phi * phi))
        self._sum_yy += float(np.sum(wts * y * y))
        self._sum_zz += float(np.sum(wts * z * z))
        self._s_aa[0] += a * a
        self._s_ab[0] += 2.0 * a * b
        self._s_bb[0] += b * b
        for lag, (a_old, b_old) in enumerate(reversed(self._recent), start=1):
            self._s_aa[lag] += a * a_old
            self._s_ab[lag] += a * b_old + b * a_old
            self._s_bb[lag] += b * b_old
        self._recent.append((a, b))
        self._equations += 1
        self._last_equation_t = t

    # -- output ----------------------------------------------------------------------------
    def _data_statistics(self) -> tuple[float, float, float, float]:
        """(mean, se by method, se_rls, residual variance) of the data."""
        if self._equations == 0 or self._info <= 0.0:
            return math.nan, math.nan, math.nan, math.nan
        d = self._m - self._m_ref
        info = self._info
        ssr = max(self._sum_yy - 2.0 * d * self._sum_py + d * d * self._sum_pp, 0.0)
        dof = 3 * self._equations - 1
        s2 = ssr / dof if dof > 0 else math.nan
        # IV: var = s^2 z'Wz / (z'W phi)^2; without an instrument z = phi and this is s^2 P
        se_rls = math.sqrt(s2 * self._sum_zz) / info if dof > 0 else math.nan
        gammas = self._s_aa - d * self._s_ab + d * d * self._s_bb
        lags = np.arange(gammas.size)
        bartlett = 1.0 - lags / (self._lags + 1.0)
        long_run = gammas[0] + 2.0 * float(np.sum(bartlett[1:] * gammas[1:]))
        if self.config.use_prior_in_estimate:
            long_run += 1.0 / self.config.prior_sigma**2
        se_hac = math.sqrt(max(long_run, 0.0)) / info
        # truncated kernel at the filter's moving-average order N-1: exact for residuals that
        # are white noise passed through the window (torque noise, differentiated tacho noise)
        q_ma = min(self.config.window_samples - 1, gammas.size - 1)
        ma_run = gammas[0] + 2.0 * float(np.sum(gammas[1:q_ma + 1]))
        if self.config.use_prior_in_estimate:
            ma_run += 1.0 / self.config.prior_sigma**2
        se_ma = math.sqrt(ma_run) / info if ma_run > 0.0 else se_hac
        method = self.config.standard_error_method
        se = {"hac": se_hac, "rls": se_rls, "ma": se_ma}[method]
        return self._m, se, se_rls, s2

    def estimate(self) -> MassEstimate:
        """Mean and standard error [kg] now, with validity and counts."""
        cfg = self.config
        mean, se, se_rls, s2 = self._data_statistics()
        if self._samples == 0:
            reason = "no samples"
        elif self._equations == 0:
            reason = "filter warming up"
        elif self._equations < cfg.min_equations:
            reason = f"only {self._equations} of {cfg.min_equations} regression samples"
        elif not (math.isfinite(mean) and math.isfinite(se)):
            reason = "no information (regressor zero)"
        elif se > cfg.max_standard_error:
            reason = (f"weak excitation: standard error {se:.3g} kg > "
                      f"{cfg.max_standard_error:.3g} kg")
        elif not (cfg.mass_range[0] - 3.0 * se <= mean <= cfg.mass_range[1] + 3.0 * se):
            reason = (f"implausible mass {mean:.3g} kg outside "
                      f"[{cfg.mass_range[0]:.3g}, {cfg.mass_range[1]:.3g}] kg")
        else:
            reason = "ok"
        valid = reason == "ok"
        return MassEstimate(
            mean=mean if valid else cfg.prior_mean,
            standard_error=se if valid else cfg.prior_sigma,
            samples=self._samples,
            equations=self._equations,
            valid=valid,
            reason=reason,
            rejected=self._rejected,
            t=self._t_last if self._samples else math.nan,
            data_mean=mean,
            data_standard_error=se,
            standard_error_rls=se_rls,
            residual_variance=s2,
        )
