"""No traceback, ever: system files (.ssd, .ssv) built by hypothesis from valid and broken
pieces go through the master's read, check and run path, and each one either runs or ends
with the master's own error (MasterError) and a message. Pieces: components pointing at
good, missing and broken FMUs; connections and bindings with wrong types, unknown names,
bad or huge numbers and odd text; duplicate names; cycles; declared connectors; odd
experiments and steps; parameter files that are missing, broken or not UTF-8; and whole
files cut short, re-encoded or given a DOCTYPE."""

from __future__ import annotations

import itertools
import shutil
import time
import zipfile
from pathlib import Path
from xml.sax.saxutils import quoteattr

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from auv_fmi.packaging.build import build_c_fmu, have_c_toolchain
from master import Runner
from master.errors import MasterError

DATA = Path(__file__).parent / "data"
pytestmark = pytest.mark.skipif(not have_c_toolchain(), reason="needs a C compiler and cmake")
EXAMPLES = 1000
MAX_STEPS = 20  # longer runs are cut to this many steps (the path is the same)

ALLTYPES = ["r_param", "r_in", "r_out", "r_state", "r_calc", "r_const", "i_param", "i_in",
            "i_out", "e_param", "e_in", "e_out", "b_param", "b_in", "b_out", "s_param",
            "s_in", "s_out"]
STOPPER = ["stop_at", "t", "steps", "discard_only"]

def mostly(good: list, bad: list) -> st.SearchStrategy:
    """A valid piece most of the time (about 7 in 8), else a broken one."""
    return st.sampled_from([True] * 7 + [False]).flatmap(
        lambda ok: st.sampled_from(good if ok else bad))


odd_names = ["", "a b", "ü", "x" * 200, "a.b", "a", "b"]
sources = mostly(["AllTypes.fmu", "AllTypes.fmu", "Stopper.fmu"],
                 ["missing.fmu", "notzip.fmu", "nomd.fmu", "badmd.fmu", "empty.fmu",
                  "file:AllTypes.fmu", "/nowhere/x.fmu", "values.ssv"])
variables = mostly(ALLTYPES + STOPPER, ["nope", "", "time", "r_param "])
good_values = {"Real": ["0", "1", "-1", "2.5", "0.01", "1e-320"],
               "Integer": ["0", "1", "7", "-3", "100"],
               "Boolean": ["true", "false", "1", "0"],
               "String": ["", "x", "hello, world", 'say "hi"', "é"],
               "Enumeration": ["Off", "Slow", "Fast", "2"]}
bad_values = st.sampled_from(["list", "list", "text", "float", "integer"]).flatmap(
    lambda kind: {"list": st.sampled_from(["1e400", "-1e400", "nan", "inf", "-inf",
                                           "3000000000", "-3000000000", "Medium", " 7 ",
                                           "0x10", "1_000", "9" * 400, "abc", "2.5"]),
                  "text": st.text(max_size=12), "float": st.floats().map(repr),
                  "integer": st.integers().map(str)}[kind])
starts = mostly(["0", "0", None], ["-1", "0.05", "1e300", "-1e308", "nan", "inf", "abc", ""])
stops = mostly(["0.05", "0.1", "0.2"], [None, "0", "-1", "1e300", "1e308", "nan", "inf",
                                       "abc", ""])
steps = mostly(["0.01", "0.01", "0.05"],
               [None, "0", "-0.01", "1e-300", "1e300", "0.3", "abc", "nan", ""])


@st.composite
def typed_value(draw) -> tuple[str, str]:
    kind = draw(mostly(list(good_values), ["Binary", "Float64"]))
    if kind in good_values and draw(st.integers(0, 3)) > 0:
        return kind, draw(st.sampled_from(good_values[kind]))
    return kind, draw(bad_values)


@st.composite
def parameter_sets(draw) -> str:
    parameters = draw(st.lists(st.tuples(variables, typed_value()), max_size=4))
    body = "".join(f"<ssv:Parameter name={quoteattr(n)}><ssv:{k} value={quoteattr(v)}/>"
                   "</ssv:Parameter>" for n, (k, v) in parameters)
    return f'<ssv:ParameterSet version="1.0" name="p"><ssv:Parameters>{body}' \
           "</ssv:Parameters></ssv:ParameterSet>"


@st.composite
def components(draw, name: str) -> str:
    source = draw(sources)
    body = ""
    connectors = draw(st.lists(st.tuples(variables, mostly(
        ["input", "output", "parameter"], ["inout", "bogus"]), st.sampled_from(
        ["Real", "Integer", "Boolean", "String"])), max_size=2))
    if connectors:
        body += "<ssd:Connectors>" + "".join(
            f"<ssd:Connector name={quoteattr(n)} kind={quoteattr(k)}><ssc:{t}/></ssd:Connector>"
            for n, k, t in connectors) + "</ssd:Connectors>"
    binding = draw(st.sampled_from(["none", "none", "inline", "inline", "file", "both"]))
    if binding != "none":
        inline = (f"<ssd:ParameterValues>{draw(parameter_sets())}</ssd:ParameterValues>"
                  if binding in ("inline", "both") else "")
        source_attr = ' source="values.ssv"' if binding in ("file", "both") else ""
        body += (f"<ssd:ParameterBindings><ssd:ParameterBinding{source_attr}>{inline}"
                 "</ssd:ParameterBinding></ssd:ParameterBindings>")
    return f"<ssd:Component name={quoteattr(name)} source={quoteattr(source)}>{body}" \
           "</ssd:Component>"


@st.composite
def systems(draw) -> tuple[bytes, bytes | None]:
    count = draw(st.integers(1, 3))
    labels = [draw(mostly([n], odd_names)) for n in "abc"[:count]]
    parts = [draw(components(label)) for label in labels]
    names = mostly(labels, odd_names)
    connections = draw(st.lists(st.tuples(names, variables, names, variables), max_size=4))
    links = "".join(f"<ssd:Connection startElement={quoteattr(a)} startConnector={quoteattr(b)}"
                    f" endElement={quoteattr(c)} endConnector={quoteattr(d)}/>"
                    for a, b, c, d in connections)
    step, start, stop = draw(steps), draw(starts), draw(stops)
    order = draw(mostly([None], ["a b", "b,a", "a a", "nope", "a b c"]))
    master = "".join(f" {k}={quoteattr(v)}" for k, v in (("stepSize", step), ("order", order))
                     if v is not None)
    experiment = "".join(f" {k}={quoteattr(v)}" for k, v in (("startTime", start),
                                                             ("stopTime", stop)) if v is not None)
    text = (
        '<?xml version="1.0" encoding="UTF-8"?>\n'
        '<ssd:SystemStructureDescription version="1.0" name="fuzz"'
        ' xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"'
        ' xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"'
        ' xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues">'
        f'<ssd:System name="fuzz"><ssd:Elements>{"".join(parts)}</ssd:Elements>'
        + (f"<ssd:Connections>{links}</ssd:Connections>" if links else "")
        + '<ssd:Annotations><ssc:Annotation type="org.auv-fmi.master">'
        f'<m:CoSimulation xmlns:m="urn:auv-fmi:master"{master}/></ssc:Annotation>'
        f"</ssd:Annotations></ssd:System><ssd:DefaultExperiment{experiment}/>"
        "</ssd:SystemStructureDescription>\n")
    ssd = _damage(draw, text)
    ssv_kind = draw(mostly(["valid"], ["missing", "broken", "latin-1", "doctype"]))
    ssv = None
    if ssv_kind != "missing":
        body = draw(parameter_sets())
        xml = ('<?xml version="1.0" encoding="UTF-8"?>\n' + body.replace(
            "<ssv:ParameterSet ", '<ssv:ParameterSet xmlns:ssv="http://ssp-standard.org/'
            'SSP1/SystemStructureParameterValues" ', 1))
        if ssv_kind == "broken":
            xml = xml[: len(xml) // 2]
        elif ssv_kind == "doctype":
            xml = xml.replace("?>\n", '?>\n<!DOCTYPE x [<!ENTITY e "e">]>\n', 1)
        ssv = xml.encode("latin-1", "replace") if ssv_kind == "latin-1" else xml.encode()
    return ssd, ssv


def _damage(draw, text: str) -> bytes:
    """The file as written: mostly intact, sometimes cut, re-encoded or with a DOCTYPE."""
    how = draw(mostly(["none"], ["cut", "latin-1", "utf-16", "bom", "doctype", "nul"]))
    if how == "cut":
        return text[: draw(st.integers(0, len(text)))].encode()
    if how == "latin-1":
        return text.replace("ü", "ÿ").encode("latin-1", "replace")
    if how == "utf-16":
        return text.encode("utf-16")
    if how == "bom":
        return b"\xef\xbb\xbf" + text.encode()
    if how == "doctype":
        return text.replace("?>\n", '?>\n<!DOCTYPE x SYSTEM "file:///etc/passwd">\n',
                            1).encode()
    if how == "nul":
        return text.encode().replace(b"<ssd:Elements>", b"<ssd:Elements>\x00", 1)
    return text.encode()


@pytest.fixture(scope="module")
def lab(tmp_path_factory) -> Path:
    """Good FMUs and broken ones, side by side."""
    folder = tmp_path_factory.mktemp("fuzz")
    build_c_fmu("AllTypes", DATA / "alltypes_c", folder)
    build_c_fmu("Stopper", DATA / "stopper_c", folder)
    (folder / "notzip.fmu").write_text("not a zip archive")
    with zipfile.ZipFile(folder / "nomd.fmu", "w") as archive:
        archive.writestr("resources/x.txt", "no model description")
    with zipfile.ZipFile(folder / "badmd.fmu", "w") as archive:
        archive.writestr("modelDescription.xml", "<fmiModelDescription fmiVersion='2.0'")
    with zipfile.ZipFile(folder / "empty.fmu", "w"):
        pass
    return folder


def attempt(ssd: Path) -> str:
    """Read, check and run ``ssd`` (at most MAX_STEPS steps): "ran" or "refused"; any
    exception other than MasterError propagates and fails the test."""
    try:
        with Runner(ssd) as runner:
            s = runner.settings
            if s.steps <= MAX_STEPS:
                runner.run(results_file=ssd.with_suffix(".csv"))
                return "ran"
        with Runner(ssd, stop_time=s.start_time + MAX_STEPS * s.step) as runner:
            runner.run(results_file=ssd.with_suffix(".csv"))
        return "ran"
    except MasterError as error:
        assert str(error).strip(), "a MasterError without a message"
        return "refused"


def fuzz(lab: Path, strategy, examples: int, write, label: str, capsys) -> dict[str, int]:
    """Run ``examples`` cases of ``strategy``, each written into a folder of its own by
    ``write(folder, case) -> system file`` beside links to the lab's FMUs, through
    :func:`attempt`; print and return how many ran and how many were refused."""
    counter = itertools.count()
    outcomes: dict[str, int] = {"ran": 0, "refused": 0}
    began = time.monotonic()

    @settings(max_examples=examples, deadline=None, database=None, derandomize=True,
              suppress_health_check=list(HealthCheck))
    @given(strategy)
    def check(case):
        folder = lab / f"case{next(counter)}"
        folder.mkdir()
        for fmu in lab.glob("*.fmu"):
            (folder / fmu.name).symlink_to(fmu)
        try:
            outcomes[attempt(write(folder, case))] += 1
        finally:
            shutil.rmtree(folder, ignore_errors=True)

    check()
    wall = time.monotonic() - began
    with capsys.disabled():
        print(f"\n{label}: {sum(outcomes.values())} examples in {wall:.1f} s: "
              f"{outcomes['ran']} ran, {outcomes['refused']} refused with the master's error")
    return outcomes


def test_no_system_file_gives_a_traceback(lab, capsys):
    def write(folder: Path, case) -> Path:
        ssd_bytes, ssv_bytes = case
        if ssv_bytes is not None:
            (folder / "values.ssv").write_bytes(ssv_bytes)
        ssd = folder / "fuzz.ssd"
        ssd.write_bytes(ssd_bytes)
        return ssd

    outcomes = fuzz(lab, systems(), EXAMPLES, write, "fuzz", capsys)
    assert sum(outcomes.values()) >= EXAMPLES
    assert outcomes["ran"] >= 20 and outcomes["refused"] >= 100  # both paths exercised


# -- the Open Simulation Platform's OspSystemStructure.xml -------------------------------

OSP_EXAMPLES = 400
OSP_GROUPS = ('<?xml version="1.0" encoding="utf-8"?>\n<OspModelDescription xmlns="https://'
              'open-simulation-platform.com/OspModelDescription/1.0.0" version="1.0">'
              '<VariableGroups><Generic name="outs"><Variable ref="r_out"/><Variable '
              'ref="i_out"/></Generic><Generic name="ins"><Variable ref="r_in"/><Variable '
              'ref="i_in"/></Generic><Generic name="one"><Variable ref="r_in"/></Generic>'
              "</VariableGroups></OspModelDescription>\n")
group_names = mostly(["outs", "ins", "one"], ["", "nope", "outs "])
functions = ["lt", "sum", "vsum"]
signals = mostly(["in", "out", "in[0]", "in[1]"], ["in[2]", "", "in[-1]", "x"])
numbers = mostly(["0", "0.01", "1", "2"], ["-1", "abc", "", "nan", "1e400", "3000000000"])


@st.composite
def osp_systems(draw) -> tuple[bytes, bytes | None]:
    count = draw(st.integers(1, 3))
    labels = [draw(mostly([n], odd_names)) for n in "abc"[:count]]
    simulators = ""
    for label in labels:
        step = draw(mostly([None, None, "0.02"], ["0", "-1", "abc", "1e-300"]))
        values = draw(st.lists(st.tuples(variables, typed_value()), max_size=3))
        body = "".join(f"<InitialValue variable={quoteattr(n)}><{k} value={quoteattr(v)}/>"
                       "</InitialValue>" for n, (k, v) in values)
        simulators += (f"<Simulator name={quoteattr(label)} source="
                       f"{quoteattr(draw(sources))}"
                       + (f" stepSize={quoteattr(step)}" if step else "") + ">"
                       + (f"<InitialValues>{body}</InitialValues>" if body else "")
                       + "</Simulator>")
    names = mostly(labels, odd_names)
    links = ""
    for kind in draw(st.lists(st.sampled_from(["variable", "group", "signal", "signals"]),
                              max_size=5)):
        if kind == "variable":
            links += (f"<VariableConnection><Variable simulator={quoteattr(draw(names))} "
                      f"name={quoteattr(draw(variables))}/><Variable simulator="
                      f"{quoteattr(draw(names))} name={quoteattr(draw(variables))}/>"
                      "</VariableConnection>")
        elif kind == "group":
            links += (f"<VariableGroupConnection><VariableGroup simulator="
                      f"{quoteattr(draw(names))} name={quoteattr(draw(group_names))}/>"
                      f"<VariableGroup simulator={quoteattr(draw(names))} name="
                      f"{quoteattr(draw(group_names))}/></VariableGroupConnection>")
        else:
            group = kind == "signals"
            s, v = ("SignalGroup", "VariableGroup") if group else ("Signal", "Variable")
            links += (f"<{s}Connection><{s} function={quoteattr(draw(st.sampled_from(functions)))}"
                      f" name={quoteattr(draw(signals))}/><{v} simulator="
                      f"{quoteattr(draw(names))} name="
                      f"{quoteattr(draw(group_names if group else variables))}/>"
                      f"</{s}Connection>")
    declared = draw(st.lists(st.sampled_from(functions), max_size=3, unique=True))
    body = {"lt": f'<LinearTransformation name="lt" factor={quoteattr(draw(numbers))}/>',
            "sum": f'<Sum name="sum" inputCount={quoteattr(draw(numbers))}/>',
            "vsum": f'<VectorSum name="vsum" inputCount={quoteattr(draw(numbers))} '
                    f'dimension={quoteattr(draw(numbers))}/>'}
    head = "".join(f"<{k}>{v}</{k}>" for k, v in (
        ("StartTime", draw(starts)), ("EndTime", draw(stops)), ("BaseStepSize", draw(steps)),
        ("Algorithm", draw(mostly([None, "fixedStep"], ["ecco", ""]))))
        if v is not None)
    text = ('<?xml version="1.0" encoding="utf-8"?>\n<OspSystemStructure xmlns='
            '"http://opensimulationplatform.com/MSMI/OSPSystemStructure" version="0.1">'
            f"{head}<Simulators>{simulators}</Simulators>"
            + (f"<Functions>{''.join(body[f] for f in declared)}</Functions>" if declared
               else "")
            + (f"<Connections>{links}</Connections>" if links else "")
            + "</OspSystemStructure>\n")
    groups_kind = draw(mostly(["valid"], ["missing", "broken"]))
    groups = None if groups_kind == "missing" else (
        OSP_GROUPS[: len(OSP_GROUPS) // 2] if groups_kind == "broken" else OSP_GROUPS)
    return _damage(draw, text), groups.encode() if groups else None


def test_no_osp_configuration_gives_a_traceback(lab, capsys):
    def write(folder: Path, case) -> Path:
        config_bytes, groups_bytes = case
        if groups_bytes is not None:
            (folder / "AllTypes_OspModelDescription.xml").write_bytes(groups_bytes)
        config = folder / "OspSystemStructure.xml"
        config.write_bytes(config_bytes)
        return config

    outcomes = fuzz(lab, osp_systems(), OSP_EXAMPLES, write, "fuzz OSP", capsys)
    assert sum(outcomes.values()) >= OSP_EXAMPLES
    assert outcomes["ran"] >= 10 and outcomes["refused"] >= 50  # both paths exercised
