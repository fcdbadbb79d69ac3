#pragma once
/// \file
/// `Problem`: parameter blocks (user-owned `double` arrays with a manifold, optional fixed subsets or
/// fixed as a whole) and residual blocks created from observation types (see observation.hpp), each
/// with an optional robust loss. Backends (`GaussNewton<L>`, `LevenbergMarquardt<L>`,
/// `ceres::Backend`) read it; the adjusted values are written back into the user's arrays.
///
/// Parameter memory is owned by the caller and must outlive the problem (as in Ceres). Blocks are
/// identified by their data pointer. Residual blocks get consecutive `ResidualId`s 0, 1, ...

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <typeindex>
#include <typeinfo>
#include <unordered_map>
#include <utility>
#include <vector>

#include "iso/core/parameter_block.hpp"
#include "iso/core/status.hpp"
#include "iso/core/text.hpp"
#include "iso/solve/detail/describe.hpp"
#include "iso/solve/loss.hpp"
#include "iso/solve/manifold.hpp"
#include "iso/solve/memory.hpp"
#include "iso/solve/observation.hpp"

namespace iso::solve {

using BlockId = int;
using ResidualId = int;

/// Whether a block is eliminated by the Schur complement ("point" blocks). kAuto: chosen by the
/// solver (greedy independent set of small blocks, as Ceres does).
enum class Elimination { kAuto, kEliminate, kKeep };

namespace detail {

/// Type-erased group of residual blocks of one observation type (one virtual call per block).
class ResidualGroupBase {
 public:
  virtual ~ResidualGroupBase() = default;
  virtual int num_residuals() const noexcept = 0;
  virtual int num_blocks() const noexcept = 0;
  virtual bool evaluate(std::size_t i, const double* const* params, double* residuals,
                        double* const* jacobians) const = 0;
  virtual const std::type_info& observation_type() const noexcept = 0;
  virtual const void* observation(std::size_t i) const noexcept = 0;
  /// explain_observation of observation i (cold).
  virtual core::Status explain(std::size_t i, const double* const* params) const = 0;
};

template <class O>
class ResidualGroup final : public ResidualGroupBase {
 public:
  int num_residuals() const noexcept override { return O::kNumResiduals; }
  int num_blocks() const noexcept override { return kNumBlocks<O>; }
  bool evaluate(std::size_t i, const double* const* params, double* residuals,
                double* const* jacobians) const override {
    return evaluate_observation(obs_[i], params, residuals, jacobians);
  }
  const std::type_info& observation_type() const noexcept override { return typeid(O); }
  const void* observation(std::size_t i) const noexcept override { return &obs_[i]; }
  core::Status explain(std::size_t i, const double* const* params) const override {
    return explain_observation(obs_[i], params);
  }
  std::size_t add(O o) {
    obs_.push_back(std::move(o));
    return obs_.size() - 1;
  }

 private:
  LargeVector<O> obs_;  // huge pages: 188k image points of an aerial block are ~8 MB
};

}  // namespace detail

class Problem {
 public:
  struct ParameterBlock {
    double* data = nullptr;
    core::BlockInfo info;
    bool constant = false;
    std::vector<int> fixed;  ///< fixed tangent coordinates (sorted, unique)
    Elimination elimination = Elimination::kAuto;
  };
  struct ResidualBlock {
    int group = 0;
    std::size_t index = 0;  ///< index inside the group
    int num_residuals = 0;
    int first_block = 0;  ///< into block_ids()
    int num_blocks = 0;
    Loss loss;
    bool active = true;
  };

  Problem() = default;
  Problem(const Problem&) = delete;
  Problem& operator=(const Problem&) = delete;
  Problem(Problem&&) = default;
  Problem& operator=(Problem&&) = default;

  /// Add a parameter block (no-op when `data` is known with the same descriptor).
  core::Status add_parameter_block(double* data, const core::BlockInfo& info) {
    if (data == nullptr) return core::Status::invalid_argument("Problem::add_parameter_block: null data pointer");
    if (info.size <= 0 || info.tangent_size <= 0 || info.tangent_size > info.size)
      return core::Status::invalid_argument("Problem::add_parameter_block: invalid sizes " +
                                            core::to_text(info.size) + "/" + core::to_text(info.tangent_size));
    auto it = index_.find(data);
    if (it != index_.end()) {
      if (blocks_[static_cast<std::size_t>(it->second)].info != info)
        return core::Status::invalid_argument("Problem::add_parameter_block: block #" + core::to_text(it->second) +
                                              " re-added with a different size or manifold (" +
                                              std::string(core::to_string(info.kind)) + ")");
      return {};
    }
    if (!manifold_supported(info.kind))
      return core::Status::unsupported("Problem: manifold '" + std::string(core::to_string(info.kind)) +
                                       "' is not supported by the iso backends");
    index_.emplace(data, static_cast<int>(blocks_.size()));
    ParameterBlock b;
    b.data = data;
    b.info = info;
    blocks_.push_back(std::move(b));
    return {};
  }
  template <class B>
  core::Status add_parameter_block(double* data) {
    return add_parameter_block(data, core::BlockInfo::of<B>());
  }

  /// Keep a whole block at its current value (or release it again).
  core::Status set_constant(const double* data, bool constant = true) {
    const int id = block_id(data);
    if (id < 0) return unknown(data, "set_constant");
    blocks_[static_cast<std::size_t>(id)].constant = constant;
    return {};
  }
  /// Fix a subset of the block's tangent coordinates (indices in [0, tangent_size); for Euclidean
  /// blocks these are the parameters themselves; for SO(3) the body-frame rotation increments).
  core::Status set_fixed_subset(const double* data, std::vector<int> fixed_tangent_indices) {
    const int id = block_id(data);
    if (id < 0) return unknown(data, "set_fixed_subset");
    auto& b = blocks_[static_cast<std::size_t>(id)];
    for (int i : fixed_tangent_indices)
      if (i < 0 || i >= b.info.tangent_size)
        return core::Status::invalid_argument("Problem::set_fixed_subset: index " + core::to_text(i) +
                                              " outside [0, " + core::to_text(b.info.tangent_size) +
                                              ") of block #" + core::to_text(id));
    std::sort(fixed_tangent_indices.begin(), fixed_tangent_indices.end());
    fixed_tangent_indices.erase(std::unique(fixed_tangent_indices.begin(), fixed_tangent_indices.end()),
                                fixed_tangent_indices.end());
    b.fixed = std::move(fixed_tangent_indices);
    return {};
  }
  /// Choose whether the Schur backends eliminate this block.
  core::Status set_elimination(const double* data, Elimination e) {
    const int id = block_id(data);
    if (id < 0) return unknown(data, "set_elimination");
    blocks_[static_cast<std::size_t>(id)].elimination = e;
    return {};
  }

  /// Add a residual block of observation type O on the given blocks (in the order of O::Blocks).
  /// Unknown blocks are added with O's descriptors; known ones must match them.
  template <class O, class... P>
  core::Result<ResidualId> add_residual_block(O obs, Loss loss, P*... blocks) {
    static_assert(sizeof...(P) == static_cast<std::size_t>(kNumBlocks<O>),
                  "add_residual_block: number of blocks differs from O::Blocks");
    static_assert((std::is_same_v<P, double> && ...), "parameter blocks are double arrays");
    static_assert(sizeof...(P) <= 16, "at most 16 parameter blocks per residual block");
    const auto infos = detail::BlockList<typename O::Blocks>::infos();
    double* ptrs[] = {blocks...};
    const int first = static_cast<int>(block_ids_.size());
    for (std::size_t k = 0; k < sizeof...(P); ++k) {
      core::Status s = add_parameter_block(ptrs[k], infos[k]);
      if (!s.ok()) {
        block_ids_.resize(static_cast<std::size_t>(first));
        return s.with_context("add_residual_block (" + std::string(typeid(O).name()) + ", block " +
                              core::to_text(k) + ")");
      }
      block_ids_.push_back(block_id(ptrs[k]));
    }
    if (loss.kind != LossKind::kNone && !(loss.scale > 0.0)) {
      block_ids_.resize(static_cast<std::size_t>(first));
      return core::Status::invalid_argument("add_residual_block: loss scale " + core::to_text(loss.scale) +
                                            " must be > 0");
    }
    // keyed by the type itself: two observation types of one name (e.g. from anonymous namespaces of
    // two translation units) are two groups
    auto it = group_of_type_.find(std::type_index(typeid(O)));
    int g;
    if (it == group_of_type_.end()) {
      g = static_cast<int>(groups_.size());
      groups_.push_back(std::make_unique<detail::ResidualGroup<O>>());
      group_of_type_.emplace(std::type_index(typeid(O)), g);
    } else {
      g = it->second;
    }
    auto* group = static_cast<detail::ResidualGroup<O>*>(groups_[static_cast<std::size_t>(g)].get());
    ResidualBlock rb;
    rb.group = g;
    rb.index = group->add(std::move(obs));
    rb.num_residuals = O::kNumResiduals;
    rb.first_block = first;
    rb.num_blocks = kNumBlocks<O>;
    rb.loss = loss;
    residuals_.push_back(rb);
    num_residuals_ += O::kNumResiduals;
    return static_cast<ResidualId>(residuals_.size() - 1);
  }
  template <class O, class... P>
  core::Result<ResidualId> add_residual_block(O obs, P*... blocks) {
    return add_residual_block(std::move(obs), Loss{}, blocks...);
  }

  /// Exclude (false) or re-include a residual block (data snooping rejects this way).
  core::Status set_residual_active(ResidualId id, bool active) {
    if (id < 0 || id >= num_residual_blocks())
      return core::Status::invalid_argument("Problem::set_residual_active: no residual block " + core::to_text(id));
    residuals_[static_cast<std::size_t>(id)].active = active;
    return {};
  }

  int num_parameter_blocks() const noexcept { return static_cast<int>(blocks_.size()); }
  int num_residual_blocks() const noexcept { return static_cast<int>(residuals_.size()); }
  /// Total number of scalar residuals (active or not).
  int num_residuals() const noexcept { return num_residuals_; }
  /// Block id of a data pointer, -1 when unknown.
  BlockId block_id(const double* data) const {
    auto it = index_.find(data);
    return it == index_.end() ? -1 : it->second;
  }
  const ParameterBlock& parameter_block(BlockId id) const { return blocks_[static_cast<std::size_t>(id)]; }
  const std::vector<ParameterBlock>& parameter_blocks() const noexcept { return blocks_; }
  const ResidualBlock& residual_block(ResidualId id) const { return residuals_[static_cast<std::size_t>(id)]; }
  const LargeVector<ResidualBlock>& residual_blocks() const noexcept { return residuals_; }
  /// Block ids of residual block r: block_ids()[first_block .. first_block + num_blocks).
  const LargeVector<int>& block_ids() const noexcept { return block_ids_; }
  const detail::ResidualGroupBase& group(int g) const { return *groups_[static_cast<std::size_t>(g)]; }
  int num_groups() const noexcept { return static_cast<int>(groups_.size()); }

  /// Evaluate residual block r (whitened residuals; ambient Jacobians where requested) at the
  /// current parameter values. Returns false when the observation is not evaluable.
  bool evaluate_residual_block(ResidualId r, double* residuals, double* const* jacobians = nullptr) const {
    const ResidualBlock& rb = residuals_[static_cast<std::size_t>(r)];
    const double* params[16];
    for (int k = 0; k < rb.num_blocks && k < 16; ++k)
      params[k] = blocks_[static_cast<std::size_t>(block_ids_[static_cast<std::size_t>(rb.first_block + k)])].data;
    return groups_[static_cast<std::size_t>(rb.group)]->evaluate(rb.index, params, residuals, jacobians);
  }

  /// Why residual block r is not evaluable at the current parameter values (off the hot path; see
  /// "Why not evaluable" in observation.hpp). ok when it is evaluable with finite whitened residuals
  /// and a finite squared norm (inactive blocks are explained too). Otherwise the cause's status
  /// code with the message
  ///   "residual 17 (Whitened<ImagePoint<...>>): <cause>; blocks #3 (1.5, -2, 120), #4 (...), ..."
  /// naming the observation type (namespaces dropped, cut to 100 characters), the observation's
  /// cause with its offending value, and the values of its parameter blocks (block ids as in
  /// parameter_block(), 6 digits, at most ~80 characters per block). invalid_argument for an
  /// unknown id.
  core::Status explain(ResidualId r) const {
    if (r < 0 || r >= num_residual_blocks())
      return core::Status::invalid_argument("Problem::explain: no residual block " + core::to_text(r) + " (there are " +
                                            core::to_text(num_residual_blocks()) + ")");
    const ResidualBlock& rb = residuals_[static_cast<std::size_t>(r)];
    std::vector<const double*> params(static_cast<std::size_t>(rb.num_blocks));
    for (int k = 0; k < rb.num_blocks; ++k)
      params[static_cast<std::size_t>(k)] =
          blocks_[static_cast<std::size_t>(block_ids_[static_cast<std::size_t>(rb.first_block + k)])].data;
    const auto& group = *groups_[static_cast<std::size_t>(rb.group)];
    core::Status cause = group.explain(rb.index, params.data());
    if (cause.ok()) return cause;
    std::string m = "residual " + core::to_text(r) + " (" + detail::readable_type_name(group.observation_type()) +
                    "): " + cause.message() + "; blocks";
    for (int k = 0; k < rb.num_blocks; ++k) {
      const int b = block_ids_[static_cast<std::size_t>(rb.first_block + k)];
      const ParameterBlock& pb = blocks_[static_cast<std::size_t>(b)];
      m += (k ? ", #" : " #") + core::to_text(b) + " " + detail::brief_values(pb.data, pb.info.size);
    }
    return core::Status(cause.code(), std::move(m));
  }

 private:
  core::Status unknown(const double* data, const char* where) const {
    return core::Status::not_found(std::string("Problem::") + where + ": unknown parameter block at " +
                                   core::to_text(reinterpret_cast<std::uintptr_t>(data)));
  }

  std::vector<ParameterBlock> blocks_;
  std::unordered_map<const double*, int> index_;
  LargeVector<ResidualBlock> residuals_;  // huge pages (memory.hpp)
  LargeVector<int> block_ids_;
  std::vector<std::unique_ptr<detail::ResidualGroupBase>> groups_;
  std::unordered_map<std::type_index, int> group_of_type_;
  int num_residuals_ = 0;
};

}  // namespace iso::solve
