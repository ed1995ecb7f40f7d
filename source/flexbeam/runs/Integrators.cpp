#include "flexbeam/runs/Integrators.h"

#include <Simbody.h>
#include <stdexcept>

namespace flexbeam {

const std::vector<std::string>& integratorNames() {
    static const std::vector<std::string> names = {"RungeKuttaMerson",   "RungeKutta3",
                                                   "RungeKuttaFeldberg", "CPodes",
                                                   "SemiExplicitEuler2", "Verlet"};
    return names;
}

std::unique_ptr<SimTK::Integrator> makeIntegrator(const std::string& name,
                                                  const SimTK::System& system) {
    if (name == "RungeKuttaMerson")
        return std::make_unique<SimTK::RungeKuttaMersonIntegrator>(system);
    if (name == "RungeKutta3") return std::make_unique<SimTK::RungeKutta3Integrator>(system);
    if (name == "RungeKuttaFeldberg")
        return std::make_unique<SimTK::RungeKuttaFeldbergIntegrator>(system);
    if (name == "CPodes") return std::make_unique<SimTK::CPodesIntegrator>(system);
    if (name == "SemiExplicitEuler2")
        return std::make_unique<SimTK::SemiExplicitEuler2Integrator>(system);
    if (name == "Verlet") return std::make_unique<SimTK::VerletIntegrator>(system);
    std::string list;
    for (const std::string& n : integratorNames()) list += (list.empty() ? "" : ", ") + n;
    throw std::invalid_argument("flexbeam::makeIntegrator: name = '" + name +
                                "' is not a Simbody integrator flexbeam knows (" + list + ")");
}

} // namespace flexbeam
