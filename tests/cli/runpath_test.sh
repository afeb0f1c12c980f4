#!/bin/bash
# No built executable or library has an empty or relative RUNPATH/RPATH entry: the loader reads an
# empty one as the current folder, so a library planted where vpipe runs would be loaded. Checks
# every ELF file under the build tree's bin/ and lib/ (and an install prefix when given).
# Usage: runpath_test.sh BUILD_DIR [PREFIX]
set -euo pipefail
checked=0 bad=()
while IFS= read -r -d '' f; do
  head -c 4 "$f" | grep -q $'\x7fELF' || continue
  checked=$((checked + 1))
  paths=$(readelf -d "$f" | sed -n 's/.*(\(RUNPATH\|RPATH\)).*\[\(.*\)\]/\2/p')
  [ -z "$paths" ] && continue
  while IFS= read -r e; do  # one entry per line, an empty one too (a trailing ':')
    [[ "$e" == /* || "$e" == '$ORIGIN'* ]] || { bad+=("$f: [$paths]"); break; }
  done < <(tr ':' '\n' <<< "$paths")
done < <(find "$1/bin" "$1/lib" ${2:+"$2"} -type f \( -perm -u+x -o -name '*.so*' \) -print0 2>/dev/null)
[ "$checked" -gt 0 ] || { echo "FAIL: no ELF file found under $1"; exit 1; }
if [ ${#bad[@]} -gt 0 ]; then
  printf 'FAIL: empty or relative RUNPATH entry in\n'; printf '  %s\n' "${bad[@]:0:5}"; exit 1
fi
echo "$checked ELF files, every RUNPATH entry absolute or \$ORIGIN-relative"
