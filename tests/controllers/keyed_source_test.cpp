#include "controllers/fto/keyed_source.hpp"

#include <cstdio>
#include <string>

#include <catch2/catch.hpp>

using namespace protean::controllers;

namespace {
std::string hex_of(const std::array<unsigned char, 24>& bytes) {
  std::string out;
  char digits[3];
  for (const unsigned char b : bytes) {
    std::snprintf(digits, sizeof digits, "%02x", b);
    out += digits;
  }
  return out;
}
}  // namespace

TEST_CASE("the keyed source's stream matches an independent implementation of its definition",
          "[controllers][fto][keyed]") {
  // Known answers computed outside libsodium, from keyed_source.hpp's definition, with
  // Python's hashlib.blake2b and the cryptography package's ChaCha20:
  //   s = blake2b(b"protean.fto" + struct.pack("<QQ", seed, k), digest_size=32, key=key)
  //   b = ChaCha20(s, nonce=b"\0\0\0\0" + b"LibsodiumDRG").encrypt(bytes(24))
  const FtoKey zero{};
  const KeyedSource a(zero, 1, {2.0, 20.0}, {0.3, 2.5});
  CHECK(hex_of(a.block(0)) == "42fede037af921d59ee10e386cdf93b7a7882b11b1ba52c0");
  CHECK(hex_of(a.block(1)) == "9bbcb142a2d012a37751b13291f06bf106350b8e77917cea");
  FtoKey counting{};
  for (std::size_t i = 0; i < counting.size(); ++i) counting[i] = static_cast<unsigned char>(i);
  KeyedSource b(counting, 7, {2.0, 20.0}, {0.3, 2.5});
  CHECK(hex_of(b.block(2)) == "d0667106d577862261b6cbe282d3d2d0e453c69727623a02");
  // ...and the times and sides they give (eq. 5 on the top 53 bits of each word).
  const double t_s[] = {13.75237146188709, 18.710116486874426, 4.427557765146022};
  const double t_a[] = {0.7609531933045781, 1.7913681734728961, 2.0945772960663365};
  const DodgeSide side[] = {DodgeSide::left, DodgeSide::right, DodgeSide::right};
  for (int k = 0; k < 3; ++k) {
    const FtoTimes t = b.next();
    CHECK(t.t_s == t_s[k]);
    CHECK(t.t_a == t_a[k]);
    CHECK(t.side == side[k]);
  }
}

TEST_CASE("the keyed source's key is 64 hex digits or empty (the public zero key)", "[controllers][fto][keyed]") {
  CHECK(parse_fto_key("") == FtoKey{});
  const auto key = parse_fto_key("000102030405060708090a0b0c0d0e0f101112131415161718191A1B1C1D1E1F");
  REQUIRE(key);
  CHECK((*key)[31] == 0x1f);
  CHECK_FALSE(parse_fto_key("00"));
  CHECK_FALSE(parse_fto_key(std::string(63, '0') + "g"));
}

TEST_CASE("a different key or seed gives an unrelated stream", "[controllers][fto][keyed]") {
  FtoKey one{};
  one[0] = 1;
  const KeyedSource a(FtoKey{}, 1, {2.0, 20.0}, {0.3, 2.5});
  const KeyedSource b(one, 1, {2.0, 20.0}, {0.3, 2.5});
  const KeyedSource c(FtoKey{}, 2, {2.0, 20.0}, {0.3, 2.5});
  CHECK(a.block(0) != b.block(0));
  CHECK(a.block(0) != c.block(0));
  CHECK(a.block(0) != a.block(1));
}
