# Sourced by launch/test_sanitizers.sh and launch/test_fuzz.sh, after
# launch/asan_build.sh has installed llvm-14 and libc6-dbg: points the
# sanitizer runtimes at LLVM's symbolizer. Without it a report's frames are
# bare addresses (libc.so.6+0x7e047), and neither the LeakSanitizer
# suppressions (tests/sanitizers/lsan.supp names __vasprintf_internal, which
# only libc6-dbg's symbols name) nor the fuzz report rules
# (launch/fuzz_reports.sh reads function names) can match what they are
# written for.
springbok_symbolizer=/usr/lib/llvm-14/bin/llvm-symbolizer
[ -x "$springbok_symbolizer" ] ||
  { echo "$springbok_symbolizer missing: install llvm-14 (launch/install-deps.sh llvm-14)" >&2; exit 1; }
export ASAN_SYMBOLIZER_PATH=$springbok_symbolizer UBSAN_SYMBOLIZER_PATH=$springbok_symbolizer
