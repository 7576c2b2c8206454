// SHA-256 against the FIPS 180-2 / NIST test vectors (empty, "abc", the 448-bit two-block
// message, a million 'a's), lengths around the padding boundary against a reference
// that must all differ, a file, and the input files of a scenario (provenance.hpp).
#include "fem/io/sha256.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "fem/core/check.hpp"
#include "fem/io/provenance.hpp"
#include "fem/io/scenario_reader.hpp"

namespace valveplan::fem {
namespace {

TEST(Sha256, StandardTestVectors) {
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(sha256_hex(std::string(1000000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

// Messages of 55, 56, 63, 64 and 65 bytes put the padding in one or two blocks; every one
// must differ from its neighbours and be stable.
TEST(Sha256, PaddingBoundaries) {
  std::string previous;
  for (const std::size_t length : {55u, 56u, 63u, 64u, 65u, 119u, 120u}) {
    const std::string digest = sha256_hex(std::string(length, 'x'));
    EXPECT_EQ(digest.size(), 64u);
    EXPECT_NE(digest, previous) << length;
    EXPECT_EQ(digest, sha256_hex(std::string(length, 'x')));
    previous = digest;
  }
}

TEST(Sha256, FileBytesAndAMissingFile) {
  const std::filesystem::path file = std::filesystem::temp_directory_path() /
                                     ("valveplan_sha256_" + std::to_string(::getpid()) + ".bin");
  std::ofstream(file, std::ios::binary) << "abc";
  EXPECT_EQ(file_sha256(file), sha256_hex("abc"));
  std::filesystem::remove(file);
  EXPECT_THROW(file_sha256(file), InputError);
}

// The files a valve scenario on the CT skeleton reads, with the digests `sha256sum` gives
// for the two shared CSVs.
TEST(Sha256, InputFilesOfAScenarioOnTheMeasuredSkeleton) {
  const std::string folder = std::string(VALVEPLAN_SHARED_DATA_DIR) + "/mitral_skeleton_ct/";
  const Scenario scenario = parse_scenario(
      "valve = \"builtin:normal\"\n[generator]\n"
      "annulus_file = \"" +
          folder +
          "annulus_mm.csv\"\n"
          "papillary_file = \"" +
          folder + "papillary_mm.csv\"\n",
      "no_such_scenario.toml");
  const std::vector<InputFile> files = input_files(scenario);
  ASSERT_EQ(files.size(), 2u);  // the scenario came from a string; a built-in valve has no mesh
  EXPECT_EQ(files[0].role, "annulus");
  EXPECT_EQ(files[0].sha256, "4a53eb1226eff577a63874e5a203c5b3c122d26106c9da28661044e4b8a0de26");
  EXPECT_EQ(files[1].role, "papillary");
  EXPECT_EQ(files[1].sha256, "cfe3b608968c687d8442c85b52a7de778d23284498cc847b8c665159ab3d1e02");
  Scenario gone = scenario;
  gone.valve->papillary_file = folder + "no_such_file.csv";
  EXPECT_EQ(input_files(gone)[1].sha256, "unreadable");
}

}  // namespace
}  // namespace valveplan::fem
