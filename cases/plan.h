#pragma once
// `floe check`: what a run of a scene will be, printed without running it: particles, bonds and
// triangles, the time step and its limits, the structure and its natural frequencies, the steps,
// the memory and the expected wall time; with @p converge_modes, how many natural frequencies are
// converged against a finer mesh.
#include "cases/scene.h"

namespace floe::cases
{
  void print_plan(const Scene &scene, const Simulation &simulation, bool converge_modes);
} // namespace floe::cases
