#!/usr/bin/env bash
# A CMake compiler and linker launcher that logs each command's CPU time (user and system
# seconds, GNU time) and its output file, one line per unit, to $VS_CPU_LOG, for
# scripts/build_cpu.py. Usage: -DCMAKE_CXX_COMPILER_LAUNCHER=scripts/cpu_launcher.sh (and
# -DCMAKE_CXX_LINKER_LAUNCHER=...). Without $VS_CPU_LOG the command runs untouched.
set -u
if [ -z "${VS_CPU_LOG:-}" ]; then
  exec "$@"
fi
out=?
prev=
for arg in "$@"; do
  if [ "$prev" = "-o" ]; then out=$arg; fi
  prev=$arg
done
exec /usr/bin/time -a -o "$VS_CPU_LOG" -f "%U %S %e $out" "$@"
