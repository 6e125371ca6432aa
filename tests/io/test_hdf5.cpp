// HDF5 output: units on every dataset, provenance on every file, temporary name until commit.
#include <gtest/gtest.h>

#include <hdf5.h>

#include <cmath>
#include <set>

#include "io/hdf5.hpp"
#include "io/layout.hpp"
#include "testing/testing.hpp"

using namespace graceloop;

TEST(Hdf5, RoundTripWithUnitsAndProvenance) {
  auto dir = test::temp_dir("hdf5_roundtrip");
  auto path = dir / "out.h5";
  auto prov = io::make_provenance("test", "a: 1\n");
  {
    io::Writer w(path, prov);
    EXPECT_TRUE(std::filesystem::exists(dir / "out.h5.tmp"));
    EXPECT_FALSE(std::filesystem::exists(path)) << "the final name appears only at commit";
    w.write("/orbit/A/r_gcrf_m", std::vector<double>{1, 2, 3, 4, 5, 6}, {2, 3}, "m", "position");
    w.write_int("/orbit/n", {7, 8}, {2}, "1");
    w.write_strings("/names", {"C2_0", "S2_1"});
    w.attribute("/orbit", "scale", "TT");
    w.commit();
  }
  EXPECT_TRUE(std::filesystem::exists(path));
  EXPECT_FALSE(std::filesystem::exists(dir / "out.h5.tmp"));
  io::Reader r(path);
  auto d = r.read("/orbit/A/r_gcrf_m");
  ASSERT_EQ(d.dims, (std::vector<hsize_t>{2, 3}));
  EXPECT_EQ(d.values[5], 6.0);
  EXPECT_EQ(d.units, "m");
  EXPECT_EQ(r.read_int("/orbit/n")[1], 8);
  EXPECT_EQ(r.read_strings("/names")[1], "S2_1");
  EXPECT_EQ(r.attribute("/orbit", "scale"), "TT");
  EXPECT_EQ(r.attribute_number("/", layout::version_attribute), layout::version) << "every file says its layout";
  auto p = r.provenance();
  EXPECT_EQ(p.config_hash, prov.config_hash);
  EXPECT_EQ(p.stage, "test");
  EXPECT_FALSE(p.git_commit.empty());
  EXPECT_TRUE(io::is_complete_output(path, prov.config_hash));
  EXPECT_FALSE(io::is_complete_output(path, "other-hash"));
  auto slab = r.read_slab("/orbit/A/r_gcrf_m", {1, 1}, {1, 2});
  EXPECT_EQ(slab, (std::vector<double>{5, 6}));
}

// Guards the content checksum (issue 22): a finished file verifies; the same file with one
// value changed by 1 ulp, or one attribute changed, is refused by require_complete, naming the
// file and the mismatch, and is no complete output for the skip test.
TEST(Hdf5, ChangedContentIsRefused) {
  const auto dir = test::temp_dir("hdf5_content");
  const auto prov = io::make_provenance("test", "a: 1\n");
  const auto write = [&](const std::filesystem::path& path) {
    io::Writer w(path, prov);
    w.write("/x", std::vector<double>{1.0, 2.0, 3.0}, "m");
    w.write_strings("/names", {"C2_0", "S2_1"});
    w.attribute("/x", "scale", "TT");
    w.commit();
  };
  const auto value = dir / "value.h5", attribute = dir / "attribute.h5";
  write(value);
  write(attribute);
  EXPECT_NO_THROW(io::Reader(value).require_complete());
  EXPECT_TRUE(io::is_complete_output(value, prov.config_hash));
  {
    const hid_t file = H5Fopen(value.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    const hid_t ds = H5Dopen2(file, "/x", H5P_DEFAULT);
    const double changed[3] = {1.0, std::nextafter(2.0, 3.0), 3.0};
    ASSERT_GE(H5Dwrite(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, changed), 0);
    H5Dclose(ds), H5Fclose(file);
  }
  {
    const hid_t file = H5Fopen(attribute.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(H5Adelete_by_name(file, "/x", "scale", H5P_DEFAULT), 0);
    H5Fclose(file);
  }
  for (const auto& path : {value, attribute}) {
    try {
      io::Reader(path).require_complete();
      ADD_FAILURE() << path << ": a changed file was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(path.filename().string()), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("content checksum does not match"), std::string::npos) << e.what();
    }
    EXPECT_FALSE(io::is_complete_output(path, prov.config_hash)) << path;
  }
}

TEST(Hdf5, AbandonedWriterLeavesNothing) {
  auto dir = test::temp_dir("hdf5_abandon");
  auto path = dir / "out.h5";
  try {
    io::Writer w(path, io::make_provenance("test", ""));
    w.write("/x", std::vector<double>{1.0}, "m");
    throw std::runtime_error("stage failed");
  } catch (const std::runtime_error&) {
  }
  EXPECT_FALSE(std::filesystem::exists(path));
  EXPECT_FALSE(std::filesystem::exists(dir / "out.h5.tmp"));
}

TEST(Hdf5, ReaderErrorsNameTheFile) {
  auto dir = test::temp_dir("hdf5_err");
  try {
    io::Reader r(dir / "missing.h5");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("missing.h5"), std::string::npos);
  }
  auto path = dir / "a.h5";
  {
    io::Writer w(path, io::make_provenance("t", ""));
    w.commit();
  }
  io::Reader r(path);
  EXPECT_FALSE(r.has("/no/such"));
  EXPECT_THROW(r.read("/no/such"), InputError);
}

// Guards the layout declarations (io/layout.hpp): {sat} is filled, a per-satellite path is
// refused without a satellite, and every key is unique within its kind (the keys name the
// datasets for the Python tools: tools/layout.json). Reference: the declared paths.
TEST(Layout, PathsAndKeys) {
  EXPECT_EQ(layout::at(layout::orbit::height_m, "B"), "/satellites/B/height_m");
  EXPECT_EQ(layout::path(layout::orbit::t_tt_s), "/time/t_tt_s");
  EXPECT_THROW(layout::path(layout::orbit::height_m), PreconditionError);
  EXPECT_THROW(layout::at(layout::orbit::t_tt_s, "A"), PreconditionError);
  for (const auto& kind : layout::kinds()) {
    std::set<std::string> keys, paths;
    for (const auto* d : kind.datasets) {
      EXPECT_TRUE(keys.insert(d->key).second) << kind.name << ": dataset key " << d->key << " twice";
      EXPECT_TRUE(paths.insert(d->path).second) << kind.name << ": " << d->path << " twice";
      EXPECT_EQ(d->path[0], '/') << d->path;
    }
    keys.clear();
    for (const auto* a : kind.attributes) EXPECT_TRUE(keys.insert(a->key).second) << kind.name << ": attribute key " << a->key << " twice";
  }
}

// Guards reading string attributes written by other tools: h5py stores a fixed-length string
// null-padded (H5T_STR_NULLPAD) with no terminator when it fills its size, as the small gfr
// copies of tools/slim-gfr do; the reader must keep its last character (it once dropped it,
// and the copied identity no longer matched). The file is written with the HDF5 C API here.
TEST(Hdf5, NullPaddedStringAttributeReadsWhole) {
  const auto path = (test::temp_dir("nullpad") / "nullpad.h5").string();
  const std::string value = "0123456789abcdef";
  {
    const hid_t file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    const hid_t type = H5Tcopy(H5T_C_S1);
    H5Tset_size(type, value.size());
    H5Tset_strpad(type, H5T_STR_NULLPAD);
    const hid_t space = H5Screate(H5S_SCALAR);
    const hid_t attr = H5Acreate2(file, "config_sha256", type, space, H5P_DEFAULT, H5P_DEFAULT);
    ASSERT_GE(H5Awrite(attr, type, value.data()), 0);
    H5Aclose(attr), H5Sclose(space), H5Tclose(type), H5Fclose(file);
  }
  EXPECT_EQ(io::Reader(path).attribute("/", "config_sha256"), value);
}
