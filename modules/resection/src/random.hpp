// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// The sampler's random numbers, fully specified so that a seed gives the same draws with every
// compiler and standard library (std::uniform_int_distribution is implementation-defined:
// libstdc++, libc++ and MSVC map the same engine output to different integers).
//  - SplitMix64 (Steele, Lea & Flood 2014, "Fast splittable pseudorandom number generators";
//    the reference C code of Vigna, splitmix64.c): state += 0x9e3779b97f4a7c15, then the output
//    z = state; z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9; z = (z ^ (z >> 27)) * 0x94d049bb133111eb;
//    z ^ (z >> 31). The state is the seed itself (no further scrambling), as in the reference.
//  - Bounded integers in [0, n) by Lemire's multiply-shift with rejection (Lemire 2019, "Fast
//    random integer generation in an interval", Algorithm 5, 32-bit form): x = the upper 32 bits of
//    one output, m = x * n (64 bits), l = m mod 2^32; while l < (2^32 - n) mod n, redraw x; the
//    result is m >> 32. Exactly uniform; only unsigned 64-bit arithmetic, no 128-bit products.
#ifndef OPENCV_RESECTION_RANDOM_HPP
#define OPENCV_RESECTION_RANDOM_HPP

#include <algorithm>
#include <cstdint>

namespace cv {
namespace resection {
namespace core {

//! SplitMix64: a 64-bit generator with a 64-bit state; see the file comment for its definition.
class SplitMix64
{
public:
    explicit SplitMix64(std::uint64_t seed) : state_(seed) {}

    //! The next 64-bit output.
    std::uint64_t next()
    {
        state_ += 0x9e3779b97f4a7c15ull;
        std::uint64_t z = state_;
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
        return z ^ (z >> 31);
    }

    //! A uniform double in [0, 1): the upper 53 bits of one output times 2^-53 (exact).
    double unit() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

    /** A uniform integer in [0, n), 1 <= n <= 2^32 - 1 (Lemire's multiply-shift with rejection on
    the upper 32 bits of each output; see the file comment). Consumes one output, plus one per
    rejection (a rejection has probability ((2^32 - n) mod n) / 2^32 < n / 2^32). */
    std::uint32_t uniform(std::uint32_t n)
    {
        std::uint64_t m = (next() >> 32) * n;
        std::uint32_t low = static_cast<std::uint32_t>(m);
        if (low < n)
        {
            const std::uint32_t reject = static_cast<std::uint32_t>(0u - n) % n;  // (2^32 - n) % n
            while (low < reject)
            {
                m = (next() >> 32) * n;
                low = static_cast<std::uint32_t>(m);
            }
        }
        return static_cast<std::uint32_t>(m >> 32);
    }

private:
    std::uint64_t state_;
};

/** s distinct indices in [0, n) (s <= n), in the order drawn: index k is uniform(n), redrawn while
it equals one of the first k. */
inline void drawSample(SplitMix64& rng, int n, int s, int* sample)
{
    for (int k = 0; k < s; ++k)
    {
        int idx;
        do
            idx = static_cast<int>(rng.uniform(static_cast<std::uint32_t>(n)));
        while (std::find(sample, sample + k, idx) != sample + k);
        sample[k] = idx;
    }
}

}  // namespace core
}  // namespace resection
}  // namespace cv

#endif
