"""The paper's figures from a results folder: Fig. 2 (3D path), Fig. 3 (tracking errors),
Fig. 4 (estimates against their true values), and the thrusts."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt


def _save(figure, path: Path) -> Path:
    figure.tight_layout()
    figure.savefig(path, dpi=120)
    plt.close(figure)
    return path


def plot_all(results, truth: dict[str, float], out: Path) -> list[Path]:
    """Write the PNGs into ``out``; ``truth`` holds the plant's sigma_*, W (if known)."""
    t = results["time"]
    x, y, z = (results[f"plant.{n}"] for n in ("x", "y", "z"))
    x_d, y_d, z_d = (results[f"reference.{n}"] for n in ("x_d", "y_d", "z_d"))
    written = []

    figure = plt.figure(figsize=(7, 6))
    axes = figure.add_subplot(projection="3d")
    axes.plot(x_d, y_d, z_d, color="red", label="reference")
    axes.plot(x, y, z, color="blue", label="AUV")
    axes.set(xlabel="x [m]", ylabel="y [m]", zlabel="z [m] (down)",
             title="Fig. 2: 3D tracking result")
    axes.invert_zaxis()
    axes.legend()
    written.append(_save(figure, out / "fig2_path3d.png"))

    figure, panels = plt.subplots(3, 1, figsize=(8, 7), sharex=True)
    for axes, error, name in zip(panels, (x - x_d, y - y_d, z - z_d), "xyz"):
        axes.plot(t, error, color="blue")
        axes.axhline(0.0, color="grey", linewidth=0.5)
        axes.set_ylabel(f"{name} - {name}_d [m]")
        late = t >= 60.0
        if late.any():
            bound = max(abs(error[late]).max() * 1.5, 1e-4)
            inset = axes.inset_axes([0.45, 0.38, 0.53, 0.48])
            inset.plot(t[late], error[late], color="blue", linewidth=0.8)
            inset.set_ylim(-bound, bound)
            inset.set_title("t >= 60 s", fontsize=8)
            inset.tick_params(labelsize=7)
    panels[0].set_title("Fig. 3: distance tracking errors")
    panels[-1].set_xlabel("time [s]")
    written.append(_save(figure, out / "fig3_errors.png"))

    if "controller.W_hat" not in results:  # not an adaptive controller: no Fig. 4
        written.append(_thrusts(results, t, out))
        return written
    figure, panels = plt.subplots(2, 2, figsize=(9, 6), sharex=True)
    items = [("W + sigma_w", results["controller.W_hat"] + results["controller.sigma_w_hat"],
              truth.get("W", float("nan")) + truth.get("sigma_w", float("nan"))),
             ("sigma_u", results["controller.sigma_u_hat"], truth.get("sigma_u")),
             ("sigma_v", results["controller.sigma_v_hat"], truth.get("sigma_v")),
             ("W (only the sum is identifiable)", results["controller.W_hat"], truth.get("W"))]
    for axes, (name, estimate, true) in zip(panels.flat, items):
        axes.plot(t, estimate, color="blue", label="estimate")
        if true is not None:
            axes.axhline(true, color="red", linestyle="--", label="true value")
        axes.set_title(name)
        axes.legend(fontsize=8)
    for axes in panels[-1]:
        axes.set_xlabel("time [s]")
    figure.suptitle("Fig. 4: buoyancy and disturbance estimates [N]")
    written.append(_save(figure, out / "fig4_estimates.png"))
    written.append(_thrusts(results, t, out))
    return written


def _thrusts(results, t, out: Path) -> Path:
    figure, panels = plt.subplots(3, 1, figsize=(8, 6), sharex=True)
    for axes, name, unit in zip(panels, ("tau_u", "tau_r", "tau_w"), ("N", "N m", "N")):
        axes.plot(t, results[f"controller.{name}"], color="blue")
        axes.set_ylabel(f"{name} [{unit}]")
    panels[0].set_title("Thrusts")
    panels[-1].set_xlabel("time [s]")
    return _save(figure, out / "thrusts.png")
