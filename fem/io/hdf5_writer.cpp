// HDF5 writer (see the header).
#include "fem/io/hdf5_writer.hpp"

#include <array>
#include <vector>

#include "fem/io/atomic_file.hpp"
#include "fem/io/hdf5_handle.hpp"

namespace valveplan::fem {
namespace {

Hdf5Handle string_type(size_t length) {
  Hdf5Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  if (type.valid()) {
    H5Tset_size(type.get(), std::max<size_t>(length, 1));
    H5Tset_cset(type.get(), H5T_CSET_UTF8);
    H5Tset_strpad(type.get(), H5T_STR_NULLPAD);
  }
  return type;
}

}  // namespace

Hdf5Writer::Hdf5Writer(const std::filesystem::path& file) : file_name_(file.string()) {
  H5Eget_auto2(H5E_DEFAULT, &saved_handler_, &saved_data_);
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  file_ = H5Fcreate(file_name_.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (file_ < 0) {
    H5Eset_auto2(H5E_DEFAULT, saved_handler_, saved_data_);
    throw OutputError("cannot create HDF5 file " + file_name_);
  }
}

Hdf5Writer::~Hdf5Writer() {
  if (file_ >= 0) H5Fclose(file_);
  H5Eset_auto2(H5E_DEFAULT, saved_handler_, saved_data_);
}

void Hdf5Writer::fail(const std::string& what) const {
  throw OutputError("cannot write " + what + " in " + file_name_);
}

void Hdf5Writer::create_group(const std::string& path) {
  Hdf5Handle group(H5Gcreate2(file_, path.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                   H5Gclose);
  if (!group.valid()) fail("group " + path);
}

void Hdf5Writer::write_array(const std::string& path, hid_t memory_type, hid_t file_type,
                             const void* data, hsize_t rows, hsize_t columns) {
  const std::array<hsize_t, 2> dims{rows, columns};
  Hdf5Handle space(H5Screate_simple(columns == 0 ? 1 : 2, dims.data(), nullptr), H5Sclose);
  if (!space.valid()) fail("dataspace of " + path);
  Hdf5Handle dataset(H5Dcreate2(file_, path.c_str(), file_type, space.get(), H5P_DEFAULT,
                                H5P_DEFAULT, H5P_DEFAULT),
                     H5Dclose);
  if (!dataset.valid()) fail("dataset " + path);
  if (rows > 0 && H5Dwrite(dataset.get(), memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)
    fail("data of " + path);
}

void Hdf5Writer::write_doubles(const std::string& path, const double* data, hsize_t rows,
                               hsize_t columns) {
  write_array(path, H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, data, rows, columns);
}

void Hdf5Writer::write_integers(const std::string& path, const int* data, hsize_t rows,
                                hsize_t columns) {
  write_array(path, H5T_NATIVE_INT, H5T_STD_I32LE, data, rows, columns);
}

void Hdf5Writer::write_string(const std::string& path, std::string_view text) {
  Hdf5Handle type = string_type(text.size());
  Hdf5Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  Hdf5Handle dataset(H5Dcreate2(file_, path.c_str(), type.get(), space.get(), H5P_DEFAULT,
                                H5P_DEFAULT, H5P_DEFAULT),
                     H5Dclose);
  if (!dataset.valid()) fail("string dataset " + path);
  std::vector<char> buffer(std::max<size_t>(text.size(), 1), '\0');
  std::copy(text.begin(), text.end(), buffer.begin());
  if (H5Dwrite(dataset.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, buffer.data()) < 0)
    fail("string " + path);
}

void Hdf5Writer::write_attribute(const std::string& path, const std::string& name, hid_t type,
                                 const void* value) {
  Hdf5Handle object(H5Oopen(file_, path.c_str(), H5P_DEFAULT), H5Oclose);
  if (!object.valid()) fail("object " + path);
  Hdf5Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  Hdf5Handle attribute(
      H5Acreate2(object.get(), name.c_str(), type, space.get(), H5P_DEFAULT, H5P_DEFAULT),
      H5Aclose);
  if (!attribute.valid() || H5Awrite(attribute.get(), type, value) < 0)
    fail("attribute " + path + "@" + name);
}

void Hdf5Writer::set_attribute(const std::string& path, const std::string& name,
                               std::string_view value) {
  Hdf5Handle type = string_type(value.size());
  std::vector<char> buffer(std::max<size_t>(value.size(), 1), '\0');
  std::copy(value.begin(), value.end(), buffer.begin());
  write_attribute(path, name, type.get(), buffer.data());
}

void Hdf5Writer::set_attribute(const std::string& path, const std::string& name, double value) {
  write_attribute(path, name, H5T_NATIVE_DOUBLE, &value);
}

void Hdf5Writer::set_attribute(const std::string& path, const std::string& name, long long value) {
  write_attribute(path, name, H5T_NATIVE_LLONG, &value);
}

void Hdf5Writer::close() {
  if (file_ < 0) return;
  const bool flushed = H5Fflush(file_, H5F_SCOPE_GLOBAL) >= 0;
  const bool closed = H5Fclose(file_) >= 0;
  file_ = -1;
  if (!flushed || !closed) throw OutputError("cannot finish HDF5 file " + file_name_);
}

}  // namespace valveplan::fem
