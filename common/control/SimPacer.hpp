#pragma once

#include <string>
#include <vector>

namespace ariadne::control {

/// Paces simulated time against the wall clock. time_scale is simulated seconds per wall second
/// (1 = real time, 10 = ten times faster); 0 runs as fast as possible. Anchored at a pair
/// (sim, wall); re-anchor whenever the simulated clock jumps (e.g. to a newer message stamp),
/// since a jump is not time to wait for.
class SimPacer {
  public:
    /// time_scale: simulated s per wall s, >= 0 (see ValidateTimeScale); 0 = as fast as possible.
    explicit SimPacer(double time_scale) : time_scale_(time_scale) {}

    /// Pairs simulated time sim_now_s with wall time wall_now_s (at start and after clock jumps).
    void Anchor(double sim_now_s, double wall_now_s) {
        sim_anchor_s_ = sim_now_s;
        wall_anchor_s_ = wall_now_s;
    }
    /// Wall time at which sim_time_s is due (the anchor's wall time when as fast as possible).
    double WallTimeFor(double sim_time_s) const {
        if (time_scale_ <= 0.0) return wall_anchor_s_;
        return wall_anchor_s_ + (sim_time_s - sim_anchor_s_) / time_scale_;
    }
    /// How long to sleep before simulating up to sim_time_s, s (>= 0).
    double SleepFor(double sim_time_s, double wall_now_s) const {
        const double wait = WallTimeFor(sim_time_s) - wall_now_s;
        return wait > 0.0 ? wait : 0.0;
    }
    /// Simulated seconds per wall second.
    double TimeScale() const { return time_scale_; }

  private:
    double time_scale_;
    double sim_anchor_s_ = 0.0;
    double wall_anchor_s_ = 0.0;
};

/// Empty when the time scale is usable (finite, >= 0); otherwise the message.
std::vector<std::string> ValidateTimeScale(double time_scale);

}  // namespace ariadne::control
