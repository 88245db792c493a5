"""auv_fmi.packaging.build.source_digest and is_current: the test session uses the checkout's fmus/
only when a full build made it from the sources as they are now."""

from __future__ import annotations

from pathlib import Path

import pytest

from auv_fmi.packaging import build
from auv_fmi.packaging.build import (
    C_FMUS,
    DIGEST,
    FMUS,
    PYTHON_FMUS,
    ROOT,
    have_c_toolchain,
    is_current,
    source_digest,
)


def tree(root: Path) -> Path:
    for package in build.SOURCE_PACKAGES:
        (root / package).mkdir(parents=True)
        (root / package / "core.py").write_text(f"# {package}\n")
    return root


def test_the_digest_changes_with_any_file_of_the_packages_and_only_then(tmp_path):
    root = tree(tmp_path / "project")
    first = source_digest(root)
    assert source_digest(root) == first
    (root / "master" / "__pycache__").mkdir()
    (root / "master" / "__pycache__" / "core.cpython-311.pyc").write_bytes(b"\0")
    assert source_digest(root) == first  # compiled files are not sources
    (root / "plant_fmu" / "c").mkdir()
    (root / "plant_fmu" / "c" / "auvplant.c").write_text("int x;\n")
    second = source_digest(root)
    assert second != first
    (root / "plant_fmu" / "c" / "auvplant.c").write_text("int y;\n")
    assert source_digest(root) not in (first, second)
    assert source_digest(root, status_bridge=False) != source_digest(root)


def test_every_package_an_fmu_bundles_is_a_source_of_the_digest():
    bundled = {package.name for spec in PYTHON_FMUS for package in spec.packages}
    assert bundled <= set(build.SOURCE_PACKAGES)
    assert {path.parent.name for path in build.C_FMUS.values()} <= \
        set(build.SOURCE_PACKAGES)
    assert all((ROOT / package).is_dir() for package in build.SOURCE_PACKAGES)


def test_a_folder_is_current_with_the_digest_and_every_fmu(tmp_path):
    names = [spec.identifier for spec in PYTHON_FMUS] + (list(C_FMUS) if have_c_toolchain()
                                                         else [])
    for name in names:
        (tmp_path / f"{name}.fmu").write_bytes(b"PK")
    assert not is_current(tmp_path)  # no digest: not made by a full build
    (tmp_path / DIGEST).write_text(source_digest() + "\n")
    assert is_current(tmp_path)
    (tmp_path / "ARCController3.fmu").unlink()  # an FMI 3.0 edition of a pythonfmu FMU
    assert not is_current(tmp_path)
    (tmp_path / "ARCController3.fmu").write_bytes(b"PK")
    (tmp_path / f"{names[-1]}.fmu").unlink()
    assert not is_current(tmp_path)
    (tmp_path / f"{names[-1]}.fmu").write_bytes(b"PK")
    (tmp_path / DIGEST).write_text("0" * 64 + "\n")  # made from other sources
    assert not is_current(tmp_path)


def test_a_partial_build_into_the_folder_drops_its_digest(tmp_path):
    (tmp_path / DIGEST).write_text(source_digest() + "\n")
    built = build.build_all(tmp_path, FMUS[:1])
    assert [fmu.name for fmu in built] == ["AUVPlant.fmu"]
    assert not (tmp_path / DIGEST).exists()


def test_the_checkout_fmus_are_used_only_when_current(fmu_dir):
    """The session's FMUs: the checkout's fmus/ exactly when is_current says so."""
    checkout = Path(build.ROOT) / "fmus"
    assert (fmu_dir == checkout) == is_current(checkout)
    assert is_current(fmu_dir)


@pytest.mark.parametrize("version", ["2", "3"])
def test_build_fmi_version_builds_that_edition_only(tmp_path, monkeypatch, capsys, version):
    """``auv-fmi build --fmi-version N``: the pythonfmu FMUs of that version and the C
    FMUs of that version, not a full build (no digest)."""
    from auv_fmi import cli

    asked = []

    def fake_build_all(out, specs, status_bridge, c_fmus):
        asked.append((out, specs, status_bridge, c_fmus))
        return [out / f"{spec.identifier}.fmu" for spec in specs]

    monkeypatch.setattr(build, "build_all", fake_build_all)
    assert cli.main(["build", "--fmi-version", version, "--out", str(tmp_path)]) == 0
    ((out, specs, bridge, c_fmus),) = asked
    assert out == tmp_path and bridge is True
    assert specs == (build.FMUS if version == "2" else build.FMUS3)
    assert {spec.fmi_version for spec in specs} == {version}
    assert set(c_fmus) == {name for name in build.C_FMUS
                           if build.c_fmu_version(name) == f"{version}.0"}
    assert f"built {tmp_path / specs[0].identifier}.fmu" in capsys.readouterr().out
