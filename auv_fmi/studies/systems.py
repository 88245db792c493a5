"""The realistic loop's system files, written from one description: ``systems/realistic.ssd``
(ARC), ``systems/realistic_lospid.ssd`` (LOS + PID as ``controller``) and
``systems/realistic_native.ssd`` and ``systems/realistic_lospid_native.ssd`` (the C twins
of every FMU of the first two: no Python in the loop, for Monte Carlo studies), the same
loop. ``python -m auv_fmi.studies.systems`` rewrites them; tests/test_realistic.py keeps
them equal to what this module writes. The in-process loops of the studies take their
connections and order from here too (auv_fmi.studies.realistic, closed_loop).

The loop (docs/realism.md): the plant's true state goes to the sensors, their reports to
the navigation filter, its estimate (under the plant's names) to the controller, the
controller's command to the thrusters and to the filter (which lags it as the thrusters
do), the delivered thrust to the plant, the current's velocity to the plant. Gauss-Seidel
in the order sensors, navigation, controller, thrusters, plant, current, reference: each
sampled component reads at t what the others show at t; the controller steps every 0.1 s.
"""

from __future__ import annotations

from pathlib import Path
from xml.sax.saxutils import quoteattr

ROOT = Path(__file__).resolve().parents[2]
STATE = ("x", "y", "z", "psi", "u", "v", "r", "w")
REFERENCE = ("x_d", "y_d", "z_d", "dx_d", "dy_d", "dz_d", "ddx_d", "ddy_d", "ddz_d",
             "dddx_d", "dddy_d", "dddz_d")
ACCELERATIONS = ("udot", "vdot", "wdot")
#: what the navigation filter gives ARC besides the state: its estimates of the
#: accelerations (the plant's names) and of the unmodelled forces
ESTIMATES = ("udot", "vdot", "rdot", "wdot", "f_u", "f_v", "f_r", "f_w")
SPECIFIC_FORCE = ("a_x", "a_y", "a_z")
THRUST = ("tau_u", "tau_r", "tau_w")
CHANNEL_TIMES = ("position_time", "depth_time", "heading_time", "yaw_rate_time",
                 "velocity_time", "acceleration_time")
CURRENT = ("current_x", "current_y", "current_z")
ORDER = ("sensors", "navigation", "controller", "thrusters", "plant", "current", "reference")
STEP, CONTROLLER_STEP = 0.01, 0.1
#: What systems/realistic.ssd sets on ARCController (docs/realism.md, "The controller's
#: settings"): the thrusters' lag; as the noise of its inputs, the navigation filter's
#: steady-state standard deviations (its sd_* outputs in the default loop, rounded up);
#: and bounds of +-40 N for the constant world-frame forces, which here carry the
#: current's drag (about 12 N at 0.1 m/s) besides the paper's 10 N.
REALISTIC_ARC = {"thrust_lag": 0.2, "position_noise": 0.01,
                 "depth_noise": 0.005, "heading_noise": 0.0008, "yaw_rate_noise": 0.0005,
                 "velocity_noise": 0.0025, "sigma_u_min": -40.0, "sigma_u_max": 40.0,
                 "sigma_v_min": -40.0, "sigma_v_max": 40.0, "acceleration_inputs": True,
                 "force_inputs": True}
#: What both realistic systems set on the navigation filter: it is given the commanded
#: thrust and lags it as the thrusters do.
REALISTIC_NAVIGATION = {"thrust_lag": 0.2}



#: systems/paper.ssd: the reference and the plant's state into the controller, its thrust
#: into the plant, name to name; the controller steps first
PAPER_CONNECTIONS = tuple(
    [("reference", d, "controller", d) for d in REFERENCE]
    + [("plant", s, "controller", s) for s in STATE]
    + [("controller", t, "plant", t) for t in THRUST])
PAPER_ORDER = ("controller", "reference", "plant")

#: component -> FMU (relative to systems/) per system
COMPONENTS = {
    "reference": "HelixReference", "sensors": "NavigationSensors",
    "navigation": "NavigationFilter", "controller": None, "thrusters": "Thrusters",
    "plant": "AUVPlant", "current": "OceanCurrent",
}


def connections() -> list[tuple[str, str, str, str]]:
    """(start component, output, end component, input) of the realistic loop."""
    links = [("plant", s, "sensors", f"{s}_true") for s in (*STATE, *ACCELERATIONS)]
    links += [("sensors", s, "navigation", f"{s}_m") for s in (*STATE, *SPECIFIC_FORCE)]
    links += [("sensors", t, "navigation", t) for t in CHANNEL_TIMES]
    links += [("navigation", s, "controller", s) for s in STATE]
    links += [("navigation", e, "controller", e) for e in ESTIMATES]
    links += [("reference", d, "controller", d) for d in REFERENCE]
    links += [("controller", t, "thrusters", f"{t}_cmd") for t in THRUST]
    links += [("controller", t, "navigation", t) for t in THRUST]
    links += [("thrusters", t, "plant", t) for t in THRUST]
    links += [("current", c, "plant", c) for c in CURRENT]
    return links


def _value(value: float | bool) -> str:
    """An ssv value element: ssv:Boolean for a Boolean, else ssv:Real."""
    if isinstance(value, bool):
        return f'<ssv:Boolean value="{str(value).lower()}"/>'
    return f'<ssv:Real value="{float(value)!r}"/>'


#: the C twin of each FMU of the loop (docs/native.md)
NATIVE = {"HelixReference": "HelixReferenceC", "NavigationSensors": "NavigationSensorsC",
          "NavigationFilter": "NavigationFilterC", "ARCController": "ARCControllerC",
          "LOSPIDController": "LOSPIDControllerC",
          "Thrusters": "ThrustersC", "AUVPlant": "AUVPlantC", "OceanCurrent": "OceanCurrentC"}


def system_file(name: str, controller: str, bindings: dict[str, float | bool], comment: str,
                native: bool = False) -> str:
    """The .ssd text of the realistic loop with ``controller`` as the controller's FMU
    (``native``: every FMU's C twin)."""
    fmus = dict(COMPONENTS, controller=controller)
    if native:
        fmus = {component: NATIVE[fmu] for component, fmu in fmus.items()}
    return system_text(name, fmus, connections(), ORDER, bindings, comment,
                       {"controller": CONTROLLER_STEP})


def system_text(name: str, fmus: dict[str, str], links: list[tuple[str, str, str, str]],
                order: tuple[str, ...], bindings: dict[str, float | bool], comment: str,
                steps: dict[str, float] | None = None,
                writer: str = "auv_fmi.studies.systems") -> str:
    """The .ssd text of the system of ``fmus`` (component -> FMU in ../fmus/) joined by
    ``links`` (start, output, end, input), stepped by STEP under Gauss-Seidel in
    ``order``, the components of ``steps`` at their own step, with ``bindings`` (a
    parameter set in the file) and ``comment`` at the top; ``writer`` the module that
    writes it."""
    lines = ['<?xml version="1.0" encoding="UTF-8"?>', f"<!-- {comment}",
             f"     Written by {writer} (python -m {writer}); do not edit. -->",
             f'<ssd:SystemStructureDescription version="1.0" name="{name}"',
             '    xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"',
             '    xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"',
             '    xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues">',
             f'  <ssd:System name="{name}">']
    if bindings:
        lines += ["    <ssd:ParameterBindings>", "      <ssd:ParameterBinding>",
                  "        <ssd:ParameterValues>",
                  f'          <ssv:ParameterSet version="1.0" name="{name}">',
                  "            <ssv:Parameters>"]
        lines += [f"              <ssv:Parameter name={quoteattr(key)}>{_value(value)}"
                  "</ssv:Parameter>" for key, value in bindings.items()]
        lines += ["            </ssv:Parameters>", "          </ssv:ParameterSet>",
                  "        </ssd:ParameterValues>", "      </ssd:ParameterBinding>",
                  "    </ssd:ParameterBindings>"]
    lines.append("    <ssd:Elements>")
    for component, fmu in fmus.items():
        lines.append(f'      <ssd:Component name="{component}" source="../fmus/{fmu}.fmu" '
                     'type="application/x-fmu-sharedlibrary">')
        lines.append("        <ssd:Connectors>")
        ends = [(i, "input") for s, o, e, i in links if e == component]
        starts = [(o, "output") for s, o, e, i in links if s == component]
        seen: set[str] = set()
        for connector, kind in ends + starts:
            if connector not in seen:
                seen.add(connector)
                lines.append(f'          <ssd:Connector name="{connector}" kind="{kind}">'
                             "<ssc:Real/></ssd:Connector>")
        lines += ["        </ssd:Connectors>", "      </ssd:Component>"]
    lines += ["    </ssd:Elements>", "    <ssd:Connections>"]
    lines += [f'      <ssd:Connection startElement="{s}" startConnector="{o}" '
              f'endElement="{e}" endConnector="{i}"/>' for s, o, e, i in links]
    own = "" if not steps else ", the controller's own step"
    lines += ["    </ssd:Connections>", "    <ssd:Annotations>",
              f"      <!-- The master's settings: step, Gauss-Seidel order{own}. -->",
              '      <ssc:Annotation type="org.auv-fmi.master">',
              f'        <master:CoSimulation xmlns:master="urn:auv-fmi:master" '
              f'stepSize="{STEP}" order="{" ".join(order)}">']
    lines += [f'          <master:Component name="{c}" stepSize="{h}"/>'
              for c, h in (steps or {}).items()]
    lines += ["        </master:CoSimulation>", "      </ssc:Annotation>",
              "    </ssd:Annotations>", "  </ssd:System>",
              '  <ssd:DefaultExperiment startTime="0" stopTime="300"/>',
              "</ssd:SystemStructureDescription>", ""]
    return "\n".join(lines)


def files() -> dict[Path, str]:
    """path -> text of the realistic system files."""
    navigation = {f"navigation.{k}": v for k, v in REALISTIC_NAVIGATION.items()}
    arc = {f"controller.{k}": v for k, v in REALISTIC_ARC.items()}
    return {
        ROOT / "systems" / "realistic.ssd": system_file(
            "realistic", "ARCController", arc | navigation,
            "The paper's scenario on a real vehicle (docs/realism.md): the default sensor "
            "suite,\n     a navigation filter, 0.2 s thrusters, an ocean current, ARC at 10 "
            "Hz."),
        ROOT / "systems" / "realistic_lospid.ssd": system_file(
            "realistic_lospid", "LOSPIDController", navigation,
            "The loop of systems/realistic.ssd with LOS + PID as the controller: the "
            "baseline."),
        ROOT / "systems" / "realistic_lospid_native.ssd": system_file(
            "realistic_lospid_native", "LOSPIDController", navigation,
            "The loop of systems/realistic_lospid.ssd with the C twin of every FMU "
            "(docs/native.md):\n     the baseline for Monte Carlo studies against "
            "systems/realistic_native.ssd.", native=True),
        ROOT / "systems" / "realistic_native.ssd": system_file(
            "realistic_native", "ARCController", arc | navigation,
            "The loop of systems/realistic.ssd with the C twin of every FMU (docs/native.md):"
            "\n     the same results to round-off, no Python in the loop.", native=True),
    }


def write_all() -> list[Path]:
    """Rewrite the realistic system files; return their paths."""
    for path, text in files().items():
        path.write_text(text, encoding="utf-8")
    return list(files())


if __name__ == "__main__":
    for path in write_all():
        print(path.relative_to(ROOT))
