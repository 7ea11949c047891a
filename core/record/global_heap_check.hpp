// A check of a file's HDF5 global heap collections before HDF5 reads them.
// Internal to flotsam_record (the RunReader runs it before it opens a file).
//
// Why: HDF5 1.10.8 (Debian 12) walks the objects of a collection as it loads
// one, and a damaged collection whose free-space object has size 0 makes
// that walk loop for ever (100 % CPU: `flotsam info` never returned on such
// a file; found by fuzz_run_reader, docs/reliability.md "Fuzzing"; upstream
// class: HDFGroup/hdf5#1707). Every string attribute and the case text of a
// run.h5 live in a global heap, so every open would reach it.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

namespace flotsam::record {

// The first global heap collection of the file ("GCOL", version 1) that
// HDF5's walk would not get through (an object of size 0, or one that runs
// past the end of its collection): a message with its byte offset. nullopt
// when every collection is sound, or the file has none. Reads the whole
// file once, in blocks.
std::optional<std::string> damaged_global_heap(const std::filesystem::path& path);

// A variable-length datum's global heap id, read from the raw bytes at
// `at` (a dataset's raw data: its 4-byte length, the collection's address,
// the object's 4-byte index): a message when the address is not a
// collection or the collection holds no object of that index. HDF5 1.10.8
// checks the index only with an assertion, and a release build copies
// whatever its object table holds past the end (fuzz finding: a memcpy of
// 2^61 bytes from a wild address). nullopt when it is sound or the bytes
// cannot be read (the read that follows says why).
std::optional<std::string> bad_global_heap_id(const std::filesystem::path& path, std::uint64_t at);

}  // namespace flotsam::record
