// `graceloop spectrum FILE:/dataset -o asd.h5`: LPSD (default) or Welch ASD of any series in
// an HDF5 file (each column of a 2-D dataset separately). The sampling interval is the
// dataset's `sampling_s` attribute, else the file's, else --dt.
#include <cstdio>

#include "command.hpp"
#include "io/guard.hpp"
#include "io/hdf5.hpp"
#include "io/layout.hpp"
#include "spectra/lpsd.hpp"
#include "spectra/welch.hpp"

namespace {

using namespace graceloop;

struct Options {
  std::string input, output = "asd.h5", method = "lpsd";
  double dt = 0;
  long segment = 0, overlap = -1;
  spectra::LpsdOptions lpsd;
};

/// Most LPSD frequencies (each costs a pass over the series): 1e5, far above a log axis's
/// needs (docs/faults.md).
constexpr long max_frequencies = 100000;

/// The sampling interval [s] of series `name`: --dt, else its `sampling_s` attribute, else the
/// file's (as a noise series carries them: layout::noise::sampling_s).
double sampling_interval(const io::Reader& r, const std::string& name, double dt_option) {
  if (dt_option > 0) return dt_option;
  const std::string sampling = layout::noise::sampling_s.name;
  if (r.has_attribute(name, sampling)) return r.attribute_number(name, sampling);
  if (r.has_attribute("/", sampling)) return r.attribute_number("/", sampling);
  throw InputError({r.path().string(), 0, name}, "no " + sampling + " attribute on the dataset or file: give --dt");
}

/// The spectrum file (layout::spectrum): `spectra` one per column of the input, in units `u`.
void write_spectrum(io::Writer& w, const std::vector<spectra::Spectrum>& spectra, const std::string& u) {
  namespace S = layout::spectrum;
  const std::size_t nf = spectra[0].frequency_hz.size(), cols = spectra.size();
  std::vector<double> asd(nf * cols), psd(nf * cols);
  for (std::size_t c = 0; c < cols; ++c)
    for (std::size_t k = 0; k < nf; ++k) {
      psd[k * cols + c] = spectra[c].psd[k];
      asd[k * cols + c] = std::sqrt(spectra[c].psd[k]);
    }
  std::vector<hsize_t> dims = {nf};
  if (cols > 1) dims.push_back(cols);
  w.write(layout::path(S::frequency_hz), spectra[0].frequency_hz, S::frequency_hz.units, S::frequency_hz.description);
  w.write(layout::path(S::asd), asd, dims, u + "/sqrt(Hz)", S::asd.description);
  w.write(layout::path(S::psd), psd, dims, "(" + u + ")^2/Hz", S::psd.description);
  w.write_int(layout::path(S::segment_length), spectra[0].segment_length, {nf}, S::segment_length.units, S::segment_length.description);
  w.write_int(layout::path(S::averages), spectra[0].averages, {nf}, S::averages.units, S::averages.description);
  w.write(layout::path(S::enbw_hz), spectra[0].enbw_hz, S::enbw_hz.units, S::enbw_hz.description);
}

int run(const Options& o, const parallel::Comm& world) {
  const auto colon = o.input.rfind(':');
  if (colon == std::string::npos || colon + 1 >= o.input.size() || o.input[colon + 1] != '/')
    throw InputError({"command line", 0, "input"}, "expected FILE:/dataset, got '" + o.input + "'");
  const std::string file = o.input.substr(0, colon), name = o.input.substr(colon + 1);
  if (world.rank() != 0) return 0;
  const io::OutputClaim claim({{o.output}}, {file}, "-o", "graceloop spectrum -o " + o.output);
  if (o.method == "lpsd" && o.lpsd.frequencies > max_frequencies)
    throw InputError({"command line", 0, "--frequencies"}, std::to_string(o.lpsd.frequencies) + " frequencies; at most " +
                                                               std::to_string(max_frequencies) + " are accepted (docs/faults.md)");
  const io::Reader r(file);
  const layout::Attribute& complete = layout::every_file::complete;
  if (r.has_attribute(complete.object, complete.name)) r.require_complete();  // a graceloop output must be finished
  if (!r.has(name)) throw InputError({file, 0, name}, "no dataset " + name + " in the file");
  const io::Dataset d = r.read(name);
  const double dt = sampling_interval(r, name, o.dt);
  const std::size_t rows = d.rows(), cols = d.cols();
  if (rows < 8) throw InputError({file, 0, name}, "series has " + std::to_string(rows) + " samples, expected >= 8");
  if (o.method == "welch" && (o.segment < 2 || o.segment > static_cast<long>(rows) || o.overlap >= o.segment))
    throw InputError({"command line", 0, "--segment"}, "Welch needs 2 <= --segment <= " + std::to_string(rows) +
                                                       " and --overlap < --segment");
  if (o.method == "lpsd" && o.lpsd.frequencies < 2)
    throw InputError({"command line", 0, "--frequencies"}, "frequency axis is empty: need >= 2 frequencies");

  std::vector<spectra::Spectrum> spectra_out;
  for (std::size_t c = 0; c < cols; ++c) {
    std::vector<double> x(rows);
    for (std::size_t i = 0; i < rows; ++i) x[i] = d.values[i * cols + c];
    spectra_out.push_back(o.method == "welch" ? spectra::welch(x, dt, {o.segment, o.overlap})
                                              : spectra::lpsd(x, dt, o.lpsd));
  }
  const std::size_t nf = spectra_out[0].frequency_hz.size();
  namespace S = layout::spectrum;
  io::Writer w(o.output, io::make_provenance("spectrum", "input: " + o.input + "\nmethod: " + o.method + "\n"));
  write_spectrum(w, spectra_out, d.units.empty() ? "1" : d.units);
  w.attribute(S::method.object, S::method.name, o.method);
  w.attribute(S::input.object, S::input.name, o.input);
  w.attribute(S::sampling_s.object, S::sampling_s.name, dt);
  w.commit();
  std::printf("wrote %s: %s of %s, %zu frequencies x %zu columns\n", o.output.c_str(), o.method.c_str(), o.input.c_str(),
              nf, cols);
  return 0;
}

app::Registration reg("spectrum", "LPSD or Welch amplitude spectral density of a series in an HDF5 file",
                      [](CLI::App& cmd) -> app::Action {
  auto o = std::make_shared<Options>();
  cmd.add_option("input", o->input, "FILE:/dataset (1-D, or 2-D with a column per series)")->required();
  cmd.add_option("-o,--output", o->output, "Output HDF5");
  cmd.add_option("--method", o->method, "lpsd or welch")->check(CLI::IsMember({"lpsd", "welch"}));
  cmd.add_option("--dt", o->dt, "Sampling interval [s] when the file has no sampling_s attribute");
  cmd.add_option("--segment", o->segment, "Welch: samples per segment");
  cmd.add_option("--overlap", o->overlap, "Welch: overlapping samples (default half a segment)");
  cmd.add_option("--f-min", o->lpsd.f_min_hz, "LPSD: lowest frequency [Hz] (default 4/T)");
  cmd.add_option("--f-max", o->lpsd.f_max_hz, "LPSD: highest frequency [Hz] (default Nyquist)");
  cmd.add_option("--frequencies", o->lpsd.frequencies, "LPSD: number of frequencies J");
  cmd.add_option("--averages", o->lpsd.averages, "LPSD: desired number of averages K_des");
  return [o](const parallel::Comm& world) { return run(*o, world); };
});

}  // namespace
