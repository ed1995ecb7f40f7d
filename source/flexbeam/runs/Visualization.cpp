#include "flexbeam/runs/Visualization.h"

#include <csignal>
#include <cstdlib>
#include <exception>
#include <ostream>
#include <string>
#include <sys/stat.h>
#include <vector>

namespace flexbeam {

namespace {

bool isExecutable(const std::string& path) {
    struct stat st;
    return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode) &&
           (st.st_mode & S_IXUSR);
}

std::vector<std::string> candidateFolders() {
    std::vector<std::string> dirs;
    dirs.push_back(SimTK::Pathname::getThisExecutableDirectory());
#ifdef FLEXBEAM_SIMBODY_VISUALIZER_DIR
    // Found when flexbeam was configured (CMake find_program).
    dirs.push_back(FLEXBEAM_SIMBODY_VISUALIZER_DIR "/");
#endif
    for (const char* d : {"/usr/lib/x86_64-linux-gnu/simbody/libexec/",
                          "/usr/lib/aarch64-linux-gnu/simbody/libexec/",
                          "/usr/libexec/simbody/", "/usr/local/libexec/simbody/"})
        dirs.push_back(d);
    return dirs;
}

} // namespace

std::string findVisualizerExecutable() {
    const char* override = std::getenv("SIMBODY_VISUALIZER_NAME");
    std::vector<std::string> names;
    if (override && *override)
        names.push_back(override);
    else
        names = {"simbody-visualizer_d", "simbody-visualizer"};
    for (const std::string& dir : candidateFolders())
        for (const std::string& name : names)
            if (isExecutable(dir + name))
                return dir + name;
    return {};
}

const SimTK::Visualizer* openVisualizer(SimTK::MultibodySystem& system,
                                        double reportInterval, std::ostream* log) {
    auto say = [&](const std::string& why) {
        if (log)
            *log << "flexbeam: " << why << "; simulating without drawing\n";
    };
    if (!(reportInterval > 0)) {
        say("openVisualizer: reportInterval must be positive, got " +
            std::to_string(reportInterval) + " s");
        return nullptr;
    }
    const char* display = std::getenv("DISPLAY");
    if (!display || !*display) {
        say("no display (the DISPLAY environment variable is not set)");
        return nullptr;
    }
    const std::string exe = findVisualizerExecutable();
    if (exe.empty()) {
        say("no Simbody visualizer executable (simbody-visualizer, from Debian's "
            "libsimbody3.7 package) was found");
        return nullptr;
    }
    const std::string::size_type slash = exe.rfind('/');
    const std::string dir = exe.substr(0, slash + 1), name = exe.substr(slash + 1);
    // Simbody asks for the name it was built for; tell it the one installed.
    if (!std::getenv("SIMBODY_VISUALIZER_NAME"))
        ::setenv("SIMBODY_VISUALIZER_NAME", name.c_str(), 1);
    // A visualizer that dies (no X server behind DISPLAY) must not kill us
    // with SIGPIPE while Simbody says hello to it.
    std::signal(SIGPIPE, SIG_IGN);
    try {
        SimTK::Array_<SimTK::String> path;
        path.push_back(dir);
        SimTK::Visualizer viz(system, path);
        viz.setBackgroundType(SimTK::Visualizer::SolidColor);
        viz.setBackgroundColor(SimTK::White);
        viz.setShowSimTime(true);
        // Simbody's default body frames would hide thin beams.
        system.updMatterSubsystem().setShowDefaultGeometry(false);
        auto* reporter = new SimTK::Visualizer::Reporter(viz, reportInterval);
        system.addEventReporter(reporter); // the system owns the reporter
        return &reporter->getVisualizer();
    } catch (const std::exception& e) {
        std::string what = e.what();
        const std::string::size_type nl = what.find('\n');
        if (nl != std::string::npos)
            what = what.substr(nl + 1);
        if (what == "std::exception")
            what = "it exited before answering";
        say("the visualizer " + exe + " did not start on display " + display + " (" +
            what + ")");
        return nullptr;
    }
}

void frameCamera(const SimTK::Visualizer& visualizer, const SimTK::State& state) {
    visualizer.getSystem().realize(state, SimTK::Stage::Position);
    visualizer.report(state);
    visualizer.setCameraTransform(SimTK::Transform(SimTK::Vec3(0, 0, 1)));
    visualizer.zoomCameraToShowAllGeometry();
}

} // namespace flexbeam
