// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "valuefn/result.h"
#include "valuefn/value_function.h"

namespace rc2d::valuefn {

/// The value-file format, version 1 (all integers little-endian):
///   "RC2DVAL\0" (8 bytes) | u32 version | u32 endian tag 0x01020304 | string kind |
///   string metadata (free text, JSON by convention) | u64 payload size | payload |
///   u32 CRC-32 (zlib) of every byte before it.
/// A file that is truncated, has a bad magic/version/checksum or an inconsistent payload is
/// rejected with a message saying which.
inline constexpr std::uint32_t kValueFileVersion = 1;

/// A loaded value function with the metadata saved beside it.
struct LoadedValue {
    std::unique_ptr<ValueFunction> value;
    std::string metadata;
};

/// The value function of `kind` whose payload is the next `size` bytes of r (all of them must
/// be consumed); nested payloads (BaselinedValue's residual) come through here too.
Result<std::unique_ptr<ValueFunction>> decodePayload(const std::string& kind, ByteReader& r,
                                                     std::uint64_t size);

/// Serialises f with metadata into the file format (in memory).
std::vector<std::uint8_t> encodeValue(const ValueFunction& f, const std::string& metadata);
/// Parses bytes written by encodeValue.
Result<LoadedValue> decodeValue(const std::vector<std::uint8_t>& bytes);

/// Writes atomically: to "<path>.tmp", flushed, then renamed over path.
Status writeFileAtomic(const std::string& path, const std::vector<std::uint8_t>& bytes);
/// Saves f atomically (see writeFileAtomic).
Status saveValue(const std::string& path, const ValueFunction& f, const std::string& metadata);
/// Loads a value file; errors name the file and the problem.
Result<LoadedValue> loadValue(const std::string& path);

/// CRC-32 (zlib polynomial) of a byte range.
std::uint32_t crc32Of(const std::uint8_t* data, std::size_t size);

}  // namespace rc2d::valuefn
