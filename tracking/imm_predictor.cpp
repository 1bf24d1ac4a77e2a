#include "tracking/imm_predictor.hpp"

#include <algorithm>
#include <cmath>

#include "tracking/quaternion_math.hpp"

namespace parallax {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The mixed covariance of one channel: sum_i w_i (P_i + spread_i), spread the outer
// product of (x_i - mean, v_i - mean, a_i - mean) averaged over the three axes.
struct ChannelMix {
    glm::dvec3 x{0.0}, v{0.0}, a{0.0};
    Covariance3 P{0.0};
};

void add_spread(Covariance3& P, double w, const glm::dvec3 d[3]) {
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) P[c][r] += w * glm::dot(d[r], d[c]) / 3.0;
}

// CV filters carry no acceleration: its row and column of the covariance are zero.
Covariance3 fit_to_model(Covariance3 P, const KinematicModel& m) {
    if (!m.acceleration)
        for (int i = 0; i < 3; ++i) P[i][2] = P[2][i] = 0.0;
    return P;
}

}  // namespace

ImmPredictor::ImmPredictor(std::string name, const ImmConfig& config)
    : name_(std::move(name)),
      config_(config),
      rotation_noise_(config.rotation_noise),
      position_noise_(config.position_noise) {
    on_reset();
}

void ImmPredictor::on_reset() {
    for (size_t j = 0; j < kImmModes; ++j) filters_[j] = PoseKalman(config_.modes[j]);
    mu_.fill(1.0 / kImmModes);
    combined_ = Pose{};
}

void ImmPredictor::start(const Pose& pose) {
    rotation_noise_.reset();
    position_noise_.reset();
    for (PoseKalman& f : filters_)
        f.start(pose, rotation_noise_.measurement_variance(), position_noise_.measurement_variance());
    mu_.fill(1.0 / kImmModes);
    combined_ = pose;
}

void ImmPredictor::mix(double dt) {
    const double stay = std::exp(-config_.switch_rate_hz * dt);
    const double leave = (1.0 - stay) / static_cast<double>(kImmModes - 1);
    const std::array<PoseKalman, kImmModes> before = filters_;
    std::array<double, kImmModes> c{};
    for (size_t j = 0; j < kImmModes; ++j) {
        for (size_t i = 0; i < kImmModes; ++i) c[j] += (i == j ? stay : leave) * mu_[i];
        const glm::dquat ref_inv = glm::conjugate(before[j].nominal().orientation);
        const glm::dvec3 ref_p = before[j].nominal().position;
        ChannelMix rot, pos;
        double w[kImmModes];
        glm::dvec3 dr[kImmModes], dp[kImmModes];
        for (size_t i = 0; i < kImmModes; ++i) {
            w[i] = (i == j ? stay : leave) * mu_[i] / c[j];
            dr[i] = quat_log(same_hemisphere(before[i].nominal().orientation, before[j].nominal().orientation) * ref_inv);
            dp[i] = before[i].nominal().position - ref_p;
            rot.x += w[i] * dr[i];
            rot.v += w[i] * before[i].rotation().velocity();
            rot.a += w[i] * before[i].rotation().acceleration();
            pos.x += w[i] * dp[i];
            pos.v += w[i] * before[i].position().velocity();
            pos.a += w[i] * before[i].position().acceleration();
        }
        for (size_t i = 0; i < kImmModes; ++i) {
            const KinematicFilter& fr = before[i].rotation();
            const KinematicFilter& fp = before[i].position();
            const glm::dvec3 sr[3] = {dr[i] - rot.x, fr.velocity() - rot.v, fr.acceleration() - rot.a};
            const glm::dvec3 sp[3] = {dp[i] - pos.x, fp.velocity() - pos.v, fp.acceleration() - pos.a};
            rot.P += w[i] * fr.covariance();
            pos.P += w[i] * fp.covariance();
            add_spread(rot.P, w[i], sr);
            add_spread(pos.P, w[i], sp);
        }
        PoseKalman& f = filters_[j];
        f.rotation().set_state(rot.v, rot.a, fit_to_model(rot.P, config_.modes[j].rotation));
        f.position().set_state(pos.v, pos.a, fit_to_model(pos.P, config_.modes[j].position));
        f.set_nominal({ref_p + pos.x, renormalized(quat_exp(rot.x) * before[j].nominal().orientation)});
    }
    mu_ = c;  // predicted mode probabilities; the likelihoods weigh them next
}

void ImmPredictor::on_observe(const PoseSample& s) {
    const auto& prev = last();
    const double dt = prev ? horizon_seconds(prev->t_ns, s.t_ns) : 0.0;
    if (!prev || dt > config_.max_gap_s) {
        start(s.pose);
        return;
    }
    mix(dt);
    const double r_rot = rotation_noise_.measurement_variance(), r_pos = position_noise_.measurement_variance();
    std::array<double, kImmModes> log_l{};
    double rot_sample = 0.0, pos_sample = 0.0;
    bool rot_gated = true, pos_gated = true;
    glm::dvec3 rot_innovation(0.0), pos_innovation(0.0);  // mu-weighted, for the whiteness test
    std::array<PoseInnovation, kImmModes> in;
    for (size_t j = 0; j < kImmModes; ++j) {
        filters_[j].propagate(dt);
        in[j] = filters_[j].update(s.pose, r_rot, r_pos);
        const ChannelInnovation& r = in[j].rotation;
        log_l[j] = -1.5 * std::log(2.0 * kPi * r.variance) - 0.5 * glm::dot(r.innovation, r.innovation) / r.variance;
    }
    // mu_j ~ c_j L_j, in logs against under/overflow; floored, then renormalised.
    const double top = *std::max_element(log_l.begin(), log_l.end());
    double sum = 0.0;
    for (size_t j = 0; j < kImmModes; ++j) sum += mu_[j] *= std::exp(log_l[j] - top);
    if (!(sum > 0.0) || !std::isfinite(sum)) mu_.fill(1.0 / kImmModes), sum = 1.0;
    double floored = 0.0;
    for (double& m : mu_) floored += m = std::max(m / sum, config_.min_probability);
    for (size_t j = 0; j < kImmModes; ++j) {
        mu_[j] /= floored;
        const ChannelInnovation& r = in[j].rotation;
        const ChannelInnovation& p = in[j].position;
        rot_sample += mu_[j] * (glm::dot(r.innovation, r.innovation) / 3.0 - (r.variance - r_rot));
        pos_sample += mu_[j] * (glm::dot(p.innovation, p.innovation) / 3.0 - (p.variance - r_pos));
        rot_gated = rot_gated && rotation_noise_.within_gate(r.innovation, r.variance);
        rot_innovation += mu_[j] * r.innovation;
        pos_innovation += mu_[j] * p.innovation;
        pos_gated = pos_gated && position_noise_.within_gate(p.innovation, p.variance);
    }
    rotation_noise_.observe_measurement(rot_sample, rot_gated, rot_innovation);
    position_noise_.observe_measurement(pos_sample, pos_gated, pos_innovation);
    combine();
}

void ImmPredictor::combine() {
    const size_t best = static_cast<size_t>(std::max_element(mu_.begin(), mu_.end()) - mu_.begin());
    const Pose& ref = filters_[best].nominal();
    glm::dvec3 dr(0.0), p(0.0);
    for (size_t j = 0; j < kImmModes; ++j) {
        const Pose& n = filters_[j].nominal();
        dr += mu_[j] * quat_log(same_hemisphere(n.orientation, ref.orientation) * glm::conjugate(ref.orientation));
        p += mu_[j] * n.position;
    }
    combined_ = {p, renormalized(quat_exp(dr) * ref.orientation)};
}

Pose ImmPredictor::extrapolate_last(const Pose& last, double dt_s) const {
    const Pose anchor = blend_poses(combined_, last, config_.anchor_to_sample);
    glm::dvec3 dr(0.0), dp(0.0);
    for (size_t j = 0; j < kImmModes; ++j) {
        dr += mu_[j] * filters_[j].rotation().displacement(dt_s);
        dp += mu_[j] * filters_[j].position().displacement(dt_s);
    }
    return {anchor.position + dp, renormalized(quat_exp(dr) * anchor.orientation)};
}

}  // namespace parallax
