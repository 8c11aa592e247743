// SPDX-License-Identifier: MIT
#include "valuefn/mlp_value.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>
#include <thread>

namespace rc2d::valuefn {

namespace {
using MatMap = Eigen::Map<Eigen::MatrixXd>;
using CMatMap = Eigen::Map<const Eigen::MatrixXd>;
using CVecMap = Eigen::Map<const Eigen::VectorXd>;

inline double sigmoid(double z) { return 1.0 / (1.0 + std::exp(-z)); }
}  // namespace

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

double MlpValue::evaluate(std::span<const double> x) const {
    // Hot path of the greedy lookahead: raw loops over two small stack buffers, no allocation.
    constexpr int kMaxWidth = 512;
    double buf_a[kMaxWidth], buf_b[kMaxWidth];
    const int in0 = cfg_.layers[0];
    for (int i = 0; i < in0; ++i) buf_a[i] = x[static_cast<std::size_t>(i)];
    double* in = buf_a;
    double* out = buf_b;
    const std::size_t L = cfg_.layers.size() - 1;
    for (std::size_t l = 0; l < L; ++l) {
        const int ni = cfg_.layers[l], no = cfg_.layers[l + 1];
        const double* W = &params_[wOffset(l)];  // column-major no x ni
        const double* b = &params_[bOffset(l)];
        for (int o = 0; o < no; ++o) out[o] = b[o];
        for (int i = 0; i < ni; ++i) {
            const double xi = in[i];
            const double* col = W + static_cast<std::ptrdiff_t>(i) * no;
            for (int o = 0; o < no; ++o) out[o] += col[o] * xi;
        }
        if (l + 1 < L)
            for (int o = 0; o < no; ++o) out[o] = sigmoid(out[o]);
        std::swap(in, out);
    }
    return cfg_.output_offset + cfg_.output_scale * in[0];
}

double MlpValue::chunkGradient(const Eigen::MatrixXd& Xt, const Eigen::VectorXd& yn,
                               Eigen::Index c0, Eigen::Index c1, std::vector<double>& grad) const {
    const std::size_t L = cfg_.layers.size() - 1;
    const Eigen::Index n = c1 - c0;
    std::vector<Eigen::MatrixXd> act(L + 1);
    act[0] = Xt.middleCols(c0, n);
    for (std::size_t l = 0; l < L; ++l) {
        CMatMap W(&params_[wOffset(l)], cfg_.layers[l + 1], cfg_.layers[l]);
        CVecMap b(&params_[bOffset(l)], cfg_.layers[l + 1]);
        act[l + 1] = (W * act[l]).colwise() + b;
        if (l + 1 < L) act[l + 1] = act[l + 1].unaryExpr([](double z) { return sigmoid(z); });
    }
    // d(sum of squared errors)/d(net output) = 2*(out - y).
    Eigen::MatrixXd delta = act[L] - yn.segment(c0, n).transpose();
    const double sse = delta.squaredNorm();
    delta *= 2.0;
    grad.assign(params_.size(), 0.0);
    for (std::size_t l = L; l-- > 0;) {
        MatMap gW(&grad[wOffset(l)], cfg_.layers[l + 1], cfg_.layers[l]);
        Eigen::Map<Eigen::VectorXd> gb(&grad[bOffset(l)], cfg_.layers[l + 1]);
        gW.noalias() = delta * act[l].transpose();
        gb = delta.rowwise().sum();
        if (l > 0) {
            CMatMap W(&params_[wOffset(l)], cfg_.layers[l + 1], cfg_.layers[l]);
            Eigen::MatrixXd back = W.transpose() * delta;
            delta = back.cwiseProduct(act[l].cwiseProduct((1.0 - act[l].array()).matrix()));
        }
    }
    return sse;
}

double MlpValue::lossAndGradient(const Eigen::MatrixXd& X, const Eigen::VectorXd& y,
                                 std::vector<double>& grad, int threads) const {
    const Eigen::MatrixXd Xt = X.transpose();
    const Eigen::VectorXd yn = (y.array() - cfg_.output_offset) / cfg_.output_scale;
    const Eigen::Index N = X.rows();
    threads = std::max(1, std::min<int>(threads, static_cast<int>(N / 256) + 1));
    std::vector<std::vector<double>> g(static_cast<std::size_t>(threads));
    std::vector<double> sse(static_cast<std::size_t>(threads), 0.0);
    auto work = [&](int t) {
        const Eigen::Index c0 = N * t / threads, c1 = N * (t + 1) / threads;
        sse[static_cast<std::size_t>(t)] = chunkGradient(Xt, yn, c0, c1, g[static_cast<std::size_t>(t)]);
    };
    std::vector<std::thread> pool;
    for (int t = 1; t < threads; ++t) pool.emplace_back(work, t);
    work(0);
    for (auto& th : pool) th.join();
    // Summed in chunk order so the result depends only on the thread count.
    grad.assign(params_.size(), 0.0);
    double total = 0.0;
    const double s2 = cfg_.output_scale * cfg_.output_scale;
    for (int t = 0; t < threads; ++t) {
        total += sse[static_cast<std::size_t>(t)];
        for (std::size_t i = 0; i < grad.size(); ++i) grad[i] += g[static_cast<std::size_t>(t)][i];
    }
    for (double& v : grad) v *= s2 / static_cast<double>(N);
    return total * s2 / static_cast<double>(N);
}

FitReport MlpValue::fit(const Eigen::MatrixXd& X, const Eigen::VectorXd& y, const FitOptions& opt) {
    FitReport rep;
    if (X.rows() == 0) return rep;
    std::vector<double> grad;
    double loss = lossAndGradient(X, y, grad, opt.threads);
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
        loss = lossAndGradient(X, y, grad, opt.threads);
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
