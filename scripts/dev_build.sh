#!/usr/bin/env bash
# Developer build without pip: configures and builds BUILD_DIR (default build-dev) with Ninja,
# then links the Python sources next to the compiled module so that
#   PYTHONPATH=BUILD_DIR/python python -m pytest tests/python
# runs against this build. Usage: scripts/dev_build.sh [BUILD_DIR] [extra cmake args...]
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-build-dev}
shift || true
python=${PYTHON:-python3}
cmake -S "$here" -B "$here/$build" -G Ninja -DPython_EXECUTABLE="$(command -v "$python")" "$@" >/dev/null
cmake --build "$here/$build"
mkdir -p "$here/$build/python/visualservo"
for f in "$here"/python/visualservo/*.py; do
  ln -sf "$f" "$here/$build/python/visualservo/$(basename "$f")"
done
