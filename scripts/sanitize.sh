#!/usr/bin/env bash
# AddressSanitizer + UndefinedBehaviorSanitizer run of the fast tests: configure a
# separate build (build-sanitize, -DNM_SANITIZE=ON), build it and run the tests of the
# ctest label `sanitize` (every label but the reference study and the plots). A
# sanitizer report stops the run that made it with a non-zero status, so its test
# fails. Leak detection is off here (OpenMPI's own initialization leaks);
# scripts/memcheck.sh checks leaks with valgrind. Exits non-zero when a test fails.
#
#   scripts/sanitize.sh            (about 10 minutes on 2 cores)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${NM_SANITIZE_BUILD:-$root/build-sanitize}
uptime
start=$(date +%s)
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DNM_SANITIZE=ON > /dev/null
cmake --build "$build" -j2 > "$build/build.log" 2>&1 || { tail -30 "$build/build.log"; exit 1; }
ctest --test-dir "$build" -L sanitize --output-on-failure
echo "sanitize.sh: all tests of the label sanitize passed under ASan+UBSan in $(( $(date +%s) - start )) s (build included)"
uptime
