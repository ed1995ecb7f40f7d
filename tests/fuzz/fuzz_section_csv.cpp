// libFuzzer target: SectionProfile::parseCsv on arbitrary bytes. A table is
// read, or refused with std::invalid_argument whose message names the file
// and a line; anything else (another exception, a crash, a sanitizer report,
// a hang) is a finding. Built with -DFLEXBEAM_FUZZ=ON and clang++ (README
// text in tests/fuzz/CMakeLists.txt).

#include "flexbeam/model/SectionProfile.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <stdexcept>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
    try {
        flexbeam::SectionProfile::parseCsv(in, "fuzz.csv");
    } catch (const std::invalid_argument& e) {
        const std::string msg = e.what();
        if (msg.find("fuzz.csv line ") == std::string::npos) {
            std::fprintf(stderr, "message without the file and line: %s\n", msg.c_str());
            std::abort();
        }
    }
    return 0;
}
