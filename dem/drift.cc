#include "dem/drift.h"

#include "dem/input_error.h"
#include "dem/system.h"

#include <cmath>

namespace floe::dem
{
  namespace
  {
    /// theta - sin(theta) for theta >= 0, without the cancellation of the difference at small
    /// theta (below 0.1, its series to theta^9: a relative 1e-15 there).
    double
    theta_minus_sine(const double theta)
    {
      if (theta >= 0.1)
        return theta - std::sin(theta);
      const double t2 = theta * theta;
      return theta * t2 / 6.0 * (1.0 - t2 / 20.0 * (1.0 - t2 / 42.0 * (1.0 - t2 / 72.0)));
    }
  } // namespace

  void
  DriftSchedule::check(const std::string &section) const
  {
    require_non_negative(section + "/drift speed", speed, "m/s");
    require_in_range(section + "/drift ramp time", ramp_time, "s", 0.0, Bound::closed, 1.0e3, Bound::closed);
  }

  double
  DriftSchedule::speed_at(const double t) const
  {
    if (t >= ramp_time)
      return speed;
    return 0.5 * speed * (1.0 - std::cos(M_PI * std::max(t, 0.0) / ramp_time));
  }

  double
  DriftSchedule::drift_at(const double t) const
  {
    if (t >= ramp_time)
      return speed * (t - 0.5 * ramp_time);
    return 0.5 * speed * ramp_time / M_PI * theta_minus_sine(M_PI * std::max(t, 0.0) / ramp_time);
  }

  double
  DriftSchedule::time_to_drift(const double distance) const
  {
    require_positive("drift speed (to reach a drift)", speed, "m/s");
    require_non_negative("drift distance", distance, "m");
    if (distance == 0.0)
      return 0.0;
    if (distance >= 0.5 * speed * ramp_time)
      return distance / speed + 0.5 * ramp_time;
    // drift_at() is monotone on [0, T]: bisection to a femtosecond's share of the ramp.
    double low = 0.0, high = ramp_time;
    for (int i = 0; i < 60; ++i)
      {
        const double mid = 0.5 * (low + high);
        (drift_at(mid) < distance ? low : high) = mid;
      }
    return 0.5 * (low + high);
  }

  DriftRamp::DriftRamp(DriftSchedule schedule, std::optional<WaterParameters> water_following)
    : schedule_(schedule)
    , water_following_(std::move(water_following))
  {}

  void
  DriftRamp::drive(System &system)
  {
    const double t = system.time(), dt = system.time_step();
    if (t > full_speed_set_at_)
      return;
    if (t >= schedule_.ramp_time)
      full_speed_set_at_ = t;
    // The step's mean speed, so that driven positions advance by the schedule's drift; after
    // the ramp the drift speed itself.
    const double speed =
      t >= schedule_.ramp_time ? schedule_.speed : (schedule_.drift_at(t + dt) - schedule_.drift_at(t)) / dt;
    ParticleStore &particles = system.particles();
    for (std::size_t i = 0; i < particles.size(); ++i)
      if (particles.motion[i] == Motion::prescribed || particles.motion[i] == Motion::pushed)
        particles.velocity[i].x() = speed;
    system.set_plate_speed(speed);
    if (water_following_)
      {
        WaterParameters water  = *water_following_;
        water.current_velocity = Vec3(speed, 0.0, 0.0);
        system.set_water(water);
      }
  }
} // namespace floe::dem
