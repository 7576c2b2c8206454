// SHA-256 (see the header). The round constants and the initial hash value are, as
// FIPS 180-4 §4.2.2 and §5.3.3 define them, the first 32 bits of the fractional parts of
// the cube roots of the first 64 primes and of the square roots of the first 8 primes;
// they are computed here from that definition (double precision carries 53 bits, the
// roots need 3 + 32) and the standard test vectors check them (tests/fem/io/sha256_test.cpp).
#include "fem/io/sha256.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <vector>

#include "fem/core/check.hpp"

namespace valveplan::fem {
namespace {

struct Constants {
  std::array<std::uint32_t, 64> round{};
  std::array<std::uint32_t, 8> initial{};
};

// The first 32 bits of the fractional part of x (x > 0).
std::uint32_t fraction_bits(double x) {
  return static_cast<std::uint32_t>(std::ldexp(x - std::floor(x), 32));
}

Constants make_constants() {
  Constants constants;
  int count = 0;
  for (int candidate = 2; count < 64; ++candidate) {
    bool prime = true;
    for (int d = 2; d * d <= candidate; ++d) prime = prime && candidate % d != 0;
    if (!prime) continue;
    if (count < 8) constants.initial[count] = fraction_bits(std::sqrt(candidate));
    constants.round[count] = fraction_bits(std::cbrt(candidate));
    ++count;
  }
  return constants;
}

const Constants& constants() {
  static const Constants table = make_constants();  // immutable once built
  return table;
}

std::uint32_t rotate_right(std::uint32_t x, int n) { return (x >> n) | (x << (32 - n)); }

// One 64-byte block into the state.
void compress(const unsigned char* block, std::array<std::uint32_t, 8>* state) {
  const auto& k = constants().round;
  std::array<std::uint32_t, 64> w{};
  for (int t = 0; t < 16; ++t)
    w[t] = (std::uint32_t{block[4 * t]} << 24) | (std::uint32_t{block[4 * t + 1]} << 16) |
           (std::uint32_t{block[4 * t + 2]} << 8) | std::uint32_t{block[4 * t + 3]};
  for (int t = 16; t < 64; ++t) {
    const std::uint32_t s0 =
        rotate_right(w[t - 15], 7) ^ rotate_right(w[t - 15], 18) ^ (w[t - 15] >> 3);
    const std::uint32_t s1 =
        rotate_right(w[t - 2], 17) ^ rotate_right(w[t - 2], 19) ^ (w[t - 2] >> 10);
    w[t] = w[t - 16] + s0 + w[t - 7] + s1;
  }
  std::array<std::uint32_t, 8> v = *state;  // a b c d e f g h
  for (int t = 0; t < 64; ++t) {
    const std::uint32_t sum1 =
        rotate_right(v[4], 6) ^ rotate_right(v[4], 11) ^ rotate_right(v[4], 25);
    const std::uint32_t choose = (v[4] & v[5]) ^ (~v[4] & v[6]);
    const std::uint32_t t1 = v[7] + sum1 + choose + k[t] + w[t];
    const std::uint32_t sum0 =
        rotate_right(v[0], 2) ^ rotate_right(v[0], 13) ^ rotate_right(v[0], 22);
    const std::uint32_t majority = (v[0] & v[1]) ^ (v[0] & v[2]) ^ (v[1] & v[2]);
    const std::uint32_t t2 = sum0 + majority;
    v = {t1 + t2, v[0], v[1], v[2], v[3] + t1, v[4], v[5], v[6]};
  }
  for (int i = 0; i < 8; ++i) (*state)[i] += v[i];
}

}  // namespace

std::string sha256_hex(std::string_view data) {
  std::array<std::uint32_t, 8> state = constants().initial;
  const std::size_t full = data.size() / 64;
  const auto* bytes = reinterpret_cast<const unsigned char*>(data.data());
  for (std::size_t b = 0; b < full; ++b) compress(bytes + 64 * b, &state);
  // Padding: 0x80, zeros, and the message length in bits as a big-endian 64-bit number.
  std::vector<unsigned char> tail(bytes + 64 * full, bytes + data.size());
  tail.push_back(0x80);
  while (tail.size() % 64 != 56) tail.push_back(0);
  const std::uint64_t bits = static_cast<std::uint64_t>(data.size()) * 8;
  for (int shift = 56; shift >= 0; shift -= 8)
    tail.push_back(static_cast<unsigned char>(bits >> shift));
  for (std::size_t b = 0; b < tail.size(); b += 64) compress(tail.data() + b, &state);
  static constexpr char digits[] = "0123456789abcdef";
  std::string hex;
  for (const std::uint32_t word : state)
    for (int shift = 28; shift >= 0; shift -= 4) hex.push_back(digits[(word >> shift) & 0xF]);
  return hex;
}

std::string file_sha256(const std::filesystem::path& file) {
  std::ifstream input(file, std::ios::binary);
  if (!input) throw InputError(file.string(), 0, "cannot open the file to fingerprint it");
  const std::string bytes{std::istreambuf_iterator<char>(input), std::istreambuf_iterator<char>()};
  if (input.bad()) throw InputError(file.string(), 0, "read error");
  return sha256_hex(bytes);
}

}  // namespace valveplan::fem
