"""Solve a BEM case with moorsim and plot an RAO (no Jupyter needed).

A 100 m x 20 m x 10 m box barge in deep water, head and beam seas, 30
frequencies: the heave and pitch RAOs are printed and, when matplotlib is
installed, plotted to ``bem_rao.png`` beside this script.

    python python/examples/bem_rao.py
"""

from pathlib import Path

import numpy as np

import moorsim

RHO, G = 1025.0, 9.81
L, B, T = 100.0, 20.0, 10.0


def main() -> None:
    # port half of the barge (y >= 0) with the y = 0 symmetry plane
    mesh = moorsim.Mesh.box_barge(L, B, T, 20, 6, 4, xz_symmetry=True)
    hydro = mesh.hydrostatics(RHO, G)
    # floating freely: mass = displaced mass, centre of gravity 4 m below the
    # waterline (GM_T = z_B + BM_T - z_G = -5 + 3.33 + 4 = 2.3 m)
    mass = moorsim.MassProperties(hydro["displaced_mass_kg"], [0.0, 0.0, -4.0], [0.35 * B, 0.25 * L, 0.25 * L])
    omega = np.linspace(0.2, 1.4, 30)
    ds = moorsim.bem.solve(mesh, omega, [180.0, 90.0], mass=mass, rho_kg_m3=RHO, g_m_s2=G)
    heave = np.abs(ds["rao"].sel(radiating_dof="Heave"))
    pitch = np.degrees(np.abs(ds["rao"].sel(radiating_dof="Pitch")))
    print(f"{'omega rad/s':>12} {'heave m/m (head)':>18} {'pitch deg/m (head)':>20} {'heave m/m (beam)':>18}")
    for k, w in enumerate(omega):
        print(f"{w:12.3f} {float(heave[k, 0]):18.4f} {float(pitch[k, 0]):20.4f} {float(heave[k, 1]):18.4f}")
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib is not installed: no plot")
        return
    fig, ax = plt.subplots(figsize=(7, 4))
    ax.plot(omega, heave[:, 0], label="heave, head seas (180°)")
    ax.plot(omega, heave[:, 1], label="heave, beam seas (90°)")
    ax.set_xlabel("ω (rad/s)")
    ax.set_ylabel("|ξ₃/ζ| (m/m)")
    ax.set_title(f"{L:.0f} m × {B:.0f} m × {T:.0f} m box barge, moorsim-bem")
    ax.legend()
    ax.grid(True, alpha=0.3)
    out = Path(__file__).with_name("bem_rao.png")
    fig.savefig(out, dpi=120, bbox_inches="tight")
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
