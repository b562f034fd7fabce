#pragma once
// The check that no particle went through the cone: every Run/force interval, a particle whose
// centre lies inside the cone's surface at rest by more than its radius plus the surface's
// largest displacement now is inside it, and the run stops with dem::InstabilityError naming the
// particle, the time, where it is and what to change: within its travel since the last check of
// the wall it went through it (the contact too soft for the speed, or the step too long); deeper,
// it came round the surface's open edge (the soft cone's run of validation/iiv_f1 stopped on a
// particle 0.146 m inside, from its broken window's lost ice), and the step is not to blame.
#include "cases/monitor.h"
#include "cases/simulation.h"
#include "structure/cone_geometry.h"

#include <vector>

namespace floe::cases
{
  class PenetrationCheck : public Monitor
  {
  public:
    /// Built before the first step (or before a restart's state is read): the wall's vertices
    /// then are its rest positions.
    PenetrationCheck(const Simulation &simulation, const structure::ConeGeometry &cone, double interval);

    void start() override { check(); }
    void sample() override;
    void archive_state(dem::StateArchive &archive) override { times_.archive_state(archive); }

  private:
    void   check() const;
    double surface_displacement() const; ///< the largest of the wall's vertices [m]

    const Simulation       &simulation_;
    structure::ConeGeometry cone_;
    std::vector<dem::Vec3>  rest_;
    SampleTimes             times_;
    double                  interval_; ///< between checks [s]
  };
} // namespace floe::cases
