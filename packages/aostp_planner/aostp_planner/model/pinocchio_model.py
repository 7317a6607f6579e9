"""The MANUTEC r3 (first three joints) as a Pinocchio model, built in code.

An independent implementation of the rigid-body dynamics of ch. 4 used to verify the
closed form (4.14)-(4.29) in :mod:`aostp_planner.model.dynamics` (RNEA, CRBA, ABA).

Frames (all right-handed, units m, kg, kg m^2):

* O1 (joint 1, revolute about z): base frame rotated by theta_1 about the vertical z0.
  Arm 1 only contributes I_A1 about that axis; its mass sits on the axis (irrelevant).
* O2 (joint 2, revolute about x): origin at height a1 on the joint-1 axis (a2 = 0), fixed
  rotation Rz(pi/2) from O1, so x2 = y1 is the horizontal joint-2 axis and z2 points
  along arm 2 (vertical at theta_2 = 0). A positive theta_2 tilts z2 towards +x1, as
  (3.5)-(3.7) require. COM s2 = (s2x, 0, s2z) and I_A2 (about the COM) are given in O2.
* O3 (joint 3, revolute about x, parallel to joint 2): origin a3 along z2; z3 points
  along arm 3; COM s3 and I_A3 in O3. The TCP frame sits a4 along z3.
* Payload: a point mass m at the TCP, added to the inertia of body 3.
* Motor rotors: ``model.armature`` = rho_i^2 I_R_i (diagonal). Rotor 3 is carried by
  arm 2; its kinetic energy 1/2 I_R3 (thetadot_2 + rho_3 thetadot_3)^2 (4.12) also
  couples joints 2 and 3 by rho_3 I_R3 (the rho_3 I_R3 term of J23 (4.21)). A diagonal
  armature cannot express this, so it is added explicitly: M[1, 2] = M[2, 1] += rho_3 I_R3,
  i.e. tau_2 += rho_3 I_R3 thetaddot_3 and tau_3 += rho_3 I_R3 thetaddot_2. The bare I_R3
  of J22 that the same energy would give is absent in (4.20) (read as part of I_A2,11)
  and is not added. Rotor 2 (axis x2, perpendicular to z1) gives no joint-1 coupling.

Gravity is -g z0 (4.13). Torques are at the gear output shaft [N m].
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import pinocchio as pin

from aostp_planner.config import InertiaTensor, RobotParameters
from aostp_planner.errors import InputError

#: Mass given to arm 1 [kg]; it lies on the joint-1 axis and does not affect any torque.
ARM1_MASS = 1.0
TCP_FRAME = "tcp"


def _inertia_matrix(t: InertiaTensor) -> np.ndarray:
    return np.array([[t.xx, t.xy, t.xz], [t.xy, t.yy, t.yz], [t.xz, t.yz, t.zz]])


def _rz(angle: float) -> np.ndarray:
    c, s = np.cos(angle), np.sin(angle)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


@dataclass
class R3Model:
    """A Pinocchio model of the robot plus what the explicit rotor coupling needs.

    ``coupling`` is the 3x3 matrix rho_3 I_R3 (e_2 e_3^T + e_3 e_2^T) to add to pin.crba.
    ``arm3_inertia`` is body 3 without payload (for :func:`set_payload`).
    """

    model: pin.Model
    data: pin.Data
    params: RobotParameters
    coupling: np.ndarray
    arm3_inertia: pin.Inertia
    payload_mass: float = 0.0
    tcp_frame_id: int = field(default=-1)


def _check_mass(payload_mass: float) -> float:
    m = float(payload_mass)
    if not np.isfinite(m) or m < 0.0:
        raise InputError(f"payload mass must be finite and >= 0 kg, got {payload_mass!r}")
    return m


def build_model(p: RobotParameters, payload_mass: float = 0.0) -> R3Model:
    """Build the three-joint MANUTEC r3 with a point payload ``payload_mass`` [kg] at the TCP."""
    m = _check_mass(payload_mass)
    model = pin.Model()
    model.name = "manutec_r3_3dof"
    model.gravity = pin.Motion(np.array([0.0, 0.0, -p.g]), np.zeros(3))

    j1 = model.addJoint(0, pin.JointModelRZ(), pin.SE3.Identity(), "joint1")
    arm1 = pin.Inertia(ARM1_MASS, np.zeros(3), np.diag([p.I_A1, p.I_A1, p.I_A1]))
    model.appendBodyToJoint(j1, arm1, pin.SE3.Identity())

    j2 = model.addJoint(
        j1, pin.JointModelRX(), pin.SE3(_rz(np.pi / 2.0), np.array([0.0, 0.0, p.a1])), "joint2"
    )
    arm2 = pin.Inertia(p.m_G2, np.array(p.s2, dtype=float), _inertia_matrix(p.I_A2))
    model.appendBodyToJoint(j2, arm2, pin.SE3.Identity())

    j3 = model.addJoint(
        j2, pin.JointModelRX(), pin.SE3(np.eye(3), np.array([0.0, 0.0, p.a3])), "joint3"
    )
    arm3 = pin.Inertia(p.m_G3, np.array(p.s3, dtype=float), _inertia_matrix(p.I_A3))
    model.appendBodyToJoint(j3, arm3, pin.SE3.Identity())

    tcp = pin.SE3(np.eye(3), np.array([0.0, 0.0, p.a4]))
    tcp_id = model.addFrame(pin.Frame(TCP_FRAME, j3, tcp, pin.FrameType.OP_FRAME))

    model.armature = np.array([p.rho[i] ** 2 * p.I_R[i] for i in range(3)])
    coupling = np.zeros((3, 3))
    coupling[1, 2] = coupling[2, 1] = p.rho[2] * p.I_R[2]

    robot = R3Model(
        model=model,
        data=model.createData(),
        params=p,
        coupling=coupling,
        arm3_inertia=pin.Inertia(arm3),
        tcp_frame_id=tcp_id,
    )
    set_payload(robot, m)
    return robot


def set_payload(robot: R3Model, payload_mass: float) -> None:
    """Replace the TCP point mass [kg] in place (cheap: one inertia update)."""
    m = _check_mass(payload_mass)
    point = pin.Inertia(m, np.array([0.0, 0.0, robot.params.a4]), np.zeros((3, 3)))
    robot.model.inertias[3] = robot.arm3_inertia + point
    robot.payload_mass = m


def _vec(x: object, name: str) -> np.ndarray:
    arr = np.asarray(x, dtype=float)
    if arr.shape != (3,):
        raise InputError(f"{name} must have shape (3,), got {arr.shape}")
    return arr


def rnea_torque(robot: R3Model, q: object, qd: object, qdd: object) -> np.ndarray:
    """tau = RNEA(q, qd, qdd) + coupling qdd [N m]; equals (4.14)-(4.16)."""
    q, qd, qdd = _vec(q, "q"), _vec(qd, "qd"), _vec(qdd, "qdd")
    tau = pin.rnea(robot.model, robot.data, q, qd, qdd)
    return np.array(tau) + robot.coupling @ qdd


def mass_matrix(robot: R3Model, q: object) -> np.ndarray:
    """M(theta) (4.66) = pin.crba (incl. armature) + explicit rotor coupling [kg m^2]."""
    M = pin.crba(robot.model, robot.data, _vec(q, "q"))
    M = np.triu(M) + np.triu(M, 1).T
    return M + robot.coupling


def bias_torque(robot: R3Model, q: object, qd: object) -> np.ndarray:
    """h(theta, thetadot) (4.67) by pin.nonLinearEffects [N m]."""
    return np.array(pin.nonLinearEffects(robot.model, robot.data, _vec(q, "q"), _vec(qd, "qd")))


def aba_uncoupled(robot: R3Model, q: object, qd: object, tau: object) -> np.ndarray:
    """Plain pin.aba [rad/s^2]: forward dynamics WITHOUT the rotor coupling."""
    return np.array(
        pin.aba(robot.model, robot.data, _vec(q, "q"), _vec(qd, "qd"), _vec(tau, "tau"))
    )


def forward_dynamics(robot: R3Model, q: object, qd: object, tau: object) -> np.ndarray:
    """thetaddot [rad/s^2] solving (M_pin + C) thetaddot = tau - h (the plant's hot path).

    M_pin from pin.crba (upper triangle, incl. armature), h from pin.nonLinearEffects, the
    rotor coupling C added and the symmetric 3x3 system solved by its adjugate: about 9 us
    a call, 5x faster than ABA plus the Minverse correction (same result to rounding).
    """
    q, qd, tau = _vec(q, "q"), _vec(qd, "qd"), _vec(tau, "tau")
    M = pin.crba(robot.model, robot.data, q)
    h = pin.nonLinearEffects(robot.model, robot.data, q, qd)
    C = robot.coupling
    m00, m01, m02 = M[0, 0] + C[0, 0], M[0, 1] + C[0, 1], M[0, 2] + C[0, 2]
    m11, m12, m22 = M[1, 1] + C[1, 1], M[1, 2] + C[1, 2], M[2, 2] + C[2, 2]
    b0, b1, b2 = tau[0] - h[0], tau[1] - h[1], tau[2] - h[2]
    c00, c01, c02 = m11 * m22 - m12 * m12, m02 * m12 - m01 * m22, m01 * m12 - m02 * m11
    c11, c12, c22 = m00 * m22 - m02 * m02, m01 * m02 - m00 * m12, m00 * m11 - m01 * m01
    det = m00 * c00 + m01 * c01 + m02 * c02
    return np.array([c00 * b0 + c01 * b1 + c02 * b2, c01 * b0 + c11 * b1 + c12 * b2,
                     c02 * b0 + c12 * b1 + c22 * b2]) / det


def tcp_placement(robot: R3Model, q: object) -> pin.SE3:
    """Placement of the TCP frame in the base frame after forward kinematics."""
    pin.framesForwardKinematics(robot.model, robot.data, _vec(q, "q"))
    return pin.SE3(robot.data.oMf[robot.tcp_frame_id])
