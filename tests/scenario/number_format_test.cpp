#include "sim/text/number_format.hpp"

#include <cmath>
#include <cstring>
#include <random>

#include <catch2/catch.hpp>

using namespace protean::sim;

TEST_CASE("format_number writes the shortest text that reads back exactly", "[scenario]") {
  CHECK(format_number(0.25) == "0.25");
  CHECK(format_number(0.1) == "0.1");
  CHECK(format_number(240.0) == "240");
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> uniform(-1e6, 1e6);
  for (int i = 0; i < 10000; ++i) {
    const double value = uniform(rng) * std::pow(10.0, static_cast<int>(rng() % 20) - 10);
    const auto back = parse_number(format_number(value));
    REQUIRE(back.has_value());
    REQUIRE(std::memcmp(&*back, &value, sizeof value) == 0);
  }
}

TEST_CASE("parse_number accepts numbers and YAML's special spellings only", "[scenario]") {
  CHECK(parse_number("1e-3") == 1e-3);
  CHECK(parse_number("+2.5") == 2.5);
  CHECK(std::isnan(*parse_number(".nan")));
  CHECK(std::isinf(*parse_number("-.inf")));
  CHECK_FALSE(parse_number("abc"));
  CHECK_FALSE(parse_number("1.5m"));
  CHECK_FALSE(parse_number(""));
  CHECK_FALSE(parse_number("0x10"));
}

TEST_CASE("parse_integer rejects fractions and trailing text", "[scenario]") {
  CHECK(parse_integer("240") == 240);
  CHECK(parse_integer("-3") == -3);
  CHECK_FALSE(parse_integer("72.5"));
  CHECK_FALSE(parse_integer("1e3"));
  CHECK_FALSE(parse_integer("99999999999999999999"));
}
