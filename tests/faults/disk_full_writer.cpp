// disk_full_writer DIR MODE: writes with io::Writer into DIR (the fault tests mount a small,
// full tmpfs there) and passes (exit 0) when every rank's write fails with an Error that
// names the file and says the disk is full (modes bad-slab: names the bad slab's dataset and
// rank), and the program then ends through MPI_Finalize without a crash or a hang.
//   serial         a serial file, one 8 MB dataset (issue 16: a segfault in MPI_Finalize)
//   parallel       a parallel file, every rank writes its half of an 8 MB dataset by slabs
//   parallel-whole a parallel file: rank 0 writes an 8 MB dataset whole (an independent
//                  write: only rank 0 meets the full disk), then every rank writes slabs (a
//                  collective write) as the noise stage does (issue 22: rank 0 waited in the
//                  close, rank 1 in the collective write, both at 97 % CPU)
//   bad-slab       a parallel file in which rank 1's slab lies outside the dataset: every
//                  rank must get rank 1's error before the collective write (HDF5 1.10's
//                  collective write took such a slab without an error); needs no full disk
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "io/hdf5.hpp"
#include "parallel/mpi.hpp"

using namespace graceloop;

int main(int argc, char** argv) {
  parallel::Environment env(argc, argv);
  const auto world = parallel::Comm::world();
  if (argc < 3) {
    std::fprintf(stderr, "usage: disk_full_writer DIR serial|parallel|parallel-whole|bad-slab\n");
    return 2;
  }
  const std::string mode = argv[2];
  const bool parallel = mode != "serial";
  const std::filesystem::path file = std::filesystem::path(argv[1]) /
                                     (parallel ? "full-shared.h5" : "full-" + std::to_string(world.rank()) + ".h5");
  std::string expected = mode == "bad-slab" ? "outside dataset '/big'" : "disk";
  if (mode == "bad-slab" && world.size() > 1) expected = "rank 1: ";
  int status = 1;
  try {
    const io::Provenance p = io::make_provenance("test", "disk full\n");
    const hsize_t n = 1 << 20;  // 8 MB of doubles
    std::vector<double> values(n, 1.0);
    if (parallel) {
      io::Writer w(file, p, world);
      if (mode == "parallel-whole") w.write("/whole", values, "1");
      w.create("/big", {n}, "1");
      const hsize_t half = n / static_cast<hsize_t>(world.size());
      const hsize_t first = half * static_cast<hsize_t>(world.rank()) + (mode == "bad-slab" && world.rank() == 1 ? n : 0);
      w.write_slab("/big", {first}, {half}, values.data());
      w.commit();
    } else {
      io::Writer w(file, p);
      w.write("/big", values, "1");
      w.commit();
    }
    std::fprintf(stderr, "rank %d: the write succeeded: the disk was not full\n", world.rank());
  } catch (const Error& e) {
    const std::string what = e.what();
    std::fprintf(stderr, "rank %d: %s\n", world.rank(), what.c_str());
    const std::string name = file.filename().string();
    if (what.find(expected) != std::string::npos && what.find(name) != std::string::npos) status = 0;
    else std::fprintf(stderr, "rank %d: the message does not name %s and '%s'\n", world.rank(), name.c_str(), expected.c_str());
  }
  world.barrier();
  return status;
}
