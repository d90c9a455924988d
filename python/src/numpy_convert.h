// Eigen (fixed-capacity) vectors and matrices -> new numpy arrays (copies).
#pragma once

#include <pybind11/numpy.h>

#include <Eigen/Core>

namespace mvdc::python {

template <typename Vector>
pybind11::array_t<double> vector_to_numpy(const Eigen::MatrixBase<Vector>& v) {
  pybind11::array_t<double> out(v.size());
  double* p = out.mutable_data();
  for (Eigen::Index i = 0; i < v.size(); ++i) p[i] = v[i];
  return out;
}

template <typename Matrix>
pybind11::array_t<double> matrix_to_numpy(const Eigen::MatrixBase<Matrix>& m) {
  pybind11::array_t<double> out({m.rows(), m.cols()});
  auto w = out.mutable_unchecked<2>();
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j) w(i, j) = m(i, j);
  return out;
}

}  // namespace mvdc::python
