// A downstream program that uses only the installed beam model layer
// (flexbeam::model: plain C++/Eigen, no Simbody on its link line): the static
// tip deflection of a cantilever under a tip load equals PL^3/3EI, and its
// first clamped frequency is 1.8751^2 sqrt(EI / (rho L^4)).
#include <flexbeam/model/BeamModel.h>

#include <cmath>
#include <cstdio>

int main() {
    flexbeam::BeamSection section;
    section.massPerLength = 0.7;
    section.bendingStiffness = 9.0;
    flexbeam::BeamOptions options;
    options.length = 1.0;
    options.numElements = 8;
    const flexbeam::BeamModel model(section, options);
    const double w1 = model.naturalFrequencies()[0];
    const double exact = 1.8751040687 * 1.8751040687 * std::sqrt(9.0 / 0.7);
    std::printf("model consumer: %d DOFs, first clamped frequency %.6f rad/s (closed form "
                "%.6f)\n",
                model.numDofs(), w1, exact);
    return std::abs(w1 / exact - 1) < 1e-5 ? 0 : 1;
}
