#!/bin/bash
# sanitizer_active.sh PLUGIN TEST_PROGRAM...: in the sanitizer build (make test-asan) the
# plugin and the test programs are instrumented: they call ASan's and UBSan's report
# functions, and the sanitizer runtimes are preloaded into every test process
set -u
fail() { echo "FAIL: $*"; exit 1; }
for f in "$@"; do
  syms=$(nm -D --undefined-only "$f") || fail "nm $f"
  grep -q '__asan_report_load' <<< "$syms" || fail "$f is not built with AddressSanitizer"
  grep -q '__ubsan_handle_' <<< "$syms" || fail "$f is not built with UBSan"
  echo "ok: $(basename "$f"): $(grep -c '__asan_' <<< "$syms") __asan_ and $(grep -c '__ubsan_' <<< "$syms") __ubsan_ symbols"
done
case ":${LD_PRELOAD:-}:" in *libasan*) ;; *) fail "libasan is not preloaded (LD_PRELOAD=${LD_PRELOAD:-})" ;; esac
echo "ok: LD_PRELOAD=$LD_PRELOAD"
