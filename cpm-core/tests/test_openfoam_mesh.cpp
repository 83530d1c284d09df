// OpenFOAM's polyMesh files read into a PolyMeshData (openfoam_mesh.hpp;
// issue 29): a mesh written in OpenFOAM's ASCII layout reads back as it was
// (faceList, faceCompactList and binary), and each kind of bad file is named.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "cpm/openfoam_mesh.hpp"
#include "poly_mesh_fixtures.hpp"

namespace cpm {
namespace {

namespace fs = std::filesystem;

const char* kHeader = R"(/*--------------------------------*- C++ -*----------------------------------*\
| =========                 |                                                 |
\*---------------------------------------------------------------------------*/
FoamFile
{
    version     2.0;
    format      %s;
    class       %s;
    location    "constant/polyMesh";
    object      %s;
}
// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

)";

void writeHeader(std::ofstream& out, const char* format, const char* cls, const char* object) {
  char buffer[1024];
  std::snprintf(buffer, sizeof buffer, kHeader, format, cls, object);
  out << buffer;
}

// The mesh in OpenFOAM's ASCII layout, as blockMesh writes it.
template <class T, class From>
void writeRaw(std::ofstream& out, const std::vector<From>& values) {
  for (From v : values) {
    const T x = static_cast<T>(v);
    out.write(reinterpret_cast<const char*>(&x), sizeof x);
  }
}

// The mesh in OpenFOAM's binary layout (writeFormat binary): labels of
// labelBits, faces as a faceCompactList, each list's values as raw bytes.
fs::path writeBinaryMesh(const PolyMeshData& m, const std::string& name, int labelBits = 32) {
  const fs::path dir = fs::temp_directory_path() / ("cpm_openfoam_mesh_" + name) / "constant" / "polyMesh";
  fs::create_directories(dir);
  const auto labels = [&](std::ofstream& out, const std::vector<std::int64_t>& values) {
    if (labelBits == 64)
      writeRaw<std::int64_t>(out, values);
    else
      writeRaw<std::int32_t>(out, values);
  };
  const auto header = [&](std::ofstream& out, const char* cls, const char* object) {
    char buffer[1024];
    std::snprintf(buffer, sizeof buffer,
                  "FoamFile\n{\n    version 2.0;\n    format binary;\n    class %s;\n    arch \"LSB;label=%d;scalar=64\";\n"
                  "    object %s;\n}\n\n",
                  cls, labelBits, object);
    out << buffer;
  };
  {
    std::ofstream out(dir / "points", std::ios::binary);
    header(out, "vectorField", "points");
    out << m.points.size() / 3 << "\n(";
    writeRaw<double>(out, m.points);
    out << ")\n";
  }
  {
    std::ofstream out(dir / "faces", std::ios::binary);
    header(out, "faceCompactList", "faces");
    out << m.faceStart.size() << "\n(";
    labels(out, m.faceStart);
    out << ")\n\n" << m.facePoints.size() << "\n(";
    labels(out, m.facePoints);
    out << ")\n";
  }
  for (const auto& [file, list] : {std::pair{"owner", &m.owner}, std::pair{"neighbour", &m.neighbour}}) {
    std::ofstream out(dir / file, std::ios::binary);
    header(out, "labelList", file);
    out << list->size() << "\n(";
    labels(out, *list);
    out << ")\n";
  }
  return dir;
}

fs::path writeMesh(const PolyMeshData& m, const std::string& name, bool compactFaces = false) {
  const fs::path dir = fs::temp_directory_path() / ("cpm_openfoam_mesh_" + name) / "constant" / "polyMesh";
  fs::create_directories(dir);
  {
    std::ofstream out(dir / "points");
    writeHeader(out, "ascii", "vectorField", "points");
    out.precision(17);
    out << m.points.size() / 3 << "\n(\n";
    for (std::size_t i = 0; i < m.points.size(); i += 3) out << "(" << m.points[i] << " " << m.points[i + 1] << " " << m.points[i + 2] << ")\n";
    out << ")\n\n// ************************************************************************* //\n";
  }
  {
    std::ofstream out(dir / "faces");
    const std::size_t faces = m.faceStart.size() - 1;
    if (compactFaces) {
      writeHeader(out, "ascii", "faceCompactList", "faces");
      out << m.faceStart.size() << "\n(\n";
      for (auto s : m.faceStart) out << s << "\n";
      out << ")\n\n" << m.facePoints.size() << "\n(\n";
      for (auto p : m.facePoints) out << p << "\n";
      out << ")\n";
    } else {
      writeHeader(out, "ascii", "faceList", "faces");
      out << faces << "\n(\n";
      for (std::size_t f = 0; f < faces; ++f) {
        out << m.faceStart[f + 1] - m.faceStart[f] << "(";
        for (auto k = m.faceStart[f]; k < m.faceStart[f + 1]; ++k) out << (k > m.faceStart[f] ? " " : "") << m.facePoints[k];
        out << ")\n";
      }
      out << ")\n";
    }
  }
  for (const auto& [file, list] : {std::pair{"owner", &m.owner}, std::pair{"neighbour", &m.neighbour}}) {
    std::ofstream out(dir / file);
    writeHeader(out, "ascii", "labelList", file);
    out << list->size() << "\n(\n";
    for (auto l : *list) out << l << "\n";
    out << ")\n";
  }
  return dir;
}

TEST(OpenFoamMesh, ReadsBackWhatOpenFoamsLayoutHolds) {
  const PolyMeshData m = test::oGridCylinder(4, 3, 4, 0.03, 0.04);
  for (int kind = 0; kind < 4; ++kind) {   // faceList, faceCompactList, binary with 32- and 64-bit labels
    const fs::path dir = kind == 3   ? writeBinaryMesh(m, "binary64", 64)
                         : kind == 2 ? writeBinaryMesh(m, "binary32")
                                     : writeMesh(m, kind ? "compact" : "list", kind == 1);
    const PolyMeshData read = readOpenFoamPolyMesh(dir.string());
    EXPECT_EQ(read.points, m.points);
    EXPECT_EQ(read.faceStart, m.faceStart);
    EXPECT_EQ(read.facePoints, m.facePoints);
    EXPECT_EQ(read.owner, m.owner);
    EXPECT_EQ(read.neighbour, m.neighbour);
    const PolyMesh mesh(read);   // and it is a mesh
    EXPECT_EQ(mesh.numCells(), PolyMesh(m).numCells());
  }
}

std::string errorOf(const fs::path& dir) {
  try {
    readOpenFoamPolyMesh(dir.string());
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "no error";
}

void replaceInFile(const fs::path& file, const std::string& from, const std::string& to) {
  std::ifstream in(file);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto at = text.find(from);
  ASSERT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
  std::ofstream(file) << text;
}

TEST(OpenFoamMesh, BadFilesAreNamed) {
  const PolyMeshData m = test::hexMesh(2, 2, 2, [](double i, double j, double k) { return Vec3(i, j, k); });
  EXPECT_NE(errorOf("/nonexistent/constant/polyMesh").find("points does not exist"), std::string::npos);
  {
    const fs::path dir = writeMesh(m, "binary");
    replaceInFile(dir / "faces", "format      ascii;", "format      binary;");   // a faceList
    EXPECT_NE(errorOf(dir).find("faces is a binary faceList"), std::string::npos) << errorOf(dir);
  }
  {
    const fs::path dir = writeBinaryMesh(m, "msb");
    replaceInFile(dir / "owner", "LSB;", "MSB;");
    EXPECT_NE(errorOf(dir).find("owner is binary with the byte order MSB"), std::string::npos) << errorOf(dir);
  }
  {
    const fs::path dir = writeBinaryMesh(m, "single");
    replaceInFile(dir / "points", "scalar=64", "scalar=32");
    EXPECT_NE(errorOf(dir).find("points is binary with 32-bit scalars"), std::string::npos) << errorOf(dir);
  }
  {
    const fs::path dir = writeMesh(m, "length");
    replaceInFile(dir / "owner", "36\n(", "3600000000000\n(");
    EXPECT_NE(errorOf(dir).find("owner declares a list of 3600000000000 labels, more than the file's"), std::string::npos)
        << errorOf(dir);
  }
  {
    const fs::path dir = writeBinaryMesh(m, "cut");
    fs::resize_file(dir / "points", fs::file_size(dir / "points") - 40);
    EXPECT_NE(errorOf(dir).find("points ends inside its binary list of scalars"), std::string::npos) << errorOf(dir);
  }
  {
    const fs::path dir = writeMesh(m, "compressed");
    fs::rename(dir / "owner", dir / "owner.gz");
    EXPECT_NE(errorOf(dir).find("owner is compressed"), std::string::npos) << errorOf(dir);
  }
  {
    const fs::path dir = writeMesh(m, "word");
    replaceInFile(dir / "points", "(1 0 0)", "(1 zero 0)");
    EXPECT_NE(errorOf(dir).find("'zero' where a coordinate (a number) belongs"), std::string::npos) << errorOf(dir);
  }
  {
    const fs::path dir = writeMesh(m, "short");
    replaceInFile(dir / "neighbour", "\n)\n", "\n");
    EXPECT_NE(errorOf(dir).find("neighbour ends where the list's closing bracket belongs"), std::string::npos) << errorOf(dir);
  }
  {
    const fs::path dir = writeMesh(m, "owners");
    replaceInFile(dir / "owner", "36\n(\n0\n", "35\n(\n");
    EXPECT_NE(errorOf(dir).find("owner lists 35 faces, faces 36"), std::string::npos) << errorOf(dir);
  }
  {
    const fs::path dir = writeMesh(m, "header");
    replaceInFile(dir / "points", "FoamFile", "FoamFiles");
    EXPECT_NE(errorOf(dir).find("points has no FoamFile header"), std::string::npos) << errorOf(dir);
  }
}

}  // namespace
}  // namespace cpm
