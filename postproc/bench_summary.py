#!/usr/bin/env python3
"""Table of `slosh6 tank` benchmark runs (jobs/bench/run.sh).

Usage:
    bench_summary.py RUN_DIR [RUN_DIR ...] [--markdown FILE] [--json FILE]

Each RUN_DIR holds summary.json (cost figures written by slosh6 tank) and tank.h5. Run
directories named CASE-rN are repeats of CASE: the table gives the fastest of them (the
most cell-steps per second per core; interference from other jobs only slows a run) with
the range over all, and for a run on several ranks its parallel efficiency against the
fastest 1-rank repeat of the same grid (CASE with -npN replaced by -np1, or -np1-cpuC for
1-rank runs bound to core C) and, where a repeat ran its 1-rank runs on every core at once
(CASE-np1-cpuC-rN for all C), against the slower run of such a set (the fastest set's):
the cores of a virtual machine need not run at the same speed at the same time, a run on
two of them goes at the slower one's, and the second figure is the efficiency of the
decomposition itself (its communication and its imbalance of work). For
runs whose name starts with "box" the slosh period and decay rate are fitted to the liquid's
centre of mass along x (tank_validation.case_slosh_box), the period compared with
T = 2 pi / sqrt((pi g/L) tanh(pi h/L)), L = 1 m, h = 0.5 m, g = 9.81, and with the same
wave under the air of the case (two layers, Lamb 1932 art. 231):
omega^2 = g k (rho_l - rho_g) / (rho_l coth(k h) + rho_g coth(k h_g)), k = pi/L, h_g = 0.5 m,
rho_l = 1000, rho_g = 1 kg/m^3 (input/tank/slosh_box.yaml): 0.1 % longer, and lowered
by the laminar wall layers, whose correction to the complex frequency has equal real and
imaginary parts (Miles, Proc. R. Soc. A 297, 1967, "Surface-wave damping in closed
basins"): omega = omega_two_fluids - lambda_laminar, another 0.09 % on the period; the
decay rate with the laminar wall-layer estimate lambda_laminar
(tank_validation.stokes_layer_decay).
"""

import argparse
import json
import re
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from tank_validation import case_slosh_box, stokes_layer_decay  # noqa: E402

G = 9.81
# input/tank/slosh_box.yaml: tank length and height, liquid depth, densities.
LENGTH, WIDTH, HEIGHT, DEPTH = 1.0, 0.5, 1.0, 0.5
RHO_LIQUID, RHO_GAS = 1000.0, 1.0
NU_LIQUID = 1e-6


def case_omega():
    """First-mode frequency of the case: two fluids, lowered by the wall layers' damping."""
    return two_fluid_omega() - stokes_layer_decay(LENGTH, WIDTH, DEPTH, NU_LIQUID)


def two_fluid_omega():
    """First-mode frequency of the interface between the liquid and the gas above it."""
    k = np.pi / LENGTH
    coth = lambda x: 1.0 / np.tanh(x)  # noqa: E731
    return np.sqrt(G * k * (RHO_LIQUID - RHO_GAS) /
                   (RHO_LIQUID * coth(k * DEPTH) + RHO_GAS * coth(k * (HEIGHT - DEPTH))))


def box_slosh(run):
    fit = case_slosh_box(run)
    return fit["period"], fit["theory"], fit["decay_rate"]


def row(run):
    s = json.loads((Path(run) / "summary.json").read_text())
    r = {"run": Path(run).name, "ranks": s["ranks"], "grid": "x".join(map(str, s["grid"])),
         "cells": s["cells"], "steps": s["steps"], "wall_s": s["wall_seconds"],
         "cell_steps_per_s_per_core": s["cell_steps_per_second_per_core"],
         "poisson_its_per_step": s["poisson_iterations_per_step"],
         "poisson_contraction": s.get("poisson_contraction_per_iteration"),
         "ms_per_step": {k: 1e3 * v for k, v in s["seconds_per_step"].items()},
         "peak_bytes_per_cell": s["peak_bytes_per_cell"]}
    if Path(run).name.startswith("box"):
        period, theory, decay = box_slosh(run)
        r.update(period=period, period_error=period / theory - 1,
                 period_error_two_fluid=period * two_fluid_omega() / (2 * np.pi) - 1,
                 period_error_case=period * case_omega() / (2 * np.pi) - 1,
                 decay_rate=decay)
    return r


def case_name(run_name):
    """The case of a run directory's name: without its repeat suffix -rN."""
    return re.sub(r"-r\d+$", "", run_name)


def concurrent_one_rank_rates(rows, grid):
    """The slowest rate of each repeat's 1-rank runs of a grid made on all cores at once."""
    sets = {}
    for r in rows:
        m = re.fullmatch(re.escape(grid) + r"-np1-cpu\d+-r(\d+)", r["run"])
        if m:
            sets.setdefault(m.group(1), []).append(r["cell_steps_per_s_per_core"])
    return [min(rates) for rates in sets.values() if len(rates) > 1]


def fastest_repeats(rows):
    """One row per case, the fastest repeat's, with the range over the repeats and the
    parallel efficiency of multi-rank cases against the same grid's 1-rank case."""
    cases = {}
    for r in rows:
        cases.setdefault(case_name(r["run"]), []).append(r)
    best = {}
    for case, repeats in cases.items():
        rates = [r["cell_steps_per_s_per_core"] for r in repeats]
        b = dict(max(repeats, key=lambda r: r["cell_steps_per_s_per_core"]))
        b.update(run=case, repeats=len(repeats), rate_min=min(rates), rate_max=max(rates))
        best[case] = b
    for case, b in best.items():
        grid = re.sub(r"-np\d+$", "", case)
        ones = [o["cell_steps_per_s_per_core"] for c, o in best.items()
                if re.fullmatch(re.escape(grid) + r"-np1(-cpu\d+)?", c)]
        if b["ranks"] > 1 and ones:
            b["efficiency"] = b["cell_steps_per_s_per_core"] / max(ones)
            concurrent = concurrent_one_rank_rates(rows, grid)
            if concurrent:
                b["efficiency_concurrent"] = b["cell_steps_per_s_per_core"] / max(concurrent)
    return list(best.values())


def markdown(rows):
    head = ("| run | ranks | grid | steps | wall (s) | cell-steps/s/core | repeats: range | "
            "efficiency: against the fastest 1-rank run, the slower of 1-rank runs at once | "
            "its/step (residual factor per iteration) | ms/step: "
            "advection, curvature+tension, momentum, pressure, integrals, output | "
            "bytes/cell | period (s) | error | error, two fluids | error, two fluids and wall layers | "
            "decay (1/s) |")
    lines = [head, "|" + " --- |" * 17]
    for r in rows:
        ms = r["ms_per_step"]
        split = ", ".join(f"{ms[k]:.2f}" for k in ("advection", "curvature_tension", "momentum",
                                                    "pressure", "integrals", "output"))
        slosh = (f"{r['period']:.5f} | {100 * r['period_error']:+.3f} % | "
                 f"{100 * r['period_error_two_fluid']:+.3f} % | "
                 f"{100 * r['period_error_case']:+.3f} % | {r['decay_rate']:.4f}"
                 if "period" in r else " | | | | ")
        spread = (f"{r['repeats']}: {r['rate_min']:,.0f} - {r['rate_max']:,.0f}"
                  if r.get("repeats", 1) > 1 else "1")
        efficiency = f"{100 * r['efficiency']:.0f} %" if "efficiency" in r else ""
        contraction = (f" ({r['poisson_contraction']:.3f})"
                       if r.get("poisson_contraction") is not None else "")
        if "efficiency_concurrent" in r:
            efficiency += f", {100 * r['efficiency_concurrent']:.0f} %"
        lines.append(f"| {r['run']} | {r['ranks']} | {r['grid']} | {r['steps']} | {r['wall_s']:.1f} | "
                     f"{r['cell_steps_per_s_per_core']:,.0f} | {spread} | {efficiency} | "
                     f"{r['poisson_its_per_step']:.2f}{contraction} | "
                     f"{split} | {r['peak_bytes_per_cell']:.0f} | {slosh} |")
    if any("period" in r for r in rows):
        lines.append("")
        lines.append(f"Laminar wall-layer estimate of the box's decay rate: "
                     f"{stokes_layer_decay(LENGTH, WIDTH, DEPTH, NU_LIQUID):.4f} /s.")
    return "\n".join(lines) + "\n"


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("runs", nargs="+")
    parser.add_argument("--markdown")
    parser.add_argument("--json")
    args = parser.parse_args()
    rows = fastest_repeats([row(r) for r in args.runs])
    text = markdown(rows)
    print(text)
    if args.markdown:
        Path(args.markdown).write_text(text)
    if args.json:
        Path(args.json).write_text(json.dumps(rows, indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main())
