#include "coupling/surface_map.h"

namespace floe::coupling
{
  SurfaceMap::SurfaceMap(std::vector<dem::Vec3> rest)
    : rest_(std::move(rest))
    , load_sum_(rest_.size(), dem::Vec3::Zero())
    , mean_load_(load_sum_)
  {}

  void
  SurfaceMap::begin_window(const std::vector<dem::Vec3> &displacement, const std::vector<dem::Vec3> &velocity)
  {
    std::swap(displacement_0_, displacement_1_);
    std::swap(velocity_0_, velocity_1_);
    displacement_1_ = displacement;
    velocity_1_     = velocity;
  }

  void
  SurfaceMap::begin_window_at(const std::vector<dem::Vec3> &displacement, const std::vector<dem::Vec3> &velocity)
  {
    displacement_0_ = displacement_1_ = displacement;
    velocity_0_ = velocity_1_ = velocity;
  }

  void
  SurfaceMap::set_window_end(const std::vector<dem::Vec3> &displacement, const std::vector<dem::Vec3> &velocity)
  {
    displacement_1_ = displacement;
    velocity_1_     = velocity;
  }

  void
  SurfaceMap::motion_at(const double w, std::vector<dem::Vec3> &positions, std::vector<dem::Vec3> &velocities) const
  {
    positions.resize(rest_.size());
    velocities.resize(rest_.size());
    for (std::size_t v = 0; v < rest_.size(); ++v)
      {
        positions[v]  = rest_[v] + (1.0 - w) * displacement_0_[v] + w * displacement_1_[v];
        velocities[v] = (1.0 - w) * velocity_0_[v] + w * velocity_1_[v];
      }
  }

  void
  SurfaceMap::add_loads(const std::vector<dem::Vec3> &vertex_loads)
  {
    for (std::size_t v = 0; v < rest_.size(); ++v)
      load_sum_[v] += vertex_loads[v];
  }

  const std::vector<dem::Vec3> &
  SurfaceMap::window_mean_load(const unsigned int n_steps)
  {
    for (std::size_t v = 0; v < rest_.size(); ++v)
      mean_load_[v] = load_sum_[v] / n_steps, load_sum_[v].setZero();
    return mean_load_;
  }

  void
  SurfaceMap::archive_state(dem::StateArchive &archive)
  {
    for (std::vector<dem::Vec3> *v : {&load_sum_, &mean_load_, &displacement_0_, &velocity_0_, &displacement_1_,
                                      &velocity_1_})
      archive(*v);
  }
} // namespace floe::coupling
