#pragma once

#include <string>

#include "control/RobotSimulator.hpp"
#include "control/VelocityCommand.hpp"
#include "geometry/Pose2.hpp"

namespace ariadne::control {

/// The drive's odometry: pose of the robot in the odometry frame (which starts at the robot's
/// start pose in the world, so odom = world = map at the start) and its measured velocity.
struct OdometryReading {
    double stamp_s = 0.0;  ///< drive time (simulated time for simulated drives), s
    geometry::Pose2 T_odom_robot;
    VelocityCommand velocity;  ///< mean over the last Advance (zero after Stop), robot frame
};

/// Why the drive refuses to move, if it does.
enum class DriveFaultKind { kNone, kCollision, kHardware };

/// The drive's fault state; a faulted drive stands and ignores commands until ClearFault().
struct DriveFault {
    DriveFaultKind kind = DriveFaultKind::kNone;
    std::string detail;  ///< kCollision: the name of the object hit; kHardware: the drive's text
};

/// What the motion executor needs from a drive: command velocities, read odometry and encoders,
/// stop at once. Simulated drives (SimDrive, IdealDrive) and a real drive implement it; the
/// motor component holds one through this interface and never knows which.
class DriveBackend {
  public:
    virtual ~DriveBackend() = default;

    /// Holds the command until the next one (robot frame, v >= 0 from the controller).
    virtual void Command(const VelocityCommand& command) = 0;
    /// Zero velocity at once, bypassing any ramp.
    virtual void Stop() = 0;
    /// Lets dt_s of drive time pass under the held command: a simulated drive integrates it; a
    /// real drive returns at once (its time passes by itself) after refreshing its readings.
    virtual void Advance(double dt_s) = 0;
    /// The drive's clock, s (simulated time for simulated drives).
    virtual double Now() const = 0;
    virtual OdometryReading Odometry() const = 0;
    virtual EncoderReading Encoders() const = 0;
    virtual DriveFault Fault() const = 0;
    /// Re-arms the drive after a fault (a new goal does this).
    virtual void ClearFault() = 0;
};

}  // namespace ariadne::control
