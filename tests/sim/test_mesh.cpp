// Mesh readers: a binary PLY written here, ASCII OFF from tests/data, and the
// real Stanford bunny from the data cache (opencv-doc, via scripts/fetch-data.sh).
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "horopter/sim.hpp"

using namespace horopter::sim;

TEST(SimMesh, BinaryLittleEndianPly) {
  const auto p = std::filesystem::temp_directory_path() / ("horopter_sim_tet_" + std::to_string(::getpid()) + ".ply");
  {
    std::ofstream o(p, std::ios::binary);
    o << "ply\nformat binary_little_endian 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
         "property float z\nproperty uchar red\nelement face 2\nproperty list uchar int vertex_indices\nend_header\n";
    const float v[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    for (const auto& x : v) {
      o.write(reinterpret_cast<const char*>(x), sizeof x);
      const unsigned char red = 200;
      o.write(reinterpret_cast<const char*>(&red), 1);
    }
    const unsigned char n3 = 3, n4 = 4;
    const std::int32_t f0[3] = {0, 1, 2}, f1[4] = {0, 1, 3, 2};
    o.write(reinterpret_cast<const char*>(&n3), 1);
    o.write(reinterpret_cast<const char*>(f0), sizeof f0);
    o.write(reinterpret_cast<const char*>(&n4), 1);
    o.write(reinterpret_cast<const char*>(f1), sizeof f1);
  }
  const TriangleMesh m = load_mesh(p.string());
  ASSERT_EQ(m.vertices.size(), 4u);
  EXPECT_EQ(m.vertices[3], Eigen::Vector3f(0, 0, 1));
  ASSERT_EQ(m.faces.size(), 3u);  // a triangle + a quad split into two
  EXPECT_EQ(m.faces[2], (std::array<int, 3>{0, 3, 2}));
  std::filesystem::remove(p);
}

TEST(SimMesh, BadFilesAreIoErrors) {
  EXPECT_THROW((void)load_mesh("/nonexistent/x.ply"), horopter::IoError);
  EXPECT_THROW((void)load_mesh(std::string(HOROPTER_TEST_DATA_DIR) + "/sim/cube.stl"), horopter::IoError);
  const auto p = std::filesystem::temp_directory_path() / ("horopter_sim_bad_" + std::to_string(::getpid()) + ".off");
  {
    std::ofstream o(p);
    o << "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n";  // index 7 out of range
  }
  EXPECT_THROW((void)load_mesh(p.string()), horopter::IoError);
  // A header that claims more vertices than the file can hold (used to end in
  // std::bad_alloc): an IoError naming the count.
  {
    std::ofstream o(p);
    o << "OFF\n1000000000000 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  }
  try {
    (void)load_mesh(p.string());
    ADD_FAILURE() << "the OFF file with 1e12 vertices loaded";
  } catch (const horopter::IoError& e) {
    EXPECT_EQ(e.value().rfind("1000000000000 vertices, 1 faces in ", 0), 0u) << e.what();
  }
  {
    std::ofstream o(p);
    o << "OFF\n3 100000 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  }
  EXPECT_THROW((void)load_mesh(p.string()), horopter::IoError);
  std::filesystem::remove(p);
}

// Found by fuzzing (fuzz/corpus/mesh/bad_ply_*): a PLY element with a huge
// count and no properties looped 1e12 times, a NaN list length or an index of
// 1e20 was converted to an integer (undefined behaviour), and an OFF face of
// 2e9 indices allocated 8 GB. Now IoErrors before anything is allocated.
TEST(SimMesh, HeaderCountsAndListValuesAreCheckedBeforeUse) {
  const auto p = std::filesystem::temp_directory_path() / ("horopter_sim_fuzz_" + std::to_string(::getpid()));
  auto what_of = [&](const std::string& ext, const std::string& text) {
    { std::ofstream(p.string() + ext, std::ios::binary) << text; }
    try {
      (void)load_mesh(p.string() + ext);
    } catch (const horopter::IoError& e) {
      return std::string(e.what());
    }
    return std::string("no IoError");
  };
  const std::string head = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                           "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n";
  EXPECT_EQ(what_of(".ply", head + "3 0 1 2\n").find("no IoError"), 0u);  // the valid file loads
  EXPECT_EQ(what_of(".ply", "ply\nformat ascii 1.0\nelement vertex 1000000000000\nend_header\n")
                .rfind("ply: an element with rows but no properties (or a property of unknown type) (vertex 1000000000000)", 0),
            0u);
  EXPECT_EQ(what_of(".ply", "ply\nformat ascii 1.0\nelement vertex 1000000000000\nproperty float x\nend_header\n0\n")
                .rfind("ply: the element counts are more than the file can hold (1000000000000 bytes needed, 2 after the header)", 0),
            0u);
  EXPECT_EQ(what_of(".ply", "ply\nformat ascii 1.0\nelement vertex -1\nend_header\n").rfind("ply: bad element count (vertex -1)", 0),
            0u);
  EXPECT_EQ(what_of(".ply", head + "3 0 1 1e20\n").rfind("ply: a list value is not an integer of int range", 0), 0u);
  EXPECT_EQ(what_of(".ply", head + "2.5 0 1 2\n").rfind("ply: bad list length (2.5", 0), 0u);
  EXPECT_EQ(what_of(".off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2000000000 0 1 2\n").rfind("off: bad face (0)", 0), 0u);
  std::filesystem::remove(p.string() + ".ply");
  std::filesystem::remove(p.string() + ".off");
}

TEST(SimMesh, StanfordBunnyFromTheDataCache) {
  const std::string path = std::string(HOROPTER_DATA_CACHE) + "/sim/meshes/bunny.ply";
  if (!std::filesystem::exists(path)) {
    const char* ci = std::getenv("CI");
    if (ci && std::string(ci) == "true") FAIL() << path << " is missing: run scripts/fetch-data.sh";
    GTEST_SKIP() << path << " is missing: run scripts/fetch-data.sh";
  }
  const TriangleMesh m = load_mesh(path);
  EXPECT_EQ(m.vertices.size(), 1889u);  // the header's element counts
  EXPECT_EQ(m.faces.size(), 3851u);
  // Its first vertex (from the file) and its size (about 15 cm).
  EXPECT_NEAR(m.vertices[0].x(), -0.0369122f, 1e-7f);
  Eigen::Vector3f lo = m.vertices[0], hi = m.vertices[0];
  for (const auto& v : m.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  EXPECT_NEAR((hi - lo).maxCoeff(), 0.155f, 0.01f);
}
