// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// The sampler's generator (src/random.hpp): SplitMix64 and Lemire's bounded draw, against constants
// of the published algorithms, so that "same seed, same answer" holds on every platform.
//
// Where the constants come from: a separate computation in Python (arbitrary-precision integers,
// masked to 64 bits), written from the definitions and not from this C++ code:
//   M = 2**64 - 1
//   def splitmix64(x):            # Steele, Lea & Flood 2014; Vigna's reference splitmix64.c
//       while True:
//           x = (x + 0x9E3779B97F4A7C15) & M
//           z = ((x ^ (x >> 30)) * 0xBF58476D1CE4E5B9) & M
//           z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & M
//           yield z ^ (z >> 31)
//   def bounded(g, n):            # Lemire 2019, Algorithm 5, on the upper 32 bits of an output
//       m = (next(g) >> 32) * n
//       if (m & 0xFFFFFFFF) < n:
//           t = (2**32 - n) % n
//           while (m & 0xFFFFFFFF) < t:
//               m = (next(g) >> 32) * n
//       return m >> 32
// The outputs for seed 1234567 are also those printed with Vigna's reference implementation
// (6457827717110365317, 3203168211198807973, ...).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "random.hpp"

namespace {

namespace core = cv::resection::core;

TEST(RandomSplitMix64, FirstOutputsMatchTheReference)
{
    const std::uint64_t seed0[] = {16294208416658607535ull, 7960286522194355700ull,
                                   487617019471545679ull, 17909611376780542444ull,
                                   1961750202426094747ull};
    const std::uint64_t seed1234567[] = {6457827717110365317ull, 3203168211198807973ull,
                                         9817491932198370423ull, 4593380528125082431ull,
                                         16408922859458223821ull};
    core::SplitMix64 a(0), b(1234567);
    for (int k = 0; k < 5; ++k)
    {
        EXPECT_EQ(a.next(), seed0[k]) << "seed 0, output " << k;
        EXPECT_EQ(b.next(), seed1234567[k]) << "seed 1234567, output " << k;
    }
}

TEST(RandomSplitMix64, BoundedDrawsMatchTheReference)
{
    struct Case
    {
        std::uint32_t n;
        std::uint32_t first[8];
    };
    // Seed 1234567, a fresh generator per range. n = 3 * 2^30 rejects a quarter of the draws
    // ((2^32 - n) mod n = 2^30): draws 2, 3, 4 and 7 below each needed one rejection, so these
    // constants pin the rejection step too (without it the second value would be 559346787).
    const Case cases[] = {
        {1, {0, 0, 0, 0, 0, 0, 0, 0}},
        {2, {0, 0, 1, 0, 1, 0, 1, 0}},
        {7, {2, 1, 3, 1, 6, 2, 4, 1}},
        {10, {3, 1, 5, 2, 8, 4, 5, 2}},
        {1000, {350, 173, 532, 249, 889, 423, 590, 275}},
        {3221225472u,
         {1127685137u, 1714359723u, 2865375053u, 1902609185u, 886763104u, 1410231699u, 1369708944u,
          1425594447u}},
        {2147483647u,
         {751790091u, 372897857u, 1142906481u, 534739871u, 1910250034u, 908574429u, 1268406122u,
          591175402u}},
    };
    for (const Case& c : cases)
    {
        core::SplitMix64 g(1234567);
        for (int k = 0; k < 8; ++k)
            EXPECT_EQ(g.uniform(c.n), c.first[k]) << "n " << c.n << ", draw " << k;
    }
}

TEST(RandomSplitMix64, SamplesOfDistinctIndicesMatchTheReference)
{
    // The engine's sampler: index k is uniform(n), redrawn while it repeats one of the first k.
    // Seed -7 is the engine's uint64 of an int64 seed (two's complement, 2^64 - 7).
    struct Case
    {
        std::uint64_t seed;
        int n, s;
        std::vector<int> expected;
    };
    const Case cases[] = {
        {0, 100, 4, {88, 43, 2, 97}},
        {42, 40, 8, {29, 6, 11, 13, 1, 34, 8, 32}},
        {static_cast<std::uint64_t>(std::int64_t(-7)), 10, 8, {4, 9, 1, 5, 8, 0, 6, 7}},
    };
    for (const Case& c : cases)
    {
        core::SplitMix64 g(c.seed);
        std::vector<int> sample(static_cast<size_t>(c.s));
        core::drawSample(g, c.n, c.s, sample.data());
        EXPECT_EQ(sample, c.expected) << "seed " << c.seed << ", n " << c.n << ", s " << c.s;
    }
}

// Pearson's chi-square of counts against equal expectations.
double chiSquare(const std::vector<long long>& counts, double expected)
{
    double x2 = 0.0;
    for (long long c : counts)
        x2 += (c - expected) * (c - expected) / expected;
    return x2;
}

TEST(RandomSplitMix64, BoundedDrawIsInRangeAndUniform)
{
    // Each range: every draw below n, and a chi-square over `bins` classes against its 0.1 %
    // critical value: 13.82 (2 d.o.f.), 22.46 (6), 27.88 (9), 51.18 (24), 98.32 (59). A fixed seed
    // makes the test deterministic; the bound only says how unlikely a failure of a fair draw is.
    struct Case
    {
        std::uint32_t n;
        int bins;
        bool byResidue;  // class of v: v mod bins (else floor(v * bins / n))
        double critical;
    };
    const Case cases[] = {
        {10, 10, true, 27.88},
        {7, 7, true, 22.46},
        {1000, 25, false, 51.18},
        {60, 60, true, 98.32},
        // 3 * 2^30: without the rejection step v mod 3 == 0 would have probability 1/2 instead of
        // 1/3 (two 32-bit inputs map to it, one to each of the others); chi-square would be ~10^5.
        {3221225472u, 3, true, 13.82},
        {2147483647u, 10, false, 27.88},
    };
    const int draws = 300000;
    for (const Case& c : cases)
    {
        core::SplitMix64 g(20240611u + c.n);
        std::vector<long long> counts(static_cast<size_t>(c.bins), 0);
        bool inRange = true;
        for (int k = 0; k < draws; ++k)
        {
            const std::uint32_t v = g.uniform(c.n);
            inRange = inRange && v < c.n;
            const std::uint64_t bin = c.byResidue ? v % static_cast<std::uint32_t>(c.bins)
                                                  : static_cast<std::uint64_t>(v) *
                                                        static_cast<std::uint64_t>(c.bins) / c.n;
            ++counts[static_cast<size_t>(bin)];
        }
        EXPECT_TRUE(inRange) << "n " << c.n;
        const double x2 = chiSquare(counts, static_cast<double>(draws) / c.bins);
        EXPECT_LT(x2, c.critical) << "n " << c.n << ": chi-square " << x2 << " over " << c.bins
                                  << " classes";
    }
}

TEST(RandomSplitMix64, SamplesAreUniformOverIndicesAndDistinct)
{
    // The indices of 8-samples out of 40: each appears in s / n of the samples.
    const int n = 40, s = 8, samples = 50000;
    core::SplitMix64 g(7);
    std::vector<long long> counts(static_cast<size_t>(n), 0);
    std::vector<int> sample(static_cast<size_t>(s));
    for (int k = 0; k < samples; ++k)
    {
        core::drawSample(g, n, s, sample.data());
        for (int i = 0; i < s; ++i)
        {
            ASSERT_GE(sample[static_cast<size_t>(i)], 0);
            ASSERT_LT(sample[static_cast<size_t>(i)], n);
            for (int j = 0; j < i; ++j)
                ASSERT_NE(sample[static_cast<size_t>(i)], sample[static_cast<size_t>(j)]);
            ++counts[static_cast<size_t>(sample[static_cast<size_t>(i)])];
        }
    }
    // The counts of one sample are not independent (they sum to s), which only lowers chi-square.
    const double x2 = chiSquare(counts, static_cast<double>(samples) * s / n);
    EXPECT_LT(x2, 72.05) << "chi-square " << x2 << " over " << n << " indices";  // 0.1 %, 39 d.o.f.
}

}  // namespace
