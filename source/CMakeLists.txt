add_library(flexbeam
    flexbeam/BandMatrix.cpp
    flexbeam/BeamOptions.cpp
    flexbeam/SectionProfile.cpp
    flexbeam/SectionTableCsv.cpp
    flexbeam/BeamMesh.cpp
    flexbeam/MassMoments.cpp
    flexbeam/Damping.cpp
    flexbeam/RigidAttachment.cpp
    flexbeam/InertiaAssembly.cpp
    flexbeam/Equations.cpp
    flexbeam/ModalReduction.cpp
    flexbeam/SectionLoads.cpp
    flexbeam/BeamModel.cpp
    flexbeam/BeamSubsystem.cpp
    flexbeam/Coupling.cpp
    flexbeam/CarriedBodies.cpp
    flexbeam/ChildBeams.cpp
    flexbeam/Statics.cpp
    flexbeam/Beam.cpp
    flexbeam/BeamLoads.cpp
    flexbeam/BeamMeasure.cpp
    flexbeam/Visualization.cpp
    flexbeam/HistoryRecorder.cpp
    flexbeam/Integrators.cpp
    flexbeam/Sweep.cpp
    flexbeam/SweepFiles.cpp
)
add_library(flexbeam::flexbeam ALIAS flexbeam)
target_include_directories(flexbeam PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
    $<INSTALL_INTERFACE:include>)
target_link_libraries(flexbeam PUBLIC SimTKsimbody SimTKmath SimTKcommon Eigen3::Eigen)
target_compile_options(flexbeam PRIVATE -Wall -Wextra)
# Debian's Simbody 3.7 libraries are compiled WITHOUT NDEBUG, and SimTK's State
# internals (CacheEntryInfo) have data members that exist only when NDEBUG is
# not defined. A translation unit that includes Simbody headers with -DNDEBUG
# (CMake's default for Release) sees a different class layout and crashes in
# realizeTopology(). -UNDEBUG is PUBLIC so every consumer of flexbeam::flexbeam
# (including a user's Release build via find_package(flexbeam)) gets the fix;
# it comes after CMAKE_CXX_FLAGS_RELEASE on the compile line and so wins.
target_compile_options(flexbeam PUBLIC -UNDEBUG)
# Without NDEBUG, Eigen would keep its run-time assertions (bounds checks) in
# every product; switch them off in optimized builds, consistently for every
# consumer of the target.
target_compile_definitions(flexbeam PUBLIC
    $<$<OR:$<CONFIG:Release>,$<CONFIG:RelWithDebInfo>,$<CONFIG:MinSizeRel>>:EIGEN_NO_DEBUG>)
set_target_properties(flexbeam PROPERTIES POSITION_INDEPENDENT_CODE ON)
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
    set_source_files_properties(flexbeam/Visualization.cpp PROPERTIES
        COMPILE_DEFINITIONS "FLEXBEAM_SIMBODY_VISUALIZER_DIR=\"${flexbeam_viz_dir}\"")
endif()

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS flexbeam EXPORT flexbeamTargets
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
