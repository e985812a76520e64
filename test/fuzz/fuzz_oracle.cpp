// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
#include "fuzz_oracle.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>

namespace rfuzz {

const char* kindName(int kind)
{
    static const char* const names[kKinds] = {"crash",   "hang",     "nonfinite",
                                              "nanprop", "noncv",    "accepted-bad",
                                              "int-out", "contract", "memory"};
    return kind >= 0 && kind < kKinds ? names[kind] : "?";
}

std::string badNames(unsigned mask)
{
    static const char* const names[] = {"count", "mismatch", "nonfinite", "depth",      "layout",
                                        "focal", "camera",   "dist",      "degenerate", "param",
                                        "enum",  "coplanar", "identical", "range",      "name"};
    std::string out;
    for (unsigned i = 0; i < sizeof(names) / sizeof(names[0]); ++i)
        if (mask & (1u << i))
            out += (out.empty() ? "" : "|") + std::string(names[i]);
    return out;
}

std::string num(double v)
{
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3g", v);
    return buf;
}

void Call::note(const std::string& text)
{
    if (!desc_.empty())
        desc_ += ' ';
    desc_ += text;
}

void Call::bad(unsigned flag, const std::string& why)
{
    bad_ |= flag;
    note("[bad:" + why + "]");
}

void Call::expectRejected(unsigned documented)
{
    const unsigned hit = bad_ & documented;
    if (hit)
        find(K_ACCEPTED_BAD,
             "returned normally although the header says it throws for: " + badNames(hit));
}

void Call::find(int kind, const std::string& what)
{
    for (const Finding& f : findings_)
        if (f.kind == kind)
            return;  // one finding per kind and call: the first says enough
    findings_.push_back({kind, what});
}

bool Call::finite(const std::string& what, const double* v, size_t n)
{
    for (size_t i = 0; i < n; ++i)
        if (!std::isfinite(v[i]))
        {
            const int kind = (bad_ & BAD_NONFINITE) ? K_NANPROP : K_NONFINITE;
            find(kind, what + "[" + std::to_string(i) + "] = " + num(v[i]));
            return false;
        }
    return true;
}

void Call::contract(bool ok, const std::string& what)
{
    if (!ok)
        find(K_CONTRACT, what);
}

bool Call::differential = false;

// Not inlined, not elided: fills 64 KiB of the stack below the caller with `pattern` (0xFF: NaN
// as a double, -1 as an integer), where the frames of the call under test will lie.
__attribute__((noinline)) void Call::scribbleStack(unsigned char pattern)
{
    volatile unsigned char block[1 << 16];
    std::memset(const_cast<unsigned char*>(block), pattern, sizeof block);
    block[0] = block[sizeof block - 1];
}

}  // namespace rfuzz
