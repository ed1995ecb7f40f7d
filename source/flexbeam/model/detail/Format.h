#ifndef FLEXBEAM_DETAIL_FORMAT_H
#define FLEXBEAM_DETAIL_FORMAT_H
// Numbers in error messages.

#include <sstream>
#include <string>

namespace flexbeam::detail {

/** @p v with @p digits significant digits (the shortest that shows it). */
inline std::string formatNumber(double v, int digits = 10) {
    std::ostringstream os;
    os.precision(digits);
    os << v;
    return os.str();
}

} // namespace flexbeam::detail
#endif
