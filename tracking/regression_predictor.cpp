#include "tracking/regression_predictor.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <vector>

#include "tracking/quaternion_math.hpp"

namespace parallax {
namespace {

using Matrix3 = std::array<std::array<double, 3>, 3>;

// Inverse of the leading terms x terms block of the symmetric normal matrix m
// (terms = 2 or 3); nullopt when singular (all samples at one time).
std::optional<Matrix3> inverse_normal_matrix(const Matrix3& m, int terms) {
    Matrix3 inv{};
    if (terms == 2) {
        const double det = m[0][0] * m[1][1] - m[0][1] * m[1][0];
        if (!(std::abs(det) > 1e-300)) return std::nullopt;
        inv[0][0] = m[1][1] / det;
        inv[1][1] = m[0][0] / det;
        inv[0][1] = inv[1][0] = -m[0][1] / det;
        return inv;
    }
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) {
            const int r1 = (c + 1) % 3, r2 = (c + 2) % 3, c1 = (r + 1) % 3, c2 = (r + 2) % 3;
            inv[r][c] = m[r1][c1] * m[r2][c2] - m[r1][c2] * m[r2][c1];  // cofactor, transposed
        }
    const double det = m[0][0] * inv[0][0] + m[0][1] * inv[1][0] + m[0][2] * inv[2][0];
    if (!(std::abs(det) > 1e-300)) return std::nullopt;
    for (auto& row : inv)
        for (double& v : row) v /= det;
    return inv;
}

// Integral of e^{-t/T} over [0, h]: how long a rate decaying with time constant T acts.
double decayed(double h, double T) { return T > 0.0 ? T * -std::expm1(-h / T) : h; }

}  // namespace

RegressionPredictor::RegressionPredictor(std::string name, RegressionConfig config)
    : name_(std::move(name)), config_(config) {}

void RegressionPredictor::on_observe(const PoseSample& sample) {
    window_.push_back(sample);
    // Drop what fell out of the window; differences only, never absolute times.
    while (window_.size() > config_.max_samples ||
           (window_.size() > 2 && sample.t_ns - window_.front().t_ns > config_.window_ns))
        window_.pop_front();
    fit();
}

RegressionPredictor::Fit RegressionPredictor::fit_channel(const std::vector<Point>& pts, const Matrix3Ref& inv,
                                                          int terms) const {
    // Weighted least squares: beta = (X^T W X)^{-1} X^T W y, per axis at once.
    glm::dvec3 xty[3] = {glm::dvec3(0.0), glm::dvec3(0.0), glm::dvec3(0.0)};
    for (const Point& p : pts) {
        double tk = p.weight;
        for (int k = 0; k < terms; ++k, tk *= p.tau) xty[k] += tk * p.value;
    }
    glm::dvec3 beta[3] = {glm::dvec3(0.0), glm::dvec3(0.0), glm::dvec3(0.0)};
    for (int k = 0; k < terms; ++k)
        for (int j = 0; j < terms; ++j) beta[k] += inv[k][j] * xty[j];
    // Residual variance per axis, then the variance of each coefficient vector.
    double rss = 0.0, sum_w = 0.0;
    for (const Point& p : pts) {
        const glm::dvec3 model = beta[0] + beta[1] * p.tau + beta[2] * (p.tau * p.tau);
        const glm::dvec3 e = p.value - model;
        rss += p.weight * glm::dot(e, e);
        sum_w += p.weight;
    }
    const double dof = static_cast<double>(pts.size()) - terms;
    const double sigma2 = dof > 0.0 ? rss / (3.0 * sum_w) * static_cast<double>(pts.size()) / dof : 0.0;
    // Positive-part James-Stein shrinkage, b * max(0, 1 - var b / |b|^2): a coefficient
    // the data cannot tell from noise becomes zero (hold: a still head is not extrapolated
    // from sensor noise), a clear one passes almost unchanged.
    auto shrink = [&](const glm::dvec3& b, double inv_kk) {
        const double var = 3.0 * sigma2 * inv_kk * config_.shrinkage;
        const double b2 = glm::dot(b, b);
        return b2 > 0.0 ? b * std::max(0.0, 1.0 - var / b2) : b;
    };
    Fit f;
    f.velocity = shrink(beta[1], inv[1][1]);
    if (terms == 3) f.half_accel = shrink(beta[2], inv[2][2]);
    return f;
}

void RegressionPredictor::fit() {
    rotation_ = {};
    translation_ = {};
    const size_t n = window_.size();
    if (n < 2) return;
    const PoseSample& ref = window_.back();
    const glm::dquat ref_inv = glm::conjugate(ref.pose.orientation);
    std::vector<Point> rot, pos;
    rot.reserve(n);
    pos.reserve(n);
    double s[5] = {0, 0, 0, 0, 0};  // weighted sums of tau^k
    for (const PoseSample& smp : window_) {
        const double tau = static_cast<double>(smp.t_ns - ref.t_ns) * 1e-9;
        const double w = config_.recency_s > 0.0 ? std::exp(tau / config_.recency_s) : 1.0;
        rot.push_back({tau, w, quat_log(smp.pose.orientation * ref_inv)});
        pos.push_back({tau, w, smp.pose.position - ref.pose.position});
        double tk = w;
        for (int k = 0; k < 5; ++k, tk *= tau) s[k] += tk;
    }
    const int terms = config_.quadratic && n >= 4 ? 3 : 2;  // a spare sample against noise
    const Matrix3Ref m = {{{s[0], s[1], s[2]}, {s[1], s[2], s[3]}, {s[2], s[3], s[4]}}};
    const auto inv = inverse_normal_matrix(m, terms);
    if (!inv) return;
    rotation_ = fit_channel(rot, *inv, terms);
    translation_ = fit_channel(pos, *inv, terms);
}

glm::dvec3 RegressionPredictor::displacement(const Fit& f, double h) const {
    const double Ta = config_.accel_damping_s;
    // Acceleration 2c decaying with Ta, integrated twice: 2c Ta (h - Ta (1 - e^{-h/Ta})).
    const double accel_term = Ta > 0.0 ? 2.0 * Ta * (h - decayed(h, Ta)) : h * h;
    return f.velocity * decayed(h, config_.velocity_damping_s) + f.half_accel * accel_term;
}

Pose RegressionPredictor::extrapolate_last(const Pose& last, double dt_s) const {
    Pose out;
    out.position = last.position + displacement(translation_, dt_s);
    out.orientation = renormalized(quat_exp(displacement(rotation_, dt_s)) * last.orientation);
    return out;
}

void RegressionPredictor::on_reset() {
    window_.clear();
    rotation_ = {};
    translation_ = {};
}

}  // namespace parallax
