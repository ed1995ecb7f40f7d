# libFuzzer targets of the readers of user files (-DFLEXBEAM_FUZZ=ON, clang++
# only; Debian's clang and libclang-rt-14-dev provide libFuzzer):
#
#   CXX=clang++ cmake -S . -B build-fuzz -DFLEXBEAM_FUZZ=ON -DFLEXBEAM_BUILD_TESTS=OFF \
#       -DFLEXBEAM_BUILD_EXAMPLES=OFF -DFLEXBEAM_BUILD_VALIDATION=OFF
#   cmake --build build-fuzz --target fuzz_section_csv fuzz_sweep_json
#   mkdir -p build-fuzz/corpus-csv build-fuzz/corpus-json
#   build-fuzz/tests/fuzz/fuzz_section_csv -max_total_time=120 -timeout=5 \
#       build-fuzz/corpus-csv tests/fuzz/seeds/csv
#   build-fuzz/tests/fuzz/fuzz_sweep_json -max_total_time=120 -timeout=5 \
#       build-fuzz/corpus-json tests/fuzz/seeds/json
#
# Each target compiles the reader's own sources (not the libraries), with
# coverage instrumentation, ASan and UBSan, so the fuzz build is a handful of
# files. The seeds: the shipped blade table and a table with a step; sweep
# results and a shard written by SweepResults::writeJson.
set(src ${CMAKE_SOURCE_DIR}/source)
set(fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer -g -O1 -UNDEBUG)
add_executable(fuzz_section_csv fuzz_section_csv.cpp
    ${src}/flexbeam/model/SectionTableCsv.cpp ${src}/flexbeam/model/SectionProfile.cpp
    ${src}/flexbeam/model/BeamOptions.cpp)
target_link_libraries(fuzz_section_csv PRIVATE Eigen3::Eigen)
add_executable(fuzz_sweep_json fuzz_sweep_json.cpp
    ${src}/flexbeam/runs/Sweep.cpp ${src}/flexbeam/runs/SweepFiles.cpp)
find_package(Threads REQUIRED)
target_link_libraries(fuzz_sweep_json PRIVATE nlohmann_json::nlohmann_json Threads::Threads)
foreach(t fuzz_section_csv fuzz_sweep_json)
    target_include_directories(${t} PRIVATE ${src})
    target_compile_options(${t} PRIVATE ${fuzz_flags})
    target_link_options(${t} PRIVATE ${fuzz_flags})
endforeach()
