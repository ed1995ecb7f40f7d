// What the Visualizer draws (BeamSubsystem::setDrawing()): each beam as a tube
// along its deformed centre line on the hub body, the undeformed beam as a
// line, tip masses and carried bodies' sections as spheres; magnification and
// curvature colouring; bad drawing settings are rejected.
#include "TestSupport.h"

#include <gtest/gtest.h>

using namespace flexbeam;

namespace {
// Collects the drawn geometry.
struct Collector : SimTK::DecorativeGeometryImplementation {
    struct Tube {
        int body;
        SimTK::Vec3 start, end, color;
        double radius;
    };
    std::vector<Tube> tubes;
    std::vector<std::pair<SimTK::Vec3, SimTK::Vec3>> spheres; // (centre, colour)
    std::vector<std::pair<SimTK::Vec3, SimTK::Vec3>> lines;
    std::vector<std::pair<SimTK::Vec3, SimTK::Vec3>> arrows; // (start, end), body frame
    void implementCylinderGeometry(const SimTK::DecorativeCylinder& c) override {
        const SimTK::Transform& X = c.getTransform();
        const SimTK::Vec3 half = X.R() * SimTK::Vec3(0, c.getHalfHeight(), 0);
        tubes.push_back(
            {c.getBodyId(), X.p() - half, X.p() + half, c.getColor(), c.getRadius()});
    }
    void implementSphereGeometry(const SimTK::DecorativeSphere& s) override {
        spheres.emplace_back(s.getTransform().p(), s.getColor());
    }
    void implementLineGeometry(const SimTK::DecorativeLine& l) override {
        lines.emplace_back(l.getPoint1(), l.getPoint2());
    }
    void implementPointGeometry(const SimTK::DecorativePoint&) override {}
    void implementBrickGeometry(const SimTK::DecorativeBrick&) override {}
    void implementCircleGeometry(const SimTK::DecorativeCircle&) override {}
    void implementEllipsoidGeometry(const SimTK::DecorativeEllipsoid&) override {}
    void implementFrameGeometry(const SimTK::DecorativeFrame&) override {}
    void implementTextGeometry(const SimTK::DecorativeText&) override {}
    void implementMeshGeometry(const SimTK::DecorativeMesh&) override {}
    void implementMeshFileGeometry(const SimTK::DecorativeMeshFile&) override {}
    void implementTorusGeometry(const SimTK::DecorativeTorus&) override {}
    void implementArrowGeometry(const SimTK::DecorativeArrow& a) override {
        arrows.emplace_back(a.getStartPoint(), a.getEndPoint());
    }
    void implementConeGeometry(const SimTK::DecorativeCone&) override {}
};

Collector draw(const SimTK::MultibodySystem& system, const SimTK::State& s) {
    SimTK::Array_<SimTK::DecorativeGeometry> geometry;
    system.calcDecorativeGeometryAndAppend(s, SimTK::Stage::Position, geometry);
    Collector c;
    for (const auto& g : geometry)
        g.implementGeometry(c);
    return c;
}

struct Scene {
    test::PinnedHubModel m;
    SimTK::State s;
    Scene()
        : m(1.16, 0.121, test::example2Section(), [] {
              BeamOptions o;
              o.length = 1.8;
              o.numElements = 3;
              o.tipMass = 0.09;
              return o;
          }()) {
        s = m.system.realizeTopology();
        m.hub.setAngle(s, 0.4);
        m.beam->setQ(s, toSimTK(m.beam->getModel().staticTipLoadShape(0.3)));
        m.system.realize(s, SimTK::Stage::Position);
    }
};

} // namespace

TEST(Decorations, DeformedBeamIsATubeAlongItsCentreLineEndingAtTheTip) {
    Scene sc;
    const Collector c = draw(sc.m.system, sc.s);
    ASSERT_EQ(c.tubes.size(), 16u); // max(16, 4 n) pieces
    const SimTK::Transform X_GB = sc.m.hub.getBodyTransform(sc.s);
    for (const auto& t : c.tubes)
        EXPECT_EQ(t.body, int(sc.m.hub.getMobilizedBodyIndex()));
    // Consecutive pieces join, the first starts at the root, the last ends at
    // the deformed tip.
    for (std::size_t k = 1; k < c.tubes.size(); ++k)
        EXPECT_LT((c.tubes[k].start - c.tubes[k - 1].end).norm(), 1e-12);
    EXPECT_LT(
        (X_GB * c.tubes.front().start - sc.m.beam->findPointLocationInGround(sc.s, 0))
            .norm(),
        1e-12);
    EXPECT_LT(
        (X_GB * c.tubes.back().end - sc.m.beam->findPointLocationInGround(sc.s, 1.8))
            .norm(),
        1e-12);
    // Round joints, the tip mass, and the undeformed beam as one line.
    EXPECT_EQ(c.spheres.size(), 16u + 1u);
    ASSERT_EQ(c.lines.size(), 1u);
    EXPECT_LT((c.lines[0].second - SimTK::Vec3(0.121 + 1.8, 0, 0)).norm(), 1e-12);
    // Nothing of the deformed beam when the user turns it off.
    sc.m.beams.setShowDeformedShape(false);
    EXPECT_TRUE(draw(sc.m.system, sc.s).tubes.empty());
}

TEST(Decorations, AVaryingSectionIsDrawnWithTheRadiusOfItsMassPerLength) {
    // rho falls from 2 to 0.5 kg/m: the tube's radius from r to r/2 (a solid
    // section of the local mass), uniform beams keep the radius they are given.
    BeamSection root = test::example2Section(), tip = root;
    root.massPerLength = 2.0;
    tip.massPerLength = 0.5;
    BeamOptions o;
    o.length = 1.8;
    o.numElements = 4;
    test::PinnedHubModel m(1.16, 0.121, SectionProfile::table({0.0, 1.8}, {root, tip}), o);
    BeamDrawing d;
    d.radius = 0.02;
    m.beams.setDrawing(d);
    SimTK::State s = m.system.realizeTopology();
    m.system.realize(s, SimTK::Stage::Position);
    const Collector c = draw(m.system, s);
    ASSERT_EQ(c.tubes.size(), 16u);
    for (std::size_t k = 0; k < c.tubes.size(); ++k) {
        const double x0 = 1.8 * k / 16, x1 = 1.8 * (k + 1) / 16;
        auto r = [](double x) { return 0.02 * std::sqrt((2.0 - 1.5 * x / 1.8) / 2.0); };
        EXPECT_NEAR(c.tubes[k].radius, 0.5 * (r(x0) + r(x1)), 1e-12) << k;
    }
    Scene sc;
    for (const auto& t : draw(sc.m.system, sc.s).tubes)
        EXPECT_DOUBLE_EQ(t.radius, 0.01 * 1.8);
}

TEST(Decorations, MagnificationScalesTheDrawnDeflectionOnly) {
    Scene sc;
    BeamDrawing d;
    d.magnification = 3;
    sc.m.beams.setDrawing(d);
    const Collector c = draw(sc.m.system, sc.s);
    // Tip drawn at 3 x the deflection (in F = hub frame shifted by r_A).
    const SimTK::Vec3 tip = c.tubes.back().end;
    EXPECT_NEAR(tip[1], 3 * sc.m.beam->getTipDeflection(sc.s), 1e-12);
    EXPECT_NEAR(tip[0], 0.121 + 1.8 + 3 * sc.m.beam->getTipAxialDisplacement(sc.s),
                1e-12);
    // The state is not changed: the tip deflection is still 0.3 m.
    EXPECT_NEAR(sc.m.beam->getTipDeflection(sc.s), 0.3, 1e-12);
}

TEST(Decorations, CurvatureColouringIsRedAtTheRootOfABentCantilever) {
    Scene sc;
    BeamDrawing d;
    d.colorByCurvature = true;
    d.curvatureScale = 1.0 / 1.8; // 1/m
    sc.m.beams.setDrawing(d);
    const Collector c = draw(sc.m.system, sc.s);
    // Tip-load shape: curvature 3 delta (L - x) / L^3, largest at the root.
    const double kRoot = 3 * 0.3 / (1.8 * 1.8);
    EXPECT_GT(c.tubes.front().color[0], c.tubes.back().color[0] + 0.3);
    EXPECT_NEAR(c.tubes.front().color[0],
                0.1 + 0.85 * std::min(1.0, kRoot * (1 - 1.0 / 32) / d.curvatureScale),
                0.01);
    EXPECT_LT(c.tubes.back().color[0], 0.15); // blue at the free end
    const std::string legend = sc.m.beams.describeDrawing();
    EXPECT_NE(legend.find("coloured by |curvature| from 0 (blue) to 0.556 1/m"),
              std::string::npos)
        << legend;
}

TEST(Decorations, CarriedBodiesAreDrawnAtTheirSections) {
    test::PinnedHubModel m(1.16, 0.121, test::example2Section(), [] {
        BeamOptions o;
        o.length = 1.8;
        o.numElements = 3;
        return o;
    }());
    SimTK::MobilizedBody::Free body(m.hub, SimTK::Transform(),
                                    SimTK::Body::Rigid(SimTK::MassProperties(
                                        0.1, SimTK::Vec3(0), SimTK::Inertia(1e-4))),
                                    SimTK::Transform());
    m.beam->carry(body, 1.2);
    SimTK::State s = m.system.realizeTopology();
    m.beam->setQ(s, toSimTK(m.beam->getModel().staticTipLoadShape(0.2)));
    m.system.realize(s, SimTK::Stage::Position);
    const Collector c = draw(m.system, s);
    const SimTK::Vec3 section = m.beam->findSectionTransformInGround(s, 1.2).p();
    int found = 0;
    for (const auto& [p, color] : c.spheres)
        if ((m.hub.getBodyTransform(s) * p - section).norm() < 1e-12 && color[1] > 0.5)
            ++found;
    EXPECT_EQ(found, 1);
}

// Loads along the beam are drawn as arrows (BeamDrawing::loadScale) from
// their stations' centroids: one per station, scale times the force it
// applies; not at all by default.
TEST(Decorations, BeamLoadsAreArrowsAtTheirStations) {
    for (double scale : {0.0, 0.05}) {
        test::PinnedHubModel m(1.16, 0.121, test::example2Section(), [] {
            BeamOptions o;
            o.length = 1.8;
            o.numElements = 3;
            return o;
        }());
        BeamLoad::point(m.beams, *m.beam, 1.8, SimTK::Vec3(0, -2, 0));
        BeamLoad::distributed(m.beams, *m.beam, SimTK::Vec3(0, 1, 0), SimTK::Vec3(0),
                              LoadFrame::Section, 0.6, 1.8);
        BeamDrawing d;
        d.loadScale = scale;
        m.beams.setDrawing(d);
        SimTK::State s = m.system.realizeTopology();
        m.hub.setAngle(s, 0.4);
        m.beam->setQ(s, toSimTK(m.beam->getModel().staticTipLoadShape(0.2)));
        m.system.realize(s, SimTK::Stage::Dynamics);
        const Collector c = draw(m.system, s);
        if (scale == 0) {
            EXPECT_TRUE(c.arrows.empty());
            continue;
        }
        // 1 + 2 elements x 3 Gauss points.
        ASSERT_EQ(c.arrows.size(), 7u);
        const SimTK::Transform& X_GB = m.hub.getBodyTransform(s);
        const auto& [start, end] = c.arrows.front(); // sorted by station: the first Gauss point
        (void)start;
        const auto& [tipStart, tipEnd] = c.arrows.back();
        EXPECT_LT((X_GB * tipStart - m.beam->findPointLocationInGround(s, 1.8)).norm(), 1e-12);
        EXPECT_LT((X_GB.R() * (tipEnd - tipStart) - scale * SimTK::Vec3(0, -2, 0)).norm(), 1e-12);
        EXPECT_GT((end - start).norm(), 0);
    }
}

TEST(Decorations, BadDrawingSettingsAreRejectedWithTheRule) {
    Scene sc;
    auto rejects = [&](BeamDrawing d, const std::string& what) {
        try {
            sc.m.beams.setDrawing(d);
            ADD_FAILURE() << "accepted " << what;
        } catch (const std::invalid_argument& e) {
            EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
        }
    };
    BeamDrawing d;
    d.radius = -0.01;
    rejects(d, "BeamDrawing.radius must be positive");
    d = BeamDrawing();
    d.magnification = std::nan("");
    rejects(d, "BeamDrawing.magnification must be non-negative");
    d = BeamDrawing();
    d.curvatureScale = 0;
    rejects(d, "BeamDrawing.curvatureScale must be positive");
    d = BeamDrawing();
    d.color = SimTK::Vec3(0.2, 1.5, 0);
    rejects(d, "BeamDrawing.color component must lie in [0, 1], got 1.5");
    d = BeamDrawing();
    d.loadScale = -1;
    rejects(d, "BeamDrawing.loadScale must be non-negative");
}
