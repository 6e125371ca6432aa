// The content checksum of an HDF5 file: SHA-256 over everything the file says, so that a
// changed value in a finished output is found by the stage that reads it (and by the skip
// test) instead of being used. io::Writer::commit() records it in the root attribute
// layout::content_attribute; io::Reader::require_complete() and io::is_complete_output()
// recompute and compare it.
//
// What is hashed, in this order (tools/graceloop_layout.py content_sha256 computes the same):
//   "graceloop content sha256 v1\n", then for every object (the root group, groups, datasets)
//   in byte order of its path:
//     "group PATH\n"  or  "dataset PATH\nTYPE EXTENT\n" followed by its values;
//     then for each of its attributes in byte order of the name (on the root except
//     `complete` and layout::content_attribute): "attribute NAME\nTYPE EXTENT\n" and the value.
//   TYPE is f<bytes>, i<bytes>, u<bytes> (numbers as the file stores them), s (a string of any
//   kind) or raw<bytes>; EXTENT is "null", "scalar" or the dimensions joined by "x" ("8641x3").
//   Values: floats as little-endian binary64, signed and unsigned integers as little-endian
//   64-bit, each string as its length in decimal, ':' and its bytes up to a first NUL, other
//   types as their native bytes (graceloop writes only numbers and strings, and each object
//   under one name: an object with two hard links is hashed twice, so its file's checksum
//   differs from Python's, which visits it once).
#pragma once

#include <hdf5.h>

#include <filesystem>
#include <string>

namespace graceloop::io {

/// Lower-case hex SHA-256 of the open file's content (see above); `file` names it in errors.
std::string content_sha256(hid_t file, const std::filesystem::path& name);

}  // namespace graceloop::io
