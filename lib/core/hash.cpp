#include "core/hash.hpp"

#include <openssl/evp.h>

#include <array>
#include <cstdio>

#include "core/error.hpp"

namespace graceloop {

Sha256::Sha256() : ctx_(EVP_MD_CTX_new()) {
  GRACELOOP_REQUIRE(ctx_ && EVP_DigestInit_ex(ctx_, EVP_sha256(), nullptr) == 1, "OpenSSL EVP_DigestInit_ex(sha256) failed");
}

Sha256::~Sha256() { EVP_MD_CTX_free(ctx_); }

void Sha256::update(const void* data, std::size_t size) {
  GRACELOOP_REQUIRE(EVP_DigestUpdate(ctx_, data, size) == 1, "OpenSSL EVP_DigestUpdate failed");
}

std::string Sha256::hex() {
  std::array<unsigned char, EVP_MAX_MD_SIZE> md{};
  unsigned int len = 0;
  GRACELOOP_REQUIRE(EVP_DigestFinal_ex(ctx_, md.data(), &len) == 1, "OpenSSL EVP_DigestFinal_ex failed");
  std::string out;
  char buf[3];
  for (unsigned i = 0; i < len; ++i) {
    std::snprintf(buf, sizeof buf, "%02x", md[i]);
    out += buf;
  }
  return out;
}

std::string sha256_hex(std::string_view bytes) {
  Sha256 h;
  h.update(bytes);
  return h.hex();
}

}  // namespace graceloop
