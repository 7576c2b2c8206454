// Warm starts read from result files (see the header).
#include "fem/io/restart_reader.hpp"

#include <hdf5.h>

#include <algorithm>
#include <optional>
#include <string>
#include <system_error>
#include <type_traits>
#include <vector>

#include "fem/core/check.hpp"
#include "fem/io/hdf5_handle.hpp"
#include "fem/io/result_layout.hpp"
#include "fem/io/result_writer.hpp"

namespace valveplan::fem {
namespace {

class RestartFile {
 public:
  explicit RestartFile(const std::filesystem::path& file)
      : name_(file.string()), file_(open(file), H5Fclose) {
    if (!file_.valid()) fail("cannot be opened as an HDF5 result file");
  }
  [[noreturn]] void fail(const std::string& why) const { throw InputError(name_, 0, why); }

  // Whether the object at absolute path `path` exists (each link along it checked).
  bool has(const std::string& path) const {
    for (std::size_t at = path.find('/', 1); at != std::string::npos; at = path.find('/', at + 1))
      if (H5Lexists(file_.get(), path.substr(0, at).c_str(), H5P_DEFAULT) <= 0) return false;
    return H5Lexists(file_.get(), path.c_str(), H5P_DEFAULT) > 0;
  }
  // The attribute `name` of the object at `path`, opened (the handle invalid when it cannot
  // be), or nothing when the object has no such attribute.
  std::optional<Hdf5Handle> open_attribute(const std::string& path, const std::string& name) const {
    if (!has(path) || H5Aexists_by_name(file_.get(), path.c_str(), name.c_str(), H5P_DEFAULT) <= 0)
      return std::nullopt;
    return Hdf5Handle(
        H5Aopen_by_name(file_.get(), path.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT),
        H5Aclose);
  }
  // The integer (or real) attribute `name` of the object at `path`.
  template <class T>
  T attribute(const std::string& path, const std::string& name) const {
    const std::optional<Hdf5Handle> attribute = open_attribute(path, name);
    if (!attribute) fail("has no attribute " + name + " on " + path);
    T value{};
    const hid_t type = std::is_same_v<T, double> ? H5T_NATIVE_DOUBLE : H5T_NATIVE_LLONG;
    if (!attribute->valid() || H5Aread(attribute->get(), type, &value) < 0)
      fail("attribute " + name + " of " + path + " cannot be read");
    return value;
  }
  // The string attribute `name` of the object at `path`, or nothing when it has none.
  std::optional<std::string> text_attribute(const std::string& path,
                                            const std::string& name) const {
    const std::optional<Hdf5Handle> attribute = open_attribute(path, name);
    if (!attribute) return std::nullopt;
    const Hdf5Handle type(attribute->valid() ? H5Aget_type(attribute->get()) : -1, H5Tclose);
    constexpr std::size_t longest = 256;  // a term's name is a word
    const std::size_t size = type.valid() ? H5Tget_size(type.get()) : 0;
    if (!type.valid() || H5Tget_class(type.get()) != H5T_STRING ||
        H5Tis_variable_str(type.get()) > 0 || size == 0 || size > longest)
      fail("attribute " + name + " of " + path + " is not a short fixed-length string");
    std::vector<char> buffer(size, '\0');
    if (H5Aread(attribute->get(), type.get(), buffer.data()) < 0)
      fail("attribute " + name + " of " + path + " cannot be read");
    return std::string(buffer.begin(), std::find(buffer.begin(), buffer.end(), '\0'));
  }
  // The dataset at `path`, whole, as T (double or int), with its dimensions in *dims.
  template <class T>
  std::vector<T> dataset(const std::string& path, std::vector<hsize_t>* dims) const {
    if (!has(path)) fail("has no dataset " + path);
    Hdf5Handle set(H5Dopen2(file_.get(), path.c_str(), H5P_DEFAULT), H5Dclose);
    if (!set.valid()) fail("dataset " + path + " cannot be opened");
    Hdf5Handle space(H5Dget_space(set.get()), H5Sclose);
    const int rank = space.valid() ? H5Sget_simple_extent_ndims(space.get()) : -1;
    if (rank < 1) fail("dataset " + path + " has no dimensions");
    dims->assign(rank, 0);
    H5Sget_simple_extent_dims(space.get(), dims->data(), nullptr);
    hsize_t count = 1;
    for (const hsize_t d : *dims) count *= d;
    std::vector<T> values(count);
    const hid_t type = std::is_same_v<T, double> ? H5T_NATIVE_DOUBLE : H5T_NATIVE_INT;
    if (count > 0 && H5Dread(set.get(), type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) < 0)
      fail("dataset " + path + " cannot be read");
    return values;
  }

 private:
  static hid_t open(const std::filesystem::path& file) {
    std::error_code error;
    if (!std::filesystem::is_regular_file(file, error)) return -1;
    hid_t id = -1;
    H5E_BEGIN_TRY { id = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT); }
    H5E_END_TRY;
    return id;
  }
  std::string name_;
  Hdf5Handle file_;
};

}  // namespace

SimulationStart read_restart(const std::filesystem::path& file, int node_count) {
  const RestartFile h5(file);
  if (!h5.has(result_paths::restart))
    h5.fail("has no warm start (" + std::string(result_paths::restart) +
            "): written by a run that did not converge, or by an older ValvePlan");
  const long long state = h5.attribute<long long>(result_paths::restart, "state");
  const long long terms = h5.attribute<long long>(result_paths::restart, "terms");
  constexpr long long most_terms = 1000;  // a model has a few dozen at most
  if (state < 0 || terms < 0 || terms > most_terms)
    h5.fail("has a malformed " + std::string(result_paths::restart));
  const std::string step = result_paths::step(static_cast<int>(state));
  SimulationStart start;
  start.time = h5.attribute<double>(step, "time");
  std::vector<hsize_t> dims;
  const std::vector<double> positions = h5.dataset<double>(step + "/positions", &dims);
  if (dims.size() != 2 || dims[1] != 3) h5.fail(step + "/positions is not a list of 3D positions");
  if (dims[0] != static_cast<hsize_t>(node_count))
    h5.fail("holds a state of " + std::to_string(dims[0]) + " nodes; the scenario's mesh has " +
            std::to_string(node_count));
  start.positions = Eigen::Map<const VectorXd>(positions.data(), positions.size());
  start.history.resize(terms);
  for (long long k = 0; k < terms; ++k) {
    const std::string group = result_paths::restart_term(static_cast<int>(k));
    start.history[k].reals = h5.dataset<double>(group + "/reals", &dims);
    start.history[k].integers = h5.dataset<int>(group + "/integers", &dims);
    start.history[k].term = h5.text_attribute(group, "term").value_or("");  // older files: none
  }
  return start;
}

std::filesystem::path restart_file_of(const std::filesystem::path& path) {
  std::error_code ignored;
  return std::filesystem::is_directory(path, ignored) ? path / result_file_name : path;
}

}  // namespace valveplan::fem
