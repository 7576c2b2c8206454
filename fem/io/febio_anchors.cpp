// Anchor springs as FEBio ground springs (see the header).
#include "fem/io/febio_anchors.hpp"

#include <array>
#include <cmath>
#include <map>
#include <string>

#include "fem/core/check.hpp"

namespace valveplan::fem {
namespace {

// `name`, or name_2, name_3, ... : the first that `sets` does not hold.
template <class Sets>
std::string unused_name(const Sets& sets, const std::string& name) {
  if (!sets.count(name)) return name;
  for (int k = 2;; ++k)
    if (const std::string candidate = name + "_" + std::to_string(k); !sets.count(candidate))
      return candidate;
}

}  // namespace

void add_ground_springs(const std::vector<AnchorSpec>& anchors, double length, Mesh* mesh,
                        FebioExport* model) {
  if (!(length > 0.0) || !std::isfinite(length))
    throw ConfigError("anchor.length", "must be > 0 [mm]; got " + std::to_string(length));
  for (const AnchorSpec& anchor : anchors)
    if (!mesh->node_sets.count(anchor.node_set))
      throw ConfigError("anchor.node_set",
                        "names node set '" + anchor.node_set + "', which the mesh does not have");
  if (anchors.empty()) return;
  const int original_springs = static_cast<int>(mesh->springs.size());
  std::string all_original;
  for (SpringSpec& spec : model->springs) {
    if (!spec.spring_set.empty()) continue;
    if (all_original.empty()) {
      all_original = unused_name(mesh->spring_sets, "valve_springs");
      std::vector<int>& set = mesh->spring_sets[all_original];
      for (int s = 0; s < original_springs; ++s) set.push_back(s);
    }
    spec.spring_set = all_original;
  }
  for (const AnchorSpec& anchor : anchors) {
    const std::vector<int> nodes = mesh->node_sets.at(anchor.node_set);
    const std::string spring_set = unused_name(mesh->spring_sets, "anchor_" + anchor.node_set);
    const std::string ground_set =
        unused_name(mesh->node_sets, "anchor_" + anchor.node_set + "_ground");
    std::vector<int>& springs = mesh->spring_sets[spring_set];
    std::vector<int>& ground = mesh->node_sets[ground_set];
    for (const int node : nodes) {
      VP_CHECK(node >= 0 && node < mesh->node_count(), "anchor node out of range");
      for (int axis = 0; axis < 3; ++axis) {
        Vec3 point = mesh->nodes[node];
        point[axis] += length;
        ground.push_back(mesh->node_count());
        mesh->nodes.push_back(point);
        springs.push_back(static_cast<int>(mesh->springs.size()));
        mesh->springs.push_back({node, ground.back()});
      }
    }
    model->springs.push_back(SpringSpec{spring_set, "linear", anchor.stiffness, 0.0});
    model->boundaries.push_back(BoundarySpec{ground_set, {true, true, true}, {0.0, 0.0, 0.0}, ""});
  }
}

}  // namespace valveplan::fem
