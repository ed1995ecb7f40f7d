// Section tables read from CSV files and built in code (SectionProfile.h):
// a good file is read as written; every bad file, table or function is
// refused with a message naming the file, the line and the column (or the
// station) and the rule, one test per rule.
#include "TestSupport.h"

#include <gtest/gtest.h>

#include <sstream>
#include <string>

using namespace flexbeam;

namespace {

SectionProfile parse(const std::string& text) {
    std::istringstream in(text);
    return SectionProfile::parseCsv(in, "blade.csv");
}

// The message of the std::invalid_argument that @p f throws ("" if none).
template <class F> std::string messageOf(F&& f) {
    try {
        f();
    } catch (const std::invalid_argument& e) {
        return e.what();
    }
    return "";
}

#define EXPECT_REFUSED(statement, ...)                                                   \
    do {                                                                                 \
        const std::string msg = messageOf([&] { statement; });                           \
        EXPECT_FALSE(msg.empty()) << "not refused: " #statement;                         \
        for (const char* part : {__VA_ARGS__})                                           \
            EXPECT_NE(msg.find(part), std::string::npos)                                 \
                << "'" << part << "' not in: " << msg;                                   \
    } while (0)

const char* kGood = "# a blade: root fitting, then a linear taper\n"
                    "x [m], rho [kg/m], EIz [N  m^2], EA [N], Wz [m^3]\n"
                    "\n"
                    "0.0, 2.0, 300, 1e6, 1e-5\n"
                    "0.5, 2.0, 300, 1e6, 1e-5\n"
                    "0.5, 1.0, 100, 5e5, 5e-6   # a step at 0.5 m\n"
                    "2.0, 0.5, 20, 2e5, 2e-6\n";

BeamOptions beamOf(double L) {
    BeamOptions o;
    o.length = L;
    o.numElements = 4;
    return o;
}

} // namespace

TEST(SectionTable, AGoodFileIsReadAsWritten) {
    const SectionProfile p = parse(kGood);
    EXPECT_FALSE(p.isUniform());
    EXPECT_EQ(p.origin(), "blade.csv");
    EXPECT_DOUBLE_EQ(p.span(), 2.0);
    EXPECT_EQ(p.breaks(), std::vector<double>{0.5});
    EXPECT_DOUBLE_EQ(p.at(0.25).massPerLength, 2.0);
    EXPECT_DOUBLE_EQ(p.at(0.5).massPerLength, 1.0); // the tip side of the step
    EXPECT_DOUBLE_EQ(p.at(0.4999999).bendingStiffness, 300);
    EXPECT_DOUBLE_EQ(p.at(1.25).bendingStiffness, 60); // halfway between 100 and 20
    EXPECT_DOUBLE_EQ(p.at(2.0).massPerLength, 0.5);
    EXPECT_DOUBLE_EQ(p.at(1.25).stress.sectionModulusZ, 3.5e-6);
    EXPECT_TRUE(std::isnan(p.at(1.0).outOfPlaneBendingStiffness)); // EI_y: as EI_z
    EXPECT_TRUE(std::isnan(p.at(1.0).stress.area));
    EXPECT_DOUBLE_EQ(p.at(1.0).torsionalStiffness, 0);
    EXPECT_DOUBLE_EQ(p.slopeAt(1.25).bendingStiffness, -80 / 1.5);
    EXPECT_NO_THROW(BeamModel(p, beamOf(2.0)));
    // The beam's mass, from its rigid kinetic energy at unit speed, is the
    // table's: 2 kg/m over 0.5 m, then 1 -> 0.5 kg/m over 1.5 m.
    const BeamModel m(p, beamOf(2.0));
    FrameMotion V;
    V.velocity = Eigen::Vector3d(1, 0, 0);
    const Eigen::VectorXd z = Eigen::VectorXd::Zero(m.numCoordinates());
    EXPECT_NEAR(2 * m.kineticEnergy(z, z, V), 2.0 * 0.5 + 0.5 * (1.0 + 0.5) * 1.5, 1e-13);
}

TEST(SectionTable, TheShippedExampleTableIsReadable) {
    const SectionProfile p =
        SectionProfile::fromCsv(FLEXBEAM_SOURCE_DIR "/examples/data/blade.csv");
    EXPECT_FALSE(p.isUniform());
    EXPECT_GT(p.span(), 0);
}

TEST(SectionTable, AMissingFileIsNamed) {
    EXPECT_REFUSED(SectionProfile::fromCsv("/nonexistent/blade.csv"),
                   "/nonexistent/blade.csv", "cannot open");
}

TEST(SectionTable, AMissingRequiredColumnIsNamedWithTheHeaderLine) {
    EXPECT_REFUSED(parse("x [m], EIz [N m^2]\n0, 1\n1, 1\n"), "blade.csv", "line 1",
                   "rho [kg/m]");
}

TEST(SectionTable, AnUnknownColumnIsNamed) {
    EXPECT_REFUSED(parse("x [m], rho [kg/m], EIz [N m^2], EJ [N m^2]\n"), "blade.csv",
                   "line 1", "column 4", "'EJ [N m^2]'", "not a known column");
}

TEST(SectionTable, AColumnWithoutUnitOrInAnotherUnitIsRefused) {
    EXPECT_REFUSED(parse("x [m], rho, EIz [N m^2]\n"), "line 1", "column 2",
                   "gives no unit", "rho [kg/m]");
    EXPECT_REFUSED(parse("x [mm], rho [kg/m], EIz [N m^2]\n"), "line 1", "column 1",
                   "[mm]", "[m] (SI)");
}

TEST(SectionTable, ARepeatedColumnIsRefused) {
    EXPECT_REFUSED(parse("x [m], rho [kg/m], EIz [N m^2], rho [kg/m]\n"), "column 4",
                   "repeats column rho");
}

TEST(SectionTable, ANonNumberIsNamedWithLineAndColumn) {
    EXPECT_REFUSED(parse("x [m], rho [kg/m], EIz [N m^2]\n0, 1, 2\n1, 1.0e, 2\n"),
                   "blade.csv", "line 3", "column 2 (rho [kg/m])",
                   "'1.0e' is not a finite number");
    EXPECT_REFUSED(parse("x [m], rho [kg/m], EIz [N m^2]\n0, 1, \n"), "line 2",
                   "column 3");
    EXPECT_REFUSED(parse("x [m], rho [kg/m], EIz [N m^2]\n0, 1, inf\n"), "line 2",
                   "column 3");
}

TEST(SectionTable, AWrongNumberOfFieldsIsRefused) {
    EXPECT_REFUSED(parse("x [m], rho [kg/m], EIz [N m^2]\n0, 1\n"), "line 2",
                   "has 2 fields", "the header 3");
}

TEST(SectionTable, StationsOutOfOrderAreNamed) {
    EXPECT_REFUSED(
        parse("x [m], rho [kg/m], EIz [N m^2]\n0, 1, 1\n0.8, 1, 1\n0.6, 1, 1\n"),
        "blade.csv", "line 4", "column 1", "x = 0.6 m comes after x = 0.8 m", "(line 3)");
}

TEST(SectionTable, ANegativeOrZeroStiffnessOrMassIsNamed) {
    EXPECT_REFUSED(parse("x [m], rho [kg/m], EIz [N m^2]\n0, 1, 1\n1, 1, -3\n"), "line 3",
                   "column 3 (EIz [N m^2])", "is -3", "must be positive");
    EXPECT_REFUSED(parse("x [m], rho [kg/m], EIz [N m^2]\n0, 0, 1\n1, 1, 1\n"), "line 2",
                   "column 2 (rho [kg/m])", "is 0", "must be positive");
    EXPECT_REFUSED(
        parse("x [m], rho [kg/m], EIz [N m^2], GJ [N m^2]\n0, 1, 1, -1\n1, 1, 1, 1\n"),
        "line 2", "column 4 (GJ [N m^2])", "must be non-negative");
}

TEST(SectionTable, AZeroStiffnessOfAModelledFamilyIsNamedWhenTheBeamIsMade) {
    const SectionProfile p = parse("x [m], rho [kg/m], EIz [N m^2], EA [N]\n0, 1, 1, 5\n"
                                   "1, 1, 1, 0\n");
    BeamOptions o = beamOf(1.0);
    EXPECT_NO_THROW(BeamModel(p, o));
    o.axialDofs = true;
    EXPECT_REFUSED(BeamModel(p, o), "blade.csv", "line 3", "x = 1 m", "axialStiffness",
                   "positive");
}

TEST(SectionTable, ASpanThatIsNotTheBeamsLengthIsRefused) {
    const SectionProfile p = parse(kGood);
    EXPECT_REFUSED(BeamModel(p, beamOf(2.5)), "blade.csv", "last station is x = 2 m",
                   "BeamOptions.length is 2.5 m");
    // The same through a Beam in a Simbody model.
    EXPECT_REFUSED(test::PinnedHubModel(1.0, 0.0, p, beamOf(1.9)), "blade.csv",
                   "BeamOptions.length is 1.9 m");
}

TEST(SectionTable, EmptyFilesAreRefused) {
    EXPECT_REFUSED(parse("# nothing\n\n"), "blade.csv", "is empty");
    EXPECT_REFUSED(parse("x [m], rho [kg/m], EIz [N m^2]\n"), "no rows");
    EXPECT_REFUSED(parse("x [m], rho [kg/m], EIz [N m^2]\n0, 1, 1\n"), "at least two");
}

TEST(SectionTable, TablesBuiltInCodeAreChecked) {
    BeamSection s = test::example1Section();
    EXPECT_REFUSED(SectionProfile::table({0.0, 1.0}, {s}), "2 stations and 1 rows");
    EXPECT_REFUSED(SectionProfile::table({0.1, 1.0}, {s, s}),
                   "first station is x = 0.1 m", "x = 0");
    EXPECT_REFUSED(SectionProfile::table({0.0, 0.5, 0.5, 0.5, 1.0}, {s, s, s, s, s}),
                   "x = 0.5 m is given three times");
    EXPECT_REFUSED(SectionProfile::table({0.0, 1.0, 1.0}, {s, s, s}), "step at an end");
    EXPECT_REFUSED(SectionProfile::table({0.0, 0.7, 0.6}, {s, s, s}), "station 2",
                   "must not decrease");
    BeamSection t = s;
    t.stress.area = 1e-4;
    EXPECT_REFUSED(SectionProfile::table({0.0, 1.0}, {t, s}), "stress.area",
                   "every row or on none");
    EXPECT_REFUSED(SectionProfile::steps({0.5, 1.0}, {s}), "2 ends and 1 parts");
    BeamSection bad = s;
    bad.bendingStiffness = -1;
    const SectionProfile p = SectionProfile::table({0.0, 0.4, 1.0}, {s, bad, s});
    EXPECT_REFUSED(BeamModel(p, beamOf(1.0)), "row 1 (x = 0.4 m)", "bendingStiffness",
                   "positive");
}

TEST(SectionTable, FunctionsAreCheckedAtTheirQuadraturePoints) {
    const BeamSection s = test::example1Section();
    EXPECT_REFUSED(SectionProfile::function(1.0, [s](double) { return s; }, {1.2}),
                   "a break", "(0, length)");
    EXPECT_REFUSED(SectionProfile::function(-1.0, [s](double) { return s; }), "length",
                   "positive");
    // EI crosses zero at x = 0.8 m: refused, naming a station past it.
    const SectionProfile p = SectionProfile::function(1.0, [s](double x) {
        BeamSection r = s;
        r.bendingStiffness = s.bendingStiffness * (0.8 - x);
        return r;
    });
    EXPECT_REFUSED(BeamModel(p, beamOf(1.0)), "section function at x = 0.8",
                   "bendingStiffness");
    EXPECT_REFUSED(
        BeamModel(SectionProfile::function(2.0, [s](double) { return s; }), beamOf(1.0)),
        "length", "equal BeamOptions.length");
}

TEST(SectionTable, AUniformBeamsSectionIsAskedForByStation) {
    const SectionProfile p = parse(kGood);
    const BeamModel m(p, beamOf(2.0));
    EXPECT_THROW(m.section(), std::logic_error);
    EXPECT_DOUBLE_EQ(m.sectionAt(1.25).bendingStiffness, 60);
    const BeamModel u(test::example1Section(), beamOf(2.0));
    EXPECT_DOUBLE_EQ(u.section().bendingStiffness,
                     test::example1Section().bendingStiffness);
}
