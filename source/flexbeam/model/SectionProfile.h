#ifndef FLEXBEAM_SECTION_PROFILE_H
#define FLEXBEAM_SECTION_PROFILE_H
/** @file
Sections that vary along the beam: a table of properties against the span
(piecewise linear, with steps), a function of the arc length, or one uniform
section. SI units; x is the undeformed arc length from the root, m.

How the variation enters the model (source/DESIGN.md §11): every element
integral is cut at the profile's breaks (its stations) as well as at the
element nodes and integrated with the 5-point Gauss rule on each piece, so a
step need not fall on an element boundary: it is integrated exactly inside an
element. The rule is exact when, between two breaks, the mass per length and
the section inertias are polynomials of degree <= 3 and the stiffnesses of
degree <= 7 (a table's linear interpolation, or a depth taper's cubic EI);
the operators keep their band and the right-hand side its O(n) cost: the
variation is paid once, when the operators are assembled. A uniform profile
gives bit for bit the operators of the uniform BeamSection. */

#include "flexbeam/model/BeamOptions.h"

#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

namespace flexbeam {

/** The section properties of a beam as functions of the arc length x in
[0, L]. Implicitly constructible from a BeamSection (a uniform beam), so a
BeamSection can be passed wherever a profile is expected.

At a step (a table station given twice, a break of a function) a property
has two values; at(x) returns the one on the tip side, and at L the root
side's. Interpolated NaN entries (an optional stress datum, EI_y "as EI_z")
stay NaN; a table must give such an entry on every row or on none. */
class SectionProfile {
public:
    /** A uniform beam of @p section (the default: an all-zero section, which
    validateBeamInput() rejects). */
    SectionProfile(const BeamSection& section = BeamSection()); // NOLINT: implicit

    /** Piecewise linear between @p stations (m, non-decreasing, the first 0,
    the last the beam's length L; at most two equal in a row: a station
    given twice is a step, rows[i] the value on its root side and rows[i+1]
    on its tip side). One row per station, at least two. @p origin names the
    source in error messages (a file name; "" for a table built in code).
    Throws std::invalid_argument naming the station and rule. */
    static SectionProfile table(std::vector<double> stations,
                                std::vector<BeamSection> rows,
                                const std::string& origin = "");
    /** Piecewise constant: @p parts[i] on [ends[i-1], ends[i]] (ends[-1] =
    0; @p ends increasing, the last the beam's length L). */
    static SectionProfile steps(const std::vector<double>& ends,
                                const std::vector<BeamSection>& parts);
    /** @p section(x) for x in [0, @p length], smooth between @p breaks (m,
    in (0, length); where a property or its slope jumps). The quadrature is
    exact for the degrees stated in the file comment; a smoother non-
    polynomial function is integrated to the rule's order (10). @p section
    is called while the operators are assembled (never while simulating)
    and must give a valid section (validateBeamInput) at every x, checked at
    the quadrature points and at 16 points between each pair of breaks. */
    static SectionProfile function(double length,
                                   std::function<BeamSection(double x)> section,
                                   std::vector<double> breaks = {});

    /** Reads a table from a CSV file @p path (section "Non-uniform sections"
    of the README): a header naming the columns with their units, one row
    per station, blank lines and comments (from '#' to the end of a line)
    ignored:

        x [m], rho [kg/m], EIz [N m^2], EIy [N m^2], EA [N], GJ [N m^2],
        rhoIp [kg m], rhoIy [kg m], rhoIz [kg m], A [m^2], Wz [m^3], Wy [m^3]

    x, rho and EIz are required, the others optional (absent: EA = GJ =
    rho I = 0, EI_y = EI_z, no stress data), in any order. A station written
    twice is a step. Throws std::invalid_argument naming the file, the line
    and the column for a missing or unknown column, a wrong unit, a
    non-number, stations out of order, and a negative or zero stiffness or
    mass (zero EA, GJ or rho I_p are allowed here and refused when the beam
    models that family); the span is checked against the beam's length when
    the beam is made. */
    static SectionProfile fromCsv(const std::string& path);
    /** As fromCsv(), from a stream; @p name stands for the file in messages. */
    static SectionProfile parseCsv(std::istream& in, const std::string& name);

    /** True for a single uniform section (the cheap special case). */
    bool isUniform() const { return kind_ == Kind::Uniform; }
    /** The section at @p x (tip side at a step; any x for a uniform
    profile; clamped to [0, span()] otherwise). */
    BeamSection at(double x) const;
    /** dp/dx of every numeric property at @p x (tip side at a step): the
    interval's slope of a table, a central difference of a function, zero
    for a uniform profile. Used for the shear force of the displacement
    method, V = -(EI w'')'. */
    BeamSection slopeAt(double x) const;
    /** The uniform section (throws std::logic_error for a varying one). */
    const BeamSection& uniform() const;
    /** Length the profile describes, m (NaN for a uniform profile: any). */
    double span() const;
    /** Interior stations where a property or its slope may jump, m,
    increasing (empty for a uniform profile). */
    const std::vector<double>& breaks() const { return breaks_; }
    /** The part [a, b] shifted to start at 0 (a piece of a beam split into
    floating frames); a uniform profile returns itself. */
    SectionProfile slice(double a, double b) const;
    /** Element lengths (for BeamOptions::elementLengths) of @p numElements
    elements with a node at every break: the intervals between breaks get
    elements in proportion to their lengths (at least one each; largest
    remainders), equal within an interval. A step inside an element is
    integrated exactly, but the element's cubic cannot follow the jump of the
    curvature there: the frequencies then converge at first order instead of
    fourth (README, "Non-uniform sections"). A uniform profile gives
    @p numElements equal elements on @p length. Throws std::invalid_argument
    if @p numElements is smaller than the number of intervals. */
    std::vector<double> meshFollowingBreaks(double length, int numElements) const;
    /** Mean of the mass per length and of EI_z over [0, L], kg/m and N m^2
    (the section's own values when uniform). */
    std::pair<double, double> meanMassAndStiffness(double L) const;
    /** A first clamped-free bending frequency estimate, rad/s:
    3.516 sqrt(EI / (rho L^4)) with the means above (exact for a uniform
    beam without tip mass): the time scale of error weights and drift
    control. */
    double clampedFrequencyEstimate(double L) const;
    /** Where the profile came from, for messages ("" if built in code). */
    const std::string& origin() const { return origin_; }
    /** Checks the profile for a beam with @p options: the span equals L
    (within 1e-9 L), and every row (every check point of a function) is a
    valid section (validateBeamInput). Throws std::invalid_argument naming
    the source, its line or station, and the rule. */
    void validate(const BeamOptions& options) const;

private:
    enum class Kind { Uniform, Table, Function };
    Kind kind_ = Kind::Uniform;
    BeamSection uniform_;
    std::vector<double> stations_;  // table
    std::vector<BeamSection> rows_; // table
    std::vector<int> lines_;        // table: source line of each row (0: none)
    std::function<BeamSection(double)> function_;
    double length_ = 0; // function
    std::vector<double> breaks_;
    std::string origin_;
    std::string describeRow(int i) const;
    /** 0, the breaks, @p L: the ends of the intervals between breaks. */
    std::vector<double> intervalEnds(double L) const;
};

/** Checks @p profile (SectionProfile::validate) and @p options. */
void validateBeamInput(const SectionProfile& profile, const BeamOptions& options);

/** Linear interpolation of every numeric property: (1 - t) a + t b. */
BeamSection interpolateSections(const BeamSection& a, const BeamSection& b, double t);

} // namespace flexbeam
#endif
