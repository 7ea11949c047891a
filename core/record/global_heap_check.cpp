#include "record/global_heap_check.hpp"

#include <array>
#include <fstream>
#include <string_view>
#include <vector>

namespace flotsam::record {

namespace {

// HDF5 file format 3.0, "Global Heap": a collection is "GCOL", version 1,
// 3 reserved bytes, its size (a length: L bytes, L from the superblock),
// then objects, each: heap object index (2 bytes), reference count (2),
// reserved (4), object size (L), the object's data padded to 8 bytes.
// Object 0 is the free space: its size counts its own header.
constexpr std::string_view kCollectionStart{"GCOL\x01\x00\x00\x00", 8};
constexpr std::uint64_t kHeaderSize = 16;        // H5HG_SIZEOF_HDR, L <= 8
constexpr std::uint64_t kObjectHeaderSize = 16;  // H5HG_SIZEOF_OBJHDR, L <= 8
constexpr std::size_t kBlock = std::size_t(1) << 20;

std::uint64_t little_endian(const char* p, unsigned bytes) {
  std::uint64_t v = 0;
  for (unsigned k = bytes; k-- > 0;) v = (v << 8) | static_cast<unsigned char>(p[k]);
  return v;
}

// The sizes of offsets (O) and of lengths (L) of the superblock at the
// file's start; 8 and 8 if none is there (HDF5 then fails the open on its own)
struct Sizes {
  unsigned offsets = 8, lengths = 8;
};
Sizes superblock_sizes(std::ifstream& in) {
  std::array<char, 16> sb{};
  in.seekg(0);
  in.read(sb.data(), sb.size());
  if (in.gcount() != static_cast<std::streamsize>(sb.size()) ||
      std::string_view(sb.data(), 8) != std::string_view("\x89HDF\r\n\x1a\n", 8))
    return {};
  const bool v01 = static_cast<unsigned char>(sb[8]) <= 1;
  return {static_cast<unsigned char>(v01 ? sb[13] : sb[9]), static_cast<unsigned char>(v01 ? sb[14] : sb[10])};
}

// The bytes of the collection at `offset` (its header's size, which must fit
// in the file), when they are there to read
std::optional<std::vector<char>> read_collection(std::ifstream& in, std::uint64_t offset, std::uint64_t file_size,
                                                 unsigned length) {
  std::array<char, kHeaderSize> header{};
  in.clear();
  in.seekg(static_cast<std::streamoff>(offset));
  in.read(header.data(), header.size());
  if (in.gcount() != static_cast<std::streamsize>(header.size())) return std::nullopt;
  const std::uint64_t size = little_endian(header.data() + 8, length);
  if (size <= kHeaderSize || size > file_size - offset) return std::nullopt;
  std::vector<char> c(size);
  in.seekg(static_cast<std::streamoff>(offset));
  in.read(c.data(), static_cast<std::streamsize>(size));
  if (in.gcount() != static_cast<std::streamsize>(size)) return std::nullopt;
  return c;
}

// The collection at `offset`: where HDF5's walk of it would fail, if it would
std::optional<std::string> check_collection(std::ifstream& in, std::uint64_t offset, std::uint64_t file_size,
                                            unsigned length) {
  // Past the end of the file (or not there): HDF5 cannot load it and says so
  const std::optional<std::vector<char>> bytes = read_collection(in, offset, file_size, length);
  if (!bytes) return std::nullopt;
  const std::vector<char>& c = *bytes;
  const std::uint64_t size = c.size();
  std::uint64_t p = kHeaderSize;
  while (p < size) {
    if (p + kObjectHeaderSize > size) break;  // a tail too small for an object: free space
    const std::uint64_t index = little_endian(c.data() + p, 2);
    const std::uint64_t object_size = little_endian(c.data() + p + 8, length);
    const std::uint64_t need = index > 0 ? kObjectHeaderSize + ((object_size + 7) & ~std::uint64_t(7)) : object_size;
    if (need == 0 || need > size - p || (index > 0 && object_size > size))
      return "its global heap collection at byte " + std::to_string(offset) + " is inconsistent (object " +
             std::to_string(index) + " at byte " + std::to_string(offset + p) + " has size " +
             std::to_string(object_size) + " in a collection of " + std::to_string(size) + " bytes)";
    p += need;
  }
  return std::nullopt;
}

}  // namespace

std::optional<std::string> bad_global_heap_id(const std::filesystem::path& path, std::uint64_t at) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::error_code ec;
  const std::uint64_t file_size = std::filesystem::file_size(path, ec);
  if (ec) return std::nullopt;
  const Sizes sizes = superblock_sizes(in);
  const unsigned length = sizes.lengths, offsets = sizes.offsets;
  if ((length != 2 && length != 4 && length != 8) || (offsets != 2 && offsets != 4 && offsets != 8))
    return std::nullopt;
  std::array<char, 16> id{};
  in.clear();
  in.seekg(static_cast<std::streamoff>(at));
  in.read(id.data(), static_cast<std::streamsize>(4 + offsets + 4));
  if (in.gcount() != static_cast<std::streamsize>(4 + offsets + 4)) return std::nullopt;
  if (little_endian(id.data(), 4) == 0) return std::nullopt;  // an empty string has no heap object
  const std::uint64_t collection = little_endian(id.data() + 4, offsets);
  const std::uint64_t index = little_endian(id.data() + 4 + offsets, 4);
  const std::string where = "the global heap id at byte " + std::to_string(at) + " (collection at byte " +
                            std::to_string(collection) + ", object " + std::to_string(index) + ")";
  const std::optional<std::vector<char>> bytes =
      collection < file_size ? read_collection(in, collection, file_size, length) : std::nullopt;
  if (!bytes || std::string_view(bytes->data(), kCollectionStart.size()) != kCollectionStart)
    return where + " points to no collection";
  if (index == 0) return where + " is not an object";
  const std::vector<char>& c = *bytes;
  const std::uint64_t size = c.size();
  // Walk the objects as damaged_global_heap does (it has checked that the walk gets through)
  for (std::uint64_t p = kHeaderSize; p + kObjectHeaderSize <= size;) {
    const std::uint64_t object = little_endian(c.data() + p, 2);
    const std::uint64_t object_size = little_endian(c.data() + p + 8, length);
    if (object == index) return std::nullopt;
    const std::uint64_t need = object > 0 ? kObjectHeaderSize + ((object_size + 7) & ~std::uint64_t(7)) : object_size;
    if (need == 0 || need > size - p) break;
    p += need;
  }
  return where + " is not in its collection";
}

std::optional<std::string> damaged_global_heap(const std::filesystem::path& path) {
  std::ifstream scan(path, std::ios::binary), in(path, std::ios::binary);
  if (!scan || !in) return std::nullopt;  // the open that follows says why
  std::error_code ec;
  const std::uint64_t file_size = std::filesystem::file_size(path, ec);
  if (ec) return std::nullopt;
  const unsigned length = superblock_sizes(in).lengths;
  if (length != 2 && length != 4 && length != 8) return std::nullopt;  // not a layout HDF5 walks

  // Blocks that overlap by one pattern length less one byte, so that no
  // collection start falls between two of them
  std::vector<char> buf(kBlock + kCollectionStart.size() - 1);
  std::size_t kept = 0;
  std::uint64_t base = 0;  // file offset of buf[0]
  while (scan) {
    scan.read(buf.data() + kept, static_cast<std::streamsize>(kBlock));
    const std::size_t n = kept + static_cast<std::size_t>(scan.gcount());
    const std::string_view view(buf.data(), n);
    for (std::size_t at = view.find(kCollectionStart); at != std::string_view::npos;
         at = view.find(kCollectionStart, at + 1))
      if (auto damage = check_collection(in, base + at, file_size, length)) return damage;
    kept = std::min(n, kCollectionStart.size() - 1);
    std::copy(buf.data() + n - kept, buf.data() + n, buf.data());
    base += n - kept;
  }
  return std::nullopt;
}

}  // namespace flotsam::record
