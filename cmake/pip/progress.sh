#!/bin/sh
# The compiler launcher of `pip install .` (cmake/pip/CMakeLists.txt): pip shows a build
# backend's output only with -v, so a first build (minutes of compiling) would show nothing
# but "still running...". Before each unit this writes "visualservo: compiling k/N <file>"
# to the progress log in the build tree and, when there is one, to the terminal (/dev/tty: pip
# does not capture it); then it runs the compile command unchanged (after the user's own
# launcher, say ccache, when one was given).
# Usage: progress.sh LOG TOTAL COMPILER ARGS...
log=$1
total=$2
shift 2
src=?
prev=
for arg in "$@"; do
  if [ "$prev" = "-c" ]; then src=$arg; fi
  prev=$arg
done
echo "$src" >> "$log"
done_count=$(wc -l < "$log" | tr -d ' ')
line="visualservo: compiling ${src##*/} ($done_count of up to $total units)"
{ printf '%s\n' "$line" > /dev/tty; } 2>/dev/null
exec "$@"
