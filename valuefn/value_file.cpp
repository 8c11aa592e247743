// SPDX-License-Identifier: MIT
#include "valuefn/value_file.h"

#include <zlib.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "valuefn/baselined_value.h"
#include "valuefn/case_base_value.h"
#include "valuefn/grid_value.h"
#include "valuefn/mlp_value.h"

namespace rc2d::valuefn {

namespace {
constexpr char kMagic[8] = {'R', 'C', '2', 'D', 'V', 'A', 'L', '\0'};
constexpr std::uint32_t kEndianTag = 0x01020304U;
}  // namespace

std::uint32_t crc32Of(const std::uint8_t* data, std::size_t size) {
    uLong c = crc32(0L, Z_NULL, 0);
    // zlib takes uInt lengths; feed large buffers in pieces.
    while (size > 0) {
        const auto n = static_cast<uInt>(std::min<std::size_t>(size, 1U << 30));
        c = crc32(c, data, n);
        data += n;
        size -= n;
    }
    return static_cast<std::uint32_t>(c);
}

std::vector<std::uint8_t> encodeValue(const ValueFunction& f, const std::string& metadata) {
    ByteWriter payload;
    f.savePayload(payload);
    ByteWriter w;
    for (char c : kMagic) w.put<char>(c);
    w.put<std::uint32_t>(kValueFileVersion);
    w.put<std::uint32_t>(kEndianTag);
    w.putString(f.kind());
    w.putString(metadata);
    w.put<std::uint64_t>(payload.bytes().size());
    auto& b = w.bytes();
    b.insert(b.end(), payload.bytes().begin(), payload.bytes().end());
    w.put<std::uint32_t>(crc32Of(b.data(), b.size()));
    return std::move(w.bytes());
}

Result<LoadedValue> decodeValue(const std::vector<std::uint8_t>& bytes) {
    using R = Result<LoadedValue>;
    if (bytes.size() < sizeof(kMagic) + 12) return R::error("file too short to be a value file");
    if (std::memcmp(bytes.data(), kMagic, sizeof(kMagic)) != 0)
        return R::error("bad magic: not an rc2d value file");
    ByteReader r(bytes.data() + sizeof(kMagic), bytes.size() - sizeof(kMagic));
    const auto version = r.get<std::uint32_t>();
    if (version != kValueFileVersion)
        return R::error("unsupported value file version " + std::to_string(version) +
                        " (this build reads " + std::to_string(kValueFileVersion) + ")");
    if (r.get<std::uint32_t>() != kEndianTag) return R::error("byte order mismatch");
    const std::string kind = r.getString();
    const std::string metadata = r.getString();
    const auto psize = r.get<std::uint64_t>();
    if (r.failed()) return R::error("truncated header");
    const std::size_t pstart = sizeof(kMagic) + r.position();
    if (psize > bytes.size() || pstart + psize + 4 > bytes.size())
        return R::error("truncated: header announces a " + std::to_string(psize) +
                        "-byte payload, file has " + std::to_string(bytes.size()) + " bytes");
    if (pstart + psize + 4 != bytes.size()) return R::error("trailing bytes after the checksum");
    std::uint32_t stored = 0;
    std::memcpy(&stored, bytes.data() + pstart + psize, 4);
    const std::uint32_t computed = crc32Of(bytes.data(), pstart + psize);
    if (stored != computed) return R::error("checksum mismatch: file is corrupted");
    ByteReader pr(bytes.data() + pstart, psize);
    auto value = decodePayload(kind, pr, psize);
    if (!value) return R::error(value.message());
    LoadedValue out;
    out.metadata = metadata;
    out.value = std::move(value.value());
    return R(std::move(out));
}

Result<std::unique_ptr<ValueFunction>> decodePayload(const std::string& kind, ByteReader& r,
                                                     std::uint64_t size) {
    using R = Result<std::unique_ptr<ValueFunction>>;
    ByteReader pr = r.take(size);
    if (pr.failed()) return R::error(kind + ": truncated payload");
    auto lift = [](auto res) -> R {
        if (!res) return R::error(res.message());
        return R(std::unique_ptr<ValueFunction>(std::move(res.value())));
    };
    R out = R::error("unknown value function kind '" + kind + "'");
    if (kind == "grid") out = lift(GridValue::fromPayload(pr));
    else if (kind == "casebase") out = lift(CaseBaseValue::fromPayload(pr));
    else if (kind == "mlp") out = lift(MlpValue::fromPayload(pr));
    else if (kind == "baselined") out = lift(BaselinedValue::fromPayload(pr));
    else return out;
    if (out && !pr.atEnd()) return R::error(kind + ": payload has unread bytes");
    return out;
}

Status writeFileAtomic(const std::string& path, const std::vector<std::uint8_t>& bytes) {
    const std::string tmp = path + ".tmp";
    {
        std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
        if (!f) return Error("cannot open " + tmp + " for writing");
        f.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
        f.flush();
        if (!f) return Error("write to " + tmp + " failed");
    }
    std::error_code ec;
    std::filesystem::rename(tmp, path, ec);
    if (ec) return Error("rename " + tmp + " -> " + path + " failed: " + ec.message());
    return {};
}

Status saveValue(const std::string& path, const ValueFunction& f, const std::string& metadata) {
    return writeFileAtomic(path, encodeValue(f, metadata));
}

Result<LoadedValue> loadValue(const std::string& path) {
    std::ifstream f(path, std::ios::binary);
    if (!f) return Result<LoadedValue>::error(path + ": cannot open");
    std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    auto r = decodeValue(bytes);
    if (!r) return Result<LoadedValue>::error(path + ": " + r.message());
    return r;
}

}  // namespace rc2d::valuefn
