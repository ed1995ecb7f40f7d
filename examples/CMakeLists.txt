foreach(example spinning_hub flexible_two_link_arm flexible_slider_crank flexible_manipulator
        satellite_slew tapered_blade manipulator_modes fishing_rod_cast rotor_in_wind)
    add_executable(${example} ${example}.cpp)
    target_link_libraries(${example} PRIVATE flexbeam::flexbeam)
    # Where the examples' data files are (the blade's section table).
    target_compile_definitions(${example} PRIVATE
        FLEXBEAM_EXAMPLES_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
    if(FLEXBEAM_BUILD_TESTS)
        # Each example checks its own energy budget and exits non-zero if it fails.
        add_test(NAME example_${example} COMMAND ${example})
    endif()
endforeach()
