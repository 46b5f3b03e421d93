#include "control/VelocityLimiter.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ariadne::control {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Interval {
    double lo = -kInf;
    double hi = kInf;
};

// Values of s with lo <= s * k <= hi (k != 0), or everything / nothing for k == 0.
Interval Preimage(double k, double lo, double hi) {
    if (k > 0.0) return {lo / k, hi / k};
    if (k < 0.0) return {hi / k, lo / k};
    if (lo <= 0.0 && 0.0 <= hi) return {};
    return {kInf, -kInf};  // empty: no scale satisfies it
}

// Narrows `feasible` by `wanted`; when they do not meet, keeps the single point of `feasible`
// closest to `wanted` (the lower-priority limit is then met as closely as possible).
Interval Constrain(const Interval& feasible, const Interval& wanted, bool* exceeded) {
    if (wanted.lo > wanted.hi) {  // no scale can meet it (omega = 0 for every s): keep all
        *exceeded = true;
        return feasible;
    }
    const double lo = std::max(feasible.lo, wanted.lo);
    const double hi = std::min(feasible.hi, wanted.hi);
    if (lo <= hi) return {lo, hi};
    *exceeded = true;
    const double p = wanted.hi < feasible.lo ? feasible.lo : feasible.hi;
    return {p, p};
}

}  // namespace

std::vector<std::string> Validate(const VelocityLimits& limits) {
    std::vector<std::string> errors;
    const auto check = [&](double value, const char* name) {
        if (!(value > 0.0) || !std::isfinite(value)) {
            errors.push_back(std::string("limits.") + name + " must be > 0 and finite");
        }
    };
    check(limits.max_speed_mps, "max_speed_mps");
    check(limits.max_angular_speed_radps, "max_angular_speed_radps");
    check(limits.max_acceleration_mps2, "max_acceleration_mps2");
    check(limits.max_angular_acceleration_radps2, "max_angular_acceleration_radps2");
    return errors;
}

LimitedCommand LimitAlongPath(const VelocityLimits& limits, double u_mps, double curvature_1pm,
                              const VelocityCommand& previous, double dt_s) {
    const double w_mps = u_mps * curvature_1pm;  // omega per unit scale
    // Hard limits: |s u| <= v_max and |s u c| <= omega_max.
    Interval s{0.0, limits.max_speed_mps / u_mps};
    if (w_mps != 0.0) s.hi = std::min(s.hi, limits.max_angular_speed_radps / std::abs(w_mps));
    LimitedCommand out;
    const double s_hard = s.hi;
    // Linear then angular acceleration, each met if the higher-priority limits allow it.
    const double dv = limits.max_acceleration_mps2 * dt_s;
    const double dw = limits.max_angular_acceleration_radps2 * dt_s;
    s = Constrain(s, Preimage(u_mps, previous.v_mps - dv, previous.v_mps + dv),
                  &out.flags.acceleration_exceeded);
    s = Constrain(s, Preimage(w_mps, previous.omega_radps - dw, previous.omega_radps + dw),
                  &out.flags.acceleration_exceeded);
    out.scale = std::clamp(1.0, s.lo, s.hi);
    out.command = {out.scale * u_mps, out.scale * w_mps};
    constexpr double kRel = 1e-12;
    out.flags.speed_limited = out.command.v_mps >= limits.max_speed_mps * (1.0 - kRel);
    out.flags.turn_limited =
        std::abs(out.command.omega_radps) >= limits.max_angular_speed_radps * (1.0 - kRel);
    out.flags.acceleration_limited = out.scale != std::min(1.0, s_hard);
    return out;
}

LimitedCommand LimitRotation(const VelocityLimits& limits, double omega_radps,
                             const VelocityCommand& previous, double dt_s) {
    LimitedCommand out;
    const double w_max = limits.max_angular_speed_radps;
    const double dw = limits.max_angular_acceleration_radps2 * dt_s;
    double w = std::clamp(omega_radps, -w_max, w_max);
    out.flags.turn_limited = w != omega_radps;
    const double w_acc = std::clamp(w, previous.omega_radps - dw, previous.omega_radps + dw);
    out.flags.acceleration_limited = w_acc != w;
    w = std::clamp(w_acc, -w_max, w_max);
    // The forward speed drops to zero at once: it is at most min_speed when a turn in place starts.
    out.flags.acceleration_exceeded =
        std::abs(previous.v_mps) > limits.max_acceleration_mps2 * dt_s;
    out.command = {0.0, w};
    out.scale = omega_radps != 0.0 ? w / omega_radps : 1.0;
    return out;
}

}  // namespace ariadne::control
