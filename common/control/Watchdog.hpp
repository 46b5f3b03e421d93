#pragma once

namespace ariadne::control {

/// Wall-clock watchdog on the writer of the active goal, for links that only carry heartbeat
/// samples: armed when a goal is accepted, kicked on each sign of life of its writer, expired when
/// no sign came for timeout_s. Its owner polls Expired() every poll period and then calls
/// DriveLoop::Stop(GoalReason::kWriterLost, ...): the robot stops at most timeout_s + poll period
/// after the writer's last sign of life (e.g. 150 ms + 50 ms = the 200 ms budget). ariadne-motor
/// itself needs no polling: DDS reports the lease's expiry as an event (components/motor).
/// Safety runs on the wall clock, never on simulated time.
class Watchdog {
  public:
    /// timeout_s: longest silence of the writer tolerated, wall-clock s.
    explicit Watchdog(double timeout_s) : timeout_s_(timeout_s) {}

    /// Starts watching (a goal was accepted) at wall time wall_now_s.
    void Arm(double wall_now_s) {
        armed_ = true;
        last_kick_s_ = wall_now_s;
    }
    /// A sign of life of the writer at wall_now_s (stale ones are ignored).
    void Kick(double wall_now_s) {
        if (armed_ && wall_now_s > last_kick_s_) last_kick_s_ = wall_now_s;
    }
    /// Stops watching (the goal ended).
    void Disarm() { armed_ = false; }
    bool Armed() const { return armed_; }
    /// Armed and silent for longer than the timeout.
    bool Expired(double wall_now_s) const {
        return armed_ && wall_now_s - last_kick_s_ > timeout_s_;
    }
    /// The tolerated silence, s.
    double TimeoutS() const { return timeout_s_; }

  private:
    double timeout_s_;
    bool armed_ = false;
    double last_kick_s_ = 0.0;
};

}  // namespace ariadne::control
