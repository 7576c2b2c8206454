// The info subcommand (see the header).
#include "app/info_command.hpp"

#include <iostream>

#include <nlohmann/json.hpp>

#include "app/command_errors.hpp"
#include "app/exit_codes.hpp"
#include "fem/io/mesh_reader.hpp"
#include "fem/io/scenario_reader.hpp"
#include "fem/io/text_parsing.hpp"
#include "fem/valve/valve_scenario.hpp"

namespace valveplan::app {
namespace {

nlohmann::json describe(const std::filesystem::path& file, const fem::Mesh& mesh) {
  int quads = 0;
  for (const fem::ShellElement& shell : mesh.shells) quads += shell.is_quad() ? 1 : 0;
  fem::Vec3 low = fem::Vec3::Zero(), high = fem::Vec3::Zero();
  if (!mesh.nodes.empty()) low = high = mesh.nodes.front();
  for (const fem::Vec3& node : mesh.nodes) {
    low = low.cwiseMin(node);
    high = high.cwiseMax(node);
  }
  auto sizes = [](const std::map<std::string, std::vector<int>>& sets) {
    nlohmann::json out = nlohmann::json::object();
    for (const auto& [name, members] : sets) out[name] = members.size();
    return out;
  };
  return {{"mesh", file.string()},
          {"nodes", mesh.node_count()},
          {"quads", quads},
          {"triangles", static_cast<int>(mesh.shells.size()) - quads},
          {"springs", static_cast<int>(mesh.springs.size())},
          {"bounding_box_mm",
           {{"min", {low.x(), low.y(), low.z()}}, {"max", {high.x(), high.y(), high.z()}}}},
          {"node_sets", sizes(mesh.node_sets)},
          {"shell_sets", sizes(mesh.shell_sets)},
          {"spring_sets", sizes(mesh.spring_sets)}};
}

void print_text(const nlohmann::json& report) {
  std::cout << "mesh:       " << report["mesh"].get<std::string>() << "\n";
  if (report.contains("valve"))
    std::cout << "valve:      " << report["valve"].get<std::string>() << "\n";
  std::cout << "nodes:      " << report["nodes"] << "\n"
            << "quads:      " << report["quads"] << "\n"
            << "triangles:  " << report["triangles"] << "\n"
            << "springs:    " << report["springs"] << "\n";
  const auto& box = report["bounding_box_mm"];
  std::cout << "bounding box [mm]: min (" << box["min"][0] << ", " << box["min"][1] << ", "
            << box["min"][2] << "), max (" << box["max"][0] << ", " << box["max"][1] << ", "
            << box["max"][2] << ")\n";
  const std::vector<std::pair<std::string, std::string>> kinds = {
      {"node_sets", "node sets"}, {"shell_sets", "shell sets"}, {"spring_sets", "spring sets"}};
  for (const auto& [key, title] : kinds) {
    std::cout << title << " (" << report[key].size() << ")" << (report[key].empty() ? "" : ":")
              << "\n";
    for (const auto& [name, size] : report[key].items())
      std::cout << "  " << name << ": " << size << "\n";
  }
}

// The mesh of `file`: a mesh file, or a scenario's (the valve it generates or imports, or
// its mesh file), with the valve's name when there is one.
fem::Mesh read_input(const std::filesystem::path& file, std::string* valve_name) {
  if (fem::to_lower(file.extension().string()) != ".toml") return fem::read_mesh(file);
  const fem::Scenario scenario = fem::read_scenario(file);
  if (!scenario.valve) return fem::read_mesh(scenario.mesh);
  fem::ValveModel valve = fem::load_valve(scenario);
  *valve_name = valve.name;
  return std::move(valve.mesh);
}

}  // namespace

int run_info(const InfoOptions& options) {
  return run_reporting_errors([&] {
    std::string valve_name;
    const fem::Mesh mesh = read_input(options.mesh, &valve_name);
    nlohmann::json report = describe(options.mesh, mesh);
    if (!valve_name.empty()) report["valve"] = valve_name;
    if (options.json)
      std::cout << report.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
    else
      print_text(report);
    return exit_success;
  });
}

}  // namespace valveplan::app
