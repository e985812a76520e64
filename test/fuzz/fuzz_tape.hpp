// SPDX-License-Identifier: Apache-2.0
// Copyright 2026 The resection authors.
// The byte tape every fuzz input is decoded from, and the splitmix64 generator.
//
// Stability contract (see README.md): a tape is read front to back, each read consuming a fixed
// number of bytes (u8: 1, u16: 2, u32: 4, u64: 8, little-endian), and reading past the end yields
// zeros. Byte value 0 always decodes to the ordinary, valid choice, so a short or truncated tape is
// a well-formed call. Changing what a read means, or the order of reads, changes every stored tape.
#ifndef RESECTION_FUZZ_TAPE_HPP
#define RESECTION_FUZZ_TAPE_HPP

#include <cstddef>
#include <cstdint>

namespace rfuzz {

//! One step of splitmix64 (Steele, Lea, Flood 2014): advances state, returns 64 random bits.
inline uint64_t splitmix64(uint64_t& state)
{
    uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

//! Small deterministic generator for scene geometry (no std:: distributions: the same everywhere).
class Rng
{
public:
    explicit Rng(uint64_t seed) : state_(seed) {}
    //! 64 random bits.
    uint64_t next() { return splitmix64(state_); }
    //! Uniform in [0, 1) with 53 random bits.
    double unit() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
    //! Uniform in [lo, hi).
    double uniform(double lo, double hi) { return lo + (hi - lo) * unit(); }
    //! Uniform integer in [0, n), n > 0.
    int below(int n) { return static_cast<int>(next() % static_cast<uint64_t>(n)); }

private:
    uint64_t state_;
};

/** @brief FuzzedDataProvider-like reader of a byte tape; returns zeros once the bytes run out.

Every decision of the generator is one read; `pick(n)` maps the zero byte to choice 0, which the
generators make the ordinary, valid case.
*/
class Tape
{
public:
    Tape(const uint8_t* data, size_t size) : data_(data), size_(size) {}

    //! Next byte, 0 past the end.
    uint8_t u8() { return pos_ < size_ ? data_[pos_++] : (pos_++, uint8_t{0}); }
    //! Next 2 bytes, little-endian.
    uint16_t u16()
    {
        const unsigned lo = u8();  // two statements: the order of the reads is fixed
        return static_cast<uint16_t>(lo | (static_cast<unsigned>(u8()) << 8));
    }
    //! Next 4 bytes, little-endian.
    uint32_t u32()
    {
        const uint32_t lo = u16();
        return lo | (static_cast<uint32_t>(u16()) << 16);
    }
    //! Next 8 bytes, little-endian.
    uint64_t u64()
    {
        const uint64_t lo = u32();
        return lo | (static_cast<uint64_t>(u32()) << 32);
    }
    //! Choice in [0, n) from one byte (n <= 256).
    int pick(int n) { return u8() % n; }
    /** Choice in [0, n) from one byte, where [0, good) are the ordinary options and [good, n)
    the hostile ones; a hostile value is kept only if the tape's level lets it (level 0: never,
    1: for 1/8 of the bytes, 2: for 1/2, 3: always), otherwise it is folded into [0, good). */
    int choose(int n, int good)
    {
        static const int gate[4] = {0, 32, 128, 256};
        const int b = u8(), value = b % n;
        const bool hostile = ((b * 0x9D + 0x3B) & 0xFF) < gate[level_];
        return value < good || hostile ? value : value % good;
    }
    //! Sets the level of hostility (0-3) of choose().
    void setLevel(int level) { level_ = level & 3; }
    int level() const { return level_; }
    //! True with probability per256 / 256 (false for the zero byte).
    bool chance(int per256) { return u8() >= 256 - per256; }
    //! Uniform in [0, 1) from 4 bytes.
    double unit() { return u32() * 0x1.0p-32; }
    //! Uniform in [lo, hi) from 4 bytes.
    double uniform(double lo, double hi) { return lo + (hi - lo) * unit(); }
    //! Integer in [lo, hi] from 2 bytes.
    int between(int lo, int hi) { return lo + static_cast<int>(u16() % (hi - lo + 1)); }
    //! Bytes consumed so far (may exceed size(): the zeros read past the end).
    size_t used() const { return pos_; }
    //! Length of the tape.
    size_t size() const { return size_; }

private:
    const uint8_t* data_;
    size_t size_;
    size_t pos_ = 0;
    int level_ = 3;
};

}  // namespace rfuzz

#endif
