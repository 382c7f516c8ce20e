#include "policy/fast_policy.h"

#include <cmath>
#include <stdexcept>

namespace swarmnav {

FastPolicy::FastPolicy(PolicyWeights weights) : w_(std::move(weights)) {}

// One GRU direction over the m rows (PyTorch's GRU equations):
//   r = σ(W_ir x + b_ir + W_hr h + b_hr),  z = σ(W_iz x + b_iz + W_hz h + b_hz),
//   n = tanh(W_in x + b_in + r ⊙ (W_hn h + b_hn)),  h' = (1 − z) ⊙ n + z ⊙ h.
void FastPolicy::Gru(const GruWeights& g, bool reverse, int batch) {
  const int H = w_.gru_hidden;
  h_.setZero(H, batch);
  for (int k = 0; k < w_.m; ++k) {
    const Eigen::MatrixXf& x = seq_[reverse ? w_.m - 1 - k : k];
    gi_.noalias() = g.w_ih * x;
    gi_.colwise() += g.b_ih;
    gh_.noalias() = g.w_hh * h_;
    gh_.colwise() += g.b_hh;
    // σ(x) = (1 + tanh(x / 2)) / 2, vectorised; rows [0, H) are r, [H, 2H) are z.
    rz_ = gi_.topRows(2 * H) + gh_.topRows(2 * H);
    rz_ = (((0.5f * rz_.array()).tanh() + 1.0f) * 0.5f).matrix();
    n_ = (gi_.bottomRows(H).array() + rz_.topRows(H).array() * gh_.bottomRows(H).array()).tanh().matrix();
    // h' = (1 − z) ⊙ n + z ⊙ h = n + z ⊙ (h − n)
    if (w_.packed) h_prev_ = h_;
    h_ = (n_.array() + rz_.bottomRows(H).array() * (h_.array() - n_.array())).matrix();
    if (w_.packed) {  // a row before a robot's start is not read: its state stays as it was
      const int row = reverse ? w_.m - 1 - k : k;
      for (int b = 0; b < batch; ++b)
        if (row < start_[b]) h_.col(b) = h_prev_.col(b);
    }
  }
}

void FastPolicy::Mean(std::span<const float> obs, int batch, std::span<float> out) {
  const int D = w_.obs_dim(), H = w_.gru_hidden, S = w_.self_dim;
  if (static_cast<int>(obs.size()) < batch * D || static_cast<int>(out.size()) < batch * 2)
    throw std::invalid_argument("FastPolicy::Mean: buffer too small");
  seq_.resize(w_.m);
  for (int k = 0; k < w_.m; ++k) {
    seq_[k].resize(w_.sur_dim, batch);
    for (int b = 0; b < batch; ++b)
      for (int c = 0; c < w_.sur_dim; ++c) seq_[k](c, b) = obs[b * D + S + k * w_.sur_dim + c];
  }
  if (w_.packed) {
    // Each robot's first row that is not all zero (the padding comes first), else its last (zero) row.
    start_.assign(batch, w_.m - 1);
    for (int b = 0; b < batch; ++b)
      for (int k = 0; k < w_.m; ++k)
        if (!seq_[k].col(b).isZero(0.0f)) {
          start_[b] = k;
          break;
        }
  }
  const int G = w_.sum_merge ? H : 2 * H, F = G + S;  // GRU part of the feature, then o_self
  feat_.resize(F, batch);
  Gru(w_.forward, false, batch);
  feat_.topRows(H) = h_;
  Gru(w_.backward, true, batch);
  if (w_.sum_merge) feat_.topRows(H) += h_;
  else feat_.middleRows(H, H) = h_;
  for (int b = 0; b < batch; ++b)
    for (int c = 0; c < S; ++c) feat_(G + c, b) = obs[b * D + c];
  // LayerNorm: (x − mean) / sqrt(var + 1e-5) · weight + bias, biased variance, per robot.
  for (int b = 0; b < batch; ++b) {
    auto col = feat_.col(b);
    const float mean = col.mean();
    const float var = (col.array() - mean).square().mean();
    col = ((col.array() - mean) / std::sqrt(var + 1e-5f)).matrix().cwiseProduct(w_.ln_weight) + w_.ln_bias;
  }
  a1_.noalias() = w_.w1 * feat_;
  a1_.colwise() += w_.b1;
  if (w_.relu_actor) a1_ = a1_.array().max(0.0f);
  else a1_ = a1_.array().tanh();
  a2_.noalias() = w_.w2 * a1_;
  a2_.colwise() += w_.b2;
  if (w_.relu_actor) a2_ = a2_.array().max(0.0f);
  else a2_ = a2_.array().tanh();
  mean_.noalias() = w_.w3 * a2_;
  mean_.colwise() += w_.b3;
  if (w_.tanh_mean) mean_ = mean_.array().tanh();
  for (int b = 0; b < batch; ++b) {
    out[2 * b] = mean_(0, b);
    out[2 * b + 1] = mean_(1, b);
  }
}

}  // namespace swarmnav
