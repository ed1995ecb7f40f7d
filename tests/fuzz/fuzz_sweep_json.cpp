// libFuzzer target: SweepResults::parseJson (what readJson and Sweep::merge
// read: sweep results and shard files) on arbitrary bytes. A file is read,
// or refused with std::runtime_error whose message names the file and a
// line; anything else (another exception, a crash, a sanitizer report, a
// hang) is a finding. Built with -DFLEXBEAM_FUZZ=ON and clang++.

#include "flexbeam/runs/Sweep.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <typeinfo>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    try {
        flexbeam::SweepResults::parseJson(std::string(reinterpret_cast<const char*>(data), size),
                                          "fuzz.json");
    } catch (const std::runtime_error& e) {
        const std::string msg = e.what();
        if (typeid(e) != typeid(std::runtime_error) ||
            msg.find("fuzz.json line ") == std::string::npos) {
            std::fprintf(stderr, "%s: message without the file and line: %s\n",
                         typeid(e).name(), msg.c_str());
            std::abort();
        }
    }
    return 0;
}
