// Heap allocations per right-hand side: a realization through
// Stage::Acceleration after a change of time allocates a fixed number of
// blocks, independent of the mesh, for unsplit, modal and split beams (the
// split pieces' exact field once allocated per Gauss point). The count is
// not zero: Simbody's own calls inside the coupling (calcM,
// calcSystemJacobian, calcAcceleration) allocate their results, and
// flexbeam's per-beam BeamDynamics are values (README, "Choosing speed or
// accuracy"). This file replaces malloc to count: its own executable.
#include "TestSupport.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <limits>

extern "C" void* __libc_malloc(std::size_t);
extern "C" void* __libc_calloc(std::size_t, std::size_t);
extern "C" void* __libc_realloc(void*, std::size_t);

namespace {
long g_count = 0;
bool g_counting = false;
} // namespace

extern "C" void* malloc(std::size_t n) {
    if (g_counting)
        ++g_count;
    return __libc_malloc(n);
}
extern "C" void* calloc(std::size_t a, std::size_t b) {
    if (g_counting)
        ++g_count;
    return __libc_calloc(a, b);
}
extern "C" void* realloc(void* p, std::size_t n) {
    if (g_counting)
        ++g_count;
    return __libc_realloc(p, n);
}

using namespace flexbeam;

namespace {

// Heap blocks allocated by one realization through Stage::Acceleration of
// a hub beam (n elements, @p modes modes, @p frames floating frames) after a
// change of time, in steady use (the second such realization).
long allocationsPerEvaluation(int n, int modes, int frames, bool loads = false) {
    BeamOptions o;
    o.length = 0.5;
    o.numElements = n;
    o.tipMass = 0.01;
    o.floatingFrames = frames;
    o.rangeLimit = std::numeric_limits<double>::infinity(); // an arbitrary shape: no warning
    if (modes > 0) {
        o.modal.enabled = true;
        o.modal.numModes = modes;
    }
    test::PinnedHubModel m(7.845e-4, 0.05, test::example1Section(), o);
    if (loads) {
        // A dead tip force, a follower distributed load and a callback:
        // their stations grow with the mesh, their allocations must not.
        BeamLoad::point(m.beams, *m.beam, o.length, SimTK::Vec3(0, -0.1, 0));
        BeamLoad::distributed(m.beams, *m.beam, SimTK::Vec3(0, 0.2, 0), SimTK::Vec3(0),
                              LoadFrame::Section);
        BeamLoad::distributed(
            m.beams, *m.beam,
            [](const SimTK::State&, const SectionKinematics& k) {
                return LoadValue{-0.01 * k.velocity, SimTK::Vec3(0)};
            },
            LoadFrame::Ground);
    }
    SimTK::State s = m.system.realizeTopology();
    m.hub.setRate(s, 2.0);
    const Eigen::VectorXd q = Eigen::VectorXd::Constant(m.beam->getNumCoordinates(), 1e-3);
    m.beam->setQ(s, toSimTK(q));
    long count = 0;
    for (int round = 0; round < 2; ++round) {
        s.updTime() += 1e-3;
        g_count = 0;
        g_counting = true;
        m.system.realize(s, SimTK::Stage::Acceleration);
        g_counting = false;
        count = g_count;
    }
    return count;
}

} // namespace

TEST(Allocations, PerEvaluationDoNotGrowWithTheMesh) {
    // The counter counts (a calloc of one block, freed).
    g_count = 0;
    g_counting = true;
    std::free(std::calloc(1, 64));
    g_counting = false;
    ASSERT_EQ(g_count, 1);

    struct Case {
        int modes, frames;
        const char* name;
        bool loads;
    };
    for (const Case& c : {Case{0, 1, "FE", false}, Case{3, 1, "3 modes", false},
                          Case{0, 4, "4 FE pieces", false}, Case{2, 4, "4 pieces x 2 modes", false},
                          Case{0, 1, "FE, beam loads", true}, Case{3, 1, "3 modes, beam loads", true},
                          Case{0, 4, "4 pieces, beam loads", true}}) {
        const long coarse = allocationsPerEvaluation(8, c.modes, c.frames, c.loads);
        const long fine = allocationsPerEvaluation(32, c.modes, c.frames, c.loads);
        std::printf("%-20s heap blocks per evaluation: n = 8: %ld, n = 32: %ld\n", c.name, coarse,
                    fine);
        EXPECT_EQ(coarse, fine) << c.name;
        EXPECT_GT(coarse, 0) << c.name; // not zero: see the file's comment
    }
}
