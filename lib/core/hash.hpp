// Content hashes (SHA-256 via OpenSSL): identify a resolved config, and so a stage's output,
// and check that a file's content is what was written (io/content.hpp).
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

struct evp_md_ctx_st;

namespace graceloop {

/// Lower-case hex SHA-256 of the bytes.
std::string sha256_hex(std::string_view bytes);

/// SHA-256 of bytes given piece by piece.
class Sha256 {
 public:
  Sha256();
  ~Sha256();
  Sha256(const Sha256&) = delete;
  Sha256& operator=(const Sha256&) = delete;
  void update(const void* data, std::size_t size);
  void update(std::string_view bytes) { update(bytes.data(), bytes.size()); }
  /// Lower-case hex digest of everything given so far; ends the hash (no update after it).
  std::string hex();

 private:
  evp_md_ctx_st* ctx_;
};

}  // namespace graceloop
