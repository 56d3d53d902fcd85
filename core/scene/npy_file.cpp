#include "scene/npy_file.h"

#include "error.h"
#include "scene/scene_io.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <optional>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

namespace mv {

namespace {

// A .npy starts with this magic, then a major and minor version byte and the header's length.
constexpr char kMagic[] = "\x93NUMPY";
constexpr size_t kMagicSize = 6;

// The header is Python's repr of a dict; these are its three values, as text.
struct Header {
    std::string descr, fortranOrder, shape;
};

[[noreturn]] void refuse(const std::string& path, const std::string& reason)
{
    throw InputError(path + ": " + reason);
}

// The text of `key`'s value in the header dict: a quoted string, a word or a parenthesised tuple.
std::optional<std::string> dictValue(const std::string& dict, const std::string& key)
{
    for (const char quote : {'\'', '"'}) {
        const std::string spelled = quote + key + quote;
        size_t at = dict.find(spelled);
        if (at == std::string::npos)
            continue;
        at = dict.find(':', at + spelled.size());
        if (at == std::string::npos)
            return std::nullopt;
        at = dict.find_first_not_of(" \t", at + 1);
        if (at == std::string::npos)
            return std::nullopt;
        const char open = dict[at];
        const char close = open == '(' ? ')' : (open == '\'' || open == '"') ? open : '\0';
        if (close) {
            const size_t end = dict.find(close, at + 1);
            return end == std::string::npos ? std::nullopt : std::optional(dict.substr(at, end - at + 1));
        }
        const size_t end = dict.find_first_of(",}", at);
        return end == std::string::npos ? std::nullopt : std::optional(dict.substr(at, end - at));
    }
    return std::nullopt;
}

// "(40, 5, 3)" as its sizes; nullopt when it is not a tuple of non-negative integers.
std::optional<std::vector<uint64_t>> tupleOf(const std::string& text)
{
    if (text.size() < 2 || text.front() != '(' || text.back() != ')')
        return std::nullopt;
    std::vector<uint64_t> sizes;
    size_t i = 1;
    while (i + 1 < text.size()) {
        while (i + 1 < text.size() && (text[i] == ' ' || text[i] == ','))
            ++i;
        if (i + 1 >= text.size())
            break;
        if (!std::isdigit((unsigned char)text[i]))
            return std::nullopt;
        uint64_t v = 0;
        for (; std::isdigit((unsigned char)text[i]); ++i) {
            if (v > (UINT64_MAX - 9) / 10)
                return std::nullopt;
            v = v * 10 + uint64_t(text[i] - '0');
        }
        sizes.push_back(v);
    }
    return sizes;
}

// A mapped file, unmapped when the last scene that reads it goes.
std::shared_ptr<const void> mapWhole(int fd, size_t bytes, const std::string& path)
{
    void* p = mmap(nullptr, bytes, PROT_READ, MAP_PRIVATE, fd, 0);
    if (p == MAP_FAILED)
        refuse(path, std::string("cannot map the file: ") + std::strerror(errno));
    return std::shared_ptr<const void>(p, [bytes](const void* q) { munmap(const_cast<void*>(q), bytes); });
}

struct OpenFile {
    int fd = -1;
    ~OpenFile()
    {
        if (fd >= 0)
            close(fd);
    }
};

Header readHeader(const unsigned char* bytes, size_t size, const std::string& path, size_t& dataOffset)
{
    if (size < kMagicSize + 4 || std::memcmp(bytes, kMagic, kMagicSize) != 0)
        refuse(path, "not a NumPy .npy file (it does not start with \\x93NUMPY)");
    const int major = bytes[6];
    if (major < 1 || major > 3)
        refuse(path, "unsupported .npy format version " + std::to_string(major) + " (this program reads 1 to 3)");
    const size_t lengthBytes = major == 1 ? 2 : 4;
    if (size < 8 + lengthBytes)
        refuse(path, "the .npy header is truncated");
    size_t length = 0;
    for (size_t k = 0; k < lengthBytes; ++k)
        length |= size_t(bytes[8 + k]) << (8 * k);
    dataOffset = 8 + lengthBytes + length;
    if (dataOffset > size)
        refuse(path, "the .npy header is truncated: it says " + std::to_string(length) + " bytes, the file has " +
                         std::to_string(size - 8 - lengthBytes));
    const std::string dict(reinterpret_cast<const char*>(bytes) + 8 + lengthBytes, length);
    Header h;
    const auto descr = dictValue(dict, "descr");
    const auto fortran = dictValue(dict, "fortran_order");
    const auto shape = dictValue(dict, "shape");
    if (!descr || !fortran || !shape)
        refuse(path, "malformed .npy header (it needs descr, fortran_order and shape): " + dict);
    return {*descr, *fortran, *shape};
}

ParticlePositions::Precision precisionOf(const std::string& descr, const std::string& path)
{
    const std::string type = descr.size() >= 2 ? descr.substr(1, descr.size() - 2) : descr;
    if (type == "<f8")
        return ParticlePositions::Precision::Float64;
    if (type == "<f4")
        return ParticlePositions::Precision::Float32;
    if (type == ">f8" || type == ">f4")
        refuse(path, "dtype " + type + " is big-endian; positions must be little-endian float32 or float64 (<f4, <f8)");
    refuse(path, "dtype " + type + ": positions must be float32 or float64 (<f4 or <f8)");
}

} // namespace

std::shared_ptr<const ParticlePositions> readPositionsNpy(const std::string& path)
{
    // O_NONBLOCK: a FIFO without a writer would block the open; it is refused below as not a regular file.
    OpenFile file{open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK)};
    if (file.fd < 0)
        refuse(path, std::string("cannot open: ") + std::strerror(errno));
    struct stat st {};
    if (fstat(file.fd, &st) != 0 || !S_ISREG(st.st_mode))
        refuse(path, "not a regular file");
    const size_t size = size_t(st.st_size);
    if (size == 0)
        refuse(path, "the file is empty, not a NumPy .npy file");
    std::shared_ptr<const void> mapped = mapWhole(file.fd, size, path);
    const auto* bytes = static_cast<const unsigned char*>(mapped.get());
    size_t offset = 0;
    const Header h = readHeader(bytes, size, path, offset);
    const ParticlePositions::Precision precision = precisionOf(h.descr, path);
    if (h.fortranOrder != "False")
        refuse(path, "fortran_order is " + h.fortranOrder + "; positions must be in C order (numpy.ascontiguousarray)");
    const auto shape = tupleOf(h.shape);
    if (!shape)
        refuse(path, "malformed shape " + h.shape);
    if (shape->size() != 3 || (*shape)[2] != 3)
        refuse(path, "shape " + h.shape + ": positions must have shape (frames, balls, 3)");
    const uint64_t frames = (*shape)[0], balls = (*shape)[1];
    if (const std::string problem = frameCountProblem((long long)std::min<uint64_t>(frames, kMaxFrames + 1));
        !problem.empty())
        refuse(path, "shape " + h.shape + ": the frames " + problem);
    const size_t item = precision == ParticlePositions::Precision::Float32 ? 4 : 8;
    const uint64_t data = size - offset;
    if (balls > data / item / 3 / frames || frames * balls * 3 * item != data)
        refuse(path, "shape " + h.shape + " needs " + std::to_string(frames * balls * 3 * item) +
                         " bytes of data, the file holds " + std::to_string(data));
    return std::make_shared<const ParticlePositions>(mapped, bytes + offset, precision, size_t(frames), size_t(balls),
                                                     path);
}

namespace {

// numpy's own header: the dict, padded with spaces and a newline so that the data starts on a 64-byte line.
std::string npyHeader(const ParticlePositions& p)
{
    const bool single = p.precision() == ParticlePositions::Precision::Float32;
    std::string dict = std::string("{'descr': '") + (single ? "<f4" : "<f8") + "', 'fortran_order': False, 'shape': (" +
                       std::to_string(p.frames()) + ", " + std::to_string(p.balls()) + ", 3), }";
    const size_t unpadded = kMagicSize + 4 + dict.size() + 1;
    dict += std::string((64 - unpadded % 64) % 64, ' ') + '\n';
    std::string header(kMagic, kMagicSize);
    header += '\x01';
    header += '\x00';
    header += char(dict.size() & 0xff);
    header += char(dict.size() >> 8);
    return header + dict;
}

} // namespace

void writePositionsNpy(const ParticlePositions& p, const std::string& file, const std::string& target)
{
    const std::string header = npyHeader(p);
    const size_t item = p.precision() == ParticlePositions::Precision::Float32 ? 4 : 8;
    const size_t bytes = p.frames() * p.balls() * 3 * item;
    std::FILE* out = std::fopen(file.c_str(), "wb");
    if (!out)
        throw IoError("cannot write " + target + ": " + std::strerror(errno));
    bool ok = std::fwrite(header.data(), 1, header.size(), out) == header.size() &&
              (bytes == 0 || std::fwrite(p.data(), 1, bytes, out) == bytes);
    const int err = errno;
    ok = std::fclose(out) == 0 && ok;
    if (!ok)
        throw IoError("cannot write " + target + ": " + std::strerror(err ? err : errno));
}

} // namespace mv
