#include "tracking/kinematic_filter.hpp"

#include <cmath>

namespace parallax {
namespace {

// glm matrices are indexed [column][row]; the formulas are written by rows.
glm::dmat3 from_rows(double a00, double a01, double a02, double a10, double a11, double a12, double a20, double a21,
                     double a22) {
    return glm::dmat3(a00, a10, a20, a01, a11, a21, a02, a12, a22);
}

// T (1 - e^{-dt/T}) (how long a rate decaying with T acts over dt) and e^{-dt/T};
// dt and 1 without decay.
double decayed_span(double dt, double T) { return T > 0.0 ? -T * std::expm1(-dt / T) : dt; }
double decay(double dt, double T) { return T > 0.0 ? std::exp(-dt / T) : 1.0; }

}  // namespace

KinematicFilter::KinematicFilter(const KinematicModel& model) : model_(model) { reset(0.0, 0.0, 0.0); }

void KinematicFilter::reset(double x_var, double v_var, double a_var) {
    v_ = a_ = glm::dvec3(0.0);
    P_ = from_rows(x_var, 0, 0, 0, v_var, 0, 0, 0, model_.acceleration ? a_var : 0.0);
}

glm::dmat3 KinematicFilter::transition(double dt, double Ta) const {
    const double gv = decayed_span(dt, model_.velocity_decay_s), ev = decay(dt, model_.velocity_decay_s);
    if (!model_.acceleration) return from_rows(1, gv, 0, 0, ev, 0, 0, 0, 0);
    const double va = decayed_span(dt, Ta), ea = decay(dt, Ta);
    const double ga = Ta > 0.0 ? Ta * (dt - va) : 0.5 * dt * dt;
    return from_rows(1, gv, ga, 0, ev, va, 0, 0, ea);
}

glm::dvec3 KinematicFilter::propagate(double dt, double q_scale) {
    if (!(dt > 0.0)) return glm::dvec3(0.0);  // same instant (or NaN guard): nothing moves
    const glm::dmat3 F = transition(dt, model_.accel_decay_s);
    const glm::dvec3 dx = F[1][0] * v_ + F[2][0] * a_;
    const glm::dvec3 v = F[1][1] * v_ + F[2][1] * a_;
    a_ = F[2][2] * a_;
    v_ = v;
    const double q = model_.process_noise * q_scale, d2 = dt * dt, d3 = d2 * dt;
    const glm::dmat3 Q = model_.acceleration
                             ? q * from_rows(d3 * d2 / 20, d2 * d2 / 8, d3 / 6, d2 * d2 / 8, d3 / 3, d2 / 2, d3 / 6,
                                             d2 / 2, dt)
                             : q * from_rows(d3 / 3, d2 / 2, 0, d2 / 2, dt, 0, 0, 0, 0);
    P_ = F * P_ * glm::transpose(F) + Q;
    return dx;
}

glm::dvec3 KinematicFilter::update(const glm::dvec3& z, double r) {
    // H = [1 0 0]: K = P[:,0] / S, P <- P - K P[0,:] (symmetric, so P[:,0] = P[0,:]).
    const double S = innovation_variance(r);
    if (!(S > 0.0)) return glm::dvec3(0.0);
    const glm::dvec3 col0(P_[0][0], P_[0][1], P_[0][2]);  // column 0 = row 0
    const glm::dvec3 K = col0 / S;
    glm::dmat3 P = P_;
    for (int c = 0; c < 3; ++c)
        for (int r2 = 0; r2 < 3; ++r2) P[c][r2] -= K[r2] * col0[c];
    // Re-symmetrise against rounding; a variance never goes below zero.
    P_ = 0.5 * (P + glm::transpose(P));
    for (int i = 0; i < 3; ++i) P_[i][i] = std::max(P_[i][i], 0.0);
    v_ += K[1] * z;
    if (model_.acceleration) a_ += K[2] * z;
    return K[0] * z;
}

glm::dvec3 KinematicFilter::displacement(double h) const {
    if (!(h > 0.0)) return glm::dvec3(0.0);
    const glm::dmat3 F = transition(
        h, model_.predict_accel_decay_s < 0.0 ? model_.accel_decay_s : model_.predict_accel_decay_s);
    return F[1][0] * v_ + F[2][0] * a_;
}

void KinematicFilter::set_state(const glm::dvec3& v, const glm::dvec3& a, const Covariance3& P) {
    v_ = v;
    a_ = model_.acceleration ? a : glm::dvec3(0.0);
    P_ = P;
}

}  // namespace parallax
