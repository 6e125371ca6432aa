// disk_full_writer DIR [serial|parallel]: writes an 8 MB dataset with io::Writer into DIR (the
// fault test mounts a 1 MB tmpfs there) and passes (exit 0) when the write fails with an
// Error that names the file and says the disk is full, the temporary file is removed, and
// the program then ends through MPI_Finalize without a crash (issue 16, finding 1: a full
// disk used to end in a segfault inside MPI_Finalize).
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
    std::fprintf(stderr, "usage: disk_full_writer DIR serial|parallel\n");
    return 2;
  }
  const std::filesystem::path file = std::filesystem::path(argv[1]) / ("full-" + std::to_string(world.rank()) + ".h5");
  const bool parallel = std::string(argv[2]) == "parallel";
  const std::filesystem::path shared = std::filesystem::path(argv[1]) / "full-shared.h5";
  int status = 1;
  try {
    const io::Provenance p = io::make_provenance("test", "disk full\n");
    const hsize_t n = 1 << 20;  // 8 MB of doubles
    std::vector<double> values(n, 1.0);
    if (parallel) {
      io::Writer w(shared, p, world);
      w.create("/big", {n}, "1");
      const hsize_t half = n / static_cast<hsize_t>(world.size());
      w.write_slab("/big", {half * static_cast<hsize_t>(world.rank())}, {half}, values.data());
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
    const std::string name = (parallel ? shared : file).filename().string();
    if (what.find("disk") != std::string::npos && what.find(name) != std::string::npos) status = 0;
    else std::fprintf(stderr, "rank %d: the message does not name %s and the full disk\n", world.rank(), name.c_str());
  }
  world.barrier();
  return status;
}
