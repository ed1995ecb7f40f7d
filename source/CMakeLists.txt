# flexbeam is three libraries, one per layer; data and dependencies flow one
# way (source/DESIGN.md §7):
#   flexbeam_model    source/flexbeam/model/    the beam physics: sections, mesh,
#                                               operators, equations, modal
#                                               reduction, section loads. Eigen
#                                               only: it does not link Simbody and
#                                               its sources cannot include it.
#   flexbeam_simbody  source/flexbeam/simbody/  the Simbody layer: the force
#                                               subsystem, the exact coupling,
#                                               carried and child beams, statics,
#                                               the Beam handle, Measures.
#   flexbeam_runs     source/flexbeam/runs/     the tools around runs: history
#                                               recorder, sweeps and shards,
#                                               integrators by name, the
#                                               Visualizer helper.
#   flexbeam_analysis source/flexbeam/analysis/ analyses of a whole model:
#                                               linearization, modal analysis,
#                                               Campbell diagrams (beside runs,
#                                               on the Simbody layer).
# flexbeam::flexbeam is all of them (what <flexbeam/flexbeam.h> declares).

# The build flags every layer shares.
function(flexbeam_layer_flags target)
    target_include_directories(${target} PUBLIC
        $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
        $<INSTALL_INTERFACE:include>)
    target_compile_options(${target} PRIVATE -Wall -Wextra)
    # Debian's Simbody 3.7 libraries are compiled WITHOUT NDEBUG, and SimTK's
    # State internals (CacheEntryInfo) have data members that exist only when
    # NDEBUG is not defined. A translation unit that includes Simbody headers
    # with -DNDEBUG (CMake's default for Release) sees a different class
    # layout and crashes in realizeTopology(). -UNDEBUG is PUBLIC so every
    # consumer of flexbeam::flexbeam (including a user's Release build via
    # find_package(flexbeam)) gets the fix; it comes after
    # CMAKE_CXX_FLAGS_RELEASE on the compile line and so wins. The model layer
    # has no Simbody type, but carries the same flag so that every flexbeam
    # translation unit sees the same developer assertions.
    target_compile_options(${target} PUBLIC -UNDEBUG)
    # Without NDEBUG, Eigen would keep its run-time assertions (bounds checks)
    # in every product; switch them off in optimized builds, consistently for
    # every consumer of the target.
    target_compile_definitions(${target} PUBLIC
        $<$<OR:$<CONFIG:Release>,$<CONFIG:RelWithDebInfo>,$<CONFIG:MinSizeRel>>:EIGEN_NO_DEBUG>)
    set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()

# ---- the beam model: Eigen only -------------------------------------------
set(FLEXBEAM_MODEL_SOURCES
    flexbeam/model/BandMatrix.cpp
    flexbeam/model/BeamOptions.cpp
    flexbeam/model/SectionProfile.cpp
    flexbeam/model/SectionTableCsv.cpp
    flexbeam/model/BeamMesh.cpp
    flexbeam/model/MassMoments.cpp
    flexbeam/model/Damping.cpp
    flexbeam/model/RigidAttachment.cpp
    flexbeam/model/InertiaAssembly.cpp
    flexbeam/model/Equations.cpp
    flexbeam/model/ExactEquations.cpp
    flexbeam/model/ExactField.cpp
    flexbeam/model/ModalReduction.cpp
    flexbeam/model/SectionLoads.cpp
    flexbeam/model/BeamModel.cpp
    flexbeam/model/BeamModelLoads.cpp
    flexbeam/model/AppliedLoads.cpp
)
add_library(flexbeam_model ${FLEXBEAM_MODEL_SOURCES})
add_library(flexbeam::model ALIAS flexbeam_model)
target_link_libraries(flexbeam_model PUBLIC Eigen3::Eigen)
flexbeam_layer_flags(flexbeam_model)

# The rule of the first layer, enforced at configure time: no file of the
# model layer may include a Simbody or SimTK header or a header of a layer
# above it. (Simbody's headers are not on the model target's include path
# either, so such an include would not compile; this check says why.) The
# same check runs as a test (tests/layers/).
file(GLOB_RECURSE flexbeam_model_files
    "${CMAKE_CURRENT_SOURCE_DIR}/flexbeam/model/*.h"
    "${CMAKE_CURRENT_SOURCE_DIR}/flexbeam/model/*.cpp")
execute_process(
    COMMAND /bin/sh "${CMAKE_CURRENT_SOURCE_DIR}/check_layers.sh" "${CMAKE_CURRENT_SOURCE_DIR}"
    RESULT_VARIABLE flexbeam_layers_rc OUTPUT_VARIABLE flexbeam_layers_out
    ERROR_VARIABLE flexbeam_layers_out)
if(NOT flexbeam_layers_rc EQUAL 0)
    message(FATAL_ERROR "flexbeam: the layers' include rule is broken:\n${flexbeam_layers_out}")
endif()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${flexbeam_model_files})

# ---- the Simbody layer -----------------------------------------------------
add_library(flexbeam_simbody
    flexbeam/simbody/BeamSubsystem.cpp
    flexbeam/simbody/Coupling.cpp
    flexbeam/simbody/CarriedBodies.cpp
    flexbeam/simbody/ChildBeams.cpp
    flexbeam/simbody/Statics.cpp
    flexbeam/simbody/RangeIndicator.cpp
    flexbeam/simbody/LoadPlaneIndicator.cpp
    flexbeam/simbody/Beam.cpp
    flexbeam/simbody/BeamLoads.cpp
    flexbeam/simbody/BeamMeasure.cpp
    flexbeam/simbody/BeamLoad.cpp
    flexbeam/simbody/AppliedLoadEvaluation.cpp
)
add_library(flexbeam::simbody ALIAS flexbeam_simbody)
target_link_libraries(flexbeam_simbody PUBLIC flexbeam_model SimTKsimbody SimTKmath SimTKcommon)
flexbeam_layer_flags(flexbeam_simbody)

# ---- the tools around runs -------------------------------------------------
add_library(flexbeam_runs
    flexbeam/runs/Visualization.cpp
    flexbeam/runs/HistoryRecorder.cpp
    flexbeam/runs/Integrators.cpp
    flexbeam/runs/Sweep.cpp
    flexbeam/runs/SweepFiles.cpp
)
add_library(flexbeam::runs ALIAS flexbeam_runs)
target_link_libraries(flexbeam_runs PUBLIC flexbeam_simbody)
# nlohmann-json is used in the .cpp files only and is header-only: linked at
# build time, not exported to consumers.
target_link_libraries(flexbeam_runs PRIVATE $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)
flexbeam_layer_flags(flexbeam_runs)
# Where Simbody's visualizer executable is (Debian installs it as
# simbody-visualizer in /usr/lib/<triplet>/simbody/libexec, while Simbody built
# without NDEBUG asks for simbody-visualizer_d): flexbeam::openVisualizer()
# looks there first.
find_program(FLEXBEAM_SIMBODY_VISUALIZER NAMES simbody-visualizer_d simbody-visualizer
    PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/simbody/libexec /usr/libexec/simbody
          /usr/local/libexec/simbody
    NO_DEFAULT_PATH)
if(FLEXBEAM_SIMBODY_VISUALIZER)
    get_filename_component(flexbeam_viz_dir "${FLEXBEAM_SIMBODY_VISUALIZER}" DIRECTORY)
    set_source_files_properties(flexbeam/runs/Visualization.cpp PROPERTIES
        COMPILE_DEFINITIONS "FLEXBEAM_SIMBODY_VISUALIZER_DIR=\"${flexbeam_viz_dir}\"")
endif()

# ---- the analyses of a whole model ----------------------------------------
add_library(flexbeam_analysis
    flexbeam/analysis/Eigenproblem.cpp
    flexbeam/analysis/Linearization.cpp
    flexbeam/analysis/ModalAnalysis.cpp
    flexbeam/analysis/CampbellDiagram.cpp
)
add_library(flexbeam::analysis ALIAS flexbeam_analysis)
target_link_libraries(flexbeam_analysis PUBLIC flexbeam_simbody)
flexbeam_layer_flags(flexbeam_analysis)

# ---- everything ------------------------------------------------------------
add_library(flexbeam INTERFACE)
add_library(flexbeam::flexbeam ALIAS flexbeam)
target_link_libraries(flexbeam INTERFACE flexbeam_model flexbeam_simbody flexbeam_runs
                                         flexbeam_analysis)

# Installed as flexbeam::model, flexbeam::simbody, flexbeam::runs and
# flexbeam::flexbeam, the names of the aliases above.
set_target_properties(flexbeam_model PROPERTIES EXPORT_NAME model)
set_target_properties(flexbeam_simbody PROPERTIES EXPORT_NAME simbody)
set_target_properties(flexbeam_runs PROPERTIES EXPORT_NAME runs)
set_target_properties(flexbeam_analysis PROPERTIES EXPORT_NAME analysis)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS flexbeam flexbeam_model flexbeam_simbody flexbeam_runs flexbeam_analysis
    EXPORT flexbeamTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY flexbeam DESTINATION include FILES_MATCHING PATTERN "*.h")
install(EXPORT flexbeamTargets NAMESPACE flexbeam::
    DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/flexbeam)
configure_package_config_file(${CMAKE_CURRENT_SOURCE_DIR}/flexbeamConfig.cmake.in
    ${CMAKE_CURRENT_BINARY_DIR}/flexbeamConfig.cmake
    INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/flexbeam)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/flexbeamConfigVersion.cmake
    VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/flexbeamConfig.cmake
    ${CMAKE_CURRENT_BINARY_DIR}/flexbeamConfigVersion.cmake
    DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/flexbeam)
