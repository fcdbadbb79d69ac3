#pragma once
/// \file
/// Q_xx of requested blocks computed by `::ceres::Covariance` on the Ceres problem built from the
/// same iso problem (for cross-checks against `iso::solve::covariance`). Same layout as
/// `solve::Covariance::q`: tangent coordinates in request order, zero rows/columns for fixed
/// coordinates and constant blocks.

#include <ceres/covariance.h>

#include <Eigen/Core>
#include <algorithm>
#include <vector>

#include "iso/ceres/backend.hpp"
#include "iso/core/status.hpp"
#include "iso/solve/problem.hpp"

namespace iso::ceres {

template <class... Obs>
core::Result<Eigen::MatrixXd> covariance(const solve::Problem& problem, const std::vector<const double*>& blocks) {
  ::ceres::Problem cp;
  build_ceres_problem<Obs...>(problem, cp);
  ::ceres::Covariance::Options co;
  co.algorithm_type = ::ceres::DENSE_SVD;
  co.null_space_rank = 0;
  ::ceres::Covariance cov(co);
  std::vector<const double*> vars;
  std::vector<int> tangent, free_sz;
  int n = 0;
  for (const double* b : blocks) {
    const int id = problem.block_id(b);
    if (id < 0) return core::Status::not_found("ceres::covariance: unknown parameter block");
    const auto& pb = problem.parameter_block(id);
    tangent.push_back(pb.info.tangent_size);
    n += pb.info.tangent_size;
    const bool constant = pb.constant || static_cast<int>(pb.fixed.size()) == pb.info.tangent_size;
    free_sz.push_back(constant ? 0 : pb.info.tangent_size - static_cast<int>(pb.fixed.size()));
    if (!constant) vars.push_back(b);
  }
  Eigen::MatrixXd out = Eigen::MatrixXd::Zero(n, n);
  if (vars.empty()) return out;
  if (!cov.Compute(vars, &cp)) return core::Status::rank_deficient("ceres::Covariance::Compute failed (rank deficient?)");
  int nf = 0;
  for (int s : free_sz) nf += s;
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> C(nf, nf);
  if (!cov.GetCovarianceMatrixInTangentSpace(vars, C.data()))
    return core::Status::numerical_failure("ceres::Covariance::GetCovarianceMatrixInTangentSpace failed");
  // scatter into the iso layout
  std::vector<int> map;  // free coordinate -> iso row
  int off = 0;
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    const auto& pb = problem.parameter_block(problem.block_id(blocks[i]));
    if (free_sz[i] > 0)
      for (int k = 0; k < tangent[i]; ++k)
        if (!std::binary_search(pb.fixed.begin(), pb.fixed.end(), k)) map.push_back(off + k);
    off += tangent[i];
  }
  for (int r = 0; r < nf; ++r)
    for (int c = 0; c < nf; ++c) out(map[static_cast<std::size_t>(r)], map[static_cast<std::size_t>(c)]) = C(r, c);
  return out;
}

}  // namespace iso::ceres
