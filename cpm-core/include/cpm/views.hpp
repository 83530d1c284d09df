// cpm-core: non-owning views onto the adaptors' particle and cell storage.
//
// Both adaptors hand their own memory to cpm-core without copying:
//  - LIGGGHTS: double** x with x[i][0..2]; memory->create() backs it with one
//    contiguous n*3 block, so Vec3View{x[0], nlocal} views it.
//  - OpenFOAM: a vectorField is contiguous (x, y, z) triples, so
//    Vec3View{&field[0].x(), field.size()} views it.
// Vectors are interleaved xyz (element i at data[3*i .. 3*i+2]); scalars are
// plain n-length arrays. Views never allocate and never own.
#pragma once

#include <Eigen/Core>
#include <cstddef>

namespace cpm {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

// n-length array of scalars.
template <class T>
struct SpanOf {
  T* data = nullptr;
  std::size_t n = 0;
  T& operator[](std::size_t i) const { return data[i]; }
  std::size_t size() const { return n; }
  bool empty() const { return data == nullptr || n == 0; }
};
using ScalarView = SpanOf<double>;
using ConstScalarView = SpanOf<const double>;

// n interleaved xyz triples: element i is data[3i], data[3i+1], data[3i+2].
template <class T>
struct Vec3ViewOf {
  T* data = nullptr;
  std::size_t n = 0;
  std::size_t size() const { return n; }
  bool empty() const { return data == nullptr || n == 0; }
  Eigen::Map<const Vec3> get(std::size_t i) const { return Eigen::Map<const Vec3>(data + 3 * i); }
  T* at(std::size_t i) const { return data + 3 * i; }
};
using Vec3View = Vec3ViewOf<double>;
using ConstVec3View = Vec3ViewOf<const double>;

inline ConstScalarView asConst(ScalarView v) { return {v.data, v.n}; }
inline ConstVec3View asConst(Vec3View v) { return {v.data, v.n}; }

// Writable Eigen map onto element i of a Vec3View.
inline Eigen::Map<Vec3> mutableVec(Vec3View v, std::size_t i) { return Eigen::Map<Vec3>(v.data + 3 * i); }

// The particles cpm-core moves: the adaptor's arrays, viewed in place.
struct ParticleArrays {
  Vec3View position;       // r_i [m]
  Vec3View velocity;       // u_i [m/s]
  ConstScalarView radius;  // [m]
  ConstScalarView mass;    // m_i [kg]
  std::size_t size() const { return position.n; }
};

}  // namespace cpm
