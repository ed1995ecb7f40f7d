find_package(Threads REQUIRED)
# The validation harness: the paper's examples as Simbody models, their
# simulation through flexbeam::HistoryRecorder, signal analysis, the run
# cache and the thread pool (compiled once, shared by the drivers).
add_library(flexbeam_validation_harness STATIC
    harness/HubBeamRun.cpp
    harness/PaperExamples.cpp
    harness/Parallel.cpp
    harness/RunCache.cpp
    harness/Signals.cpp)
target_include_directories(flexbeam_validation_harness PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# nlohmann-json (header-only): the JSON outputs and the run cache; public,
# since harness/Signals.h gives the drivers their JSON numbers.
target_link_libraries(flexbeam_validation_harness PUBLIC flexbeam::flexbeam Threads::Threads
                      nlohmann_json::nlohmann_json)

add_executable(paper_validation paper_validation.cpp)
target_link_libraries(paper_validation PRIVATE flexbeam_validation_harness)

find_package(benchmark REQUIRED)
add_executable(bench_rhs bench_rhs.cpp)
target_link_libraries(bench_rhs PRIVATE flexbeam::flexbeam benchmark::benchmark)

add_executable(performance performance.cpp)
target_link_libraries(performance PRIVATE flexbeam_validation_harness)

add_executable(links_validation links_validation.cpp)
target_link_libraries(links_validation PRIVATE flexbeam_validation_harness)

# 3-D beams: rotating cantilever frequencies (Wright et al. 1982), propeller
# moment, spin-up droop; the reference solutions are shared with the tests.
add_executable(beam3d_validation beam3d_validation.cpp)
target_include_directories(beam3d_validation PRIVATE ${CMAKE_SOURCE_DIR}/tests)
target_link_libraries(beam3d_validation PRIVATE flexbeam_validation_harness)

# Loads along the beam: root moment and hub reaction of Examples 4.1 and 4.2,
# mesh convergence of both methods, cost beside a right-hand side.
add_executable(loads_validation loads_validation.cpp)
target_link_libraries(loads_validation PRIVATE flexbeam_validation_harness)

# Large deflection: floating frames against the exact Euler elastica.
add_executable(floating_frames_validation floating_frames_validation.cpp)
target_include_directories(floating_frames_validation PRIVATE ${CMAKE_SOURCE_DIR}/tests)
target_link_libraries(floating_frames_validation PRIVATE flexbeam_validation_harness)

# Non-uniform sections: stepped and tapered beams against closed forms and a
# shooting solution (the references and cases are shared with the tests).
add_executable(nonuniform_validation nonuniform_validation.cpp)
target_include_directories(nonuniform_validation PRIVATE ${CMAKE_SOURCE_DIR}/tests)
target_compile_definitions(nonuniform_validation PRIVATE FLEXBEAM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_link_libraries(nonuniform_validation PRIVATE flexbeam_validation_harness)

# Modal analysis: the linearization against Wright et al., closed forms, the
# dense paper equations and the rigid-element chain; Campbell diagrams; cost.
add_executable(modal_validation modal_validation.cpp)
target_include_directories(modal_validation PRIVATE ${CMAKE_SOURCE_DIR}/tests)
target_link_libraries(modal_validation PRIVATE flexbeam_validation_harness)

# Loads on the beam (BeamLoad): closed forms in both planes and torsion, the
# follower end moment's circular arc, Beck's column, a drag callback against
# the built-in drag (the cases are shared with test_beam_load_stability).
add_executable(beam_loads_validation beam_loads_validation.cpp)
target_include_directories(beam_loads_validation PRIVATE ${CMAKE_SOURCE_DIR}/tests)
target_link_libraries(beam_loads_validation PRIVATE flexbeam_validation_harness)
