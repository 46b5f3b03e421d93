#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "control/CollisionQuery.hpp"
#include "control/Footprint.hpp"
#include "control/VelocityCommand.hpp"
#include "geometry/Pose2.hpp"

namespace ariadne::control {

/// How the real robot differs from the model its odometry assumes. Systematic errors are the
/// true wheel radii and wheel base relative to the nominal ones; random slip adds to each wheel's
/// ground distance d a zero-mean normal error of variance k^2 |d| (Chong & Kleeman 1997), so the
/// error does not depend on the simulation step. Defaults: an uncalibrated but sound drive.
struct OdometryErrorModel {
    double wheel_radius_error_left = 0.001;    ///< r_true = r_nominal (1 + this), relative
    double wheel_radius_error_right = -0.001;  ///< r_true = r_nominal (1 + this), relative
    double wheel_base_error = 0.01;            ///< b_true = b_nominal (1 + this), relative
    double slip_sigma_sqrt_m = 0.005;  ///< k: slip std of a wheel after d metres is k sqrt(d)
};

/// An odometry model with no error at all.
inline OdometryErrorModel PerfectOdometry() { return {0.0, 0.0, 0.0, 0.0}; }

/// The simulated differential drive. Nominal parameters are what the odometry believes.
struct RobotSimConfig {
    double step_s = 0.001;             ///< fixed integration step of simulated time, s
    double wheel_radius_m = 0.1;       ///< nominal wheel radius, m
    double wheel_base_m = 0.5;         ///< nominal distance between the wheels, m
    int encoder_ticks_per_rev = 4096;  ///< encoder resolution per wheel turn
    OdometryErrorModel odometry_error;
    RobotFootprint footprint;
    std::uint64_t seed = 1;  ///< slip noise seed (runs are reproducible)
};

/// Empty when usable; otherwise one message per bad field.
std::vector<std::string> Validate(const RobotSimConfig& config);

/// A collision of the true body with an object of the world.
struct CollisionEvent {
    double stamp_s = 0.0;           ///< simulated time, s
    std::string object_name;        ///< as the collision query named it
    geometry::Pose2 T_world_robot;  ///< true pose where the robot stopped (last free pose)
};

/// Absolute encoder counts of both wheels.
struct EncoderReading {
    double stamp_s = 0.0;
    std::int64_t left_ticks = 0;
    std::int64_t right_ticks = 0;
};

/// Unicycle (differential drive) simulation at a fixed step of simulated time. Commands are
/// turned into wheel speeds with the nominal parameters; the body moves with the true ones plus
/// slip; the odometry integrates the quantised encoder counts with the nominal ones. The true
/// pose is the simulation's ground truth (world frame); the odometry starts at the start pose
/// (odom = world at the start). After each step the true body is checked against the world:
/// a collision undoes the step, is recorded with the object's name, and halts the robot (every
/// command is ignored) until ClearHalt(). Not thread-safe.
class RobotSimulator {
  public:
    RobotSimulator(const RobotSimConfig& config, const geometry::Pose2& T_world_robot_start,
                   CollisionQuery query = {}, double start_time_s = 0.0);

    /// Holds this command from now on (ignored while halted).
    void SetCommand(const VelocityCommand& command);
    /// Zero wheel speeds at once.
    void Stop();
    /// Lets dt_s of simulated time pass in whole steps; a remainder carries over to the next call,
    /// so the motion does not depend on how the caller slices time.
    void Advance(double dt_s);

    /// Simulated time of the last whole step, s.
    double Now() const { return start_time_s_ + static_cast<double>(steps_) * config_.step_s; }
    /// Ground truth: the true pose, world frame.
    const geometry::Pose2& TruePose() const { return T_world_robot_; }
    /// Dead reckoning from the encoders, odometry frame (= world frame at the start).
    const geometry::Pose2& OdometryPose() const { return T_odom_robot_; }
    /// The command held now (zero after Stop or a collision).
    const VelocityCommand& Command() const { return command_; }
    /// Absolute encoder counts now.
    EncoderReading Encoders() const;

    /// Stopped by a collision; commands are ignored until ClearHalt().
    bool Halted() const { return halted_; }
    void ClearHalt() { halted_ = false; }
    /// Every collision so far, oldest first.
    const std::vector<CollisionEvent>& Collisions() const { return collisions_; }

    /// Distance and absolute rotation the true body travelled, m and rad.
    double TruePathLength() const { return true_path_m_; }
    double TrueRotation() const { return true_rotation_rad_; }
    /// The configuration the simulator was built with.
    const RobotSimConfig& Config() const { return config_; }

  private:
    void Step();
    bool Collides(const geometry::Pose2& T_world_robot);
    std::int64_t Ticks(double wheel_angle_rad) const;

    RobotSimConfig config_;
    CollisionQuery query_;
    double start_time_s_;
    std::int64_t steps_ = 0;
    double requested_s_ = 0.0;
    geometry::Pose2 T_world_robot_;
    geometry::Pose2 T_odom_robot_;
    VelocityCommand command_;
    double wheel_rate_left_radps_ = 0.0;
    double wheel_rate_right_radps_ = 0.0;
    double wheel_angle_left_rad_ = 0.0;
    double wheel_angle_right_rad_ = 0.0;
    bool halted_ = false;
    std::vector<CollisionEvent> collisions_;
    double true_path_m_ = 0.0;
    double true_rotation_rad_ = 0.0;
    std::mt19937_64 rng_;
};

}  // namespace ariadne::control
