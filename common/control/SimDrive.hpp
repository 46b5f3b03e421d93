#pragma once

#include "control/DriveBackend.hpp"
#include "control/RobotSimulator.hpp"

namespace ariadne::control {

/// The simulated drive with odometry error (backend `sim`): a RobotSimulator whose odometry is
/// dead reckoning from its encoders with the configured systematic and random errors. The
/// ground truth (true pose, collisions) is available through Simulator() for evaluation only.
class SimDrive : public DriveBackend {
  public:
    SimDrive(const RobotSimConfig& config, const geometry::Pose2& T_world_robot_start,
             CollisionQuery query = {}, double start_time_s = 0.0);

    void Command(const VelocityCommand& command) override { sim_.SetCommand(command); }
    /// The simulated wheels stop at once, so the measured velocity is zero from now on.
    void Stop() override {
        sim_.Stop();
        velocity_ = {};
    }
    void Advance(double dt_s) override;
    double Now() const override { return sim_.Now(); }
    OdometryReading Odometry() const override;
    EncoderReading Encoders() const override { return sim_.Encoders(); }
    DriveFault Fault() const override;
    void ClearFault() override { sim_.ClearHalt(); }

    /// Ground truth of the simulation (never used to drive).
    const RobotSimulator& Simulator() const { return sim_; }

  protected:
    /// The pose this drive reports as odometry.
    virtual geometry::Pose2 OdometryPose() const { return sim_.OdometryPose(); }

  private:
    RobotSimulator sim_;
    VelocityCommand velocity_;
};

/// The ideal drive (backend `ideal`): the body does exactly what it is told (no wheel errors,
/// no slip) and the odometry is the true pose. Collisions are still detected.
class IdealDrive : public SimDrive {
  public:
    /// config.odometry_error is ignored (replaced by PerfectOdometry()).
    IdealDrive(const RobotSimConfig& config, const geometry::Pose2& T_world_robot_start,
               CollisionQuery query = {}, double start_time_s = 0.0);

  protected:
    geometry::Pose2 OdometryPose() const override { return Simulator().TruePose(); }
};

}  // namespace ariadne::control
