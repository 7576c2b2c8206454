// Leaflet surface topology (see the header). Orientation is checked by a breadth-first
// walk over the shells' edge adjacency that gives each shell a parity (flipped or not
// relative to the patch's first shell); the minority parity of a patch is what is
// inverted.
#include "fem/valve/leaflet_topology.hpp"

#include <algorithm>
#include <map>
#include <queue>
#include <set>

#include "fem/core/check.hpp"

namespace valveplan::fem {
namespace {

/// One use of an undirected edge by a shell: the shell and whether it runs the edge from
/// the smaller to the larger node index.
struct EdgeUse {
  int shell;
  bool forward;
};

using EdgeKey = std::pair<int, int>;

std::map<EdgeKey, std::vector<EdgeUse>> edge_uses(const Mesh& mesh,
                                                  const std::vector<int>& shells) {
  std::map<EdgeKey, std::vector<EdgeUse>> uses;
  for (int e : shells) {
    const ShellElement& shell = mesh.shells[e];
    const int n = shell.node_count();
    for (int k = 0; k < n; ++k) {
      const int a = shell.nodes[k];
      const int b = shell.nodes[(k + 1) % n];
      uses[{std::min(a, b), std::max(a, b)}].push_back({e, a < b});
    }
  }
  return uses;
}

std::string node_name(const MeshSource& source, int node) {
  return std::to_string(source.nodes[node].id);
}

std::string element_name(const MeshSource& source, int shell) {
  return source.element_word + " " + std::to_string(source.shells[shell].id);
}

}  // namespace

void check_shell_surface(const MeshSource& source, const std::vector<int>& shells,
                         const std::string& what) {
  const Mesh& mesh = source.mesh;
  const std::string file = source.file.string();
  const std::map<EdgeKey, std::vector<EdgeUse>> uses = edge_uses(mesh, shells);
  for (const auto& [edge, list] : uses) {
    if (list.size() <= 2) continue;
    std::string names;
    for (const EdgeUse& use : list)
      names += (names.empty() ? "" : ", ") + element_name(source, use.shell);
    throw InputError(file, source.shells[list[2].shell].line,
                     "non-manifold " + what + ": the edge between nodes " +
                         node_name(source, edge.first) + " and " + node_name(source, edge.second) +
                         " is shared by " + std::to_string(list.size()) + " shells (" + names +
                         "); a leaflet edge may join at most two");
  }

  // Neighbours through the manifold interior edges, with "same direction" flags.
  struct Neighbour {
    int shell;
    bool same_direction;
    EdgeKey edge;
  };
  std::map<int, std::vector<Neighbour>> neighbours;
  for (const auto& [edge, list] : uses) {
    if (list.size() != 2) continue;
    const bool same = list[0].forward == list[1].forward;
    neighbours[list[0].shell].push_back({list[1].shell, same, edge});
    neighbours[list[1].shell].push_back({list[0].shell, same, edge});
  }
  std::map<int, int> parity;
  for (int seed : shells) {
    if (parity.count(seed)) continue;
    std::vector<int> patch;
    std::queue<int> queue;
    parity[seed] = 0;
    queue.push(seed);
    while (!queue.empty()) {
      const int shell = queue.front();
      queue.pop();
      patch.push_back(shell);
      for (const Neighbour& next : neighbours[shell]) {
        const int expected = parity[shell] ^ (next.same_direction ? 1 : 0);
        const auto found = parity.find(next.shell);
        if (found == parity.end()) {
          parity[next.shell] = expected;
          queue.push(next.shell);
        } else if (found->second != expected) {
          throw InputError(file, source.shells[next.shell].line,
                           "the " + what + " cannot be oriented consistently (a Möbius-like " +
                               "patch) around " + element_name(source, next.shell) + " and " +
                               element_name(source, shell));
        }
      }
    }
    int flipped = 0;
    for (int shell : patch) flipped += parity[shell];
    const int minority = 2 * flipped <= static_cast<int>(patch.size()) ? 1 : 0;
    const int count = minority == 1 ? flipped : static_cast<int>(patch.size()) - flipped;
    if (count == 0) continue;
    // Name the first flipped shell on the border of its flipped region: it has a neighbour
    // of the majority orientation, which runs their shared edge the same way.
    int first = -1;
    for (int shell : patch) {
      if (parity[shell] != minority || (first >= 0 && shell > first)) continue;
      for (const Neighbour& next : neighbours[shell])
        if (next.same_direction) first = shell;
    }
    for (const Neighbour& next : neighbours[first]) {
      if (!next.same_direction) continue;
      throw InputError(file, source.shells[first].line,
                       element_name(source, first) +
                           " is inverted: its normal is opposite to its "
                           "neighbours' (" +
                           element_name(source, next.shell) + " runs the shared edge " +
                           node_name(source, next.edge.first) + "-" +
                           node_name(source, next.edge.second) + " in the same direction); " +
                           std::to_string(count) + " of " + std::to_string(patch.size()) +
                           " shells of this " + what +
                           " patch are flipped: reverse their node order");
    }
    VP_CHECK(false, "an inverted shell has a disagreeing neighbour");
  }
}

std::vector<std::array<int, 2>> boundary_edges(const Mesh& mesh, const std::vector<int>& shells) {
  std::vector<std::array<int, 2>> out;
  for (const auto& [edge, list] : edge_uses(mesh, shells)) {
    if (list.size() != 1) continue;
    out.push_back(list[0].forward ? std::array<int, 2>{edge.first, edge.second}
                                  : std::array<int, 2>{edge.second, edge.first});
  }
  return out;
}

bool is_edge_loop(const Mesh& mesh, const std::vector<int>& shells, const std::vector<int>& loop) {
  if (loop.size() < 3) return false;
  if (std::set<int>(loop.begin(), loop.end()).size() != loop.size()) return false;
  const std::map<EdgeKey, std::vector<EdgeUse>> uses = edge_uses(mesh, shells);
  for (std::size_t k = 0; k < loop.size(); ++k) {
    const int a = loop[k];
    const int b = loop[(k + 1) % loop.size()];
    if (!uses.count({std::min(a, b), std::max(a, b)})) return false;
  }
  return true;
}

std::vector<int> boundary_loop(const MeshSource& source, const std::vector<int>& shells,
                               const std::vector<int>& members, int start,
                               const std::string& what) {
  const std::string file = source.file.string();
  const std::set<int> member_set(members.begin(), members.end());
  std::map<int, std::vector<int>> next;
  std::map<int, int> incoming;
  for (const auto& [from, to] : boundary_edges(source.mesh, shells)) {
    if (!member_set.count(from) || !member_set.count(to)) continue;
    next[from].push_back(to);
    ++incoming[to];
  }
  for (int node : members) {
    if (next[node].empty() || incoming[node] == 0)
      throw InputError(file, source.nodes[node].line,
                       what + ": node " + node_name(source, node) +
                           " has no boundary edge of the leaflet surface to another node of the "
                           "set on " +
                           (next[node].empty() ? "one" : "the other") +
                           " side, so the set is not a loop along the surface's boundary");
    if (next[node].size() > 1 || incoming[node] > 1)
      throw InputError(file, source.nodes[node].line,
                       what + ": node " + node_name(source, node) +
                           " has more than one boundary edge to other nodes of the set on one "
                           "side, so the set does not trace a single loop");
  }
  std::vector<int> loop{start};
  for (int node = next[start].front(); node != start; node = next[node].front()) {
    loop.push_back(node);
    VP_CHECK(loop.size() <= members.size(), "a boundary walk visits each member once");
  }
  if (loop.size() != member_set.size())
    throw InputError(file, source.nodes[start].line,
                     what + ": the boundary edges between its nodes form more than one loop (" +
                         std::to_string(loop.size()) + " of " + std::to_string(member_set.size()) +
                         " nodes are reached from node " + node_name(source, start) + ")");
  return loop;
}

std::vector<std::vector<int>> boundary_loops(const Mesh& mesh, const std::vector<int>& shells) {
  std::map<int, std::vector<int>> next;
  for (const auto& [from, to] : boundary_edges(mesh, shells)) next[from].push_back(to);
  std::vector<std::vector<int>> loops;
  std::set<int> visited;
  for (const auto& [start, targets] : next) {
    if (visited.count(start) || targets.size() != 1) continue;
    std::vector<int> loop;
    int node = start;
    bool closed = false;
    while (!visited.count(node)) {
      visited.insert(node);
      loop.push_back(node);
      const auto found = next.find(node);
      if (found == next.end() || found->second.size() != 1) break;
      node = found->second.front();
      if (node == start) {
        closed = true;
        break;
      }
    }
    if (closed) loops.push_back(std::move(loop));
  }
  return loops;
}

}  // namespace valveplan::fem
