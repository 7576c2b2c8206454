// Reader of FEBio input files (.feb, febio_spec 2.5, 3.0 and 4.0) into a Mesh: nodes,
// shell elements (quad4, tri3), two-node springs (line2/truss2 elements and the node pairs
// of <DiscreteSet>s), node sets, element sets and surfaces; plus the laws of the discrete
// materials bound to each discrete set, which the valve loader uses as chord stiffness and
// slack. docs/valve_import.md states the rules for users.
#pragma once

#include <filesystem>
#include <map>
#include <string>

#include "fem/io/mesh_source.hpp"

namespace valveplan::fem {

/// The law of the discrete material bound to one discrete set, as far as ValvePlan's
/// tension-only chord law F = f_s max(0, Δl − δ) can represent it.
struct FebioSpringLaw {
  std::string material;        ///< the discrete_material's name (or its id when unnamed)
  std::string type;            ///< FEBio type string ("nonlinear spring", ...)
  int line = 0;                ///< line of the <discrete_material>
  bool representable = false;  ///< true when the law is F = f_s max(0, Δl − δ)
  double stiffness = 0.0;      ///< f_s [N/mm] (file units: force / length)
  double slack = 0.0;          ///< δ [mm]
  std::string reason;          ///< why the law is not representable (when it is not)
};

/// What read_febio() returns: the mesh and the spring law of each bound discrete set.
struct FebioMesh {
  MeshSource source;
  std::map<std::string, FebioSpringLaw> spring_laws;  ///< discrete set name -> law
};

/// Reads an FEBio .feb file: every <Mesh> (4.0, 3.0) or <Geometry> (2.5) section;
///  - <Nodes [name=N]>: <node id="i">x,y,z</node> [mm]; a name makes node set N;
///  - <Elements type="quad4"|"tri3"|"line2"|"truss2" [name=N]>: <elem id="i">n1,...</elem>;
///    quad4/tri3 are shells, line2/truss2 springs; a name makes shell (spring) set N, as
///    FEBio makes an element set of each named domain. Other element types are refused;
///  - <NodeSet name=N>: ids as text "1,2,3" (4.0) or <n id="i"/> / <node id="i"/> children
///    (3.0, 2.5). Members keep the file order (duplicates dropped), so an ordered annulus
///    list stays ordered;
///  - <ElementSet name=N>: element ids as text or <e id="i"/> / <elem id="i"/> children;
///    shells go to shell set N, springs to spring set N (sorted by index);
///  - <Surface name=N>: <quad4>/<tri3> facets; each must match a shell (same nodes, any
///    rotation or direction) and adds it to shell set N;
///  - <DiscreteSet name=N>: <delem>n1,n2</delem> node pairs. Each distinct (unordered) node
///    pair is one spring, in order of first appearance (after the line2/truss2 elements);
///    the set's springs form spring set N;
///  - <Discrete>: <discrete_material id= name= type=> and <discrete dmat= discrete_set=>;
///    the law bound to each set is decoded into FebioMesh::spring_laws: "nonlinear spring"
///    (measure elongation, force given inline as type="point" or by lc= to a load curve in
///    <LoadData>) is representable when its curve is zero up to δ and linear with slope
///    f_s beyond (linear interpolation, extrapolated past the last point); "linear spring",
///    "tension-only linear spring" (E = f_s, δ = 0) are recorded with representable = true
///    only for the tension-only one.
/// Shells and nodes are ordered by increasing id (ids are unique per kind). Everything
/// else (materials, loads, boundary conditions, steps) is ignored. Messages call elements
/// "element <id>" and springs of discrete sets "discrete element <k>" (k = 1-based spring
/// index).
/// Throws InputError(file, line, ...) for: unreadable file, malformed XML, not a
/// febio_spec file, malformed numbers, duplicate ids, unsupported element types, wrong
/// node counts, references to missing nodes, elements or sets, surface facets that are no
/// shell, <Include>/from= attributes (not supported).
FebioMesh read_febio(const std::filesystem::path& file);

/// Same as read_febio on the file's text; `file` names the source in messages.
FebioMesh parse_febio(std::string text, const std::filesystem::path& file);

}  // namespace valveplan::fem
