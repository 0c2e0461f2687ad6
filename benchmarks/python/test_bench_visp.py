"""The ViSP reference line of ``python benchmarks/python/bench.py`` (_bench_visp.py): the
figures of benchmarks/visp/'s side-by-side program measured in the same run, or a line saying
that the reference is not available and how to build it, never a typed figure."""

import os
import re
import stat

import _bench_visp as V
import pytest

FIGURE = re.compile(r"\d+(\.\d+)? us")


def fake_program(tmp_path, body):
    path = tmp_path / "visp_reference"
    path.write_text("#!/bin/sh\n" + body)
    path.chmod(path.stat().st_mode | stat.S_IXUSR)
    return path


def test_without_the_program_the_line_says_how_to_build_it_and_shows_no_figure(
    tmp_path, monkeypatch
):
    monkeypatch.setenv(V.ENVIRONMENT, str(tmp_path / "absent"))
    assert V.find_program() is None
    lines = []
    figures = V.reference(print_fn=lines.append)
    assert figures["available"] is False and len(lines) == 1
    assert "not available" in lines[0] and "libvisp-dev" in lines[0]
    assert "scripts/dev_build.sh" in lines[0] and str(tmp_path / "absent") in lines[0]
    assert not FIGURE.search(lines[0])


def test_the_programs_figures_are_printed_as_it_measured_them(tmp_path, monkeypatch):
    # The program's output format (benchmarks/visp/visp_reference.cpp), with chosen figures;
    # the batches asked for are passed on (echoed in the header).
    program = fake_program(
        tmp_path,
        'echo "visualservo and ViSP 3.5.0 side by side, same points, one run"\n'
        'echo "(best of $1 interleaved batches of ~0.5 ms; x = ViSP time / visualservo time)"\n'
        'echo "4-point IBVS iteration: features from pixels and depths, current L"\n'
        'echo "  visualservo ImagePointFeatures          0.50   vpServo + vpFeaturePoint'
        '      7.25    14.5x"\n'
        'echo "  n=4 3D POSIT + refinement               1.29 (0.258 px)   '
        'LAGRANGE_VIRTUAL_VS    refused"\n'
        'echo "  n=20 coplanar POSIT + refinement        4.40 (0.626 px)   '
        'DEMENTHON_VIRTUAL_VS     88.00 (0.626 px)    20.0x"\n',
    )
    monkeypatch.setenv(V.ENVIRONMENT, str(program))
    assert V.find_program() == program
    lines = []
    figures = V.reference(print_fn=lines.append, batches=3)
    assert figures["available"] is True and figures["visp_version"] == "3.5.0"
    assert figures["ibvs_us"] == (0.50, 7.25)
    pose = figures["pose_us"]
    assert pose[(4, "3D", "POSIT + refinement", "LAGRANGE_VIRTUAL_VS")] == (1.29, None)
    assert pose[(20, "coplanar", "POSIT + refinement", "DEMENTHON_VIRTUAL_VS")] == (4.40, 88.0)
    text = "\n".join(lines)
    assert "ViSP 3.5.0 vpServo 7.25 us, visualservo 0.50 us (14.5x)" in text
    assert "best of 3 interleaved batches" in text
    assert "DEMENTHON_VIRTUAL_VS 88.00 us, visualservo POSIT + refinement 4.40 us (20.0x)" in text


@pytest.mark.parametrize(
    "body, why",
    [("exit 3\n", "CalledProcessError"), ('echo "no figures"\n', "no 4-point IBVS row")],
)
def test_a_failing_program_is_reported_not_read(tmp_path, monkeypatch, body, why):
    monkeypatch.setenv(V.ENVIRONMENT, str(fake_program(tmp_path, body)))
    lines = []
    figures = V.reference(print_fn=lines.append)
    assert figures["available"] is False and why in figures["reason"]
    assert "not available" in lines[0] and not FIGURE.search(lines[0])


def built_program():
    saved = os.environ.pop(V.ENVIRONMENT, None)
    try:
        return V.find_program()
    finally:
        if saved is not None:
            os.environ[V.ENVIRONMENT] = saved


@pytest.mark.skipif(built_program() is None, reason="ViSP not installed: program not built")
def test_the_built_program_measures_every_row(monkeypatch):
    monkeypatch.delenv(V.ENVIRONMENT, raising=False)
    lines = []
    figures = V.reference(print_fn=lines.append, batches=1)
    assert figures["available"] is True, figures
    ours, visp = figures["ibvs_us"]
    assert 0 < ours and 0 < visp
    keys = figures["pose_us"].keys()
    assert {(n, kind) for n, kind, _, _ in keys} == {
        (n, kind) for n in (4, 20, 100) for kind in ("3D", "coplanar")
    }
    assert len(keys) == 18 and all(o > 0 for o, _ in figures["pose_us"].values())
    assert f"vpServo {visp:.2f} us, visualservo {ours:.2f} us" in lines[0]
