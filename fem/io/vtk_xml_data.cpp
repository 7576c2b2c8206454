// Binary blocks of VTK XML files (see the header).
#include "fem/io/vtk_xml_data.hpp"

#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "fem/core/check.hpp"

namespace valveplan::fem {
namespace {

[[noreturn]] void fail(const VtkDataContext& where, const std::string& message) {
  throw InputError(where.file, where.line, where.what + ": " + message);
}

int base64_value(char c) {
  if (c >= 'A' && c <= 'Z') return c - 'A';
  if (c >= 'a' && c <= 'z') return c - 'a' + 26;
  if (c >= '0' && c <= '9') return c - '0' + 52;
  if (c == '+') return 62;
  if (c == '/') return 63;
  return -1;
}

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }

std::string without_blanks(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text)
    if (!is_blank(c)) out.push_back(c);
  return out;
}

std::size_t encoded_length(std::size_t bytes) { return 4 * ((bytes + 2) / 3); }

/// Decodes the `bytes` bytes of the base64 stream starting at chars[start] (no blanks).
std::string take_base64(const std::string& chars, std::size_t start, std::size_t bytes,
                        const VtkDataContext& where) {
  const std::size_t length = encoded_length(bytes);
  if (start + length > chars.size())
    fail(where, "base64 data ends early (" + std::to_string(bytes) + " bytes expected)");
  std::string decoded = decode_base64(std::string_view(chars).substr(start, length), where);
  if (decoded.size() < bytes)
    fail(where, "base64 data ends early (" + std::to_string(bytes) + " bytes expected)");
  decoded.resize(bytes);
  return decoded;
}

std::uint64_t header_word(const std::string& bytes, std::size_t index,
                          const VtkBinaryLayout& layout) {
  const std::size_t size = layout.header_64 ? 8 : 4;
  std::uint64_t value = 0;
  for (std::size_t b = 0; b < size; ++b) {
    const std::size_t at = layout.big_endian ? index * size + b : index * size + (size - 1 - b);
    value = (value << 8) | static_cast<unsigned char>(bytes[at]);
  }
  return value;
}

std::size_t header_size(const VtkBinaryLayout& layout) { return layout.header_64 ? 8 : 4; }

/// Sanity bound on a size read from a header (corrupt files must not allocate terabytes).
void check_size(std::uint64_t size, const VtkDataContext& where) {
  if (size > (std::uint64_t{1} << 34))
    fail(where, "corrupt size header (" + std::to_string(size) + " bytes)");
}

struct CompressionHeader {
  std::uint64_t block_size = 0;
  std::uint64_t last_block_size = 0;
  std::vector<std::uint64_t> compressed_sizes;
  std::uint64_t total_compressed() const {
    std::uint64_t total = 0;
    for (std::uint64_t s : compressed_sizes) total += s;
    return total;
  }
};

CompressionHeader parse_compression_header(const std::string& bytes, const VtkBinaryLayout& layout,
                                           const VtkDataContext& where) {
  CompressionHeader header;
  const std::uint64_t blocks = header_word(bytes, 0, layout);
  header.block_size = header_word(bytes, 1, layout);
  header.last_block_size = header_word(bytes, 2, layout);
  check_size(header.block_size, where);
  for (std::uint64_t b = 0; b < blocks; ++b) {
    header.compressed_sizes.push_back(header_word(bytes, 3 + b, layout));
    check_size(header.compressed_sizes.back(), where);
  }
  return header;
}

std::string inflate_blocks(const std::string& compressed, const CompressionHeader& header,
                           const VtkDataContext& where) {
  std::string out;
  std::size_t at = 0;
  const std::size_t blocks = header.compressed_sizes.size();
  for (std::size_t b = 0; b < blocks; ++b) {
    const std::uint64_t expected =
        b + 1 == blocks && header.last_block_size != 0 ? header.last_block_size : header.block_size;
    const std::uint64_t size = header.compressed_sizes[b];
    if (at + size > compressed.size()) fail(where, "compressed data ends early");
    std::string block(static_cast<std::size_t>(expected), '\0');
    uLongf length = static_cast<uLongf>(expected);
    const int status = uncompress(reinterpret_cast<Bytef*>(block.data()), &length,
                                  reinterpret_cast<const Bytef*>(compressed.data() + at),
                                  static_cast<uLong>(size));
    if (status != Z_OK || length != expected)
      fail(where, "zlib block " + std::to_string(b + 1) + " of " + std::to_string(blocks) +
                      " does not decompress to " + std::to_string(expected) + " bytes");
    out += block;
    at += static_cast<std::size_t>(size);
  }
  return out;
}

}  // namespace

std::string decode_base64(std::string_view text, const VtkDataContext& where) {
  std::string out;
  out.reserve(text.size() / 4 * 3);
  std::uint32_t bits = 0;
  int count = 0;
  int padding = 0;
  for (char c : text) {
    if (is_blank(c)) continue;
    if (c == '=') {
      if (count < 2) fail(where, "misplaced '=' in base64 data");
      ++padding;
      bits <<= 6;
    } else {
      const int value = base64_value(c);
      if (value < 0) fail(where, std::string("invalid base64 character '") + c + "'");
      if (padding > 0) fail(where, "base64 data continues inside a padded quantum");
      bits = (bits << 6) | static_cast<std::uint32_t>(value);
    }
    if (++count == 4) {
      // "xx==" carries one byte, "xxx=" two. Padding ends the quantum, not the text: VTK
      // writes a compressed block's header and data as two streams.
      out.push_back(static_cast<char>((bits >> 16) & 0xff));
      if (padding < 2) out.push_back(static_cast<char>((bits >> 8) & 0xff));
      if (padding < 1) out.push_back(static_cast<char>(bits & 0xff));
      bits = 0;
      count = 0;
      padding = 0;
    }
  }
  if (count != 0) fail(where, "truncated base64 data");
  return out;
}

std::string decode_inline_block(std::string_view base64_text, const VtkBinaryLayout& layout,
                                const VtkDataContext& where) {
  const std::string chars = without_blanks(base64_text);
  const std::size_t word = header_size(layout);
  if (!layout.zlib) {
    const std::string first = take_base64(chars, 0, word, where);
    const std::uint64_t size = header_word(first, 0, layout);
    check_size(size, where);
    return take_base64(chars, 0, word + static_cast<std::size_t>(size), where).substr(word);
  }
  const std::uint64_t blocks = header_word(take_base64(chars, 0, word, where), 0, layout);
  check_size(blocks, where);
  const std::size_t header_bytes = static_cast<std::size_t>(3 + blocks) * word;
  const CompressionHeader header =
      parse_compression_header(take_base64(chars, 0, header_bytes, where), layout, where);
  const std::string compressed =
      take_base64(chars, encoded_length(header_bytes),
                  static_cast<std::size_t>(header.total_compressed()), where);
  return inflate_blocks(compressed, header, where);
}

std::string decode_appended_block(const std::string& appended, bool base64, long long offset,
                                  const VtkBinaryLayout& layout, const VtkDataContext& where) {
  if (offset < 0 || static_cast<std::size_t>(offset) >= appended.size())
    fail(where, "offset " + std::to_string(offset) + " is outside the appended data (" +
                    std::to_string(appended.size()) + " bytes)");
  const std::size_t start = static_cast<std::size_t>(offset);
  if (base64) return decode_inline_block(std::string_view(appended).substr(start), layout, where);
  const std::size_t word = header_size(layout);
  auto bytes_at = [&](std::size_t at, std::uint64_t count) {
    if (at + count > appended.size()) fail(where, "appended data ends early");
    return appended.substr(at, static_cast<std::size_t>(count));
  };
  if (!layout.zlib) {
    const std::uint64_t size = header_word(bytes_at(start, word), 0, layout);
    check_size(size, where);
    return bytes_at(start + word, size);
  }
  const std::uint64_t blocks = header_word(bytes_at(start, word), 0, layout);
  check_size(blocks, where);
  const std::size_t header_bytes = static_cast<std::size_t>(3 + blocks) * word;
  const CompressionHeader header =
      parse_compression_header(bytes_at(start, header_bytes), layout, where);
  return inflate_blocks(bytes_at(start + header_bytes, header.total_compressed()), header, where);
}

std::size_t vtk_type_size(std::string_view type) {
  if (type == "Int8" || type == "UInt8") return 1;
  if (type == "Int16" || type == "UInt16") return 2;
  if (type == "Int32" || type == "UInt32" || type == "Float32") return 4;
  if (type == "Int64" || type == "UInt64" || type == "Float64") return 8;
  return 0;
}

bool is_vtk_integer_type(std::string_view type) {
  return vtk_type_size(type) > 0 && !is_vtk_real_type(type);
}

bool is_vtk_real_type(std::string_view type) { return type == "Float32" || type == "Float64"; }

std::vector<double> convert_vtk_values(const std::string& bytes, std::string_view type,
                                       const VtkBinaryLayout& layout, const VtkDataContext& where) {
  const std::size_t size = vtk_type_size(type);
  VP_CHECK(size > 0, "unknown VTK type");
  if (bytes.size() % size != 0)
    fail(where, std::to_string(bytes.size()) + " bytes is not a whole number of " +
                    std::string(type) + " values");
  std::vector<double> values(bytes.size() / size);
  unsigned char raw[8];
  for (std::size_t k = 0; k < values.size(); ++k) {
    std::memcpy(raw, bytes.data() + k * size, size);
    if (layout.big_endian) std::reverse(raw, raw + size);  // the machine is little-endian
    double value = 0.0;
    if (type == "Int8")
      value = static_cast<std::int8_t>(raw[0]);
    else if (type == "UInt8")
      value = raw[0];
    else if (type == "Int16") {
      std::int16_t v;
      std::memcpy(&v, raw, 2);
      value = v;
    } else if (type == "UInt16") {
      std::uint16_t v;
      std::memcpy(&v, raw, 2);
      value = v;
    } else if (type == "Int32") {
      std::int32_t v;
      std::memcpy(&v, raw, 4);
      value = v;
    } else if (type == "UInt32") {
      std::uint32_t v;
      std::memcpy(&v, raw, 4);
      value = v;
    } else if (type == "Int64") {
      std::int64_t v;
      std::memcpy(&v, raw, 8);
      value = static_cast<double>(v);
    } else if (type == "UInt64") {
      std::uint64_t v;
      std::memcpy(&v, raw, 8);
      value = static_cast<double>(v);
    } else if (type == "Float32") {
      float v;
      std::memcpy(&v, raw, 4);
      value = v;
    } else {
      std::memcpy(&value, raw, 8);
    }
    if (!std::isfinite(value)) fail(where, "value " + std::to_string(k + 1) + " is not finite");
    values[k] = value;
  }
  return values;
}

}  // namespace valveplan::fem
