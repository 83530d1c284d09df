// cpm-core: OpenFOAM's polyMesh files (openfoam_mesh.hpp).
#include "cpm/openfoam_mesh.hpp"

#include <cctype>
#include <cstring>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <sys/stat.h>

namespace cpm {

namespace {

// One file's tokens after its FoamFile header: numbers, words and the
// punctuation ( ) { } ; one by one, comments dropped.
class FoamTokens {
 public:
  FoamTokens(const std::string& directory, const std::string& name) : path_(directory + "/" + name) {
    struct stat info;
    if (stat(path_.c_str(), &info) != 0) {
      if (stat((path_ + ".gz").c_str(), &info) == 0)
        fail("is compressed (" + name + ".gz); write the mesh uncompressed (writeCompression off, or gunzip it)");
      fail("does not exist");
    }
    std::ifstream in(path_, std::ios::binary);
    if (!in) fail("cannot be read");
    std::ostringstream all;
    all << in.rdbuf();
    text_ = all.str();
    readHeader();
  }

  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error("OpenFOAM mesh file " + path_ + " " + what);
  }
  const std::string& className() const { return class_; }

  // The next token ("" at the end of the file).
  std::string next() {
    skipSpaceAndComments();
    if (pos_ >= text_.size()) return "";
    const char c = text_[pos_];
    if (c == '(' || c == ')' || c == '{' || c == '}' || c == ';') {
      ++pos_;
      return std::string(1, c);
    }
    if (c == '"') {   // a quoted string, its ';' included (the header's arch "LSB;label=32;scalar=64")
      const std::size_t end = text_.find('"', pos_ + 1);
      if (end == std::string::npos) fail("has a quoted string without its closing quote");
      const std::string quoted = text_.substr(pos_ + 1, end - pos_ - 1);
      pos_ = end + 1;
      return quoted;
    }
    const std::size_t start = pos_;
    while (pos_ < text_.size() && !std::isspace(static_cast<unsigned char>(text_[pos_])) &&
           std::string("(){};").find(text_[pos_]) == std::string::npos)
      ++pos_;
    return text_.substr(start, pos_ - start);
  }
  void expect(const std::string& token, const char* what) {
    const std::string got = next();
    if (got.empty()) endsEarly(what);
    if (got != token) fail("has '" + got + "' where " + what + " ('" + token + "') belongs, near character " + std::to_string(pos_));
  }
  [[noreturn]] void endsEarly(const char* what) const {
    fail(std::string("ends where ") + what + " belongs: cut short, or a list shorter than its declared length");
  }
  long long integer(const char* what) {
    const std::string t = next();
    char* end = nullptr;
    const long long v = std::strtoll(t.c_str(), &end, 10);
    if (t.empty()) endsEarly(what);
    if (*end != '\0') fail("has '" + t + "' where " + what + " (an integer) belongs, near character " + std::to_string(pos_));
    return v;
  }
  double real(const char* what) {
    const std::string t = next();
    char* end = nullptr;
    const double v = std::strtod(t.c_str(), &end);
    if (t.empty()) endsEarly(what);
    if (*end != '\0') fail("has '" + t + "' where " + what + " (a number) belongs, near character " + std::to_string(pos_));
    return v;
  }
  // A list's length and its opening bracket.
  long long listStart(const char* what) {
    const long long n = integer(what);
    if (n < 0) fail("declares a list of " + std::to_string(n) + " " + what);
    // every entry takes a byte at least: a longer list is a corrupt length, not a memory request
    if (static_cast<unsigned long long>(n) > text_.size())
      fail("declares a list of " + std::to_string(n) + " " + what + ", more than the file's " +
           std::to_string(text_.size()) + " bytes hold");
    expect("(", "the list's opening bracket");
    return n;
  }
  bool binary() const { return format_ == "binary"; }
  // A binary list's n values right after its opening bracket: labels of
  // the header's arch width (label=32 or 64), scalars of 64 bits, in the
  // byte order of this machine (LSB; an MSB file is refused in the header).
  std::vector<std::int64_t> binaryLabels(long long n) {
    const std::size_t width = labelBits_ / 8;
    need(n, width, "labels");
    std::vector<std::int64_t> out(static_cast<std::size_t>(n));
    for (auto& v : out) {
      if (width == 4) {
        std::int32_t x;
        std::memcpy(&x, text_.data() + pos_, 4);
        v = x;
      } else {
        std::memcpy(&v, text_.data() + pos_, 8);
      }
      pos_ += width;
    }
    return out;
  }
  std::vector<double> binaryScalars(long long n) {
    need(n, 8, "scalars");
    std::vector<double> out(static_cast<std::size_t>(n));
    std::memcpy(out.data(), text_.data() + pos_, out.size() * 8);
    pos_ += out.size() * 8;
    return out;
  }

 private:
  void skipSpaceAndComments() {
    for (;;) {
      while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
      if (text_.compare(pos_, 2, "//") == 0) {
        pos_ = text_.find('\n', pos_);
        if (pos_ == std::string::npos) pos_ = text_.size();
      } else if (text_.compare(pos_, 2, "/*") == 0) {
        const std::size_t end = text_.find("*/", pos_ + 2);
        pos_ = end == std::string::npos ? text_.size() : end + 2;
      } else {
        return;
      }
    }
  }
  void need(long long count, std::size_t width, const char* what) const {
    if (count < 0 || static_cast<unsigned long long>(count) > (text_.size() - pos_) / width)
      fail(std::string("ends inside its binary list of ") + what + ": cut short");
  }
  void readHeader() {
    if (next() != "FoamFile") fail("has no FoamFile header");
    expect("{", "the header's opening brace");
    for (std::string key = next(); key != "}"; key = next()) {
      if (key.empty()) fail("ends inside its FoamFile header");
      std::string value;
      for (std::string t = next(); t != ";"; t = next()) {
        if (t.empty() || t == "}") fail("has an entry '" + key + "' without its ';' in the header");
        value += value.empty() ? t : " " + t;
      }
      if (key == "format") format_ = value;
      if (key == "class") class_ = value;
      if (key == "arch") arch_ = value;
    }
    if (format_ != "ascii" && format_ != "binary") fail("is in format '" + format_ + "' (OpenFOAM writes ascii or binary)");
    if (binary()) {
      if (arch_.find("MSB") != std::string::npos) fail("is binary with the byte order MSB, not this machine's");
      if (arch_.find("label=64") != std::string::npos) labelBits_ = 64;
      if (arch_.find("scalar=32") != std::string::npos)
        fail("is binary with 32-bit scalars (a single-precision OpenFOAM); convert it with foamFormatConvert -ascii");
    }
  }

  std::string path_, text_, format_, class_, arch_;
  int labelBits_ = 32;
  std::size_t pos_ = 0;
};

// A labelList (ascii or binary) after the tokens so far.
std::vector<std::int64_t> readLabelList(FoamTokens& in, const char* what) {
  const long long n = in.listStart(what);
  std::vector<std::int64_t> labels;
  if (in.binary()) {
    labels = in.binaryLabels(n);
  } else {
    labels.resize(static_cast<std::size_t>(n));
    for (auto& l : labels) l = in.integer("a label");
  }
  in.expect(")", "the list's closing bracket");
  return labels;
}

std::vector<std::int64_t> readLabels(const std::string& directory, const std::string& name) {
  FoamTokens in(directory, name);
  return readLabelList(in, "labels");
}

}  // namespace

PolyMeshData readOpenFoamPolyMesh(const std::string& directory) {
  PolyMeshData m;
  {
    FoamTokens in(directory, "points");
    const long long n = in.listStart("points");
    if (in.binary()) {
      m.points = in.binaryScalars(3 * n);   // n <= the file's size, so 3 n fits
    } else {
      m.points.reserve(3 * static_cast<std::size_t>(n));
      for (long long i = 0; i < n; ++i) {
        in.expect("(", "a point's opening bracket");
        for (int a = 0; a < 3; ++a) m.points.push_back(in.real("a coordinate"));
        in.expect(")", "a point's closing bracket");
      }
    }
    in.expect(")", "the list's closing bracket");
  }
  {
    FoamTokens in(directory, "faces");
    m.faceStart.push_back(0);
    if (in.className() == "faceCompactList") {   // offsets, then the points of all faces
      const std::vector<std::int64_t> offsets = readLabelList(in, "face offsets");
      m.facePoints = readLabelList(in, "face points");
      const auto total = static_cast<long long>(m.facePoints.size());
      if (offsets.empty() || offsets.front() != 0 || offsets.back() != total)
        in.fail("has face offsets that do not run from 0 to the " + std::to_string(total) + " face points");
      m.faceStart.assign(offsets.begin(), offsets.end());
    } else {
      if (in.binary()) in.fail("is a binary faceList; OpenFOAM writes binary faces as a faceCompactList");
      const long long n = in.listStart("faces");
      for (long long f = 0; f < n; ++f) {
        const long long size = in.integer("a face's number of points");
        in.expect("(", "a face's opening bracket");
        for (long long k = 0; k < size; ++k) m.facePoints.push_back(in.integer("a point label"));
        in.expect(")", "a face's closing bracket");
        m.faceStart.push_back(static_cast<std::int64_t>(m.facePoints.size()));
      }
      in.expect(")", "the list's closing bracket");
    }
  }
  m.owner = readLabels(directory, "owner");
  m.neighbour = readLabels(directory, "neighbour");
  const std::size_t faces = m.faceStart.size() - 1;
  if (m.owner.size() != faces)
    throw std::runtime_error("OpenFOAM mesh " + directory + ": owner lists " + std::to_string(m.owner.size()) +
                             " faces, faces " + std::to_string(faces));
  if (m.neighbour.size() > faces)
    throw std::runtime_error("OpenFOAM mesh " + directory + ": neighbour lists more faces (" +
                             std::to_string(m.neighbour.size()) + ") than faces (" + std::to_string(faces) + ")");
  return m;
}

}  // namespace cpm
