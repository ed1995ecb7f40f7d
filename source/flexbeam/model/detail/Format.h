#ifndef FLEXBEAM_DETAIL_FORMAT_H
#define FLEXBEAM_DETAIL_FORMAT_H
// Numbers and quoted text in error messages.

#include <cstddef>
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

/** @p text as a message quotes it: printable ASCII as is, every other byte
(a NUL, a control character, a byte of UTF-8, UTF-16 or Latin-1 text) as
\xNN, and at most @p maxBytes of the input shown (then "..." and the total
length), so that a line of a binary or huge file cannot garble or swamp the
message. */
inline std::string quoteText(const std::string& text, std::size_t maxBytes = 60) {
    static const char* digits = "0123456789abcdef";
    std::string out;
    const std::size_t n = text.size() < maxBytes ? text.size() : maxBytes;
    for (std::size_t i = 0; i < n; ++i) {
        const unsigned char c = static_cast<unsigned char>(text[i]);
        if (c >= 0x20 && c < 0x7f && c != '\\') {
            out += char(c);
        } else {
            out += "\\x";
            out += digits[c >> 4];
            out += digits[c & 15];
        }
    }
    if (n < text.size())
        out += "... (" + std::to_string(text.size()) + " bytes)";
    return out;
}

} // namespace flexbeam::detail
#endif
