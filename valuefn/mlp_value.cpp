// SPDX-License-Identifier: MIT
#include "valuefn/mlp_value.h"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cmath>
#include <random>
#include <sstream>
#include <thread>

namespace rc2d::valuefn {

namespace {
using MatMap = Eigen::Map<Eigen::MatrixXd>;
using CMatMap = Eigen::Map<const Eigen::MatrixXd>;
using CVecMap = Eigen::Map<const Eigen::VectorXd>;

}  // namespace

// exp(-z) by Cody-Waite range reduction (-z = n ln2 + r, |r| <= ln2/2) and Cephes' rational
// approximation of exp(r) (Moshier, Cephes Math Library, exp.c; within about 1 ulp), scaled by
// 2^n built from the exponent bits. Branch-free and without a library call, so the compiler
// vectorises it across a layer's units (std::exp is a scalar call: it was two thirds of a
// batched evaluation). Inputs beyond +-708 are clamped: the sigmoid is then 0 or 1 to within
// 1e-307. (valuefn/CMakeLists.txt builds this file with -fno-trapping-math, without which GCC
// does not if-convert the clamp and so does not vectorise the loop; it changes no value.)
namespace {
[[gnu::always_inline]] inline double sigmoid(double z) {
    constexpr double kLog2e = 1.4426950408889634074;
    constexpr double kLn2Hi = 6.93145751953125e-1, kLn2Lo = 1.42860682030941723212e-6;
    constexpr double kRound = 6755399441055744.0;  // 1.5 * 2^52: x + kRound rounds x to an integer
    const double x = std::min(std::max(-z, -708.0), 708.0);
    const double t = x * kLog2e + kRound;
    const double n = t - kRound;
    const double r = (x - n * kLn2Hi) - n * kLn2Lo;
    const double rr = r * r;
    const double p = r * ((1.26177193074810590878e-4 * rr + 3.02994407707441961300e-2) * rr +
                          9.99999999999999999910e-1);
    const double q = ((3.00198505138664455042e-6 * rr + 2.52448340349684104192e-3) * rr +
                      2.27265548208155028766e-1) * rr + 2.00000000000000000009e0;
    const double er = 1.0 + 2.0 * (p / (q - p));
    // 2^n: t's low mantissa bits hold n (|n| <= 1022 here), moved into the exponent field.
    const std::int64_t bits = std::bit_cast<std::int64_t>(t) - std::bit_cast<std::int64_t>(kRound);
    const double scale = std::bit_cast<double>((bits + 1023) << 52);
    return 1.0 / (1.0 + er * scale);
}
}  // namespace

double mlpSigmoid(double z) { return sigmoid(z); }

MlpValue::MlpValue(Config c) : cfg_(std::move(c)) {
    if (cfg_.layers.size() < 2) cfg_.layers = {6, 24, 1};
    cfg_.layers.back() = 1;
    std::size_t total = 0;
    for (std::size_t l = 0; l + 1 < cfg_.layers.size(); ++l) {
        offsets_.push_back(total);
        total += static_cast<std::size_t>(cfg_.layers[l + 1] * (cfg_.layers[l] + 1));
    }
    params_.assign(total, 0.0);
    std::mt19937_64 gen(cfg_.seed);
    for (std::size_t l = 0; l + 1 < cfg_.layers.size(); ++l) {
        const double r =
            cfg_.init_range > 0.0 ? cfg_.init_range : 1.0 / std::sqrt(double(cfg_.layers[l]));
        std::uniform_real_distribution<double> u(-r, r);
        const std::size_t end = l + 2 < cfg_.layers.size() ? offsets_[l + 1] : total;
        for (std::size_t i = offsets_[l]; i < end; ++i) params_[i] = u(gen);
    }
    step_.assign(total, rprop_.delta_init);
    prev_grad_.assign(total, 0.0);
}

namespace {

// The forward pass for C states at a time, activations stored unit-major (unit o of state c at
// o * C + c). Every element is b[o] + W[o,0] * x0 + W[o,1] * x1 + ... summed in the order
// i = 0, 1, ... and then the sigmoid, the same operations on the same doubles for any C, so a
// state's value does not depend on the batch it is in. The kernels are also built for AVX2
// where the compiler can (target_clones: chosen at load time; AVX2 without FMA, so no
// contraction changes a rounding).
#if defined(__GNUC__) && defined(__x86_64__) && !defined(__SANITIZE_ADDRESS__)
#define RC2D_MLP_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define RC2D_MLP_CLONES
#endif

constexpr int kMaxWidth = 512;    // fromPayload's limit on a layer's width
constexpr int kBatchCols = 8;     // states per pass of the batch kernel
constexpr int kBatchWidth = 128;  // widest layer the batch kernel holds on the stack

template <int C>
[[gnu::always_inline]] inline void layerBody(const double* W, const double* b, int ni, int no,
                                            const double* in, double* out, bool hidden) {
    int o = 0;
    for (; o + 4 <= no; o += 4) {  // four units at once: each input value is loaded once
        double acc[4][C];
        for (int r = 0; r < 4; ++r)
            for (int c = 0; c < C; ++c) acc[r][c] = b[o + r];
        for (int i = 0; i < ni; ++i) {
            const double* w = W + static_cast<std::ptrdiff_t>(i) * no + o;  // column-major no x ni
            const double* x = in + static_cast<std::ptrdiff_t>(i) * C;
            for (int r = 0; r < 4; ++r)
                for (int c = 0; c < C; ++c) acc[r][c] += w[r] * x[c];
        }
        for (int r = 0; r < 4; ++r)
            for (int c = 0; c < C; ++c) out[(o + r) * C + c] = acc[r][c];
    }
    for (; o < no; ++o) {
        double acc[C];
        for (int c = 0; c < C; ++c) acc[c] = b[o];
        for (int i = 0; i < ni; ++i) {
            const double w = W[static_cast<std::ptrdiff_t>(i) * no + o];
            for (int c = 0; c < C; ++c) acc[c] += w * in[i * C + c];
        }
        for (int c = 0; c < C; ++c) out[o * C + c] = acc[c];
    }
    if (hidden)
        for (int k = 0; k < no * C; ++k) out[k] = sigmoid(out[k]);
}

RC2D_MLP_CLONES void layer1(const double* W, const double* b, int ni, int no, const double* in,
                            double* out, bool hidden) {
    layerBody<1>(W, b, ni, no, in, out, hidden);
}

RC2D_MLP_CLONES void layerBatch(const double* W, const double* b, int ni, int no,
                                const double* in, double* out, bool hidden) {
    layerBody<kBatchCols>(W, b, ni, no, in, out, hidden);
}

}  // namespace

double MlpValue::evaluate(std::span<const double> x) const {
    // One state through the same kernel as evaluateBatch (C = 1); two stack buffers, no
    // allocation.
    double buf_a[kMaxWidth], buf_b[kMaxWidth];
    const int in0 = cfg_.layers[0];
    for (int i = 0; i < in0; ++i) buf_a[i] = x[static_cast<std::size_t>(i)];
    double* in = buf_a;
    double* out = buf_b;
    const std::size_t L = cfg_.layers.size() - 1;
    for (std::size_t l = 0; l < L; ++l) {
        layer1(&params_[wOffset(l)], &params_[bOffset(l)], cfg_.layers[l], cfg_.layers[l + 1], in,
               out, l + 1 < L);
        std::swap(in, out);
    }
    return cfg_.output_offset + cfg_.output_scale * in[0];
}

void MlpValue::evaluateBatch(std::span<const double> xs, std::span<double> out) const {
    const auto d = static_cast<std::size_t>(cfg_.layers[0]);
    const std::size_t n = out.size();
    if (*std::max_element(cfg_.layers.begin(), cfg_.layers.end()) > kBatchWidth) {
        for (std::size_t r = 0; r < n; ++r) out[r] = evaluate(xs.subspan(r * d, d));
        return;
    }
    double buf_a[kBatchWidth * kBatchCols], buf_b[kBatchWidth * kBatchCols];
    const std::size_t L = cfg_.layers.size() - 1;
    constexpr auto C = static_cast<std::size_t>(kBatchCols);
    for (std::size_t r0 = 0; r0 < n; r0 += C) {
        // A last, partial pass repeats its last state in the unused columns (their values are
        // dropped; each column's arithmetic is independent of the others).
        const std::size_t m = std::min(C, n - r0);
        for (std::size_t c = 0; c < C; ++c) {
            const std::size_t row = r0 + std::min(c, m - 1);
            for (std::size_t i = 0; i < d; ++i) buf_a[i * C + c] = xs[row * d + i];
        }
        double* in = buf_a;
        double* o = buf_b;
        for (std::size_t l = 0; l < L; ++l) {
            layerBatch(&params_[wOffset(l)], &params_[bOffset(l)], cfg_.layers[l],
                       cfg_.layers[l + 1], in, o, l + 1 < L);
            std::swap(in, o);
        }
        for (std::size_t c = 0; c < m; ++c) out[r0 + c] = cfg_.output_offset + cfg_.output_scale * in[c];
    }
}

/// One thread's columns [c0, c1) of the data: its inputs (a copy, constant over the fit), the
/// activations of every layer, the deltas of every layer and its gradient.
struct MlpChunk {
    Eigen::Index c0 = 0, c1 = 0;
    std::vector<Eigen::MatrixXd> act;    ///< act[0]: the inputs; act[l+1]: layer l's output
    std::vector<Eigen::MatrixXd> delta;  ///< delta[l]: d(sse)/d(net input of layer l)
    Eigen::MatrixXd back;                ///< W^T delta, before the sigmoid's derivative
    std::vector<double> grad;
    double sse = 0.0;
};

struct MlpValue::GradWorkspace {
    Eigen::VectorXd yn;  ///< targets in net units
    Eigen::Index n = 0;
    std::vector<MlpChunk> chunks;
};

MlpValue::GradWorkspace MlpValue::makeWorkspace(const Eigen::MatrixXd& X, const Eigen::VectorXd& y,
                                                int threads) const {
    GradWorkspace ws;
    ws.n = X.rows();
    ws.yn = (y.array() - cfg_.output_offset) / cfg_.output_scale;
    const Eigen::Index N = ws.n;
    threads = std::max(1, std::min<int>(threads, static_cast<int>(N / 256) + 1));
    const std::size_t L = cfg_.layers.size() - 1;
    ws.chunks.resize(static_cast<std::size_t>(threads));
    for (int t = 0; t < threads; ++t) {
        MlpChunk& ch = ws.chunks[static_cast<std::size_t>(t)];
        ch.c0 = N * t / threads;
        ch.c1 = N * (t + 1) / threads;
        const Eigen::Index n = ch.c1 - ch.c0;
        ch.act.resize(L + 1);
        ch.act[0] = X.middleRows(ch.c0, n).transpose();
        ch.delta.resize(L);
        for (std::size_t l = 0; l < L; ++l) {
            ch.act[l + 1].resize(cfg_.layers[l + 1], n);
            ch.delta[l].resize(cfg_.layers[l + 1], n);
        }
        ch.grad.assign(params_.size(), 0.0);
    }
    return ws;
}

double MlpValue::chunkGradient(GradWorkspace& ws, std::size_t t) const {
    MlpChunk& ch = ws.chunks[t];
    const std::size_t L = cfg_.layers.size() - 1;
    const Eigen::Index n = ch.c1 - ch.c0;
    auto& act = ch.act;
    for (std::size_t l = 0; l < L; ++l) {
        CMatMap W(&params_[wOffset(l)], cfg_.layers[l + 1], cfg_.layers[l]);
        CVecMap b(&params_[bOffset(l)], cfg_.layers[l + 1]);
        act[l + 1].noalias() = W * act[l];
        act[l + 1].colwise() += b;
        if (l + 1 < L) act[l + 1] = act[l + 1].unaryExpr([](double z) { return sigmoid(z); });
    }
    // d(sum of squared errors)/d(net output) = 2*(out - y).
    Eigen::MatrixXd& out_delta = ch.delta[L - 1];
    out_delta = act[L] - ws.yn.segment(ch.c0, n).transpose();
    const double sse = out_delta.squaredNorm();
    out_delta *= 2.0;
    std::vector<double>& grad = ch.grad;
    std::fill(grad.begin(), grad.end(), 0.0);
    for (std::size_t l = L; l-- > 0;) {
        const Eigen::MatrixXd& delta = ch.delta[l];
        MatMap gW(&grad[wOffset(l)], cfg_.layers[l + 1], cfg_.layers[l]);
        Eigen::Map<Eigen::VectorXd> gb(&grad[bOffset(l)], cfg_.layers[l + 1]);
        gW.noalias() = delta * act[l].transpose();
        gb = delta.rowwise().sum();
        if (l > 0) {
            CMatMap W(&params_[wOffset(l)], cfg_.layers[l + 1], cfg_.layers[l]);
            ch.back.noalias() = W.transpose() * delta;
            ch.delta[l - 1] = ch.back.cwiseProduct(act[l].cwiseProduct((1.0 - act[l].array()).matrix()));
        }
    }
    return sse;
}

double MlpValue::gradient(GradWorkspace& ws, std::vector<double>& grad) const {
    const auto threads = ws.chunks.size();
    auto work = [&](std::size_t t) { ws.chunks[t].sse = chunkGradient(ws, t); };
    std::vector<std::thread> pool;
    for (std::size_t t = 1; t < threads; ++t) pool.emplace_back(work, t);
    work(0);
    for (auto& th : pool) th.join();
    // Summed in chunk order so the result depends only on the thread count.
    grad.assign(params_.size(), 0.0);
    double total = 0.0;
    const double s2 = cfg_.output_scale * cfg_.output_scale;
    for (const MlpChunk& ch : ws.chunks) {
        total += ch.sse;
        for (std::size_t i = 0; i < grad.size(); ++i) grad[i] += ch.grad[i];
    }
    const auto N = static_cast<double>(ws.n);
    for (double& v : grad) v *= s2 / N;
    return total * s2 / N;
}

double MlpValue::lossAndGradient(const Eigen::MatrixXd& X, const Eigen::VectorXd& y,
                                 std::vector<double>& grad, int threads) const {
    GradWorkspace ws = makeWorkspace(X, y, threads);
    return gradient(ws, grad);
}

FitReport MlpValue::fit(const Eigen::MatrixXd& X, const Eigen::VectorXd& y, const FitOptions& opt) {
    FitReport rep;
    if (X.rows() == 0) return rep;
    std::vector<double> grad;
    GradWorkspace ws = makeWorkspace(X, y, opt.threads);
    double loss = gradient(ws, grad);
    rep.initial_mse = loss;
    for (int e = 0; e < opt.epochs; ++e) {
        if (opt.stop && opt.stop()) break;
        // iRprop-: grow the step while the gradient keeps its sign; on a sign change shrink it
        // and skip this update (zeroing the stored gradient).
        for (std::size_t i = 0; i < params_.size(); ++i) {
            const double s = grad[i] * prev_grad_[i];
            if (s > 0.0) {
                step_[i] = std::min(step_[i] * rprop_.eta_plus, rprop_.delta_max);
            } else if (s < 0.0) {
                step_[i] = std::max(step_[i] * rprop_.eta_minus, rprop_.delta_min);
                grad[i] = 0.0;
            }
            if (grad[i] > 0.0) params_[i] -= step_[i];
            else if (grad[i] < 0.0) params_[i] += step_[i];
            prev_grad_[i] = grad[i];
        }
        rep.epochs = e + 1;
        loss = gradient(ws, grad);
        if (loss <= opt.target_mse) break;
    }
    rep.final_mse = loss;
    return rep;
}

void MlpValue::update(std::span<const double> x, double target, double rate) {
    Eigen::MatrixXd X(1, cfg_.layers[0]);
    for (int i = 0; i < cfg_.layers[0]; ++i) X(0, i) = x[static_cast<std::size_t>(i)];
    Eigen::VectorXd y(1);
    y(0) = target;
    std::vector<double> grad;
    lossAndGradient(X, y, grad, 1);
    const double a = rate > 0.0 ? rate : 0.01;
    // The gradient is in target units squared; divide by scale^2 so the step is scale-free.
    const double s = a / (cfg_.output_scale * cfg_.output_scale);
    for (std::size_t i = 0; i < params_.size(); ++i) params_[i] -= s * grad[i];
}

void MlpValue::savePayload(ByteWriter& w) const {
    w.put<std::uint32_t>(static_cast<std::uint32_t>(cfg_.layers.size()));
    for (int n : cfg_.layers) w.put<std::int32_t>(n);
    w.put<double>(cfg_.output_offset);
    w.put<double>(cfg_.output_scale);
    w.put<std::uint64_t>(cfg_.seed);
    w.put<double>(cfg_.init_range);
    w.putDoubles(params_);
    w.putDoubles(step_);
    w.putDoubles(prev_grad_);
}

Result<std::unique_ptr<MlpValue>> MlpValue::fromPayload(ByteReader& r) {
    using R = Result<std::unique_ptr<MlpValue>>;
    Config c;
    const auto nl = r.get<std::uint32_t>();
    if (r.failed() || nl < 2 || nl > 16) return R::error("mlp: bad layer count");
    c.layers.resize(nl);
    for (auto& n : c.layers) {
        n = r.get<std::int32_t>();
        if (n < 1 || n > 512) return R::error("mlp: bad layer width");
    }
    if (c.layers.back() != 1) return R::error("mlp: output layer must have one unit");
    c.output_offset = r.get<double>();
    c.output_scale = r.get<double>();
    c.seed = r.get<std::uint64_t>();
    c.init_range = r.get<double>();
    if (r.failed()) return R::error("mlp: truncated header");
    auto m = std::make_unique<MlpValue>(c);
    auto p = r.getDoubles(m->params_.size());
    auto s = r.getDoubles(m->params_.size());
    auto g = r.getDoubles(m->params_.size());
    if (r.failed() || p.size() != m->params_.size() || s.size() != p.size() || g.size() != p.size())
        return R::error("mlp: weight arrays truncated or of the wrong size");
    m->params_ = std::move(p);
    m->step_ = std::move(s);
    m->prev_grad_ = std::move(g);
    return R(std::move(m));
}

std::string MlpValue::describe() const {
    std::ostringstream s;
    s << "mlp ";
    for (std::size_t i = 0; i < cfg_.layers.size(); ++i) s << (i ? "-" : "") << cfg_.layers[i];
    s << " sigmoid (" << params_.size() << " weights)";
    return s.str();
}

}  // namespace rc2d::valuefn
