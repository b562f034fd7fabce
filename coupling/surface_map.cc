#include "coupling/surface_map.h"

#include <algorithm>
#include <cassert>

namespace floe::coupling
{
  SurfaceMap::SurfaceMap(std::vector<dem::Vec3> rest, const unsigned int substeps)
    : rest_(std::move(rest))
    , load_sum_(substeps, std::vector<dem::Vec3>(rest_.size(), dem::Vec3::Zero()))
    , mean_load_(load_sum_)
    , displacement_(substeps + 1)
    , velocity_(substeps + 1)
  {
    assert(substeps >= 1);
  }

  void
  SurfaceMap::begin_window(const std::vector<dem::Vec3> &displacement, const std::vector<dem::Vec3> &velocity)
  {
    assert(substeps() == 1); // a window of substeps begins at its start: begin_window_at()
    std::swap(displacement_.front(), displacement_.back());
    std::swap(velocity_.front(), velocity_.back());
    displacement_.back() = displacement;
    velocity_.back()     = velocity;
  }

  void
  SurfaceMap::begin_window_at(const std::vector<dem::Vec3> &displacement, const std::vector<dem::Vec3> &velocity)
  {
    std::fill(displacement_.begin(), displacement_.end(), displacement);
    std::fill(velocity_.begin(), velocity_.end(), velocity);
  }

  void
  SurfaceMap::set_substep_end(const unsigned int substep, const std::vector<dem::Vec3> &displacement,
                              const std::vector<dem::Vec3> &velocity)
  {
    displacement_.at(substep + 1) = displacement;
    velocity_.at(substep + 1)     = velocity;
  }

  unsigned int
  SurfaceMap::substep_of(const unsigned int step, const unsigned int n_steps) const
  {
    return std::min(substeps() - 1, (step - 1) / (n_steps / substeps()));
  }

  void
  SurfaceMap::motion_at(const unsigned int step, const unsigned int n_steps, std::vector<dem::Vec3> &positions,
                        std::vector<dem::Vec3> &velocities) const
  {
    const unsigned int per_substep = n_steps / substeps();
    const unsigned int j           = substep_of(step, n_steps);
    const double       along       = static_cast<double>(step - j * per_substep) / per_substep;
    const auto &d0 = displacement_[j], &d1 = displacement_[j + 1], &v0 = velocity_[j], &v1 = velocity_[j + 1];
    positions.resize(rest_.size());
    velocities.resize(rest_.size());
    for (std::size_t v = 0; v < rest_.size(); ++v)
      {
        positions[v]  = rest_[v] + (1.0 - along) * d0[v] + along * d1[v];
        velocities[v] = (1.0 - along) * v0[v] + along * v1[v];
      }
  }

  void
  SurfaceMap::add_loads(const std::vector<dem::Vec3> &vertex_loads, const unsigned int step,
                        const unsigned int n_steps)
  {
    std::vector<dem::Vec3> &sum = load_sum_[substep_of(step, n_steps)];
    for (std::size_t v = 0; v < rest_.size(); ++v)
      sum[v] += vertex_loads[v];
  }

  const std::vector<std::vector<dem::Vec3>> &
  SurfaceMap::window_mean_loads(const unsigned int n_steps)
  {
    for (std::size_t j = 0; j < load_sum_.size(); ++j)
      for (std::size_t v = 0; v < rest_.size(); ++v)
        mean_load_[j][v] = load_sum_[j][v] / n_steps, load_sum_[j][v].setZero();
    return mean_load_;
  }

  void
  SurfaceMap::clear_loads()
  {
    for (std::vector<dem::Vec3> &sum : load_sum_)
      std::fill(sum.begin(), sum.end(), dem::Vec3::Zero());
  }

  // One window of one step has the layout of the map before substeps: its sum, its mean, then
  // the motion at the window's two ends.
  void
  SurfaceMap::archive_state(dem::StateArchive &archive)
  {
    for (auto *series : {&load_sum_, &mean_load_})
      for (std::vector<dem::Vec3> &v : *series)
        archive(v);
    for (std::size_t j = 0; j < displacement_.size(); ++j)
      archive(displacement_[j]), archive(velocity_[j]);
  }
} // namespace floe::coupling
