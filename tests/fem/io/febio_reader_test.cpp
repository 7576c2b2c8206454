// Tests of the FEBio .feb reader: a hand-written FEBio 4 mesh (nodes out of id order, quad
// and triangle domains, node/element sets, a surface, discrete sets with a nonlinear spring
// law), the FEBio 2.5/3.0 set syntax with a load-curve spring law, the decoding of spring
// laws, and InputErrors naming the file and line for malformed input.
#include "fem/io/febio_reader.hpp"

#include <gtest/gtest.h>

#include <string>

#include "fem/core/check.hpp"

namespace valveplan::fem {
namespace {

InputError parse_error(const std::string& text) {
  try {
    parse_febio(text, "valve.feb");
  } catch (const InputError& error) {
    return error;
  }
  ADD_FAILURE() << "no InputError for:\n" << text;
  return InputError("", 0, "");
}

// Six nodes (ids 10..60, listed out of order), quad 1 = 10-20-30-40, triangle 2 = 20-50-30,
// springs 60-30 and 60-40 from two discrete sets (the pair 60-30 is listed twice).
const char* const febio4 = R"(<?xml version="1.0" encoding="ISO-8859-1"?>
<febio_spec version="4.0">
  <Module type="solid"/>
  <Mesh>
    <Nodes name="valve">
      <node id="20">1,0,0</node>
      <node id="10">0,0,0</node>
      <node id="30">1,1,0</node>
      <node id="40">0,1,0</node>
      <node id="50">2,0,0</node>
      <node id="60">0.5,0.5,-5</node>
    </Nodes>
    <Elements type="quad4" name="anterior">
      <elem id="1">10,20,30,40</elem>
    </Elements>
    <Elements type="tri3" name="posterior">
      <elem id="2">20,50,30</elem>
    </Elements>
    <NodeSet name="annulus">40,10,20,40</NodeSet>
    <NodeSet name="papillary_tips">60</NodeSet>
    <ElementSet name="leaflets">2,1</ElementSet>
    <Surface name="pressure">
      <quad4 id="1">30,40,10,20</quad4>
      <tri3 id="2">30,50,20</tri3>
    </Surface>
    <DiscreteSet name="marginal">
      <delem>60,30</delem>
    </DiscreteSet>
    <DiscreteSet name="strut">
      <delem>60,40</delem>
      <delem>30,60</delem>
    </DiscreteSet>
  </Mesh>
  <Discrete>
    <discrete_material id="1" name="chord" type="nonlinear spring">
      <scale>1</scale>
      <measure>elongation</measure>
      <force type="point">
        <interpolate>linear</interpolate>
        <extend>extrapolate</extend>
        <points>
          <pt>-1,0</pt>
          <pt>5,0</pt>
          <pt>6,0.06</pt>
          <pt>8,0.18</pt>
        </points>
      </force>
    </discrete_material>
    <discrete_material id="2" name="weak" type="nonlinear spring">
      <scale>0.5</scale>
      <force type="point">
        <points><pt>0,0</pt><pt>1,0.06</pt></points>
      </force>
    </discrete_material>
    <discrete dmat="1" discrete_set="marginal"/>
    <discrete dmat="weak" discrete_set="strut"/>
  </Discrete>
</febio_spec>
)";

TEST(FebioReader, ReadsAnFebio4Mesh) {
  const FebioMesh febio = parse_febio(febio4, "valve.feb");
  const Mesh& mesh = febio.source.mesh;
  ASSERT_EQ(mesh.node_count(), 6);
  EXPECT_DOUBLE_EQ(mesh.nodes[0].x(), 0.0);  // id 10 first: nodes are sorted by id
  EXPECT_DOUBLE_EQ(mesh.nodes[1].x(), 1.0);
  EXPECT_DOUBLE_EQ(mesh.nodes[5].z(), -5.0);
  EXPECT_EQ(febio.source.nodes[0].id, 10);
  EXPECT_EQ(febio.source.nodes[0].line, 7);
  ASSERT_EQ(mesh.shells.size(), 2u);
  EXPECT_EQ(mesh.shells[0].nodes, (std::array<int, 4>{0, 1, 2, 3}));
  EXPECT_EQ(mesh.shells[1].nodes, (std::array<int, 4>{1, 4, 2, -1}));
  EXPECT_EQ(febio.source.shells[1].id, 2);
  EXPECT_EQ(febio.source.shells[1].line, 17);
  ASSERT_EQ(mesh.springs.size(), 2u);
  EXPECT_EQ(mesh.springs[0], (std::array<int, 2>{5, 2}));
  EXPECT_EQ(mesh.springs[1], (std::array<int, 2>{5, 3}));
  EXPECT_EQ(febio.source.spring_name(), "discrete element");
  EXPECT_EQ(febio.source.springs[1].line, 30);
  EXPECT_EQ(mesh.node_sets.at("valve"), (std::vector<int>{1, 0, 2, 3, 4, 5}));  // file order
  EXPECT_EQ(mesh.node_sets.at("annulus"), (std::vector<int>{3, 0, 1}));         // order kept
  EXPECT_EQ(mesh.shell_sets.at("anterior"), (std::vector<int>{0}));
  EXPECT_EQ(mesh.shell_sets.at("posterior"), (std::vector<int>{1}));
  EXPECT_EQ(mesh.shell_sets.at("leaflets"), (std::vector<int>{0, 1}));
  EXPECT_EQ(mesh.shell_sets.at("pressure"), (std::vector<int>{0, 1}));
  EXPECT_EQ(mesh.spring_sets.at("marginal"), (std::vector<int>{0}));
  EXPECT_EQ(mesh.spring_sets.at("strut"), (std::vector<int>{1, 0}));

  const FebioSpringLaw& chord = febio.spring_laws.at("marginal");
  EXPECT_TRUE(chord.representable) << chord.reason;
  EXPECT_NEAR(chord.stiffness, 0.06, 1e-15);
  EXPECT_NEAR(chord.slack, 5.0, 1e-15);
  EXPECT_EQ(chord.material, "chord");
  EXPECT_EQ(chord.line, 35);
  // Default extend = constant: the force would stop growing past the last point.
  const FebioSpringLaw& weak = febio.spring_laws.at("strut");
  EXPECT_FALSE(weak.representable);
  EXPECT_NE(weak.reason.find("constant past the last point"), std::string::npos) << weak.reason;
}

std::string replaced(const std::string& from, const std::string& to) {
  std::string text = febio4;
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

TEST(FebioReader, DecodesSpringLaws) {
  // Scaled, with a zero-force prefix of two points: f_s = 0.5 x 0.06 / 1.
  const FebioMesh weak =
      parse_febio(replaced("<points><pt>0,0</pt><pt>1,0.06</pt></points>",
                           "<interpolate>LINEAR</interpolate><extend>EXTRAPOLATE</extend>"
                           "<points><pt>-2,0</pt><pt>0,0</pt><pt>1,0.06</pt></points>"),
                  "valve.feb");
  EXPECT_TRUE(weak.spring_laws.at("strut").representable) << weak.spring_laws.at("strut").reason;
  EXPECT_NEAR(weak.spring_laws.at("strut").stiffness, 0.03, 1e-15);
  EXPECT_NEAR(weak.spring_laws.at("strut").slack, 0.0, 1e-15);

  const FebioMesh bent = parse_febio(replaced("<pt>8,0.18</pt>", "<pt>8,0.30</pt>"), "valve.feb");
  EXPECT_FALSE(bent.spring_laws.at("marginal").representable);
  EXPECT_NE(bent.spring_laws.at("marginal").reason.find("not linear"), std::string::npos);

  const FebioMesh tension = parse_febio(
      replaced(
          R"(<discrete_material id="2" name="weak" type="nonlinear spring">)",
          R"(<discrete_material id="2" name="weak" type="tension-only linear spring"><E>0.07</E>)"),
      "valve.feb");
  EXPECT_TRUE(tension.spring_laws.at("strut").representable);
  EXPECT_DOUBLE_EQ(tension.spring_laws.at("strut").stiffness, 0.07);

  const FebioMesh strain = parse_febio(
      replaced("<measure>elongation</measure>", "<measure>strain</measure>"), "valve.feb");
  EXPECT_FALSE(strain.spring_laws.at("marginal").representable);
  EXPECT_NE(strain.spring_laws.at("marginal").reason.find("strain"), std::string::npos);
}

// FEBio 2.5 syntax: <Geometry>, <n id/> and <e id/> children, a load curve by lc=.
const char* const febio25 = R"(<?xml version="1.0"?>
<febio_spec version="2.5">
  <Geometry>
    <Nodes>
      <node id="1">0,0,0</node>
      <node id="2">1,0,0</node>
      <node id="3">0,1,0</node>
      <node id="4">0,0,-4</node>
    </Nodes>
    <Elements type="tri3" mat="1">
      <elem id="1">1,2,3</elem>
    </Elements>
    <NodeSet name="annulus">
      <node id="3"/>
      <node id="1"/>
      <node id="2"/>
    </NodeSet>
    <ElementSet name="leaflets"><e id="1"/></ElementSet>
    <DiscreteSet name="chordae"><delem>4,3</delem></DiscreteSet>
  </Geometry>
  <Discrete>
    <discrete_material id="1" type="nonlinear spring">
      <force lc="2">0.5</force>
    </discrete_material>
    <discrete dmat="1" discrete_set="chordae"/>
  </Discrete>
  <LoadData>
    <loadcurve id="2" type="linear" extend="extrapolate">
      <point>-1,0</point>
      <point>2,0</point>
      <point>3,0.1</point>
    </loadcurve>
  </LoadData>
</febio_spec>
)";

TEST(FebioReader, ReadsFebio25SetSyntaxAndLoadCurveLaws) {
  const FebioMesh febio = parse_febio(febio25, "old.feb");
  const Mesh& mesh = febio.source.mesh;
  EXPECT_EQ(mesh.node_count(), 4);
  EXPECT_EQ(mesh.node_sets.at("annulus"), (std::vector<int>{2, 0, 1}));
  EXPECT_EQ(mesh.shell_sets.at("leaflets"), (std::vector<int>{0}));
  EXPECT_EQ(mesh.springs.at(0), (std::array<int, 2>{3, 2}));
  const FebioSpringLaw& law = febio.spring_laws.at("chordae");
  EXPECT_TRUE(law.representable) << law.reason;
  EXPECT_NEAR(law.stiffness, 0.05, 1e-15);
  EXPECT_NEAR(law.slack, 2.0, 1e-15);
  EXPECT_EQ(law.material, "1");
}

TEST(FebioReader, Line2ElementsAreSpringsAndShareIdsWithShells) {
  const std::string text = replaced(R"(<NodeSet name="annulus">)",
                                    R"(<Elements type="line2" name="truss">
      <elem id="7">60,40</elem>
    </Elements>
    <ElementSet name="mixed">1,7</ElementSet>
    <NodeSet name="annulus">)");
  const FebioMesh febio = parse_febio(text, "valve.feb");
  const Mesh& mesh = febio.source.mesh;
  // The line2 element comes first; the discrete pair 60-40 is the same spring.
  ASSERT_EQ(mesh.springs.size(), 2u);
  EXPECT_EQ(mesh.springs[0], (std::array<int, 2>{5, 3}));
  EXPECT_EQ(mesh.springs[1], (std::array<int, 2>{5, 2}));
  EXPECT_EQ(febio.source.springs[0].id, 7);
  EXPECT_EQ(febio.source.springs[1].id, 9);  // above the largest element id
  EXPECT_EQ(febio.source.spring_name(), "element");
  EXPECT_EQ(mesh.spring_sets.at("truss"), (std::vector<int>{0}));
  EXPECT_EQ(mesh.spring_sets.at("strut"), (std::vector<int>{0, 1}));
  EXPECT_EQ(mesh.shell_sets.at("mixed"), (std::vector<int>{0}));
  EXPECT_EQ(mesh.spring_sets.at("mixed"), (std::vector<int>{0}));
}

TEST(FebioReader, MalformedInputNamesFileAndLine) {
  InputError error = parse_error(replaced("<delem>60,40</delem>", "<delem>60,99</delem>"));
  EXPECT_EQ(error.file(), "valve.feb");
  EXPECT_EQ(error.line(), 30);
  EXPECT_NE(std::string(error.what()).find("discrete set 'strut' references node 99"),
            std::string::npos)
      << error.what();

  error = parse_error(replaced(R"(<node id="30">1,1,0</node>)", R"(<node id="30">1,1</node>)"));
  EXPECT_EQ(error.line(), 8);
  error = parse_error(replaced(R"(<node id="30">1,1,0</node>)", R"(<node id="30">1,1,z</node>)"));
  EXPECT_EQ(error.line(), 8);
  EXPECT_NE(std::string(error.what()).find("malformed"), std::string::npos);
  error = parse_error(replaced(R"(<node id="40">)", R"(<node id="20">)"));
  EXPECT_NE(std::string(error.what()).find("duplicate node id 20"), std::string::npos);

  error =
      parse_error(replaced("<elem id=\"1\">10,20,30,40</elem>", "<elem id=\"1\">10,20,30</elem>"));
  EXPECT_EQ(error.line(), 14);
  EXPECT_NE(std::string(error.what()).find("expected 4 nodes"), std::string::npos);
  error = parse_error(replaced(R"(<Elements type="tri3" name="posterior">)",
                               R"(<Elements type="hex8" name="posterior">)"));
  EXPECT_EQ(error.line(), 16);
  EXPECT_NE(std::string(error.what()).find("unsupported element type 'hex8'"), std::string::npos);
  error = parse_error(replaced("<elem id=\"2\">20,50,30</elem>", "<elem id=\"2\">20,55,30</elem>"));
  EXPECT_EQ(error.line(), 17);
  EXPECT_NE(std::string(error.what()).find("element 2 references node 55"), std::string::npos);

  error = parse_error(replaced("<NodeSet name=\"annulus\">40,10,20,40</NodeSet>",
                               "<NodeSet name=\"annulus\">40,10,\n20,41</NodeSet>"));
  EXPECT_EQ(error.line(), 20);
  EXPECT_NE(std::string(error.what()).find("node set 'annulus' references node 41"),
            std::string::npos);
  error = parse_error(replaced("<ElementSet name=\"leaflets\">2,1</ElementSet>",
                               "<ElementSet name=\"leaflets\">2,3</ElementSet>"));
  EXPECT_EQ(error.line(), 21);
  error = parse_error(replaced("<tri3 id=\"2\">30,50,20</tri3>", "<tri3 id=\"2\">30,50,10</tri3>"));
  EXPECT_EQ(error.line(), 24);
  EXPECT_NE(std::string(error.what()).find("not a shell element"), std::string::npos);
  error = parse_error(replaced(R"(<discrete dmat="1")", R"(<discrete dmat="7")"));
  EXPECT_NE(std::string(error.what()).find("discrete material '7'"), std::string::npos);
  error = parse_error(replaced("</Mesh>", "</Mesx>"));
  EXPECT_NE(std::string(error.what()).find("malformed XML"), std::string::npos);
  EXPECT_GT(error.line(), 0);
  error = parse_error("<?xml version=\"1.0\"?>\n<febio>\n</febio>\n");
  EXPECT_NE(std::string(error.what()).find("not an FEBio input file"), std::string::npos);
  error = parse_error(replaced("<Module type=\"solid\"/>", "<Include>other.feb</Include>"));
  EXPECT_EQ(error.line(), 3);
  error = parse_error(replaced("<Mesh>", "<Mesh>\n    <Part name=\"p\"/>"));
  EXPECT_EQ(error.line(), 5);
  EXPECT_NE(std::string(error.what()).find("<Part> is not supported"), std::string::npos);
}

}  // namespace
}  // namespace valveplan::fem
