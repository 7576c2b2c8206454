// Decoding of the binary data blocks of VTK XML files (the part of the format that is not
// XML): base64, the UInt32/UInt64 size headers, zlib-compressed blocks, byte order, and
// the conversion of typed values to doubles. Used by the .vtp reader.
//
// Layout (VTK's vtkXMLWriter): an uncompressed block is [byte count][data]; a compressed
// block is [block count b][uncompressed block size][uncompressed size of the last block]
// [compressed size of each block, b entries][the b compressed blocks], every header word
// of the file's header_type. Inline (format="binary") blocks are base64; when compressed,
// the header and the data are two base64 streams one after the other. Appended blocks
// start at their `offset` into <AppendedData>, raw or base64 by its encoding.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace valveplan::fem {

/// How the file stores binary blocks (attributes of <VTKFile>).
struct VtkBinaryLayout {
  bool header_64 = false;   ///< header_type="UInt64" (else UInt32)
  bool big_endian = false;  ///< byte_order="BigEndian"
  bool zlib = false;        ///< compressor="vtkZLibDataCompressor"
};

/// Where messages point: the file, the line of the <DataArray> and what it holds.
struct VtkDataContext {
  std::string file;
  int line = 0;
  std::string what;  ///< e.g. "data array 'Points'"
};

/// Bytes of a base64 text; blanks are skipped, '=' padding ends a quantum. Throws
/// InputError naming the context for any other character or a truncated quantum.
std::string decode_base64(std::string_view text, const VtkDataContext& where);

/// The uncompressed data bytes of an inline (format="binary") block.
std::string decode_inline_block(std::string_view base64_text, const VtkBinaryLayout& layout,
                                const VtkDataContext& where);

/// The uncompressed data bytes of the appended block at `offset` of the appended data
/// (`appended`: the bytes after the '_' marker; base64 text when `base64`).
std::string decode_appended_block(const std::string& appended, bool base64, long long offset,
                                  const VtkBinaryLayout& layout, const VtkDataContext& where);

/// Size in bytes of a VTK XML data type ("Int8" ... "Float64"); 0 when unknown.
std::size_t vtk_type_size(std::string_view type);
/// True for the integer types Int8 ... UInt64.
bool is_vtk_integer_type(std::string_view type);
/// True for Float32 and Float64.
bool is_vtk_real_type(std::string_view type);

/// The values of `bytes` read as `type` in the layout's byte order, as doubles. Throws
/// InputError when the byte count is not a multiple of the type size or a real is not
/// finite.
std::vector<double> convert_vtk_values(const std::string& bytes, std::string_view type,
                                       const VtkBinaryLayout& layout, const VtkDataContext& where);

}  // namespace valveplan::fem
