// A stage's job: what the stage is to compute (its settings and models, read and checked) and
// the text that identifies its output. The text is the resolved settings (every key with its
// default) followed by the identities of the stage's inputs; its SHA-256 is the output's
// config_hash, so an output of the same job is found complete and reused
// (io::is_complete_output), and the output's provenance records the text itself. Every stage
// that writes a file states its job this way: campaign::LutJob (a shape's force table),
// sensors::NoiseJob (the noise series), stages::GfrJob (the recovery).
#pragma once

#include <string>

#include "core/hash.hpp"

namespace graceloop {

template <class Spec>
struct Job {
  Spec spec;             ///< what the stage computes
  std::string resolved;  ///< resolved settings and input identities
  /// The output's identity: SHA-256 of `resolved` (hex).
  std::string identity() const { return sha256_hex(resolved); }
};

}  // namespace graceloop
