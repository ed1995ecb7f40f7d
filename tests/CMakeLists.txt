find_package(GTest REQUIRED)
include(GoogleTest)

# flexbeam_test(NAME [LIBRARY]): a GoogleTest suite linked against LIBRARY
# (default flexbeam::flexbeam, everything).
function(flexbeam_test name)
    set(lib flexbeam::flexbeam)
    if(ARGC GREATER 1)
        set(lib ${ARGV1})
    endif()
    add_executable(${name} ${name}.cpp)
    target_link_libraries(${name} PRIVATE ${lib} GTest::gtest_main)
    target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_definitions(${name} PRIVATE FLEXBEAM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 900)
endfunction()

# The beam model's own tests build against flexbeam_model alone: no Simbody
# on their include path or link line (ModelSupport.h, reference/).
flexbeam_test(test_band_matrix flexbeam::model)
flexbeam_test(test_element_integrals flexbeam::model)
flexbeam_test(test_statics_modes flexbeam::model)
flexbeam_test(test_rotating_beam flexbeam::model)
flexbeam_test(test_lagrange_consistency flexbeam::model)
flexbeam_test(test_attached_body flexbeam::model)
flexbeam_test(test_beam3d flexbeam::model)
flexbeam_test(test_section_loads flexbeam::model)
flexbeam_test(test_applied_loads flexbeam::model)

# The Simbody layer and the tools around runs.
flexbeam_test(test_conservation)
flexbeam_test(test_damping)
flexbeam_test(test_paper_equations)
flexbeam_test(test_hub_representations)
flexbeam_test(test_bad_input)
flexbeam_test(test_divergence)
flexbeam_test(test_decorations)
flexbeam_test(test_modal)
flexbeam_test(test_carried_bodies)
flexbeam_test(test_beam3d_simbody)
flexbeam_test(test_section_loads_simbody)
flexbeam_test(test_threads)
flexbeam_test(test_floating_frames)
flexbeam_test(test_history_recorder)
flexbeam_test(test_nonuniform)
flexbeam_test(test_section_table)
flexbeam_test(test_sweep)
flexbeam_test(test_modal_analysis)
flexbeam_test(test_extremes)
flexbeam_test(test_stages)
# Every ```cpp block of the README, compiled and run (tests/docs/check_snippets.py
# ties each block to its region of this file).
flexbeam_test(test_readme_snippets)
flexbeam_test(test_split_stability)
flexbeam_test(test_beam_loads)
flexbeam_test(test_beam_load_stability)
# The readers of user files (section tables, sweep results and shards) fuzzed
# with deterministic mutations of valid seeds; libFuzzer targets: tests/fuzz/.
flexbeam_test(test_fuzz_readers)
if(FLEXBEAM_SANITIZE)
    # AddressSanitizer intercepts malloc itself; the counter's malloc (which
    # forwards to __libc_malloc) would bypass it and break the link, and the
    # sanitizer's own allocations would be counted. The counts are a property
    # of the unsanitized build; the normal suite checks them.
    message(STATUS "flexbeam: FLEXBEAM_SANITIZE=ON: test_allocations left out "
                   "(it replaces malloc, which AddressSanitizer owns)")
else()
    flexbeam_test(test_allocations) # replaces malloc to count: its own executable
endif()
# The two-link arm as a rigid-finite-element chain (validation/RigidFiniteElements.h).
target_include_directories(test_modal_analysis PRIVATE ${CMAKE_SOURCE_DIR}/validation)

# Shards of a sweep in separate processes, and on a local Slurm cluster
# (skipped, with the reason, where Slurm cannot start: it needs root and the
# Debian packages slurm-wlm and munge, which tests/run.sh installs).
add_executable(sweep_demo sweep_demo.cpp)
target_link_libraries(sweep_demo PRIVATE flexbeam::flexbeam)
target_include_directories(sweep_demo PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
add_test(NAME Sweep.ShardsInSeparateProcessesMergeToTheUnshardedRun
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sweep/check_shards.sh $<TARGET_FILE:sweep_demo>)
add_test(NAME Sweep.SlurmJobArrayOnALocalClusterMergesToTheUnshardedRun
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm/check_slurm.sh $<TARGET_FILE:sweep_demo>)
set_tests_properties(Sweep.SlurmJobArrayOnALocalClusterMergesToTheUnshardedRun PROPERTIES
                     SKIP_RETURN_CODE 77 TIMEOUT 300 RUN_SERIAL TRUE)

# Under FLEXBEAM_SANITIZE the installed libraries are sanitized and an
# unsanitized program cannot link them (the sanitizer runtimes come with the
# program), so the programs built against the installed package (the README's
# first program, the consumer) are built with the same sanitizer flags.
set(flexbeam_consumer_flags "")
if(FLEXBEAM_SANITIZE)
    string(REPLACE ";" " " flexbeam_consumer_flags "${FLEXBEAM_SANITIZE_FLAGS}")
endif()
# The README's first program and its CMakeLists, built against the installed
# package as a new user builds them, print what the README says they print.
add_test(NAME Docs.FirstProgramBuildsAgainstTheInstalledPackageAndPrintsWhatTheReadmeSays
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/snippets/check_first_program.sh
                 ${CMAKE_BINARY_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/snippets/first_program
                 ${CMAKE_SOURCE_DIR}/README.md ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_snippets.py
                 "${flexbeam_consumer_flags}")
set_tests_properties(Docs.FirstProgramBuildsAgainstTheInstalledPackageAndPrintsWhatTheReadmeSays
                     PROPERTIES TIMEOUT 600)
# Every ```cpp and ```cmake block of the README equals its tested program's
# region, and the check can fail.
add_test(NAME Docs.EveryReadmeCodeBlockIsATestedProgram
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_snippets.py
                 ${CMAKE_SOURCE_DIR}/README.md ${CMAKE_SOURCE_DIR})
add_test(NAME Docs.SnippetCheckCatchesADriftedBlock
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_snippets_selftest.sh
                 ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_snippets.py ${CMAKE_SOURCE_DIR})

# The exported CMake package works for a downstream Release build.
add_test(NAME InstalledPackage.ConsumerBuildsAndRunsInRelease
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/consumer/check.sh ${CMAKE_BINARY_DIR}
                 ${CMAKE_CURRENT_SOURCE_DIR}/consumer "${flexbeam_consumer_flags}")
set_tests_properties(InstalledPackage.ConsumerBuildsAndRunsInRelease PROPERTIES TIMEOUT 600)

# The Visualizer opens and draws the beams: an example under Xvfb, screenshots
# with xwd (skipped, with the reason, where no X server can start).
if(FLEXBEAM_BUILD_EXAMPLES)
    add_test(NAME Visualizer.DrawsTheBeamsOfAnExampleUnderXvfb
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/visual/check_visualizer.sh
                     $<TARGET_FILE:flexible_manipulator> ${CMAKE_BINARY_DIR}/visualizer_check.png)
    set_tests_properties(Visualizer.DrawsTheBeamsOfAnExampleUnderXvfb PROPERTIES
                         SKIP_RETURN_CODE 77 TIMEOUT 120)
endif()

# The layers' include rule (source/check_layers.sh, also run at configure
# time) holds, and the check can fail: a deliberate Simbody include in a copy
# of the model layer is caught.
add_test(NAME Layers.ModelLayerIncludesNoSimbodyAndNoLayerAbove
         COMMAND sh ${CMAKE_SOURCE_DIR}/source/check_layers.sh ${CMAKE_SOURCE_DIR}/source)
add_test(NAME Layers.CheckCatchesADeliberateInclude
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/layers/check_layers_selftest.sh
                 ${CMAKE_SOURCE_DIR}/source)

# The check of the figures the README quotes from the generated results
# (validation/check_numbers.py, run by validation/run.sh) can fail.
add_test(NAME Docs.QuotedFigureCheckCatchesDrift
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_numbers_selftest.sh
                 ${CMAKE_SOURCE_DIR}/validation/check_numbers.py)

# The arm's quoted split run is chosen by its error, not by its speed-up:
# changed wall times (a load) change neither the run nor its quoted error.
if(FLEXBEAM_BUILD_VALIDATION)
    add_test(NAME Validation.ArmSplitRunIsChosenByItsErrorNotByAWallTime
             COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/validation/check_arm_selection.py
                     ${CMAKE_SOURCE_DIR}/validation)
endif()

# The figures the README and the design notes check hold on a busy machine
# (validation/test_under_load.sh): the validation steps whose figures are
# measured from times, run by run.sh --timing-only under a load generator on
# every core, then the check of their figures. It takes minutes (15-18 on
# this shared 2-core machine while others built; the quick set's timed steps
# under the load on an idle one), so it is opt-in: -DFLEXBEAM_LOAD_TEST=ON, a
# Release build (the programs' costs), label "load", alone on the machine
# since it loads every core. Without ctest: validation/test_under_load.sh.
option(FLEXBEAM_LOAD_TEST "ctest runs the validation's figure check under an artificial load" OFF)
if(FLEXBEAM_LOAD_TEST AND FLEXBEAM_BUILD_VALIDATION AND CMAKE_BUILD_TYPE STREQUAL "Release")
    add_test(NAME Validation.CheckedFiguresHoldUnderLoad
             COMMAND bash ${CMAKE_SOURCE_DIR}/validation/test_under_load.sh --load-seconds 1500
                     --timing-only --no-build --build ${CMAKE_BINARY_DIR})
    set_tests_properties(Validation.CheckedFiguresHoldUnderLoad PROPERTIES
                         LABELS "load;validation" RUN_SERIAL TRUE TIMEOUT 1500)
endif()

# The README keeps documenting every public feature: every public type and
# option field is named in it, every reference to a README section points to
# a heading that exists (tests/docs/check_readme.py), and the guard can fail.
add_test(NAME Docs.ReadmeNamesEveryPublicFeatureAndEveryReferencedSectionExists
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_readme.py
                 ${CMAKE_SOURCE_DIR}/README.md ${CMAKE_SOURCE_DIR}/source
                 ${CMAKE_SOURCE_DIR}/examples ${CMAKE_SOURCE_DIR}/validation
                 ${CMAKE_SOURCE_DIR}/tests)
add_test(NAME Docs.ReadmeGuardFailsWithoutASection
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_readme_selftest.sh
                 ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_readme.py ${CMAKE_SOURCE_DIR})

# Every public declaration has a Doxygen comment: the docs target runs with
# WARN_IF_UNDOCUMENTED and its warning log must stay empty.
if(TARGET docs)
    add_test(NAME Docs.EveryPublicDeclarationIsDocumented
             COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR}
                     -DLOG=${CMAKE_BINARY_DIR}/docs/warnings.log
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_docs.cmake)
    set_tests_properties(Docs.EveryPublicDeclarationIsDocumented PROPERTIES TIMEOUT 300)
endif()

