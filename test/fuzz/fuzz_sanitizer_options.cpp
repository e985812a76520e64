// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// Sanitizer defaults of both front ends (the environment's ASAN_OPTIONS/UBSAN_OPTIONS override).
// malloc_fill_byte=255: fresh heap blocks read as NaN doubles (and -1 integers), so a result
// computed from uninitialised heap memory shows up as a NaN/Inf finding.

extern "C" const char* __asan_default_options()
{
    return "malloc_fill_byte=255:max_malloc_fill_size=1048576:abort_on_error=1";
}

extern "C" const char* __ubsan_default_options() { return "print_stacktrace=1:halt_on_error=1"; }
