// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

namespace rc2d::valuefn {

/// Appends plain little-endian values to a byte buffer (the host is assumed little-endian,
/// which the file header records and the loader checks).
class ByteWriter {
public:
    template <class T>
    void put(T v) {
        static_assert(std::is_trivially_copyable_v<T>);
        const auto* p = reinterpret_cast<const std::uint8_t*>(&v);
        bytes_.insert(bytes_.end(), p, p + sizeof(T));
    }
    /// A length-prefixed (u32) string.
    void putString(const std::string& s) {
        put<std::uint32_t>(static_cast<std::uint32_t>(s.size()));
        bytes_.insert(bytes_.end(), s.begin(), s.end());
    }
    /// A length-prefixed (u64) array of doubles.
    void putDoubles(const double* p, std::size_t n) {
        put<std::uint64_t>(n);
        const auto* b = reinterpret_cast<const std::uint8_t*>(p);
        bytes_.insert(bytes_.end(), b, b + n * sizeof(double));
    }
    void putDoubles(const std::vector<double>& v) { putDoubles(v.data(), v.size()); }
    const std::vector<std::uint8_t>& bytes() const { return bytes_; }
    std::vector<std::uint8_t>& bytes() { return bytes_; }

private:
    std::vector<std::uint8_t> bytes_;
};

/// Reads what ByteWriter wrote; every read is bounds-checked and sets a sticky failure flag
/// instead of throwing, so a truncated payload gives an error, never garbage.
class ByteReader {
public:
    ByteReader(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}

    template <class T>
    T get() {
        T v{};
        if (!need(sizeof(T))) return v;
        std::memcpy(&v, data_ + pos_, sizeof(T));
        pos_ += sizeof(T);
        return v;
    }
    std::string getString() {
        const auto n = get<std::uint32_t>();
        if (!need(n)) return {};
        std::string s(reinterpret_cast<const char*>(data_ + pos_), n);
        pos_ += n;
        return s;
    }
    /// Reads a u64-prefixed double array; fails if the count exceeds max_count or the data.
    std::vector<double> getDoubles(std::uint64_t max_count = (1ULL << 32)) {
        const auto n = get<std::uint64_t>();
        if (n > max_count || !need(n * sizeof(double))) {
            failed_ = true;
            return {};
        }
        std::vector<double> v(n);
        std::memcpy(v.data(), data_ + pos_, n * sizeof(double));
        pos_ += n * sizeof(double);
        return v;
    }
    /// A reader over the next n bytes (for nested payloads), which this reader skips; a failed
    /// empty reader when fewer remain.
    ByteReader take(std::uint64_t n) {
        if (!need(n)) {
            ByteReader bad(data_, 0);
            bad.failed_ = true;
            return bad;
        }
        ByteReader sub(data_ + pos_, n);
        pos_ += n;
        return sub;
    }
    bool failed() const { return failed_; }
    bool atEnd() const { return pos_ == size_; }
    std::size_t position() const { return pos_; }

private:
    bool need(std::size_t n) {
        if (failed_ || n > size_ - pos_) {
            failed_ = true;
            return false;
        }
        return true;
    }
    const std::uint8_t* data_;
    std::size_t size_;
    std::size_t pos_ = 0;
    bool failed_ = false;
};

}  // namespace rc2d::valuefn
