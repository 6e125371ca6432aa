// The recovered field of a gfr file as an ICGEM 2.0 .gfc text (`graceloop export gfc`,
// docs/gfr.md "Input and output files"): provenance comments, the header (the reference
// field's GM, radius and tide system; errors formal when the file has them) and one gfc line
// per coefficient.
#pragma once

#include <string>

#include "io/hdf5.hpp"

namespace graceloop::gfr {

/// The .gfc text of the complete gfr file `r`, with `model_name` as its modelname.
std::string gfc_text(const io::Reader& r, const std::string& model_name);

}  // namespace graceloop::gfr
