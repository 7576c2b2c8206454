// XDMF document of a result file (see the header).
#include "fem/io/xdmf_writer.hpp"

#include <sstream>

#include "fem/io/xml_document.hpp"

namespace valveplan::fem {
namespace {

/// Writes one HDF5-backed DataItem.
void data_item(std::ostream& out, const std::string& indent, const std::string& dimensions,
               bool integer, const std::string& h5, const std::string& path) {
  out << indent << "<DataItem Dimensions=\"" << dimensions << "\" NumberType=\""
      << (integer ? "Int" : "Float") << "\" Precision=\"" << (integer ? 4 : 8)
      << "\" Format=\"HDF\">" << xml_escape(h5) << ":" << xml_escape(path) << "</DataItem>\n";
}

struct GridKind {
  std::string name;          ///< grid name and h5 subgroup ("quads", "triangles")
  std::string topology;      ///< XDMF TopologyType
  std::string connectivity;  ///< dataset path
  size_t count;              ///< elements
  int nodes_per_element;
  bool has_fields;  ///< fields stored under <step>/<name>/
};

void write_grid(std::ostream& out, const GridKind& grid, size_t node_count, int state, double time,
                bool fields, const std::string& h5) {
  const std::string step = result_paths::step(state);
  const std::string n = std::to_string(node_count);
  const std::string m = std::to_string(grid.count);
  out << "        <Grid Name=\"" << grid.name << "\" GridType=\"Uniform\">\n";
  out << "          <Time Value=\"" << time << "\"/>\n";
  out << "          <Topology TopologyType=\"" << grid.topology << "\" NumberOfElements=\"" << m
      << "\"" << (grid.topology == "Polyline" ? " NodesPerElement=\"2\"" : "") << ">\n";
  data_item(out, "            ", m + " " + std::to_string(grid.nodes_per_element), true, h5,
            grid.connectivity);
  out << "          </Topology>\n";
  out << "          <Geometry GeometryType=\"XYZ\">\n";
  data_item(out, "            ", n + " 3", false, h5, step + "/positions");
  out << "          </Geometry>\n";
  out << "          <Attribute Name=\"displacement\" AttributeType=\"Vector\" Center=\"Node\">\n";
  data_item(out, "            ", n + " 3", false, h5, step + "/displacement");
  out << "          </Attribute>\n";
  if (fields && grid.has_fields) {
    for (const std::string& field : element_field_names) {
      out << "          <Attribute Name=\"" << field
          << "\" AttributeType=\"Scalar\" Center=\"Cell\">\n";
      data_item(out, "            ", m, false, h5, step + "/" + grid.name + "/" + field);
      out << "          </Attribute>\n";
    }
  }
  out << "        </Grid>\n";
}

/// With no converged state, the reference mesh alone (time 0), so the file still opens.
void write_reference_grids(std::ostream& out, const Mesh& mesh, const std::vector<GridKind>& grids,
                           const std::string& h5) {
  const std::string n = std::to_string(mesh.nodes.size());
  out << "      <Grid Name=\"reference\" GridType=\"Collection\" CollectionType=\"Spatial\">\n"
      << "        <Time Value=\"0\"/>\n";
  for (const GridKind& grid : grids) {
    if (grid.count == 0) continue;
    const std::string m = std::to_string(grid.count);
    out << "        <Grid Name=\"" << grid.name << "\" GridType=\"Uniform\">\n"
        << "          <Time Value=\"0\"/>\n"
        << "          <Topology TopologyType=\"" << grid.topology << "\" NumberOfElements=\"" << m
        << "\"" << (grid.topology == "Polyline" ? " NodesPerElement=\"2\"" : "") << ">\n";
    data_item(out, "            ", m + " " + std::to_string(grid.nodes_per_element), true, h5,
              grid.connectivity);
    out << "          </Topology>\n"
        << "          <Geometry GeometryType=\"XYZ\">\n";
    data_item(out, "            ", n + " 3", false, h5, result_paths::nodes);
    out << "          </Geometry>\n"
        << "        </Grid>\n";
  }
  out << "      </Grid>\n";
}

}  // namespace

std::string make_xdmf(const Mesh& mesh, const ResultLayout& layout,
                      const std::string& h5_file_name) {
  const std::vector<GridKind> grids = {
      {"quads", "Quadrilateral", result_paths::quads, layout.quad_shells.size(), 4, true},
      {"triangles", "Triangle", result_paths::triangles, layout.triangle_shells.size(), 3, true},
      {"springs", "Polyline", result_paths::springs, mesh.springs.size(), 2, false}};
  std::ostringstream out;
  out.precision(17);
  out << "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n"
      << "<Xdmf Version=\"3.0\" xmlns:xi=\"http://www.w3.org/2001/XInclude\">\n"
      << "  <Domain>\n"
      << "    <Grid Name=\"ValvePlan\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (int k = 0; k < layout.state_count; ++k) {
    out << "      <Grid Name=\"" << xml_escape(layout.state_names[k])
        << "\" GridType=\"Collection\" CollectionType=\"Spatial\">\n";
    out << "        <Time Value=\"" << layout.state_times[k] << "\"/>\n";
    for (const GridKind& grid : grids)
      if (grid.count > 0)
        write_grid(out, grid, mesh.nodes.size(), k, layout.state_times[k], layout.has_fields[k],
                   h5_file_name);
    out << "      </Grid>\n";
  }
  if (layout.state_count == 0) write_reference_grids(out, mesh, grids, h5_file_name);
  out << "    </Grid>\n"
      << "  </Domain>\n"
      << "</Xdmf>\n";
  return out.str();
}

}  // namespace valveplan::fem
