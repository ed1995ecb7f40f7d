#ifndef FLEXBEAM_INTEGRATORS_H
#define FLEXBEAM_INTEGRATORS_H
/** @file
Simbody's integrators by name, for programs that choose one from input
(sweeps over integrators, command lines). */

#include <memory>
#include <string>
#include <vector>

namespace SimTK {
class Integrator;
class System;
} // namespace SimTK

namespace flexbeam {

/** The names makeIntegrator() accepts: RungeKuttaMerson, RungeKutta3,
RungeKuttaFeldberg, CPodes, SemiExplicitEuler2, Verlet. */
const std::vector<std::string>& integratorNames();

/** A new Simbody integrator of @p system by name (integratorNames()); throws
std::invalid_argument naming the value and the accepted names otherwise. */
std::unique_ptr<SimTK::Integrator> makeIntegrator(const std::string& name,
                                                  const SimTK::System& system);

} // namespace flexbeam
#endif
