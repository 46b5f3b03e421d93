#include "control/RobotSimulator.hpp"

#include <cmath>
#include <numbers>

#include "control/Unicycle.hpp"

namespace ariadne::control {

std::vector<std::string> Validate(const RobotSimConfig& config) {
    std::vector<std::string> errors = Validate(config.footprint);
    if (!(config.step_s > 0.0 && config.step_s <= 0.01)) {
        errors.push_back("robot.step_s must be in (0, 0.01] s");
    }
    if (!(config.wheel_radius_m > 0.0)) errors.push_back("robot.wheel_radius_m must be > 0");
    if (!(config.wheel_base_m > 0.0)) errors.push_back("robot.wheel_base_m must be > 0");
    if (config.encoder_ticks_per_rev < 1) {
        errors.push_back("robot.encoder_ticks_per_rev must be >= 1");
    }
    const OdometryErrorModel& e = config.odometry_error;
    for (double rel : {e.wheel_radius_error_left, e.wheel_radius_error_right, e.wheel_base_error}) {
        if (!(std::abs(rel) < 0.5)) {
            errors.push_back("robot.odometry_error: relative wheel errors must be in (-0.5, 0.5)");
            break;
        }
    }
    if (!(e.slip_sigma_sqrt_m >= 0.0)) {
        errors.push_back("robot.odometry_error.slip_sigma_sqrt_m must be >= 0");
    }
    return errors;
}

RobotSimulator::RobotSimulator(const RobotSimConfig& config,
                               const geometry::Pose2& T_world_robot_start, CollisionQuery query,
                               double start_time_s)
    : config_(config),
      query_(std::move(query)),
      start_time_s_(start_time_s),
      T_world_robot_(T_world_robot_start),
      T_odom_robot_(T_world_robot_start),
      rng_(config.seed) {
    // A robot placed into an object is halted from the start, and says so.
    if (Collides(T_world_robot_)) halted_ = true;
}

void RobotSimulator::SetCommand(const VelocityCommand& command) {
    if (halted_) return;
    command_ = command;
    // The motor controller converts with the nominal geometry it was configured with.
    const double half_base = 0.5 * config_.wheel_base_m;
    wheel_rate_left_radps_ =
        (command.v_mps - command.omega_radps * half_base) / config_.wheel_radius_m;
    wheel_rate_right_radps_ =
        (command.v_mps + command.omega_radps * half_base) / config_.wheel_radius_m;
}

void RobotSimulator::Stop() {
    command_ = {};
    wheel_rate_left_radps_ = 0.0;
    wheel_rate_right_radps_ = 0.0;
}

void RobotSimulator::Advance(double dt_s) {
    requested_s_ += dt_s;
    // Integer step counting: no drift however the caller slices time.
    const double kSlack = 1e-9 * config_.step_s;
    while (static_cast<double>(steps_ + 1) * config_.step_s <= requested_s_ + kSlack) Step();
}

EncoderReading RobotSimulator::Encoders() const {
    return {Now(), Ticks(wheel_angle_left_rad_), Ticks(wheel_angle_right_rad_)};
}

std::int64_t RobotSimulator::Ticks(double wheel_angle_rad) const {
    const double revs = wheel_angle_rad / (2.0 * std::numbers::pi);
    return static_cast<std::int64_t>(std::floor(revs * config_.encoder_ticks_per_rev));
}

bool RobotSimulator::Collides(const geometry::Pose2& T_world_robot) {
    if (!query_) return false;
    const auto hit = query_(FootprintBox(config_.footprint, T_world_robot));
    if (!hit) return false;
    collisions_.push_back({Now(), *hit, T_world_robot_});
    return true;
}

void RobotSimulator::Step() {
    ++steps_;
    if (halted_ || (wheel_rate_left_radps_ == 0.0 && wheel_rate_right_radps_ == 0.0)) return;
    const double dt = config_.step_s;
    const double d_angle_left = wheel_rate_left_radps_ * dt;
    const double d_angle_right = wheel_rate_right_radps_ * dt;
    // True ground distances of the wheels: true radii plus slip with variance k^2 |d|.
    const OdometryErrorModel& err = config_.odometry_error;
    double d_left = config_.wheel_radius_m * (1.0 + err.wheel_radius_error_left) * d_angle_left;
    double d_right = config_.wheel_radius_m * (1.0 + err.wheel_radius_error_right) * d_angle_right;
    if (err.slip_sigma_sqrt_m > 0.0) {
        std::normal_distribution<double> unit(0.0, 1.0);
        d_left += err.slip_sigma_sqrt_m * std::sqrt(std::abs(d_left)) * unit(rng_);
        d_right += err.slip_sigma_sqrt_m * std::sqrt(std::abs(d_right)) * unit(rng_);
    }
    const double true_base = config_.wheel_base_m * (1.0 + err.wheel_base_error);
    const double ds = 0.5 * (d_left + d_right);
    const double dyaw = (d_right - d_left) / true_base;
    const geometry::Pose2 next = MoveAlongArc(T_world_robot_, ds, dyaw);
    if (Collides(next)) {  // the body stops at its last free pose, the wheels with it
        halted_ = true;
        Stop();
        return;
    }
    T_world_robot_ = next;
    true_path_m_ += std::abs(ds);
    true_rotation_rad_ += std::abs(dyaw);
    // Odometry: quantised encoder increments through the nominal geometry.
    const std::int64_t left0 = Ticks(wheel_angle_left_rad_), right0 = Ticks(wheel_angle_right_rad_);
    wheel_angle_left_rad_ += d_angle_left;
    wheel_angle_right_rad_ += d_angle_right;
    const double rad_per_tick = 2.0 * std::numbers::pi / config_.encoder_ticks_per_rev;
    const double m_left = static_cast<double>(Ticks(wheel_angle_left_rad_) - left0) * rad_per_tick *
                          config_.wheel_radius_m;
    const double m_right = static_cast<double>(Ticks(wheel_angle_right_rad_) - right0) *
                           rad_per_tick * config_.wheel_radius_m;
    const double ds_odo = 0.5 * (m_left + m_right);
    const double dyaw_odo = (m_right - m_left) / config_.wheel_base_m;
    T_odom_robot_ = MoveAlongArc(T_odom_robot_, ds_odo, dyaw_odo);
}

}  // namespace ariadne::control
