"""Control effort vs realised bag mass, deterministic vs robust reference (Fig. 10.19 style).

For every true mass the simulated controller (plant: Pinocchio with the true mass; feed-forward
with the planned mean 7.5 kg) follows the deterministic 7.5 kg optimum and the robust
(7.5, sigma) optimum; the motion-phase effort R_ge = sum_i integral Delta u_i^2 dt [V^2 s]
(and the torque form [(N m)^2 s]) is printed for the cell gains and the printed (5.26)/(5.27)
gains.

    AOSTP_CACHE_DIR=/tmp/aostp_cache python scripts/control_effort_study.py [--sigma 2.5 ...]
"""

from __future__ import annotations

import argparse
import dataclasses as dc

import numpy as np

from aostp_planner.problem import MassModel
from aostp_planner.solve import AostpSolver
from baggage_cell_sim.controller import DISSERTATION_KD, DISSERTATION_KP, Gains
from baggage_cell_sim.cycle import CellConfig, load_cell_config, run_cycle


def motion_cell(gains: Gains | None) -> CellConfig:
    """The cell config without dwells, optionally with other gains."""
    cell = load_cell_config()
    cell = dc.replace(cell, cycle=dc.replace(cell.cycle, pickup_dwell_s=0.0, drop_dwell_s=0.0))
    if gains is not None:
        cell = dc.replace(cell, controller=dc.replace(cell.controller, gains=gains))
    return cell


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--mean", type=float, default=7.5, help="planned mean mass [kg]")
    ap.add_argument("--sigma", type=float, nargs="+", default=[2.5], help="robust sigma [kg]")
    ap.add_argument("--masses", type=float, nargs="+",
                    default=[float(m) for m in np.arange(0.0, 15.01, 1.5)])
    args = ap.parse_args()
    solver = AostpSolver()
    refs = {"det": solver.solve(solver.stage0_input(MassModel(args.mean)))}
    for s in args.sigma:
        refs[f"rob{s:g}"] = solver.solve(solver.stage0_input(MassModel(args.mean, s)))
    for name, sol in refs.items():
        print(f"{name}: verified={sol.verified} t_f={sol.duration:.4f} s")
    for label, gains in (("cell gains (config/cell.yaml)", None),
                         ("printed gains (5.26)/(5.27)", Gains(DISSERTATION_KP, DISSERTATION_KD))):
        cell = motion_cell(gains)
        print(f"\n== {label}; effort R_ge over t_0..t_f [V^2 s], torque form [(N m)^2 s]")
        head = "  m [kg] " + "".join(f"{n:>12}" for n in refs)
        head += "".join(f"  {n}/det" for n in refs if n != "det")
        head += "".join(f"{n + ' Nm2s':>16}" for n in refs)
        print(head)
        totals = {n: 0.0 for n in refs}
        for m in args.masses:
            res = {n: run_cycle(sol.trajectory, args.mean, m, None, cell=cell)
                   for n, sol in refs.items()}
            R = {n: r.control_effort_total for n, r in res.items()}
            line = f"  {m:6.2f} " + "".join(f"{R[n]:12.5f}" for n in refs)
            for n in refs:
                if n != "det":
                    line += f"  {100.0 * R[n] / R['det']:7.1f}%" if R["det"] > 1e-9 else "      -"
            line += "".join(f"{res[n].control_effort_torque_total:16.1f}" for n in refs)
            print(line)
            for n in refs:
                totals[n] += R[n]
        print("  sum    " + "".join(f"{totals[n]:12.5f}" for n in refs) + "".join(
            f"  {100.0 * totals[n] / totals['det']:7.1f}%" for n in refs if n != "det"))


if __name__ == "__main__":
    main()
