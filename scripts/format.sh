#!/usr/bin/env bash
# The house style (.clang-format): `scripts/format.sh` formats every C and C++ source in place;
# `scripts/format.sh --check` changes nothing and fails, listing the files, when one is off.
# The register header is left as written: its register list is a hand-aligned table.
set -euo pipefail
cd "$(dirname "$0")/.."
command -v clang-format > /dev/null || bash .ci/deps.sh
mapfile -t files < <(git ls-files '*.c' '*.h' '*.cpp' | grep -v '^driver/include/revolver/revolver_regs.h$')
if [[ ${1:-} == --check ]]; then
    bad=()
    for f in "${files[@]}"; do
        clang-format --dry-run -Werror "$f" > /dev/null 2>&1 || bad+=("$f")
    done
    if ((${#bad[@]} != 0)); then
        echo "format: these files are not in the house style (run scripts/format.sh):" >&2
        printf '  %s\n' "${bad[@]}" >&2
        exit 1
    fi
    echo "format: ${#files[@]} files in the house style"
else
    clang-format -i "${files[@]}"
fi
