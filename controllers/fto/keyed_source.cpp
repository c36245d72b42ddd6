#include "controllers/fto/keyed_source.hpp"

#include <sodium.h>

#include <cmath>
#include <stdexcept>

namespace protean::controllers {

namespace {

void init_sodium() {
  static const int status = sodium_init();  // thread-safe once; 1 when already initialised
  if (status < 0) throw std::runtime_error("libsodium could not be initialised");
}

void put_le64(unsigned char* out, std::uint64_t v) {
  for (int i = 0; i < 8; ++i) out[i] = static_cast<unsigned char>(v >> (8 * i));
}

std::uint64_t get_le64(const unsigned char* in) {
  std::uint64_t v = 0;
  for (int i = 7; i >= 0; --i) v = (v << 8) | in[i];
  return v;
}

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

}  // namespace

std::optional<FtoKey> parse_fto_key(std::string_view hex) {
  FtoKey key{};
  if (hex.empty()) return key;
  if (hex.size() != 2 * key.size()) return std::nullopt;
  for (std::size_t i = 0; i < key.size(); ++i) {
    const int hi = hex_digit(hex[2 * i]);
    const int lo = hex_digit(hex[2 * i + 1]);
    if (hi < 0 || lo < 0) return std::nullopt;
    key[i] = static_cast<unsigned char>(16 * hi + lo);
  }
  return key;
}

KeyedSource::KeyedSource(const FtoKey& key, std::uint64_t seed, const Eigen::Vector2d& t_s_range_s,
                         const Eigen::Vector2d& t_a_range_s)
    : key_(key), seed_(seed), t_s_range_s_(t_s_range_s), t_a_range_s_(t_a_range_s) {
  init_sodium();
}

std::array<unsigned char, 24> KeyedSource::block(std::uint64_t k) const {
  static_assert(randombytes_SEEDBYTES == 32 && crypto_generichash_KEYBYTES_MAX >= 32);
  unsigned char message[27] = {'p', 'r', 'o', 't', 'e', 'a', 'n', '.', 'f', 't', 'o'};
  put_le64(message + 11, seed_);
  put_le64(message + 19, k);
  unsigned char stream_seed[randombytes_SEEDBYTES];
  crypto_generichash(stream_seed, sizeof stream_seed, message, sizeof message, key_.data(), key_.size());
  std::array<unsigned char, 24> bytes{};
  randombytes_buf_deterministic(bytes.data(), bytes.size(), stream_seed);
  return bytes;
}

FtoTimes KeyedSource::next() {
  const auto b = block(k_++);
  const double u = std::ldexp(static_cast<double>(get_le64(b.data()) >> 11), -53);
  const double v = std::ldexp(static_cast<double>(get_le64(b.data() + 8) >> 11), -53);
  const DodgeSide side = (get_le64(b.data() + 16) >> 63) != 0 ? DodgeSide::left : DodgeSide::right;
  return {scale_unit(u, t_s_range_s_), scale_unit(v, t_a_range_s_), side};
}

}  // namespace protean::controllers
