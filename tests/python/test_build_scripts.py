"""The build's measuring and progress scripts: scripts/build_cpu.py, scripts/cpu_launcher.sh and
cmake/pip/progress.sh (the compiler launcher of `pip install .`)."""

from __future__ import annotations

import importlib.util
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).absolute().parent.parent.parent
PROGRESS = ROOT / "cmake" / "pip" / "progress.sh"
LAUNCHER = ROOT / "scripts" / "cpu_launcher.sh"


def _build_cpu():
    spec = importlib.util.spec_from_file_location("build_cpu", ROOT / "scripts" / "build_cpu.py")
    module = importlib.util.module_from_spec(spec)
    sys.modules["build_cpu"] = module
    spec.loader.exec_module(module)
    return module


def test_read_log_sums_user_and_system_and_sorts(tmp_path):
    build_cpu = _build_cpu()
    log = tmp_path / "cpu.log"
    log.write_text(
        "1.50 0.25 9.0 /b/CMakeFiles/visualservo.dir/cpp/src/servo/servo.cpp.o\n"
        "Command exited with non-zero status 1\n"
        "3.00 1.00 20.0 /b/CMakeFiles/_core.dir/Unity/unity_bindings_a_cxx.cxx.o\n"
        "0.50 0.00 1.0 /b/CMakeFiles/_core.dir/cmake_pch.hxx.gch\n"
        "2.00 0.50 4.0 /b/_core.cpython-311-x86_64-linux-gnu.so\n"
    )
    rows = build_cpu.read_log(log)
    assert [r[0] for r in rows] == [4.0, 2.5, 1.75, 0.5]
    assert rows[0][1] == 20.0
    text = build_cpu.summarise(rows)
    assert "| _core.dir/Unity/unity_bindings_a_cxx.cxx.o | 4.0 | 20.0 |" in text
    assert "bindings: 4.0 CPU s" in text
    assert "core library: 1.8 CPU s" in text
    assert "precompiled headers: 0.5 CPU s" in text
    assert "link: 2.5 CPU s" in text
    assert "total: 8.8 CPU s over 4 commands" in text


@pytest.mark.skipif(shutil.which("sh") is None, reason="needs a POSIX shell")
def test_progress_launcher_logs_each_unit_and_keeps_the_exit_status(tmp_path):
    log = tmp_path / "progress.log"
    log.write_text("")
    for k, (name, status) in enumerate((("a.cpp", 0), ("b.cpp", 3)), start=1):
        result = subprocess.run(
            ["sh", str(PROGRESS), str(log), "7", "sh", "-c", f"exit {status}", "x", "-c", name],
            capture_output=True,
            text=True,
        )
        assert result.returncode == status
        assert result.stdout == ""  # the line goes to the terminal, never into pip's output
        assert log.read_text().splitlines()[k - 1] == name
    assert len(log.read_text().splitlines()) == 2


@pytest.mark.skipif(not Path("/usr/bin/time").exists(), reason="needs GNU time")
def test_cpu_launcher_logs_the_output_file_and_runs_the_command(tmp_path):
    log = tmp_path / "cpu.log"
    out = tmp_path / "made"
    env = dict(os.environ, VS_CPU_LOG=str(log))
    command = ["sh", "-c", 'echo x > "$1"', "sh", str(out)]
    # The launcher finds the output after -o, as in a compile command.
    result = subprocess.run([str(LAUNCHER), *command, "-o", str(out)], env=env)
    assert result.returncode == 0
    assert out.read_text() == "x\n"
    (user, system, wall, path) = log.read_text().split(maxsplit=3)
    assert path.strip() == str(out)
    assert float(user) >= 0.0 and float(system) >= 0.0 and float(wall) >= 0.0
    # Without VS_CPU_LOG the command runs untouched and nothing is logged.
    env.pop("VS_CPU_LOG")
    status = subprocess.run([str(LAUNCHER), "sh", "-c", "exit 5"], env=env).returncode
    assert status == 5
    assert len(log.read_text().splitlines()) == 1
