// Fibre stress of a section from its loads (SectionLoads.h).

#include "flexbeam/model/SectionLoads.h"

#include "flexbeam/model/BeamOptions.h" // detail::rejectInput

#include <cmath>
#include <stdexcept>
#include <string>

namespace flexbeam {

double maxFibreStress(const SectionLoads& loads, const StressSection& section,
                      bool outOfPlane) {
    auto need = [](double v, const char* name, const char* unit, const char* why) {
        if (std::isnan(v))
            throw std::invalid_argument(
                std::string("flexbeam: BeamSection.stress.") + name +
                " is needed for fibre stresses (" + why + ") but is not given (NaN); set it to the " +
                unit + " value of the section");
        if (!std::isfinite(v) || !(v > 0))
            detail::rejectInput(std::string("BeamSection.stress.") + name, v, unit,
                                "be positive and finite");
    };
    need(section.area, "area", "m^2", "N / A");
    need(section.sectionModulusZ, "sectionModulusZ", "m^3", "M_z / W_z");
    double sigma = std::abs(loads.N) / section.area +
                   std::abs(loads.Mz) / section.sectionModulusZ;
    if (outOfPlane || loads.My != 0) {
        need(section.sectionModulusY, "sectionModulusY", "m^3",
             "M_y / W_y of a beam bending out of its plane");
        sigma += std::abs(loads.My) / section.sectionModulusY;
    }
    return sigma;
}

} // namespace flexbeam
