#pragma once
// An FTO source that an adversary who knows the method cannot predict: a keyed stream
// from libsodium. Allies who hold the key (and the run's seed) recompute every FTO
// exactly; without the key, past FTOs say nothing about the next.
//
// FTO k (0-based) of a run with seed s and key K (32 bytes):
//   seed_k = BLAKE2b-256, keyed with K, of the 27 bytes "protean.fto" || s || k
//            (s and k as 8-byte little-endian integers; crypto_generichash);
//   b      = 24 bytes of randombytes_buf_deterministic(seed_k), libsodium's ChaCha20
//            (IETF, nonce "LibsodiumDRG") keystream under the key seed_k;
//   w_i    = the little-endian 64-bit words b[8i .. 8i+7], i = 0, 1, 2;
//   t_s from u = (w_0 >> 11) 2^-53 and t_a from v = (w_1 >> 11) 2^-53 by eq. 5,
//   the side left when the top bit of w_2 is set.
// The default key (key_hex empty) is 32 zero bytes: public, so that studies reproduce.
// A deployment sets its own secret key.

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

#include <Eigen/Core>

#include "controllers/fto/fto_source.hpp"

namespace protean::controllers {

using FtoKey = std::array<unsigned char, 32>;

/// 64 hex digits to a key; empty text gives the public zero key; anything else: empty.
std::optional<FtoKey> parse_fto_key(std::string_view hex);

class KeyedSource final : public FtoSource {
 public:
  KeyedSource(const FtoKey& key, std::uint64_t seed, const Eigen::Vector2d& t_s_range_s,
              const Eigen::Vector2d& t_a_range_s);
  FtoTimes next() override;
  /// The 24 stream bytes of FTO `k`.
  std::array<unsigned char, 24> block(std::uint64_t k) const;

 private:
  FtoKey key_;
  std::uint64_t seed_;
  std::uint64_t k_ = 0;
  Eigen::Vector2d t_s_range_s_;
  Eigen::Vector2d t_a_range_s_;
};

}  // namespace protean::controllers
