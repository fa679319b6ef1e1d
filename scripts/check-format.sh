#!/usr/bin/env bash
# Fail when any tracked C file differs from what clang-format 14 makes of it with the
# repository's .clang-format (the code is kept formatted; .ci/run runs this).
set -euo pipefail
cd "$(dirname "$0")/.."
CLANG_FORMAT=${CLANG_FORMAT:-$(command -v clang-format-14 || command -v clang-format)}
bad=0
while IFS= read -r f; do
  if ! "$CLANG_FORMAT" --dry-run --Werror "$f" 2>/dev/null; then
    echo "check-format: $f is not formatted (run: $CLANG_FORMAT -i $f)"
    bad=$((bad + 1))
  fi
done < <(git ls-files '*.c' '*.h')
if [ "$bad" -ne 0 ]; then
  echo "check-format: $bad file(s) differ from .clang-format"
  exit 1
fi
echo "check-format: every C file follows .clang-format ($("$CLANG_FORMAT" --version | head -1))"
