// SPDX-License-Identifier: BSD-3-Clause
// The sanitizer runtimes' default options in a SAST_SANITIZE build (scripts/sanitize), linked
// into `sast` and every test program: a test run by CTest or by hand, and the `sast` a test
// starts, all run with the same checks and the suppressions of this directory (each with its
// reason there). ASAN_OPTIONS, LSAN_OPTIONS and UBSAN_OPTIONS still override them.
//   halt_on_error: the first report ends the program, so that the test fails (UBSan's checks
//     are built with -fno-sanitize-recover=all too, but for alignment, which ubsan.supp needs
//     recoverable: there it is this option that makes a report fatal).
//   detect_leaks: LeakSanitizer at exit (ASan's default on x86-64 Linux, stated here).

extern "C" {

const char* __asan_default_options() { return "detect_leaks=1:halt_on_error=1"; }

const char* __lsan_default_options() {
  return "suppressions=" SAST_SANITIZE_DIR "/lsan.supp:print_suppressions=0";
}

const char* __ubsan_default_options() {
  return "suppressions=" SAST_SANITIZE_DIR
         "/ubsan.supp:print_stacktrace=1:halt_on_error=1:print_suppressions=0";
}

}  // extern "C"
