"""SSP 1.0 connection transformations beyond LinearTransformation: the Boolean-, Integer-
and EnumerationMappingTransformation, and the conversion between connectors whose units
differ (each unit's BaseUnit factor and offset; then the linear transformation; none with
suppressUnitConversion), on the project's C test FMU AllTypes."""

from __future__ import annotations

from pathlib import Path

import pytest

from auv_fmi.packaging.build import build_c_fmu, have_c_toolchain
from master import simulate
from master.errors import SystemFileError
from tests.fmu_tools import HEAD, TAIL, component

DATA = Path(__file__).parent / "data"
pytestmark = pytest.mark.skipif(not have_c_toolchain(), reason="needs a C compiler and cmake")
UNITS = '''  <ssd:Units>
    <ssc:Unit name="m"><ssc:BaseUnit m="1"/></ssc:Unit>
    <ssc:Unit name="km"><ssc:BaseUnit m="1" factor="1000"/></ssc:Unit>
    <ssc:Unit name="s"><ssc:BaseUnit s="1"/></ssc:Unit>
    <ssc:Unit name="degC"><ssc:BaseUnit K="1" offset="273.15"/></ssc:Unit>
    <ssc:Unit name="K"><ssc:BaseUnit K="1"/></ssc:Unit>
  </ssd:Units>
'''


@pytest.fixture(scope="module")
def lab(tmp_path_factory) -> Path:
    folder = tmp_path_factory.mktemp("transformations")
    build_c_fmu("AllTypes", DATA / "alltypes_c", folder)
    return folder


def connector(name: str, kind: str, unit: str) -> str:
    return f'<ssd:Connector name="{name}" kind="{kind}"><ssc:Real unit="{unit}"/></ssd:Connector>'


def system(lab: Path, name: str, connection: str, a_values=None, units=("m", "m")) -> Path:
    """a -> b, both AllTypes, with one connection element (``connection`` is its body
    and attributes: ``(start connector, end connector, attributes, children)``)."""
    start, end, attributes, children = connection
    text = (HEAD + component("a", "AllTypes.fmu", a_values,
                             connector("r_out", "output", units[0]))
            + component("b", "AllTypes.fmu", None, connector("r_in", "input", units[1]))
            + "    </ssd:Elements>\n    <ssd:Connections>"
            f'<ssd:Connection startElement="a" startConnector="{start}" endElement="b" '
            f'endConnector="{end}" {attributes}>{children}</ssd:Connection>'
            "</ssd:Connections>\n" + TAIL.format(stop=0.03))
    text = text.replace("  <ssd:DefaultExperiment", UNITS + "  <ssd:DefaultExperiment")
    path = lab / f"{name}.ssd"
    path.write_text(text)
    return path


def entries(*pairs: tuple[str, str]) -> str:
    return "".join(f'<ssc:MapEntry source="{s}" target="{t}"/>' for s, t in pairs)


def test_a_boolean_mapping_inverts_a_boolean(lab):
    for b_param, expected in (("true", False), ("false", True)):
        ssd = system(lab, "boolean", ("b_out", "b_in", "", "<ssc:BooleanMappingTransformation>"
                                      + entries(("true", "false"), ("false", "true"))
                                      + "</ssc:BooleanMappingTransformation>"),
                     {"b_param": ("Boolean", b_param)})
        results = simulate(ssd, record=["a.b_out", "b.b_in"])
        assert bool(results["a.b_out"][-1]) is (b_param == "true")
        assert bool(results["b.b_in"][-1]) is expected


def test_an_integer_mapping_maps_listed_values_and_passes_others(lab):
    mapping = ("i_out", "i_in", "", "<ssc:IntegerMappingTransformation>"
               + entries(("8", "100")) + "</ssc:IntegerMappingTransformation>")
    mapped = simulate(system(lab, "integer", mapping, {"i_in": ("Integer", "5")}),
                      record=["a.i_out", "b.i_out"])
    assert mapped["a.i_out"][-1] == 8 and mapped["b.i_out"][-1] == 3 + 100
    passed = simulate(system(lab, "integer2", mapping, {"i_in": ("Integer", "6")}),
                      record=["a.i_out", "b.i_out"])
    assert passed["a.i_out"][-1] == 9 and passed["b.i_out"][-1] == 3 + 9


def test_an_enumeration_mapping_maps_item_names(lab):
    ssd = system(lab, "enumeration", ("e_out", "e_in", "",
                                      "<ssc:EnumerationMappingTransformation>"
                                      + entries(("Fast", "Slow"), ("Slow", "Off"))
                                      + "</ssc:EnumerationMappingTransformation>"),
                 {"e_in": ("Enumeration", "Fast")})
    results = simulate(ssd, record=["a.e_out", "b.e_out"])
    assert results["a.e_out"][-1] == 3 and results["b.e_out"][-1] == 2  # Fast -> Slow


def test_an_integer_mapping_joins_an_enumeration_and_an_integer(lab):
    mapping = ("<ssc:IntegerMappingTransformation>" + entries(("3", "7"))
               + "</ssc:IntegerMappingTransformation>")
    ssd = system(lab, "enum_to_int", ("e_out", "i_in", "", mapping),
                 {"e_in": ("Enumeration", "Fast")})
    assert simulate(ssd, record=["b.i_out"])["b.i_out"][-1] == 3 + 7


@pytest.mark.parametrize("units, attributes, children, factor, offset", [
    (("km", "m"), "", "", 1000.0, 0.0),
    (("km", "m"), "", '<ssc:LinearTransformation factor="2" offset="1"/>', 2000.0, 1.0),
    (("km", "m"), 'suppressUnitConversion="true"',
     '<ssc:LinearTransformation factor="2" offset="1"/>', 2.0, 1.0),
    (("degC", "K"), "", "", 1.0, 273.15),
    (("m", "m"), "", "", 1.0, 0.0),
])
def test_units_are_converted_before_the_linear_transformation(lab, units, attributes,
                                                              children, factor, offset):
    ssd = system(lab, "units", ("r_out", "r_in", attributes, children),
                 {"r_in": ("Real", "2")}, units)
    results = simulate(ssd, record=["a.r_out", "b.r_in"])
    assert results["a.r_out"][-1] == 3.0  # 1.5 * 2
    assert results["b.r_in"][-1] == pytest.approx(factor * 3.0 + offset, rel=1e-15)


def test_units_of_different_dimensions_are_refused(lab):
    ssd = system(lab, "dimensions", ("r_out", "r_in", "", ""), None, ("km", "s"))
    with pytest.raises(SystemFileError, match=r"the units differ in dimension \(km -> s\)"):
        simulate(ssd)


@pytest.mark.parametrize("start, end, children, message", [
    ("r_out", "r_in", "<ssc:BooleanMappingTransformation>" + entries(("true", "false"))
     + "</ssc:BooleanMappingTransformation>",
     "a BooleanMappingTransformation connects Boolean variables, not Real -> Real"),
    ("e_out", "e_in", "<ssc:EnumerationMappingTransformation>" + entries(("Fast", "Warp"))
     + "</ssc:EnumerationMappingTransformation>", "entry 'Fast' -> 'Warp' does not fit"),
])
def test_a_mapping_that_does_not_fit_its_ends_is_refused(lab, start, end, children, message):
    with pytest.raises(SystemFileError, match=message):
        simulate(system(lab, "misfit", (start, end, "", children)))
