"""The symbolic statement of iceplan's NLP pieces (docs/formulation.md), one kernel each.

Every kernel is a segment-local (or node-local) function with a documented local
variable tuple `z`, a parameter tuple `p` and `rows` outputs. generate.py derives the
Jacobian and the multiplier-weighted Hessian (lower triangle) from these statements;
nothing here is differentiated by hand.
"""

from dataclasses import dataclass
from typing import List

import sympy as sp

GRAVITY_MPS2 = sp.Float(9.81)


DEFECT = "defect"  # rows are constraints g = 0 of one segment
OBJECTIVE = "objective"  # one row: a term summed into the objective
PATH = "path"  # rows are inequality constraints at one node or one segment's midpoint


@dataclass
class Kernel:
    name: str
    doc: str
    kind: str  # DEFECT | OBJECTIVE | PATH
    variables: List[sp.Symbol]  # the local tuple z, in order
    parameters: List[sp.Symbol]  # the parameter tuple p, in order
    outputs: List[sp.Expr]  # one per row


# The name C++ gives each symbol of a local or parameter tuple: generated code indexes z by
# kLocal<name> and p by kParam<name>, so hand-written code never counts positions.
CONSTANT_NAMES = {
    "N0": "North0", "E0": "East0", "V0": "Speed0", "psi0": "Heading0", "a0": "Accel0",
    "phi0": "Bank0", "N1": "North1", "E1": "East1", "V1": "Speed1", "psi1": "Heading1",
    "a1": "Accel1", "phi1": "Bank1", "U0": "Uncertainty0", "U1": "Uncertainty1",
    "N": "North", "E": "East", "U": "Uncertainty", "a": "Accel", "phi": "Bank",
    "T": "SegmentLength", "wind_N": "WindNorth", "wind_E": "WindEast",
    "TN0": "TargetNorth0", "TE0": "TargetEast0", "TNc": "TargetNorthMid", "TEc": "TargetEastMid",
    "TN1": "TargetNorth1", "TE1": "TargetEast1", "TN": "TargetNorth", "TE": "TargetEast",
    "alpha": "Alpha", "b": "B", "k": "K", "gamma": "Gamma", "eps": "Smoothing",
    "weight": "Weight", "weight_accel": "WeightAccel", "weight_bank": "WeightBank",
    "CN": "CentreNorth", "CE": "CentreEast", "inv_r2": "InverseRadiusSquared",
}


def _symbols(names):
    return list(sp.symbols(names, real=True, seq=True))


def uav_rates(north, east, speed, heading, accel, bank, wind_north, wind_east):
    """f(x, u) of the UAV, docs/formulation.md 'Dynamics'."""
    del north, east  # the kinematics do not depend on position
    return [
        speed * sp.cos(heading) + wind_north,
        speed * sp.sin(heading) + wind_east,
        accel,
        GRAVITY_MPS2 * sp.tan(bank) / speed,
    ]


def smoothed_distance(north, east, target_north, target_east, eps):
    return sp.sqrt((target_north - north) ** 2 + (target_east - east) ** 2 + eps**2)


def uncertainty_rate(u, north, east, target_north, target_east, alpha, b, k, gamma, eps):
    beta = b * sp.exp(-k * smoothed_distance(north, east, target_north, target_east, eps))
    return u * (alpha - beta) + gamma


def _collocation_state(x0, x1, f0, f1, T):
    """x_c = (x0 + x1)/2 + (T/8)(f0 - f1), componentwise."""
    return [(a + b) / 2 + T / 8 * (fa - fb) for a, b, fa, fb in zip(x0, x1, f0, f1)]


def _collocation_slope(x0, x1, f0, f1, T):
    """xdot_c = (3/(2T))(x1 - x0) - (f0 + f1)/4 for one component."""
    return sp.Rational(3, 2) / T * (x1 - x0) - (f0 + f1) / 4


def uav_defect() -> Kernel:
    N0, E0, V0, psi0, a0, phi0, N1, E1, V1, psi1, a1, phi1 = _symbols(
        "N0 E0 V0 psi0 a0 phi0 N1 E1 V1 psi1 a1 phi1")
    T, wN, wE = _symbols("T wind_N wind_E")
    x0, x1 = [N0, E0, V0, psi0], [N1, E1, V1, psi1]
    ac, phic = (a0 + a1) / 2, (phi0 + phi1) / 2
    f0 = uav_rates(*x0, a0, phi0, wN, wE)
    f1 = uav_rates(*x1, a1, phi1, wN, wE)
    xc = _collocation_state(x0, x1, f0, f1, T)
    fc = uav_rates(*xc, ac, phic, wN, wE)
    defect = [fc[i] - _collocation_slope(x0[i], x1[i], f0[i], f1[i], T) for i in range(4)]
    return Kernel(
        name="UavDefect",
        doc="Hermite-Simpson defect of the UAV kinematics over one segment (rows: N, E, V, psi).",
        kind=DEFECT,
        variables=[N0, E0, V0, psi0, a0, phi0, N1, E1, V1, psi1, a1, phi1],
        parameters=[T, wN, wE],
        outputs=defect,
    )


def uncertainty_defect() -> Kernel:
    N0, E0, V0, psi0, a0, phi0, N1, E1, V1, psi1, a1, phi1, U0, U1 = _symbols(
        "N0 E0 V0 psi0 a0 phi0 N1 E1 V1 psi1 a1 phi1 U0 U1")
    T, wN, wE = _symbols("T wind_N wind_E")
    tn0, te0, tnc, tec, tn1, te1 = _symbols("TN0 TE0 TNc TEc TN1 TE1")
    alpha, b, k, gamma, eps = _symbols("alpha b k gamma eps")
    uav0, uav1 = [N0, E0, V0, psi0], [N1, E1, V1, psi1]
    f0 = uav_rates(*uav0, a0, phi0, wN, wE) + [
        uncertainty_rate(U0, N0, E0, tn0, te0, alpha, b, k, gamma, eps)]
    f1 = uav_rates(*uav1, a1, phi1, wN, wE) + [
        uncertainty_rate(U1, N1, E1, tn1, te1, alpha, b, k, gamma, eps)]

    # Only the U row is this kernel's output (the UAV rows are UavDefect's), but N_c and E_c
    # are the UAV's own collocation point, so they come from the full state's HS midpoint.
    xc = _collocation_state(uav0 + [U0], uav1 + [U1], f0, f1, T)
    fu_c = uncertainty_rate(xc[4], xc[0], xc[1], tnc, tec, alpha, b, k, gamma, eps)
    udot_c = _collocation_slope(U0, U1, f0[4], f1[4], T)
    return Kernel(
        name="UncertaintyDefect",
        doc=("Hermite-Simpson defect of one target's information uncertainty over one segment. "
             "Target position at node 0, the collocation point and node 1 are parameters, so a "
             "drifting target needs no new derivation."),
        kind=DEFECT,
        variables=[N0, E0, V0, psi0, a0, phi0, N1, E1, V1, psi1, a1, phi1, U0, U1],
        parameters=[T, wN, wE, tn0, te0, tnc, tec, tn1, te1, alpha, b, k, gamma, eps],
        outputs=[fu_c - udot_c],
    )


UAV_SUFFIX = "_u"  # symbols of UAV u >= 1 of a team kernel: N0_u1 is UAV 1's N0


def _uav_symbols(uav):
    """One UAV's segment locals, in UavDefect's order; UAV 0's are UavDefect's own names."""
    names = "N0 E0 V0 psi0 a0 phi0 N1 E1 V1 psi1 a1 phi1".split()
    suffix = "" if uav == 0 else UAV_SUFFIX + str(uav)
    return _symbols(" ".join(name + suffix for name in names))


def _collocation_position(locals12, T, wN, wE):
    """The HS collocation point's N and E of one UAV from its 12 segment locals."""
    N0, E0, V0, psi0, a0, phi0, N1, E1, V1, psi1, a1, phi1 = locals12
    x0, x1 = [N0, E0, V0, psi0], [N1, E1, V1, psi1]
    f0 = uav_rates(*x0, a0, phi0, wN, wE)
    f1 = uav_rates(*x1, a1, phi1, wN, wE)
    xc = _collocation_state(x0, x1, f0, f1, T)
    return xc[0], xc[1]


def team_uncertainty_defect(num_uavs) -> Kernel:
    """UncertaintyDefect with the observation rates of num_uavs UAVs summed:
    dU/dt = U (alpha - sum_i b exp(-k rho_i)) + gamma."""
    uavs = [_uav_symbols(u) for u in range(num_uavs)]
    U0, U1 = _symbols("U0 U1")
    T, wN, wE = _symbols("T wind_N wind_E")
    tn0, te0, tnc, tec, tn1, te1 = _symbols("TN0 TE0 TNc TEc TN1 TE1")
    alpha, b, k, gamma, eps = _symbols("alpha b k gamma eps")

    def observation(north, east, tn, te):
        return b * sp.exp(-k * smoothed_distance(north, east, tn, te, eps))

    beta0 = sum(observation(u[0], u[1], tn0, te0) for u in uavs)
    beta1 = sum(observation(u[6], u[7], tn1, te1) for u in uavs)
    midpoints = [_collocation_position(u, T, wN, wE) for u in uavs]
    betac = sum(observation(n, e, tnc, tec) for n, e in midpoints)
    f0 = U0 * (alpha - beta0) + gamma
    f1 = U1 * (alpha - beta1) + gamma
    uc = (U0 + U1) / 2 + T / 8 * (f0 - f1)
    fc = uc * (alpha - betac) + gamma
    udot_c = _collocation_slope(U0, U1, f0, f1, T)
    return Kernel(
        name="UncertaintyDefect%dUavs" % num_uavs,
        doc=("UncertaintyDefect of a team of %d UAVs: their observation rates add. Locals: each "
             "UAV's 12 segment locals in UavDefect's order (UAV u's from u * kUavStride), then "
             "U0 U1." % num_uavs),
        kind=DEFECT,
        variables=[v for u in uavs for v in u] + [U0, U1],
        parameters=[T, wN, wE, tn0, te0, tnc, tec, tn1, te1, alpha, b, k, gamma, eps],
        outputs=[fc - udot_c],
    )


def separation_at_node() -> Kernel:
    N, E, N_other, E_other = _symbols("N E N_u1 E_u1")
    (inv_r2,) = _symbols("inv_r2")
    return Kernel(
        "SeparationAtNode",
        "Squared distance between two UAVs over the squared separation, at one node: >= 1 keeps "
        "them apart.",
        PATH, [N, E, N_other, E_other], [inv_r2],
        [_scaled_squared_distance(N, E, N_other, E_other, inv_r2)])


def separation_at_midpoint() -> Kernel:
    first, second = _uav_symbols(0), _uav_symbols(1)
    T, wN, wE = _symbols("T wind_N wind_E")
    (inv_r2,) = _symbols("inv_r2")
    n_a, e_a = _collocation_position(first, T, wN, wE)
    n_b, e_b = _collocation_position(second, T, wN, wE)
    return Kernel(
        "SeparationAtMidpoint",
        "SeparationAtNode at a segment's collocation point, each UAV at its own Hermite-Simpson "
        "midpoint. Locals: each UAV's 12 segment locals in UavDefect's order (the second's from "
        "kUavStride).",
        PATH, first + second, [T, wN, wE, inv_r2],
        [_scaled_squared_distance(n_a, e_a, n_b, e_b, inv_r2)])


def _scaled_squared_distance(north, east, centre_north, centre_east, inv_r2):
    """(rho / r)^2: 1 on the circle's edge, so every zone's row is of order one whatever its size."""
    return ((north - centre_north) ** 2 + (east - centre_east) ** 2) * inv_r2


def zone_at_node() -> Kernel:
    N, E = _symbols("N E")
    cn, ce, inv_r2 = _symbols("CN CE inv_r2")
    return Kernel(
        "ZoneAtNode",
        "Squared distance to a zone's centre over its squared radius, at one node: >= 1 keeps "
        "out of the circle, <= 1 keeps inside it.",
        PATH, [N, E], [cn, ce, inv_r2], [_scaled_squared_distance(N, E, cn, ce, inv_r2)])


def zone_at_midpoint() -> Kernel:
    N0, E0, V0, psi0, a0, phi0, N1, E1, V1, psi1, a1, phi1 = _symbols(
        "N0 E0 V0 psi0 a0 phi0 N1 E1 V1 psi1 a1 phi1")
    T, wN, wE = _symbols("T wind_N wind_E")
    cn, ce, inv_r2 = _symbols("CN CE inv_r2")
    x0, x1 = [N0, E0, V0, psi0], [N1, E1, V1, psi1]
    f0 = uav_rates(*x0, a0, phi0, wN, wE)
    f1 = uav_rates(*x1, a1, phi1, wN, wE)
    xc = _collocation_state(x0, x1, f0, f1, T)
    return Kernel(
        "ZoneAtMidpoint",
        "ZoneAtNode at a segment's Hermite-Simpson collocation point (the cubic's midpoint), "
        "where the path between two nodes comes closest to a circle the nodes straddle.",
        PATH,
        [N0, E0, V0, psi0, a0, phi0, N1, E1, V1, psi1, a1, phi1],
        [T, wN, wE, cn, ce, inv_r2],
        [_scaled_squared_distance(xc[0], xc[1], cn, ce, inv_r2)],
    )


def quadratic_distance() -> Kernel:
    N, E = _symbols("N E")
    tn, te, w = _symbols("TN TE weight")
    return Kernel("QuadraticDistance", "Objective term w ((N - TN)^2 + (E - TE)^2) at one node.",
                  OBJECTIVE, [N, E], [tn, te, w], [w * ((N - tn) ** 2 + (E - te) ** 2)])


def norm_distance() -> Kernel:
    N, E = _symbols("N E")
    tn, te, eps, w = _symbols("TN TE eps weight")
    return Kernel("NormDistance", "Objective term w rho at one node, rho smoothed by eps.",
                  OBJECTIVE, [N, E], [tn, te, eps, w], [w * smoothed_distance(N, E, tn, te, eps)])


def exponential_distance() -> Kernel:
    N, E = _symbols("N E")
    tn, te, eps, k, w = _symbols("TN TE eps k weight")
    return Kernel("ExponentialDistance", "Objective term -w exp(-k rho) at one node.",
                  OBJECTIVE, [N, E], [tn, te, eps, k, w],
                  [-w * sp.exp(-k * smoothed_distance(N, E, tn, te, eps))])


def uncertainty_level() -> Kernel:
    (U,) = _symbols("U")
    (w,) = _symbols("weight")
    return Kernel("UncertaintyLevel", "Objective term w U of one target at one node.", OBJECTIVE,
                  [U], [w], [w * U])


def input_effort() -> Kernel:
    a, phi = _symbols("a phi")
    wa, wr = _symbols("weight_accel weight_bank")
    return Kernel("InputEffort", "Objective term W_a a^2 + W_r phi^2 at one node.", OBJECTIVE,
                  [a, phi], [wa, wr], [wa * a**2 + wr * phi**2])


def all_kernels():
    """(header file stem, kernels in that header)."""
    return [
        ("uav_defect", [uav_defect()]),
        ("uncertainty_defect", [uncertainty_defect()]),
        ("team_uncertainty_defect", [team_uncertainty_defect(n) for n in (2, 3)]),
        ("zone_terms", [zone_at_node(), zone_at_midpoint()]),
        ("separation_terms", [separation_at_node(), separation_at_midpoint()]),
        ("objective_terms", [quadratic_distance(), norm_distance(), exponential_distance(),
                             uncertainty_level(), input_effort()]),
    ]
