// The Visualizer's geometry: the deformed centre line, drawn on the hub body.
#include "TestSupport.h"

#include <gtest/gtest.h>

using namespace flexbeam;

namespace {
// Collects the lines (and counts the spheres) of a geometry list.
struct Collector : SimTK::DecorativeGeometryImplementation {
    std::vector<std::pair<int, SimTK::Vec3>> lineEnds; // (body, point2)
    int spheres = 0;
    void implementLineGeometry(const SimTK::DecorativeLine& l) override {
        lineEnds.emplace_back(l.getBodyId(), l.getPoint2());
    }
    void implementSphereGeometry(const SimTK::DecorativeSphere&) override { ++spheres; }
    void implementPointGeometry(const SimTK::DecorativePoint&) override {}
    void implementBrickGeometry(const SimTK::DecorativeBrick&) override {}
    void implementCylinderGeometry(const SimTK::DecorativeCylinder&) override {}
    void implementCircleGeometry(const SimTK::DecorativeCircle&) override {}
    void implementEllipsoidGeometry(const SimTK::DecorativeEllipsoid&) override {}
    void implementFrameGeometry(const SimTK::DecorativeFrame&) override {}
    void implementTextGeometry(const SimTK::DecorativeText&) override {}
    void implementMeshGeometry(const SimTK::DecorativeMesh&) override {}
    void implementMeshFileGeometry(const SimTK::DecorativeMeshFile&) override {}
    void implementTorusGeometry(const SimTK::DecorativeTorus&) override {}
    void implementArrowGeometry(const SimTK::DecorativeArrow&) override {}
    void implementConeGeometry(const SimTK::DecorativeCone&) override {}
};
} // namespace

TEST(Decorations, DeformedCentreLineEndsAtTheBeamTip) {
    BeamOptions o;
    o.length = 1.8;
    o.numElements = 3;
    o.tipMass = 0.09;
    test::PinnedHubModel m(1.16, 0.121, test::example2Section(), o);
    SimTK::State s = m.system.realizeTopology();
    m.hub.setAngle(s, 0.4);
    m.beam->setQ(s, toSimTK(m.beam->getModel().staticTipLoadShape(0.3)));
    m.system.realize(s, SimTK::Stage::Position);
    SimTK::Array_<SimTK::DecorativeGeometry> geometry;
    m.system.calcDecorativeGeometryAndAppend(s, SimTK::Stage::Position, geometry);
    Collector c;
    for (const auto& g : geometry) g.implementGeometry(c);
    ASSERT_EQ(c.lineEnds.size(), 4u * 3u);
    for (const auto& [body, p] : c.lineEnds) EXPECT_EQ(body, int(m.hub.getMobilizedBodyIndex()));
    EXPECT_EQ(c.spheres, 1); // the tip mass
    const SimTK::Vec3 last = c.lineEnds.back().second;
    const SimTK::Vec3 tipInGround = m.beam->findPointLocationInGround(s, 1.8);
    const SimTK::Vec3 drawn = m.hub.getBodyTransform(s) * last;
    EXPECT_LT((drawn - tipInGround).norm(), 1e-12);
    // And nothing is drawn when the user turns it off.
    m.beams.setShowDeformedShape(false);
    SimTK::Array_<SimTK::DecorativeGeometry> none;
    m.system.calcDecorativeGeometryAndAppend(s, SimTK::Stage::Position, none);
    Collector off;
    for (const auto& g : none) g.implementGeometry(off);
    EXPECT_TRUE(off.lineEnds.empty());
}
